//! Analytic derivatives of the reduced task-frame forward dynamics of Tahboub & Müller
//! (Tahboub et al. 1991, eqs. (5)–(7), (19)–(24); docs/theory/reduced-jacobian.md): `∂q̈/∂q`,
//! `∂q̈/∂q̇`, `∂q̈/∂τ` and the same for the task unknowns `Z`, at a fixed torque.
//!
//! The reduced model `A Z + Cx = τ`, `Ẍ = R6 S_free ż + a_frame`, `q̈ = J⁻¹ (Ẍ − J̇q̇)` (T19–T24)
//! is, with `G = R6 S_force` (the force axes in world coordinates) and `w` the force unknowns,
//! the saddle-point system
//!
//! ```text
//! M q̈ + h − Jᵀ G w = τ                       (T3 with the wrench G w on the tool)
//! Gᵀ (J q̈ + J̇q̇ − a_frame) = 0               (no acceleration along a force axis, T19–T21)
//! ```
//!
//! (substitute `J q̈ = R6 S_free ż + a_frame − J̇q̇`: `Mx J = M`, and `Gᵀ R6 S_free = 0`).
//! Differentiating both rows along a coordinate `x` of `(q, q̇)` with `(q̈, w)` held gives the
//! explicit parts
//!
//! ```text
//! ρ = ∂(M q̈ + h − Jᵀ G w)/∂x                 (RNEA derivatives at (q, q̇, q̈) with the contact
//!                                              wrench G w fixed in the tool as external force)
//! d = ∂(J q̈ + J̇q̇)/∂x − ∂a_frame/∂x − ω_x ⊗ e,   e = J q̈ + J̇q̇ − a_frame
//! ```
//!
//! where `ω_x ⊗` rotates both 3-blocks by the angular column `ω_x` of J (for `x = q_j`:
//! `∂R_t/∂q_j = [ω_j]× R_t`, so `∂Gᵀ e = −Gᵀ (ω_j ⊗ e)`; zero for `x = q̇_j`). The derivatives
//! `(∂q̈, ∂w)` then satisfy the same saddle-point system with right-hand sides `(−ρ, −Gᵀ d)`.
//! Its second row fixes the force-axis part of `J ∂q̈` to `r = P d − d` (`P` the projection
//! onto the motion axes, [`TaskFrame::free_part`]); with `J ∂q̈ = R6 S_free ∂ż + r` the first row
//! becomes a solve with the reduced model's own matrix:
//!
//! ```text
//! A ∂Z = −ρ − Mx r,     ∂q̈ = J⁻¹ (R6 S_free ∂ż + r)
//! ```
//!
//! For a torque column `A ∂Z = e_k`, `r = 0`. The q-derivatives come from
//! [`rnea_derivatives_with_external_forces`] and [`frame_kinematics_derivatives`] at the solved
//! `q̈` (one pass each), the frame terms from [`TaskFrame::free_part_derivative`] and
//! [`TaskFrame::frame_acceleration_derivative`]; 18 columns share one LU of A and one of J
//! (6 × 6 each).
//!
//! Allocation: none after [`ReducedDerivatives::new`].

use nalgebra::{Matrix6, SMatrix, Vector3, Vector6};
use tether_rbd::{
    frame_kinematics_derivatives, rnea_derivatives_with_external_forces, FrameDerivatives,
};

use crate::reduced::{ReducedData, ReducedTaskModel};
use crate::task_frame::{rotate_blocks, AxisRole};
use crate::{ConstrainedError, TaskFrame};

/// 18 columns: 6 for q, 6 for q̇, 6 for τ.
type Columns = SMatrix<f64, 6, 18>;

/// Buffers and results of [`ReducedTaskModel::forward_dynamics_derivatives`].
#[derive(Clone)]
pub struct ReducedDerivatives {
    frame: FrameDerivatives,
    f_ext: Vec<Vector6<f64>>,
    zero_v: [f64; 6],
    qdd: [f64; 6],
    z: Vector6<f64>,
    dqdd: Columns,
    dz: Columns,
}

impl std::fmt::Debug for ReducedDerivatives {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReducedDerivatives")
            .field("qdd", &self.qdd)
            .field("z", &self.z)
            .finish_non_exhaustive()
    }
}

impl ReducedDerivatives {
    /// Zeroed buffers for `reduced`.
    pub fn new(reduced: &ReducedTaskModel) -> Self {
        let model = reduced.model();
        Self {
            frame: FrameDerivatives::new(model),
            f_ext: vec![Vector6::zeros(); model.nbodies() + 1],
            zero_v: [0.0; 6],
            qdd: [0.0; 6],
            z: Vector6::zeros(),
            dqdd: Columns::zeros(),
            dz: Columns::zeros(),
        }
    }

