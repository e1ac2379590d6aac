//! Saddle-point solve, projection and consistent initialisation of the mechanical formulations
//! on the Cartesian pendulum and double pendulum, and their long runs; the implicit
//! integrators use finite-difference iteration matrices here (the systems' derivative hooks
//! hidden, [`WithoutDerivatives`]; the analytic ones: `tests/mechanical_derivatives.rs`).

#[path = "support/fixtures.rs"]
mod fixtures;

use faer::Mat;
use fixtures::{output_times, pendulum_position_error};
use proptest::prelude::*;
use tether_dae::dopri5::{Dopri5, Dopri5Options};
use tether_dae::mechanical::{
    consistent_initial_values, Baumgarte, CoordinateProjection, GglDae, Index1Ode, Index3Dae,
    MechanicalWorkspace, OverdeterminedMechanical, ProjectionOptions,
};
use tether_dae::prelude::*;
use tether_dae::problems::double_pendulum::{DoublePendulumAngleOde, PlanarDoublePendulum};
use tether_dae::problems::pendulum::{PendulumAngleOde, PlanarPendulum};
use tether_dae::problems::WithoutDerivatives;
use tether_dae::{
    BdfDae, BdfOptions, DaeError, EvalResult, MechanicalSystem, Odassl, OdasslOptions, OdeSystem,
    Solution, SolverStats, StepProjection,
};

fn pendulum() -> PlanarPendulum {
    PlanarPendulum::new(1.0, 1.0, 9.81).unwrap()
}

