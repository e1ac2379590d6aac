//! Forward kinematics: placements, spatial velocities and accelerations of all bodies.
//!
//! Forward pass, base to tips (the forward pass of Featherstone 2008, RBDA
//! Table 5.1, p. 96, body-frame form, linear-first), for body `i` with parent `λ(i)`:
//! - `parent_from_body_i = X_T,i · X_J,i(q_i)`, `world_from_body_i = world_from_body_λ · parent_from_body_i`;
//! - `v_i = X_i v_λ + S_i q̇_i` (`X_i` = body-from-parent motion transform);
//! - `a_i = X_i a_λ + S_i q̈_i + v_i × S_i q̇_i` (the joint bias `c_J = 0` for every joint kind here).
//!
//! `v_0 = a_0 = 0`; `a_i` is the true spatial acceleration (no gravity). For a mimic joint
//! `q_i = g q_m + o`, `q̇_i = g q̇_m`, `q̈_i = g q̈_m`.

use nalgebra::{Isometry3, Vector6};

use crate::data::Data;
use crate::jacobian::ReferenceFrame;
use crate::joint::{free_flyer_transform, placement_1dof, JointModel};
use crate::model::{check_configuration, check_frame, check_vector, FrameId, Model};
use crate::spatial::{motion_cross, Se3};
use crate::RbdError;

/// `parent_from_body_i(q)` of joint `i`.
#[inline(always)]
pub(crate) fn local_placement(model: &Model, i: usize, q: &[f64]) -> Se3 {
    let iq = model.idx_q[i];
    match &model.joint_models[i] {
        JointModel::FreeFlyer => {
            model.placements_se3[i].compose(&free_flyer_transform(&q[iq..iq + 7]))
        }
        joint => placement_1dof(
            joint,
            &model.placements_se3[i],
            model.multipliers[i] * q[iq] + model.offsets[i],
        ),
    }
}

/// `S_i x_i`: the joint-`i` motion produced by the generalised vector `x` (velocity or
/// acceleration), body frame.
#[inline(always)]
pub(crate) fn joint_motion(model: &Model, i: usize, x: &[f64]) -> Vector6<f64> {
    let iv = model.idx_v[i];
    if model.joint_nv[i] == 6 {
        Vector6::from_column_slice(&x[iv..iv + 6])
    } else {
        model.subspaces[i] * (model.multipliers[i] * x[iv])
    }
}

/// Adds `Sᵢᵀ f` (the generalised force of body force `f`, body frame) into `tau`, mimic-aware.
#[inline(always)]
pub(crate) fn add_joint_force(model: &Model, i: usize, f: &Vector6<f64>, tau: &mut [f64]) {
    let iv = model.idx_v[i];
    if model.joint_nv[i] == 6 {
        for k in 0..6 {
            tau[iv + k] += f[k];
        }
    } else {
        tau[iv] += model.multipliers[i] * model.subspaces[i].dot(f);
    }
}

/// The forward pass into the given buffers (no validation) over `bodies`, in an order where each
/// parent comes before its children (every body: `Model::bodies`; the support of one body,
/// `Model::support`, reversed); the other bodies' entries are left untouched, and so are
/// `vel` / `acc` when `v` / `a` are absent.
pub(crate) fn kinematics_pass(
    model: &Model,
    bodies: impl Iterator<Item = usize>,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
    li: &mut [Se3],
    o: &mut [Se3],
    vel: &mut [Vector6<f64>],
    acc: &mut [Vector6<f64>],
) {
    o[0] = Se3::identity();
    if v.is_some() {
        vel[0] = Vector6::zeros();
    }
    if a.is_some() {
        acc[0] = Vector6::zeros();
    }
    for i in bodies {
        let p = model.parents[i];
        let x = local_placement(model, i, q);
        o[i] = o[p].compose(&x);
        if let Some(v) = v {
            let vj = joint_motion(model, i, v);
            let vi = x.act_inv_motion(&vel[p]) + vj;
            vel[i] = vi;
            if let Some(a) = a {
                acc[i] =
                    x.act_inv_motion(&acc[p]) + joint_motion(model, i, a) + motion_cross(&vi, &vj);
            }
        } else if let Some(a) = a {
            acc[i] = x.act_inv_motion(&acc[p]) + joint_motion(model, i, a);
        }
        li[i] = x;
    }
}

