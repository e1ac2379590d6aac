//! Open-loop simulations of Tahboub et al. 1991, §7: each model driven by τ_d(t), with each
//! integrator.
//!
//! Descriptor model `y = (q, v)` (T9–T11) in three formulations of `tether-dae`:
//! - `odassl`: the overdetermined system (T26) — index-1 ODE part plus `Φ = 0` and `G v = 0` —
//!   with [`Odassl`] (BDF, each corrector solved by constrained Gauss–Newton);
//! - `ggl`: Gear–Gupta–Leimkuhler stabilised index 2, `y = (q, v, λ, μ)`, with [`BdfDae`]
//!   (λ, μ excluded from the error test);
//! - `baumgarte`: index 1 with Baumgarte stabilisation `α = β =` [`BAUMGARTE_RATE`], with [`Bdf`].
//!
//! Reduced model `y = (q, q̇)` (T19–T24) with [`Dopri5`], [`Abm`] and [`Bdf`].
//!
//! Every run starts from the desired state at t = 0 and writes outputs every 0.01 s from dense
//! output; `odassl` projects each output onto `Φ = 0`, `G v = 0` without changing the steps
//! ([`OdasslOptions::project_output`]). At Table 3's descriptor tolerances the positions `q`
//! get their own relative tolerance ([`Tolerance::rtol_q`], [`BdfOptions::rtol_vec`]). The first solve of a row passes a [`StepMonitor`] (which records `‖Φ‖∞` and
//! `‖G v‖∞` at every accepted step and changes nothing) and is not timed; the next `runs` solves
//! pass [`NoProjection`] and are timed one by one (median reported).

use std::time::Instant;

use std::sync::Arc;

use tether_constrained::{ConstraintData, ConstraintStack};
use tether_dae::abm::{Abm, AbmOptions};
use tether_dae::dopri5::{Dopri5, Dopri5Options};
use tether_dae::mechanical::{Baumgarte, GglDae, Index1Ode, OverdeterminedMechanical};
use tether_dae::problems::{WithoutDerivatives, WithoutJacobian};
use tether_dae::{
    Bdf, BdfDae, BdfOptions, DaeError, DaeIntegrator, EvalError, MechanicalSystem, NoProjection,
    Odassl, OdasslOptions, OdeIntegrator, OdeSystem, Solution, SolveResult, SolverStats,
    StepProjection,
};
use tether_rbd::{Data, Model};

use super::tasks::TaskSetup;

/// Baumgarte's α = β (1/s): critically damped constraint dynamics `Φ̈ + 2αΦ̇ + α²Φ = 0`.
pub const BAUMGARTE_RATE: f64 = 10.0;

/// Joint positions `q`: the first components of every state (PUMA 560).
const NQ: usize = 6;

/// Step limit of every run: a hundred times what the slowest successful run here needs, so a
/// run that stalls at tiny steps fails in seconds instead of minutes (its row says so).
pub const MAX_STEPS: usize = 20_000;

/// A model + formulation + integrator combination (one row family of Table 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Descriptor model, ODASSL.
    Odassl,
    /// Descriptor model, GGL with BDF.
    Ggl,
    /// Descriptor model, index 1 + Baumgarte with BDF.
    Baumgarte,
    /// Reduced model, Dormand–Prince 5(4).
    Dopri5,
    /// Reduced model, Adams–Bashforth–Moulton.
    Abm,
    /// Reduced model, BDF.
    Bdf,
    /// [`Method::Odassl`] with the derivative hooks hidden: finite-difference matrices.
    OdasslFiniteDifferences,
    /// [`Method::Ggl`] with the derivative hooks hidden: finite-difference matrices.
    GglFiniteDifferences,
    /// [`Method::Baumgarte`] with the derivative hooks hidden: a finite-difference Jacobian.
    BaumgarteFiniteDifferences,
    /// [`Method::Bdf`] with the reduced model's Jacobian hidden: finite differences.
    BdfFiniteDifferences,
}

impl Method {
    /// All methods: descriptor first, as in Table 3.
    pub const ALL: [Method; 6] = [
        Method::Odassl,
        Method::Ggl,
        Method::Baumgarte,
        Method::Dopri5,
        Method::Abm,
        Method::Bdf,
    ];

    /// The formulations that form iteration matrices, run again at Table 3's tolerances with
    /// finite-difference matrices for comparison (not in the sweeps or the figures).
    pub const FINITE_DIFFERENCES: [Method; 4] = [
        Method::OdasslFiniteDifferences,
        Method::GglFiniteDifferences,
        Method::BaumgarteFiniteDifferences,
        Method::BdfFiniteDifferences,
    ];

