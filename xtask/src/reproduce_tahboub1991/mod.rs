//! `cargo xtask reproduce tahboub1991`: docs/theory/tahboub1991.md end to end — descriptor vs
//! reduced models of the PUMA 560 in rigid contact, Tahboub, Schmidt, Schüpphaus & Müller (IFAC
//! 1991).
//!
//! For the peg-in-hole and helix machining tasks:
//! 1. the desired motion and contact (Tables 1–2) and the torques producing them with the reduced
//!    model (`τ = A Z_d + Cx`, T19–T24), the descriptor model (`τ = M q̈ + h − Gᵀλ`, T9–T11) and
//!    McClamroch & Wang's partitioned model (docs/theory/mcclamroch-wang1988.md), with their
//!    largest disagreement ([`tasks`]);
//! 2. open-loop simulations with τ_d(t): descriptor model with ODASSL, GGL and Baumgarte; reduced
//!    model with Dormand–Prince, Adams–Bashforth–Moulton and BDF ([`runs`]); at Table 3's
//!    tolerances and at a sweep 1e-4 … 1e-10 (atol = rtol/100);
//! 3. errors in v_t, ω_t, f_n, the wrench, q and the constraint residuals ([`metrics`]).
//!
//! Writes under `--out DIR` (default `target/reproduce/tahboub1991/`): `table3.md`,
//! `table3.json` ([`table`]), CSV series ([`csv`]), SVG figures 3–6 and work–precision plots
//! ([`plots`], [`svg`]) and `report.md` ([`report`]).
//!
//! Options: `--out DIR`, `--quick` (1 s of each task, sweep 1e-5 and 1e-7 only), `--no-coriolis`
//! (drop Coriolis/centrifugal terms everywhere, as the paper), `--runs N` (timed solves per row,
//! default 5, at least 1). The logic is a library function ([`reproduce`]) so that the workspace
//! tests can run a reduced-length reproduction.
//!
//! # Errors
//! Bad options, a model that fails to load, unwritable output: [`reproduce`] returns the
//! message. A failing integrator does not abort: its row carries the error text.

pub mod csv;
pub mod metrics;
pub mod plots;
pub mod report;
pub mod runs;
pub mod svg;
pub mod table;
pub mod tasks;

use std::path::PathBuf;

use runs::{paper_tolerance, Method, Tolerance};
use table::{Row, Table3, TorqueAgreement};
use tasks::{TaskKind, TaskSetup};

/// Default output folder (relative to the current directory).
pub const DEFAULT_OUT: &str = "target/reproduce/tahboub1991";

/// Default number of timed solves per row.
pub const DEFAULT_RUNS: usize = 5;

/// τ_d(t) evaluations timed per task for the input-cost figure of the report.
pub const INPUT_COST_SAMPLES: usize = 200;

/// Options of the reproduction.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Output folder.
    pub out: PathBuf,
    /// Only the first second of each task and a two-point sweep.
    pub quick: bool,
    /// Keep Coriolis/centrifugal terms (default true).
    pub coriolis: bool,
    /// Timed solves per row (≥ 1).
    pub runs: usize,
    /// Relative tolerances of the sweep (atol = rtol/100).
    pub sweep: Vec<f64>,
    /// The command line, for the report.
    pub command: String,
}

impl Options {
    /// Full sweep 1e-4 … 1e-10.
    pub fn full_sweep() -> Vec<f64> {
        (4..=10).map(|k| 10f64.powi(-k)).collect()
    }

    /// Parses the arguments after `cargo xtask` (the words `reproduce tahboub1991` are skipped).
    ///
    /// # Errors
    /// Unknown options, a missing or bad value.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut o = Options {
            out: PathBuf::from(DEFAULT_OUT),
            quick: false,
            coriolis: true,
            runs: DEFAULT_RUNS,
            sweep: Self::full_sweep(),
            command: format!("cargo xtask {}", args.join(" ")),
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "reproduce" | "tahboub1991" => {}
                "--out" => {
                    o.out = PathBuf::from(it.next().ok_or("--out needs a folder")?);
                }
                "--quick" => o.quick = true,
                "--no-coriolis" => o.coriolis = false,
                "--runs" => {
                    let v = it.next().ok_or("--runs needs a number")?;
                    o.runs = v
                        .parse()
                        .ok()
                        .filter(|n| *n >= 1)
                        .ok_or_else(|| format!("--runs {v}: expected an integer >= 1"))?;
                }
                other => {
                    return Err(format!(
                        "unknown option `{other}` for reproduce tahboub1991"
                    ))
                }
            }
        }
        if o.quick {
            o.sweep = vec![1e-5, 1e-7];
        }
        Ok(o)
    }
}

/// What a reproduction produced.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The measured table.
    pub table: Table3,
    /// Every file written.
    pub files: Vec<PathBuf>,
}

