//! The standard parameters of a model and their regressor: per body the ten inertial
//! parameters of `tether_rbd::Inertia::to_parameters` (m, m c_x, m c_y, m c_z, I_xx, I_xy,
//! I_yy, I_xz, I_yz, I_zz about the body origin, body axes), then optionally a viscous and a
//! Coulomb coefficient per degree of freedom:
//!
//! ```text
//! τ = Y_rb(q, q̇, q̈) π_rb + diag(q̇) f_v + diag(sign q̇) f_c        (armature excluded)
//! ```
//!
//! (Atkeson, An & Hollerbach 1986 for `Y_rb`, `tether_rbd::joint_torque_regressor`.)

use nalgebra::{DMatrix, DVector};
use tether_rbd::{joint_torque_regressor, BodyId, Data, Model};

use crate::error::{check_len, EstimationError};

/// Names of the ten inertial parameters of a body, in order.
pub const INERTIAL_NAMES: [&str; 10] = [
    "m", "mcx", "mcy", "mcz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz",
];

/// Which joint friction terms follow the inertial parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrictionTerms {
    /// A viscous coefficient per degree of freedom (`f_v q̇`).
    pub viscous: bool,
    /// A Coulomb coefficient per degree of freedom (`f_c sign q̇`).
    pub coulomb: bool,
}

/// The layout of the standard parameter vector of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct StandardParameters {
    friction: FrictionTerms,
    nbodies: usize,
    nv: usize,
    names: Vec<String>,
}

impl StandardParameters {
    /// The layout for `model` with the friction terms `friction`.
    pub fn new(model: &Model, friction: FrictionTerms) -> Self {
        let nv = model.nv();
        let mut names = Vec::new();
        for b in 1..=model.nbodies() {
            let body = model.body_name(BodyId(b));
            names.extend(INERTIAL_NAMES.iter().map(|p| format!("{body}.{p}")));
        }
        let joints = model.joint_names();
        let dof = |j: usize| {
            if joints.len() == nv {
                joints[j].to_string()
            } else {
                format!("dof{j}")
            }
        };
        if friction.viscous {
            names.extend((0..nv).map(|j| format!("{}.fv", dof(j))));
        }
        if friction.coulomb {
            names.extend((0..nv).map(|j| format!("{}.fc", dof(j))));
        }
        Self {
            friction,
            nbodies: model.nbodies(),
            nv,
            names,
        }
    }

    /// Number of standard parameters.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether there are none (a model without bodies).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Number of bodies (10 parameters each, first).
    pub fn nbodies(&self) -> usize {
        self.nbodies
    }

    /// The friction terms.
    pub fn friction(&self) -> FrictionTerms {
        self.friction
    }

    /// `body.parameter` and `joint.fv` / `joint.fc`, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The standard parameters of `model` with the friction coefficients (nv each; ignored
    /// for terms not in the layout).
    ///
    /// # Errors
    /// `DimensionMismatch` for another model or wrong lengths.
    pub fn values(
        &self,
        model: &Model,
        viscous: &[f64],
        coulomb: &[f64],
    ) -> Result<DVector<f64>, EstimationError> {
        check_len("bodies", self.nbodies, model.nbodies())?;
        let mut p = Vec::with_capacity(self.len());
        for b in 1..=model.nbodies() {
            p.extend_from_slice(&model.inertia(BodyId(b)).to_parameters());
        }
        if self.friction.viscous {
            check_len("viscous coefficients", self.nv, viscous.len())?;
            p.extend_from_slice(viscous);
        }
        if self.friction.coulomb {
            check_len("Coulomb coefficients", self.nv, coulomb.len())?;
            p.extend_from_slice(coulomb);
        }
        Ok(DVector::from_vec(p))
    }

    /// Writes the regressor `Y(q, q̇, q̈)` (nv × len) into `out`.
    ///
    /// # Errors
    /// Model errors for wrong lengths or non-finite values; `DimensionMismatch` for `out`.
    pub fn regressor(
        &self,
        model: &Model,
        data: &mut Data,
        (q, v, a): (&[f64], &[f64], &[f64]),
        out: &mut DMatrix<f64>,
    ) -> Result<(), EstimationError> {
        check_len("regressor rows", self.nv, out.nrows())?;
        check_len("regressor columns", self.len(), out.ncols())?;
        let y = joint_torque_regressor(model, data, q, v, a)?;
        let rb = 10 * self.nbodies;
        out.columns_mut(0, rb).copy_from(y);
        let mut c = rb;
        if self.friction.viscous {
            out.columns_mut(c, self.nv).fill(0.0);
            for j in 0..self.nv {
                out[(j, c + j)] = v[j];
            }
            c += self.nv;
        }
        if self.friction.coulomb {
            out.columns_mut(c, self.nv).fill(0.0);
            for j in 0..self.nv {
                out[(j, c + j)] = if v[j] > 0.0 {
                    1.0
                } else if v[j] < 0.0 {
                    -1.0
                } else {
                    0.0
                };
            }
        }
        Ok(())
    }
}
