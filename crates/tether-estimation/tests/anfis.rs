//! ANFIS (Jang 1993) on Jang's first example: the two-input sinc function.

use tether_control::SplitMix64;
use tether_estimation::{Anfis, AnfisOptions, EstimationError, Membership};

fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        x.sin() / x
    }
}

fn target(x: &[f64]) -> f64 {
    sinc(x[0]) * sinc(x[1])
}

#[test]
fn anfis_learns_the_two_input_sinc_and_generalises_to_unseen_points() {
    // Jang 1993, §V example 1: z = sinc(x) sinc(y) on [−10, 10]², 121 training points on a
    // grid, 16 rules (4 bell functions per input).
    let x: Vec<Vec<f64>> = (0..11)
        .flat_map(|i| (0..11).map(move |j| vec![-10.0 + 2.0 * i as f64, -10.0 + 2.0 * j as f64]))
        .collect();
    let y: Vec<f64> = x.iter().map(|s| target(s)).collect();
    let mut rng = SplitMix64(17);
    let test: Vec<Vec<f64>> = (0..400)
        .map(|_| vec![-10.0 + 20.0 * rng.uniform(), -10.0 + 20.0 * rng.uniform()])
        .collect();
    for kind in [Membership::Bell, Membership::Gaussian] {
        let options = AnfisOptions {
            memberships: 4,
            kind,
            epochs: 250,
            step: 0.01,
        };
        let (net, training) = Anfis::train(&x, &y, &options).unwrap();
        let rms_test = (test
            .iter()
            .map(|s| (net.predict(s).unwrap() - target(s)).powi(2))
            .sum::<f64>()
            / test.len() as f64)
            .sqrt();
        let first = training.rms[0];
        let best = training.rms[training.best_epoch];
        println!("{kind:?}: {} rules, training RMS {first:.4} → {best:.4} (epoch {}), test RMS {rms_test:.4}", net.rules(), training.best_epoch);
        assert_eq!(net.rules(), 16);
        assert!(best < 0.5 * first, "{best} {first}");
        assert!(rms_test < 0.05, "{rms_test}");
    }
}

#[test]
fn bad_training_data_are_typed_errors() {
    let x = vec![vec![0.0, 1.0]; 30];
    let y = vec![0.0; 30];
    assert!(matches!(
        Anfis::train(&x, &y, &AnfisOptions::default()),
        Err(EstimationError::InvalidOption { .. })
    ));
    let mut x: Vec<Vec<f64>> = (0..30)
        .map(|k| vec![k as f64, (k * 7 % 11) as f64])
        .collect();
    assert!(matches!(
        Anfis::train(&x, &y[..29], &AnfisOptions::default()),
        Err(EstimationError::DimensionMismatch { .. })
    ));
    x[4][1] = f64::NAN;
    assert!(matches!(
        Anfis::train(&x, &y, &AnfisOptions::default()),
        Err(EstimationError::NonFinite { sample: 4, .. })
    ));
    let few: Vec<Vec<f64>> = (0..5)
        .map(|k| vec![k as f64, k as f64 * 0.5 + 1.0])
        .collect();
    assert!(matches!(
        Anfis::train(&few, &[0.0; 5], &AnfisOptions::default()),
        Err(EstimationError::TooFewSamples { .. })
    ));
}
