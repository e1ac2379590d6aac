//! # tether-control
//!
//! Closed-loop simulation of robots in contact and the first controllers: joint-space computed
//! torque and hybrid motion/force computed torque on the McClamroch partition (Hassan, Wali &
//! Abdalla; docs/theory/hassan.md).
//! Builds on `tether-constrained` (the descriptor model, the partition) and `tether-dae`
//! (integrators, the index-1 + projection formulation).
//!
//! One shared model, a plant and a controller of it, a closed loop (`Send`):
//!
//! ```
//! use std::sync::Arc;
//! use tether_control::{
//!     ClosedLoop, CompliantPlant, JointComputedTorque, QuinticTrajectory, Sampling,
//!     SimulationOptions, SpringDamperSurface,
//! };
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/planar2.urdf");
//! let arm = Arc::new(tether_rbd::Model::from_urdf_file(path)?);
//! let trajectory = QuinticTrajectory::through(0.0, &[vec![-0.5, 1.0], vec![0.4, 0.2]], &[0.5])?;
//! let controller = JointComputedTorque::new(Arc::clone(&arm), &[16.0; 2], &[10.0; 2], trajectory)?;
//! let far = nalgebra::Isometry3::translation(0.0, 0.0, -10.0);
//! let surface = SpringDamperSurface { world_from_surface: far, stiffness: 1e4, damping: 10.0 };
//! let plant = CompliantPlant::new(Arc::clone(&arm), "tip", surface)?;
//! let options = SimulationOptions { t_end: 0.5, sampling: Sampling::Continuous, ..Default::default() };
//! let mut sim = ClosedLoop::new(plant, controller, options)?;
//! let log = std::thread::spawn(move || sim.run(&[-0.5, 1.0], &[0.0, 0.0]).map_err(|f| f.error))
//!     .join()
//!     .unwrap()?;
//! assert!(log.rms("joint_error_joint1").unwrap() < 1e-6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Overview
//! - [`Controller`]: τ from (t, q, q̇, measured λ / contact wrench, own state), continuous or
//!   sampled with zero-order hold ([`Sampling`]); a direct multiplier feedthrough solves the
//!   force loop with the constrained dynamics.
//! - Plants: [`RigidContactPlant`] (descriptor model, index 1 + projection, unilateral rows
//!   reported as contact loss) and [`CompliantPlant`] (linear spring–damper surface).
//! - Sensors ([`Sensed`], [`SensorModel`]): force bias, seeded uniform/Gaussian noise
//!   ([`SplitMix64`]), encoder quantisation. Actuator torque limits come from the model's
//!   effort limits.
//! - [`ClosedLoop`]: the simulation, logs at a chosen rate ([`SimulationLog`], CSV). It is
//!   `Send` when its plant and controller are (all of this crate's are): plants and
//!   controllers hold the robot as a shared `Arc<Model>` (constructors take
//!   `impl Into<Arc<Model>>`) and own their buffers, so closed loops of one model run in
//!   parallel threads. An error a controller or plant returns inside the integrator's callbacks
//!   comes back from [`ClosedLoop::run`] as that [`ControlError`].
//! - Controllers: [`HybridComputedTorque`] (Hassan, Wali & Abdalla, eqs. (2.29)–(2.34), PD on motion, PI
//!   on force, on the McClamroch partition of an estimated model) and [`JointComputedTorque`]
//!   (PD, estimated model); [`TaskHybridController`] (Raibert–Craig hybrid position/force
//!   control on a task frame, for the PUMA tasks of Tahboub et al. 1991); [`AhicController`]
//!   (augmented hybrid impedance control, Patel & Shadpey 2005, ch. 5, on a
//!   [`tether_constrained::HybridTask`], any nv, damped least-squares redundancy resolution
//!   with joint-limit avoidance and posture tasks); [`QuinticTrajectory`] and [`CartesianQuintic`]
//!   references; [`TaskFile`]: hybrid impedance tasks in TOML (segments with target pose,
//!   selection, impedance and force), errors naming file, line and field.
//! - [`LeastSquares`]: identification of dynamics linear in their parameters,
//!   `Y(θ, θ̇, θ̈) p = τ + Jᵀλ` stacked over logged samples (normal equations, SVD, rejection of
//!   poorly excited stacks; docs/theory/hassan.md).
//! - The scenarios of the papers (Hassan, Wali & Abdalla's two-link arm on a circle with its
//!   values, gains, (a, b, c) models and closed-form regressor; the PUMA tasks of Tahboub et al.
//!   1991) are not part of this crate: they are `xtask::scenarios`, built from its parts.
//!
//! ## Limitations
//! - One integrator (Dormand–Prince 5(4)); no events: contact loss (a unilateral row that
//!   would pull) stops the run with [`ControlError::ContactLoss`] and the partial log.
//! - Continuous-time controllers on a rigid plant see the multipliers only through a declared
//!   diagonal feedthrough (the contact force depends on the torque being computed); sampled
//!   controllers without one measure λ under the previously held torque.
//! - Sensor noise is meant for sampled control (it makes a continuous right-hand side
//!   discontinuous). Torque saturation with a feedthrough falls back to the clamped torque.
//! - [`TaskHybridController`] needs 6 joints (square J, no redundancy resolution) and
//!   constraint wrenches spanning its force axes; its error equations are exact for
//!   constraints fixed in the world (the peg, [`MotionError::Pose`]) and for the moving frame
//!   of helix machining with the tool aligned to the Frenet frame
//!   ([`MotionError::TaskVelocityIntegral`], whose motion error is an integrated velocity
//!   error, not a pose error).
//! - [`HybridComputedTorque`] uses scalar gains for all free joints and rows.
//! - [`AhicController`] weighs its tasks (configuration control), it does not prioritise
//!   them: an additional task that conflicts with the tool task leaves an offset at rest
//!   (docs/theory/patel-shadpey2005.md). It is meant for compliant contact (measured wrench, no
//!   multiplier feedthrough); the adaptive AHIC of the book is not implemented.

mod ahic;
mod cartesian_trajectory;
mod compliant;
mod computed_torque;
pub mod controller;
mod error;
mod hybrid;
mod identification;
mod log;
mod plant;
mod sensor;
mod simulation;
mod splitmix;
mod task_file;
mod task_hybrid;
mod torque_limits;
mod trajectory;

pub use ahic::{
    AdaptationGains, AdaptiveAhicController, AhicController, CartesianReference, HybridSegment,
    Impedance, JointLimitAvoidance, LinkPoint, PostureTask, SelfMotionDamping, Sphere,
    SphereAvoidance, ToolOrientationTask,
};
pub use cartesian_trajectory::{CartesianQuintic, CartesianSample};
pub use compliant::{CompliantPlant, SpringDamperSurface};
pub use computed_torque::{JointComputedTorque, JointReference};
pub use controller::{Controller, Measurement, Sampling, DEFAULT_SAMPLING_RATE};
pub use error::ControlError;
pub use hybrid::{HybridComputedTorque, HybridGains, HybridReference};
pub use identification::LeastSquares;
pub use log::SimulationLog;
pub use plant::{Plant, PlantOutput, RigidContactPlant, RigidPlantOptions, UnilateralRow};
pub use sensor::{ForceNoise, Sensed, SensorModel};
pub use simulation::{ClosedLoop, SimulationFailure, SimulationOptions};
pub use splitmix::SplitMix64;
pub use task_file::{TaskConfig, TaskFile, TaskSegment};
pub use task_hybrid::{MotionError, TaskHybridController};
pub use tether_constrained::HeldTorque;
pub use trajectory::{QuinticSegment, QuinticTrajectory};
