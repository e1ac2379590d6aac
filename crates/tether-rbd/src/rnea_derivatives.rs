//! Partial derivatives of the inverse dynamics `τ = RNEA(q, q̇, q̈)`: `∂τ/∂q`, `∂τ/∂q̇`, and
//! `∂τ/∂q̈ = M(q)` from the same pass.
//!
//! Carpentier & Mansard, "Analytical derivatives of rigid body dynamics algorithms", Robotics:
//! Science and Systems 2018: the RNEA differentiated by the chain rule in spatial algebra, every
//! quantity in WORLD coordinates (as Pinocchio's `computeRNEADerivatives`), where moving joint `j`
//! moves the subtree below it as a rigid body with the twist `S_j`, so that a derivative is a
//! spatial cross product. Cost O(n d) (n bodies, d the depth of the tree), O(n²) at most.
//!
//! Notation: spatial vectors at the world origin, linear first; `×` the motion and `×*` the force
//! cross product (`crate::spatial`); `λ` the parent; `j ≼ i`: joint `j` is on the path from the
//! root to body `i` (`i` included). The `q`-derivatives are taken in the tangent space, along
//! `q ⊕ δ` of [`crate::Model::integrate`]: for a 1-DOF joint the ordinary derivative, for a free
//! flyer the body-frame twist `δ ∈ ℝ⁶` (Pinocchio's convention), whose world image is `⁰S δ`.
//!
//! Forward pass (base to tips), body `i`, world subspace `S_i = ⁰X_i S_i^body` (times the
//! multiplier for a mimic joint; the six columns of `⁰X_i` for a free flyer):
//! - `v_i = v_λ + S_i q̇_i`, `a_i = a_λ + S_i q̈_i + v_i × S_i q̇_i` with `a_0 = −g` (gravity as a
//!   base acceleration), `f_i = I_i a_i + v_i ×* I_i v_i − ⁰X_i^* f_ext,i`;
//! - per joint column, the non-rigid parts of the derivatives of every body `k ≽ i`:
//!   `∂v_k/∂q_i = S_i × v_k + V_i`, `V_i = v_λ × S_i`;
//!   `∂a_k/∂q_i = S_i × a_k + A_i + V_i × v_k`, `A_i = a_λ × S_i + v_λ × V_i`;
//!   `∂v_k/∂q̇_i = S_i`, `∂a_k/∂q̇_i = W_i + S_i × v_k`, `W_i = (v_i + v_λ) × S_i`.
//!
//! A velocity change `δ` common to a subtree, which enters the accelerations as `δ × v_k`, changes
//! `f_k` by `B_k δ = v_k ×* I_k δ − I_k (v_k × δ) + δ ×* I_k v_k`. With the momentum
//! `p = I v = (p_l, p_a)`, the first moment `c = m · com` and the rotational inertia `I_o` about the
//! origin, the left block column of `B` vanishes and
//! `B = [[0, −2 [p_l]×], [0, [ω]× I_o − I_o [ω]× − [v_l]× [c]× − [c]× [v_l]× − [p_a]×]]`
//! (`v = (v_l, ω)`): two 3-vectors and a 3×3 block per body, summed over subtrees like inertias.
//! (Pinocchio keeps the full 6×6 matrix.) Hence `∂f_k/∂q_i = S_i ×* f_k + I_k A_i + B_k V_i` and
//! `∂f_k/∂q̇_i = I_k W_i + B_k S_i` (the rigid rotation of `f_k` is the first term).
//!
//! Backward pass (tips to base): composite sums over the subtree of `i`, `I^c_i = Σ I_k`,
//! `B^c_i = Σ B_k`, `F_i = Σ f_k`; `τ_i = S_iᵀ F_i`. For every `j ≼ i`:
//! - `∂τ_i/∂q_j = S_iᵀ (I^c_i A_j + B^c_i V_j)` (the rotation of `S_i` by `S_j` cancels
//!   `S_iᵀ (S_j ×* F_i)`: `(S_j × S_i)ᵀ F = −S_iᵀ (S_j ×* F)`);
//! - `∂τ_j/∂q_i = S_jᵀ (S_i ×* F_i + I^c_i A_i + B^c_i V_i)` for `j ≠ i`;
//! - `∂τ_i/∂q̇_j = S_iᵀ (I^c_i W_j + B^c_i S_j)`, `∂τ_j/∂q̇_i = S_jᵀ (I^c_i W_i + B^c_i S_i)`;
//! - `M_ij = M_ji = S_jᵀ I^c_i S_i` (the CRBA of [`crate::crba`]), plus the armature on the
//!   diagonal (which does not depend on `q` or `q̇`).
//!
//! Entries of two joints of which neither is an ancestor of the other are zero. Each pair is
//! visited from the lower body, walking its ancestors, so no particular numbering of the subtrees
//! is needed; in a chain (`parent(k) = k − 1`, no mimic joints) the ancestors' columns are all
//! the earlier ones, which the pass runs through directly, writing every entry once.
//!
//! Mimic joints (`q_i = g_i q_m + o_i`): with the coordinate map `G`, every matrix is
//! `Gᵀ D_joints G`; the subspaces carry `g_i`, and each pair of joints adds into the entry of
//! their velocity indices. (Pinocchio 4.1 rejects mimic joints here; this case is checked against
//! finite differences only.)

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use crate::crba::{unit_motion, world_inertia, world_subspace};
use crate::data::Data;
use crate::derivatives_workspace::DerivativesWorkspace;
use crate::model::Model;
use crate::rnea::check_inputs;
use crate::spatial::{force_cross, motion_cross, OriginInertia};
use crate::world_placement::{joint_sin_cos, world_placement_sc};
use crate::RbdError;