/// Entry point of `cargo xtask reproduce tahboub1991 [options]`.
///
/// # Errors
/// As [`reproduce`].
pub fn run(args: &[String]) -> Result<(), String> {
    let options = Options::parse(args)?;
    let outcome = reproduce(&options)?;
    crate::print_written(outcome.files.len(), &options.out);
    Ok(())
}

use crate::write_output as write;

fn row(
    setup: &TaskSetup,
    method: Method,
    tol: Tolerance,
    paper: bool,
    outcome: &runs::RunOutcome,
    m: Option<&metrics::Maxima>,
) -> Row {
    let st = &outcome.solution.stats;
    Row {
        task: setup.kind.name().to_string(),
        model: method.model().to_string(),
        method: method.name().to_string(),
        integrator: method.integrator().to_string(),
        paper_tolerance: paper,
        rtol: tol.rtol,
        rtol_q: tol.rtol_q,
        atol: tol.atol,
        wall_s: runs::median(&outcome.wall_s),
        wall_s_runs: outcome.wall_s.clone(),
        steps: st.steps,
        rejected_steps: st.rejected_steps,
        f_evals: st.f_evals,
        jac_evals: st.jac_evals,
        analytic_jacobian_evals: st.analytic_jacobian_evals,
        fd_evals: st.fd_evals,
        factorizations: st.factorizations,
        newton_iterations: st.newton_iterations,
        gauss_newton_iterations: st.gauss_newton_iterations,
        projections: st.projections,
        max_constraint_residual: m.map(|m| m.position_residual),
        max_constraint_residual_steps: outcome.step_residuals.map(|r| r.0),
        max_velocity_residual: m.map(|m| m.velocity_residual),
        max_velocity_residual_steps: outcome.step_residuals.map(|r| r.1),
        max_constraint_residual_interpolated: outcome.interpolated_residuals.map(|r| r.0),
        max_velocity_residual_interpolated: outcome.interpolated_residuals.map(|r| r.1),
        wall_s_unprojected: runs::median(&outcome.wall_s_unprojected),
        max_err_vt: m.map(|m| m.vt),
        max_err_wt: m.map(|m| m.wt),
        max_err_fn: m.map(|m| m.fn_),
        max_err_wrench: m.map(|m| m.wrench),
        max_err_q: m.map(|m| m.q),
        error: outcome.error.clone(),
    }
}

