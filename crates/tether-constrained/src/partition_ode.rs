//! The McClamroch & Wang partitioned model as an explicit ODE in the free coordinates
//! (Hassan, Wali & Abdalla eqs. (2.19)–(2.28); McClamroch & Wang, IEEE TAC 33(5), 1988;
//! docs/theory/mcclamroch-wang1988.md).
//!
//! State and right-hand side, with `k = n − m` free coordinates `z₂ = θ²`:
//!
//! ```text
//! y = (z₂, ż₂) ∈ ℝ²ᵏ,     ẏ = (ż₂, z̈₂)
//! θ = (Ω(z₂), z₂),  θ̇ = T ż₂                                   (H2.8–H2.18, Newton for Ω)
//! z̈₂ = (Tᵀ M T)⁻¹ Tᵀ (τ − M Ṫ ż₂ − h),   τ = τ(t, θ, θ̇)         (motion equation, H2.26)
//! λ  = G₁⁻ᵀ [M θ̈ + h − τ]_θ¹,   θ̈ = T z̈₂ + Ṫ ż₂                 (force equation, H2.25)
//! ```
//!
//! The torque comes from a [`TorqueInput`] evaluated at the joint state `(θ, θ̇)` the partition
//! reconstructs, so the same inputs drive [`crate::DescriptorModel`], [`crate::ReducedTaskModel`]
//! and this model. Unlike those two, the constraint `Φ(θ) = 0` holds by construction at every
//! state the integrator visits (to the Newton tolerance of [`crate::PartitionOptions`]) and
//! `G θ̇ = 0` exactly (`G T = 0`): there is no drift to stabilise. λ is not part of the state;
//! [`PartitionOde::multipliers`] recovers it at any `(t, y)`.
//!
//! Jacobian: analytic ([`OdeSystem::jacobian`], `partition_jacobian.rs` in the source) when
//! the torque input and every constraint of the stack provide their derivatives
//! ([`TorqueInput::has_derivatives`], [`crate::HolonomicConstraint::has_derivatives`]); then
//! an implicit integrator needs no difference columns. Otherwise [`OdeSystem::has_jacobian`]
//! is false.
//!
//! Cost: each right-hand side evaluates the partition twice (once for `(θ, θ̇)` to feed the
//! input, once inside [`McClamrochPartition::forward_dynamics`], whose Newton then starts on the
//! solution and stops at iteration 0). Allocation: none per evaluation beyond what the torque
//! input itself does.
//!
//! # Errors
//! [`ConstrainedError::DimensionMismatch`] for a state of the wrong length; every error of
//! [`McClamrochPartition::forward_dynamics`] (`NotConverged` if Newton for Ω fails,
//! `SingularPartition` where G₁ becomes singular, `SingularTaskMatrix` for a singular Tᵀ M T)
//! and of the torque input. Through [`OdeSystem::rhs`] and [`OdeSystem::jacobian`] they reach
//! the integrator as an [`EvalError`] whose cause is the [`ConstrainedError`]
//! ([`EvalError::downcast_ref`]).

use faer::MatMut;
use nalgebra::DVector;
use tether_dae::{EvalError, EvalResult, OdeSystem};

use crate::partition_jacobian::PartitionInput;

use crate::stack::check_len;
use crate::{ConstrainedError, McClamrochPartition, PartitionData, PartitionSolution, TorqueInput};

/// A [`McClamrochPartition`] driven by a [`TorqueInput`], as an ODE in `y = (z₂, ż₂)`.
///
/// The partition is the shared description; the ODE owns its [`PartitionData`] (one per
/// thread).
pub struct PartitionOde<U> {
    pub(crate) partition: McClamrochPartition,
    pub(crate) data: PartitionData,
    pub(crate) input: PartitionInput<U>,
    pub(crate) q: DVector<f64>,
    pub(crate) v: DVector<f64>,
    tau: DVector<f64>,
}

impl<U> std::fmt::Debug for PartitionOde<U> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PartitionOde")
            .field("model", &self.partition.model().name())
            .field("constrained", &self.partition.constrained_coordinates())
            .field("free", &self.partition.free_coordinates())
            .finish_non_exhaustive()
    }
}

