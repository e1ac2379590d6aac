//! Helix groove: the origin of a frame stays in a helical groove of pitch `c` (m/rad) about the
//! z axis of a fixed frame `world_from_axis = (R_a, o)`. Tahboub et al. 1991,
//! eq. (18): `P_z = c·(atan2(P_y, P_x) + 2πk)`.
//!
//! With `(x, y, z) = R_aᵀ (p − o)`, `(ẋ, ẏ, ż) = R_aᵀ V`, `ρ² = x² + y²`, `θ = atan2(y, x)`:
//!
//! ```text
//! Φ = z − c (θ + 2πk)
//! ∂θ/∂(x, y) = (−y, x)/ρ²,   c_Φ = [R_a (c y/ρ², −c x/ρ², 1); 0]
//! θ_xx = 2xy/ρ⁴, θ_yy = −2xy/ρ⁴, θ_xy = (y² − x²)/ρ⁴
//! d = −c (θ_xx ẋ² + 2 θ_xy ẋẏ + θ_yy ẏ²)
//! ```
//!
//! Derivatives (in the axis frame, rotated to the world by `R_a`; nothing depends on the
//! orientation or on Ω): `∂c_lin/∂(x, y) = −c ∇²θ`, `∂d/∂(ẋ, ẏ) = −2c ∇²θ (ẋ, ẏ)` and, with
//! the third derivatives `θ_xxx = −θ_xyy = 2y (y² − 3x²)/ρ⁶`, `θ_xxy = −θ_yyy = 2x (x² − 3y²)/ρ⁶`,
//! `∂d/∂x = −c (θ_xxx ẋ² + 2 θ_xxy ẋẏ + θ_xyy ẏ²)`, `∂d/∂y = −c (θ_xxy ẋ² + 2 θ_xyy ẋẏ + θ_yyy ẏ²)`.
//!
//! The turn number `k` is chosen per evaluation as the one nearest to the point
//! (`k = round((z/c − θ)/2π)`), so Φ is smooth for `|Φ| < π|c|` — half a turn of the groove —
//! and the atan2 branch cut at θ = ±π causes no jump. Farther off the groove the nearest turn
//! is another one; that is the geometry of a groove, not an error.
//!
//! # Errors
//! On the axis (`ρ² ≤` [`crate::constraints::AXIS_TOLERANCE`]`·c²`) θ is undefined:
//! [`ConstrainedError::DegenerateGeometry`].

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::constraint::{ConstraintRow, RowDerivatives};
use crate::constraints::cylinder::{axis_local, AXIS_TOLERANCE};
use crate::constraints::family::{Family, FrameMotion, Label};
use crate::constraints::{invalid, translational_derivatives, translational_row};
use crate::ConstrainedError;

/// `z = c (atan2(y, x) + 2πk)` in the axis frame, nearest turn `k`.
#[derive(Debug, Clone)]
pub struct HelixGroove {
    label: Label,
    world_from_axis: Isometry3<f64>,
    pitch: f64,
}

impl HelixGroove {
    /// A groove of pitch `pitch` (m/rad, either sign, non-zero) about the z axis of
    /// `world_from_axis`.
    ///
    /// # Errors
    /// [`ConstrainedError::InvalidConstraint`] for a zero or non-finite pitch.
    pub fn new(
        name: &str,
        frame: &str,
        world_from_axis: Isometry3<f64>,
        pitch: f64,
    ) -> Result<Self, ConstrainedError> {
        if !(pitch.is_finite() && pitch != 0.0) {
            return Err(invalid(
                name,
                format!("pitch {pitch} must be finite and non-zero"),
            ));
        }
        Ok(Self {
            label: Label::new(name, frame),
            world_from_axis,
            pitch,
        })
    }

    /// Tahboub et al. 1991, eq. (18): the groove `P_z = c (atan2(P_y, P_x) + 2πk)` about the world
    /// z axis.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn about_world_z(name: &str, frame: &str, pitch: f64) -> Result<Self, ConstrainedError> {
        Self::new(name, frame, Isometry3::identity(), pitch)
    }
}

