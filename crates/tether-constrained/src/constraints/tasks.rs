//! Task constraint sets: the constraints of the two benchmark tasks of Tahboub et al. 1991
//! (docs/theory/tahboub1991.md; labels `T12` … are the paper's equation numbers) for any hole
//! frame, helix radius and pitch, and frame-fixed axes. They take parameters only; the paper's
//! values are the scenarios' (`xtask::scenarios::tahboub1991`).
//!
//! Peg in hole (T12–T15), with the tool point `P_t`, the tool's normal and binormal axes
//! `N_t = R n_f`, `B_t = R b_f` (frame-fixed `n_f`, `b_f`) and the hole frame
//! `(T_t0, N_t0, B_t0, P_t0)` at t = 0:
//!
//! ```text
//! T12  N_t·T_t0 = 0      T13  B_t·T_t0 = 0
//! T14  (P_t − P_t0)·N_t0 = 0      T15  (P_t − P_t0)·B_t0 = 0
//! ```
//!
//! Machining inside a cylinder (T16, T17′, T18): `P_x² + P_y² = a²`, `T_z = c/L` with
//! `L = √(a² + c²)` and `T_t = R t_f`, `P_z = c (atan2(P_y, P_x) + 2πk)`. T17′ is the
//! tangential-orientation constraint that replaces the paper's eq. (17) `N_z = 0`.

use nalgebra::{Isometry3, Vector3};

use crate::constraint::HolonomicConstraint;
use crate::constraints::{AxisComponent, HelixGroove, PointOnCylinder, PointOnPlane};
use crate::ConstrainedError;

/// The four peg-in-hole constraints T12–T15 on frame `frame`.
///
/// `world_from_hole`: the hole frame at t = 0, whose x, y, z axes are `T_t0, N_t0, B_t0` and
/// origin `P_t0`. `normal_in_frame`, `binormal_in_frame`: the frame-fixed axes that are `N_t`
/// and `B_t` (for the tool of docs/theory/tahboub1991.md: tool x and tool y).
///
/// # Errors
/// [`ConstrainedError::InvalidConstraint`] for zero axes.
pub fn peg_in_hole(
    frame: &str,
    world_from_hole: &Isometry3<f64>,
    normal_in_frame: Vector3<f64>,
    binormal_in_frame: Vector3<f64>,
) -> Result<Vec<Box<dyn HolonomicConstraint>>, ConstrainedError> {
    let r = world_from_hole.rotation;
    let (t0, n0, b0) = (r * Vector3::x(), r * Vector3::y(), r * Vector3::z());
    let p0 = world_from_hole.translation.vector;
    Ok(vec![
        Box::new(AxisComponent::perpendicular(
            "T12 N_t·T_t0",
            frame,
            normal_in_frame,
            t0,
        )?),
        Box::new(AxisComponent::perpendicular(
            "T13 B_t·T_t0",
            frame,
            binormal_in_frame,
            t0,
        )?),
        Box::new(PointOnPlane::new("T14 (P_t−P_t0)·N_t0", frame, p0, n0)?),
        Box::new(PointOnPlane::new("T15 (P_t−P_t0)·B_t0", frame, p0, b0)?),
    ])
}

