//! Base parameters and least squares on the bundled models.

use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use tether_control::SplitMix64;
use tether_estimation::{
    BaseOptions, BaseParameters, EstimationError, FrictionTerms, RegressionData, StandardParameters,
};
use tether_rbd::{rnea, Data, Model};

fn model(name: &str) -> Model {
    Model::from_urdf_file(format!(
        "{}/../../models/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn base(model: &Model, friction: FrictionTerms) -> BaseParameters {
    BaseParameters::new(model, friction, BaseOptions::default()).unwrap()
}

const FRICTION: FrictionTerms = FrictionTerms {
    viscous: true,
    coulomb: true,
};

#[test]
fn planar_arms_have_three_base_parameters_per_link() {
    // A planar arm with parallel joint axes moving in a vertical plane: per link the regrouped
    // ZZ, MX and MY (Gautier & Khalil 1990) — 6 for two links, 9 for three. Friction adds one
    // viscous and one Coulomb coefficient per joint, each identifiable.
    for (name, n) in [("planar2.urdf", 2), ("planar3.urdf", 3)] {
        let m = model(name);
        let b = base(&m, FrictionTerms::default());
        println!("{name}: {} base parameters", b.count());
        for i in 0..b.count() {
            println!("  β{i} = {}", b.describe(i));
        }
        assert_eq!(b.count(), 3 * n);
        assert_eq!(base(&m, FRICTION).count(), 5 * n);
    }
}

#[test]
fn the_panda_has_the_43_base_parameters_of_the_literature() {
    // Gaz, Cognetti, Oliva, Robuffo Giordano & De Luca, "Dynamic identification of the Franka
    // Emika Panda robot with retrieval of feasible parameters using penalty-based
    // optimization", IEEE RA-L 4(4), 2019: 43 base dynamic parameters (without friction).
    let b = base(&model("panda.urdf"), FrictionTerms::default());
    println!("panda: {} base parameters", b.count());
    assert_eq!(b.count(), 43);
}

#[test]
fn base_counts_of_the_bundled_models() {
    for name in [
        "planar2.urdf",
        "planar3.urdf",
        "puma560.urdf",
        "panda.urdf",
        "fourbar.urdf",
        "fivebar.urdf",
        "delta.urdf",
        "humanoid.urdf",
    ] {
        // The humanoid stands on a free-flyer root, as its URDF says.
        let m = if name == "humanoid.urdf" {
            Model::from_urdf_file_with_free_flyer(format!(
                "{}/../../models/{name}",
                env!("CARGO_MANIFEST_DIR")
            ))
            .unwrap()
        } else {
            model(name)
        };
        let b = base(&m, FrictionTerms::default());
        let f = base(&m, FRICTION);
        println!(
            "{name}: {} standard, {} base; with friction {} standard, {} base",
            b.standard().len(),
            b.count(),
            f.standard().len(),
            f.count()
        );
        assert!(b.count() < b.standard().len());
    }
}

/// Random state and standard parameters from a seed.
fn random_state(model: &Model, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = SplitMix64(seed);
    let mut draw = |s: f64| s * (2.0 * rng.uniform() - 1.0);
    let nv = model.nv();
    let dq: Vec<f64> = (0..nv).map(|_| draw(3.0)).collect();
    let q = model
        .integrate(model.neutral_configuration().as_slice(), &dq, 1.0)
        .unwrap();
    let v = (0..nv).map(|_| draw(2.0)).collect();
    let a = (0..nv).map(|_| draw(5.0)).collect();
    (q.as_slice().to_vec(), v, a)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Y_β β = Y π and Y N = 0 at states the base parameters were not computed from.
    #[test]
    fn the_base_regressor_reproduces_the_torque_and_the_null_space_is_invisible(seed in any::<u64>(), which in 0usize..3) {
        let name = ["planar3.urdf", "puma560.urdf", "panda.urdf"][which];
        let m = model(name);
        let b = base(&m, FRICTION);
        let std = b.standard();
        let (q, v, a) = random_state(&m, seed);
        let mut data = Data::new(&m);
        let mut y = DMatrix::zeros(m.nv(), std.len());
        std.regressor(&m, &mut data, (&q, &v, &a), &mut y).unwrap();
        let mut rng = SplitMix64(seed ^ 0x5555);
        let pi = DVector::from_fn(std.len(), |_, _| 2.0 * rng.uniform() - 1.0);
        let mut yb = DMatrix::zeros(m.nv(), b.count());
        b.select(&y, &mut yb).unwrap();
        let beta = b.base_of(&pi).unwrap();
        let full = &y * &pi;
        let scale = 1.0 + full.amax();
        prop_assert!((&yb * &beta - &full).amax() < 1e-9 * scale, "{}", (&yb * &beta - &full).amax());
        prop_assert!((&y * b.null_space()).amax() < 1e-9 * (1.0 + y.amax()));
        prop_assert!((b.standard_to_base() * &pi - &beta).amax() < 1e-12 * (1.0 + beta.amax()));
    }
}

/// Samples of (Y_β, τ) for the model's own parameters, τ = RNEA (+ friction).
fn experiment(
    m: &Model,
    b: &BaseParameters,
    samples: usize,
    seed: u64,
) -> Vec<(DMatrix<f64>, Vec<f64>)> {
    let mut data = Data::new(m);
    let std = b.standard();
    let mut y = DMatrix::zeros(m.nv(), std.len());
    (0..samples)
        .map(|k| {
            let (q, v, a) = random_state(m, seed + k as u64);
            std.regressor(m, &mut data, (&q, &v, &a), &mut y).unwrap();
            let mut yb = DMatrix::zeros(m.nv(), b.count());
            b.select(&y, &mut yb).unwrap();
            let tau = rnea(m, &mut data, &q, &v, &a).unwrap().as_slice().to_vec();
            (yb, tau)
        })
        .collect()
}

#[test]
fn least_squares_recover_the_base_parameters_and_their_standard_deviations_are_honest() {
    let m = model("puma560.urdf");
    let b = base(&m, FrictionTerms::default());
    let truth = b
        .base_of(
            &StandardParameters::new(&m, FrictionTerms::default())
                .values(&m, &[], &[])
                .unwrap(),
        )
        .unwrap();
    let samples = experiment(&m, &b, 300, 11);
    // Exact torques: OLS is exact to round-off.
    let mut exact = RegressionData::new(b.names(), m.nv());
    for (y, tau) in &samples {
        exact.push(y, tau).unwrap();
    }
    let ols = exact.ordinary().unwrap();
    let err = (&ols.values - &truth).amax();
    println!(
        "PUMA 560: {} base parameters, cond {:.3e}, exact-data error {err:e}",
        b.count(),
        ols.condition_number
    );
    assert!(err < 1e-8 * (1.0 + truth.amax()), "{err}");
    // Gaussian torque noise, σ = (0.5, 1, 0.3, 0.05, 0.05, 0.02) N·m: the WLS errors divided
    // by their standard deviations behave as N(0, 1).
    let sigma = [0.5, 1.0, 0.3, 0.05, 0.05, 0.02];
    let mut rng = SplitMix64(99);
    let mut noisy = RegressionData::new(b.names(), m.nv());
    for (y, tau) in &samples {
        let t: Vec<f64> = tau
            .iter()
            .zip(&sigma)
            .map(|(x, s)| x + s * rng.gaussian())
            .collect();
        noisy.push(y, &t).unwrap();
    }
    for (label, est) in [
        ("WLS, given σ", noisy.weighted(Some(&sigma)).unwrap()),
        ("WLS, estimated σ", noisy.weighted(None).unwrap()),
    ] {
        let z: Vec<f64> = (0..b.count())
            .map(|i| (est.values[i] - truth[i]) / est.std[i])
            .collect();
        let mean_sq = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
        let worst = z.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        println!(
            "{label}: mean z² {mean_sq:.3}, max |z| {worst:.2}, σ {:?}",
            est.sigma
        );
        assert!(
            mean_sq > 0.4 && mean_sq < 1.8 && worst < 5.0,
            "{mean_sq} {worst}"
        );
    }
    let wls = noisy.weighted(None).unwrap();
    for (s, e) in sigma.iter().zip(&wls.sigma) {
        assert!((e / s - 1.0).abs() < 0.15, "{e} vs {s}");
    }
}

#[test]
fn static_data_name_the_inertias_they_cannot_identify() {
    let m = model("planar3.urdf");
    let b = base(&m, FrictionTerms::default());
    let mut data = Data::new(&m);
    let std = b.standard();
    let mut y = DMatrix::zeros(3, std.len());
    let mut yb = DMatrix::zeros(3, b.count());
    let mut d = RegressionData::new(b.descriptions(), 3);
    for k in 0..100 {
        // Static poses only: gravity identifies the first moments, nothing the inertias.
        let (q, _, _) = random_state(&m, k);
        let (v, a) = (vec![0.0; 3], vec![0.0; 3]);
        std.regressor(&m, &mut data, (&q, &v, &a), &mut y).unwrap();
        b.select(&y, &mut yb).unwrap();
        let tau = rnea(&m, &mut data, &q, &v, &a).unwrap().as_slice().to_vec();
        d.push(&yb, &tau).unwrap();
    }
    match d.ordinary() {
        Err(EstimationError::RankDeficient {
            rank,
            columns,
            directions,
        }) => {
            println!("rank {rank} of {columns}; not excited: {directions:?}");
            // The three regrouped ZZ's: only accelerations and velocities excite them.
            assert_eq!((rank, columns), (6, 9));
            assert!(
                directions.iter().all(|n| n.contains(".izz")),
                "{directions:?}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_samples_are_typed_errors_naming_the_sample() {
    let m = model("planar2.urdf");
    let b = base(&m, FrictionTerms::default());
    let mut d = RegressionData::new(b.names(), 2);
    let y = DMatrix::zeros(2, b.count());
    d.push(&y, &[0.0, 0.0]).unwrap();
    assert!(matches!(
        d.push(&y, &[0.0, f64::NAN]),
        Err(EstimationError::NonFinite {
            sample: 1,
            what: "torque"
        })
    ));
    assert!(matches!(
        d.push(&y, &[0.0]),
        Err(EstimationError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        d.ordinary(),
        Err(EstimationError::TooFewSamples { .. })
    ));
    assert!(matches!(
        BaseParameters::new(
            &m,
            FrictionTerms::default(),
            BaseOptions {
                samples: 0,
                ..Default::default()
            }
        ),
        Err(EstimationError::InvalidOption { .. })
    ));
}
