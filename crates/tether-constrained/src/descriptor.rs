//! The descriptor (DAE) model of a robot in rigid contact (Tahboub et al. 1991, eqs. (9)–(11);
//! McClamroch's singular form, eq. (7) of the gripper-diagnosis paper, docs/theory/README.md):
//!
//! ```text
//! q̇ = v,   M(q) v̇ = τ(t, q, v) − h(q, v) + Gᵀ(q) λ,   0 = Φ(q, t),   G = Φ_q
//! ```
//!
//! with `M` from CRBA, `h = C(q, v) v + g(q)` from RNEA (`nonlinear_effects`), or `h = g(q)`
//! alone when [`DescriptorOptions::velocity_terms`] is off — the 1991 paper dropped the
//! Coriolis and centrifugal terms. Φ, G and γ (`G v̇ = γ`) come from the [`ConstraintStack`].
//! It implements [`tether_dae::MechanicalSystem`], so every formulation of `tether-dae` runs on
//! it. `Gᵀλ` is the joint torque of the contact; for constraints on one frame f it equals
//! `J_fᵀ w` with the contact wrench `w = C_f λ` (force at the frame origin, moment; world axes).
//!
//! Inverse dynamics: for a desired motion `(q, v, v̇)` on the manifold and desired multipliers,
//! `τ = M v̇ + h − Gᵀ λ`; [`DescriptorModel::multipliers_for_wrench`] gives the λ realising a
//! desired contact wrench (least squares `C_f λ = w`, rejected when `w` is outside the span).
//!
//! Model / data split: [`DescriptorModel`] is the immutable description (the robot and the
//! stack behind `Arc`, the options), cheap to clone and shared between threads;
//! [`DescriptorData`] holds every buffer of an evaluation; [`DescriptorSystem`] pairs a
//! description with its own data and a torque input and is the `MechanicalSystem` the
//! integrators run ([`DescriptorModel::system`]).
//!
//! Derivative hooks (`descriptor/derivatives.rs`, docs/theory/constraint-derivatives.md): every
//! optional derivative of `MechanicalSystem`, from `tether_rbd::rnea_derivatives`, the stack's
//! derivative methods and [`TorqueInput::torque_jacobians`]; present
//! (`MechanicalSystem::has_derivatives`) when the torque input and every constraint provide
//! theirs.
//!
//! Scope: the model must have `nq = nv` (no free-flyer quaternion), as `MechanicalSystem`
//! requires. The `MechanicalSystem` callbacks allocate nothing; the inverse-dynamics helpers
//! allocate small matrices (set-up and trajectory work, not integrator loops).

use std::sync::Arc;

use faer::MatMut;
use nalgebra::{DMatrix, DVector, Vector6};
use tether_dae::{EvalError, EvalResult, MechanicalSystem};
use tether_rbd::{crba, gravity_torques, nonlinear_effects, Data, FrameId, Model};

use crate::stack::check_len;

mod derivatives;
use crate::{ConstrainedError, ConstraintData, ConstraintStack, TaskFrame};

/// A joint-torque input `τ(t, q, v)`, optionally with its derivatives `∂τ/∂q`, `∂τ/∂v`.
pub trait TorqueInput {
    /// Writes `τ(t, q, v)` (nv) into `tau`.
    ///
    /// # Errors
    /// Whatever the input reports (e.g. time outside a tabulated trajectory).
    fn torque(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError>;

    /// Whether τ depends on t alone (default `false`). Such an input has zero derivatives
    /// without implementing [`Self::torque_jacobians`].
    fn is_state_independent(&self) -> bool {
        false
    }

    /// Whether [`Self::torque_jacobians`] is implemented (default: [`Self::is_state_independent`];
    /// without it a [`DescriptorSystem`] under this input has no derivative hooks, so the
    /// integrators use finite differences).
    fn has_derivatives(&self) -> bool {
        self.is_state_independent()
    }

    /// Writes `∂τ/∂q` into `dtau_dq` and `∂τ/∂v` into `dtau_dv` (nv × nv each, zeroed by the
    /// caller, so an input writes its non-zero entries only). The default writes nothing for a
    /// state-independent input.
    ///
    /// # Errors
    /// [`ConstrainedError::DerivativesNotProvided`] (the default for an input that depends on
    /// the state); whatever the input reports.
    fn torque_jacobians(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        _dtau_dq: &mut DMatrix<f64>,
        _dtau_dv: &mut DMatrix<f64>,
    ) -> Result<(), ConstrainedError> {
        if self.is_state_independent() {
            return Ok(());
        }
        Err(ConstrainedError::DerivativesNotProvided {
            what: "the torque input".to_string(),
        })
    }
}

impl<F> TorqueInput for F
where
    F: FnMut(f64, &[f64], &[f64], &mut [f64]) -> Result<(), ConstrainedError>,
{
    fn torque(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        self(t, q, v, tau)
    }
}

/// A torque held constant whatever `(t, q, v)`: the input of a plant whose controller sets the
/// torque between evaluations, or of a pointwise forward-dynamics check.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldTorque {
    tau: DVector<f64>,
}

