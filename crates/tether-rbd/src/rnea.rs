//! Inverse dynamics by the recursive Newton–Euler algorithm (RNEA): `τ = M(q) q̈ + h(q, q̇) − Σ Jᵀ f_ext`.
//!
//! Luh, Walker & Paul, "On-line computational scheme for mechanical manipulators", ASME J. Dyn.
//! Syst. Meas. Control 102 (1980); spatial form of Featherstone 2008, RBDA §5.3, Table 5.1
//! (p. 96), body frames, linear-first. Gravity enters as a fictitious base acceleration
//! `a_0 = −g` (RBDA §5.3).
//!
//! Forward pass (base to tips), body `i` with parent `λ`:
//! `v_i = X_i v_λ + S_i q̇_i`, `a_i = X_i a_λ + S_i q̈_i + v_i × S_i q̇_i`,
//! `f_i = I_i a_i + v_i ×* I_i v_i − f_ext,i`.
//! Backward pass (tips to base): `τ_i = S_iᵀ f_i`, `f_λ += X_iᵀ f_i` (λ's coordinates).
//! A mimic joint `i` of `m` with multiplier `g` adds `g S_iᵀ f_i` to `τ_m`.
//! Armature adds `armature_i q̈_i` (`g² armature_i q̈_m` for a mimic), matching [`crate::crba`].
//!
//! This is the rigid-body dynamics only: joint damping and friction from
//! [`crate::JointProperties`] are NOT included; add them to `τ` yourself if wanted.

use nalgebra::{DVector, Vector6};

use crate::data::Data;
use crate::kinematics::{add_joint_force, joint_motion, local_placement};
use crate::model::{check_state, Model};
use crate::spatial::{force_cross, motion_cross};
use crate::RbdError;

/// The two RNEA passes into `data.tau` (no validation). `v`/`a` `None` mean zero; `gravity`
/// false drops gravity.
pub(crate) fn rnea_pass(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    f_ext: Option<&[Vector6<f64>]>,
    gravity: bool,
) {
    let g = if gravity {
        model.gravity
    } else {
        nalgebra::Vector3::zeros()
    };
    data.vr[0] = Vector6::zeros();
    data.ar[0] = Vector6::new(-g.x, -g.y, -g.z, 0.0, 0.0, 0.0);
    data.f[0] = Vector6::zeros();
    let nb = model.parents.len() - 1;
    for i in 1..=nb {
        let p = model.parents[i];
        let x = local_placement(model, i, q);
        let inertia = &model.origin_inertias[i];
        let mut ai = x.act_inv_motion(&data.ar[p]);
        if let Some(a) = a {
            ai += joint_motion(model, i, a);
        }
        let fi = if let Some(v) = v {
            let vj = joint_motion(model, i, v);
            let vi = x.act_inv_motion(&data.vr[p]) + vj;
            ai += motion_cross(&vi, &vj);
            data.vr[i] = vi;
            inertia.apply(&ai) + force_cross(&vi, &inertia.apply(&vi))
        } else {
            inertia.apply(&ai)
        };
        data.ar[i] = ai;
        data.f[i] = match f_ext {
            Some(fe) => fi - fe[i],
            None => fi,
        };
        data.li[i] = x;
    }
    data.tau.fill(0.0);
    let tau = data.tau.as_mut_slice();
    // Force from child `i + 1` onto body `i` when `parent(i + 1) = i` (a chain), kept in registers
    // instead of a store/reload through `data.f`.
    let mut carry = Vector6::zeros();
    for i in (1..=nb).rev() {
        let fi = data.f[i] + carry;
        carry = Vector6::zeros();
        add_joint_force(model, i, &fi, tau);
        let p = model.parents[i];
        if p != 0 {
            let fp = data.li[i].act_force(&fi);
            if p + 1 == i {
                carry = fp;
            } else {
                data.f[p] += fp;
            }
        }
    }
    if let Some(a) = a {
        for i in 1..=nb {
            let arm = model.props[i].armature;
            if arm != 0.0 {
                let g = model.multipliers[i];
                let iv = model.idx_v[i];
                tau[iv] += g * g * arm * a[iv];
            }
        }
    }
}

/// Joint torques `τ = M(q) a + h(q, v)` (inverse dynamics), returned from `data`.
/// Shapes: `q` nq, `v`, `a` nv; result nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a
/// zero free-flyer quaternion.
pub fn rnea<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<&'d DVector<f64>, RbdError> {
    check_inputs(model, data, q, v, a, None)?;
    rnea_pass(model, data, q, Some(v), Some(a), None, true);
    Ok(&data.tau)
}

/// As [`rnea`] with one external wrench per body: `f_ext[i]` acts ON body `i`, body-`i` frame,
/// linear first (`f_ext[0]`, the universe, is ignored). `τ = M a + h − Σ_i J_iᵀ f_ext,i`.
///
/// # Errors
/// As [`rnea`]; [`RbdError::DimensionMismatch`] if `f_ext.len() != nbodies + 1`,
/// [`RbdError::NonFinite`] for a non-finite wrench (index = 6 · body + component).
pub fn rnea_with_external_forces<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: &[Vector6<f64>],
) -> Result<&'d DVector<f64>, RbdError> {
    check_inputs(model, data, q, v, a, Some(f_ext))?;
    rnea_pass(model, data, q, Some(v), Some(a), Some(f_ext), true);
    Ok(&data.tau)
}

