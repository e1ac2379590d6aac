//! Stabilised index-2 formulation of Gear, Gupta & Leimkuhler (1985, J. Comput. Appl. Math.
//! 12–13,; Hairer & Wanner, Solving ODEs II, §VII.1): `y = (q, v, λ, μ)`
//! as an [`ImplicitDae`]
//!
//! ```text
//! F₁ = q' − v − Gᵀμ        (n)
//! F₂ = M(q) v' − f − Gᵀλ    (n)
//! F₃ = Φ(t, q)             (m)
//! F₄ = G(q) v + Φ_t         (m)
//! ```
//!
//! Both the position and the velocity constraint are imposed; the extra multiplier `μ` keeps
//! the system square and vanishes on exact solutions (`Φ = 0` for all t ⇒ `G Gᵀ μ = 0`).
//! The index is 2: `q, v` are differential, `λ, μ` algebraic (to be excluded from the error
//! test, IDA's `suppressAlg`). BDF then keeps `Φ` and `G v + Φ_t` at the level of the Newton
//! tolerance, with no drift.
//!
//! # Iteration matrix
//! With the derivative hooks of [`MechanicalSystem`] ([`MechanicalSystem::has_derivatives`])
//! the DAE provides [`ImplicitDae::jacobian_parts`], so that [`crate::BdfDae`] stores them and
//! re-forms `∂F/∂y + c_j ∂F/∂y'` for a new `c_j` ([`crate::JacobianReuse::Stored`]):
//!
//! ```text
//!            q                                  v        λ     μ          q'  v'
//! ∂F₁:  [ −∂(Gᵀμ)/∂q                           −I       0    −Gᵀ ]      [ I   0 ]
//! ∂F₂:  [ ∂(M v')/∂q − ∂f/∂q − ∂(Gᵀλ)/∂q       −∂f/∂v   −Gᵀ   0  ]      [ 0   M ]
//! ∂F₃:  [ G                                     0        0     0  ]      [ 0   0 ]
//! ∂F₄:  [ ∂(G v)/∂q + ∂Φ_t/∂q                  G        0     0  ]      [ 0   0 ]
//! ```
//!
//! Without the hooks the iteration matrix is left to finite differences (IDA's rule for its
//! reuse). [`GglDae::with_derivative_check`] compares the hooks with central differences at the
//! first evaluation ([`super::DerivativeCheck`]).
//!
//! Shapes: `y, y'` of length `2n + 2m`. No allocation per residual or matrix.
//!
//! # Errors
//! [`ImplicitDae::residual`] passes callback failures on as [`crate::EvalError`];
//! [`ImplicitDae::jacobian_parts`] reports the [`DaeError`] of a hook as the cause of its
//! [`crate::EvalError`] (a [`DaeError::DerivativeMismatch`] or [`DaeError::NonFinite`] reaches
//! the caller of [`crate::BdfDae`] as itself); [`GglDae::consistent_derivative`] returns
//! [`DaeError`].

use faer::MatMut;

use super::consistent::formulation_start;
use super::derivative_check::DerivativeCheck;
use super::derivatives::{Derivatives, Product};
use super::index3::{dynamics_and_position_rows, ResidualBuffers};
use super::workspace::MechanicalWorkspace;
use crate::{DaeError, EvalError, EvalResult, ImplicitDae, MechanicalSystem, VariableKind};

/// The GGL formulation of a mechanical system; owns the system.
#[derive(Debug)]
pub struct GglDae<S> {
    system: S,
    buffers: ResidualBuffers,
    derivatives: Derivatives,
}

impl<S: MechanicalSystem> GglDae<S> {
    /// The GGL DAE of `system`.
    pub fn new(system: S) -> Self {
        let buffers = ResidualBuffers::new(system.n(), system.m());
        let derivatives = Derivatives::for_system(&system);
        Self {
            system,
            buffers,
            derivatives,
        }
    }

    derivative_check_and_system!("the first evaluation of [`ImplicitDae::jacobian_parts`]");

