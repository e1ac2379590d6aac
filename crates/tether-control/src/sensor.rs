//! Sensor models between the plant and a controller: force measurement with a bias and
//! bounded uniform or Gaussian noise (seeded, reproducible), and joint-encoder quantisation.
//!
//! ```text
//! λ_meas = λ + b_λ + n,   w_meas = w + b_w + n_w,   q_meas = Δ round(q / Δ)
//! ```
//!
//! with n uniform on [−B, B] or Gaussian N(0, σ²) (Box–Muller), independent per component and
//! per call time; the same draw is used for the torque and the state rate at one instant. The
//! generator is [`SplitMix64`] (Steele, Lea & Flood, OOPSLA 2014), so a seed fixes the run.
//!
//! With a controller that declares a multiplier feedthrough k, the simulation passes no λ
//! (λ = 0, see [`crate::controller`]); [`Sensed`] then passes `b_λ + n`, so that
//! `τ(λ + b_λ + n) = τ(b_λ + n) + Gᵀ k λ` exactly. Noise makes the right-hand side of a
//! continuous-time loop discontinuous: use [`crate::Sampling::ZeroOrderHold`]. The logged
//! controller signals use the true measurement.
//!
//! # Errors
//! [`ControlError::InvalidOption`] for a negative or non-finite bound, deviation or resolution;
//! `DimensionMismatch` for a bias of the wrong length; the wrapped controller's errors.

use nalgebra::Vector6;

use crate::controller::{Controller, Measurement};
use crate::error::check_len;
use crate::splitmix::SplitMix64;
use crate::ControlError;

/// Noise on the force measurement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceNoise {
    /// Exact measurement.
    None,
    /// Uniform on `[−bound, bound]` (units of λ and of the wrench).
    Uniform {
        /// Bound B (≥ 0).
        bound: f64,
    },
    /// Gaussian with standard deviation `std_dev`.
    Gaussian {
        /// σ (≥ 0).
        std_dev: f64,
    },
}

/// The sensor model.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorModel {
    /// Bias added to each multiplier (m entries, or empty for none).
    pub multiplier_bias: Vec<f64>,
    /// Bias added to the contact wrench (world axes, force first).
    pub wrench_bias: Vector6<f64>,
    /// Noise on multipliers and wrench.
    pub noise: ForceNoise,
    /// Seed of the noise generator.
    pub seed: u64,
    /// Encoder resolution Δ (rad or m per count), or `None` for exact positions.
    pub encoder_resolution: Option<f64>,
    /// Which wrench components carry the noise (force first; default all six).
    pub wrench_noise_components: [bool; 6],
}

impl Default for SensorModel {
    fn default() -> Self {
        Self {
            multiplier_bias: Vec::new(),
            wrench_bias: Vector6::zeros(),
            noise: ForceNoise::None,
            seed: 0,
            encoder_resolution: None,
            wrench_noise_components: [true; 6],
        }
    }
}

impl ForceNoise {
    /// One draw from `rng` (Box–Muller for the Gaussian).
    fn draw(self, rng: &mut SplitMix64) -> f64 {
        match self {
            ForceNoise::None => 0.0,
            ForceNoise::Uniform { bound } => bound * (2.0 * rng.uniform() - 1.0),
            ForceNoise::Gaussian { std_dev } => std_dev * rng.gaussian(),
        }
    }
}

/// A controller that sees the plant through a [`SensorModel`].
#[derive(Debug)]
pub struct Sensed<C> {
    inner: C,
    model: SensorModel,
    rng: SplitMix64,
    m: usize,
    draw_time: f64,
    lambda_noise: Vec<f64>,
    wrench_noise: Vector6<f64>,
    q: Vec<f64>,
    lambda: Vec<f64>,
    wrench: Vector6<f64>,
}

