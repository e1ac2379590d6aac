//! The compliant-contact plant: the free robot (no rigid constraints) touching a linear
//! spring–damper surface (the "linear spring" environment of Patel & Shadpey 2005, §5.3;
//! docs/theory/README.md).
//!
//! The surface is the plane z = 0 of a fixed frame `world_from_surface = (R_s, o)`, its z axis
//! the outward normal n = R_s e_z. For the origin p of the contact frame, with world velocity ṗ,
//!
//! ```text
//! δ = −nᵀ (p − o)   (penetration),   δ̇ = −nᵀ ṗ
//! f_n = max(0, k δ + d δ̇) if δ > 0, else 0;    F = f_n n
//! M(q) q̈ + h(q, q̇) = τ + J_pᵀ F                (J_p: linear rows, world-aligned)
//! ```
//!
//! The surface can push, never pull (the max), so contact loss is natural here and not an
//! error. q̈ from ABA. Allocation: none per evaluation after [`CompliantPlant::new`].
//!
//! A second contact point ([`CompliantPlant::with_second_contact`]: another frame touching
//! another spring–damper surface, as a link touching the environment beside the tool, Patel &
//! Shadpey 2005, eq. (4.3.16)) adds `J_2ᵀ F_2`; its force (world axes, on the robot) is
//! reported as the plant's three multiplier rows `f2x, f2y, f2z`, the first contact's as the
//! wrench.
//!
//! Joint friction ([`CompliantPlant::with_joint_friction`]): `τ_f = f_v q̇ + f_c sign(q̇)` per
//! degree of freedom opposes the applied torque, `M q̈ + h = τ − τ_f + J_pᵀ F`. The Coulomb
//! term is discontinuous at q̇ = 0: integrate such a plant with a sampled controller. While a
//! joint sticks (applied torque below f_c at a velocity reversal) the pure sign switches back
//! and forth and an explicit integrator stalls on it; [`CompliantPlant::with_coulomb_band`]
//! replaces sign(q̇) by `sat(q̇ / v_s)`, the sign outside |q̇| < v_s and linear inside, which
//! makes the sticking phase stiff but smooth.
//!
//! # Errors
//! [`ControlError::InvalidOption`] for negative or non-finite stiffness or damping; model
//! errors for an unknown frame or wrong lengths.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Isometry3, Vector3, Vector6};
use tether_rbd::{
    aba, forward_kinematics, frame_jacobian, frame_placement, Data, FrameId, Model, ReferenceFrame,
};

use crate::error::check_len;
use crate::plant::{Plant, PlantOutput};
use crate::torque_limits::TorqueLimits;
use crate::ControlError;

/// A linear spring–damper half-space.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringDamperSurface {
    /// Placement of the surface frame; its z axis is the outward normal, z = 0 the surface.
    pub world_from_surface: Isometry3<f64>,
    /// Normal stiffness k (N/m, ≥ 0).
    pub stiffness: f64,
    /// Normal damping d (N·s/m, ≥ 0).
    pub damping: f64,
}

/// The robot touching a [`SpringDamperSurface`] with one frame.
#[derive(Debug)]
pub struct CompliantPlant {
    model: Arc<Model>,
    data: Data,
    frame: FrameId,
    surface: SpringDamperSurface,
    limits: TorqueLimits,
    jacobian: DMatrix<f64>,
    tau_total: DVector<f64>,
    rows: Vec<String>,
    second: Option<SecondContact>,
    viscous: Vec<f64>,
    coulomb: Vec<f64>,
    coulomb_band: f64,
}

/// The second contact point of [`CompliantPlant::with_second_contact`].
#[derive(Debug)]
struct SecondContact {
    frame: FrameId,
    surface: SpringDamperSurface,
    jacobian: DMatrix<f64>,
}

