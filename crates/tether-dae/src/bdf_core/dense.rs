//! Preallocated dense factorisations for the BDF correctors: LU with partial pivoting (the
//! iteration matrix of [`crate::BdfDae`] and [`crate::Bdf`]) and Householder QR (the constraint
//! Jacobian and the reduced least-squares matrix of [`crate::Odassl`]).
//!
//! Both wrap faer's low-level in-place kernels (`lu_in_place`, `qr_in_place`, block Householder
//! application) with `Par::Seq` and a scratch buffer sized once from the `*_scratch` twins, so
//! factorising and solving allocate nothing after [`DenseLu::new`] / [`DenseQr::new`].
//!
//! faer's LU does not report zero pivots; as LINPACK's `dgefa` (used by DASSL) we declare the
//! matrix singular at the first exactly zero (or non-finite) pivot: the BDF iteration matrix
//! `∂F/∂y + c_j ∂F/∂y'` is badly scaled by design (`c_j ~ 1/h`), so a relative test would
//! reject perfectly solvable systems. The QR takes a relative rank tolerance from the caller
//! (`|r_kk| ≤ tol·max|a|`), for constraint Jacobians whose rank is what matters.
//!
//! # Errors
//! `factor` returns `Err(pivot)` with the index of the first (numerically) zero pivot.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::householder;
use faer::linalg::lu::partial_pivoting::{factor as lu_factor, solve as lu_solve};
use faer::linalg::qr::no_pivoting::factor as qr_factor;
use faer::linalg::triangular_solve;
use faer::perm::PermRef;
use faer::{Conj, Mat, MatMut, MatRef, Par};

use super::corrector::SetupFailure;
use crate::SolverStats;

/// `n × n` LU factorisation `P A = L U` held in place.
pub(crate) struct DenseLu {
    lu: Mat<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    scratch: MemBuffer,
}

impl std::fmt::Debug for DenseLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DenseLu")
            .field("n", &self.lu.nrows())
            .finish_non_exhaustive()
    }
}

impl DenseLu {
    /// Workspace for `n × n` matrices.
    pub(crate) fn new(n: usize) -> Self {
        let req =
            lu_factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default()).or(
                lu_solve::solve_in_place_scratch::<usize, f64>(n, 1, Par::Seq),
            );
        Self {
            lu: Mat::zeros(n, n),
            perm: vec![0; n],
            perm_inv: vec![0; n],
            scratch: MemBuffer::new(req),
        }
    }

    /// The matrix to be factorised; write `A` here, then call [`DenseLu::factor`].
    pub(crate) fn matrix_mut(&mut self) -> MatMut<'_, f64> {
        self.lu.as_mut()
    }

    /// Factorises the matrix written through [`DenseLu::matrix_mut`] in place.
    ///
    /// # Errors
    /// `Err(pivot)`: the first numerically zero pivot.
    pub(crate) fn factor(&mut self) -> Result<(), usize> {
        let n = self.lu.nrows();
        for j in 0..n {
            for i in 0..n {
                if !self.lu[(i, j)].is_finite() {
                    return Err(j);
                }
            }
        }
        let stack = MemStack::new(&mut self.scratch);
        lu_factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        for i in 0..n {
            let u = self.lu[(i, i)];
            if !(u.abs() > 0.0 && u.is_finite()) {
                return Err(i);
            }
        }
        Ok(())
    }

    /// [`DenseLu::factor`] of a corrector's iteration matrix: counted in
    /// `stats.factorizations`, a zero pivot reported as [`SetupFailure::Singular`].
    ///
    /// # Errors
    /// [`SetupFailure::Singular`] with the first numerically zero pivot.
    pub(crate) fn factor_iteration_matrix(
        &mut self,
        stats: &mut SolverStats,
    ) -> Result<(), SetupFailure> {
        stats.factorizations += 1;
        self.factor()
            .map_err(|pivot| SetupFailure::Singular { pivot })
    }

    /// The Newton correction of the BDF correctors: writes `scale · A⁻¹ res` into `delta`
    /// (both of length `n`). Requires a successful [`DenseLu::factor`].
    pub(crate) fn scaled_solve(&mut self, res: &[f64], delta: &mut [f64], scale: f64) {
        delta.copy_from_slice(res);
        self.solve_in_place(delta);
        if scale != 1.0 {
            for d in delta.iter_mut() {
                *d *= scale;
            }
        }
    }

    /// Overwrites `rhs` (length `n`) with `A⁻¹ rhs`. Requires a successful [`DenseLu::factor`].
    pub(crate) fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        let perm = PermRef::new_checked(&self.perm, &self.perm_inv, n);
        let stack = MemStack::new(&mut self.scratch);
        lu_solve::solve_in_place(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            stack,
        );
    }
}

