//! Problem interfaces: explicit ODEs, implicit DAEs and constrained mechanical systems.
//!
//! All state vectors are plain slices (`&[f64]`), matrices are faer views (`MatMut`), so a
//! problem of any origin can be written without depending on a robotics crate. Callbacks take
//! `&mut self` so that a problem may keep its own preallocated workspace.

use std::error::Error;
use std::sync::Arc;

use faer::MatMut;

/// Failure reported by a user callback; the solver wraps it with the time and step it was at
/// ([`crate::DaeError::Callback`]).
///
/// It keeps the callback's own error as its cause, so that the caller of a solve can recover
/// the typed error that stopped it: [`EvalError::downcast_ref`] here, or
/// [`crate::DaeError::callback_cause`] on the solver's error. A callback that has no error type
/// of its own reports a message ([`EvalError::new`]).
#[derive(Debug, Clone)]
pub struct EvalError {
    cause: Arc<dyn Error + Send + Sync + 'static>,
}

/// The cause of an [`EvalError`] made from a message alone ([`EvalError::new`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct CallbackMessage(pub String);

impl EvalError {
    /// A callback failure described by a message (its cause is a [`CallbackMessage`]).
    pub fn new(message: impl Into<String>) -> Self {
        Self::from_source(CallbackMessage(message.into()))
    }

    /// A callback failure caused by the typed error `source`, which it keeps.
    pub fn from_source<E: Error + Send + Sync + 'static>(source: E) -> Self {
        Self {
            cause: Arc::new(source),
        }
    }

    /// The callback's own error.
    pub fn cause(&self) -> &(dyn Error + Send + Sync + 'static) {
        &*self.cause
    }

    /// The callback's own error as an `E`, if it is one. An [`EvalError`] whose cause is a
    /// [`crate::DaeError`] (a solve nested in a callback) is searched through, so the error of
    /// the innermost callback is found.
    pub fn downcast_ref<E: Error + 'static>(&self) -> Option<&E> {
        let cause: &(dyn Error + 'static) = &*self.cause;
        if let Some(e) = cause.downcast_ref::<E>() {
            return Some(e);
        }
        match cause.downcast_ref::<crate::DaeError>() {
            Some(inner) => inner.callback_cause::<E>(),
            None => None,
        }
    }
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.cause.fmt(f)
    }
}

// As `std::io::Error` with a custom payload: the display is the cause's, and the chain goes on
// with the cause's own source, so the message is not printed twice.
impl Error for EvalError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.cause.source()
    }
}

impl From<String> for EvalError {
    fn from(message: String) -> Self {
        Self::new(message)
    }
}

impl From<&str> for EvalError {
    fn from(message: &str) -> Self {
        Self::new(message)
    }
}

/// Result of a callback.
pub type EvalResult = Result<(), EvalError>;

/// `M(t, y) y' = f(t, y)` with an optional analytic Jacobian `∂f/∂y` and an optional mass matrix.
pub trait OdeSystem {
    /// Number of unknowns `n`.
    fn dim(&self) -> usize;

    /// Writes `f(t, y)` into `dy` (length `n`).
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult;

    /// Whether [`OdeSystem::jacobian`] is implemented; otherwise solvers use finite differences.
    fn has_jacobian(&self) -> bool {
        false
    }

    /// Writes `∂f/∂y` (n × n) into `jac`. Only called when [`OdeSystem::has_jacobian`] is true.
    fn jacobian(&mut self, _t: f64, _y: &[f64], _jac: MatMut<'_, f64>) -> EvalResult {
        Err(EvalError::new("no analytic Jacobian provided"))
    }

    /// Whether the system has a mass matrix (`M ≠ I`). Explicit methods reject such systems.
    fn has_mass_matrix(&self) -> bool {
        false
    }

    /// Writes the mass matrix `M(t, y)` (n × n). Only called when [`OdeSystem::has_mass_matrix`].
    fn mass_matrix(&mut self, _t: f64, _y: &[f64], _m: MatMut<'_, f64>) -> EvalResult {
        Err(EvalError::new("no mass matrix provided"))
    }
}

/// Whether a DAE component is differential (appears with its derivative) or algebraic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableKind {
    /// The component's derivative appears in `F`; it takes part in error control.
    Differential,
    /// No derivative appears; excluded from error control on request (IDA's `suppressAlg`).
    Algebraic,
}

