//! The identification experiment: the settings ([`Settings`]), the exciting trajectories
//! (Swevers et al. 1997, eq. (5), optimised by `tether_estimation::optimise_excitation`), the
//! closed loop on the PUMA 560 with joint friction, the measurement model, the three
//! estimators and their validation on another trajectory.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Isometry3};
use tether_control::{
    ClosedLoop, CompliantPlant, JointComputedTorque, JointReference, Sampling, SimulationLog,
    SimulationOptions, SplitMix64, SpringDamperSurface,
};
use tether_estimation::{
    consistency_margin, excitation_condition, optimise_excitation, BaseOptions, BaseParameters,
    ConsistentOptions, ExcitationOptions, ExcitationResult, FourierTrajectory, FrictionTerms,
    Measured, MeasurementModel, RegressionData, StandardParameters,
};
use tether_rbd::{Data, Model};

/// Every parameter of the reproduction (docs/reproductions/identification.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Viscous friction of the plant per joint (N·m·s/rad).
    pub viscous: [f64; 6],
    /// Coulomb friction of the plant per joint (N·m).
    pub coulomb: [f64; 6],
    /// Torque noise σ per joint (N·m).
    pub noise_sigma: [f64; 6],
    /// Encoder bits per revolution.
    pub encoder_bits: i32,
    /// Cut-off of the zero-phase Butterworth filter (Hz).
    pub cutoff_hz: f64,
    /// Samples left out at each end of a record.
    pub margin_samples: usize,
    /// Controller and logging rate (Hz).
    pub rate_hz: f64,
    /// Coulomb friction of the plant is `f_c sat(q̇ / v_s)` with this v_s (rad/s; module
    /// [`plant`]).
    pub coulomb_band: f64,
    /// Computed-torque gains.
    pub kp: [f64; 6],
    /// Computed-torque gains.
    pub kd: [f64; 6],
    /// Base frequency of the Fourier trajectories (Hz).
    pub base_hz: f64,
    /// Harmonics per joint.
    pub harmonics: usize,
    /// Position limits: the URDF's, this far inside (rad).
    pub position_margin: f64,
    /// |q̇| bound (rad/s).
    pub velocity_limit: f64,
    /// |τ| bound of the rigid-body torques (N·m).
    pub torque_limits: [f64; 6],
    /// The trajectories are optimised within this fraction of the limits.
    pub limit_fraction: f64,
    /// Samples per period of the excitation criterion.
    pub excitation_samples: usize,
    /// Evolution-strategy iterations for the identification trajectory.
    pub iterations: usize,
    /// Evolution-strategy iterations for the validation trajectory.
    pub validation_iterations: usize,
    /// Per-body factors of the prior are drawn uniformly in `1 ± prior_spread`.
    pub prior_spread: f64,
    /// λ of the consistent estimator.
    pub regularization: f64,
    /// ε of the consistent estimator (kg·m²).
    pub consistency_margin: f64,
    /// Levenberg–Marquardt iterations at most.
    pub consistent_iterations: usize,
    /// Samples of the timed regression.
    pub timing_samples: usize,
    /// Repeats of the timed regression (the median is reported).
    pub timing_repeats: usize,
}

impl Settings {
    /// The full run (`quick == false`) or the shortened one of `--quick` (fewer optimiser
    /// iterations and timing repeats; the same trajectory length, plant and estimators).
    pub fn new(quick: bool) -> Self {
        Self {
            viscous: [1.0, 1.5, 0.4, 0.004, 0.002, 0.0002],
            coulomb: [1.5, 2.0, 0.6, 0.006, 0.003, 0.0003],
            noise_sigma: [0.5, 1.0, 0.3, 0.05, 0.05, 0.02],
            encoder_bits: 18,
            cutoff_hz: 20.0,
            margin_samples: 200,
            rate_hz: 1000.0,
            coulomb_band: 1e-3,
            kp: [400.0; 6],
            kd: [40.0; 6],
            base_hz: 0.1,
            harmonics: 5,
            position_margin: 0.1,
            velocity_limit: 1.5,
            torque_limits: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3],
            limit_fraction: 0.95,
            excitation_samples: 100,
            iterations: if quick { 300 } else { 2000 },
            validation_iterations: if quick { 100 } else { 500 },
            prior_spread: 0.3,
            regularization: 1e-6,
            consistency_margin: 1e-6,
            consistent_iterations: 200,
            timing_samples: 10_000,
            timing_repeats: if quick { 3 } else { 11 },
        }
    }

    /// The encoder resolution (rad per count).
    pub fn encoder_resolution(&self) -> f64 {
        std::f64::consts::TAU / 2f64.powi(self.encoder_bits)
    }
}

