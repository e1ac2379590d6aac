//! Joint-space mass matrix `M(q)` by the composite-rigid-body algorithm (CRBA).
//!
//! Walker & Orin, "Efficient dynamic computer simulation of robotic mechanisms", ASME J. Dyn.
//! Syst. Meas. Control 104 (1982), method 3; in the spatial form of Featherstone 2008, RBDA §6.2,
//! Table 6.2, here with every quantity in WORLD coordinates (as Pinocchio's `crba(.., WORLD)`),
//! linear-first, spatial vectors taken at the world origin:
//! - forward pass: `⁰X_i = ⁰X_λ(i) · λX_i(q)`, body inertia in the world `⁰I_i`, motion subspace
//!   in the world `⁰S_i = ⁰X_i S_i` (revolute axis `a`, origin `p`: `(p × a, a)`);
//! - composite inertias, tips to base, by plain sums (no frame change):
//!   `⁰I^c_i = ⁰I_i + Σ_{children c} ⁰I^c_c`;
//! - for each body `i`: `F = ⁰I^c_i ⁰S_i`, `M_ii = ⁰S_iᵀ F`, and for every ancestor `j` of `i`:
//!   `M_ji = M_ijᵀ = ⁰S_jᵀ F` (RBDA eq. 6.12 with the transforms absorbed into world coordinates).
//!
//! The world inertia of a body of mass `m`, centre of mass `c` and inertia `I_c` about it (body
//! frame), at `⁰X_i = (R, p)`: centre `c_w = p + R c`, first moment `h = m c_w`, inertia about the
//! world origin `I_o = R I_c Rᵀ + m (|c_w|² 1 − c_w c_wᵀ)` (parallel-axis theorem); `F = I S` for
//! `S = (v, ω)` is `(m v − h × ω, I_o ω + h × v)` (RBDA eq. 2.63), so no 6×6 product appears.
//! A free-flyer joint's world subspace is the 6×6 motion transform `⁰X_i`, and `⁰X_iᵀ F` is the
//! world force `F` expressed in body `i` (its generalised force).
//!
//! Cost O(n d) for `n` bodies at depth at most `d` (RBDA §6.5): the pair `(j, i)` is visited only
//! for `j` an ancestor of `i`, walking the parents of `i`; every other entry, between joints on
//! different branches, is zero and is not touched (the matrix is zeroed once per model and
//! [`Data`], see `Data::prepare_mass_matrix`). No contiguous-subtree numbering is needed.
//!
//! Mimic joints (`q̇_i = g_i q̇_m`): with the coordinate map `G` (`q̇_joints = G q̇`),
//! `M = Gᵀ M_joints G`, accumulated entry by entry (`⁰S_i` carries the factor `g_i`). Armature is
//! added on the diagonal (`g_i² armature_i` for a mimic joint). The full symmetric matrix is
//! returned: each pair is written into both triangles, set once without mimic joints, added with
//! them (several pairs land on one entry; the matrix is zeroed first). A chain of revolute joints
//! about coordinate axes without mimic joints (the usual arm) takes a dedicated pass: every lower
//! body is an ancestor, so each entry `⁰S_jᵀ F` is written once into both triangles (armature on
//! the diagonal) with no per-joint dispatch in the backward pass.

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use crate::branch_zeros::put;
use crate::data::Data;
use crate::joint::JointModel;
use crate::model::{check_configuration, Model};
use crate::spatial::{Inertia, OriginInertia, Se3};
use crate::world_placement::{joint_sin_cos, world_placement_sc};
use crate::RbdError;

