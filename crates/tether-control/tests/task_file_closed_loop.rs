//! Task files run in closed loop (Patel & Shadpey 2005, §5.2.1): `AhicController::from_task_file`
//! switches selection, impedance and force at the segment boundaries and follows the
//! Cartesian quintic through the targets, on the plant of the file's environment.

use std::sync::Arc;

use nalgebra::{Isometry3, Vector6};
use tether_control::{
    AhicController, ClosedLoop, CompliantPlant, ControlError, PostureTask, Sampling, SimulationLog,
    SimulationOptions, TaskFile,
};
use tether_rbd::Model;

mod support;
use support::{model_path as path, placement as start_pose};

/// The value of `name` at the log row closest to t.
fn at(log: &SimulationLog, name: &str, t: f64) -> f64 {
    let k = log
        .t
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs()))
        .unwrap()
        .0;
    log.row(k)[log.column_index(name).unwrap()]
}

fn run(
    model: &Arc<Model>,
    file: &TaskFile,
    ctrl: AhicController<tether_control::CartesianQuintic>,
    q0: &[f64],
    t_end: f64,
) -> SimulationLog {
    let surface = file.config.environment.clone().unwrap();
    let plant = CompliantPlant::new(Arc::clone(model), &file.config.tool_frame, surface).unwrap();
    let options = SimulationOptions {
        t_end,
        sampling: Sampling::ZeroOrderHold { rate_hz: 1000.0 },
        log_rate_hz: 100.0,
        ..Default::default()
    };
    let mut sim = ClosedLoop::new(plant, ctrl, options).unwrap();
    sim.run(q0, &vec![0.0; q0.len()])
        .map_err(|f| f.error)
        .unwrap()
}

#[test]
fn the_planar_wall_task_reaches_each_segments_force_and_target() {
    let model = support::model("planar3.urdf");
    let file = TaskFile::read(path("tasks/planar3_surface.toml")).unwrap();
    let pi = std::f64::consts::PI;
    let q0 = [pi / 6.0, 2.0 * pi / 3.0, -5.0 * pi / 6.0];
    let start = start_pose(&model, "tip", &q0);
    let ctrl = AhicController::from_task_file(
        Arc::clone(&model),
        &file,
        &start,
        Vector6::repeat(1.0),
        &[1e-6; 3],
    )
    .unwrap();
    assert_eq!(ctrl.segments().len(), 4);
    let log = run(&model, &file, ctrl, &q0, file.duration());
    // At the end of each segment: the segment index, F = F_d on the normal ({C} z = world −x)
    // and the tool on its target along the wall ({C} x = world z).
    let mut end = 0.0;
    for (k, seg) in file.segments.iter().enumerate() {
        end += seg.duration;
        let t = end - 0.02;
        let segment = at(&log, "ahic_segment", t);
        let force_error = at(&log, "ahic_force_error_z", t);
        let z = at(&log, "ahic_pose_error_x", t);
        println!(
            "segment {k} at {t:.2} s: active {segment}, F_d {} N, |F − F_d| {force_error:e} N, e_x {z:e} m",
            seg.force[2]
        );
        assert_eq!(segment, k as f64);
        // (measured at most 4.6e−6 N and 7.5e−7 m: the quintic ends at rest, the 1 kHz
        // zero-order hold leaves the rest)
        assert!(force_error.abs() < 1e-4, "{force_error}");
        assert!(z.abs() < 1e-5, "{z}");
    }
}

#[test]
fn the_panda_wipes_the_table_with_the_files_force() {
    let model = support::model("panda.urdf");
    let file = TaskFile::read(path("tasks/panda_wiping.toml")).unwrap();
    let q0 = support::PANDA_HOME;
    let start = start_pose(&model, "ee", &q0);
    let ctrl = AhicController::from_task_file(
        Arc::clone(&model),
        &file,
        &start,
        Vector6::repeat(1.0),
        &[1e-6; 7],
    )
    .unwrap()
    .with_posture(PostureTask {
        q0: q0.to_vec(),
        kp: 4.0,
        kv: 8.0,
        weight: vec![1e-3; 7],
    })
    .unwrap();
    let log = run(&model, &file, ctrl, &q0, file.duration());
    // During each wiping stroke the normal force stays near −15 N ({C} = world axes); at the
    // end of the approach the tool is in free space.
    let ends: Vec<f64> = file
        .segments
        .iter()
        .scan(0.0, |t, s| {
            *t += s.duration;
            Some(*t)
        })
        .collect();
    let approach = at(&log, "fz", ends[0] - 0.02);
    println!("fz at the end of the approach {approach} N");
    assert_eq!(approach, 0.0);
    for k in 2..6 {
        let t = ends[k] - 0.02;
        let fe = at(&log, "ahic_force_error_z", t);
        let ey = at(&log, "ahic_pose_error_y", t);
        println!("stroke {k}: |F − F_d| {fe:e} N, e_y {ey:e} m");
        // (measured 0.038–0.039 N and at most 2.5e−5 m: the posture, weighed against the six
        // tool rows, leaves a small offset as in tests/ahic.rs)
        assert!(fe.abs() < 0.1 && ey.abs() < 1e-4, "{fe} {ey}");
    }
}

#[test]
fn a_task_file_for_another_robot_is_a_typed_error() {
    let model = support::model("planar3.urdf");
    let file = TaskFile::read(path("tasks/panda_wiping.toml")).unwrap();
    let start = Isometry3::identity();
    match AhicController::from_task_file(model, &file, &start, Vector6::repeat(1.0), &[1e-6; 3]) {
        Err(ControlError::TaskFile { field, .. }) => assert_eq!(field, "tool_frame"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_target_beyond_the_reach_is_a_typed_error_at_its_position() {
    // planar3: first joint at the origin, three 1 m links and the tip at the end of link 3;
    // reach bound 3 m. The wall task's second segment moved to x = 3.5 m.
    let model = support::model("planar3.urdf");
    let text = std::fs::read_to_string(path("tasks/planar3_surface.toml")).unwrap();
    let far = text.replacen(
        "position = [1.0, 0.0, 1.4]",
        "position = [3.5, 0.0, 1.4]",
        1,
    );
    assert_ne!(far, text);
    let line = 1 + far[..far.find("[3.5, 0.0, 1.4]").unwrap()]
        .matches('\n')
        .count();
    let file = TaskFile::parse(&far).unwrap();
    assert!(TaskFile::parse(&text).unwrap().check_reach(&model).is_ok());
    match AhicController::from_task_file(
        Arc::clone(&model),
        &file,
        &Isometry3::identity(),
        Vector6::repeat(1.0),
        &[1e-6; 3],
    ) {
        Err(ControlError::TaskFile {
            line: l,
            field,
            message,
            ..
        }) => {
            println!("{message}");
            assert_eq!((l, field.as_str()), (line, "position"));
            assert!(message.contains("segment 1"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}
