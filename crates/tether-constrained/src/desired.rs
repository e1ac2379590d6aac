//! The desired joint trajectory of a task motion and its feed-forward torque (Tahboub et al.
//! 1991, §7: "compute the τ(t) that produces the desired motion and contact forces").
//!
//! Generic over the task: [`TaskMotion`] is any closed-form tool motion with its task frame and
//! desired wrench, so this module holds no task values. The motions of the paper's Tables 1–2
//! (peg in hole, helix machining) are scenarios implementing it (`xtask::scenarios::tahboub1991`).
//!
//! At any t the desired tool motion comes in closed form ([`TaskMotion`]); `q_d(t)` by Newton
//! on the tool placement, `q̇_d = J⁻¹Ẋ`, `q̈_d = J⁻¹(Ẍ − J̇q̇)` ([`ToolInverseKinematics`]). Newton
//! is warm-started from a grid of joint positions computed once by continuation (every
//! [`DesiredTrajectory::GRID_STEP`] s), so queries may come in any order (an integrator's trial
//! steps, dense output) and always land on the branch of the start configuration. The
//! feed-forward torque is the reduced model's inverse dynamics `τ = A Z_d + Cx`; by the
//! agreement tests it equals the descriptor model's `M q̈ + h − Gᵀλ_d`.
//!
//! Allocation: each query allocates the few small vectors of one Newton solve.

use std::sync::Arc;

use nalgebra::{DVector, Isometry3, Vector6};
use tether_rbd::Model;

use crate::descriptor::TorqueInput;
use crate::{
    ConstrainedError, JointState, ReducedData, ReducedOptions, ReducedTaskModel, TaskFrame,
    ToolIkData, ToolIkOptions, ToolInverseKinematics,
};

/// A task's desired tool motion and contact, in closed form.
pub trait TaskMotion {
    /// Duration D (s); the motion is held at its end points outside [0, D].
    fn duration(&self) -> f64;
    /// Tool placement, world-aligned twist and classical acceleration at t.
    fn tool_motion(&self, t: f64) -> (Isometry3<f64>, Vector6<f64>, Vector6<f64>);
    /// The reduced model's desired unknowns Z_d(t).
    fn desired_unknowns(&self, t: f64) -> Vector6<f64>;
    /// The desired contact wrench in task coordinates.
    fn wrench_in_task(&self) -> Vector6<f64>;
    /// The task frame.
    fn task_frame(&self) -> TaskFrame;
    /// A joint configuration at (or near) the start, fixing the IK branch.
    fn start_guess(&self) -> [f64; 6];
}

/// Desired joint trajectory and feed-forward torque of a [`TaskMotion`]: the continuation
/// grid, the tool IK and the reduced model (descriptions sharing one `Arc<Model>`), and the
/// buffers of their solves (a torque input is evaluated through `&mut self`).
pub struct DesiredTrajectory<M> {
    motion: M,
    ik: ToolInverseKinematics,
    ik_data: ToolIkData,
    inverse: ReducedTaskModel,
    inverse_data: ReducedData,
    grid: Arc<Vec<DVector<f64>>>,
}

impl<M: std::fmt::Debug> std::fmt::Debug for DesiredTrajectory<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DesiredTrajectory")
            .field("motion", &self.motion)
            .field("grid_points", &self.grid.len())
            .finish_non_exhaustive()
    }
}

impl<M: TaskMotion + Clone> Clone for DesiredTrajectory<M> {
    /// The same trajectory (grid shared) with its own buffers.
    fn clone(&self) -> Self {
        Self {
            motion: self.motion.clone(),
            ik: self.ik.clone(),
            ik_data: self.ik.data(),
            inverse: self.inverse.clone(),
            inverse_data: self.inverse.data(),
            grid: Arc::clone(&self.grid),
        }
    }
}

impl<M: TaskMotion> DesiredTrajectory<M> {
    /// Spacing of the continuation grid of warm starts (s).
    pub const GRID_STEP: f64 = 0.01;

