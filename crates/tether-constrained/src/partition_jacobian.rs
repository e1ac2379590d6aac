//! The analytic Jacobian of [`PartitionOde`] (McClamroch & Wang, IEEE TAC 33(5), 1988, as
//! restated by Hassan, Wali & Abdalla, eqs. (2.8)–(2.28); docs/theory/mcclamroch-wang1988.md,
//! "Analytic Jacobian").
//!
//! The ODE is `ẏ = (ż₂, z̈₂)` in `y = (z₂, ż₂)`, so its Jacobian is
//!
//! ```text
//! ∂ẏ/∂y = [ 0          I         ]
//!         [ ∂z̈₂/∂z₂   ∂z̈₂/∂ż₂  ]
//! ```
//!
//! **z̈₂ as the free part of the joint accelerations.** On the manifold the motion equation
//! (H2.26) with the force equation (H2.25) is the joint equation (H2.1) multiplied by the
//! invertible `T_zᵀ` (H2.19–H2.24), and `θ̈ = T z̈₂ + Ṫ ż₂` (H2.18) with `E₂ T = I`,
//! `E₂ Ṫ = 0` (the θ² rows of T are the identity, H2.10). So `z̈₂ = E₂ a(θ, θ̇)`, where
//! `a` are the index-1 constrained accelerations, the solution of
//!
//! ```text
//! M(θ) a − Gᵀ(θ) λ = τ(t, θ, θ̇) − h(θ, θ̇),      G(θ) a = γ(θ, θ̇)
//! ```
//!
//! (γ = −Ġ θ̇, so `G θ̈ = γ` is the twice-differentiated H2.3), evaluated at the reconstructed
//! state `θ = θ(z₂) = (Ω(z₂), z₂)` (H2.7–H2.9) and `θ̇ = T(z₂) ż₂` (H2.17). The chain rule gives
//!
//! ```text
//! ∂z̈₂/∂ż₂ = E₂ (∂a/∂θ̇) T
//! ∂z̈₂/∂z₂ = E₂ [ (∂a/∂θ) T + (∂a/∂θ̇) ∂θ̇/∂z₂ ],      ∂θ/∂z₂ = T  (H2.10)
//! ```
//!
//! **∂θ̇/∂z₂ is Ṫ.** Column j of `∂θ̇/∂z₂` is `Σᵢ ∂T_i/∂z₂ⱼ ż₂ᵢ`; since `T = ∂θ/∂z₂`,
//! `∂T_i/∂z₂ⱼ = ∂²θ/∂z₂ᵢ∂z₂ⱼ = ∂T_j/∂z₂ᵢ`, so the column is `Σᵢ ∂T_j/∂z₂ᵢ ż₂ᵢ = Ṫ_j`:
//! `∂θ̇/∂z₂ = Ṫ`. Differentiating `G T = 0` (H2.27–H2.28) gives the θ¹ rows
//! `−G₁⁻¹ Ġ T` (the θ² rows are zero), which is the same as differentiating `G θ̇ = 0` along the
//! manifold, `−G₁⁻¹ (∂(G θ̇)/∂θ) T`, because `∂(G w)/∂θ · u = ∂(G u)/∂θ · w` for the symmetric
//! second derivatives of Φ. [`McClamrochPartition::tangent_rate`] forms it by the polarisation
//! of γ (exact for the scleronomic quadratic form, no step size).
//!
//! **∂a/∂(θ, θ̇).** The accelerations and their derivatives are those of the descriptor model
//! under the same torque input: [`tether_dae::mechanical::Index1Ode`] over a
//! [`crate::DescriptorSystem`] with `velocity_terms` as in the partition's options has the
//! analytic Jacobian `∂(θ̇, a)/∂(θ, θ̇)` (the differentiated saddle-point system; ∂f/∂θ and
//! ∂f/∂θ̇ include [`TorqueInput::torque_jacobians`]). Its rows `n..2n` are `[∂a/∂θ, ∂a/∂θ̇]`.
//! Joint order is the same in the partition, the descriptor and the torque input (θ is never
//! permuted: T is stored in joint order and `E₂` picks the rows of the free joints), so no
//! permutation enters.
//!
//! Availability: only when the torque input and every constraint of the stack provide their
//! derivatives ([`TorqueInput::has_derivatives`], [`crate::ConstraintStack::has_derivatives`]);
//! otherwise [`OdeSystem::has_jacobian`] is false and implicit integrators difference
//! [`OdeSystem::rhs`].
//!
//! Cost of one Jacobian: the right-hand side's evaluation (so that its errors come first), the
//! 2k stack evaluations of Ṫ, and the descriptor's index-1 Jacobian (one saddle-point
//! factorisation and 2n solves, the derivative hooks once each). Allocation: none after
//! construction (every buffer is made in [`PartitionOde::new`]), beyond what the torque input
//! does.
//!
//! # Errors
//! Every error is a [`ConstrainedError`] inside the [`EvalError`]
//! ([`EvalError::downcast_ref`]): every error of [`OdeSystem::rhs`] at `(t, y)`, the same one;
//! [`ConstrainedError::DimensionMismatch`] for a Jacobian that is not 2k × 2k;
//! [`ConstrainedError::DerivativesNotProvided`] when [`OdeSystem::has_jacobian`] is false; the
//! error of a failing derivative hook of the torque input or the stack as that hook returns
//! it; [`ConstrainedError::Dae`] with the [`DaeError`] of the descriptor's Jacobian otherwise
//! (a mass matrix that is not positive definite, a non-finite hook output such as a NaN in
//! [`TorqueInput::torque_jacobians`]); [`ConstrainedError::NonFinite`] if an entry of the
//! result is not finite. No entry of `jac` is meaningful after an error.