/// faer's product of a block of Householder reflectors (basis, factor) with a matrix, in place:
/// `Q x` or `Qᵀ x`.
type HouseholderProduct =
    fn(MatRef<'_, f64>, MatRef<'_, f64>, Conj, MatMut<'_, f64>, Par, &mut MemStack);

/// Householder QR `A = Q R` of a `rows × cols` matrix, `rows ≥ cols`, held in place.
pub(crate) struct DenseQr {
    a: Mat<f64>,
    coeff: Mat<f64>,
    scratch: MemBuffer,
}

impl std::fmt::Debug for DenseQr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DenseQr")
            .field("rows", &self.a.nrows())
            .field("cols", &self.a.ncols())
            .finish_non_exhaustive()
    }
}

impl DenseQr {
    /// Workspace for `rows × cols` matrices (`rows ≥ cols`), with `Qᵀ`/`Q` applied to blocks of
    /// up to `rhs_cols` columns.
    pub(crate) fn new(rows: usize, cols: usize, rhs_cols: usize) -> Self {
        let bs = qr_factor::recommended_block_size::<f64>(rows, cols).max(1);
        let rhs_cols = rhs_cols.max(1);
        let req = qr_factor::qr_in_place_scratch::<f64>(
            rows,
            cols,
            bs,
            Par::Seq,
            Default::default(),
        )
        .or(
            householder::apply_block_householder_sequence_transpose_on_the_left_in_place_scratch::<
                f64,
            >(rows, bs, rhs_cols),
        )
        .or(
            householder::apply_block_householder_sequence_on_the_left_in_place_scratch::<f64>(
                rows, bs, rhs_cols,
            ),
        );
        Self {
            a: Mat::zeros(rows, cols),
            coeff: Mat::zeros(bs, cols),
            scratch: MemBuffer::new(req),
        }
    }

