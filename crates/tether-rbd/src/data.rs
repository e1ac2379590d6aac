//! Workspace of the algorithms: every buffer they need, allocated once by [`Data::new`] so that
//! no algorithm allocates afterwards (Pinocchio's Model/Data split). One `Data` per thread; a
//! `Data` fits the model it was made from (algorithms check its size).

use nalgebra::{DMatrix, DVector, Isometry3, Matrix6, Vector6};

use crate::branch_zeros::BranchZeros;
use crate::kinematics::kinematics_pass;
use crate::model::{BodyId, Model};
use crate::spatial::{OriginInertia, Se3};
use crate::RbdError;

/// Buffers and results of the rigid-body algorithms. Per-body arrays have `nbodies + 1` entries
/// (index 0 = universe).
#[derive(Clone, Debug)]
pub struct Data {
    /// `parent_from_body(q)` of each joint.
    pub(crate) li: Vec<Se3>,
    /// `world_from_body` as rotation matrix + translation (the passes' form).
    pub(crate) o: Vec<Se3>,
    /// `world_from_body` as isometries (set by `forward_kinematics`).
    pub(crate) world_from_body: Vec<Isometry3<f64>>,
    /// Body spatial velocity, body frame.
    pub(crate) v: Vec<Vector6<f64>>,
    /// Body spatial acceleration (gravity excluded), body frame.
    pub(crate) a: Vec<Vector6<f64>>,
    /// Scratch body velocities and accelerations of the dynamics algorithms (RNEA's include
    /// gravity, `a − a_g`), body frame; `v`/`a` above belong to `forward_kinematics` only.
    pub(crate) vr: Vec<Vector6<f64>>,
    pub(crate) ar: Vec<Vector6<f64>>,
    /// Body spatial forces, body frame (RNEA).
    pub(crate) f: Vec<Vector6<f64>>,
    pub(crate) tau: DVector<f64>,
    pub(crate) nle: DVector<f64>,
    pub(crate) g: DVector<f64>,
    pub(crate) mass_matrix: DMatrix<f64>,
    /// The branch zeros `mass_matrix` holds (`branch_zeros.rs`).
    pub(crate) mass_zeros: BranchZeros,
    /// The support of one body (`Model::support`), for the passes of frame quantities.
    pub(crate) path: Vec<usize>,
    /// Composite rigid-body inertias (CRBA).
    pub(crate) crb: Vec<OriginInertia>,
    /// Articulated inertias, bias forces, velocity-product accelerations (ABA).
    pub(crate) ia: Vec<Matrix6<f64>>,
    pub(crate) pa: Vec<Vector6<f64>>,
    pub(crate) c: Vec<Vector6<f64>>,
    /// `U = I^A S` of 1-DOF joints, `D⁻¹`, `u = τ − Sᵀ p^A` (ABA).
    pub(crate) u_vec: Vec<Vector6<f64>>,
    pub(crate) d_inv: Vec<f64>,
    pub(crate) u_scalar: Vec<f64>,
    pub(crate) ddq: DVector<f64>,
    /// Cholesky factor buffer and right-hand side (ABA fallback for mimic models).
    pub(crate) chol: DMatrix<f64>,
    pub(crate) rhs: DVector<f64>,
    /// Buffers of `coriolis_matrix`, the regressors and the energy functions (their own kinematic
    /// buffers and results; see `dynamics_workspace.rs`).
    pub(crate) dynamics: crate::dynamics_workspace::DynamicsWorkspace,
    /// Buffers and results of `rnea_derivatives` and `aba_derivatives` (world-frame passes; see
    /// `derivatives_workspace.rs`).
    pub(crate) derivatives: crate::derivatives_workspace::DerivativesWorkspace,
}

