//! Inertial-parameter regressors: the joint-torque regressor `Y(q, v, a)` with `τ = Y π`
//! (Atkeson, An & Hollerbach, "Estimation of inertial parameters of manipulator loads and links",
//! IJRR 5(3), 1986) and the Slotine–Li regressor `Y(q, v, v_r, a_r)` with
//! `M a_r + C(q, v) v_r + g = Y π` (Slotine & Li, "On the adaptive control of robot
//! manipulators", IJRR 6(3), 1987; computed recursively as in Niemeyer & Slotine, "Performance in
//! adaptive manipulator control", IJRR 10(2), 1991). Equation numbers of the papers are not
//! reproduced here.
//!
//! Parameters: `π = (π_1, …, π_nbodies)`, `π_i = Inertia::to_parameters()` of body `i` in
//! Pinocchio's order `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz`, with `c` the
//! centre of mass and `I` the rotational inertia about the BODY ORIGIN, both in the body frame.
//! Column `10 (i − 1) + k` of `Y` multiplies parameter `k` of body `i`. Armature is not a body
//! parameter: `Y π` EXCLUDES it (RNEA and CRBA include `armature · a` on the diagonal, with
//! `multiplier² · armature` on the mimicked joint for a mimic joint, so
//! `τ_RNEA = Y π + diag(armature) a`).
//!
//! Body-frame recursion, base to tips (`V` actual velocity, `W` reference velocity, `α`
//! reference acceleration; the universe has `W_0 = 0`, `α_0 = (−g, 0)` so gravity enters as an
//! upward acceleration, Luh–Walker–Paul):
//! - `V_i = X_i V_λ + S_i v_i`, `W_i = X_i W_λ + S_i v_r,i`,
//! - `α_i = X_i α_λ + S_i a_r,i + V_i × (S_i v_r,i)` (the body-frame form of `J_i a_r + J̇_i v_r`).
//!
//! The spatial inertia at the origin is linear in `π_i`: `I(π) x = Φ(x) π` with
//! `Φ(x) = [[x_v, [x_ω]×, 0], [0, −[x_v]×, L(x_ω)]]`, `L(ω) Ī = Ī ω` for
//! `Ī = (xx, xy, yy, xz, yz, zz)`. The body force is `f_i = I_i α_i + B(I_i, V_i) W_i` with the
//! Coriolis factor `B` of [`crate::coriolis_matrix`], `B(I, V) W = ½ (V ×* I W + W ×* I V − I (V × W))`,
//! so its regressor is `A_i = Φ(α_i − ½ V_i × W_i) + ½ (V_i ×* Φ(W_i) + W_i ×* Φ(V_i))`; with
//! `W = V` this is Newton–Euler's `Φ(α_i) + V_i ×* Φ(V_i)`. Finally
//! `Y[k, block i] = S_kᵀ X*_{k←i} A_i = A_iᵀ S_k^(i)` for every joint `k` supporting body `i`,
//! with `S_k^(i)` joint `k`'s motion subspace expressed in body `i`'s frame (from its world form)
//! and the multiplier of a mimic joint; `A_iᵀ s` is evaluated from the structure of `Φ` without
//! forming `A_i`.
//!
//! Shapes: `q` nq; `v`, `a`, `v_r`, `a_r` nv; result nv × 10·nbodies, stored in [`Data`].
//! Allocates nothing.

use nalgebra::{DMatrix, SVector, Vector3, Vector6};

use crate::branch_zeros::put;
use crate::data::Data;
use crate::dynamics_workspace::{
    column_scale, world_subspace, DynamicsWorkspace, PARAMETERS_PER_BODY,
};
use crate::kinematics::{joint_motion, kinematics_pass};
use crate::model::{check_state, Model};
use crate::spatial::motion_cross;
use crate::RbdError;

/// Ten coefficients of one body's parameters.
type Parameters = SVector<f64, PARAMETERS_PER_BODY>;

/// The joint-torque regressor `Y(q, v, a)` (nv × 10·nbodies): `rnea(q, v, a) = Y π + diag(armature) a`
/// with `π` the concatenated `Inertia::to_parameters()` of bodies 1..=nbodies.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`] for NaN/inf entries, [`RbdError::InvalidValue`] for a zero free-flyer
/// quaternion.
pub fn joint_torque_regressor<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<&'d DMatrix<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v), ("a", a)])?;
    let ws = &mut data.dynamics;
    newton_euler_pass(model, ws, q, v, a);
    project_joint_torque(model, ws);
    Ok(&data.dynamics.torque_regressor)
}