fn check_surface(surface: &SpringDamperSurface) -> Result<(), ControlError> {
    for (name, value) in [
        ("stiffness", surface.stiffness),
        ("damping", surface.damping),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(ControlError::InvalidOption {
                name,
                value,
                reason: "must be finite and >= 0",
            });
        }
    }
    Ok(())
}

/// The force of `surface` on the origin of `frame` at `(q, v)` (the forward kinematics in
/// `data` at q, v) and the penetration; the frame's Jacobian into `jacobian`.
fn surface_force(
    model: &Model,
    data: &mut Data,
    (q, v): (&[f64], &[f64]),
    frame: FrameId,
    s: &SpringDamperSurface,
    jacobian: &mut DMatrix<f64>,
) -> Result<(Vector3<f64>, f64), ControlError> {
    let p = frame_placement(model, data, frame).translation.vector;
    frame_jacobian(
        model,
        data,
        q,
        frame,
        ReferenceFrame::LocalWorldAligned,
        jacobian,
    )?;
    let mut pdot = Vector3::zeros();
    for i in 0..3 {
        pdot[i] = (0..v.len()).map(|j| jacobian[(i, j)] * v[j]).sum();
    }
    let n = s.world_from_surface.rotation * Vector3::z();
    let depth = -n.dot(&(p - s.world_from_surface.translation.vector));
    if depth <= 0.0 {
        return Ok((Vector3::zeros(), depth));
    }
    let fn_ = (s.stiffness * depth - s.damping * n.dot(&pdot)).max(0.0);
    Ok((n * fn_, depth))
}

impl CompliantPlant {
    /// The plant of `model` whose frame `frame` touches `surface`.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn new(
        model: impl Into<Arc<Model>>,
        frame: &str,
        surface: SpringDamperSurface,
    ) -> Result<Self, ControlError> {
        let model = model.into();
        check_surface(&surface)?;
        let frame = model.frame_id(frame)?;
        let nv = model.nv();
        let limits = TorqueLimits::of(&model)?;
        Ok(Self {
            data: Data::new(&model),
            frame,
            surface,
            limits,
            jacobian: DMatrix::zeros(6, nv),
            tau_total: DVector::zeros(nv),
            rows: Vec::new(),
            second: None,
            viscous: vec![0.0; nv],
            coulomb: vec![0.0; nv],
            coulomb_band: 0.0,
            model,
        })
    }

    /// The same plant with a second frame touching a second surface (module documentation).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_second_contact(
        mut self,
        frame: &str,
        surface: SpringDamperSurface,
    ) -> Result<Self, ControlError> {
        check_surface(&surface)?;
        self.second = Some(SecondContact {
            frame: self.model.frame_id(frame)?,
            surface,
            jacobian: DMatrix::zeros(6, self.model.nv()),
        });
        self.rows = ["f2x", "f2y", "f2z"].map(String::from).to_vec();
        Ok(self)
    }

    /// The same plant with viscous and Coulomb joint friction (nv coefficients each, ≥ 0;
    /// module documentation).
    ///
    /// # Errors
    /// `DimensionMismatch`; [`ControlError::InvalidOption`] for negative or non-finite values.
    pub fn with_joint_friction(
        mut self,
        viscous: &[f64],
        coulomb: &[f64],
    ) -> Result<Self, ControlError> {
        let nv = self.model.nv();
        check_len("viscous friction", nv, viscous.len())?;
        check_len("Coulomb friction", nv, coulomb.len())?;
        for &value in viscous.iter().chain(coulomb) {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ControlError::InvalidOption {
                    name: "joint friction",
                    value,
                    reason: "must be finite and >= 0",
                });
            }
        }
        self.viscous.copy_from_slice(viscous);
        self.coulomb.copy_from_slice(coulomb);
        Ok(self)
    }

    /// The same plant with the Coulomb term `f_c sat(q̇ / v_s)` instead of `f_c sign(q̇)`
    /// (module documentation).
    ///
    /// # Errors
    /// [`ControlError::InvalidOption`] unless v_s is finite and > 0.
    pub fn with_coulomb_band(mut self, band: f64) -> Result<Self, ControlError> {
        if !(band.is_finite() && band > 0.0) {
            return Err(ControlError::InvalidOption {
                name: "Coulomb band",
                value: band,
                reason: "must be finite and > 0",
            });
        }
        self.coulomb_band = band;
        Ok(self)
    }

    /// sign(q̇), or sat(q̇ / v_s) with a Coulomb band.
    fn coulomb_direction(&self, v: f64) -> f64 {
        if self.coulomb_band > 0.0 {
            (v / self.coulomb_band).clamp(-1.0, 1.0)
        } else if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        }
    }

    /// Both contact forces at `(q, v)` into `out.wrench` and `out.lambda`.
    fn both_forces(
        &mut self,
        q: &[f64],
        v: &[f64],
        out: &mut PlantOutput,
    ) -> Result<(Vector3<f64>, Vector3<f64>), ControlError> {
        let (force, _) = self.contact_force(q, v)?;
        out.wrench = Vector6::new(force.x, force.y, force.z, 0.0, 0.0, 0.0);
        let mut second = Vector3::zeros();
        if let Some(c) = &mut self.second {
            second = surface_force(
                &self.model,
                &mut self.data,
                (q, v),
                c.frame,
                &c.surface,
                &mut c.jacobian,
            )?
            .0;
            out.lambda.as_mut_slice().copy_from_slice(second.as_slice());
        }
        Ok((force, second))
    }

    /// The contact force F (world axes) at `(q, v)`, and the penetration δ.
    ///
    /// # Errors
    /// Model errors (lengths).
    pub fn contact_force(
        &mut self,
        q: &[f64],
        v: &[f64],
    ) -> Result<(Vector3<f64>, f64), ControlError> {
        forward_kinematics(&self.model, &mut self.data, q, Some(v), None)?;
        surface_force(
            &self.model,
            &mut self.data,
            (q, v),
            self.frame,
            &self.surface,
            &mut self.jacobian,
        )
    }
}

