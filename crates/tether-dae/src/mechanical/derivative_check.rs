//! A check of a system's derivative hooks against central differences of the callbacks they
//! differentiate (the derivative check of optimisation and DAE codes, e.g. IPOPT's
//! `derivative_test`; Nocedal & Wright, *Numerical Optimization*, 2nd ed., §8.1).
//!
//! At a state `(t, q, v)` every hook is evaluated and compared with
//!
//! ```text
//! ∂g/∂x_j ≈ ( g(x + δ_j e_j) − g(x − δ_j e_j) ) / (2 δ_j),    δ_j = ε^{1/3} max(|x_j|, 1)
//! ```
//!
//! (truncation and rounding errors both `O(ε^{2/3})` relative), for the blocks
//!
//! | block | hook | differenced callback |
//! |---|---|---|
//! | `df_dq`, `df_dv` | `forces_jacobians` | `forces` in `q`, in `v` |
//! | `dMw_dq` | `mass_matrix_product_derivative` | `M(q) p` |
//! | `dGw_dq` | `constraint_jacobian_product_derivative` | `G(q) p` |
//! | `dGtmu_dq` | `constraint_jacobian_transpose_product_derivative` | `G(q)ᵀ p` |
//! | `dgamma_dq`, `dgamma_dv` | `gamma_jacobians` | `gamma` in `q`, in `v` |
//! | `dphit_dq` | `constraint_time_derivative_jacobian` | `constraint_time_derivative` |
//!
//! The product hooks, which are linear in their vector, are checked with the probe vector
//! `p_i = (−1)^i (1 + i/len)` (of length n or m), so that a vector that happens to vanish at
//! the state (GGL's `μ = 0` at the start) cannot hide an error. An entry with analytic value `a`
//! and difference `d` passes when
//!
//! ```text
//! |a − d| ≤ absolute_tolerance + relative_tolerance · max(|a|, |d|)
//! ```
//!
//! and the check fails with [`DaeError::DerivativeMismatch`] naming the block and the entry with
//! the largest ratio of `|a − d|` to its bound. The blocks are checked in the order of the table.
//!
//! Allocation: the buffers of one check (a few vectors and matrices of size n × n).
//!
//! # Errors
//! [`DaeError::DerivativeMismatch`]; [`DaeError::NonFinite`] naming the hook for a NaN/∞ in its
//! output; [`DaeError::Callback`] for a failing hook or callback; [`DaeError::InvalidOption`]
//! for invalid tolerances or a system without hooks; [`DaeError::DimensionMismatch`] for wrong
//! lengths of `q` or `v`.

use faer::Mat;

use super::derivatives::{evaluate, evaluate_pair, finite_matrix};
use super::workspace::{callback_error, check_len};
use crate::{DaeError, MechanicalSystem};

/// Options of the derivative check ([`check_derivatives`]; the formulations' option
/// `with_derivative_check`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DerivativeCheck {
    /// Relative part of the bound on `|analytic − difference|` (finite, > 0). Default 1e-6.
    pub relative_tolerance: f64,
    /// Absolute part of the bound, in the units of the block (finite, ≥ 0). Default 1e-6.
    pub absolute_tolerance: f64,
}

impl Default for DerivativeCheck {
    fn default() -> Self {
        Self {
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-6,
        }
    }
}

impl DerivativeCheck {
    /// Checks the options.
    ///
    /// # Errors
    /// [`DaeError::InvalidOption`] naming the offending tolerance.
    pub fn validate(&self) -> Result<(), DaeError> {
        if !(self.relative_tolerance.is_finite() && self.relative_tolerance > 0.0) {
            return Err(DaeError::InvalidOption {
                name: "relative_tolerance",
                value: self.relative_tolerance,
                reason: "must be finite and > 0",
            });
        }
        if !(self.absolute_tolerance.is_finite() && self.absolute_tolerance >= 0.0) {
            return Err(DaeError::InvalidOption {
                name: "absolute_tolerance",
                value: self.absolute_tolerance,
                reason: "must be finite and >= 0",
            });
        }
        Ok(())
    }

