//! The reduced task-frame model of Tahboub & Müller (Tahboub et al. 1991, eqs. (5)–(7),
//! (19)–(24); docs/theory/tahboub1991.md).
//!
//! For a 6-joint robot and a tool frame with Jacobian `J` (6 × 6, `LocalWorldAligned`: linear
//! velocity of the tool point, angular velocity, world axes) and classical bias `J̇q̇`:
//!
//! ```text
//! Mx = M J⁻¹,   Cx = h − Mx J̇q̇ + Mx a_frame                          (T5–T7, T22–T24)
//! A(q) = [ Mx·R6·S_free | −Jᵀ·R6·S_force ]   (column k per task axis k)  (T19–T20)
//! A Z + Cx = τ
//! ```
//!
//! with the [`TaskFrame`] rotation `R6 = blockdiag(R_t, R_t)`, `a_frame = [Ω_free × V_free; 0]`
//! (the moving-frame term: `v_t ω_b N` for machining, zero for the peg; it belongs with the
//! CLASSICAL bias, see docs/theory/tahboub1991.md), and the unknowns `Z` ordered by task axis
//! `(lin T, lin N, lin B, ang T, ang N, ang B)`: the acceleration `ż_k` on a motion axis, the
//! contact force/moment `w_k` on a force axis — for the peg `Z = (v̇_t, f_n, f_b, ω̇_t, τ_n, τ_b)`.
//! Then `Ẍ = R6 S_free ż + a_frame` and `q̈ = J⁻¹ (Ẍ − J̇q̇)`; the contact wrench on the tool is
//! `R6 S_force w` (force at the tool point, moment; world axes), entering as `+Jᵀ w` (T3).
//!
//! Model / data split: [`ReducedTaskModel`] is the shareable description, [`ReducedData`] every
//! buffer of an evaluation, [`ReducedSystem`] a description with its own data and torque input
//! (the `OdeSystem`).
//!
//! Forward: `Z = A⁻¹ (τ − Cx)` (faer LU with partial pivoting in preallocated storage).
//! Inverse: `τ = A Z_d + Cx`. As an [`OdeSystem`] in `y = (q, q̇)` with `τ` from a
//! [`TorqueInput`], any ODE integrator runs it; the natural constraints are not enforced, their
//! drift is what [`ReducedTaskModel::constrained_velocity`] reports. Its analytic Jacobian
//! (`crate::reduced_jacobian`, [`ReducedTaskModel::forward_dynamics_derivatives`], with the
//! input's derivatives through `∂q̈/∂τ`) exists for an input that provides its derivatives
//! ([`TorqueInput::has_derivatives`]).
//!
//! # Errors
//! [`ConstrainedError::SingularTaskMatrix`] when the 2-norm condition number of `J` or of `A`
//! exceeds [`ReducedOptions::max_condition_number`] (kinematic singularity, or a selection
//! that leaves A singular). Nothing is allocated per evaluation.

use std::sync::Arc;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{Mat, MatMut, Par};
use nalgebra::{DMatrix, Matrix6, Rotation3, Vector6};
use tether_dae::{EvalError, EvalResult, OdeSystem};
use tether_rbd::{crba, gravity_torques, nonlinear_effects, Data, FrameId, Model};

use crate::descriptor::TorqueInput;
use crate::frame_kinematics::frame_kinematics;
use crate::reduced_jacobian::{write_state_jacobian, ReducedDerivatives};
use crate::stack::check_len;
use crate::task_frame::AxisRole;
use crate::{ConstrainedError, TaskFrame};

/// Options of [`ReducedTaskModel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReducedOptions {
    /// Keep the Coriolis/centrifugal terms in h (default `true`).
    pub velocity_terms: bool,
    /// Largest accepted 2-norm condition number of J and of A (default 1e8).
    pub max_condition_number: f64,
}

impl Default for ReducedOptions {
    fn default() -> Self {
        Self {
            velocity_terms: true,
            max_condition_number: 1e8,
        }
    }
}

/// Task-space terms at one state, from [`ReducedTaskModel::evaluate`].
#[derive(Debug, Clone, PartialEq)]
pub struct TaskTerms {
    /// Tool Jacobian J (LocalWorldAligned).
    pub jacobian: Matrix6<f64>,
    /// Classical bias J̇q̇.
    pub bias: Vector6<f64>,
    /// Mx = M J⁻¹.
    pub task_inertia: Matrix6<f64>,
    /// Cx = h − Mx J̇q̇ + Mx a_frame.
    pub task_bias: Vector6<f64>,
    /// A(q).
    pub task_matrix: Matrix6<f64>,
    /// R_t (columns T, N, B in world coordinates).
    pub world_from_task: Rotation3<f64>,
    /// Tool twist [V; Ω] = J q̇ (world-aligned).
    pub twist: Vector6<f64>,
    /// a_frame = [Ω_free × V_free; 0].
    pub frame_acceleration: Vector6<f64>,
}