impl Plant for CompliantPlant {
    fn nv(&self) -> usize {
        self.model.nv()
    }
    fn multipliers(&self) -> usize {
        self.rows.len()
    }
    fn multiplier_names(&self) -> &[String] {
        &self.rows
    }
    fn joint_names(&self) -> Vec<String> {
        self.model
            .joint_names()
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    fn dynamics(
        &mut self,
        _t: f64,
        q: &[f64],
        v: &[f64],
        tau0: &[f64],
        feedthrough: Option<&[f64]>,
        out: &mut PlantOutput,
    ) -> Result<(), ControlError> {
        let n = self.nv();
        check_len("tau", n, tau0.len())?;
        check_len(
            "multiplier feedthrough",
            0,
            feedthrough.map_or(0, <[f64]>::len),
        )?;
        let (force, second) = self.both_forces(q, v, out)?;
        out.tau.copy_from_slice(tau0);
        self.limits.saturate(out.tau.as_mut_slice());
        // The Jacobian is the one contact_force just evaluated at q.
        for j in 0..n {
            let direction = self.coulomb_direction(v[j]);
            let mut s = out.tau[j] - self.coulomb[j] * direction - self.viscous[j] * v[j];
            for i in 0..3 {
                s += self.jacobian[(i, j)] * force[i];
            }
            if let Some(c) = &self.second {
                for i in 0..3 {
                    s += c.jacobian[(i, j)] * second[i];
                }
            }
            self.tau_total[j] = s;
        }
        let a = aba(&self.model, &mut self.data, q, v, self.tau_total.as_slice())?;
        out.vdot.copy_from(a);
        Ok(())
    }

    fn contact_measurement(
        &mut self,
        _t: f64,
        q: &[f64],
        v: &[f64],
        out: &mut PlantOutput,
    ) -> Result<bool, ControlError> {
        self.both_forces(q, v, out)?;
        Ok(true)
    }
}
