//! The planar four-bar of `models/fourbar.urdf` closed by a planar point loop between the
//! coupler's and the rocker's free ends: assembly against Freudenstein's closed form, and the
//! unforced mechanism under gravity integrated through `DescriptorSystem` (ODASSL, index 1 +
//! coordinate projection, GGL), on the manifold and with its energy conserved, with
//! finite-difference matrices (a torque input without derivatives) and with the analytic
//! derivative hooks (the loop rows' second derivatives).

#[path = "support/fourbar.rs"]
mod fourbar;

use std::f64::consts::PI;
use std::sync::Arc;

use fourbar::{
    angle_difference, fourbar_loop, fourbar_model, freudenstein, ggl_run, odassl_run, A, B, C, D,
};

use nalgebra::{DVector, Matrix2, Vector2};
use tether_constrained::{
    ConstrainedError, ConstraintStack, DescriptorModel, DescriptorOptions, DescriptorSystem,
    HeldTorque, LoopClosure, DEFAULT_RANK_TOLERANCE,
};
use tether_dae::mechanical::{
    consistent_initial_values, CoordinateProjection, Index1Ode, ProjectionOptions,
};
use tether_dae::{Bdf, BdfOptions, MechanicalSystem, OdeIntegrator};
use tether_rbd::{kinetic_energy, potential_energy, Data, Model};

type Zero = fn(f64, &[f64], &[f64], &mut [f64]) -> Result<(), ConstrainedError>;

fn zero(_: f64, _: &[f64], _: &[f64], tau: &mut [f64]) -> Result<(), ConstrainedError> {
    tau.fill(0.0);
    Ok(())
}

fn fourbar() -> (Arc<Model>, Arc<ConstraintStack>) {
    let model = fourbar_model();
    assert_eq!(
        model.joint_names(),
        ["crank_joint", "coupler_joint", "rocker_joint"]
    );
    let stack = fourbar_loop(&model);
    (model, Arc::new(stack))
}

/// Newton on the coupler and rocker angles (q[1], q[2]) at fixed crank angle q[0]: the other
/// joints projected onto Φ = 0. Returns the final ‖Φ‖∞.
fn assemble(model: &Model, stack: &ConstraintStack, q: &mut [f64; 3]) -> f64 {
    let mut data = Data::new(model);
    let mut out = stack.data();
    for _ in 0..30 {
        let c = stack
            .evaluate_jacobian(model, &mut data, &mut out, 0.0, q)
            .unwrap();
        let phi = Vector2::new(c.residual()[0], c.residual()[1]);
        if phi.amax() <= 1e-15 {
            break;
        }
        let g = c.jacobian();
        let g2 = Matrix2::new(g[(0, 1)], g[(0, 2)], g[(1, 1)], g[(1, 2)]);
        let dx = g2.lu().solve(&phi).expect("passive-joint block regular");
        q[1] -= dx[0];
        q[2] -= dx[1];
    }
    stack
        .evaluate_residual(model, &mut data, &mut out, 0.0, q)
        .unwrap()
        .amax()
}

#[test]
fn assembly_matches_freudenstein_over_a_crank_turn() {
    let (model, stack) = fourbar();
    // Open configuration (rocker end above the ground line) at crank angle 0, roughly.
    let mut q = [0.0, 0.9, 1.9];
    let residual = assemble(&model, &stack, &mut q);
    assert!(residual <= 1e-15, "{residual:e}");
    let branch = if angle_difference(q[2], freudenstein(0.0, 1.0)).abs()
        < angle_difference(q[2], freudenstein(0.0, -1.0)).abs()
    {
        1.0
    } else {
        -1.0
    };
    let (k1, k2, k3) = (
        D / A,
        D / C,
        (A * A - B * B + C * C + D * D) / (2.0 * A * C),
    );
    let mut worst = 0.0f64;
    for k in 0..=24 {
        // Continuation around the full turn: the previous assembly is the next guess.
        let theta2 = 2.0 * PI * k as f64 / 24.0;
        q[0] = theta2;
        let residual = assemble(&model, &stack, &mut q);
        assert!(residual <= 1e-15, "crank {theta2}: {residual:e}");
        let theta4 = freudenstein(theta2, branch);
        // The closed form satisfies Freudenstein's equation.
        let equation = k1 * theta4.cos() - k2 * theta2.cos() + k3 - (theta2 - theta4).cos();
        assert!(equation.abs() < 1e-14, "{equation:e}");
        let error = angle_difference(q[2], theta4).abs();
        worst = worst.max(error);
        assert!(
            error <= 1e-10,
            "crank {theta2}: rocker {} against Freudenstein {theta4} ({error:e})",
            q[2]
        );
    }
    println!("Freudenstein: worst rocker-angle difference {worst:e} rad over 25 crank angles");
    // A planar point closure of a planar four-bar: two independent rows.
    let mut data = Data::new(&model);
    let mut out = stack.data();
    stack
        .evaluate(&model, &mut data, &mut out, 0.0, &q, &[0.0; 3])
        .unwrap();
    assert_eq!(stack.check_rank(&out, DEFAULT_RANK_TOLERANCE).unwrap(), 2);
}