impl Data {
    /// Allocates every buffer for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nbodies() + 1;
        let nv = model.nv();
        let z6 = vec![Vector6::zeros(); n];
        Self {
            li: vec![Se3::identity(); n],
            o: vec![Se3::identity(); n],
            world_from_body: vec![Isometry3::identity(); n],
            v: z6.clone(),
            a: z6.clone(),
            vr: z6.clone(),
            ar: z6.clone(),
            f: z6.clone(),
            tau: DVector::zeros(nv),
            nle: DVector::zeros(nv),
            g: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nv, nv),
            mass_zeros: BranchZeros::of_zeros(model),
            path: vec![0; n],
            crb: vec![OriginInertia::zero(); n],
            ia: vec![Matrix6::zeros(); n],
            pa: z6.clone(),
            c: z6.clone(),
            u_vec: z6,
            d_inv: vec![0.0; n],
            u_scalar: vec![0.0; n],
            ddq: DVector::zeros(nv),
            chol: DMatrix::zeros(nv, nv),
            rhs: DVector::zeros(nv),
            dynamics: crate::dynamics_workspace::DynamicsWorkspace::new(model),
            derivatives: crate::derivatives_workspace::DerivativesWorkspace::new(model),
        }
    }

    /// Placement of body `b` in the world, as of the last [`crate::forward_kinematics`] call.
    /// Panics if `b` is out of range.
    pub fn world_from_body(&self, b: BodyId) -> &Isometry3<f64> {
        &self.world_from_body[b.0]
    }

    /// Spatial velocity of body `b` in its own frame (linear first), as of the last
    /// [`crate::forward_kinematics`] call with `v`.
    pub fn body_velocity(&self, b: BodyId) -> &Vector6<f64> {
        &self.v[b.0]
    }

    /// Spatial acceleration of body `b` in its own frame (linear first, gravity excluded), as of
    /// the last [`crate::forward_kinematics`] call with `v` and `a`.
    pub fn body_acceleration(&self, b: BodyId) -> &Vector6<f64> {
        &self.a[b.0]
    }

    /// The mass matrix `M(q)` (nv × nv, armature included) of the last call that computed it:
    /// [`crate::crba`], [`crate::rnea_derivatives`] (where it is `∂τ/∂q̈`), or, on a model with
    /// mimic joints, [`crate::aba`] and [`crate::aba_derivatives`].
    pub fn mass_matrix(&self) -> &DMatrix<f64> {
        &self.mass_matrix
    }

    /// Readies `mass_matrix` for a pass of `model` that writes the entries of its pairs of joints
    /// of which one is an ancestor of the other and no other entry ([`BranchZeros::prepare`]);
    /// `true`: the pass adds into them (mimic joints).
    pub(crate) fn prepare_mass_matrix(&mut self, model: &Model) -> bool {
        self.mass_zeros
            .prepare(model, self.mass_matrix.as_mut_slice())
    }

    /// The forward kinematic pass (into `li`, `o`, `vr`, `ar`) over the support of body `b` only,
    /// the bodies whose joints move it.
    pub(crate) fn support_kinematics(
        &mut self,
        model: &Model,
        b: usize,
        q: &[f64],
        v: Option<&[f64]>,
        a: Option<&[f64]>,
    ) {
        let n = model.support(b, &mut self.path);
        let bodies = self.path[..n].iter().rev().copied();
        let (li, o, vel, acc) = (&mut self.li, &mut self.o, &mut self.vr, &mut self.ar);
        kinematics_pass(model, bodies, q, v, a, li, o, vel, acc);
    }

    /// Checks that this `Data` was made for a model of `model`'s size.
    pub(crate) fn check_fits(&self, model: &Model) -> Result<(), RbdError> {
        if self.li.len() != model.nbodies() + 1 {
            return Err(RbdError::DimensionMismatch {
                what: "data (bodies)",
                expected: model.nbodies() + 1,
                got: self.li.len(),
            });
        }
        if self.tau.len() != model.nv() {
            return Err(RbdError::DimensionMismatch {
                what: "data (nv)",
                expected: model.nv(),
                got: self.tau.len(),
            });
        }
        Ok(())
    }
}
