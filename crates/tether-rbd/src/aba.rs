//! Forward dynamics `q̈ = M(q)⁻¹ (τ − h(q, q̇))` by the articulated-body algorithm (ABA).
//!
//! Featherstone, "The calculation of robot dynamics using articulated-body inertias", IJRR 2(1)
//! (1983); Featherstone 2008, RBDA §7.3, Table 7.1 (p. 132, with `c_J = 0`), body frames,
//! linear-first, gravity as the base acceleration `a_0 = −g`:
//! 1. base to tips: `v_i = X_i v_λ + S_i q̇_i`, `c_i = v_i × S_i q̇_i`, `I^A_i = I_i`,
//!    `p^A_i = v_i ×* I_i v_i`;
//! 2. tips to base: `U_i = I^A_i S_i`, `D_i = S_iᵀ U_i + armature_i`, `u_i = τ_i − S_iᵀ p^A_i`,
//!    `I^a = I^A_i − U_i D_i⁻¹ U_iᵀ`, `p^a = p^A_i + I^a c_i + U_i D_i⁻¹ u_i`,
//!    `I^A_λ += X_iᵀ I^a X_i`, `p^A_λ += X_iᵀ p^a`;
//! 3. base to tips: `a'_i = X_i a_λ + c_i`, `q̈_i = D_i⁻¹ (u_i − U_iᵀ a'_i)`, `a_i = a'_i + S_i q̈_i`.
//!
//! A free flyer (root only) has `S = 1₆`: `q̈ = (I^A)⁻¹ (τ − p^A) − a'` (6×6 Cholesky on the stack).
//!
//! Models with mimic joints break the one-joint-one-coordinate structure ABA relies on: for them
//! this falls back to `h = RNEA(q, q̇, 0)`, `M = CRBA(q)` and an in-place Cholesky solve of
//! `M q̈ = τ − h` in a buffer preallocated in [`Data`] (O(n³) instead of O(n), still no
//! allocation). Rigid-body dynamics only: damping and friction are not applied (subtract them from
//! `τ` yourself).

use nalgebra::{DVector, Matrix6, Vector6};

use crate::cholesky::{factor_in_place, solve_in_place};
use crate::crba::crba_pass;
use crate::data::Data;
use crate::kinematics::{joint_motion, local_placement};
use crate::model::{check_state, Model};
use crate::rnea::rnea_pass;
use crate::spatial::{force_cross, motion_cross, Se3};
use crate::RbdError;

/// `X_iᵀ I X_i` of a symmetric 6×6 inertia-like matrix `I = [[A, B], [Bᵀ, C]]` (linear-first),
/// given `parent_from_body = (R, p)`: `X_f I X_fᵀ` with `X_f = [[R, 0], [P R, R]]`, `P = [p]×`,
/// in block form: with `A' = R A Rᵀ`, `B' = R B Rᵀ`, `C' = R C Rᵀ`, the result is
/// `[[A', B' − A' P], [·, C' + P B' + (P B')ᵀ − P A' P]]` (symmetric).
#[inline(always)]
fn inertia_to_parent(x: &Se3, ia: &Matrix6<f64>) -> Matrix6<f64> {
    let r = &x.rot;
    let rt = r.transpose();
    let a = r * ia.fixed_view::<3, 3>(0, 0) * rt;
    let b = r * ia.fixed_view::<3, 3>(0, 3) * rt;
    let c = r * ia.fixed_view::<3, 3>(3, 3) * rt;
    let p = x.trans.cross_matrix();
    let ap = a * p;
    let top_right = b - ap;
    let pb = p * b;
    let bottom_right = c + pb + pb.transpose() - p * ap;
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&top_right);
    out.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&top_right.transpose());
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&bottom_right);
    out
}

