//! Evaluations of the constrained layer allocate nothing once their data exist: the stack
//! evaluation into a `ConstraintData`, the `MechanicalSystem` callbacks of a
//! `DescriptorSystem` (derivative hooks included) and the right-hand side of a `ReducedSystem`,
//! and every evaluation path of a stack with loop closures, derivatives included (counting
//! global allocator, per thread).

use tether_test_support::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

use std::sync::Arc;

use nalgebra::{DVector, Vector3};
use tether_constrained::constraints::{AxisComponent, PointOnPlane};
use tether_constrained::{
    ConstrainedError, ConstraintStack, DescriptorModel, DescriptorOptions, HeldTorque, LoopClosure,
    ReducedOptions, ReducedTaskModel, TaskFrame,
};
use tether_dae::{MechanicalSystem, OdeSystem};
use tether_rbd::{Data, Model};

fn zero(_: f64, _: &[f64], _: &[f64], tau: &mut [f64]) -> Result<(), ConstrainedError> {
    tau.fill(0.0);
    Ok(())
}

fn puma() -> Arc<Model> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/puma560.urdf");
    Arc::new(Model::from_urdf_file(path).unwrap())
}

/// The state of both tests.
const Q: [f64; 6] = [0.3, 0.6, -2.9, 0.4, 0.9, -0.5];
const V: [f64; 6] = [0.4, -0.3, 0.5, 0.7, -0.6, 0.9];

/// The descriptor systems of `stack` on `model`: under zero torque (for the required callbacks)
/// and under a held torque (for the derivative hooks).
fn descriptor_systems(
    model: &Arc<Model>,
    stack: &Arc<ConstraintStack>,
) -> (impl MechanicalSystem, impl MechanicalSystem) {
    let descriptor = DescriptorModel::new(
        Arc::clone(model),
        Arc::clone(stack),
        DescriptorOptions::default(),
    )
    .unwrap();
    (
        descriptor.system(zero),
        descriptor.system(HeldTorque::new(DVector::zeros(6))),
    )
}

/// Runs `round` twice and asserts that the second run allocates nothing (the first one is not
/// counted: it may warm up buffers).
fn assert_second_round_allocates_nothing(mut round: impl FnMut()) {
    round();
    let before = allocations();
    round();
    let n = allocations() - before;
    assert_eq!(n, 0, "{n} allocations");
}

/// The outputs of the descriptor callbacks on the PUMA for `m` constraint rows.
struct DescriptorOutputs {
    mass: faer::Mat<f64>,
    g: faer::Mat<f64>,
    f: [f64; 6],
    phi: Vec<f64>,
    gamma: Vec<f64>,
    blocks: [faer::Mat<f64>; 4],
    dgamma_dq: faer::Mat<f64>,
    dgamma_dv: faer::Mat<f64>,
}

impl DescriptorOutputs {
    fn new(m: usize) -> Self {
        Self {
            mass: faer::Mat::zeros(6, 6),
            g: faer::Mat::zeros(m, 6),
            f: [0.0; 6],
            phi: vec![0.0; m],
            gamma: vec![0.0; m],
            blocks: [(); 4].map(|_| faer::Mat::zeros(6, 6)),
            dgamma_dq: faer::Mat::zeros(m, 6),
            dgamma_dv: faer::Mat::zeros(m, 6),
        }
    }

    /// Every required callback of `system` and every derivative hook of `held` at `t = 0.1`,
    /// with the multipliers `mu` in the transpose product.
    fn evaluate(
        &mut self,
        system: &mut impl MechanicalSystem,
        held: &mut impl MechanicalSystem,
        (q, v, mu): (&[f64], &[f64], &[f64]),
    ) {
        system.mass_matrix(0.1, q, self.mass.as_mut()).unwrap();
        system.forces(0.1, q, v, &mut self.f).unwrap();
        system.constraint(0.1, q, &mut self.phi).unwrap();
        system.constraint_jacobian(0.1, q, self.g.as_mut()).unwrap();
        system.gamma(0.1, q, v, &mut self.gamma).unwrap();
        let [b0, b1, b2, b3] = &mut self.blocks;
        held.forces_jacobians(0.1, q, v, b0.as_mut(), b1.as_mut())
            .unwrap();
        held.mass_matrix_product_derivative(0.1, q, v, b2.as_mut())
            .unwrap();
        held.constraint_jacobian_transpose_product_derivative(0.1, q, mu, b3.as_mut())
            .unwrap();
        let (gq, gv) = (&mut self.dgamma_dq, &mut self.dgamma_dv);
        held.constraint_jacobian_product_derivative(0.1, q, v, gq.as_mut())
            .unwrap();
        held.gamma_jacobians(0.1, q, v, gq.as_mut(), gv.as_mut())
            .unwrap();
        held.constraint_time_derivative_jacobian(0.1, q, gq.as_mut())
            .unwrap();
    }
}

