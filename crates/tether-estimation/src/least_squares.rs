//! Ordinary and weighted least squares on a stacked regressor, with the standard deviation of
//! every estimate (e.g. Swevers, Verdonck & De Schutter, "Dynamic model identification for
//! industrial robots", IEEE Control Systems 27(5), 2007, §"Parameter estimation").
//!
//! Rows `φ_k β = y_k` (one per joint and sample, joint j(k)), stacked `Φ β = y`:
//!
//! ```text
//! OLS:  β̂ = argmin |Φ β − y|²,          cov β̂ = σ̂² (ΦᵀΦ)⁻¹,  σ̂² = |Φ β̂ − y|² / (N − p)
//! WLS:  β̂ = argmin Σ_k (φ_k β − y_k)² / σ_j(k)²,   cov β̂ = (Φᵀ Σ⁻¹ Φ)⁻¹
//! ```
//!
//! with σ_j the noise of joint j, given or estimated from the residuals of that joint's rows
//! (`σ̂_j² = Σ r_k² / (N_j − p N_j / N)`), first of OLS, then of WLS with the σ̂ of the pass
//! before (three reweighting passes). Solved through the normal equations (one matrix product,
//! Cholesky) while `cond(ΦᵀWᵀWΦ) < 1e12`, otherwise by the thin QR of the weighted Φ (faer,
//! blocked), `(ΦᵀWΦ)⁻¹ = R⁻¹ R⁻ᵀ`. A rank below p (relative tolerance 1e−10 on the diagonal of the
//! column-pivoted QR of the small R, which has Φ's rank and column geometry since RᵀR = ΦᵀWᵀWΦ)
//! is an error that names the parameters left without excitation, the columns the pivoting
//! puts last.

use faer::linalg::solvers::SolveLstsq;
use nalgebra::{DMatrix, DVector};

use crate::error::{check_len, EstimationError};

/// Reweighting passes of WLS with estimated σ.
const SIGMA_ITERATIONS: usize = 3;

/// Largest condition number of ΦᵀWᵀWΦ solved through the normal equations.
const NORMAL_EQUATIONS_CONDITION: f64 = 1e12;

/// Relative rank tolerance on the diagonal of R.
const RANK_TOLERANCE: f64 = 1e-10;

/// The stacked rows of an identification experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct RegressionData {
    names: Vec<String>,
    nv: usize,
    rows: Vec<f64>,
    y: Vec<f64>,
    samples: usize,
}

/// An estimate with its statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// β̂.
    pub values: DVector<f64>,
    /// Standard deviation of each entry of β̂.
    pub std: DVector<f64>,
    /// The noise σ_j per joint used (WLS) or estimated from the residuals (OLS).
    pub sigma: Vec<f64>,
    /// RMS residual per joint.
    pub residual_rms: Vec<f64>,
    /// Condition number of the (weighted) stacked regressor.
    pub condition_number: f64,
}

impl RegressionData {
    /// Empty data for parameters named `names` and nv joints.
    pub fn new(names: Vec<String>, nv: usize) -> Self {
        Self {
            names,
            nv,
            rows: Vec::new(),
            y: Vec::new(),
            samples: 0,
        }
    }

    /// Number of parameters (columns).
    pub fn columns(&self) -> usize {
        self.names.len()
    }

    /// Number of joints (rows per sample).
    pub fn joints(&self) -> usize {
        self.nv
    }

    /// `(ΦᵀWᵀWΦ, ΦᵀWᵀW y, yᵀWᵀW y)` for row weights per joint.
    ///
    /// # Errors
    /// [`EstimationError::TooFewSamples`] without data.
    pub(crate) fn normal_equations(
        &self,
        weights: &[f64],
    ) -> Result<(DMatrix<f64>, DVector<f64>, f64), EstimationError> {
        let p = self.names.len();
        if self.y.is_empty() {
            return Err(EstimationError::TooFewSamples {
                rows: 0,
                columns: p,
            });
        }
        let mut a = DMatrix::zeros(p, p);
        let mut b = DVector::zeros(p);
        let mut c = 0.0;
        for (i, &y) in self.y.iter().enumerate() {
            let w2 = weights[i % self.nv].powi(2);
            let row = &self.rows[i * p..(i + 1) * p];
            for r in 0..p {
                b[r] += w2 * row[r] * y;
                for s in 0..=r {
                    a[(r, s)] += w2 * row[r] * row[s];
                }
            }
            c += w2 * y * y;
        }
        for r in 0..p {
            for s in 0..r {
                a[(s, r)] = a[(r, s)];
            }
        }
        Ok((a, b, c))
    }

