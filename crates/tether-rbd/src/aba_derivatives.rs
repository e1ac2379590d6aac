//! Partial derivatives of the forward dynamics `q̈ = ABA(q, q̇, τ)`: `∂q̈/∂q`, `∂q̈/∂q̇` and
//! `∂q̈/∂τ = M(q)⁻¹`.
//!
//! Carpentier & Mansard, "Analytical derivatives of rigid body dynamics algorithms", Robotics:
//! Science and Systems 2018: differentiating the identity `RNEA(q, q̇, ABA(q, q̇, τ)) = τ` gives
//! `∂τ/∂q + M ∂q̈/∂q = 0`, `∂τ/∂q̇ + M ∂q̈/∂q̇ = 0`, `M ∂q̈/∂τ = 1`, so
//!
//! `∂q̈/∂q = −M⁻¹ ∂τ/∂q`, `∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇`, `∂q̈/∂τ = M⁻¹`,
//!
//! with the RNEA derivatives of [`crate::rnea_derivatives`] evaluated at `q̈ = ABA(q, q̇, τ)`. The
//! `q`-derivatives are in the tangent space as there (free flyer: body-frame twist, as
//! [`crate::Model::integrate`]; `q̈` of a free flyer is the body-frame acceleration, as
//! [`crate::aba`]).
//!
//! Without mimic joints, one sweep computes `q̈`, `M⁻¹` and the RNEA derivatives, all in world
//! coordinates (as Pinocchio's `computeABADerivatives`), sharing the kinematics:
//! 1. base to tips: the kinematic part of the RNEA-derivative pass (`rnea_derivatives.rs`: `⁰X_i`,
//!    `S_i`, `v_i`, `I_i`), `c_i = v_i × S_i q̇_i`, `I^A_i = I_i`, `p^A_i = v_i ×* I_i v_i`;
//! 2. tips to base, ABA (Featherstone 2008, RBDA Table 7.1, no transforms in world coordinates):
//!    `U_i = I^A_i S_i`, `D_i = S_iᵀ U_i + armature`, `u_i = τ_i − S_iᵀ p^A_i`,
//!    `I^A_λ += I^A_i − U_i D_i⁻¹ U_iᵀ`, `p^A_λ += p^A_i + (I^A_i − U_i D_i⁻¹ U_iᵀ) c_i + U_i D_i⁻¹ u_i`;
//!    and the first half of the recursion for `M⁻¹` of Carpentier, "Analytical inverse of the
//!    joint space inertia matrix" (2018), which runs ABA with `τ` = the unit vectors and `q̇ = 0`,
//!    `g = 0`: with `F_i` (6 × nv, zero, then summed from the children) the bias forces of those
//!    nv problems, `M⁻¹_ii = D_i⁻¹`, `M⁻¹_ic = −D_i⁻¹ S_iᵀ F_i[c]` (`c` after `i`),
//!    `F_i[c] += U_i M⁻¹_ic`, `F_λ += F_i`;
//! 3. base to tips: `a'_i = a_λ + c_i` (`a_0 = −g`), `q̈_i = D_i⁻¹ (u_i − U_iᵀ a'_i)`,
//!    `a_i = a'_i + S_i q̈_i`; the second half of the `M⁻¹` recursion, with `P_i` the accelerations
//!    of the unit problems, `M⁻¹_ic −= D_i⁻¹ U_iᵀ P_λ[c]`, `P_i[c] = P_λ[c] + S_i M⁻¹_ic`
//!    (`c` from `i` on: the upper triangle, copied to the lower one at the end; no particular
//!    numbering of the subtrees is needed); and the dynamic part of the RNEA-derivative pass at
//!    `a_i` (`f_i`, `V`, `A`, `W`);
//! 4. the backward pass of the RNEA derivatives, then the two products with `M⁻¹`.
//!
//! A free-flyer root has `S = ⁰X_1` (6 columns) and a 6×6 `D` (inverted through its Cholesky
//! factor). With mimic joints ABA does not apply: `q̈` comes from [`crate::aba`]'s CRBA and
//! Cholesky fallback, the RNEA-derivative pass also gives `M`, and `M⁻¹ = L⁻ᵀ L⁻¹` from its Cholesky
//! factor `M = L Lᵀ`. Rigid-body dynamics only: damping and friction are not part of it.