/// Checks the inputs of inverse dynamics: `data` fits `model`, `q`, `v`, `a` and (if given) the
/// external wrenches.
pub(crate) fn check_inputs(
    model: &Model,
    data: &Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: Option<&[Vector6<f64>]>,
) -> Result<(), RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v), ("a", a)])?;
    match f_ext {
        Some(f_ext) => check_external_forces(model, f_ext),
        None => Ok(()),
    }
}

/// Checks one finite wrench per body (`f_ext[0]`, the universe's, is not read).
pub(crate) fn check_external_forces(model: &Model, f_ext: &[Vector6<f64>]) -> Result<(), RbdError> {
    if f_ext.len() != model.nbodies() + 1 {
        return Err(RbdError::DimensionMismatch {
            what: "f_ext",
            expected: model.nbodies() + 1,
            got: f_ext.len(),
        });
    }
    for (b, f) in f_ext.iter().enumerate().skip(1) {
        if let Some(k) = f.iter().position(|x| !x.is_finite()) {
            return Err(RbdError::NonFinite {
                what: "f_ext",
                index: 6 * b + k,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jacobian::{frame_jacobian, ReferenceFrame};
    use crate::model::test_models::two_link;
    use nalgebra::{DMatrix, Vector3};

    /// A two-link planar arm as in Hassan, Wali & Abdalla, §3: point masses m1, m2 at the link
    /// tips, lengths l1, l2, gravity along −y (the plane of motion is x–y).
    fn planar2(m1: f64, m2: f64, l1: f64, l2: f64) -> Model {
        let mut b = two_link(m1, m2, l1, l2);
        b.gravity(Vector3::new(0.0, -9.81, 0.0));
        b.build().unwrap()
    }

    #[test]
    fn two_link_closed_form() {
        let (m1, m2, l1, l2, g) = (1.3, 0.7, 0.9, 0.6, 9.81);
        let model = planar2(m1, m2, l1, l2);
        let mut data = Data::new(&model);
        let (q1, q2) = (0.4_f64, -1.1_f64);
        let (d1, d2) = (0.8, -0.3);
        let (a1, a2) = (0.5, 1.7);
        let tau = rnea(&model, &mut data, &[q1, q2], &[d1, d2], &[a1, a2])
            .unwrap()
            .clone();
        let (c2, s2) = (q2.cos(), q2.sin());
        let m11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * c2;
        let m12 = m2 * l2 * l2 + m2 * l1 * l2 * c2;
        let m22 = m2 * l2 * l2;
        let hh = m2 * l1 * l2 * s2;
        let g1 = (m1 + m2) * g * l1 * q1.cos() + m2 * g * l2 * (q1 + q2).cos();
        let g2 = m2 * g * l2 * (q1 + q2).cos();
        let t1 = m11 * a1 + m12 * a2 - hh * (2.0 * d1 * d2 + d2 * d2) + g1;
        let t2 = m12 * a1 + m22 * a2 + hh * d1 * d1 + g2;
        assert!((tau[0] - t1).abs() < 1e-12, "{} vs {t1}", tau[0]);
        assert!((tau[1] - t2).abs() < 1e-12, "{} vs {t2}", tau[1]);
    }

    #[test]
    fn external_wrench_enters_through_jacobian_transpose() {
        let model = planar2(1.0, 2.0, 1.0, 0.5);
        let mut data = Data::new(&model);
        let q = [0.3, 0.6];
        let v = [0.2, -0.4];
        let a = [0.1, 0.9];
        let tau0 = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let f = Vector6::new(1.0, -2.0, 0.5, 0.3, 0.2, -0.7);
        let mut fext = vec![Vector6::zeros(); 3];
        fext[2] = f;
        let tau1 = rnea_with_external_forces(&model, &mut data, &q, &v, &a, &fext)
            .unwrap()
            .clone();
        let frame = model.frame_id("l2").unwrap();
        let mut jac = DMatrix::zeros(6, 2);
        frame_jacobian(
            &model,
            &mut data,
            &q,
            frame,
            ReferenceFrame::Local,
            &mut jac,
        )
        .unwrap();
        let expected = tau0 - jac.transpose() * nalgebra::DVector::from_column_slice(f.as_slice());
        assert!((tau1 - expected).norm() < 1e-12);
        fext.pop();
        assert!(matches!(
            rnea_with_external_forces(&model, &mut data, &q, &v, &a, &fext),
            Err(RbdError::DimensionMismatch { .. })
        ));
    }

    #[test]
    fn bad_inputs_are_errors() {
        let model = planar2(1.0, 1.0, 1.0, 1.0);
        let mut data = Data::new(&model);
        assert!(matches!(
            rnea(&model, &mut data, &[0.0; 2], &[0.0; 2], &[0.0; 1]),
            Err(RbdError::DimensionMismatch { what: "a", .. })
        ));
        assert!(matches!(
            rnea(
                &model,
                &mut data,
                &[0.0; 2],
                &[f64::INFINITY, 0.0],
                &[0.0; 2]
            ),
            Err(RbdError::NonFinite {
                what: "v",
                index: 0
            })
        ));
    }
}
