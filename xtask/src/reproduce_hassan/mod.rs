//! `cargo xtask reproduce hassan`: docs/theory/hassan.md end to end — hybrid motion/force
//! computed torque of the two-link arm on a circle (Hassan, Wali & Abdalla), before and after
//! identification.
//!
//! Three closed-loop runs of the TRUE arm (0.5 kg tool at the tip: a = 5.5, b = 1.28, c = 1.6)
//! under the controller of H2.29–H2.34 with K_P = K_D = 10, K_I = 2, K_λ = 0.2, θ₁d(t) =
//! 0.9 cos(1.26 t) − 1 rad, λ_d = 20 (normal force 2 r λ_d = 24 N), 20 s:
//! 1. `nominal`: the controller's model has the paper's â = 5, b̂ = 0.96, ĉ = 1.2;
//! 2. `true`: the controller knows the true parameters;
//! 3. `identified`: least squares on the regressor of the closed-form dynamics
//!    (`Y(θ, θ̇, θ̈) [a, b, c]ᵀ = τ + Jᵀλ`, θ̈ by central differences of the logged velocities)
//!    from the closed-loop data of run 1.
//!
//! Writes under `--out DIR` (default `target/reproduce/hassan/`): `nominal.csv`, `true.csv`,
//! `identified.csv` (every logged signal), the SVG figures ([`plots`]), `report.md`
//! ([`report`]) and `summary.json` with exactly the keys of docs/reproductions/hassan.md.
//!
//! Options: `--out DIR`, `--duration S` (default 20), `--log-rate HZ` (default 200),
//! `--sampled HZ` (zero-order-hold controller at that rate instead of the continuous one).
//!
//! # Errors
//! Bad options, a model that fails to load, a failed simulation or identification, unwritable
//! output: the message.

pub mod anfis;
pub mod plots;
pub mod report;

use std::path::{Path, PathBuf};

use crate::scenarios::hassan::{
    identify, model_with_parameters, parameters_of, planar2, regressor, AccelerationSource,
    ArmParameters, HassanScenario, L1, L2, RADIUS, TOOL_MASS,
};
use tether_control::{Sampling, SimulationLog, SimulationOptions};
use tether_rbd::{joint_torque_regressor, rnea, Data, Inertia, Model};

/// Default output folder (relative to the current directory).
pub const DEFAULT_OUT: &str = "target/reproduce/hassan";

/// The simulated time of Hassan, Wali & Abdalla, §4 (s).
pub const DEFAULT_DURATION: f64 = 20.0;

/// Default log rate (Hz).
pub const DEFAULT_LOG_RATE: f64 = 200.0;

/// Options of the reproduction.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Output folder.
    pub out: PathBuf,
    /// Simulated time (s).
    pub duration: f64,
    /// Log rate (Hz).
    pub log_rate_hz: f64,
    /// Controller execution (default continuous: λ used at the same instant,
    /// docs/theory/hassan.md).
    pub sampling: Sampling,
    /// The command line, for the report.
    pub command: String,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            out: PathBuf::from(DEFAULT_OUT),
            duration: DEFAULT_DURATION,
            log_rate_hz: DEFAULT_LOG_RATE,
            sampling: Sampling::Continuous,
            command: "cargo xtask reproduce hassan".to_string(),
        }
    }
}

fn positive(flag: &str, v: Option<&String>) -> Result<f64, String> {
    let v = v.ok_or(format!("{flag} needs a number"))?;
    v.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite() && *x > 0.0)
        .ok_or_else(|| format!("{flag} {v}: expected a positive number"))
}

impl Options {
    /// Parses the arguments after `cargo xtask` (the words `reproduce hassan` are skipped).
    ///
    /// # Errors
    /// Unknown options, a missing or bad value.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut o = Options {
            command: format!("cargo xtask {}", args.join(" ")),
            ..Default::default()
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "reproduce" | "hassan" => {}
                "--out" => o.out = PathBuf::from(it.next().ok_or("--out needs a folder")?),
                "--duration" => o.duration = positive("--duration", it.next())?,
                "--log-rate" => o.log_rate_hz = positive("--log-rate", it.next())?,
                "--sampled" => {
                    o.sampling = Sampling::ZeroOrderHold {
                        rate_hz: positive("--sampled", it.next())?,
                    }
                }
                other => return Err(format!("unknown option `{other}` for reproduce hassan")),
            }
        }
        Ok(o)
    }
}