/// A 3-D point closure of the same planar mechanism has a dependent row, named by the rank
/// check.
#[test]
fn a_point_closure_of_the_planar_fourbar_has_a_dependent_row() {
    let (model, planar) = fourbar();
    let mut q = [0.4, 0.9, 1.9];
    assemble(&model, &planar, &mut q);
    let mut stack = ConstraintStack::new(&model);
    stack
        .push_loop(
            &model,
            LoopClosure::point("ball", "coupler_end", "rocker_end"),
        )
        .unwrap();
    let mut data = Data::new(&model);
    let mut out = stack.data();
    stack
        .evaluate(&model, &mut data, &mut out, 0.0, &q, &[0.0; 3])
        .unwrap();
    assert!(out.residual().amax() < 1e-14);
    match stack.check_rank(&out, DEFAULT_RANK_TOLERANCE) {
        Err(ConstrainedError::DependentRows { rows, rank }) => {
            assert_eq!(
                (rank, rows.as_slice()),
                (2, ["ball.y".to_string()].as_slice())
            );
        }
        other => panic!("expected DependentRows, got {other:?}"),
    }
}

/// Total energy (kinetic + potential) at `(q, v)`.
fn energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> f64 {
    kinetic_energy(model, data, q, v).unwrap() + potential_energy(model, data, q).unwrap()
}

/// Start: crank at 0.3 rad, assembled, at rest; consistent by `consistent_initial_values`.
fn start(
    model: &Model,
    stack: &ConstraintStack,
    system: &mut DescriptorSystem<Zero>,
) -> [Vec<f64>; 2] {
    let mut q = [0.3, 0.9, 1.9];
    assemble(model, stack, &mut q);
    let state =
        consistent_initial_values(system, 0.0, &q, &[0.0; 3], &ProjectionOptions::default())
            .unwrap();
    assert!(state.report.position_residual_after <= 1e-13);
    [state.q, state.v]
}

/// Largest ‖Φ‖∞, ‖G v‖∞ and |E − E₀| over the outputs `y = (q, v)` of a solution.
fn output_errors(
    model: &Model,
    system: &mut DescriptorSystem<Zero>,
    e0: f64,
    n: usize,
    stride: usize,
    y: &[f64],
) -> (f64, f64, f64) {
    let mut data = Data::new(model);
    let (mut phi, mut gv) = ([0.0; 2], [0.0; 2]);
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for state in y.chunks(stride) {
        let (q, v) = state[..2 * n].split_at(n);
        system
            .constraint_residuals(0.0, q, v, &mut phi, &mut gv)
            .unwrap();
        let de = (energy(model, &mut data, q, v) - e0).abs();
        worst = (
            worst.0.max(phi[0].abs().max(phi[1].abs())),
            worst.1.max(gv[0].abs().max(gv[1].abs())),
            worst.2.max(de),
        );
    }
    worst
}

