//! Reference problems with their source and reference values, shared by the tests, the
//! criterion benches and `cargo xtask bench dae`.
//!
//! | module | problem | reference |
//! |---|---|---|
//! | [`linear`] | `y' = A y`, `A = V D V⁻¹` | exact, `V exp(Dt) V⁻¹ y0` |
//! | [`harmonic_oscillator`] | `q̈ = −ω² q` | exact |
//! | [`van_der_pol`] | classical (μ) and scaled (ε = 1/μ²) forms | HNW II / Hairer's test set at t = 2 (ε = 1e-6) |
//! | [`robertson`] | chemical kinetics, ODE and index-1 DAE | HNW II at t = 40, IVP test set at t = 1e11 |
//! | [`arenstorf`] | restricted three-body periodic orbit | periodic: `y(T) = y(0)` (HNW I) |
//! | [`pendulum`] | planar pendulum in Cartesian coordinates, index 3 | minimal-coordinate ODE |
//! | [`double_pendulum`] | planar double pendulum, index 3 | minimal-coordinate ODE |

//!
//! [`WithoutJacobian`] hides a problem's analytic Jacobian, to compare a solver's
//! finite-difference runs with its analytic ones on the same problem.

use faer::MatMut;

use crate::{EvalResult, OdeSystem};

pub mod arenstorf;
pub mod double_pendulum;
pub mod harmonic_oscillator;
pub mod linear;
pub mod pendulum;
pub mod robertson;
pub mod van_der_pol;

/// The ODE `P` with its analytic Jacobian hidden: [`OdeSystem::has_jacobian`] is false, so
/// solvers use finite differences. Right-hand side and mass matrix are `P`'s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WithoutJacobian<P>(pub P);

impl<P: OdeSystem> OdeSystem for WithoutJacobian<P> {
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        self.0.rhs(t, y, dy)
    }
    fn has_mass_matrix(&self) -> bool {
        self.0.has_mass_matrix()
    }
    fn mass_matrix(&mut self, t: f64, y: &[f64], m: MatMut<'_, f64>) -> EvalResult {
        self.0.mass_matrix(t, y, m)
    }
}
