//! Minimum-norm multipliers from a singular Schur complement `S = G M⁻¹ Gᵀ`.
//!
//! The pivoted Cholesky factorisation gives `P S Pᵀ = L Lᵀ` with `L = [L₁₁; L₂₁]` of `r`
//! columns, `r` the numerical rank (`L₁₁` r × r lower triangular). In the permuted order
//!
//! ```text
//! basic solution      x_b = [L₁₁⁻ᵀ L₁₁⁻¹ y₁; 0]               (y = P r)
//! null space of S     N = [−L₁₁⁻ᵀ L₂₁ᵀ; I]                     (m × (m − r))
//! minimum norm        x = x_b − N (NᵀN)⁻¹ Nᵀ x_b
//! ```
//!
//! The null space of `S` is that of `Gᵀ`, so every solution gives the same `Gᵀ λ` and the same
//! `v̇`; the minimum-norm `λ` is the pseudo-inverse solution (the least-squares multipliers,
//! equal for rows that act alike). The permutation is orthogonal, so the norm is the same in
//! both orders. Allocation: none (buffers of the workspace).

use super::MechanicalWorkspace;

/// What the saddle-point solve does when `G` is rank deficient (pivot of the Schur complement
/// below the rank tolerance).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RankDeficiency {
    /// [`crate::DaeError::RankDeficientConstraints`] (the default): dependent constraints are a
    /// modelling error to fix at set-up.
    #[default]
    Error,
    /// Minimum-norm (least-squares) multipliers: for constraints that lose rank at isolated
    /// singular configurations only (a closed chain passing a singular configuration); the
    /// accelerations stay unique there, the multipliers are the pseudo-inverse solution.
    LeastSquares,
}

impl MechanicalWorkspace {
    /// The basis `N` of the null space of the singular factor (permuted order) and the
    /// Cholesky factor of `NᵀN`, from the first `rank` columns of the pivoted factor.
    pub(super) fn null_space(&mut self) {
        let (m, r) = (self.m, self.rank);
        let k = m - r;
        for j in 0..k {
            // Column j: top = −L₁₁⁻ᵀ (row r + j of L₂₁)ᵀ, bottom = e_j.
            for i in 0..r {
                self.tmp2_m[i] = -self.schur[(r + j, i)];
            }
            self.back_solve(r);
            for i in 0..r {
                self.null_basis[(i, j)] = self.tmp2_m[i];
            }
            for i in 0..k {
                self.null_basis[(r + i, j)] = if i == j { 1.0 } else { 0.0 };
            }
        }
        // NᵀN = I + TᵀT (T the top block) is symmetric positive definite: plain Cholesky.
        for a in 0..k {
            for b in 0..=a {
                let mut s = 0.0;
                for i in 0..m {
                    s += self.null_basis[(i, a)] * self.null_basis[(i, b)];
                }
                self.null_gram[(a, b)] = s;
            }
        }
        for j in 0..k {
            let mut d = self.null_gram[(j, j)];
            for p in 0..j {
                d -= self.null_gram[(j, p)] * self.null_gram[(j, p)];
            }
            let d = d.sqrt();
            self.null_gram[(j, j)] = d;
            for i in j + 1..k {
                let mut s = self.null_gram[(i, j)];
                for p in 0..j {
                    s -= self.null_gram[(i, p)] * self.null_gram[(j, p)];
                }
                self.null_gram[(i, j)] = s / d;
            }
        }
    }

    /// `tmp2_m[..r] ← L₁₁⁻ᵀ tmp2_m[..r]`.
    fn back_solve(&mut self, r: usize) {
        for i in (0..r).rev() {
            let mut s = self.tmp2_m[i];
            for p in i + 1..r {
                s -= self.schur[(p, i)] * self.tmp2_m[p];
            }
            self.tmp2_m[i] = s / self.schur[(i, i)];
        }
    }