    /// The index of every component for [`crate::BdfOptions::variable_index`] (scaled error
    /// control): 1 for `q, v`, 2 for `λ, μ` (length `2n + 2m`). With it the multipliers'
    /// Newton weights are multiplied by `h`, so that their roundoff `O(ε/h)` does not stall
    /// the Newton convergence test at small steps (measured on the double pendulum at
    /// `atol = 1e-8`: `|δμ| ≈ 3e-17/h`, which without scaling fails at `t = 0` with rate 1.0).
    pub fn variable_index(&self) -> Vec<u8> {
        let (n, m) = (self.system.n(), self.system.m());
        let mut index = vec![1; 2 * n + 2 * m];
        index[2 * n..].fill(2);
        index
    }

    consistent_derivative_from_index1!("`y = (q, v, λ, 0)`, `y' = (v, v̇, 0, 0)`");
}

impl<S: MechanicalSystem> ImplicitDae for GglDae<S> {
    fn dim(&self) -> usize {
        2 * (self.system.n() + self.system.m())
    }

    fn residual(&mut self, t: f64, y: &[f64], yp: &[f64], res: &mut [f64]) -> EvalResult {
        let (n, m) = (self.system.n(), self.system.m());
        let (q, v) = (&y[..n], &y[n..2 * n]);
        let (lambda, mu) = (&y[2 * n..2 * n + m], &y[2 * n + m..]);
        let (qp, vp) = (&yp[..n], &yp[n..2 * n]);
        let (r1, rest) = res.split_at_mut(n);
        let (r2, rest) = rest.split_at_mut(n);
        let (r3, r4) = rest.split_at_mut(m);
        self.buffers
            .dynamics_residual(&mut self.system, t, q, v, vp, lambda, r2)?;
        for i in 0..n {
            r1[i] = v[i] - qp[i];
        }
        // r1 = v − q' + Gᵀμ, then negate: F₁ = q' − v − Gᵀμ.
        self.buffers.add_gt(mu, r1);
        for r in r1.iter_mut() {
            *r = -*r;
        }
        self.system.constraint(t, q, r3)?;
        self.system
            .constraint_time_derivative(t, q, &mut self.buffers.phi_t)?;
        for k in 0..m {
            r4[k] =
                self.buffers.phi_t[k] + (0..n).map(|j| self.buffers.g[(k, j)] * v[j]).sum::<f64>();
        }
        Ok(())
    }

    fn has_jacobian_parts(&self) -> bool {
        self.derivatives.enabled
    }

    fn jacobian_parts(
        &mut self,
        t: f64,
        y: &[f64],
        yp: &[f64],
        mut dfdy: MatMut<'_, f64>,
        mut dfdyp: MatMut<'_, f64>,
    ) -> EvalResult {
        let (n, m) = (self.system.n(), self.system.m());
        let (q, v) = (&y[..n], &y[n..2 * n]);
        let (lambda, mu) = (&y[2 * n..2 * n + m], &y[2 * n + m..]);
        let vp = &yp[n..2 * n];
        let d = &mut self.derivatives;
        let system = &mut self.system;
        let parts = (&mut dfdy, &mut dfdyp);
        dynamics_and_position_rows(d, system, (t, q, v, vp), lambda, parts)
            .and_then(|()| d.product(Product::ConstraintTranspose, system, t, q, mu))
            .and_then(|()| d.velocity_constraint(system, t, q, v))
            .map_err(EvalError::from_source)?;
        let mu_col = 2 * n + m;
        let r4 = 2 * n + m;
        for j in 0..n {
            for i in 0..n {
                dfdy[(i, j)] = -d.dgtmu_dq[(i, j)];
            }
            dfdy[(j, n + j)] = -1.0;
            dfdyp[(j, j)] = 1.0;
            for k in 0..m {
                dfdy[(j, mu_col + k)] = -d.g[(k, j)];
                dfdy[(r4 + k, j)] = d.dgv_dq[(k, j)];
                dfdy[(r4 + k, n + j)] = d.g[(k, j)];
            }
        }
        Ok(())
    }

    fn variable_kinds(&self, kinds: &mut [VariableKind]) {
        let n = self.system.n();
        kinds[..2 * n].fill(VariableKind::Differential);
        kinds[2 * n..].fill(VariableKind::Algebraic);
    }
}
