//! Point on a line: the origin `p` of a frame stays on the line through `p0` with direction `u`
//! (fixed, world coordinates). Two rows, one per unit normal `n₁, n₂` of the line
//! (`n₁ ⊥ u`, `n₂ = u × n₁`):
//!
//! ```text
//! Φ_k = n_kᵀ (p − p0),   c_k = [n_k; 0],   d_k = 0      (k = 1, 2)
//! ```
//!
//! Constant gradients and no drift: every [`crate::RowDerivatives`] entry is zero.

use nalgebra::Vector3;

use crate::constraint::{finite_point, unit_direction, ConstraintRow, RowDerivatives};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::plane_row;
use crate::ConstrainedError;

/// `p − p0 ∥ u` for the origin `p` of frame `frame`: two rows.
#[derive(Debug, Clone)]
pub struct PointOnLine {
    label: Label,
    point: Vector3<f64>,
    normals: [Vector3<f64>; 2],
}

impl PointOnLine {
    /// The line through `point` with direction `direction` (world coordinates).
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] for a zero or non-finite direction or point.
    pub fn new(
        name: &str,
        frame: &str,
        point: Vector3<f64>,
        direction: Vector3<f64>,
    ) -> Result<Self, ConstrainedError> {
        finite_point(name, "point", &point)?;
        let u = unit_direction(name, "direction", &direction)?;
        // The world axis least aligned with u gives a well-conditioned first normal.
        let k = u.iamin();
        let mut e = Vector3::zeros();
        e[k] = 1.0;
        let n1 = (e - u * u.dot(&e)).normalize();
        let n2 = u.cross(&n1);
        Ok(Self {
            label: Label::new(name, frame),
            point,
            normals: [n1, n2],
        })
    }

    /// The two unit normals of the line used as the rows' directions.
    pub fn normals(&self) -> &[Vector3<f64>; 2] {
        &self.normals
    }
}

impl Family for PointOnLine {
    const ROWS: &'static [&'static str] = &["normal 1", "normal 2"];
    fn label(&self) -> &Label {
        &self.label
    }
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        let p = at.origin();
        for (row, n) in out.iter_mut().zip(&self.normals) {
            *row = plane_row(n, &self.point, &p);
        }
        Ok(())
    }
    fn row_derivatives(
        &self,
        _at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        out.fill(RowDerivatives::zero());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::assert_rows_match_finite_differences;

    #[test]
    fn line_rows_match_finite_differences_and_normals_are_orthonormal() {
        let u = Vector3::new(0.3, 1.0, -0.2);
        let c = PointOnLine::new("line", "tool", Vector3::new(0.1, 0.0, 0.3), u).unwrap();
        let [n1, n2] = c.normals();
        assert!(n1.dot(&u).abs() < 1e-15 && n2.dot(&u).abs() < 1e-15);
        assert!((n1.norm() - 1.0).abs() < 1e-15 && n1.dot(n2).abs() < 1e-15);
        assert_rows_match_finite_differences(&c, &[-0.2]);
    }
}
