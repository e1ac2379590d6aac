//! Work of the mechanical formulations with analytic iteration matrices (the derivative hooks of
//! the pendulum) against the same runs with finite-difference matrices (hooks hidden,
//! [`WithoutDerivatives`]): the pendulum rows of `cargo xtask bench dae` (θ₀ = 1 rad at rest,
//! 10 s, `rtol = atol = 1e-8` for `q, v`, multipliers at `atol = 1e-4` and out of the error
//! test, outputs every 0.01 s). The counts are deterministic; the analytic ones are asserted
//! exactly, with the ratios of residual evaluations to the finite-difference runs at the same
//! position error.

#[path = "support/fixtures.rs"]
mod fixtures;

use fixtures::{output_times, pendulum_position_error};
use tether_dae::dopri5::{Dopri5, Dopri5Options};
use tether_dae::mechanical::{
    Baumgarte, CoordinateProjection, GglDae, Index1Ode, Index3Dae, OverdeterminedMechanical,
};
use tether_dae::prelude::*;
use tether_dae::problems::double_pendulum::{DoublePendulumAngleOde, PlanarDoublePendulum};
use tether_dae::problems::pendulum::PlanarPendulum;
use tether_dae::problems::WithoutDerivatives;
use tether_dae::{
    Bdf, BdfDae, BdfOptions, DaeError, ImplicitDae, MechanicalSystem, Odassl, OdasslOptions,
    Solution, SolverStats,
};

const TOL: f64 = 1e-8;
const MULTIPLIER_ATOL: f64 = 1e-4;
const T_END: f64 = 10.0;

fn pendulum() -> PlanarPendulum {
    PlanarPendulum::new(1.0, 1.0, 9.81).unwrap()
}

fn dae_options(n: usize, dim: usize, tol: f64) -> BdfOptions {
    let mut atol = vec![tol; dim];
    atol[2 * n..].fill(MULTIPLIER_ATOL);
    BdfOptions {
        atol_vec: Some(atol),
        suppress_algebraic: true,
        ..BdfOptions::with_tolerances(tol, tol)
    }
}

/// A formulation of the bench, run on `system`.
#[derive(Debug, Clone, Copy)]
enum Run {
    Index1Baumgarte,
    Index1Projection,
    Ggl,
    Index3QOnly,
    Odassl,
}

fn solve<S: MechanicalSystem + Clone>(run: Run, system: S, start: (&[f64], &[f64])) -> Solution {
    solve_at(run, system, start, TOL)
}

fn solve_at<S: MechanicalSystem + Clone>(
    run: Run,
    system: S,
    (q, v): (&[f64], &[f64]),
    tol: f64,
) -> Solution {
    let n = system.n();
    let t = output_times(T_END);
    let y0: Vec<f64> = q.iter().chain(v).copied().collect();
    let bdf = || Bdf::new(BdfOptions::with_tolerances(tol, tol)).unwrap();
    match run {
        Run::Index1Baumgarte => {
            let b = Baumgarte {
                alpha: 10.0,
                beta: 10.0,
            };
            let mut ode = Index1Ode::with_baumgarte(system, b).unwrap();
            bdf().solve(&mut ode, 0.0, &y0, &t).unwrap()
        }
        Run::Index1Projection => {
            let mut projection =
                CoordinateProjection::new(system.clone(), Default::default()).unwrap();
            let mut ode = Index1Ode::new(system);
            bdf()
                .solve_with_projection(&mut ode, 0.0, &y0, &t, &mut projection)
                .unwrap()
        }
        Run::Ggl => bdf_dae(GglDae::new(system), n, tol, &t, |dae, y, yp| {
            dae.consistent_derivative(0.0, q, v, y, yp)
        }),
        Run::Index3QOnly => bdf_dae(
            Index3Dae::with_velocities_excluded(system),
            n,
            tol,
            &t,
            |dae, y, yp| dae.consistent_derivative(0.0, q, v, y, yp),
        ),
        Run::Odassl => {
            let mut dae = OverdeterminedMechanical::new(system);
            let (mut y, mut yp) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
            dae.consistent_derivative(0.0, q, v, &mut y, &mut yp)
                .unwrap();
            let options = OdasslOptions {
                bdf: BdfOptions::with_tolerances(tol, tol),
                ..Default::default()
            };
            Odassl::new(options)
                .unwrap()
                .solve(&mut dae, 0.0, &y, &yp, &t)
                .unwrap()
        }
    }
}