impl HelixGroove {
    /// The point and velocity in the axis frame and `ρ² = x² + y²`.
    ///
    /// # Errors
    /// [`ConstrainedError::DegenerateGeometry`] on the axis.
    fn local(
        &self,
        at: FrameMotion<'_>,
    ) -> Result<(Vector3<f64>, Vector3<f64>, f64), ConstrainedError> {
        let (p, v) = axis_local(&self.world_from_axis, at);
        let rho2 = p.x * p.x + p.y * p.y;
        if rho2 <= AXIS_TOLERANCE * self.pitch * self.pitch {
            return Err(ConstrainedError::DegenerateGeometry {
                row: self.label.name.clone(),
                reason: format!("point on the helix axis (distance² {rho2:e}): angle undefined"),
            });
        }
        Ok((p, v, rho2))
    }
}

/// The Hessian entries `(θ_xx, θ_yy, θ_xy)` of `θ = atan2(y, x)`.
fn angle_hessian(x: f64, y: f64, rho2: f64) -> (f64, f64, f64) {
    let rho4 = rho2 * rho2;
    (
        2.0 * x * y / rho4,
        -2.0 * x * y / rho4,
        (y * y - x * x) / rho4,
    )
}

impl Family for HelixGroove {
    const ROWS: &'static [&'static str] = &[""];
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError> {
        let (p, v, rho2) = self.local(at)?;
        let c = self.pitch;
        let (x, y) = (p.x, p.y);
        let theta = y.atan2(x);
        let k = ((p.z / c - theta) / (2.0 * PI)).round();
        let grad = self.world_from_axis.rotation * Vector3::new(c * y / rho2, -c * x / rho2, 1.0);
        let (txx, tyy, txy) = angle_hessian(x, y, rho2);
        let quad = txx * v.x * v.x + 2.0 * txy * v.x * v.y + tyy * v.y * v.y;
        out[0] = translational_row(p.z - c * (theta + 2.0 * PI * k), &grad, -c * quad);
        Ok(())
    }
    fn row_derivatives(
        &self,
        at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        let (p, v, rho2) = self.local(at)?;
        let c = self.pitch;
        let (x, y) = (p.x, p.y);
        let (txx, tyy, txy) = angle_hessian(x, y, rho2);
        let rho6 = rho2 * rho2 * rho2;
        // θ_xxx = −θ_xyy = A, θ_xxy = −θ_yyy = B (θ is harmonic).
        let a3 = 2.0 * y * (y * y - 3.0 * x * x) / rho6;
        let b3 = 2.0 * x * (x * x - 3.0 * y * y) / rho6;
        let (vx, vy) = (v.x, v.y);
        let r = self
            .world_from_axis
            .rotation
            .to_rotation_matrix()
            .into_inner();
        let local_dp = Matrix3::new(
            -c * txx,
            -c * txy,
            0.0,
            -c * txy,
            -c * tyy,
            0.0,
            0.0,
            0.0,
            0.0,
        );
        let drift_dp = Vector3::new(
            -c * (a3 * vx * vx + 2.0 * b3 * vx * vy - a3 * vy * vy),
            -c * (b3 * vx * vx - 2.0 * a3 * vx * vy - b3 * vy * vy),
            0.0,
        );
        let drift_dv = Vector3::new(
            -2.0 * c * (txx * vx + txy * vy),
            -2.0 * c * (txy * vx + tyy * vy),
            0.0,
        );
        out[0] = translational_derivatives(
            &(r * local_dp * r.transpose()),
            &(r * drift_dp),
            &(r * drift_dv),
        );
        Ok(())
    }
    fn label(&self) -> &Label {
        &self.label
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constraints::{assert_rows_match_finite_differences, row_at_rest, test_axis};

    #[test]
    fn helix_rows_match_finite_differences() {
        let axis = test_axis([0.05, -0.1, 0.0], [0.1, -0.2, 0.3]);
        let c = HelixGroove::new("T18", "tool", axis, 0.03).unwrap();
        assert_rows_match_finite_differences(&c, &[-0.3, 0.0, 0.4]);
    }

    #[test]
    fn helix_residual_is_continuous_across_the_branch_cut() {
        let c = HelixGroove::about_world_z("T18", "tool", 0.03).unwrap();
        let eval = |l: f64| {
            let at = Isometry3::translation(0.4 * l.cos(), 0.4 * l.sin(), 0.03 * l + 1e-4);
            row_at_rest(&c, &at).unwrap().residual
        };
        for l in [PI - 1e-9, PI + 1e-9, 3.0 * PI + 1e-9, -PI + 1e-9] {
            assert!((eval(l) - 1e-4).abs() < 1e-12, "l = {l}: {}", eval(l));
        }
    }
}