    /// [`DerivativeCheck::validate`], and [`DaeError::InvalidOption`] (`"derivative_check"`)
    /// for a system without derivative hooks (`has_derivatives` false): there is nothing to check.
    pub(super) fn validate_for(&self, has_derivatives: bool) -> Result<(), DaeError> {
        self.validate()?;
        if !has_derivatives {
            return Err(DaeError::InvalidOption {
                name: "derivative_check",
                value: self.relative_tolerance,
                reason: "the system has no derivative hooks (has_derivatives is false)",
            });
        }
        Ok(())
    }

    /// Compares the analytic block `analytic` with the differences `fd`.
    fn compare(
        &self,
        block: &'static str,
        t: f64,
        analytic: &Mat<f64>,
        fd: &Mat<f64>,
    ) -> Result<(), DaeError> {
        let mut worst: Option<(f64, usize, usize)> = None;
        for j in 0..fd.ncols() {
            for i in 0..fd.nrows() {
                let (a, d) = (analytic[(i, j)], fd[(i, j)]);
                let bound =
                    self.absolute_tolerance + self.relative_tolerance * a.abs().max(d.abs());
                let excess = (a - d).abs();
                if excess > bound {
                    let ratio = if bound > 0.0 {
                        excess / bound
                    } else {
                        f64::INFINITY
                    };
                    if worst.is_none_or(|(r, _, _)| ratio > r) {
                        worst = Some((ratio, i, j));
                    }
                }
            }
        }
        match worst {
            None => Ok(()),
            Some((_, row, col)) => Err(DaeError::DerivativeMismatch {
                block,
                row,
                col,
                analytic: analytic[(row, col)],
                finite_difference: fd[(row, col)],
                t,
            }),
        }
    }
}

/// The probe vector `p_i = (−1)^i (1 + i/len)`.
fn probe(len: usize) -> Vec<f64> {
    (0..len)
        .map(|i| {
            let p = 1.0 + i as f64 / len as f64;
            if i % 2 == 0 {
                p
            } else {
                -p
            }
        })
        .collect()
}

/// Central differences of `g: ℝᵏ → ℝ^rows` at `x` into `out` (rows × k); a NaN/∞ in them
/// is [`DaeError::NonFinite`] naming the differenced `callback`.
fn central(
    callback: &'static str,
    t: f64,
    x: &[f64],
    rows: usize,
    out: &mut Mat<f64>,
    mut g: impl FnMut(&[f64], &mut [f64]) -> Result<(), DaeError>,
) -> Result<(), DaeError> {
    let step = f64::EPSILON.cbrt();
    let mut xp = x.to_vec();
    let (mut plus, mut minus) = (vec![0.0; rows], vec![0.0; rows]);
    for j in 0..x.len() {
        let delta = step * x[j].abs().max(1.0);
        xp[j] = x[j] + delta;
        let up = xp[j];
        g(&xp, &mut plus)?;
        xp[j] = x[j] - delta;
        let down = xp[j];
        g(&xp, &mut minus)?;
        xp[j] = x[j];
        let inv = 1.0 / (up - down);
        for i in 0..rows {
            out[(i, j)] = (plus[i] - minus[i]) * inv;
        }
    }
    finite_matrix(callback, t, out)
}

/// `out = A x` for a matrix `a` (rows × x.len()).
fn mat_vec(a: &Mat<f64>, x: &[f64], out: &mut [f64]) {
    for (i, o) in out.iter_mut().enumerate() {
        *o = (0..x.len()).map(|j| a[(i, j)] * x[j]).sum();
    }
}

/// `out = Aᵀ x` for a matrix `a` (x.len() × out.len()).
fn mat_t_vec(a: &Mat<f64>, x: &[f64], out: &mut [f64]) {
    for (j, o) in out.iter_mut().enumerate() {
        *o = (0..x.len()).map(|i| a[(i, j)] * x[i]).sum();
    }
}