/// The BDF at `tol` ([`dae_options`]) on `dae` from the consistent start that `start` writes,
/// outputs at `t`; `n` coordinates.
fn bdf_dae<D: ImplicitDae>(
    mut dae: D,
    n: usize,
    tol: f64,
    t: &[f64],
    start: impl FnOnce(&mut D, &mut [f64], &mut [f64]) -> Result<(), DaeError>,
) -> Solution {
    let dim = dae.dim();
    let (mut y, mut yp) = (vec![0.0; dim], vec![0.0; dim]);
    start(&mut dae, &mut y, &mut yp).unwrap();
    BdfDae::new(dae_options(n, dim, tol))
        .unwrap()
        .solve(&mut dae, 0.0, &y, &yp, t)
        .unwrap()
}

/// One run's work and position error.
#[derive(Debug, Clone, Copy)]
struct Outcome {
    stats: SolverStats,
    error: f64,
}

/// The reference position error of a solution of one of the two test systems.
trait Reference: MechanicalSystem + Clone {
    fn start(&self) -> (Vec<f64>, Vec<f64>);
    fn position_error(&self, sol: &Solution) -> f64;
}

impl Reference for PlanarPendulum {
    fn start(&self) -> (Vec<f64>, Vec<f64>) {
        let (q, v) = self.state_from_angle(1.0, 0.0);
        (q.to_vec(), v.to_vec())
    }
    fn position_error(&self, sol: &Solution) -> f64 {
        pendulum_position_error(self, sol)
    }
}

impl Reference for PlanarDoublePendulum {
    fn start(&self) -> (Vec<f64>, Vec<f64>) {
        let (q, v) = self.state_from_angles([1.0, 0.5], [0.0, 0.0]);
        (q.to_vec(), v.to_vec())
    }
    /// max over the samples of `‖q − q_ref‖_∞`, the reference from the angle ODE (DOPRI5 at
    /// 1e-12), as in `cargo xtask bench dae`.
    fn position_error(&self, sol: &Solution) -> f64 {
        let mut angles = DoublePendulumAngleOde::of(self);
        let reference = Dopri5::new(Dopri5Options::with_tolerances(1e-12, 1e-12))
            .unwrap()
            .solve(&mut angles, 0.0, &[1.0, 0.5, 0.0, 0.0], &sol.t)
            .unwrap();
        (0..sol.len())
            .map(|k| {
                let a = reference.state(k);
                let (q, _) = self.state_from_angles([a[0], a[1]], [a[2], a[3]]);
                let y = sol.state(k);
                (0..4).fold(0.0_f64, |e, i| e.max((y[i] - q[i]).abs()))
            })
            .fold(0.0, f64::max)
    }
}

/// `run` of `system` with analytic matrices and with the hooks hidden.
fn both<S: Reference>(run: Run, system: &S) -> (Outcome, Outcome) {
    let (q, v) = system.start();
    let analytic = solve(run, system.clone(), (&q, &v));
    let fd = solve(run, WithoutDerivatives(system.clone()), (&q, &v));
    let a = Outcome {
        stats: analytic.stats,
        error: system.position_error(&analytic),
    };
    let f = Outcome {
        stats: fd.stats,
        error: system.position_error(&fd),
    };
    println!(
        "{run:?}, n = {}: analytic f {} J {} (analytic calls {}) err {:.2e}; finite differences \
         f {} (difference columns {}) J {} err {:.2e}; f ratio {:.3}",
        system.n(),
        a.stats.f_evals,
        a.stats.jac_evals,
        a.stats.analytic_jacobian_evals,
        a.error,
        f.stats.f_evals,
        f.stats.fd_evals,
        f.stats.jac_evals,
        f.error,
        a.stats.f_evals as f64 / f.stats.f_evals as f64,
    );
    (a, f)
}

/// `(steps, f_evals, fd_evals, jac_evals, analytic_jacobian_evals)`.
fn counts(s: &SolverStats) -> (usize, usize, usize, usize, usize) {
    (
        s.steps,
        s.f_evals,
        s.fd_evals,
        s.jac_evals,
        s.analytic_jacobian_evals,
    )
}

#[test]
fn index1_bdf_counts_with_analytic_and_difference_jacobians() {
    let p = pendulum();
    let (a, f) = both(Run::Index1Baumgarte, &p);
    assert_eq!(counts(&a.stats), (1377, 1416, 0, 28, 28));
    assert_eq!(counts(&f.stats), (1377, 1528, 112, 28, 0));
    let (a, f) = both(Run::Index1Projection, &p);
    assert_eq!(counts(&a.stats), (1382, 1423, 0, 28, 28));
    assert_eq!(counts(&f.stats), (1382, 1535, 112, 28, 0));
    // The same steps and Newton iterations: only the difference columns are saved, and the
    // Jacobian is accurate enough either way.
    assert_eq!(a.stats.newton_iterations, f.stats.newton_iterations);
    assert!((a.error - f.error).abs() <= 1e-3 * f.error);
}