/// The machining constraints T16, T17′, T18 on frame `frame` for the helix of radius `radius`
/// and pitch `pitch` about the world z axis; `tangent_in_frame` is the frame-fixed axis that
/// is the helix tangent `T_t` (the tool of docs/theory/tahboub1991.md: tool x).
///
/// # Errors
/// [`ConstrainedError::InvalidConstraint`] for a non-positive radius, zero pitch or zero axis.
pub fn helix_machining(
    frame: &str,
    radius: f64,
    pitch: f64,
    tangent_in_frame: Vector3<f64>,
) -> Result<Vec<Box<dyn HolonomicConstraint>>, ConstrainedError> {
    let length = radius.hypot(pitch);
    Ok(vec![
        Box::new(PointOnCylinder::about_world_z(
            "T16 P_x²+P_y²−a²",
            frame,
            radius,
        )?),
        Box::new(AxisComponent::new(
            "T17' T_z−c/L",
            frame,
            tangent_in_frame,
            Vector3::z(),
            pitch / length,
        )?),
        Box::new(HelixGroove::about_world_z("T18 P_z−c·θ", frame, pitch)?),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::{assert_rows_match_finite_differences, row_at_rest};
    use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion};

    #[test]
    fn peg_constraints_vanish_on_the_hole_axis_and_react_across_it() {
        // Hole frame: T0 = +x, N0 = z, B0 = −y ... any proper rotation.
        let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
            Vector3::x(),
            Vector3::z(),
            -Vector3::y(),
        ]));
        let hole = Isometry3::from_parts(
            Translation3::new(0.6, -0.15, 0.46),
            UnitQuaternion::from_rotation_matrix(&r),
        );
        let cs = peg_in_hole("tool", &hole, Vector3::x(), Vector3::y()).unwrap();
        // The tool frame: z = T0, x = N0, y = B0, pushed along T0 and turned about it.
        let tool_rot = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
            Vector3::z(),
            -Vector3::y(),
            Vector3::x(),
        ]));
        let turned = Rotation3::from_axis_angle(&Vector3::x_axis(), 0.3) * tool_rot;
        let tool = Isometry3::from_parts(
            Translation3::new(0.68, -0.15, 0.46),
            UnitQuaternion::from_rotation_matrix(&turned),
        );
        for c in &cs {
            let row = row_at_rest(c.as_ref(), &tool).unwrap();
            assert!(row.residual.abs() < 1e-15, "{}", c.row_name(0));
            // Every reaction is perpendicular to the hole axis: no force or moment along T0.
            let f = row.gradient.fixed_rows::<3>(0).into_owned();
            let m = row.gradient.fixed_rows::<3>(3).into_owned();
            assert!(f.x.abs() < 1e-15 && m.x.abs() < 1e-15);
            assert!(row.gradient.norm() > 0.99);
        }
    }

    #[test]
    fn task_sets_rows_and_derivatives_match_finite_differences() {
        let hole = Isometry3::from_parts(
            Translation3::new(0.6, -0.15, 0.46),
            UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
        );
        let mut cs = peg_in_hole("tool", &hole, Vector3::x(), Vector3::y()).unwrap();
        cs.extend(helix_machining("tool", 0.4, 0.03, Vector3::x()).unwrap());
        for c in &cs {
            assert!(c.has_derivatives(), "{}", c.row_name(0));
            assert_rows_match_finite_differences(c.as_ref(), &[-0.25, 0.0, 0.3]);
        }
    }

    #[test]
    fn machining_t17_prime_holds_on_the_helix_tangent() {
        let (a, c) = (0.4, 0.03);
        let cs = helix_machining("tool", a, c, Vector3::x()).unwrap();
        let l: f64 = 0.7;
        let length = a.hypot(c);
        let t = Vector3::new(-a * l.sin(), a * l.cos(), c) / length;
        let n = -Vector3::new(l.cos(), l.sin(), 0.0);
        let b = t.cross(&n);
        let rot = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[t, n, b]));
        let at = Isometry3::from_parts(
            Translation3::new(a * l.cos(), a * l.sin(), c * l),
            UnitQuaternion::from_rotation_matrix(&rot),
        );
        for cst in &cs {
            let row = row_at_rest(cst.as_ref(), &at).unwrap();
            assert!(row.residual.abs() < 1e-15, "{}", cst.row_name(0));
        }
        // T17′'s reaction is a pure moment about N (docs/theory/tahboub1991.md).
        let row = row_at_rest(cs[1].as_ref(), &at).unwrap();
        let m = row.gradient.fixed_rows::<3>(3).into_owned();
        assert!(m.cross(&n).norm() < 1e-15 && m.norm() > 0.9);
    }
}