fn aba_tree(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), RbdError> {
    let nb = model.parents.len() - 1;
    data.vr[0] = Vector6::zeros();
    for i in 1..=nb {
        let p = model.parents[i];
        let x = local_placement(model, i, q);
        let vj = joint_motion(model, i, v);
        let vi = x.act_inv_motion(&data.vr[p]) + vj;
        data.vr[i] = vi;
        data.c[i] = motion_cross(&vi, &vj);
        let inertia = &model.origin_inertias[i];
        data.ia[i] = inertia.matrix();
        data.pa[i] = force_cross(&vi, &inertia.apply(&vi));
        data.li[i] = x;
    }
    for i in (1..=nb).rev() {
        let p = model.parents[i];
        if model.joint_nv[i] == 6 {
            continue; // free flyer: root, solved in pass 3
        }
        let s = &model.subspaces[i];
        let iv = model.idx_v[i];
        let u_vec = data.ia[i] * s;
        let d = s.dot(&u_vec) + model.props[i].armature;
        if !(d > 0.0 && d.is_finite()) {
            return Err(RbdError::SingularMassMatrix { pivot: iv });
        }
        let d_inv = 1.0 / d;
        let u = tau[iv] - s.dot(&data.pa[i]);
        data.u_vec[i] = u_vec;
        data.d_inv[i] = d_inv;
        data.u_scalar[i] = u;
        if p != 0 {
            let ia = data.ia[i] - u_vec * u_vec.transpose() * d_inv;
            let pa = data.pa[i] + ia * data.c[i] + u_vec * (d_inv * u);
            let x = data.li[i];
            data.ia[p] += inertia_to_parent(&x, &ia);
            data.pa[p] += x.act_force(&pa);
        }
    }
    let g = model.gravity;
    data.ar[0] = Vector6::new(-g.x, -g.y, -g.z, 0.0, 0.0, 0.0);
    for i in 1..=nb {
        let p = model.parents[i];
        let a_prime = data.li[i].act_inv_motion(&data.ar[p]) + data.c[i];
        let iv = model.idx_v[i];
        if model.joint_nv[i] == 6 {
            let rhs = Vector6::from_column_slice(&tau[iv..iv + 6]) - data.pa[i];
            let chol = data.ia[i]
                .cholesky()
                .ok_or(RbdError::SingularMassMatrix { pivot: iv })?;
            let acc = chol.solve(&rhs) - a_prime;
            for k in 0..6 {
                data.ddq[iv + k] = acc[k];
            }
            data.ar[i] = a_prime + acc;
        } else {
            let qdd = data.d_inv[i] * (data.u_scalar[i] - data.u_vec[i].dot(&a_prime));
            data.ddq[iv] = qdd;
            data.ar[i] = a_prime + model.subspaces[i] * qdd;
        }
    }
    Ok(())
}

fn aba_mimic(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), RbdError> {
    rnea_pass(model, data, q, Some(v), None, None, true);
    crba_pass(model, data, q);
    data.chol.copy_from(&data.mass_matrix);
    for k in 0..model.nv {
        data.rhs[k] = tau[k] - data.tau[k];
    }
    factor_in_place(&mut data.chol)?;
    solve_in_place(&data.chol, &mut data.rhs);
    data.ddq.copy_from(&data.rhs);
    Ok(())
}

/// The forward dynamics into `data.ddq` (no validation): ABA, or for a model with mimic joints
/// CRBA and Cholesky.
pub(crate) fn aba_pass(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<(), RbdError> {
    if model.has_mimic {
        aba_mimic(model, data, q, v, tau)
    } else {
        aba_tree(model, data, q, v, tau)
    }
}

/// Joint accelerations `q̈` (forward dynamics) for torques `tau`, returned from `data`.
/// Shapes: `q` nq, `v`, `tau` nv; result nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a zero
/// free-flyer quaternion, [`RbdError::SingularMassMatrix`] if an articulated inertia (or, with
/// mimic joints, a Cholesky pivot) is not positive.
pub fn aba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<&'d DVector<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v), ("tau", tau)])?;
    aba_pass(model, data, q, v, tau)?;
    Ok(&data.ddq)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_models::planar_two_link;
    use crate::spatial::Inertia;
    use nalgebra::{Isometry3, Matrix3, UnitQuaternion, Vector3};

    #[test]
    fn block_inertia_transform_equals_matrix_product() {
        let inertia = Inertia::new(
            1.3,
            Vector3::new(0.1, -0.2, 0.3),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.25, -0.03, 0.02, -0.03, 0.2),
        );
        // an articulated-like (non rigid-body) symmetric matrix
        let s = Vector6::new(0.1, 0.4, -0.2, 0.3, 0.5, 0.7);
        let ia = inertia.matrix() - s * s.transpose() * 0.1;
        let x = Se3::from_isometry(&Isometry3::from_parts(
            Vector3::new(0.4, -0.1, 0.7).into(),
            UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1),
        ));
        let xf = x.force_matrix();
        let expected = xf * ia * xf.transpose();
        assert!((inertia_to_parent(&x, &ia) - expected).norm() < 1e-13);
    }

    #[test]
    fn wrong_tau_length_is_an_error() {
        let model = planar_two_link();
        let mut data = Data::new(&model);
        let r = aba(&model, &mut data, &[0.0; 2], &[0.0; 2], &[0.0; 3]);
        assert!(matches!(
            r,
            Err(RbdError::DimensionMismatch { what: "tau", .. })
        ));
    }
}