impl<U: TorqueInput> PartitionOde<U> {
    /// Joins `partition` and `input` (τ of length n).
    pub fn new(partition: McClamrochPartition, input: U) -> Self {
        let n = partition.model().nv();
        Self {
            data: partition.data(),
            input: PartitionInput::new(&partition, input),
            partition,
            q: DVector::zeros(n),
            v: DVector::zeros(n),
            tau: DVector::zeros(n),
        }
    }

    /// The partition.
    pub fn partition(&self) -> &McClamrochPartition {
        &self.partition
    }
    /// The partition's buffers (their constraint data hold the last evaluation at `(θ, θ̇)`).
    pub fn data(&self) -> &PartitionData {
        &self.data
    }
    /// The partition's buffers, mutable (e.g. to reset the Newton guess).
    pub fn data_mut(&mut self) -> &mut PartitionData {
        &mut self.data
    }
    /// The torque input.
    pub fn input_mut(&mut self) -> &mut U {
        self.input.input_mut()
    }

    /// Number of free coordinates `k = n − m`.
    pub fn free_dim(&self) -> usize {
        self.partition.free_coordinates().len()
    }

    /// The ODE state `y = (z₂, ż₂)` (2k) of a joint state `(q, v)` (n each): the free parts.
    ///
    /// # Errors
    /// `DimensionMismatch` unless `q` and `v` have n entries.
    pub fn state_from_joints(&self, q: &[f64], v: &[f64]) -> Result<Vec<f64>, ConstrainedError> {
        let z2 = self.partition.free_part(q)?;
        let w2 = self.partition.free_part(v)?;
        Ok(z2.iter().chain(w2.iter()).copied().collect())
    }

    /// Forward dynamics at `(t, y)`: reconstructs `(θ, θ̇)`, evaluates `τ(t, θ, θ̇)` and solves
    /// the motion and force equations (module documentation). The joint state is then in
    /// [`Self::joint_position`] and [`Self::joint_velocity`].
    ///
    /// # Errors
    /// As the module documentation says.
    pub fn solve_at(&mut self, t: f64, y: &[f64]) -> Result<&PartitionSolution, ConstrainedError> {
        let k = self.free_dim();
        check_len("partition ODE state (z2, z2 rate)", 2 * k, y.len())?;
        let (z2, w2) = y.split_at(k);
        let terms = self.partition.evaluate(&mut self.data, z2, w2)?;
        self.q.copy_from(&terms.q);
        self.v.copy_from(&terms.v);
        self.input.input_mut().torque(
            t,
            self.q.as_slice(),
            self.v.as_slice(),
            self.tau.as_mut_slice(),
        )?;
        self.partition
            .forward_dynamics(&mut self.data, z2, w2, self.tau.as_slice())
    }

    /// The multipliers λ (m, one per stack row) at `(t, y)`.
    ///
    /// # Errors
    /// As [`Self::solve_at`]; `DimensionMismatch` unless `lambda` has m entries.
    pub fn multipliers(
        &mut self,
        t: f64,
        y: &[f64],
        lambda: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        check_len(
            "lambda",
            self.partition.constrained_coordinates().len(),
            lambda.len(),
        )?;
        let s = self.solve_at(t, y)?;
        lambda.copy_from_slice(s.lambda.as_slice());
        Ok(())
    }

    /// θ (n) of the last [`Self::solve_at`] (or right-hand side).
    pub fn joint_position(&self) -> &DVector<f64> {
        &self.q
    }
    /// θ̇ (n) of the last [`Self::solve_at`] (or right-hand side).
    pub fn joint_velocity(&self) -> &DVector<f64> {
        &self.v
    }
    /// τ (n) of the last [`Self::solve_at`] (or right-hand side).
    pub fn joint_torque(&self) -> &DVector<f64> {
        &self.tau
    }
}

