//! The McClamroch & Wang partition of a constrained robot (Hassan, Wali & Abdalla eqs. 2.4–2.28;
//! McClamroch & Wang, IEEE TAC 33(5), 1988; docs/theory/mcclamroch-wang1988.md).
//!
//! Robot and constraint (H2.1, H2.3), with `G = J = ∂Φ/∂θ` (m × n, m < n):
//!
//! ```text
//! M(θ) θ̈ + h(θ, θ̇) = τ + Gᵀ λ,      Φ(θ) = 0,      h = C θ̇ + g (or g alone)
//! ```
//!
//! **Partition (H2.4–H2.7).** θ = (θ¹ ∈ ℝᵐ, θ² ∈ ℝⁿ⁻ᵐ) with `G₁ = ∂Φ/∂θ¹` invertible; chosen
//! automatically as the first m pivot columns of a column-pivoted QR of G at the initial state
//! (faer), or given. On the manifold `θ¹ = Ω(θ²)`, solved by Newton,
//! `θ¹ ← θ¹ − G₁⁻¹ Φ(θ)` (warm-started from the last solution) until `max|Φ_i| ≤ tolerance`.
//!
//! **Transformation (H2.8–H2.18).** `z₁ = θ¹ − Ω(θ²)`, `z₂ = θ²`; on the constraint z₁ = ż₁ = 0.
//! With the permutation back to joint order implied,
//!
//! ```text
//! T(z₂) = ∂θ/∂z₂ = [∂Ω/∂θ²; I] = [−G₁⁻¹G₂; I]         (H2.10, E₂ columns; n × (n−m))
//! θ̇ = T ż₂,   θ̈ = T z̈₂ + Ṫ ż₂,   G T = 0                (H2.17–H2.18, H2.27–H2.28)
//! Ṫ ż₂ = [G₁⁻¹ γ; 0]                    (G θ̈ = γ = −Ġ θ̇, γ from the stack)
//! Ṫ = [−G₁⁻¹ Ġ T; 0],  Ġ T_j = ¼ (γ(θ̇ − T_j) − γ(θ̇ + T_j))
//! ```
//!
//! The last line differentiates G T = 0 (`G Ṫ = −Ġ T`): for scleronomic constraints γ(θ, ·) is
//! the quadratic form `−θ̇ᵀ∇²Φ θ̇`, whose polarisation gives the bilinear `Ġ(θ̇) w` exactly
//! (no step size; each column costs two stack evaluations).
//!
//! **Reduced model (H2.19–H2.26).** Multiplying (H2.1) by the full transformation
//! `T_z = ∂θ/∂z = [[I, ∂Ω/∂θ²], [0, I]]` (H2.10) and using `G T_z = [G₁, 0]` (H2.27–H2.28)
//! splits it with `E₁ = [I_m 0]`, `E₂ = [0 I_{n−m}]` into
//!
//! ```text
//! motion (n − m), E₂ rows, H2.26:   Tᵀ M T z̈₂ + Tᵀ (M Ṫ ż₂ + h) = Tᵀ τ
//! force  (m),     E₁ rows, H2.25:   [M θ̈ + h − τ]_θ¹ = G₁ᵀ λ
//! ```
//!
//! (the paper's text calls (2.25) the motion and (2.26) the force equation; it is the other way
//! round, see docs/theory/mcclamroch-wang1988.md). The complement used for λ is the paper's own,
//! `E₁ T_zᵀ`, i.e. the θ¹ rows of the joint equation: `λ = G₁⁻ᵀ [M θ̈ + h − τ]_θ¹`. It needs only
//! the LU of G₁ already used for T, and no M⁻¹; on a solution of the motion equation it equals the
//! projected form `λ = (G M⁻¹ Gᵀ)⁻¹ (γ + G M⁻¹ (h − τ))` (checked in the tests). Forward: the
//! motion equation (SPD, LU) gives z̈₂, then the force equation λ. Inverse: the two equations
//! together are `T_zᵀ (M θ̈ + h − τ − Gᵀλ) = 0` with `T_z` invertible, so for given
//! `(z₂, ż₂, z̈₂, λ)` the torque is unique: `τ = M (T z̈₂ + Ṫ ż₂) + h − Gᵀ λ`.
//!
//! Scope: `nq = nv` (no free-flyer quaternion) and scleronomic stacks (Φ_t = 0; checked). The
//! constraints are evaluated at t = 0.
//!
//! Allocation: [`McClamrochPartition::new`] allocates every buffer; [`McClamrochPartition::evaluate`],
//! [`McClamrochPartition::tangent_rate`], the forward and inverse dynamics allocate nothing.
//!
//! # Errors
//! Typed [`ConstrainedError`]s: `DependentRows` (rank-deficient G at the initial state, naming
//! the rows), `OffManifold` (initial state), `SingularPartition` (G₁ singular),
//! `NotConverged` (Newton for Ω: iterations, residual), `DimensionMismatch`, `NonFinite`,
//! `InvalidConstraint` (bad options or coordinate choice, rheonomic rows).