    /// Identifier in `table3.json`.
    pub fn name(self) -> &'static str {
        match self {
            Method::OdasslFiniteDifferences => "odassl_fd",
            Method::GglFiniteDifferences => "ggl_fd",
            Method::BaumgarteFiniteDifferences => "baumgarte_fd",
            Method::BdfFiniteDifferences => "bdf_fd",
            Method::Odassl => "odassl",
            Method::Ggl => "ggl",
            Method::Baumgarte => "baumgarte",
            Method::Dopri5 => "dopri5",
            Method::Abm => "abm",
            Method::Bdf => "bdf",
        }
    }

    /// `"descriptor"` or `"reduced"`.
    pub fn model(self) -> &'static str {
        match self {
            Method::Odassl
            | Method::Ggl
            | Method::Baumgarte
            | Method::OdasslFiniteDifferences
            | Method::GglFiniteDifferences
            | Method::BaumgarteFiniteDifferences => "descriptor",
            _ => "reduced",
        }
    }

    /// Whether this is a descriptor-model method.
    pub fn is_descriptor(self) -> bool {
        self.model() == "descriptor"
    }

    /// Formulation and integrator, in words.
    pub fn integrator(self) -> &'static str {
        match self {
            Method::Odassl => "overdetermined (q,v) + ODASSL (BDF, constrained Gauss-Newton)",
            Method::Ggl => "GGL index 2 (q,v,λ,μ) + BDF-DAE (IDA-style)",
            Method::OdasslFiniteDifferences => "as odassl, finite-difference matrices",
            Method::GglFiniteDifferences => "as ggl, finite-difference matrices",
            Method::BaumgarteFiniteDifferences => "as baumgarte, finite-difference Jacobian",
            Method::BdfFiniteDifferences => "as bdf, finite-difference Jacobian",
            Method::Baumgarte => "index 1 + Baumgarte α=β=10/s + BDF",
            Method::Dopri5 => "ODE (q,q̇) + Dormand-Prince 5(4)",
            Method::Abm => "ODE (q,q̇) + Adams-Bashforth-Moulton",
            Method::Bdf => "ODE (q,q̇) + BDF (IDA-style)",
        }
    }
}

/// Relative and absolute tolerance of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance (every component but `q` when `rtol_q` is given).
    pub rtol: f64,
    /// Absolute tolerance (every component).
    pub atol: f64,
    /// Relative tolerance of the joint positions `q` (descriptor model only; `None`: `rtol`).
    pub rtol_q: Option<f64>,
}

/// Table 3's descriptor-model tolerances: rtol 1e-8, on q 1e-10, atol 1e-7.
pub const PAPER_DESCRIPTOR: Tolerance = Tolerance {
    rtol: 1e-8,
    atol: 1e-7,
    rtol_q: Some(1e-10),
};

/// Table 3's reduced-model (LSODE) tolerances: rtol 1e-6, atol 1e-8.
pub const PAPER_REDUCED: Tolerance = Tolerance {
    rtol: 1e-6,
    atol: 1e-8,
    rtol_q: None,
};

/// The paper's tolerances for `method`.
pub fn paper_tolerance(method: Method) -> Tolerance {
    if method.is_descriptor() {
        PAPER_DESCRIPTOR
    } else {
        PAPER_REDUCED
    }
}

/// Records the constraint residuals at every accepted step; leaves the state unchanged.
#[derive(Debug)]
pub struct StepMonitor {
    model: Arc<Model>,
    data: Data,
    stack: ConstraintStack,
    constraints: ConstraintData,
    /// Largest `‖Φ(q)‖∞` over the accepted steps.
    pub max_position: f64,
    /// Largest `‖G(q) v‖∞` over the accepted steps.
    pub max_velocity: f64,
}

impl StepMonitor {
    /// A monitor for the task's constraint stack.
    ///
    /// # Errors
    /// Set-up errors, as text.
    pub fn new(setup: &TaskSetup) -> Result<Self, String> {
        let stack = setup.stack()?;
        Ok(Self {
            model: Arc::clone(&setup.model),
            data: Data::new(&setup.model),
            constraints: stack.data(),
            stack,
            max_position: 0.0,
            max_velocity: 0.0,
        })
    }
}

