//! The analytic Jacobian of `ReducedSystem`: allocation-free, typed errors, and what it saves
//! the BDF on the 10 s peg-in-hole task of Tahboub et al. 1991 (Table 1; open loop under the
//! feed-forward torque, rtol 1e-6, atol 1e-8, outputs every 0.01 s).

use tether_test_support::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

use std::sync::Arc;

use nalgebra::{DVector, Isometry3, Unit, UnitQuaternion, Vector3, Vector6};
use tether_constrained::{
    ConstrainedError, DesiredTrajectory, HeldTorque, ReducedOptions, ReducedSystem,
    ReducedTaskModel, TaskFrame, TaskMotion,
};
use tether_dae::{Bdf, BdfOptions, EvalError, OdeIntegrator, OdeSystem, SolverStats};
use tether_rbd::{forward_kinematics, frame_placement, Data, Model};

fn puma() -> Arc<Model> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/puma560.urdf");
    Arc::new(Model::from_urdf_file(path).unwrap())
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

fn constrained_error(e: &EvalError) -> &ConstrainedError {
    e.downcast_ref::<ConstrainedError>()
        .expect("a ConstrainedError")
}

#[test]
fn jacobian_allocates_nothing() {
    let model = puma();
    let tau = DVector::from_vec(vec![1.0, 30.0, 8.0, 0.1, 0.2, 0.05]);
    let mut ode = peg_system(&model, HeldTorque::new(tau)).with_state_independent_input();
    assert!(ode.has_jacobian());
    let y = [
        0.3, 0.6, -2.9, 0.4, 0.9, -0.5, 0.4, -0.3, 0.5, 0.7, -0.6, 0.9,
    ];
    let mut jac = faer::Mat::<f64>::zeros(12, 12);
    for count in [false, true] {
        let before = allocations();
        ode.jacobian(0.1, &y, jac.as_mut()).unwrap();
        if count {
            assert_eq!(allocations() - before, 0, "the Jacobian allocated");
        }
    }
    for i in 0..6 {
        assert_eq!(jac[(i, i + 6)], 1.0);
        assert_eq!(jac[(i, i)], 0.0);
    }
}

#[test]
fn jacobian_is_opt_in() {
    let model = puma();
    let ode = peg_system(&model, HeldTorque::new(DVector::zeros(6)));
    assert!(!ode.has_jacobian());
}

#[test]
fn singular_task_matrix_is_the_error_of_the_rhs() {
    let model = puma();
    let mut ode =
        peg_system(&model, HeldTorque::new(DVector::zeros(6))).with_state_independent_input();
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
    let mut ode = peg_system(&model, HeldTorque::new(nan_tau)).with_state_independent_input();
    let e = ode.jacobian(0.0, &y, jac.as_mut()).unwrap_err();
    assert!(
        matches!(constrained_error(&e), ConstrainedError::NonFinite { .. }),
        "{e:?}"
    );
    // Velocities so large that the velocity terms overflow.
    let mut ode =
        peg_system(&model, HeldTorque::new(DVector::zeros(6))).with_state_independent_input();
    let mut fast = y;
    fast[6..].fill(1e200);
    let e = ode.jacobian(0.0, &fast, jac.as_mut()).unwrap_err();
    assert!(
        matches!(constrained_error(&e), ConstrainedError::NonFinite { .. }),
        "{e:?}"
    );
}

/// The peg-in-hole motion of Tahboub et al. 1991, Table 1: from q₀, the tool pushed along and
/// turned about its z axis (T) with `v_t = −c_v (t² − D t)`, `ω_t = −c_ω (t² − D t)`
/// (c_v = 0.0012 m/s³, c_ω = 0.003 rad/s³, D = 10 s), desired contact f_n = 0.1 N,
/// f_b = 0.2 N, τ_n = τ_b = 0.01 N·m.
#[derive(Debug, Clone)]
struct PegMotion {
    q0: [f64; 6],
    tool0: Isometry3<f64>,
}

const DURATION: f64 = 10.0;

impl PegMotion {
    fn new(model: &Model) -> Self {
        let q0 = [0.0, 0.5, -3.3, 0.0, 2.8 - std::f64::consts::FRAC_PI_2, 0.0];
        let mut data = Data::new(model);
        forward_kinematics(model, &mut data, &q0, None, None).unwrap();
        let tool0 = frame_placement(model, &data, model.frame_id("tool").unwrap());
        Self { q0, tool0 }
    }

