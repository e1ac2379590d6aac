//! Adaptive AHIC (Patel & Shadpey 2005, §4.3.4, P4.3.16–4.3.24) on the 3-DOF planar arm
//! (`models/planar3.urdf`) pressing on the wall of `models/tasks/planar3_surface.toml` and
//! sliding along it, with a plant whose links are heavier than the controller's model.

use std::sync::Arc;

use nalgebra::{DVector, Vector6};
use tether_control::{
    AdaptationGains, AdaptiveAhicController, AhicController, CartesianQuintic, ClosedLoop,
    CompliantPlant, ControlError, Controller, ForceNoise, Measurement, Sampling, Sensed,
    SensorModel, SimulationLog, SimulationOptions, SpringDamperSurface, TaskFile,
};
use tether_rbd::{crba, BodyId, Data, Inertia, Model};
use tether_test_support::{allocations, CountingAllocator};

/// Γ (the same for every parameter).
const GAMMA: f64 = 2.0;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The start of the task file: tip at (1, 1), link 3 horizontal, touching the wall.
const Q0: [f64; 3] = [
    std::f64::consts::FRAC_PI_6,
    2.0 * std::f64::consts::FRAC_PI_3,
    -5.0 * std::f64::consts::FRAC_PI_6,
];

mod support;
use support::model_path;

fn planar3() -> Arc<Model> {
    support::model("planar3.urdf")
}

/// The plant: link masses and inertias 30 % (link 2) and 60 % (link 3) above the model's.
fn heavier(model: &Model) -> Arc<Model> {
    Arc::new(model.with_modified_inertias(|b: BodyId, i: &Inertia| {
        let scale = [1.0, 1.0, 1.3, 1.6][b.0];
        Inertia::from_parameters(&i.to_parameters().map(|p| p * scale))
    }))
}

fn task() -> TaskFile {
    TaskFile::read(model_path("tasks/planar3_surface.toml")).unwrap()
}

fn start_pose(model: &Model) -> nalgebra::Isometry3<f64> {
    support::placement(model, "tip", &Q0)
}

fn gains_with_friction(model: &Model, gamma: f64) -> AdaptationGains {
    // Estimated viscous 0.5 and Coulomb 0.3 per joint on a plant without joint friction.
    let initial = AdaptationGains::parameters_of(model, Some((&[0.5; 3], &[0.3; 3])));
    AdaptationGains {
        gamma: vec![gamma; initial.len()],
        initial_parameters: initial,
        friction: true,
        ..gains(model, gamma)
    }
}

fn gains(model: &Model, gamma: f64) -> AdaptationGains {
    let initial = AdaptationGains::parameters_of(model, None);
    AdaptationGains {
        lambda: Vector6::repeat(20.0),
        kd: vec![30.0; 3],
        gamma: vec![gamma; initial.len()],
        initial_parameters: initial,
        friction: false,
    }
}

/// The AHIC of the wall task file on the nominal model, W_e = 1, W_v = 1e−6.
fn wall_ahic(model: &Arc<Model>, file: &TaskFile) -> AhicController<CartesianQuintic> {
    AhicController::from_task_file(
        Arc::clone(model),
        file,
        &start_pose(model),
        Vector6::repeat(1.0),
        &[1e-6; 3],
    )
    .unwrap()
}

/// The largest increase of V between consecutive samples.
fn largest_increase(v: &[f64]) -> f64 {
    v.windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::NEG_INFINITY, f64::max)
}

fn adaptive(
    model: &Arc<Model>,
    file: &TaskFile,
    gamma: f64,
) -> AdaptiveAhicController<CartesianQuintic> {
    wall_ahic(model, file)
        .adaptive(gains(model, gamma))
        .unwrap()
}

fn plant(truth: &Arc<Model>, file: &TaskFile) -> CompliantPlant {
    let surface = file.config.environment.clone().unwrap();
    CompliantPlant::new(Arc::clone(truth), "tip", surface).unwrap()
}

fn column_max(log: &SimulationLog, name: &str, from: f64) -> f64 {
    log.t
        .iter()
        .zip(log.column(name).unwrap())
        .filter(|(t, _)| **t >= from)
        .fold(0.0, |m: f64, (_, x)| m.max(x.abs()))
}