#[inline(always)]
fn linear(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(0).into_owned()
}

#[inline(always)]
fn angular(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(3).into_owned()
}

/// The lower right block of `B` (module documentation) of an inertia `y` moving with `vel`, whose
/// momentum is `momentum = y · vel`.
#[inline(always)]
fn velocity_block(y: &OriginInertia, vel: &Vector6<f64>, momentum: &Vector6<f64>) -> Matrix3<f64> {
    let w = angular(vel);
    let vl = linear(vel);
    let pa = angular(momentum);
    let c = &y.h;
    // W = [ω]× I column by column; [ω]× I − I [ω]× = W + Wᵀ (I symmetric);
    // [v]×[c]× + [c]×[v]× = c vᵀ + v cᵀ − 2 (v·c) 1
    let wi = Matrix3::from_columns(&[
        w.cross(&y.i.column(0)),
        w.cross(&y.i.column(1)),
        w.cross(&y.i.column(2)),
    ]);
    let d = 2.0 * vl.dot(c);
    let sym = |i: usize, j: usize| wi[(i, j)] + wi[(j, i)] - c[i] * vl[j] - vl[i] * c[j];
    let (s01, s02, s12) = (sym(0, 1), sym(0, 2), sym(1, 2));
    // minus [p_a]×
    Matrix3::new(
        sym(0, 0) + d,
        s01 + pa.z,
        s02 - pa.y,
        s01 - pa.z,
        sym(1, 1) + d,
        s12 + pa.x,
        s02 + pa.y,
        s12 - pa.x,
        sym(2, 2) + d,
    )
}

/// `B δ = (−2 p_l × δ_ω, block · δ_ω)`.
#[inline(always)]
fn apply_velocity_derivative(
    momentum: &Vector3<f64>,
    block: &Matrix3<f64>,
    d: &Vector6<f64>,
) -> Vector6<f64> {
    let dw = angular(d);
    let l = momentum.cross(&dw) * -2.0;
    let a = block * dw;
    Vector6::new(l.x, l.y, l.z, a.x, a.y, a.z)
}

/// Number of joint columns (`Σ nv_i` over the bodies, mimic joints included).
fn joint_columns(model: &Model) -> usize {
    model.joint_nv.iter().sum()
}

/// Checks that `data`'s derivative buffers fit `model` (beyond [`Data::check_fits`]).
pub(crate) fn check_derivative_buffers(model: &Model, data: &Data) -> Result<(), RbdError> {
    let expected = joint_columns(model);
    let got = data.derivatives.s.len();
    if got != expected {
        return Err(RbdError::DimensionMismatch {
            what: "data (joint columns)",
            expected,
            got,
        });
    }
    Ok(())
}