/// Seeds: optimiser (identification, validation), noise (identification, validation), prior.
pub const SEEDS: [u64; 5] = [1, 2, 3, 4, 5];

/// Offsets of the start trajectories (identification, validation), rad.
pub const START_OFFSETS: [[f64; 6]; 2] = [
    [0.0, 1.2, -1.2, 0.5, 0.0, 0.0],
    [0.4, 0.9, -0.8, -0.4, 0.3, 0.5],
];

/// The model file.
pub fn model_path() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/puma560.urdf")
}

/// A Fourier series as the controller's reference.
#[derive(Debug, Clone)]
struct Reference(FourierTrajectory);

impl JointReference for Reference {
    fn joint(&self, t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self.0.sample_into(t, q, v, a);
    }
}

/// The plant: `CompliantPlant` (surface 10 m below the base, never touched) with viscous joint
/// friction and the Coulomb term `f_c sat(q̇ / v_s)` (`with_coulomb_band`: the pure sign makes
/// Dormand–Prince stall while a joint sticks at a velocity reversal).
///
/// # Errors
/// The plant's errors.
pub fn plant(model: &Arc<Model>, s: &Settings) -> Result<CompliantPlant, String> {
    let far = SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, -10.0),
        stiffness: 1e4,
        damping: 10.0,
    };
    CompliantPlant::new(Arc::clone(model), "tool", far)
        .and_then(|p| p.with_joint_friction(&s.viscous, &s.coulomb))
        .and_then(|p| p.with_coulomb_band(s.coulomb_band))
        .map_err(err)
}

/// One closed-loop run and its measurement.
#[derive(Debug, Clone)]
pub struct Run {
    /// The optimised trajectory and its optimiser statistics.
    pub excitation: ExcitationResult,
    /// The simulation log (1 kHz).
    pub log: SimulationLog,
    /// The measured record.
    pub measured: Measured,
    /// Wall time of the closed-loop simulation (s).
    pub simulation_s: f64,
    /// Wall time of the trajectory optimisation (s).
    pub optimisation_s: f64,
    /// RMS tracking error per joint (rad).
    pub tracking_rms: Vec<f64>,
    /// Largest |applied torque| per joint (N·m).
    pub max_torque: Vec<f64>,
}

/// One estimator's result in base parameters.
#[derive(Debug, Clone)]
pub struct EstimatorResult {
    /// β̂.
    pub estimated: DVector<f64>,
    /// Standard deviation of β̂ (for the consistent estimator: the WLS one).
    pub std: DVector<f64>,
    /// RMS of the predicted minus measured torques of the validation run, per joint.
    pub validation_rms: Vec<f64>,
    /// Smallest pseudo-inertia eigenvalue per body of the standard parameters (OLS/WLS: lifted
    /// nearest the prior).
    pub body_margins: Vec<f64>,
    /// Predicted torques on the validation record, per joint, per valid sample.
    pub prediction: Vec<Vec<f64>>,
}

impl EstimatorResult {
    /// Every body's pseudo-inertia positive definite.
    pub fn physically_consistent(&self) -> bool {
        self.body_margins.iter().all(|&m| m > 0.0)
    }
}

/// The timed regression: building the stacked base regressor of
/// [`Settings::timing_samples`] samples and solving WLS.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// Medians (ms) of: building, WLS with σ given (one solve), their sum.
    pub build_ms: f64,
    /// See [`Self::build_ms`].
    pub solve_ms: f64,
    /// See [`Self::build_ms`].
    pub total_ms: f64,
    /// Median (ms) of WLS with σ estimated (OLS and three reweighting passes, then the final
    /// solve), for comparison.
    pub solve_estimated_sigma_ms: f64,
    /// Repeats.
    pub repeats: usize,
    /// Samples (rows = 6 × samples).
    pub samples: usize,
}

