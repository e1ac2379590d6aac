//! Property tests of `frame_kinematics_derivatives` (LocalWorldAligned twist and classical
//! acceleration of a frame, and their derivatives) over random states and frames of the bundled
//! `models/puma560.urdf`, `models/panda.urdf`, the PUMA on a free-flying pedestal and the mimic
//! arm of `tests/data/pinocchio/` (a missing file fails):
//! - V, A and J against `frame_jacobian` · v and `frame_classical_acceleration` (exact, `EXACT_TOL`);
//! - `∂V/∂q`, `∂A/∂q`, `∂A/∂q̇`, `∂A/∂q̈ = J` against central differences of
//!   `frame_jacobian` · v and `frame_classical_acceleration` (tangent space through
//!   `Model::integrate`), and `∂(Jᵀ W)/∂q` (fixed wrench W) against central differences of
//!   `frame_jacobian`ᵀ W; tolerance `FD_TOL` relative to `max(1, max |entry|, max |f|)`.

use nalgebra::{DMatrix, DVector, Vector6};
use proptest::prelude::*;
use tether_rbd::{
    frame_classical_acceleration, frame_jacobian, frame_kinematics_derivatives, Data,
    FrameDerivatives, FrameId, Model, RbdError, ReferenceFrame,
};

const CASES: u32 = 32;
/// Step of the central finite differences.
const FD_STEP: f64 = 1e-6;
/// Relative tolerance of a finite-difference comparison (truncation ~ step², round-off ~ ε/step).
const FD_TOL: f64 = 1e-6;
/// Relative tolerance of an identity between two exact computations.
const EXACT_TOL: f64 = 1e-12;
const NPARAM: usize = 40;
const LWA: ReferenceFrame = ReferenceFrame::LocalWorldAligned;

#[path = "support/bundled.rs"]
mod bundled;
#[path = "support/random_tree.rs"]
mod random_tree;
use bundled::{MIMIC_ARM, PANDA, PEDESTAL, PUMA};

/// Random `(q, v, a)` of `model` from `p` (entries in [−1, 1]), quaternions unit.
fn random_state(model: &Model, p: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (q, [v, a]) = random_tree::random_state(model, p, 0, [2.0, 3.0]);
    (q, v, a)
}

/// `max |analytic − differences| / max(1, max |analytic|, max |f|)`.
fn fd_dev(analytic: &DMatrix<f64>, differences: &DMatrix<f64>, f: &DVector<f64>) -> f64 {
    let scale = analytic.amax().max(f.amax()).max(1.0);
    (analytic - differences).amax() / scale
}

/// Central differences (len f × nv) of `f` along `x ± h e_k`, or `q ⊕ (±h e_k)` if `model` is
/// given.
fn differences(
    model: Option<&Model>,
    x: &[f64],
    nv: usize,
    mut f: impl FnMut(&[f64]) -> DVector<f64>,
) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(f(x).len(), nv);
    for k in 0..nv {
        let (xp, xm) = match model {
            Some(m) => {
                let mut e = vec![0.0; nv];
                e[k] = 1.0;
                (
                    m.integrate(x, &e, FD_STEP).unwrap().as_slice().to_vec(),
                    m.integrate(x, &e, -FD_STEP).unwrap().as_slice().to_vec(),
                )
            }
            None => {
                let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
                xp[k] += FD_STEP;
                xm[k] -= FD_STEP;
                (xp, xm)
            }
        };
        out.set_column(k, &((f(&xp) - f(&xm)) / (2.0 * FD_STEP)));
    }
    out
}

fn twist(model: &Model, data: &mut Data, q: &[f64], v: &[f64], frame: FrameId) -> DVector<f64> {
    let mut jac = DMatrix::zeros(6, model.nv());
    frame_jacobian(model, data, q, frame, LWA, &mut jac).unwrap();
    jac * DVector::from_column_slice(v)
}

fn acceleration(
    model: &Model,
    data: &mut Data,
    (q, v, a): (&[f64], &[f64], &[f64]),
    frame: FrameId,
) -> DVector<f64> {
    let acc = frame_classical_acceleration(model, data, q, v, a, frame, LWA).unwrap();
    DVector::from_column_slice(acc.as_slice())
}