    /// `x ← S⁺ x`, the minimum-norm solution of `S λ = x` (module documentation).
    pub(super) fn solve_schur_least_squares(&mut self, x: &mut [f64]) {
        let (m, r) = (self.m, self.rank);
        let k = m - r;
        // y = P x; basic solution in tmp2_m.
        for i in 0..m {
            self.tmp2_m[i] = x[self.perm[i]];
        }
        for i in 0..r {
            let mut s = self.tmp2_m[i];
            for p in 0..i {
                s -= self.schur[(i, p)] * self.tmp2_m[p];
            }
            self.tmp2_m[i] = s / self.schur[(i, i)];
        }
        self.back_solve(r);
        for i in r..m {
            self.tmp2_m[i] = 0.0;
        }
        // c = (NᵀN)⁻¹ Nᵀ x_b, kept in x[..k] (x is rewritten below).
        for j in 0..k {
            x[j] = (0..m)
                .map(|i| self.null_basis[(i, j)] * self.tmp2_m[i])
                .sum();
        }
        for i in 0..k {
            let mut s = x[i];
            for p in 0..i {
                s -= self.null_gram[(i, p)] * x[p];
            }
            x[i] = s / self.null_gram[(i, i)];
        }
        for i in (0..k).rev() {
            let mut s = x[i];
            for p in i + 1..k {
                s -= self.null_gram[(p, i)] * x[p];
            }
            x[i] = s / self.null_gram[(i, i)];
        }
        for i in 0..m {
            let correction: f64 = (0..k).map(|j| self.null_basis[(i, j)] * x[j]).sum();
            self.tmp2_m[i] -= correction;
        }
        for i in 0..m {
            x[self.perm[i]] = self.tmp2_m[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;

    /// A tiny system with two equal constraint rows: `S` of rank 1, the minimum-norm
    /// multipliers split the load equally, and the accelerations equal those of one row.
    struct Twice;

    impl crate::MechanicalSystem for Twice {
        fn n(&self) -> usize {
            2
        }
        fn m(&self) -> usize {
            2
        }
        fn mass_matrix(
            &mut self,
            _: f64,
            _: &[f64],
            mut mass: faer::MatMut<'_, f64>,
        ) -> crate::EvalResult {
            mass.copy_from(Mat::<f64>::from_fn(2, 2, |i, j| {
                [[2.0, 0.3], [0.3, 1.0]][i][j]
            }));
            Ok(())
        }
        fn forces(&mut self, _: f64, _: &[f64], _: &[f64], f: &mut [f64]) -> crate::EvalResult {
            f.copy_from_slice(&[1.0, -2.0]);
            Ok(())
        }
        fn constraint(&mut self, _: f64, q: &[f64], phi: &mut [f64]) -> crate::EvalResult {
            phi.fill(q[0] + 2.0 * q[1]);
            Ok(())
        }
        fn constraint_jacobian(
            &mut self,
            _: f64,
            _: &[f64],
            mut g: faer::MatMut<'_, f64>,
        ) -> crate::EvalResult {
            for i in 0..2 {
                g[(i, 0)] = 1.0;
                g[(i, 1)] = 2.0;
            }
            Ok(())
        }
        fn gamma(&mut self, _: f64, _: &[f64], _: &[f64], gamma: &mut [f64]) -> crate::EvalResult {
            gamma.fill(0.5);
            Ok(())
        }
    }

    #[test]
    fn duplicated_rows_get_equal_minimum_norm_multipliers() {
        let mut system = Twice;
        let mut ws = MechanicalWorkspace::new(2, 2);
        let (mut vdot, mut lambda) = ([0.0; 2], [0.0; 2]);
        let mut solve = |ws: &mut MechanicalWorkspace| {
            ws.accelerations(
                &mut system,
                0.0,
                &[0.0; 2],
                &[0.0; 2],
                None,
                &mut vdot,
                &mut lambda,
            )
        };
        assert!(matches!(
            solve(&mut ws),
            Err(crate::DaeError::RankDeficientConstraints { rows: 2, rank: 1 })
        ));
        ws.set_rank_deficiency(RankDeficiency::LeastSquares);
        solve(&mut ws).unwrap();
        assert_eq!((ws.rank(), ws.counts.rank_deficient_factorizations), (1, 1));
        // One row alone: M a − g μ = f, g a = γ, μ its multiplier (2 × 2 by hand).
        let (m, g, f, gamma) = ([[2.0, 0.3], [0.3, 1.0]], [1.0, 2.0], [1.0, -2.0], 0.5);
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let minv = |x: [f64; 2]| {
            [
                (m[1][1] * x[0] - m[0][1] * x[1]) / det,
                (m[0][0] * x[1] - m[1][0] * x[0]) / det,
            ]
        };
        let dot = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
        let mu = (gamma - dot(g, minv(f))) / dot(g, minv(g));
        let a = minv([f[0] + g[0] * mu, f[1] + g[1] * mu]);
        assert!((vdot[0] - a[0]).abs() < 1e-14 && (vdot[1] - a[1]).abs() < 1e-14);
        // Sign convention of `accelerations`: the multiplier vector solves [M Gᵀ; G 0][a; −λ].
        let split = mu / 2.0;
        assert!(
            (lambda[0] - split).abs() < 1e-14 && (lambda[1] - split).abs() < 1e-14,
            "{lambda:?} against {split}"
        );
    }
}
