//! Property tests of the dynamics derivatives `rnea_derivatives` and `aba_derivatives`, against
//! central finite differences of `rnea` / `aba` and against the identities between the two, over
//! random states of:
//! - random builder trees (root revolute or free flyer → revolute → prismatic with a merged fixed
//!   child → revolute with armature; a branch of two revolutes, the last optionally a mimic);
//! - the bundled `models/puma560.urdf`, `models/panda.urdf`, the PUMA on a pedestal with a
//!   free-flyer root and the mimic test arm of `tests/data/pinocchio/` (a missing file fails).
//!
//! Finite differences: central, step `FD_STEP`, in the tangent space through `Model::integrate`
//! (Pinocchio's `unittest/rnea-derivatives.cpp` pattern); tolerance `FD_TOL` relative to
//! `max(1, max |entry|, max |f|)` (the round-off of a difference grows with the function `f`
//! differentiated: `ε |f| / step`, amplified by the conditioning of `M` for `aba`).

use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector6};
use proptest::prelude::*;
use tether_rbd::{
    aba, aba_derivatives, crba, rnea, rnea_derivatives, rnea_derivatives_with_external_forces,
    rnea_with_external_forces, Data, Model, RbdError,
};

const CASES: u32 = 32;
/// Step of the central finite differences.
const FD_STEP: f64 = 1e-6;
/// Relative tolerance of a finite-difference comparison (truncation ~ step², round-off ~ ε/step).
const FD_TOL: f64 = 1e-6;
/// Relative tolerance of an identity between two exact computations.
const EXACT_TOL: f64 = 1e-10;
/// Number of random numbers a case draws for its model and state.
const NPARAM: usize = 120;

#[path = "support/bundled.rs"]
mod bundled;
use bundled::case_model;

#[path = "support/random_tree.rs"]
mod random_tree;
use random_tree::Params;

/// Every model of [`case_model`].
fn case() -> impl Strategy<Value = (u8, Vec<f64>)> {
    (0u8..8, prop::collection::vec(-1.0f64..1.0, NPARAM))
}

/// Random `(q, v, a, tau)` of `model`, quaternions unit.
fn random_state(model: &Model, p: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let (q, [v, a, tau]) = random_tree::random_state(model, p, 61, [2.0, 3.0, 5.0]);
    (q, v, a, tau)
}

