//! Point on a circle: the origin `p` of a frame stays on the circle of radius `a` about the z
//! axis of a fixed frame `world_from_axis = (R_a, o)`, in that frame's xy plane. Two rows, with
//! `(x, y, z) = R_aᵀ (p − o)`, `(ẋ, ẏ, ż) = R_aᵀ V` and `e_z = R_a (0, 0, 1)`:
//!
//! ```text
//! Φ₁ = z,              c₁ = [e_z; 0],                d₁ = 0
//! Φ₂ = x² + y² − a²,   c₂ = [R_a (2x, 2y, 0); 0],    d₂ = 2 (ẋ² + ẏ²)
//! ```
//!
//! The plane row has zero derivatives; the radial row those of the cylinder
//! ([`crate::constraints::PointOnCylinder`]).
//!
//! # Errors
//! At the centre the radial gradient vanishes: [`ConstrainedError::DegenerateGeometry`].

use nalgebra::{Isometry3, Vector3};

use crate::constraint::{ConstraintRow, HolonomicConstraint, RowDerivatives};
use crate::constraints::cylinder::{axis_local, radial_derivatives, radial_row};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::{check_radius, translational_row};
use crate::ConstrainedError;

/// The circle of radius `a` in the xy plane of `world_from_axis`, centred at its origin.
#[derive(Debug, Clone)]
pub struct PointOnCircle {
    label: Label,
    world_from_axis: Isometry3<f64>,
    radius: f64,
}

impl PointOnCircle {
    /// The circle of radius `radius` about the z axis of `world_from_axis`, in its xy plane.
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
}

impl Family for PointOnCircle {
    const ROWS: &'static [&'static str] = &["plane", "radius"];
    fn label(&self) -> &Label {
        &self.label
    }
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        let (p, v) = axis_local(&self.world_from_axis, at);
        let ez = self.world_from_axis.rotation * Vector3::z();
        out[0] = translational_row(p.z, &ez, 0.0);
        out[1] = radial_row(
            &self.row_name(1),
            &self.world_from_axis,
            self.radius,
            &p,
            &v,
        )?;
        Ok(())
    }
    fn row_derivatives(
        &self,
        at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        out[0] = RowDerivatives::zero();
        out[1] = radial_derivatives(&self.world_from_axis, at);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::{assert_rows_match_finite_differences, test_axis};

    #[test]
    fn circle_rows_match_finite_differences() {
        let axis = test_axis([-0.1, 0.3, 0.2], [-0.3, 0.9, 0.1]);
        let c = PointOnCircle::new("circle", "tool", axis, 0.25).unwrap();
        assert_rows_match_finite_differences(&c, &[0.2]);
    }
}
