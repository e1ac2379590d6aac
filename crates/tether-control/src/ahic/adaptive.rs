//! Adaptive augmented hybrid impedance control (Patel & Shadpey 2005, §4.3.4, P4.3.16–4.3.24;
//! docs/theory/patel-shadpey2005.md): a Slotine–Li-type law on the regressor of the rigid-body
//! dynamics, with the augmented Cartesian target (ACT) trajectory as the reference.
//!
//! **ACT trajectory.** `X_t = x_d ⊕ δ`, δ a six-vector in {C} integrated by the controller:
//! the target impedance on position axes `M_d δ̈ + B_d δ̇ + K_d δ = −F` and on force axes
//! `M_d Ẍ_t + B_d Ẋ_t = F_d − F` (so δ̈ = (F_d − F − B_d Ẋ_t)/M_d − ẍ_d there). The tracking
//! error is `e = X − X_t` (in {C}: `e = −[p_d − p; e_o] − δ`), `ė = ẋ − Ẋ_t`.
//!
//! **Reference velocity.** q̇_r is a state of the controller with the rate q̈_r, so q̈_r is its
//! exact derivative (which the Lyapunov argument needs). q̈_r is the damped least-squares
//! configuration control ([`crate::AhicController`], with the same weights and additional
//! tasks) of the tool target
//!
//! ```text
//! ẍ_r = Ẍ_t − Λ ė + Λ (Ẋ_t − Λ e − J_e q̇_r)      (tool rows: ẍ_r − J̇_e q̇)
//! ```
//!
//! which keeps `J_e q̇_r` on `Ẋ_t − Λ e` (the last term pulls it back, so that the relation
//! of P4.3.26, `J_e s = ė + Λ e`, holds once s vanishes, from any initial state). Then
//! `s = q̇ − q̇_r` and the control and adaptation laws (P4.3.16, P4.3.19) are
//!
//! ```text
//! τ = Y(q, q̇, q̇_r, q̈_r) â − K_D s + J_eᵀ F,      â̇ = −Γ Yᵀ s
//! ```
//!
//! with Y the Slotine–Li regressor (`M q̈_r + C(q, q̇) q̇_r + g = Y_rb π`, C with Ṁ − 2C skew;
//! [`tether_rbd::slotine_li_regressor`]) followed, if friction is adapted, by the columns
//! `diag(q̇)` (viscous) and `diag(sign q̇)` (Coulomb). On the plant `M q̈ + C q̇ + g + f = τ − J_eᵀ F`
//! with the true parameters a this gives `M ṡ + C s + K_D s = Y ã`, and the Lyapunov function
//! (P4.3.17)
//!
//! ```text
//! V = ½ sᵀ M(q) s + ½ ãᵀ Γ⁻¹ ã,     V̇ = −sᵀ K_D s ≤ 0      (ã = â − a, exact force measurement)
//! ```
//!
//! With a force measurement error F̃, `V̇ = −sᵀ K_D s + sᵀ J_eᵀ F̃` (P4.3.18): V is no longer
//! non-increasing but s stays bounded (P4.3.27).
//!
//! State `x_c = [δ (6), δ̇ (6), q̇_r (nv), â (p)]`, p = 10 · nbodies (+ 2 nv with friction);
//! `x_c(0)` has δ = 0, q̇_r = 0 and â = â(0). Without adapted friction the fixed estimate of
//! [`AhicController::with_friction`] is added to τ. Parameters in the order of the regressor (per
//! body `Inertia::to_parameters`), then viscous and Coulomb coefficients per joint.
//!
//! A second contact point ([`AdaptiveAhicController::with_second_contact`]: a frame of the
//! model whose contact force F_z, exerted on the environment, is measured) adds `J_c1ᵀ F_z`
//! (P4.3.16, J_c1 the frame's linear Jacobian), which cancels that force in the closed loop as
//! `J_eᵀ F` does the tool's. Its force is read from the measured multipliers λ, the force on
//! the robot in world axes (`F_z = −λ`, three rows; [`crate::CompliantPlant::with_second_contact`]
//! reports it so). The estimated model must have zero armature (it would enter as a known term).
//!
//! Allocation: none per evaluation.

use nalgebra::{DMatrix, DVector, Vector6};
use tether_rbd::{slotine_li_regressor, BodyId, FrameId, Model};

use super::tasks::positive;
use super::{AhicController, CartesianReference, ToolState};
use crate::controller::{Controller, Measurement};
use crate::error::{check_finite, check_len};
use crate::ControlError;

