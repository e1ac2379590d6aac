//! Augmented hybrid impedance control (AHIC) of a redundant arm with redundancy resolution at
//! the acceleration level (Patel & Shadpey 2005, ch. 5; docs/theory/patel-shadpey2005.md).
//!
//! The hybrid partition is a [`HybridTask`]: constraint frame {C} with rotation R (fixed in
//! the world or moving with the tool), selection S (1 on force axes) and the world-axis
//! projector `S_W = R6 S R6ᵀ`, `R6 = blockdiag(R, R)`, `P_W = I − S_W`. The impedance
//! `M_d, B_d, K_d` (diagonal in {C}) act in world axes as `R6 D R6ᵀ`. With the tool placement
//! (p, Q), twist ẋ = J_e q̇ and bias J̇_e q̇ of the ESTIMATED model, the pose error
//! `e = [p_d − p; orientation_error(Q_d, Q)]`, the desired wrench `F_d` (in {C}, rotated to
//! world) and F the wrench the tool EXERTS ON THE ENVIRONMENT (the book's sign: `F = −w`,
//! w the measured contact wrench on the tool of [`Measurement::wrench`]), the augmented
//! Cartesian target acceleration (P5.2.1–5.2.3, both subspaces at once) is
//!
//! ```text
//! ẍ_c = P_W ẍ_d + M_d⁻¹ [ B_d (P_W ẋ_d − ẋ) + P_W K_d e + S_W (F_d − F) − P_W F ]
//! ```
//!
//! (the book applies ẋ_d, ẍ_d on position axes only; on force axes the target impedance is
//! `M_d ẍ + B_d ẋ = F_d − F`, so at rest F = F_d whatever the environment stiffness). The joint
//! acceleration is the damped least-squares configuration control (P5.2.4–5.2.7)
//!
//! ```text
//! A q̈ = b,  A = J_eᵀ W_e J_e + Σ J_cᵀ W_c J_c + W_v,  b = J_eᵀ W_e (ẍ_c − J̇_e q̇) + Σ J_cᵀ W_c ẍ_cc
//! ```
//!
//! with the additional tasks ([`JointLimitAvoidance`], P5.2.5, [`PostureTask`] and
//! [`SelfMotionDamping`] on joints, J_c rows of the identity, J̇_c = 0; [`ToolOrientationTask`]
//! on the tool's angular rows; [`SphereAvoidance`] on link points), W_e diagonal in world axes
//! (≥ 0), W_v diagonal (> 0, so A is positive definite even at a singularity), solved by
//! Cholesky in place. The torque is the linearising inverse dynamics (P5.2.13) of the estimated model,
//!
//! ```text
//! τ = M̂ q̈ + ĥ(q, q̇) + f̂(q̇) + J_eᵀ F,      f̂_i = c_v,i q̇_i + c_c,i sign(q̇_i)
//! ```
//!
//! which cancels the interaction term of the plant `M q̈ + h + f = τ − J_eᵀ F` (P5.2.12; the
//! crate's [`crate::CompliantPlant`] writes it `+ J_pᵀ w`, w = −F). The tool frame must be the
//! frame at which the plant measures the wrench.
//!
//! The selection, impedance and desired wrench may change at given times (the segments of a
//! task file, [`HybridSegment`], [`AhicController::from_task_file`]); the constraint frame
//! stays. The logged signals are, in {C}, the pose error on all six axes
//! (`ahic_pose_error_<axis>`), `F_d − F` on all six (`ahic_force_error_<axis>`, F_d = 0 on
//! position axes) and the active segment (`ahic_segment`).
//!
//! Shapes: q, q̇, τ (nv, nq = nv); no controller state. Allocation: none per evaluation of
//! [`Controller::torque`] after [`AhicController::new`] (buffers preallocated).
//!
//! # Errors
//! [`ControlError::InvalidGain`] for M_d, B_d ≤ 0, K_d ≤ 0 on a position axis (< 0 on a force
//! axis), W_e < 0, W_v ≤ 0, friction < 0, non-finite values; `DimensionMismatch` for wrong
//! lengths; `NonFinite` for non-finite measurements or references;
//! [`ControlError::MissingMeasurement`] when the task has force axes (or the measured wrench is
//! needed for the impedance) and no wrench is measured; model errors.

