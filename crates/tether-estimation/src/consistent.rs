//! Physically consistent least squares (Wensing, Kim & Slotine, "Linear matrix inequalities for
//! physically consistent inertial parameter identification: a statistical perspective on the
//! mass distribution", IEEE RA-L 3(1), 2018): a body's ten parameters are physical exactly when
//! its pseudo-inertia
//!
//! ```text
//! J = [ Σ  h ]     Σ = ½ tr(I) 1 − I   (I about the body origin),  h = m c
//!     [ hᵀ m ]
//! ```
//!
//! is positive definite (positive mass and a positive mass distribution, which implies the
//! triangle inequalities of the principal moments). The estimator parametrises each body by
//! `J = U Uᵀ + ε 1`, U upper triangular with diagonal `e^θ` (Rucker & Wensing, "Smooth
//! parameterization of rigid-body inertia", IEEE RA-L 7(2), 2022; ε > 0 the margin kept from
//! the boundary, where the least-squares optimum lies whenever the unconstrained one is not
//! physical), friction coefficients by `e^θ`, and minimises over θ
//!
//! ```text
//! |W (Φ π(θ) − y)|² + λ̄ |π(θ) − π_prior|²,     λ̄ = λ tr(ΦᵀWᵀWΦ) / p
//! ```
//!
//! by Levenberg–Marquardt on the Gauss–Newton model (the data term through the normal matrix
//! `ΦᵀWᵀWΦ`, so an iteration costs O(p³) whatever the number of samples). Φ is the STANDARD
//! regressor: the directions the data cannot see are held by the prior (λ small), the others
//! by the data. Every iterate is consistent by construction. The Jacobian of π(θ) is by
//! central differences per body (10 × 10 blocks; the map is a polynomial of degree 2 in U).

use nalgebra::{DMatrix, DVector, Matrix4, SymmetricEigen};

use crate::error::{check_len, EstimationError};
use crate::least_squares::RegressionData;
use crate::parameters::StandardParameters;

/// Options of [`RegressionData::physically_consistent`].
#[derive(Debug, Clone, PartialEq)]
pub struct ConsistentOptions {
    /// The prior standard parameters (e.g. from CAD); a physically inconsistent prior is
    /// moved to the nearest consistent one with J + ε 1.
    pub prior: DVector<f64>,
    /// λ (relative weight of the prior, ≥ 0).
    pub regularization: f64,
    /// ε: every pseudo-inertia keeps `J − ε 1` positive semi-definite (> 0, kg·m²).
    pub margin: f64,
    /// Noise σ per joint for the weights (`None`: unweighted).
    pub sigma: Option<Vec<f64>>,
    /// Levenberg–Marquardt iterations at most.
    pub iterations: usize,
    /// Stop when the relative decrease of the cost falls below this.
    pub tolerance: f64,
}

/// The result of [`RegressionData::physically_consistent`].
#[derive(Debug, Clone, PartialEq)]
pub struct ConsistentEstimate {
    /// The standard parameters, consistent.
    pub standard: DVector<f64>,
    /// The smallest eigenvalue of each body's pseudo-inertia (≥ the margin ε).
    pub min_eigenvalues: Vec<f64>,
    /// The final cost (data term plus prior term).
    pub cost: f64,
    /// Iterations done.
    pub iterations: usize,
}

/// The pseudo-inertia J of ten parameters (module documentation).
pub fn pseudo_inertia(p: &[f64]) -> Matrix4<f64> {
    let (m, h) = (p[0], [p[1], p[2], p[3]]);
    let i = nalgebra::Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]);
    let sigma = nalgebra::Matrix3::identity() * (0.5 * i.trace()) - i;
    let mut j = Matrix4::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&sigma);
    for k in 0..3 {
        j[(k, 3)] = h[k];
        j[(3, k)] = h[k];
    }
    j[(3, 3)] = m;
    j
}

