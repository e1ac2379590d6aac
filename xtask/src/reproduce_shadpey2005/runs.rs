//! The closed-loop runs of the reproduction (Patel & Shadpey 2005, §4.3.4.3 and ch. 5): the set-up
//! of the planar 3-DOF arm and of the 7-DOF Panda, the controllers of each run and the
//! simulations. Every choice is documented in docs/reproductions/shadpey2005.md.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_4, FRAC_PI_6};
use std::sync::Arc;

use nalgebra::{Isometry3, Vector3, Vector6};
use tether_constrained::AxisSelection;
use tether_control::{
    AdaptationGains, AdaptiveAhicController, AhicController, CartesianQuintic, ClosedLoop,
    CompliantPlant, Controller, ForceNoise, JointLimitAvoidance, PostureTask, Sampling,
    SelfMotionDamping, Sensed, SensorModel, SimulationLog, SimulationOptions, TaskFile,
    ToolOrientationTask,
};
use tether_rbd::{forward_kinematics, frame_placement, BodyId, Data, Inertia, Model};

/// The start of `planar3_surface.toml`: tip at (1, 1), link 3 horizontal, touching the wall.
pub const PLANAR3_Q0: [f64; 3] = [FRAC_PI_6, 2.0 * FRAC_PI_3, -5.0 * FRAC_PI_6];

/// The Panda's home pose, the start of the wiping task.
pub const PANDA_Q0: [f64; 7] = [
    0.0,
    -FRAC_PI_4,
    0.0,
    -3.0 * FRAC_PI_4,
    0.0,
    FRAC_PI_2,
    FRAC_PI_4,
];

/// Scale of the plant's link inertial parameters against the controller's model in the
/// adaptive runs (links 1, 2, 3).
pub const PLANT_SCALE: [f64; 3] = [1.0, 1.3, 1.6];

/// W_e on the tool's translation only (rotation untasked).
pub const W_E_TRANSLATION: [f64; 6] = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0];

/// W_v (every joint).
pub const W_V: f64 = 1e-6;

/// Tool-orientation task of the planar runs: K_p, K_v (the task file's rotational impedance
/// K/M = 60/0.1, B/M = 5/0.1) and the weight per world axis.
pub const ORIENTATION_KP: f64 = 600.0;
/// See [`ORIENTATION_KP`].
pub const ORIENTATION_KV: f64 = 50.0;
/// See [`ORIENTATION_KP`].
pub const ORIENTATION_WEIGHT: f64 = 1.0;

/// Self-motion damping of the planar run without the orientation task: K_v and the weight per
/// joint.
pub const SELF_MOTION_KV: f64 = 2.0;
/// See [`SELF_MOTION_KV`].
pub const SELF_MOTION_WEIGHT: f64 = 1e-3;

/// Adaptive law: Λ (every axis of {C}), K_D (every joint), Γ (every parameter).
pub const LAMBDA: f64 = 20.0;
/// See [`LAMBDA`].
pub const KD: f64 = 30.0;
/// See [`LAMBDA`].
pub const GAMMA: f64 = 2.0;

/// Uniform force noise bound of the noise run (N), its seed and the controller rate (Hz).
pub const NOISE_BOUND: f64 = 15.0;
/// See [`NOISE_BOUND`].
pub const NOISE_SEED: u64 = 7;
/// See [`NOISE_BOUND`].
pub const SAMPLED_RATE_HZ: f64 = 1000.0;

/// Panda: the joint driven towards a target past its URDF limit by a posture task (index in v),
/// the target (rad), and the posture gains and weight.
pub const PANDA_POSTURE_JOINT: usize = 2;
/// See [`PANDA_POSTURE_JOINT`].
pub const PANDA_POSTURE_TARGET: f64 = 2.0;
/// See [`PANDA_POSTURE_JOINT`].
pub const PANDA_POSTURE_KP: f64 = 1.0;
/// See [`PANDA_POSTURE_JOINT`].
pub const PANDA_POSTURE_KV: f64 = 2.0;
/// See [`PANDA_POSTURE_JOINT`].
pub const PANDA_POSTURE_WEIGHT: f64 = 0.01;

/// Panda joint-limit avoidance: soft limits this far inside the URDF limits (rad), K_p, K_v and
/// the weight per joint.
pub const SOFT_LIMIT_MARGIN: f64 = 0.2;
/// See [`SOFT_LIMIT_MARGIN`].
pub const LIMIT_KP: f64 = 100.0;
/// See [`SOFT_LIMIT_MARGIN`].
pub const LIMIT_KV: f64 = 20.0;
/// See [`SOFT_LIMIT_MARGIN`].
pub const LIMIT_WEIGHT: f64 = 1.0;

