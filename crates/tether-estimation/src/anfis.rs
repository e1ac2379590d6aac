//! ANFIS: adaptive-network-based fuzzy inference (Jang, "ANFIS: adaptive-network-based fuzzy
//! inference system", IEEE SMC 23(3), 1993) — first-order Sugeno rules on a grid partition of
//! the inputs, trained by the hybrid rule.
//!
//! With n inputs and m membership functions per input there are R = mⁿ rules; rule i takes one
//! function per input. Layer by layer (Jang's §III):
//!
//! ```text
//! μ_kj(x_k)                     Gaussian exp(−½ ((x − c)/σ)²) or bell 1 / (1 + |(x − c)/a|^{2b})
//! w_i  = Π_k μ_k,j_i(k)(x_k)    firing strength;   w̄_i = w_i / Σ w
//! f(x) = Σ_i w̄_i (p_iᵀ x + r_i)
//! ```
//!
//! The output is linear in the consequents (p_i, r_i): the hybrid rule (§IV) solves them by
//! least squares with the premises fixed (forward pass), then moves the premises (c, σ or a, b,
//! c) down the gradient of `E = Σ (f − y)²` with the consequents fixed (backward pass), a step
//! of length κ along the normalised gradient; κ grows by 10 % after four reductions of E in a
//! row and shrinks by 10 % after two alternations (Jang's heuristic rules, §V). The network of
//! the epoch with the lowest training error is kept.

use faer::linalg::solvers::SolveLstsq;

use crate::error::{check_len, EstimationError};

/// The shape of the membership functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Membership {
    /// `exp(−½ ((x − c)/σ)²)`.
    Gaussian,
    /// Generalised bell `1 / (1 + |(x − c)/a|^{2b})`.
    Bell,
}

/// Training options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnfisOptions {
    /// Membership functions per input (≥ 2).
    pub memberships: usize,
    /// Their shape.
    pub kind: Membership,
    /// Epochs of the hybrid rule.
    pub epochs: usize,
    /// Initial step κ (in units of the input ranges).
    pub step: f64,
}

impl Default for AnfisOptions {
    fn default() -> Self {
        Self {
            memberships: 3,
            kind: Membership::Gaussian,
            epochs: 200,
            step: 0.01,
        }
    }
}

/// A trained network.
#[derive(Debug, Clone, PartialEq)]
pub struct Anfis {
    inputs: usize,
    memberships: usize,
    kind: Membership,
    /// Per input and function: (c, σ) or (c, a, b) as [c, width, shape].
    premise: Vec<[f64; 3]>,
    /// Per rule: p (n) then r.
    consequents: Vec<f64>,
}

/// The training errors.
#[derive(Debug, Clone, PartialEq)]
pub struct AnfisTraining {
    /// RMS training error after each epoch.
    pub rms: Vec<f64>,
    /// The epoch whose network is kept (0-based).
    pub best_epoch: usize,
}

