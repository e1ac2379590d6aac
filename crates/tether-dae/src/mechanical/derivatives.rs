//! Evaluation of the derivative hooks of a [`MechanicalSystem`] for the analytic iteration
//! matrices of the formulations (the hooks and their shapes are listed in the documentation of
//! [`MechanicalSystem`]).
//!
//! Every block is zeroed before its hook writes it, and checked afterwards: a NaN or ∞ gives
//! [`DaeError::NonFinite`] naming the hook, with the component `row + rows·col`; a failing hook
//! gives [`DaeError::Callback`] naming it. When the formulation was built with a
//! [`DerivativeCheck`], the first formation of a matrix first runs [`check_derivatives`] at its
//! state (and, if that succeeds, never again).
//!
//! The blocks, at a state `(t, q, v)` and for the vectors a formulation needs
//! (`w`: `v̇`, `v'` or `v`; `μ`: `λ` or GGL's `μ`):
//!
//! ```text
//! df_dq = ∂f/∂q,  df_dv = ∂f/∂v            (n × n)
//! dMw_dq = ∂(M(q) w)/∂q,  dGtmu_dq = ∂(G(q)ᵀ μ)/∂q   (n × n)
//! dGw_dq = ∂(G(q) w)/∂q,  dphit_dq = ∂Φ_t/∂q        (m × n)
//! dgamma_dq = ∂γ/∂q,  dgamma_dv = ∂γ/∂v             (m × n)
//! ```
//!
//! Allocation: the blocks are allocated once, in [`Derivatives::for_system`], and only for a
//! system with [`MechanicalSystem::has_derivatives`]; an evaluation allocates nothing (the check
//! allocates its own buffers once).

use faer::{Mat, MatMut};

use super::derivative_check::{check_derivatives, DerivativeCheck};
use super::workspace::callback_error;
use crate::{DaeError, EvalResult, MechanicalSystem};

/// The derivative blocks of one system size and the check state.
#[derive(Debug)]
pub(crate) struct Derivatives {
    /// Whether the system provides the hooks (and so the blocks are allocated).
    pub(crate) enabled: bool,
    pub(crate) df_dq: Mat<f64>,
    pub(crate) df_dv: Mat<f64>,
    pub(crate) dmw_dq: Mat<f64>,
    pub(crate) dgtmu_dq: Mat<f64>,
    pub(crate) dgw_dq: Mat<f64>,
    /// A second `∂(G w)/∂q` block, for `w = v` (velocity constraint, Baumgarte).
    pub(crate) dgv_dq: Mat<f64>,
    pub(crate) dgamma_dq: Mat<f64>,
    pub(crate) dgamma_dv: Mat<f64>,
    pub(crate) dphit_dq: Mat<f64>,
    /// `M(q)` and `G(q)` at the point of a matrix formation (n × n, m × n).
    pub(crate) mass: Mat<f64>,
    pub(crate) g: Mat<f64>,
    /// Right-hand sides of the differentiated saddle-point system (n, m).
    pub(crate) top: Vec<f64>,
    pub(crate) bottom: Vec<f64>,
    check: Option<DerivativeCheck>,
    checked: bool,
}

/// Zeroes `out`, lets `hook` write it, and checks the result.
pub(super) fn evaluate(
    callback: &'static str,
    t: f64,
    out: &mut Mat<f64>,
    hook: impl FnOnce(MatMut<'_, f64>) -> EvalResult,
) -> Result<(), DaeError> {
    out.fill(0.0);
    hook(out.as_mut()).map_err(|e| callback_error(callback, t, e))?;
    finite_matrix(callback, t, out)
}

/// [`evaluate`] for a hook that writes two blocks.
pub(super) fn evaluate_pair(
    callback: &'static str,
    t: f64,
    (a, b): (&mut Mat<f64>, &mut Mat<f64>),
    hook: impl FnOnce(MatMut<'_, f64>, MatMut<'_, f64>) -> EvalResult,
) -> Result<(), DaeError> {
    a.fill(0.0);
    b.fill(0.0);
    hook(a.as_mut(), b.as_mut()).map_err(|e| callback_error(callback, t, e))?;
    finite_matrix(callback, t, a)?;
    finite_matrix(callback, t, b)
}

/// Which matrix–vector product [`Derivatives::product`] differentiates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Product {
    /// `∂(M(q) w)/∂q` into `dmw_dq`.
    Mass,
    /// `∂(G(q)ᵀ μ)/∂q` into `dgtmu_dq`.
    ConstraintTranspose,
    /// `∂(G(q) w)/∂q` into `dgw_dq`.
    Constraint,
}

/// [`DaeError::NonFinite`] for the first NaN/∞ of `m` (component `row + rows·col`).
pub(crate) fn finite_matrix(callback: &'static str, t: f64, m: &Mat<f64>) -> Result<(), DaeError> {
    crate::fd::finite_matrix(callback, m.as_ref(), t, 0.0)
}