mod adaptive;
mod cartesian_tasks;
mod reference;
mod resolution;
mod schedule;
mod tasks;

pub use adaptive::{AdaptationGains, AdaptiveAhicController};
pub use cartesian_tasks::{LinkPoint, Sphere, SphereAvoidance, ToolOrientationTask};
pub use reference::CartesianReference;
pub use schedule::HybridSegment;
pub use tasks::{JointLimitAvoidance, PostureTask, SelfMotionDamping};

use std::sync::Arc;

use nalgebra::{DMatrix, Isometry3, Matrix6, Vector6};
use tether_constrained::{frame_kinematics, orientation_error, ConstraintFrame, HybridTask};
use tether_rbd::{rnea, Data, FrameId, Model};

use crate::controller::{Controller, Measurement};
use crate::error::{check_finite, check_len};
use crate::{CartesianQuintic, ControlError, TaskFile};

use cartesian_tasks::ResolvedSpheres;
use resolution::{Resolution, ToolKinematics};
use schedule::check_vector6;
use tasks::{positive, weights};

/// sign(x) with sign(0) = 0 (Coulomb friction).
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Names of the constraint-frame axes in order.
const AXES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// The desired impedance, diagonal in the constraint frame {C} (translations, then rotations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impedance {
    /// M_d (kg, kg·m²; > 0).
    pub mass: Vector6<f64>,
    /// B_d (N·s/m, N·m·s/rad; > 0).
    pub damping: Vector6<f64>,
    /// K_d (N/m, N·m/rad; > 0 on position axes, ≥ 0 and unused on force axes).
    pub stiffness: Vector6<f64>,
}

/// The tool and its task at one instant (world axes unless said).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ToolState {
    pub pose: Isometry3<f64>,
    pub twist: Vector6<f64>,
    pub bias: Vector6<f64>,
    pub r6: Matrix6<f64>,
    /// `[p_d − p; e_o(Q_d, Q)]`.
    pub error: Vector6<f64>,
    pub twist_desired: Vector6<f64>,
    pub accel_desired: Vector6<f64>,
    /// F exerted by the tool on the environment.
    pub force: Vector6<f64>,
    /// F_d.
    pub force_desired: Vector6<f64>,
    pub segment: usize,
}

impl ToolState {
    /// A world vector in {C} axes.
    pub fn in_c(&self, x: &Vector6<f64>) -> Vector6<f64> {
        self.r6.transpose() * x
    }

    /// Pose error, twist, desired twist, desired acceleration and force F, in {C} axes.
    pub fn all_in_c(&self) -> [Vector6<f64>; 5] {
        [
            self.in_c(&self.error),
            self.in_c(&self.twist),
            self.in_c(&self.twist_desired),
            self.in_c(&self.accel_desired),
            self.in_c(&self.force),
        ]
    }
}

/// The AHIC controller with damped least-squares redundancy resolution (module docs).
#[derive(Debug)]
pub struct AhicController<R> {
    model: Arc<Model>,
    data: Data,
    tool: FrameId,
    frame: ConstraintFrame,
    segments: Vec<HybridSegment>,
    reference: R,
    dls: Resolution,
    viscous: Vec<f64>,
    coulomb: Vec<f64>,
    jac: DMatrix<f64>,
    zero: Vec<f64>,
    qdd: Vec<f64>,
}

