//! `report.md` of the reproduction: how every figure was obtained (command, commit, build,
//! integrator tolerance, work counts beside times), the parameters, the metrics per run, the
//! cycle times against a 1 kHz budget and the figures.

use std::fmt::Write as _;

use tether_control::{Sampling, SimulationOptions};

use super::metrics::RunMetrics;
use super::runs::{self, Run};
use super::timing::{BATCHES, CALLS, STATES};
use super::{Options, Outcome};

/// The current UTC time as `YYYY-MM-DD HH:MM:SS UTC`.
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} {:02}:{:02}:{:02} UTC",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

fn sampling(s: Sampling) -> String {
    match s {
        Sampling::Continuous => "continuous".to_string(),
        Sampling::ZeroOrderHold { rate_hz } => format!("{rate_hz} Hz zero-order hold"),
    }
}

fn row(s: &mut String, run: &Run, m: &RunMetrics) {
    let _ = writeln!(
        s,
        "| `{}` | {} | {} | {} / {} / {} | {:.2} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.0} | {:.4} ({}, t = {:.2} s) | {:.3e} | {:.1e} | {:.2} |",
        run.name,
        sampling(run.sampling),
        run.setup.t_end,
        run.work.0,
        run.work.1,
        run.work.2,
        run.wall_s,
        m.rms_position_error_m,
        m.final_position_error_m,
        m.rms_force_error_n,
        m.final_force_error_n,
        m.desired_force_n,
        m.min_joint_limit_margin_rad,
        m.min_margin_joint,
        m.min_margin_time,
        m.max_orientation_error_rad,
        m.final_joint_speed_rad_s,
        m.max_torque_ratio,
    );
}

fn get<'a>(o: &'a Outcome, name: &str) -> (&'a Run, &'a RunMetrics) {
    let k = o.runs.iter().position(|r| r.name == name).unwrap_or(0);
    (&o.runs[k], &o.metrics[k])
}

