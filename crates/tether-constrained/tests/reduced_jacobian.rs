//! The analytic Jacobian of `ReducedSystem`: allocation-free, typed errors, the input's term
//! for a state-dependent torque. What it saves the BDF on the peg-in-hole task of Tahboub et
//! al. 1991 is in the reproduction (rows `bdf` and `bdf_fd`, `tests/tests/reproduce_full_length.rs`).

mod support;

use support::{assert_jacobian_allocates_nothing, constrained_error, PUMA_URDF};
use tether_test_support::CountingAllocator;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

use std::sync::Arc;

use nalgebra::DVector;
use tether_constrained::{
    ConstrainedError, HeldTorque, ReducedOptions, ReducedSystem, ReducedTaskModel, TaskFrame,
};
use tether_dae::OdeSystem;
use tether_rbd::Model;

fn puma() -> Arc<Model> {
    Arc::new(Model::from_urdf_file(PUMA_URDF).unwrap())
}

/// The reduced peg model on the PUMA's tool, driven by `input`.
fn peg_system<U: tether_constrained::TorqueInput>(
    model: &Arc<Model>,
    input: U,
) -> ReducedSystem<U> {
    let options = ReducedOptions::default();
    ReducedTaskModel::new(Arc::clone(model), "tool", TaskFrame::peg_in_hole(), options)
        .unwrap()
        .system(input)
}

#[test]
fn jacobian_allocates_nothing() {
    let model = puma();
    let tau = DVector::from_vec(vec![1.0, 30.0, 8.0, 0.1, 0.2, 0.05]);
    let mut ode = peg_system(&model, HeldTorque::new(tau));
    assert!(ode.has_jacobian());
    let y = [
        0.3, 0.6, -2.9, 0.4, 0.9, -0.5, 0.4, -0.3, 0.5, 0.7, -0.6, 0.9,
    ];
    let mut jac = faer::Mat::<f64>::zeros(12, 12);
    assert_jacobian_allocates_nothing(&mut ode, 0.1, &y, &mut jac);
    for i in 0..6 {
        assert_eq!(jac[(i, i + 6)], 1.0);
        assert_eq!(jac[(i, i)], 0.0);
    }
}

#[test]
fn inputs_without_derivatives_leave_the_jacobian_to_differences() {
    let model = puma();
    let closure = |_: f64, _: &[f64], _: &[f64], tau: &mut [f64]| -> Result<(), ConstrainedError> {
        tau.fill(0.0);
        Ok(())
    };
    assert!(!peg_system(&model, closure).has_jacobian());
    assert!(peg_system(&model, HeldTorque::new(DVector::zeros(6))).has_jacobian());
}

/// A joint-space PD law `τ = τ₀ − K (q − q₀) − D q̇` with its derivatives: a state-dependent
/// input.
struct JointPd {
    q0: [f64; 6],
}

impl tether_constrained::TorqueInput for JointPd {
    fn torque(
        &mut self,
        _t: f64,
        q: &[f64],
        v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        for i in 0..6 {
            tau[i] = [1.0, 30.0, 8.0, 0.1, 0.2, 0.05][i]
                - (20.0 + i as f64) * (q[i] - self.q0[i])
                - (3.0 + 0.5 * i as f64) * v[i];
        }
        Ok(())
    }
    fn has_derivatives(&self) -> bool {
        true
    }
    fn torque_jacobians(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        dtau_dq: &mut nalgebra::DMatrix<f64>,
        dtau_dv: &mut nalgebra::DMatrix<f64>,
    ) -> Result<(), ConstrainedError> {
        for i in 0..6 {
            dtau_dq[(i, i)] = -(20.0 + i as f64);
            dtau_dv[(i, i)] = -(3.0 + 0.5 * i as f64);
        }
        Ok(())
    }
}

