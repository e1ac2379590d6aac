//! The analytic Jacobian of `PartitionOde` on the two-link arm on a circle of Hassan, Wali &
//! Abdalla (planar2, tip on the circle of radius 0.6 m about joint 1, θ₂ = arccos(−0.8)):
//! central differences at random states, no allocation, no analytic Jacobian without the
//! derivatives of the input or of a constraint, and typed errors.

mod support;

use support::{assert_jacobian_allocates_nothing, constrained_error, PUMA_URDF};
use tether_test_support::CountingAllocator;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

use nalgebra::{DMatrix, DVector, Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use tether_constrained::constraints::{PointOnCylinder, PointOnPlane};
use tether_constrained::{
    ConstrainedError, ConstraintRow, ConstraintStack, CoordinateChoice, HeldTorque,
    HolonomicConstraint, McClamrochPartition, PartitionOde, PartitionOptions, TorqueInput,
};
use tether_dae::{DaeError, OdeSystem};
use tether_rbd::{forward_kinematics, frame_placement, Data, Model};

/// The circle as a cylinder of radius 0.6 m about the joint axis (world y).
fn circle() -> PointOnCylinder {
    let axis = Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -std::f64::consts::FRAC_PI_2),
    );
    PointOnCylinder::new("circle", "tip", axis, 0.6).unwrap()
}

/// The circle without its second-order geometry (no [`HolonomicConstraint::evaluate_derivatives`]).
#[derive(Debug)]
struct CircleWithoutDerivatives(PointOnCylinder);

impl HolonomicConstraint for CircleWithoutDerivatives {
    fn frame_name(&self) -> &str {
        self.0.frame_name()
    }
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn row_name(&self, row: usize) -> String {
        self.0.row_name(row)
    }
    fn evaluate(
        &self,
        t: f64,
        world_from_frame: &Isometry3<f64>,
        twist: &Vector6<f64>,
        rows: &mut [ConstraintRow],
    ) -> Result<(), ConstrainedError> {
        self.0.evaluate(t, world_from_frame, twist, rows)
    }
}

/// The arm's partition (θ¹ = θ₂, z₂ = θ₁) from θ₀ = (−0.1, arccos(−0.8)) with `constraint`.
fn arm_with(velocity_terms: bool, constraint: Box<dyn HolonomicConstraint>) -> McClamrochPartition {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/planar2.urdf");
    let model = Model::from_urdf_file(path).unwrap();
    let mut stack = ConstraintStack::new(&model);
    stack.push(&model, constraint).unwrap();
    let options = PartitionOptions {
        velocity_terms,
        ..PartitionOptions::default()
    };
    let q0 = [-0.1, (-0.8f64).acos()];
    McClamrochPartition::new(model, stack, &q0, CoordinateChoice::Automatic, options).unwrap()
}

/// The arm's partition on the circle.
fn arm(velocity_terms: bool) -> McClamrochPartition {
    arm_with(velocity_terms, Box::new(circle()))
}

fn arm_ode(velocity_terms: bool, tau: [f64; 2]) -> PartitionOde<HeldTorque> {
    PartitionOde::new(
        arm(velocity_terms),
        HeldTorque::new(DVector::from_column_slice(&tau)),
    )
}

fn jacobian_2x2(ode: &mut PartitionOde<HeldTorque>, t: f64, y: &[f64]) -> [[f64; 2]; 2] {
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    ode.jacobian(t, y, jac.as_mut()).unwrap();
    [[jac[(0, 0)], jac[(0, 1)]], [jac[(1, 0)], jac[(1, 1)]]]
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 32,
        rng_seed: proptest::test_runner::RngSeed::Fixed(2019),
        ..proptest::prelude::ProptestConfig::default()
    })]
    /// Each entry to 1e-6 of 1 + the largest entry of its row of the central differences
    /// (step 1e-6) of the right-hand side, at any angle θ₁ and rate θ̇₁.
    #[test]
    fn arm_jacobian_matches_central_differences(
        th1 in -3.0f64..3.0,
        w1 in -3.0f64..3.0,
        tau in proptest::array::uniform2(-30.0f64..30.0),
        velocity_terms in proptest::bool::ANY,
    ) {
        let mut ode = arm_ode(velocity_terms, tau);
        proptest::prop_assert!(ode.has_jacobian());
        let y = [th1, w1];
        let a = jacobian_2x2(&mut ode, 0.0, &y);
        let h = 1e-6;
        let (mut fp, mut fm) = ([0.0; 2], [0.0; 2]);
        for j in 0..2 {
            let (mut yp, mut ym) = (y, y);
            yp[j] += h;
            ym[j] -= h;
            ode.rhs(0.0, &yp, &mut fp).unwrap();
            ode.rhs(0.0, &ym, &mut fm).unwrap();
            let fd = [(fp[0] - fm[0]) / (2.0 * h), (fp[1] - fm[1]) / (2.0 * h)];
            for i in 0..2 {
                // Row scale: the differences of row i (both columns, so one column at a time
                // takes its row's largest entry from the analytic row).
                let scale = 1.0 + a[i][0].abs().max(a[i][1].abs()).max(fd[i].abs());
                let e = (a[i][j] - fd[i]).abs();
                proptest::prop_assert!(e <= 1e-6 * scale, "({}, {}): {:e} vs {:e}", i, j, a[i][j], fd[i]);
            }
        }
    }
}

