//! Identification of the PUMA 560 from measured data: a Fourier trajectory, exact inverse
//! dynamics as the "true" torques, then the measurement model (torque noise, encoder
//! quantisation, zero-phase filtering and differentiation) and weighted least squares.

use nalgebra::{DMatrix, DVector};
use tether_estimation::{
    BaseOptions, BaseParameters, FourierTrajectory, FrictionTerms, MeasurementModel,
    RegressionData, StandardParameters,
};
use tether_rbd::{rnea, Data, Model};

fn puma() -> Model {
    Model::from_urdf_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/puma560.urdf"
    ))
    .unwrap()
}

/// Five harmonics of 0.1 Hz per joint, coefficients fixed by hand (not optimised), ±0.6 rad
/// around a bent pose.
fn trajectory(phase: f64) -> FourierTrajectory {
    let nv = 6;
    let offset = vec![0.0, -0.6, 0.4, 0.0, 0.5, 0.0];
    let sine = (0..nv)
        .map(|j| {
            (0..5)
                .map(|l| 0.12 * ((1.7 * (j * 5 + l) as f64 + phase).sin()))
                .collect()
        })
        .collect();
    let cosine = (0..nv)
        .map(|j| {
            (0..5)
                .map(|l| 0.12 * ((2.3 * (j * 5 + l) as f64 + phase).cos()))
                .collect()
        })
        .collect();
    let t = FourierTrajectory {
        pulsation: std::f64::consts::TAU * 0.1,
        offset,
        sine,
        cosine,
    };
    t.validate().unwrap();
    t
}

/// True (q, τ) per joint at 1 kHz over one period.
fn record(model: &Model, traj: &FourierTrajectory) -> (f64, Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let dt = 1e-3;
    let n = (traj.period() / dt).round() as usize;
    let mut data = Data::new(model);
    let (mut q, mut v, mut a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    let mut qs: Vec<Vec<f64>> = (0..6).map(|_| Vec::with_capacity(n)).collect();
    let mut taus: Vec<Vec<f64>> = (0..6).map(|_| Vec::with_capacity(n)).collect();
    for k in 0..n {
        traj.sample_into(k as f64 * dt, &mut q, &mut v, &mut a);
        let tau = rnea(model, &mut data, &q, &v, &a).unwrap();
        for j in 0..6 {
            qs[j].push(q[j]);
            taus[j].push(tau[j]);
        }
    }
    (dt, qs, taus)
}

#[test]
fn weighted_least_squares_on_measured_data_predict_the_torques_of_another_trajectory() {
    let model = puma();
    let base =
        BaseParameters::new(&model, FrictionTerms::default(), BaseOptions::default()).unwrap();
    let standard = StandardParameters::new(&model, FrictionTerms::default());
    let truth = base
        .base_of(&standard.values(&model, &[], &[]).unwrap())
        .unwrap();
    let sigma = vec![0.5, 1.0, 0.3, 0.05, 0.05, 0.02];
    let measurement = MeasurementModel {
        torque_sigma: sigma.clone(),
        encoder_resolution: Some(2.0 * std::f64::consts::PI / 2f64.powi(18)),
        cutoff_hz: 20.0,
        margin: 200,
        seed: 3,
    };
    let (dt, q, tau) = record(&model, &trajectory(0.0));
    let m = measurement.measure(dt, &q, &tau).unwrap();
    let mut data = Data::new(&model);
    let mut y = DMatrix::zeros(6, standard.len());
    let mut yb = DMatrix::zeros(6, base.count());
    let mut reg = RegressionData::new(base.descriptions(), 6);
    for k in m.valid.clone() {
        let col = |s: &[Vec<f64>]| -> Vec<f64> { (0..6).map(|j| s[j][k]).collect() };
        let (qk, vk, ak, tk) = (col(&m.q), col(&m.v), col(&m.a), col(&m.tau));
        standard
            .regressor(&model, &mut data, (&qk, &vk, &ak), &mut y)
            .unwrap();
        base.select(&y, &mut yb).unwrap();
        reg.push(&yb, &tk).unwrap();
    }
    let ols = reg.ordinary().unwrap();
    let wls = reg.weighted(None).unwrap();
    // Validation: torque prediction on a different trajectory against the true torques.
    let (_, qv, tauv) = record(&model, &trajectory(1.0));
    let mv = MeasurementModel {
        torque_sigma: vec![0.0; 6],
        encoder_resolution: None,
        ..measurement.clone()
    }
    .measure(dt, &qv, &tauv)
    .unwrap();
    let mut rms = [[0.0f64; 6]; 2];
    let mut count = 0.0;
    for k in mv.valid.clone() {
        let col = |s: &[Vec<f64>]| -> Vec<f64> { (0..6).map(|j| s[j][k]).collect() };
        standard
            .regressor(
                &model,
                &mut data,
                (&col(&mv.q), &col(&mv.v), &col(&mv.a)),
                &mut y,
            )
            .unwrap();
        base.select(&y, &mut yb).unwrap();
        for (e, est) in [&ols, &wls].iter().enumerate() {
            let pred: DVector<f64> = &yb * &est.values;
            for j in 0..6 {
                rms[e][j] += (pred[j] - tauv[j][k]).powi(2);
            }
        }
        count += 1.0;
    }
    let rms = rms.map(|r| r.map(|x| (x / count).sqrt()));
    let err = |v: &DVector<f64>| (v - &truth).norm() / truth.norm();
    println!(
        "cond {:.1}; relative parameter error OLS {:.3e}, WLS {:.3e}; σ̂ {:?}",
        wls.condition_number,
        err(&ols.values),
        err(&wls.values),
        wls.sigma
    );
    println!(
        "validation torque RMS (N·m): OLS {:?}\n                             WLS {:?}",
        rms[0], rms[1]
    );
    // (measured: cond 1.2e4 for these hand-picked coefficients; relative base-parameter error
    // OLS 0.11, WLS 0.040; the estimated σ is the noise left after the 20 Hz filter, about a
    // fifth of the raw σ; validation RMS WLS 0.0006–0.022 N·m, OLS 0.006–0.040 N·m.)
    // The prediction error stays below the raw torque noise of each joint, WLS below OLS.
    for j in 0..6 {
        assert!(
            rms[1][j] < sigma[j],
            "joint {j}: {} vs σ {}",
            rms[1][j],
            sigma[j]
        );
    }
}