use nalgebra::{DMatrix, Matrix6, Vector6};

use crate::aba::aba_pass;
use crate::cholesky::{factor_in_place, inverse_from_factor};
use crate::data::Data;
use crate::derivatives_workspace::DerivativesWorkspace;
use crate::model::{check_state, Model};
use crate::rnea_derivatives::{
    body_dynamics, body_kinematics, check_derivative_buffers, derivatives_backward,
    derivatives_forward,
};
use crate::spatial::{force_cross, motion_cross};
use crate::RbdError;

/// `out = −a · b` (all nv × nv, column-major). The entries of `b` between joints on different
/// branches are exact zeros (Featherstone 2008, RBDA §6.5): a sparse `b` (a branched tree) is
/// multiplied column by column skipping them, a dense one (a chain, or a tree of few branches)
/// by faer's blocked SIMD product, several times faster per entry than the axpy loop.
fn neg_product(a: &DMatrix<f64>, b: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let n = a.nrows();
    let nonzeros = b.iter().filter(|x| **x != 0.0).count();
    if n >= DENSE_PRODUCT_MIN_DIM && nonzeros * DENSE_PRODUCT_DENSITY_DIVISOR > n * n {
        faer::linalg::matmul::matmul(
            faer::MatMut::from_column_major_slice_mut(out.as_mut_slice(), n, n),
            faer::Accum::Replace,
            faer::MatRef::from_column_major_slice(a.as_slice(), n, n),
            faer::MatRef::from_column_major_slice(b.as_slice(), n, n),
            -1.0,
            faer::Par::Seq,
        );
        return;
    }
    neg_product_skipping_zeros(a, b, out);
}

/// `out = −a · b` by column axpys that skip the zero entries of `b`.
fn neg_product_skipping_zeros(a: &DMatrix<f64>, b: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let n = a.nrows();
    let (a, b) = (a.as_slice(), b.as_slice());
    for (out_col, b_col) in out
        .as_mut_slice()
        .chunks_exact_mut(n)
        .zip(b.chunks_exact(n))
    {
        // column axpys (the rows are independent lanes); the zeros of `b` add nothing
        out_col.fill(0.0);
        for (a_col, &bkc) in a.chunks_exact(n).zip(b_col) {
            if bkc != 0.0 {
                for (o, &x) in out_col.iter_mut().zip(a_col) {
                    *o -= x * bkc;
                }
            }
        }
    }
}

/// Below this dimension the axpy loop of [`neg_product`] is as fast as the blocked product.
const DENSE_PRODUCT_MIN_DIM: usize = 16;
/// `b` counts as dense when more than `1 / DENSE_PRODUCT_DENSITY_DIVISOR` of its entries are
/// non-zero (the blocked product does every entry, about 4× faster per entry on this kind of
/// machine than the loop, which does only the non-zero ones).
const DENSE_PRODUCT_DENSITY_DIVISOR: usize = 4;

/// Steps 1–3 of the module documentation (no mimic joints: joint column = velocity index) into
/// `ws`: `q̈` into `ddq`, `M⁻¹` into `ws.minv`, the forward pass of the RNEA derivatives at `q̈`.
fn aba_sweep(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    ddq: &mut [f64],
) -> Result<(), RbdError> {
    // taken out of `ws` (an empty matrix does not allocate) so that `ws` stays borrowable, and
    // put back on every path
    let mut minv = std::mem::replace(&mut ws.minv, DMatrix::zeros(0, 0));
    let result = aba_sweep_into(model, ws, q, v, tau, ddq, minv.as_mut_slice());
    ws.minv = minv;
    result
}