/// `R A Rᵀ` for a symmetric `A`, computing the six distinct entries only (and `R A` by column
/// scaling when `A` is diagonal, as principal-axis URDF inertias are).
#[inline(always)]
fn congruence_sym(r: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let diagonal = a[(0, 1)] == 0.0
        && a[(1, 0)] == 0.0
        && a[(0, 2)] == 0.0
        && a[(2, 0)] == 0.0
        && a[(1, 2)] == 0.0
        && a[(2, 1)] == 0.0;
    // `R A` of a diagonal `A` scales the columns (the skipped products are exact zeros)
    let b = if diagonal {
        Matrix3::from_columns(&[
            r.column(0) * a[(0, 0)],
            r.column(1) * a[(1, 1)],
            r.column(2) * a[(2, 2)],
        ])
    } else {
        r * a
    };
    let e =
        |i: usize, j: usize| b[(i, 0)] * r[(j, 0)] + b[(i, 1)] * r[(j, 1)] + b[(i, 2)] * r[(j, 2)];
    let (xx, yy, zz, xy, xz, yz) = (e(0, 0), e(1, 1), e(2, 2), e(0, 1), e(0, 2), e(1, 2));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// The inertia of a body placed at `world_from_body`, in world coordinates about the world origin.
#[inline(always)]
pub(crate) fn world_inertia(inertia: &Inertia, world_from_body: &Se3) -> OriginInertia {
    let r = &world_from_body.rot;
    let c: Vector3<f64> = world_from_body.trans + r * inertia.com;
    let h = c * inertia.mass;
    let mut i = congruence_sym(r, &inertia.inertia_com);
    let d = c.dot(&h);
    i[(0, 0)] += d - h.x * c.x;
    i[(1, 1)] += d - h.y * c.y;
    i[(2, 2)] += d - h.z * c.z;
    let (xy, xz, yz) = (h.x * c.y, h.x * c.z, h.y * c.z);
    i[(0, 1)] -= xy;
    i[(1, 0)] -= xy;
    i[(0, 2)] -= xz;
    i[(2, 0)] -= xz;
    i[(1, 2)] -= yz;
    i[(2, 1)] -= yz;
    OriginInertia {
        m: inertia.mass,
        h,
        i,
    }
}

/// `⁰S_i g_i` of a 1-DOF joint whose body is at `world_from_body` (world coordinates, linear first).
#[inline(always)]
pub(crate) fn world_subspace(model: &Model, i: usize, world_from_body: &Se3) -> Vector6<f64> {
    let g = model.multipliers[i];
    match model.joint_models[i] {
        JointModel::RevoluteAligned { k, sign } => {
            let a = world_from_body.rot.column(k) * (sign * g);
            let v = world_from_body.trans.cross(&a);
            Vector6::new(v.x, v.y, v.z, a.x, a.y, a.z)
        }
        _ => world_from_body.act_motion(&model.subspaces[i]) * g,
    }
}

/// Column `k` of the 6×6 motion transform of `world_from_body` (the world image of the body's
/// unit motion `e_k`).
#[inline(always)]
pub(crate) fn unit_motion(world_from_body: &Se3, k: usize) -> Vector6<f64> {
    let mut e = Vector6::zeros();
    e[k] = 1.0;
    world_from_body.act_motion(&e)
}

/// `m[(row, col)]` and `m[(col, row)]` set to (or, if `add`, increased by) `val`.
#[inline(always)]
fn put_pair(m: &mut DMatrix<f64>, row: usize, col: usize, val: f64, add: bool) {
    // column-major slice indices: one bounds check per entry
    let nv = m.nrows();
    let ms = m.as_mut_slice();
    put(&mut ms[row + col * nv], val, add);
    put(&mut ms[col + row * nv], val, add);
}

/// The pairs of one column `col` of `M` (body `i`, `f = ⁰I^c_i ⁰S_i`) with the ancestors of `i`.
struct AncestorPairs<'a> {
    model: &'a Model,
    o: &'a [Se3],
    sw: &'a [Vector6<f64>],
    f: Vector6<f64>,
    col: usize,
    mimic: bool,
}

impl AncestorPairs<'_> {
    /// Writes `⁰S_jᵀ f` for every ancestor `j` of body `i` into column `col` of `m` and its
    /// transpose into row `col`: `=` (each entry once) when `mimic` is false; otherwise added (a
    /// mimic joint shares its velocity index, so several pairs land on one entry). `chain`:
    /// `parent(j) = j − 1` for every body, so the walk needs no dependent load of the parent
    /// index.
    #[inline(always)]
    fn write(&self, i: usize, chain: bool, m: &mut DMatrix<f64>) {
        if chain {
            for j in (1..i).rev() {
                self.pair(j, m);
            }
        } else {
            let mut j = self.model.parents[i];
            while j != 0 {
                self.pair(j, m);
                j = self.model.parents[j];
            }
        }
    }

    /// The entries of ancestor `j`.
    #[inline(always)]
    fn pair(&self, j: usize, m: &mut DMatrix<f64>) {
        let ivj = self.model.idx_v[j];
        if self.model.joint_nv[j] == 6 {
            let fb = self.o[j].act_inv_force(&self.f);
            for r in 0..6 {
                put_pair(m, ivj + r, self.col, fb[r], self.mimic);
            }
        } else {
            put_pair(m, ivj, self.col, self.sw[j].dot(&self.f), self.mimic);
        }
    }
}