/// Log rate (Hz).
pub const LOG_RATE_HZ: f64 = 200.0;

/// Simulated time after the planar task file's end (s).
pub const PLANAR3_TAIL: f64 = 4.0;
/// Simulated time after the Panda task file's end (s).
pub const PANDA_TAIL: f64 = 1.0;

/// The six runs, in the order of `summary.json`.
pub const RUN_NAMES: [&str; 6] = [
    "planar3_ahic",
    "planar3_ahic_orientation",
    "planar3_adaptive",
    "planar3_adaptive_noise",
    "panda_ahic_joint_limits",
    "panda_ahic_no_joint_limit_task",
];

/// The supplementary run of the report: `planar3_ahic` without the self-motion damping.
pub const UNDAMPED_RUN: &str = "planar3_ahic_undamped";

/// The folder of the models (`models/`).
pub fn models_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../models")
}

fn load(name: &str) -> Result<Arc<Model>, String> {
    let path = models_dir().join(name);
    Model::from_urdf_file(&path)
        .map(Arc::new)
        .map_err(|e| format!("loading {}: {e}", path.display()))
}

fn task(name: &str) -> Result<TaskFile, String> {
    let path = models_dir().join("tasks").join(name);
    TaskFile::read(&path).map_err(|e| format!("reading {}: {e}", path.display()))
}

/// The tool placement at q.
pub fn tool_pose(model: &Model, frame: &str, q: &[f64]) -> Result<Isometry3<f64>, String> {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q, None, None).map_err(|e| e.to_string())?;
    let id = model.frame_id(frame).map_err(|e| e.to_string())?;
    Ok(frame_placement(model, &data, id))
}

/// The URDF position limits (lower, upper) of every joint, in v order.
pub fn joint_limits(model: &Model) -> (Vec<f64>, Vec<f64>) {
    (1..=model.nbodies())
        .map(|b| {
            let p = model.joint_properties(BodyId(b));
            (p.lower, p.upper)
        })
        .unzip()
}

/// Joint names in v order (the `q_<joint>` columns).
pub fn joint_names(model: &Model) -> Vec<String> {
    (1..=model.nbodies())
        .map(|b| model.joint_name(BodyId(b)).to_string())
        .collect()
}

/// The plant of the adaptive runs: link inertial parameters scaled by [`PLANT_SCALE`].
pub fn heavier(model: &Model) -> Arc<Model> {
    Arc::new(model.with_modified_inertias(|b: BodyId, i: &Inertia| {
        let scale = if b.0 >= 1 && b.0 <= 3 {
            PLANT_SCALE[b.0 - 1]
        } else {
            1.0
        };
        Inertia::from_parameters(&i.to_parameters().map(|p| p * scale))
    }))
}

/// What an experiment is: robot, task file, start and plant.
#[derive(Debug, Clone)]
pub struct Setup {
    /// The controller's model.
    pub model: Arc<Model>,
    /// The plant's model (the same or heavier).
    pub truth: Arc<Model>,
    /// The task.
    pub file: TaskFile,
    /// The task file's name under `models/tasks/`.
    pub file_name: &'static str,
    /// q(0) (v(0) = 0).
    pub q0: Vec<f64>,
    /// Simulated time (s).
    pub t_end: f64,
}

impl Setup {
    /// The planar arm on `planar3_surface.toml`; `heavier_plant` scales the plant's links.
    ///
    /// # Errors
    /// A model or task file that fails to load.
    pub fn planar3(heavier_plant: bool) -> Result<Self, String> {
        let model = load("planar3.urdf")?;
        let truth = if heavier_plant {
            heavier(&model)
        } else {
            Arc::clone(&model)
        };
        let file = task("planar3_surface.toml")?;
        let t_end = file.duration() + PLANAR3_TAIL;
        Ok(Self {
            model,
            truth,
            file,
            file_name: "planar3_surface.toml",
            q0: PLANAR3_Q0.to_vec(),
            t_end,
        })
    }

    /// The Panda on `panda_wiping.toml`, plant = model.
    ///
    /// # Errors
    /// A model or task file that fails to load.
    pub fn panda() -> Result<Self, String> {
        let model = load("panda.urdf")?;
        let file = task("panda_wiping.toml")?;
        let t_end = file.duration() + PANDA_TAIL;
        Ok(Self {
            truth: Arc::clone(&model),
            model,
            file,
            file_name: "panda_wiping.toml",
            q0: PANDA_Q0.to_vec(),
            t_end,
        })
    }