/// [`aba_sweep`] with `M⁻¹` written into `minv` (nv × nv, column-major).
fn aba_sweep_into(
    model: &Model,
    ws: &mut DerivativesWorkspace,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    ddq: &mut [f64],
    minv: &mut [f64],
) -> Result<(), RbdError> {
    let nb = model.parents.len() - 1;
    let nv = model.nv;
    ws.start_forward_pass(&model.gravity);
    let mut col = 0;
    for i in 1..=nb {
        let vj = body_kinematics(model, ws, i, col, q, v);
        let ovi = ws.ov[i];
        ws.bias[i] = motion_cross(&ovi, &vj);
        ws.ia[i] = ws.ycrb[i].matrix();
        ws.pa[i] = force_cross(&ovi, &ws.h[i]);
        col += model.joint_nv[i];
    }
    // step 2; `minv_columns[i · nv + c]` is F_i[c]
    ws.minv_columns.fill(Vector6::zeros());
    for i in (1..=nb).rev() {
        let p = model.parents[i];
        let iv = model.idx_v[i];
        let ia = ws.ia[i];
        if model.joint_nv[i] == 6 {
            // free flyer: the root, so nothing goes to a parent
            let mut d = Matrix6::zeros();
            for k in 0..6 {
                let u = ia * ws.s[iv + k];
                ws.u_vec[iv + k] = u;
                ws.u_scalar[iv + k] = tau[iv + k] - ws.s[iv + k].dot(&ws.pa[i]);
                for r in 0..6 {
                    d[(r, k)] = ws.s[iv + r].dot(&u);
                }
            }
            d[(0, 0)] += model.props[i].armature;
            let d_inv = d
                .cholesky()
                .ok_or(RbdError::SingularMassMatrix { pivot: iv })?
                .inverse();
            ws.free_flyer_d_inv = d_inv;
            for c in iv..iv + 6 {
                for r in 0..6 {
                    minv[iv + r + c * nv] = d_inv[(r, c - iv)];
                }
            }
            let fi = &ws.minv_columns[i * nv..(i + 1) * nv];
            for c in iv + 6..nv {
                let st_f = Vector6::from_fn(|r, _| ws.s[iv + r].dot(&fi[c]));
                let m = -(d_inv * st_f);
                for r in 0..6 {
                    minv[iv + r + c * nv] = m[r];
                }
            }
            continue;
        }
        let s = ws.s[iv];
        let u_vec = ia * s;
        let d = s.dot(&u_vec) + model.props[i].armature;
        if !(d > 0.0 && d.is_finite()) {
            return Err(RbdError::SingularMassMatrix { pivot: iv });
        }
        let d_inv = 1.0 / d;
        let u = tau[iv] - s.dot(&ws.pa[i]);
        ws.u_vec[iv] = u_vec;
        ws.d_inv[i] = d_inv;
        ws.u_scalar[iv] = u;
        {
            let fi = &mut ws.minv_columns[i * nv..(i + 1) * nv];
            minv[iv + iv * nv] = d_inv;
            fi[iv] = u_vec * d_inv;
            for c in iv + 1..nv {
                let m = -d_inv * s.dot(&fi[c]);
                minv[iv + c * nv] = m;
                fi[c] += u_vec * m;
            }
        }
        if p != 0 {
            let ia_a = ia - (u_vec * d_inv) * u_vec.transpose();
            let pa = ws.pa[i] + ia_a * ws.bias[i] + u_vec * (d_inv * u);
            ws.ia[p] += ia_a;
            ws.pa[p] += pa;
            let (lo, hi) = ws.minv_columns.split_at_mut(i * nv);
            let fp = &mut lo[p * nv..(p + 1) * nv];
            for c in iv..nv {
                fp[c] += hi[c];
            }
        }
    }
    // step 3; `minv_columns[i · nv + c]` is P_i[c]
    col = 0;
    for i in 1..=nb {
        let p = model.parents[i];
        let iv = model.idx_v[i];
        let a_prime = ws.oa[p] + ws.bias[i];
        let oai = if model.joint_nv[i] == 6 {
            let d_inv = ws.free_flyer_d_inv;
            let rhs = Vector6::from_fn(|k, _| ws.u_scalar[iv + k] - ws.u_vec[iv + k].dot(&a_prime));
            let acc = d_inv * rhs;
            let mut oai = a_prime;
            for k in 0..6 {
                ddq[iv + k] = acc[k];
                oai += ws.s[iv + k] * acc[k];
            }
            // root: P_i[c] = S_i M⁻¹[i, c]
            for c in iv..nv {
                let pc = (0..6).fold(Vector6::zeros(), |sum, r| {
                    sum + ws.s[iv + r] * minv[iv + r + c * nv]
                });
                ws.minv_columns[i * nv + c] = pc;
            }
            oai
        } else {
            let s = ws.s[iv];
            let u_vec = ws.u_vec[iv];
            let d_inv = ws.d_inv[i];
            let qdd = d_inv * (ws.u_scalar[iv] - u_vec.dot(&a_prime));
            ddq[iv] = qdd;
            if p == 0 {
                for c in iv..nv {
                    ws.minv_columns[i * nv + c] = s * minv[iv + c * nv];
                }
            } else {
                let (lo, hi) = ws.minv_columns.split_at_mut(i * nv);
                let pp = &lo[p * nv..(p + 1) * nv];
                let pi = &mut hi[..nv];
                for c in iv..nv {
                    let m = minv[iv + c * nv] - d_inv * u_vec.dot(&pp[c]);
                    minv[iv + c * nv] = m;
                    pi[c] = pp[c] + s * m;
                }
            }
            a_prime + s * qdd
        };
        body_dynamics(model, ws, i, col, &oai, None);
        col += model.joint_nv[i];
    }
    for c in 0..nv {
        for r in c + 1..nv {
            minv[r + c * nv] = minv[c + r * nv];
        }
    }
    Ok(())
}