    /// Position, rate and acceleration of `−c (t³/3 − D t²/2)` on [0, D].
    fn profile(c: f64, t: f64) -> (f64, f64, f64) {
        let t = t.clamp(0.0, DURATION);
        let d = DURATION;
        (
            -c * (t * t * t / 3.0 - d * t * t / 2.0),
            -c * (t * t - d * t),
            -c * (2.0 * t - d),
        )
    }
}

impl TaskMotion for PegMotion {
    fn duration(&self) -> f64 {
        DURATION
    }
    fn tool_motion(&self, t: f64) -> (Isometry3<f64>, Vector6<f64>, Vector6<f64>) {
        let axis = Unit::new_normalize(self.tool0.rotation * Vector3::z());
        let ((s, vt, dvt), (th, wt, dwt)) = (Self::profile(0.0012, t), Self::profile(0.003, t));
        let a = axis.into_inner();
        let mut pose = self.tool0;
        pose.translation.vector += a * s;
        pose.rotation = UnitQuaternion::from_axis_angle(&axis, th) * self.tool0.rotation;
        let screw = |lin: f64, ang: f64| {
            Vector6::new(
                a.x * lin,
                a.y * lin,
                a.z * lin,
                a.x * ang,
                a.y * ang,
                a.z * ang,
            )
        };
        (pose, screw(vt, wt), screw(dvt, dwt))
    }
    fn desired_unknowns(&self, t: f64) -> Vector6<f64> {
        let mut z = self.wrench_in_task();
        z[0] = Self::profile(0.0012, t).2;
        z[3] = Self::profile(0.003, t).2;
        z
    }
    fn wrench_in_task(&self) -> Vector6<f64> {
        Vector6::new(0.0, 0.1, 0.2, 0.0, 0.01, 0.01)
    }
    fn task_frame(&self) -> TaskFrame {
        TaskFrame::peg_in_hole()
    }
    fn start_guess(&self) -> [f64; 6] {
        self.q0
    }
}

/// BDF statistics, the largest joint error against the desired q_d over the outputs, and the
/// wall time of the solve (s).
fn peg_bdf_run(analytic: bool) -> (SolverStats, f64, f64) {
    let model = puma();
    let motion = PegMotion::new(&model);
    let mut input = DesiredTrajectory::new(Arc::clone(&model), "tool", motion).unwrap();
    let mut reference = input.clone();
    let start = input.state(0.0).unwrap();
    let y0: Vec<f64> = start.q.iter().chain(start.v.iter()).copied().collect();
    let mut ode = peg_system(&model, input);
    if analytic {
        ode = ode.with_state_independent_input();
    }
    let t_out: Vec<f64> = (1..=1000).map(|k| k as f64 * 0.01).collect();
    let options = BdfOptions {
        rtol: 1e-6,
        atol: 1e-8,
        atol_vec: Some(vec![1e-8; 12]),
        ..Default::default()
    };
    let mut solver = Bdf::new(options).unwrap();
    let clock = std::time::Instant::now();
    let sol = solver.solve(&mut ode, 0.0, &y0, &t_out).unwrap();
    let wall = clock.elapsed().as_secs_f64();
    let mut err: f64 = 0.0;
    for (k, &t) in sol.t.iter().enumerate() {
        let q_d = reference.state(t).unwrap().q;
        for i in 0..6 {
            err = err.max((sol.state(k)[i] - q_d[i]).abs());
        }
    }
    (sol.stats, err, wall)
}

#[test]
fn analytic_jacobian_saves_the_bdf_its_difference_columns() {
    let (fd, fd_err, fd_wall) = peg_bdf_run(false);
    let (an, an_err, an_wall) = peg_bdf_run(true);
    for (name, s, e, w) in [
        ("differences", fd, fd_err, fd_wall),
        ("analytic", an, an_err, an_wall),
    ] {
        println!(
            "{name}: steps {}, f_evals {} (fd {}), jac_evals {} (analytic {}), \
             max |q − q_d| {e:.3e}, {:.1} ms",
            s.steps,
            s.f_evals,
            s.fd_evals,
            s.jac_evals,
            s.analytic_jacobian_evals,
            1e3 * w
        );
    }
    assert_eq!(an.fd_evals, 0);
    assert_eq!(an.analytic_jacobian_evals, an.jac_evals);
    assert!(an.f_evals <= 100, "{} calls", an.f_evals);
    // Same accuracy: the differenced Jacobian was already accurate enough for Newton.
    assert!(an_err <= 1.1 * fd_err, "{an_err:e} against {fd_err:e}");
}