/// True when every joint is a revolute joint about a coordinate axis, the bodies form one chain
/// (`parent(i) = i − 1`), there is no mimic joint and `idx_v(i) = i − 1`: then every body below `i`
/// is an ancestor of `i` and [`chain_pass`] fills every entry of `M` directly.
#[inline(always)]
fn aligned_chain(model: &Model) -> bool {
    let nb = model.parents.len() - 1;
    !model.has_mimic
        && (1..=nb).all(|i| {
            model.parents[i] + 1 == i
                && model.idx_v[i] + 1 == i
                && matches!(model.joint_models[i], JointModel::RevoluteAligned { .. })
        })
}

/// The buffers of `data` the passes use (`nbodies + 1` entries each), with the joint sines and
/// cosines computed.
struct Scratch<'a> {
    o: &'a mut [Se3],
    sw: &'a mut [Vector6<f64>],
    crb: &'a mut [OriginInertia],
    m: &'a mut DMatrix<f64>,
    sines: &'a [f64],
    cosines: &'a [f64],
}

fn scratch<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> Scratch<'a> {
    let n = model.parents.len();
    let Data {
        o,
        ar,
        crb,
        mass_matrix,
        d_inv: sines,
        u_scalar: cosines,
        ..
    } = data;
    for i in 1..n {
        (sines[i], cosines[i]) = joint_sin_cos(model, i, q);
    }
    Scratch {
        o: &mut o[..n],
        sw: &mut ar[..n],
        crb: &mut crb[..n],
        m: mass_matrix,
        sines: &sines[..n],
        cosines: &cosines[..n],
    }
}

/// The pass of [`crba_pass`] for an [`aligned_chain`] model: world subspaces and inertias in the
/// forward pass, then, tips to base, the composite inertia kept in registers, `F = ⁰I^c_i ⁰S_i`
/// and the entries `M_ji = M_ij = ⁰S_jᵀ F` (`j ≤ i`) written straight into both triangles, with
/// the armature on the diagonal (every entry is written, so no zero fill or triangle copy).
fn chain_pass(model: &Model, data: &mut Data, q: &[f64]) {
    let nb = model.parents.len() - 1;
    // every entry is set below
    data.mass_zeros.set_all(model);
    let sc = scratch(model, data, q);
    let (sw, crb, m, sines, cosines) = (sc.sw, sc.crb, sc.m, sc.sines, sc.cosines);
    let mut prev = Se3::identity();
    for i in 1..=nb {
        let oi = world_placement_sc(model, i, &prev, q, sines[i], cosines[i]);
        crb[i] = world_inertia(&model.inertias[i], &oi);
        sw[i] = world_subspace(model, i, &oi);
        prev = oi;
    }
    let nv = nb;
    let ms = &mut m.as_mut_slice()[..nv * nv];
    let mut yc = OriginInertia::zero();
    for i in (1..=nb).rev() {
        yc.add(&crb[i]);
        let s = sw[i];
        let f = yc.apply(&s);
        let c = i - 1;
        let g = model.multipliers[i];
        // columns `0..c` (their row `c` is the lower triangle) and column `c`
        let (left, right) = ms.split_at_mut(c * nv);
        let col = &mut right[..nv];
        col[c] = s.dot(&f) + g * g * model.props[i].armature;
        for ((entry, left_col), sj) in col[..c]
            .iter_mut()
            .zip(left.chunks_exact_mut(nv))
            .zip(&sw[1..i])
        {
            let v = sj.dot(&f);
            *entry = v;
            left_col[c] = v;
        }
    }
}

