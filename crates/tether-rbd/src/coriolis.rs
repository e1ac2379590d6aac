//! Coriolis matrix `C(q, v)` with `C v = h(q, v) − g(q)` and `Ṁ − 2C` skew-symmetric (the
//! Christoffel-consistent factorisation).
//!
//! Source: Echeandia & Wensing, "Numerical methods to compute the Coriolis matrix and Christoffel
//! symbols for rigid-body systems", ASME J. Comput. Nonlinear Dynam. 16(9), 2021 (the body-level
//! factor `B` and its recursive assembly), the same algorithm as Pinocchio's
//! `computeCoriolisMatrix`; the factorisation goes back to Niemeyer & Slotine, "Performance in
//! adaptive manipulator control", IJRR 10(2), 1991. Equation numbers of the papers are not
//! reproduced here.
//!
//! Every quantity is in the world frame. Body `i` has world spatial velocity `V_i`, spatial inertia
//! `I_i` (moving with the body: `İ_i = V_i ×* I_i − I_i V_i ×`) and Jacobian `J_i` whose column
//! for an ancestor joint `k` is `S_k` (world-frame motion subspace), with
//! `Ṡ_k = V_k × S_k`. With the body factor
//!
//! `B(I, V) = ½ (V ×* I + (I V) ×̄ − I V ×)`, where `f ×̄` is defined by `(f ×̄) m = m ×* f`,
//!
//! `B(I, V) V = V ×* I V` and `B + Bᵀ = İ`, so
//! `C = Σ_i J_iᵀ (I_i J̇_i + B(I_i, V_i) J_i)` gives `C v = Σ J_iᵀ (I_i J̇_i v + V_i ×* I_i V_i)`
//! (the velocity terms of Newton–Euler) and `Ṁ − 2C = J̇ᵀIJ − JᵀIJ̇ − Jᵀ(B − Bᵀ)J` summed over
//! bodies, which is skew. Grouping the bodies of a subtree (`I^c_i`, `B^c_i` = sums over the
//! subtree of `i`), for joint `k` an ancestor of (or equal to) joint `i`:
//!
//! - `C[k, i] = S_kᵀ (I^c_i Ṡ_i + B^c_i S_i)`,
//! - `C[i, k] = (I^c_i S_i)ᵀ Ṡ_k + (B^c_iᵀ S_i)ᵀ S_k`,
//!
//! and `C[k, i] = 0` for joints on different branches. A mimic joint contributes to its
//! mimicked joint's row/column with its multiplier. Armature is constant, so it adds nothing to
//! `C`.
//!
//! `B` is sparse: for `I = (m, h = m c, J)` at the frame origin and `V = (ν, ω)`, with the
//! momenta `p = m ν + ω × h`, `L = J ω + h × ν`,
//! `B = [[0, −[p]×], [0, ½ ([ω]× J − J [ω]× − [ν]× [h]× − [h]× [ν]× − [L]×)]]`
//! (expand the three terms; the linear rows of `V ×* I` and `I V ×` cancel), so only two 3×3
//! blocks are summed over subtrees, and `B S` / `Bᵀ S` need 3×3 products only.
//!
//! Passes: forward (world placements, `S`, `Ṡ`, `V`, `I_i`, `B_i`), backward (subtree sums),
//! then the entries: `O(n d)` 6-vector products for a tree of depth `d`.
//!
//! Shapes: `q` nq, `v` nv; result nv × nv, stored in [`Data`]. Allocates nothing.

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use crate::branch_zeros::put;
use crate::data::Data;
use crate::dynamics_workspace::{column_scale, world_subspace, DynamicsWorkspace};
use crate::kinematics::local_placement;
use crate::model::{check_state, Model};
use crate::spatial::{motion_cross, OriginInertia, Se3};
use crate::RbdError;

/// The Coriolis matrix `C(q, v)` (nv × nv) such that `C v = h − g` and `Ṁ − 2C` is skew.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or a `data` of another model,
/// [`RbdError::NonFinite`] for NaN/inf entries, [`RbdError::InvalidValue`] for a zero free-flyer
/// quaternion.
pub fn coriolis_matrix<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<&'d DMatrix<f64>, RbdError> {
    data.check_fits(model)?;
    check_state(model, q, &[("v", v)])?;
    let ws = &mut data.dynamics;
    forward_pass(model, ws, q, v);
    backward_pass(model, ws);
    assemble(model, ws);
    Ok(&data.dynamics.coriolis)
}

/// World-frame placements, `S_i`, `V_i`, `Ṡ_i = V_i × S_i`, `I_i` and the blocks of `B_i`.
fn forward_pass(model: &Model, ws: &mut DynamicsWorkspace, q: &[f64], v: &[f64]) {
    ws.o[0] = Se3::identity();
    ws.vel_world[0] = Vector6::zeros();
    for i in 1..=model.nbodies() {
        let p = model.parents[i];
        let o = ws.o[p].compose(&local_placement(model, i, q));
        let s = world_subspace(model, i, &o);
        let nvi = model.joint_nv[i];
        let iv = model.idx_v[i];
        let scale = column_scale(model, i);
        let mut vel = ws.vel_world[p];
        for c in 0..nvi {
            vel += s.column(c) * (scale * v[iv + c]);
        }
        let ds = &mut ws.ds_world[i];
        for c in 0..nvi {
            ds.set_column(c, &motion_cross(&vel, &s.column(c).into_owned()));
        }
        let inertia = model.origin_inertias[i].transformed(&o);
        let (upper, lower) = body_factor_blocks(&inertia, &vel);
        ws.b_upper[i] = upper;
        ws.b_lower[i] = lower;
        ws.inertia_subtree[i] = inertia;
        ws.s_world[i] = s;
        ws.vel_world[i] = vel;
        ws.o[i] = o;
    }
}

