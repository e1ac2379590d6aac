//! The damped least-squares configuration control at the acceleration level (Patel & Shadpey
//! 2005, P5.2.4–5.2.7): the weighted normal equations of the tool task and of the additional
//! tasks, solved by Cholesky in place.
//!
//! ```text
//! A q̈ = b,  A = J_eᵀ W_e J_e + Σ J_cᵀ W_c J_c + W_v,  b = J_eᵀ W_e (ẍ_c − J̇_e q̇) + Σ J_cᵀ W_c (ẍ_cc − J̇_c q̇)
//! ```

use nalgebra::{DMatrix, DVector, Isometry3, Vector6};
use tether_rbd::{Data, Model};

use super::cartesian_tasks::{ResolvedSpheres, ToolOrientationTask};
use super::tasks::{cholesky_solve_in_place, JointLimitAvoidance, PostureTask, SelfMotionDamping};
use crate::ControlError;

/// The tool's kinematics at one state: placement, twist, bias J̇q̇ and Jacobian (world-aligned).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ToolKinematics<'a> {
    pub pose: &'a Isometry3<f64>,
    pub twist: &'a Vector6<f64>,
    pub bias: &'a Vector6<f64>,
    pub jac: &'a DMatrix<f64>,
}

/// Weights, additional tasks and the buffers of the solve.
#[derive(Debug, Clone)]
pub(crate) struct Resolution {
    pub task_weight: Vector6<f64>,
    pub damping_weight: Vec<f64>,
    pub joint_limits: Option<JointLimitAvoidance>,
    pub posture: Option<PostureTask>,
    pub self_motion: Option<SelfMotionDamping>,
    pub orientation: Option<ToolOrientationTask>,
    pub spheres: Option<ResolvedSpheres>,
    a: DMatrix<f64>,
    b: DVector<f64>,
}

impl Resolution {
    pub(crate) fn new(task_weight: Vector6<f64>, damping_weight: &[f64]) -> Self {
        let nv = damping_weight.len();
        Self {
            task_weight,
            damping_weight: damping_weight.to_vec(),
            joint_limits: None,
            posture: None,
            self_motion: None,
            orientation: None,
            spheres: None,
            a: DMatrix::zeros(nv, nv),
            b: DVector::zeros(nv),
        }
    }

    /// Solves for q̈ (written to `qdd`) with the tool rows' right side `rhs = ẍ_c − J̇_e q̇`;
    /// `data` holds the forward kinematics at q.
    pub(crate) fn solve(
        &mut self,
        model: &Model,
        data: &mut Data,
        (q, v, zero): (&[f64], &[f64], &[f64]),
        tool: ToolKinematics<'_>,
        rhs: &Vector6<f64>,
        qdd: &mut [f64],
    ) -> Result<(), ControlError> {
        let nv = q.len();
        let jac = tool.jac;
        for i in 0..nv {
            let mut bi = 0.0;
            for k in 0..6 {
                bi += jac[(k, i)] * self.task_weight[k] * rhs[k];
            }
            self.b[i] = bi;
            for j in 0..=i {
                let mut aij = 0.0;
                for k in 0..6 {
                    aij += jac[(k, i)] * self.task_weight[k] * jac[(k, j)];
                }
                self.a[(i, j)] = aij;
                self.a[(j, i)] = aij;
            }
            self.a[(i, i)] += self.damping_weight[i];
        }
        if let Some(limits) = &self.joint_limits {
            limits.accumulate(q, v, &mut self.a, &mut self.b);
        }
        if let Some(posture) = &self.posture {
            posture.accumulate(q, v, &mut self.a, &mut self.b);
        }
        if let Some(damping) = &self.self_motion {
            damping.accumulate(v, &mut self.a, &mut self.b);
        }
        if let Some(orientation) = &self.orientation {
            orientation.accumulate(
                (tool.pose, tool.twist, tool.bias),
                jac,
                &mut self.a,
                &mut self.b,
            );
        }
        if let Some(spheres) = &mut self.spheres {
            spheres.accumulate(model, data, (q, v, zero), &mut self.a, &mut self.b)?;
        }
        if !cholesky_solve_in_place(&mut self.a, &mut self.b) {
            return Err(ControlError::NonFinite {
                what: "Cholesky factor of the DLS matrix",
            });
        }
        qdd.copy_from_slice(self.b.as_slice());
        Ok(())
    }
}
