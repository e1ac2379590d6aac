//! Augmented hybrid impedance control (Patel & Shadpey 2005, ch. 5) on the 3-DOF planar arm
//! (`models/planar3.urdf`, moving in the world x–z plane) touching a compliant floor.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector6};
use tether_constrained::{AxisSelection, ConstraintFrame, HybridTask};
use tether_control::{
    AhicController, CartesianQuintic, CartesianReference, ClosedLoop, CompliantPlant, ControlError,
    Controller, Impedance, JointLimitAvoidance, Measurement, PostureTask, Sampling, SimulationLog,
    SimulationOptions, SpringDamperSurface,
};
use tether_rbd::Model;
use tether_test_support::{allocations, CountingAllocator};

mod support;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const Q0: [f64; 3] = [0.8, -1.0, -0.9];
/// Desired force the tool exerts on the floor (world z up): 20 N downwards.
const PUSH: f64 = -20.0;
const FLOOR_STIFFNESS: f64 = 1e4;

fn planar3() -> Arc<Model> {
    support::model("planar3.urdf")
}

fn tip(model: &Model, q: &[f64]) -> Isometry3<f64> {
    support::placement(model, "tip", q)
}

/// Every axis position-controlled, {C} world-aligned, no desired wrench.
fn position_controller<R: CartesianReference>(
    model: &Arc<Model>,
    reference: R,
    task_weight: Vector6<f64>,
    damping: f64,
) -> AhicController<R> {
    let task = HybridTask::new(
        ConstraintFrame::World(UnitQuaternion::identity()),
        AxisSelection::all_position(),
    );
    AhicController::new(
        Arc::clone(model),
        "tip",
        task,
        impedance(),
        Vector6::zeros(),
        reference,
        task_weight,
        &[damping; 3],
    )
    .unwrap()
}

/// Force along world z (the floor normal), position elsewhere; {C} fixed in the world.
fn floor_task() -> HybridTask {
    HybridTask::new(
        ConstraintFrame::World(UnitQuaternion::identity()),
        AxisSelection::force_along(2),
    )
}

/// M_d = 1; position axes K_d = 400, B_d = 40 (ζ = 1, ω = 20 rad/s); along the normal
/// B_d = 200, critical against the floor's 1e4 N/m (M_d δ̈ + B_d δ̇ + k δ = −F_d).
fn impedance() -> Impedance {
    Impedance {
        mass: Vector6::repeat(1.0),
        damping: Vector6::new(40.0, 40.0, 200.0, 40.0, 40.0, 40.0),
        stiffness: Vector6::repeat(400.0),
    }
}

/// The tool slides 0.4 m along −x in 2 s (quintic, rest to rest), orientation held.
fn slide(start: Isometry3<f64>) -> CartesianQuintic {
    let end = Isometry3::from_parts(
        Translation3::from(start.translation.vector - nalgebra::Vector3::new(0.4, 0.0, 0.0)),
        start.rotation,
    );
    CartesianQuintic::through(0.0, &[start, end], &[2.0]).unwrap()
}

fn floor_at(model: &Arc<Model>, z: f64) -> CompliantPlant {
    let surface = SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, z),
        stiffness: FLOOR_STIFFNESS,
        damping: 0.0,
    };
    CompliantPlant::new(Arc::clone(model), "tip", surface).unwrap()
}

fn controller_on(model: &Arc<Model>, task: HybridTask) -> AhicController<CartesianQuintic> {
    AhicController::new(
        Arc::clone(model),
        "tip",
        task,
        impedance(),
        Vector6::new(0.0, 0.0, PUSH, 0.0, 0.0, 0.0),
        slide(tip(model, &Q0)),
        Vector6::repeat(1.0),
        &[1e-6; 3],
    )
    .unwrap()
}

fn controller(model: &Arc<Model>) -> AhicController<CartesianQuintic> {
    controller_on(model, floor_task())
}

fn last(log: &SimulationLog, name: &str) -> f64 {
    *log.column(name).unwrap().last().unwrap()
}

fn max_abs(log: &SimulationLog, name: &str) -> f64 {
    log.column(name)
        .unwrap()
        .iter()
        .fold(0.0, |m: f64, x| m.max(x.abs()))
}

