//! Checked callback evaluation and finite-difference Jacobians.
//!
//! **ODE Jacobian** `J = ∂f/∂y` of an [`OdeSystem`], one column per extra `f` evaluation
//! (forward differences):
//!
//! ```text
//! J e_j ≈ ( f(t, y + δ_j e_j) − f(t, y) ) / δ_j,     δ_j = sqrt(ε) · max(|y_j|, 1 / w_j)
//! ```
//!
//! with `w_j` the error weight of component `j` (see [`crate::norm`]), i.e. the increment is a
//! relative perturbation `sqrt(ε)|y_j|` for large components and is kept above the noise level
//! `sqrt(ε)·(atol_j + rtol|y_j|)` for small ones (LSODE `prepj`, Hindmarsh 1983, and IDA's
//! `idaDlsDenseDQJac`, Hindmarsh et al. 2005, §2.1). `δ_j` is rounded to the exactly
//! representable difference `(y_j + δ_j) − y_j`.
//!
//! **DAE iteration matrix** `∂F/∂y + α ∂F/∂y'` of an [`ImplicitDae`] as in IDA
//! (`idaDlsDenseDQJac`): perturbing `y_j` by `δ_j` and `y'_j` by `α δ_j` together gives column `j`
//! in one residual evaluation, with `δ_j = sqrt(ε)·max(|y_j|, |h y'_j|, 1/w_j)` signed like
//! `h y'_j`.
//!
//! Shapes: `y`, `f0`, `weights` have length `n`; `jac` is `n × n` (any strides). The
//! [`FdJacobian`] owns two length-`n` buffers allocated once in [`FdJacobian::new`]; a call
//! allocates nothing. Each call counts its `n` evaluations into `SolverStats::f_evals` and into
//! `SolverStats::fd_evals`, and one `SolverStats::jac_evals` (callers must not count the
//! Jacobian again).
//!
//! # Errors
//! A failing callback gives [`DaeError::Callback`], a NaN/∞ in its output
//! [`DaeError::NonFinite`] (with the component, `t` and the step size `h` being attempted), a
//! wrongly sized argument [`DaeError::DimensionMismatch`].

use faer::{MatMut, MatRef};

use crate::norm::first_non_finite;
use crate::{DaeError, EvalResult, ImplicitDae, OdeSystem, SolverStats};

/// Evaluates `dy = f(t, y)`, counts one `f_evals`, and checks the result for NaN/∞.
///
/// `h` is the step size being attempted (reported in errors).
///
/// # Errors
/// [`DaeError::Callback`] if the callback fails, [`DaeError::NonFinite`] naming the first
/// non-finite component of `dy`.
pub fn eval_rhs<P: OdeSystem + ?Sized>(
    problem: &mut P,
    t: f64,
    y: &[f64],
    dy: &mut [f64],
    h: f64,
    stats: &mut SolverStats,
) -> Result<(), DaeError> {
    stats.f_evals += 1;
    let result = problem.rhs(t, y, dy);
    check_callback("rhs", result, dy, t, h)
}

/// Evaluates `res = F(t, y, y')`, counts one `f_evals`, and checks the result for NaN/∞.
///
/// # Errors
/// As [`eval_rhs`], with callback name `"residual"`.
pub fn eval_residual<D: ImplicitDae + ?Sized>(
    dae: &mut D,
    t: f64,
    y: &[f64],
    yp: &[f64],
    res: &mut [f64],
    h: f64,
    stats: &mut SolverStats,
) -> Result<(), DaeError> {
    stats.f_evals += 1;
    let result = dae.residual(t, y, yp, res);
    check_callback("residual", result, res, t, h)
}

/// The failure of the callback `callback` called at `t`, if `result` is one, as
/// [`DaeError::Callback`].
pub(crate) fn callback_result(
    callback: &'static str,
    t: f64,
    result: EvalResult,
) -> Result<(), DaeError> {
    result.map_err(|source| DaeError::Callback {
        callback,
        t,
        source,
    })
}