#[test]
fn jacobian_allocates_nothing_after_construction() {
    let mut ode = arm_ode(true, [3.0, -1.0]);
    let y = [0.4, 1.3];
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    assert_jacobian_allocates_nothing(&mut ode, 0.2, &y, &mut jac);
    assert_eq!((jac[(0, 0)], jac[(0, 1)]), (0.0, 1.0));
}

/// The PUMA with its tool point on a wall (m = 1, k = 5): six joints, a curved manifold.
#[test]
fn puma_jacobian_allocates_nothing_after_construction() {
    let model = Model::from_urdf_file(PUMA_URDF).unwrap();
    let q = [0.3, 0.6, -2.9, 0.4, 0.9, -0.5];
    let v = [0.4, -0.3, 0.5, 0.7, -0.6, 0.9];
    let mut rbd = Data::new(&model);
    forward_kinematics(&model, &mut rbd, &q, None, None).unwrap();
    let tool = frame_placement(&model, &rbd, model.frame_id("tool").unwrap());
    let wall = PointOnPlane::new("wall", "tool", tool.translation.vector, Vector3::x()).unwrap();
    let mut stack = ConstraintStack::new(&model);
    stack.push(&model, Box::new(wall)).unwrap();
    let options = PartitionOptions::default();
    let partition =
        McClamrochPartition::new(model, stack, &q, CoordinateChoice::Automatic, options).unwrap();
    let torque = HeldTorque::new(DVector::from_column_slice(&[1.0, 20.0, 5.0, 0.1, 0.2, 0.0]));
    let mut ode = PartitionOde::new(partition, torque);
    assert!(ode.has_jacobian());
    let y = ode.state_from_joints(&q, &v).unwrap();
    let mut jac = faer::Mat::<f64>::zeros(10, 10);
    assert_jacobian_allocates_nothing(&mut ode, 0.1, &y, &mut jac);
    assert!((0..10).all(|i| (0..10).all(|j| jac[(i, j)].is_finite())));
    assert_eq!(jac[(0, 5)], 1.0);
}

#[test]
fn inputs_without_derivatives_leave_the_jacobian_to_differences() {
    let closure = |_: f64, _: &[f64], _: &[f64], tau: &mut [f64]| -> Result<(), ConstrainedError> {
        tau.fill(1.0);
        Ok(())
    };
    let mut ode = PartitionOde::new(arm(true), closure);
    assert!(!ode.has_jacobian());
    assert!(!closure.has_derivatives());
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    let e = ode.jacobian(0.0, &[0.1, 0.2], jac.as_mut()).unwrap_err();
    assert!(
        matches!(
            constrained_error(&e),
            ConstrainedError::DerivativesNotProvided { .. }
        ),
        "{e:?}"
    );
}

#[test]
fn a_constraint_without_derivatives_leaves_the_jacobian_to_differences() {
    let held = HeldTorque::new(DVector::from_column_slice(&[3.0, -1.0]));
    assert!(held.has_derivatives());
    let partition = arm_with(true, Box::new(CircleWithoutDerivatives(circle())));
    assert!(!partition.stack().has_derivatives());
    let mut ode = PartitionOde::new(partition, held.clone());
    assert!(!ode.has_jacobian());
    let y = [0.4, 1.3];
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    let e = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    assert!(
        matches!(
            e.cause().downcast_ref::<ConstrainedError>(),
            Some(ConstrainedError::DerivativesNotProvided { .. })
        ),
        "{e:?}"
    );
    // The right-hand side is that of the circle with its derivatives.
    let mut with = PartitionOde::new(arm(true), held);
    assert!(with.has_jacobian());
    let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
    ode.rhs(0.0, &y, &mut a).unwrap();
    with.rhs(0.0, &y, &mut b).unwrap();
    assert_eq!(a, b);
}