impl HeldTorque {
    /// Holds `tau` (nv).
    pub fn new(tau: DVector<f64>) -> Self {
        Self { tau }
    }

    /// The held torque, to change between evaluations.
    pub fn tau_mut(&mut self) -> &mut DVector<f64> {
        &mut self.tau
    }
}

impl TorqueInput for HeldTorque {
    fn torque(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        tau.copy_from_slice(self.tau.as_slice());
        Ok(())
    }

    /// A held torque does not depend on `(q, v)`: both derivatives are zero.
    fn is_state_independent(&self) -> bool {
        true
    }
}

/// Options of [`DescriptorModel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DescriptorOptions {
    /// Keep the Coriolis/centrifugal terms in h (default `true`); `false` uses `h = g(q)` as the
    /// 1991 paper did.
    pub velocity_terms: bool,
    /// Relative tolerance of the least-squares check in
    /// [`DescriptorModel::multipliers_for_wrench`] (default 1e-9).
    pub wrench_tolerance: f64,
}

impl Default for DescriptorOptions {
    fn default() -> Self {
        Self {
            velocity_terms: true,
            wrench_tolerance: 1e-9,
        }
    }
}

/// Robot model + constraint stack + options: the description of a constrained mechanical
/// system, immutable and shareable (`Arc` inside, `Clone` is cheap).
#[derive(Clone)]
pub struct DescriptorModel {
    model: Arc<Model>,
    stack: Arc<ConstraintStack>,
    options: DescriptorOptions,
}

impl std::fmt::Debug for DescriptorModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DescriptorModel")
            .field("model", &self.model.name())
            .field("rows", &self.stack.row_names())
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

/// Every buffer of an evaluation of a [`DescriptorModel`].
#[derive(Debug, Clone)]
pub struct DescriptorData {
    rbd: Data,
    constraints: ConstraintData,
    tau: DVector<f64>,
    zero_v: DVector<f64>,
    dtau_dq: DMatrix<f64>,
    dtau_dv: DMatrix<f64>,
}

impl DescriptorData {
    /// Zeroed buffers for `descriptor`.
    pub fn new(descriptor: &DescriptorModel) -> Self {
        let nv = descriptor.model.nv();
        Self {
            rbd: Data::new(&descriptor.model),
            constraints: descriptor.stack.data(),
            tau: DVector::zeros(nv),
            zero_v: DVector::zeros(nv),
            dtau_dq: DMatrix::zeros(nv, nv),
            dtau_dv: DMatrix::zeros(nv, nv),
        }
    }

    /// The constraint quantities of the evaluation this data holds.
    pub fn constraints(&self) -> &ConstraintData {
        &self.constraints
    }
}

fn eval_err(e: ConstrainedError) -> EvalError {
    EvalError::from_source(e)
}

impl DescriptorModel {
    /// Joins `model` and `stack` (built for this model).
    ///
    /// # Errors
    /// [`ConstrainedError::DimensionMismatch`] if `nq ≠ nv`; `ModelMismatch` if the stack was
    /// built for another model; [`ConstrainedError::InvalidConstraint`] for a non-positive or
    /// non-finite `wrench_tolerance`.
    pub fn new(
        model: impl Into<Arc<Model>>,
        stack: impl Into<Arc<ConstraintStack>>,
        options: DescriptorOptions,
    ) -> Result<Self, ConstrainedError> {
        let (model, stack) = (model.into(), stack.into());
        check_len("q (nq must equal nv)", model.nv(), model.nq())?;
        stack.check_model(&model)?;
        if !(options.wrench_tolerance.is_finite() && options.wrench_tolerance > 0.0) {
            return Err(ConstrainedError::InvalidConstraint {
                name: "DescriptorOptions::wrench_tolerance".to_string(),
                reason: format!("{} must be finite and positive", options.wrench_tolerance),
            });
        }
        Ok(Self {
            model,
            stack,
            options,
        })
    }

    /// The robot model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }
    /// The constraint stack.
    pub fn stack(&self) -> &Arc<ConstraintStack> {
        &self.stack
    }
    /// The options.
    pub fn options(&self) -> &DescriptorOptions {
        &self.options
    }
    /// A [`DescriptorData`] for this model.
    pub fn data(&self) -> DescriptorData {
        DescriptorData::new(self)
    }
    /// This description with its own data and the torque input `input`, as a
    /// [`MechanicalSystem`].
    pub fn system<U: TorqueInput>(&self, input: U) -> DescriptorSystem<U> {
        DescriptorSystem {
            descriptor: self.clone(),
            data: self.data(),
            input,
            positions_at: PositionsAt::new(self.model.nq()),
        }
    }

    /// Evaluates the constraint stack at `(t, q, v)` into `data` and returns the results.
    ///
    /// # Errors
    /// As [`ConstraintStack::evaluate`].
    pub fn evaluate_constraints<'d>(
        &self,
        data: &'d mut DescriptorData,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<&'d ConstraintData, ConstrainedError> {
        self.stack
            .evaluate(&self.model, &mut data.rbd, &mut data.constraints, t, q, v)
    }

