//! The additional tasks of the AHIC configuration control (Patel & Shadpey 2005, §4.2,
//! §5.1, §5.2.3) on the 3-DOF planar arm (`models/planar3.urdf`, moving in the world x–z
//! plane): tool orientation, sphere avoidance and the damping of the self-motion.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use tether_constrained::{AxisSelection, ConstraintFrame, HybridTask};
use tether_control::{
    AhicController, ClosedLoop, CompliantPlant, ControlError, Impedance, LinkPoint, PostureTask,
    Sampling, SelfMotionDamping, SimulationLog, SimulationOptions, Sphere, SphereAvoidance,
    SpringDamperSurface, ToolOrientationTask,
};
use tether_rbd::Model;

const Q0: [f64; 3] = [0.8, -1.0, -0.9];

use tether_test_support::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

mod support;

fn planar3() -> Arc<Model> {
    support::model("planar3.urdf")
}

fn tip(model: &Model, q: &[f64]) -> Isometry3<f64> {
    support::placement(model, "tip", q)
}

fn impedance() -> Impedance {
    Impedance {
        mass: Vector6::repeat(1.0),
        damping: Vector6::repeat(40.0),
        stiffness: Vector6::repeat(400.0),
    }
}

fn free_space(model: &Arc<Model>) -> CompliantPlant {
    let surface = SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, -10.0),
        stiffness: 1e4,
        damping: 0.0,
    };
    CompliantPlant::new(Arc::clone(model), "tip", surface).unwrap()
}

/// The tip circles (radius 0.2 m, period 2 s) in the arm's plane, orientation untasked
/// (W_e = 0 on the rotation rows): one redundant degree of freedom.
type Reference = Box<dyn Fn(f64) -> (Isometry3<f64>, Vector6<f64>, Vector6<f64>)>;

fn circle(start: Isometry3<f64>) -> Reference {
    let c = start.translation.vector - Vector3::new(0.2, 0.0, 0.0);
    let w = std::f64::consts::PI;
    Box::new(move |t: f64| {
        let (s, co) = (w * t).sin_cos();
        let p = c + 0.2 * Vector3::new(co, 0.0, s);
        let v = 0.2 * w * Vector3::new(-s, 0.0, co);
        let a = -0.2 * w * w * Vector3::new(co, 0.0, s);
        (
            Isometry3::from_parts(Translation3::from(p), start.rotation),
            Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0),
            Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0),
        )
    })
}

fn position_only(model: &Arc<Model>, reference: Reference) -> AhicController<Reference> {
    AhicController::new(
        Arc::clone(model),
        "tip",
        HybridTask::new(
            ConstraintFrame::World(UnitQuaternion::identity()),
            AxisSelection::all_position(),
        ),
        impedance(),
        Vector6::zeros(),
        reference,
        Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0),
        &[1e-6; 3],
    )
    .unwrap()
}

fn run<C: tether_control::Controller>(model: &Arc<Model>, ctrl: C, t_end: f64) -> SimulationLog {
    let options = SimulationOptions {
        t_end,
        sampling: Sampling::ZeroOrderHold { rate_hz: 1000.0 },
        log_rate_hz: 50.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(free_space(model), ctrl, options).unwrap();
    sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap()
}

fn span(log: &SimulationLog, name: &str, from: f64) -> (f64, f64) {
    log.t
        .iter()
        .zip(log.column(name).unwrap())
        .filter(|(t, _)| **t >= from)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, x)| {
            (lo.min(x), hi.max(x))
        })
}

fn damping() -> SelfMotionDamping {
    SelfMotionDamping {
        kv: 10.0,
        weight: vec![1e-3; 3],
    }
}

fn joint(log: &SimulationLog, k: usize) -> [f64; 3] {
    let row = log.row(k);
    ["q_joint1", "q_joint2", "q_joint3"].map(|n| row[log.column_index(n).unwrap()])
}

