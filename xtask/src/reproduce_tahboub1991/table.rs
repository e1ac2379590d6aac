//! Table 3 of Tahboub et al. 1991, measured: one [`Row`] per task × model × method × tolerance,
//! written as `table3.json` (fixed keys, so other tools can read it) and `table3.md` (beside the
//! paper's 1991 rows). Failed runs keep their row: `error` holds the message, the metrics are
//! `null` and the counts are those of the partial solution.

use serde::Serialize;
use std::fmt::Write as _;

/// One measured row.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// `"peg_in_hole"` or `"machining"`.
    pub task: String,
    /// `"descriptor"` or `"reduced"`.
    pub model: String,
    /// `"odassl"`, `"ggl"`, `"baumgarte"`, `"dopri5"`, `"abm"`, `"bdf"`.
    pub method: String,
    /// Formulation and integrator in words.
    pub integrator: String,
    /// Whether these are Table 3's tolerances (else a point of the sweep).
    pub paper_tolerance: bool,
    /// Relative tolerance (of every component but `q` when `rtol_q` is given).
    pub rtol: f64,
    /// Relative tolerance of the joint positions `q`, when it differs from `rtol` (Table 3's
    /// descriptor rows: 1e-10); absent from `table3.json` otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rtol_q: Option<f64>,
    /// Absolute tolerance (all components).
    pub atol: f64,
    /// Median wall time of the timed solves (s), release build when run by the xtask.
    pub wall_s: Option<f64>,
    /// Every timed solve (s).
    pub wall_s_runs: Vec<f64>,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected_steps: usize,
    /// Right-hand-side / residual evaluations (including finite-difference columns).
    pub f_evals: usize,
    /// Jacobian evaluations.
    pub jac_evals: usize,
    /// Calls of analytic derivative callbacks (not in `f_evals`).
    pub analytic_jacobian_evals: usize,
    /// Finite-difference columns among `f_evals`.
    pub fd_evals: usize,
    /// Factorisations counted by the solver.
    pub factorizations: usize,
    /// Newton / Gauss–Newton iterations of the correctors.
    pub newton_iterations: usize,
    /// Gauss–Newton corrections of projections (`odassl`: of the output projection).
    pub gauss_newton_iterations: usize,
    /// Projections (`odassl`: projected outputs).
    pub projections: usize,
    /// max ‖Φ‖∞ over the 0.01 s output samples (dense output; `odassl`: projected).
    pub max_constraint_residual: Option<f64>,
    /// max ‖Φ‖∞ over the accepted steps.
    pub max_constraint_residual_steps: Option<f64>,
    /// max ‖G v‖∞ over the output samples.
    pub max_velocity_residual: Option<f64>,
    /// max ‖G v‖∞ over the accepted steps.
    pub max_velocity_residual_steps: Option<f64>,
    /// `odassl`: max ‖Φ‖∞ over the outputs of a solve without output projection (the
    /// interpolant); `null` for the other methods.
    pub max_constraint_residual_interpolated: Option<f64>,
    /// `odassl`: max ‖G v‖∞ over the outputs without output projection.
    pub max_velocity_residual_interpolated: Option<f64>,
    /// `odassl`: median wall time (s) of the same number of timed solves without output
    /// projection.
    pub wall_s_unprojected: Option<f64>,
    /// max |v_t − v_t,d| (m/s).
    pub max_err_vt: Option<f64>,
    /// max |ω_t − ω_t,d| (rad/s).
    pub max_err_wt: Option<f64>,
    /// max |f_n − f_n,d| (N).
    pub max_err_fn: Option<f64>,
    /// max over force axes of the wrench error (N, N·m).
    pub max_err_wrench: Option<f64>,
    /// max |q − q_d| (rad).
    pub max_err_q: Option<f64>,
    /// The failure, if the row failed.
    pub error: Option<String>,
}

/// Torque agreement across models (reduced, descriptor, partitioned), per task (max |Δτ|, N·m).
#[derive(Debug, Clone, Serialize)]
pub struct TorqueAgreement {
    /// Peg into hole (`null` if not computed).
    pub peg_in_hole: Option<f64>,
    /// Helix machining (`null` if not computed).
    pub machining: Option<f64>,
}

/// Torque disagreement of each model with the reduced model, per task (N·m).
#[derive(Debug, Clone, Serialize)]
pub struct TorquePair {
    /// Task.
    pub task: String,
    /// max |τ_reduced − τ_descriptor|.
    pub descriptor: f64,
    /// max |τ_reduced − τ_partition| (`null` if not computed).
    pub partition: Option<f64>,
    /// Why the partition was not computed.
    pub partition_error: Option<String>,
}