impl StepProjection for StepMonitor {
    fn project(&mut self, t: f64, y: &mut [f64], _: &mut SolverStats) -> Result<(), DaeError> {
        let n = self.model.nv();
        let (q, v) = (&y[..n], &y[n..2 * n]);
        let c = self
            .stack
            .evaluate(&self.model, &mut self.data, &mut self.constraints, t, q, v)
            .map_err(|e| DaeError::Callback {
                callback: "StepMonitor",
                t,
                source: EvalError::from_source(e),
            })?;
        self.max_position = self.max_position.max(c.residual().amax());
        let gv = c.jacobian() * nalgebra::DVector::from_column_slice(v);
        self.max_velocity = self.max_velocity.max(gv.amax());
        Ok(())
    }
}

impl StepMonitor {
    /// Records the residuals of every output of `solution` (as if they were steps).
    ///
    /// # Errors
    /// Constraint evaluation errors, as text.
    pub fn record_outputs(&mut self, solution: &Solution) -> Result<(), String> {
        let mut stats = SolverStats::default();
        for k in 0..solution.len() {
            let mut y = solution.state(k).to_vec();
            self.project(solution.t[k], &mut y, &mut stats)
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

/// One integration, repeatable: the problem and solver are owned by the closure.
type Solver = Box<dyn FnMut(&mut dyn StepProjection) -> SolveResult>;

/// What a row's runs produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The last solution (outputs are `(q, v, …)`, only the first 12 entries are used), or the
    /// partial solution of a failure.
    pub solution: Solution,
    /// The failure, if any, as text.
    pub error: Option<String>,
    /// Wall times of the timed solves (s).
    pub wall_s: Vec<f64>,
    /// `‖Φ‖∞` and `‖G v‖∞` maxima over accepted steps (monitored solve).
    pub step_residuals: Option<(f64, f64)>,
    /// `odassl` only: `‖Φ‖∞` and `‖G v‖∞` maxima over the outputs of extra solves without
    /// output projection (the interpolant), for contrast.
    pub interpolated_residuals: Option<(f64, f64)>,
    /// `odassl` only: wall times (s) of `runs` timed solves without output projection.
    pub wall_s_unprojected: Vec<f64>,
}

/// BDF options for a state of `n` components whose first [`NQ`] are `q`.
fn bdf_options(tol: Tolerance, n: usize, suppress_algebraic: bool) -> BdfOptions {
    let rtol_vec = tol.rtol_q.map(|rq| {
        let mut r = vec![tol.rtol; n];
        r[..NQ].fill(rq);
        r
    });
    BdfOptions {
        rtol: tol.rtol,
        atol: tol.atol,
        atol_vec: Some(vec![tol.atol; n]),
        rtol_vec,
        suppress_algebraic,
        max_steps: MAX_STEPS,
        ..Default::default()
    }
}

/// The solver of a row; `project_output` is the [`OdasslOptions::project_output`] of `odassl`.
fn build(
    method: Method,
    setup: &TaskSetup,
    tol: Tolerance,
    project_output: bool,
) -> Result<Solver, String> {
    let e = |e: DaeError| e.to_string();
    Ok(match method {
        Method::Odassl => odassl(setup.descriptor()?, setup, tol, project_output)?,
        Method::OdasslFiniteDifferences => odassl(
            WithoutDerivatives(setup.descriptor()?),
            setup,
            tol,
            project_output,
        )?,
        Method::Ggl => ggl(setup.descriptor()?, setup, tol)?,
        Method::GglFiniteDifferences => ggl(WithoutDerivatives(setup.descriptor()?), setup, tol)?,
        Method::Baumgarte => baumgarte(setup.descriptor()?, setup, tol)?,
        Method::BaumgarteFiniteDifferences => {
            baumgarte(WithoutDerivatives(setup.descriptor()?), setup, tol)?
        }
        Method::Dopri5 => {
            let options = Dopri5Options {
                max_steps: MAX_STEPS,
                ..Dopri5Options::with_tolerances(tol.rtol, tol.atol)
            };
            let solver = Dopri5::new(options).map_err(e)?;
            ode_solver(setup.reduced()?, solver, setup)?
        }
        Method::Abm => {
            let options = AbmOptions {
                max_steps: MAX_STEPS,
                ..AbmOptions::with_tolerances(tol.rtol, tol.atol)
            };
            let solver = Abm::new(options).map_err(e)?;
            ode_solver(setup.reduced()?, solver, setup)?
        }
        Method::Bdf => {
            let solver = Bdf::new(bdf_options(tol, 12, false)).map_err(e)?;
            ode_solver(setup.reduced()?, solver, setup)?
        }
        Method::BdfFiniteDifferences => {
            let solver = Bdf::new(bdf_options(tol, 12, false)).map_err(e)?;
            ode_solver(WithoutJacobian(setup.reduced()?), solver, setup)?
        }
    })
}

/// The solver of the ODE `problem` (the reduced model or index 1 + Baumgarte) with `solver`,
/// from the task's start.
fn ode_solver<P, I>(mut problem: P, mut solver: I, setup: &TaskSetup) -> Result<Solver, String>
where
    P: OdeSystem + 'static,
    I: OdeIntegrator<P> + 'static,
{
    let t_out = setup.output_times();
    let y0 = setup.start_state(&mut setup.feed_forward()?)?;
    Ok(Box::new(move |p| {
        solver.solve_with_projection(&mut problem, 0.0, &y0, &t_out, p)
    }))
}

/// Index 1 + Baumgarte (α = β = [`BAUMGARTE_RATE`]) of `system` with the BDF.
fn baumgarte<S: MechanicalSystem + 'static>(
    system: S,
    setup: &TaskSetup,
    tol: Tolerance,
) -> Result<Solver, String> {
    let e = |e: DaeError| e.to_string();
    let baumgarte = Baumgarte {
        alpha: BAUMGARTE_RATE,
        beta: BAUMGARTE_RATE,
    };
    let problem = Index1Ode::with_baumgarte(system, baumgarte).map_err(e)?;
    let solver = Bdf::new(bdf_options(tol, 12, false)).map_err(e)?;
    ode_solver(problem, solver, setup)
}

/// The `odassl` solver of `system` (the task's descriptor system, its hooks possibly hidden).
fn odassl<S: MechanicalSystem + 'static>(
    system: S,
    setup: &TaskSetup,
    tol: Tolerance,
    project_output: bool,
) -> Result<Solver, String> {
    let t_out = setup.output_times();
    let e = |e: DaeError| e.to_string();
    let mut problem = OverdeterminedMechanical::new(system);
    let y0 = setup.start_state(&mut setup.feed_forward()?)?;
    let (mut y, mut yp) = (vec![0.0; 12], vec![0.0; 12]);
    problem
        .consistent_derivative(0.0, &y0[..6], &y0[6..], &mut y, &mut yp)
        .map_err(e)?;
    let options = OdasslOptions {
        bdf: bdf_options(tol, 12, false),
        project_output,
        ..Default::default()
    };
    let mut solver = Odassl::new(options).map_err(e)?;
    Ok(Box::new(move |p| {
        solver.solve_with_projection(&mut problem, 0.0, &y, &yp, &t_out, p)
    }))
}