    /// Evaluates Φ, Φ_t and G (not γ) at `(t, q)` ([`ConstraintStack::evaluate_jacobian`]).
    fn evaluate_positions(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
    ) -> Result<(), ConstrainedError> {
        let DescriptorData {
            rbd, constraints, ..
        } = data;
        self.stack
            .evaluate_jacobian(&self.model, rbd, constraints, t, q)?;
        Ok(())
    }

    /// Checks an initial state: G has full row rank (relative pivot tolerance
    /// `rank_tolerance`), `|Φ_i| ≤ tolerance` and `|(G v + Φ_t)_i| ≤ tolerance` for every row.
    ///
    /// # Errors
    /// [`ConstrainedError::DependentRows`] naming the dependent rows;
    /// [`ConstrainedError::OffManifold`] naming the worst row (suffix `(velocity)` for the
    /// velocity level).
    pub fn check_state(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        v: &[f64],
        tolerance: f64,
        rank_tolerance: f64,
    ) -> Result<(), ConstrainedError> {
        let c = self.evaluate_constraints(data, t, q, v)?;
        self.stack.check_rank(c, rank_tolerance)?;
        self.stack.check_on_manifold(c, tolerance)?;
        let gv = c.jacobian() * DVector::from_column_slice(v) + c.time_derivative();
        if let Some((i, r)) = gv
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        {
            if r.abs() > tolerance || !r.is_finite() {
                return Err(ConstrainedError::OffManifold {
                    row: format!("{} (velocity)", self.stack.row_names()[i]),
                    residual: *r,
                });
            }
        }
        Ok(())
    }

    /// Writes `h(q, v)` (or `g(q)` without velocity terms) into `out`.
    fn bias_forces(
        &self,
        data: &mut Data,
        q: &[f64],
        v: &[f64],
        out: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        let h = if self.options.velocity_terms {
            nonlinear_effects(&self.model, data, q, v)?
        } else {
            gravity_torques(&self.model, data, q)?
        };
        out.copy_from_slice(h.as_slice());
        Ok(())
    }

    /// Inverse dynamics on the manifold: `τ = M v̇ + h − Gᵀ λ` (nv).
    ///
    /// # Errors
    /// Wrong lengths ([`ConstrainedError::DimensionMismatch`] / `Rbd`), constraint errors.
    pub fn inverse_dynamics(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        lambda: &[f64],
    ) -> Result<DVector<f64>, ConstrainedError> {
        let nv = self.model.nv();
        check_len("a", nv, a.len())?;
        check_len("lambda", self.stack.dim(), lambda.len())?;
        self.evaluate_constraints(data, t, q, v)?;
        let mut tau = DVector::zeros(nv);
        self.bias_forces(&mut data.rbd, q, v, tau.as_mut_slice())?;
        let m = crba(&self.model, &mut data.rbd, q)?;
        tau += m * DVector::from_column_slice(a);
        tau -= data.constraints.jacobian().transpose() * DVector::from_column_slice(lambda);
        Ok(tau)
    }

    /// The multipliers λ whose constraint forces exert the world-aligned wrench `wrench`
    /// (force at the origin of `frame`, moment) on `frame` at `(t, q)`: least squares
    /// `C_f λ = w` over the rows on `frame` (rows on other frames get λ = 0).
    ///
    /// # Errors
    /// [`ConstrainedError::UnrealisableWrench`] if `w` has a part outside the span of the
    /// constraint forces (relative tolerance [`DescriptorOptions::wrench_tolerance`]);
    /// [`ConstrainedError::UnconstrainedFrame`] if no constraint acts on `frame`,
    /// [`ConstrainedError::UnknownFrame`] for a frame of another model.
    pub fn multipliers_for_wrench(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        frame: FrameId,
        wrench: &Vector6<f64>,
    ) -> Result<DVector<f64>, ConstrainedError> {
        let slot = self.stack.frame_slot(frame)?;
        self.evaluate_positions(data, t, q)?;
        let c = data.constraints.wrench_basis(slot)?;
        let svd = c.clone().svd(true, true);
        let eps = self.options.wrench_tolerance;
        let smax = svd.singular_values.max();
        let lambda = svd
            .solve(
                &DMatrix::from_column_slice(6, 1, wrench.as_slice()),
                eps * smax,
            )
            .map_err(|_| ConstrainedError::SingularTaskMatrix {
                condition_number: f64::INFINITY,
            })?;
        let residual = (&c * &lambda - DMatrix::from_column_slice(6, 1, wrench.as_slice())).norm();
        if residual > eps * wrench.norm().max(1.0) {
            return Err(ConstrainedError::UnrealisableWrench { residual });
        }
        Ok(DVector::from_column_slice(lambda.as_slice()))
    }

