//! The figures of the reproduction (docs/reproductions/shadpey2005.md lists what each shows
//! against the book's Figs. 4.17–4.19), drawn with the SVG writer of
//! [`crate::reproduce_tahboub1991::svg`].

use crate::reproduce_tahboub1991::svg::{figure, Panel, Series};

use super::metrics::{column, errors, lyapunov, margins, parameter_errors};
use super::runs::{joint_limits, joint_names, Run, PANDA_POSTURE_JOINT};

fn line(run: &Run, label: &str, y: &[f64]) -> Series {
    Series {
        label: label.to_string(),
        points: run.log.t.iter().copied().zip(y.iter().copied()).collect(),
        markers: false,
    }
}

fn col(run: &Run, name: &str, label: &str) -> Result<Series, String> {
    Ok(line(run, label, &column(&run.log, name)?))
}

fn constant(run: &Run, label: &str, y: f64) -> Series {
    line(run, label, &vec![y; run.log.len()])
}

fn panel(title: &str, y_label: &str, log_y: bool, series: Vec<Series>) -> Panel {
    Panel {
        title: title.to_string(),
        x_label: "t (s)".to_string(),
        y_label: y_label.to_string(),
        log_y,
        series,
        ..Default::default()
    }
}

/// Position error (norm over position axes) of `run`.
fn position_error(run: &Run, label: &str) -> Result<Series, String> {
    let e: Vec<f64> = errors(run)?.iter().map(|x| x.0).collect();
    Ok(line(run, label, &e))
}

/// Force error on force axes (samples without a force axis are skipped).
fn force_error(run: &Run, label: &str) -> Result<Series, String> {
    let e = errors(run)?;
    Ok(Series {
        label: label.to_string(),
        points: run
            .log
            .t
            .iter()
            .zip(&e)
            .filter_map(|(t, x)| x.1.map(|(f, _)| (*t, f)))
            .collect(),
        markers: false,
    })
}

/// |F| of the contact and |F_d| of the active segment.
fn forces(run: &Run, label: &str) -> Result<Vec<Series>, String> {
    let f: Vec<Vec<f64>> = ["fx", "fy", "fz"]
        .iter()
        .map(|c| column(&run.log, c))
        .collect::<Result<_, _>>()?;
    let norm: Vec<f64> = (0..run.log.len())
        .map(|k| (f[0][k].powi(2) + f[1][k].powi(2) + f[2][k].powi(2)).sqrt())
        .collect();
    let desired: Vec<f64> = errors(run)?
        .iter()
        .map(|x| x.1.map_or(0.0, |(_, fd)| fd))
        .collect();
    Ok(vec![
        line(run, &format!("|F| {label}"), &norm),
        line(run, &format!("|F_d| {label}"), &desired),
    ])
}

fn orientation_error(run: &Run, label: &str) -> Result<Series, String> {
    col(run, "ahic_pose_error_ry", label)
}

fn joints(run: &Run) -> Result<Vec<Series>, String> {
    joint_names(&run.setup.model)
        .iter()
        .map(|j| col(run, &format!("q_{j}"), j))
        .collect()
}

fn adaptive_panels(runs: &[(&Run, &str)]) -> Result<Vec<Panel>, String> {
    let mut pos = Vec::new();
    let mut force = Vec::new();
    let mut f = Vec::new();
    let mut p = Vec::new();
    let mut v = Vec::new();
    let mut masses = Vec::new();
    for (run, label) in runs {
        pos.push(position_error(run, label)?);
        force.push(force_error(run, label)?);
        f.extend(forces(run, label)?);
        p.push(line(run, label, &parameter_errors(run)?));
        let lv = lyapunov(run)?;
        v.push(line(
            run,
            label,
            &lv.iter().map(|x| x / lv[0]).collect::<Vec<_>>(),
        ));
    }
    let (run, label) = runs[runs.len() - 1];
    let (_, pa, _) = run.adaptive.ok_or("not an adaptive run")?;
    let truth = tether_control::AdaptationGains::parameters_of(&run.setup.truth, None);
    for b in 0..run.setup.model.nbodies() {
        masses.push(col(
            run,
            &format!("xc{}", pa + 10 * b),
            &format!("m̂{} {label}", b + 1),
        )?);
        masses.push(constant(run, &format!("m{} true", b + 1), truth[10 * b]));
    }
    Ok(vec![
        panel(
            "Position error |p_d − p| on the position axes",
            "m",
            true,
            pos,
        ),
        panel(
            "Force error |F_d − F| on the force axis (normal)",
            "N",
            true,
            force,
        ),
        panel("Contact force and desired force", "N", false, f),
        panel(
            "Link mass estimates m̂ᵢ and the plant's mᵢ",
            "kg",
            false,
            masses,
        ),
        panel("Parameter error |â − a|", "", false, p),
        panel("Lyapunov function V/V(0)", "", false, v),
    ])
}