    /// The matrix to be factorised.
    pub(crate) fn matrix_mut(&mut self) -> MatMut<'_, f64> {
        self.a.as_mut()
    }

    /// Factorises in place.
    ///
    /// # Errors
    /// `Err(k)`: `|r_kk| ≤ rank_tol·max|a|` (numerically rank deficient) or non-finite.
    pub(crate) fn factor(&mut self, rank_tol: f64) -> Result<(), usize> {
        let (rows, cols) = (self.a.nrows(), self.a.ncols());
        if cols == 0 {
            return Ok(());
        }
        let mut amax = 0.0_f64;
        for j in 0..cols {
            for i in 0..rows {
                let a = self.a[(i, j)];
                if !a.is_finite() {
                    return Err(j);
                }
                amax = amax.max(a.abs());
            }
        }
        let stack = MemStack::new(&mut self.scratch);
        qr_factor::qr_in_place(
            self.a.as_mut(),
            self.coeff.as_mut(),
            Par::Seq,
            stack,
            Default::default(),
        );
        let threshold = rank_tol * amax;
        for k in 0..cols {
            let r = self.a[(k, k)].abs();
            if r.is_nan() || r <= threshold {
                return Err(k);
            }
        }
        Ok(())
    }

    /// `x ← Qᵀ x` for a block `x` with `rows` rows.
    pub(crate) fn apply_qt(&mut self, x: MatMut<'_, f64>) {
        self.apply_householder(
            householder::apply_block_householder_sequence_transpose_on_the_left_in_place_with_conj,
            x,
        );
    }

    /// `x ← Q x` for a block `x` with `rows` rows.
    pub(crate) fn apply_q(&mut self, x: MatMut<'_, f64>) {
        self.apply_householder(
            householder::apply_block_householder_sequence_on_the_left_in_place_with_conj,
            x,
        );
    }

    /// `x ← Q x` or `x ← Qᵀ x`, as `product` forms it from the stored reflectors; nothing
    /// without columns (no reflectors).
    fn apply_householder(&mut self, product: HouseholderProduct, x: MatMut<'_, f64>) {
        if self.a.ncols() == 0 {
            return;
        }
        let stack = MemStack::new(&mut self.scratch);
        product(
            self.a.as_ref(),
            self.coeff.as_ref(),
            Conj::No,
            x,
            Par::Seq,
            stack,
        );
    }

    /// `x ← R⁻¹ x` (`x` of length `cols`).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) fn solve_r(&self, x: &mut [f64]) {
        let k = x.len();
        triangular_solve::solve_upper_triangular_in_place(
            self.a.as_ref().get(..k, ..k),
            MatMut::from_column_major_slice_mut(x, k, 1),
            Par::Seq,
        );
    }

    /// `x ← R⁻ᵀ x` (`x` of length `cols`).
    pub(crate) fn solve_rt(&self, x: &mut [f64]) {
        let k = x.len();
        triangular_solve::solve_lower_triangular_in_place(
            self.a.as_ref().get(..k, ..k).transpose(),
            MatMut::from_column_major_slice_mut(x, k, 1),
            Par::Seq,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_and_detects_singularity() {
        let mut lu = DenseLu::new(3);
        let a = [[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]];
        for i in 0..3 {
            for j in 0..3 {
                lu.matrix_mut()[(i, j)] = a[i][j];
            }
        }
        lu.factor().unwrap();
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for i in 0..3 {
            b[i] = (0..3).map(|j| a[i][j] * x[j]).sum();
        }
        lu.solve_in_place(&mut b);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
        let mut s = DenseLu::new(2);
        s.matrix_mut()[(0, 0)] = 1.0;
        s.matrix_mut()[(0, 1)] = 2.0;
        s.matrix_mut()[(1, 0)] = 2.0;
        s.matrix_mut()[(1, 1)] = 4.0;
        assert_eq!(s.factor(), Err(1));
        // Badly scaled but regular (a BDF matrix with c_j = 1e17): not declared singular.
        let mut b = DenseLu::new(2);
        b.matrix_mut()[(0, 0)] = 1e17;
        b.matrix_mut()[(1, 0)] = 1.0;
        b.matrix_mut()[(1, 1)] = 1.0;
        b.factor().unwrap();
        let mut r = [1e17, 2.0];
        b.solve_in_place(&mut r);
        assert!((r[0] - 1.0).abs() < 1e-15 && (r[1] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn qr_applies_q_and_solves_r() {
        let a = [[1.0, 2.0], [3.0, 4.0], [5.0, 7.0]];
        let mut qr = DenseQr::new(3, 2, 1);
        for i in 0..3 {
            for j in 0..2 {
                qr.matrix_mut()[(i, j)] = a[i][j];
            }
        }
        qr.factor(1e-12).unwrap();
        // Least squares for b in the range of A: recovers x exactly.
        let x = [0.5, -1.5];
        let mut b = [0.0; 3];
        for i in 0..3 {
            b[i] = a[i][0] * x[0] + a[i][1] * x[1];
        }
        let b0 = b;
        qr.apply_qt(MatMut::from_column_major_slice_mut(&mut b, 3, 1));
        assert!(b[2].abs() < 1e-13);
        let mut z = [b[0], b[1]];
        qr.solve_r(&mut z);
        assert!((z[0] - x[0]).abs() < 1e-13 && (z[1] - x[1]).abs() < 1e-13);
        qr.apply_q(MatMut::from_column_major_slice_mut(&mut b, 3, 1));
        for i in 0..3 {
            assert!((b[i] - b0[i]).abs() < 1e-13);
        }
        // Rᵀ R = Aᵀ A, so solving Rᵀ y = Aᵀ b then R x = y gives the normal equations' x.
        let mut y = [0.0; 2];
        for j in 0..2 {
            y[j] = (0..3).map(|i| a[i][j] * b0[i]).sum();
        }
        qr.solve_rt(&mut y);
        qr.solve_r(&mut y);
        assert!((y[0] - x[0]).abs() < 1e-12 && (y[1] - x[1]).abs() < 1e-12);
    }
}