mod lu;
#[cfg(test)]
mod tests;

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, DVectorView};
use tether_rbd::{crba, gravity_torques, nonlinear_effects, Data, Model};

use crate::stack::check_len;
use crate::{ConstrainedError, ConstraintData, ConstraintStack, DEFAULT_RANK_TOLERANCE};
use lu::SmallLu;

/// Which joints are the constrained coordinates θ¹.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CoordinateChoice {
    /// The first m pivot columns of a column-pivoted QR of G at the initial state.
    Automatic,
    /// These m joint (velocity) indices, distinct and in range.
    Given(Vec<usize>),
}

/// Options of [`McClamrochPartition`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartitionOptions {
    /// Keep the Coriolis/centrifugal terms in h (default `true`); `false` uses `h = g(θ)`.
    pub velocity_terms: bool,
    /// Newton for Ω stops when `max|Φ_i| ≤` this (units of the rows: m or dimensionless;
    /// default 1e-13).
    pub newton_tolerance: f64,
    /// Newton iteration limit (default 50).
    pub max_newton_iterations: usize,
    /// Relative pivot tolerance of the rank check of G at the initial state (default
    /// [`DEFAULT_RANK_TOLERANCE`]).
    pub rank_tolerance: f64,
    /// Largest `|Φ_i(θ₀)|` accepted for the initial state (default 1e-9).
    pub manifold_tolerance: f64,
    /// Relative pivot below which G₁ or the reduced mass matrix is singular (default 1e-12).
    pub pivot_tolerance: f64,
}

impl Default for PartitionOptions {
    fn default() -> Self {
        Self {
            velocity_terms: true,
            newton_tolerance: 1e-13,
            max_newton_iterations: 50,
            rank_tolerance: DEFAULT_RANK_TOLERANCE,
            manifold_tolerance: 1e-9,
            pivot_tolerance: 1e-12,
        }
    }
}

impl PartitionOptions {
    fn validate(&self) -> Result<(), ConstrainedError> {
        let positive = [
            ("newton_tolerance", self.newton_tolerance),
            ("rank_tolerance", self.rank_tolerance),
            ("manifold_tolerance", self.manifold_tolerance),
            ("pivot_tolerance", self.pivot_tolerance),
        ];
        for (what, x) in positive {
            if !(x.is_finite() && x > 0.0) {
                return Err(invalid(format!("{what} = {x} must be finite and positive")));
            }
        }
        Ok(())
    }
}

/// Everything the partition evaluates at `(z₂, ż₂)` (joint order, SI units).
#[derive(Debug, Clone)]
pub struct PartitionTerms {
    /// θ = (Ω(z₂), z₂) in joint order (n).
    pub q: DVector<f64>,
    /// θ̇ = T ż₂ (n).
    pub v: DVector<f64>,
    /// T = ∂θ/∂z₂ (n × (n − m)).
    pub tangent: DMatrix<f64>,
    /// Ṫ ż₂ (n; zero in the z₂ rows).
    pub tangent_bias: DVector<f64>,
    /// G = Φ_θ (m × n).
    pub constraint_jacobian: DMatrix<f64>,
    /// γ with G θ̈ = γ (m).
    pub gamma: DVector<f64>,
    /// M(θ) (n × n).
    pub mass: DMatrix<f64>,
    /// h(θ, θ̇) (or g(θ) without velocity terms) (n).
    pub bias: DVector<f64>,
    /// Tᵀ M T ((n − m) × (n − m)).
    pub reduced_mass: DMatrix<f64>,
    /// Tᵀ (M Ṫ ż₂ + h) (n − m).
    pub reduced_bias: DVector<f64>,
}

