//! Buffers of the Coriolis-matrix, regressor and energy algorithms ([`crate::coriolis_matrix`],
//! [`crate::joint_torque_regressor`], [`crate::slotine_li_regressor`], [`crate::kinetic_energy`],
//! [`crate::potential_energy`], [`crate::center_of_mass`]). Held inside [`crate::Data`] and
//! allocated once by `Data::new`, so these algorithms allocate nothing afterwards. They keep their
//! own kinematic buffers: calling them leaves the results of [`crate::forward_kinematics`] and
//! of the other algorithms in `Data` untouched.

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector6};

use crate::branch_zeros::BranchZeros;
use crate::kinematics::kinematics_pass;
use crate::model::Model;
use crate::spatial::{OriginInertia, Se3};

/// Number of inertial parameters per body (`Inertia::to_parameters`).
pub(crate) const PARAMETERS_PER_BODY: usize = 10;

/// Per-body arrays have `nbodies + 1` entries (index 0 = universe).
#[derive(Clone, Debug)]
pub(crate) struct DynamicsWorkspace {
    /// `parent_from_body(q)`.
    pub li: Vec<Se3>,
    /// `world_from_body(q)`.
    pub o: Vec<Se3>,
    /// Body spatial velocity `V_i = J_i v`, body frame.
    pub vel: Vec<Vector6<f64>>,
    /// Body spatial velocity, world frame (Coriolis).
    pub vel_world: Vec<Vector6<f64>>,
    /// Acceleration buffer of the kinematic pass (left untouched: the passes here give `a = None`).
    pub acc: Vec<Vector6<f64>>,
    /// Reference body velocity `W_i = J_i v_r`, body frame (regressors).
    pub vel_ref: Vec<Vector6<f64>>,
    /// Reference body acceleration `J_i a_r + J̇_i v_r − a_g`, body frame (regressors).
    pub acc_ref: Vec<Vector6<f64>>,
    /// World-frame motion subspace of joint i, columns `0..nv_i` used (Coriolis, regressors).
    pub s_world: Vec<Matrix6<f64>>,
    /// Its time derivative `Ṡ = V_i^world × S` (Coriolis).
    pub ds_world: Vec<Matrix6<f64>>,
    /// Composite world-frame spatial inertia of the subtree at i (Coriolis).
    pub inertia_subtree: Vec<OriginInertia>,
    /// Blocks of the composite `Σ B(I_k, V_k)` over the subtree at i, world frame (Coriolis):
    /// `B = [[0, b_upper], [0, b_lower]]`.
    pub b_upper: Vec<Matrix3<f64>>,
    pub b_lower: Vec<Matrix3<f64>>,
    /// Result of `coriolis_matrix`, nv × nv.
    pub coriolis: DMatrix<f64>,
    /// Result of `joint_torque_regressor`, nv × 10·nbodies.
    pub torque_regressor: DMatrix<f64>,
    /// Result of `slotine_li_regressor`, nv × 10·nbodies.
    pub slotine_li_regressor: DMatrix<f64>,
    /// The branch zeros each of the three results holds (`branch_zeros.rs`).
    pub coriolis_zeros: BranchZeros,
    pub torque_regressor_zeros: BranchZeros,
    pub slotine_li_zeros: BranchZeros,
}

impl DynamicsWorkspace {
    /// Allocates every buffer for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nbodies() + 1;
        let nv = model.nv();
        let np = PARAMETERS_PER_BODY * model.nbodies();
        let z6 = vec![Vector6::zeros(); n];
        let m6 = vec![Matrix6::zeros(); n];
        Self {
            li: vec![Se3::identity(); n],
            o: vec![Se3::identity(); n],
            vel: z6.clone(),
            vel_world: z6.clone(),
            acc: z6.clone(),
            vel_ref: z6.clone(),
            acc_ref: z6,
            s_world: m6.clone(),
            ds_world: m6,
            inertia_subtree: vec![OriginInertia::zero(); n],
            b_upper: vec![Matrix3::zeros(); n],
            b_lower: vec![Matrix3::zeros(); n],
            coriolis: DMatrix::zeros(nv, nv),
            torque_regressor: DMatrix::zeros(nv, np),
            slotine_li_regressor: DMatrix::zeros(nv, np),
            coriolis_zeros: BranchZeros::of_zeros(model),
            torque_regressor_zeros: BranchZeros::of_zeros(model),
            slotine_li_zeros: BranchZeros::of_zeros(model),
        }
    }
}

impl DynamicsWorkspace {
    /// The forward kinematic pass of every body into `li`, `o` and (with `v`) `vel` (`acc` is
    /// left untouched).
    pub fn kinematics(&mut self, model: &Model, q: &[f64], v: Option<&[f64]>) {
        let (li, o, vel, acc) = (&mut self.li, &mut self.o, &mut self.vel, &mut self.acc);
        kinematics_pass(model, model.bodies(), q, v, None, li, o, vel, acc);
    }
}

/// `S_i` of joint `i` expressed in the world frame, columns `0..nv_i` of the result (the rest
/// zero): `o_i · S_i` (motion transform), with `S = 1₆` for a free flyer.
#[inline(always)]
pub(crate) fn world_subspace(model: &Model, i: usize, world_from_body: &Se3) -> Matrix6<f64> {
    let mut s = Matrix6::zeros();
    if model.joint_nv[i] == 6 {
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            s.set_column(k, &world_from_body.act_motion(&e));
        }
    } else {
        s.set_column(0, &world_from_body.act_motion(&model.subspaces[i]));
    }
    s
}

/// Scale of column `r` of joint `i` in the generalised coordinates: the mimic multiplier of a
/// 1-DOF joint (1 for an ordinary joint), 1 for the free flyer.
#[inline(always)]
pub(crate) fn column_scale(model: &Model, i: usize) -> f64 {
    if model.joint_nv[i] == 6 {
        1.0
    } else {
        model.multipliers[i]
    }
}
