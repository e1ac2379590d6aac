//! Property tests of the Coriolis matrix, the two regressors and the energy functions, each
//! checked against the core algorithms (RNEA, CRBA, ABA, nonlinear effects, gravity) or against
//! finite differences, over random states of:
//! - random builder trees (root revolute or free flyer → revolute → prismatic with a merged fixed
//!   child → revolute with armature; a branch of two revolutes, the last optionally a mimic);
//! - the bundled `models/puma560.urdf` and `models/panda.urdf` (a missing file fails the test).
//!
//! Finite differences: central, step `FD_STEP`, through `Model::integrate` (Pinocchio's
//! `unittest/rnea-derivatives.cpp` pattern); their tolerance is `FD_TOL` relative.

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Point3, Vector3};
use proptest::prelude::*;
use tether_rbd::{
    aba, center_of_mass, coriolis_matrix, crba, forward_kinematics, gravity_torques,
    joint_torque_regressor, kinetic_energy, nonlinear_effects, potential_energy, rnea,
    slotine_li_regressor, BodyId, Data, Inertia, JointKind, Model, ModelBuilder, RbdError,
};

use tether_test_support::{allocations, CountingAllocator};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const CASES: u32 = 32;
/// Step of the central finite differences.
const FD_STEP: f64 = 1e-6;
/// Relative tolerance of a finite-difference comparison (truncation ~ step², round-off ~ ε/step).
const FD_TOL: f64 = 1e-6;
/// Relative tolerance of an identity between two exact algorithms.
const EXACT_TOL: f64 = 1e-10;
/// Number of random numbers a case draws for its model and state.
const NPARAM: usize = 120;

#[path = "support/bundled.rs"]
mod bundled;
use bundled::{case_model, PANDA, PUMA};

#[path = "support/random_tree.rs"]
mod random_tree;

fn random_tree(p: &[f64], free_flyer: bool, mimic: bool) -> Model {
    random_tree::random_tree(p, free_flyer, mimic, false)
}

fn has_free_flyer(model: &Model) -> bool {
    model.nq() != model.nv()
}

/// Random `(q, v, a, b)` of `model` (two velocity-sized vectors `a`, `b`), quaternions unit.
fn random_state(model: &Model, p: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let (q, [v, a, b]) = random_tree::random_state(model, p, 61, [2.0, 3.0, 2.0]);
    (q, v, a, b)
}

/// The models 0–5 of [`case_model`]: the random trees, the PUMA 560 and the Panda.
fn case() -> impl Strategy<Value = (u8, Vec<f64>)> {
    (0u8..6, prop::collection::vec(-1.0f64..1.0, NPARAM))
}

fn rel_err(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / (1.0 + b.norm())
}

/// The stacked `π = (π_1, …, π_nbodies)` of `Inertia::to_parameters`.
fn parameters(model: &Model) -> DVector<f64> {
    let mut pi = DVector::zeros(10 * model.nbodies());
    for i in 1..=model.nbodies() {
        let p = model.inertia(BodyId(i)).to_parameters();
        pi.rows_mut(10 * (i - 1), 10).copy_from_slice(&p);
    }
    pi
}

/// `diag(armature)` as CRBA adds it (`multiplier² · armature` on the mimicked joint).
fn armature_matrix(model: &Model) -> DMatrix<f64> {
    let mut d = DMatrix::zeros(model.nv(), model.nv());
    for i in 1..=model.nbodies() {
        let b = BodyId(i);
        let g = model.mimic(b).map_or(1.0, |m| m.multiplier);
        let iv = model.idx_v(b);
        d[(iv, iv)] += g * g * model.joint_properties(b).armature;
    }
    d
}

fn mass_matrix(model: &Model, data: &mut Data, q: &[f64]) -> DMatrix<f64> {
    crba(model, data, q).unwrap().clone()
}

fn shifted(model: &Model, q: &[f64], v: &[f64], t: f64) -> DVector<f64> {
    model.integrate(q, v, t).unwrap()
}

