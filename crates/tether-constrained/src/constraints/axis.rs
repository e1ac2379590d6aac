//! Frame axis component: a unit axis `a_f` fixed in the frame, seen in the world as
//! `a = R a_f`, has a fixed component along a fixed world direction `w`. Tahboub et al. 1991:
//! eqs. (12)–(13) (`N_t·T_t0 = 0`, `B_t·T_t0 = 0`), the paper's eq. (17) (`N_z = 0`, "axis
//! horizontal") and T17′ (`T_z = c/L`), the tangential-orientation constraint that replaces
//! eq. (17) (docs/theory/tahboub1991.md).
//!
//! With `ȧ = Ω × a`, `ä = Ω̇ × a + Ω × (Ω × a)`:
//!
//! ```text
//! Φ = aᵀ w − value,   c = [0; a × w],   d = ((Ω × a) × w)ᵀ Ω
//! ```
//! (`Φ̇ = wᵀ(Ω × a) = Ωᵀ (a × w)`). The row's reaction is a pure moment about `a × w`.
//!
//! Derivatives (`δa = δθ × a` for a world small rotation δθ): `δ(a × w) = (δθ × a) × w =
//! [w]× [a]× δθ`, and `d = (Ω × a)ᵀ (w × Ω) = aᵀ k` with `k = (w × Ω) × Ω`, so
//!
//! ```text
//! ∂c/∂X = [0 0; 0 [w]×[a]×],   ∂d/∂θ = a × k,   ∂d/∂Ω = a × (w × Ω) + (Ω × a) × w
//! ```
//! (`∂d/∂p = ∂d/∂V = 0`).

use nalgebra::{Vector3, Vector6};

use crate::constraint::{unit_direction, ConstraintRow, RowDerivatives};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::invalid;
use crate::ConstrainedError;

/// `(R a_f)ᵀ w = value` for a frame-fixed axis `a_f` and a world direction `w`.
#[derive(Debug, Clone)]
pub struct AxisComponent {
    label: Label,
    axis_in_frame: Vector3<f64>,
    direction: Vector3<f64>,
    value: f64,
}

impl AxisComponent {
    /// `(R a_f)ᵀ w = value`; `axis_in_frame` and `direction` are normalised here.
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] for a zero/non-finite axis or direction, or
    /// `|value| > 1` (no unit vectors have such a component).
    pub fn new(
        name: &str,
        frame: &str,
        axis_in_frame: Vector3<f64>,
        direction: Vector3<f64>,
        value: f64,
    ) -> Result<Self, ConstrainedError> {
        let axis_in_frame = unit_direction(name, "axis", &axis_in_frame)?;
        let direction = unit_direction(name, "direction", &direction)?;
        if !(value.is_finite() && value.abs() <= 1.0) {
            return Err(invalid(
                name,
                format!("component {value} of a unit axis must lie in [-1, 1]"),
            ));
        }
        Ok(Self {
            label: Label::new(name, frame),
            axis_in_frame,
            direction,
            value,
        })
    }

    /// The frame axis perpendicular to `direction` (T12–T13).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn perpendicular(
        name: &str,
        frame: &str,
        axis_in_frame: Vector3<f64>,
        direction: Vector3<f64>,
    ) -> Result<Self, ConstrainedError> {
        Self::new(name, frame, axis_in_frame, direction, 0.0)
    }

    /// The frame axis horizontal: perpendicular to the world z axis (Tahboub et al. 1991, eq. (17),
    /// `N_z = 0`).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn horizontal(
        name: &str,
        frame: &str,
        axis_in_frame: Vector3<f64>,
    ) -> Result<Self, ConstrainedError> {
        Self::new(name, frame, axis_in_frame, Vector3::z(), 0.0)
    }
}

impl Family for AxisComponent {
    const ROWS: &'static [&'static str] = &[""];
    fn label(&self) -> &Label {
        &self.label
    }
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        let a = at.pose.rotation * self.axis_in_frame;
        let w = &self.direction;
        let omega = at.angular_velocity();
        let axw = a.cross(w);
        out[0] = ConstraintRow {
            residual: a.dot(w) - self.value,
            gradient: Vector6::new(0.0, 0.0, 0.0, axw.x, axw.y, axw.z),
            time_derivative: 0.0,
            drift: omega.cross(&a).cross(w).dot(&omega),
        };
        Ok(())
    }
    fn row_derivatives(
        &self,
        at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        let a = at.pose.rotation * self.axis_in_frame;
        let w = &self.direction;
        let omega = at.angular_velocity();
        let wxo = w.cross(&omega);
        let mut d = RowDerivatives::zero();
        d.gradient_jacobian
            .fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(w.cross_matrix() * a.cross_matrix()));
        d.drift_pose_gradient
            .fixed_rows_mut::<3>(3)
            .copy_from(&a.cross(&wxo.cross(&omega)));
        d.drift_twist_gradient
            .fixed_rows_mut::<3>(3)
            .copy_from(&(a.cross(&wxo) + omega.cross(&a).cross(w)));
        out[0] = d;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraint::HolonomicConstraint;
    use crate::constraints::assert_rows_match_finite_differences;

    #[test]
    fn axis_rows_match_finite_differences() {
        let c = AxisComponent::new(
            "axis",
            "tool",
            Vector3::new(1.0, 0.2, -0.1),
            Vector3::new(0.3, -0.4, 1.0),
            0.07,
        )
        .unwrap();
        assert_rows_match_finite_differences(&c, &[-0.4, 0.0, 0.35]);
    }

    #[test]
    fn angular_block_of_the_gradient_jacobian_is_not_symmetric() {
        // [w]×[a]× − [a]×[w]× = [w × a]×: world-frame small rotations do not commute.
        let c = AxisComponent::perpendicular("axis", "tool", Vector3::x(), Vector3::z()).unwrap();
        let pose = nalgebra::Isometry3::rotation(Vector3::new(0.3, -0.2, 0.5));
        let mut d = [RowDerivatives::zero()];
        c.evaluate_derivatives(0.0, &pose, &Vector6::zeros(), &mut d)
            .unwrap();
        let block = d[0].gradient_jacobian.fixed_view::<3, 3>(3, 3).into_owned();
        let a = pose.rotation * Vector3::x();
        let skew = block - block.transpose();
        assert!((skew - Vector3::z().cross(&a).cross_matrix()).amax() < 1e-15);
        assert!(skew.amax() > 0.1);
    }

    #[test]
    fn component_outside_unit_interval_is_rejected() {
        let r = AxisComponent::new("x", "tool", Vector3::x(), Vector3::z(), 1.5);
        assert!(matches!(r, Err(ConstrainedError::InvalidConstraint { .. })));
    }
}