/// Everything the experiment produced.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// Settings used.
    pub settings: Settings,
    /// Base parameters (with viscous and Coulomb friction).
    pub base: BaseParameters,
    /// Their descriptions.
    pub descriptions: Vec<String>,
    /// True standard parameters of the plant.
    pub true_standard: DVector<f64>,
    /// True base parameters.
    pub true_base: DVector<f64>,
    /// Smallest pseudo-inertia eigenvalue per body of the true parameters.
    pub true_margins: Vec<f64>,
    /// The prior of the consistent estimator (standard parameters).
    pub prior: DVector<f64>,
    /// The per-body factors of the prior.
    pub prior_factors: Vec<f64>,
    /// Identification run.
    pub identification: Run,
    /// Validation run.
    pub validation: Run,
    /// Samples stacked for identification and validation.
    pub samples: (usize, usize),
    /// Condition number of the stacked measured base regressor (identification).
    pub condition_number: f64,
    /// σ̂ per joint of WLS (residuals of the filtered torques).
    pub wls_sigma: Vec<f64>,
    /// OLS, WLS, consistent.
    pub estimators: [EstimatorResult; 3],
    /// Levenberg–Marquardt iterations of the consistent estimator.
    pub consistent_iterations: usize,
    /// Wall time of the consistent estimator (s).
    pub consistent_s: f64,
    /// The timed regression.
    pub timing: Timing,
}

/// Keys of the estimators, in the order of [`Experiment::estimators`].
pub const ESTIMATORS: [&str; 3] = ["ols", "wls", "physically_consistent"];

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The optimiser's options from the settings.
pub fn excitation_options(
    model: &Model,
    s: &Settings,
    fraction: f64,
    seed: u64,
) -> Result<ExcitationOptions, String> {
    let mut o = ExcitationOptions::from_model(model, s.position_margin).map_err(err)?;
    let (lo, hi) = o.position_limits.clone();
    let scale = |x: &f64, m: f64| m + fraction * (x - m);
    let mid: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
    o.position_limits = (
        lo.iter().zip(&mid).map(|(l, &m)| scale(l, m)).collect(),
        hi.iter().zip(&mid).map(|(h, &m)| scale(h, m)).collect(),
    );
    o.velocity_limits = vec![s.velocity_limit * fraction; 6];
    o.torque_limits = s.torque_limits.iter().map(|t| t * fraction).collect();
    o.samples = s.excitation_samples;
    o.iterations = 0;
    o.seed = seed;
    Ok(o)
}

/// The start of the optimiser: small coefficients about `offset`, a pattern per `which`.
pub fn start_trajectory(s: &Settings, which: usize) -> FourierTrajectory {
    let pattern = |j: usize, l: usize, c: bool| -> f64 {
        let k = if c {
            (j * l + which) % 2
        } else {
            (j + l + which) % 3
        };
        0.02 * (1.0 + k as f64)
    };
    FourierTrajectory {
        pulsation: std::f64::consts::TAU * s.base_hz,
        offset: START_OFFSETS[which].to_vec(),
        sine: (0..6)
            .map(|j| (0..s.harmonics).map(|l| pattern(j, l, false)).collect())
            .collect(),
        cosine: (0..6)
            .map(|j| (0..s.harmonics).map(|l| pattern(j, l, true)).collect())
            .collect(),
    }
}

