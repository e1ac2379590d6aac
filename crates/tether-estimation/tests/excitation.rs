//! Optimised exciting trajectories for the PUMA 560 (Swevers et al. 1997).

use tether_estimation::{
    excitation_condition, optimise_excitation, BaseOptions, BaseParameters, ExcitationOptions,
    FourierTrajectory, FrictionTerms,
};
use tether_rbd::Model;

fn puma() -> Model {
    Model::from_urdf_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/puma560.urdf"
    ))
    .unwrap()
}

/// Limits chosen for the test: the URDF's position limits 0.1 rad inside, |q̇| ≤ 1.5 rad/s,
/// |τ| ≤ (97.6, 186.4, 89.4, 24.2, 20.1, 21.3) N·m, each scaled by `scale`.
fn limits(model: &Model, scale: f64) -> ExcitationOptions {
    let mut o = ExcitationOptions::from_model(model, 0.1).unwrap();
    let (lo, hi) = o.position_limits.clone();
    let mid: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
    o.position_limits = (
        lo.iter()
            .zip(&mid)
            .map(|(l, m)| m + scale * (l - m))
            .collect(),
        hi.iter()
            .zip(&mid)
            .map(|(h, m)| m + scale * (h - m))
            .collect(),
    );
    o.velocity_limits = vec![1.5 * scale; 6];
    o.torque_limits = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
        .map(|t| t * scale)
        .to_vec();
    o
}

#[test]
fn the_optimised_trajectory_is_better_conditioned_and_within_the_limits() {
    let model = puma();
    let base =
        BaseParameters::new(&model, FrictionTerms::default(), BaseOptions::default()).unwrap();
    // Start: 5 harmonics of 0.1 Hz with small coefficients about a bent pose.
    let start = FourierTrajectory {
        pulsation: std::f64::consts::TAU * 0.1,
        offset: vec![0.0, 1.2, -1.2, 0.5, 0.0, 0.0],
        sine: (0..6)
            .map(|j| {
                (0..5)
                    .map(|l| 0.02 * (1.0 + ((j + l) % 3) as f64))
                    .collect()
            })
            .collect(),
        cosine: (0..6)
            .map(|j| {
                (0..5)
                    .map(|l| 0.02 * (1.0 + ((j * l) % 2) as f64))
                    .collect()
            })
            .collect(),
    };
    // Optimise within 95 % of the limits, check the full limits on a 10× finer grid.
    let options = limits(&model, 0.95);
    let result = optimise_excitation(&model, &base, &start, &options).unwrap();
    println!(
        "condition number {:.1} → {:.1} ({} evaluations, {} accepted)",
        result.initial_condition_number,
        result.condition_number,
        result.evaluations,
        result.accepted
    );
    assert!(result.condition_number < 0.1 * result.initial_condition_number);
    let fine = ExcitationOptions {
        samples: 1000,
        ..limits(&model, 1.0)
    };
    let check = excitation_condition(&model, &base, &result.trajectory, &fine).unwrap();
    println!("on the fine grid: {check:?}");
    assert!(check.is_some(), "a limit is violated between the samples");
}

#[test]
fn an_infeasible_start_and_a_free_flyer_are_typed_errors() {
    let model = puma();
    let base =
        BaseParameters::new(&model, FrictionTerms::default(), BaseOptions::default()).unwrap();
    let far = FourierTrajectory {
        pulsation: 1.0,
        offset: vec![10.0; 6],
        sine: vec![vec![0.0]; 6],
        cosine: vec![vec![0.0]; 6],
    };
    assert!(optimise_excitation(&model, &base, &far, &limits(&model, 1.0)).is_err());
    let humanoid = Model::from_urdf_file_with_free_flyer(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/humanoid.urdf"
    ))
    .unwrap();
    assert!(ExcitationOptions::from_model(&humanoid, 0.1).is_err());
}