#[test]
fn a_state_dependent_input_enters_the_jacobian_through_dqdd_dtau() {
    let model = puma();
    // Near the peg start (away from the wrist singularity), moving.
    let wrist = 2.8 - std::f64::consts::FRAC_PI_2;
    let y = [
        0.05,
        0.52,
        -3.25,
        0.04,
        wrist + 0.03,
        -0.02,
        0.1,
        -0.05,
        0.08,
        0.12,
        -0.07,
        0.09,
    ];
    let q0 = [0.0, 0.5, -3.3, 0.0, wrist, 0.0];
    let mut ode = peg_system(&model, JointPd { q0 });
    assert!(ode.has_jacobian());
    let mut jac = faer::Mat::<f64>::zeros(12, 12);
    ode.jacobian(0.0, &y, jac.as_mut()).unwrap();
    // The same system under the torque held at its value at y: the difference of the two
    // Jacobians is the input's term ∂q̈/∂τ ∂τ/∂y, which must be resolved by the check below.
    let mut tau = [0.0; 6];
    tether_constrained::TorqueInput::torque(&mut JointPd { q0 }, 0.0, &y[..6], &y[6..], &mut tau)
        .unwrap();
    let mut held = peg_system(&model, HeldTorque::new(DVector::from_column_slice(&tau)));
    let mut jac_held = faer::Mat::<f64>::zeros(12, 12);
    held.jacobian(0.0, &y, jac_held.as_mut()).unwrap();
    // Central differences (step 1e-6) checked as the property tests of the crate do: every
    // entry to 1e-7 of 1 + the largest entry (the last joint's tiny inertia makes its row's
    // accelerations, and their roundoff in the differences, large).
    let h = 1e-6;
    let (mut worst, mut scale, mut input_term): (f64, f64, f64) = (0.0, 1.0, 0.0);
    for j in 0..12 {
        let (mut plus, mut minus) = (y, y);
        plus[j] += h;
        minus[j] -= h;
        let (mut fp, mut fm) = ([0.0; 12], [0.0; 12]);
        ode.rhs(0.0, &plus, &mut fp).unwrap();
        ode.rhs(0.0, &minus, &mut fm).unwrap();
        for i in 0..12 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            scale = scale.max(1.0 + fd.abs());
            worst = worst.max((fd - jac[(i, j)]).abs());
            input_term = input_term.max((jac[(i, j)] - jac_held[(i, j)]).abs());
        }
    }
    println!("largest difference {worst:e} (scale {scale:e}), input term up to {input_term:e}");
    assert!(worst <= 1e-7 * scale, "{worst:e} against {scale:e}");
    // Without the input's term the Jacobian would be off by `input_term`.
    assert!(input_term >= 1e3 * 1e-7 * scale, "{input_term:e}");
}

#[test]
fn singular_task_matrix_is_the_error_of_the_rhs() {
    let model = puma();
    let mut ode = peg_system(&model, HeldTorque::new(DVector::zeros(6)));
    // Wrist singularity (q5 = 0): J, hence A, is singular.
    let y = [0.3, 0.6, -2.9, 0.4, 0.0, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let (mut dy, mut jac) = ([0.0; 12], faer::Mat::<f64>::zeros(12, 12));
    let rhs = ode.rhs(0.0, &y, &mut dy).unwrap_err();
    let j = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    let (rhs, j) = (constrained_error(&rhs), constrained_error(&j));
    match (rhs, j) {
        (
            ConstrainedError::SingularTaskMatrix {
                condition_number: a,
            },
            ConstrainedError::SingularTaskMatrix {
                condition_number: b,
            },
        ) => assert_eq!(a.to_bits(), b.to_bits()),
        other => panic!("expected SingularTaskMatrix twice, got {other:?}"),
    }
}

#[test]
fn non_finite_values_are_typed_errors() {
    let model = puma();
    let y = [
        0.3, 0.6, -2.9, 0.4, 0.9, -0.5, 0.4, -0.3, 0.5, 0.7, -0.6, 0.9,
    ];
    let mut jac = faer::Mat::<f64>::zeros(12, 12);
    let nan_tau = DVector::from_vec(vec![0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]);
    let mut ode = peg_system(&model, HeldTorque::new(nan_tau));
    let e = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    assert!(
        matches!(constrained_error(&e), ConstrainedError::NonFinite { .. }),
        "{e:?}"
    );
    // Velocities so large that the velocity terms overflow.
    let mut ode = peg_system(&model, HeldTorque::new(DVector::zeros(6)));
    let mut fast = y;
    fast[6..].fill(1e200);
    let e = ode.jacobian(0.0, &fast, jac.as_mut()).unwrap_err();
    assert!(
        matches!(constrained_error(&e), ConstrainedError::NonFinite { .. }),
        "{e:?}"
    );
}