fn simulate(
    model: &Arc<Model>,
    s: &Settings,
    excitation: ExcitationResult,
    optimisation_s: f64,
    noise_seed: u64,
) -> Result<Run, String> {
    let traj = excitation.trajectory.clone();
    let plant = plant(model, s)?;
    let controller =
        JointComputedTorque::new(Arc::clone(model), &s.kp, &s.kd, Reference(traj.clone()))
            .map_err(err)?;
    let options = SimulationOptions {
        t_end: traj.period(),
        sampling: Sampling::ZeroOrderHold { rate_hz: s.rate_hz },
        log_rate_hz: s.rate_hz,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(plant, controller, options).map_err(err)?;
    let (mut q0, mut v0, mut a0) = (vec![0.0; 6], vec![0.0; 6], vec![0.0; 6]);
    traj.sample_into(0.0, &mut q0, &mut v0, &mut a0);
    let started = std::time::Instant::now();
    let log = sim
        .run(&q0, &v0)
        .map_err(|f| format!("closed-loop simulation: {}", f.error))?;
    let simulation_s = started.elapsed().as_secs_f64();
    let joints: Vec<String> = model.joint_names().iter().map(|j| j.to_string()).collect();
    let col = |name: String| log.column(&name).ok_or(format!("log has no column {name}"));
    let q: Vec<Vec<f64>> = joints
        .iter()
        .map(|j| col(format!("q_{j}")))
        .collect::<Result<_, _>>()?;
    let tau: Vec<Vec<f64>> = joints
        .iter()
        .map(|j| col(format!("tau_{j}")))
        .collect::<Result<_, _>>()?;
    let mut tracking_rms = Vec::new();
    for j in &joints {
        let e = col(format!("joint_error_{j}"))?;
        tracking_rms.push((e.iter().map(|x| x * x).sum::<f64>() / e.len().max(1) as f64).sqrt());
    }
    let max_torque = tau
        .iter()
        .map(|t| t.iter().fold(0.0f64, |m, x| m.max(x.abs())))
        .collect();
    let measurement = MeasurementModel {
        torque_sigma: s.noise_sigma.to_vec(),
        encoder_resolution: Some(s.encoder_resolution()),
        cutoff_hz: s.cutoff_hz,
        margin: s.margin_samples,
        seed: noise_seed,
    };
    let measured = measurement
        .measure(1.0 / s.rate_hz, &q, &tau)
        .map_err(err)?;
    Ok(Run {
        excitation,
        log,
        measured,
        simulation_s,
        optimisation_s,
        tracking_rms,
        max_torque,
    })
}

fn optimised_run(
    model: &Arc<Model>,
    base: &BaseParameters,
    s: &Settings,
    which: usize,
) -> Result<Run, String> {
    let (iterations, seed) = if which == 0 {
        (s.iterations, SEEDS[0])
    } else {
        (s.validation_iterations, SEEDS[1])
    };
    let options = ExcitationOptions {
        iterations,
        ..excitation_options(model, s, s.limit_fraction, seed)?
    };
    let started = std::time::Instant::now();
    let excitation = optimise_excitation(model, base, &start_trajectory(s, which), &options)
        .map_err(|e| format!("trajectory optimisation: {e}"))?;
    let optimisation_s = started.elapsed().as_secs_f64();
    // The full limits on a 10× finer grid.
    let fine = ExcitationOptions {
        samples: 10 * s.excitation_samples,
        ..excitation_options(model, s, 1.0, seed)?
    };
    if excitation_condition(model, base, &excitation.trajectory, &fine)
        .map_err(err)?
        .is_none()
    {
        return Err("the optimised trajectory violates a limit between its samples".into());
    }
    simulate(model, s, excitation, optimisation_s, SEEDS[2 + which])
}

/// Pushes the valid samples of `m` (base regressor into `base_data`, standard into
/// `standard_data` if given).
fn stack(
    model: &Model,
    base: &BaseParameters,
    m: &Measured,
    mut standard_data: Option<&mut RegressionData>,
    base_data: &mut RegressionData,
) -> Result<(), String> {
    let layout = base.standard();
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(6, layout.len());
    let mut yb = DMatrix::zeros(6, base.count());
    let (mut q, mut v, mut a, mut t) = ([0.0; 6], [0.0; 6], [0.0; 6], [0.0; 6]);
    for k in m.valid.clone() {
        for j in 0..6 {
            (q[j], v[j], a[j], t[j]) = (m.q[j][k], m.v[j][k], m.a[j][k], m.tau[j][k]);
        }
        layout
            .regressor(model, &mut data, (&q, &v, &a), &mut y)
            .map_err(err)?;
        base.select(&y, &mut yb).map_err(err)?;
        base_data.push(&yb, &t).map_err(err)?;
        if let Some(sd) = standard_data.as_deref_mut() {
            sd.push(&y, &t).map_err(err)?;
        }
    }
    Ok(())
}

/// Predicted torques `Y_β β` on the valid samples of `m`, per joint.
fn predict(
    model: &Model,
    base: &BaseParameters,
    m: &Measured,
    betas: &[&DVector<f64>],
) -> Result<Vec<Vec<Vec<f64>>>, String> {
    let layout = base.standard();
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(6, layout.len());
    let mut yb = DMatrix::zeros(6, base.count());
    let mut out = vec![vec![Vec::new(); 6]; betas.len()];
    let (mut q, mut v, mut a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    for k in m.valid.clone() {
        for j in 0..6 {
            (q[j], v[j], a[j]) = (m.q[j][k], m.v[j][k], m.a[j][k]);
        }
        layout
            .regressor(model, &mut data, (&q, &v, &a), &mut y)
            .map_err(err)?;
        base.select(&y, &mut yb).map_err(err)?;
        for (e, beta) in betas.iter().enumerate() {
            let p = &yb * *beta;
            for j in 0..6 {
                out[e][j].push(p[j]);
            }
        }
    }
    Ok(out)
}

fn body_margins(pi: &DVector<f64>, bodies: usize) -> Vec<f64> {
    (0..bodies)
        .map(|b| consistency_margin(&pi.as_slice()[10 * b..10 * b + 10]))
        .collect()
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    let n = x.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        x[n / 2]
    } else {
        0.5 * (x[n / 2 - 1] + x[n / 2])
    }
}

/// Times building the stacked base regressor of `s.timing_samples` samples (the measured
/// identification samples, cycled) and solving WLS; medians over `s.timing_repeats`.
fn time_regression(
    model: &Model,
    base: &BaseParameters,
    m: &Measured,
    sigma: &[f64],
    s: &Settings,
) -> Result<Timing, String> {
    use std::hint::black_box;
    use std::time::Instant;
    let layout = base.standard();
    let valid: Vec<usize> = m.valid.clone().collect();
    if valid.is_empty() {
        return Err("no valid samples to time".into());
    }
    let (mut build, mut solve, mut total, mut solve_est) = (vec![], vec![], vec![], vec![]);
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(6, layout.len());
    let mut yb = DMatrix::zeros(6, base.count());
    let (mut q, mut v, mut a, mut t) = ([0.0; 6], [0.0; 6], [0.0; 6], [0.0; 6]);
    for _ in 0..s.timing_repeats.max(1) {
        let t0 = Instant::now();
        let mut reg = RegressionData::new(base.names(), 6);
        for n in 0..s.timing_samples {
            let k = valid[n % valid.len()];
            for j in 0..6 {
                (q[j], v[j], a[j], t[j]) = (m.q[j][k], m.v[j][k], m.a[j][k], m.tau[j][k]);
            }
            layout
                .regressor(model, &mut data, (&q, &v, &a), &mut y)
                .map_err(err)?;
            base.select(&y, &mut yb).map_err(err)?;
            reg.push(&yb, &t).map_err(err)?;
        }
        let t1 = Instant::now();
        black_box(reg.weighted(Some(sigma)).map_err(err)?);
        let t2 = Instant::now();
        black_box(reg.weighted(None).map_err(err)?);
        let t3 = Instant::now();
        build.push((t1 - t0).as_secs_f64() * 1e3);
        solve.push((t2 - t1).as_secs_f64() * 1e3);
        total.push((t2 - t0).as_secs_f64() * 1e3);
        solve_est.push((t3 - t2).as_secs_f64() * 1e3);
    }
    Ok(Timing {
        build_ms: median(build),
        solve_ms: median(solve),
        total_ms: median(total),
        solve_estimated_sigma_ms: median(solve_est),
        repeats: s.timing_repeats.max(1),
        samples: s.timing_samples,
    })
}

/// Runs the experiment.
///
/// # Errors
/// A model that fails to load, an optimisation, simulation, measurement or estimation error:
/// the message.
pub fn run(s: &Settings) -> Result<Experiment, String> {
    let path = model_path();
    let model = Arc::new(
        Model::from_urdf_file(&path).map_err(|e| format!("loading {}: {e}", path.display()))?,
    );
    if model.nv() != 6 || model.nbodies() != 6 {
        return Err(format!(
            "{}: expected 6 joints and 6 bodies, found {} and {}",
            path.display(),
            model.nv(),
            model.nbodies()
        ));
    }
    let friction = FrictionTerms {
        viscous: true,
        coulomb: true,
    };
    let base = BaseParameters::new(&model, friction, BaseOptions::default()).map_err(err)?;
    let layout: &StandardParameters = base.standard();
    let true_standard = layout.values(&model, &s.viscous, &s.coulomb).map_err(err)?;
    let true_base = base.base_of(&true_standard).map_err(err)?;
    let bodies = layout.nbodies();
    let true_margins = body_margins(&true_standard, bodies);
    // Prior: each body's ten parameters and each joint's two friction coefficients scaled by
    // a factor drawn in 1 ± spread.
    let mut rng = SplitMix64(SEEDS[4]);
    let mut prior = true_standard.clone();
    let mut prior_factors = Vec::new();
    for b in 0..bodies {
        let f = 1.0 + s.prior_spread * (2.0 * rng.uniform() - 1.0);
        prior_factors.push(f);
        for k in 0..10 {
            prior[10 * b + k] *= f;
        }
    }
    for j in 0..6 {
        let f = 1.0 + s.prior_spread * (2.0 * rng.uniform() - 1.0);
        prior_factors.push(f);
        prior[10 * bodies + j] *= f;
        prior[10 * bodies + 6 + j] *= f;
    }

    let identification = optimised_run(&model, &base, s, 0)?;
    let validation = optimised_run(&model, &base, s, 1)?;

    let mut standard_data = RegressionData::new(layout.names().to_vec(), 6);
    let mut base_data = RegressionData::new(base.names(), 6);
    stack(
        &model,
        &base,
        &identification.measured,
        Some(&mut standard_data),
        &mut base_data,
    )?;
    let mut validation_data = RegressionData::new(base.names(), 6);
    stack(
        &model,
        &base,
        &validation.measured,
        None,
        &mut validation_data,
    )?;

    let ols = base_data.ordinary().map_err(|e| format!("OLS: {e}"))?;
    let wls = base_data.weighted(None).map_err(|e| format!("WLS: {e}"))?;
    let started = std::time::Instant::now();
    let consistent = standard_data
        .physically_consistent(
            layout,
            &ConsistentOptions {
                prior: prior.clone(),
                regularization: s.regularization,
                margin: s.consistency_margin,
                sigma: Some(wls.sigma.clone()),
                iterations: s.consistent_iterations,
                tolerance: 1e-12,
            },
        )
        .map_err(|e| format!("physically consistent estimator: {e}"))?;
    let consistent_s = started.elapsed().as_secs_f64();
    let map = base.standard_to_base();
    let lift = map
        .clone()
        .pseudo_inverse(1e-12)
        .map_err(|e| format!("pseudo-inverse of the base map: {e}"))?;
    let lifted = |beta: &DVector<f64>| &prior + &lift * (beta - &map * &prior);
    let beta_c = &map * &consistent.standard;
    let predictions = predict(
        &model,
        &base,
        &validation.measured,
        &[&ols.values, &wls.values, &beta_c],
    )?;
    let rms = |beta: &DVector<f64>| validation_data.prediction_rms(beta).map_err(err);
    let [p_ols, p_wls, p_c]: [Vec<Vec<f64>>; 3] = predictions
        .try_into()
        .map_err(|_| "three predictions expected".to_string())?;
    let estimators = [
        EstimatorResult {
            validation_rms: rms(&ols.values)?,
            body_margins: body_margins(&lifted(&ols.values), bodies),
            estimated: ols.values.clone(),
            std: ols.std.clone(),
            prediction: p_ols,
        },
        EstimatorResult {
            validation_rms: rms(&wls.values)?,
            body_margins: body_margins(&lifted(&wls.values), bodies),
            estimated: wls.values.clone(),
            std: wls.std.clone(),
            prediction: p_wls,
        },
        EstimatorResult {
            validation_rms: rms(&beta_c)?,
            body_margins: consistent.min_eigenvalues.clone(),
            estimated: beta_c.clone(),
            std: wls.std.clone(),
            prediction: p_c,
        },
    ];
    let timing = time_regression(&model, &base, &identification.measured, &wls.sigma, s)?;
    Ok(Experiment {
        settings: s.clone(),
        descriptions: base.descriptions(),
        samples: (base_data.samples(), validation_data.samples()),
        condition_number: ols.condition_number,
        wls_sigma: wls.sigma.clone(),
        consistent_iterations: consistent.iterations,
        base,
        true_standard,
        true_base,
        true_margins,
        prior,
        prior_factors,
        identification,
        validation,
        estimators,
        consistent_s,
        timing,
    })
}
