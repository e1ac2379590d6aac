//! The derivatives `∂v̇/∂q`, `∂v̇/∂v` of the index-1 accelerations, by differentiating the
//! saddle-point system (Hairer & Wanner, *Solving ODEs II*, §VII.1, the index-1 system; the
//! Jacobian of the "underlying ODE"): with `a = v̇(t, q, v)` and `λ` solving
//!
//! ```text
//! M(q) a − G(q)ᵀ λ = f(t, q, v),      G(q) a = γ̂(t, q, v),
//! γ̂ = γ                                   (plain index 1, ODASSL)
//! γ̂ = γ − 2α (G v + Φ_t) − β² Φ           (Baumgarte)
//! ```
//!
//! the derivative along a coordinate `x` (`x = q_j` or `v_j`) solves the same saddle-point
//! matrix with the right-hand side of the differentiated equations:
//!
//! ```text
//! [ M  Gᵀ ] [  ∂a ]   [ ∂f − ∂(M a)/∂x|_a + ∂(Gᵀ λ)/∂x|_λ ]
//! [ G  0  ] [ −∂λ ] = [ ∂γ̂ − ∂(G a)/∂x|_a                ]
//!
//! ∂γ̂/∂q = ∂γ/∂q − 2α (∂(G v)/∂q + ∂Φ_t/∂q) − β² G,      ∂γ̂/∂v = ∂γ/∂v − 2α G
//! ```
//!
//! (the `∂(·)/∂x|_a` terms vanish for `x = v`). The matrix is the one [`MechanicalWorkspace`]
//! has just factorised for `a` and `λ`, so the `2n` columns cost `2n` range-space solves and no
//! factorisation; the hooks are called once each (five or, with Baumgarte, seven calls).

use faer::MatMut;

use super::derivatives::{Derivatives, Product};
use super::workspace::{Baumgarte, MechanicalWorkspace};
use crate::{DaeError, MechanicalSystem};

/// Begins a matrix formation at `(t, q, v)` ([`Derivatives::begin`]), computes the
/// accelerations `a` and multipliers `lambda` there by [`MechanicalWorkspace::accelerations`]
/// (with `baumgarte`; `ws` keeps the factors), and writes `∂a/∂q` into `da_dq` and `∂a/∂v` into
/// `da_dv` (both n × n).
///
/// # Errors
/// Every error of the accelerations and of the hooks ([`Derivatives`]).
pub(crate) fn acceleration_jacobian<S: MechanicalSystem + ?Sized>(
    (ws, d): (&mut MechanicalWorkspace, &mut Derivatives),
    system: &mut S,
    (t, q, v): (f64, &[f64], &[f64]),
    baumgarte: Option<Baumgarte>,
    (a, lambda): (&mut [f64], &mut [f64]),
    (mut da_dq, mut da_dv): (MatMut<'_, f64>, MatMut<'_, f64>),
) -> Result<(), DaeError> {
    d.begin(system, t, q, v)?;
    ws.accelerations(system, t, q, v, baumgarte, a, lambda)?;
    let (a, lambda) = (&*a, &*lambda);
    let (n, m) = (q.len(), lambda.len());
    d.forces(system, t, q, v)?;
    d.product(Product::Mass, system, t, q, a)?;
    d.product(Product::ConstraintTranspose, system, t, q, lambda)?;
    d.product(Product::Constraint, system, t, q, a)?;
    d.gamma(system, t, q, v)?;
    if let Some(b) = baumgarte {
        d.velocity_constraint(system, t, q, v)?;
        let g = ws.constraint_jacobian_matrix();
        let (two_alpha, beta2) = (2.0 * b.alpha, b.beta * b.beta);
        for j in 0..n {
            for k in 0..m {
                d.dgamma_dq[(k, j)] -= two_alpha * d.dgv_dq[(k, j)] + beta2 * g[(k, j)];
                d.dgamma_dv[(k, j)] -= two_alpha * g[(k, j)];
            }
        }
    }
    let mut top = std::mem::take(&mut d.top);
    let mut bottom = std::mem::take(&mut d.bottom);
    for j in 0..n {
        for i in 0..n {
            top[i] = d.df_dq[(i, j)] - d.dmw_dq[(i, j)] + d.dgtmu_dq[(i, j)];
        }
        for k in 0..m {
            bottom[k] = d.dgamma_dq[(k, j)] - d.dgw_dq[(k, j)];
        }
        ws.solve_factored(&mut top, &mut bottom);
        for i in 0..n {
            da_dq[(i, j)] = top[i];
        }
        for i in 0..n {
            top[i] = d.df_dv[(i, j)];
        }
        for k in 0..m {
            bottom[k] = d.dgamma_dv[(k, j)];
        }
        ws.solve_factored(&mut top, &mut bottom);
        for i in 0..n {
            da_dv[(i, j)] = top[i];
        }
    }
    d.top = top;
    d.bottom = bottom;
    Ok(())
}
