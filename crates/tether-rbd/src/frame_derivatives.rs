//! Partial derivatives of the kinematics of one frame in
//! [`crate::ReferenceFrame::LocalWorldAligned`] (frame origin, world axes): of its twist
//! `V = J(q) q̇` (∂V/∂q, and ∂V/∂q̇ = J) and of its classical acceleration
//! `A = J(q) q̈ + J̇(q, q̇) q̇` of [`crate::frame_classical_acceleration`] (∂A/∂q, ∂A/∂q̇, and
//! ∂A/∂q̈ = J). Pinocchio computes the same quantities with `getFrameVelocityDerivatives` and
//! `getFrameAccelerationDerivatives`; the derivation here is in world spatial algebra as in
//! Carpentier & Mansard 2018 (docs/theory/constraint-derivatives.md).
//!
//! Notation: spatial motions at the world origin, linear first; `×` the motion cross product
//! `(v₁, ω₁) × (v₂, ω₂) = (ω₁ × v₂ + v₁ × ω₂, ω₁ × ω₂)`; `λ(j)` the parent of body `j`; `j ≼ k`:
//! joint `j` is on the path from the root to body `k`. With the world subspace `S_j` of a joint
//! column (times the multiplier of a mimic joint; the six columns of `⁰X_j` for a free flyer),
//! moving coordinate `q_j` turns everything below the joint rigidly with the twist `S_j`:
//!
//! ```text
//! ∂S_k/∂q_j = S_j × S_k                                     (j ≼ k)
//! ν_i = ν_λ + Σ S_k q̇_k,   α_i = α_λ + Σ S_k q̈_k + ν_i × Σ S_k q̇_k   (joint columns k of body i)
//! ∂ν_f/∂q_j = S_j × (ν_f − ν_λ(j))
//! ∂α_f/∂q_j = S_j × (α_f − α_λ(j)) − (S_j × ν_λ(j)) × (ν_f − ν_λ(j))
//! ∂α_f/∂q̇_j = ν_j × S_j + S_j × (ν_f − ν_λ(j))
//! ```
//!
//! where `ν`, `α` are world spatial velocities and accelerations of bodies (`α = dν/dt`) and `f`
//! is the frame's body. The frame quantities at the frame origin `p` follow as
//!
//! ```text
//! V = (ν_lin + ω × p, ω),            A = (α_lin + α_ang × p + ω × v_p, α_ang),   v_p = V_lin
//! ∂V_lin/∂x = ∂ν_lin + ∂ω × p + ω × ∂p,          ∂V_ang/∂x = ∂ω
//! ∂A_lin/∂x = ∂α_lin + ∂α_ang × p + α_ang × ∂p + ∂ω × v_p + ω × ∂v_p,  ∂A_ang/∂x = ∂α_ang
//! ```
//!
//! with `∂p/∂q_j = J_lin,j` and `∂p/∂q̇_j = 0`. Derivatives with respect to `q` are taken in the
//! tangent space, along `q ⊕ δ` of [`crate::Model::integrate`] (for a free flyer the body-frame
//! twist δ ∈ ℝ⁶, whose world image is `⁰X S δ`, as in [`crate::rnea_derivatives`]); free-flyer
//! roots and mimic joints (whose column adds into that of the joint they mimic) are supported.
//!
//! From the same pass, [`FrameDerivatives::add_jacobian_transpose_derivative`] gives
//! `∂(Jᵀ W)/∂q` for a fixed wrench W (what `∂(Gᵀ μ)/∂q` of a constraint stack needs).
//!
//! Cost: one forward pass over bodies `1..=f`, then O(1) per support column (O(d²) for
//! `∂(Jᵀ W)/∂q`, d the depth of the frame's body). Allocation: none, every buffer is in
//! [`FrameDerivatives`].

use nalgebra::{DMatrix, Vector3, Vector6};

use crate::crba::{unit_motion, world_subspace};
use crate::jacobian::{check_matrix, parts};
use crate::model::{check_frame, check_state, check_vector, FrameId, Model};
use crate::spatial::{motion_cross, Se3};
use crate::world_placement::world_placement;
use crate::RbdError;