/// Gains and initial estimates of the adaptive law.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptationGains {
    /// Λ per axis of {C} (1/s, > 0).
    pub lambda: Vector6<f64>,
    /// K_D per joint (N·m·s/rad, > 0).
    pub kd: Vec<f64>,
    /// Γ, diagonal, one entry per parameter (≥ 0; 0 keeps a parameter at its initial value).
    pub gamma: Vec<f64>,
    /// â(0), one per parameter (module documentation for the order).
    pub initial_parameters: Vec<f64>,
    /// Whether viscous and Coulomb joint friction are adapted (2 nv more parameters).
    pub friction: bool,
}

impl AdaptationGains {
    /// The parameters of `model` in the order of the law: 10 per body, then (with
    /// `friction = Some((viscous, coulomb))`) the friction coefficients.
    pub fn parameters_of(model: &Model, friction: Option<(&[f64], &[f64])>) -> Vec<f64> {
        let mut p = Vec::with_capacity(10 * model.nbodies() + 2 * model.nv());
        for i in 1..=model.nbodies() {
            p.extend_from_slice(&model.inertia(BodyId(i)).to_parameters());
        }
        if let Some((viscous, coulomb)) = friction {
            p.extend_from_slice(viscous);
            p.extend_from_slice(coulomb);
        }
        p
    }
}

/// The adaptive AHIC controller (module documentation); built by [`AhicController::adaptive`].
#[derive(Debug)]
pub struct AdaptiveAhicController<R> {
    ahic: AhicController<R>,
    gains: AdaptationGains,
    parameters: usize,
    /// Evaluation at the last (t, q, v, x): torque and state rate.
    cache_key: Vec<f64>,
    key: Vec<f64>,
    cached: bool,
    tau: Vec<f64>,
    rate: Vec<f64>,
    s: Vec<f64>,
    ydot: DVector<f64>,
    qdd_r: Vec<f64>,
    second: Option<(FrameId, DMatrix<f64>)>,
}

const ACT: usize = 12;

impl<R: CartesianReference> AdaptiveAhicController<R> {
    /// The adaptive law on the tasks, weights and friction model of `ahic`.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] for Λ, K_D ≤ 0, Γ < 0 or non-finite values;
    /// `DimensionMismatch` for K_D (nv), Γ and â(0) (p); `NonFinite` for â(0);
    /// [`ControlError::InvalidOption`] for an estimated model with armature.
    pub fn new(ahic: AhicController<R>, gains: AdaptationGains) -> Result<Self, ControlError> {
        let model = ahic.model();
        let nv = model.nv();
        let p = 10 * model.nbodies() + if gains.friction { 2 * nv } else { 0 };
        for &l in gains.lambda.iter() {
            positive("Λ", l)?;
        }
        check_len("K_D", nv, gains.kd.len())?;
        for &k in &gains.kd {
            positive("K_D", k)?;
        }
        super::tasks::weights("Γ", &gains.gamma, p)?;
        check_len("â(0)", p, gains.initial_parameters.len())?;
        check_finite("â(0)", &gains.initial_parameters)?;
        for b in 1..=model.nbodies() {
            let armature = model.joint_properties(BodyId(b)).armature;
            if armature != 0.0 {
                return Err(ControlError::InvalidOption {
                    name: "armature of the estimated model",
                    value: armature,
                    reason: "the adaptive AHIC needs a model without armature",
                });
            }
        }
        Ok(Self {
            parameters: p,
            cache_key: vec![f64::NAN; 7 + 2 * nv + ACT + nv + p],
            key: vec![f64::NAN; 7 + 2 * nv + ACT + nv + p],
            cached: false,
            tau: vec![0.0; nv],
            rate: vec![0.0; ACT + nv + p],
            s: vec![0.0; nv],
            ydot: DVector::zeros(p),
            qdd_r: vec![0.0; nv],
            second: None,
            ahic,
            gains,
        })
    }

    /// The same controller with the second contact point at the model frame `frame`
    /// (module documentation).
    ///
    /// # Errors
    /// A model error for an unknown frame.
    pub fn with_second_contact(mut self, frame: &str) -> Result<Self, ControlError> {
        let model = self.ahic.model();
        let id = model.frame_id(frame)?;
        let nv = model.nv();
        self.second = Some((id, DMatrix::zeros(6, nv)));
        let len = self.key.len() + 3;
        self.key = vec![f64::NAN; len];
        self.cache_key = vec![f64::NAN; len];
        Ok(self)
    }