/// The whole of `table3.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Table3 {
    /// Largest torque disagreement between any two models over the 0.01 s samples.
    pub torque_agreement: TorqueAgreement,
    /// The disagreements model by model.
    pub torque_by_model: Vec<TorquePair>,
    /// Insertion depth of the peg task (m).
    pub insertion_depth_m: f64,
    /// Coriolis/centrifugal terms kept.
    pub coriolis: bool,
    /// Simulated length of each task (s).
    pub simulated_s: Vec<(String, f64)>,
    /// Timed solves per row.
    pub runs_per_row: usize,
    /// Mean cost of one τ_d(t) evaluation per task (s).
    pub feed_forward_cost_s: Vec<(String, f64)>,
    /// The rows.
    pub rows: Vec<Row>,
}

/// `x` in short scientific notation, `—` for `None`.
pub fn sci(x: Option<f64>) -> String {
    match x {
        Some(0.0) => "0".to_string(),
        Some(v) => format!("{v:.2e}"),
        None => "—".to_string(),
    }
}

/// The relative tolerance as written in the tables: `1e-8`, or `1e-8 (q: 1e-10)`.
pub fn rtol_label(r: &Row) -> String {
    match r.rtol_q {
        Some(q) => format!("{:.0e} (q: {q:.0e})", r.rtol),
        None => format!("{:.0e}", r.rtol),
    }
}

/// Milliseconds with three significant digits, `—` for `None`.
pub fn ms(x: Option<f64>) -> String {
    match x {
        Some(v) => format!("{:.3}", v * 1e3),
        None => "—".to_string(),
    }
}

const HEADER: &str = "| task | model | method | rtol | atol | wall ms (median) | steps | rejected | f evals (difference columns) | Jacobians (analytic derivative calls) | factorisations | max ‖Φ‖ samples | max ‖Φ‖ steps | max ‖Gv‖ samples | max err v_t | max err ω_t | max err f_n | max err wrench | max err q | error |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

fn row_line(r: &Row) -> String {
    format!(
        "| {} | {} | {} | {} | {:.0e} | {} | {} | {} | {} ({}) | {} ({}) | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.task,
        r.model,
        r.method,
        rtol_label(r),
        r.atol,
        ms(r.wall_s),
        r.steps,
        r.rejected_steps,
        r.f_evals,
        r.fd_evals,
        r.jac_evals,
        r.analytic_jacobian_evals,
        r.factorizations,
        sci(r.max_constraint_residual),
        sci(r.max_constraint_residual_steps),
        sci(r.max_velocity_residual),
        sci(r.max_err_vt),
        sci(r.max_err_wt),
        sci(r.max_err_fn),
        sci(r.max_err_wrench),
        sci(r.max_err_q),
        r.error.as_deref().unwrap_or("").replace('|', "/"),
    )
}

/// `table3.md`: the paper-tolerance rows beside the 1991 rows, then the sweep.
pub fn markdown(table: &Table3) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Table 3 (Tahboub et al. 1991), measured\n\nCoriolis/centrifugal terms: {}. \
         Wall time: median of {} timed solves per row. Output sampling 0.01 s.\n",
        if table.coriolis {
            "kept"
        } else {
            "dropped (as the paper)"
        },
        table.runs_per_row
    );
    s.push_str("## The paper's rows (1991 hardware), peg-in-hole\n\n");
    s.push_str(
        "| | descriptor model | reduced model |\n|---|---|---|\n\
         | integrator | ODASSL | LSODE |\n| output sampling | 0.01 s | 0.01 s |\n\
         | relative tolerance | 1e-8 (q: 1e-10) | 1e-6 |\n| absolute tolerance | q: 1e-7 | 1e-8 |\n\
         | CPU time | 380 s | 11.1 s |\n| function calls | 2732 | 152 |\n| Jacobian calls | 1276 | 15 |\n\
         | constraint error | exactly 0 | ~1e-9 |\n\n",
    );
    s.push_str("## Measured at the paper's tolerances\n\n");
    s.push_str(HEADER);
    for r in table.rows.iter().filter(|r| r.paper_tolerance) {
        s.push_str(&row_line(r));
    }
    s.push_str("\n## Tolerance sweep (atol = rtol / 100)\n\n");
    s.push_str(HEADER);
    for r in table.rows.iter().filter(|r| !r.paper_tolerance) {
        s.push_str(&row_line(r));
    }
    s.push_str("\nIntegrators:\n\n");
    let mut seen = Vec::new();
    for r in &table.rows {
        if !seen.contains(&r.method) {
            let _ = writeln!(s, "- `{}` ({}): {}", r.method, r.model, r.integrator);
            seen.push(r.method.clone());
        }
    }
    s
}