/// `τ = (−k θ₁, 0)`, whose derivative hook fails (`Fail`) or returns NaN (`Nan`).
#[derive(Debug, Clone, Copy)]
enum BrokenDerivatives {
    Fail,
    Nan,
}

impl TorqueInput for BrokenDerivatives {
    fn torque(
        &mut self,
        _t: f64,
        q: &[f64],
        _v: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ConstrainedError> {
        tau[0] = -2.0 * q[0];
        tau[1] = 0.0;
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
        dtau_dq: &mut DMatrix<f64>,
        _dtau_dv: &mut DMatrix<f64>,
    ) -> Result<(), ConstrainedError> {
        match self {
            Self::Fail => Err(ConstrainedError::NotConverged {
                what: "torque derivative",
                iterations: 3,
                residual: 1.0,
            }),
            Self::Nan => {
                dtau_dq[(0, 0)] = f64::NAN;
                Ok(())
            }
        }
    }
}

#[test]
fn failing_torque_derivatives_are_typed_errors() {
    let y = [0.4, 1.3];
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    let mut dy = [0.0; 2];
    // The hook's own error is the cause, as the rhs reports the torque's errors.
    let mut ode = PartitionOde::new(arm(true), BrokenDerivatives::Fail);
    assert!(ode.has_jacobian());
    ode.rhs(0.0, &y, &mut dy).unwrap();
    let e = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    assert!(
        matches!(
            e.cause().downcast_ref::<ConstrainedError>(),
            Some(ConstrainedError::NotConverged {
                what: "torque derivative",
                ..
            })
        ),
        "{e:?}"
    );
    // A NaN derivative stops at the descriptor's check of the hook's output.
    let mut ode = PartitionOde::new(arm(true), BrokenDerivatives::Nan);
    let e = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    match e.cause().downcast_ref::<ConstrainedError>() {
        Some(ConstrainedError::Dae(dae)) => {
            assert!(matches!(**dae, DaeError::NonFinite { .. }), "{dae:?}")
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_input_gives_the_errors_of_the_rhs() {
    let mut ode = arm_ode(true, [0.0, 0.0]);
    let mut jac = faer::Mat::<f64>::zeros(2, 2);
    let mut dy = [0.0; 2];
    for y in [
        &[0.1, 0.2, 0.3][..],
        &[f64::NAN, 0.0],
        &[0.0, f64::INFINITY],
    ] {
        let r = ode.rhs(0.0, y, &mut dy[..y.len().min(2)]).unwrap_err();
        let j = ode.jacobian(0.0, y, jac.as_mut()).unwrap_err();
        let (r, j) = (constrained_error(&r), constrained_error(&j));
        assert_eq!(r.to_string(), j.to_string());
        assert!(
            matches!(
                r,
                ConstrainedError::DimensionMismatch { .. } | ConstrainedError::NonFinite { .. }
            ),
            "{r:?}"
        );
    }
    // A non-finite torque: the rhs's NonFinite "tau", before any derivative.
    let mut ode = arm_ode(true, [f64::NAN, 0.0]);
    let r = ode.rhs(0.0, &[0.1, 0.2], &mut dy).unwrap_err();
    let j = ode.jacobian(0.0, &[0.1, 0.2], jac.as_mut()).unwrap_err();
    assert!(matches!(
        constrained_error(&r),
        ConstrainedError::NonFinite { what: "tau" }
    ));
    assert_eq!(
        constrained_error(&r).to_string(),
        constrained_error(&j).to_string()
    );
    // Wrong shapes of the outputs.
    let mut ode = arm_ode(true, [0.0, 0.0]);
    let mut wrong = faer::Mat::<f64>::zeros(2, 3);
    let e = ode.jacobian(0.0, &[0.1, 0.2], wrong.as_mut()).unwrap_err();
    assert!(matches!(
        constrained_error(&e),
        ConstrainedError::DimensionMismatch {
            expected: 2,
            got: 3,
            ..
        }
    ));
    let e = ode.rhs(0.0, &[0.1, 0.2], &mut [0.0; 3]).unwrap_err();
    assert!(matches!(
        constrained_error(&e),
        ConstrainedError::DimensionMismatch {
            expected: 2,
            got: 3,
            ..
        }
    ));
}