    /// The multipliers λ that exert the wrench `wrench` given in task coordinates
    /// (`(f_t, f_n, f_b, τ_t, τ_n, τ_b)` for the task frame `task` attached to `frame`) at
    /// `(t, q)`: [`Self::multipliers_for_wrench`] of `R6 wrench`, the inverse of
    /// [`Self::contact_wrench_in_task`].
    ///
    /// # Errors
    /// As [`Self::multipliers_for_wrench`].
    pub fn multipliers_for_task_wrench(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        frame: FrameId,
        wrench: &Vector6<f64>,
        task: &TaskFrame,
    ) -> Result<DVector<f64>, ConstrainedError> {
        let slot = self.stack.frame_slot(frame)?;
        self.evaluate_positions(data, t, q)?;
        let rotation = data
            .constraints
            .frame_placement(slot)?
            .rotation
            .to_rotation_matrix();
        let world = task.to_world(&task.world_rotation(&rotation), wrench);
        self.multipliers_for_wrench(data, t, q, frame, &world)
    }

    /// The world-aligned contact wrench `C_f λ` on `frame` at `(t, q)`.
    ///
    /// # Errors
    /// As [`Self::multipliers_for_wrench`] (frame without constraints) and wrong λ length.
    pub fn contact_wrench(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        frame: FrameId,
        lambda: &[f64],
    ) -> Result<Vector6<f64>, ConstrainedError> {
        let slot = self.stack.frame_slot(frame)?;
        self.evaluate_positions(data, t, q)?;
        data.constraints.wrench_on_frame(slot, lambda)
    }

    /// The contact wrench `C_f λ` on `frame` in task coordinates `R6ᵀ C_f λ`
    /// (`(f_t, f_n, f_b, τ_t, τ_n, τ_b)` for the task frame `task` attached to `frame`).
    ///
    /// # Errors
    /// As [`Self::contact_wrench`].
    pub fn contact_wrench_in_task(
        &self,
        data: &mut DescriptorData,
        t: f64,
        q: &[f64],
        frame: FrameId,
        lambda: &[f64],
        task: &TaskFrame,
    ) -> Result<Vector6<f64>, ConstrainedError> {
        let w = self.contact_wrench(data, t, q, frame, lambda)?;
        let slot = self.stack.frame_slot(frame)?;
        let rotation = data
            .constraints
            .frame_placement(slot)?
            .rotation
            .to_rotation_matrix();
        Ok(task.to_task(&task.world_rotation(&rotation), &w))
    }

    /// Forward dynamics at a state under `input`: `(v̇, λ)` from
    /// `[M −Gᵀ; G 0] [v̇; λ] = [τ − h; γ]`.
    ///
    /// # Errors
    /// [`ConstrainedError::DependentRows`] naming the dependent rows if G is rank-deficient
    /// (relative pivot tolerance [`crate::DEFAULT_RANK_TOLERANCE`], checked before the solve) or
    /// the saddle-point matrix is singular; input and constraint errors.
    pub fn forward_dynamics<U: TorqueInput>(
        &self,
        data: &mut DescriptorData,
        input: &mut U,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(DVector<f64>, DVector<f64>), ConstrainedError> {
        let (n, m) = (self.model.nv(), self.stack.dim());
        self.evaluate_constraints(data, t, q, v)?;
        self.stack
            .check_rank(&data.constraints, crate::DEFAULT_RANK_TOLERANCE)?;
        let mut rhs = DVector::zeros(n + m);
        input.torque(t, q, v, data.tau.as_mut_slice())?;
        let mut h = DVector::zeros(n);
        self.bias_forces(&mut data.rbd, q, v, h.as_mut_slice())?;
        rhs.rows_mut(0, n).copy_from(&(&data.tau - h));
        rhs.rows_mut(n, m).copy_from(data.constraints.gamma());
        let mut k = DMatrix::zeros(n + m, n + m);
        k.view_mut((0, 0), (n, n))
            .copy_from(crba(&self.model, &mut data.rbd, q)?);
        let g = data.constraints.jacobian();
        k.view_mut((0, n), (n, m)).copy_from(&(-g.transpose()));
        k.view_mut((n, 0), (m, n)).copy_from(g);
        let x = k
            .lu()
            .solve(&rhs)
            .ok_or_else(|| ConstrainedError::DependentRows {
                rows: self.stack.row_names().to_vec(),
                rank: 0,
            })?;
        Ok((x.rows(0, n).into_owned(), x.rows(n, m).into_owned()))
    }
}

/// A [`DescriptorModel`] with its own [`DescriptorData`] and torque input: the
/// [`MechanicalSystem`] an integrator runs (one per thread).
#[derive(Clone)]
pub struct DescriptorSystem<U> {
    descriptor: DescriptorModel,
    data: DescriptorData,
    input: U,
    /// The point `(t, q)` at which `data.constraints` holds Φ, Φ_t and G from a full
    /// evaluation, if it does: `constraint_jacobian` and `constraint_time_derivative` at the
    /// same point (a projection's residual evaluation calls both) reuse it.
    positions_at: PositionsAt,
}

/// The point of the last full constraint evaluation at rest (see [`DescriptorSystem`]).
#[derive(Debug, Clone)]
struct PositionsAt {
    valid: bool,
    t: f64,
    q: Vec<f64>,
}

impl PositionsAt {
    fn new(nq: usize) -> Self {
        Self {
            valid: false,
            t: 0.0,
            q: vec![0.0; nq],
        }
    }