/// Checks every derivative hook of `system` at `(t, q, v)` against central differences (see
/// the module documentation).
///
/// # Errors
/// See the module documentation.
pub fn check_derivatives<S: MechanicalSystem + ?Sized>(
    system: &mut S,
    t: f64,
    q: &[f64],
    v: &[f64],
    check: &DerivativeCheck,
) -> Result<(), DaeError> {
    check.validate_for(system.has_derivatives())?;
    let (n, m) = (system.n(), system.m());
    check_len("q", q, n)?;
    check_len("v", v, n)?;
    let (mut a1, mut a2) = (Mat::<f64>::zeros(n, n), Mat::<f64>::zeros(n, n));
    let mut fd = Mat::<f64>::zeros(n, n);
    let (mut b1, mut b2) = (Mat::<f64>::zeros(m, n), Mat::<f64>::zeros(m, n));
    let mut fd_m = Mat::<f64>::zeros(m, n);
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut g = Mat::<f64>::zeros(m, n);
    let (pn, pm) = (probe(n), probe(m));
    let forces = |s: &mut S, q: &[f64], v: &[f64], f: &mut [f64]| {
        s.forces(t, q, v, f)
            .map_err(|e| callback_error("forces", t, e))
    };

    // df_dq, df_dv.
    evaluate_pair("forces_jacobians", t, (&mut a1, &mut a2), |a, b| {
        system.forces_jacobians(t, q, v, a, b)
    })?;
    central("forces", t, q, n, &mut fd, |x, out| {
        forces(system, x, v, out)
    })?;
    check.compare("df_dq", t, &a1, &fd)?;
    central("forces", t, v, n, &mut fd, |x, out| {
        forces(system, q, x, out)
    })?;
    check.compare("df_dv", t, &a2, &fd)?;

    // dMw_dq.
    evaluate("mass_matrix_product_derivative", t, &mut a1, |o| {
        system.mass_matrix_product_derivative(t, q, &pn, o)
    })?;
    central("mass_matrix", t, q, n, &mut fd, |x, out| {
        mass.fill(0.0);
        system
            .mass_matrix(t, x, mass.as_mut())
            .map_err(|e| callback_error("mass_matrix", t, e))?;
        mat_vec(&mass, &pn, out);
        Ok(())
    })?;
    check.compare("dMw_dq", t, &a1, &fd)?;

    // dGw_dq and dGtmu_dq.
    let constraint_jacobian = |s: &mut S, x: &[f64], g: &mut Mat<f64>| {
        s.constraint_jacobian(t, x, g.as_mut())
            .map_err(|e| callback_error("constraint_jacobian", t, e))
    };
    evaluate("constraint_jacobian_product_derivative", t, &mut b1, |o| {
        system.constraint_jacobian_product_derivative(t, q, &pn, o)
    })?;
    central("constraint_jacobian", t, q, m, &mut fd_m, |x, out| {
        constraint_jacobian(system, x, &mut g)?;
        mat_vec(&g, &pn, out);
        Ok(())
    })?;
    check.compare("dGw_dq", t, &b1, &fd_m)?;
    evaluate(
        "constraint_jacobian_transpose_product_derivative",
        t,
        &mut a1,
        |o| system.constraint_jacobian_transpose_product_derivative(t, q, &pm, o),
    )?;
    central("constraint_jacobian", t, q, n, &mut fd, |x, out| {
        constraint_jacobian(system, x, &mut g)?;
        mat_t_vec(&g, &pm, out);
        Ok(())
    })?;
    check.compare("dGtmu_dq", t, &a1, &fd)?;

    // dgamma_dq, dgamma_dv.
    evaluate_pair("gamma_jacobians", t, (&mut b1, &mut b2), |a, b| {
        system.gamma_jacobians(t, q, v, a, b)
    })?;
    let gamma = |s: &mut S, q: &[f64], v: &[f64], out: &mut [f64]| {
        s.gamma(t, q, v, out)
            .map_err(|e| callback_error("gamma", t, e))
    };
    central("gamma", t, q, m, &mut fd_m, |x, out| {
        gamma(system, x, v, out)
    })?;
    check.compare("dgamma_dq", t, &b1, &fd_m)?;
    central("gamma", t, v, m, &mut fd_m, |x, out| {
        gamma(system, q, x, out)
    })?;
    check.compare("dgamma_dv", t, &b2, &fd_m)?;

    // dphit_dq.
    evaluate("constraint_time_derivative_jacobian", t, &mut b1, |o| {
        system.constraint_time_derivative_jacobian(t, q, o)
    })?;
    let callback = "constraint_time_derivative";
    central(callback, t, q, m, &mut fd_m, |x, out| {
        system
            .constraint_time_derivative(t, x, out)
            .map_err(|e| callback_error("constraint_time_derivative", t, e))
    })?;
    check.compare("dphit_dq", t, &b1, &fd_m)
}