    /// `q̈` of the evaluation.
    pub fn qdd(&self) -> &[f64; 6] {
        &self.qdd
    }
    /// `Z` of the evaluation.
    pub fn unknowns(&self) -> &Vector6<f64> {
        &self.z
    }
    /// `∂q̈/∂q` (at fixed q̇, τ).
    pub fn qdd_dq(&self) -> Matrix6<f64> {
        self.dqdd.fixed_columns::<6>(0).into_owned()
    }
    /// `∂q̈/∂q̇` (at fixed q, τ).
    pub fn qdd_dv(&self) -> Matrix6<f64> {
        self.dqdd.fixed_columns::<6>(6).into_owned()
    }
    /// `∂q̈/∂τ`.
    pub fn qdd_dtau(&self) -> Matrix6<f64> {
        self.dqdd.fixed_columns::<6>(12).into_owned()
    }
    /// `∂Z/∂q` (task accelerations and contact wrench components).
    pub fn unknowns_dq(&self) -> Matrix6<f64> {
        self.dz.fixed_columns::<6>(0).into_owned()
    }
    /// `∂Z/∂q̇`.
    pub fn unknowns_dv(&self) -> Matrix6<f64> {
        self.dz.fixed_columns::<6>(6).into_owned()
    }
    /// `∂Z/∂τ = A⁻¹`.
    pub fn unknowns_dtau(&self) -> Matrix6<f64> {
        self.dz.fixed_columns::<6>(12).into_owned()
    }
}

impl ReducedTaskModel {
    /// Forward dynamics at `(q, v, tau)` (as [`Self::forward_dynamics`], whose terms `data` then
    /// holds) and its derivatives with respect to `q`, `v` and `tau` into `out` (module
    /// documentation).
    ///
    /// # Errors
    /// As [`Self::forward_dynamics`] (wrong lengths, [`ConstrainedError::SingularTaskMatrix`]);
    /// `Rbd` errors of the derivative passes; [`ConstrainedError::NonFinite`] for a non-finite
    /// derivative.
    pub fn forward_dynamics_derivatives(
        &self,
        data: &mut ReducedData,
        out: &mut ReducedDerivatives,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
    ) -> Result<(), ConstrainedError> {
        let z = self.forward_dynamics(data, q, v, tau, &mut out.qdd)?;
        out.z = z;
        let task = self.task_frame();
        let roles = *task.roles();
        let t = &data.terms;
        let (jac, mx, r_t, twist) = (t.jacobian, t.task_inertia, t.world_from_task, t.twist);

        // The contact wrench G w is constant in tool coordinates (R_t = R_tool R_ft), hence a
        // body-fixed external force of the tool's body: force and moment at the body origin.
        let mut w_task = z;
        for k in 0..6 {
            if roles[k] == AxisRole::Motion {
                w_task[k] = 0.0;
            }
        }
        let frame = self.model().frame(self.tool());
        let body_from_task = frame.body_from_frame.rotation * task.frame_from_task();
        let force = body_from_task * w_task.fixed_rows::<3>(0).into_owned();
        let moment = body_from_task * w_task.fixed_rows::<3>(3).into_owned()
            + frame.body_from_frame.translation.vector.cross(&force);
        out.f_ext.fill(Vector6::zeros());
        out.f_ext[frame.body.0] =
            Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);

        let velocity_terms = self.options().velocity_terms;
        let v_rnea: &[f64] = if velocity_terms { v } else { &out.zero_v };
        let (tq, tv) = rnea_derivatives_with_external_forces(
            self.model(),
            &mut data.rbd,
            q,
            v_rnea,
            &out.qdd,
            &out.f_ext,
        )?;
        let (mut rho_q, mut rho_v) = (Matrix6::zeros(), Matrix6::zeros());
        rho_q.copy_from(tq);
        if velocity_terms {
            rho_v.copy_from(tv);
        }

        frame_kinematics_derivatives(self.model(), &mut out.frame, q, v, &out.qdd, self.tool())?;
        let fd = &out.frame;
        let a_frame = data.terms.frame_acceleration;
        let e = fd.acceleration() - a_frame;
        let free = task.free_part(&r_t, &twist);

