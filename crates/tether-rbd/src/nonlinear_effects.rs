//! Nonlinear effects `h(q, q̇) = C(q, q̇) q̇ + g(q)` and gravity torques `g(q)`.
//!
//! Both are the RNEA of [`crate::rnea`] (Luh, Walker & Paul 1980; Featherstone 2008, RBDA §5.3,
//! Table 5.1) with `q̈ = 0` (`h`) and with `q̇ = q̈ = 0` (`g`), the bias-force special cases of
//! the equation of motion `τ = M q̈ + h` (RBDA ch. 6). The passes skip the zero terms; nothing allocates.
//! Damping and friction are not included.

use nalgebra::DVector;

use crate::data::Data;
use crate::model::{check_configuration, check_state, Model};
use crate::rnea::rnea_pass;
use crate::RbdError;

/// `h(q, v) = C(q, v) v + g(q)` (nv), returned from `data`. Shapes: `q` nq, `v` nv.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a zero
/// free-flyer quaternion.
pub fn nonlinear_effects<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d DVector<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v)])?;
    rnea_pass(model, data, q, Some(v), None, None, true);
    data.nle.copy_from(&data.tau);
    Ok(&data.nle)
}

/// Gravity torques `g(q)` (nv), returned from `data`. Shape: `q` nq.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a zero
/// free-flyer quaternion.
pub fn gravity_torques<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DVector<f64>, RbdError> {
    data.check_fits(model)?;
    check_configuration(model, q)?;
    rnea_pass(model, data, q, None, None, None, true);
    data.g.copy_from(&data.tau);
    Ok(&data.g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{BodyId, JointKind, ModelBuilder};
    use crate::rnea::rnea;
    use crate::spatial::Inertia;
    use nalgebra::{Isometry3, Matrix3, Vector3};

    #[test]
    fn special_cases_of_rnea() {
        let mut b = ModelBuilder::new("arm");
        let inertia = Inertia::new(1.5, Vector3::new(0.2, 0.1, 0.0), Matrix3::identity() * 0.05);
        let l1 = b
            .add_body(
                BodyId(0),
                "j1",
                JointKind::Revolute {
                    axis: Vector3::y_axis(),
                },
                Isometry3::identity(),
                inertia,
                "l1",
            )
            .unwrap();
        b.add_body(
            l1,
            "j2",
            JointKind::Revolute {
                axis: Vector3::x_axis(),
            },
            Isometry3::translation(0.3, 0.0, 0.0),
            inertia,
            "l2",
        )
        .unwrap();
        let model = b.build().unwrap();
        let mut data = Data::new(&model);
        let q = [0.5, -0.3];
        let v = [1.0, 2.0];
        let g = gravity_torques(&model, &mut data, &q).unwrap().clone();
        let h = nonlinear_effects(&model, &mut data, &q, &v)
            .unwrap()
            .clone();
        let g_ref = rnea(&model, &mut data, &q, &[0.0; 2], &[0.0; 2])
            .unwrap()
            .clone();
        let h_ref = rnea(&model, &mut data, &q, &v, &[0.0; 2]).unwrap().clone();
        assert!((&g - g_ref).norm() < 1e-15);
        assert!((h.clone() - h_ref).norm() < 1e-15);
        assert!(g.norm() > 1.0 && (h - g).norm() > 0.1);
    }
}