    /// The tool pose at q(0).
    ///
    /// # Errors
    /// Model errors.
    pub fn start_pose(&self) -> Result<Isometry3<f64>, String> {
        tool_pose(&self.model, &self.file.config.tool_frame, &self.q0)
    }

    /// The AHIC of the task file from the start pose with W_e and W_v = [`W_V`].
    ///
    /// # Errors
    /// Controller errors.
    pub fn ahic(&self, w_e: [f64; 6]) -> Result<AhicController<CartesianQuintic>, String> {
        let nv = self.model.nv();
        AhicController::from_task_file(
            Arc::clone(&self.model),
            &self.file,
            &self.start_pose()?,
            Vector6::from(w_e),
            &vec![W_V; nv],
        )
        .map_err(|e| e.to_string())
    }

    /// The selection of every segment (force flags per axis of {C}) and its desired wrench.
    pub fn segments(&self) -> Vec<([bool; 6], Vector6<f64>)> {
        self.file
            .segments
            .iter()
            .map(|s| (AxisSelection::force_flags(&s.selection), s.force))
            .collect()
    }

    fn plant(&self) -> Result<CompliantPlant, String> {
        let surface = self
            .file
            .config
            .environment
            .clone()
            .ok_or(format!("{} has no environment", self.file_name))?;
        CompliantPlant::new(
            Arc::clone(&self.truth),
            &self.file.config.tool_frame,
            surface,
        )
        .map_err(|e| e.to_string())
    }
}

/// The tool orientation held at the start (planar runs).
///
/// # Errors
/// Model errors.
pub fn hold_start_orientation(setup: &Setup) -> Result<ToolOrientationTask, String> {
    Ok(ToolOrientationTask {
        orientation: setup.start_pose()?.rotation,
        kp: ORIENTATION_KP,
        kv: ORIENTATION_KV,
        weight: Vector3::repeat(ORIENTATION_WEIGHT),
    })
}

/// The adaptation gains of the planar runs: Λ, K_D, Γ and â(0) = the controller's model.
pub fn adaptation_gains(model: &Model) -> AdaptationGains {
    let initial = AdaptationGains::parameters_of(model, None);
    AdaptationGains {
        lambda: Vector6::repeat(LAMBDA),
        kd: vec![KD; model.nv()],
        gamma: vec![GAMMA; initial.len()],
        initial_parameters: initial,
        friction: false,
    }
}

/// The adaptive AHIC with the tool-orientation task (W_e on the translation).
///
/// # Errors
/// Controller errors.
pub fn planar3_adaptive(setup: &Setup) -> Result<AdaptiveAhicController<CartesianQuintic>, String> {
    setup
        .ahic(W_E_TRANSLATION)?
        .with_tool_orientation(hold_start_orientation(setup)?)
        .map_err(|e| e.to_string())?
        .adaptive(adaptation_gains(&setup.model))
        .map_err(|e| e.to_string())
}

/// The posture task on [`PANDA_POSTURE_JOINT`] alone.
pub fn panda_posture() -> PostureTask {
    let mut q0 = PANDA_Q0.to_vec();
    q0[PANDA_POSTURE_JOINT] = PANDA_POSTURE_TARGET;
    let mut weight = vec![0.0; 7];
    weight[PANDA_POSTURE_JOINT] = PANDA_POSTURE_WEIGHT;
    PostureTask {
        q0,
        kp: PANDA_POSTURE_KP,
        kv: PANDA_POSTURE_KV,
        weight,
    }
}

/// Joint-limit avoidance with soft limits [`SOFT_LIMIT_MARGIN`] inside the URDF limits.
pub fn panda_limits(model: &Model) -> JointLimitAvoidance {
    let (lower, upper) = joint_limits(model);
    JointLimitAvoidance {
        lower: lower.iter().map(|l| l + SOFT_LIMIT_MARGIN).collect(),
        upper: upper.iter().map(|u| u - SOFT_LIMIT_MARGIN).collect(),
        kp: LIMIT_KP,
        kv: LIMIT_KV,
        weight: vec![LIMIT_WEIGHT; model.nv()],
    }
}

/// The Panda AHIC (all six tool axes) with the posture, with or without the joint-limit task.
///
/// # Errors
/// Controller errors.
pub fn panda_ahic(
    setup: &Setup,
    joint_limit_task: bool,
) -> Result<AhicController<CartesianQuintic>, String> {
    let c = setup
        .ahic([1.0; 6])?
        .with_posture(panda_posture())
        .map_err(|e| e.to_string())?;
    if joint_limit_task {
        c.with_joint_limits(panda_limits(&setup.model))
            .map_err(|e| e.to_string())
    } else {
        Ok(c)
    }
}