        // Right-hand sides of A ∂Z (columns of `rhs`) and the force-axis part r of J ∂q̈.
        let mut rhs = Columns::zeros();
        let mut r = Columns::zeros();
        for j in 0..12 {
            let (d_acc, d_twist, omega, rho) = if j < 6 {
                let omega = Vector3::new(jac[(3, j)], jac[(4, j)], jac[(5, j)]);
                let d_twist = column(fd.twist_dq(), j);
                let rho = rho_q.column(j).into_owned();
                (column(fd.acceleration_dq(), j), d_twist, omega, rho)
            } else {
                let c = j - 6;
                let d_twist = jac.column(c).into_owned();
                let rho = rho_v.column(c).into_owned();
                (
                    column(fd.acceleration_dv(), c),
                    d_twist,
                    Vector3::zeros(),
                    rho,
                )
            };
            let d_free = task.free_part_derivative(&r_t, &twist, &d_twist, &omega);
            let d = d_acc
                - TaskFrame::frame_acceleration_derivative(&free, &d_free)
                - rotate_blocks(&omega, &e);
            let rj = task.free_part(&r_t, &d) - d;
            rhs.set_column(j, &(-rho - mx * rj));
            r.set_column(j, &rj);
        }
        for k in 0..6 {
            rhs[(k, 12 + k)] = 1.0;
        }

        let singular = ConstrainedError::SingularTaskMatrix {
            condition_number: f64::INFINITY,
        };
        let dz = solve(&data.terms.task_matrix, &rhs).ok_or(singular.clone())?;
        let mut dxdd = r;
        for k in 0..6 {
            if roles[k] == AxisRole::Motion {
                let axis = task.world_axis(&r_t, k);
                for j in 0..18 {
                    let s = dz[(k, j)];
                    for i in 0..6 {
                        dxdd[(i, j)] += axis[i] * s;
                    }
                }
            }
        }
        let dqdd = solve(&jac, &dxdd).ok_or(singular)?;
        if !(dqdd.iter().all(|x| x.is_finite()) && dz.iter().all(|x| x.is_finite())) {
            return Err(ConstrainedError::NonFinite {
                what: "reduced forward-dynamics derivatives",
            });
        }
        out.dz = dz;
        out.dqdd = dqdd;
        Ok(())
    }
}

/// Column `j` of a 6-row matrix.
fn column(m: &nalgebra::DMatrix<f64>, j: usize) -> Vector6<f64> {
    Vector6::from_fn(|i, _| m[(i, j)])
}

/// `m⁻¹ b` by LU with partial pivoting on the stack (`None` if `m` is singular).
fn solve(m: &Matrix6<f64>, b: &Columns) -> Option<Columns> {
    m.lu().solve(b)
}