    /// Whether the data hold the evaluation at `(t, q)` (bitwise equal).
    fn holds(&self, t: f64, q: &[f64]) -> bool {
        self.valid
            && self.t.to_bits() == t.to_bits()
            && self
                .q
                .iter()
                .zip(q)
                .all(|(a, b)| a.to_bits() == b.to_bits())
    }

    fn set(&mut self, t: f64, q: &[f64]) {
        self.valid = true;
        self.t = t;
        self.q.copy_from_slice(q);
    }
}

impl<U> std::fmt::Debug for DescriptorSystem<U> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DescriptorSystem")
            .field("descriptor", &self.descriptor)
            .finish_non_exhaustive()
    }
}

impl<U: TorqueInput> DescriptorSystem<U> {
    /// The description.
    pub fn descriptor(&self) -> &DescriptorModel {
        &self.descriptor
    }
    /// The buffers of the last callback.
    pub fn data(&self) -> &DescriptorData {
        &self.data
    }
    /// The buffers, to call the [`DescriptorModel`] methods with.
    pub fn data_mut(&mut self) -> &mut DescriptorData {
        self.positions_at.valid = false;
        &mut self.data
    }
    /// The torque input.
    pub fn input(&self) -> &U {
        &self.input
    }
    /// The torque input.
    pub fn input_mut(&mut self) -> &mut U {
        &mut self.input
    }
    /// The description, the buffers and the input at once (to call the [`DescriptorModel`]
    /// methods on this system's data).
    pub fn parts_mut(&mut self) -> (&DescriptorModel, &mut DescriptorData, &mut U) {
        self.positions_at.valid = false;
        (&self.descriptor, &mut self.data, &mut self.input)
    }
    /// The torque input, consuming the system.
    pub fn into_input(self) -> U {
        self.input
    }
    /// [`DescriptorModel::forward_dynamics`] under this system's input and data.
    ///
    /// # Errors
    /// As [`DescriptorModel::forward_dynamics`].
    pub fn forward_dynamics(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(DVector<f64>, DVector<f64>), ConstrainedError> {
        self.positions_at.valid = false;
        self.descriptor
            .forward_dynamics(&mut self.data, &mut self.input, t, q, v)
    }

    /// [`DescriptorModel::evaluate_constraints`] into this system's data.
    ///
    /// # Errors
    /// As [`ConstraintStack::evaluate`].
    pub fn evaluate_constraints(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<&ConstraintData, ConstrainedError> {
        self.positions_at.valid = false;
        self.descriptor
            .evaluate_constraints(&mut self.data, t, q, v)
    }

    /// Φ, Φ_t and G at `(t, q)`, evaluated unless the data hold them already.
    fn positions(&mut self, t: f64, q: &[f64]) -> Result<&ConstraintData, EvalError> {
        if !self.positions_at.holds(t, q) {
            self.positions_at.valid = false;
            self.descriptor
                .evaluate_positions(&mut self.data, t, q)
                .map_err(eval_err)?;
            self.positions_at.set(t, q);
        }
        Ok(&self.data.constraints)
    }

    /// Writes Φ at `(t, q)` into `phi` from the residual evaluation `evaluate` (Φ and Φ_t only,
    /// so the position cache stays valid at `(t, q)`; at another point G goes stale).
    fn residual(
        &mut self,
        (t, q): (f64, &[f64]),
        phi: &mut [f64],
        evaluate: impl for<'d> FnOnce(
            &ConstraintStack,
            &Model,
            &mut Data,
            &'d mut ConstraintData,
        ) -> Result<&'d DVector<f64>, ConstrainedError>,
    ) -> EvalResult {
        if !self.positions_at.holds(t, q) {
            self.positions_at.valid = false;
        }
        let DescriptorData {
            rbd, constraints, ..
        } = &mut self.data;
        let d = &self.descriptor;
        let residual = evaluate(&d.stack, &d.model, rbd, constraints).map_err(eval_err)?;
        phi.copy_from_slice(residual.as_slice());
        Ok(())
    }
}

impl<U: TorqueInput> MechanicalSystem for DescriptorSystem<U> {
    fn n(&self) -> usize {
        self.descriptor.model.nv()
    }

    fn m(&self) -> usize {
        self.descriptor.stack.dim()
    }

    fn mass_matrix(&mut self, _t: f64, q: &[f64], mass: MatMut<'_, f64>) -> EvalResult {
        let m =
            crba(&self.descriptor.model, &mut self.data.rbd, q).map_err(|e| eval_err(e.into()))?;
        copy_into(m, mass);
        Ok(())
    }