/// The result of [`McClamrochPartition::forward_dynamics`] or
/// [`McClamrochPartition::inverse_dynamics`].
#[derive(Debug, Clone)]
pub struct PartitionSolution {
    /// z̈₂ (n − m).
    pub z2_acceleration: DVector<f64>,
    /// θ̈ = T z̈₂ + Ṫ ż₂ (n).
    pub joint_acceleration: DVector<f64>,
    /// λ (m), multipliers of the stack's rows.
    pub lambda: DVector<f64>,
    /// τ (n).
    pub tau: DVector<f64>,
}

/// McClamroch & Wang's partitioned model of a robot under holonomic constraints: the
/// immutable description (robot and stack behind `Arc`, the coordinate split, the initial
/// configuration, options); `Clone` is cheap.
#[derive(Clone)]
pub struct McClamrochPartition {
    model: Arc<Model>,
    stack: Arc<ConstraintStack>,
    options: PartitionOptions,
    constrained: Vec<usize>,
    free: Vec<usize>,
    q0: DVector<f64>,
}

impl std::fmt::Debug for McClamrochPartition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McClamrochPartition")
            .field("model", &self.model.name())
            .field("rows", &self.stack.row_names())
            .field("constrained", &self.constrained)
            .field("free", &self.free)
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

/// Every buffer of an evaluation of a [`McClamrochPartition`], and the configuration Newton
/// starts from (the last solved θ, initially θ₀).
#[derive(Debug, Clone)]
pub struct PartitionData {
    rbd: Data,
    constraints: ConstraintData,
    guess: DVector<f64>,
    zero_v: DVector<f64>,
    g1: SmallLu,
    reduced_lu: SmallLu,
    terms: PartitionTerms,
    solution: PartitionSolution,
    tangent_rate: DMatrix<f64>,
    work_n: DVector<f64>,
    work_m: DVector<f64>,
    work_m2: DVector<f64>,
}

impl PartitionData {
    /// Buffers for `partition`, Newton starting from its initial configuration.
    pub fn new(partition: &McClamrochPartition) -> Self {
        let (n, m) = (partition.model.nv(), partition.stack.dim());
        let k = n - m;
        Self {
            rbd: Data::new(&partition.model),
            constraints: partition.stack.data(),
            guess: partition.q0.clone(),
            zero_v: DVector::zeros(n),
            g1: SmallLu::new(m),
            reduced_lu: SmallLu::new(k),
            terms: PartitionTerms {
                q: DVector::zeros(n),
                v: DVector::zeros(n),
                tangent: DMatrix::zeros(n, k),
                tangent_bias: DVector::zeros(n),
                constraint_jacobian: DMatrix::zeros(m, n),
                gamma: DVector::zeros(m),
                mass: DMatrix::zeros(n, n),
                bias: DVector::zeros(n),
                reduced_mass: DMatrix::zeros(k, k),
                reduced_bias: DVector::zeros(k),
            },
            solution: PartitionSolution {
                z2_acceleration: DVector::zeros(k),
                joint_acceleration: DVector::zeros(n),
                lambda: DVector::zeros(m),
                tau: DVector::zeros(n),
            },
            tangent_rate: DMatrix::zeros(n, k),
            work_n: DVector::zeros(n),
            work_m: DVector::zeros(m),
            work_m2: DVector::zeros(m),
        }
    }

    /// Sets the configuration Newton starts from (it also fixes the branch of Ω).
    ///
    /// # Errors
    /// `DimensionMismatch`, `NonFinite`.
    pub fn set_guess(&mut self, q: &[f64]) -> Result<(), ConstrainedError> {
        check_len("guess", self.guess.len(), q.len())?;
        check_finite("guess", q)?;
        self.guess.copy_from_slice(q);
        Ok(())
    }

    /// The terms of the evaluation this data holds.
    pub fn terms(&self) -> &PartitionTerms {
        &self.terms
    }

    /// The constraint quantities of the last stack evaluation.
    pub fn constraints(&self) -> &ConstraintData {
        &self.constraints
    }

    /// T of the last evaluation and Ṫ of the last [`McClamrochPartition::tangent_rate`].
    pub(crate) fn tangent_and_rate(&self) -> (&DMatrix<f64>, &DMatrix<f64>) {
        (&self.terms.tangent, &self.tangent_rate)
    }
}