/// The smallest eigenvalue of the pseudo-inertia of ten parameters: > 0 exactly when they are
/// physically consistent.
pub fn consistency_margin(p: &[f64]) -> f64 {
    SymmetricEigen::new(pseudo_inertia(p)).eigenvalues.min()
}

/// Ten parameters of a pseudo-inertia (`I = tr(Σ) 1 − Σ`).
fn parameters_of(j: &Matrix4<f64>) -> [f64; 10] {
    let sigma = j.fixed_view::<3, 3>(0, 0);
    let i = nalgebra::Matrix3::identity() * sigma.trace() - sigma;
    [
        j[(3, 3)],
        j[(0, 3)],
        j[(1, 3)],
        j[(2, 3)],
        i[(0, 0)],
        i[(0, 1)],
        i[(1, 1)],
        i[(0, 2)],
        i[(1, 2)],
        i[(2, 2)],
    ]
}

/// Positions of the six off-diagonal entries of U in θ (after the four log-diagonals).
const OFF_DIAGONAL: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

fn body_parameters(theta: &[f64], margin: f64) -> [f64; 10] {
    let mut u = Matrix4::zeros();
    for k in 0..4 {
        u[(k, k)] = theta[k].exp();
    }
    for (n, &(r, c)) in OFF_DIAGONAL.iter().enumerate() {
        u[(r, c)] = theta[4 + n];
    }
    parameters_of(&(u * u.transpose() + Matrix4::identity() * margin))
}

/// θ of a positive-definite J: `J = U Uᵀ` with U upper triangular, from the Cholesky factor of
/// the reversed matrix.
fn body_theta(j: &Matrix4<f64>) -> Option<[f64; 10]> {
    let rev = Matrix4::from_fn(|r, c| j[(3 - r, 3 - c)]);
    let l = rev.cholesky()?.l();
    let u = Matrix4::from_fn(|r, c| l[(3 - r, 3 - c)]);
    let mut theta = [0.0; 10];
    for k in 0..4 {
        theta[k] = u[(k, k)].ln();
    }
    for (n, &(r, c)) in OFF_DIAGONAL.iter().enumerate() {
        theta[4 + n] = u[(r, c)];
    }
    Some(theta)
}

/// Smallest friction coefficient of the prior taken for e^θ.
const FRICTION_FLOOR: f64 = 1e-3;

