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
//! [`WithoutJacobian`] hides a problem's analytic Jacobian, [`WithoutDerivatives`] a mechanical
//! system's derivative hooks, to compare a solver's finite-difference runs with its analytic
//! ones on the same problem.

use faer::MatMut;

use crate::{EvalResult, MechanicalSystem, OdeSystem};

/// The derivative hooks `forces_jacobians` and `mass_matrix_product_derivative` of a
/// [`MechanicalSystem`] whose mass matrix and forces are constant: `∂f/∂q`, `∂f/∂v` and
/// `∂(M w)/∂q` are zero, which the outputs are when the hooks are called.
macro_rules! constant_mass_and_forces_hooks {
    () => {
        fn forces_jacobians(
            &mut self,
            _t: f64,
            _q: &[f64],
            _v: &[f64],
            _df_dq: MatMut<'_, f64>,
            _df_dv: MatMut<'_, f64>,
        ) -> EvalResult {
            Ok(())
        }

        fn mass_matrix_product_derivative(
            &mut self,
            _t: f64,
            _q: &[f64],
            _w: &[f64],
            _out: MatMut<'_, f64>,
        ) -> EvalResult {
            Ok(())
        }
    };
}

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

/// The mechanical system `S` with its derivative hooks hidden:
/// [`MechanicalSystem::has_derivatives`] is false, so the formulations of
/// [`crate::mechanical`] form their matrices by finite differences, exactly as for a system
/// that implements only the required methods. Every other callback is `S`'s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WithoutDerivatives<S>(pub S);

impl<S: MechanicalSystem> MechanicalSystem for WithoutDerivatives<S> {
    fn n(&self) -> usize {
        self.0.n()
    }
    fn m(&self) -> usize {
        self.0.m()
    }
    fn mass_matrix(&mut self, t: f64, q: &[f64], mass: MatMut<'_, f64>) -> EvalResult {
        self.0.mass_matrix(t, q, mass)
    }
    fn forces(&mut self, t: f64, q: &[f64], v: &[f64], f: &mut [f64]) -> EvalResult {
        self.0.forces(t, q, v, f)
    }
    fn constraint(&mut self, t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        self.0.constraint(t, q, phi)
    }
    fn constraint_jacobian(&mut self, t: f64, q: &[f64], g: MatMut<'_, f64>) -> EvalResult {
        self.0.constraint_jacobian(t, q, g)
    }
    fn constraint_time_derivative(&mut self, t: f64, q: &[f64], phi_t: &mut [f64]) -> EvalResult {
        self.0.constraint_time_derivative(t, q, phi_t)
    }
    fn gamma(&mut self, t: f64, q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        self.0.gamma(t, q, v, gamma)
    }
    fn constraint_residuals(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        phi: &mut [f64],
        velocity: &mut [f64],
    ) -> Result<bool, crate::EvalError> {
        self.0.constraint_residuals(t, q, v, phi, velocity)
    }
}

/// Asserts that `(q, v)` of `system` at `t = 0` is consistent, `|Φ_k| < tol[0]` and
/// `|(G v)_k| < tol[1]`, and that `γ = −(d/dt G) v` to `tol[2]`, with `d/dt G` the forward
/// difference of `G` along `v`.
#[cfg(test)]
pub(crate) fn assert_consistent_with_gamma<S: MechanicalSystem>(
    system: &mut S,
    q: &[f64],
    v: &[f64],
    tol: [f64; 3],
) {
    use faer::Mat;
    let (n, m) = (system.n(), system.m());
    let mut phi = vec![0.0; m];
    system.constraint(0.0, q, &mut phi).unwrap();
    assert!(phi.iter().all(|x| x.abs() < tol[0]), "Φ = {phi:?}");
    let mut g = Mat::<f64>::zeros(m, n);
    system.constraint_jacobian(0.0, q, g.as_mut()).unwrap();
    let h = 1e-7;
    let qh: Vec<f64> = q.iter().zip(v).map(|(a, b)| a + h * b).collect();
    let mut gh = Mat::<f64>::zeros(m, n);
    system.constraint_jacobian(0.0, &qh, gh.as_mut()).unwrap();
    let mut gamma = vec![0.0; m];
    system.gamma(0.0, q, v, &mut gamma).unwrap();
    for i in 0..m {
        let gv: f64 = (0..n).map(|j| g[(i, j)] * v[j]).sum();
        assert!(gv.abs() < tol[1], "(G v)_{i} = {gv}");
        let gdot_v: f64 = (0..n).map(|j| (gh[(i, j)] - g[(i, j)]) * v[j]).sum::<f64>() / h;
        assert!((gamma[i] + gdot_v).abs() < tol[2], "γ_{i} = {}", gamma[i]);
    }
}