impl<R: CartesianReference> AhicController<R> {
    /// The controller on the ESTIMATED `model` for the frame `tool`: hybrid `task`, desired
    /// `impedance` and `desired_wrench` (both in {C}; the wrench the tool exerts on the
    /// environment), desired motion `reference`, task weights `task_weight` (W_e, diagonal in
    /// world axes, ≥ 0) and DLS damping `damping_weight` (W_v, nv, > 0). No additional tasks
    /// and no friction: see [`Self::with_joint_limits`], [`Self::with_posture`],
    /// [`Self::with_tool_orientation`], [`Self::with_sphere_avoidance`],
    /// [`Self::with_self_motion_damping`], [`Self::with_friction`].
    ///
    /// # Errors
    /// See the module documentation.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model: impl Into<Arc<Model>>,
        tool: &str,
        task: HybridTask,
        impedance: Impedance,
        desired_wrench: Vector6<f64>,
        reference: R,
        task_weight: Vector6<f64>,
        damping_weight: &[f64],
    ) -> Result<Self, ControlError> {
        let segment = HybridSegment {
            end: f64::INFINITY,
            selection: task.selection,
            impedance,
            wrench: desired_wrench,
        };
        Self::with_segments(
            model,
            tool,
            task.frame,
            vec![segment],
            reference,
            task_weight,
            damping_weight,
        )
    }

    /// The controller with a selection, impedance and desired wrench per segment (segment k
    /// active from the end of segment k − 1, the first from −∞, the last after its end), in
    /// the constraint frame `frame`; the other arguments as in [`Self::new`].
    ///
    /// # Errors
    /// As [`Self::new`] for every segment; [`ControlError::InvalidOption`] for no segment or
    /// segment ends that do not increase.
    pub fn with_segments(
        model: impl Into<Arc<Model>>,
        tool: &str,
        frame: ConstraintFrame,
        segments: Vec<HybridSegment>,
        reference: R,
        task_weight: Vector6<f64>,
        damping_weight: &[f64],
    ) -> Result<Self, ControlError> {
        let model = model.into();
        let nv = model.nv();
        check_len("q (nq must equal nv)", nv, model.nq())?;
        if segments.is_empty() {
            return Err(ControlError::InvalidOption {
                name: "hybrid segments",
                value: 0.0,
                reason: "need at least one segment",
            });
        }
        for (k, s) in segments.iter().enumerate() {
            s.validate()?;
            if k > 0 && (s.end.is_nan() || s.end <= segments[k - 1].end) {
                return Err(ControlError::InvalidOption {
                    name: "segment end",
                    value: s.end,
                    reason: "segment ends must increase",
                });
            }
        }
        check_vector6(
            "W_e",
            &task_weight,
            |_, v| v >= 0.0,
            "must be finite and >= 0",
        )?;
        check_len("W_v", nv, damping_weight.len())?;
        for &w in damping_weight {
            positive("W_v", w)?;
        }
        let tool = model.frame_id(tool)?;
        Ok(Self {
            data: Data::new(&model),
            tool,
            frame,
            segments,
            reference,
            dls: Resolution::new(task_weight, damping_weight),
            viscous: vec![0.0; nv],
            coulomb: vec![0.0; nv],
            jac: DMatrix::zeros(6, nv),
            zero: vec![0.0; nv],
            qdd: vec![0.0; nv],
            model,
        })
    }

    /// The same controller with joint-limit avoidance as an additional task.
    ///
    /// # Errors
    /// [`JointLimitAvoidance::validate`].
    pub fn with_joint_limits(mut self, limits: JointLimitAvoidance) -> Result<Self, ControlError> {
        limits.validate(self.model.nv())?;
        self.dls.joint_limits = Some(limits);
        Ok(self)
    }

    /// The same controller with a posture as an additional task.
    ///
    /// # Errors
    /// [`PostureTask::validate`].
    pub fn with_posture(mut self, posture: PostureTask) -> Result<Self, ControlError> {
        posture.validate(self.model.nv())?;
        self.dls.posture = Some(posture);
        Ok(self)
    }

    /// The same controller with joint-velocity damping of the self-motion as an additional
    /// task.
    ///
    /// # Errors
    /// [`SelfMotionDamping::validate`].
    pub fn with_self_motion_damping(
        mut self,
        damping: SelfMotionDamping,
    ) -> Result<Self, ControlError> {
        damping.validate(self.model.nv())?;
        self.dls.self_motion = Some(damping);
        Ok(self)
    }

    /// The same controller with the tool orientation as an additional task.
    ///
    /// # Errors
    /// [`ToolOrientationTask::validate`].
    pub fn with_tool_orientation(
        mut self,
        orientation: ToolOrientationTask,
    ) -> Result<Self, ControlError> {
        orientation.validate()?;
        self.dls.orientation = Some(orientation);
        Ok(self)
    }

    /// The same controller keeping link points away from spheres.
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] for radii, d_0, K_p, K_v ≤ 0 or a negative weight;
    /// `NonFinite` for centres and offsets; a model error for an unknown frame.
    pub fn with_sphere_avoidance(mut self, spheres: SphereAvoidance) -> Result<Self, ControlError> {
        self.dls.spheres = Some(ResolvedSpheres::new(&self.model, spheres)?);
        Ok(self)
    }

    /// The same controller with the estimated joint friction `f̂_i = c_v,i q̇_i + c_c,i sign(q̇_i)`
    /// (viscous and Coulomb coefficients, nv each, ≥ 0).
    ///
    /// # Errors
    /// `DimensionMismatch`; [`ControlError::InvalidGain`] for negative or non-finite values.
    pub fn with_friction(mut self, viscous: &[f64], coulomb: &[f64]) -> Result<Self, ControlError> {
        let nv = self.model.nv();
        weights("viscous friction", viscous, nv)?;
        weights("Coulomb friction", coulomb, nv)?;
        self.viscous.copy_from_slice(viscous);
        self.coulomb.copy_from_slice(coulomb);
        Ok(self)
    }

    /// The adaptive AHIC on the same tasks (see [`AdaptiveAhicController`]).
    ///
    /// # Errors
    /// [`AdaptiveAhicController::new`].
    pub fn adaptive(
        self,
        gains: AdaptationGains,
    ) -> Result<AdaptiveAhicController<R>, ControlError> {
        AdaptiveAhicController::new(self, gains)
    }

    /// The hybrid task (constraint frame and selection) active at `t`.
    pub fn task_at(&self, t: f64) -> HybridTask {
        let k = schedule::active(&self.segments, t);
        HybridTask::new(self.frame, self.segments[k].selection)
    }

    /// The segments (one for [`Self::new`]).
    pub fn segments(&self) -> &[HybridSegment] {
        &self.segments
    }

    /// The estimated model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }

    /// The joint acceleration q̈ of the last [`Controller::torque`] evaluation.
    pub fn last_acceleration(&self) -> &[f64] {
        &self.qdd
    }

    /// The smallest clearance `|p − c| − r` between the link points and the spheres of the
    /// sphere-avoidance task at the configuration of the last evaluation (`None` without the
    /// task).
    pub fn last_sphere_clearance(&self) -> Option<f64> {
        self.dls
            .spheres
            .as_ref()
            .map(|s| s.clearance(&self.model, &self.data))
    }

    /// The manipulability of the tool Jacobian J (6 × nv, world-aligned) of the last
    /// [`Controller::torque`] evaluation: the product of its min(6, nv) singular values,
    /// `√det(J Jᵀ)` for nv ≥ 6 (Yoshikawa's measure) and `√det(Jᵀ J)` for nv < 6. It falls to
    /// zero at a singular configuration, where the damped least squares keeps q̈ finite.
    /// Computed on request (it allocates), not in the control cycle.
    pub fn last_manipulability(&self) -> f64 {
        let jt = self.jac.transpose();
        let gram = if self.jac.ncols() >= 6 {
            &self.jac * &jt
        } else {
            &jt * &self.jac
        };
        gram.determinant().max(0.0).sqrt()
    }

    /// Kinematics of the estimated model, the reference and the measured wrench at t.
    pub(crate) fn tool_state(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
    ) -> Result<ToolState, ControlError> {
        let nv = self.model.nv();
        check_len("q", nv, m.q.len())?;
        check_len("v", nv, m.v.len())?;
        check_finite("q", m.q)?;
        check_finite("v", m.v)?;
        let (pose, bias) = frame_kinematics(
            &self.model,
            &mut self.data,
            self.tool,
            (m.q, m.v),
            &self.zero,
            &mut self.jac,
        )?;
        let mut twist = Vector6::zeros();
        for i in 0..6 {
            twist[i] = (0..nv).map(|j| self.jac[(i, j)] * m.v[j]).sum();
        }
        let (desired, twist_desired, accel_desired) = self.reference.desired(t);
        check_finite("desired pose", desired.translation.vector.as_slice())?;
        check_finite("desired pose", desired.rotation.coords.as_slice())?;
        check_finite("desired twist", twist_desired.as_slice())?;
        check_finite("desired acceleration", accel_desired.as_slice())?;
        let segment = schedule::active(&self.segments, t);
        let seg = &self.segments[segment];
        let force_axis = seg.selection.force_flags();
        let force = match m.wrench {
            Some(w) => {
                check_finite("contact wrench", w.as_slice())?;
                -w
            }
            None if force_axis.iter().any(|&f| f) => {
                return Err(ControlError::MissingMeasurement {
                    what: "contact wrench",
                })
            }
            None => Vector6::zeros(),
        };
        let task = HybridTask::new(self.frame, seg.selection);
        let r = task.world_rotation(&pose.rotation).into_inner();
        let mut r6 = Matrix6::zeros();
        r6.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        r6.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
        let dp = desired.translation.vector - pose.translation.vector;
        let de = orientation_error(&desired.rotation, &pose.rotation);
        Ok(ToolState {
            pose,
            twist,
            bias,
            r6,
            error: Vector6::new(dp.x, dp.y, dp.z, de.x, de.y, de.z),
            twist_desired,
            accel_desired,
            force,
            force_desired: r6 * seg.wrench,
            segment,
        })
    }

    /// The augmented target acceleration ẍ_c (world axes) of the module documentation.
    fn target_acceleration(&self, s: &ToolState) -> Vector6<f64> {
        let seg = &self.segments[s.segment];
        let force_axis = seg.selection.force_flags();
        let imp = &seg.impedance;
        // In {C}: every matrix of the law is diagonal there.
        let [e, v, vd, ad, f] = s.all_in_c();
        let fd = seg.wrench;
        let mut target = Vector6::zeros();
        for k in 0..6 {
            target[k] = if force_axis[k] {
                (-imp.damping[k] * v[k] + fd[k] - f[k]) / imp.mass[k]
            } else {
                ad[k]
                    + (imp.damping[k] * (vd[k] - v[k]) + imp.stiffness[k] * e[k] - f[k])
                        / imp.mass[k]
            };
        }
        s.r6 * target
    }

    /// The DLS joint acceleration for the tool rows' target `target` (world axes), into
    /// `qdd`.
    pub(crate) fn resolve(
        &mut self,
        m: &Measurement<'_>,
        s: &ToolState,
        target: &Vector6<f64>,
        qdd: &mut [f64],
    ) -> Result<(), ControlError> {
        let rhs = target - s.bias;
        let tool = ToolKinematics {
            pose: &s.pose,
            twist: &s.twist,
            bias: &s.bias,
            jac: &self.jac,
        };
        self.dls.solve(
            &self.model,
            &mut self.data,
            (m.q, m.v, &self.zero),
            tool,
            &rhs,
            qdd,
        )
    }

    /// `τ_j += f̂_j(q̇_j) + (J_eᵀ F)_j`.
    pub(crate) fn add_friction_and_interaction(
        &self,
        v: &[f64],
        force: &Vector6<f64>,
        tau: &mut [f64],
    ) {
        for j in 0..v.len() {
            let sign = sign(v[j]);
            let mut interaction = 0.0;
            for k in 0..6 {
                interaction += self.jac[(k, j)] * force[k];
            }
            tau[j] += self.viscous[j] * v[j] + self.coulomb[j] * sign + interaction;
        }
    }

    /// The tool Jacobian of the last evaluation.
    pub(crate) fn jacobian(&self) -> &DMatrix<f64> {
        &self.jac
    }

    pub(crate) fn data_mut(&mut self) -> (&Model, &mut Data) {
        (&self.model, &mut self.data)
    }

    /// Viscous and Coulomb coefficients of the estimated friction.
    pub(crate) fn friction(&self) -> (&[f64], &[f64]) {
        (&self.viscous, &self.coulomb)
    }

    pub(crate) fn signal_names_of() -> Vec<String> {
        let mut names: Vec<String> = AXES
            .iter()
            .map(|a| format!("ahic_pose_error_{a}"))
            .collect();
        names.extend(AXES.iter().map(|a| format!("ahic_force_error_{a}")));
        names.push("ahic_segment".to_string());
        names
    }

    /// The 13 signals of the module documentation.
    pub(crate) fn write_signals(s: &ToolState, out: &mut [f64]) -> Result<(), ControlError> {
        check_len("signals", 13, out.len())?;
        let e = s.in_c(&s.error);
        let f = s.in_c(&(s.force_desired - s.force));
        for k in 0..6 {
            out[k] = e[k];
            out[6 + k] = f[k];
        }
        out[12] = s.segment as f64;
        Ok(())
    }
}

