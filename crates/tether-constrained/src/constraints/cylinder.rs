//! Point on a cylinder: the origin `p` of a frame stays at distance `a` from an axis. Tahboub et
//! al. 1991, eq. (16) (`P_x² + P_y² = a²`, the axis being the floor frame's z axis).
//!
//! The axis is the z axis of a fixed frame `world_from_axis = (R_a, o)`. With the local point
//! `(x, y, z) = R_aᵀ (p − o)` and local velocity `(ẋ, ẏ, ż) = R_aᵀ V`:
//!
//! ```text
//! Φ = x² + y² − a²,   c = [R_a (2x, 2y, 0); 0],   d = 2 (ẋ² + ẏ²)
//! ```
//!
//! Derivatives, with `P = diag(1, 1, 0)`: `∂c/∂p = 2 R_a P R_aᵀ` (the only non-zero block),
//! `∂d/∂V = R_a (4ẋ, 4ẏ, 0)`, `∂d/∂X = 0`.
//!
//! # Errors
//! On the axis (`x² + y²` below [`AXIS_TOLERANCE`]·a²) the gradient vanishes:
//! [`ConstrainedError::DegenerateGeometry`].

use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::constraint::{ConstraintRow, RowDerivatives};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::{check_radius, translational_derivatives, translational_row};
use crate::ConstrainedError;

/// Relative squared distance from the axis, `(x² + y²)/a²`, below which the gradient of a
/// cylinder, circle or helix row is considered to vanish.
pub const AXIS_TOLERANCE: f64 = 1e-12;

/// Local coordinates and velocity of the frame origin in the axis frame.
pub(crate) fn axis_local(
    world_from_axis: &Isometry3<f64>,
    at: FrameMotion<'_>,
) -> (Vector3<f64>, Vector3<f64>) {
    let p = world_from_axis.inverse_transform_point(&at.origin().into());
    let v = world_from_axis
        .rotation
        .inverse_transform_vector(&at.twist.fixed_rows::<3>(0).into_owned());
    (p.coords, v)
}

/// `x² + y² = a²` in the axis frame, for the origin of frame `frame`.
#[derive(Debug, Clone)]
pub struct PointOnCylinder {
    label: Label,
    world_from_axis: Isometry3<f64>,
    radius: f64,
}

impl PointOnCylinder {
    /// The cylinder of radius `radius` about the z axis of `world_from_axis`.
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] for a radius that is not finite and positive.
    pub fn new(
        name: &str,
        frame: &str,
        world_from_axis: Isometry3<f64>,
        radius: f64,
    ) -> Result<Self, ConstrainedError> {
        check_radius(name, radius)?;
        Ok(Self {
            label: Label::new(name, frame),
            world_from_axis,
            radius,
        })
    }

    /// Tahboub et al. 1991, eq. (16): the cylinder `P_x² + P_y² = a²` about the world z axis.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn about_world_z(name: &str, frame: &str, radius: f64) -> Result<Self, ConstrainedError> {
        Self::new(name, frame, Isometry3::identity(), radius)
    }
}

/// The row `x² + y² − a²` shared by the cylinder and the circle.
pub(crate) fn radial_row(
    name: &str,
    world_from_axis: &Isometry3<f64>,
    radius: f64,
    local: &Vector3<f64>,
    local_velocity: &Vector3<f64>,
) -> Result<ConstraintRow, ConstrainedError> {
    let rho2 = local.x * local.x + local.y * local.y;
    if rho2 <= AXIS_TOLERANCE * radius * radius {
        return Err(ConstrainedError::DegenerateGeometry {
            row: name.to_string(),
            reason: format!("point on the axis (distance² {rho2:e}): gradient vanishes"),
        });
    }
    let grad = world_from_axis.rotation * Vector3::new(2.0 * local.x, 2.0 * local.y, 0.0);
    Ok(translational_row(
        rho2 - radius * radius,
        &grad,
        2.0 * (local_velocity.x.powi(2) + local_velocity.y.powi(2)),
    ))
}

/// The derivatives of [`radial_row`] (module documentation) for the frame at `at`.
pub(crate) fn radial_derivatives(
    world_from_axis: &Isometry3<f64>,
    at: FrameMotion<'_>,
) -> RowDerivatives {
    let (_, local_velocity) = axis_local(world_from_axis, at);
    let r = world_from_axis.rotation.to_rotation_matrix().into_inner();
    let p = Matrix3::from_diagonal(&Vector3::new(2.0, 2.0, 0.0));
    let dv = r * Vector3::new(4.0 * local_velocity.x, 4.0 * local_velocity.y, 0.0);
    translational_derivatives(&(r * p * r.transpose()), &Vector3::zeros(), &dv)
}

impl Family for PointOnCylinder {
    const ROWS: &'static [&'static str] = &[""];
    fn label(&self) -> &Label {
        &self.label
    }
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        let (p, v) = axis_local(&self.world_from_axis, at);
        out[0] = radial_row(&self.label.name, &self.world_from_axis, self.radius, &p, &v)?;
        Ok(())
    }
    fn row_derivatives(
        &self,
        at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        out[0] = radial_derivatives(&self.world_from_axis, at);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::{assert_rows_match_finite_differences, row_at_rest, test_axis};

    #[test]
    fn cylinder_rows_match_finite_differences() {
        let axis = test_axis([0.1, -0.2, 0.05], [0.4, 0.2, -0.7]);
        let c = PointOnCylinder::new("cyl", "tool", axis, 0.4).unwrap();
        assert_rows_match_finite_differences(&c, &[0.1]);
    }

    #[test]
    fn point_on_axis_is_degenerate() {
        let c = PointOnCylinder::about_world_z("T16", "tool", 0.4).unwrap();
        let r = row_at_rest(&c, &Isometry3::translation(0.0, 0.0, 0.3));
        assert!(matches!(
            r,
            Err(ConstrainedError::DegenerateGeometry { .. })
        ));
        assert!(PointOnCylinder::about_world_z("T16", "tool", -1.0).is_err());
    }
}
