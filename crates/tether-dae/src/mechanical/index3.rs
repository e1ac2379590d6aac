//! Index-3 formulation as it stands (Tahboub et al. 1991, eqs. (9)–(11)): `y = (q, v, λ)` as an
//! [`ImplicitDae`]
//!
//! ```text
//! F₁ = q' − v            (n)
//! F₂ = M(q) v' − f − Gᵀλ  (n)
//! F₃ = Φ(t, q)           (m)
//! ```
//!
//! with `q, v` differential and `λ` algebraic. BDF applied to it converges for the positions
//! (Lötstedt & Petzold 1986), but the error of `v` and `λ` is amplified by `1/h` and `1/h²`
//! (perturbation index 3, Tahboub et al. 1991, eq. (25)), so the local error test on `v, λ` fails
//! unless those components are scaled by `h`, `h²` or excluded (Hairer, Lubich & Roche 1989, LNM
//! 1409; Hairer & Wanner, Solving ODEs II, chapter VII). The BDF of this crate can exclude them
//! (`suppress_algebraic` with [`Index3Dae::with_velocities_excluded`]) or scale them
//! ([`crate::BdfOptions::variable_index`] = [`Index3Dae::variable_index`]: weights of `v` times
//! `h`, of `λ` times `h²`). Measured on the pendulum over 10 s with every component in the error
//! test (`tests/bdf_scaled_index.rs`): position error 8.1e-3 at tolerance 1e-6 and 3.8e-5 at 1e-8
//! (GGL at 1e-8: 4.9e-7). Expected to be poor: it is here to show it.
//!
//! # Iteration matrix
//! With the derivative hooks of [`MechanicalSystem`] ([`MechanicalSystem::has_derivatives`])
//! the DAE provides [`ImplicitDae::jacobian_parts`], so that [`crate::BdfDae`] stores them and
//! re-forms `∂F/∂y + c_j ∂F/∂y'` for a new `c_j` ([`crate::JacobianReuse::Stored`]):
//!
//! ```text
//!            q                          v        λ            q'  v'
//! ∂F₁:  [ 0                          −I       0   ]       [ I   0 ]
//! ∂F₂:  [ ∂(M v')/∂q − ∂f/∂q − ∂(Gᵀλ)/∂q   −∂f/∂v   −Gᵀ  ]       [ 0   M ]
//! ∂F₃:  [ G                           0       0   ]       [ 0   0 ]
//! ```
//!
//! Without the hooks the iteration matrix is left to finite differences (IDA's rule for its
//! reuse). [`Index3Dae::with_derivative_check`] compares the hooks with central differences at
//! the first evaluation ([`super::DerivativeCheck`]).
//!
//! Shapes: `y, y'` of length `2n + m`. No allocation per residual or matrix.
//!
//! # Errors
//! [`ImplicitDae::residual`] passes callback failures on as [`crate::EvalError`];
//! [`ImplicitDae::jacobian_parts`] reports the [`DaeError`] of a hook as the cause of its
//! [`crate::EvalError`] (a [`DaeError::DerivativeMismatch`] or [`DaeError::NonFinite`] reaches
//! the caller of [`crate::BdfDae`] as itself); [`Index3Dae::consistent_derivative`] returns
//! [`DaeError`] (see [`super::workspace`]).

use faer::{Mat, MatMut};

use super::consistent::formulation_start;
use super::derivative_check::DerivativeCheck;
use super::derivatives::{Derivatives, Product};
use super::workspace::MechanicalWorkspace;
use crate::{DaeError, EvalError, EvalResult, ImplicitDae, MechanicalSystem, VariableKind};

/// Buffers for evaluating `M v'`, `f`, `Gᵀλ`, `Φ` of a mechanical system.
#[derive(Debug)]
pub(crate) struct ResidualBuffers {
    pub(crate) mass: Mat<f64>,
    pub(crate) g: Mat<f64>,
    pub(crate) forces: Vec<f64>,
    pub(crate) phi_t: Vec<f64>,
}

impl ResidualBuffers {
    pub(crate) fn new(n: usize, m: usize) -> Self {
        Self {
            mass: Mat::zeros(n, n),
            g: Mat::zeros(m, n),
            forces: vec![0.0; n],
            phi_t: vec![0.0; m],
        }
    }

    /// `out = M(q) vp − f(t, q, v) − G(q)ᵀ λ` (n); leaves `G(q)` in `self.g`.
    pub(crate) fn dynamics_residual<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
        vp: &[f64],
        lambda: &[f64],
        out: &mut [f64],
    ) -> EvalResult {
        let (n, m) = (q.len(), lambda.len());
        system.mass_matrix(t, q, self.mass.as_mut())?;
        system.forces(t, q, v, &mut self.forces)?;
        system.constraint_jacobian(t, q, self.g.as_mut())?;
        for i in 0..n {
            let mut r = -self.forces[i];
            for j in 0..n {
                r += self.mass[(i, j)] * vp[j];
            }
            for k in 0..m {
                r -= self.g[(k, i)] * lambda[k];
            }
            out[i] = r;
        }
        Ok(())
    }

    /// `out[i] += Σ_k G[k, i] x[k]` (adds `Gᵀ x`, with `G` from the last evaluation).
    pub(crate) fn add_gt(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o += (0..x.len()).map(|k| self.g[(k, i)] * x[k]).sum::<f64>();
        }
    }
}