impl Anfis {
    /// Trains a network on the samples `x` (each n inputs) and targets `y`.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`EstimationError::NonFinite`] naming the sample;
    /// [`EstimationError::InvalidOption`] for fewer than 2 functions, no inputs, a constant
    /// input or a step ≤ 0; [`EstimationError::TooFewSamples`] for fewer samples than
    /// consequent parameters.
    pub fn train(
        x: &[Vec<f64>],
        y: &[f64],
        options: &AnfisOptions,
    ) -> Result<(Self, AnfisTraining), EstimationError> {
        check_len("targets", x.len(), y.len())?;
        let n = x.first().map_or(0, Vec::len);
        let bad = |name, value, reason| EstimationError::InvalidOption {
            name,
            value,
            reason,
        };
        if n == 0 {
            return Err(bad("inputs", 0.0, "need at least one input"));
        }
        if options.memberships < 2 {
            return Err(bad(
                "memberships",
                options.memberships as f64,
                "need at least 2",
            ));
        }
        if !(options.step > 0.0 && options.step.is_finite()) {
            return Err(bad("step", options.step, "must be finite and > 0"));
        }
        for (k, (xs, ys)) in x.iter().zip(y).enumerate() {
            check_len("inputs of a sample", n, xs.len())?;
            if !ys.is_finite() || xs.iter().any(|v| !v.is_finite()) {
                return Err(EstimationError::NonFinite {
                    sample: k,
                    what: "ANFIS sample",
                });
            }
        }
        let m = options.memberships;
        let rules = m.pow(n as u32);
        let columns = rules * (n + 1);
        if x.len() < columns {
            return Err(EstimationError::TooFewSamples {
                rows: x.len(),
                columns,
            });
        }
        // Premises spread evenly over each input's range.
        let mut premise = Vec::with_capacity(n * m);
        let mut ranges = Vec::with_capacity(n);
        for k in 0..n {
            let lo = x.iter().map(|s| s[k]).fold(f64::INFINITY, f64::min);
            let hi = x.iter().map(|s| s[k]).fold(f64::NEG_INFINITY, f64::max);
            if hi <= lo {
                return Err(bad("input range", hi - lo, "an input is constant"));
            }
            ranges.push(hi - lo);
            let spacing = (hi - lo) / (m - 1) as f64;
            for j in 0..m {
                let c = lo + spacing * j as f64;
                premise.push(match options.kind {
                    Membership::Gaussian => [c, 0.5 * spacing, 0.0],
                    Membership::Bell => [c, 0.5 * spacing, 2.0],
                });
            }
        }
        let mut net = Self {
            inputs: n,
            memberships: m,
            kind: options.kind,
            premise,
            consequents: vec![0.0; columns],
        };
        let mut kappa = options.step * ranges.iter().fold(0.0f64, |a, b| a.max(*b));
        let mut history = Vec::with_capacity(options.epochs);
        let mut best = (f64::INFINITY, net.clone(), 0);
        let mut trend: Vec<i8> = Vec::new();
        for epoch in 0..options.epochs.max(1) {
            net.solve_consequents(x, y)?;
            let (rms, grad) = net.premise_gradient(x, y);
            history.push(rms);
            if rms < best.0 {
                best = (rms, net.clone(), epoch);
            }
            // Jang's step-size rules on the sequence of errors.
            if history.len() >= 2 {
                let k = history.len();
                trend.push(if history[k - 1] < history[k - 2] {
                    -1
                } else {
                    1
                });
                let t = trend.len();
                if t >= 4 && trend[t - 4..].iter().all(|&s| s < 0) {
                    kappa *= 1.1;
                    trend.clear();
                } else if t >= 4
                    && (trend[t - 4..] == [-1, 1, -1, 1] || trend[t - 4..] == [1, -1, 1, -1])
                {
                    kappa *= 0.9;
                    trend.clear();
                }
            }
            let norm = grad.iter().map(|g| g * g).sum::<f64>().sqrt();
            if norm == 0.0 || !norm.is_finite() {
                break;
            }
            for (p, g) in net.premise.iter_mut().flatten().zip(&grad) {
                *p -= kappa * g / norm;
            }
            for p in net.premise.iter_mut() {
                p[1] = p[1].abs().max(1e-6 * kappa);
                if net.kind == Membership::Bell {
                    p[2] = p[2].max(0.1);
                }
            }
        }
        let (_, mut kept, best_epoch) = best;
        kept.solve_consequents(x, y)?;
        Ok((
            kept,
            AnfisTraining {
                rms: history,
                best_epoch,
            },
        ))
    }