/// The Slotine–Li regressor `Y(q, v, v_r, a_r)` (nv × 10·nbodies):
/// `M(q) a_r + C(q, v) v_r + g(q) = Y π` with `C` the matrix of [`crate::coriolis_matrix`] and
/// `M` without armature (add `diag(armature) a_r` for the full `M a_r`).
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`] for NaN/inf entries, [`RbdError::InvalidValue`] for a zero free-flyer
/// quaternion.
pub fn slotine_li_regressor<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    v_r: &[f64],
    a_r: &[f64],
) -> Result<&'d DMatrix<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v), ("v_r", v_r), ("a_r", a_r)])?;
    let ws = &mut data.dynamics;
    reference_pass(model, ws, q, v, v_r, a_r);
    project_slotine_li(model, ws);
    Ok(&data.dynamics.slotine_li_regressor)
}

/// Placements, `V_i`, `α_i = a_i − a_g` (body frame; `W = V`) and the world-frame `S_i`: the
/// forward-kinematics pass with the gravity acceleration added afterwards (`X_i (−g, 0)` is the
/// pure linear `R_iᵀ (−g)` in body `i`).
fn newton_euler_pass(model: &Model, ws: &mut DynamicsWorkspace, q: &[f64], v: &[f64], a: &[f64]) {
    kinematics_pass(
        model,
        model.bodies(),
        q,
        Some(v),
        Some(a),
        &mut ws.li,
        &mut ws.o,
        &mut ws.vel,
        &mut ws.acc_ref,
    );
    let g = model.gravity();
    for i in 1..=model.nbodies() {
        let up = ws.o[i].rot.tr_mul(&g);
        let acc = &mut ws.acc_ref[i];
        acc[0] -= up.x;
        acc[1] -= up.y;
        acc[2] -= up.z;
        ws.s_world[i] = world_subspace(model, i, &ws.o[i]);
    }
}

/// Placements, `V_i`, `W_i`, `α_i` (body frame) and the world-frame `S_i` of every body.
fn reference_pass(
    model: &Model,
    ws: &mut DynamicsWorkspace,
    q: &[f64],
    v: &[f64],
    v_r: &[f64],
    a_r: &[f64],
) {
    ws.kinematics(model, q, Some(v));
    let g = model.gravity();
    ws.vel_ref[0] = Vector6::zeros();
    ws.acc_ref[0] = Vector6::new(-g.x, -g.y, -g.z, 0.0, 0.0, 0.0);
    for i in 1..=model.nbodies() {
        let p = model.parents[i];
        let x = &ws.li[i];
        let w_joint = joint_motion(model, i, v_r);
        ws.vel_ref[i] = x.act_inv_motion(&ws.vel_ref[p]) + w_joint;
        ws.acc_ref[i] = x.act_inv_motion(&ws.acc_ref[p])
            + joint_motion(model, i, a_r)
            + motion_cross(&ws.vel[i], &w_joint);
        ws.s_world[i] = world_subspace(model, i, &ws.o[i]);
    }
}

/// Fills the joint-torque regressor with `Y[k, block i] = A_iᵀ S_k^(i)` for every body `i` and
/// supporting joint `k`, `S_k^(i)` joint `k`'s world subspace expressed in body `i`'s frame and
/// `A_iᵀ s = Φ(α)ᵀ s − Φ(V)ᵀ (V × s)` (`(V ×*)ᵀ = −V ×`), expanded for `s = (a, b)`,
/// `V = (ν, ω)`, `α = (α_v, α_ω)`, `α'_v = α_v + ω × ν` (the classical linear acceleration):
/// - mass: `a · α'_v`;
/// - first moment: `([ω]×² − [α_ω]×) a + α'_v × b`;
/// - rotational inertia: `sym(α_ω bᵀ) − sym(ω (ω × b)ᵀ)` in the order (xx, xy, yy, xz, yz, zz),
///   `sym(x yᵀ) = (x₀y₀, x₀y₁ + x₁y₀, x₁y₁, x₀y₂ + x₂y₀, x₁y₂ + x₂y₁, x₂y₂)`.
fn project_joint_torque(model: &Model, ws: &mut DynamicsWorkspace) {
    let nv = model.nv();
    let y = ws.torque_regressor.as_mut_slice();
    // with mimic joints several joints add into one row; without, each entry is set once
    let add = ws.torque_regressor_zeros.prepare(model, y);
    for i in 1..=model.nbodies() {
        let vel = &ws.vel[i];
        let acc = &ws.acc_ref[i];
        let nu = Vector3::new(vel[0], vel[1], vel[2]);
        let w = Vector3::new(vel[3], vel[4], vel[5]);
        let acc_w = Vector3::new(acc[3], acc[4], acc[5]);
        let acc_v = Vector3::new(acc[0], acc[1], acc[2]) + w.cross(&nu);
        let wx = w.cross_matrix();
        let first_moment = wx * wx - acc_w.cross_matrix();
        let o = &ws.o[i];
        let block = &mut y[PARAMETERS_PER_BODY * (i - 1) * nv..PARAMETERS_PER_BODY * i * nv];
        let mut j = i;
        while j > 0 {
            let scale = column_scale(model, j);
            for r in 0..model.joint_nv[j] {
                let s = o.act_inv_motion(&ws.s_world[j].column(r).into_owned());
                let a = Vector3::new(s[0], s[1], s[2]);
                let b = Vector3::new(s[3], s[4], s[5]);
                let h = first_moment * a + acc_v.cross(&b);
                let g = w.cross(&b);
                let c = [
                    a.dot(&acc_v),
                    h.x,
                    h.y,
                    h.z,
                    acc_w.x * b.x - w.x * g.x,
                    acc_w.x * b.y + acc_w.y * b.x - w.x * g.y - w.y * g.x,
                    acc_w.y * b.y - w.y * g.y,
                    acc_w.x * b.z + acc_w.z * b.x - w.x * g.z - w.z * g.x,
                    acc_w.y * b.z + acc_w.z * b.y - w.y * g.z - w.z * g.y,
                    acc_w.z * b.z - w.z * g.z,
                ];
                let row = model.idx_v[j] + r;
                for (k, ck) in c.iter().enumerate() {
                    put(&mut block[k * nv + row], scale * ck, add);
                }
            }
            j = model.parents[j];
        }
    }
}