/// The three results of [`aba_derivatives`], borrowed from [`Data`]: `(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)`.
pub type AbaDerivatives<'d> = (&'d DMatrix<f64>, &'d DMatrix<f64>, &'d DMatrix<f64>);

/// `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = M⁻¹)` of `q̈ = ABA(q, v, tau)` (nv × nv each, row = acceleration,
/// column = coordinate), returned from `data`. Shapes: `q` nq, `v`, `tau` nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a zero free-flyer quaternion,
/// [`RbdError::SingularMassMatrix`] if an articulated inertia or a Cholesky pivot is not positive.
pub fn aba_derivatives<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<AbaDerivatives<'d>, RbdError> {
    data.check_fits(model)?;
    check_derivative_buffers(model, data)?;
    check_state(model, q, &[("v", v), ("tau", tau)])?;
    if model.has_mimic {
        aba_pass(model, data, q, v, tau)?;
        data.prepare_mass_matrix(model);
        let Data {
            derivatives: ws,
            ddq,
            mass_matrix,
            chol,
            ..
        } = data;
        derivatives_forward(model, ws, q, v, ddq.as_slice(), None);
        derivatives_backward::<true, true>(model, ws, mass_matrix);
        chol.copy_from(mass_matrix);
        factor_in_place(chol)?;
        inverse_from_factor(chol, &mut ws.minv);
    } else {
        let Data {
            derivatives: ws,
            ddq,
            mass_matrix,
            ..
        } = data;
        aba_sweep(model, ws, q, v, tau, ddq.as_mut_slice())?;
        derivatives_backward::<false, false>(model, ws, mass_matrix);
    }
    let ws = &mut data.derivatives;
    neg_product(&ws.minv, &ws.dtau_dq, &mut ws.ddq_dq);
    neg_product(&ws.minv, &ws.dtau_dv, &mut ws.ddq_dv);
    let ws: &'d DerivativesWorkspace = ws;
    Ok((&ws.ddq_dq, &ws.ddq_dv, &ws.minv))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocked_and_zero_skipping_products_agree() {
        let n = 2 * DENSE_PRODUCT_MIN_DIM;
        let entry = |i: usize, j: usize| ((i * 7 + j * 13) % 17) as f64 / 17.0 - 0.5;
        let a = DMatrix::from_fn(n, n, entry);
        // dense enough for the blocked product, with the zero pattern of a tree
        let b = DMatrix::from_fn(
            n,
            n,
            |i, j| if (i + j) % 5 == 0 { 0.0 } else { entry(j, i) },
        );
        let (mut blocked, mut skipping) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        neg_product(&a, &b, &mut blocked);
        neg_product_skipping_zeros(&a, &b, &mut skipping);
        let exact = -(&a * &b);
        assert!((&blocked - &exact).amax() <= 1e-14 * exact.amax());
        assert!((&skipping - &exact).amax() <= 1e-14 * exact.amax());
    }
}
