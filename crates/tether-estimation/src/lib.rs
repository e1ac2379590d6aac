//! Identification of robot dynamics on any URDF model: the standard parameters and their
//! regressor ([`StandardParameters`]), base parameters by pivoted QR ([`BaseParameters`]),
//! ordinary and weighted least squares with standard deviations ([`least_squares`]), exciting
//! trajectories as finite Fourier series ([`FourierTrajectory`]) and the measurement model of
//! an identification experiment ([`measurement`]).
//!
//! Layering: above `tether-rbd` (regressors) and `tether-control` (closed-loop data,
//! [`tether_control::SplitMix64`]).

pub mod anfis;
mod base;
mod consistent;
mod error;
mod excitation;
mod excitation_design;
pub mod least_squares;
pub mod measurement;
mod parameters;

pub use anfis::{Anfis, AnfisOptions, AnfisTraining, Membership};
pub use base::{BaseOptions, BaseParameters};
pub use consistent::{consistency_margin, pseudo_inertia, ConsistentEstimate, ConsistentOptions};
pub use error::EstimationError;
pub use excitation::FourierTrajectory;
pub use excitation_design::{
    excitation_condition, optimise_excitation, ExcitationOptions, ExcitationResult,
};
pub use least_squares::{Estimate, RegressionData};
pub use measurement::{Measured, MeasurementModel};
pub use parameters::{FrictionTerms, StandardParameters, INERTIAL_NAMES};