/// The `ggl` solver of `system` (as [`odassl`]).
fn ggl<S: MechanicalSystem + 'static>(
    system: S,
    setup: &TaskSetup,
    tol: Tolerance,
) -> Result<Solver, String> {
    let t_out = setup.output_times();
    let e = |e: DaeError| e.to_string();
    let m = system.m();
    let mut problem = GglDae::new(system);
    let y0 = setup.start_state(&mut setup.feed_forward()?)?;
    let dim = 12 + 2 * m;
    let (mut y, mut yp) = (vec![0.0; dim], vec![0.0; dim]);
    problem
        .consistent_derivative(0.0, &y0[..6], &y0[6..], &mut y, &mut yp)
        .map_err(e)?;
    // λ, μ are index-2 variables: their Newton and error weights scale with h.
    let options = BdfOptions {
        variable_index: Some(problem.variable_index()),
        ..bdf_options(tol, dim, true)
    };
    let mut solver = BdfDae::new(options).map_err(e)?;
    Ok(Box::new(move |p| {
        solver.solve_with_projection(&mut problem, 0.0, &y, &yp, &t_out, p)
    }))
}

/// Runs `method` on `setup` at `tol`: one monitored solve, then `runs` timed solves.
///
/// Set-up failures and solver failures are returned inside the outcome (`error`), never as a
/// missing row.
pub fn run(method: Method, setup: &TaskSetup, tol: Tolerance, runs: usize) -> RunOutcome {
    let fail = |error: String| RunOutcome {
        solution: Solution::new(12),
        error: Some(error),
        wall_s: Vec::new(),
        step_residuals: None,
        interpolated_residuals: None,
        wall_s_unprojected: Vec::new(),
    };
    let mut solver = match build(method, setup, tol, true) {
        Ok(s) => s,
        Err(e) => return fail(format!("set-up: {e}")),
    };
    let mut monitor = match StepMonitor::new(setup) {
        Ok(m) => m,
        Err(e) => return fail(format!("set-up: {e}")),
    };
    let first = solver(&mut monitor);
    let step_residuals = Some((monitor.max_position, monitor.max_velocity));
    let mut solution = match first {
        Ok(sol) => sol,
        Err(f) => {
            return RunOutcome {
                solution: f.partial,
                error: Some(f.error.to_string()),
                wall_s: Vec::new(),
                step_residuals,
                interpolated_residuals: None,
                wall_s_unprojected: Vec::new(),
            }
        }
    };
    let mut wall_s = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        let result = solver(&mut NoProjection);
        wall_s.push(start.elapsed().as_secs_f64());
        match result {
            Ok(sol) => solution = sol,
            Err(f) => {
                return RunOutcome {
                    solution: f.partial,
                    error: Some(format!("timed run: {}", f.error)),
                    wall_s,
                    step_residuals,
                    interpolated_residuals: None,
                    wall_s_unprojected: Vec::new(),
                }
            }
        }
    }
    let (interpolated_residuals, wall_s_unprojected) =
        if matches!(method, Method::Odassl | Method::OdasslFiniteDifferences) {
            match interpolated(method, setup, tol, runs) {
                Ok((r, w)) => (Some(r), w),
                Err(e) => {
                    return RunOutcome {
                        solution,
                        error: Some(format!("solve without output projection: {e}")),
                        wall_s,
                        step_residuals,
                        interpolated_residuals: None,
                        wall_s_unprojected: Vec::new(),
                    }
                }
            }
        } else {
            (None, Vec::new())
        };
    RunOutcome {
        solution,
        error: None,
        wall_s,
        step_residuals,
        interpolated_residuals,
        wall_s_unprojected,
    }
}