    fn forces(&mut self, t: f64, q: &[f64], v: &[f64], f: &mut [f64]) -> EvalResult {
        let tau = &mut self.data.tau;
        self.input
            .torque(t, q, v, tau.as_mut_slice())
            .map_err(eval_err)?;
        for (fi, ti) in f.iter_mut().zip(tau.iter()) {
            *fi = *ti;
        }
        let (model, data) = (&self.descriptor.model, &mut self.data.rbd);
        let h = if self.descriptor.options.velocity_terms {
            nonlinear_effects(model, data, q, v)
        } else {
            gravity_torques(model, data, q)
        }
        .map_err(|e| eval_err(e.into()))?;
        for (fi, hi) in f.iter_mut().zip(h.iter()) {
            *fi -= *hi;
        }
        Ok(())
    }

    fn constraint(&mut self, t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        self.residual((t, q), phi, |s, model, rbd, c| {
            s.evaluate_residual(model, rbd, c, t, q)
        })
    }

    fn constraint_residuals(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        phi: &mut [f64],
        velocity: &mut [f64],
    ) -> Result<bool, EvalError> {
        self.residual((t, q), phi, |s, model, rbd, c| {
            s.evaluate_velocity_residual(model, rbd, c, t, q, v, velocity)
        })?;
        Ok(true)
    }

    fn constraint_jacobian(&mut self, t: f64, q: &[f64], g: MatMut<'_, f64>) -> EvalResult {
        copy_into(self.positions(t, q)?.jacobian(), g);
        Ok(())
    }

    fn constraint_time_derivative(&mut self, t: f64, q: &[f64], phi_t: &mut [f64]) -> EvalResult {
        phi_t.copy_from_slice(self.positions(t, q)?.time_derivative().as_slice());
        Ok(())
    }

    fn gamma(&mut self, t: f64, q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        self.positions_at.valid = false;
        let c = self
            .descriptor
            .evaluate_constraints(&mut self.data, t, q, v)
            .map_err(eval_err)?;
        gamma.copy_from_slice(c.gamma().as_slice());
        // A full evaluation: Φ, Φ_t and G at (t, q) do not depend on v.
        self.positions_at.set(t, q);
        Ok(())
    }

    fn has_derivatives(&self) -> bool {
        self.input.has_derivatives() && self.descriptor.stack.has_derivatives()
    }

    fn forces_jacobians(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        df_dq: MatMut<'_, f64>,
        df_dv: MatMut<'_, f64>,
    ) -> EvalResult {
        self.forces_derivatives(t, q, v, df_dq, df_dv)
            .map_err(eval_err)
    }

    fn mass_matrix_product_derivative(
        &mut self,
        _t: f64,
        q: &[f64],
        w: &[f64],
        out: MatMut<'_, f64>,
    ) -> EvalResult {
        self.mass_product_derivative(q, w, out).map_err(eval_err)
    }

    fn constraint_jacobian_product_derivative(
        &mut self,
        t: f64,
        q: &[f64],
        w: &[f64],
        out: MatMut<'_, f64>,
    ) -> EvalResult {
        self.product_derivative(
            (t, q, w),
            ConstraintStack::jacobian_product_derivative,
            ConstraintData::jacobian_product_dq,
            out,
        )
    }

    fn constraint_jacobian_transpose_product_derivative(
        &mut self,
        t: f64,
        q: &[f64],
        mu: &[f64],
        out: MatMut<'_, f64>,
    ) -> EvalResult {
        self.product_derivative(
            (t, q, mu),
            ConstraintStack::jacobian_transpose_product_derivative,
            ConstraintData::jacobian_transpose_product_dq,
            out,
        )
    }

    fn gamma_jacobians(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        dgamma_dq: MatMut<'_, f64>,
        dgamma_dv: MatMut<'_, f64>,
    ) -> EvalResult {
        let c = self.constraint_derivatives(t, q, Some(v))?;
        copy_into(c.gamma_dq(), dgamma_dq);
        copy_into(c.gamma_dv(), dgamma_dv);
        Ok(())
    }