/// Buffers and results of [`frame_kinematics_derivatives`] for one model (per body: world
/// placement, velocity and acceleration; per joint column: the world subspace).
#[derive(Clone, Debug)]
pub struct FrameDerivatives {
    nv: usize,
    body: usize,
    origin: Vector3<f64>,
    placements: Vec<Se3>,
    velocities: Vec<Vector6<f64>>,
    accelerations: Vec<Vector6<f64>>,
    col_start: Vec<usize>,
    subspaces: Vec<Vector6<f64>>,
    twist: Vector6<f64>,
    acceleration: Vector6<f64>,
    jacobian: DMatrix<f64>,
    twist_dq: DMatrix<f64>,
    acceleration_dq: DMatrix<f64>,
    acceleration_dv: DMatrix<f64>,
}

impl FrameDerivatives {
    /// Allocates every buffer for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nbodies() + 1;
        let nv = model.nv();
        let columns = model.joint_nv.iter().sum();
        Self {
            nv,
            body: 0,
            origin: Vector3::zeros(),
            placements: vec![Se3::identity(); n],
            velocities: vec![Vector6::zeros(); n],
            accelerations: vec![Vector6::zeros(); n],
            col_start: vec![0; n],
            subspaces: vec![Vector6::zeros(); columns],
            twist: Vector6::zeros(),
            acceleration: Vector6::zeros(),
            jacobian: DMatrix::zeros(6, nv),
            twist_dq: DMatrix::zeros(6, nv),
            acceleration_dq: DMatrix::zeros(6, nv),
            acceleration_dv: DMatrix::zeros(6, nv),
        }
    }

    /// The frame twist `V = J q̇` (linear velocity of the origin, angular velocity; world axes).
    pub fn twist(&self) -> &Vector6<f64> {
        &self.twist
    }
    /// The classical acceleration `A = J q̈ + J̇ q̇` (as [`crate::frame_classical_acceleration`]).
    pub fn acceleration(&self) -> &Vector6<f64> {
        &self.acceleration
    }
    /// `J = ∂V/∂q̇ = ∂A/∂q̈` (6 × nv), as [`crate::frame_jacobian`].
    pub fn jacobian(&self) -> &DMatrix<f64> {
        &self.jacobian
    }
    /// `∂V/∂q` (6 × nv, tangent space).
    pub fn twist_dq(&self) -> &DMatrix<f64> {
        &self.twist_dq
    }
    /// `∂A/∂q` (6 × nv, tangent space).
    pub fn acceleration_dq(&self) -> &DMatrix<f64> {
        &self.acceleration_dq
    }
    /// `∂A/∂q̇` (6 × nv).
    pub fn acceleration_dv(&self) -> &DMatrix<f64> {
        &self.acceleration_dv
    }

    /// Adds `∂(Jᵀ W)/∂q` (nv × nv, tangent space, the wrench `W = (f, m)` at the frame origin
    /// in world axes held fixed) at the configuration of the last
    /// [`frame_kinematics_derivatives`] call into `out`: entry `(k, j) = Wᵀ ∂J_k/∂q_j`. With
    /// `Wᵀ J_k = S_kᵀ F₀`, `F₀ = (f, m + p × f)` the wrench at the world origin:
    ///
    /// ```text
    /// Wᵀ ∂J_k/∂q_j = (S_j × S_k)ᵀ F₀ [j ≼ k] + S_k,angᵀ (J_lin,j × f)
    /// ```
    ///
    /// (`∂S_k/∂q_j = S_j × S_k` for `j ≼ k`, else 0; `∂F₀/∂q_j = (0, J_lin,j × f)`). Allocates
    /// nothing.
    ///
    /// # Errors
    /// [`RbdError::DimensionMismatch`] for an `out` that is not nv × nv or buffers of another
    /// model; [`RbdError::NonFinite`] for a non-finite wrench.
    pub fn add_jacobian_transpose_derivative(
        &self,
        model: &Model,
        wrench: &Vector6<f64>,
        out: &mut DMatrix<f64>,
    ) -> Result<(), RbdError> {
        self.check_fits(model)?;
        check_vector("wrench", wrench.as_slice(), 6)?;
        check_matrix("out", out, self.nv, self.nv)?;
        let ((f, m), p) = (parts(wrench), self.origin);
        let n0 = m + p.cross(&f);
        let f0 = Vector6::new(f.x, f.y, f.z, n0.x, n0.y, n0.z);
        let mut kb = self.body;
        while kb != 0 {
            for kk in 0..model.joint_nv[kb] {
                let sk = self.subspaces[self.col_start[kb] + kk];
                let row = model.idx_v[kb] + kk;
                let mut jb = self.body;
                while jb != 0 {
                    for jk in 0..model.joint_nv[jb] {
                        let sj = self.subspaces[self.col_start[jb] + jk];
                        let (sj_lin, sj_ang) = parts(&sj);
                        let j_lin = sj_lin + sj_ang.cross(&p);
                        let mut entry = parts(&sk).1.dot(&j_lin.cross(&f));
                        // On one support path, j ≼ k exactly when j ≤ k (parent(i) < i).
                        if jb <= kb {
                            entry += motion_cross(&sj, &sk).dot(&f0);
                        }
                        out[(row, model.idx_v[jb] + jk)] += entry;
                    }
                    jb = model.parents[jb];
                }
            }
            kb = model.parents[kb];
        }
        Ok(())
    }

    fn check_fits(&self, model: &Model) -> Result<(), RbdError> {
        let (bodies, columns) = (model.nbodies() + 1, model.joint_nv.iter().sum::<usize>());
        for (what, expected, got) in [
            ("frame derivatives (bodies)", bodies, self.placements.len()),
            ("frame derivatives (nv)", model.nv(), self.nv),
            ("frame derivatives (columns)", columns, self.subspaces.len()),
        ] {
            if expected != got {
                return Err(RbdError::DimensionMismatch {
                    what,
                    expected,
                    got,
                });
            }
        }
        Ok(())
    }
}