/// The outcome of the evaluation of `callback` at `t` that returned `result` and wrote
/// `output`: its failure as [`DaeError::Callback`], else the first NaN/∞ of `output` as
/// [`DaeError::NonFinite`] (with the attempted step `h`).
pub(crate) fn check_callback(
    callback: &'static str,
    result: EvalResult,
    output: &[f64],
    t: f64,
    h: f64,
) -> Result<(), DaeError> {
    callback_result(callback, t, result)?;
    match first_non_finite(output) {
        Some(component) => Err(DaeError::NonFinite {
            callback,
            component,
            t,
            h,
        }),
        None => Ok(()),
    }
}

/// As [`check_callback`] for a callback that wrote the matrix `m` (the component of a NaN/∞ is
/// `row + nrows·col`).
pub(crate) fn check_matrix_callback(
    callback: &'static str,
    result: EvalResult,
    m: MatRef<'_, f64>,
    t: f64,
    h: f64,
) -> Result<(), DaeError> {
    callback_result(callback, t, result)?;
    finite_matrix(callback, m, t, h)
}

/// The first NaN/∞ of the matrix `m` written by `callback` as [`DaeError::NonFinite`]
/// (component `row + nrows·col`, attempted step `h`).
pub(crate) fn finite_matrix(
    callback: &'static str,
    m: MatRef<'_, f64>,
    t: f64,
    h: f64,
) -> Result<(), DaeError> {
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            if !m[(i, j)].is_finite() {
                return Err(DaeError::NonFinite {
                    callback,
                    component: i + m.nrows() * j,
                    t,
                    h,
                });
            }
        }
    }
    Ok(())
}

/// As [`check_matrix_callback`] for an analytic derivative callback (`jacobian`,
/// `jacobian_parts`, `iteration_matrix`, `constraint_jacobian`): a failure whose cause is a
/// [`DaeError::DerivativeMismatch`] or [`DaeError::NonFinite`] (the mechanical formulations
/// report a wrong or non-finite derivative hook so) is returned as that error, naming the hook;
/// any other failure is [`DaeError::Callback`].
pub(crate) fn check_derivative_callback(
    callback: &'static str,
    result: EvalResult,
    m: MatRef<'_, f64>,
    t: f64,
    h: f64,
) -> Result<(), DaeError> {
    if let Err(e) = &result {
        if let Some(inner @ (DaeError::DerivativeMismatch { .. } | DaeError::NonFinite { .. })) =
            e.cause().downcast_ref::<DaeError>()
        {
            return Err(inner.clone());
        }
    }
    check_matrix_callback(callback, result, m, t, h)
}

/// Workspace for finite-difference Jacobians of size `n` (allocated once).
#[derive(Debug, Clone)]
pub struct FdJacobian {
    y_pert: Vec<f64>,
    yp_pert: Vec<f64>,
    f_pert: Vec<f64>,
}

fn check_len(what: &'static str, expected: usize, got: usize) -> Result<(), DaeError> {
    if expected == got {
        Ok(())
    } else {
        Err(DaeError::DimensionMismatch {
            what,
            expected,
            got,
        })
    }
}

/// Column `j` of a forward-difference Jacobian: `(f_pert − f0) / inc`.
fn difference_column(f_pert: &[f64], f0: &[f64], inc: f64, jac: &mut MatMut<'_, f64>, j: usize) {
    let inv = 1.0 / inc;
    for i in 0..f0.len() {
        jac[(i, j)] = (f_pert[i] - f0[i]) * inv;
    }
}

/// `(y + δ) − y` with a fallback when the increment is lost in rounding.
fn representable_increment(yj: f64, inc: f64) -> f64 {
    let d = (yj + inc) - yj;
    if d != 0.0 {
        d
    } else {
        inc
    }
}

impl FdJacobian {
    /// Workspace for systems of dimension `n`.
    pub fn new(n: usize) -> Self {
        Self {
            y_pert: vec![0.0; n],
            yp_pert: vec![0.0; n],
            f_pert: vec![0.0; n],
        }
    }

    /// The dimension this workspace was built for.
    pub fn dim(&self) -> usize {
        self.y_pert.len()
    }