/// Errors of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunMetrics {
    /// RMS of θ₁d − θ₁ over the log (rad).
    pub rms_motion: f64,
    /// RMS of λ_d − λ over the log (N/m, "λ units").
    pub rms_force: f64,
    /// Largest |θ₁d − θ₁| (rad).
    pub max_motion: f64,
    /// Largest |λ_d − λ| (N/m).
    pub max_force: f64,
    /// Largest |Φ| of the plant over the log (m²): the projection keeps it at round-off.
    pub max_constraint: f64,
}

/// What the reproduction produced.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// True parameters (with the tool).
    pub truth: ArmParameters,
    /// Identified by least squares (central-difference accelerations).
    pub identified: ArmParameters,
    /// Identified with the logged (exact) accelerations, for comparison.
    pub identified_exact_acceleration: ArmParameters,
    /// Metrics of the nominal, true and identified runs.
    pub nominal: RunMetrics,
    /// See `nominal`.
    pub exact: RunMetrics,
    /// See `nominal`.
    pub identified_run: RunMetrics,
    /// Worst |Y(θ, θ̇, θ̈)·[a, b, c] − τ_RNEA| and |Y − Y_rbd·∂π/∂(a,b,c)| over logged states.
    pub regressor_check: (f64, f64),
    /// Integrator work (steps, f evaluations) of the three runs.
    pub work: [(usize, usize); 3],
    /// Least squares from the noisy measurements of the nominal run.
    pub identified_noisy: ArmParameters,
    /// Metrics of the run with `identified_noisy`.
    pub identified_noisy_run: RunMetrics,
    /// The ANFIS identification from the same measurements.
    pub anfis: anfis::AnfisOutcome,
    /// Metrics of the run with the ANFIS parameters, or why there is none.
    pub anfis_run: Result<RunMetrics, String>,
    /// Files written.
    pub files: Vec<PathBuf>,
}

fn metrics(log: &SimulationLog) -> Result<RunMetrics, String> {
    let col = |n: &str| log.column(n).ok_or(format!("log has no column {n}"));
    let (e, f) = (col("motion_error_joint1")?, col("force_error0")?);
    let (q2,) = (col("q_joint2")?,);
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    let amax = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let phi: Vec<f64> = q2
        .iter()
        .map(|&th2| {
            let (l1, l2, r) = (L1, L2, RADIUS);
            l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * th2.cos() - r * r
        })
        .collect();
    Ok(RunMetrics {
        rms_motion: rms(&e),
        rms_force: rms(&f),
        max_motion: amax(&e),
        max_force: amax(&f),
        max_constraint: amax(&phi),
    })
}