/// Fills the Slotine–Li regressor with `Y[k, block i] = A_iᵀ S_k^(i)` (as
/// [`project_joint_torque`]) with `A_iᵀ s = Φ(u)ᵀ s − ½ (Φ(W)ᵀ (V × s) + Φ(V)ᵀ (W × s))`,
/// `u = α − ½ V × W`.
fn project_slotine_li(model: &Model, ws: &mut DynamicsWorkspace) {
    let y = &mut ws.slotine_li_regressor;
    let add = ws.slotine_li_zeros.prepare(model, y.as_mut_slice());
    for i in 1..=model.nbodies() {
        let vel = &ws.vel[i];
        let w = &ws.vel_ref[i];
        let u = ws.acc_ref[i] - motion_cross(vel, w) * 0.5;
        let o = &ws.o[i];
        let col0 = PARAMETERS_PER_BODY * (i - 1);
        let mut j = i;
        while j > 0 {
            let scale = column_scale(model, j);
            for r in 0..model.joint_nv[j] {
                let s = o.act_inv_motion(&ws.s_world[j].column(r).into_owned());
                let coefficients = phi_transpose(&u, &s)
                    - (phi_transpose(w, &motion_cross(vel, &s))
                        + phi_transpose(vel, &motion_cross(w, &s)))
                        * 0.5;
                let row = model.idx_v[j] + r;
                for k in 0..PARAMETERS_PER_BODY {
                    put(&mut y[(row, col0 + k)], scale * coefficients[k], add);
                }
            }
            j = model.parents[j];
        }
    }
}

/// `Φ(x)ᵀ s` with `I(π) x = Φ(x) π` the spatial inertia at the body origin (module docs):
/// `(x_v · s_v, s_v × x_ω + x_v × s_ω, L(x_ω)ᵀ s_ω)`.
#[inline(always)]
fn phi_transpose(x: &Vector6<f64>, s: &Vector6<f64>) -> Parameters {
    let xv = Vector3::new(x[0], x[1], x[2]);
    let w = Vector3::new(x[3], x[4], x[5]);
    let sv = Vector3::new(s[0], s[1], s[2]);
    let sw = Vector3::new(s[3], s[4], s[5]);
    let first = sv.cross(&w) + xv.cross(&sw);
    Parameters::from([
        xv.dot(&sv),
        first.x,
        first.y,
        first.z,
        w.x * sw.x,
        w.y * sw.x + w.x * sw.y,
        w.y * sw.y,
        w.z * sw.x + w.x * sw.z,
        w.z * sw.y + w.y * sw.z,
        w.z * sw.z,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{force_cross, Inertia, OriginInertia};
    use nalgebra::{Matrix3, SMatrix};

    /// `Φ(x)` as a dense 6×10 matrix, column k = the momentum `I(e_k) x` of unit parameter k.
    fn phi_dense(x: &Vector6<f64>) -> SMatrix<f64, 6, 10> {
        let mut phi = SMatrix::<f64, 6, 10>::zeros();
        for k in 0..10 {
            let mut p = [0.0; 10];
            p[k] = 1.0;
            let unit = OriginInertia {
                m: p[0],
                h: Vector3::new(p[1], p[2], p[3]),
                i: Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]),
            };
            phi.set_column(k, &unit.apply(x));
        }
        phi
    }

    #[test]
    fn phi_transpose_matches_the_dense_regressor_and_the_inertia() {
        let inertia = Inertia::new(
            2.3,
            Vector3::new(0.2, -0.1, 0.4),
            Matrix3::new(0.5, 0.02, -0.01, 0.02, 0.4, 0.03, -0.01, 0.03, 0.3),
        );
        let pi = Parameters::from(inertia.to_parameters());
        let x = Vector6::new(0.3, -1.2, 0.7, 0.9, 0.1, -0.5);
        let s = Vector6::new(-0.4, 0.8, 0.2, 0.6, -0.3, 1.1);
        let phi = phi_dense(&x);
        assert!((phi * pi - inertia.matrix() * x).norm() < 1e-14);
        assert!((phi.transpose() * s - phi_transpose(&x, &s)).norm() < 1e-14);
        // (V ×* Φ(V))ᵀ s = −Φ(V)ᵀ (V × s)
        let lhs =
            SMatrix::<f64, 6, 10>::from_fn(|r, c| force_cross(&x, &phi.column(c).into_owned())[r])
                .transpose()
                * s;
        assert!((lhs + phi_transpose(&x, &motion_cross(&x, &s))).norm() < 1e-14);
    }
}