fn basis(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

/// `max |a − b| / max(1, max |b|)`.
fn rel_dev(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax().max(1.0)
}

/// `max |analytic − differences| / max(1, max |analytic|, max |f|)` of a finite-difference
/// comparison, `f` the value of the differentiated function at the state.
fn fd_dev(analytic: &DMatrix<f64>, differences: &DMatrix<f64>, f: &DVector<f64>) -> f64 {
    let scale = analytic.amax().max(f.amax()).max(1.0);
    (analytic - differences).amax() / scale
}

/// Central differences of `f` along `q ⊕ (±h e_k)` (columns `k`).
fn fd_dq(model: &Model, q: &[f64], mut f: impl FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let nv = model.nv();
    let mut out = DMatrix::zeros(nv, nv);
    for k in 0..nv {
        let e = basis(nv, k);
        let qp = model.integrate(q, &e, FD_STEP).unwrap();
        let qm = model.integrate(q, &e, -FD_STEP).unwrap();
        let col = (f(qp.as_slice()) - f(qm.as_slice())) / (2.0 * FD_STEP);
        out.set_column(k, &col);
    }
    out
}

/// Central differences of `f` along `x ± h e_k` of a velocity-sized argument.
fn fd_dx(x: &[f64], mut f: impl FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let n = x.len();
    let mut out = DMatrix::zeros(n, n);
    for k in 0..n {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[k] += FD_STEP;
        xm[k] -= FD_STEP;
        let col = (f(&xp) - f(&xm)) / (2.0 * FD_STEP);
        out.set_column(k, &col);
    }
    out
}

/// A wrench on every body, from the parameters.
fn random_wrenches(model: &Model, p: &[f64]) -> Vec<Vector6<f64>> {
    let mut ps = Params { p, k: 7 };
    (0..=model.nbodies())
        .map(|_| Vector6::from_fn(|_, _| 3.0 * ps.next()))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn rnea_derivatives_match_central_differences((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let (dq, dv) = rnea_derivatives(&model, &mut data, &q, &v, &a).unwrap();
        let (dq, dv) = (dq.clone(), dv.clone());
        let m = data.mass_matrix().clone();
        let t0 = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let fq = fd_dq(&model, &q, |q| rnea(&model, &mut data, q, &v, &a).unwrap().clone());
        let fv = fd_dx(&v, |v| rnea(&model, &mut data, &q, v, &a).unwrap().clone());
        let fa = fd_dx(&a, |a| rnea(&model, &mut data, &q, &v, a).unwrap().clone());
        prop_assert!(fd_dev(&dq, &fq, &t0) < FD_TOL, "dtau/dq: {:e}", fd_dev(&dq, &fq, &t0));
        prop_assert!(fd_dev(&dv, &fv, &t0) < FD_TOL, "dtau/dv: {:e}", fd_dev(&dv, &fv, &t0));
        prop_assert!(fd_dev(&m, &fa, &t0) < FD_TOL, "dtau/da: {:e}", fd_dev(&m, &fa, &t0));
        let crba_m = crba(&model, &mut data, &q).unwrap().clone();
        prop_assert!(rel_dev(&m, &crba_m) < EXACT_TOL, "M vs crba: {:e}", rel_dev(&m, &crba_m));
    }

    #[test]
    fn rnea_derivatives_with_external_forces_match_central_differences((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a, _) = random_state(&model, &p);
        let fext = random_wrenches(&model, &p);
        let mut data = Data::new(&model);
        let (dq, dv) = rnea_derivatives_with_external_forces(&model, &mut data, &q, &v, &a, &fext)
            .unwrap();
        let (dq, dv) = (dq.clone(), dv.clone());
        let mut tau = |q: &[f64], v: &[f64]| {
            rnea_with_external_forces(&model, &mut data, q, v, &a, &fext).unwrap().clone()
        };
        let t0 = tau(&q, &v);
        let fq = fd_dq(&model, &q, |q| tau(q, &v));
        let fv = fd_dx(&v, |v| tau(&q, v));
        prop_assert!(fd_dev(&dq, &fq, &t0) < FD_TOL, "dtau/dq: {:e}", fd_dev(&dq, &fq, &t0));
        prop_assert!(fd_dev(&dv, &fv, &t0) < FD_TOL, "dtau/dv: {:e}", fd_dev(&dv, &fv, &t0));
    }

    #[test]
    fn aba_derivatives_match_central_differences((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, _, tau) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let (dq, dv, dtau) = aba_derivatives(&model, &mut data, &q, &v, &tau).unwrap();
        let (dq, dv, dtau) = (dq.clone(), dv.clone(), dtau.clone());
        let a0 = aba(&model, &mut data, &q, &v, &tau).unwrap().clone();
        let fq = fd_dq(&model, &q, |q| aba(&model, &mut data, q, &v, &tau).unwrap().clone());
        let fv = fd_dx(&v, |v| aba(&model, &mut data, &q, v, &tau).unwrap().clone());
        let ft = fd_dx(&tau, |t| aba(&model, &mut data, &q, &v, t).unwrap().clone());
        prop_assert!(fd_dev(&dq, &fq, &a0) < FD_TOL, "dqdd/dq: {:e}", fd_dev(&dq, &fq, &a0));
        prop_assert!(fd_dev(&dv, &fv, &a0) < FD_TOL, "dqdd/dv: {:e}", fd_dev(&dv, &fv, &a0));
        prop_assert!(fd_dev(&dtau, &ft, &a0) < FD_TOL, "dqdd/dtau: {:e}", fd_dev(&dtau, &ft, &a0));
    }

    #[test]
    fn aba_derivatives_are_minus_inverse_mass_times_rnea_derivatives((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, _, tau) = random_state(&model, &p);
        let nv = model.nv();
        let mut data = Data::new(&model);
        let qdd = aba(&model, &mut data, &q, &v, &tau).unwrap().clone();
        let (dq, dv, minv) = aba_derivatives(&model, &mut data, &q, &v, &tau).unwrap();
        let (dq, dv, minv) = (dq.clone(), dv.clone(), minv.clone());
        prop_assert_eq!(&minv, &minv.transpose());
        let m = crba(&model, &mut data, &q).unwrap().clone();
        let eye = DMatrix::identity(nv, nv);
        prop_assert!(rel_dev(&(&m * &minv), &eye) < EXACT_TOL, "M M⁻¹ − 1");
        let (tq, tv) = rnea_derivatives(&model, &mut data, &q, &v, qdd.as_slice()).unwrap();
        let (tq, tv) = (tq.clone(), tv.clone());
        // M ∂q̈/∂q = −∂τ/∂q, M ∂q̈/∂q̇ = −∂τ/∂q̇ at (q, q̇, q̈ = ABA(q, q̇, τ))
        prop_assert!(rel_dev(&(&m * &dq), &(-&tq)) < EXACT_TOL, "q: {:e}", rel_dev(&(&m * &dq), &(-&tq)));
        prop_assert!(rel_dev(&(&m * &dv), &(-&tv)) < EXACT_TOL, "v: {:e}", rel_dev(&(&m * &dv), &(-&tv)));
        prop_assert!(rel_dev(&dq, &(-&minv * &tq)) < EXACT_TOL);
        prop_assert!(rel_dev(&dv, &(-&minv * &tv)) < EXACT_TOL);
    }

    #[test]
    fn twenty_derivative_calls_on_one_data_agree((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a, tau) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let mut first: Option<Vec<DMatrix<f64>>> = None;
        for _ in 0..20 {
            let (tq, tv) = rnea_derivatives(&model, &mut data, &q, &v, &a).unwrap();
            let mut now = vec![tq.clone(), tv.clone(), data.mass_matrix().clone()];
            let (aq, av, at) = aba_derivatives(&model, &mut data, &q, &v, &tau).unwrap();
            now.extend([aq.clone(), av.clone(), at.clone()]);
            // other algorithms in between do not disturb the next call
            rnea(&model, &mut data, &q, &v, &a).unwrap();
            match &first {
                None => first = Some(now),
                Some(f0) => prop_assert!(*f0 == now),
            }
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a, tau) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let dim = |r: Result<(), RbdError>| matches!(r, Err(RbdError::DimensionMismatch { .. }));
        let nonfinite = |r: Result<(), RbdError>| matches!(r, Err(RbdError::NonFinite { .. }));
        let short = &v[..v.len() - 1];
        let mut nan_q = q.clone();
        nan_q[0] = f64::NAN;
        prop_assert!(dim(rnea_derivatives(&model, &mut data, &q, &v, short).map(|_| ())));
        prop_assert!(dim(aba_derivatives(&model, &mut data, &q, short, &tau).map(|_| ())));
        prop_assert!(nonfinite(rnea_derivatives(&model, &mut data, &nan_q, &v, &a).map(|_| ())));
        prop_assert!(nonfinite(aba_derivatives(&model, &mut data, &nan_q, &v, &tau).map(|_| ())));
        let fext = vec![Vector6::zeros(); model.nbodies()];
        prop_assert!(dim(
            rnea_derivatives_with_external_forces(&model, &mut data, &q, &v, &a, &fext).map(|_| ())
        ));
        // a Data made for another model is refused, not indexed out of bounds
        let other = case_model((which + 1) % 8, &p);
        let mut other_data = Data::new(&other);
        if other.nv() != model.nv() || other.nbodies() != model.nbodies() {
            prop_assert!(dim(rnea_derivatives(&model, &mut other_data, &q, &v, &a).map(|_| ())));
        }
    }
}

/// A tree numbered breadth first (root → a, b; a → c; b → d: the subtree of `a` is bodies 2 and
/// 4, not contiguous), with a prismatic joint and armature: the recursions need no depth-first
/// numbering.
#[test]
fn breadth_first_numbering_is_handled() {
    use nalgebra::{Isometry3, Matrix3, Translation3, Vector3};
    use tether_rbd::{BodyId, Inertia, JointKind, JointProperties, ModelBuilder};
    for free_flyer in [false, true] {
        let mut b = ModelBuilder::new("bfs");
        let inertia = |k: f64| {
            Inertia::new(
                1.0 + 0.3 * k,
                Vector3::new(0.05 * k, -0.1, 0.2),
                Matrix3::from_diagonal(&Vector3::new(0.03, 0.04, 0.05 + 0.005 * k)),
            )
        };
        let place = |k: f64| {
            Isometry3::from_parts(
                Translation3::new(0.1 * k, -0.2, 0.3),
                UnitQuaternion::from_euler_angles(0.3 * k, 0.1, -0.4),
            )
        };
        let rev = |axis| JointKind::Revolute { axis };
        let root_kind = if free_flyer {
            JointKind::FreeFlyer
        } else {
            rev(Vector3::z_axis())
        };
        let root = b
            .add_body(BodyId(0), "root", root_kind, place(0.0), inertia(0.0), "r")
            .unwrap();
        let a = b
            .add_body(
                root,
                "ja",
                rev(Vector3::x_axis()),
                place(1.0),
                inertia(1.0),
                "a",
            )
            .unwrap();
        let bb = b
            .add_body(
                root,
                "jb",
                rev(Vector3::y_axis()),
                place(2.0),
                inertia(2.0),
                "b",
            )
            .unwrap();
        let prismatic = JointKind::Prismatic {
            axis: Vector3::x_axis(),
        };
        b.add_body(a, "jc", prismatic, place(3.0), inertia(3.0), "c")
            .unwrap();
        let d = b
            .add_body(
                bb,
                "jd",
                rev(Vector3::z_axis()),
                place(4.0),
                inertia(4.0),
                "d",
            )
            .unwrap();
        let props = JointProperties {
            armature: 0.2,
            ..Default::default()
        };
        b.set_joint_properties(d, props).unwrap();
        let model = b.build().unwrap();
        let p: Vec<f64> = (0..NPARAM).map(|k| ((k as f64) * 0.37).sin()).collect();
        let (q, v, a, tau) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let (dq, dv, minv) = aba_derivatives(&model, &mut data, &q, &v, &tau).unwrap();
        let (dq, dv, minv) = (dq.clone(), dv.clone(), minv.clone());
        let m = crba(&model, &mut data, &q).unwrap().clone();
        let eye = DMatrix::identity(model.nv(), model.nv());
        assert!(rel_dev(&(&m * &minv), &eye) < EXACT_TOL);
        let a0 = aba(&model, &mut data, &q, &v, &tau).unwrap().clone();
        let fq = fd_dq(&model, &q, |q| {
            aba(&model, &mut data, q, &v, &tau).unwrap().clone()
        });
        let fv = fd_dx(&v, |v| aba(&model, &mut data, &q, v, &tau).unwrap().clone());
        assert!(
            fd_dev(&dq, &fq, &a0) < FD_TOL,
            "{:e}",
            fd_dev(&dq, &fq, &a0)
        );
        assert!(
            fd_dev(&dv, &fv, &a0) < FD_TOL,
            "{:e}",
            fd_dev(&dv, &fv, &a0)
        );
        let (tq, _) = rnea_derivatives(&model, &mut data, &q, &v, &a).unwrap();
        let tq = tq.clone();
        let t0 = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let fq = fd_dq(&model, &q, |q| {
            rnea(&model, &mut data, q, &v, &a).unwrap().clone()
        });
        assert!(
            fd_dev(&tq, &fq, &t0) < FD_TOL,
            "{:e}",
            fd_dev(&tq, &fq, &t0)
        );
    }
}