use faer::{Mat, MatMut};
use tether_dae::mechanical::Index1Ode;
use tether_dae::{DaeError, EvalError, EvalResult, OdeSystem};

use crate::stack::check_len;
use crate::{
    ConstrainedError, DescriptorModel, DescriptorOptions, DescriptorSystem, McClamrochPartition,
    PartitionOde, TorqueInput,
};

/// The torque input of a [`PartitionOde`]: inside the descriptor model whose index-1 Jacobian
/// gives `∂a/∂(θ, θ̇)`, or bare where that model cannot be built.
pub(crate) enum PartitionInput<U> {
    /// The input driving the descriptor model of the partition's robot and stack.
    Descriptor(Box<JointJacobian<U>>),
    /// The input alone (no analytic Jacobian).
    Bare(U),
}

/// The index-1 ODE of the descriptor model and the buffers of its Jacobian.
pub(crate) struct JointJacobian<U> {
    index1: Index1Ode<DescriptorSystem<U>>,
    /// `(θ, θ̇)` (2n).
    joint_state: Vec<f64>,
    /// `∂(θ̇, a)/∂(θ, θ̇)` (2n × 2n).
    joint_jacobian: Mat<f64>,
}

impl<U: TorqueInput> PartitionInput<U> {
    /// `input` inside the descriptor model of `partition`'s robot and stack (the torque
    /// input's derivatives then reach the Jacobian).
    pub(crate) fn new(partition: &McClamrochPartition, input: U) -> Self {
        let options = DescriptorOptions {
            velocity_terms: partition.options().velocity_terms,
            ..DescriptorOptions::default()
        };
        // The partition has checked everything the descriptor model checks (nq = nv, the
        // stack's model); the bare variant keeps this constructor total.
        match DescriptorModel::new(
            std::sync::Arc::clone(partition.model()),
            std::sync::Arc::clone(partition.stack()),
            options,
        ) {
            Ok(descriptor) => {
                let n = partition.model().nv();
                Self::Descriptor(Box::new(JointJacobian {
                    index1: Index1Ode::new(descriptor.system(input)),
                    joint_state: vec![0.0; 2 * n],
                    joint_jacobian: Mat::zeros(2 * n, 2 * n),
                }))
            }
            Err(_) => Self::Bare(input),
        }
    }

    /// The torque input.
    pub(crate) fn input_mut(&mut self) -> &mut U {
        match self {
            Self::Descriptor(j) => j.index1.system_mut().input_mut(),
            Self::Bare(u) => u,
        }
    }

    /// Whether the analytic Jacobian is available.
    pub(crate) fn has_jacobian(&self) -> bool {
        match self {
            Self::Descriptor(j) => j.index1.has_jacobian(),
            Self::Bare(_) => false,
        }
    }
}