/// The closed-form regressor against tether-rbd at the logged states of `log`: worst
/// `|Y [a, b, c]ᵀ − RNEA_truth|` and worst `|Y − Y_rbd D|` (D maps a, b, c to inertial
/// parameters: a ↦ body 1 (m, m cx, I_zz) = (1/ℓ₁², 1/ℓ₁, 1), b ↦ body 2 I_zz, c ↦ body 2
/// m cx = 1/ℓ₁).
fn regressor_check(
    base: &Model,
    truth: &ArmParameters,
    log: &SimulationLog,
) -> Result<(f64, f64), String> {
    let model = model_with_parameters(base, truth).map_err(|e| e.to_string())?;
    let (mut data, mut data_rbd) = (Data::new(&model), Data::new(base));
    let cols: Vec<Vec<f64>> = [
        "q_joint1", "q_joint2", "v_joint1", "v_joint2", "a_joint1", "a_joint2",
    ]
    .iter()
    .map(|n| log.column(n).ok_or(format!("log has no column {n}")))
    .collect::<Result<_, _>>()?;
    let (mut w1, mut w2): (f64, f64) = (0.0, 0.0);
    let stride = (log.len() / 200).max(1);
    let dirs: [&[(usize, f64)]; 3] = [
        &[(0, 1.0 / (L1 * L1)), (1, 1.0 / L1), (9, 1.0)],
        &[(19, 1.0)],
        &[(11, 1.0 / L1)],
    ];
    for k in (0..log.len()).step_by(stride) {
        let (q, v, a) = (
            [cols[0][k], cols[1][k]],
            [cols[2][k], cols[3][k]],
            [cols[4][k], cols[5][k]],
        );
        let y = regressor(&q, &v, &a);
        let tau = rnea(&model, &mut data, &q, &v, &a).map_err(|e| e.to_string())?;
        let yp = y * nalgebra::Vector3::from(truth.to_array());
        w1 = w1.max((yp[0] - tau[0]).abs()).max((yp[1] - tau[1]).abs());
        let yr =
            joint_torque_regressor(base, &mut data_rbd, &q, &v, &a).map_err(|e| e.to_string())?;
        for (col, dir) in dirs.iter().enumerate() {
            for row in 0..2 {
                let r: f64 = dir.iter().map(|(i, w)| yr[(row, *i)] * w).sum();
                w2 = w2.max((r - y[(row, col)]).abs());
            }
        }
    }
    Ok((w1, w2))
}

use crate::write_output as write;

fn write_csv(
    out: &Path,
    name: &str,
    log: &SimulationLog,
    files: &mut Vec<PathBuf>,
) -> Result<(), String> {
    let mut buf = Vec::new();
    log.write_csv(&mut buf).map_err(|e| e.to_string())?;
    write(out, name, &String::from_utf8_lossy(&buf), files)
}

