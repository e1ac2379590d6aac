//! Frame Jacobian `J(q)` (6 × nv, linear rows first) and its time variation `J̇(q, q̇)`.
//!
//! The column of joint `j` (an ancestor of the frame's body, or the body itself) is its motion
//! subspace carried to the world (Featherstone 2008, RBDA ch. 4; Pinocchio `computeJointJacobians`):
//! `J_w,j = world_from_body_j · S_j` (spatial, world axes, at the world origin). The frame's
//! velocity is `v = J q̇`, in one of two [`ReferenceFrame`]s:
//! - `LocalWorldAligned` (frame origin `p_f`, world axes): `J_lin = J_w,lin − p_f × J_w,ang`,
//!   `J_ang = J_w,ang` (for a revolute joint with world axis `a` at `p_j`: `a × (p_f − p_j)`);
//! - `Local` (frame origin, frame axes): `R_fᵀ` applied to both parts of the above.
//!
//! `frame_jacobian` computes the world placements of the frame's support only (no velocities; the
//! joint rotation about a coordinate axis is applied to the columns, see `world_placement.rs`) and
//! then each column directly from the joint's world axis `a = R_j S_j,ang` and origin `p_j`:
//! `(a × (p_f − p_j), a)` for a revolute joint, `(R_j S_j,lin, 0)` for a prismatic one.
//!
//! Time variation (the exact `d/dt J(q(t))` for `q̇ = v`): with constant `S_j` in body `j`,
//! `J̇_w,j = v_w,j × J_w,j` (motion cross product with body `j`'s world spatial velocity, as in
//! Pinocchio's `computeJointJacobiansTimeVariation`). Then
//! `J̇_lin = J̇_w,lin − ṗ_f × J_w,ang − p_f × J̇_w,ang` with `ṗ_f` the frame origin's world velocity,
//! and for `Local`: `J̇ = R_fᵀ (J̇_lwa − ω × J_lwa)` per 3-vector part (`ω` the frame's world angular
//! velocity). Mimic joint `i` of `m` adds `g_i` times its column to column `m`.
//!
//! Difference from Pinocchio: `LocalWorldAligned` agrees with Pinocchio's
//! `getFrameJacobianTimeVariation`; for `Local` Pinocchio returns `X_f⁻¹ J̇_w`, which differs from
//! the exact derivative here by `v_f × J_local` (`v_f` the frame's local spatial velocity). The
//! products with `q̇` agree (`v_f × v_f = 0`) and equal the local SPATIAL acceleration at `q̈ = 0`,
//! not the classical one of [`crate::frame_classical_acceleration`] (which adds `ω × v`).

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use crate::data::Data;
use crate::joint::JointModel;
use crate::model::{check_configuration, check_frame, check_state, FrameId, Model};
use crate::spatial::{motion_cross, Se3};
use crate::world_placement::world_placement;
use crate::RbdError;

/// Where a frame quantity is expressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReferenceFrame {
    /// At the frame origin, frame axes.
    Local,
    /// At the frame origin, world axes.
    LocalWorldAligned,
}

pub(crate) fn check_matrix(
    what: &'static str,
    m: &DMatrix<f64>,
    rows: usize,
    cols: usize,
) -> Result<(), RbdError> {
    if m.nrows() != rows {
        return Err(RbdError::DimensionMismatch {
            what,
            expected: rows,
            got: m.nrows(),
        });
    }
    if m.ncols() != cols {
        return Err(RbdError::DimensionMismatch {
            what,
            expected: cols,
            got: m.ncols(),
        });
    }
    Ok(())
}

/// Splits a spatial vector into its linear and angular 3-vectors.
#[inline(always)]
pub(crate) fn parts(m: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        m.fixed_rows::<3>(0).into_owned(),
        m.fixed_rows::<3>(3).into_owned(),
    )
}