/// The unforced four-bar released from rest at crank angle 0.3 rad swings under gravity for 3 s.
///
/// Energy bound: both runs use rtol = atol = 1e-9 on (q, v). The energy is a smooth function of
/// the state: |∂U/∂q| ≤ g Σ mᵢ ℓ_c,i ≈ 9.81 · (0.2 · 0.05 + 0.7 · 0.275 + 0.6 · 0.15) ≈ 3 J/rad
/// and |∂T/∂v| = |M v| ≲ 0.1 J·s at the speeds reached, so |ΔE| ≲ 5 J times the state error.
/// Allowing the global error of the state to grow to 1e3 × the local tolerance over the 3 s
/// (a few swings) gives |ΔE| ≲ 5 · 1e3 · 1e-9 = 5e-6 J, against E₀ ≈ 2 J. ODASSL projects its
/// outputs onto Φ = 0 and G v = 0 (to 1e-12 in its weighted norm), so they meet 1e-10 with a
/// margin.
#[test]
fn the_unforced_fourbar_stays_on_the_manifold_and_conserves_energy() {
    let (model, stack) = fourbar();
    let descriptor = DescriptorModel::new(
        Arc::clone(&model),
        Arc::clone(&stack),
        DescriptorOptions::default(),
    )
    .unwrap();
    let unforced = || descriptor.system(zero as Zero);
    let mut system = unforced();
    assert_eq!((system.n(), system.m()), (3, 2));
    assert!(!system.has_derivatives());
    let [q0, v0] = start(&model, &stack, &mut system);
    let mut data = Data::new(&model);
    let e0 = energy(&model, &mut data, &q0, &v0);
    let t_out: Vec<f64> = (1..=30).map(|k| 0.1 * k as f64).collect();
    let tol = 1e-9;
    let bound = 5e-6;

    // ODASSL on the overdetermined system (q, v): index-1 part plus Φ = 0 and G v = 0.
    let sol = odassl_run(unforced(), false, (&q0, &v0), &t_out, tol);
    assert_eq!(sol.len(), t_out.len());
    let (phi, gv, de) = output_errors(&model, &mut system, e0, 3, 6, &sol.y);
    println!(
        "odassl: ‖Φ‖∞ {phi:e}, ‖G v‖∞ {gv:e}, |ΔE| {de:e} J (E₀ {e0} J); steps {}, f evals {}, \
         fd evals {}, jacobians {}, rejected {}",
        sol.stats.steps,
        sol.stats.f_evals,
        sol.stats.fd_evals,
        sol.stats.jac_evals,
        sol.stats.rejected_steps
    );
    assert!(phi <= 1e-10 && gv <= 1e-10, "odassl: Φ {phi:e}, G v {gv:e}");
    assert!(de <= bound, "odassl: energy drift {de:e} J");
    // The mechanism moves: the crank swings through a sizeable angle.
    let swing = sol
        .y
        .chunks(6)
        .map(|s| (s[0] - q0[0]).abs())
        .fold(0.0, f64::max);
    assert!(swing > 0.5, "crank swing {swing}");

    // Index 1 + coordinate projection after every step, BDF.
    let mut ode = Index1Ode::new(unforced());
    let mut projection =
        CoordinateProjection::new(unforced(), ProjectionOptions::default()).unwrap();
    let y0: Vec<f64> = q0.iter().chain(&v0).copied().collect();
    let sol = Bdf::new(BdfOptions::with_tolerances(tol, tol))
        .unwrap()
        .solve_with_projection(&mut ode, 0.0, &y0, &t_out, &mut projection)
        .unwrap();
    let (phi, gv, de) = output_errors(&model, &mut system, e0, 3, 6, &sol.y);
    println!(
        "index 1 + projection: ‖Φ‖∞ {phi:e}, ‖G v‖∞ {gv:e}, |ΔE| {de:e} J; steps {}, f evals {}, \
         fd evals {}, jacobians {}, projections {}",
        sol.stats.steps,
        sol.stats.f_evals,
        sol.stats.fd_evals,
        sol.stats.jac_evals,
        sol.stats.projections
    );
    // The steps are projected, the outputs are the interpolant between them: on the
    // manifold to interpolation accuracy (≲ 10 × the tolerance in G v).
    assert!(
        phi <= 1e-10 && gv <= 10.0 * tol,
        "index 1: Φ {phi:e}, G v {gv:e}"
    );
    assert!(de <= bound, "index 1: energy drift {de:e} J");

    // GGL (stabilised index 2) with the DAE BDF, the multipliers excluded from the error test.
    let sol = ggl_run(unforced(), false, (&q0, &v0), &t_out, tol);
    let dim = 6 + 2 * 2;
    let (phi, gv, de) = output_errors(&model, &mut system, e0, 3, dim, &sol.y);
    println!(
        "ggl: ‖Φ‖∞ {phi:e}, ‖G v‖∞ {gv:e}, |ΔE| {de:e} J; steps {}, f evals {}, fd evals {}, \
         jacobians {}",
        sol.stats.steps, sol.stats.f_evals, sol.stats.fd_evals, sol.stats.jac_evals
    );
    // Φ = 0 and G v = 0 are equations of the GGL system: satisfied at the steps to the Newton
    // tolerance, at the outputs to interpolation accuracy.
    assert!(
        phi <= 10.0 * tol && gv <= 10.0 * tol,
        "ggl: Φ {phi:e}, G v {gv:e}"
    );
    assert!(de <= bound, "ggl: energy drift {de:e} J");
}

/// `(steps, f evals, fd evals, analytic Jacobian evals)` of a solution, and its outputs.
type Run = ([usize; 4], Vec<f64>);