/// Fills `data.mass_matrix` (no validation). Uses `data.o` (world placements), `data.ar` (world
/// subspaces), `data.crb` (world composite inertias) and the per-body scalars `data.d_inv`,
/// `data.u_scalar` of ABA (joint sines and cosines, computed first) as scratch.
pub(crate) fn crba_pass(model: &Model, data: &mut Data, q: &[f64]) {
    if aligned_chain(model) {
        chain_pass(model, data, q);
        return;
    }
    let nb = model.parents.len() - 1;
    let mimic = data.prepare_mass_matrix(model);
    let Scratch {
        o,
        sw,
        crb,
        m,
        sines,
        cosines,
    } = scratch(model, data, q);
    o[0] = Se3::identity();
    // Placement of body `i − 1`, the parent of `i` in a chain, kept in registers.
    let mut prev = Se3::identity();
    for i in 1..=nb {
        let p = model.parents[i];
        let (sn, cs) = (sines[i], cosines[i]);
        let oi = if p + 1 == i {
            world_placement_sc(model, i, &prev, q, sn, cs)
        } else {
            world_placement_sc(model, i, &o[p], q, sn, cs)
        };
        prev = oi;
        crb[i] = world_inertia(&model.inertias[i], &oi);
        if model.joint_nv[i] != 6 {
            sw[i] = world_subspace(model, i, &oi);
        }
        o[i] = oi;
    }
    let chain = (1..=nb).all(|i| model.parents[i] + 1 == i);
    // Composite inertia of child `i + 1` when `parent(i + 1) = i` (a chain), kept in registers
    // instead of a store/reload through `crb`.
    let mut carry = OriginInertia::zero();
    let mut pairs = AncestorPairs {
        model,
        o,
        sw,
        f: Vector6::zeros(),
        col: 0,
        mimic,
    };
    for i in (1..=nb).rev() {
        let mut yc = crb[i];
        yc.add(&carry);
        carry = OriginInertia::zero();
        let ivi = model.idx_v[i];
        if model.joint_nv[i] == 6 {
            for k in 0..6 {
                let f = yc.apply(&unit_motion(&o[i], k));
                // the upper triangle of the block and its mirror image (exactly symmetric)
                let fb = o[i].act_inv_force(&f);
                for r in 0..k {
                    put_pair(m, ivi + r, ivi + k, fb[r], mimic);
                }
                put(&mut m[(ivi + k, ivi + k)], fb[k], mimic);
                (pairs.f, pairs.col) = (f, ivi + k);
                pairs.write(i, chain, m);
            }
            let g = model.multipliers[i];
            m[(ivi, ivi)] += g * g * model.props[i].armature;
        } else {
            let s = sw[i];
            let f = yc.apply(&s);
            let g = model.multipliers[i];
            let diagonal = s.dot(&f) + g * g * model.props[i].armature;
            put(&mut m[(ivi, ivi)], diagonal, mimic);
            (pairs.f, pairs.col) = (f, ivi);
            pairs.write(i, chain, m);
        }
        let p = model.parents[i];
        if p != 0 {
            if p + 1 == i {
                carry = yc;
            } else {
                crb[p].add(&yc);
            }
        }
    }
}

