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
//! Cost O(d) per column (d the depth of the frame's body); allocation: none, every buffer is in
//! [`FrameDerivatives`].

use nalgebra::{DMatrix, Vector3, Vector6};

use crate::crba::{unit_motion, world_subspace};
use crate::model::{check_configuration, check_frame, check_vector, FrameId, Model};
use crate::spatial::{motion_cross, Se3};
use crate::world_placement::world_placement;
use crate::RbdError;

/// Buffers and results of [`frame_kinematics_derivatives`] for one model (per body: world
/// placement, velocity and acceleration; per joint column: the world subspace).
#[derive(Clone, Debug)]
pub struct FrameDerivatives {
    nv: usize,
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

#[inline(always)]
fn linear(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(0).into_owned()
}

#[inline(always)]
fn angular(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(3).into_owned()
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
    check_configuration(model, q)?;
    check_vector("v", v, model.nv)?;
    check_vector("a", a, model.nv)?;
    check_frame(model, frame)?;
    let body = model.frames[frame.0].body.0;
    forward_pass(model, out, body, q, v, a);

    let ob = &out.placements[body];
    let p = ob.trans + ob.rot * model.frame_placements_se3[frame.0].trans;
    let (nu, alpha) = (out.velocities[body], out.accelerations[body]);
    let omega = angular(&nu);
    let vp = linear(&nu) + omega.cross(&p);
    let alpha_ang = angular(&alpha);
    let acc_lin = linear(&alpha) + alpha_ang.cross(&p) + omega.cross(&vp);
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
            let s_ang = angular(&s);
            let j_lin = linear(&s) + s_ang.cross(&p);
            add_column(&mut out.jacobian, col, &j_lin, &s_ang);

            // ∂/∂q_j
            let dnu_q = motion_cross(&s, &dnu);
            let dw_q = angular(&dnu_q);
            let dvp_q = linear(&dnu_q) + dw_q.cross(&p) + omega.cross(&j_lin);
            add_column(&mut out.twist_dq, col, &dvp_q, &dw_q);
            let dalpha_q = motion_cross(&s, &dalpha) - motion_cross(&motion_cross(&s, &nu_p), &dnu);
            let da_ang_q = angular(&dalpha_q);
            let da_lin_q = linear(&dalpha_q)
                + da_ang_q.cross(&p)
                + alpha_ang.cross(&j_lin)
                + dw_q.cross(&vp)
                + omega.cross(&dvp_q);
            add_column(&mut out.acceleration_dq, col, &da_lin_q, &da_ang_q);

            // ∂/∂q̇_j (∂ω/∂q̇_j = S_j,ang, ∂v_p/∂q̇_j = J_lin,j, ∂p/∂q̇_j = 0)
            let dalpha_v = motion_cross(&nu_j, &s) + motion_cross(&s, &dnu);
            let da_ang_v = angular(&dalpha_v);
            let da_lin_v =
                linear(&dalpha_v) + da_ang_v.cross(&p) + s_ang.cross(&vp) + omega.cross(&j_lin);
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
