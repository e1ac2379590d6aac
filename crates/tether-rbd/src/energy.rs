//! Kinetic energy, potential energy and centre of mass of the whole model.
//!
//! With body spatial velocities `V_i` (body frame, from the forward pass of
//! [`crate::forward_kinematics`]), spatial inertias `I_i` at the body origin, world placements
//! `(R_i, p_i)`, masses `m_i`, centres of mass `c_i` (body frame) and gravity `g` (world):
//! - kinetic energy `T = ½ Σ_i V_iᵀ I_i V_i + ½ Σ_j armature_j q̇_j²` (the rigid-body kinetic
//!   energy `½ vᵀ I v` of Featherstone 2008, RBDA ch. 2, per body; the rotor term with `q̇_j`
//!   the joint's own rate, `multiplier · v` for a mimic joint), equal to `½ vᵀ M v` with `M`
//!   from [`crate::crba`] (armature included as CRBA adds it);
//! - potential energy `U = −Σ_i m_i gᵀ (R_i c_i + p_i)` (zero at the world origin's height;
//!   Pinocchio's convention, so `∂U/∂q = g(q)` of [`crate::gravity_torques`]);
//! - centre of mass `c = Σ_i m_i (R_i c_i + p_i) / Σ_i m_i`, world frame.
//!
//! The sums run over the moving bodies 1..=nbodies: inertia merged into the universe (fixed
//! links of the base) is not part of the model's dynamics and is excluded, as in Pinocchio. With
//! free motion (`τ = 0`, no damping) `T + U` is conserved; in general `d(T + U)/dt = vᵀ τ`.
//!
//! Shapes: `q` nq, `v` nv. Allocates nothing.

use nalgebra::Vector3;

use crate::data::Data;
use crate::dynamics_workspace::DynamicsWorkspace;
use crate::model::{check_configuration, check_state, Model};
use crate::RbdError;

/// Kinetic energy `T(q, v)` \[J\], armature included.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`] for NaN/inf entries, [`RbdError::InvalidValue`] for a zero free-flyer
/// quaternion.
pub fn kinetic_energy(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<f64, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v)])?;
    let ws = &mut data.dynamics;
    ws.kinematics(model, q, Some(v));
    let mut twice = 0.0;
    for i in 1..=model.nbodies() {
        let vel = &ws.vel[i];
        twice += vel.dot(&model.origin_inertias[i].apply(vel));
        let armature = model.props[i].armature;
        if armature != 0.0 {
            let rate = model.multipliers[i] * v[model.idx_v[i]];
            twice += armature * rate * rate;
        }
    }
    Ok(0.5 * twice)
}

/// Potential energy `U(q) = −Σ m_i gᵀ c_i^world` \[J\] in the model's gravity.
///
/// # Errors
/// As [`kinetic_energy`] (for `q`).
pub fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> Result<f64, RbdError> {
    let (_, first_moment) = mass_and_first_moment(model, data, q)?;
    Ok(-model.gravity().dot(&first_moment))
}

/// Centre of mass of the moving bodies, world frame \[m\].
///
/// # Errors
/// As [`kinetic_energy`] (for `q`), and [`RbdError::InvalidValue`] if the moving bodies have no
/// mass (the centre of mass is undefined).
pub fn center_of_mass(model: &Model, data: &mut Data, q: &[f64]) -> Result<Vector3<f64>, RbdError> {
    let (mass, first_moment) = mass_and_first_moment(model, data, q)?;
    if mass <= 0.0 {
        return Err(RbdError::InvalidValue {
            what: format!("model `{}`", model.name()),
            reason: format!("total mass of the moving bodies is {mass}: no centre of mass"),
        });
    }
    Ok(first_moment / mass)
}

/// `(Σ m_i, Σ m_i c_i^world)` after a placement pass.
fn mass_and_first_moment(
    model: &Model,
    data: &mut Data,
    q: &[f64],
) -> Result<(f64, Vector3<f64>), RbdError> {
    data.check_fits(model)?;
    check_configuration(model, q)?;
    let ws: &mut DynamicsWorkspace = &mut data.dynamics;
    ws.kinematics(model, q, None);
    let mut mass = 0.0;
    let mut first_moment = Vector3::zeros();
    for i in 1..=model.nbodies() {
        let inertia = &model.origin_inertias[i];
        let o = &ws.o[i];
        mass += inertia.m;
        first_moment += o.rot * inertia.h + o.trans * inertia.m;
    }
    Ok((mass, first_moment))
}