impl Derivatives {
    /// Blocks sized for `system` when it has derivative hooks, else empty.
    pub(crate) fn for_system<S: MechanicalSystem + ?Sized>(system: &S) -> Self {
        let enabled = system.has_derivatives();
        let (n, m) = if enabled {
            (system.n(), system.m())
        } else {
            (0, 0)
        };
        Self {
            enabled,
            df_dq: Mat::zeros(n, n),
            df_dv: Mat::zeros(n, n),
            dmw_dq: Mat::zeros(n, n),
            dgtmu_dq: Mat::zeros(n, n),
            dgw_dq: Mat::zeros(m, n),
            dgv_dq: Mat::zeros(m, n),
            dgamma_dq: Mat::zeros(m, n),
            dgamma_dv: Mat::zeros(m, n),
            dphit_dq: Mat::zeros(m, n),
            mass: Mat::zeros(n, n),
            g: Mat::zeros(m, n),
            top: vec![0.0; n],
            bottom: vec![0.0; m],
            check: None,
            checked: false,
        }
    }

    /// Sets the check of the first evaluation.
    ///
    /// # Errors
    /// [`DaeError::InvalidOption`] from [`DerivativeCheck::validate_for`]: invalid tolerances,
    /// or (`name` `"derivative_check"`) a system without derivative hooks to check.
    pub(crate) fn set_check(&mut self, check: DerivativeCheck) -> Result<(), DaeError> {
        check.validate_for(self.enabled)?;
        self.check = Some(check);
        self.checked = false;
        Ok(())
    }

    /// Called at the start of every matrix formation at `(t, q, v)`: runs the derivative
    /// check the first time, when one was requested.
    ///
    /// # Errors
    /// [`DaeError::InvalidOption`] (`has_derivatives`) when the system has no hooks (a matrix
    /// callback called although the formulation said it has none), and every error of
    /// [`check_derivatives`].
    pub(crate) fn begin<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(), DaeError> {
        if !self.enabled {
            return Err(DaeError::InvalidOption {
                name: "has_derivatives",
                value: 0.0,
                reason: "the system has no derivative hooks: the matrices are finite differences",
            });
        }
        if let (Some(check), false) = (self.check, self.checked) {
            check_derivatives(system, t, q, v, &check)?;
            self.checked = true;
        }
        Ok(())
    }

    /// `df_dq`, `df_dv` at `(t, q, v)`.
    pub(crate) fn forces<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(), DaeError> {
        evaluate_pair(
            "forces_jacobians",
            t,
            (&mut self.df_dq, &mut self.df_dv),
            |a, b| system.forces_jacobians(t, q, v, a, b),
        )
    }

    /// The `q`-derivative of a matrix–vector product at `q` for the vector `x` (`w` or `μ`)
    /// into its block (`dmw_dq`, `dgtmu_dq` or `dgw_dq`).
    pub(crate) fn product<S: MechanicalSystem + ?Sized>(
        &mut self,
        which: Product,
        system: &mut S,
        t: f64,
        q: &[f64],
        x: &[f64],
    ) -> Result<(), DaeError> {
        match which {
            Product::Mass => evaluate("mass_matrix_product_derivative", t, &mut self.dmw_dq, |o| {
                system.mass_matrix_product_derivative(t, q, x, o)
            }),
            Product::ConstraintTranspose => evaluate(
                "constraint_jacobian_transpose_product_derivative",
                t,
                &mut self.dgtmu_dq,
                |o| system.constraint_jacobian_transpose_product_derivative(t, q, x, o),
            ),
            Product::Constraint => evaluate(
                "constraint_jacobian_product_derivative",
                t,
                &mut self.dgw_dq,
                |o| system.constraint_jacobian_product_derivative(t, q, x, o),
            ),
        }
    }

    /// `dgv_dq = ∂(G(q) v)/∂q + ∂Φ_t/∂q`: the `q`-derivative of the velocity constraint
    /// `G v + Φ_t` (uses `dphit_dq`, which it leaves evaluated).
    pub(crate) fn velocity_constraint<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(), DaeError> {
        let callback = "constraint_jacobian_product_derivative";
        evaluate(callback, t, &mut self.dgv_dq, |o| {
            system.constraint_jacobian_product_derivative(t, q, v, o)
        })?;
        evaluate(
            "constraint_time_derivative_jacobian",
            t,
            &mut self.dphit_dq,
            |o| system.constraint_time_derivative_jacobian(t, q, o),
        )?;
        for j in 0..self.dgv_dq.ncols() {
            for i in 0..self.dgv_dq.nrows() {
                self.dgv_dq[(i, j)] += self.dphit_dq[(i, j)];
            }
        }
        Ok(())
    }

    /// `dgamma_dq`, `dgamma_dv` at `(t, q, v)`.
    pub(crate) fn gamma<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(), DaeError> {
        evaluate_pair(
            "gamma_jacobians",
            t,
            (&mut self.dgamma_dq, &mut self.dgamma_dv),
            |a, b| system.gamma_jacobians(t, q, v, a, b),
        )
    }

    /// `M(q)` and `G(q)` into `mass` and `g`.
    pub(crate) fn mass_and_constraint_jacobian<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
    ) -> Result<(), DaeError> {
        evaluate("mass_matrix", t, &mut self.mass, |o| {
            system.mass_matrix(t, q, o)
        })?;
        self.constraint_jacobian(system, t, q)
    }

    /// `G(q)` into `g`.
    pub(crate) fn constraint_jacobian<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
    ) -> Result<(), DaeError> {
        evaluate("constraint_jacobian", t, &mut self.g, |o| {
            system.constraint_jacobian(t, q, o)
        })
    }
}
