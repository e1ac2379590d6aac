//! Optimised exciting trajectories (Swevers, Ganseman, Tükel, De Schutter & Van Brussel 1997,
//! §IV): Fourier coefficients that minimise the condition number of the base regressor stacked
//! over one period, subject to joint position, velocity and torque limits at the samples.
//!
//! The search is a (1+1) evolution strategy with the one-fifth success rule (Rechenberg; as in
//! Beyer & Schwefel, "Evolution strategies", Natural Computing 1, 2002, §4.1): a Gaussian step
//! of all coefficients is kept when the trajectory stays within the limits and the condition
//! number falls; the step size grows by `e^{1/3}` after a success and shrinks by `e^{−1/12}`
//! after a failure (a success rate of 1/5 keeps it). Seeded, so a run is reproducible. The
//! start is the smallest-amplitude trajectory given (it must be feasible). Derivative-free:
//! the condition number is not smooth where singular values cross.

use nalgebra::DMatrix;
use tether_control::SplitMix64;
use tether_rbd::{rnea, BodyId, Data, JointKind, Model};

use crate::base::BaseParameters;
use crate::error::{check_len, EstimationError};
use crate::excitation::FourierTrajectory;

/// Limits and search settings of [`optimise_excitation`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationOptions {
    /// Samples per period where the regressor is stacked and the limits are checked (> 0).
    pub samples: usize,
    /// Lower and upper joint positions (nv each).
    pub position_limits: (Vec<f64>, Vec<f64>),
    /// |q̇_j| bound per joint (> 0; infinite for none).
    pub velocity_limits: Vec<f64>,
    /// |τ_j| bound per joint (> 0; infinite for none), with the model's parameters.
    pub torque_limits: Vec<f64>,
    /// Evolution-strategy iterations.
    pub iterations: usize,
    /// Initial step (standard deviation of a coefficient change, rad/s).
    pub initial_step: f64,
    /// Seed.
    pub seed: u64,
}

impl ExcitationOptions {
    /// The URDF's position limits (a margin `margin` inside), velocity and effort limits
    /// (missing or zero ones unbounded), 100 samples, 2000 iterations, step 0.05, seed 1.
    ///
    /// # Errors
    /// [`EstimationError::InvalidOption`] for a model with joints other than revolute or
    /// prismatic, or without finite position limits.
    pub fn from_model(model: &Model, margin: f64) -> Result<Self, EstimationError> {
        let (mut lower, mut upper, mut vel, mut eff) = (vec![], vec![], vec![], vec![]);
        for b in 1..=model.nbodies() {
            if matches!(model.joint_kind(BodyId(b)), JointKind::FreeFlyer) {
                return Err(EstimationError::InvalidOption {
                    name: "joint kind",
                    value: b as f64,
                    reason: "exciting trajectories need 1-DOF joints (a free-flyer found)",
                });
            }
            let p = model.joint_properties(BodyId(b));
            if !(p.lower.is_finite() && p.upper.is_finite()) {
                return Err(EstimationError::InvalidOption {
                    name: "joint position limits",
                    value: b as f64,
                    reason: "every joint needs finite limits",
                });
            }
            lower.push(p.lower + margin);
            upper.push(p.upper - margin);
            let bound = |x: f64| if x > 0.0 { x } else { f64::INFINITY };
            vel.push(bound(p.velocity_limit));
            eff.push(bound(p.effort_limit));
        }
        Ok(Self {
            samples: 100,
            position_limits: (lower, upper),
            velocity_limits: vel,
            torque_limits: eff,
            iterations: 2000,
            initial_step: 0.05,
            seed: 1,
        })
    }
}

/// The result of [`optimise_excitation`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationResult {
    /// The optimised trajectory.
    pub trajectory: FourierTrajectory,
    /// Its condition number (samples of the options).
    pub condition_number: f64,
    /// The condition number of the start.
    pub initial_condition_number: f64,
    /// Candidates evaluated.
    pub evaluations: usize,
    /// Candidates accepted.
    pub accepted: usize,
}

