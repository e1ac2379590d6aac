//! Property tests of the core algorithms on small random trees built with the builder: each test
//! checks one algorithm against another or against finite differences of forward kinematics
//! (Pinocchio's unit-test pattern: `unittest/crba.cpp`, `unittest/aba.cpp`,
//! `unittest/rnea-derivatives.cpp`).
//!
//! The tree: root (revolute, or a free flyer) → `b1` revolute → `b2` prismatic (with a merged
//! fixed child inertia) → `b3` revolute (frame `tool`); a branch `b4` revolute from `b1` → `b5`
//! revolute (optionally a mimic of `b3`, frame `finger`).

use nalgebra::{DMatrix, DVector, Vector6};
use proptest::prelude::*;
use tether_rbd::{
    aba, crba, forward_kinematics, frame_classical_acceleration, frame_jacobian,
    frame_jacobian_time_variation, frame_placement, frame_velocity, gravity_torques,
    nonlinear_effects, rnea, Data, FrameId, Model, RbdError, ReferenceFrame,
};

/// Number of random parameters the model strategy draws.
const NPARAM: usize = 100;

#[path = "support/random_tree.rs"]
mod random_tree;

fn random_model(p: &[f64], free_flyer: bool, mimic: bool) -> Model {
    random_tree::random_tree(p, free_flyer, mimic, true)
}

/// A random state `(q, v, a)` of `model` from the parameters (quaternions normalised).
fn random_state(model: &Model, p: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (q, [v, a]) = random_tree::random_state(model, p, 37, [2.0, 3.0]);
    (q, v, a)
}

fn case() -> impl Strategy<Value = (Vec<f64>, bool, bool)> {
    (
        prop::collection::vec(-1.0f64..1.0, NPARAM),
        any::<bool>(),
        any::<bool>(),
    )
}

/// τ, M, q̈, h, J, frame acceleration of one round of calls.
type Results = (
    DVector<f64>,
    DMatrix<f64>,
    DVector<f64>,
    DVector<f64>,
    DMatrix<f64>,
    Vector6<f64>,
);

fn rel_err(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / (1.0 + b.norm())
}