fn invalid(reason: String) -> ConstrainedError {
    ConstrainedError::InvalidConstraint {
        name: "McClamrochPartition".to_string(),
        reason,
    }
}

fn check_finite(what: &'static str, x: &[f64]) -> Result<(), ConstrainedError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(ConstrainedError::NonFinite { what })
    }
}

impl McClamrochPartition {
    /// Partitions `model` under `stack` at the initial configuration `q0` (on the manifold),
    /// which also fixes the branch Newton follows.
    ///
    /// # Errors
    /// `DimensionMismatch` (nq ≠ nv, stack for another model, q0 length); `NonFinite` q0;
    /// `DependentRows` naming the dependent rows of G(q0); `OffManifold` naming the worst row;
    /// `InvalidConstraint` for bad options, m = 0 or m ≥ n rows, a bad
    /// [`CoordinateChoice::Given`] or a rheonomic row; `SingularPartition` if the chosen θ¹
    /// leave G₁ singular.
    pub fn new(
        model: impl Into<Arc<Model>>,
        stack: impl Into<Arc<ConstraintStack>>,
        q0: &[f64],
        choice: CoordinateChoice,
        options: PartitionOptions,
    ) -> Result<Self, ConstrainedError> {
        let (model, stack) = (model.into(), stack.into());
        options.validate()?;
        check_len("q (nq must equal nv)", model.nv(), model.nq())?;
        stack.check_model(&model)?;
        let (n, m) = (model.nv(), stack.dim());
        check_len("q0", n, q0.len())?;
        check_finite("q0", q0)?;
        let needs = || {
            Err(invalid(format!(
                "needs 0 < m < n constraint rows, got m = {m}, n = {n}"
            )))
        };
        if m == 0 {
            return needs();
        }
        let mut rbd = Data::new(&model);
        let mut constraints = stack.data();
        let zero_v = DVector::zeros(n);
        stack.evaluate(
            &model,
            &mut rbd,
            &mut constraints,
            0.0,
            q0,
            zero_v.as_slice(),
        )?;
        check_scleronomic(&stack, &constraints)?;
        stack.check_rank(&constraints, options.rank_tolerance)?;
        if m >= n {
            return needs();
        }
        stack.check_on_manifold(&constraints, options.manifold_tolerance)?;
        let constrained = match choice {
            CoordinateChoice::Automatic => pivoted_columns(constraints.jacobian(), m),
            CoordinateChoice::Given(c) => {
                validate_choice(&c, m, n)?;
                c
            }
        };
        let free: Vec<usize> = (0..n).filter(|j| !constrained.contains(j)).collect();
        let partition = Self {
            model,
            stack,
            options,
            constrained,
            free,
            q0: DVector::from_column_slice(q0),
        };
        let mut data = partition.data();
        data.constraints = constraints;
        partition.factor_g1(&mut data)?;
        Ok(partition)
    }

    /// A [`PartitionData`] for this partition.
    pub fn data(&self) -> PartitionData {
        PartitionData::new(self)
    }