/// Minimises the condition number of the base regressor over one period of `start`
/// (module documentation).
///
/// # Errors
/// `DimensionMismatch` for limits of the wrong length; [`EstimationError::InvalidOption`] for
/// bad settings or an infeasible start; model errors.
pub fn optimise_excitation(
    model: &Model,
    base: &BaseParameters,
    start: &FourierTrajectory,
    options: &ExcitationOptions,
) -> Result<ExcitationResult, EstimationError> {
    start.validate()?;
    let nv = model.nv();
    check_len("trajectory joints", nv, start.offset.len())?;
    check_len("lower position limits", nv, options.position_limits.0.len())?;
    check_len("upper position limits", nv, options.position_limits.1.len())?;
    check_len("velocity limits", nv, options.velocity_limits.len())?;
    check_len("torque limits", nv, options.torque_limits.len())?;
    if options.samples < 2 || !(options.initial_step > 0.0 && options.initial_step.is_finite()) {
        return Err(EstimationError::InvalidOption {
            name: "samples / initial_step",
            value: options.samples as f64,
            reason: "need at least 2 samples and a finite step > 0",
        });
    }
    let mut eval = Evaluator::new(model, base, options);
    let initial = eval
        .condition(start)?
        .ok_or(EstimationError::InvalidOption {
            name: "start trajectory",
            value: 0.0,
            reason: "the start violates a position, velocity or torque limit",
        })?;
    let mut best = start.clone();
    let mut best_cond = initial;
    let mut step = options.initial_step;
    let mut rng = SplitMix64(options.seed);
    let (mut evaluations, mut accepted) = (1, 0);
    for _ in 0..options.iterations {
        let mut candidate = best.clone();
        for row in candidate.sine.iter_mut().chain(candidate.cosine.iter_mut()) {
            for c in row.iter_mut() {
                *c += step * rng.gaussian();
            }
        }
        evaluations += 1;
        match eval.condition(&candidate)? {
            Some(cond) if cond < best_cond => {
                best = candidate;
                best_cond = cond;
                accepted += 1;
                step *= (1.0f64 / 3.0).exp();
            }
            _ => step *= (-1.0f64 / 12.0).exp(),
        }
    }
    Ok(ExcitationResult {
        trajectory: best,
        condition_number: best_cond,
        initial_condition_number: initial,
        evaluations,
        accepted,
    })
}

/// Checks the limits of `trajectory` at `samples` points of a period and returns the
/// condition number of the stacked base regressor there, or `None` if a limit is violated.
///
/// # Errors
/// Model errors.
pub fn excitation_condition(
    model: &Model,
    base: &BaseParameters,
    trajectory: &FourierTrajectory,
    options: &ExcitationOptions,
) -> Result<Option<f64>, EstimationError> {
    trajectory.validate()?;
    Evaluator::new(model, base, options).condition(trajectory)
}

struct Evaluator<'a> {
    model: &'a Model,
    base: &'a BaseParameters,
    options: &'a ExcitationOptions,
    data: Data,
    full: DMatrix<f64>,
    reduced: DMatrix<f64>,
    stack: DMatrix<f64>,
}

impl<'a> Evaluator<'a> {
    fn new(model: &'a Model, base: &'a BaseParameters, options: &'a ExcitationOptions) -> Self {
        let nv = model.nv();
        Self {
            model,
            base,
            options,
            data: Data::new(model),
            full: DMatrix::zeros(nv, base.standard().len()),
            reduced: DMatrix::zeros(nv, base.count()),
            stack: DMatrix::zeros(options.samples * nv, base.count()),
        }
    }

    fn condition(&mut self, traj: &FourierTrajectory) -> Result<Option<f64>, EstimationError> {
        let nv = self.model.nv();
        let (lower, upper) = &self.options.position_limits;
        let (mut q, mut v, mut a) = (vec![0.0; nv], vec![0.0; nv], vec![0.0; nv]);
        let dt = traj.period() / self.options.samples as f64;
        for k in 0..self.options.samples {
            traj.sample_into(k as f64 * dt, &mut q, &mut v, &mut a);
            for j in 0..nv {
                if q[j] < lower[j]
                    || q[j] > upper[j]
                    || v[j].abs() > self.options.velocity_limits[j]
                {
                    return Ok(None);
                }
            }
            let tau = rnea(self.model, &mut self.data, &q, &v, &a)?;
            if (0..nv).any(|j| tau[j].abs() > self.options.torque_limits[j]) {
                return Ok(None);
            }
            self.base.standard().regressor(
                self.model,
                &mut self.data,
                (&q, &v, &a),
                &mut self.full,
            )?;
            self.base.select(&self.full, &mut self.reduced)?;
            self.stack.rows_mut(k * nv, nv).copy_from(&self.reduced);
        }
        let sv = self.stack.singular_values();
        let (max, min) = (sv.max(), sv.min());
        Ok(Some(if min > 0.0 { max / min } else { f64::INFINITY }))
    }
}