    /// RMS per joint of `Φ β − y` over the data (e.g. a validation set).
    ///
    /// # Errors
    /// `DimensionMismatch`.
    pub fn prediction_rms(&self, beta: &DVector<f64>) -> Result<Vec<f64>, EstimationError> {
        let p = self.names.len();
        check_len("parameters", p, beta.len())?;
        let residual: Vec<f64> = (0..self.y.len())
            .map(|i| (0..p).map(|j| self.rows[i * p + j] * beta[j]).sum::<f64>() - self.y[i])
            .collect();
        Ok(self.joint_rms(&residual))
    }

    /// Number of samples pushed.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Appends a sample: the regressor `y_rows` (nv × p) and the torques `tau` (nv).
    ///
    /// # Errors
    /// `DimensionMismatch`; [`EstimationError::NonFinite`] naming the sample.
    pub fn push(&mut self, y_rows: &DMatrix<f64>, tau: &[f64]) -> Result<(), EstimationError> {
        let p = self.names.len();
        check_len("regressor rows", self.nv, y_rows.nrows())?;
        check_len("regressor columns", p, y_rows.ncols())?;
        check_len("torques", self.nv, tau.len())?;
        if y_rows.iter().any(|x| !x.is_finite()) {
            return Err(EstimationError::NonFinite {
                sample: self.samples,
                what: "regressor",
            });
        }
        if tau.iter().any(|x| !x.is_finite()) {
            return Err(EstimationError::NonFinite {
                sample: self.samples,
                what: "torque",
            });
        }
        for i in 0..self.nv {
            self.rows.extend((0..p).map(|j| y_rows[(i, j)]));
        }
        self.y.extend_from_slice(tau);
        self.samples += 1;
        Ok(())
    }

    /// Ordinary least squares.
    ///
    /// # Errors
    /// [`EstimationError::TooFewSamples`], [`EstimationError::RankDeficient`].
    pub fn ordinary(&self) -> Result<Estimate, EstimationError> {
        let (values, var, cond, residual) = self.solve(&vec![1.0; self.nv])?;
        let (n, p) = (self.y.len(), self.names.len());
        let s2 = residual.iter().map(|r| r * r).sum::<f64>() / (n - p).max(1) as f64;
        let std = var.map(|v| (s2 * v).sqrt());
        Ok(Estimate {
            values,
            std,
            sigma: self.joint_sigma(&residual),
            residual_rms: self.joint_rms(&residual),
            condition_number: cond,
        })
    }

    /// Weighted least squares with the noise σ_j per joint `sigma`, or (`None`) with σ_j
    /// estimated from the OLS residuals.
    ///
    /// # Errors
    /// As [`Self::ordinary`]; `DimensionMismatch` or [`EstimationError::InvalidOption`] for
    /// σ (nv entries, finite and > 0).
    pub fn weighted(&self, sigma: Option<&[f64]>) -> Result<Estimate, EstimationError> {
        let sigma = match sigma {
            Some(s) => {
                check_len("sigma", self.nv, s.len())?;
                s.to_vec()
            }
            None => {
                // σ from the OLS residuals, then from the WLS residuals a few times (the OLS
                // fit lets a noisy joint's errors leak into the others' residuals).
                let mut sigma = self.ordinary()?.sigma;
                for _ in 0..SIGMA_ITERATIONS {
                    let w: Vec<f64> = sigma
                        .iter()
                        .map(|s| 1.0 / s.max(f64::MIN_POSITIVE))
                        .collect();
                    let (_, _, _, residual) = self.solve(&w)?;
                    sigma = self.joint_sigma(&residual);
                }
                sigma
            }
        };
        for &s in &sigma {
            if !(s.is_finite() && s > 0.0) {
                return Err(EstimationError::InvalidOption {
                    name: "sigma",
                    value: s,
                    reason: "must be finite and > 0",
                });
            }
        }
        let weights: Vec<f64> = sigma.iter().map(|s| 1.0 / s).collect();
        let (values, var, cond, residual) = self.solve(&weights)?;
        Ok(Estimate {
            values,
            std: var.map(f64::sqrt),
            sigma,
            residual_rms: self.joint_rms(&residual),
            condition_number: cond,
        })
    }

