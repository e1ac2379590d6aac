//! The metrics of a run, from its log (definitions in docs/reproductions/shadpey2005.md):
//!
//! - position error at a sample: the norm of the translational pose error `p_d − p` (in {C},
//!   `ahic_pose_error_x|y|z`) over the axes the active segment controls in position;
//! - force error at a sample: the norm of `F_d − F` (`ahic_force_error_x|y|z`) over the
//!   translational axes the active segment controls in force; only samples of segments with a
//!   force axis count;
//! - joint-limit margin: `min_j min(q_j − lower_j, upper_j − q_j)` with the URDF limits;
//! - Lyapunov function `V = ½ sᵀ M_true(q) s + ½ ãᵀ Γ⁻¹ ã` (Patel & Shadpey 2005, eq. (4.3.17)),
//!   s = q̇ − q̇_r, ã = â − a with a the plant's parameters.

use nalgebra::DVector;
use tether_control::{AdaptationGains, SimulationLog};
use tether_rbd::{crba, Data, Model};

use super::runs::{joint_limits, joint_names, Run, GAMMA};

/// The metrics of one run (the `R` of `summary.json`, plus what the report shows beside).
#[derive(Debug, Clone, PartialEq)]
pub struct RunMetrics {
    /// RMS over every log sample of the position error (m).
    pub rms_position_error_m: f64,
    /// Position error at the last sample (m).
    pub final_position_error_m: f64,
    /// RMS over the samples in force-controlled segments of the force error (N).
    pub rms_force_error_n: f64,
    /// Force error at the last sample in a force-controlled segment (N).
    pub final_force_error_n: f64,
    /// |F_d| at that sample (N).
    pub desired_force_n: f64,
    /// Smallest joint-limit margin over the run (rad; negative: a limit is passed).
    pub min_joint_limit_margin_rad: f64,
    /// The joint of that margin.
    pub min_margin_joint: String,
    /// Time of that margin (s).
    pub min_margin_time: f64,
    /// Largest norm of the orientation error vector over the run (rad, all three rotations).
    pub max_orientation_error_rad: f64,
    /// Orientation error at the last sample (rad).
    pub final_orientation_error_rad: f64,
    /// Largest |q_j(t) − q_j(0)| over the run, per joint (rad).
    pub joint_excursion_rad: Vec<f64>,
    /// Largest |q̇_j| at the last sample (rad/s): whether the arm has come to rest.
    pub final_joint_speed_rad_s: f64,
    /// Largest |τ_j| / effort limit_j over the run (the plant clamps τ at 1).
    pub max_torque_ratio: f64,
    /// Adaptive runs only.
    pub adaptive: Option<AdaptiveMetrics>,
}

/// The adaptive law's figures.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveMetrics {
    /// Largest `V(t_{k+1}) − V(t_k)` between log samples, divided by V(0).
    pub lyapunov_max_increase: f64,
    /// V(0) and V at the end.
    pub lyapunov_initial: f64,
    /// See `lyapunov_initial`.
    pub lyapunov_final: f64,
    /// |â − a| at the first sample.
    pub parameter_error_initial: f64,
    /// |â − a| at the last sample.
    pub parameter_error_final: f64,
    /// Largest |s_j| over the last second of the run (rad/s).
    pub max_s_last_second: f64,
}

/// A column of the log.
///
/// # Errors
/// A missing column.
pub fn column(log: &SimulationLog, name: &str) -> Result<Vec<f64>, String> {
    log.column(name).ok_or(format!("log has no column {name}"))
}

fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The errors at one sample: the position error and, if the active segment has a force axis,
/// the force error and |F_d|.
pub type SampleErrors = (f64, Option<(f64, f64)>);