/// `(file name, SVG)` of every figure; `runs` in the order of
/// [`super::runs::RUN_NAMES`], then the supplementary undamped planar run.
///
/// # Errors
/// A missing log column.
pub fn figures(runs: &[Run]) -> Result<Vec<(String, String)>, String> {
    let get = |name: &str| {
        runs.iter()
            .find(|r| r.name == name)
            .ok_or(format!("no run {name}"))
    };
    let (without, with) = (get("planar3_ahic")?, get("planar3_ahic_orientation")?);
    let undamped = get("planar3_ahic_undamped")?;
    let (adaptive, noise) = (get("planar3_adaptive")?, get("planar3_adaptive_noise")?);
    let (limits, no_limits) = (
        get("panda_ahic_joint_limits")?,
        get("panda_ahic_no_joint_limit_task")?,
    );
    let mut out = Vec::new();
    out.push((
        "fig4_17_planar3_joint_angles.svg".to_string(),
        figure(
            "Fig. 4.17: joint angles of the planar arm, AHIC without and with the orientation task",
            &[
                panel(
                    "Without the orientation task (W_e on the translation, self-motion damped)",
                    "rad",
                    false,
                    joints(without)?,
                ),
                panel("With the orientation task", "rad", false, joints(with)?),
            ],
        ),
    ));
    let mut f = forces(without, "without")?;
    f.extend(forces(with, "with")?);
    out.push((
        "fig4_17_planar3_tool.svg".to_string(),
        figure(
            "Fig. 4.17: tool of the planar arm, AHIC without and with the orientation task",
            &[
                panel(
                    "Tool orientation error (rotation about world y)",
                    "rad",
                    false,
                    vec![
                        orientation_error(without, "without")?,
                        orientation_error(with, "with")?,
                        orientation_error(undamped, "without, undamped self-motion")?,
                    ],
                ),
                panel(
                    "Position error |p_d − p| on the position axes",
                    "m",
                    true,
                    vec![
                        position_error(without, "without")?,
                        position_error(with, "with")?,
                    ],
                ),
                panel(
                    "Force error |F_d − F| on the force axis (normal)",
                    "N",
                    true,
                    vec![force_error(without, "without")?, force_error(with, "with")?],
                ),
                panel("Contact force and desired force", "N", false, f),
            ],
        ),
    ));
    out.push((
        "fig4_18_planar3_adaptive.svg".to_string(),
        figure(
            "Fig. 4.18: adaptive AHIC with tool orientation control, exact force",
            &adaptive_panels(&[(adaptive, "exact")])?,
        ),
    ));
    out.push((
        "fig4_19_planar3_adaptive_noise.svg".to_string(),
        figure(
            "Fig. 4.19: adaptive AHIC, ±15 N uniform noise on the measured force, 1 kHz",
            &adaptive_panels(&[(adaptive, "exact"), (noise, "±15 N noise")])?,
        ),
    ));
    out.push((
        "panda_joint_limits.svg".to_string(),
        figure(
            "Panda wiping: joint-limit avoidance on and off",
            &panda_panels(limits, no_limits)?,
        ),
    ));
    Ok(out)
}

fn panda_panels(limits: &Run, no_limits: &Run) -> Result<Vec<Panel>, String> {
    let model = &limits.setup.model;
    let names = joint_names(model);
    let (lower, upper) = joint_limits(model);
    let mut margin_series = Vec::new();
    for (run, label) in [(limits, "limit task"), (no_limits, "no limit task")] {
        let m = margins(run)?;
        let min: Vec<f64> = (0..run.log.len())
            .map(|k| m.iter().map(|mj| mj[k]).fold(f64::INFINITY, f64::min))
            .collect();
        margin_series.push(line(run, label, &min));
    }
    margin_series.push(constant(limits, "URDF limit", 0.0));
    // The joint that passes its limit without the task, and the posture joint.
    let passing = {
        let m = margins(no_limits)?;
        (0..m.len())
            .min_by(|&a, &b| {
                let ma = m[a].iter().copied().fold(f64::INFINITY, f64::min);
                let mb = m[b].iter().copied().fold(f64::INFINITY, f64::min);
                ma.total_cmp(&mb)
            })
            .unwrap_or(0)
    };
    let mut angle = Vec::new();
    for j in [passing, PANDA_POSTURE_JOINT] {
        for (run, label) in [(limits, "limit task"), (no_limits, "no limit task")] {
            angle.push(col(
                run,
                &format!("q_{}", names[j]),
                &format!("{} {label}", names[j]),
            )?);
        }
    }
    angle.push(constant(
        limits,
        &format!("{} lower", names[passing]),
        lower[passing],
    ));
    angle.push(constant(
        limits,
        &format!("{} upper", names[passing]),
        upper[passing],
    ));
    let mut f = forces(limits, "limit task")?;
    f.extend(forces(no_limits, "no limit task")?);
    Ok(vec![
        panel(
            "Smallest joint-limit margin min_j min(q_j − lower_j, upper_j − q_j) (URDF limits)",
            "rad",
            false,
            margin_series,
        ),
        panel(
            "Joint angles: the joint that passes its limit, the posture joint",
            "rad",
            false,
            angle,
        ),
        panel(
            "Position error |p_d − p| on the position axes",
            "m",
            true,
            vec![
                position_error(limits, "limit task")?,
                position_error(no_limits, "no limit task")?,
            ],
        ),
        panel(
            "Force error |F_d − F| on the force axis (table normal)",
            "N",
            true,
            vec![
                force_error(limits, "limit task")?,
                force_error(no_limits, "no limit task")?,
            ],
        ),
        panel("Contact force and desired force", "N", false, f),
    ])
}