#[test]
fn the_force_along_the_normal_settles_at_the_desired_force_and_the_tool_follows_the_slide() {
    let model = planar3();
    let start = tip(&model, &Q0);
    let plant = floor_at(&model, start.translation.vector.z);
    let options = SimulationOptions {
        t_end: 3.0,
        sampling: Sampling::Continuous,
        log_rate_hz: 200.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(plant, controller(&model), options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    // The floor pushes the tool with +20 N along z: F = −w = F_d.
    let fz = last(&log, "fz");
    let force_error = last(&log, "ahic_force_error_z");
    println!("final fz {fz:.9} N, force error {force_error:e} N");
    // (measured |F − F_d| = 8e−12 N; 1e−6 N leaves room for the integrator tolerance)
    assert!((fz + PUSH).abs() < 1e-6, "final fz {fz}");
    assert!(force_error.abs() < 1e-6);
    // The force loop is M_d δ̈ + B_d δ̇ + k δ = 20 N, critically damped at 100 rad/s: settled
    // long before the slide ends; the penetration is 20 N / 1e4 N/m.
    let z = tip(
        &model,
        &[
            last(&log, "q_joint1"),
            last(&log, "q_joint2"),
            last(&log, "q_joint3"),
        ],
    )
    .translation
    .vector
    .z;
    assert!((start.translation.vector.z - z - 2e-3).abs() < 1e-9);
    // Frictionless floor: no tangential force, so the position-subspace error obeys
    // M_d ë + B_d ė + K_d e = 0 from e(0) = 0: it stays at the level of the DLS damping
    // W_v = 1e-6 during the whole slide and vanishes at rest.
    let ex = max_abs(&log, "ahic_pose_error_x");
    let ery = max_abs(&log, "ahic_pose_error_ry");
    let ex_end = last(&log, "ahic_pose_error_x").abs();
    println!("max |e_x| {ex:e} m, max |e_ry| {ery:e} rad, final |e_x| {ex_end:e} m");
    // (measured 7.3e−9 m and 8.4e−9 rad)
    assert!(ex < 1e-7 && ery < 1e-7, "e_x {ex}, e_ry {ery}");
    assert!(ex_end < 1e-8);
}

#[test]
fn the_position_subspace_yields_as_an_impedance_to_a_tangential_offset() {
    // A desired placement 5 cm off along x at t = 0 (the reference holds it): the x error
    // decays as the critically damped impedance e(t) = e0 (1 + ω t) e^{−ω t}, ω = 20 rad/s, in
    // free space (floor far below).
    let model = planar3();
    let start = tip(&model, &Q0);
    let target = Isometry3::from_parts(
        Translation3::from(start.translation.vector + nalgebra::Vector3::new(0.05, 0.0, 0.0)),
        start.rotation,
    );
    let reference = move |_t: f64| (target, Vector6::zeros(), Vector6::zeros());
    let ctrl = position_controller(&model, reference, Vector6::repeat(1.0), 1e-6);
    let options = SimulationOptions {
        t_end: 0.2,
        sampling: Sampling::Continuous,
        log_rate_hz: 1000.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(floor_at(&model, -10.0), ctrl, options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    let t = log.t.clone();
    let ex = log.column("ahic_pose_error_x").unwrap();
    let mut worst: f64 = 0.0;
    for (t, e) in t.iter().zip(&ex) {
        let want = 0.05 * (1.0 + 20.0 * t) * (-20.0 * t).exp();
        worst = worst.max((e - want).abs());
    }
    println!("worst deviation from the impedance response {worst:e} m");
    // The DLS damping (1e-6) is the only deviation from the exact second-order response.
    assert!(worst < 1e-6, "{worst}");
}

/// A 1-DOF redundancy: the tool task has x and z only (W_e = 0 on the rotation), a posture on
/// joint 3 pulls it to −2.0 rad, past a soft limit at −1.5 rad.
fn redundant(limits: bool) -> (f64, f64) {
    let model = planar3();
    let start = tip(&model, &Q0);
    let reference = move |_t: f64| (start, Vector6::zeros(), Vector6::zeros());
    let mut ctrl = position_controller(
        &model,
        reference,
        Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0),
        1e-6,
    )
    .with_posture(PostureTask {
        q0: vec![0.0, 0.0, -2.0],
        kp: 16.0,
        kv: 8.0,
        weight: vec![0.0, 0.0, 0.01],
    })
    .unwrap();
    if limits {
        ctrl = ctrl
            .with_joint_limits(JointLimitAvoidance {
                lower: vec![-2.5, -2.5, -1.5],
                upper: vec![2.5, 2.5, 2.5],
                kp: 400.0,
                kv: 40.0,
                weight: vec![1.0; 3],
            })
            .unwrap();
    }
    let options = SimulationOptions {
        t_end: 4.0,
        sampling: Sampling::ZeroOrderHold { rate_hz: 1000.0 },
        log_rate_hz: 1000.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(floor_at(&model, -10.0), ctrl, options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    let q3 = log.column("q_joint3").unwrap();
    let lowest = q3.iter().fold(f64::INFINITY, |m, &x| m.min(x));
    let tool = max_abs(&log, "ahic_pose_error_x").max(max_abs(&log, "ahic_pose_error_z"));
    (lowest, tool)
}

#[test]
fn joint_limit_avoidance_keeps_a_joint_at_its_soft_limit_against_the_posture() {
    let (free, tool_free) = redundant(false);
    let (held, tool_held) = redundant(true);
    println!("lowest q3: {free:.6} without, {held:.6} with the limit task; tool errors {tool_free:e}, {tool_held:e} m");
    // Without the task the posture takes joint 3 well past −1.5 rad.
    assert!(free < -1.9, "{free}");
    // With it the joint stops just past the soft limit (measured −1.5243 rad): the limit
    // task only starts once the joint crosses −1.5 rad with the speed the posture gave it,
    // and its critically damped 20 rad/s loop takes ~0.024 rad to stop it; the balance of the
    // two targets at rest, 0.01·16·(−2 − q) = 1·400·(q + 1.5), is 2e−4 rad beyond.
    assert!(held > -1.53, "{held}");
    // The redundancy lets the tool hold its place while joint 3 stops (measured 9.4e−6 m;
    // the free case, where the arm folds far, reaches 2.3e−2 m).
    assert!(tool_held < 1e-4, "{tool_held}");
}

#[test]
fn torque_allocates_nothing_after_construction() {
    let model = planar3();
    let mut ctrl = controller(&model)
        .with_joint_limits(JointLimitAvoidance {
            lower: vec![-1.0; 3],
            upper: vec![1.0; 3],
            kp: 100.0,
            kv: 20.0,
            weight: vec![1.0; 3],
        })
        .unwrap()
        .with_posture(PostureTask {
            q0: Q0.to_vec(),
            kp: 1.0,
            kv: 2.0,
            weight: vec![0.01; 3],
        })
        .unwrap()
        .with_friction(&[0.1; 3], &[0.2; 3])
        .unwrap();
    let wrench = Vector6::new(0.0, 0.0, 15.0, 0.0, 0.0, 0.0);
    let mut tau = [0.0; 3];
    let v = [0.3, -0.2, 0.5];
    let m = Measurement {
        q: &Q0,
        v: &v,
        lambda: None,
        wrench: Some(&wrench),
    };
    ctrl.torque(0.0, &m, &[], &mut tau).unwrap();
    let before = allocations();
    for k in 0..50 {
        let t = 0.04 * k as f64;
        // Joint 2 and 3 past their soft limits: the limit task is active.
        let q = [Q0[0] + 0.01 * k as f64, -1.2, -1.1];
        let m = Measurement {
            q: &q,
            v: &v,
            lambda: None,
            wrench: Some(&wrench),
        };
        ctrl.torque(t, &m, &[], &mut tau).unwrap();
    }
    assert_eq!(allocations() - before, 0);
    assert!(tau.iter().all(|x| x.is_finite()));
}

#[test]
fn bad_gains_weights_and_lengths_are_typed_errors() {
    let model = planar3();
    let start = tip(&model, &Q0);
    let build = |imp: Impedance, we: Vector6<f64>, wv: &[f64]| {
        AhicController::new(
            Arc::clone(&model),
            "tip",
            floor_task(),
            imp,
            Vector6::zeros(),
            slide(start),
            we,
            wv,
        )
    };
    let ones = Vector6::repeat(1.0);
    let good = impedance();
    for (name, bad) in [
        (
            "M_d",
            Impedance {
                mass: Vector6::new(1.0, 0.0, 1.0, 1.0, 1.0, 1.0),
                ..good
            },
        ),
        (
            "M_d",
            Impedance {
                mass: Vector6::repeat(f64::NAN),
                ..good
            },
        ),
        (
            "B_d",
            Impedance {
                damping: Vector6::new(1.0, 1.0, -1.0, 1.0, 1.0, 1.0),
                ..good
            },
        ),
        (
            "K_d",
            Impedance {
                stiffness: Vector6::new(0.0, 1.0, 1.0, 1.0, 1.0, 1.0),
                ..good
            },
        ),
        (
            "K_d",
            Impedance {
                stiffness: Vector6::repeat(f64::INFINITY),
                ..good
            },
        ),
    ] {
        match build(bad, ones, &[1e-6; 3]) {
            Err(ControlError::InvalidGain { name: got, .. }) => assert_eq!(got, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    // K_d = 0 on the force axis (z) is allowed: it is not used there.
    let zero_on_force = Impedance {
        stiffness: Vector6::new(1.0, 1.0, 0.0, 1.0, 1.0, 1.0),
        ..good
    };
    assert!(build(zero_on_force, ones, &[1e-6; 3]).is_ok());
    for wv in [
        [0.0, 1e-6, 1e-6],
        [1e-6, -1.0, 1e-6],
        [f64::NAN, 1e-6, 1e-6],
    ] {
        assert!(matches!(
            build(good, ones, &wv),
            Err(ControlError::InvalidGain { name: "W_v", .. })
        ));
    }
    assert!(matches!(
        build(good, -ones, &[1e-6; 3]),
        Err(ControlError::InvalidGain { name: "W_e", .. })
    ));
    assert!(matches!(
        build(good, ones, &[1e-6; 2]),
        Err(ControlError::DimensionMismatch { what: "W_v", .. })
    ));
    let ctrl = || build(good, ones, &[1e-6; 3]).unwrap();
    assert!(matches!(
        ctrl().with_posture(PostureTask {
            q0: vec![0.0; 2],
            kp: 1.0,
            kv: 1.0,
            weight: vec![1.0; 3]
        }),
        Err(ControlError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        ctrl().with_joint_limits(JointLimitAvoidance {
            lower: vec![1.0; 3],
            upper: vec![0.0; 3],
            kp: 1.0,
            kv: 1.0,
            weight: vec![1.0; 3]
        }),
        Err(ControlError::InvalidOption { .. })
    ));
    assert!(matches!(
        ctrl().with_joint_limits(JointLimitAvoidance {
            lower: vec![-1.0; 3],
            upper: vec![1.0; 3],
            kp: 0.0,
            kv: 1.0,
            weight: vec![1.0; 3]
        }),
        Err(ControlError::InvalidGain { .. })
    ));
    assert!(matches!(
        ctrl().with_friction(&[0.1; 3], &[-0.1; 3]),
        Err(ControlError::InvalidGain { .. })
    ));
    // Evaluation: wrong lengths, non-finite state, missing wrench with a force axis.
    let mut c = ctrl();
    let w = Vector6::zeros();
    let mut tau = [0.0; 3];
    let short = Measurement {
        q: &Q0[..2],
        v: &[0.0; 3],
        lambda: None,
        wrench: Some(&w),
    };
    assert!(matches!(
        c.torque(0.0, &short, &[], &mut tau),
        Err(ControlError::DimensionMismatch { .. })
    ));
    let nan = Measurement {
        q: &Q0,
        v: &[0.0, f64::NAN, 0.0],
        lambda: None,
        wrench: Some(&w),
    };
    assert!(matches!(
        c.torque(0.0, &nan, &[], &mut tau),
        Err(ControlError::NonFinite { .. })
    ));
    let ok = Measurement {
        q: &Q0,
        v: &[0.0; 3],
        lambda: None,
        wrench: Some(&w),
    };
    assert!(matches!(
        c.torque(0.0, &ok, &[], &mut [0.0; 2]),
        Err(ControlError::DimensionMismatch { .. })
    ));
    let blind = Measurement {
        q: &Q0,
        v: &[0.0; 3],
        lambda: None,
        wrench: None,
    };
    assert!(matches!(
        c.torque(0.0, &blind, &[], &mut tau),
        Err(ControlError::MissingMeasurement { .. })
    ));
}

#[test]
fn near_the_stretched_singularity_the_damped_least_squares_keeps_the_acceleration_bounded() {
    // q = (0, 1e−3, 0) all but stretches the arm along x: the smallest singular value of the
    // in-plane J is about 1e−3. A desired point 0.1 m back along x and 0.1 m up asks for
    // |ẍ_c| = K_d · 0.14 = 57 m/s². Per singular direction the DLS gives
    // σ u / (σ² + W_v) ≤ u / (2 sqrt(W_v)): with W_v = 1e−4 at most 50 |ẍ_c| < 3000; with
    // W_v = 1e−12 (practically undamped) the same solve returns ~u / σ.
    let model = planar3();
    let q = [0.0, 1e-3, 0.0];
    let start = tip(&model, &q);
    let target = Isometry3::from_parts(
        Translation3::from(start.translation.vector + nalgebra::Vector3::new(-0.1, 0.0, 0.1)),
        start.rotation,
    );
    let reference = move |_t: f64| (target, Vector6::zeros(), Vector6::zeros());
    let manipulability_at = |q: &[f64; 3]| {
        let mut c = controller(&model);
        let m = Measurement {
            q,
            v: &[0.0; 3],
            lambda: None,
            wrench: Some(&Vector6::zeros()),
        };
        c.torque(0.0, &m, &[], &mut [0.0; 3]).unwrap();
        c.last_manipulability()
    };
    // The product of J's singular values (the in-plane ones; the other rows are zero) falls
    // with sin q₂ of the stretched arm: 1.0e−3 at q₂ = 1e−3 against 0.84 at the bent start.
    let (stretched, bent) = (manipulability_at(&q), manipulability_at(&Q0));
    println!("manipulability {stretched:e} stretched, {bent:e} at the start");
    assert!(
        stretched.is_finite() && stretched < 1e-2 * bent,
        "{stretched:e} {bent:e}"
    );
    let norm_with = |wv: f64| {
        let mut c = position_controller(&model, reference, Vector6::repeat(1.0), wv);
        let mut tau = [0.0; 3];
        let m = Measurement {
            q: &q,
            v: &[0.0; 3],
            lambda: None,
            wrench: None,
        };
        c.torque(0.0, &m, &[], &mut tau).unwrap();
        assert!(tau.iter().all(|x| x.is_finite()));
        let qdd = c.last_acceleration();
        assert!(qdd.iter().all(|x| x.is_finite()));
        qdd.iter().map(|x| x * x).sum::<f64>().sqrt()
    };
    let damped = norm_with(1e-4);
    let undamped = norm_with(1e-12);
    println!("|q̈| {damped:e} with W_v = 1e-4, {undamped:e} with W_v = 1e-12");
    assert!(damped < 3000.0, "{damped}");
    assert!(undamped > 10.0 * damped, "{undamped}");
}

#[test]
fn the_7_dof_panda_runs_the_same_controller_against_a_floor() {
    // Any nv ≥ 6: the Panda (7 joints, `ee` frame), all six axes tasked (force along the
    // floor normal, position and orientation elsewhere), a posture at the start with weight
    // 0.01 on the one redundant direction, a 0.1 m slide along y in 1 s, F_d = −10 N along z.
    let model = support::model("panda.urdf");
    let q0 = support::PANDA_HOME;
    let start = support::placement(&model, "ee", &q0);
    let end = Isometry3::from_parts(
        Translation3::from(start.translation.vector + nalgebra::Vector3::new(0.0, 0.1, 0.0)),
        start.rotation,
    );
    let reference = CartesianQuintic::through(0.0, &[start, end], &[1.0]).unwrap();
    let ctrl = AhicController::new(
        Arc::clone(&model),
        "ee",
        floor_task(),
        impedance(),
        Vector6::new(0.0, 0.0, -10.0, 0.0, 0.0, 0.0),
        reference,
        Vector6::repeat(1.0),
        &[1e-6; 7],
    )
    .unwrap()
    .with_posture(PostureTask {
        q0: q0.to_vec(),
        kp: 4.0,
        kv: 4.0,
        weight: vec![0.01; 7],
    })
    .unwrap();
    let surface = SpringDamperSurface {
        world_from_surface: Isometry3::translation(0.0, 0.0, start.translation.vector.z),
        stiffness: FLOOR_STIFFNESS,
        damping: 0.0,
    };
    let plant = CompliantPlant::new(Arc::clone(&model), "ee", surface).unwrap();
    let options = SimulationOptions {
        t_end: 2.0,
        sampling: Sampling::Continuous,
        log_rate_hz: 200.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(plant, ctrl, options).unwrap();
    let log = sim.run(&q0, &[0.0; 7]).map_err(|f| f.error).unwrap();
    let force_error = last(&log, "ahic_force_error_z");
    let ey = max_abs(&log, "ahic_pose_error_y");
    let eo = [
        "ahic_pose_error_rx",
        "ahic_pose_error_ry",
        "ahic_pose_error_rz",
    ]
    .iter()
    .fold(0.0_f64, |m, n| m.max(max_abs(&log, n)));
    println!("Panda: final fz {}, force error {force_error:e} N, max |e_y| {ey:e} m, max |e_o| {eo:e} rad", last(&log, "fz"));
    // Configuration control weighs the tasks, it does not project the posture into the null
    // space: the 7 posture rows cannot all hold with the 6 tool rows, so at rest
    // `J_eᵀ W_e ẍ_c = −W_c K_p (q_0 − q)` and the force keeps a small offset (measured
    // 9.2e−4 N), the slide a small lag (max |e_y| 2.2e−4 m, max |e_o| 5.0e−5 rad). The
    // bounds are about twice the measured values.
    assert!(force_error.abs() < 2e-3, "{force_error}");
    assert!(ey < 5e-4 && eo < 1e-4, "{ey} {eo}");
}

#[test]
fn a_constraint_frame_moving_with_the_tool_gives_the_same_contact() {
    // {C} attached to the tool with R_TC = R_WT(q0)⁻¹: world-aligned at the start, and it
    // stays so while the impedance holds the tool's orientation (max |e_ry| ~1e−8 rad above).
    // The force axis is then the floor normal again and the contact settles as with the
    // world-fixed frame (measured |F − F_d| printed; the bound as in the world-frame test).
    let model = planar3();
    let start = tip(&model, &Q0);
    let task = HybridTask::new(
        ConstraintFrame::Tool(start.rotation.inverse()),
        AxisSelection::force_along(2),
    );
    let options = SimulationOptions {
        t_end: 3.0,
        sampling: Sampling::Continuous,
        log_rate_hz: 200.0,
        ..Default::default()
    };
    let plant = floor_at(&model, start.translation.vector.z);
    let mut sim = ClosedLoop::new(plant, controller_on(&model, task), options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    let fz = last(&log, "fz");
    let ex = max_abs(&log, "ahic_pose_error_x");
    println!("tool frame: final fz {fz:.9} N, max |e_x| {ex:e} m");
    assert!((fz + PUSH).abs() < 1e-6, "final fz {fz}");
    assert!(ex < 1e-7, "{ex}");
}

#[test]
fn a_target_outside_the_workspace_is_no_nan() {
    // A reference closure is not checked against the workspace (a task file is:
    // `TaskFile::check_reach`). Documented behaviour for a target 5 m away (reach 3 m): the
    // damped least squares keeps every q̈ finite through the stretched singularity, but the
    // impedance asks for K_d · 2 m of acceleration there and the arm swings through it
    // violently (measured joint speeds up to 58 rad/s); the run ends with every logged value
    // finite.
    let model = planar3();
    let start = tip(&model, &Q0);
    let target = Isometry3::from_parts(Translation3::new(5.0, 0.0, 0.0), start.rotation);
    let reference = move |_t: f64| (target, Vector6::zeros(), Vector6::zeros());
    let ctrl = position_controller(
        &model,
        reference,
        Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0),
        1e-3,
    );
    let options = SimulationOptions {
        t_end: 5.0,
        sampling: Sampling::ZeroOrderHold { rate_hz: 1000.0 },
        log_rate_hz: 100.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(floor_at(&model, -10.0), ctrl, options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    assert!(log.values.iter().all(|x| x.is_finite()));
    let speed = ["v_joint1", "v_joint2", "v_joint3"]
        .iter()
        .map(|n| max_abs(&log, n))
        .fold(0.0, f64::max);
    let ex = log.column("ahic_pose_error_x").unwrap();
    let closest = ex.iter().fold(f64::INFINITY, |m: f64, x| m.min(*x));
    println!("max joint speed {speed:.1} rad/s, closest approach e_x {closest:.4} m");
    // The tip never gets closer than the reach allows.
    assert!(closest >= 2.0 - 1e-9, "{closest}");
}