/// The errors at every sample of the log.
///
/// # Errors
/// Missing columns.
pub fn errors(run: &Run) -> Result<Vec<SampleErrors>, String> {
    let log = &run.log;
    let segments = run.setup.segments();
    let seg = column(log, "ahic_segment")?;
    let axes = ["x", "y", "z"];
    let pose: Vec<Vec<f64>> = axes
        .iter()
        .map(|a| column(log, &format!("ahic_pose_error_{a}")))
        .collect::<Result<_, _>>()?;
    let force: Vec<Vec<f64>> = axes
        .iter()
        .map(|a| column(log, &format!("ahic_force_error_{a}")))
        .collect::<Result<_, _>>()?;
    Ok((0..log.len())
        .map(|k| {
            let (flags, wrench) = segments[(seg[k].round() as usize).min(segments.len() - 1)];
            let (mut ep, mut ef, mut fd, mut any) = (0.0, 0.0, 0.0, false);
            for a in 0..3 {
                if flags[a] {
                    ef += force[a][k].powi(2);
                    fd += wrench[a].powi(2);
                    any = true;
                } else {
                    ep += pose[a][k].powi(2);
                }
            }
            (ep.sqrt(), any.then(|| (ef.sqrt(), fd.sqrt())))
        })
        .collect())
}

/// V along the log (adaptive runs).
///
/// # Errors
/// Missing columns; model errors.
pub fn lyapunov(run: &Run) -> Result<Vec<f64>, String> {
    let (qr, pa, np) = run.adaptive.ok_or("not an adaptive run")?;
    let truth: &Model = &run.setup.truth;
    let log = &run.log;
    let names = joint_names(truth);
    let nv = names.len();
    let truth_p = AdaptationGains::parameters_of(truth, None);
    if truth_p.len() != np {
        return Err(format!("{} parameters, the law adapts {np}", truth_p.len()));
    }
    let q: Vec<Vec<f64>> = names
        .iter()
        .map(|j| column(log, &format!("q_{j}")))
        .collect::<Result<_, _>>()?;
    let v: Vec<Vec<f64>> = names
        .iter()
        .map(|j| column(log, &format!("v_{j}")))
        .collect::<Result<_, _>>()?;
    let xr: Vec<Vec<f64>> = (0..nv)
        .map(|j| column(log, &format!("xc{}", qr + j)))
        .collect::<Result<_, _>>()?;
    let a: Vec<Vec<f64>> = (0..np)
        .map(|c| column(log, &format!("xc{}", pa + c)))
        .collect::<Result<_, _>>()?;
    let mut data = Data::new(truth);
    (0..log.len())
        .map(|k| {
            let qk: Vec<f64> = (0..nv).map(|j| q[j][k]).collect();
            let s = DVector::from_fn(nv, |j, _| v[j][k] - xr[j][k]);
            let m = crba(truth, &mut data, &qk)
                .map_err(|e| e.to_string())?
                .clone();
            let kinetic = 0.5 * (s.transpose() * m * &s)[(0, 0)];
            let param: f64 =
                (0..np).map(|c| (a[c][k] - truth_p[c]).powi(2)).sum::<f64>() / (2.0 * GAMMA);
            Ok(kinetic + param)
        })
        .collect()
}

