//! Physically consistent identification (Wensing, Kim & Slotine 2018) against OLS on the PUMA
//! 560 from a short, noisy, poorly exciting experiment.

use nalgebra::{DMatrix, DVector};
use tether_control::SplitMix64;
use tether_estimation::{
    consistency_margin, BaseOptions, BaseParameters, ConsistentOptions, FourierTrajectory,
    FrictionTerms, RegressionData, StandardParameters,
};
use tether_rbd::{rnea, Data, Model};

fn puma() -> Model {
    Model::from_urdf_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/puma560.urdf"
    ))
    .unwrap()
}

fn trajectory(phase: f64) -> FourierTrajectory {
    FourierTrajectory {
        pulsation: std::f64::consts::TAU * 0.2,
        offset: vec![0.0, -0.6, 0.4, 0.0, 0.5, 0.0],
        sine: (0..6)
            .map(|j| {
                (0..3)
                    .map(|l| 0.1 * ((1.7 * (j * 3 + l) as f64 + phase).sin()))
                    .collect()
            })
            .collect(),
        cosine: (0..6)
            .map(|j| {
                (0..3)
                    .map(|l| 0.1 * ((2.3 * (j * 3 + l) as f64 + phase).cos()))
                    .collect()
            })
            .collect(),
    }
}

/// Standard and base regression data over one period at 100 Hz with Gaussian torque noise.
fn experiment(
    model: &Model,
    base: &BaseParameters,
    sigma: &[f64],
    phase: f64,
    seed: u64,
) -> (RegressionData, RegressionData) {
    let traj = trajectory(phase);
    let std = base.standard();
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(6, std.len());
    let mut yb = DMatrix::zeros(6, base.count());
    let mut full = RegressionData::new(std.names().to_vec(), 6);
    let mut reduced = RegressionData::new(base.descriptions(), 6);
    let mut rng = SplitMix64(seed);
    let (mut q, mut v, mut a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    let n = (traj.period() * 100.0) as usize;
    for k in 0..n {
        traj.sample_into(k as f64 * 0.01, &mut q, &mut v, &mut a);
        std.regressor(model, &mut data, (&q, &v, &a), &mut y)
            .unwrap();
        base.select(&y, &mut yb).unwrap();
        let tau: Vec<f64> = rnea(model, &mut data, &q, &v, &a)
            .unwrap()
            .iter()
            .zip(sigma)
            .map(|(t, s)| t + s * rng.gaussian())
            .collect();
        full.push(&y, &tau).unwrap();
        reduced.push(&yb, &tau).unwrap();
    }
    (full, reduced)
}

#[test]
fn the_consistent_estimate_is_physical_where_the_ols_model_is_not() {
    let model = puma();
    let base =
        BaseParameters::new(&model, FrictionTerms::default(), BaseOptions::default()).unwrap();
    let layout = StandardParameters::new(&model, FrictionTerms::default());
    let truth = layout.values(&model, &[], &[]).unwrap();
    // Prior: each body's parameters scaled by a factor in [0.7, 1.3] (a CAD model that is off,
    // but physical).
    let mut rng = SplitMix64(5);
    let mut prior = truth.clone();
    for b in 0..6 {
        let f = 0.7 + 0.6 * rng.uniform();
        for k in 0..10 {
            prior[10 * b + k] *= f;
        }
    }
    let sigma = [2.0, 4.0, 1.0, 0.2, 0.2, 0.1];
    let (full, reduced) = experiment(&model, &base, &sigma, 0.0, 8);
    // OLS on the base parameters, lifted to standard parameters nearest the prior.
    let ols = reduced.weighted(Some(&sigma)).unwrap();
    let s = base.standard_to_base();
    let lift = s.clone().pseudo_inverse(1e-12).unwrap();
    let ols_standard = &prior + &lift * (&ols.values - &s * &prior);
    let margins = |pi: &DVector<f64>| -> Vec<f64> {
        (0..6)
            .map(|b| consistency_margin(&pi.as_slice()[10 * b..10 * b + 10]))
            .collect()
    };
    let consistent = full
        .physically_consistent(
            &layout,
            &ConsistentOptions {
                prior: prior.clone(),
                regularization: 1e-6,
                margin: 1e-6,
                sigma: Some(sigma.to_vec()),
                iterations: 200,
                tolerance: 1e-12,
            },
        )
        .unwrap();
    let beta_true = base.base_of(&truth).unwrap();
    let beta_c = &s * &consistent.standard;
    let err = |b: &DVector<f64>| (b - &beta_true).norm() / beta_true.norm();
    println!("OLS-lifted margins {:?}", margins(&ols_standard));
    println!(
        "consistent margins {:?} ({} iterations, cost {:e})",
        consistent.min_eigenvalues, consistent.iterations, consistent.cost
    );
    println!(
        "relative base error: OLS {:.3e}, consistent {:.3e}",
        err(&ols.values),
        err(&beta_c)
    );
    // Validation on another trajectory: torque prediction against noise-free torques.
    let (_, val) = experiment(&model, &base, &[0.0; 6], 1.0, 9);
    let rms = |b: &DVector<f64>| val.prediction_rms(b).unwrap();
    println!(
        "validation torque RMS: OLS {:?}\n                       consistent {:?}",
        rms(&ols.values),
        rms(&beta_c)
    );
    // Every body physical (margin ε = 1e−6 kept; smallest eigenvalue within round-off of it),
    // where the OLS model has negative pseudo-inertia eigenvalues on every body.
    assert!(
        consistent.min_eigenvalues.iter().all(|&m| m > 0.99e-6),
        "{:?}",
        consistent.min_eigenvalues
    );
    assert!(margins(&ols_standard).iter().all(|&m| m < 0.0));
    // And it predicts better on the other trajectory.
    let (ro, rc) = (rms(&ols.values), rms(&beta_c));
    assert!(rc.iter().zip(&ro).all(|(c, o)| c < o), "{rc:?} {ro:?}");
}

#[test]
fn bad_consistent_options_are_typed_errors() {
    use tether_estimation::EstimationError;
    let model = puma();
    let base =
        BaseParameters::new(&model, FrictionTerms::default(), BaseOptions::default()).unwrap();
    let layout = StandardParameters::new(&model, FrictionTerms::default());
    let (full, _) = experiment(&model, &base, &[0.1; 6], 0.0, 1);
    let good = ConsistentOptions {
        prior: layout.values(&model, &[], &[]).unwrap(),
        regularization: 1e-6,
        margin: 1e-6,
        sigma: None,
        iterations: 5,
        tolerance: 1e-12,
    };
    for bad in [
        ConsistentOptions {
            margin: 0.0,
            ..good.clone()
        },
        ConsistentOptions {
            regularization: -1.0,
            ..good.clone()
        },
        ConsistentOptions {
            sigma: Some(vec![0.0; 6]),
            ..good.clone()
        },
    ] {
        assert!(matches!(
            full.physically_consistent(&layout, &bad),
            Err(EstimationError::InvalidOption { .. })
        ));
    }
    let short = ConsistentOptions {
        prior: DVector::zeros(3),
        ..good.clone()
    };
    assert!(matches!(
        full.physically_consistent(&layout, &short),
        Err(EstimationError::DimensionMismatch { .. })
    ));
    // An inconsistent prior (negative masses) is moved to a consistent start.
    let negative = ConsistentOptions {
        prior: -good.prior.clone(),
        ..good
    };
    let e = full.physically_consistent(&layout, &negative).unwrap();
    assert!(
        e.min_eigenvalues.iter().all(|&m| m > 0.99e-6),
        "{:?}",
        e.min_eigenvalues
    );
}