fn double_pendulum() -> PlanarDoublePendulum {
    PlanarDoublePendulum::new([1.0, 1.5], [1.0, 0.7], 9.81).unwrap()
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

#[test]
fn pendulum_index1_accelerations_match_the_angle_ode() {
    let p = pendulum();
    let (theta, omega) = (0.9, -1.7);
    let (q, v) = p.state_from_angle(theta, omega);
    let mut ode = Index1Ode::new(p);
    let y = [q[0], q[1], v[0], v[1]];
    let mut dy = [0.0; 4];
    ode.rhs(0.0, &y, &mut dy).unwrap();
    let mut angle = PendulumAngleOde::of(&p);
    let mut da = [0.0; 2];
    angle.rhs(0.0, &[theta, omega], &mut da).unwrap();
    let l = p.length();
    let (s, c) = theta.sin_cos();
    let ax = l * (c * da[1] - s * omega * omega);
    let ay = l * (s * da[1] + c * omega * omega);
    assert!((dy[2] - ax).abs() < 1e-13, "{} vs {ax}", dy[2]);
    assert!((dy[3] - ay).abs() < 1e-13, "{} vs {ay}", dy[3]);
    // Rod tension: λ G = m (a − g) along the rod, λ = −m (g cos θ + ℓ ω²)/(2ℓ²)·ℓ … check sign
    // through the dynamics instead: M v̇ − f = Gᵀ λ.
    let mut lambda = [0.0];
    ode.multipliers(0.0, &y, &mut lambda).unwrap();
    assert!((dy[2] - 2.0 * q[0] * lambda[0]).abs() < 1e-13);
    assert!((dy[3] + 9.81 - 2.0 * q[1] * lambda[0]).abs() < 1e-13);
}

#[test]
fn double_pendulum_index1_accelerations_match_the_angle_ode() {
    let p = double_pendulum();
    let (theta, omega) = ([0.6, -0.4], [1.1, -0.3]);
    let (q, v) = p.state_from_angles(theta, omega);
    let mut ode = Index1Ode::new(p);
    let y: Vec<f64> = q.iter().chain(&v).copied().collect();
    let mut dy = [0.0; 8];
    ode.rhs(0.0, &y, &mut dy).unwrap();
    // Differentiate the angle solution numerically: a(t) from the angle ODE's state map.
    let mut angle = DoublePendulumAngleOde::of(&p);
    let mut da = [0.0; 4];
    angle
        .rhs(0.0, &[theta[0], theta[1], omega[0], omega[1]], &mut da)
        .unwrap();
    let h = 1e-6;
    let (_, v_plus) = p.state_from_angles(
        [theta[0] + h * omega[0], theta[1] + h * omega[1]],
        [omega[0] + h * da[2], omega[1] + h * da[3]],
    );
    let (_, v_minus) = p.state_from_angles(
        [theta[0] - h * omega[0], theta[1] - h * omega[1]],
        [omega[0] - h * da[2], omega[1] - h * da[3]],
    );
    for i in 0..4 {
        let a = (v_plus[i] - v_minus[i]) / (2.0 * h);
        assert!(
            (dy[4 + i] - a).abs() < 1e-6,
            "component {i}: {} vs {a}",
            dy[4 + i]
        );
    }
}

#[test]
fn rank_deficient_constraints_are_a_typed_error() {
    let mut p = pendulum();
    let mut ws = MechanicalWorkspace::for_system(&p);
    let (mut vdot, mut lambda) = ([0.0; 2], [0.0]);
    let err = ws
        .accelerations(
            &mut p,
            0.0,
            &[0.0, 0.0],
            &[0.0, 0.0],
            None,
            &mut vdot,
            &mut lambda,
        )
        .unwrap_err();
    assert!(matches!(
        err,
        DaeError::RankDeficientConstraints { rows: 1, rank: 0 }
    ));
    // Second mass on top of the first: the second rod's row of G vanishes.
    let mut d = double_pendulum();
    let mut ws = MechanicalWorkspace::for_system(&d);
    let (mut vdot, mut lambda) = ([0.0; 4], [0.0; 2]);
    let err = ws
        .accelerations(
            &mut d,
            0.0,
            &[0.6, -0.8, 0.6, -0.8],
            &[0.0; 4],
            None,
            &mut vdot,
            &mut lambda,
        )
        .unwrap_err();
    assert!(matches!(
        err,
        DaeError::RankDeficientConstraints { rows: 2, rank: 1 }
    ));
}

#[test]
fn consistent_initialisation_corrects_a_perturbed_start_and_reports_it() {
    let mut p = double_pendulum();
    let (q, v) = p.state_from_angles([0.5, 1.0], [0.2, -0.4]);
    let q0 = [q[0] + 0.03, q[1] - 0.02, q[2] + 0.05, q[3] + 0.01];
    let v0 = [v[0] + 0.1, v[1], v[2] - 0.2, v[3] + 0.3];
    let state =
        consistent_initial_values(&mut p, 0.0, &q0, &v0, &ProjectionOptions::default()).unwrap();
    let r = state.report;
    println!("consistent initialisation: {r:?}");
    assert!(r.corrected());
    assert!(r.position_residual_before > 1e-2 && r.velocity_residual_before > 1e-2);
    assert!(r.position_residual_after <= 1e-13 && r.velocity_residual_after <= 1e-13);
    assert!(r.position_correction > 1e-3 && r.position_correction < 0.1);
    assert!(r.velocity_correction > 1e-3);
    // v̇₀, λ₀ solve the index-1 system at the corrected state.
    let mut ws = MechanicalWorkspace::for_system(&p);
    let (mut vdot, mut lambda) = ([0.0; 4], [0.0; 2]);
    ws.accelerations(
        &mut p,
        0.0,
        &state.q,
        &state.v,
        None,
        &mut vdot,
        &mut lambda,
    )
    .unwrap();
    assert_eq!(state.vdot, vdot.to_vec());
    assert_eq!(state.lambda, lambda.to_vec());
    // A consistent start is left as it is.
    let again =
        consistent_initial_values(&mut p, 0.0, &state.q, &state.v, &Default::default()).unwrap();
    assert_eq!(again.q, state.q);
    assert!(
        max_abs(
            &again
                .v
                .iter()
                .zip(&state.v)
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>()
        ) < 1e-15
    );
}

#[test]
fn consistent_initialisation_rejects_an_impossible_start() {
    // At the pivot the rod direction is undefined: G = 0.
    let mut p = pendulum();
    let err = consistent_initial_values(&mut p, 0.0, &[0.0, 0.0], &[1.0, 0.0], &Default::default())
        .unwrap_err();
    match err {
        DaeError::InconsistentInitialValues { row, residual, .. } => {
            assert_eq!(row, 0);
            assert!((residual - 1.0).abs() < 1e-15, "residual {residual}");
        }
        other => panic!("unexpected error {other:?}"),
    }
    // Φ(x) = eˣ has no root although G = eˣ never loses rank: Gauss–Newton cannot converge.
    let mut no_root = Unreachable;
    let err = consistent_initial_values(&mut no_root, 0.0, &[0.0], &[0.0], &Default::default())
        .unwrap_err();
    match err {
        DaeError::InconsistentInitialValues { row, residual, .. } => {
            assert_eq!(row, 0);
            assert!(residual > 1e-13 && residual < 1e-6, "residual {residual}");
        }
        other => panic!("unexpected error {other:?}"),
    }
}

/// A point on a line with the unsatisfiable constraint `eˣ = 0`.
struct Unreachable;

impl MechanicalSystem for Unreachable {
    fn n(&self) -> usize {
        1
    }
    fn m(&self) -> usize {
        1
    }
    fn mass_matrix(&mut self, _t: f64, _q: &[f64], mut mass: faer::MatMut<'_, f64>) -> EvalResult {
        mass[(0, 0)] = 1.0;
        Ok(())
    }
    fn forces(&mut self, _t: f64, _q: &[f64], _v: &[f64], f: &mut [f64]) -> EvalResult {
        f[0] = 0.0;
        Ok(())
    }
    fn constraint(&mut self, _t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        phi[0] = q[0].exp();
        Ok(())
    }
    fn constraint_jacobian(
        &mut self,
        _t: f64,
        q: &[f64],
        mut g: faer::MatMut<'_, f64>,
    ) -> EvalResult {
        g[(0, 0)] = q[0].exp();
        Ok(())
    }
    fn gamma(&mut self, _t: f64, q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        gamma[0] = -q[0].exp() * v[0] * v[0];
        Ok(())
    }
}

fn state_strategy() -> impl Strategy<Value = ([f64; 2], [f64; 2], [f64; 4], [f64; 4])> {
    (
        prop::array::uniform2(-3.0..3.0f64),
        prop::array::uniform2(-2.0..2.0f64),
        prop::array::uniform4(-0.05..0.05f64),
        prop::array::uniform4(-0.5..0.5f64),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn projection_lands_on_both_manifolds_and_is_idempotent(
        (theta, omega, dq, dv) in state_strategy()
    ) {
        let mut d = double_pendulum();
        let (q, v) = d.state_from_angles(theta, omega);
        let mut q: Vec<f64> = q.iter().zip(&dq).map(|(a, b)| a + b).collect();
        let mut v: Vec<f64> = v.iter().zip(&dv).map(|(a, b)| a + b).collect();
        let mut ws = MechanicalWorkspace::for_system(&d);
        let mut stats = SolverStats::default();
        let options = ProjectionOptions::default();
        ws.project(&mut d, 0.0, &mut q, &mut v, &options, &mut stats).unwrap();
        let (phi, gv) = ws.residual_norms(&mut d, 0.0, &q, &v).unwrap();
        prop_assert!(phi <= 1e-12, "|Phi| = {phi:e}");
        prop_assert!(gv <= 1e-12, "|G v| = {gv:e}");
        let (q1, v1) = (q.clone(), v.clone());
        ws.project(&mut d, 0.0, &mut q, &mut v, &options, &mut stats).unwrap();
        prop_assert_eq!(&q, &q1);
        let dv2 = max_abs(&v.iter().zip(&v1).map(|(a, b)| a - b).collect::<Vec<_>>());
        prop_assert!(dv2 <= 1e-14, "second projection moved v by {dv2:e}");
        prop_assert_eq!(stats.projections, 2);
        prop_assert!(stats.gauss_newton_iterations >= 1);
    }

    #[test]
    fn pendulum_projection_is_the_radial_minimal_correction(
        angle in -3.1..3.1f64, radius in 0.9..1.1f64
    ) {
        let mut p = pendulum();
        let mut q = [radius * angle.sin(), -radius * angle.cos()];
        let mut v = [0.3, 0.2];
        let mut ws = MechanicalWorkspace::for_system(&p);
        let options = ProjectionOptions::default();
        ws.project(&mut p, 0.0, &mut q, &mut v, &options, &mut SolverStats::default()).unwrap();
        prop_assert!((q[0] - angle.sin()).abs() <= 1e-12);
        prop_assert!((q[1] + angle.cos()).abs() <= 1e-12);
    }

    #[test]
    fn kkt_solution_satisfies_both_block_rows(
        (theta, omega, dq, dv) in state_strategy()
    ) {
        let mut d = double_pendulum();
        let (q, v) = d.state_from_angles(theta, omega);
        // Off-manifold states too: the saddle-point system is solvable wherever G has full rank.
        let q: Vec<f64> = q.iter().zip(&dq).map(|(a, b)| a + b).collect();
        let v: Vec<f64> = v.iter().zip(&dv).map(|(a, b)| a + b).collect();
        let mut ws = MechanicalWorkspace::for_system(&d);
        let (mut vdot, mut lambda) = ([0.0; 4], [0.0; 2]);
        ws.accelerations(&mut d, 0.0, &q, &v, None, &mut vdot, &mut lambda).unwrap();
        let mut g = Mat::<f64>::zeros(2, 4);
        let mut mass = Mat::<f64>::zeros(4, 4);
        let (mut gamma, mut f) = ([0.0; 2], [0.0; 4]);
        d.constraint_jacobian(0.0, &q, g.as_mut()).unwrap();
        d.mass_matrix(0.0, &q, mass.as_mut()).unwrap();
        d.gamma(0.0, &q, &v, &mut gamma).unwrap();
        d.forces(0.0, &q, &v, &mut f).unwrap();
        for i in 0..2 {
            let gvdot: f64 = (0..4).map(|j| g[(i, j)] * vdot[j]).sum();
            prop_assert!((gvdot - gamma[i]).abs() <= 1e-12 * (1.0 + gamma[i].abs()));
        }
        for j in 0..4 {
            let r = (0..4).map(|k| mass[(j, k)] * vdot[k]).sum::<f64>()
                - f[j]
                - (0..2).map(|i| g[(i, j)] * lambda[i]).sum::<f64>();
            prop_assert!(r.abs() <= 1e-11, "row {j}: {r:e}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The formulations integrated over 100 s.

const T_END: f64 = 100.0;
const SAMPLE: f64 = 0.01;

/// Wraps an optional coordinate projection and records `‖Φ‖_∞`, `‖G v + Φ_t‖_∞` of every
/// accepted step's state after it (`q = y[..n]`, `v = y[n..2n]`).
struct StepRecorder<S> {
    system: S,
    workspace: MechanicalWorkspace,
    inner: Option<CoordinateProjection<S>>,
    max_phi: f64,
    max_gv: f64,
}

impl<S: MechanicalSystem + Clone> StepRecorder<S> {
    /// Records the steps of `system`, projecting them first when `project` is set.
    fn new(system: &S, project: bool) -> Self {
        let inner = project.then(|| CoordinateProjection::new(system.clone(), Default::default()));
        Self {
            workspace: MechanicalWorkspace::for_system(system),
            system: system.clone(),
            inner: inner.map(Result::unwrap),
            max_phi: 0.0,
            max_gv: 0.0,
        }
    }
}

impl<S: MechanicalSystem> StepProjection for StepRecorder<S> {
    fn project(&mut self, t: f64, y: &mut [f64], stats: &mut SolverStats) -> Result<(), DaeError> {
        if let Some(inner) = &mut self.inner {
            inner.project(t, y, stats)?;
        }
        let n = self.system.n();
        let (phi, gv) =
            self.workspace
                .residual_norms(&mut self.system, t, &y[..n], &y[n..2 * n])?;
        self.max_phi = self.max_phi.max(phi);
        self.max_gv = self.max_gv.max(gv);
        Ok(())
    }
}

/// Residuals and energy over the output samples of a solution whose states start with `(q, v)`.
#[derive(Debug, Clone, Copy)]
struct Drift {
    /// max ‖Φ‖ over the output samples.
    phi: f64,
    /// max ‖G v + Φ_t‖ over the output samples.
    gv: f64,
    /// ‖Φ‖ at the sample nearest 10 s and at the end.
    phi_10: f64,
    phi_end: f64,
    /// max |E(t) − E(0)| / |E(0)|.
    energy: f64,
}

/// The two systems of the 100 s runs, each started from rest.
trait Swinging: MechanicalSystem + Clone {
    const NAME: &'static str;
    /// The system and its start `y0 = (q, v)`.
    fn start() -> (Self, Vec<f64>);
    /// Kinetic plus potential energy.
    fn energy_at(&self, q: &[f64], v: &[f64]) -> f64;
}

impl Swinging for PlanarPendulum {
    const NAME: &'static str = "pendulum";
    fn start() -> (Self, Vec<f64>) {
        let p = pendulum();
        let (q, v) = p.state_from_angle(1.0, 0.0);
        (p, [q, v].concat())
    }
    fn energy_at(&self, q: &[f64], v: &[f64]) -> f64 {
        self.energy(q, v)
    }
}

impl Swinging for PlanarDoublePendulum {
    const NAME: &'static str = "double pendulum";
    fn start() -> (Self, Vec<f64>) {
        let d = double_pendulum();
        let (q, v) = d.state_from_angles([1.0, 0.5], [0.0, 0.0]);
        (d, q.iter().chain(&v).copied().collect())
    }
    fn energy_at(&self, q: &[f64], v: &[f64]) -> f64 {
        self.energy(q, v)
    }
}

/// The drift of `sol` from the start `y0` of `system`.
fn drift<S: Swinging>(system: &S, y0: &[f64], sol: &Solution) -> Drift {
    let mut system = system.clone();
    let n = system.n();
    let e0 = system.energy_at(&y0[..n], &y0[n..]);
    let mut ws = MechanicalWorkspace::for_system(&system);
    let mut d = Drift {
        phi: 0.0,
        gv: 0.0,
        phi_10: 0.0,
        phi_end: 0.0,
        energy: 0.0,
    };
    for k in 0..sol.len() {
        let y = sol.state(k);
        let (q, v) = (&y[..n], &y[n..2 * n]);
        let (phi, gv) = ws.residual_norms(&mut system, sol.t[k], q, v).unwrap();
        d.phi = d.phi.max(phi);
        d.gv = d.gv.max(gv);
        d.energy = d.energy.max((system.energy_at(q, v) - e0).abs() / e0.abs());
        if (sol.t[k] - 10.0).abs() < 0.5 * SAMPLE {
            d.phi_10 = phi;
        }
        d.phi_end = phi;
    }
    d
}

fn dopri(tol: f64) -> Dopri5 {
    Dopri5::new(Dopri5Options::with_tolerances(tol, tol)).unwrap()
}

/// Index 1 (with `baumgarte` stabilisation if given; with coordinate projection after every
/// step if `project`) by DOPRI5 at `tol` from `y0 = (q, v)` to `t_end`, outputs every
/// [`SAMPLE`]: the solution and the recorded step residuals.
fn index1<S: MechanicalSystem + Clone>(
    system: &S,
    y0: &[f64],
    (baumgarte, project): (Option<Baumgarte>, bool),
    tol: f64,
    t_end: f64,
) -> (Solution, StepRecorder<S>) {
    let mut ode = match baumgarte {
        Some(b) => Index1Ode::with_baumgarte(system.clone(), b).unwrap(),
        None => Index1Ode::new(system.clone()),
    };
    let mut recorder = StepRecorder::new(system, project);
    let sol = dopri(tol)
        .solve_with_projection(&mut ode, 0.0, y0, &output_times(t_end), &mut recorder)
        .unwrap();
    (sol, recorder)
}

/// GGL by the BDF at 1e-8 ([`dae_options`]) from the consistent `(q, v)` to `t_end`, with the
/// finite-difference iteration matrix.
fn ggl<S: MechanicalSystem + Clone>(
    system: &S,
    (q, v): (&[f64], &[f64]),
    t_end: f64,
) -> (Solution, StepRecorder<S>) {
    let (n, m) = (system.n(), system.m());
    let mut dae = GglDae::new(WithoutDerivatives(system.clone()));
    let (mut y, mut yp) = (vec![0.0; 2 * (n + m)], vec![0.0; 2 * (n + m)]);
    dae.consistent_derivative(0.0, q, v, &mut y, &mut yp)
        .unwrap();
    let bdf = BdfDae::new(dae_options(1e-8, 2 * n, 2 * (n + m))).unwrap();
    recorded_dae_run(bdf, &mut dae, (&y, &yp), system, t_end)
}

/// ODASSL at rtol = atol = 1e-8 from the consistent `(q, v)` to `t_end`, with finite-difference
/// iteration matrix and constraint Jacobian.
fn odassl<S: MechanicalSystem + Clone>(
    system: &S,
    (q, v): (&[f64], &[f64]),
    t_end: f64,
) -> (Solution, StepRecorder<S>) {
    let n = system.n();
    let mut dae = OverdeterminedMechanical::new(WithoutDerivatives(system.clone()));
    let (mut y, mut yp) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
    dae.consistent_derivative(0.0, q, v, &mut y, &mut yp)
        .unwrap();
    let options = OdasslOptions {
        bdf: BdfOptions::with_tolerances(1e-8, 1e-8),
        ..Default::default()
    };
    let odassl = Odassl::new(options).unwrap();
    recorded_dae_run(odassl, &mut dae, (&y, &yp), system, t_end)
}

/// `integrator` on the formulation `dae` of `system` from `(y, y')` to `t_end`, outputs every
/// [`SAMPLE`]: the solution and the recorded step residuals.
fn recorded_dae_run<S: MechanicalSystem + Clone, D>(
    mut integrator: impl DaeIntegrator<D>,
    dae: &mut D,
    (y, yp): (&[f64], &[f64]),
    system: &S,
    t_end: f64,
) -> (Solution, StepRecorder<S>) {
    let mut recorder = StepRecorder::new(system, false);
    let sol = integrator
        .solve_with_projection(dae, 0.0, y, yp, &output_times(t_end), &mut recorder)
        .unwrap();
    (sol, recorder)
}

/// Runs `run` on the system `S` from its start for [`T_END`], prints the step residuals and
/// the drift of the samples under `label`, and returns them.
fn long_run<S: Swinging>(
    label: &str,
    run: impl FnOnce(&S, &[f64]) -> (Solution, StepRecorder<S>),
) -> (Solution, StepRecorder<S>, Drift) {
    let (system, y0) = S::start();
    let (sol, recorder) = run(&system, &y0);
    let d = drift(&system, &y0, &sol);
    println!(
        "{}, {label}: steps |Phi| = {:.2e}, |Gv| = {:.2e}; samples {d:?}; {:?}",
        S::NAME,
        recorder.max_phi,
        recorder.max_gv,
        sol.stats
    );
    (sol, recorder, d)
}

#[test]
fn index1_with_projection_stays_on_both_manifolds_for_100_s() {
    fn check<S: Swinging>() {
        let (sol, rec, d) = long_run::<S>("index 1 + projection (DOPRI5 1e-8)", |s, y0| {
            index1(s, y0, (None, true), 1e-8, T_END)
        });
        let stats = sol.stats;
        assert!(rec.max_phi <= 1e-10 && rec.max_gv <= 1e-10, "{}", S::NAME);
        assert!(stats.projections == stats.steps && stats.gauss_newton_iterations > 0);
        assert!(d.energy <= 1e-5, "relative energy drift {:e}", d.energy);
    }
    check::<PlanarPendulum>();
    check::<PlanarDoublePendulum>();
}

#[test]
fn plain_index1_drifts_and_the_drift_grows_with_time() {
    fn check<S: Swinging>() -> Drift {
        let (_, _, d) = long_run::<S>("plain index 1 (DOPRI5 1e-8)", |s, y0| {
            index1(s, y0, (None, false), 1e-8, T_END)
        });
        assert!(d.phi_end > 2.0 * d.phi_10, "{}: no growth: {d:?}", S::NAME);
        d
    }
    let d = check::<PlanarPendulum>();
    assert!(d.phi_end > 1e-8, "expected visible drift at 100 s: {d:?}");
    check::<PlanarDoublePendulum>();
}

#[test]
fn baumgarte_keeps_the_drift_bounded_for_100_s() {
    fn check<S: Swinging>() {
        let b = Baumgarte {
            alpha: 10.0,
            beta: 10.0,
        };
        let (_, _, d) = long_run::<S>("Baumgarte a = b = 10 (DOPRI5 1e-8)", |s, y0| {
            index1(s, y0, (Some(b), false), 1e-8, T_END)
        });
        assert!(d.phi <= 1e-8 && d.gv <= 1e-7, "{}: {d:?}", S::NAME);
    }
    check::<PlanarPendulum>();
    check::<PlanarDoublePendulum>();
}

#[test]
fn ggl_keeps_the_drift_bounded_for_100_s() {
    fn check<S: Swinging>() {
        let (_, rec, d) = long_run::<S>("GGL (BDF 1e-8)", |s, y0| {
            let n = s.n();
            ggl(s, (&y0[..n], &y0[n..]), T_END)
        });
        // The constraints are equations of the corrector, met to the Newton tolerance: about
        // 10·tol for Φ and 100·tol for G v at tol = 1e-8, without growth in time.
        assert!(rec.max_phi <= 1e-6 && rec.max_gv <= 1e-6, "{}", S::NAME);
        assert!(d.phi <= 1e-6 && d.gv <= 1e-6, "{}: {d:?}", S::NAME);
    }
    check::<PlanarPendulum>();
    check::<PlanarDoublePendulum>();
}

#[test]
fn odassl_stays_on_both_manifolds_for_100_s() {
    fn check<S: Swinging>() {
        let name = S::NAME;
        let (sol, rec, d) = long_run::<S>("ODASSL (1e-8)", |s, y0| {
            let n = s.n();
            odassl(s, (&y0[..n], &y0[n..]), T_END)
        });
        let stats = sol.stats;
        assert!(rec.max_phi <= 1e-10 && rec.max_gv <= 1e-10, "{name}");
        // The iteration matrix is reused (measured 23 and 120 evaluations for 13521 and 24010
        // steps).
        assert!(10 * stats.jac_evals <= stats.steps, "{name}: {stats:?}");
        assert!(
            d.energy <= 1e-4,
            "{name}: relative energy drift {:e}",
            d.energy
        );
    }
    check::<PlanarPendulum>();
    check::<PlanarDoublePendulum>();
}

/// Tolerances of the DAE formulations: `tol` for `q, v`, [`MULTIPLIER_ATOL`] for the
/// multipliers (excluded from the error test; the value only enters the Newton convergence
/// test, which at 1e-8 cannot be met for them at small `h`: measured, the GGL double pendulum
/// then fails at t = 0 with Newton rate 1.0, unless the multipliers' Newton weights are scaled
/// by `h`: [`BdfOptions::variable_index`], `tests/bdf_scaled_index.rs`).
const MULTIPLIER_ATOL: f64 = 1e-4;

fn dae_options(tol: f64, n_differential: usize, dim: usize) -> BdfOptions {
    let mut atol = vec![tol; dim];
    atol[n_differential..].fill(MULTIPLIER_ATOL);
    BdfOptions {
        atol_vec: Some(atol),
        suppress_algebraic: true,
        ..BdfOptions::with_tolerances(tol, tol)
    }
}

/// Step budget of the index-3 runs (GGL needs about 3700 steps for the same 10 s).
const INDEX3_MAX_STEPS: usize = 20_000;

/// Runs the index-3 DAE with BDF from a consistent start; returns the result, the max
/// step-level residuals and the max position error against the angle ODE at the samples.
fn run_index3(
    velocities_excluded: bool,
    tol: f64,
    t_end: f64,
) -> (Result<Solution, Box<tether_dae::SolveFailure>>, f64, f64) {
    let (p, y0) = PlanarPendulum::start();
    let mut dae = if velocities_excluded {
        Index3Dae::with_velocities_excluded(WithoutDerivatives(p))
    } else {
        Index3Dae::new(WithoutDerivatives(p))
    };
    let (mut y, mut yp) = (vec![0.0; 5], vec![0.0; 5]);
    dae.consistent_derivative(0.0, &y0[..2], &y0[2..], &mut y, &mut yp)
        .unwrap();
    let mut recorder = StepRecorder::new(&p, false);
    let options = BdfOptions {
        max_steps: INDEX3_MAX_STEPS,
        ..dae_options(tol, 4, 5)
    };
    let times = output_times(t_end);
    let result = BdfDae::new(options).unwrap().solve_with_projection(
        &mut dae,
        0.0,
        &y,
        &yp,
        &times,
        &mut recorder,
    );
    let residual = recorder.max_phi.max(recorder.max_gv);
    let error = match &result {
        Ok(sol) => pendulum_position_error(&p, sol),
        Err(failure) => pendulum_position_error(&p, &failure.partial),
    };
    (result, residual, error)
}

#[test]
fn index3_with_bdf_is_run_and_its_behaviour_reported() {
    let (p, y0) = PlanarPendulum::start();
    // For comparison: GGL on the same problem over 10 s.
    let (ggl_sol, _) = ggl(&p, (&y0[..2], &y0[2..]), 10.0);
    let ggl_error = pendulum_position_error(&p, &ggl_sol);
    println!(
        "pendulum 10 s, GGL (BDF 1e-8): max position error {ggl_error:.2e}; {:?}",
        ggl_sol.stats
    );
    for excluded in [false, true] {
        let (result, residual, error) = run_index3(excluded, 1e-8, 10.0);
        let label = if excluded {
            "q only in the error test"
        } else {
            "q, v in the error test"
        };
        match &result {
            Ok(sol) => println!("pendulum 10 s, index 3 (BDF 1e-8, {label}): max position error {error:.2e}, step residual {residual:.2e}; {:?}", sol.stats),
            Err(f) => println!("pendulum 10 s, index 3 (BDF 1e-8, {label}): FAILED at t = {:?}: {}; position error up to then {error:.2e}; {:?}", f.partial.last().map(|(t, _)| t), f.error, f.partial.stats),
        }
        if excluded {
            // Runs, but with larger errors than GGL and with constraint residuals at the
            // level of the error of v (measured 1.8e-4 and 7.2e-5 against GGL's 4.9e-7).
            assert!(result.is_ok());
            assert!(error > 10.0 * ggl_error && error < 1e-2, "error {error:e}");
            assert!(residual > 1e-6, "residual {residual:e}");
        } else {
            // The error test on the index-2 variable v drives h to roundoff: it does not
            // get anywhere near 10 s (measured: stuck at t = 0.05 with h = 3e-15).
            match result {
                Err(f) => assert!(f.partial.last().is_none_or(|(t, _)| t < 1.0)),
                Ok(sol) => panic!(
                    "index 3 with v in the error test unexpectedly succeeded: {:?}",
                    sol.stats
                ),
            }
        }
    }
}

/// A pendulum whose pivot moves vertically, `s(t) = a sin(ω t)`: a rheonomic constraint
/// `Φ = x² + (y − s)² − ℓ²` with `Φ_t = −2 (y − s) ṡ` and
/// `γ = −2 vx² − 2 (vy − ṡ)² + 2 (y − s) s̈` (from `Φ̈ = 0`).
#[derive(Debug, Clone, Copy)]
struct MovingPivotPendulum {
    amplitude: f64,
    frequency: f64,
}

impl MovingPivotPendulum {
    fn pivot(&self, t: f64) -> (f64, f64, f64) {
        let (a, w) = (self.amplitude, self.frequency);
        let (s, c) = (w * t).sin_cos();
        (a * s, a * w * c, -a * w * w * s)
    }
}

impl MechanicalSystem for MovingPivotPendulum {
    fn n(&self) -> usize {
        2
    }
    fn m(&self) -> usize {
        1
    }
    fn mass_matrix(&mut self, _t: f64, _q: &[f64], mut mass: faer::MatMut<'_, f64>) -> EvalResult {
        mass.fill(0.0);
        mass[(0, 0)] = 1.0;
        mass[(1, 1)] = 1.0;
        Ok(())
    }
    fn forces(&mut self, _t: f64, _q: &[f64], _v: &[f64], f: &mut [f64]) -> EvalResult {
        f[0] = 0.0;
        f[1] = -9.81;
        Ok(())
    }
    fn constraint(&mut self, t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        let (s, _, _) = self.pivot(t);
        phi[0] = q[0] * q[0] + (q[1] - s) * (q[1] - s) - 1.0;
        Ok(())
    }
    fn constraint_jacobian(
        &mut self,
        t: f64,
        q: &[f64],
        mut g: faer::MatMut<'_, f64>,
    ) -> EvalResult {
        let (s, _, _) = self.pivot(t);
        g[(0, 0)] = 2.0 * q[0];
        g[(0, 1)] = 2.0 * (q[1] - s);
        Ok(())
    }
    fn constraint_time_derivative(&mut self, t: f64, q: &[f64], phi_t: &mut [f64]) -> EvalResult {
        let (s, sd, _) = self.pivot(t);
        phi_t[0] = -2.0 * (q[1] - s) * sd;
        Ok(())
    }
    fn gamma(&mut self, t: f64, q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        let (s, sd, sdd) = self.pivot(t);
        gamma[0] = -2.0 * v[0] * v[0] - 2.0 * (v[1] - sd) * (v[1] - sd) + 2.0 * (q[1] - s) * sdd;
        Ok(())
    }
}

#[test]
fn moving_pivot_constraints_hold_with_projection_ggl_and_odassl() {
    let mut sys = MovingPivotPendulum {
        amplitude: 0.1,
        frequency: 3.0,
    };
    // Start at rest in the world frame: inconsistent with the moving pivot, so the velocity
    // is corrected (and reported) by consistent initialisation.
    let start = consistent_initial_values(
        &mut sys,
        0.0,
        &[1.0_f64.sin(), -1.0_f64.cos()],
        &[0.0, 0.0],
        &Default::default(),
    )
    .unwrap();
    println!("moving pivot: consistent start {:?}", start.report);
    assert!(start.report.velocity_residual_before > 0.1);
    assert!(start.report.velocity_correction > 0.01);
    let y0 = [start.q.clone(), start.v.clone()].concat();
    let t_end = 10.0;

    // Plain index 1: with a wrong γ or Φ_t the drift would be O(1) within a second.
    let (sol, _) = index1(&sys, &y0, (None, false), 1e-10, 1.0);
    let mut ws = MechanicalWorkspace::for_system(&sys);
    let (_, y1) = sol.last().unwrap();
    let (phi, gv) = ws
        .residual_norms(&mut sys, 1.0, &y1[..2], &y1[2..])
        .unwrap();
    println!("moving pivot, plain index 1 at 1 s: |Phi| = {phi:.2e}, |Gv + Phi_t| = {gv:.2e}");
    assert!(phi <= 1e-8 && gv <= 1e-8);

    let start = (start.q.as_slice(), start.v.as_slice());
    for (label, (_, recorder), bound) in [
        (
            "index 1 + projection",
            index1(&sys, &y0, (None, true), 1e-8, t_end),
            1e-10,
        ),
        ("ODASSL", odassl(&sys, start, t_end), 1e-10),
        ("GGL", ggl(&sys, start, t_end), 1e-6),
    ] {
        println!(
            "moving pivot, {label}: steps |Phi| = {:.2e}, |Gv + Phi_t| = {:.2e}",
            recorder.max_phi, recorder.max_gv
        );
        assert!(
            recorder.max_phi <= bound && recorder.max_gv <= bound,
            "{label}"
        );
    }
}

#[test]
fn bad_input_gives_typed_errors() {
    let p = pendulum();
    assert!(matches!(
        Index1Ode::with_baumgarte(
            p,
            Baumgarte {
                alpha: -1.0,
                beta: 1.0
            }
        ),
        Err(DaeError::InvalidOption { name: "alpha", .. })
    ));
    let bad = ProjectionOptions {
        position_tolerance: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        CoordinateProjection::new(p, bad),
        Err(DaeError::InvalidOption {
            name: "position_tolerance",
            ..
        })
    ));
    let mut projection = CoordinateProjection::new(p, Default::default()).unwrap();
    let mut stats = SolverStats::default();
    assert!(matches!(
        projection.project(0.0, &mut [1.0, 0.0, 0.0], &mut stats),
        Err(DaeError::DimensionMismatch {
            what: "y",
            expected: 4,
            got: 3
        })
    ));
    let mut sys = p;
    let mut ws = MechanicalWorkspace::for_system(&sys);
    let (mut vdot, mut lambda) = ([0.0; 2], [0.0]);
    assert!(matches!(
        ws.accelerations(
            &mut sys,
            0.0,
            &[f64::NAN, -1.0],
            &[0.0; 2],
            None,
            &mut vdot,
            &mut lambda
        ),
        Err(DaeError::NonFinite {
            callback: "constraint_jacobian",
            ..
        })
    ));
    assert!(matches!(
        ws.set_rank_tolerance(2.0),
        Err(DaeError::InvalidOption {
            name: "rank_tolerance",
            ..
        })
    ));
    // A failing projection inside an integrator stops it with the typed error and the
    // outputs so far: Gauss–Newton limited to one iteration cannot reach 1e-13 from a
    // state pushed off the manifold by a coarse step.
    let strict = ProjectionOptions {
        max_iterations: 1,
        ..Default::default()
    };
    let mut projection = CoordinateProjection::new(p, strict).unwrap();
    let (q, v) = p.state_from_angle(1.0, 0.0);
    let y0 = [q, v].concat();
    let mut ode = Index1Ode::new(p);
    let failure = Dopri5::new(Dopri5Options {
        fixed_step: Some(0.2),
        ..Default::default()
    })
    .unwrap()
    .solve_with_projection(&mut ode, 0.0, &y0, &output_times(2.0), &mut projection)
    .unwrap_err();
    assert!(
        matches!(
            failure.error,
            DaeError::ConvergenceFailure {
                iteration: "Gauss-Newton",
                ..
            }
        ),
        "{:?}",
        failure.error
    );
}
