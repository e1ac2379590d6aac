//! The measurement model of an identification experiment: what a real arm gives instead of
//! the simulated (q, q̇, q̈, τ). Encoders quantise the positions, the torques carry Gaussian
//! noise (σ per joint, Box–Muller on a seeded [`SplitMix64`]), and velocities and
//! accelerations come from the positions by zero-phase low-pass filtering and central
//! differences:
//!
//! ```text
//! q_m = Δ round(q / Δ),     τ_m = τ + n,  n ~ N(0, σ_j²)
//! q_f = filtfilt(q_m),      q̇_k = (q_f,k+1 − q_f,k−1) / 2h,   q̈_k = (q_f,k+1 − 2 q_f,k + q_f,k−1) / h²
//! τ_f = filtfilt(τ_m)
//! ```
//!
//! The filter is a second-order Butterworth low-pass (`biquad` crate: the coefficients and
//! the direct-form II transposed section; a well-kept crate for exactly this) run forward and
//! backward over the signal (zero phase, squared magnitude), with odd extension of the ends
//! to damp the start-up transients. The torques go through the same filter so that the
//! filter's attenuation is the same on both sides of `Y(q, q̇, q̈) β = τ` (the "parallel
//! filtering" of identification practice). The first and last `margin` samples are left out
//! of [`Measured::valid`].

use biquad::{Biquad, Coefficients, DirectForm2Transposed, ToHertz, Type, Q_BUTTERWORTH_F64};
use tether_control::SplitMix64;

use crate::error::{check_len, EstimationError};

/// The measurement model.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasurementModel {
    /// Standard deviation of the torque noise per joint (≥ 0).
    pub torque_sigma: Vec<f64>,
    /// Encoder resolution Δ (rad per count), or `None` for exact positions.
    pub encoder_resolution: Option<f64>,
    /// Cut-off of the low-pass filter (Hz, > 0 and below half the sampling rate).
    pub cutoff_hz: f64,
    /// Samples left out at each end (≥ 1).
    pub margin: usize,
    /// Seed of the noise.
    pub seed: u64,
}

/// Measured signals, per joint: `q[j][k]` is joint j at sample k.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// Filtered positions.
    pub q: Vec<Vec<f64>>,
    /// Velocities from the filtered positions.
    pub v: Vec<Vec<f64>>,
    /// Accelerations from the filtered positions.
    pub a: Vec<Vec<f64>>,
    /// Filtered noisy torques.
    pub tau: Vec<Vec<f64>>,
    /// The samples to use (the ends left out).
    pub valid: std::ops::Range<usize>,
}

impl MeasurementModel {
    /// Measures the true positions `q` and torques `tau` (per joint, equal lengths) sampled
    /// every `dt` seconds.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`EstimationError::InvalidOption`] for dt, σ, Δ or the cut-off
    /// out of range, or fewer than `2 margin + 3` samples; [`EstimationError::NonFinite`]
    /// naming the first non-finite sample.
    pub fn measure(
        &self,
        dt: f64,
        q: &[Vec<f64>],
        tau: &[Vec<f64>],
    ) -> Result<Measured, EstimationError> {
        let nv = self.torque_sigma.len();
        check_len("joints of q", nv, q.len())?;
        check_len("joints of tau", nv, tau.len())?;
        let bad = |name, value, reason| EstimationError::InvalidOption {
            name,
            value,
            reason,
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(bad("dt", dt, "must be finite and > 0"));
        }
        let fs = 1.0 / dt;
        if !(self.cutoff_hz > 0.0 && self.cutoff_hz < 0.5 * fs) {
            return Err(bad("cutoff_hz", self.cutoff_hz, "must be in (0, fs/2)"));
        }
        for &s in &self.torque_sigma {
            if !(s.is_finite() && s >= 0.0) {
                return Err(bad("torque_sigma", s, "must be finite and >= 0"));
            }
        }
        if let Some(r) = self.encoder_resolution {
            if !(r.is_finite() && r > 0.0) {
                return Err(bad("encoder_resolution", r, "must be finite and > 0"));
            }
        }
        let n = q.first().map_or(0, Vec::len);
        for j in 0..nv {
            check_len("samples of q", n, q[j].len())?;
            check_len("samples of tau", n, tau[j].len())?;
        }
        if self.margin == 0 || n < 2 * self.margin + 3 {
            return Err(bad(
                "margin",
                self.margin as f64,
                "need margin >= 1 and 2 margin + 3 samples",
            ));
        }
        for k in 0..n {
            if (0..nv).any(|j| !q[j][k].is_finite()) {
                return Err(EstimationError::NonFinite {
                    sample: k,
                    what: "position",
                });
            }
            if (0..nv).any(|j| !tau[j][k].is_finite()) {
                return Err(EstimationError::NonFinite {
                    sample: k,
                    what: "torque",
                });
            }
        }
        let coefficients = Coefficients::<f64>::from_params(
            Type::LowPass,
            fs.hz(),
            self.cutoff_hz.hz(),
            Q_BUTTERWORTH_F64,
        )
        .map_err(|_| {
            bad(
                "cutoff_hz",
                self.cutoff_hz,
                "no Butterworth filter at this rate",
            )
        })?;
        let pad = ((3.0 * fs / self.cutoff_hz).ceil() as usize).clamp(6, n - 1);
        let mut rng = SplitMix64(self.seed);
        let mut out = Measured {
            q: Vec::with_capacity(nv),
            v: Vec::with_capacity(nv),
            a: Vec::with_capacity(nv),
            tau: Vec::with_capacity(nv),
            valid: self.margin..n - self.margin,
        };
        for j in 0..nv {
            let qm: Vec<f64> = q[j]
                .iter()
                .map(|&x| match self.encoder_resolution {
                    Some(r) => r * (x / r).round(),
                    None => x,
                })
                .collect();
            let taum: Vec<f64> = tau[j]
                .iter()
                .map(|&x| x + self.torque_sigma[j] * rng.gaussian())
                .collect();
            let qf = filtfilt(coefficients, &qm, pad);
            let (v, a) = differences(&qf, dt);
            out.q.push(qf);
            out.v.push(v);
            out.a.push(a);
            out.tau.push(filtfilt(coefficients, &taum, pad));
        }
        Ok(out)
    }
}

