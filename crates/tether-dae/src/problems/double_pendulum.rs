//! Planar double pendulum in Cartesian coordinates: two point masses, two massless rods,
//! index 3 (the Cartesian multibody form of Hairer & Wanner, Solving ODEs II, §VII.1).
//!
//! ```text
//! q = (x₁, y₁, x₂, y₂),  M = diag(m₁, m₁, m₂, m₂),  f = (0, −m₁ g, 0, −m₂ g),
//! Φ₁ = x₁² + y₁² − ℓ₁²,  Φ₂ = (x₂ − x₁)² + (y₂ − y₁)² − ℓ₂²,
//! G = [ 2x₁  2y₁  0  0 ;  −2Δx  −2Δy  2Δx  2Δy ],  Δ = q₂ − q₁,
//! γ₁ = −2 |v₁|²,  γ₂ = −2 |v₂ − v₁|²,
//! E = ½ m₁ |v₁|² + ½ m₂ |v₂|² + g (m₁ y₁ + m₂ y₂)
//! ```
//!
//! Derivative hooks ([`MechanicalSystem::has_derivatives`]): `M` and `f` are constant; the
//! constraint Hessians are `H₁ = 2 diag(I, 0)` and `H₂ = 2 [I −I; −I I]` (2 × 2 blocks), so
//! `∂(G w)/∂q` has the rows `2 (w₁, 0)` and `2 (w₁ − w₂, w₂ − w₁)`, `∂(Gᵀ μ)/∂q = μ₁ H₁ + μ₂ H₂`,
//! `∂γ/∂q = 0`, `∂γ/∂v` has the rows `−4 (v₁, 0)` and `4 (v₂ − v₁)·(1, −1)` per block
//! (`w₁ = (w_0, w_1)`, `w₂ = (w_2, w_3)`, likewise `v₁`, `v₂`). Hide them with
//! [`crate::problems::WithoutDerivatives`].
//!
//! `y` points up, the first rod hangs from the origin. The minimal-coordinate ODE in the rod
//! angles θ₁, θ₂ (from the downward vertical; Lagrange's equations, e.g. Shinbrot et al.,
//! Am. J. Phys. 60 (1992), eqs. (1)–(2)) is [`DoublePendulumAngleOde`], the reference for errors.
//!
//! # Errors
//! [`PlanarDoublePendulum::new`] rejects non-positive or non-finite parameters
//! ([`DaeError::InvalidOption`]).

use faer::MatMut;

use super::pendulum::positive;
use crate::{DaeError, EvalResult, MechanicalSystem, OdeSystem};

/// Masses `m₁, m₂` (kg), rod lengths `ℓ₁, ℓ₂` (m), gravity `g` (m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarDoublePendulum {
    masses: [f64; 2],
    lengths: [f64; 2],
    gravity: f64,
}

impl PlanarDoublePendulum {
    /// A double pendulum with the given masses (kg), rod lengths (m) and gravity (m/s²).
    ///
    /// # Errors
    /// [`DaeError::InvalidOption`] if a parameter is not finite and positive.
    pub fn new(masses: [f64; 2], lengths: [f64; 2], gravity: f64) -> Result<Self, DaeError> {
        Ok(Self {
            masses: [
                positive("mass_1", masses[0])?,
                positive("mass_2", masses[1])?,
            ],
            lengths: [
                positive("length_1", lengths[0])?,
                positive("length_2", lengths[1])?,
            ],
            gravity: positive("gravity", gravity)?,
        })
    }

    /// Consistent `(q, v)` for rod angles `theta` (rad, from the downward vertical) and rates
    /// `omega` (rad/s).
    pub fn state_from_angles(&self, theta: [f64; 2], omega: [f64; 2]) -> ([f64; 4], [f64; 4]) {
        let [l1, l2] = self.lengths;
        let (s1, c1) = theta[0].sin_cos();
        let (s2, c2) = theta[1].sin_cos();
        let q = [l1 * s1, -l1 * c1, l1 * s1 + l2 * s2, -l1 * c1 - l2 * c2];
        let v1 = [l1 * c1 * omega[0], l1 * s1 * omega[0]];
        let v = [
            v1[0],
            v1[1],
            v1[0] + l2 * c2 * omega[1],
            v1[1] + l2 * s2 * omega[1],
        ];
        (q, v)
    }

    /// Total energy (J); `q`, `v` of length 4.
    pub fn energy(&self, q: &[f64], v: &[f64]) -> f64 {
        let [m1, m2] = self.masses;
        0.5 * m1 * (v[0] * v[0] + v[1] * v[1])
            + 0.5 * m2 * (v[2] * v[2] + v[3] * v[3])
            + self.gravity * (m1 * q[1] + m2 * q[3])
    }
}

impl MechanicalSystem for PlanarDoublePendulum {
    fn n(&self) -> usize {
        4
    }

    fn m(&self) -> usize {
        2
    }