#[test]
fn evaluations_allocate_nothing() {
    let model = puma();
    let mut stack = ConstraintStack::new(&model);
    stack
        .push(
            &model,
            Box::new(PointOnPlane::new("wall", "tool", Vector3::zeros(), Vector3::x()).unwrap()),
        )
        .unwrap()
        .push(
            &model,
            Box::new(AxisComponent::horizontal("level", "tool", Vector3::y()).unwrap()),
        )
        .unwrap();
    let stack = Arc::new(stack);
    let (q, v) = (Q, V);
    let mut rbd = Data::new(&model);
    let mut out = stack.data();
    let (mut system, mut held) = descriptor_systems(&model, &stack);
    let mut outputs = DescriptorOutputs::new(2);
    let mu = [0.3, -0.2];
    let reduced = ReducedTaskModel::new(
        Arc::clone(&model),
        "tool",
        TaskFrame::peg_in_hole(),
        ReducedOptions::default(),
    )
    .unwrap();
    let mut ode = reduced.system(zero);
    let y: Vec<f64> = q.iter().chain(&v).copied().collect();
    let mut dy = [0.0; 12];
    assert_second_round_allocates_nothing(|| {
        stack
            .evaluate(&model, &mut rbd, &mut out, 0.1, &q, &v)
            .unwrap();
        outputs.evaluate(&mut system, &mut held, (&q, &v, &mu));
        ode.rhs(0.1, &y, &mut dy).unwrap();
    });
}

/// Rows of the loop stack of [`loop_evaluations_allocate_nothing`].
const M: usize = 3 + 2 + 6 + 2 + 1;

#[test]
fn loop_evaluations_allocate_nothing() {
    let model = puma();
    let mut stack = ConstraintStack::new(&model);
    stack
        .push_loop(
            &model,
            LoopClosure::point("ball", "tool", "link2")
                .with_offsets(Vector3::new(0.0, 0.1, 0.0), Vector3::new(0.2, 0.0, 0.0)),
        )
        .unwrap()
        .push_loop(
            &model,
            LoopClosure::planar_point("pin", "link5", "link1", Vector3::new(0.0, 1.0, 0.3)),
        )
        .unwrap()
        .push_loop(&model, LoopClosure::weld("weld", "link6", "link3"))
        .unwrap()
        .push_loop(
            &model,
            LoopClosure::point_on_line("slot", "link4", "link1", Vector3::new(0.2, 1.0, -0.3))
                .with_offsets(Vector3::new(0.0, 0.0, 0.1), Vector3::new(0.1, 0.0, 0.0)),
        )
        .unwrap()
        .push_loop(
            &model,
            LoopClosure::point_on_plane("face", "tool", "link3", Vector3::new(0.0, 0.5, 1.0)),
        )
        .unwrap();
    let stack = Arc::new(stack);
    assert!(stack.has_derivatives());
    let (q, v) = (Q, V);
    let mut rbd = Data::new(&model);
    let mut out = stack.data();
    let (mut system, mut held) = descriptor_systems(&model, &stack);
    let mut outputs = DescriptorOutputs::new(M);
    let mut gv = [0.0; M];
    let mu: Vec<f64> = (0..M).map(|i| 0.1 * i as f64 - 0.5).collect();
    assert_second_round_allocates_nothing(|| {
        stack
            .evaluate(&model, &mut rbd, &mut out, 0.1, &q, &v)
            .unwrap();
        stack
            .evaluate_jacobian(&model, &mut rbd, &mut out, 0.1, &q)
            .unwrap();
        stack
            .evaluate_residual(&model, &mut rbd, &mut out, 0.1, &q)
            .unwrap();
        stack
            .evaluate_velocity_residual(&model, &mut rbd, &mut out, 0.1, &q, &v, &mut gv)
            .unwrap();
        stack
            .evaluate_derivatives(&model, &mut rbd, &mut out, 0.1, &q, &v)
            .unwrap();
        stack
            .jacobian_product_derivative(&model, &mut rbd, &mut out, 0.1, &q, &v)
            .unwrap();
        stack
            .jacobian_transpose_product_derivative(&model, &mut rbd, &mut out, 0.1, &q, &mu)
            .unwrap();
        outputs.evaluate(&mut system, &mut held, (&q, &v, &mu));
    });
    assert!(held.has_derivatives());
}