    /// The network's output at `x` (n inputs).
    ///
    /// # Errors
    /// `DimensionMismatch`; `NonFinite` for a non-finite input.
    pub fn predict(&self, x: &[f64]) -> Result<f64, EstimationError> {
        check_len("ANFIS inputs", self.inputs, x.len())?;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(EstimationError::NonFinite {
                sample: 0,
                what: "ANFIS input",
            });
        }
        let w = self.normalised_strengths(x);
        let n = self.inputs;
        Ok(w.iter()
            .enumerate()
            .map(|(i, wi)| {
                let c = &self.consequents[i * (n + 1)..(i + 1) * (n + 1)];
                wi * (c[n] + (0..n).map(|k| c[k] * x[k]).sum::<f64>())
            })
            .sum())
    }

    /// Number of rules mⁿ.
    pub fn rules(&self) -> usize {
        self.memberships.pow(self.inputs as u32)
    }

    fn membership(&self, p: &[f64; 3], x: f64) -> f64 {
        let z = (x - p[0]) / p[1];
        match self.kind {
            Membership::Gaussian => (-0.5 * z * z).exp(),
            Membership::Bell => 1.0 / (1.0 + (z * z).powf(p[2])),
        }
    }

    /// ∂μ/∂(c, width, shape) at x.
    fn membership_gradient(&self, p: &[f64; 3], x: f64) -> [f64; 3] {
        let (c, s) = (p[0], p[1]);
        let z = (x - c) / s;
        match self.kind {
            Membership::Gaussian => {
                let mu = (-0.5 * z * z).exp();
                [mu * z / s, mu * z * z / s, 0.0]
            }
            Membership::Bell => {
                let b = p[2];
                let z2 = z * z;
                if z2 == 0.0 {
                    return [0.0; 3];
                }
                let t = z2.powf(b);
                let mu = 1.0 / (1.0 + t);
                let common = mu * mu * t;
                // μ = 1/(1 + z^{2b}): ∂/∂c = 2b z^{2b}/(x − c) μ², ∂/∂a = 2b z^{2b}/a μ²,
                // ∂/∂b = −ln(z²) z^{2b} μ².
                [
                    2.0 * b * common / (x - c),
                    2.0 * b * common / s,
                    -z2.ln() * common,
                ]
            }
        }
    }

    /// The rule indices j_i(k): rule i's function on input k.
    fn rule_function(&self, rule: usize, input: usize) -> usize {
        (rule / self.memberships.pow(input as u32)) % self.memberships
    }

    fn normalised_strengths(&self, x: &[f64]) -> Vec<f64> {
        let m = self.memberships;
        let mut w: Vec<f64> = (0..self.rules())
            .map(|i| {
                (0..self.inputs)
                    .map(|k| self.membership(&self.premise[k * m + self.rule_function(i, k)], x[k]))
                    .product()
            })
            .collect();
        let total: f64 = w.iter().sum();
        if total > 0.0 {
            w.iter_mut().for_each(|v| *v /= total);
        }
        w
    }

    /// Least squares for the consequents with the premises fixed (minimum norm where the
    /// rows do not determine them).
    fn solve_consequents(&mut self, x: &[Vec<f64>], y: &[f64]) -> Result<(), EstimationError> {
        let n = self.inputs;
        let columns = self.rules() * (n + 1);
        let mut a = faer::Mat::<f64>::zeros(x.len(), columns);
        for (s, xs) in x.iter().enumerate() {
            for (i, wi) in self.normalised_strengths(xs).iter().enumerate() {
                for k in 0..n {
                    a[(s, i * (n + 1) + k)] = wi * xs[k];
                }
                a[(s, i * (n + 1) + n)] = *wi;
            }
        }
        let b = faer::Mat::<f64>::from_fn(x.len(), 1, |i, _| y[i]);
        let sol = a.col_piv_qr().solve_lstsq(&b);
        for c in 0..columns {
            self.consequents[c] = sol[(c, 0)];
        }
        if self.consequents.iter().any(|v| !v.is_finite()) {
            return Err(EstimationError::NonFinite {
                sample: 0,
                what: "ANFIS consequents",
            });
        }
        Ok(())
    }

    /// RMS error and ∂E/∂(premises) with the consequents fixed.
    fn premise_gradient(&self, x: &[Vec<f64>], y: &[f64]) -> (f64, Vec<f64>) {
        let (n, m) = (self.inputs, self.memberships);
        let mut grad = vec![0.0; self.premise.len() * 3];
        let mut sum_sq = 0.0;
        for (xs, &ys) in x.iter().zip(y) {
            let mu: Vec<f64> = (0..n * m)
                .map(|km| self.membership(&self.premise[km], xs[km / m]))
                .collect();
            let w: Vec<f64> = (0..self.rules())
                .map(|i| {
                    (0..n)
                        .map(|k| mu[k * m + self.rule_function(i, k)])
                        .product()
                })
                .collect();
            let total: f64 = w.iter().sum();
            if total <= 0.0 {
                continue;
            }
            let fi: Vec<f64> = (0..self.rules())
                .map(|i| {
                    let c = &self.consequents[i * (n + 1)..(i + 1) * (n + 1)];
                    c[n] + (0..n).map(|k| c[k] * xs[k]).sum::<f64>()
                })
                .collect();
            let f: f64 = w.iter().zip(&fi).map(|(a, b)| a * b).sum::<f64>() / total;
            let e = f - ys;
            sum_sq += e * e;
            // ∂f/∂μ_kj = Σ_{i uses (k, j)} (f_i − f) w_i / (μ_kj Σ w).
            for km in 0..n * m {
                let (k, j) = (km / m, km % m);
                if mu[km] == 0.0 {
                    continue;
                }
                let df_dmu: f64 = (0..self.rules())
                    .filter(|&i| self.rule_function(i, k) == j)
                    .map(|i| (fi[i] - f) * w[i])
                    .sum::<f64>()
                    / (mu[km] * total);
                let dmu = self.membership_gradient(&self.premise[km], xs[k]);
                for q in 0..3 {
                    grad[km * 3 + q] += 2.0 * e * df_dmu * dmu[q];
                }
            }
        }
        ((sum_sq / x.len() as f64).sqrt(), grad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∂E/∂(premises) of the backward pass against central differences of E.
    #[test]
    fn the_premise_gradient_matches_differences() {
        let x: Vec<Vec<f64>> = (0..40)
            .map(|k| vec![(k as f64 * 0.37).sin() * 3.0, (k as f64 * 0.91).cos() * 2.0])
            .collect();
        let y: Vec<f64> = x.iter().map(|s| (s[0] * s[1]).sin()).collect();
        for kind in [Membership::Gaussian, Membership::Bell] {
            let options = AnfisOptions {
                memberships: 2,
                kind,
                epochs: 3,
                step: 0.01,
            };
            let (net, _) = Anfis::train(&x, &y, &options).unwrap();
            let (_, grad) = net.premise_gradient(&x, &y);
            let energy = |n: &Anfis| {
                x.iter()
                    .zip(&y)
                    .map(|(s, t)| (n.predict(s).unwrap() - t).powi(2))
                    .sum::<f64>()
            };
            let count = if kind == Membership::Bell { 3 } else { 2 };
            for km in 0..net.premise.len() {
                for q in 0..count {
                    let h = 1e-6;
                    let (mut up, mut down) = (net.clone(), net.clone());
                    up.premise[km][q] += h;
                    down.premise[km][q] -= h;
                    let numeric = (energy(&up) - energy(&down)) / (2.0 * h);
                    let g = grad[km * 3 + q];
                    assert!(
                        (g - numeric).abs() < 1e-6 * (1.0 + numeric.abs()),
                        "{kind:?} {km} {q}: {g} {numeric}"
                    );
                }
            }
        }
    }
}
