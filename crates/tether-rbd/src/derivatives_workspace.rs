//! Buffers of the dynamics derivatives ([`crate::rnea_derivatives`], [`crate::aba_derivatives`]),
//! held inside [`crate::Data`] and allocated once by `Data::new`. Everything is in WORLD
//! coordinates (spatial vectors at the world origin, linear first), so that the derivative of a
//! quantity along a joint's motion is a spatial cross product.
//!
//! The motion subspace and the derivative vectors are stored per joint column: body `i` owns
//! columns `col_start[i] .. col_start[i] + nv_i` (6 for a free flyer, else 1). Without mimic joints
//! column `c` is velocity coordinate `c`; a mimic joint has a column of its own (its subspace
//! carries the multiplier) that maps onto the velocity index of the joint it mimics.

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3, Vector6};

use crate::branch_zeros::BranchZeros;
use crate::model::Model;
use crate::spatial::{OriginInertia, Se3};

/// Per-body arrays have `nbodies + 1` entries (index 0 = universe); per-column arrays have one
/// entry per joint column.
#[derive(Clone, Debug)]
pub(crate) struct DerivativesWorkspace {
    /// `world_from_body`.
    pub o: Vec<Se3>,
    /// Body velocity `⁰v_i` and acceleration `⁰a_i − a_g` (world).
    pub ov: Vec<Vector6<f64>>,
    pub oa: Vec<Vector6<f64>>,
    /// Body inertia in the world, then (after the backward pass) the composite inertia of the
    /// subtree rooted at the body.
    pub ycrb: Vec<OriginInertia>,
    /// Body momentum `I_i v_i` (world).
    pub h: Vec<Vector6<f64>>,
    /// Body force `⁰f_i`, then the subtree sum `⁰F_i`.
    pub of: Vec<Vector6<f64>>,
    /// The two non-zero blocks of `∂f/∂v` of the body (then of the subtree, summed), see
    /// `rnea_derivatives.rs`: linear momentum `p_l` (upper right block `−2 [p_l]×`) and the lower
    /// right block.
    pub momentum: Vec<Vector3<f64>>,
    pub dfdv_block: Vec<Matrix3<f64>>,
    /// First joint column of each body.
    pub col_start: Vec<usize>,
    /// Per column: world motion subspace `⁰S`, and the derivative vectors `∂v/∂q`, `∂a/∂q`,
    /// `∂a/∂q̇` of the joint (see `rnea_derivatives.rs`).
    pub s: Vec<Vector6<f64>>,
    pub dv_dq: Vec<Vector6<f64>>,
    pub da_dq: Vec<Vector6<f64>>,
    pub da_dv: Vec<Vector6<f64>>,
    /// World-frame ABA of `aba_derivatives` (see `aba_derivatives.rs`): articulated inertias,
    /// bias forces, velocity-product accelerations `c_i` per body; `D⁻¹` per 1-DOF body and that
    /// of the free flyer; `U = I^A S` and `u = τ − Sᵀ p^A` per column; and one 6-vector per body
    /// and column (`F_i`, then `P_i`, of the recursion for `M⁻¹`), index `body · ncols + column`.
    pub ia: Vec<Matrix6<f64>>,
    pub pa: Vec<Vector6<f64>>,
    pub bias: Vec<Vector6<f64>>,
    pub d_inv: Vec<f64>,
    pub free_flyer_d_inv: Matrix6<f64>,
    pub u_vec: Vec<Vector6<f64>>,
    pub u_scalar: Vec<f64>,
    pub minv_columns: Vec<Vector6<f64>>,
    /// Results, nv × nv: `∂τ/∂q`, `∂τ/∂q̇`, `∂q̈/∂q`, `∂q̈/∂q̇`, `M⁻¹`.
    pub dtau_dq: DMatrix<f64>,
    pub dtau_dv: DMatrix<f64>,
    /// The branch zeros `dtau_dq` and `dtau_dv` hold (`branch_zeros.rs`).
    pub dtau_dq_zeros: BranchZeros,
    pub dtau_dv_zeros: BranchZeros,
    pub ddq_dq: DMatrix<f64>,
    pub ddq_dv: DMatrix<f64>,
    pub minv: DMatrix<f64>,
}

impl DerivativesWorkspace {
    /// The universe at the start of a forward pass: at the world origin, at rest, and
    /// accelerating at `−gravity`, so that every body's acceleration includes gravity.
    pub fn start_forward_pass(&mut self, gravity: &Vector3<f64>) {
        self.o[0] = Se3::identity();
        self.ov[0] = Vector6::zeros();
        self.oa[0] = Vector6::new(-gravity.x, -gravity.y, -gravity.z, 0.0, 0.0, 0.0);
    }

    /// Allocates every buffer for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nbodies() + 1;
        let nv = model.nv();
        let ncols: usize = model.joint_nv.iter().sum();
        let z6 = vec![Vector6::zeros(); n];
        let c6 = vec![Vector6::zeros(); ncols];
        let zm = DMatrix::zeros(nv, nv);
        Self {
            o: vec![Se3::identity(); n],
            ov: z6.clone(),
            oa: z6.clone(),
            ycrb: vec![OriginInertia::zero(); n],
            h: z6.clone(),
            of: z6.clone(),
            momentum: vec![Vector3::zeros(); n],
            dfdv_block: vec![Matrix3::zeros(); n],
            col_start: vec![0; n],
            ia: vec![Matrix6::zeros(); n],
            pa: z6.clone(),
            bias: z6,
            d_inv: vec![0.0; n],
            free_flyer_d_inv: Matrix6::zeros(),
            u_vec: c6.clone(),
            u_scalar: vec![0.0; ncols],
            minv_columns: vec![Vector6::zeros(); n * ncols],
            s: c6.clone(),
            dv_dq: c6.clone(),
            da_dq: c6.clone(),
            da_dv: c6,
            dtau_dq: zm.clone(),
            dtau_dv: zm.clone(),
            dtau_dq_zeros: BranchZeros::of_zeros(model),
            dtau_dv_zeros: BranchZeros::of_zeros(model),
            ddq_dq: zm.clone(),
            ddq_dv: zm.clone(),
            minv: zm,
        }
    }
}
