//! The constraint families, one per file, and the task constraint sets of the benchmark tasks of
//! Tahboub et al. 1991 for given parameters (docs/theory/tahboub1991.md).

mod axis;
mod circle;
mod cylinder;
mod family;
mod helix;
mod line;
mod plane;
mod tasks;

pub use axis::AxisComponent;
pub use circle::PointOnCircle;
pub use cylinder::{PointOnCylinder, AXIS_TOLERANCE};
pub use helix::HelixGroove;
pub use line::PointOnLine;
pub use plane::PointOnPlane;
pub use tasks::{helix_machining, peg_in_hole};

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::constraint::{ConstraintRow, RowDerivatives};
use crate::ConstrainedError;

/// The row of a scleronomic constraint on the frame origin only: gradient `c = [g; 0]` (the
/// reaction is a pure force along `g`), `∂Φ/∂t = 0`, velocity-quadratic term `drift`.
pub(crate) fn translational_row(residual: f64, g: &Vector3<f64>, drift: f64) -> ConstraintRow {
    ConstraintRow {
        residual,
        gradient: Vector6::new(g.x, g.y, g.z, 0.0, 0.0, 0.0),
        time_derivative: 0.0,
        drift,
    }
}

/// The derivatives of a row on the frame origin only ([`translational_row`]): `∂c/∂X` with the
/// single non-zero block `∂g/∂p = gradient_dp`, drift gradients `∂d/∂p = drift_dp` and
/// `∂d/∂V = drift_dv` (nothing depends on the orientation or on `Ω`).
pub(crate) fn translational_derivatives(
    gradient_dp: &Matrix3<f64>,
    drift_dp: &Vector3<f64>,
    drift_dv: &Vector3<f64>,
) -> RowDerivatives {
    let mut d = RowDerivatives::zero();
    d.gradient_jacobian
        .fixed_view_mut::<3, 3>(0, 0)
        .copy_from(gradient_dp);
    d.drift_pose_gradient
        .fixed_rows_mut::<3>(0)
        .copy_from(drift_dp);
    d.drift_twist_gradient
        .fixed_rows_mut::<3>(0)
        .copy_from(drift_dv);
    d
}

/// `Φ = nᵀ (p − p0)`, `c = [n; 0]`, `d = 0`: the origin `p` on the fixed plane through `p0`
/// with unit normal `n` (plane and line rows).
pub(crate) fn plane_row(n: &Vector3<f64>, p0: &Vector3<f64>, p: &Vector3<f64>) -> ConstraintRow {
    translational_row(n.dot(&(p - p0)), n, 0.0)
}

/// [`ConstrainedError::InvalidConstraint`] for constraint `name`.
pub(crate) fn invalid(name: &str, reason: String) -> ConstrainedError {
    ConstrainedError::InvalidConstraint {
        name: name.to_string(),
        reason,
    }
}

/// Checks that the radius of constraint `name` is finite and positive.
///
/// # Errors
/// [`ConstrainedError::InvalidConstraint`] otherwise.
pub(crate) fn check_radius(name: &str, radius: f64) -> Result<(), ConstrainedError> {
    if radius.is_finite() && radius > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            name,
            format!("radius {radius} must be finite and positive"),
        ))
    }
}

/// Test helper: the axis frame at `origin` turned by the Euler angles `(roll, pitch, yaw)`.
#[cfg(test)]
pub(crate) fn test_axis(origin: [f64; 3], angles: [f64; 3]) -> nalgebra::Isometry3<f64> {
    let [r, p, y] = angles;
    nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::from(Vector3::from(origin)),
        nalgebra::UnitQuaternion::from_euler_angles(r, p, y),
    )
}

/// Test helper: the first row of `c` for its frame at rest at `at` (t = 0).
#[cfg(test)]
pub(crate) fn row_at_rest(
    c: &dyn crate::constraint::HolonomicConstraint,
    at: &nalgebra::Isometry3<f64>,
) -> Result<ConstraintRow, ConstrainedError> {
    let mut rows = vec![ConstraintRow::zero(); c.dim()];
    c.evaluate(0.0, at, &Vector6::zeros(), &mut rows)?;
    Ok(rows[0])
}

/// Test helper: the rows of `c` match finite differences along the generic motion of
/// [`crate::constraint::testing`] through `(0.4, 0.1, −0.2)` at each time in `times`
/// (first-derivative error `< 1e-8`, second `< 1e-6`), and so do its [`crate::RowDerivatives`]
/// (`check_row_derivatives`, error `< 1e-7`).
#[cfg(test)]
pub(crate) fn assert_rows_match_finite_differences(
    c: &dyn crate::constraint::HolonomicConstraint,
    times: &[f64],
) {
    use crate::constraint::testing::{check_row_derivatives, check_rows, generic_motion};
    let m = generic_motion(Vector3::new(0.4, 0.1, -0.2));
    for &t in times {
        let (e1, e2) = check_rows(c, &m, t);
        assert!(e1 < 1e-8 && e2 < 1e-6, "t = {t}: {e1} {e2}");
        let ed = check_row_derivatives(c, &m, t);
        assert!(ed < 1e-7, "t = {t}: derivatives {ed}");
    }
}
