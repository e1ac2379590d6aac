//! What the closed-chain tests share: the four-bar of `models/fourbar.urdf` with its loop, and
//! the ODASSL and GGL runs of a mechanical system (included with `#[path]` by the tests that use
//! it; each uses a part).
#![allow(dead_code)]

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::Vector3;
use tether_constrained::{ConstraintStack, LoopClosure};
use tether_dae::mechanical::{DerivativeCheck, GglDae, OverdeterminedMechanical};
use tether_dae::{
    BdfDae, BdfOptions, DaeIntegrator, ImplicitDae, MechanicalSystem, Odassl, OdasslOptions,
    Solution,
};
use tether_rbd::Model;

/// `models/fourbar.urdf`.
pub fn fourbar_model() -> Arc<Model> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/fourbar.urdf");
    Arc::new(Model::from_urdf_file(path).unwrap())
}

/// The loop of the four-bar `model`: the coupler's end held to the rocker's by a planar point
/// closure (the joint axes are world −y: the mechanism moves in planes y = const).
pub fn fourbar_loop(model: &Model) -> ConstraintStack {
    let mut stack = ConstraintStack::new(model);
    stack
        .push_loop(
            model,
            LoopClosure::planar_point("loop", "coupler_end", "rocker_end", Vector3::y()),
        )
        .unwrap();
    stack
}

/// ODASSL (outputs projected, rtol = atol = `tol`) on the overdetermined form of `system` from
/// the consistent `(q0, v0)`, with the derivative check on the first matrix if `check`.
pub fn odassl_run<S: MechanicalSystem>(
    system: S,
    check: bool,
    (q0, v0): (&[f64], &[f64]),
    t_out: &[f64],
    tol: f64,
) -> Solution {
    let mut od = OverdeterminedMechanical::new(system);
    if check {
        od = od
            .with_derivative_check(DerivativeCheck::default())
            .unwrap();
    }
    let dim = 2 * q0.len();
    let (mut y, mut yp) = (vec![0.0; dim], vec![0.0; dim]);
    od.consistent_derivative(0.0, q0, v0, &mut y, &mut yp)
        .unwrap();
    let options = OdasslOptions {
        bdf: BdfOptions::with_tolerances(tol, tol),
        project_output: true,
        ..Default::default()
    };
    Odassl::new(options)
        .unwrap()
        .solve(&mut od, 0.0, &y, &yp, t_out)
        .unwrap()
}

/// GGL (stabilised index 2) of `system` with the DAE BDF at rtol = atol = `tol` from the
/// consistent `(q0, v0)`, the multipliers excluded from the error test, with the derivative
/// check on the first matrix if `check`.
pub fn ggl_run<S: MechanicalSystem>(
    system: S,
    check: bool,
    (q0, v0): (&[f64], &[f64]),
    t_out: &[f64],
    tol: f64,
) -> Solution {
    let mut ggl = GglDae::new(system);
    if check {
        ggl = ggl
            .with_derivative_check(DerivativeCheck::default())
            .unwrap();
    }
    let (mut y, mut yp) = (vec![0.0; ggl.dim()], vec![0.0; ggl.dim()]);
    ggl.consistent_derivative(0.0, q0, v0, &mut y, &mut yp)
        .unwrap();
    let options = BdfOptions {
        variable_index: Some(ggl.variable_index()),
        suppress_algebraic: true,
        ..BdfOptions::with_tolerances(tol, tol)
    };
    BdfDae::new(options)
        .unwrap()
        .solve(&mut ggl, 0.0, &y, &yp, t_out)
        .unwrap()
}

/// Ground, crank, coupler, rocker lengths of `models/fourbar.urdf` (m).
pub const D: f64 = 0.40;
pub const A: f64 = 0.10;
pub const B: f64 = 0.35;
pub const C: f64 = 0.30;

/// Freudenstein's closed form: the rocker angle θ4 at crank angle θ2, branch `sign` (±1).
pub fn freudenstein(theta2: f64, sign: f64) -> f64 {
    let (k1, k2, k3) = (
        D / A,
        D / C,
        (A * A - B * B + C * C + D * D) / (2.0 * A * C),
    );
    let a = theta2.cos() - k1 - k2 * theta2.cos() + k3;
    let b = -2.0 * theta2.sin();
    let c = k1 - (k2 + 1.0) * theta2.cos() + k3;
    2.0 * ((-b + sign * (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)).atan()
}

/// `x − y` wrapped into (−π, π].
pub fn angle_difference(x: f64, y: f64) -> f64 {
    let d = (x - y).rem_euclid(2.0 * PI);
    if d > PI {
        d - 2.0 * PI
    } else {
        d
    }
}
