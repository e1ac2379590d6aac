//! Criterion benchmark of one AHIC control cycle (`AhicController::torque`: kinematics, the
//! tool Jacobian and J̇q̇, the augmented target acceleration, the damped least-squares solve and
//! the inverse dynamics) on the 7-DOF Franka Panda (`models/panda.urdf`, tool frame `ee`), with
//! force control along a world-fixed floor normal, the posture and joint-limit tasks and joint
//! friction active. Seeded states near the arm's home pose (splitmix64), set up outside the timed
//! closure; each iteration takes the next of 64 states. `adaptive_cycle/panda` is one cycle of
//! the adaptive AHIC on the same tasks (`torque` and `state_rate` at one instant: the ACT
//! rates, the DLS solve for q̈_r, the Slotine–Li regressor with 70 parameters, τ and â̇). Run:
//! `cargo bench -p tether-control --bench ahic`.

use std::hint::black_box;
use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use tether_constrained::{AxisSelection, ConstraintFrame, HybridTask};
use tether_control::{
    AdaptationGains, AhicController, CartesianQuintic, Controller, Impedance, JointLimitAvoidance,
    Measurement, PostureTask, SplitMix64,
};
use tether_rbd::{forward_kinematics, frame_placement, Data, Model};

const STATES: usize = 64;

/// A measured state: q, q̇, t and the contact wrench.
type State = ([f64; 7], [f64; 7], f64, Vector6<f64>);
const HOME: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

fn panda_ahic() -> AhicController<CartesianQuintic> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/panda.urdf");
    let model = Arc::new(Model::from_urdf_file(path).unwrap());
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &HOME, None, None).unwrap();
    let start = frame_placement(&model, &data, model.frame_id("ee").unwrap());
    let end = Isometry3::from_parts(
        Translation3::from(start.translation.vector + Vector3::new(0.0, 0.1, 0.0)),
        start.rotation,
    );
    let reference = CartesianQuintic::through(0.0, &[start, end], &[1.0]).unwrap();
    let task = HybridTask::new(
        ConstraintFrame::World(UnitQuaternion::identity()),
        AxisSelection::force_along(2),
    );
    let impedance = Impedance {
        mass: Vector6::repeat(1.0),
        damping: Vector6::new(40.0, 40.0, 200.0, 40.0, 40.0, 40.0),
        stiffness: Vector6::repeat(400.0),
    };
    AhicController::new(
        Arc::clone(&model),
        "ee",
        task,
        impedance,
        Vector6::new(0.0, 0.0, -10.0, 0.0, 0.0, 0.0),
        reference,
        Vector6::repeat(1.0),
        &[1e-6; 7],
    )
    .unwrap()
    .with_posture(PostureTask {
        q0: HOME.to_vec(),
        kp: 4.0,
        kv: 4.0,
        weight: vec![0.01; 7],
    })
    .unwrap()
    .with_joint_limits(JointLimitAvoidance {
        lower: vec![-2.5; 7],
        upper: vec![2.5; 7],
        kp: 100.0,
        kv: 20.0,
        weight: vec![1.0; 7],
    })
    .unwrap()
    .with_friction(&[0.1; 7], &[0.05; 7])
    .unwrap()
}

fn states() -> Vec<State> {
    let mut rng = SplitMix64(7);
    let mut draw = |scale: f64| scale * (2.0 * rng.uniform() - 1.0);
    (0..STATES)
        .map(|_| {
            let q: [f64; 7] = std::array::from_fn(|i| HOME[i] + draw(0.2));
            let v: [f64; 7] = std::array::from_fn(|_| draw(0.5));
            let t = 0.5 + draw(0.5);
            let wrench = Vector6::new(draw(1.0), draw(1.0), 10.0 + draw(2.0), 0.0, 0.0, 0.0);
            (q, v, t, wrench)
        })
        .collect()
}

/// Benchmarks `cycle(t, measurement)` over the seeded states, the next state per iteration.
fn bench_cycle(c: &mut Criterion, name: &str, mut cycle: impl FnMut(f64, &Measurement<'_>)) {
    let states = states();
    let mut k = 0;
    c.bench_function(name, |b| {
        b.iter(|| {
            let (q, v, t, wrench) = &states[k % STATES];
            k += 1;
            let m = Measurement {
                q,
                v,
                lambda: None,
                wrench: Some(wrench),
            };
            cycle(*t, &m);
        })
    });
}

fn bench_ahic(c: &mut Criterion) {
    let mut controller = panda_ahic();
    let mut tau = [0.0; 7];
    bench_cycle(c, "ahic_cycle/panda", |t, m| {
        controller.torque(t, m, &[], &mut tau).unwrap();
        black_box(&tau);
    });
}

fn bench_adaptive(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/panda.urdf");
    let model = Model::from_urdf_file(path).unwrap();
    let initial = AdaptationGains::parameters_of(&model, None);
    let gains = AdaptationGains {
        lambda: Vector6::repeat(20.0),
        kd: vec![30.0; 7],
        gamma: vec![2.0; initial.len()],
        initial_parameters: initial,
        friction: false,
    };
    let mut controller = panda_ahic().adaptive(gains).unwrap();
    let mut x = vec![0.0; controller.state_dim()];
    controller.initial_state(&mut x);
    let mut tau = [0.0; 7];
    let mut dx = vec![0.0; x.len()];
    bench_cycle(c, "adaptive_cycle/panda", |t, m| {
        controller.torque(t, m, &x, &mut tau).unwrap();
        controller.state_rate(t, m, &x, &mut dx).unwrap();
        black_box((&tau, &dx));
    });
}

criterion_group!(benches, bench_ahic, bench_adaptive);
criterion_main!(benches);