impl RegressionData {
    /// The physically consistent estimate of the STANDARD parameters of `layout` (module
    /// documentation); the data must have been pushed with the standard regressor.
    ///
    /// # Errors
    /// `DimensionMismatch` for a prior or σ of the wrong length or data of another layout;
    /// [`EstimationError::InvalidOption`] for λ < 0 or σ ≤ 0; [`EstimationError::TooFewSamples`].
    pub fn physically_consistent(
        &self,
        layout: &StandardParameters,
        options: &ConsistentOptions,
    ) -> Result<ConsistentEstimate, EstimationError> {
        let p = layout.len();
        check_len("data columns", p, self.columns())?;
        check_len("prior", p, options.prior.len())?;
        if !(options.regularization >= 0.0 && options.regularization.is_finite()) {
            return Err(EstimationError::InvalidOption {
                name: "regularization",
                value: options.regularization,
                reason: "must be finite and >= 0",
            });
        }
        if !(options.margin > 0.0 && options.margin.is_finite()) {
            return Err(EstimationError::InvalidOption {
                name: "margin",
                value: options.margin,
                reason: "must be finite and > 0",
            });
        }
        let eps = options.margin;
        let weights = match &options.sigma {
            Some(s) => {
                check_len("sigma", self.joints(), s.len())?;
                if let Some(&bad) = s.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                    return Err(EstimationError::InvalidOption {
                        name: "sigma",
                        value: bad,
                        reason: "must be finite and > 0",
                    });
                }
                s.iter().map(|x| 1.0 / x).collect()
            }
            None => vec![1.0; self.joints()],
        };
        let (a, b, c) = self.normal_equations(&weights)?;
        let lambda = options.regularization * a.trace() / p as f64;
        let bodies = 10 * layout.nbodies();
        // θ from the prior (made consistent if needed).
        let mut theta = DVector::zeros(p);
        for body in 0..layout.nbodies() {
            let prior = &options.prior.as_slice()[10 * body..10 * body + 10];
            let mut j = pseudo_inertia(prior) - Matrix4::identity() * eps;
            let mut shift = 1e-9 * (1.0 + j.abs().max());
            let t = loop {
                if let Some(t) = body_theta(&j) {
                    break t;
                }
                j += Matrix4::identity() * shift;
                shift *= 10.0;
            };
            theta.rows_mut(10 * body, 10).copy_from_slice(&t);
        }
        for k in bodies..p {
            theta[k] = options.prior[k].max(FRICTION_FLOOR).ln();
        }
        let params = |theta: &DVector<f64>| -> DVector<f64> {
            let mut pi = DVector::zeros(p);
            for body in 0..bodies / 10 {
                let t = &theta.as_slice()[10 * body..10 * body + 10];
                pi.rows_mut(10 * body, 10)
                    .copy_from_slice(&body_parameters(t, eps));
            }
            for k in bodies..p {
                pi[k] = theta[k].exp();
            }
            pi
        };
        let cost = |pi: &DVector<f64>| -> f64 {
            let d = pi - &options.prior;
            (pi.dot(&(&a * pi)) - 2.0 * b.dot(pi) + c) + lambda * d.norm_squared()
        };
        let mut pi = params(&theta);
        let mut f = cost(&pi);
        let mut mu = 1e-3;
        let mut iterations = 0;
        for _ in 0..options.iterations {
            iterations += 1;
            // Dπ/dθ, block diagonal: central differences per body, exact for friction.
            let mut d = DMatrix::zeros(p, p);
            for body in 0..bodies / 10 {
                for k in 0..10 {
                    let mut tp: [f64; 10] = std::array::from_fn(|n| theta[10 * body + n]);
                    let mut tm = tp;
                    let h = 1e-6 * (1.0 + tp[k].abs());
                    tp[k] += h;
                    tm[k] -= h;
                    let (fp, fm) = (body_parameters(&tp, eps), body_parameters(&tm, eps));
                    for r in 0..10 {
                        d[(10 * body + r, 10 * body + k)] = (fp[r] - fm[r]) / (2.0 * h);
                    }
                }
            }
            for k in bodies..p {
                d[(k, k)] = pi[k];
            }
            let grad =
                d.transpose() * (2.0 * (&a * &pi - &b) + 2.0 * lambda * (&pi - &options.prior));
            let hess = d.transpose() * (2.0 * &a + DMatrix::identity(p, p) * (2.0 * lambda)) * &d;
            let mut improved = false;
            for _ in 0..20 {
                let mut m = hess.clone();
                for k in 0..p {
                    m[(k, k)] += mu * (hess[(k, k)] + 1e-12);
                }
                let Some(step) = m.cholesky().map(|ch| ch.solve(&(-&grad))) else {
                    mu *= 10.0;
                    continue;
                };
                let trial = &theta + step;
                let pt = params(&trial);
                let ft = cost(&pt);
                if ft.is_finite() && ft < f {
                    let decrease = (f - ft) / f.abs().max(f64::MIN_POSITIVE);
                    theta = trial;
                    pi = pt;
                    f = ft;
                    mu = (mu / 3.0).max(1e-12);
                    improved = decrease > options.tolerance;
                    break;
                }
                mu *= 10.0;
            }
            if !improved {
                break;
            }
        }
        let min_eigenvalues = (0..bodies / 10)
            .map(|body| consistency_margin(&pi.as_slice()[10 * body..10 * body + 10]))
            .collect();
        Ok(ConsistentEstimate {
            standard: pi,
            min_eigenvalues,
            cost: f,
            iterations,
        })
    }
}