/// V = ½ sᵀ M(q) s + ½ ãᵀ Γ⁻¹ ã along the log, with the plant's M and parameters (no joint
/// friction: zero friction coefficients when `friction`).
fn lyapunov(
    log: &SimulationLog,
    truth: &Model,
    ctrl_offset: (usize, usize),
    gamma: f64,
    friction: bool,
) -> Vec<f64> {
    let (qr, pa) = ctrl_offset;
    let names = ["joint1", "joint2", "joint3"];
    let zero = [0.0; 3];
    let truth_p = AdaptationGains::parameters_of(truth, friction.then_some((&zero[..], &zero[..])));
    let col = |n: String| log.column(&n).unwrap();
    let q: Vec<Vec<f64>> = names.iter().map(|j| col(format!("q_{j}"))).collect();
    let v: Vec<Vec<f64>> = names.iter().map(|j| col(format!("v_{j}"))).collect();
    let xr: Vec<Vec<f64>> = (0..3).map(|j| col(format!("xc{}", qr + j))).collect();
    let a: Vec<Vec<f64>> = (0..truth_p.len())
        .map(|c| col(format!("xc{}", pa + c)))
        .collect();
    let mut data = Data::new(truth);
    (0..log.len())
        .map(|k| {
            let qk = [q[0][k], q[1][k], q[2][k]];
            let s = DVector::from_fn(3, |j, _| v[j][k] - xr[j][k]);
            let m = crba(truth, &mut data, &qk).unwrap().clone();
            let kinetic = 0.5 * (s.transpose() * m * &s)[(0, 0)];
            let param: f64 = (0..truth_p.len())
                .map(|c| (a[c][k] - truth_p[c]).powi(2))
                .sum::<f64>()
                / (2.0 * gamma);
            kinetic + param
        })
        .collect()
}

fn column_rms(log: &SimulationLog, name: &str, from: f64) -> f64 {
    let x: Vec<f64> = log
        .t
        .iter()
        .zip(log.column(name).unwrap())
        .filter(|(t, _)| **t >= from)
        .map(|(_, x)| x * x)
        .collect();
    (x.iter().sum::<f64>() / x.len() as f64).sqrt()
}

fn options(file: &TaskFile, sampling: Sampling) -> SimulationOptions {
    SimulationOptions {
        t_end: file.duration() + 4.0,
        sampling,
        log_rate_hz: 200.0,
        ..Default::default()
    }
}

fn max_s(log: &SimulationLog, from: f64) -> f64 {
    ["adaptive_s0", "adaptive_s1", "adaptive_s2"]
        .iter()
        .map(|n| column_max(log, n, from))
        .fold(0.0, f64::max)
}