/// Subtree sums `I^c`, `B^c`, tips to base.
fn backward_pass(model: &Model, ws: &mut DynamicsWorkspace) {
    for i in (1..=model.nbodies()).rev() {
        let p = model.parents[i];
        if p > 0 {
            let inertia = ws.inertia_subtree[i];
            ws.inertia_subtree[p].add(&inertia);
            let (upper, lower) = (ws.b_upper[i], ws.b_lower[i]);
            ws.b_upper[p] += upper;
            ws.b_lower[p] += lower;
        }
    }
}

/// The entries `C[k, i]` and `C[i, k]` for every joint `i` and ancestor `k`.
fn assemble(model: &Model, ws: &mut DynamicsWorkspace) {
    let c = &mut ws.coriolis;
    // with mimic joints several joints add into one entry; without, each entry is set once
    let add = ws.coriolis_zeros.prepare(model, c.as_mut_slice());
    for i in 1..=model.nbodies() {
        let ic = &ws.inertia_subtree[i];
        let (upper, lower) = (&ws.b_upper[i], &ws.b_lower[i]);
        let scale_i = column_scale(model, i);
        for col in 0..model.joint_nv[i] {
            let s = ws.s_world[i].column(col).into_owned();
            let ds = ws.ds_world[i].column(col).into_owned();
            let s_ang = s.fixed_rows::<3>(3).into_owned();
            let s_lin = s.fixed_rows::<3>(0).into_owned();
            // I^c Ṡ + B^c S, I^c S and the angular part of B^cᵀ S (its linear part is zero).
            let b_s = stack(&(upper * s_ang), &(lower * s_ang));
            let f_col = ic.apply(&ds) + b_s;
            let f_row_ds = ic.apply(&s);
            let f_row_s = upper.transpose() * s_lin + lower.transpose() * s_ang;
            let gi = model.idx_v[i] + col;
            let mut k = i;
            while k > 0 {
                let scale = scale_i * column_scale(model, k);
                for r in 0..model.joint_nv[k] {
                    let gk = model.idx_v[k] + r;
                    let sk = ws.s_world[k].column(r);
                    put(&mut c[(gk, gi)], scale * sk.dot(&f_col), add);
                    if k != i {
                        let dsk = ws.ds_world[k].column(r);
                        let sk_ang = sk.fixed_rows::<3>(3);
                        let val = scale * (f_row_ds.dot(&dsk) + f_row_s.dot(&sk_ang));
                        put(&mut c[(gi, gk)], val, add);
                    }
                }
                k = model.parents[k];
            }
        }
    }
}

/// The non-zero blocks `(B₁₂, B₂₂)` of `B(I, V)` (module docs).
#[inline(always)]
fn body_factor_blocks(inertia: &OriginInertia, v: &Vector6<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
    let nu = Vector3::new(v[0], v[1], v[2]);
    let w = Vector3::new(v[3], v[4], v[5]);
    let momentum = nu * inertia.m + w.cross(&inertia.h);
    let angular = inertia.i * w + inertia.h.cross(&nu);
    let wx = w.cross_matrix();
    let nux = nu.cross_matrix();
    let hx = inertia.h.cross_matrix();
    let wj = wx * inertia.i;
    let nuh = nux * hx;
    let lower = (wj + wj.transpose() - nuh - nuh.transpose() - angular.cross_matrix()) * 0.5;
    (-momentum.cross_matrix(), lower)
}

#[inline(always)]
fn stack(lin: &Vector3<f64>, ang: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{force_cross, motion_cross_matrix, Inertia};
    use nalgebra::Matrix6;

    fn sample(seed: f64) -> Vector6<f64> {
        Vector6::from_fn(|k, _| ((k as f64 + 1.0) * seed).sin())
    }

    /// `f ×̄` as a matrix: `(f ×̄) m = m ×* f`.
    fn force_bar_matrix(f: &Vector6<f64>) -> Matrix6<f64> {
        let mut out = Matrix6::zeros();
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            out.set_column(k, &force_cross(&e, f));
        }
        out
    }

    #[test]
    fn sparse_body_factor_equals_the_dense_definition() {
        let inertia = Inertia::new(
            1.7,
            Vector3::new(0.1, -0.3, 0.2),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.2, -0.03, 0.02, -0.03, 0.25),
        );
        let v = sample(0.4);
        let i6 = inertia.matrix();
        let vx = motion_cross_matrix(&v);
        let dense = (-vx.transpose() * i6 + force_bar_matrix(&(i6 * v)) - i6 * vx) * 0.5;
        let (upper, lower) = body_factor_blocks(&OriginInertia::from_inertia(&inertia), &v);
        let mut sparse = Matrix6::zeros();
        sparse.fixed_view_mut::<3, 3>(0, 3).copy_from(&upper);
        sparse.fixed_view_mut::<3, 3>(3, 3).copy_from(&lower);
        assert!(
            (dense - sparse).norm() < 1e-14,
            "dense {dense} sparse {sparse}"
        );
        // B V is the gyroscopic force V ×* I V, and B + Bᵀ the rate of the moving inertia.
        assert!((sparse * v - force_cross(&v, &(i6 * v))).norm() < 1e-14);
        let inertia_rate = -vx.transpose() * i6 - i6 * vx;
        assert!((sparse + sparse.transpose() - inertia_rate).norm() < 1e-14);
        let bar = force_bar_matrix(&v);
        assert!((bar + bar.transpose()).norm() < 1e-15, "f ×̄ is skew");
    }
}