impl<U: TorqueInput> PartitionOde<U> {
    /// Writes `∂ẏ/∂y` at `(t, y)` into `jac` (2k × 2k; module documentation).
    pub(crate) fn partition_jacobian(
        &mut self,
        t: f64,
        y: &[f64],
        mut jac: MatMut<'_, f64>,
    ) -> EvalResult {
        let k = self.free_dim();
        let shape = check_len("partition ODE Jacobian rows", 2 * k, jac.nrows())
            .and_then(|()| check_len("partition ODE Jacobian columns", 2 * k, jac.ncols()));
        shape.map_err(EvalError::from_source)?;
        self.solve_at(t, y).map_err(EvalError::from_source)?;
        let joint = match &mut self.input {
            PartitionInput::Descriptor(j) if j.index1.has_jacobian() => j,
            _ => {
                return Err(EvalError::from_source(
                    ConstrainedError::DerivativesNotProvided {
                        what: "the torque input or a constraint of the partition's stack"
                            .to_string(),
                    },
                ))
            }
        };
        self.partition
            .tangent_rate_of_evaluation(&mut self.data)
            .map_err(EvalError::from_source)?;
        let n = self.q.len();
        joint.joint_state[..n].copy_from_slice(self.q.as_slice());
        joint.joint_state[n..].copy_from_slice(self.v.as_slice());
        joint
            .index1
            .jacobian(t, &joint.joint_state, joint.joint_jacobian.as_mut())
            .map_err(|e| constrained_cause(e, t))?;
        let (a_q, a_v) = joint.joint_jacobian.as_ref().subrows(n, n).split_at_col(n);
        let (tangent, tangent_rate) = self.data.tangent_and_rate();
        for (r, &f) in self.partition.free_coordinates().iter().enumerate() {
            for j in 0..k {
                let (mut dz, mut dw) = (0.0, 0.0);
                for l in 0..n {
                    dz += a_q[(f, l)] * tangent[(l, j)] + a_v[(f, l)] * tangent_rate[(l, j)];
                    dw += a_v[(f, l)] * tangent[(l, j)];
                }
                jac[(r, j)] = 0.0;
                jac[(r, k + j)] = if r == j { 1.0 } else { 0.0 };
                jac[(k + r, j)] = dz;
                jac[(k + r, k + j)] = dw;
            }
        }
        // T, Ṫ and the descriptor's Jacobian are checked finite where they are made; this
        // catches an overflow of the products.
        for j in 0..2 * k {
            for i in k..2 * k {
                if !jac[(i, j)].is_finite() {
                    return Err(EvalError::from_source(ConstrainedError::NonFinite {
                        what: "partition ODE Jacobian",
                    }));
                }
            }
        }
        Ok(())
    }
}

