//! # tether-rbd
//!
//! Rigid-body dynamics for serial and tree-shaped robots, built from URDF, a builder API or a
//! DH table. Conventions follow Pinocchio so that results compare entry by entry: spatial
//! vectors linear first, body `i` attached to its parent by joint `i` with body 0 the universe,
//! free-flyer configuration `(x, y, z, qx, qy, qz, qw)` and velocity `(v, ω)` in the body frame.
//!
//! ```
//! use tether_rbd::{crba, frame_jacobian, rnea, Data, Model, ReferenceFrame};
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/puma560.urdf");
//! let model = Model::from_urdf_file(path)?;
//! let mut data = Data::new(&model); // every buffer; the algorithms below allocate nothing
//! let (q, v, a) = (vec![0.1; 6], vec![0.2; 6], vec![0.3; 6]);
//! let tau = rnea(&model, &mut data, &q, &v, &a)?.clone();
//! let m = crba(&model, &mut data, &q)?;
//! assert!((m * nalgebra::DVector::from_row_slice(&a) - &tau).norm() > 0.0); // τ = M a + h
//! let tool = model.frame_id("tool")?;
//! let mut jac = nalgebra::DMatrix::zeros(6, model.nv());
//! frame_jacobian(&model, &mut data, &q, tool, ReferenceFrame::LocalWorldAligned, &mut jac)?;
//! # Ok::<(), tether_rbd::RbdError>(())
//! ```
//!
//! ## What is here
//! - [`Model`] from URDF ([`Model::from_urdf_file`]), from [`ModelBuilder`] or from a DH table
//!   ([`DhTable`]); revolute, continuous, prismatic, fixed (merged, kept as frames), mimic joints
//!   and a free-flyer root; immutable after build. [`Data`] holds every work buffer.
//! - Algorithms, one file each: [`forward_kinematics`] (with [`frame_velocity`]), [`frame_jacobian`],
//!   [`frame_jacobian_time_variation`], [`frame_classical_acceleration`] (J̇q̇), [`rnea`],
//!   [`crba`], [`aba`], [`nonlinear_effects`], [`gravity_torques`], [`coriolis_matrix`],
//!   [`joint_torque_regressor`], [`slotine_li_regressor`], [`kinetic_energy`],
//!   [`potential_energy`], [`center_of_mass`], and the derivatives of the dynamics
//!   [`rnea_derivatives`] (`∂τ/∂q`, `∂τ/∂q̇`, `∂τ/∂q̈ = M`) and [`aba_derivatives`] (`∂q̈/∂q`,
//!   `∂q̈/∂q̇`, `∂q̈/∂τ = M⁻¹`), and of a frame's kinematics [`frame_kinematics_derivatives`].
//!
//! ## Limitations
//! - Trees only (no kinematic loops: close them with `tether-constrained`).
//! - Joint damping and friction are read and kept in [`JointProperties`] but are not part of
//!   RNEA/ABA (rigid-body dynamics only); armature is.
//! - Models with mimic joints use CRBA + Cholesky for forward dynamics instead of ABA (and for
//!   `M⁻¹` in [`aba_derivatives`]); their derivatives are checked against finite differences
//!   only (Pinocchio 4.1 does not differentiate mimic joints).
//! - Derivatives: of RNEA, ABA and a frame's twist and classical acceleration
//!   ([`frame_kinematics_derivatives`], with `∂(Jᵀ W)/∂q`); no second derivatives of the
//!   dynamics, no derivatives of frame placements in other reference frames; external forces in
//!   [`rnea_derivatives_with_external_forces`] only.
//! - No allocation after [`Data::new`], except one: [`aba_derivatives`] on a model of nv ≥ 16
//!   with a dense `∂τ/∂q` (a chain) multiplies by faer's blocked product, which allocates a
//!   thread-local packing buffer at its first call on a thread.
//! - Planar, spherical and floating joints inside the tree are rejected with a typed error.
//! - Lookups by an id that did not come from this model (e.g. `BodyId(99)`) panic; ids from
//!   [`Model::frame_id`] / [`Model::body_id`] are always valid.

mod aba;
mod aba_derivatives;
mod branch_zeros;
mod cholesky;
mod coriolis;
mod crba;
mod data;
mod derivatives_workspace;
mod dh;
mod dynamics_workspace;
mod energy;
mod error;
mod fast_trig;
mod frame_acceleration;
mod frame_derivatives;
mod jacobian;
mod joint;
mod kinematics;
mod model;
mod nonlinear_effects;
mod regressor;
mod rnea;
mod rnea_derivatives;
mod spatial;
mod urdf;
mod world_placement;

pub use aba::aba;
pub use aba_derivatives::{aba_derivatives, AbaDerivatives};
pub use coriolis::coriolis_matrix;
pub use crba::crba;
pub use data::Data;
pub use dh::{DhConvention, DhFrame, DhJoint, DhJointKind, DhTable, PUMA560_TOOL_LENGTH};
pub use energy::{center_of_mass, kinetic_energy, potential_energy};
pub use error::RbdError;
pub use frame_acceleration::frame_classical_acceleration;
pub use frame_derivatives::{frame_kinematics_derivatives, FrameDerivatives};
pub use jacobian::{frame_jacobian, frame_jacobian_time_variation, ReferenceFrame};
pub use kinematics::{forward_kinematics, frame_placement, frame_velocity};
pub use model::{
    BodyId, Frame, FrameId, FrameKind, InertiaCheck, JointKind, JointProperties, Mimic, Model,
    ModelBuilder,
};
pub use nonlinear_effects::{gravity_torques, nonlinear_effects};
pub use regressor::{joint_torque_regressor, slotine_li_regressor};
pub use rnea::{rnea, rnea_with_external_forces};
pub use rnea_derivatives::{rnea_derivatives, rnea_derivatives_with_external_forces};
pub use spatial::{
    force_cross, inverse_transform_force, inverse_transform_motion, motion_cross, transform_force,
    transform_motion, Inertia, INERTIA_TOLERANCE,
};
pub use urdf::FREE_FLYER_JOINT_NAME;