    /// Checks that every named vector has this workspace's length `n` and `jac` is `n × n`
    /// (in this order); returns `n`.
    fn check_shapes(
        &self,
        vectors: &[(&'static str, &[f64])],
        jac: &MatMut<'_, f64>,
    ) -> Result<usize, DaeError> {
        let n = self.dim();
        for &(what, v) in vectors {
            check_len(what, n, v.len())?;
        }
        check_len("jac rows", n, jac.nrows())?;
        check_len("jac cols", n, jac.ncols())?;
        Ok(n)
    }

    /// Writes the forward-difference approximation of `∂f/∂y (t, y)` into `jac` (`n × n`), given
    /// `f0 = f(t, y)` and the error weights `weights` at `y`. `h` is the current step size (for
    /// error reports only). Costs `n` right-hand-side evaluations.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn ode_jacobian<P: OdeSystem + ?Sized>(
        &mut self,
        problem: &mut P,
        t: f64,
        y: &[f64],
        f0: &[f64],
        weights: &[f64],
        h: f64,
        mut jac: MatMut<'_, f64>,
        stats: &mut SolverStats,
    ) -> Result<(), DaeError> {
        let n = self.check_shapes(&[("y", y), ("f0", f0), ("weights", weights)], &jac)?;
        let srur = f64::EPSILON.sqrt();
        stats.jac_evals += 1;
        self.y_pert.copy_from_slice(y);
        for j in 0..n {
            let yj = y[j];
            let inc = representable_increment(yj, srur * yj.abs().max(1.0 / weights[j]));
            self.y_pert[j] = yj + inc;
            stats.fd_evals += 1;
            let r = eval_rhs(problem, t, &self.y_pert, &mut self.f_pert, h, stats);
            self.y_pert[j] = yj;
            r?;
            difference_column(&self.f_pert, f0, inc, &mut jac, j);
        }
        Ok(())
    }

    /// Writes the finite-difference iteration matrix `∂F/∂y + α ∂F/∂y'` at `(t, y, y')` into
    /// `jac` (`n × n`), given `res0 = F(t, y, y')`, the error weights at `y` and the step size `h`
    /// (which enters the increment as in IDA). Costs `n` residual evaluations.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn dae_iteration_matrix<D: ImplicitDae + ?Sized>(
        &mut self,
        dae: &mut D,
        t: f64,
        y: &[f64],
        yp: &[f64],
        res0: &[f64],
        alpha: f64,
        weights: &[f64],
        h: f64,
        mut jac: MatMut<'_, f64>,
        stats: &mut SolverStats,
    ) -> Result<(), DaeError> {
        let vectors = [("y", y), ("yp", yp), ("res0", res0), ("weights", weights)];
        let n = self.check_shapes(&vectors, &jac)?;
        let srur = f64::EPSILON.sqrt();
        stats.jac_evals += 1;
        self.y_pert.copy_from_slice(y);
        self.yp_pert.copy_from_slice(yp);
        for j in 0..n {
            let (yj, ypj) = (y[j], yp[j]);
            let hyp = h * ypj;
            let mut inc = srur * yj.abs().max(hyp.abs()).max(1.0 / weights[j]);
            if hyp < 0.0 {
                inc = -inc;
            }
            let inc = representable_increment(yj, inc);
            self.y_pert[j] = yj + inc;
            self.yp_pert[j] = ypj + alpha * inc;
            stats.fd_evals += 1;
            let r = eval_residual(
                dae,
                t,
                &self.y_pert,
                &self.yp_pert,
                &mut self.f_pert,
                h,
                stats,
            );
            self.y_pert[j] = yj;
            self.yp_pert[j] = ypj;
            r?;
            difference_column(&self.f_pert, res0, inc, &mut jac, j);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::norm::error_weights;
    use crate::EvalResult;
    use faer::Mat;

    /// f(y) = (y0² y1, sin y1 + 3 y0); J = [[2 y0 y1, y0²], [3, cos y1]].
    struct Nonlinear;
    impl OdeSystem for Nonlinear {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> EvalResult {
            dy[0] = y[0] * y[0] * y[1];
            dy[1] = y[1].sin() + 3.0 * y[0];
            Ok(())
        }
    }

    /// F = (y0' − y1 y0, y0 + y1²); ∂F/∂y + α ∂F/∂y' = [[α − y1, −y0], [1, 2 y1]].
    struct SmallDae;
    impl ImplicitDae for SmallDae {
        fn dim(&self) -> usize {
            2
        }
        fn residual(&mut self, _t: f64, y: &[f64], yp: &[f64], r: &mut [f64]) -> EvalResult {
            r[0] = yp[0] - y[1] * y[0];
            r[1] = y[0] + y[1] * y[1];
            Ok(())
        }
    }

    /// The error weights at `y` (rtol 1e-6, atol 1e-8), a 2 × 2 Jacobian and the workspace.
    fn workspace(y: &[f64; 2]) -> ([f64; 2], Mat<f64>, FdJacobian) {
        let mut w = [0.0; 2];
        error_weights(y, 1e-6, 1e-8, None, &mut w);
        (w, Mat::<f64>::zeros(2, 2), FdJacobian::new(2))
    }

    #[test]
    fn ode_fd_jacobian_matches_analytic_to_sqrt_eps() {
        let y = [1.3, -0.7];
        let mut f0 = [0.0; 2];
        let mut stats = SolverStats::default();
        eval_rhs(&mut Nonlinear, 0.0, &y, &mut f0, 0.1, &mut stats).unwrap();
        let (w, mut jac, mut fd) = workspace(&y);
        fd.ode_jacobian(
            &mut Nonlinear,
            0.0,
            &y,
            &f0,
            &w,
            0.1,
            jac.as_mut(),
            &mut stats,
        )
        .unwrap();
        let exact = [[2.0 * y[0] * y[1], y[0] * y[0]], [3.0, y[1].cos()]];
        for i in 0..2 {
            for j in 0..2 {
                assert!((jac[(i, j)] - exact[i][j]).abs() < 1e-6, "({i},{j})");
            }
        }
        assert_eq!(stats.f_evals, 3);
        assert_eq!(stats.fd_evals, 2);
        assert_eq!(stats.jac_evals, 1);
    }

    #[test]
    fn dae_fd_iteration_matrix_matches_analytic() {
        let y = [0.4, 1.1];
        let yp = [0.2, -0.5];
        let alpha = 250.0;
        let mut r0 = [0.0; 2];
        let mut stats = SolverStats::default();
        eval_residual(&mut SmallDae, 0.0, &y, &yp, &mut r0, 0.01, &mut stats).unwrap();
        let (w, mut jac, mut fd) = workspace(&y);
        fd.dae_iteration_matrix(
            &mut SmallDae,
            0.0,
            &y,
            &yp,
            &r0,
            alpha,
            &w,
            0.01,
            jac.as_mut(),
            &mut stats,
        )
        .unwrap();
        let exact = [[alpha - y[1], -y[0]], [1.0, 2.0 * y[1]]];
        for i in 0..2 {
            for j in 0..2 {
                let tol = 1e-6 * (1.0 + exact[i][j].abs());
                assert!((jac[(i, j)] - exact[i][j]).abs() < tol, "({i},{j})");
            }
        }
        assert_eq!(stats.f_evals, 3);
    }

    #[test]
    fn non_finite_rhs_reports_component_and_time() {
        struct Bad;
        impl OdeSystem for Bad {
            fn dim(&self) -> usize {
                3
            }
            fn rhs(&mut self, _t: f64, _y: &[f64], dy: &mut [f64]) -> EvalResult {
                dy.copy_from_slice(&[1.0, 2.0, f64::NAN]);
                Ok(())
            }
        }
        let mut dy = [0.0; 3];
        let mut stats = SolverStats::default();
        let err = eval_rhs(&mut Bad, 2.5, &[0.0; 3], &mut dy, 0.25, &mut stats).unwrap_err();
        match err {
            DaeError::NonFinite {
                component, t, h, ..
            } => {
                assert_eq!((component, t, h), (2, 2.5, 0.25));
            }
            other => panic!("unexpected {other:?}"),
        }
        let mut fd = FdJacobian::new(2);
        let mut jac = Mat::<f64>::zeros(3, 2);
        let e = fd
            .ode_jacobian(
                &mut Nonlinear,
                0.0,
                &[1.0, 1.0],
                &[0.0; 2],
                &[1.0; 2],
                0.1,
                jac.as_mut(),
                &mut stats,
            )
            .unwrap_err();
        assert!(matches!(
            e,
            DaeError::DimensionMismatch {
                what: "jac rows",
                ..
            }
        ));
    }
}