    /// Number of adapted parameters p.
    pub fn parameter_count(&self) -> usize {
        self.parameters
    }

    /// Offset of â in the controller state (â = `x_c[offset..offset + p]`).
    pub fn parameter_offset(&self) -> usize {
        ACT + self.ahic.model().nv()
    }

    /// Offset of q̇_r in the controller state (nv entries).
    pub fn reference_velocity_offset(&self) -> usize {
        ACT
    }

    /// The gains.
    pub fn gains(&self) -> &AdaptationGains {
        &self.gains
    }

    /// The non-adaptive controller the law was built on (tasks, weights, segments).
    pub fn ahic(&self) -> &AhicController<R> {
        &self.ahic
    }

    /// s = q̇ − q̇_r of the last evaluation.
    pub fn last_sliding_variable(&self) -> &[f64] {
        &self.s
    }

    /// `[t, q, v, w, x, λ]`: the inputs of one evaluation (w zero when not measured; λ's
    /// three rows with a second contact). Needs a measured λ of 3 rows with a second contact.
    fn write_key(
        key: &mut [f64],
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        second: bool,
    ) -> Result<(), ControlError> {
        let nv = m.q.len();
        key[0] = t;
        key[1..1 + nv].copy_from_slice(m.q);
        key[1 + nv..1 + 2 * nv].copy_from_slice(m.v);
        let w = m.wrench.copied().unwrap_or_else(Vector6::zeros);
        key[1 + 2 * nv..7 + 2 * nv].copy_from_slice(w.as_slice());
        let end = 7 + 2 * nv + x.len();
        key[7 + 2 * nv..end].copy_from_slice(x);
        if second {
            let lambda = m.lambda.ok_or(ControlError::MissingMeasurement {
                what: "second contact force (multipliers)",
            })?;
            check_len("second contact force (multipliers)", 3, lambda.len())?;
            check_finite("second contact force", lambda)?;
            key[end..].copy_from_slice(lambda);
        }
        Ok(())
    }