/// World velocity of a frame origin and its angular velocity, from a forward difference of
/// placements along `q ⊕ v h`.
fn fd_frame_velocity(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    f: FrameId,
    h: f64,
) -> Vector6<f64> {
    forward_kinematics(model, data, q, None, None).unwrap();
    let x0 = frame_placement(model, data, f);
    let q1 = model.integrate(q, v, h).unwrap();
    forward_kinematics(model, data, q1.as_slice(), None, None).unwrap();
    let x1 = frame_placement(model, data, f);
    let lin = (x1.translation.vector - x0.translation.vector) / h;
    let ang = (x1.rotation * x0.rotation.inverse()).scaled_axis() / h;
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let m = crba(&model, &mut data, &q).unwrap().clone();
        prop_assert!((&m - m.transpose()).norm() <= 1e-14 * m.norm());
        let eig = m.symmetric_eigenvalues();
        prop_assert!(eig.min() > 0.0, "eigenvalues {eig}");
    }

    #[test]
    fn aba_inverts_rnea((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, a) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let tau = DVector::from_column_slice(&a) * 4.0;
        let qdd = aba(&model, &mut data, &q, &v, tau.as_slice()).unwrap().clone();
        let back = rnea(&model, &mut data, &q, &v, qdd.as_slice()).unwrap().clone();
        prop_assert!(rel_err(&back, &tau) < 1e-10, "err {}", rel_err(&back, &tau));
    }

    #[test]
    fn rnea_at_rest_is_gravity((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let zero = vec![0.0; model.nv()];
        let r = rnea(&model, &mut data, &q, &zero, &zero).unwrap().clone();
        let g = gravity_torques(&model, &mut data, &q).unwrap().clone();
        prop_assert!(rel_err(&r, &g) < 1e-14);
        prop_assert!(g.norm() > 0.0);
    }

    #[test]
    fn rnea_is_mass_matrix_times_a_plus_h((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, a) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let tau = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let m = crba(&model, &mut data, &q).unwrap().clone();
        let h = nonlinear_effects(&model, &mut data, &q, &v).unwrap().clone();
        let expected = m * DVector::from_column_slice(&a) + h;
        prop_assert!(rel_err(&tau, &expected) < 1e-12, "err {}", rel_err(&tau, &expected));
    }

    #[test]
    fn crba_columns_are_rnea_differences((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let nv = model.nv();
        let zero = vec![0.0; nv];
        let m = crba(&model, &mut data, &q).unwrap().clone();
        let g = rnea(&model, &mut data, &q, &zero, &zero).unwrap().clone();
        for j in 0..nv {
            let mut e = vec![0.0; nv];
            e[j] = 1.0;
            let col = rnea(&model, &mut data, &q, &zero, &e).unwrap() - &g;
            let err = (col - m.column(j)).norm() / (1.0 + m.norm());
            prop_assert!(err < 1e-13, "column {j}: {err}");
        }
    }

    #[test]
    fn frame_jacobian_matches_finite_differences((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let nv = model.nv();
        let h = 1e-7;
        for name in ["tool", "finger"] {
            let f = model.frame_id(name).unwrap();
            let mut jw = DMatrix::zeros(6, nv);
            let mut jl = DMatrix::zeros(6, nv);
            frame_jacobian(&model, &mut data, &q, f, ReferenceFrame::LocalWorldAligned, &mut jw).unwrap();
            frame_jacobian(&model, &mut data, &q, f, ReferenceFrame::Local, &mut jl).unwrap();
            for j in 0..nv {
                let mut e = vec![0.0; nv];
                e[j] = 1.0;
                let fd = fd_frame_velocity(&model, &mut data, &q, &e, f, h);
                let col = Vector6::from_column_slice(jw.column(j).as_slice());
                let err = (col - fd).norm() / (1.0 + col.norm());
                prop_assert!(err < 1e-6, "{name} column {j}: {err}");
            }
            // frame_velocity is J v without J, in both reference frames.
            let v: Vec<f64> = (0..nv).map(|k| p[k % p.len()] - 0.5).collect();
            forward_kinematics(&model, &mut data, &q, Some(&v), None).unwrap();
            for (reference, jac) in [(ReferenceFrame::LocalWorldAligned, &jw), (ReferenceFrame::Local, &jl)] {
                let twist = frame_velocity(&model, &data, f, reference).unwrap();
                let expected = jac * DVector::from_column_slice(&v);
                let err = (twist - &expected).norm() / (1.0 + expected.norm());
                prop_assert!(err < 1e-13, "{name} {reference:?} twist: {err}");
            }
            forward_kinematics(&model, &mut data, &q, None, None).unwrap();
            let r = frame_placement(&model, &data, f).rotation.to_rotation_matrix().into_inner();
            for j in 0..nv {
                let lin = r * jl.fixed_view::<3, 1>(0, j);
                let ang = r * jl.fixed_view::<3, 1>(3, j);
                prop_assert!((lin - jw.fixed_view::<3, 1>(0, j)).norm() < 1e-12);
                prop_assert!((ang - jw.fixed_view::<3, 1>(3, j)).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn classical_acceleration_is_derivative_of_jacobian_times_velocity((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, a) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let nv = model.nv();
        let h = 1e-6;
        let vd = DVector::from_column_slice(&v);
        let ad = DVector::from_column_slice(&a);
        for name in ["tool", "finger"] {
            let f = model.frame_id(name).unwrap();
            // q(t) = q ⊕ (v t + a t²/2), v(t) = v + a t: central difference of J(q(t)) v(t).
            let mut jp = DMatrix::zeros(6, nv);
            let mut jm = DMatrix::zeros(6, nv);
            let dq_p = (&vd * h + &ad * (0.5 * h * h)) / h;
            let dq_m = (&vd * h - &ad * (0.5 * h * h)) / h;
            let qp = model.integrate(&q, dq_p.as_slice(), h).unwrap();
            let qm = model.integrate(&q, dq_m.as_slice(), -h).unwrap();
            frame_jacobian(&model, &mut data, qp.as_slice(), f, ReferenceFrame::LocalWorldAligned, &mut jp).unwrap();
            frame_jacobian(&model, &mut data, qm.as_slice(), f, ReferenceFrame::LocalWorldAligned, &mut jm).unwrap();
            let fd = (jp * (&vd + &ad * h) - jm * (&vd - &ad * h)) / (2.0 * h);
            let fd = Vector6::from_column_slice(fd.as_slice());
            let acc = frame_classical_acceleration(&model, &mut data, &q, &v, &a, f, ReferenceFrame::LocalWorldAligned).unwrap();
            let err = (acc - fd).norm() / (1.0 + acc.norm());
            prop_assert!(err < 1e-6, "{name}: {err}");
            // Local is the same vector in frame axes.
            let local = frame_classical_acceleration(&model, &mut data, &q, &v, &a, f, ReferenceFrame::Local).unwrap();
            forward_kinematics(&model, &mut data, &q, None, None).unwrap();
            let r = frame_placement(&model, &data, f).rotation;
            let lin = r * local.fixed_rows::<3>(0);
            let ang = r * local.fixed_rows::<3>(3);
            prop_assert!((lin - acc.fixed_rows::<3>(0)).norm() < 1e-12 * (1.0 + acc.norm()));
            prop_assert!((ang - acc.fixed_rows::<3>(3)).norm() < 1e-12 * (1.0 + acc.norm()));
        }
    }

    #[test]
    fn jacobian_time_variation_is_derivative_of_jacobian((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let nv = model.nv();
        let h = 1e-6;
        let f = model.frame_id("tool").unwrap();
        let qp = model.integrate(&q, &v, h).unwrap();
        let qm = model.integrate(&q, &v, -h).unwrap();
        for rf in [ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned] {
            let mut dj = DMatrix::zeros(6, nv);
            frame_jacobian_time_variation(&model, &mut data, &q, &v, f, rf, &mut dj).unwrap();
            let mut jp = DMatrix::zeros(6, nv);
            let mut jm = DMatrix::zeros(6, nv);
            frame_jacobian(&model, &mut data, qp.as_slice(), f, rf, &mut jp).unwrap();
            frame_jacobian(&model, &mut data, qm.as_slice(), f, rf, &mut jm).unwrap();
            let fd = (jp - jm) / (2.0 * h);
            let err = (&fd - &dj).norm() / (1.0 + dj.norm());
            prop_assert!(err < 1e-6, "{rf:?}: {err}");
        }
    }

    #[test]
    fn twenty_calls_on_one_data_agree((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, a) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let f = model.frame_id("tool").unwrap();
        let nv = model.nv();
        let mut first: Option<Results> = None;
        for _ in 0..20 {
            let tau = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
            let m = crba(&model, &mut data, &q).unwrap().clone();
            let qdd = aba(&model, &mut data, &q, &v, &a).unwrap().clone();
            let h = nonlinear_effects(&model, &mut data, &q, &v).unwrap().clone();
            let mut jac = DMatrix::zeros(6, nv);
            frame_jacobian(&model, &mut data, &q, f, ReferenceFrame::Local, &mut jac).unwrap();
            let acc = frame_classical_acceleration(&model, &mut data, &q, &v, &a, f, ReferenceFrame::Local).unwrap();
            let now = (tau, m, qdd, h, jac, acc);
            match &first {
                None => first = Some(now),
                Some(f0) => prop_assert!(*f0 == now),
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors((p, ff, mimic) in case()) {
        let model = random_model(&p, ff, mimic);
        let (q, v, a) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let f = model.frame_id("tool").unwrap();
        let short_q = &q[..q.len() - 1];
        let short_v = &v[..v.len() - 1];
        let mut nan_q = q.clone();
        nan_q[1] = f64::NAN;
        let mut nan_v = v.clone();
        nan_v[2] = f64::NAN;
        let dim = |r: Result<(), RbdError>| matches!(r, Err(RbdError::DimensionMismatch { .. }));
        let nonfinite = |r: Result<(), RbdError>| matches!(r, Err(RbdError::NonFinite { .. }));
        let mut jac = DMatrix::zeros(6, model.nv());
        prop_assert!(dim(rnea(&model, &mut data, short_q, &v, &a).map(|_| ())));
        prop_assert!(dim(rnea(&model, &mut data, &q, short_v, &a).map(|_| ())));
        prop_assert!(dim(crba(&model, &mut data, short_q).map(|_| ())));
        prop_assert!(dim(aba(&model, &mut data, &q, &v, short_v).map(|_| ())));
        prop_assert!(dim(nonlinear_effects(&model, &mut data, &q, short_v).map(|_| ())));
        prop_assert!(dim(gravity_torques(&model, &mut data, short_q).map(|_| ())));
        prop_assert!(dim(forward_kinematics(&model, &mut data, &q, Some(short_v), None)));
        prop_assert!(dim(frame_jacobian(&model, &mut data, short_q, f, ReferenceFrame::Local, &mut jac)));
        prop_assert!(dim(frame_classical_acceleration(&model, &mut data, &q, &v, short_v, f, ReferenceFrame::Local).map(|_| ())));
        prop_assert!(nonfinite(rnea(&model, &mut data, &nan_q, &v, &a).map(|_| ())));
        prop_assert!(nonfinite(rnea(&model, &mut data, &q, &nan_v, &a).map(|_| ())));
        prop_assert!(nonfinite(crba(&model, &mut data, &nan_q).map(|_| ())));
        prop_assert!(nonfinite(aba(&model, &mut data, &q, &nan_v, &a).map(|_| ())));
        prop_assert!(nonfinite(nonlinear_effects(&model, &mut data, &q, &nan_v).map(|_| ())));
        prop_assert!(nonfinite(gravity_torques(&model, &mut data, &nan_q).map(|_| ())));
        prop_assert!(nonfinite(forward_kinematics(&model, &mut data, &nan_q, None, None)));
        prop_assert!(nonfinite(frame_jacobian(&model, &mut data, &nan_q, f, ReferenceFrame::Local, &mut jac)));
        prop_assert!(nonfinite(frame_classical_acceleration(&model, &mut data, &q, &nan_v, &a, f, ReferenceFrame::Local).map(|_| ())));
        // a Data made for another model is refused, not indexed out of bounds
        let other = random_model(&p, !ff, mimic);
        let mut other_data = Data::new(&other);
        prop_assert!(dim(crba(&model, &mut other_data, &q).map(|_| ())));
    }
}