/// The reduced task-frame model of a 6-joint robot holding a tool in rigid contact: the
/// immutable description (robot behind `Arc`, tool, task frame, options); `Clone` is cheap.
#[derive(Clone)]
pub struct ReducedTaskModel {
    model: Arc<Model>,
    tool: FrameId,
    task: TaskFrame,
    options: ReducedOptions,
}

impl std::fmt::Debug for ReducedTaskModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReducedTaskModel")
            .field("model", &self.model.name())
            .field("tool", &self.tool)
            .field("task", &self.task)
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

/// Every buffer of an evaluation of a [`ReducedTaskModel`].
pub struct ReducedData {
    pub(crate) rbd: Data,
    pub(crate) terms: TaskTerms,
    jac_buf: nalgebra::DMatrix<f64>,
    zero_a: Vec<f64>,
    tau: Vec<f64>,
    lu: Mat<f64>,
    rhs: Mat<f64>,
    perm: [usize; 6],
    perm_inv: [usize; 6],
    mem: MemBuffer,
    solution: Vector6<f64>,
}

impl std::fmt::Debug for ReducedData {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReducedData")
            .field("terms", &self.terms)
            .field("solution", &self.solution)
            .finish_non_exhaustive()
    }
}

impl ReducedData {
    /// Zeroed buffers for `reduced`.
    pub fn new(reduced: &ReducedTaskModel) -> Self {
        let scratch = factor::lu_in_place_scratch::<usize, f64>(6, 6, Par::Seq, Default::default())
            .or(solve::solve_in_place_scratch::<usize, f64>(6, 1, Par::Seq));
        Self {
            rbd: Data::new(&reduced.model),
            terms: TaskTerms {
                jacobian: Matrix6::zeros(),
                bias: Vector6::zeros(),
                task_inertia: Matrix6::zeros(),
                task_bias: Vector6::zeros(),
                task_matrix: Matrix6::zeros(),
                world_from_task: Rotation3::identity(),
                twist: Vector6::zeros(),
                frame_acceleration: Vector6::zeros(),
            },
            jac_buf: nalgebra::DMatrix::zeros(6, 6),
            zero_a: vec![0.0; 6],
            tau: vec![0.0; 6],
            lu: Mat::zeros(6, 6),
            rhs: Mat::zeros(6, 1),
            perm: [0; 6],
            perm_inv: [0; 6],
            mem: MemBuffer::new(scratch),
            solution: Vector6::zeros(),
        }
    }

    /// The terms of the evaluation this data holds.
    pub fn terms(&self) -> &TaskTerms {
        &self.terms
    }
    /// `Z` of the forward solve this data holds.
    pub fn last_solution(&self) -> &Vector6<f64> {
        &self.solution
    }
}