    /// The robot model.
    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }
    /// The constraint stack.
    pub fn stack(&self) -> &Arc<ConstraintStack> {
        &self.stack
    }
    /// The options.
    pub fn options(&self) -> &PartitionOptions {
        &self.options
    }
    /// Joint indices of the constrained coordinates θ¹ (m, increasing for the automatic choice).
    pub fn constrained_coordinates(&self) -> &[usize] {
        &self.constrained
    }
    /// Joint indices of the free coordinates θ² = z₂ (n − m, increasing).
    pub fn free_coordinates(&self) -> &[usize] {
        &self.free
    }
    /// The free part `x[θ²]` of a joint-space vector (n) — z₂ from θ, ż₂ from θ̇.
    ///
    /// # Errors
    /// `DimensionMismatch` unless `x` has n entries.
    pub fn free_part(&self, x: &[f64]) -> Result<DVector<f64>, ConstrainedError> {
        check_len("joint vector", self.model.nv(), x.len())?;
        Ok(DVector::from_iterator(
            self.free.len(),
            self.free.iter().map(|&j| x[j]),
        ))
    }

    /// Factorises G₁ from the stack's last G.
    fn factor_g1(&self, d: &mut PartitionData) -> Result<(), ConstrainedError> {
        let g = d.constraints.jacobian();
        let a = d.g1.matrix_mut();
        for i in 0..self.constrained.len() {
            for (j, &c) in self.constrained.iter().enumerate() {
                a[(i, j)] = g[(i, c)];
            }
        }
        d.g1.factor(g.amax(), self.options.pivot_tolerance)
            .map_err(|e| ConstrainedError::SingularPartition {
                joints: self
                    .constrained
                    .iter()
                    .map(|&c| self.model.joint_names()[c].to_string())
                    .collect(),
                pivot_ratio: e.ratio,
            })
    }

    /// Newton for θ¹ = Ω(z₂) into `terms.q`; leaves the stack evaluated at (θ, 0) and G₁
    /// factorised there.
    fn solve_configuration(
        &self,
        d: &mut PartitionData,
        z2: &[f64],
    ) -> Result<(), ConstrainedError> {
        check_len("z2", self.free.len(), z2.len())?;
        check_finite("z2", z2)?;
        d.terms.q.copy_from(&d.guess);
        for (k, &j) in self.free.iter().enumerate() {
            d.terms.q[j] = z2[k];
        }
        let max = self.options.max_newton_iterations;
        let mut iteration = 0;
        loop {
            self.stack.evaluate(
                &self.model,
                &mut d.rbd,
                &mut d.constraints,
                0.0,
                d.terms.q.as_slice(),
                d.zero_v.as_slice(),
            )?;
            let phi = d.constraints.residual();
            check_finite(
                "constraint residual in the partition's Newton iteration",
                phi.as_slice(),
            )?;
            let residual = phi.amax();
            if residual <= self.options.newton_tolerance {
                self.factor_g1(d)?;
                d.guess.copy_from(&d.terms.q);
                return Ok(());
            }
            if iteration == max {
                return Err(ConstrainedError::NotConverged {
                    what: "McClamroch partition Newton θ¹ = Ω(θ²)",
                    iterations: max,
                    residual,
                });
            }
            d.work_m.copy_from(d.constraints.residual());
            self.factor_g1(d)?;
            d.g1.solve_in_place(d.work_m.as_mut_slice());
            for (i, &c) in self.constrained.iter().enumerate() {
                d.terms.q[c] -= d.work_m[i];
            }
            iteration += 1;
        }
    }

    /// Evaluates θ = (Ω(z₂), z₂), θ̇, T, Ṫ ż₂, G, γ, M, h and the reduced motion terms at
    /// `(z₂, ż₂)` (both n − m).
    ///
    /// # Errors
    /// `DimensionMismatch`, `NonFinite`; `NotConverged` if Newton for Ω fails (iterations,
    /// residual); `SingularPartition` if G₁ is singular on the way; `InvalidConstraint` for a
    /// rheonomic row; `Rbd` and constraint errors.
    pub fn evaluate<'d>(
        &self,
        d: &'d mut PartitionData,
        z2: &[f64],
        z2_rate: &[f64],
    ) -> Result<&'d PartitionTerms, ConstrainedError> {
        check_len("z2_rate", self.free.len(), z2_rate.len())?;
        check_finite("z2_rate", z2_rate)?;
        self.solve_configuration(d, z2)?;
        let t = &mut d.terms;
        // T = [−G₁⁻¹ G₂; I] (H2.10), θ̇ = T ż₂.
        let g = d.constraints.jacobian();
        t.tangent.fill(0.0);
        for (k, &f) in self.free.iter().enumerate() {
            for i in 0..self.constrained.len() {
                d.work_m[i] = g[(i, f)];
            }
            d.g1.solve_in_place(d.work_m.as_mut_slice());
            for (i, &c) in self.constrained.iter().enumerate() {
                t.tangent[(c, k)] = -d.work_m[i];
            }
            t.tangent[(f, k)] = 1.0;
        }
        t.tangent
            .mul_to(&DVectorView::from_slice(z2_rate, z2_rate.len()), &mut t.v);
        // γ at (θ, θ̇); Ṫ ż₂ = [G₁⁻¹ γ; 0].
        self.stack.evaluate(
            &self.model,
            &mut d.rbd,
            &mut d.constraints,
            0.0,
            t.q.as_slice(),
            t.v.as_slice(),
        )?;
        check_scleronomic(&self.stack, &d.constraints)?;
        t.constraint_jacobian.copy_from(d.constraints.jacobian());
        t.gamma.copy_from(d.constraints.gamma());
        d.work_m.copy_from(&t.gamma);
        d.g1.solve_in_place(d.work_m.as_mut_slice());
        t.tangent_bias.fill(0.0);
        for (i, &c) in self.constrained.iter().enumerate() {
            t.tangent_bias[c] = d.work_m[i];
        }
        // M, h and the motion terms of H2.26.
        t.mass
            .copy_from(crba(&self.model, &mut d.rbd, t.q.as_slice())?);
        let h = if self.options.velocity_terms {
            nonlinear_effects(&self.model, &mut d.rbd, t.q.as_slice(), t.v.as_slice())?
        } else {
            gravity_torques(&self.model, &mut d.rbd, t.q.as_slice())?
        };
        t.bias.copy_from(h);
        t.mass.mul_to(&t.tangent_bias, &mut d.work_n);
        d.work_n += &t.bias;
        t.tangent.tr_mul_to(&d.work_n, &mut t.reduced_bias);
        t.reduced_mass.fill(0.0);
        for a in 0..self.free.len() {
            t.mass.mul_to(&t.tangent.column(a), &mut d.work_n);
            for b in 0..self.free.len() {
                t.reduced_mass[(b, a)] = t.tangent.column(b).dot(&d.work_n);
            }
        }
        Ok(&d.terms)
    }

    /// The full Ṫ at `(z₂, ż₂)` (n × (n − m)): `Ṫ = [−G₁⁻¹ Ġ T; 0]`, `Ġ T_j` by polarisation
    /// of γ (module documentation). Also refreshes the terms of [`Self::evaluate`].
    ///
    /// # Errors
    /// As [`Self::evaluate`].
    pub fn tangent_rate<'d>(
        &self,
        d: &'d mut PartitionData,
        z2: &[f64],
        z2_rate: &[f64],
    ) -> Result<&'d DMatrix<f64>, ConstrainedError> {
        self.evaluate(d, z2, z2_rate)?;
        self.tangent_rate_of_evaluation(d)?;
        Ok(&d.tangent_rate)
    }

    /// The full Ṫ at the point of the last [`Self::evaluate`] in `d` (its θ, θ̇, T and the
    /// factorised G₁), without evaluating the partition again.
    pub(crate) fn tangent_rate_of_evaluation(
        &self,
        d: &mut PartitionData,
    ) -> Result<(), ConstrainedError> {
        d.tangent_rate.fill(0.0);
        for j in 0..self.free.len() {
            for sign in [1.0, -1.0] {
                for i in 0..d.work_n.len() {
                    d.work_n[i] = d.terms.v[i] + sign * d.terms.tangent[(i, j)];
                }
                self.stack.evaluate(
                    &self.model,
                    &mut d.rbd,
                    &mut d.constraints,
                    0.0,
                    d.terms.q.as_slice(),
                    d.work_n.as_slice(),
                )?;
                if sign > 0.0 {
                    d.work_m2.copy_from(d.constraints.gamma());
                } else {
                    d.work_m.copy_from(&d.work_m2);
                    d.work_m -= d.constraints.gamma();
                    d.work_m *= 0.25;
                }
            }
            d.g1.solve_in_place(d.work_m.as_mut_slice());
            for (i, &c) in self.constrained.iter().enumerate() {
                d.tangent_rate[(c, j)] = d.work_m[i];
            }
        }
        Ok(())
    }

    /// Forward dynamics at `(z₂, ż₂)` under `tau` (n): z̈₂ from the motion equation (H2.26),
    /// then λ from the force equation (H2.25), and θ̈ = T z̈₂ + Ṫ ż₂.
    ///
    /// # Errors
    /// As [`Self::evaluate`]; `DimensionMismatch`/`NonFinite` for `tau`; `SingularTaskMatrix`
    /// if Tᵀ M T is singular.
    pub fn forward_dynamics<'d>(
        &self,
        d: &'d mut PartitionData,
        z2: &[f64],
        z2_rate: &[f64],
        tau: &[f64],
    ) -> Result<&'d PartitionSolution, ConstrainedError> {
        check_len("tau", self.model.nv(), tau.len())?;
        check_finite("tau", tau)?;
        self.evaluate(d, z2, z2_rate)?;
        let t = &d.terms;
        let s = &mut d.solution;
        s.tau.copy_from_slice(tau);
        t.tangent.tr_mul_to(&s.tau, &mut s.z2_acceleration);
        s.z2_acceleration -= &t.reduced_bias;
        d.reduced_lu.matrix_mut().copy_from(&t.reduced_mass);
        d.reduced_lu
            .factor(t.reduced_mass.amax(), self.options.pivot_tolerance)
            .map_err(|e| ConstrainedError::SingularTaskMatrix {
                condition_number: 1.0 / e.ratio,
            })?;
        d.reduced_lu
            .solve_in_place(s.z2_acceleration.as_mut_slice());
        joint_acceleration(t, &s.z2_acceleration, &mut s.joint_acceleration);
        // Force equation: G₁ᵀ λ = [M θ̈ + h − τ]_θ¹.
        t.mass.mul_to(&s.joint_acceleration, &mut d.work_n);
        d.work_n += &t.bias;
        d.work_n -= &s.tau;
        for (i, &c) in self.constrained.iter().enumerate() {
            s.lambda[i] = d.work_n[c];
        }
        d.g1.solve_transpose_in_place(s.lambda.as_mut_slice());
        Ok(&d.solution)
    }

    /// Inverse dynamics: the unique τ with which `(z₂, ż₂, z̈₂)` and the multipliers `lambda`
    /// (m) satisfy both H2.25 and H2.26, `τ = M (T z̈₂ + Ṫ ż₂) + h − Gᵀ λ`.
    ///
    /// # Errors
    /// As [`Self::evaluate`]; `DimensionMismatch`/`NonFinite` for `z2_acceleration`, `lambda`.
    pub fn inverse_dynamics<'d>(
        &self,
        d: &'d mut PartitionData,
        z2: &[f64],
        z2_rate: &[f64],
        z2_acceleration: &[f64],
        lambda: &[f64],
    ) -> Result<&'d PartitionSolution, ConstrainedError> {
        check_len("z2_acceleration", self.free.len(), z2_acceleration.len())?;
        check_len("lambda", self.constrained.len(), lambda.len())?;
        check_finite("z2_acceleration", z2_acceleration)?;
        check_finite("lambda", lambda)?;
        self.evaluate(d, z2, z2_rate)?;
        let t = &d.terms;
        let s = &mut d.solution;
        s.z2_acceleration.copy_from_slice(z2_acceleration);
        s.lambda.copy_from_slice(lambda);
        joint_acceleration(t, &s.z2_acceleration, &mut s.joint_acceleration);
        t.mass.mul_to(&s.joint_acceleration, &mut s.tau);
        s.tau += &t.bias;
        t.constraint_jacobian.tr_mul_to(&s.lambda, &mut d.work_n);
        s.tau -= &d.work_n;
        Ok(&d.solution)
    }
}