/// One simulated run.
#[derive(Debug, Clone)]
pub struct Run {
    /// Name (a key of `summary.json`).
    pub name: &'static str,
    /// The log (200 Hz).
    pub log: SimulationLog,
    /// Accepted steps, rejected steps, right-hand-side evaluations.
    pub work: (usize, usize, usize),
    /// Wall time of the simulation (s).
    pub wall_s: f64,
    /// Controller execution.
    pub sampling: Sampling,
    /// The experiment.
    pub setup: Setup,
    /// For adaptive runs: offsets of q̇_r and â in x_c, parameter count.
    pub adaptive: Option<(usize, usize, usize)>,
}

fn simulate<C: Controller>(
    name: &'static str,
    setup: &Setup,
    controller: C,
    sampling: Sampling,
    adaptive: Option<(usize, usize, usize)>,
) -> Result<Run, String> {
    let options = SimulationOptions {
        t_end: setup.t_end,
        sampling,
        log_rate_hz: LOG_RATE_HZ,
        ..Default::default()
    };
    let mut cl =
        ClosedLoop::new(setup.plant()?, controller, options).map_err(|e| format!("{name}: {e}"))?;
    let v0 = vec![0.0; setup.q0.len()];
    let start = std::time::Instant::now();
    let log = cl
        .run(&setup.q0, &v0)
        .map_err(|f| format!("{name}: {} (at t = {:?})", f.error, f.partial.t.last()))?;
    let wall_s = start.elapsed().as_secs_f64();
    let s = cl.stats();
    Ok(Run {
        name,
        log,
        work: (s.steps, s.rejected_steps, s.f_evals),
        wall_s,
        sampling,
        setup: setup.clone(),
        adaptive,
    })
}

/// Runs one of [`RUN_NAMES`] or [`UNDAMPED_RUN`].
///
/// # Errors
/// Set-up and simulation errors; an unknown name.
pub fn run(name: &'static str) -> Result<Run, String> {
    match name {
        "planar3_ahic" => {
            let s = Setup::planar3(false)?;
            let c = s
                .ahic(W_E_TRANSLATION)?
                .with_self_motion_damping(SelfMotionDamping {
                    kv: SELF_MOTION_KV,
                    weight: vec![SELF_MOTION_WEIGHT; 3],
                })
                .map_err(|e| e.to_string())?;
            simulate(name, &s, c, Sampling::Continuous, None)
        }
        "planar3_ahic_undamped" => {
            let s = Setup::planar3(false)?;
            let c = s.ahic(W_E_TRANSLATION)?;
            simulate(name, &s, c, Sampling::Continuous, None)
        }
        "planar3_ahic_orientation" => {
            let s = Setup::planar3(false)?;
            let c = s
                .ahic(W_E_TRANSLATION)?
                .with_tool_orientation(hold_start_orientation(&s)?)
                .map_err(|e| e.to_string())?;
            simulate(name, &s, c, Sampling::Continuous, None)
        }
        "planar3_adaptive" => {
            let s = Setup::planar3(true)?;
            let c = planar3_adaptive(&s)?;
            let off = (
                c.reference_velocity_offset(),
                c.parameter_offset(),
                c.parameter_count(),
            );
            simulate(name, &s, c, Sampling::Continuous, Some(off))
        }
        "planar3_adaptive_noise" => {
            let s = Setup::planar3(true)?;
            let c = planar3_adaptive(&s)?;
            let off = (
                c.reference_velocity_offset(),
                c.parameter_offset(),
                c.parameter_count(),
            );
            let sensor = SensorModel {
                noise: ForceNoise::Uniform { bound: NOISE_BOUND },
                seed: NOISE_SEED,
                wrench_noise_components: [true, true, true, false, false, false],
                ..Default::default()
            };
            let c = Sensed::new(c, sensor, 0).map_err(|e| e.to_string())?;
            let sampling = Sampling::ZeroOrderHold {
                rate_hz: SAMPLED_RATE_HZ,
            };
            simulate(name, &s, c, sampling, Some(off))
        }
        "panda_ahic_joint_limits" | "panda_ahic_no_joint_limit_task" => {
            let s = Setup::panda()?;
            let c = panda_ahic(&s, name == "panda_ahic_joint_limits")?;
            simulate(name, &s, c, Sampling::Continuous, None)
        }
        other => Err(format!("unknown run {other}")),
    }
}