/// 2-norm condition number of a 6 × 6 matrix (∞ if singular or not finite).
fn condition_number(m: &Matrix6<f64>) -> f64 {
    if !m.iter().all(|x| x.is_finite()) {
        return f64::INFINITY;
    }
    let s = m.singular_values();
    let (max, min) = (s.max(), s.min());
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

impl ReducedTaskModel {
    /// The reduced model of `model` with tool frame `tool_frame` and task frame `task`.
    ///
    /// # Errors
    /// [`ConstrainedError::DimensionMismatch`] unless `nq = nv = 6`; `Rbd(UnknownName)` for an
    /// unknown frame; [`ConstrainedError::InvalidConstraint`] for a bad condition limit.
    pub fn new(
        model: impl Into<Arc<Model>>,
        tool_frame: &str,
        task: TaskFrame,
        options: ReducedOptions,
    ) -> Result<Self, ConstrainedError> {
        let model = model.into();
        check_len("nv (reduced model needs 6 joints)", 6, model.nv())?;
        check_len("nq (reduced model needs 6 joints)", 6, model.nq())?;
        if options.max_condition_number.is_nan() || options.max_condition_number <= 1.0 {
            return Err(ConstrainedError::InvalidConstraint {
                name: "ReducedOptions::max_condition_number".to_string(),
                reason: format!("{} must exceed 1", options.max_condition_number),
            });
        }
        let tool = model.frame_id(tool_frame)?;
        Ok(Self {
            model,
            tool,
            task,
            options,
        })
    }

    /// The robot model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }
    /// The task frame.
    pub fn task_frame(&self) -> &TaskFrame {
        &self.task
    }
    /// The tool frame.
    pub fn tool(&self) -> FrameId {
        self.tool
    }
    /// The options.
    pub fn options(&self) -> &ReducedOptions {
        &self.options
    }
    /// A [`ReducedData`] for this model.
    pub fn data(&self) -> ReducedData {
        ReducedData::new(self)
    }
    /// This description with its own data and the torque input `input`, as an [`OdeSystem`]
    /// in `y = (q, q̇)`.
    pub fn system<U: TorqueInput>(&self, input: U) -> ReducedSystem<U> {
        ReducedSystem {
            reduced: self.clone(),
            data: self.data(),
            derivatives: ReducedDerivatives::new(self),
            dtau: (DMatrix::zeros(6, 6), DMatrix::zeros(6, 6)),
            input,
        }
    }

    /// Computes J, J̇q̇, Mx, Cx, R_t and A at `(q, v)`.
    ///
    /// # Errors
    /// Wrong lengths; [`ConstrainedError::SingularTaskMatrix`] for an ill-conditioned J or A.
    pub fn evaluate<'d>(
        &self,
        data: &'d mut ReducedData,
        q: &[f64],
        v: &[f64],
    ) -> Result<&'d TaskTerms, ConstrainedError> {
        check_len("q", 6, q.len())?;
        check_len("v", 6, v.len())?;
        let (model, rbd) = (&self.model, &mut data.rbd);
        let (placement, bias) = frame_kinematics(
            model,
            rbd,
            self.tool,
            (q, v),
            &data.zero_a,
            &mut data.jac_buf,
        )?;
        let t = &mut data.terms;
        t.jacobian.copy_from(&data.jac_buf);
        t.bias = bias;
        let cond_j = condition_number(&t.jacobian);
        if cond_j > self.options.max_condition_number {
            return Err(ConstrainedError::SingularTaskMatrix {
                condition_number: cond_j,
            });
        }
        let mut mass = Matrix6::zeros();
        mass.copy_from(crba(&self.model, &mut data.rbd, q)?);
        let h = if self.options.velocity_terms {
            nonlinear_effects(&self.model, &mut data.rbd, q, v)?
        } else {
            gravity_torques(&self.model, &mut data.rbd, q)?
        };
        let h = Vector6::from_column_slice(h.as_slice());
        // Mx = M J⁻¹  ⇔  Jᵀ Mxᵀ = M (M symmetric).
        let lu_j = t.jacobian.transpose().lu();
        let mx_t = lu_j
            .solve(&mass)
            .ok_or(ConstrainedError::SingularTaskMatrix {
                condition_number: f64::INFINITY,
            })?;
        t.task_inertia = mx_t.transpose();
        let qv = nalgebra::Vector6::from_column_slice(v);
        t.twist = t.jacobian * qv;
        t.world_from_task = self
            .task
            .world_rotation(&placement.rotation.to_rotation_matrix());
        t.frame_acceleration = self.task.frame_acceleration(&t.world_from_task, &t.twist);
        t.task_bias = h - t.task_inertia * t.bias + t.task_inertia * t.frame_acceleration;
        for k in 0..6 {
            let axis = self.task.world_axis(&t.world_from_task, k);
            let col = match self.task.roles()[k] {
                AxisRole::Motion => t.task_inertia * axis,
                AxisRole::Force => -(t.jacobian.transpose() * axis),
            };
            t.task_matrix.set_column(k, &col);
        }
        let cond_a = condition_number(&t.task_matrix);
        if cond_a > self.options.max_condition_number {
            return Err(ConstrainedError::SingularTaskMatrix {
                condition_number: cond_a,
            });
        }
        Ok(&data.terms)
    }

    /// Inverse dynamics: `τ = A Z_d + Cx` at `(q, v)`.
    ///
    /// # Errors
    /// As [`Self::evaluate`].
    pub fn inverse_dynamics(
        &self,
        data: &mut ReducedData,
        q: &[f64],
        v: &[f64],
        z_desired: &Vector6<f64>,
    ) -> Result<Vector6<f64>, ConstrainedError> {
        let t = self.evaluate(data, q, v)?;
        Ok(t.task_matrix * z_desired + t.task_bias)
    }

    /// Forward dynamics: `Z = A⁻¹ (τ − Cx)` and `q̈ = J⁻¹ (R6 S_free ż + a_frame − J̇q̇)`,
    /// written into `qdd` (6); returns Z.
    ///
    /// # Errors
    /// As [`Self::evaluate`]; wrong length of `tau` or `qdd`.
    pub fn forward_dynamics(
        &self,
        data: &mut ReducedData,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        qdd: &mut [f64],
    ) -> Result<Vector6<f64>, ConstrainedError> {
        check_len("tau", 6, tau.len())?;
        check_len("qdd", 6, qdd.len())?;
        self.evaluate(data, q, v)?;
        let t = &data.terms;
        for j in 0..6 {
            for i in 0..6 {
                data.lu[(i, j)] = t.task_matrix[(i, j)];
            }
            data.rhs[(j, 0)] = tau[j] - t.task_bias[j];
        }
        let stack = MemStack::new(&mut data.mem);
        let (_, perm) = factor::lu_in_place(
            data.lu.as_mut(),
            &mut data.perm,
            &mut data.perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        solve::solve_in_place(
            data.lu.as_ref(),
            data.lu.as_ref(),
            perm,
            data.rhs.as_mut(),
            Par::Seq,
            stack,
        );
        let z = Vector6::from_fn(|i, _| data.rhs[(i, 0)]);
        if !z.iter().all(|x| x.is_finite()) {
            return Err(ConstrainedError::NonFinite {
                what: "task unknowns Z",
            });
        }
        let mut xdd = t.frame_acceleration;
        for k in 0..6 {
            if self.task.roles()[k] == AxisRole::Motion {
                xdd += self.task.world_axis(&t.world_from_task, k) * z[k];
            }
        }
        let acc =
            t.jacobian
                .lu()
                .solve(&(xdd - t.bias))
                .ok_or(ConstrainedError::SingularTaskMatrix {
                    condition_number: f64::INFINITY,
                })?;
        qdd.copy_from_slice(acc.as_slice());
        data.solution = z;
        Ok(z)
    }

    /// The tool twist in task coordinates of the evaluation in `data`, `R6ᵀ [V; Ω]`.
    pub fn task_twist(&self, data: &ReducedData) -> Vector6<f64> {
        self.task
            .to_task(&data.terms.world_from_task, &data.terms.twist)
    }

    /// The largest task-frame velocity along a force axis of the evaluation in `data` (the
    /// drift of the natural constraints; zero on the desired motion).
    pub fn constrained_velocity(&self, data: &ReducedData) -> f64 {
        let tw = self.task_twist(data);
        (0..6)
            .filter(|&k| self.task.roles()[k] == AxisRole::Force)
            .map(|k| tw[k].abs())
            .fold(0.0, f64::max)
    }
}