/// |â − a| at the first and last log rows.
fn parameter_errors(log: &SimulationLog, truth: &Model, offset: usize) -> (f64, f64) {
    let a = AdaptationGains::parameters_of(truth, None);
    let at = |k: usize| {
        let row = log.row(k);
        let first = log.column_index(&format!("xc{offset}")).unwrap();
        (0..a.len())
            .map(|c| (row[first + c] - a[c]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    (at(0), at(log.len() - 1))
}

#[test]
fn with_exact_force_measurement_the_lyapunov_function_never_increases_and_the_errors_converge() {
    let model = planar3();
    let truth = heavier(&model);
    let file = task();
    let ctrl = adaptive(&model, &file, GAMMA);
    let offsets = (ctrl.reference_velocity_offset(), ctrl.parameter_offset());
    let mut sim = ClosedLoop::new(
        plant(&truth, &file),
        ctrl,
        options(&file, Sampling::Continuous),
    )
    .unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    // P4.3.17–4.3.20: V̇ = −sᵀ K_D s ≤ 0 along the closed loop.
    let v = lyapunov(&log, &truth, offsets, GAMMA, false);
    let worst = largest_increase(&v);
    println!(
        "V(0) = {:e}, V(end) = {:e}, largest increase between samples {worst:e} ({:e} of V(0))",
        v[0],
        v[v.len() - 1],
        worst / v[0]
    );
    // (measured 1.3e−16 of V(0): round-off; the integrator's tolerance is 1e−9 relative)
    assert!(worst <= 1e-9 * v[0], "{worst:e}");
    assert!(v[v.len() - 1] < 0.5 * v[0]);
    // s → 0 (P4.3.24) and with it the errors of both subspaces, 3 s after the task's end.
    let end = file.duration() + 3.0;
    let fe = column_max(&log, "ahic_force_error_z", end);
    let pe = column_max(&log, "ahic_pose_error_x", end);
    let s_end = max_s(&log, end);
    let (p0, p1) = parameter_errors(&log, &truth, offsets.1);
    println!("after {end} s: |s| ≤ {s_end:e}, |F − F_d| ≤ {fe:e} N, |e_x| ≤ {pe:e} m; |â − a| {p0:.4} → {p1:.4}");
    // (measured 1.2e−9 rad/s, 5.9e−9 N, 6.4e−11 m)
    assert!(
        s_end < 1e-7 && fe < 1e-6 && pe < 1e-8,
        "{s_end:e} {fe:e} {pe:e}"
    );
    assert!(p1 < p0, "{p0} {p1}");
}

#[test]
fn adapted_friction_keeps_the_lyapunov_function_non_increasing() {
    // The friction columns diag(q̇), diag(sign q̇) with wrong initial estimates on a plant
    // without joint friction: V (with the 6 friction errors) still never rises.
    let model = planar3();
    let truth = heavier(&model);
    let file = task();
    let ctrl = wall_ahic(&model, &file)
        .adaptive(gains_with_friction(&model, GAMMA))
        .unwrap();
    assert_eq!(ctrl.parameter_count(), 36);
    let offsets = (ctrl.reference_velocity_offset(), ctrl.parameter_offset());
    let options = SimulationOptions {
        t_end: 4.0,
        ..options(&file, Sampling::Continuous)
    };
    let mut sim = ClosedLoop::new(plant(&truth, &file), ctrl, options).unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    let v = lyapunov(&log, &truth, offsets, GAMMA, true);
    let worst = largest_increase(&v);
    println!(
        "with friction: V(0) = {:e}, V(4 s) = {:e}, largest increase {worst:e} ({:e} of V(0))",
        v[0],
        v[v.len() - 1],
        worst / v[0]
    );
    assert!(worst <= 1e-9 * v[0], "{worst:e}");
}

#[test]
fn a_second_contact_point_is_cancelled_by_its_own_jacobian_term() {
    // The elbow (origin of link 2, at (0.866, 0.5) at the start) rests on a second compliant
    // surface z = 0.5 (normal +z, 2e3 N/m) while the tip does the first 4 s of the wall task.
    // With the term J_c1ᵀ F_z of P4.3.16 the second force cancels and V̇ = −sᵀ K_D s holds
    // (checked as the balance V(t) − V(0) + ∫ sᵀ K_D s = 0); without it the force does work
    // on s that the balance shows.
    let model = planar3();
    let truth = heavier(&model);
    let file = task();
    let floor = SpringDamperSurface {
        world_from_surface: nalgebra::Isometry3::translation(0.0, 0.0, 0.5),
        stiffness: 2e3,
        damping: 0.0,
    };
    let run = |second: bool| {
        let mut ctrl = adaptive(&model, &file, GAMMA);
        if second {
            ctrl = ctrl.with_second_contact("link2").unwrap();
        }
        let offsets = (ctrl.reference_velocity_offset(), ctrl.parameter_offset());
        let plant = plant(&truth, &file)
            .with_second_contact("link2", floor.clone())
            .unwrap();
        let options = SimulationOptions {
            t_end: 4.0,
            log_rate_hz: 2000.0,
            ..options(&file, Sampling::Continuous)
        };
        let mut sim = ClosedLoop::new(plant, ctrl, options).unwrap();
        let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
        let v = lyapunov(&log, &truth, offsets, GAMMA, false);
        // V(t) − V(0) + ∫ sᵀ K_D s dt (trapezoid rule over the log): zero when V̇ = −sᵀ K_D s.
        let dissipation: Vec<f64> = (0..log.len())
            .map(|k| {
                ["adaptive_s0", "adaptive_s1", "adaptive_s2"]
                    .iter()
                    .map(|n| 30.0 * log.row(k)[log.column_index(n).unwrap()].powi(2))
                    .sum::<f64>()
            })
            .collect();
        let mut integral = 0.0;
        let mut balance: f64 = 0.0;
        for k in 1..log.len() {
            integral += 0.5 * (dissipation[k] + dissipation[k - 1]) * (log.t[k] - log.t[k - 1]);
            balance = balance.max((v[k] - v[0] + integral).abs());
        }
        let f2 = ["lambda_f2x", "lambda_f2y", "lambda_f2z"]
            .iter()
            .map(|n| column_max(&log, n, 0.0))
            .fold(0.0, f64::max);
        (balance / v[0], f2)
    };
    let (with, f2_with) = run(true);
    let (without, f2_without) = run(false);
    println!("second contact: max |V(t) − V(0) + ∫ sᵀK_D s| = {with:e} V(0) with J_c1ᵀ F_z (max force {f2_with:.2} N), {without:e} V(0) without ({f2_without:.2} N)");
    assert!(f2_with > 1.0 && f2_without > 1.0, "{f2_with} {f2_without}");
    // (measured 1.3e−6 V(0), the trapezoid rule's error at 2 kHz, against 0.15 V(0): the work
    // of the uncancelled second force)
    assert!(with < 1e-5, "{with:e}");
    assert!(without > 1e-2, "{without:e}");
}

#[test]
fn the_non_adaptive_ahic_on_the_same_model_keeps_an_error_the_adaptive_law_removes() {
    // The same task and plant under the AHIC of the nominal model: the inverse dynamics does
    // not cancel the heavier links, so the errors settle at offsets instead of zero.
    let model = planar3();
    let truth = heavier(&model);
    let file = task();
    let ahic = wall_ahic(&model, &file);
    let mut sim = ClosedLoop::new(
        plant(&truth, &file),
        ahic,
        options(&file, Sampling::Continuous),
    )
    .unwrap();
    let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
    let end = file.duration() + 3.0;
    let pe = column_max(&log, "ahic_pose_error_x", end);
    let po = column_max(&log, "ahic_pose_error_ry", end);
    println!("non-adaptive after {end} s: |e_x| {pe:e} m, |e_ry| {po:e} rad");
    assert!(pe.max(po) > 1e-4, "{pe:e} {po:e}");
}

#[test]
fn with_uniform_15_n_force_noise_the_errors_stay_bounded() {
    // Figure 4.19 of the book: the measured force carries noise uniform on (−15 N, 15 N). The
    // controller runs at 1 kHz (zero-order hold; the noise is drawn per sample), so V may
    // rise (P4.3.27) but s and the errors stay bounded; the position subspace barely moves.
    let model = planar3();
    let truth = heavier(&model);
    let file = task();
    let run = |noise: ForceNoise| {
        let sensor = SensorModel {
            noise,
            seed: 7,
            wrench_noise_components: [true, true, true, false, false, false],
            ..Default::default()
        };
        let ctrl = Sensed::new(adaptive(&model, &file, GAMMA), sensor, 0).unwrap();
        let options = options(&file, Sampling::ZeroOrderHold { rate_hz: 1000.0 });
        let mut sim = ClosedLoop::new(plant(&truth, &file), ctrl, options).unwrap();
        let log = sim.run(&Q0, &[0.0; 3]).map_err(|f| f.error).unwrap();
        let from = 1.0;
        (
            column_max(&log, "ahic_pose_error_x", from),
            column_rms(&log, "ahic_force_error_z", from),
            max_s(&log, 0.0),
        )
    };
    let (pe0, fe0, s0) = run(ForceNoise::None);
    let (pe, fe, s) = run(ForceNoise::Uniform { bound: 15.0 });
    println!("after 1 s, exact: max |e_x| {pe0:e} m, rms |F − F_d| {fe0:e} N; max |s| {s0:e}");
    println!("after 1 s, ±15 N: max |e_x| {pe:e} m, rms |F − F_d| {fe:e} N; max |s| {s:e}");
    // (measured: max |e_x| 3.2e−4 m exact against 4.3e−3 m with noise, rms force error 0.44 N
    // against 3.3 N; the noise is on the three force components, tangential included)
    assert!(fe > 2.0 * fe0, "{fe} {fe0}");
    assert!(fe < 15.0 && pe < 1e-2 && s < 1.0, "{pe} {fe} {s}");
}

#[test]
fn an_adaptive_cycle_allocates_nothing() {
    let model = planar3();
    let file = task();
    let mut ctrl = adaptive(&model, &file, GAMMA);
    let mut x = vec![0.0; ctrl.state_dim()];
    ctrl.initial_state(&mut x);
    let mut dx = vec![0.0; x.len()];
    let wrench = Vector6::new(5.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut tau = [0.0; 3];
    let v = [0.1, -0.2, 0.3];
    let m = Measurement {
        q: &Q0,
        v: &v,
        lambda: None,
        wrench: Some(&wrench),
    };
    ctrl.torque(0.0, &m, &x, &mut tau).unwrap();
    let before = allocations();
    for k in 0..50 {
        x[12] = 0.01 * k as f64;
        ctrl.torque(0.01 * k as f64, &m, &x, &mut tau).unwrap();
        ctrl.state_rate(0.01 * k as f64, &m, &x, &mut dx).unwrap();
    }
    assert_eq!(allocations() - before, 0);
    assert!(tau.iter().chain(&dx).all(|x| x.is_finite()));
}

#[test]
fn bad_adaptation_gains_are_typed_errors() {
    let model = planar3();
    let file = task();
    let base = || wall_ahic(&model, &file);
    let good = gains(&model, GAMMA);
    let cases: Vec<(AdaptationGains, &str)> = vec![
        (
            AdaptationGains {
                lambda: Vector6::new(1.0, 0.0, 1.0, 1.0, 1.0, 1.0),
                ..good.clone()
            },
            "Λ",
        ),
        (
            AdaptationGains {
                kd: vec![1.0, f64::NAN, 1.0],
                ..good.clone()
            },
            "K_D",
        ),
        (
            AdaptationGains {
                gamma: vec![-1.0; 30],
                ..good.clone()
            },
            "Γ",
        ),
    ];
    for (g, name) in cases {
        match base().adaptive(g) {
            Err(ControlError::InvalidGain { name: got, .. }) => assert_eq!(got, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(matches!(
        base().adaptive(AdaptationGains {
            kd: vec![1.0; 2],
            ..good.clone()
        }),
        Err(ControlError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        base().adaptive(AdaptationGains {
            friction: true,
            ..good.clone()
        }),
        Err(ControlError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        base().adaptive(AdaptationGains {
            initial_parameters: vec![f64::INFINITY; 30],
            ..good.clone()
        }),
        Err(ControlError::NonFinite { .. })
    ));
    // A state of the wrong length or with NaN at evaluation.
    let mut c = base().adaptive(good).unwrap();
    let m = Measurement {
        q: &Q0,
        v: &[0.0; 3],
        lambda: None,
        wrench: Some(&Vector6::zeros()),
    };
    let mut tau = [0.0; 3];
    assert!(matches!(
        c.torque(0.0, &m, &[0.0; 5], &mut tau),
        Err(ControlError::DimensionMismatch { .. })
    ));
    let mut x = vec![0.0; c.state_dim()];
    c.initial_state(&mut x);
    x[0] = f64::NAN;
    assert!(matches!(
        c.torque(0.0, &m, &x, &mut tau),
        Err(ControlError::NonFinite { .. })
    ));
    // A second contact needs its force among the multipliers; an unknown frame is an error.
    x[0] = 0.0;
    let mut c = c.with_second_contact("link2").unwrap();
    assert!(matches!(
        c.torque(0.0, &m, &x, &mut tau),
        Err(ControlError::MissingMeasurement { .. })
    ));
    let short = Measurement {
        lambda: Some(&[1.0]),
        ..m
    };
    assert!(matches!(
        c.torque(0.0, &short, &x, &mut tau),
        Err(ControlError::DimensionMismatch { .. })
    ));
    assert!(base()
        .adaptive(gains(&model, GAMMA))
        .unwrap()
        .with_second_contact("no_such_frame")
        .is_err());
}