/// The kinematic part of the forward pass at body `i` (its columns start at `col`): placement,
/// world subspace, velocity, world inertia (into `ws.ycrb`) and the blocks of `B`. Returns the
/// joint velocity `S_i q̇_i`.
#[inline(always)]
pub(crate) fn body_kinematics(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    i: usize,
    col: usize,
    q: &[f64],
    v: &[f64],
) -> Vector6<f64> {
    let p = model.parents[i];
    let (sn, cs) = joint_sin_cos(model, i, q);
    let oi = world_placement_sc(model, i, &ws.o[p], q, sn, cs);
    let y = world_inertia(&model.inertias[i], &oi);
    let iv = model.idx_v[i];
    ws.col_start[i] = col;
    let vj = if model.joint_nv[i] == 6 {
        let mut vj = Vector6::zeros();
        for k in 0..6 {
            let s = unit_motion(&oi, k);
            ws.s[col + k] = s;
            vj += s * v[iv + k];
        }
        vj
    } else {
        let s = world_subspace(model, i, &oi);
        ws.s[col] = s;
        s * v[iv]
    };
    let ovi = ws.ov[p] + vj;
    let h = y.apply(&ovi);
    ws.h[i] = h;
    ws.momentum[i] = linear(&h);
    ws.dfdv_block[i] = velocity_block(&y, &ovi, &h);
    ws.ycrb[i] = y;
    ws.o[i] = oi;
    ws.ov[i] = ovi;
    vj
}

/// `S_i x_i` (world) of the generalised vector `x` at body `i` (columns from `col`).
#[inline(always)]
pub(crate) fn joint_motion_world(
    model: &Model,
    ws: &DerivativesWorkspace,
    i: usize,
    col: usize,
    x: &[f64],
) -> Vector6<f64> {
    let iv = model.idx_v[i];
    if model.joint_nv[i] == 6 {
        (0..6).fold(Vector6::zeros(), |acc, k| acc + ws.s[col + k] * x[iv + k])
    } else {
        ws.s[col] * x[iv]
    }
}

/// The dynamic part of the forward pass at body `i`, after [`body_kinematics`], given its
/// acceleration `oai` (world, gravity included as `a_0 = −g`): the force `f_i` and `V`, `A`, `W`
/// of its columns.
#[inline(always)]
pub(crate) fn body_dynamics(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    i: usize,
    col: usize,
    oai: &Vector6<f64>,
    f_ext: Option<&[Vector6<f64>]>,
) {
    let p = model.parents[i];
    let (ovp, oap, ovi) = (ws.ov[p], ws.oa[p], ws.ov[i]);
    let mut f = ws.ycrb[i].apply(oai) + force_cross(&ovi, &ws.h[i]);
    if let Some(fe) = f_ext {
        f -= ws.o[i].act_force(&fe[i]);
    }
    for c in col..col + model.joint_nv[i] {
        let s = ws.s[c];
        let dv_dq = motion_cross(&ovp, &s);
        ws.da_dq[c] = motion_cross(&oap, &s) + motion_cross(&ovp, &dv_dq);
        ws.da_dv[c] = motion_cross(&ovi, &s) + dv_dq;
        ws.dv_dq[c] = dv_dq;
    }
    ws.of[i] = f;
    ws.oa[i] = *oai;
}

/// The forward pass (module documentation) at `(q, v, a)` into `ws` (no validation).
pub(crate) fn derivatives_forward(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: Option<&[Vector6<f64>]>,
) {
    let nb = model.parents.len() - 1;
    ws.start_forward_pass(&model.gravity);
    let mut col = 0;
    for i in 1..=nb {
        let vj = body_kinematics(model, ws, i, col, q, v);
        let aj = joint_motion_world(model, ws, i, col, a);
        let p = model.parents[i];
        let oai = ws.oa[p] + aj + motion_cross(&ws.ov[i], &vj);
        body_dynamics(model, ws, i, col, &oai, f_ext);
        col += model.joint_nv[i];
    }
}

/// Writes (`ADD` false: each entry is visited once) or adds (`ADD` true: mimic joints share
/// entries) `x` at `(r, c)` of the column-major `nv × nv` matrix `m`.
#[inline(always)]
fn put<const ADD: bool>(m: &mut [f64], nv: usize, r: usize, c: usize, x: f64) {
    let e = &mut m[r + c * nv];
    if ADD {
        *e += x;
    } else {
        *e = x;
    }
}