/// Fully implicit DAE `F(t, y, y') = 0`.
pub trait ImplicitDae {
    /// Number of unknowns `n` (and of equations).
    fn dim(&self) -> usize;

    /// Writes `F(t, y, y')` into `res`.
    fn residual(&mut self, t: f64, y: &[f64], yp: &[f64], res: &mut [f64]) -> EvalResult;

    /// Whether [`ImplicitDae::iteration_matrix`] is implemented (else finite differences).
    fn has_iteration_matrix(&self) -> bool {
        false
    }

    /// Writes the iteration matrix `∂F/∂y + alpha ∂F/∂y'` (n × n).
    fn iteration_matrix(
        &mut self,
        _t: f64,
        _y: &[f64],
        _yp: &[f64],
        _alpha: f64,
        _jac: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new("no analytic iteration matrix provided"))
    }

    /// Whether [`ImplicitDae::jacobian_parts`] is implemented. With it, [`crate::BdfDae`] stores
    /// the two parts and re-forms `∂F/∂y + c_j ∂F/∂y'` for a new `c_j` without calling the
    /// problem again ([`crate::JacobianReuse::Stored`]); without it, every change of `c_j`
    /// beyond 25 % costs an evaluation of [`ImplicitDae::iteration_matrix`].
    fn has_jacobian_parts(&self) -> bool {
        false
    }

    /// Writes `∂F/∂y` into `dfdy` and `∂F/∂y'` into `dfdyp` (both n × n, zeroed by the
    /// caller). Only called when [`ImplicitDae::has_jacobian_parts`]; takes precedence over
    /// [`ImplicitDae::iteration_matrix`].
    fn jacobian_parts(
        &mut self,
        _t: f64,
        _y: &[f64],
        _yp: &[f64],
        _dfdy: MatMut<'_, f64>,
        _dfdyp: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new("no Jacobian parts provided"))
    }

    /// Writes the kind of every component into `kinds` (length `n`). Default: all differential.
    fn variable_kinds(&self, kinds: &mut [VariableKind]) {
        kinds.fill(VariableKind::Differential);
    }
}

/// An overdetermined DAE: the [`ImplicitDae`] `F(t, y, y') = 0` (`dim` equations; its
/// residual, iteration matrix and variable kinds) together with `c(t, y) = 0`
/// (`n_constraints` equations without derivatives). [`crate::Odassl`] forms its iteration matrix from
/// [`ImplicitDae::iteration_matrix`] or by finite differences; it does not use
/// [`ImplicitDae::jacobian_parts`].
pub trait OverdeterminedDae: ImplicitDae {
    /// Number of extra constraints `m ≤ n`.
    fn n_constraints(&self) -> usize;
    /// Writes `c(t, y)` (m).
    fn constraints(&mut self, t: f64, y: &[f64], c: &mut [f64]) -> EvalResult;
    /// Whether [`OverdeterminedDae::constraint_jacobian`] is implemented (else finite differences).
    fn has_constraint_jacobian(&self) -> bool {
        false
    }
    /// Writes `∂c/∂y` (m × n).
    fn constraint_jacobian(&mut self, _t: f64, _y: &[f64], _jac: MatMut<'_, f64>) -> EvalResult {
        Err(EvalError::new("no analytic constraint Jacobian provided"))
    }
}