/// |â − a| at every sample (adaptive runs).
///
/// # Errors
/// Missing columns.
pub fn parameter_errors(run: &Run) -> Result<Vec<f64>, String> {
    let (_, pa, np) = run.adaptive.ok_or("not an adaptive run")?;
    let truth_p = AdaptationGains::parameters_of(&run.setup.truth, None);
    let a: Vec<Vec<f64>> = (0..np)
        .map(|c| column(&run.log, &format!("xc{}", pa + c)))
        .collect::<Result<_, _>>()?;
    Ok((0..run.log.len())
        .map(|k| {
            (0..np)
                .map(|c| (a[c][k] - truth_p[c]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect())
}

/// Per joint, per sample: the joint-limit margin `min(q − lower, upper − q)` (URDF limits).
///
/// # Errors
/// Missing columns.
pub fn margins(run: &Run) -> Result<Vec<Vec<f64>>, String> {
    let model = &run.setup.model;
    let (lower, upper) = joint_limits(model);
    joint_names(model)
        .iter()
        .enumerate()
        .map(|(j, n)| {
            Ok(column(&run.log, &format!("q_{n}"))?
                .iter()
                .map(|q| (q - lower[j]).min(upper[j] - q))
                .collect())
        })
        .collect()
}

/// The metrics of `run`.
///
/// # Errors
/// Missing columns; model errors.
pub fn of(run: &Run) -> Result<RunMetrics, String> {
    let log = &run.log;
    let n = log.len();
    if n == 0 {
        return Err(format!("{}: empty log", run.name));
    }
    let e = errors(run)?;
    let position: Vec<f64> = e.iter().map(|x| x.0).collect();
    let force: Vec<(f64, f64)> = e.iter().filter_map(|x| x.1).collect();
    let (final_force, desired) = force.last().copied().unwrap_or((0.0, 0.0));
    let names = joint_names(&run.setup.model);
    let m = margins(run)?;
    let (mut min, mut joint, mut time) = (f64::INFINITY, 0, 0.0);
    for (j, mj) in m.iter().enumerate() {
        for (k, x) in mj.iter().enumerate() {
            if *x < min {
                (min, joint, time) = (*x, j, log.t[k]);
            }
        }
    }
    let rot: Vec<Vec<f64>> = ["rx", "ry", "rz"]
        .iter()
        .map(|a| column(log, &format!("ahic_pose_error_{a}")))
        .collect::<Result<_, _>>()?;
    let orientation: Vec<f64> = (0..n)
        .map(|k| (0..3).map(|a| rot[a][k].powi(2)).sum::<f64>().sqrt())
        .collect();
    let joint_excursion_rad = names
        .iter()
        .map(|j| {
            let q = column(log, &format!("q_{j}"))?;
            Ok(q.iter().fold(0.0f64, |a, x| a.max((x - q[0]).abs())))
        })
        .collect::<Result<_, String>>()?;
    let mut final_joint_speed_rad_s: f64 = 0.0;
    for j in &names {
        let v = column(log, &format!("v_{j}"))?;
        final_joint_speed_rad_s = final_joint_speed_rad_s.max(v[n - 1].abs());
    }
    let mut max_torque_ratio: f64 = 0.0;
    for (b, j) in names.iter().enumerate() {
        let limit = run
            .setup
            .model
            .joint_properties(tether_rbd::BodyId(b + 1))
            .effort_limit;
        for tau in column(log, &format!("tau_{j}"))? {
            max_torque_ratio = max_torque_ratio.max(tau.abs() / limit);
        }
    }
    let adaptive = match run.adaptive {
        None => None,
        Some(_) => {
            let v = lyapunov(run)?;
            let worst = v
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::NEG_INFINITY, f64::max);
            let p = parameter_errors(run)?;
            let t_last = log.t[n - 1] - 1.0;
            let mut max_s: f64 = 0.0;
            for j in 0..run.setup.model.nv() {
                let s = column(log, &format!("adaptive_s{j}"))?;
                for (t, x) in log.t.iter().zip(&s) {
                    if *t >= t_last {
                        max_s = max_s.max(x.abs());
                    }
                }
            }
            Some(AdaptiveMetrics {
                lyapunov_max_increase: worst / v[0],
                lyapunov_initial: v[0],
                lyapunov_final: v[n - 1],
                parameter_error_initial: p[0],
                parameter_error_final: p[n - 1],
                max_s_last_second: max_s,
            })
        }
    };
    Ok(RunMetrics {
        rms_position_error_m: rms(&position),
        final_position_error_m: position[n - 1],
        rms_force_error_n: rms(&force.iter().map(|x| x.0).collect::<Vec<_>>()),
        final_force_error_n: final_force,
        desired_force_n: desired,
        min_joint_limit_margin_rad: min,
        min_margin_joint: names[joint].clone(),
        min_margin_time: time,
        max_orientation_error_rad: orientation.iter().fold(0.0, |a: f64, x| a.max(*x)),
        final_orientation_error_rad: orientation[n - 1],
        joint_excursion_rad,
        final_joint_speed_rad_s,
        max_torque_ratio,
        adaptive,
    })
}

impl RunMetrics {
    /// The `R` object of `summary.json`.
    pub fn json(&self) -> serde_json::Value {
        let mut r = serde_json::json!({
            "rms_position_error_m": self.rms_position_error_m,
            "final_position_error_m": self.final_position_error_m,
            "rms_force_error_n": self.rms_force_error_n,
            "final_force_error_n": self.final_force_error_n,
            "desired_force_n": self.desired_force_n,
            "min_joint_limit_margin_rad": self.min_joint_limit_margin_rad,
        });
        if let Some(a) = &self.adaptive {
            r["lyapunov_max_increase"] = a.lyapunov_max_increase.into();
            r["parameter_error_initial"] = a.parameter_error_initial.into();
            r["parameter_error_final"] = a.parameter_error_final.into();
        }
        r
    }
}