/// The backward pass (module documentation) from the forward pass in `ws`: `ws.dtau_dq`,
/// `ws.dtau_dv` and, if `MASS`, `mass` (= M, armature included; untouched otherwise), which must
/// have been readied by `Data::prepare_mass_matrix`. Leaves the composite sums in `ws`.
pub(crate) fn derivatives_backward<const ADD: bool, const MASS: bool>(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    mass: &mut DMatrix<f64>,
) {
    let nb = model.parents.len() - 1;
    let nv = model.nv;
    let DerivativesWorkspace {
        ycrb,
        of,
        momentum,
        dfdv_block,
        col_start,
        s,
        dv_dq,
        da_dq,
        da_dv,
        dtau_dq,
        dtau_dv,
        dtau_dq_zeros,
        dtau_dv_zeros,
        ..
    } = ws;
    let dq = dtau_dq.as_mut_slice();
    let dv = dtau_dv.as_mut_slice();
    let mm = mass.as_mut_slice();
    // A chain without mimic joints (`parent(k) = k − 1`): every earlier column belongs to an
    // ancestor and is a velocity index, so the pairs of body k are its columns with columns
    // 0..col_start(k), and every entry is written once.
    let chain = !ADD && (1..=nb).all(|i| model.parents[i] + 1 == i);
    if chain {
        dtau_dq_zeros.set_all(model);
        dtau_dv_zeros.set_all(model);
    } else {
        // pairs of unrelated joints stay zero; with mimic joints every entry is a sum (`mass` is
        // readied by the caller, `Data::prepare_mass_matrix`)
        dtau_dq_zeros.prepare(model, dq);
        dtau_dv_zeros.prepare(model, dv);
    }
    for k in (1..=nb).rev() {
        let yk = ycrb[k];
        let fk = of[k];
        let pl = momentum[k];
        let bk = dfdv_block[k];
        let ck = col_start[k];
        let nvk = model.joint_nv[k];
        let ivk = model.idx_v[k];
        for a in 0..nvk {
            let c = ck + a;
            let row = ivk + a;
            let sc = s[c];
            // I^c S, the angular part of B^cᵀ S (its linear part is zero), and the two force
            // derivatives of the subtree along this column
            let f_a = yk.apply(&sc);
            let t = pl.cross(&linear(&sc)) * 2.0 + bk.transpose() * angular(&sc);
            let f_q = yk.apply(&da_dq[c])
                + apply_velocity_derivative(&pl, &bk, &dv_dq[c])
                + force_cross(&sc, &fk);
            let f_v = yk.apply(&da_dv[c]) + apply_velocity_derivative(&pl, &bk, &sc);
            // `∂τ_row/∂(q, q̇)_d` of a column `d` at or above this body, and (`d` above it) the
            // transposed pair `∂τ_d/∂(q, q̇)_row`
            let lower = |d: usize| {
                (
                    f_a.dot(&da_dq[d]) + t.dot(&angular(&dv_dq[d])),
                    f_a.dot(&da_dv[d]) + t.dot(&angular(&s[d])),
                )
            };
            let upper = |d: usize| (s[d].dot(&f_q), s[d].dot(&f_v));
            if chain {
                for d in 0..ck {
                    let (lq, lv) = lower(d);
                    let (uq, uv) = upper(d);
                    dq[row + d * nv] = lq;
                    dv[row + d * nv] = lv;
                    dq[d + row * nv] = uq;
                    dv[d + row * nv] = uv;
                    if MASS {
                        let m = s[d].dot(&f_a);
                        mm[row + d * nv] = m;
                        mm[d + row * nv] = m;
                    }
                }
            }
            for b in 0..nvk {
                let d = ck + b;
                let cv = ivk + b;
                let (lq, lv) = lower(d);
                put::<ADD>(dq, nv, row, cv, lq);
                put::<ADD>(dv, nv, row, cv, lv);
                if MASS {
                    put::<ADD>(mm, nv, row, cv, f_a.dot(&s[d]));
                }
            }
            let mut j = if chain { 0 } else { model.parents[k] };
            while j != 0 {
                let cj = col_start[j];
                let ivj = model.idx_v[j];
                for b in 0..model.joint_nv[j] {
                    let d = cj + b;
                    let rj = ivj + b;
                    let (lq, lv) = lower(d);
                    let (uq, uv) = upper(d);
                    put::<ADD>(dq, nv, row, rj, lq);
                    put::<ADD>(dv, nv, row, rj, lv);
                    put::<ADD>(dq, nv, rj, row, uq);
                    put::<ADD>(dv, nv, rj, row, uv);
                    if MASS {
                        let m = s[d].dot(&f_a);
                        put::<ADD>(mm, nv, row, rj, m);
                        put::<ADD>(mm, nv, rj, row, m);
                    }
                }
                j = model.parents[j];
            }
        }
        let p = model.parents[k];
        if p != 0 {
            ycrb[p].add(&yk);
            of[p] += fk;
            momentum[p] += pl;
            dfdv_block[p] += bk;
        }
    }
    if MASS {
        for i in 1..=nb {
            let arm = model.props[i].armature;
            if arm != 0.0 {
                let g = model.multipliers[i];
                let iv = model.idx_v[i];
                mm[iv + iv * nv] += g * g * arm;
            }
        }
    }
}