    fn mass_matrix(&mut self, _t: f64, _q: &[f64], mut mass: MatMut<'_, f64>) -> EvalResult {
        mass.fill(0.0);
        for i in 0..4 {
            mass[(i, i)] = self.masses[i / 2];
        }
        Ok(())
    }

    fn forces(&mut self, _t: f64, _q: &[f64], _v: &[f64], f: &mut [f64]) -> EvalResult {
        f[0] = 0.0;
        f[1] = -self.masses[0] * self.gravity;
        f[2] = 0.0;
        f[3] = -self.masses[1] * self.gravity;
        Ok(())
    }

    fn constraint(&mut self, _t: f64, q: &[f64], phi: &mut [f64]) -> EvalResult {
        let [l1, l2] = self.lengths;
        let (dx, dy) = (q[2] - q[0], q[3] - q[1]);
        phi[0] = q[0] * q[0] + q[1] * q[1] - l1 * l1;
        phi[1] = dx * dx + dy * dy - l2 * l2;
        Ok(())
    }

    fn constraint_jacobian(&mut self, _t: f64, q: &[f64], mut g: MatMut<'_, f64>) -> EvalResult {
        let (dx, dy) = (q[2] - q[0], q[3] - q[1]);
        g[(0, 0)] = 2.0 * q[0];
        g[(0, 1)] = 2.0 * q[1];
        g[(0, 2)] = 0.0;
        g[(0, 3)] = 0.0;
        g[(1, 0)] = -2.0 * dx;
        g[(1, 1)] = -2.0 * dy;
        g[(1, 2)] = 2.0 * dx;
        g[(1, 3)] = 2.0 * dy;
        Ok(())
    }

    fn gamma(&mut self, _t: f64, _q: &[f64], v: &[f64], gamma: &mut [f64]) -> EvalResult {
        let (du, dw) = (v[2] - v[0], v[3] - v[1]);
        gamma[0] = -2.0 * (v[0] * v[0] + v[1] * v[1]);
        gamma[1] = -2.0 * (du * du + dw * dw);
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
        for c in 0..2 {
            let d = 2.0 * (w[2 + c] - w[c]);
            out[(1, c)] = -d;
            out[(1, 2 + c)] = d;
        }
        Ok(())
    }

    fn constraint_jacobian_transpose_product_derivative(
        &mut self,
        _t: f64,
        _q: &[f64],
        mu: &[f64],
        mut out: MatMut<'_, f64>,
    ) -> EvalResult {
        let (a, b) = (2.0 * mu[0], 2.0 * mu[1]);
        for c in 0..2 {
            out[(c, c)] = a + b;
            out[(c, 2 + c)] = -b;
            out[(2 + c, c)] = -b;
            out[(2 + c, 2 + c)] = b;
        }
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
        for c in 0..2 {
            let d = 4.0 * (v[2 + c] - v[c]);
            dgamma_dv[(0, c)] = -4.0 * v[c];
            dgamma_dv[(1, c)] = d;
            dgamma_dv[(1, 2 + c)] = -d;
        }
        Ok(())
    }
}

/// The double pendulum in its rod angles: `y = (θ₁, θ₂, ω₁, ω₂)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoublePendulumAngleOde {
    masses: [f64; 2],
    lengths: [f64; 2],
    gravity: f64,
}

impl DoublePendulumAngleOde {
    /// The angle ODE of `pendulum`.
    pub fn of(pendulum: &PlanarDoublePendulum) -> Self {
        Self {
            masses: pendulum.masses,
            lengths: pendulum.lengths,
            gravity: pendulum.gravity,
        }
    }
}

impl OdeSystem for DoublePendulumAngleOde {
    fn dim(&self) -> usize {
        4
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
        let [m1, m2] = self.masses;
        let [l1, l2] = self.lengths;
        let g = self.gravity;
        let (t1, t2, w1, w2) = (y[0], y[1], y[2], y[3]);
        let d = t1 - t2;
        let (sd, cd) = d.sin_cos();
        let den = 2.0 * m1 + m2 - m2 * (2.0 * d).cos();
        dy[0] = w1;
        dy[1] = w2;
        dy[2] = (-g * (2.0 * m1 + m2) * t1.sin()
            - m2 * g * (t1 - 2.0 * t2).sin()
            - 2.0 * sd * m2 * (w2 * w2 * l2 + w1 * w1 * l1 * cd))
            / (l1 * den);
        dy[3] = 2.0
            * sd
            * (w1 * w1 * l1 * (m1 + m2) + g * (m1 + m2) * t1.cos() + w2 * w2 * l2 * m2 * cd)
            / (l2 * den);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::assert_consistent_with_gamma;
    use super::*;

    #[test]
    fn state_from_angles_is_consistent_and_gamma_matches_g_dot() {
        let mut p = PlanarDoublePendulum::new([1.0, 2.0], [1.0, 0.5], 9.81).unwrap();
        let (q, v) = p.state_from_angles([0.4, -1.1], [0.3, 2.0]);
        assert_consistent_with_gamma(&mut p, &q, &v, [1e-15, 1e-14, 1e-5]);
    }
}