/// A case: model `which`, the frame at `pick ∈ [0, 1)` of its frames (the universe excluded)
/// and a random state.
type Case = (&'static Model, FrameId, Vec<f64>, Vec<f64>, Vec<f64>);

fn case(which: usize, pick: f64, p: &[f64]) -> Case {
    let model: &Model = [&PUMA, &PANDA, &PEDESTAL, &MIMIC_ARM][which];
    let frame = FrameId(1 + ((model.frames().len() - 1) as f64 * pick) as usize);
    let (q, v, a) = random_state(model, p);
    (model, frame, q, v, a)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn frame_derivatives_match_central_differences(
        which in 0usize..4,
        pick in 0.0f64..1.0,
        p in prop::collection::vec(-1.0f64..1.0, NPARAM),
    ) {
        let (model, frame, q, v, a) = case(which, pick, &p);
        let nv = model.nv();
        let mut data = Data::new(model);
        let mut fd = FrameDerivatives::new(model);
        frame_kinematics_derivatives(model, &mut fd, &q, &v, &a, frame).unwrap();

        let mut jac = DMatrix::zeros(6, nv);
        frame_jacobian(model, &mut data, &q, frame, LWA, &mut jac).unwrap();
        let v0 = twist(model, &mut data, &q, &v, frame);
        let a0 = acceleration(model, &mut data, (&q, &v, &a), frame);
        let tw = DVector::from_column_slice(fd.twist().as_slice());
        let ac = DVector::from_column_slice(fd.acceleration().as_slice());
        let exact = |x: &DVector<f64>, y: &DVector<f64>| (x - y).amax() / y.amax().max(1.0);
        prop_assert!((fd.jacobian() - &jac).amax() < EXACT_TOL * jac.amax().max(1.0));
        prop_assert!(exact(&tw, &v0) < EXACT_TOL, "V: {:e}", exact(&tw, &v0));
        prop_assert!(exact(&ac, &a0) < EXACT_TOL, "A: {:e}", exact(&ac, &a0));

        let dv_dq = differences(Some(model), &q, nv, |q| twist(model, &mut data, q, &v, frame));
        let dev = fd_dev(fd.twist_dq(), &dv_dq, &v0);
        prop_assert!(dev < FD_TOL, "dV/dq: {:e}", dev);
        let da_dq = differences(Some(model), &q, nv, |q| {
            acceleration(model, &mut data, (q, &v, &a), frame)
        });
        let dev = fd_dev(fd.acceleration_dq(), &da_dq, &a0);
        prop_assert!(dev < FD_TOL, "dA/dq: {:e}", dev);
        let da_dv = differences(None, &v, nv, |v| {
            acceleration(model, &mut data, (&q, v, &a), frame)
        });
        let dev = fd_dev(fd.acceleration_dv(), &da_dv, &a0);
        prop_assert!(dev < FD_TOL, "dA/dv: {:e}", dev);
        let da_da = differences(None, &a, nv, |a| {
            acceleration(model, &mut data, (&q, &v, a), frame)
        });
        let dev = fd_dev(fd.jacobian(), &da_da, &a0);
        prop_assert!(dev < FD_TOL, "dA/da: {:e}", dev);
    }

    #[test]
    fn jacobian_transpose_derivative_matches_central_differences(
        which in 0usize..4,
        pick in 0.0f64..1.0,
        p in prop::collection::vec(-1.0f64..1.0, NPARAM),
    ) {
        let (model, frame, q, v, a) = case(which, pick, &p);
        let nv = model.nv();
        let wrench = Vector6::from_fn(|i, _| 3.0 * p[(7 * i + 3) % NPARAM]);
        let mut fd = FrameDerivatives::new(model);
        frame_kinematics_derivatives(model, &mut fd, &q, &v, &a, frame).unwrap();
        let mut analytic = DMatrix::from_element(nv, nv, 0.5);
        fd.add_jacobian_transpose_derivative(model, &wrench, &mut analytic).unwrap();
        analytic.add_scalar_mut(-0.5);
        let mut data = Data::new(model);
        let mut jtw = |q: &[f64]| {
            let mut jac = DMatrix::zeros(6, nv);
            frame_jacobian(model, &mut data, q, frame, LWA, &mut jac).unwrap();
            jac.transpose() * DVector::from_column_slice(wrench.as_slice())
        };
        let f0 = jtw(&q);
        let fd_q = differences(Some(model), &q, nv, jtw);
        let dev = fd_dev(&analytic, &fd_q, &f0);
        prop_assert!(dev < FD_TOL, "d(J^T W)/dq: {:e}", dev);
    }
}

#[test]
fn wrong_inputs_are_typed_errors() {
    let (puma, panda): (&Model, &Model) = (&PUMA, &PANDA);
    let mut fd = FrameDerivatives::new(puma);
    let tool = puma.frame_id("tool").unwrap();
    let z = [0.0; 6];
    assert!(matches!(
        frame_kinematics_derivatives(puma, &mut fd, &z[..5], &z, &z, tool),
        Err(RbdError::DimensionMismatch { .. })
    ));
    let mut nan = z;
    nan[2] = f64::NAN;
    assert!(matches!(
        frame_kinematics_derivatives(puma, &mut fd, &z, &nan, &z, tool),
        Err(RbdError::NonFinite { index: 2, .. })
    ));
    assert!(matches!(
        frame_kinematics_derivatives(puma, &mut fd, &z, &z, &z, FrameId(puma.frames().len())),
        Err(RbdError::InvalidId { .. })
    ));
    let (qp, vp) = (vec![0.0; panda.nq()], vec![0.0; panda.nv()]);
    assert!(matches!(
        frame_kinematics_derivatives(panda, &mut fd, &qp, &vp, &vp, FrameId(1)),
        Err(RbdError::DimensionMismatch { .. })
    ));
    let mut wrong = DMatrix::zeros(6, 5);
    assert!(matches!(
        fd.add_jacobian_transpose_derivative(puma, &Vector6::zeros(), &mut wrong),
        Err(RbdError::DimensionMismatch { .. })
    ));
}