/// A [`ReducedTaskModel`] with its own [`ReducedData`] and torque input: the [`OdeSystem`] in
/// `y = (q, q̇)` an integrator runs (one per thread).
///
/// Its analytic Jacobian `∂ẏ/∂y = [[0, I], [∂q̈/∂q + ∂q̈/∂τ ∂τ/∂q, ∂q̈/∂q̇ + ∂q̈/∂τ ∂τ/∂q̇]]`
/// ([`ReducedTaskModel::forward_dynamics_derivatives`] and the input's
/// [`TorqueInput::torque_jacobians`]) exists when the input provides its derivatives
/// ([`TorqueInput::has_derivatives`]: a state-independent input such as
/// [`crate::DesiredTrajectory`] or [`crate::HeldTorque`] does); otherwise integrators form the
/// Jacobian by finite differences.
pub struct ReducedSystem<U> {
    reduced: ReducedTaskModel,
    data: ReducedData,
    derivatives: ReducedDerivatives,
    /// `∂τ/∂q`, `∂τ/∂q̇` of the input.
    dtau: (DMatrix<f64>, DMatrix<f64>),
    input: U,
}

impl<U> std::fmt::Debug for ReducedSystem<U> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReducedSystem")
            .field("reduced", &self.reduced)
            .finish_non_exhaustive()
    }
}

impl<U: TorqueInput> ReducedSystem<U> {
    /// The description.
    pub fn reduced(&self) -> &ReducedTaskModel {
        &self.reduced
    }
    /// The buffers of the last evaluation.
    pub fn data(&self) -> &ReducedData {
        &self.data
    }
    /// The buffers, to call the [`ReducedTaskModel`] methods with.
    pub fn data_mut(&mut self) -> &mut ReducedData {
        &mut self.data
    }
    /// The torque input.
    pub fn input_mut(&mut self) -> &mut U {
        &mut self.input
    }

    /// The derivatives of the last [`OdeSystem::jacobian`] evaluation.
    pub fn derivatives(&self) -> &ReducedDerivatives {
        &self.derivatives
    }
}

