//! Classical acceleration of a frame: with `q̈ = 0` this is the bias `J̇ q̇` the constrained
//! models need.
//!
//! From the body's spatial velocity `v = (v, ω)` and spatial acceleration `a = (a, α)` carried to
//! the frame (forward pass of [`crate::forward_kinematics`], Featherstone 2008, RBDA Table 5.1), the
//! classical (conventional) acceleration of the frame origin is (spatial vs. classical
//! acceleration, RBDA ch. 2; Pinocchio `getFrameClassicalAcceleration`): `a_classical = (a + ω × v, α)`, i.e. the linear part is `d/dt` of the world
//! velocity of the frame origin, the angular part `ω̇`. `Local`: frame axes;
//! `LocalWorldAligned`: both parts rotated to world axes by `R_f`. Then
//! `a_classical = J q̈ + J̇ q̇` in the `LocalWorldAligned` convention. The forward pass runs over
//! the frame's support only (the bodies whose joints move it).

use nalgebra::{Vector3, Vector6};

use crate::data::Data;
use crate::jacobian::ReferenceFrame;
use crate::model::{check_frame, check_state, FrameId, Model};
use crate::RbdError;

/// Classical acceleration of `frame` (linear first) at `(q, v, a)` in `rf`. Uses the internal
/// buffers of `data` (the placements and velocities of [`crate::forward_kinematics`] are not
/// changed). Shapes: `q` nq, `v`, `a` nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidId`] for an
/// unknown frame, [`RbdError::InvalidValue`] for a zero free-flyer quaternion.
pub fn frame_classical_acceleration(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    frame: FrameId,
    rf: ReferenceFrame,
) -> Result<Vector6<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v), ("a", a)])?;
    check_frame(model, frame)?;
    // the forward pass over the frame's support only (the other bodies do not move it)
    let body = model.frames[frame.0].body.0;
    data.support_kinematics(model, body, q, Some(v), Some(a));
    let x = &model.frame_placements_se3[frame.0];
    let vf = x.act_inv_motion(&data.vr[body]);
    let af = x.act_inv_motion(&data.ar[body]);
    let v_lin: Vector3<f64> = vf.fixed_rows::<3>(0).into_owned();
    let w: Vector3<f64> = vf.fixed_rows::<3>(3).into_owned();
    let lin = af.fixed_rows::<3>(0) + w.cross(&v_lin);
    let ang: Vector3<f64> = af.fixed_rows::<3>(3).into_owned();
    let (lin, ang) = match rf {
        ReferenceFrame::Local => (lin, ang),
        ReferenceFrame::LocalWorldAligned => {
            let r = data.o[body].rot * x.rot;
            (r * lin, r * ang)
        }
    };
    Ok(Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jacobian::{frame_jacobian, frame_jacobian_time_variation};
    use crate::model::test_models::planar_two_link;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn planar_tip_bias_acceleration_closed_form() {
        // p = (c1 + c12, s1 + s12): d²p/dt² at q̈ = 0 is −(w1² c1 + (w1+w2)² c12, w1² s1 + (w1+w2)² s12).
        let m = planar_two_link();
        let mut d = Data::new(&m);
        let f = m.frame_id("tip").unwrap();
        let (q1, q2, w1, w2) = (0.3_f64, 0.9_f64, 1.2_f64, -0.4_f64);
        let acc = frame_classical_acceleration(
            &m,
            &mut d,
            &[q1, q2],
            &[w1, w2],
            &[0.0, 0.0],
            f,
            ReferenceFrame::LocalWorldAligned,
        )
        .unwrap();
        let w12 = w1 + w2;
        let ex = -(w1 * w1 * q1.cos() + w12 * w12 * (q1 + q2).cos());
        let ey = -(w1 * w1 * q1.sin() + w12 * w12 * (q1 + q2).sin());
        assert!((acc - Vector6::new(ex, ey, 0.0, 0.0, 0.0, 0.0)).norm() < 1e-13);
        // and equals J̇ q̇ from the time variation
        let mut dj = DMatrix::zeros(6, 2);
        frame_jacobian_time_variation(
            &m,
            &mut d,
            &[q1, q2],
            &[w1, w2],
            f,
            ReferenceFrame::LocalWorldAligned,
            &mut dj,
        )
        .unwrap();
        let djv = dj * DVector::from_column_slice(&[w1, w2]);
        assert!((Vector6::from_column_slice(djv.as_slice()) - acc).norm() < 1e-13);
    }

    #[test]
    fn acceleration_term_is_jacobian_times_a() {
        let m = planar_two_link();
        let mut d = Data::new(&m);
        let f = m.frame_id("tip").unwrap();
        let q = [0.2, -0.5];
        let a = [0.7, 1.1];
        let acc =
            frame_classical_acceleration(&m, &mut d, &q, &[0.0; 2], &a, f, ReferenceFrame::Local)
                .unwrap();
        let mut jac = DMatrix::zeros(6, 2);
        frame_jacobian(&m, &mut d, &q, f, ReferenceFrame::Local, &mut jac).unwrap();
        let ja = jac * DVector::from_column_slice(&a);
        assert!((Vector6::from_column_slice(ja.as_slice()) - acc).norm() < 1e-14);
    }
}
