//! The ANFIS identification of Hassan, Wali & Abdalla (§2.3 and §3, eqs. (2.38)–(2.42)): three
//! networks, two inputs each — the motion and the force error equations — and one output each,
//! â, b̂ and ĉ, trained on closed-loop runs of plants with varied a, b, c under the controller
//! of the nominal model.
//!
//! The error equations are zero with exact parameters (H2.41–H2.42); with others their
//! residuals along a run are
//!
//! ```text
//! r_x(t) = ë + K_D ė + K_P e,            e = θ₁d − θ₁        (ë by central differences of ė)
//! r_λ(t) = (1 + K_λ) e_λ + K_I ∫ e_λ dt,  e_λ = λ_d − λ
//! ```
//!
//! The paper feeds "the motion error equation and the force error equation" to the networks
//! without saying how a time series becomes an input. Here each residual becomes a number by
//! projection on a signal the parameter multiplies in the dynamics: for â and ĉ the constant
//! (the mean: a and c carry the gravity terms, whose mean over a period is not zero), for b̂ the
//! desired acceleration θ̈₁d (b multiplies θ̈₁ only, and θ̈₁ averages to zero over a period, so
//! the means do not see b): `⟨r, w⟩ / ⟨w, w⟩` over the run. Each network gets its pair; two
//! numbers per network still cannot in general determine the parameter, and the report shows
//! how well each does.
//!
//! Training set: the plant's (a, b, c) at the nominal values times every combination of the
//! factors [`FACTORS`] (64 runs, the tool-carrying truth among the combinations' span but not on
//! the grid), the same duration and sampling as the reproduction's runs, features from
//! measurements with the noise [`NOISE`]. Networks: 3 Gaussian functions per input (9 rules),
//! 100 epochs of the hybrid rule ([`tether_estimation::Anfis`]).

use tether_control::{SimulationLog, SimulationOptions, SplitMix64};
use tether_estimation::{Anfis, AnfisOptions, Membership};
use tether_rbd::Model;

use crate::scenarios::hassan::{theta1_desired, ArmParameters, HassanScenario, GAINS};

/// Factors of the nominal a, b, c in the training set.
pub const FACTORS: [f64; 4] = [0.9, 1.1, 1.3, 1.5];

/// Standard deviations of the measurement noise added to the logs before identification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    /// Joint positions (rad).
    pub q: f64,
    /// Joint velocities (rad/s).
    pub v: f64,
    /// Joint torques (N·m).
    pub tau: f64,
    /// Multiplier λ (N/m).
    pub lambda: f64,
}

/// The noise of the identification experiments.
pub const NOISE: Noise = Noise {
    q: 1e-5,
    v: 1e-4,
    tau: 0.01,
    lambda: 0.05,
};

/// What the ANFIS identification produced.
#[derive(Debug, Clone)]
pub struct AnfisOutcome {
    /// â, b̂, ĉ of the networks at the measured run's features.
    pub identified: ArmParameters,
    /// The measured run's features per network (a, b, c): (r_x, r_λ) projected.
    pub features: [[f64; 2]; 3],
    /// Training runs.
    pub training_runs: usize,
    /// RMS training error of each network (a, b, c).
    pub training_rms: [f64; 3],
    /// Range (min, max) of each feature over the training runs, per network.
    pub feature_range: [[(f64, f64); 2]; 3],
}

/// A copy of `log` with Gaussian noise on q, q̇, τ and λ (seeded).
pub fn noisy(log: &SimulationLog, noise: &Noise, seed: u64) -> SimulationLog {
    let mut out = log.clone();
    let mut rng = SplitMix64(seed);
    let sigma: Vec<f64> = log
        .names
        .iter()
        .map(|n| {
            if n.starts_with("q_") {
                noise.q
            } else if n.starts_with("v_") {
                noise.v
            } else if n.starts_with("tau_") {
                noise.tau
            } else if n.starts_with("lambda_") && n != "lambda_desired0" {
                noise.lambda
            } else {
                0.0
            }
        })
        .collect();
    let width = log.names.len();
    for (i, x) in out.values.iter_mut().enumerate() {
        let s = sigma[i % width];
        if s > 0.0 {
            *x += s * rng.gaussian();
        }
    }
    out
}

/// What a residual is projected on (module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Projection {
    /// The constant: the mean.
    Mean,
    /// The desired acceleration θ̈₁d.
    Acceleration,
}