/// Max `‖Φ‖∞`, `‖G v‖∞` over the outputs of an `odassl` solve without output projection, and
/// the wall times of `runs` such solves.
fn interpolated(
    method: Method,
    setup: &TaskSetup,
    tol: Tolerance,
    runs: usize,
) -> Result<((f64, f64), Vec<f64>), String> {
    let mut solver = build(method, setup, tol, false)?;
    let solution = solver(&mut NoProjection).map_err(|f| f.error.to_string())?;
    let mut wall = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        let r = solver(&mut NoProjection);
        wall.push(start.elapsed().as_secs_f64());
        r.map_err(|f| f.error.to_string())?;
    }
    let mut monitor = StepMonitor::new(setup)?;
    monitor.record_outputs(&solution)?;
    Ok(((monitor.max_position, monitor.max_velocity), wall))
}

/// Mean wall time (s) of one evaluation of the input τ_d(t) (Newton IK on the tool placement
/// and the reduced inverse dynamics) over `n` evenly spaced times in [0, t_end]: the part of
/// every right-hand side that is the same for all models and integrators.
///
/// # Errors
/// Set-up and IK errors, as text.
pub fn input_cost(setup: &TaskSetup, n: usize) -> Result<f64, String> {
    use tether_constrained::TorqueInput;
    let mut input = setup.feed_forward()?;
    let (q, v, mut tau) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    let start = Instant::now();
    for k in 0..n {
        let t = setup.t_end * k as f64 / n.max(1) as f64;
        input
            .torque(t, &q, &v, &mut tau)
            .map_err(|e| e.to_string())?;
    }
    Ok(start.elapsed().as_secs_f64() / n.max(1) as f64)
}

/// Median of `x` (`None` if empty).
pub fn median(x: &[f64]) -> Option<f64> {
    if x.is_empty() {
        return None;
    }
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    let k = s.len() / 2;
    Some(if s.len() % 2 == 1 {
        s[k]
    } else {
        0.5 * (s[k - 1] + s[k])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_even_and_empty() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn methods_are_named_and_grouped() {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        assert_eq!(
            names,
            ["odassl", "ggl", "baumgarte", "dopri5", "abm", "bdf"]
        );
        assert_eq!(Method::ALL.iter().filter(|m| m.is_descriptor()).count(), 3);
        assert_eq!(paper_tolerance(Method::Bdf), PAPER_REDUCED);
        assert_eq!(paper_tolerance(Method::Odassl), PAPER_DESCRIPTOR);
    }

    #[test]
    fn rtol_q_reaches_the_positions_only() {
        let o = bdf_options(PAPER_DESCRIPTOR, 16, false);
        let r = o
            .rtol_vec
            .expect("rtol_vec for the paper's descriptor tolerances");
        assert_eq!(r.len(), 16);
        assert!(r[..6].iter().all(|&x| x == 1e-10));
        assert!(r[6..].iter().all(|&x| x == 1e-8));
        assert_eq!((o.rtol, o.atol), (1e-8, 1e-7));
        assert_eq!(bdf_options(PAPER_REDUCED, 12, false).rtol_vec, None);
    }
}