    /// Torque and state rate at (t, m, x), into `self.tau` and `self.rate`.
    fn evaluate(&mut self, t: f64, m: &Measurement<'_>, x: &[f64]) -> Result<(), ControlError> {
        let nv = self.ahic.model().nv();
        check_len("adaptive AHIC state", ACT + nv + self.parameters, x.len())?;
        check_finite("adaptive AHIC state", x)?;
        let mut key = std::mem::take(&mut self.key);
        let written = Self::write_key(&mut key, t, m, x, self.second.is_some());
        let hit = self.cached && key == self.cache_key;
        self.key = key;
        written?;
        if hit {
            return Ok(());
        }
        self.cached = false;
        let st: ToolState = self.ahic.tool_state(t, m)?;
        if let Some((frame, jac)) = &mut self.second {
            // J_c1 at the forward kinematics of tool_state.
            let (model, data) = self.ahic.data_mut();
            tether_rbd::frame_jacobian(
                model,
                data,
                m.q,
                *frame,
                tether_rbd::ReferenceFrame::LocalWorldAligned,
                jac,
            )?;
        }
        let seg = self.ahic.segments()[st.segment];
        let force_axis = seg.selection.force_flags();
        let imp = seg.impedance;
        let (delta, delta_dot) = (&x[0..6], &x[6..12]);
        let qd_r = &x[ACT..ACT + nv];
        let a_hat = &x[ACT + nv..];
        let [e_d, v, vd, ad, f] = st.all_in_c();
        // J_e q̇_r in {C}.
        let jac = self.ahic.jacobian();
        let mut jqr = Vector6::zeros();
        for k in 0..6 {
            jqr[k] = (0..nv).map(|j| jac[(k, j)] * qd_r[j]).sum();
        }
        let jqr = st.in_c(&jqr);
        let mut target_c = Vector6::zeros();
        for k in 0..6 {
            let dd = if force_axis[k] {
                (seg.wrench[k] - f[k] - imp.damping[k] * (vd[k] + delta_dot[k])) / imp.mass[k]
                    - ad[k]
            } else {
                (-imp.damping[k] * delta_dot[k] - imp.stiffness[k] * delta[k] - f[k]) / imp.mass[k]
            };
            self.rate[k] = delta_dot[k];
            self.rate[6 + k] = dd;
            let (xt_dot, xt_ddot) = (vd[k] + delta_dot[k], ad[k] + dd);
            let e = -e_d[k] - delta[k];
            let e_dot = v[k] - xt_dot;
            let l = self.gains.lambda[k];
            target_c[k] = xt_ddot - l * e_dot + l * (xt_dot - l * e - jqr[k]);
        }
        let target = st.r6 * target_c;
        // q̈_r from the DLS of the tool target, with the additional tasks.
        let mut qdd_r = std::mem::take(&mut self.qdd_r);
        let solved = self.ahic.resolve(m, &st, &target, &mut qdd_r);
        self.qdd_r = qdd_r;
        solved?;
        self.rate[ACT..ACT + nv].copy_from_slice(&self.qdd_r);
        for j in 0..nv {
            self.s[j] = m.v[j] - qd_r[j];
        }
        let nb10 = 10 * self.ahic.model().nbodies();
        let friction = self.gains.friction;
        let (model, data) = self.ahic.data_mut();
        let y = slotine_li_regressor(model, data, m.q, m.v, qd_r, &self.qdd_r)?;
        for j in 0..nv {
            let mut tj = 0.0;
            for c in 0..nb10 {
                tj += y[(j, c)] * a_hat[c];
            }
            self.tau[j] = tj;
        }
        for c in 0..nb10 {
            let mut g = 0.0;
            for j in 0..nv {
                g += y[(j, c)] * self.s[j];
            }
            self.ydot[c] = g;
        }
        if !friction {
            // Friction not adapted: the AHIC's fixed estimate f̂(q̇).
            let (viscous, coulomb) = self.ahic.friction();
            for j in 0..nv {
                self.tau[j] += viscous[j] * m.v[j] + coulomb[j] * super::sign(m.v[j]);
            }
        } else {
            for j in 0..nv {
                let sign = super::sign(m.v[j]);
                self.tau[j] += m.v[j] * a_hat[nb10 + j] + sign * a_hat[nb10 + nv + j];
                self.ydot[nb10 + j] = m.v[j] * self.s[j];
                self.ydot[nb10 + nv + j] = sign * self.s[j];
            }
        }
        for c in 0..self.parameters {
            self.rate[ACT + nv + c] = -self.gains.gamma[c] * self.ydot[c];
        }
        // − K_D s + J_eᵀ F.
        let jac = self.ahic.jacobian();
        for j in 0..nv {
            let mut interaction = 0.0;
            for k in 0..6 {
                interaction += jac[(k, j)] * st.force[k];
            }
            if let (Some((_, jc)), Some(lambda)) = (&self.second, m.lambda) {
                // F_z = −λ: the force exerted on the environment.
                for k in 0..3 {
                    interaction -= jc[(k, j)] * lambda[k];
                }
            }
            self.tau[j] += -self.gains.kd[j] * self.s[j] + interaction;
        }
        check_finite("adaptive AHIC torque", &self.tau)?;
        check_finite("adaptive AHIC state rate", &self.rate)?;
        std::mem::swap(&mut self.cache_key, &mut self.key);
        self.cached = true;
        Ok(())
    }
}

impl<R: CartesianReference> Controller for AdaptiveAhicController<R> {
    fn nv(&self) -> usize {
        self.ahic.model().nv()
    }

    fn state_dim(&self) -> usize {
        ACT + self.ahic.model().nv() + self.parameters
    }

    fn initial_state(&self, x: &mut [f64]) {
        x.fill(0.0);
        let offset = self.parameter_offset();
        x[offset..].copy_from_slice(&self.gains.initial_parameters);
    }

    fn torque(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ControlError> {
        check_len("tau", self.ahic.model().nv(), tau.len())?;
        self.evaluate(t, m, x)?;
        tau.copy_from_slice(&self.tau);
        Ok(())
    }

    fn state_rate(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        dx: &mut [f64],
    ) -> Result<(), ControlError> {
        check_len("adaptive AHIC state rate", self.rate.len(), dx.len())?;
        self.evaluate(t, m, x)?;
        dx.copy_from_slice(&self.rate);
        Ok(())
    }

    fn signal_names(&self) -> Vec<String> {
        let mut names = AhicController::<R>::signal_names_of();
        names.extend((0..self.ahic.model().nv()).map(|j| format!("adaptive_s{j}")));
        names
    }

    fn signals(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), ControlError> {
        let nv = self.ahic.model().nv();
        check_len("signals", 13 + nv, out.len())?;
        let st = self.ahic.tool_state(t, m)?;
        AhicController::<R>::write_signals(&st, &mut out[..13])?;
        for j in 0..nv {
            out[13 + j] = m.v[j] - x[ACT + j];
        }
        Ok(())
    }
}