impl AhicController<CartesianQuintic> {
    /// The controller of a task file: its tool frame and constraint frame, a segment per
    /// `[[segment]]` (selection, impedance, force) and the Cartesian quintic from `start`
    /// (the tool pose when the task starts) through the segments' targets
    /// ([`TaskFile::trajectory`]); W_e and W_v as in [`Self::new`].
    ///
    /// # Errors
    /// [`TaskFile::check_reach`] (an unknown tool frame, a target beyond the reach),
    /// [`TaskFile::trajectory`], and as [`Self::with_segments`].
    pub fn from_task_file(
        model: impl Into<Arc<Model>>,
        file: &TaskFile,
        start: &Isometry3<f64>,
        task_weight: Vector6<f64>,
        damping_weight: &[f64],
    ) -> Result<Self, ControlError> {
        let model = model.into();
        file.check_reach(&model)?;
        Self::with_segments(
            model,
            &file.config.tool_frame,
            file.config.constraint_frame,
            file.hybrid_segments(),
            file.trajectory(start)?,
            task_weight,
            damping_weight,
        )
    }
}

impl<R: CartesianReference> Controller for AhicController<R> {
    fn nv(&self) -> usize {
        self.model.nv()
    }

    fn torque(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        _x: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ControlError> {
        let nv = self.model.nv();
        check_len("tau", nv, tau.len())?;
        let s = self.tool_state(t, m)?;
        let target = self.target_acceleration(&s);
        let mut qdd = std::mem::take(&mut self.qdd);
        let solved = self.resolve(m, &s, &target, &mut qdd);
        self.qdd = qdd;
        solved?;
        let id = rnea(&self.model, &mut self.data, m.q, m.v, &self.qdd)?;
        tau.copy_from_slice(id.as_slice());
        self.add_friction_and_interaction(m.v, &s.force, tau);
        check_finite("AHIC torque", tau)
    }

    fn signal_names(&self) -> Vec<String> {
        Self::signal_names_of()
    }

    fn signals(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        _x: &[f64],
        out: &mut [f64],
    ) -> Result<(), ControlError> {
        let s = self.tool_state(t, m)?;
        Self::write_signals(&s, out)
    }
}