/// ODASSL (outputs projected) and GGL with the DAE BDF on the four-bar from `(q0, v0)`, with
/// `system` as the mechanical system, at rtol = atol = `tol` for 3 s.
fn odassl_and_ggl<S: MechanicalSystem>(
    make: impl Fn() -> S,
    check: bool,
    q0: &[f64],
    v0: &[f64],
    t_out: &[f64],
    tol: f64,
) -> (Run, Run) {
    let stats =
        |s: &tether_dae::SolverStats| [s.steps, s.f_evals, s.fd_evals, s.analytic_jacobian_evals];
    let sol = odassl_run(make(), check, (q0, v0), t_out, tol);
    let odassl = (stats(&sol.stats), sol.y);

    let sol = ggl_run(make(), check, (q0, v0), t_out, tol);
    (odassl, (stats(&sol.stats), sol.y))
}

/// Largest difference of `(q, v)` between two solutions with `sx`, `sy` entries per output.
fn state_difference(x: &[f64], sx: usize, y: &[f64], sy: usize) -> f64 {
    x.chunks(sx)
        .zip(y.chunks(sy))
        .map(|(a, b)| {
            a[..6]
                .iter()
                .zip(&b[..6])
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

/// With a torque input that has derivatives (zero torque held), the four-bar's descriptor
/// system has the analytic derivative hooks (the loop rows' second derivatives); ODASSL and
/// GGL then form their matrices without differences (the hooks checked against central
/// differences at the first matrix) and follow the finite-difference runs of the same system.
///
/// Bound on the difference: both runs control the local error to rtol = atol = 1e-9, but over
/// the 3 s of swinging the global error of (q, v) grows to about 4e-5 (against a reference
/// at 1e-12); runs with different step sequences differ by that much. The analytic run must
/// agree with the finite-difference one, and with the reference, to twice the
/// finite-difference run's own global error (plus 10 × the tolerance).
#[test]
fn the_analytic_fourbar_runs_match_the_finite_difference_ones() {
    let (model, stack) = fourbar();
    assert!(stack.has_derivatives());
    let descriptor = DescriptorModel::new(
        Arc::clone(&model),
        Arc::clone(&stack),
        DescriptorOptions::default(),
    )
    .unwrap();
    let held = || descriptor.system(HeldTorque::new(DVector::zeros(3)));
    assert!(held().has_derivatives());
    let without = || descriptor.system(zero as Zero);
    let mut system = without();
    let [q0, v0] = start(&model, &stack, &mut system);
    let t_out: Vec<f64> = (1..=30).map(|k| 0.1 * k as f64).collect();
    let tol = 1e-9;
    let (od_a, ggl_a) = odassl_and_ggl(held, true, &q0, &v0, &t_out, tol);
    let (od_fd, ggl_fd) = odassl_and_ggl(without, false, &q0, &v0, &t_out, tol);
    // The reference: ODASSL with difference matrices at 1e-12.
    let (reference, _) = odassl_and_ggl(without, false, &q0, &v0, &t_out, 1e-12);
    let mut data = Data::new(&model);
    let e0 = energy(&model, &mut data, &q0, &v0);
    for (name, analytic, fd, stride) in [("odassl", &od_a, &od_fd, 6), ("ggl", &ggl_a, &ggl_fd, 10)]
    {
        let difference = state_difference(&analytic.1, stride, &fd.1, stride);
        let error_analytic = state_difference(&analytic.1, stride, &reference.1, 6);
        let error_fd = state_difference(&fd.1, stride, &reference.1, 6);
        let (phi, gv, de) = output_errors(&model, &mut system, e0, 3, stride, &analytic.1);
        println!(
            "{name}: analytic steps {}, f evals {} (fd {}), analytic Jacobians {}; \
             finite differences steps {}, f evals {} (fd {}); max |Δ(q, v)| {difference:e}, \
             against the reference: analytic {error_analytic:e}, finite differences \
             {error_fd:e}; analytic ‖Φ‖∞ {phi:e}, ‖G v‖∞ {gv:e}, |ΔE| {de:e} J",
            analytic.0[0], analytic.0[1], analytic.0[2], analytic.0[3], fd.0[0], fd.0[1], fd.0[2]
        );
        assert_eq!(
            analytic.0[2], 0,
            "{name}: difference columns with the hooks"
        );
        assert!(analytic.0[3] > 0, "{name}: no analytic matrix");
        assert!(fd.0[2] > 0, "{name}: the reference run differences");
        assert!(
            analytic.0[1] < fd.0[1],
            "{name}: {} f evals against {}",
            analytic.0[1],
            fd.0[1]
        );
        let bound = 2.0 * error_fd + 10.0 * tol;
        assert!(error_fd <= 1e-4, "{name}: global error {error_fd:e}");
        assert!(difference <= bound, "{name}: {difference:e} > {bound:e}");
        assert!(
            error_analytic <= bound,
            "{name}: {error_analytic:e} > {bound:e}"
        );
        assert!(de <= 5e-6, "{name}: energy drift {de:e} J");
    }
}