impl<U: TorqueInput> OdeSystem for PartitionOde<U> {
    fn dim(&self) -> usize {
        2 * self.free_dim()
    }

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        let k = self.free_dim();
        check_len(
            "partition ODE derivative (z2 rate, z2 acceleration)",
            2 * k,
            dy.len(),
        )
        .map_err(EvalError::from_source)?;
        let s = self.solve_at(t, y).map_err(EvalError::from_source)?;
        let (dz, dw) = dy.split_at_mut(k);
        dw.copy_from_slice(s.z2_acceleration.as_slice());
        dz.copy_from_slice(&y[k..]);
        Ok(())
    }

    /// True when the torque input and every constraint of the stack provide their derivatives
    /// ([`TorqueInput::has_derivatives`], [`crate::ConstraintStack::has_derivatives`]).
    fn has_jacobian(&self) -> bool {
        self.input.has_jacobian()
    }

    /// The analytic `∂ẏ/∂y` (`partition_jacobian.rs` in the source). Afterwards the constraint
    /// data of [`Self::data`] hold an evaluation of Ṫ's polarisation, not the one at `(θ, θ̇)`.
    fn jacobian(&mut self, t: f64, y: &[f64], jac: MatMut<'_, f64>) -> EvalResult {
        self.partition_jacobian(t, y, jac)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{peg_stack, puma};
    use crate::{CoordinateChoice, PartitionOptions};

    /// The partition of the peg-in-hole stack and its start configuration.
    fn peg_partition() -> (McClamrochPartition, [f64; 6]) {
        let model = puma();
        let (q0, stack) = peg_stack(&model);
        let p = McClamrochPartition::new(
            model,
            stack,
            &q0,
            CoordinateChoice::Automatic,
            PartitionOptions::default(),
        )
        .unwrap();
        (p, q0)
    }

    fn torque(t: f64, q: &[f64], v: &[f64], tau: &mut [f64]) -> Result<(), ConstrainedError> {
        for (i, ti) in tau.iter_mut().enumerate() {
            *ti = (i as f64 - 2.0) * (1.0 + t) + 3.0 * q[i] - 0.5 * v[i];
        }
        Ok(())
    }

    #[test]
    fn rhs_is_the_partition_forward_dynamics_at_the_reconstructed_state() {
        let (p, q0) = peg_partition();
        let mut ode = PartitionOde::new(p, torque);
        let k = ode.free_dim();
        assert_eq!((k, ode.dim()), (2, 4));
        let mut y = ode.state_from_joints(&q0, &[0.0; 6]).unwrap();
        y[0] += 0.01;
        y[2] = 0.2;
        y[3] = -0.1;
        let mut dy = vec![0.0; 4];
        ode.rhs(0.7, &y, &mut dy).unwrap();
        assert_eq!(&dy[..2], &y[2..]);
        // The same numbers from the partition directly, with τ at the reconstructed state.
        let (p, _) = peg_partition();
        let mut pd = p.data();
        let terms = p.evaluate(&mut pd, &y[..2], &y[2..]).unwrap();
        let (q, v) = (terms.q.clone(), terms.v.clone());
        assert!((&q - ode.joint_position()).amax() < 1e-15);
        let mut tau = [0.0; 6];
        torque(0.7, q.as_slice(), v.as_slice(), &mut tau).unwrap();
        let s = p.forward_dynamics(&mut pd, &y[..2], &y[2..], &tau).unwrap();
        assert!((DVector::from_column_slice(&dy[2..]) - &s.z2_acceleration).amax() < 1e-12);
        let mut lambda = [0.0; 4];
        ode.multipliers(0.7, &y, &mut lambda).unwrap();
        assert!((DVector::from_column_slice(&lambda) - &s.lambda).amax() < 1e-10);
        // θ is on the manifold, θ̇ tangent to it.
        let stack = ode.data().constraints();
        assert!(stack.residual().amax() <= 1e-13);
        let gv = stack.jacobian() * ode.joint_velocity();
        assert!(gv.amax() < 1e-12, "{gv:?}");
    }

    #[test]
    fn wrong_lengths_are_errors() {
        let (p, q0) = peg_partition();
        let mut ode = PartitionOde::new(p, torque);
        assert!(matches!(
            ode.solve_at(0.0, &[0.0; 3]),
            Err(ConstrainedError::DimensionMismatch { .. })
        ));
        let y = ode.state_from_joints(&q0, &[0.0; 6]).unwrap();
        assert!(matches!(
            ode.multipliers(0.0, &y, &mut [0.0; 3]),
            Err(ConstrainedError::DimensionMismatch { .. })
        ));
        assert!(ode.state_from_joints(&[0.0; 5], &[0.0; 6]).is_err());
        let mut dy = [0.0; 4];
        let r = ode.rhs(0.0, &[f64::NAN, 0.0, 0.0, 0.0], &mut dy);
        assert!(r.unwrap_err().to_string().contains("not finite"));
    }
}
