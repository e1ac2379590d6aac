//! The Van der Pol oscillator in its two standard forms.
//!
//! - [`VanDerPol`], the classical form `y1' = y2`, `y2' = μ (1 − y1²) y2 − y1`; non-stiff for
//!   μ = 1 (HNW I, §I.16, eq. (16.2)). No closed-form solution; tests use an independent
//!   high-accuracy integration as reference.
//! - [`VanDerPolScaled`], the singularly perturbed form of HNW II, §IV.1 eq. (1.5′) and the
//!   `vdpol` problem of Hairer's test set: `y1' = y2`, `ε y2' = (1 − y1²) y2 − y1`, obtained from
//!   the classical form by `t → t/μ`, `y2 → μ y2`, with `ε = 1/μ²`; μ = 1000 ⇔ ε = 1e-6, stiff.
//!   Reference at `t = 2` from `y(0) = (2, 0)`, ε = 1e-6 ([`VDPOL_EPS`]):
//!   `y(2) = (1.706167732170483, −0.8928097010247975)` ([`VDPOL_REFERENCE_T2`]; Hairer's driver
//!   `dr1_radau5.f` / test-set page, computed by RADAU5 at tolerance 1e-14).

use faer::MatMut;

use crate::{EvalResult, OdeSystem};

/// ε of Hairer's stiff `vdpol` problem (μ = 1000).
pub const VDPOL_EPS: f64 = 1e-6;
/// Initial value of Hairer's `vdpol` problem.
pub const VDPOL_Y0: [f64; 2] = [2.0, 0.0];
/// Reference solution of [`VanDerPolScaled`] with ε = 1e-6 at t = 2 (see the module docs).
pub const VDPOL_REFERENCE_T2: [f64; 2] = [1.706_167_732_170_483, -0.892_809_701_024_797_5];

/// `y1' = y2`, `y2' = (μ (1 − y1²) y2 − y1) / ε`: the classical form is `ε = 1`, the scaled
/// form `μ = 1` (a factor or divisor 1 is exact, so each form rounds as written out).
fn rhs(mu: f64, epsilon: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
    dy[0] = y[1];
    dy[1] = (mu * (1.0 - y[0] * y[0]) * y[1] - y[0]) / epsilon;
    Ok(())
}

/// The Jacobian of [`rhs`].
fn jacobian(mu: f64, epsilon: f64, y: &[f64], mut jac: MatMut<'_, f64>) -> EvalResult {
    jac[(0, 0)] = 0.0;
    jac[(0, 1)] = 1.0;
    jac[(1, 0)] = (-2.0 * mu * y[0] * y[1] - 1.0) / epsilon;
    jac[(1, 1)] = mu * (1.0 - y[0] * y[0]) / epsilon;
    Ok(())
}

/// Classical Van der Pol oscillator with parameter `mu` (≥ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VanDerPol {
    /// Damping parameter μ.
    pub mu: f64,
}

impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        rhs(self.mu, 1.0, y, dy)
    }

    fn has_jacobian(&self) -> bool {
        true
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], jac: MatMut<'_, f64>) -> EvalResult {
        jacobian(self.mu, 1.0, y, jac)
    }
}

/// Scaled Van der Pol oscillator `y1' = y2`, `ε y2' = (1 − y1²) y2 − y1` (HNW II form).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VanDerPolScaled {
    /// Perturbation parameter ε = 1/μ² (> 0).
    pub epsilon: f64,
}

impl OdeSystem for VanDerPolScaled {
    fn dim(&self) -> usize {
        2
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        rhs(1.0, self.epsilon, y, dy)
    }

    fn has_jacobian(&self) -> bool {
        true
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], jac: MatMut<'_, f64>) -> EvalResult {
        jacobian(1.0, self.epsilon, y, jac)
    }
}
