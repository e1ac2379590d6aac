//! `report.md`: machine, commit, exact command, torque agreement, the targets of the reproduction
//! with the measured ratio against each, the Table 3 rows (tolerances and counts beside the times)
//! and links to every file written.

use std::fmt::Write as _;

use super::table::{ms, rtol_label, sci, Row, Table3};
use super::Options;

/// Logical CPUs (what `nproc` prints).
fn nproc() -> String {
    std::thread::available_parallelism()
        .map(|n| n.get().to_string())
        .unwrap_or_else(|_| "unknown".to_string())
}

/// The first three fields of /proc/loadavg (1, 5, 15 min), "unknown" if unavailable.
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(", "))
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".to_string())
}

/// `model name` of the first CPU in /proc/cpuinfo.
fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

/// `git rev-parse HEAD`, "unknown" if unavailable.
fn commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".to_string())
}

fn find<'a>(t: &'a Table3, task: &str, method: &str) -> Option<&'a Row> {
    t.rows
        .iter()
        .find(|r| r.task == task && r.method == method && r.paper_tolerance)
}

fn ok(r: Option<&Row>) -> Option<&Row> {
    r.filter(|r| r.error.is_none())
}

/// A row of the targets table; counts (`unit` "calls") must be strictly below the bound.
fn ratio_line(s: &mut String, what: &str, measured: Option<f64>, target: f64, unit: &str) {
    let show = |x: f64| {
        if unit == "calls" {
            format!("{x:.0}")
        } else {
            sci(Some(x))
        }
    };
    match measured {
        Some(m) => {
            let met = if unit == "calls" {
                m < target
            } else {
                m <= target
            };
            let verdict = if met { "met" } else { "NOT met" };
            let _ = writeln!(
                s,
                "| {what} | {} {unit} | {} {unit} | {:.3} | {verdict} |",
                show(m),
                show(target),
                m / target
            );
        }
        None => {
            let _ = writeln!(
                s,
                "| {what} | not measured (row failed) | {} {unit} | — | NOT met |",
                show(target)
            );
        }
    }
}