/// Runs the whole reproduction and writes its files under `options.out`.
///
/// # Errors
/// Set-up failures (model, desired trajectory) and I/O errors; integrator failures are rows.
pub fn reproduce(options: &Options) -> Result<Outcome, String> {
    let out = options.out.as_path();
    std::fs::create_dir_all(out).map_err(|e| format!("creating {}: {e}", out.display()))?;
    let model = crate::scenarios::tahboub1991::puma560()?;
    let mut files = Vec::new();
    let mut rows = Vec::new();
    let mut agreement = TorqueAgreement {
        peg_in_hole: None,
        machining: None,
    };
    let mut insertion_depth = f64::NAN;
    let mut simulated = Vec::new();
    let mut input_costs = Vec::new();
    let mut torque_pairs = Vec::new();
    let mut figures = Vec::new();
    let per_task = Method::ALL.len() * (1 + options.sweep.len()) + Method::FINITE_DIFFERENCES.len();
    let total = per_task * TaskKind::ALL.len();
    let mut done = 0;
    for kind in TaskKind::ALL {
        let setup = TaskSetup::new(kind, &model, options.coriolis, options.quick)?;
        simulated.push((kind.name().to_string(), setup.t_end));
        eprintln!("{}: desired trajectory and torques …", kind.title());
        let (desired, comparison) = tasks::desired_samples(&setup)?;
        eprintln!(
            "{}: max |τ_reduced − τ_descriptor| = {:.3e} N·m, max |τ_reduced − τ_partition| = {} \
             over {} samples",
            kind.title(),
            comparison.descriptor,
            match &comparison.partition {
                Ok(p) => format!("{p:.3e} N·m"),
                Err(e) => format!("not computed ({e})"),
            },
            desired.len()
        );
        let dtau = comparison.max();
        torque_pairs.push(table::TorquePair {
            task: kind.name().to_string(),
            descriptor: comparison.descriptor,
            partition: comparison.partition.as_ref().ok().copied(),
            partition_error: comparison.partition.as_ref().err().cloned(),
        });
        match kind {
            TaskKind::PegInHole => {
                agreement.peg_in_hole = Some(dtau);
                insertion_depth = setup.insertion_depth().unwrap_or(f64::NAN);
            }
            TaskKind::Machining => agreement.machining = Some(dtau),
        }
        input_costs.push((
            kind.name().to_string(),
            runs::input_cost(&setup, INPUT_COST_SAMPLES)?,
        ));
        let f_n = setup.motion_wrench()[1];
        write(
            out,
            &format!("desired_{}.csv", kind.name()),
            &csv::desired(&desired),
            &mut files,
        )?;
        write(
            out,
            &format!("desired_task_{}.csv", kind.name()),
            &csv::desired_task(&desired, f_n),
            &mut files,
        )?;
        let mut evaluator = metrics::Evaluator::new(&setup)?;
        let y0: Vec<f64> = desired[0].q.iter().chain(&desired[0].qd).copied().collect();
        let mut series = Vec::new();
        let first_row = rows.len();
        let methods = Method::ALL.into_iter().chain(Method::FINITE_DIFFERENCES);
        for method in methods {
            let paper = paper_tolerance(method);
            // The finite-difference variants run at Table 3's tolerances only.
            let sweep = if Method::ALL.contains(&method) {
                options.sweep.as_slice()
            } else {
                &[]
            };
            let tols = std::iter::once((paper, true)).chain(sweep.iter().map(|&r| {
                (
                    Tolerance {
                        rtol: r,
                        atol: r / 100.0,
                        rtol_q: None,
                    },
                    false,
                )
            }));
            for (tol, is_paper) in tols {
                done += 1;
                if !is_paper && tol == paper {
                    eprintln!(
                        "[{done}/{total}] {} {} rtol {:.0e}: = paper row",
                        kind.name(),
                        method.name(),
                        tol.rtol
                    );
                    continue;
                }
                let outcome = runs::run(method, &setup, tol, options.runs);
                let samples = match &outcome.error {
                    None => {
                        Some(evaluator.evaluate(&outcome.solution, &y0, method.is_descriptor()))
                    }
                    Some(_) => None,
                };
                let (samples, eval_error) = match samples {
                    Some(Ok(s)) => (Some(s), None),
                    Some(Err(e)) => (None, Some(e)),
                    None => (None, None),
                };
                let maxima = samples.as_deref().map(metrics::maxima);
                let mut r = row(&setup, method, tol, is_paper, &outcome, maxima.as_ref());
                if r.error.is_none() {
                    r.error = eval_error;
                }
                eprintln!(
                    "[{done}/{total}] {} {}/{} rtol {:.0e}: {} ms, {} f evals, max err q {}{}",
                    kind.name(),
                    method.model(),
                    method.name(),
                    tol.rtol,
                    table::ms(r.wall_s),
                    r.f_evals,
                    table::sci(r.max_err_q),
                    r.error
                        .as_deref()
                        .map(|e| format!(" — FAILED: {e}"))
                        .unwrap_or_default()
                );
                let in_figures = Method::ALL.contains(&method);
                if let (true, true, Some(s)) = (is_paper, in_figures, samples) {
                    let name = format!(
                        "errors_{}_{}_{}.csv",
                        kind.name(),
                        method.model(),
                        method.name()
                    );
                    write(out, &name, &csv::errors(&s), &mut files)?;
                    series.push((method, s));
                }
                rows.push(r);
            }
        }
        figures.push(plots::TaskFigures {
            kind,
            desired,
            f_n,
            series,
            rows: rows[first_row..].to_vec(),
        });
    }
    let table = Table3 {
        torque_agreement: agreement,
        insertion_depth_m: insertion_depth,
        coriolis: options.coriolis,
        simulated_s: simulated,
        runs_per_row: options.runs,
        feed_forward_cost_s: input_costs,
        torque_by_model: torque_pairs,
        rows,
    };
    let json = serde_json::to_string_pretty(&table).map_err(|e| e.to_string())?;
    write(out, "table3.json", &json, &mut files)?;
    write(out, "table3.md", &table::markdown(&table), &mut files)?;
    for f in &figures {
        for (name, svg) in plots::task_figures(f) {
            write(out, &name, &svg, &mut files)?;
        }
    }
    let names: Vec<String> = files
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    write(
        out,
        "report.md",
        &report::report(options, &table, &names),
        &mut files,
    )?;
    Ok(Outcome { table, files })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn options_parse_every_flag() {
        let o = Options::parse(&args(&[
            "reproduce",
            "tahboub1991",
            "--out",
            "somewhere",
            "--runs",
            "7",
            "--no-coriolis",
            "--quick",
        ]))
        .unwrap();
        assert_eq!(o.out, PathBuf::from("somewhere"));
        assert_eq!(o.runs, 7);
        assert!(!o.coriolis && o.quick);
        assert_eq!(o.sweep, vec![1e-5, 1e-7]);
        assert_eq!(
            o.command,
            "cargo xtask reproduce tahboub1991 --out somewhere --runs 7 --no-coriolis --quick"
        );
        let d = Options::parse(&args(&["reproduce", "tahboub1991"])).unwrap();
        assert_eq!((d.runs, d.coriolis, d.quick), (DEFAULT_RUNS, true, false));
        assert_eq!(d.sweep.len(), 7);
        assert!((d.sweep[6] - 1e-10).abs() < 1e-25);
    }

    #[test]
    fn options_reject_bad_input() {
        for bad in [
            &["--runs", "0"][..],
            &["--runs", "x"][..],
            &["--runs"][..],
            &["--out"][..],
            &["--fast"][..],
        ] {
            assert!(Options::parse(&args(bad)).is_err(), "{bad:?}");
        }
    }
}