/// Forward–backward filtering with `pad` samples of odd extension at each end.
fn filtfilt(c: Coefficients<f64>, x: &[f64], pad: usize) -> Vec<f64> {
    let n = x.len();
    let mut ext = Vec::with_capacity(n + 2 * pad);
    ext.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    ext.extend_from_slice(x);
    ext.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    let mut f = DirectForm2Transposed::<f64>::new(c);
    for y in ext.iter_mut() {
        *y = f.run(*y);
    }
    let mut f = DirectForm2Transposed::<f64>::new(c);
    for y in ext.iter_mut().rev() {
        *y = f.run(*y);
    }
    ext[pad..pad + n].to_vec()
}

/// Central differences (one-sided at the ends).
fn differences(x: &[f64], h: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut v = vec![0.0; n];
    let mut a = vec![0.0; n];
    for k in 1..n - 1 {
        v[k] = (x[k + 1] - x[k - 1]) / (2.0 * h);
        a[k] = (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h);
    }
    v[0] = (x[1] - x[0]) / h;
    v[n - 1] = (x[n - 1] - x[n - 2]) / h;
    a[0] = a[1];
    a[n - 1] = a[n - 2];
    (v, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slow_sine_passes_the_zero_phase_filter_without_lag() {
        // 1 Hz through a 20 Hz cut-off at 1 kHz: the forward–backward Butterworth has gain
        // 1/(1 + (f/fc)⁴) = 0.99999 and no phase; the derivatives follow 2π cos, −(2π)² sin.
        let dt = 1e-3;
        let w = std::f64::consts::TAU;
        let q: Vec<f64> = (0..3000).map(|k| (w * k as f64 * dt).sin()).collect();
        let model = MeasurementModel {
            torque_sigma: vec![0.0],
            encoder_resolution: None,
            cutoff_hz: 20.0,
            margin: 50,
            seed: 1,
        };
        let m = model
            .measure(dt, std::slice::from_ref(&q), std::slice::from_ref(&q))
            .unwrap();
        let mut worst = [0.0f64; 3];
        for k in m.valid.clone() {
            let t = k as f64 * dt;
            worst[0] = worst[0].max((m.q[0][k] - (w * t).sin()).abs());
            worst[1] = worst[1].max((m.v[0][k] - w * (w * t).cos()).abs() / w);
            worst[2] = worst[2].max((m.a[0][k] + w * w * (w * t).sin()).abs() / (w * w));
        }
        assert!(
            worst[0] < 1e-4 && worst[1] < 1e-4 && worst[2] < 1e-3,
            "{worst:?}"
        );
    }
}
