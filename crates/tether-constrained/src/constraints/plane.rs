//! Point on a plane: the origin `p` of a frame stays on the plane through `p0` with unit normal
//! `n` (both fixed, world coordinates). Tahboub et al. 1991, eqs. (14)–(15)
//! (`(P_t − P_t0)·N_t0 = 0`).
//!
//! ```text
//! Φ = nᵀ (p − p0),   c = [n; 0],   d = 0
//! ```
//! (a fixed plane has no velocity-quadratic term: `Φ̈ = nᵀ p̈`). The gradient is constant and
//! there is no drift, so every [`crate::RowDerivatives`] entry is zero.

use nalgebra::Vector3;

use crate::constraint::{finite_point, unit_direction, ConstraintRow, RowDerivatives};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::plane_row;
use crate::ConstrainedError;

/// `nᵀ (p − p0) = 0` for the origin `p` of frame `frame`.
#[derive(Debug, Clone)]
pub struct PointOnPlane {
    label: Label,
    point: Vector3<f64>,
    normal: Vector3<f64>,
}

impl PointOnPlane {
    /// The plane through `point` with normal `normal` (normalised here), world coordinates.
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] for a zero or non-finite normal or point.
    pub fn new(
        name: &str,
        frame: &str,
        point: Vector3<f64>,
        normal: Vector3<f64>,
    ) -> Result<Self, ConstrainedError> {
        finite_point(name, "point", &point)?;
        let normal = unit_direction(name, "normal", &normal)?;
        Ok(Self {
            label: Label::new(name, frame),
            point,
            normal,
        })
    }
}

impl Family for PointOnPlane {
    const ROWS: &'static [&'static str] = &[""];
    fn label(&self) -> &Label {
        &self.label
    }
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        out[0] = plane_row(&self.normal, &self.point, &at.origin());
        Ok(())
    }
    fn row_derivatives(
        &self,
        _at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        out[0] = RowDerivatives::zero();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::assert_rows_match_finite_differences;

    #[test]
    fn plane_rows_match_finite_differences() {
        let c = PointOnPlane::new(
            "plane",
            "tool",
            Vector3::new(0.1, 0.2, 0.3),
            Vector3::new(1.0, -2.0, 0.5),
        )
        .unwrap();
        assert_rows_match_finite_differences(&c, &[0.3]);
    }

    #[test]
    fn zero_normal_is_rejected() {
        let r = PointOnPlane::new("p", "tool", Vector3::zeros(), Vector3::zeros());
        assert!(matches!(r, Err(ConstrainedError::InvalidConstraint { .. })));
    }
}