/// θ̈ = T z̈₂ + Ṫ ż₂.
fn joint_acceleration(t: &PartitionTerms, z2_acceleration: &DVector<f64>, out: &mut DVector<f64>) {
    t.tangent.mul_to(z2_acceleration, out);
    *out += &t.tangent_bias;
}

/// The first m pivot columns of a column-pivoted QR of G (m × n), in increasing order.
fn pivoted_columns(g: &DMatrix<f64>, m: usize) -> Vec<usize> {
    let gf = faer::Mat::<f64>::from_fn(g.nrows(), g.ncols(), |i, j| g[(i, j)]);
    let qr = gf.col_piv_qr();
    let (forward, _) = qr.P().arrays();
    let mut c: Vec<usize> = forward[..m].to_vec();
    c.sort_unstable();
    c
}

fn validate_choice(c: &[usize], m: usize, n: usize) -> Result<(), ConstrainedError> {
    if c.len() != m {
        return Err(invalid(format!(
            "{} constrained coordinates given for {m} constraint rows",
            c.len()
        )));
    }
    for (i, &j) in c.iter().enumerate() {
        if j >= n || c[..i].contains(&j) {
            return Err(invalid(format!(
                "constrained coordinates {c:?} must be distinct joint indices below {n}"
            )));
        }
    }
    Ok(())
}

fn check_scleronomic(
    stack: &ConstraintStack,
    data: &ConstraintData,
) -> Result<(), ConstrainedError> {
    match data.time_derivative().iter().position(|x| *x != 0.0) {
        None => Ok(()),
        Some(i) => Err(invalid(format!(
            "row `{}` is rheonomic (Φ_t ≠ 0); the partition needs scleronomic constraints",
            stack.row_names()[i]
        ))),
    }
}