impl<U: TorqueInput> OdeSystem for ReducedSystem<U> {
    fn dim(&self) -> usize {
        12
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        let (q, v) = y.split_at(6);
        let mut tau = std::mem::take(&mut self.data.tau);
        let r = self.input.torque(t, q, v, &mut tau);
        let out = r.and_then(|()| {
            let (dq, dv) = dy.split_at_mut(6);
            dq.copy_from_slice(v);
            self.reduced
                .forward_dynamics(&mut self.data, q, v, &tau, dv)
                .map(|_| ())
        });
        self.data.tau = tau;
        out.map_err(EvalError::from_source)
    }

    fn has_jacobian(&self) -> bool {
        self.input.has_derivatives()
    }

    fn jacobian(&mut self, t: f64, y: &[f64], jac: MatMut<'_, f64>) -> EvalResult {
        let (q, v) = y.split_at(6);
        let mut tau = std::mem::take(&mut self.data.tau);
        let (dtau_dq, dtau_dv) = &mut self.dtau;
        dtau_dq.fill(0.0);
        dtau_dv.fill(0.0);
        let r = self.input.torque(t, q, v, &mut tau).and_then(|()| {
            self.input.torque_jacobians(t, q, v, dtau_dq, dtau_dv)?;
            self.reduced.forward_dynamics_derivatives(
                &mut self.data,
                &mut self.derivatives,
                q,
                v,
                &tau,
            )
        });
        self.data.tau = tau;
        r.map_err(EvalError::from_source)?;
        write_state_jacobian(&self.derivatives, &self.dtau, jac);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{generic_state, puma};

    fn zero_input() -> impl TorqueInput {
        |_: f64, _: &[f64], _: &[f64], tau: &mut [f64]| -> Result<(), ConstrainedError> {
            tau.fill(0.0);
            Ok(())
        }
    }

    #[test]
    fn inverse_then_forward_dynamics_round_trip() {
        for task in [TaskFrame::peg_in_hole(), TaskFrame::helix_machining(0.5)] {
            let rm =
                ReducedTaskModel::new(puma(), "tool", task, ReducedOptions::default()).unwrap();
            let mut d = rm.data();
            let (q, v, _) = generic_state();
            let z = Vector6::new(0.3, 0.1, 0.2, -0.4, 0.01, 0.7);
            let tau = rm.inverse_dynamics(&mut d, &q, &v, &z).unwrap();
            let mut qdd = [0.0; 6];
            let z2 = rm
                .forward_dynamics(&mut d, &q, &v, tau.as_slice(), &mut qdd)
                .unwrap();
            assert!((z2 - z).amax() < 1e-10, "{z2:?}");
            // Ẍ = J q̈ + J̇q̇ equals R6 S_free ż + a_frame.
            let t = d.terms().clone();
            let xdd = t.jacobian * Vector6::from_column_slice(&qdd) + t.bias;
            let mut expect = t.frame_acceleration;
            for k in 0..6 {
                if rm.task_frame().roles()[k] == AxisRole::Motion {
                    expect += rm.task_frame().world_axis(&t.world_from_task, k) * z[k];
                }
            }
            assert!((xdd - expect).amax() < 1e-10);
        }
    }

    /// The reduced model of the peg's task frame on the PUMA's tool.
    fn peg_model() -> ReducedTaskModel {
        let options = ReducedOptions::default();
        ReducedTaskModel::new(puma(), "tool", TaskFrame::peg_in_hole(), options).unwrap()
    }

    #[test]
    fn wrist_singularity_is_a_typed_error() {
        let rm = peg_model();
        let mut d = rm.data();
        let q = [0.3, 0.6, -2.9, 0.4, 0.0, -0.5];
        let r = rm.evaluate(&mut d, &q, &[0.0; 6]);
        assert!(
            matches!(r, Err(ConstrainedError::SingularTaskMatrix { condition_number }) if condition_number > 1e8),
            "{r:?}"
        );
    }

    #[test]
    fn ode_rhs_matches_forward_dynamics() {
        let rm = peg_model();
        let mut d = rm.data();
        let (q, v, _) = generic_state();
        let y: Vec<f64> = q.iter().chain(v.iter()).copied().collect();
        let mut dy = [0.0; 12];
        let mut system = rm.system(zero_input());
        system.rhs(0.0, &y, &mut dy).unwrap();
        let mut qdd = [0.0; 6];
        rm.forward_dynamics(&mut d, &q, &v, &[0.0; 6], &mut qdd)
            .unwrap();
        assert_eq!(&dy[..6], &v[..]);
        assert_eq!(&dy[6..], &qdd[..]);
    }
}