/// The text of `report.md`.
pub fn report(options: &Options, table: &Table3, files: &[String]) -> String {
    let mut s = String::new();
    let profile = if cfg!(debug_assertions) {
        "debug (timings not representative)"
    } else {
        "release"
    };
    let _ = writeln!(
        s,
        "# Reproduction of Tahboub, Schmidt, Schüpphaus & Müller (IFAC 1991)\n\n\
         Theory: docs/theory/tahboub1991.md. Written by `cargo xtask reproduce tahboub1991`.\n\n\
         - command: `{}`\n- commit: `{}`\n- machine: {} logical CPUs (`nproc`), {}\n\
         - build: {profile}\n- Coriolis/centrifugal terms: {}\n- simulated: {}\n\
         - wall time: median of {} timed solves per row (one untimed monitored solve first); \
         load average (1, 5, 15 min) when the report was written: {} — other processes on \
         the machine inflate wall times\n",
        options.command,
        commit(),
        nproc(),
        cpu_model(),
        if table.coriolis {
            "kept"
        } else {
            "dropped (as the paper)"
        },
        table
            .simulated_s
            .iter()
            .map(|(t, d)| format!("{t} {d} s"))
            .collect::<Vec<_>>()
            .join(", "),
        table.runs_per_row,
        load_average()
    );
    let _ = writeln!(
        s,
        "## Torques across models\n\nLargest disagreement between the models' torques over the \
         0.01 s samples: peg-in-hole {} N·m, machining {} N·m. Peg insertion depth (Table 1's \
         v_t): {:.6} m.\n",
        sci(table.torque_agreement.peg_in_hole),
        sci(table.torque_agreement.machining),
        table.insertion_depth_m
    );
    s.push_str("| task | max ‖τ_reduced − τ_descriptor‖∞ | max ‖τ_reduced − τ_partition‖∞ |\n|---|---|---|\n");
    for p in &table.torque_by_model {
        let _ = writeln!(
            s,
            "| {} | {} N·m | {} |",
            p.task,
            sci(Some(p.descriptor)),
            match (&p.partition, &p.partition_error) {
                (Some(x), _) => format!("{} N·m", sci(Some(*x))),
                (None, Some(e)) => format!("not computed: {}", e.replace('|', "/")),
                (None, None) => "not computed".to_string(),
            }
        );
    }
    s.push('\n');
    let _ = writeln!(
        s,
        "Every right-hand side evaluates the input τ_d(t) (Newton on the tool placement, then \
         `A Z_d + Cx`); one evaluation costs {} — part of every wall time below, the same for \
         all models.\n",
        table
            .feed_forward_cost_s
            .iter()
            .map(|(t, c)| format!("{:.1} µs ({t})", c * 1e6))
            .collect::<Vec<_>>()
            .join(", ")
    );
    s.push_str("## Targets of the reproduction (peg-in-hole)\n\n| target | measured | bound | ratio | |\n|---|---|---|---|---|\n");
    let peg = "peg_in_hole";
    let od = find(table, peg, "odassl");
    let best = |r: &Row| match (r.max_constraint_residual_steps, r.max_constraint_residual) {
        (Some(a), Some(b)) => Some(a.max(b)),
        _ => None,
    };
    ratio_line(
        &mut s,
        "descriptor/ODASSL ‖Φ‖ at accepted steps",
        od.and_then(|r| r.max_constraint_residual_steps),
        1e-12,
        "",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL ‖G v‖ at accepted steps",
        od.and_then(|r| r.max_velocity_residual_steps),
        1e-12,
        "",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL ‖Φ‖ at 0.01 s outputs (projected dense output)",
        od.and_then(|r| r.max_constraint_residual),
        1e-12,
        "",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL ‖G v‖ at 0.01 s outputs (projected dense output)",
        od.and_then(|r| r.max_velocity_residual),
        1e-12,
        "",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL function calls (< 2732)",
        ok(od).map(|r| r.f_evals as f64),
        2732.0,
        "calls",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL Jacobian calls (< 1276)",
        ok(od).map(|r| r.jac_evals as f64),
        1276.0,
        "calls",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL wall time (with output projection)",
        ok(od).and_then(|r| r.wall_s),
        20e-3,
        "s",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL wall time without output projection",
        ok(od).and_then(|r| r.wall_s_unprojected),
        20e-3,
        "s",
    );
    let bdf = find(table, peg, "bdf");
    ratio_line(
        &mut s,
        "reduced/BDF rtol 1e-6 function calls (≤ 152)",
        ok(bdf).map(|r| r.f_evals as f64),
        152.5,
        "calls",
    );
    ratio_line(
        &mut s,
        "reduced/BDF drift max ‖Φ‖ (order 1e-9)",
        ok(bdf).and_then(best),
        1e-9,
        "",
    );
    ratio_line(
        &mut s,
        "reduced/BDF wall time",
        ok(bdf).and_then(|r| r.wall_s),
        5e-3,
        "s",
    );
    // The targets of the analytic iteration matrices (derivative hooks of the descriptor model).
    let ggl = find(table, peg, "ggl");
    ratio_line(
        &mut s,
        "descriptor/ODASSL function calls, analytic matrices (≤ 300)",
        ok(od).map(|r| r.f_evals as f64),
        300.5,
        "calls",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL wall time, analytic matrices (≤ 5 ms)",
        ok(od).and_then(|r| r.wall_s),
        5e-3,
        "s",
    );
    ratio_line(
        &mut s,
        "descriptor/ODASSL wall time without output projection, analytic matrices (≤ 5 ms)",
        ok(od).and_then(|r| r.wall_s_unprojected),
        5e-3,
        "s",
    );
    ratio_line(
        &mut s,
        "descriptor/GGL function calls, analytic matrices (≤ 250)",
        ok(ggl).map(|r| r.f_evals as f64),
        250.5,
        "calls",
    );
    ratio_line(
        &mut s,
        "reduced/BDF function calls, analytic Jacobian (≤ 100)",
        ok(bdf).map(|r| r.f_evals as f64),
        100.5,
        "calls",
    );
    if let Some(r) = od {
        let _ = writeln!(
            s,
            "\nODASSL output projection (peg-in-hole): {} outputs projected with {} Gauss–Newton \
             corrections; without it (one untimed and as many timed extra solves) the interpolated outputs have \
             ‖Φ‖ {} and ‖G v‖ {}, and its timed solves take {} ms (median) against {} ms \
             with the projection. The projection's residual checks ({} constraint evaluations) \
             are not in the function calls; constraint Jacobians it re-evaluated are (12 \
             constraint evaluations and one factorisation each).",
            r.projections,
            r.gauss_newton_iterations,
            sci(r.max_constraint_residual_interpolated),
            sci(r.max_velocity_residual_interpolated),
            ms(r.wall_s_unprojected),
            ms(r.wall_s),
            r.projections + r.gauss_newton_iterations,
        );
    }
    s.push_str(
        "\n(ODASSL's 1991 call bounds are strict, ‘fewer than’; the bounds written ‘≤ N’ are \
         checked as < N + 0.5.)\n\n## Table 3 rows at the paper's tolerances\n\n\
         | task | model/method | rtol | atol | wall ms median (min) | steps | f evals (difference columns) | Jacobians (analytic derivative calls) | factorisations | max ‖Φ‖ (samples / steps) | max err v_t | ω_t | f_n | q | error |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in table.rows.iter().filter(|r| r.paper_tolerance) {
        let _ = writeln!(
            s,
            "| {} | {}/{} | {} | {:.0e} | {} ({}) | {} | {} ({}) | {} ({}) | {} | {} / {} | {} | {} | {} | {} | {} |",
            r.task,
            r.model,
            r.method,
            rtol_label(r),
            r.atol,
            ms(r.wall_s),
            ms(r.wall_s_runs.iter().copied().reduce(f64::min)),
            r.steps,
            r.f_evals,
            r.fd_evals,
            r.jac_evals,
            r.analytic_jacobian_evals,
            r.factorizations,
            sci(r.max_constraint_residual),
            sci(r.max_constraint_residual_steps),
            sci(r.max_err_vt),
            sci(r.max_err_wt),
            sci(r.max_err_fn),
            sci(r.max_err_q),
            r.error.as_deref().unwrap_or("").replace('|', "/")
        );
    }
    s.push_str(
        "\nThe paper's rows (1991): ODASSL 380 s, 2732 function calls, 1276 Jacobian calls, \
         constraint error exactly zero; LSODE 11.1 s, 152 function calls, 15 Jacobian calls, \
         constraint error ~1e-9. Full table with the sweep: [table3.md](table3.md); machine-\
         readable: [table3.json](table3.json).\n\n## Files\n\n",
    );
    for f in files {
        let _ = writeln!(s, "- [{f}]({f})");
    }
    s
}
