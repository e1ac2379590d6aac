//! After `Data::new`, the core algorithms, the derivatives of the dynamics (and
//! `Model::integrate_to`) allocate nothing: a counting global allocator (this test binary only)
//! must see zero allocations across a loop of calls, on a tree with a free-flyer root, on one
//! with a mimic joint (the Cholesky fallbacks of ABA and of its derivatives) and on a 20-joint
//! chain, whose ABA derivatives use faer's blocked product: that product allocates a
//! thread-local packing buffer once, at its first call on a thread, so the chain is counted
//! after one call.

use nalgebra::Vector6;
use nalgebra::{DMatrix, Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use tether_rbd::{
    aba, aba_derivatives, crba, forward_kinematics, frame_classical_acceleration, frame_jacobian,
    frame_jacobian_time_variation, gravity_torques, nonlinear_effects, rnea, rnea_derivatives,
    rnea_derivatives_with_external_forces, BodyId, Data, FrameKind, Inertia, JointKind,
    JointProperties, Mimic, Model, ModelBuilder, ReferenceFrame,
};

use tether_test_support::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn model(free_flyer: bool, mimic: bool) -> Model {
    let mut b = ModelBuilder::new("tree");
    let inertia = Inertia::new(
        1.2,
        Vector3::new(0.05, 0.1, -0.2),
        Matrix3::from_diagonal(&Vector3::new(0.03, 0.04, 0.05)),
    );
    let place = Isometry3::from_parts(
        Translation3::new(0.1, -0.2, 0.3),
        UnitQuaternion::from_euler_angles(0.3, 0.1, -0.4),
    );
    let root_kind = if free_flyer {
        JointKind::FreeFlyer
    } else {
        JointKind::Revolute {
            axis: Vector3::z_axis(),
        }
    };
    let r = b
        .add_body(
            BodyId(0),
            "root",
            root_kind,
            Isometry3::identity(),
            inertia,
            "base",
        )
        .unwrap();
    let b1 = b
        .add_body(
            r,
            "j1",
            JointKind::Revolute {
                axis: Vector3::y_axis(),
            },
            place,
            inertia,
            "b1",
        )
        .unwrap();
    let b2 = b
        .add_body(
            b1,
            "j2",
            JointKind::Prismatic {
                axis: Vector3::x_axis(),
            },
            place,
            inertia,
            "b2",
        )
        .unwrap();
    let b3 = b
        .add_body(
            b1,
            "j3",
            JointKind::Revolute {
                axis: Vector3::x_axis(),
            },
            place,
            inertia,
            "b3",
        )
        .unwrap();
    b.set_joint_properties(
        b2,
        JointProperties {
            armature: 0.1,
            ..Default::default()
        },
    )
    .unwrap();
    if mimic {
        b.set_mimic(
            b3,
            Mimic {
                mimicked: b1,
                multiplier: 2.0,
                offset: 0.1,
            },
        )
        .unwrap();
    }
    b.add_frame("tool", b2, place, FrameKind::Operational)
        .unwrap();
    b.build().unwrap()
}

/// A chain of `n` revolute joints with the frame `tool` at its tip: ∂τ/∂q is dense, so
/// `aba_derivatives` takes the blocked matrix product for `n` ≥ 16.
fn chain(n: usize) -> Model {
    let mut b = ModelBuilder::new("chain");
    let inertia = Inertia::new(
        0.7,
        Vector3::new(0.05, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.02)),
    );
    let step = Isometry3::from_parts(
        Translation3::new(0.1, 0.0, 0.0),
        UnitQuaternion::from_euler_angles(0.2, -0.1, 0.3),
    );
    let mut parent = BodyId(0);
    for k in 0..n {
        parent = b
            .add_body(
                parent,
                &format!("j{k}"),
                JointKind::Revolute {
                    axis: Vector3::z_axis(),
                },
                step,
                inertia,
                &format!("b{k}"),
            )
            .unwrap();
    }
    b.add_frame("tool", parent, step, FrameKind::Operational)
        .unwrap();
    b.build().unwrap()
}

fn run(model: &Model) {
    run_with_warm_up(model, false);
}

/// With `warm_up`, one call of `aba_derivatives` before counting: its blocked product (faer's)
/// allocates a thread-local packing buffer at its first call on a thread.
fn run_with_warm_up(model: &Model, warm_up: bool) {
    let nv = model.nv();
    let mut q: Vec<f64> = (0..model.nq()).map(|k| 0.1 * k as f64).collect();
    if model.nq() != nv {
        q[3..7].copy_from_slice(&[0.0, 0.0, 0.0, 1.0]);
    }
    let v: Vec<f64> = (0..nv).map(|k| 0.3 - 0.1 * k as f64).collect();
    let a: Vec<f64> = (0..nv).map(|k| 0.2 * k as f64).collect();
    let frame = model.frame_id("tool").unwrap();
    let mut data = Data::new(model);
    let mut jac = DMatrix::zeros(6, nv);
    let mut djac = DMatrix::zeros(6, nv);
    let mut checksum = 0.0;
    let mut q_next = vec![0.0; model.nq()];
    let fext = vec![Vector6::new(0.1, -0.2, 0.3, 0.01, 0.02, -0.03); model.nbodies() + 1];
    if warm_up {
        aba_derivatives(model, &mut data, &q, &v, &a).unwrap();
    }
    let before = allocations();
    for _ in 0..50 {
        model.integrate_to(&q, &v, 1e-3, &mut q_next).unwrap();
        forward_kinematics(model, &mut data, &q, Some(&v), Some(&a)).unwrap();
        checksum += rnea(model, &mut data, &q, &v, &a).unwrap()[0];
        checksum += crba(model, &mut data, &q).unwrap()[(0, 0)];
        checksum += aba(model, &mut data, &q, &v, &a).unwrap()[0];
        checksum += nonlinear_effects(model, &mut data, &q, &v).unwrap()[0];
        checksum += gravity_torques(model, &mut data, &q).unwrap()[0];
        frame_jacobian(
            model,
            &mut data,
            &q,
            frame,
            ReferenceFrame::LocalWorldAligned,
            &mut jac,
        )
        .unwrap();
        frame_jacobian_time_variation(
            model,
            &mut data,
            &q,
            &v,
            frame,
            ReferenceFrame::Local,
            &mut djac,
        )
        .unwrap();
        checksum += frame_classical_acceleration(
            model,
            &mut data,
            &q,
            &v,
            &a,
            frame,
            ReferenceFrame::Local,
        )
        .unwrap()[0];
        checksum += rnea_derivatives(model, &mut data, &q, &v, &a).unwrap().0[(0, 0)];
        checksum += rnea_derivatives_with_external_forces(model, &mut data, &q, &v, &a, &fext)
            .unwrap()
            .1[(0, 0)];
        checksum += aba_derivatives(model, &mut data, &q, &v, &a).unwrap().2[(0, 0)];
    }
    let after = allocations();
    assert!(checksum.is_finite());
    assert_eq!(
        after - before,
        0,
        "allocations in the loop: {}",
        after - before
    );
}

#[test]
fn core_algorithms_allocate_nothing_after_data_new() {
    // the counter works: a Vec allocates
    let before = allocations();
    let mut probe: Vec<f64> = Vec::with_capacity(16);
    probe.push(1.0);
    assert!(allocations() > before && probe.len() == 1);
    run(&model(true, false));
    run(&model(false, true));
    run(&model(true, true));
    run_with_warm_up(&chain(20), true);
}