/// The error of the descriptor's index-1 Jacobian with a [`ConstrainedError`] as its cause: the
/// torque input's or the stack's own error where a derivative hook failed (as
/// [`OdeSystem::rhs`] reports the errors of the same calls), otherwise the [`DaeError`] (a
/// saddle-point solve that failed, a non-finite hook output) inside [`ConstrainedError::Dae`].
fn constrained_cause(e: EvalError, t: f64) -> EvalError {
    if let Some(c) = e.downcast_ref::<ConstrainedError>() {
        return EvalError::from_source(c.clone());
    }
    let dae = match e.cause().downcast_ref::<DaeError>() {
        Some(d) => d.clone(),
        None => DaeError::Callback {
            callback: "jacobian (index-1 descriptor model)",
            t,
            source: e,
        },
    };
    EvalError::from_source(ConstrainedError::from(dae))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::{peg_stack, puma};
    use crate::{CoordinateChoice, PartitionOptions};
    use nalgebra::DMatrix;
    use tether_dae::problems::WithoutJacobian;
    use tether_dae::{Bdf, BdfOptions, OdeIntegrator, SolverStats};

    /// `τ = τ₀ + t τ₁ − K (θ − θ₀) − D θ̇ + c θ₁ θ̇₂` (joint order) with its derivatives: a
    /// time- and state-dependent input whose Jacobians are not diagonal.
    #[derive(Debug, Clone)]
    struct JointPd {
        q0: [f64; 6],
        stiffness: f64,
        damping: f64,
    }

    const TAU0: [f64; 6] = [0.5, 30.0, 8.0, 0.05, 0.1, 0.02];
    const COUPLING: f64 = 0.7;

    impl TorqueInput for JointPd {
        fn torque(
            &mut self,
            t: f64,
            q: &[f64],
            v: &[f64],
            tau: &mut [f64],
        ) -> Result<(), ConstrainedError> {
            for i in 0..6 {
                tau[i] = TAU0[i] * (1.0 + 0.1 * t)
                    - self.stiffness * (q[i] - self.q0[i])
                    - self.damping * v[i];
            }
            tau[0] += COUPLING * q[1] * v[2];
            Ok(())
        }
        fn has_derivatives(&self) -> bool {
            true
        }
        fn torque_jacobians(
            &mut self,
            _t: f64,
            q: &[f64],
            v: &[f64],
            dtau_dq: &mut DMatrix<f64>,
            dtau_dv: &mut DMatrix<f64>,
        ) -> Result<(), ConstrainedError> {
            for i in 0..6 {
                dtau_dq[(i, i)] = -self.stiffness;
                dtau_dv[(i, i)] = -self.damping;
            }
            dtau_dq[(0, 1)] += COUPLING * v[2];
            dtau_dv[(0, 2)] += COUPLING * q[1];
            Ok(())
        }
    }

    fn peg_ode(velocity_terms: bool) -> (PartitionOde<JointPd>, [f64; 6]) {
        let model = puma();
        let (q0, stack) = peg_stack(&model);
        let options = PartitionOptions {
            velocity_terms,
            ..PartitionOptions::default()
        };
        let p = McClamrochPartition::new(model, stack, &q0, CoordinateChoice::Automatic, options)
            .unwrap();
        let input = JointPd {
            q0,
            stiffness: 40.0,
            damping: 6.0,
        };
        (PartitionOde::new(p, input), q0)
    }

    /// Central differences of the right-hand side (step h).
    fn differences<S: OdeSystem>(ode: &mut S, t: f64, y: &[f64], h: f64) -> DMatrix<f64> {
        let n = y.len();
        let mut out = DMatrix::zeros(n, n);
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..n {
            let (mut yp, mut ym) = (y.to_vec(), y.to_vec());
            yp[j] += h;
            ym[j] -= h;
            ode.rhs(t, &yp, &mut fp).unwrap();
            ode.rhs(t, &ym, &mut fm).unwrap();
            for i in 0..n {
                out[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
        out
    }

    fn analytic<U: TorqueInput>(ode: &mut PartitionOde<U>, t: f64, y: &[f64]) -> DMatrix<f64> {
        let n = y.len();
        let mut jac = Mat::<f64>::zeros(n, n);
        ode.jacobian(t, y, jac.as_mut()).unwrap();
        DMatrix::from_fn(n, n, |i, j| jac[(i, j)])
    }

    /// The worst row of the comparison: the largest `|a − fd|` of a row over its tolerance
    /// `1e-6 (1 + the largest |fd| of that row)` (at most 1 passes). Row-wise because the
    /// wrist joint's tiny inertia makes one row's entries ~1e6 and the others' ~1e2.
    fn worst_ratio(a: &DMatrix<f64>, fd: &DMatrix<f64>) -> f64 {
        (0..a.nrows())
            .map(|i| (a.row(i) - fd.row(i)).amax() / (1e-6 * (1.0 + fd.row(i).amax())))
            .fold(0.0, f64::max)
    }

    /// A state near the peg start: z₂ = z₂₀ + dz, ż₂ = w.
    fn peg_y(ode: &PartitionOde<JointPd>, q0: &[f64; 6], dz: [f64; 2], w: [f64; 2]) -> Vec<f64> {
        let mut y = ode.state_from_joints(q0, &[0.0; 6]).unwrap();
        for (y, dz) in y.iter_mut().zip(dz) {
            *y += dz;
        }
        y[2..].copy_from_slice(&w);
        y
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig {
            cases: 24,
            rng_seed: proptest::test_runner::RngSeed::Fixed(1988),
            ..proptest::prelude::ProptestConfig::default()
        })]
        /// Each entry of the analytic Jacobian to 1e-6 of 1 + the largest entry of its row of
        /// the central differences (step 1e-6; their round-off is ~1e-8 of a row's largest
        /// entry here).
        #[test]
        fn peg_jacobian_matches_central_differences(
            dz in proptest::array::uniform2(-0.1f64..0.1),
            w in proptest::array::uniform2(-1.5f64..1.5),
            t in 0.0f64..2.0,
            velocity_terms in proptest::bool::ANY,
        ) {
            let (mut ode, q0) = peg_ode(velocity_terms);
            proptest::prop_assert!(ode.has_jacobian());
            let y = peg_y(&ode, &q0, dz, w);
            let a = analytic(&mut ode, t, &y);
            let fd = differences(&mut ode, t, &y, 1e-6);
            let ratio = worst_ratio(&a, &fd);
            proptest::prop_assert!(ratio <= 1.0, "error/tolerance {:e}\n{}\n{}", ratio, a, fd);
        }
    }

    /// The comparison catches a formula without the `(∂a/∂θ̇) ∂θ̇/∂z₂` term (the motion of θ̇
    /// with z₂ at fixed ż₂).
    #[test]
    fn the_comparison_rejects_a_jacobian_without_the_tangent_rate_term() {
        let (mut ode, q0) = peg_ode(true);
        let y = peg_y(&ode, &q0, [0.03, -0.04], [0.8, -0.6]);
        let a = analytic(&mut ode, 0.3, &y);
        let fd = differences(&mut ode, 0.3, &y, 1e-6);
        let ratio = worst_ratio(&a, &fd);
        assert!(ratio <= 1.0, "{ratio:e}");
        // The dropped term: E₂ (∂a/∂θ̇) Ṫ, from the descriptor's Jacobian and the partition.
        let PartitionInput::Descriptor(joint) = &ode.input else {
            panic!("the peg ODE has the descriptor input");
        };
        let (_, rate) = ode.data.tangent_and_rate();
        let mut wrong = a.clone();
        for (r, &f) in ode.partition.free_coordinates().iter().enumerate() {
            for j in 0..2 {
                let term: f64 = (0..6)
                    .map(|l| joint.joint_jacobian[(6 + f, 6 + l)] * rate[(l, j)])
                    .sum();
                wrong[(2 + r, j)] -= term;
            }
        }
        let wrong_ratio = worst_ratio(&wrong, &fd);
        println!("error/tolerance: analytic {ratio:.2e}, without the Ṫ term {wrong_ratio:.2e}");
        assert!(wrong_ratio > 100.0, "{wrong_ratio:e}");
    }

    /// BDF on the peg partition for 2 s, with and without the analytic Jacobian: statistics and
    /// the largest state error against a run at rtol 1e-11.
    fn peg_bdf(analytic: bool, rtol: f64) -> (SolverStats, Vec<f64>) {
        let (ode, q0) = peg_ode(true);
        let y0 = peg_y(&ode, &q0, [0.0, 0.0], [0.5, -0.5]);
        let t_out: Vec<f64> = (1..=200).map(|k| k as f64 * 0.01).collect();
        let options = BdfOptions {
            rtol,
            atol: 1e-3 * rtol,
            ..Default::default()
        };
        let mut solver = Bdf::new(options).unwrap();
        let sol = if analytic {
            solver.solve(&mut { ode }, 0.0, &y0, &t_out)
        } else {
            solver.solve(&mut WithoutJacobian(ode), 0.0, &y0, &t_out)
        }
        .unwrap();
        let states = (0..sol.t.len())
            .flat_map(|k| sol.state(k).to_vec())
            .collect();
        (sol.stats, states)
    }

    /// At rtol 1e-6 both runs stay within 1e-5 of the reference (the 200 outputs, every
    /// state), the two trajectories agree to 1e-6 (the solver tolerance times the size of the
    /// states, ~1), and the analytic Jacobian saves the difference columns.
    #[test]
    fn analytic_jacobian_replaces_the_difference_columns_of_the_bdf() {
        let (_, reference) = peg_bdf(true, 1e-11);
        let mut errors = [0.0; 2];
        let mut stats = Vec::new();
        let mut runs = Vec::new();
        for (k, analytic) in [false, true].into_iter().enumerate() {
            let (s, states) = peg_bdf(analytic, 1e-6);
            errors[k] = states
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            println!(
                "{}: steps {}, f_evals {}, fd_evals {}, jac_evals {} (analytic {}), \
                 max error {:.3e}",
                if analytic { "analytic" } else { "differences" },
                s.steps,
                s.f_evals,
                s.fd_evals,
                s.jac_evals,
                s.analytic_jacobian_evals,
                errors[k]
            );
            stats.push(s);
            runs.push(states);
        }
        let between = runs[0]
            .iter()
            .zip(&runs[1])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("analytic against differences: max difference {between:.3e}");
        let (fd, an) = (&stats[0], &stats[1]);
        assert_eq!(runs[0].len(), reference.len());
        assert!(fd.fd_evals > 0);
        assert_eq!(an.fd_evals, 0);
        assert_eq!(an.analytic_jacobian_evals, an.jac_evals);
        assert!(
            an.f_evals < fd.f_evals,
            "{} against {}",
            an.f_evals,
            fd.f_evals
        );
        assert!(errors.iter().all(|&e| e <= 1e-5), "{errors:?}");
        assert!(between <= 1e-6, "{between:e}");
    }
}