/// Begins a matrix formation at `(t, q, v)` ([`Derivatives::begin`]) and writes the rows of
/// the dynamics `F₂ = M(q) v' − f − G(q)ᵀ λ` into `∂F/∂y` and `∂F/∂y'` (both zeroed by the
/// caller; rows `n..2n`, columns `q: 0..n`, `v: n..2n`, `λ: 2n..2n+m`, `v': n..2n`), and the
/// rows of `Φ` (rows `2n..2n+m`: `G` in the columns of `q`); leaves `M(q)`, `G(q)` in `d.mass`,
/// `d.g`.
pub(crate) fn dynamics_and_position_rows<S: MechanicalSystem + ?Sized>(
    d: &mut Derivatives,
    system: &mut S,
    (t, q, v, vp): (f64, &[f64], &[f64], &[f64]),
    lambda: &[f64],
    (dfdy, dfdyp): (&mut MatMut<'_, f64>, &mut MatMut<'_, f64>),
) -> Result<(), DaeError> {
    let (n, m) = (q.len(), lambda.len());
    let lambda_col = 2 * n;
    d.begin(system, t, q, v)?;
    d.mass_and_constraint_jacobian(system, t, q)?;
    d.forces(system, t, q, v)?;
    d.product(Product::Mass, system, t, q, vp)?;
    d.product(Product::ConstraintTranspose, system, t, q, lambda)?;
    for j in 0..n {
        for i in 0..n {
            dfdy[(n + i, j)] = d.dmw_dq[(i, j)] - d.df_dq[(i, j)] - d.dgtmu_dq[(i, j)];
            dfdy[(n + i, n + j)] = -d.df_dv[(i, j)];
            dfdyp[(n + i, n + j)] = d.mass[(i, j)];
        }
        for k in 0..m {
            dfdy[(n + j, lambda_col + k)] = -d.g[(k, j)];
            dfdy[(2 * n + k, j)] = d.g[(k, j)];
        }
    }
    Ok(())
}

/// The index-3 DAE of a mechanical system; owns the system.
#[derive(Debug)]
pub struct Index3Dae<S> {
    system: S,
    buffers: ResidualBuffers,
    velocities_algebraic: bool,
    derivatives: Derivatives,
}

impl<S: MechanicalSystem> Index3Dae<S> {
    /// The index-3 DAE of `system`: `q, v` differential, `λ` algebraic.
    pub fn new(system: S) -> Self {
        let buffers = ResidualBuffers::new(system.n(), system.m());
        let derivatives = Derivatives::for_system(&system);
        Self {
            system,
            buffers,
            velocities_algebraic: false,
            derivatives,
        }
    }

    derivative_check_and_system!("the first evaluation of [`ImplicitDae::jacobian_parts`]");

    /// As [`Index3Dae::new`] but with the velocities (index-2 variables) also reported as
    /// [`VariableKind::Algebraic`], so that with `suppress_algebraic` only the positions take
    /// part in the error test (Brenan, Campbell & Petzold 1996, §6.2: the remedy for index-3
    /// mechanical systems in DASSL).
    pub fn with_velocities_excluded(system: S) -> Self {
        let mut dae = Self::new(system);
        dae.velocities_algebraic = true;
        dae
    }

    /// The index of every component for [`crate::BdfOptions::variable_index`] (scaled error
    /// control, Hairer, Lubich & Roche 1989): 1 for `q`, 2 for `v`, 3 for `λ` (length
    /// `2n + m`), so that the errors of `v` and `λ` are weighted by `h` and `h²`.
    pub fn variable_index(&self) -> Vec<u8> {
        let (n, m) = (self.system.n(), self.system.m());
        let mut index = vec![1; 2 * n + m];
        index[n..2 * n].fill(2);
        index[2 * n..].fill(3);
        index
    }

    consistent_derivative_from_index1!("`y = (q, v, λ)`, `y' = (v, v̇, 0)`");
}

impl<S: MechanicalSystem> ImplicitDae for Index3Dae<S> {
    fn dim(&self) -> usize {
        2 * self.system.n() + self.system.m()
    }

    fn residual(&mut self, t: f64, y: &[f64], yp: &[f64], res: &mut [f64]) -> EvalResult {
        let n = self.system.n();
        let (q, rest) = y.split_at(n);
        let (v, lambda) = rest.split_at(n);
        let (qp, vp) = (&yp[..n], &yp[n..2 * n]);
        let (r1, rest) = res.split_at_mut(n);
        let (r2, r3) = rest.split_at_mut(n);
        for i in 0..n {
            r1[i] = qp[i] - v[i];
        }
        self.buffers
            .dynamics_residual(&mut self.system, t, q, v, vp, lambda, r2)?;
        self.system.constraint(t, q, r3)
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
        let n = self.system.n();
        let (q, rest) = y.split_at(n);
        let (v, lambda) = rest.split_at(n);
        let vp = &yp[n..2 * n];
        let d = &mut self.derivatives;
        let system = &mut self.system;
        let parts = (&mut dfdy, &mut dfdyp);
        dynamics_and_position_rows(d, system, (t, q, v, vp), lambda, parts)
            .map_err(EvalError::from_source)?;
        for i in 0..n {
            dfdy[(i, n + i)] = -1.0;
            dfdyp[(i, i)] = 1.0;
        }
        Ok(())
    }

    fn variable_kinds(&self, kinds: &mut [VariableKind]) {
        let n = self.system.n();
        kinds[..n].fill(VariableKind::Differential);
        kinds[n..2 * n].fill(if self.velocities_algebraic {
            VariableKind::Algebraic
        } else {
            VariableKind::Differential
        });
        kinds[2 * n..].fill(VariableKind::Algebraic);
    }
}