#[test]
fn the_self_motion_stays_bounded_over_a_long_run_with_a_weak_posture() {
    // 120 s of a circle with the orientation untasked. The acceleration-level resolution
    // alone lets joint 3 wander along the self-motion (measured −1.89 to 2.35 rad in 60 s).
    // Velocity damping of the self-motion (K_v = 10, weight 1e−3) removes the fast part but
    // not a slow drift (the net self-motion a closed tool path leaves per period; measured
    // 0.02 rad per period at 120 s). A weak posture (K_p = 1, K_v = 10, weight 1e−3) gives the
    // self-motion an attractor: the joints settle on a periodic motion (measured change over
    // the last period 1.9e−7 rad at 120 s, 2e−14 rad at 300 s) at the same tool error (~1.6e−5 m).
    let model = planar3();
    let start = tip(&model, &Q0);
    let free = run(&model, position_only(&model, circle(start)), 60.0);
    let damped = run(
        &model,
        position_only(&model, circle(start))
            .with_self_motion_damping(damping())
            .unwrap(),
        120.0,
    );
    let held = run(
        &model,
        position_only(&model, circle(start))
            .with_posture(PostureTask {
                q0: Q0.to_vec(),
                kp: 1.0,
                kv: 10.0,
                weight: vec![1e-3; 3],
            })
            .unwrap(),
        120.0,
    );
    let (lo_free, hi_free) = span(&free, "q_joint3", 0.0);
    let (lo, hi) = span(&held, "q_joint3", 60.0);
    let period_change = |log: &SimulationLog| {
        // One circle period (2 s) is 100 log rows at 50 Hz.
        let n = log.len() - 1;
        let (a, b) = (joint(log, n), joint(log, n - 100));
        (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
    };
    let e = span(&held, "ahic_pose_error_x", 0.0);
    println!(
        "q3 free {lo_free:.3}..{hi_free:.3} (60 s); with posture {lo:.4}..{hi:.4} (60–120 s); change over the last period: damping {:e}, posture {:e} rad; e_x {e:?}",
        period_change(&damped),
        period_change(&held)
    );
    assert!(hi_free - lo_free > 2.0, "{lo_free} {hi_free}");
    assert!(hi - lo < 0.5, "{lo} {hi}");
    assert!(period_change(&held) < 1e-6, "{}", period_change(&held));
    assert!(period_change(&damped) < 0.1);
    assert!(e.0.abs().max(e.1.abs()) < 1e-4, "{e:?}");
}

#[test]
fn the_tool_orientation_task_holds_the_angle_the_tool_rows_leave_free() {
    // The same circle; the tool rows still ignore the rotation, the additional task holds the
    // start orientation with its own gains (K_p = 400, K_v = 40).
    let model = planar3();
    let start = tip(&model, &Q0);
    let free = run(&model, position_only(&model, circle(start)), 4.0);
    let held = run(
        &model,
        position_only(&model, circle(start))
            .with_tool_orientation(ToolOrientationTask {
                orientation: start.rotation,
                kp: 400.0,
                kv: 40.0,
                weight: Vector3::repeat(1.0),
            })
            .unwrap(),
        4.0,
    );
    let angle = |log: &SimulationLog| {
        let (lo, hi) = span(log, "ahic_pose_error_ry", 0.0);
        lo.abs().max(hi.abs())
    };
    let position = |log: &SimulationLog| {
        let (lo, hi) = span(log, "ahic_pose_error_x", 0.0);
        lo.abs().max(hi.abs())
    };
    println!(
        "max |e_ry|: {:e} rad free, {:e} rad held; max |e_x| {:e} / {:e} m",
        angle(&free),
        angle(&held),
        position(&free),
        position(&held)
    );
    assert!(angle(&free) > 0.1, "{}", angle(&free));
    // (measured 0.28 rad free, 1.5e−5 rad held, tool position error 1.1e−5 m)
    assert!(angle(&held) < 1e-3, "{}", angle(&held));
    assert!(position(&held) < 1e-4, "{}", position(&held));
}

fn elbow_clearance(model: &Model, log: &SimulationLog, sphere: &Sphere) -> f64 {
    (0..log.len())
        .map(|k| {
            let p = support::placement(model, "link2", &joint(log, k))
                .translation
                .vector;
            (p - sphere.center).norm() - sphere.radius
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn sphere_avoidance_keeps_the_elbow_out_of_a_sphere_on_its_path() {
    // The elbow (origin of link 2, on the unit circle about the base) swings between about
    // 44° and 59° while the tip circles; a sphere of radius 5 cm centred on that circle at 60°
    // is in its way. With the avoidance task (d_0 = 0.1 m) the redundancy keeps it out while
    // the tip still follows.
    let model = planar3();
    let start = tip(&model, &Q0);
    let angle = 60f64.to_radians();
    let sphere = Sphere {
        center: Vector3::new(angle.cos(), 0.0, angle.sin()),
        radius: 0.05,
    };
    let base = || {
        position_only(&model, circle(start))
            .with_self_motion_damping(damping())
            .unwrap()
    };
    let free = run(&model, base(), 6.0);
    let task = SphereAvoidance {
        points: vec![LinkPoint {
            frame: "link2".to_string(),
            offset: Vector3::zeros(),
        }],
        spheres: vec![sphere],
        influence: 0.1,
        kp: 400.0,
        kv: 40.0,
        weight: 1.0,
    };
    let avoided = run(&model, base().with_sphere_avoidance(task).unwrap(), 6.0);
    let (c_free, c_avoid) = (
        elbow_clearance(&model, &free, &sphere),
        elbow_clearance(&model, &avoided, &sphere),
    );
    let (lo, hi) = span(&avoided, "ahic_pose_error_x", 0.0);
    println!("min elbow clearance {c_free:.4} m without, {c_avoid:.4} m with the task; e_x {lo:e}..{hi:e} m");
    assert!(c_free < 0.0, "{c_free}");
    assert!(c_avoid > 0.0, "{c_avoid}");
    assert!(lo.abs().max(hi.abs()) < 1e-3);
}

#[test]
fn bad_additional_tasks_are_typed_errors() {
    let model = planar3();
    let start = tip(&model, &Q0);
    let ctrl = || position_only(&model, circle(start));
    assert!(matches!(
        ctrl().with_self_motion_damping(SelfMotionDamping {
            kv: 0.0,
            weight: vec![1.0; 3]
        }),
        Err(ControlError::InvalidGain { .. })
    ));
    assert!(matches!(
        ctrl().with_self_motion_damping(SelfMotionDamping {
            kv: 1.0,
            weight: vec![1.0; 2]
        }),
        Err(ControlError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        ctrl().with_tool_orientation(ToolOrientationTask {
            orientation: start.rotation,
            kp: 1.0,
            kv: -1.0,
            weight: Vector3::repeat(1.0),
        }),
        Err(ControlError::InvalidGain { .. })
    ));
    let spheres = |radius: f64, frame: &str| SphereAvoidance {
        points: vec![LinkPoint {
            frame: frame.to_string(),
            offset: Vector3::zeros(),
        }],
        spheres: vec![Sphere {
            center: Vector3::zeros(),
            radius,
        }],
        influence: 0.1,
        kp: 1.0,
        kv: 1.0,
        weight: 1.0,
    };
    assert!(matches!(
        ctrl().with_sphere_avoidance(spheres(0.0, "link2")),
        Err(ControlError::InvalidGain { .. })
    ));
    assert!(ctrl()
        .with_sphere_avoidance(spheres(0.1, "no_such_frame"))
        .is_err());
    assert!(ctrl().with_sphere_avoidance(spheres(0.1, "link2")).is_ok());
}

#[test]
fn the_cycle_with_every_additional_task_allocates_nothing() {
    use tether_control::{Controller, JointLimitAvoidance, Measurement};
    let model = planar3();
    let start = tip(&model, &Q0);
    let offset = Vector3::new(0.3, 0.0, 0.0);
    let point = support::placement(&model, "link2", &Q0) * nalgebra::Point3::from(offset);
    let mut ctrl = position_only(&model, circle(start))
        .with_self_motion_damping(damping())
        .unwrap()
        .with_tool_orientation(ToolOrientationTask {
            orientation: start.rotation,
            kp: 400.0,
            kv: 40.0,
            weight: Vector3::repeat(1.0),
        })
        .unwrap()
        .with_joint_limits(JointLimitAvoidance {
            lower: vec![-0.5; 3],
            upper: vec![0.5; 3],
            kp: 100.0,
            kv: 20.0,
            weight: vec![1.0; 3],
        })
        .unwrap()
        .with_sphere_avoidance(SphereAvoidance {
            points: vec![LinkPoint {
                frame: "link2".to_string(),
                offset,
            }],
            // The point is 5 cm from the sphere's surface: the pair is active.
            spheres: vec![Sphere {
                center: point.coords + Vector3::new(0.0, 0.0, 0.15),
                radius: 0.1,
            }],
            influence: 0.2,
            kp: 100.0,
            kv: 20.0,
            weight: 1.0,
        })
        .unwrap();
    let v = [0.2, -0.1, 0.3];
    let m = Measurement {
        q: &Q0,
        v: &v,
        lambda: None,
        wrench: None,
    };
    let mut tau = [0.0; 3];
    ctrl.torque(0.0, &m, &[], &mut tau).unwrap();
    let clearance = ctrl.last_sphere_clearance().unwrap();
    assert!((clearance - 0.05).abs() < 1e-12, "{clearance}");
    let before = allocations();
    for k in 0..50 {
        ctrl.torque(0.01 * k as f64, &m, &[], &mut tau).unwrap();
    }
    assert_eq!(allocations() - before, 0);
    assert!(tau.iter().all(|x| x.is_finite()));
}