/// The joint-space mass matrix `M(q)` (nv × nv, full symmetric, armature included), returned
/// from `data`. Shape: `q` nq. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`], [`RbdError::NonFinite`], [`RbdError::InvalidValue`] for a
/// zero free-flyer quaternion.
pub fn crba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DMatrix<f64>, RbdError> {
    data.check_fits(model)?;
    check_configuration(model, q)?;
    crba_pass(model, data, q);
    Ok(&data.mass_matrix)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_models::two_link;
    use crate::model::{BodyId, JointKind, JointProperties, Mimic, ModelBuilder};
    use crate::rnea::rnea;
    use nalgebra::Isometry3;

    #[test]
    fn two_link_closed_form_and_armature() {
        let (m1, m2, l1, l2) = (1.3, 0.7, 0.9, 0.6);
        let mut b = two_link(m1, m2, l1, l2);
        b.set_joint_properties(
            BodyId(2),
            JointProperties {
                armature: 0.25,
                ..Default::default()
            },
        )
        .unwrap();
        let model = b.build().unwrap();
        let mut data = Data::new(&model);
        let q2 = 0.7_f64;
        let m = crba(&model, &mut data, &[0.1, q2]).unwrap().clone();
        let c2 = q2.cos();
        let m11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * c2;
        let m12 = m2 * l2 * l2 + m2 * l1 * l2 * c2;
        let m22 = m2 * l2 * l2 + 0.25;
        assert!((m[(0, 0)] - m11).abs() < 1e-12);
        assert!((m[(0, 1)] - m12).abs() < 1e-12);
        assert!((m[(1, 0)] - m12).abs() < 1e-12);
        assert!((m[(1, 1)] - m22).abs() < 1e-12);
    }

    #[test]
    fn mimic_columns_match_rnea() {
        let mut b = ModelBuilder::new("gripper");
        let inertia = Inertia::new(
            0.5,
            Vector3::new(0.1, 0.05, 0.0),
            Matrix3::identity() * 0.01,
        );
        let base = b
            .add_body(
                BodyId(0),
                "j1",
                JointKind::Revolute {
                    axis: Vector3::y_axis(),
                },
                Isometry3::identity(),
                inertia,
                "base",
            )
            .unwrap();
        let f1 = b
            .add_body(
                base,
                "finger1",
                JointKind::Prismatic {
                    axis: Vector3::x_axis(),
                },
                Isometry3::translation(0.0, 0.0, 0.3),
                inertia,
                "f1",
            )
            .unwrap();
        let f2 = b
            .add_body(
                base,
                "finger2",
                JointKind::Prismatic {
                    axis: Vector3::x_axis(),
                },
                Isometry3::translation(0.0, 0.0, 0.3),
                inertia,
                "f2",
            )
            .unwrap();
        b.set_mimic(
            f2,
            Mimic {
                mimicked: f1,
                multiplier: -1.0,
                offset: 0.02,
            },
        )
        .unwrap();
        b.set_joint_properties(
            f2,
            JointProperties {
                armature: 0.1,
                ..Default::default()
            },
        )
        .unwrap();
        let model = b.build().unwrap();
        let mut data = Data::new(&model);
        let q = [0.4, 0.01];
        let m = crba(&model, &mut data, &q).unwrap().clone();
        assert!((mass_matrix_from_rnea(&model, &q) - &m).norm() < 1e-12);
        assert!((m.clone() - m.transpose()).norm() < 1e-14);
    }

    #[test]
    fn aligned_chain_path_matches_rnea_columns() {
        use nalgebra::{Translation3, UnitQuaternion};
        let mut b = ModelBuilder::new("chain");
        let axes = [
            Vector3::z_axis(),
            -Vector3::y_axis(),
            Vector3::x_axis(),
            Vector3::z_axis(),
            -Vector3::x_axis(),
        ];
        let mut parent = BodyId(0);
        for (n, axis) in axes.into_iter().enumerate() {
            let x = Isometry3::from_parts(
                Translation3::new(0.1 * n as f64, -0.2, 0.3),
                UnitQuaternion::from_euler_angles(0.4 * n as f64, -0.3, 0.7),
            );
            // non-diagonal inertia (the general congruence) on odd bodies
            let off = if n % 2 == 1 { 0.003 } else { 0.0 };
            let inertia_com = Matrix3::new(0.02, off, 0.0, off, 0.03, -off, 0.0, -off, 0.025);
            let inertia = Inertia::new(
                1.0 + 0.2 * n as f64,
                Vector3::new(0.05, -0.1 * n as f64, 0.2),
                inertia_com,
            );
            parent = b
                .add_body(
                    parent,
                    &format!("j{n}"),
                    JointKind::Revolute { axis },
                    x,
                    inertia,
                    &format!("b{n}"),
                )
                .unwrap();
        }
        b.set_joint_properties(
            BodyId(3),
            JointProperties {
                armature: 0.3,
                ..Default::default()
            },
        )
        .unwrap();
        let model = b.build().unwrap();
        assert!(aligned_chain(&model));
        let mut data = Data::new(&model);
        let q = [0.7, -1.9, 2.6, 0.3, -0.8];
        let m = crba(&model, &mut data, &q).unwrap().clone();
        // (rnea includes the armature term too)
        assert!((mass_matrix_from_rnea(&model, &q) - &m).norm() < 1e-12);
        assert_eq!(m, m.transpose());
    }

    /// `M` column by column from RNEA: `M e_j = rnea(q, 0, e_j) − rnea(q, 0, 0)`.
    fn mass_matrix_from_rnea(model: &Model, q: &[f64]) -> DMatrix<f64> {
        let mut data = Data::new(model);
        let zero = vec![0.0; model.nv()];
        let g0 = rnea(model, &mut data, q, &zero, &zero).unwrap().clone();
        let mut m = DMatrix::zeros(model.nv(), model.nv());
        for j in 0..model.nv() {
            let mut e = zero.clone();
            e[j] = 1.0;
            let col = rnea(model, &mut data, q, &zero, &e).unwrap() - &g0;
            m.set_column(j, &col);
        }
        m
    }

    #[test]
    fn bundled_trees_match_rnea_columns() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
        let humanoid =
            Model::from_urdf_file_with_free_flyer(format!("{dir}humanoid.urdf")).unwrap();
        let tree = Model::from_urdf_file(format!("{dir}binary_tree384.urdf")).unwrap();
        for model in [humanoid, tree] {
            let mut q = model.neutral_configuration();
            for (k, x) in q.iter_mut().enumerate() {
                *x += 0.3 * (k as f64 * 0.7).sin();
            }
            let q = model
                .integrate(q.as_slice(), &vec![0.0; model.nv()], 0.0)
                .unwrap();
            let expected = mass_matrix_from_rnea(&model, q.as_slice());
            let mut data = Data::new(&model);
            // twice: the second call writes into the matrix of the first
            for _ in 0..2 {
                let m = crba(&model, &mut data, q.as_slice()).unwrap();
                let scale = expected.abs().max();
                assert!(
                    (m - &expected).abs().max() < 1e-12 * scale,
                    "{}",
                    model.name()
                );
                assert_eq!(m, &m.transpose());
            }
        }
    }
}