/// A constrained mechanical system in semi-explicit form (Tahboub et al. 1991, eqs. (9)–(11)):
///
/// ```text
/// q̇ = v,   M(q) v̇ = f(t, q, v) + G(q)ᵀ λ,   0 = Φ(t, q),   G = Φ_q
/// ```
///
/// with the velocity constraint `G v + Φ_t = 0` and the acceleration constraint `G v̇ = γ`,
/// `γ = −(d/dt G) v − 2 Φ_qt v − Φ_tt`. Positions and velocities have the same length `n`
/// (minimal coordinates in a vector space; quaternion states are out of scope here).
///
/// # Derivative hooks (optional)
///
/// The iteration matrices of the formulations in [`crate::mechanical`] need the first
/// derivatives of the callbacks above (second derivatives of `Φ`). A system that can provide
/// them returns `true` from [`MechanicalSystem::has_derivatives`] and implements all of
///
/// | hook | writes | shape |
/// |---|---|---|
/// | [`forces_jacobians`](MechanicalSystem::forces_jacobians) | `∂f/∂q`, `∂f/∂v` | n × n, n × n |
/// | [`mass_matrix_product_derivative`](MechanicalSystem::mass_matrix_product_derivative) | `∂(M(q) w)/∂q` for `w ∈ ℝⁿ` | n × n |
/// | [`constraint_jacobian_product_derivative`](MechanicalSystem::constraint_jacobian_product_derivative) | `∂(G(q) w)/∂q` for `w ∈ ℝⁿ` | m × n |
/// | [`constraint_jacobian_transpose_product_derivative`](MechanicalSystem::constraint_jacobian_transpose_product_derivative) | `∂(G(q)ᵀ μ)/∂q` for `μ ∈ ℝᵐ` | n × n |
/// | [`gamma_jacobians`](MechanicalSystem::gamma_jacobians) | `∂γ/∂q`, `∂γ/∂v` | m × n, m × n |
/// | [`constraint_time_derivative_jacobian`](MechanicalSystem::constraint_time_derivative_jacobian) | `∂Φ_t/∂q` (default zero) | m × n |
///
/// Every output matrix is zeroed by the caller, so an implementation writes its non-zero
/// entries only. In terms of the constraint Hessians `H_k = ∂²Φ_k/∂q²`:
/// `∂(G w)/∂q` has the rows `wᵀ H_k`, `∂(Gᵀ μ)/∂q = Σ_k μ_k H_k` (symmetric).
///
/// Without them (the default) every formulation forms its matrices by finite differences of
/// its residual, and a system that implements only the required methods behaves as if the
/// hooks did not exist. With them, [`crate::mechanical::Index1Ode`] has an analytic
/// [`OdeSystem::jacobian`], [`crate::mechanical::GglDae`] and [`crate::mechanical::Index3Dae`]
/// analytic [`ImplicitDae::jacobian_parts`] (so that [`crate::JacobianReuse::Stored`] applies),
/// and [`crate::mechanical::OverdeterminedMechanical`] an analytic iteration matrix and
/// constraint Jacobian for [`crate::Odassl`]. The formulations check the hooks' output for
/// NaN/∞ ([`crate::DaeError::NonFinite`] naming the hook) and, on request, compare them with
/// central differences of the callbacks above at their first evaluation
/// ([`crate::mechanical::DerivativeCheck`], [`crate::DaeError::DerivativeMismatch`]).
/// [`crate::problems::WithoutDerivatives`] hides the hooks of a system.
pub trait MechanicalSystem {
    /// Number of coordinates `n` (length of q and of v).
    fn n(&self) -> usize;
    /// Number of constraint equations `m` (rows of Φ).
    fn m(&self) -> usize;