/// Runs the reproduction and writes its files.
///
/// # Errors
/// See the module documentation.
pub fn reproduce(options: &Options) -> Result<Outcome, String> {
    std::fs::create_dir_all(&options.out)
        .map_err(|e| format!("creating {}: {e}", options.out.display()))?;
    let base = planar2()?;
    let sim = SimulationOptions {
        t_end: options.duration,
        sampling: options.sampling,
        log_rate_hz: options.log_rate_hz,
        ..Default::default()
    };
    // The truth: the tool added to the URDF's link 2, checked against the closed forms.
    let tool_model = base.with_modified_inertias(|b, i| {
        if b.0 == 2 {
            i.combined(&Inertia::new(
                TOOL_MASS,
                nalgebra::Vector3::new(L2, 0.0, 0.0),
                nalgebra::Matrix3::zeros(),
            ))
        } else {
            *i
        }
    });
    let truth = parameters_of(&tool_model);
    let expected = ArmParameters::NOMINAL.with_tool(TOOL_MASS);
    if (0..3).any(|i| (truth.to_array()[i] - expected.to_array()[i]).abs() > 1e-12) {
        return Err(format!(
            "tool model gives {truth:?}, closed forms {expected:?}"
        ));
    }
    let run = |estimate: ArmParameters| -> Result<(SimulationLog, (usize, usize)), String> {
        let scenario = HassanScenario {
            truth,
            estimate,
            ..Default::default()
        };
        let mut cl = scenario
            .closed_loop(&base, sim.clone())
            .map_err(|e| e.to_string())?;
        let log = cl
            .run(&scenario.q0, &scenario.v0)
            .map_err(|f| format!("{estimate:?}: {}", f.error))?;
        Ok((log, (cl.stats().steps, cl.stats().f_evals)))
    };
    let (nominal_log, w0) = run(ArmParameters::NOMINAL)?;
    let identified =
        identify(&nominal_log, AccelerationSource::CentralDifference).map_err(|e| e.to_string())?;
    let identified_exact_acceleration =
        identify(&nominal_log, AccelerationSource::Logged).map_err(|e| e.to_string())?;
    let (true_log, w1) = run(truth)?;
    let (identified_log, w2) = run(identified)?;
    // Least squares and ANFIS side by side on noisy measurements of the nominal run.
    let measured = anfis::measured(&nominal_log, 7)?;
    let identified_noisy =
        identify(&measured, AccelerationSource::CentralDifference).map_err(|e| e.to_string())?;
    let (noisy_log, _) = run(identified_noisy)?;
    let anfis_outcome = anfis::identify(&base, &sim, &measured)?;
    let anfis_log = run(anfis_outcome.identified);
    let regressor_check = regressor_check(&base, &truth, &nominal_log)?;

    let mut files = Vec::new();
    let out = &options.out;
    write_csv(out, "nominal.csv", &nominal_log, &mut files)?;
    write_csv(out, "true.csv", &true_log, &mut files)?;
    write_csv(out, "identified.csv", &identified_log, &mut files)?;
    for (name, svg) in plots::figures(&nominal_log, &true_log, &identified_log)? {
        write(out, &name, &svg, &mut files)?;
    }
    let anfis_ok = anfis_log.as_ref().ok().map(|(l, _)| l);
    for (name, svg) in plots::identification_figures(&nominal_log, &noisy_log, anfis_ok)? {
        write(out, &name, &svg, &mut files)?;
    }
    write_csv(
        out,
        "identified_least_squares_noisy.csv",
        &noisy_log,
        &mut files,
    )?;
    if let Some(log) = anfis_ok {
        write_csv(out, "identified_anfis.csv", log, &mut files)?;
    }
    let outcome = Outcome {
        truth,
        identified,
        identified_exact_acceleration,
        nominal: metrics(&nominal_log)?,
        exact: metrics(&true_log)?,
        identified_run: metrics(&identified_log)?,
        regressor_check,
        work: [w0, w1, w2],
        identified_noisy,
        identified_noisy_run: metrics(&noisy_log)?,
        anfis: anfis_outcome,
        anfis_run: match &anfis_log {
            Ok((log, _)) => metrics(log),
            Err(e) => Err(e.clone()),
        },
        files: Vec::new(),
    };
    let anfis_rms = |f: fn(&RunMetrics) -> f64| outcome.anfis_run.as_ref().map(f).ok();
    let summary = serde_json::json!({
        "rms_motion_error": {
            "nominal": outcome.nominal.rms_motion,
            "true": outcome.exact.rms_motion,
            "identified": outcome.identified_run.rms_motion,
            "least_squares_noisy": outcome.identified_noisy_run.rms_motion,
            "anfis": anfis_rms(|m| m.rms_motion),
        },
        "rms_force_error": {
            "nominal": outcome.nominal.rms_force,
            "true": outcome.exact.rms_force,
            "identified": outcome.identified_run.rms_force,
            "least_squares_noisy": outcome.identified_noisy_run.rms_force,
            "anfis": anfis_rms(|m| m.rms_force),
        },
        "true_parameters": {"a": truth.a, "b": truth.b, "c": truth.c},
        "identified_parameters": {"a": identified.a, "b": identified.b, "c": identified.c},
        "identified_parameters_least_squares_noisy": {
            "a": identified_noisy.a, "b": identified_noisy.b, "c": identified_noisy.c,
        },
        "identified_parameters_anfis": {
            "a": outcome.anfis.identified.a,
            "b": outcome.anfis.identified.b,
            "c": outcome.anfis.identified.c,
        },
    });
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    write(out, "summary.json", &json, &mut files)?;
    write(
        out,
        "report.md",
        &report::markdown(options, &outcome),
        &mut files,
    )?;
    Ok(Outcome { files, ..outcome })
}

/// Entry point of `cargo xtask reproduce hassan`.
///
/// # Errors
/// See the module documentation.
pub fn run(args: &[String]) -> Result<(), String> {
    let options = Options::parse(args)?;
    let outcome = reproduce(&options)?;
    eprintln!(
        "wrote {} files under {}; RMS motion error nominal {:.4} rad, true {:.1e}, identified {:.1e}; see {}",
        outcome.files.len(),
        options.out.display(),
        outcome.nominal.rms_motion,
        outcome.exact.rms_motion,
        outcome.identified_run.rms_motion,
        options.out.join("report.md").display()
    );
    Ok(())
}
