//! Exciting trajectories as finite Fourier series (Swevers, Ganseman, Tükel, De Schutter &
//! Van Brussel, "Optimal robot excitation and identification", IEEE TRA 13(5), 1997, eq. (5)):
//! per joint, with the base pulsation ω_f and L harmonics,
//!
//! ```text
//! q_j(t) = q_j0 + Σ_{l=1..L} [ a_jl / (ω_f l) sin(ω_f l t) − b_jl / (ω_f l) cos(ω_f l t) ]
//! ```
//!
//! periodic with period 2π/ω_f, so data can be averaged over periods and the ends of a
//! record match.

use crate::error::{check_len, EstimationError};

/// A finite Fourier series per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct FourierTrajectory {
    /// ω_f (rad/s, > 0).
    pub pulsation: f64,
    /// q_j0 per joint.
    pub offset: Vec<f64>,
    /// a_jl: `sine[j][l − 1]`.
    pub sine: Vec<Vec<f64>>,
    /// b_jl: `cosine[j][l − 1]`.
    pub cosine: Vec<Vec<f64>>,
}

impl FourierTrajectory {
    /// Checks the shapes (every joint the same number of harmonics) and values.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`EstimationError::InvalidOption`] for ω_f ≤ 0 or non-finite
    /// coefficients.
    pub fn validate(&self) -> Result<(), EstimationError> {
        let nv = self.offset.len();
        check_len("sine coefficients (joints)", nv, self.sine.len())?;
        check_len("cosine coefficients (joints)", nv, self.cosine.len())?;
        let harmonics = self.sine.first().map_or(0, Vec::len);
        for j in 0..nv {
            check_len("sine harmonics", harmonics, self.sine[j].len())?;
            check_len("cosine harmonics", harmonics, self.cosine[j].len())?;
        }
        if !(self.pulsation.is_finite() && self.pulsation > 0.0) {
            return Err(EstimationError::InvalidOption {
                name: "pulsation",
                value: self.pulsation,
                reason: "must be finite and > 0",
            });
        }
        let all = self
            .offset
            .iter()
            .chain(self.sine.iter().flatten())
            .chain(self.cosine.iter().flatten());
        for &x in all {
            if !x.is_finite() {
                return Err(EstimationError::InvalidOption {
                    name: "Fourier coefficient",
                    value: x,
                    reason: "must be finite",
                });
            }
        }
        Ok(())
    }

    /// The period 2π/ω_f (s).
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.pulsation
    }

    /// (q, q̇, q̈) at t into the three slices (nv each).
    pub fn sample_into(&self, t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        for j in 0..self.offset.len() {
            let (mut qj, mut vj, mut aj) = (self.offset[j], 0.0, 0.0);
            for (l, (&s, &c)) in self.sine[j].iter().zip(&self.cosine[j]).enumerate() {
                let w = self.pulsation * (l + 1) as f64;
                let (sn, cs) = (w * t).sin_cos();
                qj += (s * sn - c * cs) / w;
                vj += s * cs + c * sn;
                aj += w * (-s * sn + c * cs);
            }
            q[j] = qj;
            v[j] = vj;
            a[j] = aj;
        }
    }
}