    /// β̂, diag (ΦᵀWᵀWΦ)⁻¹, the condition number of WΦ and the unweighted residuals, for
    /// row weights per joint.
    #[allow(clippy::type_complexity)]
    fn solve(
        &self,
        weights: &[f64],
    ) -> Result<(DVector<f64>, DVector<f64>, f64, Vec<f64>), EstimationError> {
        let (n, p) = (self.y.len(), self.names.len());
        if n < p || p == 0 {
            return Err(EstimationError::TooFewSamples {
                rows: n,
                columns: p,
            });
        }
        let w = |k: usize| weights[k % self.nv];
        let a = faer::Mat::<f64>::from_fn(n, p, |i, j| w(i) * self.rows[i * p + j]);
        let b = faer::Mat::<f64>::from_fn(n, 1, |i, _| w(i) * self.y[i]);
        // Fast path for well-conditioned data: the normal equations ΦᵀWᵀWΦ β = ΦᵀWᵀW y by one
        // matrix product (faer) and Cholesky, used while cond(ΦᵀWᵀWΦ) < 1e12 (cond Φ < 1e6,
        // so at least 4 of the 16 digits survive the squaring). Otherwise the thin QR below.
        let normal = a.transpose() * &a;
        let rhs = a.transpose() * &b;
        let an = DMatrix::from_fn(p, p, |i, j| normal[(i, j)]);
        let eig = an.clone().symmetric_eigenvalues();
        let (emax, emin) = (eig.max(), eig.min());
        if emin > 0.0 && emax / emin < NORMAL_EQUATIONS_CONDITION {
            if let Some(ch) = an.clone().cholesky() {
                let values = ch.solve(&DVector::from_fn(p, |i, _| rhs[(i, 0)]));
                let var = ch.inverse().diagonal();
                let residual = self.residual(&values);
                return Ok((values, var, (emax / emin).sqrt(), residual));
            }
        }
        // Thin QR of the weighted rows (blocked, unpivoted: the fast path for N ≫ p); the rank
        // and the unexcited columns from the pivoted QR of the small R, which has the rank and
        // the column geometry of Φ (RᵀR = ΦᵀWᵀWΦ).
        let qr = a.qr();
        let r = qr.R();
        let rm = DMatrix::from_fn(p, p, |i, j| if j >= i { r[(i, j)] } else { 0.0 });
        let small = faer::Mat::<f64>::from_fn(p, p, |i, j| rm[(i, j)]);
        let pivoted = small.col_piv_qr();
        let rp = pivoted.R();
        let r00 = rp[(0, 0)].abs();
        let rank = (0..p)
            .take_while(|&d| r00 > 0.0 && rp[(d, d)].abs() > RANK_TOLERANCE * r00)
            .count();
        if rank < p {
            let (forward, _) = pivoted.P().arrays();
            return Err(EstimationError::RankDeficient {
                rank,
                columns: p,
                directions: forward[rank..]
                    .iter()
                    .map(|&c| self.names[c].clone())
                    .collect(),
            });
        }
        let x = qr.solve_lstsq(&b);
        let values = DVector::from_fn(p, |i, _| x[(i, 0)]);
        // R⁻¹ (upper triangular) by back substitution; diag (ΦᵀWᵀWΦ)⁻¹ = row norms² of R⁻¹.
        let mut inv = DMatrix::<f64>::zeros(p, p);
        for c in 0..p {
            for i in (0..=c).rev() {
                let mut s = if i == c { 1.0 } else { 0.0 };
                for j in i + 1..=c {
                    s -= rm[(i, j)] * inv[(j, c)];
                }
                inv[(i, c)] = s / rm[(i, i)];
            }
        }
        let var = DVector::from_fn(p, |k, _| inv.row(k).norm_squared());
        let sv = rm.singular_values();
        let cond = sv.max() / sv.min();
        let residual = self.residual(&values);
        Ok((values, var, cond, residual))
    }

    /// `Φ β − y`, unweighted.
    fn residual(&self, values: &DVector<f64>) -> Vec<f64> {
        let p = self.names.len();
        (0..self.y.len())
            .map(|i| {
                (0..p)
                    .map(|j| self.rows[i * p + j] * values[j])
                    .sum::<f64>()
                    - self.y[i]
            })
            .collect()
    }

    fn joint_rms(&self, residual: &[f64]) -> Vec<f64> {
        (0..self.nv)
            .map(|j| {
                let r: Vec<f64> = residual.iter().skip(j).step_by(self.nv).copied().collect();
                (r.iter().map(|x| x * x).sum::<f64>() / r.len().max(1) as f64).sqrt()
            })
            .collect()
    }

    fn joint_sigma(&self, residual: &[f64]) -> Vec<f64> {
        let (n, p) = (residual.len() as f64, self.names.len() as f64);
        (0..self.nv)
            .map(|j| {
                let r: Vec<f64> = residual.iter().skip(j).step_by(self.nv).copied().collect();
                let nj = r.len() as f64;
                let dof = (nj - p * nj / n).max(1.0);
                (r.iter().map(|x| x * x).sum::<f64>() / dof).sqrt()
            })
            .collect()
    }
}