    /// Writes the symmetric positive definite mass matrix `M(q)` (n × n).
    fn mass_matrix(&mut self, t: f64, q: &[f64], mass: MatMut<'_, f64>) -> EvalResult;

    /// Writes the applied forces `f(t, q, v)` (n), i.e. `τ − h(q, v)` for a robot.
    fn forces(&mut self, t: f64, q: &[f64], v: &[f64], f: &mut [f64]) -> EvalResult;

    /// Writes the constraint residual `Φ(t, q)` (m).
    fn constraint(&mut self, t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult;

    /// Writes the constraint Jacobian `G = Φ_q` (m × n).
    fn constraint_jacobian(&mut self, t: f64, q: &[f64], g: MatMut<'_, f64>) -> EvalResult;

    /// Writes `Φ_t` (m); zero for scleronomic constraints (the default).
    fn constraint_time_derivative(&mut self, _t: f64, _q: &[f64], phi_t: &mut [f64]) -> EvalResult {
        phi_t.fill(0.0);
        Ok(())
    }

    /// Writes `γ(t, q, v)` (m) such that `G v̇ = γ` on the acceleration level.
    fn gamma(&mut self, t: f64, q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult;

    /// Writes `Φ(t, q)` into `phi` and the velocity residual `G(q) v + Φ_t(t, q)` into
    /// `velocity` (both m) and returns `Ok(true)`, for a system that evaluates the two together
    /// more cheaply than through [`constraint`](MechanicalSystem::constraint),
    /// [`constraint_jacobian`](MechanicalSystem::constraint_jacobian) and
    /// [`constraint_time_derivative`](MechanicalSystem::constraint_time_derivative) (a robot:
    /// the frames' twists from forward kinematics with `v`, without forming G). The residual
    /// checks and output projections of the formulations call it. The default writes nothing
    /// and returns `Ok(false)`: the caller then uses those three callbacks.
    fn constraint_residuals(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        _phi: &mut [f64],
        _velocity: &mut [f64],
    ) -> Result<bool, EvalError> {
        Ok(false)
    }

    /// Whether the derivative hooks below are all implemented (see the trait documentation);
    /// otherwise (the default) the formulations use finite differences. A formulation reads it
    /// once, when it is built.
    fn has_derivatives(&self) -> bool {
        false
    }

    /// Writes `∂f/∂q` into `df_dq` and `∂f/∂v` into `df_dv` (both n × n, zeroed by the
    /// caller). Only called when [`MechanicalSystem::has_derivatives`].
    fn forces_jacobians(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        _df_dq: MatMut<'_, f64>,
        _df_dv: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new("no forces_jacobians provided"))
    }

    /// Writes `∂(M(q) w)/∂q` (n × n, zeroed by the caller) for the vector `w` (n), i.e.
    /// entry `(i, j) = Σ_k ∂M_ik/∂q_j w_k`. Only called when
    /// [`MechanicalSystem::has_derivatives`].
    fn mass_matrix_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        _w: &[f64],
        _out: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new("no mass_matrix_product_derivative provided"))
    }

    /// Writes `∂(G(q) w)/∂q` (m × n, zeroed by the caller) for the vector `w` (n), i.e.
    /// entry `(k, j) = Σ_i ∂²Φ_k/∂q_i∂q_j w_i`. Only called when
    /// [`MechanicalSystem::has_derivatives`].
    fn constraint_jacobian_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        _w: &[f64],
        _out: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new(
            "no constraint_jacobian_product_derivative provided",
        ))
    }

    /// Writes `∂(G(q)ᵀ μ)/∂q` (n × n, zeroed by the caller) for the vector `μ` (m), i.e.
    /// `Σ_k μ_k ∂²Φ_k/∂q²`. Only called when [`MechanicalSystem::has_derivatives`].
    fn constraint_jacobian_transpose_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        _mu: &[f64],
        _out: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new(
            "no constraint_jacobian_transpose_product_derivative provided",
        ))
    }

    /// Writes `∂γ/∂q` into `dgamma_dq` and `∂γ/∂v` into `dgamma_dv` (both m × n, zeroed by
    /// the caller). Only called when [`MechanicalSystem::has_derivatives`].
    fn gamma_jacobians(
        &mut self,
        _t: f64,
        _q: &[f64],
        _v: &[f64],
        _dgamma_dq: MatMut<'_, f64>,
        _dgamma_dv: MatMut<'_, f64>,
    ) -> EvalResult {
        Err(EvalError::new("no gamma_jacobians provided"))
    }

    /// Writes `∂Φ_t/∂q = Φ_tq` (m × n, zeroed by the caller). The default leaves it zero,
    /// which is right for the default (scleronomic) [`MechanicalSystem::constraint_time_derivative`];
    /// a system with `Φ_t ≠ 0` and [`MechanicalSystem::has_derivatives`] overrides both.
    fn constraint_time_derivative_jacobian(
        &mut self,
        _t: f64,
        _q: &[f64],
        _out: MatMut<'_, f64>,
    ) -> EvalResult {
        Ok(())
    }
}

/// Called by an integrator after each accepted step with the new state, which it may change in
/// place (a projection onto an invariant or constraint manifold). The integrator continues from
/// the changed state. Implementations count their own work into `stats`
/// (`projections`, `gauss_newton_iterations`, `factorizations`).
pub trait StepProjection {
    /// Projects `y` at time `t` in place.
    fn project(
        &mut self,
        t: f64,
        y: &mut [f64],
        stats: &mut crate::SolverStats,
    ) -> Result<(), crate::DaeError>;
}

/// The projection that does nothing (the identity): plain integration. The integrators' `solve`
/// and `solve_into` use it ([`crate::OdeIntegrator`], [`crate::DaeIntegrator`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProjection;

impl StepProjection for NoProjection {
    fn project(
        &mut self,
        _t: f64,
        _y: &mut [f64],
        _stats: &mut crate::SolverStats,
    ) -> Result<(), crate::DaeError> {
        Ok(())
    }
}