    fn constraint_time_derivative_jacobian(
        &mut self,
        t: f64,
        q: &[f64],
        out: MatMut<'_, f64>,
    ) -> EvalResult {
        copy_into(
            self.constraint_derivatives(t, q, None)?
                .time_derivative_dq(),
            out,
        );
        Ok(())
    }
}

/// Copies `src` into `dst` (same shape).
fn copy_into(src: &DMatrix<f64>, mut dst: MatMut<'_, f64>) {
    for j in 0..src.ncols() {
        for i in 0..src.nrows() {
            dst[(i, j)] = src[(i, j)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{generic_state, peg_stack, puma};
    use tether_rbd::{forward_kinematics, frame_placement};

    fn peg_model(options: DescriptorOptions) -> (DescriptorModel, FrameId, [f64; 6]) {
        let model = puma();
        let tool = model.frame_id("tool").unwrap();
        let (q0, stack) = peg_stack(&model);
        (
            DescriptorModel::new(model, stack, options).unwrap(),
            tool,
            q0,
        )
    }

    #[test]
    fn inverse_then_forward_dynamics_round_trip() {
        for velocity_terms in [true, false] {
            let options = DescriptorOptions {
                velocity_terms,
                ..Default::default()
            };
            let (dm, _, _) = peg_model(options);
            let mut data = dm.data();
            let (q, v, a0) = generic_state();
            let c = dm.evaluate_constraints(&mut data, 0.0, &q, &v).unwrap();
            // Project a0 onto G a = γ.
            let g = c.jacobian().clone();
            let gamma = c.gamma().clone();
            let a0 = DVector::from_column_slice(&a0);
            let corr = g.transpose()
                * (&g * g.transpose())
                    .lu()
                    .solve(&(&gamma - &g * &a0))
                    .unwrap();
            let a = a0 + corr;
            let lambda = DVector::from_column_slice(&[0.3, -0.7, 1.1, 0.4]);
            let tau = dm
                .inverse_dynamics(&mut data, 0.0, &q, &v, a.as_slice(), lambda.as_slice())
                .unwrap();
            let mut system = dm.system(HeldTorque::new(tau));
            let (a2, l2) = system.forward_dynamics(0.0, &q, &v).unwrap();
            assert!((a2 - &a).amax() < 1e-9, "velocity_terms {velocity_terms}");
            assert!((l2 - &lambda).amax() < 1e-9);
        }
    }

    #[test]
    fn constraint_callbacks_reuse_only_the_point_they_evaluated() {
        let (dm, _, _) = peg_model(DescriptorOptions::default());
        let (q1, v, _) = generic_state();
        let q2: Vec<f64> = q1.iter().map(|x| x + 0.05).collect();
        let mut system = dm.system(HeldTorque::new(DVector::zeros(6)));
        let fresh = |q: &[f64]| {
            let mut data = dm.data();
            dm.evaluate_constraints(&mut data, 0.0, q, &v)
                .unwrap()
                .jacobian()
                .clone()
        };
        let mut g = faer::Mat::<f64>::zeros(4, 6);
        let as_dmatrix = |g: &faer::Mat<f64>| DMatrix::from_fn(4, 6, |i, j| g[(i, j)]);
        let mut phi = [0.0; 4];
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        system.constraint(0.0, &q2, &mut phi).unwrap();
        system.constraint_jacobian(0.0, &q2, g.as_mut()).unwrap();
        assert_eq!(as_dmatrix(&g), fresh(&q2));
        // Φ with G v + Φ_t in one evaluation, at another point and at the cached one.
        let mut velocity = [0.0; 4];
        for q in [q1.as_slice(), q2.as_slice()] {
            assert!(system
                .constraint_residuals(0.0, q, &v, &mut phi, &mut velocity)
                .unwrap());
            let mut data = dm.data();
            let c = dm.evaluate_constraints(&mut data, 0.0, q, &v).unwrap();
            assert_eq!(phi.as_slice(), c.residual().as_slice());
            let gv = c.jacobian() * DVector::from_column_slice(&v) + c.time_derivative();
            for (got, want) in velocity.iter().zip(gv.iter()) {
                assert!(
                    (got - want).abs() <= 1e-14 * (1.0 + want.abs()),
                    "{got} vs {want}"
                );
            }
            system.constraint_jacobian(0.0, &q2, g.as_mut()).unwrap();
            assert_eq!(as_dmatrix(&g), fresh(&q2));
        }
        system.gamma(0.0, &q1, &v, &mut phi).unwrap();
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        assert_eq!(as_dmatrix(&g), fresh(&q1));
        // The derivative hooks evaluate the stack too.
        let (mut a, mut b) = (faer::Mat::<f64>::zeros(4, 6), faer::Mat::<f64>::zeros(4, 6));
        let mut nn = faer::Mat::<f64>::zeros(6, 6);
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        system
            .constraint_jacobian_product_derivative(0.0, &q2, &v, a.as_mut())
            .unwrap();
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        assert_eq!(as_dmatrix(&g), fresh(&q1));
        system
            .constraint_jacobian_transpose_product_derivative(0.0, &q2, &phi, nn.as_mut())
            .unwrap();
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        assert_eq!(as_dmatrix(&g), fresh(&q1));
        system
            .gamma_jacobians(0.0, &q2, &v, a.as_mut(), b.as_mut())
            .unwrap();
        system.constraint_jacobian(0.0, &q1, g.as_mut()).unwrap();
        assert_eq!(as_dmatrix(&g), fresh(&q1));
        system.constraint_jacobian(0.5, &q1, g.as_mut()).unwrap();
        system.constraint(0.0, &q2, &mut phi).unwrap();
        let mut expected = [0.0; 4];
        dm.system(HeldTorque::new(DVector::zeros(6)))
            .constraint(0.0, &q2, &mut expected)
            .unwrap();
        assert_eq!(phi, expected);
    }

    #[test]
    fn mechanical_system_callbacks_agree_with_rbd() {
        let (dm, _, _) = peg_model(DescriptorOptions::default());
        let (q, v, _) = generic_state();
        let tau = DVector::from_column_slice(&[1.0, -2.0, 3.0, 0.5, -0.25, 0.1]);
        let mut system = dm.system(HeldTorque::new(tau.clone()));
        let mut f = [0.0; 6];
        system.forces(0.0, &q, &v, &mut f).unwrap();
        let mut data = Data::new(dm.model());
        let h = nonlinear_effects(dm.model(), &mut data, &q, &v)
            .unwrap()
            .clone();
        assert!((DVector::from_column_slice(&f) - (&tau - &h)).amax() < 1e-12);
        let mut mass = faer::Mat::<f64>::zeros(6, 6);
        system.mass_matrix(0.0, &q, mass.as_mut()).unwrap();
        let m = crba(dm.model(), &mut data, &q).unwrap();
        for i in 0..6 {
            for j in 0..6 {
                assert_eq!(mass[(i, j)], m[(i, j)]);
            }
        }
        // Dropping the velocity terms leaves τ − g.
        let (dm0, _, _) = peg_model(DescriptorOptions {
            velocity_terms: false,
            ..Default::default()
        });
        let mut system0 = dm0.system(HeldTorque::new(tau.clone()));
        system0.forces(0.0, &q, &v, &mut f).unwrap();
        let g = gravity_torques(dm0.model(), &mut data, &q).unwrap();
        assert!((DVector::from_column_slice(&f) - (&tau - g)).amax() < 1e-12);
        assert_eq!((system.n(), system.m()), (6, 4));
    }

    #[test]
    fn initial_state_checks_name_the_row() {
        let (dm, _, q0) = peg_model(DescriptorOptions::default());
        let mut data = dm.data();
        dm.check_state(&mut data, 0.0, &q0, &[0.0; 6], 1e-12, 1e-10)
            .unwrap();
        // A joint-1 velocity swings the tool across the hole axis.
        let v = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
        let r = dm.check_state(&mut data, 0.0, &q0, &v, 1e-12, 1e-10);
        match r {
            Err(ConstrainedError::OffManifold { row, .. }) => {
                assert!(row.ends_with("(velocity)"), "{row}")
            }
            other => panic!("expected OffManifold, got {other:?}"),
        }
        let mut q = q0;
        q[4] += 1e-3;
        assert!(matches!(
            dm.check_state(&mut data, 0.0, &q, &[0.0; 6], 1e-12, 1e-10),
            Err(ConstrainedError::OffManifold { .. })
        ));
    }

    #[test]
    fn peg_wrench_is_realised_by_the_multipliers() {
        let (dm, tool, q) = peg_model(DescriptorOptions::default());
        let mut dd = dm.data();
        let mut data = Data::new(dm.model());
        forward_kinematics(dm.model(), &mut data, &q, None, None).unwrap();
        let tf = TaskFrame::peg_in_hole();
        let rt = tf.world_rotation(
            &frame_placement(dm.model(), &data, tool)
                .rotation
                .to_rotation_matrix(),
        );
        let wrench_in_task = Vector6::new(0.0, 0.1, 0.2, 0.0, 0.01, 0.01);
        let w = tf.to_world(&rt, &wrench_in_task);
        let lambda = dm
            .multipliers_for_wrench(&mut dd, 0.0, &q, tool, &w)
            .unwrap();
        let back = dm
            .contact_wrench(&mut dd, 0.0, &q, tool, lambda.as_slice())
            .unwrap();
        assert!((back - w).amax() < 1e-14);
        let in_task = dm
            .contact_wrench_in_task(&mut dd, 0.0, &q, tool, lambda.as_slice(), &tf)
            .unwrap();
        assert!((in_task - wrench_in_task).amax() < 1e-14);
        // A force along the hole axis is not a constraint force.
        let axial = tf.to_world(&rt, &Vector6::new(0.5, 0.0, 0.0, 0.0, 0.0, 0.0));
        assert!(matches!(
            dm.multipliers_for_wrench(&mut dd, 0.0, &q, tool, &axial),
            Err(ConstrainedError::UnrealisableWrench { .. })
        ));
    }

    #[test]
    fn foreign_and_unconstrained_frames_are_typed_errors() {
        let (dm, _, q) = peg_model(DescriptorOptions::default());
        let mut dd = dm.data();
        let w = Vector6::zeros();
        let foreign = FrameId(dm.model().frames().len() + 3);
        assert!(matches!(
            dm.multipliers_for_wrench(&mut dd, 0.0, &q, foreign, &w),
            Err(ConstrainedError::UnknownFrame { .. })
        ));
        assert!(matches!(
            dm.contact_wrench(&mut dd, 0.0, &q, foreign, &[0.0; 4]),
            Err(ConstrainedError::UnknownFrame { .. })
        ));
        let base = FrameId(0);
        assert!(matches!(
            dm.contact_wrench(&mut dd, 0.0, &q, base, &[0.0; 4]),
            Err(ConstrainedError::UnconstrainedFrame { frame: 0 })
        ));
    }
}