/// Computes every body's placement `world_from_body`, and if given its spatial velocity and
/// acceleration (body frame, linear first); read them with [`Data::world_from_body`],
/// [`Data::body_velocity`], [`Data::body_acceleration`]. `v = None` / `a = None` mean zero.
///
/// Shapes: `q` nq, `v` and `a` nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`] for NaN/inf entries, [`RbdError::InvalidValue`] for a zero free-flyer
/// quaternion.
pub fn forward_kinematics(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: Option<&[f64]>,
    a: Option<&[f64]>,
) -> Result<(), RbdError> {
    data.check_fits(model)?;
    check_configuration(model, q)?;
    if let Some(v) = v {
        check_vector("v", v, model.nv)?;
    }
    if let Some(a) = a {
        check_vector("a", a, model.nv)?;
    }
    if v.is_none() {
        data.v.fill(Vector6::zeros());
    }
    if a.is_none() {
        data.a.fill(Vector6::zeros());
    }
    kinematics_pass(
        model,
        model.bodies(),
        q,
        v,
        a,
        &mut data.li,
        &mut data.o,
        &mut data.v,
        &mut data.a,
    );
    for (iso, o) in data.world_from_body.iter_mut().zip(data.o.iter()) {
        *iso = o.to_isometry();
    }
    Ok(())
}

/// `world_from_frame` from the placements of the last [`forward_kinematics`] call.
/// Panics if `frame` is not a frame of `model` (ids from [`Model::frame_id`] always are).
pub fn frame_placement(model: &Model, data: &Data, frame: FrameId) -> Isometry3<f64> {
    let f = &model.frames[frame.0];
    data.world_from_body[f.body.0] * f.body_from_frame
}

/// The twist of `frame` (linear first, at the frame origin) in `reference` axes, from the body
/// velocities of the last [`forward_kinematics`] call with `v`: `J(q) v` without forming `J`
/// (Pinocchio's `getFrameVelocity`). With `r` the frame origin in its body and `(v_b, ω_b)` the
/// body's velocity in its own frame, the origin moves with `v_b + ω_b × r`; the result is that
/// pair rotated into world axes ([`ReferenceFrame::LocalWorldAligned`]) or frame axes
/// ([`ReferenceFrame::Local`]).
///
/// # Errors
/// [`RbdError::InvalidId`] if `frame` is not a frame of `model`.
pub fn frame_velocity(
    model: &Model,
    data: &Data,
    frame: FrameId,
    reference: ReferenceFrame,
) -> Result<Vector6<f64>, RbdError> {
    check_frame(model, frame)?;
    let f = &model.frames[frame.0];
    let body_v = &data.v[f.body.0];
    let w = body_v.fixed_rows::<3>(3).into_owned();
    let v = body_v.fixed_rows::<3>(0) + w.cross(&f.body_from_frame.translation.vector);
    let rotation = match reference {
        ReferenceFrame::LocalWorldAligned => data.world_from_body[f.body.0].rotation,
        ReferenceFrame::Local => f.body_from_frame.rotation.inverse(),
    };
    let (v, w) = (rotation * v, rotation * w);
    Ok(Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_models::planar_two_link;
    use crate::model::BodyId;
    use nalgebra::Vector3;

    #[test]
    fn planar_two_link_tip_position_and_velocity() {
        let m = planar_two_link();
        let mut d = Data::new(&m);
        let (q1, q2) = (0.3_f64, -0.8_f64);
        let (w1, w2) = (0.5, 1.5);
        forward_kinematics(&m, &mut d, &[q1, q2], Some(&[w1, w2]), None).unwrap();
        let tip = frame_placement(&m, &d, m.frame_id("tip").unwrap());
        let x = q1.cos() + (q1 + q2).cos();
        let y = q1.sin() + (q1 + q2).sin();
        assert!((tip.translation.vector - Vector3::new(x, y, 0.0)).norm() < 1e-14);
        // body 2 angular velocity about z is w1 + w2; linear velocity of its origin (the elbow),
        // in body-2 coordinates, has norm |w1| · 1.
        let v2 = d.body_velocity(BodyId(2));
        assert!((v2[5] - (w1 + w2)).abs() < 1e-14);
        assert!((v2.fixed_rows::<3>(0).norm() - w1).abs() < 1e-14);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let m = planar_two_link();
        let mut d = Data::new(&m);
        assert!(matches!(
            forward_kinematics(&m, &mut d, &[0.0], None, None),
            Err(RbdError::DimensionMismatch { .. })
        ));
        assert!(matches!(
            forward_kinematics(&m, &mut d, &[0.0, f64::NAN], None, None),
            Err(RbdError::NonFinite { index: 1, .. })
        ));
        assert!(matches!(
            forward_kinematics(&m, &mut d, &[0.0, 0.0], Some(&[0.0; 3]), None),
            Err(RbdError::DimensionMismatch { .. })
        ));
    }
}