    /// Builds the continuation grid on [0, D] for `model`'s frame `tool`; the feed-forward
    /// torque uses the reduced model with [`ReducedOptions::default`].
    ///
    /// # Errors
    /// `Rbd` and dimension errors; [`ConstrainedError::NotConverged`] or
    /// [`ConstrainedError::SingularTaskMatrix`] if the desired motion leaves the reachable,
    /// non-singular workspace.
    pub fn new(
        model: impl Into<Arc<Model>>,
        tool: &str,
        motion: M,
    ) -> Result<Self, ConstrainedError> {
        Self::with_options(model, tool, motion, ReducedOptions::default())
    }

    /// As [`Self::new`], with the feed-forward torque of a reduced model with `options` (e.g.
    /// without the velocity terms).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_options(
        model: impl Into<Arc<Model>>,
        tool: &str,
        motion: M,
        options: ReducedOptions,
    ) -> Result<Self, ConstrainedError> {
        let model = model.into();
        let ik = ToolInverseKinematics::new(Arc::clone(&model), tool, ToolIkOptions::default())?;
        let mut ik_data = ik.data();
        let inverse = ReducedTaskModel::new(model, tool, motion.task_frame(), options)?;
        let n = (motion.duration() / Self::GRID_STEP).ceil() as usize;
        let mut grid = Vec::with_capacity(n + 1);
        let mut guess = DVector::from_column_slice(&motion.start_guess());
        for k in 0..=n {
            let (pose, twist, acc) = motion.tool_motion(k as f64 * Self::GRID_STEP);
            guess = ik
                .solve(&mut ik_data, &pose, &twist, &acc, guess.as_slice())?
                .q;
            grid.push(guess.clone());
        }
        Ok(Self {
            motion,
            ik,
            ik_data,
            inverse_data: inverse.data(),
            inverse,
            grid: Arc::new(grid),
        })
    }

    /// The task motion.
    pub fn motion(&self) -> &M {
        &self.motion
    }

    /// `(q_d, q̇_d, q̈_d)` at t.
    ///
    /// # Errors
    /// As [`ToolInverseKinematics::solve`].
    pub fn state(&mut self, t: f64) -> Result<JointState, ConstrainedError> {
        if !t.is_finite() {
            return Err(ConstrainedError::NonFinite { what: "t" });
        }
        let (pose, twist, acc) = self.motion.tool_motion(t);
        let k = ((t / Self::GRID_STEP).round().max(0.0) as usize).min(self.grid.len() - 1);
        self.ik.solve(
            &mut self.ik_data,
            &pose,
            &twist,
            &acc,
            self.grid[k].as_slice(),
        )
    }

    /// The feed-forward torque `τ_d(t) = A Z_d + Cx` at the desired state.
    ///
    /// # Errors
    /// As [`Self::state`] and [`ReducedTaskModel::inverse_dynamics`].
    pub fn torque_at(&mut self, t: f64) -> Result<Vector6<f64>, ConstrainedError> {
        let s = self.state(t)?;
        let z = self.motion.desired_unknowns(t);
        self.inverse
            .inverse_dynamics(&mut self.inverse_data, s.q.as_slice(), s.v.as_slice(), &z)
    }
}

impl<M: TaskMotion> TorqueInput for DesiredTrajectory<M> {
    /// Open loop: τ_d(t), whatever the state.
    fn torque(
        &mut self,
        t: f64,
        _q: &[f64],
        _v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        let out = self.torque_at(t)?;
        tau.copy_from_slice(out.as_slice());
        Ok(())
    }

    /// Open loop: τ_d(t) does not depend on `(q, v)`, both derivatives are zero.
    fn is_state_independent(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{puma, LineMotion};

    #[test]
    fn queries_in_any_order_stay_on_the_start_branch() {
        let model = puma();
        let motion = LineMotion::new(&model);
        let mut d = DesiredTrajectory::new(model, "tool", motion).unwrap();
        let forward: Vec<_> = [0.0, 0.7, 1.9, 3.0]
            .iter()
            .map(|&t| d.state(t).unwrap().q)
            .collect();
        for (i, &t) in [3.0, 0.0, 1.9, 0.7].iter().enumerate() {
            let q = d.state(t).unwrap().q;
            let j = [3, 0, 2, 1][i];
            assert!((q - &forward[j]).amax() < 1e-12);
        }
        let tau = d.torque_at(1.5).unwrap();
        assert!(tau.iter().all(|x| x.is_finite()) && tau.norm() > 1.0);
        assert!(d.state(f64::NAN).is_err());
    }
}