#[inline(always)]
fn join(lin: &Vector3<f64>, ang: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

/// The unit motion of velocity coordinate `k` of joint `j` (body frame), times its multiplier.
#[inline(always)]
fn column_motion(model: &Model, j: usize, k: usize) -> Vector6<f64> {
    if model.joint_nv[j] == 6 {
        let mut e = Vector6::zeros();
        e[k] = 1.0;
        e
    } else {
        model.subspaces[j] * model.multipliers[j]
    }
}

/// Computes the frame Jacobian into `jac` (6 × nv, linear rows first) at configuration `q`.
/// Uses the internal placement buffers of `data` (the placements read by
/// [`crate::frame_placement`] are not changed). Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for a `q` or `jac` of the wrong size, [`RbdError::NonFinite`],
/// [`RbdError::InvalidId`] for an unknown frame, [`RbdError::InvalidValue`] for a zero
/// free-flyer quaternion.
pub fn frame_jacobian(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    frame: FrameId,
    rf: ReferenceFrame,
    jac: &mut DMatrix<f64>,
) -> Result<(), RbdError> {
    data.check_fits(model)?;
    check_configuration(model, q)?;
    check_frame(model, frame)?;
    check_matrix("jac", jac, 6, model.nv)?;
    let body = model.frames[frame.0].body.0;
    // World placements of the frame's support only, base to frame, each from its parent's (the
    // previous one, kept in registers).
    let n = model.support(body, &mut data.path);
    let o = &mut data.o;
    o[0] = Se3::identity();
    let mut prev = Se3::identity();
    for &i in data.path[..n].iter().rev() {
        prev = world_placement(model, i, &prev, q);
        o[i] = prev;
    }
    let ob = &o[body];
    let fp = &model.frame_placements_se3[frame.0];
    let pf = ob.trans + ob.rot * fp.trans;
    let rt = match rf {
        ReferenceFrame::Local => Some((ob.rot * fp.rot).transpose()),
        ReferenceFrame::LocalWorldAligned => None,
    };
    let rt = rt.as_ref();
    jac.as_mut_slice().fill(0.0);
    let cols = jac.as_mut_slice();
    let mut j = body;
    while j != 0 {
        let oj = &o[j];
        let iv = model.idx_v[j];
        let g = model.multipliers[j];
        // a revolute column: axis `a` (world) through the joint origin, `(a × (p_f − p_j), a)`
        let revolute = |a: Vector3<f64>| (a.cross(&(pf - oj.trans)), a);
        match &model.joint_models[j] {
            JointModel::RevoluteAligned { k, sign } => {
                let (lin, ang) = revolute(oj.rot.column(*k) * (sign * g));
                add_column(cols, iv, &lin, &ang, rt);
            }
            JointModel::Revolute { axis } => {
                let (lin, ang) = revolute(oj.rot * (axis * g));
                add_column(cols, iv, &lin, &ang, rt);
            }
            JointModel::Prismatic { axis } => {
                add_column(cols, iv, &(oj.rot * (axis * g)), &Vector3::zeros(), rt);
            }
            JointModel::FreeFlyer => {
                for k in 0..3 {
                    let a = oj.rot.column(k).into_owned();
                    add_column(cols, iv + k, &a, &Vector3::zeros(), rt);
                    let (lin, ang) = revolute(a);
                    add_column(cols, iv + 3 + k, &lin, &ang, rt);
                }
            }
        }
        j = model.parents[j];
    }
    Ok(())
}

/// Adds the column `(lin, ang)` (world axes), rotated by `rt` if given, to column `col` of the
/// column-major 6-row matrix `cols`.
#[inline(always)]
fn add_column(
    cols: &mut [f64],
    col: usize,
    lin: &Vector3<f64>,
    ang: &Vector3<f64>,
    rt: Option<&Matrix3<f64>>,
) {
    let (l, a) = match rt {
        Some(r) => (r * lin, r * ang),
        None => (*lin, *ang),
    };
    let dst = &mut cols[6 * col..6 * col + 6];
    for k in 0..3 {
        dst[k] += l[k];
        dst[3 + k] += a[k];
    }
}

/// Computes `J̇(q, v)` of the frame into `djac` (6 × nv), in the same convention as
/// [`frame_jacobian`]: the exact time derivative of that Jacobian along `q̇ = v`. Allocates
/// nothing.
///
/// # Errors
/// As [`frame_jacobian`], plus the checks of `v` (nv, finite) and `djac` (6 × nv).
pub fn frame_jacobian_time_variation(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    frame: FrameId,
    rf: ReferenceFrame,
    djac: &mut DMatrix<f64>,
) -> Result<(), RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v)])?;
    check_frame(model, frame)?;
    check_matrix("djac", djac, 6, model.nv)?;
    let body = model.frames[frame.0].body.0;
    data.support_kinematics(model, body, q, Some(v), None);
    let of: Se3 = data.o[body].compose(&model.frame_placements_se3[frame.0]);
    let rt = of.rot.transpose();
    let (vb_lin, w_body) = parts(&data.o[body].act_motion(&data.vr[body]));
    // world velocity of the frame origin
    let pf_dot = vb_lin + w_body.cross(&of.trans);
    djac.fill(0.0);
    let mut j = body;
    while j != 0 {
        let iv = model.idx_v[j];
        let ov = data.o[j].act_motion(&data.vr[j]);
        for k in 0..model.joint_nv[j] {
            let jw = data.o[j].act_motion(&column_motion(model, j, k));
            let djw = motion_cross(&ov, &jw);
            let (jw_lin, jw_ang) = parts(&jw);
            let (djw_lin, djw_ang) = parts(&djw);
            let d_lin = djw_lin - pf_dot.cross(&jw_ang) - of.trans.cross(&djw_ang);
            let col = match rf {
                ReferenceFrame::LocalWorldAligned => join(&d_lin, &djw_ang),
                ReferenceFrame::Local => {
                    let lin = jw_lin - of.trans.cross(&jw_ang);
                    join(
                        &(rt * (d_lin - w_body.cross(&lin))),
                        &(rt * (djw_ang - w_body.cross(&jw_ang))),
                    )
                }
            };
            let mut dst = djac.column_mut(iv + k);
            dst += col;
        }
        j = model.parents[j];
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{forward_kinematics, frame_placement};
    use crate::model::{BodyId, FrameKind, JointKind, ModelBuilder};
    use crate::spatial::Inertia;
    use nalgebra::{Isometry3, Matrix3, Unit, UnitQuaternion};

    fn arm() -> Model {
        let mut b = ModelBuilder::new("arm");
        let inertia = Inertia::new(1.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::identity() * 0.02);
        let l1 = b
            .add_body(
                BodyId(0),
                "j1",
                JointKind::Revolute {
                    axis: Vector3::z_axis(),
                },
                Isometry3::identity(),
                inertia,
                "l1",
            )
            .unwrap();
        let l2 = b
            .add_body(
                l1,
                "j2",
                JointKind::Prismatic {
                    axis: Unit::new_normalize(Vector3::new(1.0, 0.5, 0.0)),
                },
                Isometry3::from_parts(
                    Vector3::new(0.0, 0.2, 0.4).into(),
                    UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1),
                ),
                inertia,
                "l2",
            )
            .unwrap();
        let l3 = b
            .add_body(
                l2,
                "j3",
                JointKind::Revolute {
                    axis: Unit::new_normalize(Vector3::new(0.0, 1.0, 1.0)),
                },
                Isometry3::translation(0.3, 0.0, 0.1),
                inertia,
                "l3",
            )
            .unwrap();
        b.add_frame(
            "tool",
            l3,
            Isometry3::from_parts(
                Vector3::new(0.1, 0.2, 0.3).into(),
                UnitQuaternion::from_euler_angles(-0.4, 0.6, 0.2),
            ),
            FrameKind::Operational,
        )
        .unwrap();
        b.build().unwrap()
    }

    /// Frame velocity (LWA) from a finite difference of placements along `q + v h`.
    fn fd_velocity(m: &Model, q: &[f64], v: &[f64], frame: FrameId) -> Vector6<f64> {
        let h = 1e-7;
        let mut d = Data::new(m);
        forward_kinematics(m, &mut d, q, None, None).unwrap();
        let x0 = frame_placement(m, &d, frame);
        let q1 = m.integrate(q, v, h).unwrap();
        forward_kinematics(m, &mut d, q1.as_slice(), None, None).unwrap();
        let x1 = frame_placement(m, &d, frame);
        let lin = (x1.translation.vector - x0.translation.vector) / h;
        let ang = (x1.rotation * x0.rotation.inverse()).scaled_axis() / h;
        join(&lin, &ang)
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let m = arm();
        let f = m.frame_id("tool").unwrap();
        let q = [0.4, 0.2, -0.7];
        let v = [0.3, -0.5, 0.9];
        let mut d = Data::new(&m);
        let mut jac = DMatrix::zeros(6, 3);
        frame_jacobian(
            &m,
            &mut d,
            &q,
            f,
            ReferenceFrame::LocalWorldAligned,
            &mut jac,
        )
        .unwrap();
        let jv = &jac * nalgebra::DVector::from_column_slice(&v);
        let fd = fd_velocity(&m, &q, &v, f);
        assert!((Vector6::from_column_slice(jv.as_slice()) - fd).norm() < 1e-6);
        let mut jl = DMatrix::zeros(6, 3);
        frame_jacobian(&m, &mut d, &q, f, ReferenceFrame::Local, &mut jl).unwrap();
        forward_kinematics(&m, &mut d, &q, None, None).unwrap();
        let r = frame_placement(&m, &d, f)
            .rotation
            .to_rotation_matrix()
            .into_inner();
        let top = r * jl.fixed_view::<3, 3>(0, 0);
        assert!((top - jac.fixed_view::<3, 3>(0, 0)).norm() < 1e-14);
    }

    #[test]
    fn time_variation_matches_finite_differences() {
        let m = arm();
        let f = m.frame_id("tool").unwrap();
        let q = [0.4, 0.2, -0.7];
        let v = [0.3, -0.5, 0.9];
        let h = 1e-6;
        let mut d = Data::new(&m);
        for rf in [ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned] {
            let mut dj = DMatrix::zeros(6, 3);
            frame_jacobian_time_variation(&m, &mut d, &q, &v, f, rf, &mut dj).unwrap();
            let (mut jp, mut jm) = (DMatrix::zeros(6, 3), DMatrix::zeros(6, 3));
            let qp = m.integrate(&q, &v, h).unwrap();
            let qm = m.integrate(&q, &v, -h).unwrap();
            frame_jacobian(&m, &mut d, qp.as_slice(), f, rf, &mut jp).unwrap();
            frame_jacobian(&m, &mut d, qm.as_slice(), f, rf, &mut jm).unwrap();
            let fd = (jp - jm) / (2.0 * h);
            let err = (fd - &dj).norm();
            assert!(err < 1e-7, "{rf:?}: {err}");
        }
    }

    #[test]
    fn wrong_shapes_are_errors() {
        let m = arm();
        let mut d = Data::new(&m);
        let mut jac = DMatrix::zeros(6, 2);
        let f = m.frame_id("tool").unwrap();
        let r = frame_jacobian(&m, &mut d, &[0.0; 3], f, ReferenceFrame::Local, &mut jac);
        assert!(matches!(r, Err(RbdError::DimensionMismatch { .. })));
        let mut jac = DMatrix::zeros(6, 3);
        let r = frame_jacobian(
            &m,
            &mut d,
            &[0.0; 3],
            FrameId(99),
            ReferenceFrame::Local,
            &mut jac,
        );
        assert!(matches!(r, Err(RbdError::InvalidId { .. })));
    }
}