/// Both passes at `(q, v, a)` into `data` (no validation): `∂τ/∂q`, `∂τ/∂q̇` in the derivative
/// buffers, `M` in `data.mass_matrix`.
pub(crate) fn rnea_derivatives_pass(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: Option<&[Vector6<f64>]>,
) {
    data.prepare_mass_matrix(model);
    let ws = &mut data.derivatives;
    derivatives_forward(model, ws, q, v, a, f_ext);
    if model.has_mimic {
        derivatives_backward::<true, true>(model, ws, &mut data.mass_matrix);
    } else {
        derivatives_backward::<false, true>(model, ws, &mut data.mass_matrix);
    }
}

/// [`rnea_derivatives_pass`] after the checks of the inputs, returning the two matrices.
fn checked_derivatives<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: Option<&[Vector6<f64>]>,
) -> Result<(&'d DMatrix<f64>, &'d DMatrix<f64>), RbdError> {
    check_inputs(model, data, q, v, a, f_ext)?;
    check_derivative_buffers(model, data)?;
    rnea_derivatives_pass(model, data, q, v, a, f_ext);
    let data: &'d Data = data;
    Ok((&data.derivatives.dtau_dq, &data.derivatives.dtau_dv))
}

/// `(∂τ/∂q, ∂τ/∂q̇)` of `τ = RNEA(q, v, a)` (nv × nv each, row = torque, column = coordinate),
/// returned from `data`. The `q`-derivative is in the tangent space (free flyer: body-frame twist,
/// as [`crate::Model::integrate`]). `∂τ/∂q̈ = M(q)` (armature included) is computed by the same
/// pass: read it with [`Data::mass_matrix`]. Shapes: `q` nq, `v`, `a` nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a zero free-flyer quaternion.
pub fn rnea_derivatives<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<(&'d DMatrix<f64>, &'d DMatrix<f64>), RbdError> {
    checked_derivatives(model, data, q, v, a, None)
}

/// As [`rnea_derivatives`] for [`crate::rnea_with_external_forces`]: `f_ext[i]` acts ON body `i`,
/// body-`i` frame, linear first (`f_ext[0]` is ignored); the wrenches are fixed in the bodies, so
/// they turn with them and enter `∂τ/∂q`.
///
/// # Errors
/// As [`rnea_derivatives`]; [`RbdError::DimensionMismatch`] if `f_ext.len() != nbodies + 1`,
/// [`RbdError::NonFinite`] for a non-finite wrench (index = 6 · body + component).
pub fn rnea_derivatives_with_external_forces<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    f_ext: &[Vector6<f64>],
) -> Result<(&'d DMatrix<f64>, &'d DMatrix<f64>), RbdError> {
    checked_derivatives(model, data, q, v, a, Some(f_ext))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{motion_cross_matrix, Inertia, Se3};
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};

    #[test]
    fn velocity_derivative_blocks_equal_the_six_by_six_form() {
        let inertia = Inertia::new(
            1.7,
            Vector3::new(0.1, -0.3, 0.2),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.25, -0.03, 0.02, -0.03, 0.2),
        );
        let x = Se3::from_isometry(&Isometry3::from_parts(
            Translation3::new(0.4, -0.1, 0.7),
            UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1),
        ));
        let y = world_inertia(&inertia, &x);
        let vel = Vector6::new(0.3, -1.2, 0.5, 0.9, 0.4, -0.6);
        let p = y.apply(&vel);
        let ym = y.matrix();
        // B = [v ×*] Y − Y [v ×] + [· ×* p], with [v ×*] = −[v ×]ᵀ
        let vx = motion_cross_matrix(&vel);
        let mut b = -vx.transpose() * ym - ym * vx;
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            b.set_column(k, &(b.column(k) + force_cross(&e, &p)));
        }
        let block = velocity_block(&y, &vel, &p);
        let pl = linear(&p);
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            let ours = apply_velocity_derivative(&pl, &block, &e);
            assert!((ours - b.column(k)).norm() < 1e-13, "column {k}");
        }
    }
}