/// The projections of the residuals of the two error equations over a log (module
/// documentation), from its (measured) motion and force error columns.
///
/// # Errors
/// A missing column.
pub fn features(log: &SimulationLog, projection: Projection) -> Result<[f64; 2], String> {
    let col = |n: &str| log.column(n).ok_or(format!("log has no column {n}"));
    let (e, ed) = (
        col("motion_error_joint1")?,
        col("motion_rate_error_joint1")?,
    );
    let (el, xi) = (col("force_error0")?, col("xc0")?);
    let t = &log.t;
    let n = log.len();
    if n < 3 {
        return Err("a log of fewer than 3 rows".to_string());
    }
    let weight = |k: usize| match projection {
        Projection::Mean => 1.0,
        Projection::Acceleration => theta1_desired(t[k]).2,
    };
    let (mut rx, mut rl, mut ww) = (0.0, 0.0, 0.0);
    for k in 1..n - 1 {
        let edd = (ed[k + 1] - ed[k - 1]) / (t[k + 1] - t[k - 1]);
        let w = weight(k);
        rx += w * (edd + GAINS.kd * ed[k] + GAINS.kp * e[k]);
        rl += w * ((1.0 + GAINS.k_lambda) * el[k] + GAINS.ki * xi[k]);
        ww += w * w;
    }
    Ok([rx / ww, rl / ww])
}

/// The projection each network uses: a, b, c.
pub const PROJECTIONS: [Projection; 3] =
    [Projection::Mean, Projection::Acceleration, Projection::Mean];

/// The errors of a noisy log: the reference columns are exact, the measured ones are not, so
/// the motion and force errors are recomputed from the noisy θ₁, θ̇₁ and λ.
fn with_measured_errors(
    clean: &SimulationLog,
    noisy: &SimulationLog,
) -> Result<SimulationLog, String> {
    let idx = |n: &str| {
        clean
            .column_index(n)
            .ok_or(format!("log has no column {n}"))
    };
    let (q, v, lam) = (idx("q_joint1")?, idx("v_joint1")?, idx("lambda_circle")?);
    let (e, ed, el) = (
        idx("motion_error_joint1")?,
        idx("motion_rate_error_joint1")?,
        idx("force_error0")?,
    );
    let width = clean.names.len();
    let mut out = noisy.clone();
    for k in 0..clean.len() {
        let (c, m) = (&clean.values[k * width..], &noisy.values[k * width..]);
        // e = θ₁d − θ₁: θ₁d = e + θ₁ of the clean row.
        out.values[k * width + e] = c[e] + c[q] - m[q];
        out.values[k * width + ed] = c[ed] + c[v] - m[v];
        out.values[k * width + el] = c[el] + c[lam] - m[lam];
    }
    Ok(out)
}

/// The measured log of a run: noise on the measured columns and the errors recomputed.
///
/// # Errors
/// A missing column.
pub fn measured(log: &SimulationLog, seed: u64) -> Result<SimulationLog, String> {
    with_measured_errors(log, &noisy(log, &NOISE, seed))
}

/// Trains the three networks and applies them to the measured run `measured_log`.
///
/// # Errors
/// Simulation, feature or training failures.
pub fn identify(
    base: &Model,
    sim: &SimulationOptions,
    measured_log: &SimulationLog,
) -> Result<AnfisOutcome, String> {
    let nominal = ArmParameters::NOMINAL;
    let mut inputs: [Vec<Vec<f64>>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    let mut targets: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    let mut seed = 1000;
    for &fa in &FACTORS {
        for &fb in &FACTORS {
            for &fc in &FACTORS {
                let truth = ArmParameters {
                    a: nominal.a * fa,
                    b: nominal.b * fb,
                    c: nominal.c * fc,
                };
                let scenario = HassanScenario {
                    truth,
                    ..Default::default()
                };
                let log = scenario
                    .run(base, sim.clone())
                    .map_err(|f| format!("training run {truth:?}: {}", f.error))?;
                seed += 1;
                let m = measured(&log, seed)?;
                for (input, projection) in inputs.iter_mut().zip(PROJECTIONS) {
                    input.push(features(&m, projection)?.to_vec());
                }
                for (t, v) in targets.iter_mut().zip(truth.to_array()) {
                    t.push(v);
                }
            }
        }
    }
    let options = AnfisOptions {
        memberships: 3,
        kind: Membership::Gaussian,
        epochs: 100,
        step: 0.01,
    };
    let mut identified = [0.0; 3];
    let mut training_rms = [0.0; 3];
    let mut features_measured = [[0.0; 2]; 3];
    let mut feature_range = [[(0.0, 0.0); 2]; 3];
    for p in 0..3 {
        features_measured[p] = features(measured_log, PROJECTIONS[p])?;
        let (net, training) =
            Anfis::train(&inputs[p], &targets[p], &options).map_err(|e| e.to_string())?;
        identified[p] = net
            .predict(&features_measured[p])
            .map_err(|e| e.to_string())?;
        training_rms[p] = training.rms[training.best_epoch];
        for k in 0..2 {
            feature_range[p][k] = inputs[p]
                .iter()
                .map(|x| x[k])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                });
        }
    }
    Ok(AnfisOutcome {
        identified: ArmParameters {
            a: identified[0],
            b: identified[1],
            c: identified[2],
        },
        features: features_measured,
        training_runs: inputs[0].len(),
        training_rms,
        feature_range,
    })
}