/// The report.
pub fn markdown(options: &Options, o: &Outcome) -> String {
    let mut s = String::new();
    let tol = SimulationOptions::default().integrator;
    let _ = writeln!(
        s,
        "# Patel & Shadpey 2005: AHIC and adaptive AHIC of redundant arms in contact\n"
    );
    let _ = writeln!(
        s,
        "Command: `{}`; commit {}; {}; built with{} debug assertions. Every run: Dormand–Prince 5(4) at rtol {:e}, atol {:e} (tether-control's closed loop), log at {} Hz, v(0) = 0; counts are accepted steps / rejected steps / right-hand-side evaluations (`ClosedLoop::stats()`), deterministic; wall times are of this machine and this run. Definitions of the metrics: docs/reproductions/shadpey2005.md.\n",
        options.command,
        crate::commit_description(),
        utc_now(),
        if cfg!(debug_assertions) { "" } else { "out" },
        tol.rtol,
        tol.atol,
        runs::LOG_RATE_HZ
    );
    let _ = writeln!(s, "## Set-up\n");
    let _ = writeln!(s, "- Planar arm `models/planar3.urdf` (tool `tip`), task `models/tasks/planar3_surface.toml` (wall x = 1, 10⁴ N/m, 50 N·s/m; press, slide up, down, back, 20–30 N), q(0) = (π/6, 2π/3, −5π/6), tip at (1, 1); {} s simulated (the file's {} s + {} s). W_v = {:e}.", o.runs[0].setup.t_end, o.runs[0].setup.file.duration(), runs::PLANAR3_TAIL, runs::W_V);
    let _ = writeln!(s, "- `planar3_ahic`: W_e = (1, 1, 1, 0, 0, 0) (rotation untasked, one redundant DOF), self-motion damping K_v = {}, weight {:e} per joint; plant = model.", runs::SELF_MOTION_KV, runs::SELF_MOTION_WEIGHT);
    let _ = writeln!(s, "- `planar3_ahic_orientation`: the same W_e and the tool-orientation task holding the start orientation, K_p = {}, K_v = {}, weight {} per world axis; plant = model.", runs::ORIENTATION_KP, runs::ORIENTATION_KV, runs::ORIENTATION_WEIGHT);
    let _ = writeln!(s, "- `planar3_adaptive`: adaptive AHIC on the tasks of `planar3_ahic_orientation`, Λ = {}, K_D = {}, Γ = {} for each of the 30 parameters, â(0) = the URDF model's; plant: links 2 and 3 with all inertial parameters × {} and × {}; continuous control, exact force.", runs::LAMBDA, runs::KD, runs::GAMMA, runs::PLANT_SCALE[1], runs::PLANT_SCALE[2]);
    let _ = writeln!(s, "- `planar3_adaptive_noise`: the same at {} Hz (zero-order hold) with noise uniform on ±{} N on each of the three measured force components (seed {}).", runs::SAMPLED_RATE_HZ, runs::NOISE_BOUND, runs::NOISE_SEED);
    let panda = &get(o, "panda_ahic_joint_limits").0.setup;
    let _ = writeln!(s, "- Panda `models/panda.urdf` (tool `ee`), task `models/tasks/panda_wiping.toml` (table z = 0.2 m, 2·10⁴ N/m; approach, contact, wipe ±0.2 m along y with 15 N, lift-off), q(0) = home (0, −π/4, 0, −3π/4, 0, π/2, π/4); {} s simulated (the file's {} s + {} s); W_e = 1 on all six axes, W_v = {:e}; plant = model; continuous control.", panda.t_end, panda.file.duration(), runs::PANDA_TAIL, runs::W_V);
    let _ = writeln!(s, "- Both Panda runs: a posture task on `panda_joint{}` alone towards {} rad (inside its limits), K_p = {}, K_v = {}, weight {}; it drives the self-motion. `panda_ahic_joint_limits` adds joint-limit avoidance with soft limits {} rad inside the URDF limits, K_p = {}, K_v = {}, weight {} per joint.", runs::PANDA_POSTURE_JOINT + 1, runs::PANDA_POSTURE_TARGET, runs::PANDA_POSTURE_KP, runs::PANDA_POSTURE_KV, runs::PANDA_POSTURE_WEIGHT, runs::SOFT_LIMIT_MARGIN, runs::LIMIT_KP, runs::LIMIT_KV, runs::LIMIT_WEIGHT);
    let _ = writeln!(s, "- `planar3_ahic_undamped` (supplementary, not in `summary.json`): `planar3_ahic` without the self-motion damping.\n");

    let _ = writeln!(s, "## Metrics\n");
    let _ = writeln!(s, "| run | controller | t_end (s) | steps / rejected / rhs evals | wall (s) | RMS position error (m) | final position error (m) | RMS force error (N) | final force error (N) | desired force (N) | min joint-limit margin (rad) | max orientation error (rad) | final max joint speed (rad/s) | max torque / effort limit |");
    let _ = writeln!(
        s,
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for (run, m) in o.runs.iter().zip(&o.metrics) {
        row(&mut s, run, m);
    }
    let _ = writeln!(s, "\n### Adaptive law\n");
    let _ = writeln!(s, "| run | V(0) | V(end) | largest increase of V between samples / V(0) | ‖â − a‖ at 0 | ‖â − a‖ at the end | largest abs(s_j) over the last second (rad/s) |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for (run, m) in o.runs.iter().zip(&o.metrics) {
        if let Some(a) = &m.adaptive {
            let _ = writeln!(
                s,
                "| `{}` | {:.4e} | {:.4e} | {:.3e} | {:.4} | {:.4} | {:.3e} |",
                run.name,
                a.lyapunov_initial,
                a.lyapunov_final,
                a.lyapunov_max_increase,
                a.parameter_error_initial,
                a.parameter_error_final,
                a.max_s_last_second
            );
        }
    }
    findings(&mut s, o);
    let c = &o.cycle_times;
    let _ = writeln!(s, "\n## Cycle time\n");
    let _ = writeln!(s, "Measured in this process (built with{} debug assertions): {STATES} states evenly spread over the run's log (t, q, q̇, contact wrench), one warm-up batch, then the median of {BATCHES} batches of {CALLS} cycles, each cycle on the next state; a cycle is `Controller::torque` (adaptive: `torque` + `state_rate` at the same input, served by one evaluation).\n", if cfg!(debug_assertions) { "" } else { "out" });
    let _ = writeln!(
        s,
        "| controller | states from | cycle (µs) | share of a 1 kHz cycle (1000 µs) |"
    );
    let _ = writeln!(s, "|---|---|---|---|");
    for (name, from, t) in [
        (
            "planar3 AHIC with the orientation task",
            "`planar3_ahic_orientation`",
            c.planar3_ahic,
        ),
        (
            "Panda AHIC, posture and joint-limit tasks",
            "`panda_ahic_joint_limits`",
            c.panda_ahic,
        ),
        (
            "Panda adaptive AHIC (70 parameters), posture and joint-limit tasks",
            "`panda_ahic_joint_limits` (q̇_r = q̇, â = â(0))",
            c.panda_adaptive,
        ),
    ] {
        let _ = writeln!(s, "| {name} | {from} | {t:.2} | {:.2} % |", t / 10.0);
    }
    let _ = writeln!(s, "\n## Figures\n");
    let _ = writeln!(s, "All from the runs above (same command, commit and integrator; counts in the metrics table).\n");
    let _ = writeln!(s, "- `fig4_17_planar3_joint_angles.svg` (Fig. 4.17a–b): joint angles of `planar3_ahic` and `planar3_ahic_orientation`.");
    let _ = writeln!(s, "- `fig4_17_planar3_tool.svg` (Fig. 4.17c–d): tool orientation error about world y (both runs and `planar3_ahic_undamped`), position and force errors, contact and desired force.");
    let _ = writeln!(s, "- `fig4_18_planar3_adaptive.svg` (Fig. 4.18): `planar3_adaptive` — position and force errors, forces, link-mass estimates against the plant's, ‖â − a‖, V/V(0).");
    let _ = writeln!(s, "- `fig4_19_planar3_adaptive_noise.svg` (Fig. 4.19): the same panels, `planar3_adaptive_noise` beside `planar3_adaptive`; the plotted force is the plant's contact force (the controller sees it plus the noise).");
    let _ = writeln!(s, "- `panda_joint_limits.svg`: both Panda runs — smallest joint-limit margin, the angle of the joint that passes its limit without the task and of the posture joint, position and force errors, forces.");
    let _ = writeln!(s, "\n## Files\n");
    let names: Vec<String> = o.runs.iter().map(|r| format!("`{}.csv`", r.name)).collect();
    let _ = writeln!(s, "{} (every logged signal: q, v, a, τ, contact wrench, controller state `xc<i>`, `ahic_*` errors, `adaptive_s<j>`); the five figures; `summary.json`.", names.join(", "));
    s
}

/// Sentences computed from the metrics: what the runs show.
fn findings(s: &mut String, o: &Outcome) {
    let (_, without) = get(o, "planar3_ahic");
    let (_, with) = get(o, "planar3_ahic_orientation");
    let (_, undamped) = get(o, "planar3_ahic_undamped");
    let (_, ad) = get(o, "planar3_adaptive");
    let (_, noise) = get(o, "planar3_adaptive_noise");
    let (_, lim) = get(o, "panda_ahic_joint_limits");
    let (_, nolim) = get(o, "panda_ahic_no_joint_limit_task");
    let _ = writeln!(s, "\n## What the runs show\n");
    let _ = writeln!(s, "- Without the orientation task the tool angle is free: it wanders by up to {:.3} rad ({:.3} rad at the end) and joint 3 moves by up to {:.3} rad; with the task it stays within {:.1e} rad and joint 3 moves by {:.3} rad. Position and force errors are alike (RMS {:.1e} against {:.1e} m, {:.3} against {:.3} N; the force error is the transient of each new desired force).", without.max_orientation_error_rad, without.final_orientation_error_rad, without.joint_excursion_rad[2], with.max_orientation_error_rad, with.joint_excursion_rad[2], without.rms_position_error_m, with.rms_position_error_m, without.rms_force_error_n, with.rms_force_error_n);
    let _ = writeln!(s, "- Without the self-motion damping (`planar3_ahic_undamped`) the acceleration-level resolution leaves the self-motion velocity free: the tool angle reaches {:.3} rad and is {:.3} rad at the end, where the joints still turn at up to {:.3} rad/s (damped: {:.1e} rad/s); the damping costs {:.1e} m of RMS position error.", undamped.max_orientation_error_rad, undamped.final_orientation_error_rad, undamped.final_joint_speed_rad_s, without.final_joint_speed_rad_s, without.rms_position_error_m);
    if let (Some(a), Some(n)) = (&ad.adaptive, &noise.adaptive) {
        let _ = writeln!(s, "- Adaptive, exact force: V never increases beyond round-off (largest step {:.1e} of V(0)), final force error {:.1e} N of {:.0} N, final position error {:.1e} m, ‖â − a‖ {:.3} → {:.3} (the task does not excite every parameter, so â need not reach a).", a.lyapunov_max_increase, ad.final_force_error_n, ad.desired_force_n, ad.final_position_error_m, a.parameter_error_initial, a.parameter_error_final);
        let _ = writeln!(s, "- With ±15 N noise V rises (largest step {:.1e} of V(0), V(end)/V(0) = {:.2}) and the estimates drift (‖â − a‖ {:.3} → {:.3}), but the errors stay bounded: RMS force error {:.2} N, RMS position error {:.1e} m.", n.lyapunov_max_increase, n.lyapunov_final / n.lyapunov_initial, n.parameter_error_initial, n.parameter_error_final, noise.rms_force_error_n, noise.rms_position_error_m);
    }
    let _ = writeln!(s, "- Panda without the joint-limit task: `{}` passes its URDF limit by {:.3} rad (t = {:.2} s) while the tool does the task (RMS position error {:.1e} m, final force error {:.1e} N). With the task the smallest margin is {:.3} rad (`{}`), at the cost of RMS position error {:.1e} m and final force error {:.1e} N (the tasks are weighed, not prioritised).", nolim.min_margin_joint, -nolim.min_joint_limit_margin_rad, nolim.min_margin_time, nolim.rms_position_error_m, nolim.final_force_error_n, lim.min_joint_limit_margin_rad, lim.min_margin_joint, lim.rms_position_error_m, lim.final_force_error_n);
}