fn basis(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn coriolis_times_v_is_nonlinear_effects_minus_gravity((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let cv = coriolis_matrix(&model, &mut data, &q, &v).unwrap() * DVector::from_column_slice(&v);
        let h = nonlinear_effects(&model, &mut data, &q, &v).unwrap().clone();
        let g = gravity_torques(&model, &mut data, &q).unwrap().clone();
        let err = rel_err(&cv, &(&h - &g));
        prop_assert!(err < EXACT_TOL, "model {which}: |Cv - (h - g)| rel {err:e}");
    }

    #[test]
    fn mass_matrix_rate_minus_twice_coriolis_is_skew((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let c = coriolis_matrix(&model, &mut data, &q, &v).unwrap().clone();
        let qp = shifted(&model, &q, &v, FD_STEP);
        let qm = shifted(&model, &q, &v, -FD_STEP);
        let m_dot = (mass_matrix(&model, &mut data, qp.as_slice())
            - mass_matrix(&model, &mut data, qm.as_slice()))
            / (2.0 * FD_STEP);
        let n = &m_dot - &c * 2.0;
        let asym = (&n + n.transpose()).norm() / (1.0 + m_dot.norm() + c.norm());
        prop_assert!(asym < FD_TOL, "model {which}: |N + Nᵀ| rel {asym:e}");
        // and C is not merely skew-compatible by being tiny
        prop_assert!(c.norm() > 1e-3, "model {which}: C unexpectedly ~0");
    }

    #[test]
    fn coriolis_matrix_is_the_christoffel_one((which, p) in case()) {
        // C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) v_k (fixed-base models, where
        // v = q̇ and the partial derivatives are finite differences of CRBA).
        let model = case_model(which, &p);
        prop_assume!(!has_free_flyer(&model));
        let (q, v, _, _) = random_state(&model, &p);
        let nv = model.nv();
        let mut data = Data::new(&model);
        let c = coriolis_matrix(&model, &mut data, &q, &v).unwrap().clone();
        let dm: Vec<DMatrix<f64>> = (0..nv)
            .map(|k| {
                let e = basis(nv, k);
                let qp = shifted(&model, &q, &e, FD_STEP);
                let qm = shifted(&model, &q, &e, -FD_STEP);
                (mass_matrix(&model, &mut data, qp.as_slice())
                    - mass_matrix(&model, &mut data, qm.as_slice()))
                    / (2.0 * FD_STEP)
            })
            .collect();
        let christoffel = DMatrix::from_fn(nv, nv, |i, j| {
            (0..nv)
                .map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * v[k])
                .sum::<f64>()
        });
        let err = (&c - &christoffel).norm() / (1.0 + christoffel.norm());
        prop_assert!(err < FD_TOL, "model {which}: |C - C_christoffel| rel {err:e}");
    }

    #[test]
    fn joint_torque_regressor_times_parameters_is_rnea((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let y = joint_torque_regressor(&model, &mut data, &q, &v, &a).unwrap().clone();
        prop_assert_eq!(y.shape(), (model.nv(), 10 * model.nbodies()));
        let a_vec = DVector::from_column_slice(&a);
        let tau = rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let y_pi = &y * parameters(&model) + armature_matrix(&model) * &a_vec;
        let err = rel_err(&y_pi, &tau);
        prop_assert!(err < EXACT_TOL, "model {which}: |Yπ + D a - rnea| rel {err:e}");
    }

    #[test]
    fn slotine_li_regressor_times_parameters_is_reference_dynamics((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, a_r, v_r) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let y = slotine_li_regressor(&model, &mut data, &q, &v, &v_r, &a_r).unwrap().clone();
        let (a_r, v_r) = (DVector::from_column_slice(&a_r), DVector::from_column_slice(&v_r));
        let m = mass_matrix(&model, &mut data, &q);
        let c = coriolis_matrix(&model, &mut data, &q, &v).unwrap().clone();
        let g = gravity_torques(&model, &mut data, &q).unwrap().clone();
        let expected = &m * &a_r + &c * &v_r + g;
        let y_pi = &y * parameters(&model) + armature_matrix(&model) * &a_r;
        let err = rel_err(&y_pi, &expected);
        prop_assert!(err < EXACT_TOL, "model {which}: |Y_SL π - (M a_r + C v_r + g)| rel {err:e}");
    }

    #[test]
    fn slotine_li_regressor_with_reference_equal_to_actual_is_the_torque_regressor(
        (which, p) in case()
    ) {
        let model = case_model(which, &p);
        let (q, v, a, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let y = joint_torque_regressor(&model, &mut data, &q, &v, &a).unwrap().clone();
        let y_sl = slotine_li_regressor(&model, &mut data, &q, &v, &v, &a).unwrap();
        let err = (y_sl - &y).norm() / (1.0 + y.norm());
        prop_assert!(err < EXACT_TOL, "model {which}: rel {err:e}");
    }

    #[test]
    fn kinetic_energy_is_half_v_m_v((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, v, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let t = kinetic_energy(&model, &mut data, &q, &v).unwrap();
        let v_vec = DVector::from_column_slice(&v);
        let expected = 0.5 * v_vec.dot(&(mass_matrix(&model, &mut data, &q) * &v_vec));
        prop_assert!(t > 0.0);
        prop_assert!((t - expected).abs() < EXACT_TOL * (1.0 + expected.abs()), "{t} vs {expected}");
    }

    #[test]
    fn potential_energy_gradient_is_gravity_torques((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, _, _, _) = random_state(&model, &p);
        let nv = model.nv();
        let mut data = Data::new(&model);
        let g = gravity_torques(&model, &mut data, &q).unwrap().clone();
        let grad = DVector::from_fn(nv, |k, _| {
            let e = basis(nv, k);
            let up = potential_energy(&model, &mut data, shifted(&model, &q, &e, FD_STEP).as_slice());
            let down =
                potential_energy(&model, &mut data, shifted(&model, &q, &e, -FD_STEP).as_slice());
            (up.unwrap() - down.unwrap()) / (2.0 * FD_STEP)
        });
        let err = rel_err(&grad, &g);
        prop_assert!(err < FD_TOL, "model {which}: |∂U/∂q - g| rel {err:e}");
    }

    #[test]
    fn energy_rate_in_forward_dynamics_is_the_power_of_tau((which, p) in case()) {
        // Along the motion of ABA, d(T + U)/dt = vᵀ τ (free motion: τ = 0 gives conservation).
        let model = case_model(which, &p);
        let (q, v, _, tau) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let a = aba(&model, &mut data, &q, &v, &tau).unwrap().clone();
        let v_vec = DVector::from_column_slice(&v);
        let mut energy = |t: f64| {
            let qt = shifted(&model, &q, &v, t);
            let vt = &v_vec + &a * t;
            kinetic_energy(&model, &mut data, qt.as_slice(), vt.as_slice()).unwrap()
                + potential_energy(&model, &mut data, qt.as_slice()).unwrap()
        };
        let rate = (energy(FD_STEP) - energy(-FD_STEP)) / (2.0 * FD_STEP);
        let power = v_vec.dot(&DVector::from_column_slice(&tau));
        let scale = 1.0 + power.abs() + energy(0.0).abs();
        prop_assert!((rate - power).abs() < FD_TOL * scale, "model {which}: dE/dt {rate} vs vᵀτ {power}");
    }

    #[test]
    fn center_of_mass_is_the_mass_weighted_body_average((which, p) in case()) {
        let model = case_model(which, &p);
        let (q, _, _, _) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let com = center_of_mass(&model, &mut data, &q).unwrap();
        forward_kinematics(&model, &mut data, &q, None, None).unwrap();
        let mut mass = 0.0;
        let mut moment = Vector3::zeros();
        for i in 1..=model.nbodies() {
            let b = BodyId(i);
            let inertia = model.inertia(b);
            let c_world = data.world_from_body(b).transform_point(&Point3::from(inertia.com));
            mass += inertia.mass;
            moment += c_world.coords * inertia.mass;
        }
        let expected = moment / mass;
        prop_assert!((com - expected).norm() < EXACT_TOL * (1.0 + expected.norm()));
        // the potential energy is that of the total mass at the centre of mass
        let u = potential_energy(&model, &mut data, &q).unwrap();
        let u_com = -mass * model.gravity().dot(&com);
        prop_assert!((u - u_com).abs() < EXACT_TOL * (1.0 + u.abs()), "{u} vs {u_com}");
    }
}

/// The two-link arm of Hassan, Wali & Abdalla with point masses at the link tips: the Christoffel
/// `C` in closed form, `C = [[−h q̇₂, −h (q̇₁ + q̇₂)], [h q̇₁, 0]]`, `h = m₂ l₁ l₂ sin q₂`.
#[test]
fn two_link_point_mass_coriolis_matches_closed_form() {
    let (m1, m2, l1, l2) = (3.5, 1.5, 1.0, 0.8);
    let mut b = ModelBuilder::new("two_link");
    let z = || JointKind::Revolute {
        axis: Vector3::z_axis(),
    };
    let point = |m: f64, l: f64| Inertia::new(m, Vector3::new(l, 0.0, 0.0), Matrix3::zeros());
    let l1_body = b
        .add_body(
            BodyId(0),
            "j1",
            z(),
            Isometry3::identity(),
            point(m1, l1),
            "l1",
        )
        .unwrap();
    b.add_body(
        l1_body,
        "j2",
        z(),
        Isometry3::translation(l1, 0.0, 0.0),
        point(m2, l2),
        "l2",
    )
    .unwrap();
    let model = b.build().unwrap();
    let mut data = Data::new(&model);
    let (q, v) = ([0.4, -1.1], [0.7, -0.3]);
    let c = coriolis_matrix(&model, &mut data, &q, &v).unwrap();
    let h = m2 * l1 * l2 * q[1].sin();
    let expected = DMatrix::from_row_slice(2, 2, &[-h * v[1], -h * (v[0] + v[1]), h * v[0], 0.0]);
    assert!(
        (c - &expected).norm() < 1e-12,
        "C = {c}, expected {expected}"
    );
}

#[test]
fn wrong_lengths_and_non_finite_inputs_are_errors() {
    let model = PUMA.clone();
    let mut data = Data::new(&model);
    let (q, v) = (vec![0.1; 6], vec![0.2; 6]);
    let short = vec![0.0; 5];
    let dim = |r: Result<(), RbdError>| matches!(r, Err(RbdError::DimensionMismatch { .. }));
    assert!(dim(
        coriolis_matrix(&model, &mut data, &short, &v).map(|_| ())
    ));
    assert!(dim(
        coriolis_matrix(&model, &mut data, &q, &short).map(|_| ())
    ));
    assert!(dim(joint_torque_regressor(
        &model, &mut data, &q, &v, &short
    )
    .map(|_| ())));
    assert!(dim(slotine_li_regressor(
        &model, &mut data, &q, &v, &short, &v
    )
    .map(|_| ())));
    assert!(dim(slotine_li_regressor(
        &model, &mut data, &q, &v, &v, &short
    )
    .map(|_| ())));
    assert!(dim(
        kinetic_energy(&model, &mut data, &q, &short).map(|_| ())
    ));
    assert!(dim(potential_energy(&model, &mut data, &short).map(|_| ())));
    assert!(dim(center_of_mass(&model, &mut data, &short).map(|_| ())));
    let mut nan = v.clone();
    nan[3] = f64::NAN;
    assert!(matches!(
        slotine_li_regressor(&model, &mut data, &q, &v, &nan, &v),
        Err(RbdError::NonFinite {
            what: "v_r",
            index: 3
        })
    ));
    assert!(matches!(
        kinetic_energy(&model, &mut data, &q, &nan),
        Err(RbdError::NonFinite {
            what: "v",
            index: 3
        })
    ));
    // a Data of another model is refused
    let mut other = Data::new(&PANDA);
    assert!(dim(coriolis_matrix(&model, &mut other, &q, &v).map(|_| ())));
}

#[test]
fn center_of_mass_of_a_massless_model_is_an_error() {
    let mut b = ModelBuilder::new("rotor");
    let rotor = Inertia::new(
        0.0,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, 0.1)),
    );
    b.add_body(
        BodyId(0),
        "j",
        JointKind::Revolute {
            axis: Vector3::z_axis(),
        },
        Isometry3::identity(),
        rotor,
        "rotor",
    )
    .unwrap();
    let model = b.build().unwrap();
    let mut data = Data::new(&model);
    assert!(matches!(
        center_of_mass(&model, &mut data, &[0.3]),
        Err(RbdError::InvalidValue { .. })
    ));
    assert_eq!(potential_energy(&model, &mut data, &[0.3]).unwrap(), 0.0);
}

#[test]
fn extras_allocate_nothing_after_data_new() {
    let before = allocations();
    let probe = std::hint::black_box(Vec::<f64>::with_capacity(16));
    assert!(
        allocations() > before && probe.capacity() >= 16,
        "the counter works"
    );
    let p: Vec<f64> = (0..NPARAM).map(|k| (0.37 * k as f64).sin()).collect();
    for model in [
        random_tree(&p, true, true),
        random_tree(&p, false, true),
        PANDA.clone(),
    ] {
        let (q, v, a, b) = random_state(&model, &p);
        let mut data = Data::new(&model);
        let mut checksum = 0.0;
        let before = allocations();
        for _ in 0..20 {
            checksum += coriolis_matrix(&model, &mut data, &q, &v).unwrap()[(0, 0)];
            checksum += joint_torque_regressor(&model, &mut data, &q, &v, &a).unwrap()[(0, 0)];
            checksum += slotine_li_regressor(&model, &mut data, &q, &v, &b, &a).unwrap()[(0, 0)];
            checksum += kinetic_energy(&model, &mut data, &q, &v).unwrap();
            checksum += potential_energy(&model, &mut data, &q).unwrap();
            checksum += center_of_mass(&model, &mut data, &q).unwrap().x;
        }
        let after = allocations();
        assert!(checksum.is_finite());
        assert_eq!(
            after - before,
            0,
            "allocations in the loop on {}",
            model.name()
        );
    }
}
