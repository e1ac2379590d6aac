//! Planar pendulum in Cartesian coordinates: a point mass on a massless rod, index 3
//! (Hairer & Wanner, Solving ODEs II, §VII.1, the pendulum example; Hairer, Lubich & Roche
//! 1989, LNM 1409, §1).
//!
//! ```text
//! q = (x, y),  M = m I,  f = (0, −m g),
//! Φ(q) = x² + y² − ℓ²,  G = (2x, 2y),  γ = −2 (ẋ² + ẏ²),
//! E = ½ m (ẋ² + ẏ²) + m g y
//! ```
//!
//! Derivative hooks ([`MechanicalSystem::has_derivatives`]): `M` and `f` are constant, the
//! constraint Hessian is `H = 2 I`, so `∂(G w)/∂q = 2 wᵀ`, `∂(Gᵀ μ)/∂q = 2 μ I`,
//! `∂γ/∂q = 0`, `∂γ/∂v = −4 (ẋ, ẏ)`. Hide them with [`crate::problems::WithoutDerivatives`].
//!
//! `y` points up, the pivot is at the origin. The reference solution for error measurements is
//! the minimal-coordinate ODE `θ̈ = −(g/ℓ) sin θ` ([`PendulumAngleOde`]), θ measured from the
//! downward vertical, `x = ℓ sin θ`, `y = −ℓ cos θ`.
//!
//! # Errors
//! [`PlanarPendulum::new`] rejects non-positive or non-finite parameters
//! ([`DaeError::InvalidOption`]).

use faer::MatMut;

use crate::{DaeError, EvalResult, MechanicalSystem, OdeSystem};

/// Checks that a physical parameter is finite and positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, DaeError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DaeError::InvalidOption {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Point mass `m` (kg) on a rod of length `ℓ` (m) under gravity `g` (m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarPendulum {
    mass: f64,
    length: f64,
    gravity: f64,
}

impl PlanarPendulum {
    /// A pendulum with the given mass (kg), rod length (m) and gravity (m/s²).
    ///
    /// # Errors
    /// [`DaeError::InvalidOption`] if a parameter is not finite and positive.
    pub fn new(mass: f64, length: f64, gravity: f64) -> Result<Self, DaeError> {
        Ok(Self {
            mass: positive("mass", mass)?,
            length: positive("length", length)?,
            gravity: positive("gravity", gravity)?,
        })
    }

    /// Rod length ℓ (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Gravity g (m/s²).
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Consistent `(q, v)` for angle `theta` (rad, from the downward vertical) and angular
    /// rate `omega` (rad/s).
    pub fn state_from_angle(&self, theta: f64, omega: f64) -> ([f64; 2], [f64; 2]) {
        let (s, c) = theta.sin_cos();
        let l = self.length;
        ([l * s, -l * c], [l * c * omega, l * s * omega])
    }

    /// Total energy `½ m |v|² + m g y` (J); `q`, `v` of length 2.
    pub fn energy(&self, q: &[f64], v: &[f64]) -> f64 {
        0.5 * self.mass * (v[0] * v[0] + v[1] * v[1]) + self.mass * self.gravity * q[1]
    }
}

impl MechanicalSystem for PlanarPendulum {
    fn n(&self) -> usize {
        2
    }

    fn m(&self) -> usize {
        1
    }

    fn mass_matrix(&mut self, _t: f64, _q: &[f64], mut mass: MatMut<'_, f64>) -> EvalResult {
        mass.fill(0.0);
        mass[(0, 0)] = self.mass;
        mass[(1, 1)] = self.mass;
        Ok(())
    }

    fn forces(&mut self, _t: f64, _q: &[f64], _v: &[f64], f: &mut [f64]) -> EvalResult {
        f[0] = 0.0;
        f[1] = -self.mass * self.gravity;
        Ok(())
    }

    fn constraint(&mut self, _t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        phi[0] = q[0] * q[0] + q[1] * q[1] - self.length * self.length;
        Ok(())
    }

    fn constraint_jacobian(&mut self, _t: f64, q: &[f64], mut g: MatMut<'_, f64>) -> EvalResult {
        g[(0, 0)] = 2.0 * q[0];
        g[(0, 1)] = 2.0 * q[1];
        Ok(())
    }

    fn gamma(&mut self, _t: f64, _q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        gamma[0] = -2.0 * (v[0] * v[0] + v[1] * v[1]);
        Ok(())
    }

    fn has_derivatives(&self) -> bool {
        true
    }

    constant_mass_and_forces_hooks!();

    fn constraint_jacobian_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        w: &[f64],
        mut out: MatMut<'_, f64>,
    ) -> EvalResult {
        out[(0, 0)] = 2.0 * w[0];
        out[(0, 1)] = 2.0 * w[1];
        Ok(())
    }

    fn constraint_jacobian_transpose_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        mu: &[f64],
        mut out: MatMut<'_, f64>,
    ) -> EvalResult {
        out[(0, 0)] = 2.0 * mu[0];
        out[(1, 1)] = 2.0 * mu[0];
        Ok(())
    }

    fn gamma_jacobians(
        &mut self,
        _t: f64,
        _q: &[f64],
        v: &[f64],
        _dgamma_dq: MatMut<'_, f64>,
        mut dgamma_dv: MatMut<'_, f64>,
    ) -> EvalResult {
        dgamma_dv[(0, 0)] = -4.0 * v[0];
        dgamma_dv[(0, 1)] = -4.0 * v[1];
        Ok(())
    }
}

/// The pendulum in its minimal coordinate: `y = (θ, ω)`, `θ̇ = ω`, `ω̇ = −(g/ℓ) sin θ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PendulumAngleOde {
    /// `g / ℓ` (1/s²).
    pub omega_squared: f64,
}

impl PendulumAngleOde {
    /// The angle ODE of `pendulum`.
    pub fn of(pendulum: &PlanarPendulum) -> Self {
        Self {
            omega_squared: pendulum.gravity / pendulum.length,
        }
    }
}

impl OdeSystem for PendulumAngleOde {
    fn dim(&self) -> usize {
        2
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        dy[0] = y[1];
        dy[1] = -self.omega_squared * y[0].sin();
        Ok(())
    }

    fn has_jacobian(&self) -> bool {
        true
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], mut jac: MatMut<'_, f64>) -> EvalResult {
        jac[(0, 0)] = 0.0;
        jac[(0, 1)] = 1.0;
        jac[(1, 0)] = -self.omega_squared * y[0].cos();
        jac[(1, 1)] = 0.0;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::assert_consistent_with_gamma;
    use super::*;

    #[test]
    fn state_from_angle_is_consistent_and_gamma_matches_g_dot() {
        let mut p = PlanarPendulum::new(1.5, 0.8, 9.81).unwrap();
        let (q, v) = p.state_from_angle(0.7, -1.3);
        assert_consistent_with_gamma(&mut p, &q, &v, [1e-15, 1e-15, 1e-6]);
    }

    #[test]
    fn bad_parameters_are_rejected() {
        assert!(matches!(
            PlanarPendulum::new(1.0, -1.0, 9.81),
            Err(DaeError::InvalidOption { name: "length", .. })
        ));
        assert!(PlanarPendulum::new(f64::NAN, 1.0, 9.81).is_err());
    }
}
