//! The M-weighted Gauss–Newton projection of [`MechanicalWorkspace`] onto the position and
//! velocity constraint manifolds, and the constraint residuals it is measured by (method in the
//! parent module's documentation: Hairer, Lubich & Wanner, *Geometric Numerical Integration*,
//! §IV.4; Eich 1993).

use super::{
    callback_error, check_finite, check_len, max_abs, MechanicalWorkspace, ProjectionOptions,
    ProjectionReport,
};
use crate::{DaeError, MechanicalSystem, SolverStats};

impl MechanicalWorkspace {
    /// Writes `Φ(t, q)` (m) and `G v + Φ_t` (m).
    ///
    /// # Errors
    /// Callback failures and wrong lengths.
    pub fn constraint_residuals<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
        phi: &mut [f64],
        velocity_residual: &mut [f64],
    ) -> Result<(), DaeError> {
        check_len("q", q, self.n)?;
        check_len("v", v, self.n)?;
        check_len("phi", phi, self.m)?;
        check_len("velocity_residual", velocity_residual, self.m)?;
        if system
            .constraint_residuals(t, q, v, phi, velocity_residual)
            .map_err(|e| callback_error("constraint_residuals", t, e))?
        {
            return Ok(());
        }
        system
            .constraint(t, q, phi)
            .map_err(|e| callback_error("constraint", t, e))?;
        system
            .constraint_jacobian(t, q, self.g.as_mut())
            .map_err(|e| callback_error("constraint_jacobian", t, e))?;
        system
            .constraint_time_derivative(t, q, &mut self.phi_t)
            .map_err(|e| callback_error("constraint_time_derivative", t, e))?;
        Self::apply_g(&self.g, v, velocity_residual);
        for (r, pt) in velocity_residual.iter_mut().zip(&self.phi_t) {
            *r += pt;
        }
        Ok(())
    }

    /// `(‖Φ‖_∞, ‖G v + Φ_t‖_∞)` at `(t, q, v)`.
    ///
    /// # Errors
    /// Callback failures and wrong lengths.
    pub fn residual_norms<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &[f64],
    ) -> Result<(f64, f64), DaeError> {
        let mut phi = std::mem::take(&mut self.phi);
        let mut gv = std::mem::take(&mut self.gamma);
        let r = self.constraint_residuals(system, t, q, v, &mut phi, &mut gv);
        let norms = (max_abs(&phi), max_abs(&gv));
        self.phi = phi;
        self.gamma = gv;
        r.map(|()| norms)
    }

    /// Gauss–Newton on the positions with the current mass factor; returns the iterations and
    /// the initial residual.
    fn gauss_newton_positions<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &mut [f64],
        options: &ProjectionOptions,
    ) -> Result<(usize, f64), DaeError> {
        self.q_ref.copy_from_slice(q);
        let mut first_residual = 0.0;
        let mut previous = f64::INFINITY;
        for k in 0..=options.max_iterations {
            system
                .constraint(t, q, &mut self.phi)
                .map_err(|e| callback_error("constraint", t, e))?;
            check_finite("constraint", t, &self.phi)?;
            let residual = max_abs(&self.phi);
            if k == 0 {
                first_residual = residual;
            }
            if residual <= options.position_tolerance {
                self.counts.gauss_newton_iterations += k;
                return Ok((k, first_residual));
            }
            if k == options.max_iterations || (k >= 2 && residual >= previous) {
                self.counts.gauss_newton_iterations += k;
                return Err(DaeError::ConvergenceFailure {
                    iteration: "Gauss-Newton",
                    t,
                    h: 0.0,
                    order: 0,
                    reason: format!(
                        "position projection: |Phi| = {residual:e} after {k} iterations \
                         (from {first_residual:e}, tolerance {:e})",
                        options.position_tolerance
                    ),
                });
            }
            previous = residual;
            if k == 0 || options.refresh_jacobian {
                self.factor_schur(system, t, q)?;
            }
            // r = Φ(q_k) + G (q̃ − q_k); q_{k+1} = q̃ − M⁻¹ Gᵀ S⁻¹ r.
            for i in 0..self.n {
                self.tmp_n[i] = self.q_ref[i] - q[i];
            }
            let mut r = std::mem::take(&mut self.tmp_m);
            Self::apply_g(&self.g, &self.tmp_n, &mut r);
            for (ri, p) in r.iter_mut().zip(&self.phi) {
                *ri += p;
            }
            self.tmp_m = r;
            q.copy_from_slice(&self.q_ref);
            self.correct(q);
        }
        unreachable!("the loop returns at k == max_iterations")
    }

    /// Velocity projection with the current mass factor; evaluates `G` at `q`. Returns the
    /// residual `‖G v + Φ_t‖_∞` before the projection.
    fn project_velocities_factored<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &mut [f64],
    ) -> Result<f64, DaeError> {
        self.factor_schur(system, t, q)?;
        system
            .constraint_time_derivative(t, q, &mut self.phi_t)
            .map_err(|e| callback_error("constraint_time_derivative", t, e))?;
        let mut r = std::mem::take(&mut self.tmp_m);
        Self::apply_g(&self.g, v, &mut r);
        for (ri, pt) in r.iter_mut().zip(&self.phi_t) {
            *ri += pt;
        }
        let before = max_abs(&r);
        self.tmp_m = r;
        self.correct(v);
        Ok(before)
    }

    /// Projects `q` onto `Φ(t, q) = 0` (M-weighted minimal correction, Gauss–Newton) in place;
    /// returns the Gauss–Newton iterations.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn project_positions<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &mut [f64],
        options: &ProjectionOptions,
    ) -> Result<usize, DaeError> {
        options.validate()?;
        check_len("q", q, self.n)?;
        self.factor_mass(system, t, q)?;
        let (iterations, _) = self.gauss_newton_positions(system, t, q, options)?;
        Ok(iterations)
    }

    /// Projects `v` onto `G(t, q) v + Φ_t = 0` (M-weighted, exact) in place.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn project_velocities<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &[f64],
        v: &mut [f64],
    ) -> Result<(), DaeError> {
        check_len("q", q, self.n)?;
        check_len("v", v, self.n)?;
        self.factor_mass(system, t, q)?;
        self.project_velocities_factored(system, t, q, v)?;
        Ok(())
    }

    /// Projects `q` onto `Φ = 0`, then `v` onto `G v + Φ_t = 0`, both with the metric `M(q̃)` of
    /// the input point, and counts the work into `stats` (`projections`,
    /// `gauss_newton_iterations`, `factorizations`).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn project<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &mut [f64],
        v: &mut [f64],
        options: &ProjectionOptions,
        stats: &mut SolverStats,
    ) -> Result<ProjectionReport, DaeError> {
        options.validate()?;
        check_len("q", q, self.n)?;
        check_len("v", v, self.n)?;
        let before = self.counts;
        let result = self.project_inner(system, t, q, v, options);
        stats.factorizations += self.counts.factorizations - before.factorizations;
        stats.gauss_newton_iterations +=
            self.counts.gauss_newton_iterations - before.gauss_newton_iterations;
        if result.is_ok() {
            self.counts.projections += 1;
            stats.projections += 1;
        }
        result
    }

    fn project_inner<S: MechanicalSystem + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        q: &mut [f64],
        v: &mut [f64],
        options: &ProjectionOptions,
    ) -> Result<ProjectionReport, DaeError> {
        self.factor_mass(system, t, q)?;
        let (iterations, position_residual_before) =
            self.gauss_newton_positions(system, t, q, options)?;
        let velocity_residual_before = self.project_velocities_factored(system, t, q, v)?;
        Ok(ProjectionReport {
            iterations,
            position_residual_before,
            velocity_residual_before,
        })
    }
}