/// Adds `(lin, ang)` to column `col` of the 6-row matrix `m`.
#[inline(always)]
fn add_column(m: &mut DMatrix<f64>, col: usize, lin: &Vector3<f64>, ang: &Vector3<f64>) {
    for k in 0..3 {
        m[(k, col)] += lin[k];
        m[(3 + k, col)] += ang[k];
    }
}

/// Computes, for `frame` at `(q, q̇, q̈)` in `LocalWorldAligned`, the twist V, the classical
/// acceleration A, `J`, `∂V/∂q`, `∂A/∂q` and `∂A/∂q̇` into `out` (see the module
/// documentation). Shapes: `q` nq, `v`, `a` nv. Allocates nothing.
///
/// # Errors
/// [`RbdError::DimensionMismatch`] for wrong lengths or an `out` of another model,
/// [`RbdError::NonFinite`], [`RbdError::InvalidId`] for an unknown frame,
/// [`RbdError::InvalidValue`] for a zero free-flyer quaternion.
pub fn frame_kinematics_derivatives(
    model: &Model,
    out: &mut FrameDerivatives,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    frame: FrameId,
) -> Result<(), RbdError> {
    out.check_fits(model)?;
    check_state(model, q, &[("v", v), ("a", a)])?;
    check_frame(model, frame)?;
    let body = model.frames[frame.0].body.0;
    forward_pass(model, out, body, q, v, a);

    let ob = &out.placements[body];
    let p = ob.trans + ob.rot * model.frame_placements_se3[frame.0].trans;
    (out.body, out.origin) = (body, p);
    let (nu, alpha) = (out.velocities[body], out.accelerations[body]);
    let ((nu_lin, omega), (alpha_lin, alpha_ang)) = (parts(&nu), parts(&alpha));
    let vp = nu_lin + omega.cross(&p);
    let acc_lin = alpha_lin + alpha_ang.cross(&p) + omega.cross(&vp);
    out.twist = Vector6::new(vp.x, vp.y, vp.z, omega.x, omega.y, omega.z);
    out.acceleration = Vector6::new(
        acc_lin.x,
        acc_lin.y,
        acc_lin.z,
        alpha_ang.x,
        alpha_ang.y,
        alpha_ang.z,
    );
    for m in [
        &mut out.jacobian,
        &mut out.twist_dq,
        &mut out.acceleration_dq,
        &mut out.acceleration_dv,
    ] {
        m.fill(0.0);
    }

    let mut j = body;
    while j != 0 {
        let parent = model.parents[j];
        let (nu_p, alpha_p, nu_j) = (
            out.velocities[parent],
            out.accelerations[parent],
            out.velocities[j],
        );
        let (dnu, dalpha) = (nu - nu_p, alpha - alpha_p);
        for k in 0..model.joint_nv[j] {
            let s = out.subspaces[out.col_start[j] + k];
            let col = model.idx_v[j] + k;
            let (s_lin, s_ang) = parts(&s);
            let j_lin = s_lin + s_ang.cross(&p);
            add_column(&mut out.jacobian, col, &j_lin, &s_ang);

            // ∂/∂q_j
            let dnu_q = motion_cross(&s, &dnu);
            let (dnu_lin_q, dw_q) = parts(&dnu_q);
            let dvp_q = dnu_lin_q + dw_q.cross(&p) + omega.cross(&j_lin);
            add_column(&mut out.twist_dq, col, &dvp_q, &dw_q);
            let dalpha_q = motion_cross(&s, &dalpha) - motion_cross(&motion_cross(&s, &nu_p), &dnu);
            let (dalpha_lin_q, da_ang_q) = parts(&dalpha_q);
            let da_lin_q = dalpha_lin_q
                + da_ang_q.cross(&p)
                + alpha_ang.cross(&j_lin)
                + dw_q.cross(&vp)
                + omega.cross(&dvp_q);
            add_column(&mut out.acceleration_dq, col, &da_lin_q, &da_ang_q);

            // ∂/∂q̇_j (∂ω/∂q̇_j = S_j,ang, ∂v_p/∂q̇_j = J_lin,j, ∂p/∂q̇_j = 0)
            let dalpha_v = motion_cross(&nu_j, &s) + motion_cross(&s, &dnu);
            let (dalpha_lin_v, da_ang_v) = parts(&dalpha_v);
            let da_lin_v =
                dalpha_lin_v + da_ang_v.cross(&p) + s_ang.cross(&vp) + omega.cross(&j_lin);
            add_column(&mut out.acceleration_dv, col, &da_lin_v, &da_ang_v);
        }
        j = parent;
    }
    Ok(())
}

/// World placements, subspaces, velocities `ν_i` and accelerations `α_i` of bodies `1..=last`
/// (which hold the support of body `last`: `parent(i) < i`).
fn forward_pass(
    model: &Model,
    out: &mut FrameDerivatives,
    last: usize,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) {
    out.placements[0] = Se3::identity();
    out.velocities[0] = Vector6::zeros();
    out.accelerations[0] = Vector6::zeros();
    let mut col = 0;
    for i in 1..=last {
        let parent = model.parents[i];
        let oi = world_placement(model, i, &out.placements[parent], q);
        let (iv, nv) = (model.idx_v[i], model.joint_nv[i]);
        out.col_start[i] = col;
        let (mut u, mut w) = (Vector6::zeros(), Vector6::zeros());
        for k in 0..nv {
            let s = if nv == 6 {
                unit_motion(&oi, k)
            } else {
                world_subspace(model, i, &oi)
            };
            out.subspaces[col + k] = s;
            u += s * v[iv + k];
            w += s * a[iv + k];
        }
        col += nv;
        let nu = out.velocities[parent] + u;
        out.velocities[i] = nu;
        out.accelerations[i] = out.accelerations[parent] + w + motion_cross(&nu, &u);
        out.placements[i] = oi;
    }
}