/// Writes `∂ẏ/∂y = [[0, I], [∂q̈/∂q + ∂q̈/∂τ ∂τ/∂q, ∂q̈/∂q̇ + ∂q̈/∂τ ∂τ/∂q̇]]` of `y = (q, q̇)`
/// from `d` and the input's `(∂τ/∂q, ∂τ/∂q̇)` into `jac` (12 × 12).
pub(crate) fn write_state_jacobian(
    d: &ReducedDerivatives,
    (dtau_dq, dtau_dv): &(nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>),
    mut jac: faer::MatMut<'_, f64>,
) {
    let qdd_dtau = d.qdd_dtau();
    for i in 0..6 {
        for j in 0..12 {
            let dtau = if j < 6 { dtau_dq } else { dtau_dv };
            let through_input: f64 = (0..6).map(|k| qdd_dtau[(i, k)] * dtau[(k, j % 6)]).sum();
            jac[(i, j)] = if j == i + 6 { 1.0 } else { 0.0 };
            jac[(i + 6, j)] = d.dqdd[(i, j)] + through_input;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{peg_start, puma};
    use crate::ReducedOptions;

    /// Central differences of q̈ (step h) at `(q, v)` for the torque `tau`, columns q then q̇.
    fn central_differences(
        rm: &ReducedTaskModel,
        q: &[f64; 6],
        v: &[f64; 6],
        tau: &[f64; 6],
        h: f64,
    ) -> SMatrix<f64, 6, 12> {
        let mut d = rm.data();
        let mut out = SMatrix::<f64, 6, 12>::zeros();
        for j in 0..12 {
            let (mut plus, mut minus) = ([0.0; 6], [0.0; 6]);
            for (sign, acc) in [(1.0, &mut plus), (-1.0, &mut minus)] {
                let (mut qs, mut vs) = (*q, *v);
                if j < 6 {
                    qs[j] += sign * h;
                } else {
                    vs[j - 6] += sign * h;
                }
                rm.forward_dynamics(&mut d, &qs, &vs, tau, acc).unwrap();
            }
            for i in 0..6 {
                out[(i, j)] = (plus[i] - minus[i]) / (2.0 * h);
            }
        }
        out
    }

    /// The start of the helix-machining task of Tahboub et al. 1991 (IK start guess).
    const MACHINING_Q0: [f64; 6] = [0.421575, -0.379567, -2.907120, 0.228533, 0.645504, 1.793720];

    /// Largest entry error of the analytic (q, q̇) derivatives against central differences,
    /// relative to `1 + max |∂q̈|`, at the torque that gives `z_desired` at `(q, v)`.
    fn relative_error(task: TaskFrame, velocity_terms: bool, q: [f64; 6], v: [f64; 6]) -> f64 {
        let options = ReducedOptions {
            velocity_terms,
            ..Default::default()
        };
        let rm = ReducedTaskModel::new(puma(), "tool", task, options).unwrap();
        let mut d = rm.data();
        let z = Vector6::new(0.03, 0.1, 0.2, 0.05, 0.01, 0.01);
        let tau = rm.inverse_dynamics(&mut d, &q, &v, &z).unwrap();
        let tau: [f64; 6] = tau.into();
        let mut out = ReducedDerivatives::new(&rm);
        rm.forward_dynamics_derivatives(&mut d, &mut out, &q, &v, &tau)
            .unwrap();
        assert!((out.unknowns() - z).amax() < 1e-9);
        let fd = central_differences(&rm, &q, &v, &tau, 1e-6);
        let analytic = out.dqdd.fixed_columns::<12>(0).into_owned();
        (analytic - fd).amax() / (1.0 + analytic.amax())
    }

    /// Analytic against central differences (h = 1e-6): entry errors ≤ 1e-7 of `1 + max |∂q̈|`
    /// (the differences themselves carry ~ ε |q̈| / h ≈ 1e-9 relative rounding error).
    const TOLERANCE: f64 = 1e-7;

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
        #[test]
        fn peg_derivatives_match_central_differences(
            dq in proptest::array::uniform6(-0.2f64..0.2),
            v in proptest::array::uniform6(-0.5f64..0.5),
            velocity_terms in proptest::bool::ANY,
        ) {
            let (q0, _) = peg_start(&puma());
            let q = std::array::from_fn(|i| q0[i] + dq[i]);
            let err = relative_error(TaskFrame::peg_in_hole(), velocity_terms, q, v);
            proptest::prop_assert!(err < TOLERANCE, "relative error {:e}", err);
        }

        #[test]
        fn machining_derivatives_match_central_differences(
            dq in proptest::array::uniform6(-0.2f64..0.2),
            v in proptest::array::uniform6(-0.5f64..0.5),
            velocity_terms in proptest::bool::ANY,
        ) {
            let q = std::array::from_fn(|i| MACHINING_Q0[i] + dq[i]);
            let err = relative_error(TaskFrame::helix_machining(0.5), velocity_terms, q, v);
            proptest::prop_assert!(err < TOLERANCE, "relative error {:e}", err);
        }
    }

    #[test]
    fn torque_columns_are_the_forward_map() {
        let rm = ReducedTaskModel::new(
            puma(),
            "tool",
            TaskFrame::helix_machining(0.5),
            ReducedOptions::default(),
        )
        .unwrap();
        let mut d = rm.data();
        let q = MACHINING_Q0;
        let v = [0.1, -0.2, 0.3, 0.1, 0.2, -0.1];
        let tau = [1.0, 20.0, 5.0, 0.1, 0.2, 0.05];
        let mut out = ReducedDerivatives::new(&rm);
        rm.forward_dynamics_derivatives(&mut d, &mut out, &q, &v, &tau)
            .unwrap();
        // q̈ and Z are affine in τ.
        let mut tau2 = tau;
        tau2[1] += 1.0;
        let mut qdd2 = [0.0; 6];
        let z2 = rm
            .forward_dynamics(&mut d, &q, &v, &tau2, &mut qdd2)
            .unwrap();
        let dq = Vector6::from(qdd2) - Vector6::from(*out.qdd());
        assert!((dq - out.qdd_dtau().column(1)).amax() < 1e-9);
        assert!((z2 - out.unknowns() - out.unknowns_dtau().column(1)).amax() < 1e-9);
        let a_inv = d.terms().task_matrix.try_inverse().unwrap();
        assert!((out.unknowns_dtau() - a_inv).amax() < 1e-9 * a_inv.amax());
    }
}