#[test]
fn ggl_with_analytic_parts_needs_at_most_half_the_residuals() {
    let p = pendulum();
    let (a, f) = both(Run::Ggl, &p);
    assert_eq!(counts(&a.stats), (2672, 3425, 0, 220, 220));
    assert_eq!(counts(&f.stats), (3411, 7041, 1146, 191, 0));
    // Analytic: one residual per Newton iteration (stored parts, re-formed for every c_j).
    assert_eq!(a.stats.f_evals, a.stats.newton_iterations);
    assert!(2 * a.stats.f_evals <= f.stats.f_evals);
    let d = PlanarDoublePendulum::new([1.0, 1.5], [1.0, 0.7], 9.81).unwrap();
    let (ad, fd) = both(Run::Ggl, &d);
    assert_eq!(counts(&ad.stats), (4579, 5774, 0, 345, 345));
    assert_eq!(counts(&fd.stats), (6152, 14895, 2508, 209, 0));
    assert!(2 * ad.stats.f_evals <= fd.stats.f_evals);
    // The position errors of both lie in the band of the finite-difference runs at rtol
    // 1e-8 … 2e-9 (2.2e-7 … 1.6e-6 on the pendulum, erratic in the tolerance); measured:
    // pendulum 1.45e-6 (analytic) and 4.9e-7, double pendulum 3.1e-7 and 1.0e-6.
    for (x, y) in [(a, f), (ad, fd)] {
        assert!(x.error > 1e-7 && x.error < 2e-6 && y.error > 1e-7 && y.error < 2e-6);
    }
}

#[test]
fn index3_counts_with_analytic_and_difference_parts() {
    let (a, f) = both(Run::Index3QOnly, &pendulum());
    assert_eq!(counts(&a.stats), (1642, 3969, 0, 215, 215));
    assert_eq!(counts(&f.stats), (1686, 5675, 1410, 282, 0));
}

#[test]
fn odassl_with_analytic_matrices_needs_a_third_of_the_residuals() {
    let (a, f) = both(Run::Odassl, &pendulum());
    // Analytic: A 22 times, C at each of the 1372 step attempts.
    assert_eq!(counts(&a.stats), (1372, 2725, 0, 22, 22 + 1372));
    // Finite differences: n = 4 columns per A, and per C at every step attempt.
    assert_eq!(counts(&f.stats), (1372, 8301, 5576, 22, 0));
    assert_eq!(f.stats.fd_evals, 4 * 22 + 4 * 1372);
    assert_eq!(a.stats.newton_iterations, f.stats.newton_iterations);
    assert!(3 * a.stats.f_evals <= f.stats.f_evals);
    assert!((a.error - f.error).abs() <= 1e-3 * f.error);
}

/// Work against error for GGL on the pendulum at `rtol = atol` from 1e-8 to 2e-9: the
/// position error is erratic in the tolerance (it is dominated by the phase error after
/// 10 s), and the runs with analytic parts take fewer steps at equal tolerance, so "at the same
/// error" is read off this sweep: for every finite-difference run, the cheapest analytic run at
/// most as inaccurate needs at most 0.57 of its residual evaluations (measured 0.43–0.56).
#[test]
fn ggl_work_against_error_on_the_pendulum() {
    let p = pendulum();
    let (q, v) = Reference::start(&p);
    let tolerances = [1e-8, 5e-9, 3e-9, 2e-9];
    let sweep = |hidden: bool| -> Vec<(f64, usize, f64)> {
        tolerances
            .iter()
            .map(|&tol| {
                let sol = if hidden {
                    solve_at(Run::Ggl, WithoutDerivatives(p), (&q, &v), tol)
                } else {
                    solve_at(Run::Ggl, p, (&q, &v), tol)
                };
                (tol, sol.stats.f_evals, p.position_error(&sol))
            })
            .collect()
    };
    let analytic = sweep(false);
    let fd = sweep(true);
    for (tol, f, e) in &analytic {
        println!("GGL analytic rtol {tol:e}: f {f}, error {e:.2e}");
    }
    for &(tol, f, e) in &fd {
        let (ta, fa, ea) = analytic
            .iter()
            .filter(|(_, _, ea)| *ea <= e)
            .min_by_key(|(_, fa, _)| *fa)
            .copied()
            .expect("an analytic run at least as accurate");
        let ratio = fa as f64 / f as f64;
        println!(
            "GGL finite differences rtol {tol:e}: f {f}, error {e:.2e}; analytic rtol {ta:e}: \
             f {fa}, error {ea:.2e}; ratio {ratio:.3}"
        );
        assert!(ratio <= 0.57, "{ratio}");
    }
    let f: Vec<usize> = analytic.iter().map(|r| r.1).collect();
    assert_eq!(f, [3425, 3966, 4136, 4346]);
    let f: Vec<usize> = fd.iter().map(|r| r.1).collect();
    assert_eq!(f, [7041, 8015, 7807, 8333]);
}