impl<C: Controller> Sensed<C> {
    /// Wraps `inner` for a plant with `multipliers` constraint rows.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn new(inner: C, model: SensorModel, multipliers: usize) -> Result<Self, ControlError> {
        let bad = |name, value| ControlError::InvalidOption {
            name,
            value,
            reason: "must be finite and >= 0",
        };
        match model.noise {
            ForceNoise::Uniform { bound } if !(bound.is_finite() && bound >= 0.0) => {
                return Err(bad("noise bound", bound))
            }
            ForceNoise::Gaussian { std_dev } if !(std_dev.is_finite() && std_dev >= 0.0) => {
                return Err(bad("noise std_dev", std_dev))
            }
            _ => {}
        }
        if let Some(r) = model.encoder_resolution {
            if !(r.is_finite() && r > 0.0) {
                return Err(ControlError::InvalidOption {
                    name: "encoder_resolution",
                    value: r,
                    reason: "must be finite and > 0",
                });
            }
        }
        if !model.multiplier_bias.is_empty() {
            check_len("multiplier_bias", multipliers, model.multiplier_bias.len())?;
        }
        crate::error::check_finite("multiplier_bias", &model.multiplier_bias)?;
        crate::error::check_finite("wrench_bias", model.wrench_bias.as_slice())?;
        let n = inner.nv();
        Ok(Self {
            rng: SplitMix64(model.seed),
            inner,
            model,
            m: multipliers,
            draw_time: f64::NAN,
            lambda_noise: vec![0.0; multipliers],
            wrench_noise: Vector6::zeros(),
            q: vec![0.0; n],
            lambda: vec![0.0; multipliers],
            wrench: Vector6::zeros(),
        })
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }

    /// Fills the measured q, λ and wrench buffers at t (new noise when t changes).
    fn measure(&mut self, t: f64, m: &Measurement<'_>) -> Result<(bool, bool), ControlError> {
        check_len("q", self.q.len(), m.q.len())?;
        if t != self.draw_time {
            for x in self.lambda_noise.iter_mut() {
                *x = self.model.noise.draw(&mut self.rng);
            }
            for i in 0..6 {
                // Drawn for every component, so that the sequence does not depend on the mask.
                let n = self.model.noise.draw(&mut self.rng);
                self.wrench_noise[i] = if self.model.wrench_noise_components[i] {
                    n
                } else {
                    0.0
                };
            }
            self.draw_time = t;
        }
        for (y, x) in self.q.iter_mut().zip(m.q) {
            *y = match self.model.encoder_resolution {
                Some(r) => r * (x / r).round(),
                None => *x,
            };
        }
        let bias = |i: usize| self.model.multiplier_bias.get(i).copied().unwrap_or(0.0);
        let has_lambda = match m.lambda {
            Some(l) => {
                check_len("lambda", self.m, l.len())?;
                for i in 0..self.m {
                    self.lambda[i] = l[i] + bias(i) + self.lambda_noise[i];
                }
                true
            }
            None if self.inner.multiplier_feedthrough().is_some() => {
                for i in 0..self.m {
                    self.lambda[i] = bias(i) + self.lambda_noise[i];
                }
                true
            }
            None => false,
        };
        let has_wrench = match m.wrench {
            Some(w) => {
                self.wrench = w + self.model.wrench_bias + self.wrench_noise;
                true
            }
            None => false,
        };
        Ok((has_lambda, has_wrench))
    }

    /// `f` of the inner controller and the measurement it sees at t.
    fn with_sensed<R>(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        f: impl FnOnce(&mut C, &Measurement<'_>) -> R,
    ) -> Result<R, ControlError> {
        let (l, w) = self.measure(t, m)?;
        let sensed = Measurement {
            q: &self.q,
            v: m.v,
            lambda: l.then_some(self.lambda.as_slice()),
            wrench: w.then_some(&self.wrench),
        };
        Ok(f(&mut self.inner, &sensed))
    }
}

impl<C: Controller> Controller for Sensed<C> {
    fn nv(&self) -> usize {
        self.inner.nv()
    }
    fn state_dim(&self) -> usize {
        self.inner.state_dim()
    }
    fn initial_state(&self, x: &mut [f64]) {
        self.inner.initial_state(x);
    }
    fn multiplier_feedthrough(&self) -> Option<&[f64]> {
        self.inner.multiplier_feedthrough()
    }

    fn torque(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        tau: &mut [f64],
    ) -> Result<(), ControlError> {
        self.with_sensed(t, m, |inner, sensed| inner.torque(t, sensed, x, tau))?
    }

    fn state_rate(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        dx: &mut [f64],
    ) -> Result<(), ControlError> {
        self.with_sensed(t, m, |inner, sensed| inner.state_rate(t, sensed, x, dx))?
    }

    fn signal_names(&self) -> Vec<String> {
        self.inner.signal_names()
    }

    fn signals(
        &mut self,
        t: f64,
        m: &Measurement<'_>,
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), ControlError> {
        self.inner.signals(t, m, x, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{JointComputedTorque, QuinticTrajectory};
    use tether_rbd::Model;

    #[test]
    fn gaussian_draws_have_the_asked_moments() {
        let mut rng = SplitMix64(3);
        let draws: Vec<f64> = (0..2000)
            .map(|_| ForceNoise::Gaussian { std_dev: 2.0 }.draw(&mut rng))
            .collect();
        let mean = draws.iter().sum::<f64>() / 2000.0;
        let sd = (draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 1999.0).sqrt();
        assert!(mean.abs() < 0.2 && (sd - 2.0).abs() < 0.15, "{mean} {sd}");
    }

    #[test]
    fn negative_noise_is_rejected() {
        let bad = SensorModel {
            noise: ForceNoise::Gaussian { std_dev: -1.0 },
            ..Default::default()
        };
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/planar2.urdf");
        let model = Model::from_urdf_file(path).unwrap();
        let trajectory =
            QuinticTrajectory::through(0.0, &[vec![-0.5, 1.0], vec![0.4, 0.2]], &[0.5]).unwrap();
        let controller =
            JointComputedTorque::new(model, &[16.0; 2], &[10.0; 2], trajectory).unwrap();
        assert!(matches!(
            Sensed::new(controller, bad, 1),
            Err(ControlError::InvalidOption { .. })
        ));
    }
}
