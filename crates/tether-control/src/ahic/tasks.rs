//! Joint-space additional tasks of the configuration control (Patel & Shadpey 2005, §5.2.3):
//! rows of the identity as J_c (J̇_c = 0), a target joint acceleration and a weight per joint.
//! And the in-place Cholesky solve of the damped least-squares system (P5.2.6–5.2.7).

use nalgebra::{DMatrix, DVector};

use crate::ControlError;

pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ControlError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ControlError::InvalidGain {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

pub(crate) fn weights(name: &'static str, w: &[f64], nv: usize) -> Result<(), ControlError> {
    crate::error::check_len(name, nv, w.len())?;
    for &value in w {
        if !(value.is_finite() && value >= 0.0) {
            return Err(ControlError::InvalidGain {
                name,
                value,
                reason: "must be finite and >= 0",
            });
        }
    }
    Ok(())
}

/// Joint-limit avoidance with soft limits (P5.2.5): joint i is a task only while it is past a
/// soft limit, with the target `q̈_i = −K_p (q_i − q_soft) − K_v q̇_i` (q_soft the limit it
/// passed) and the weight `weight[i]`; inside the soft limits it is no task.
#[derive(Debug, Clone, PartialEq)]
pub struct JointLimitAvoidance {
    /// Lower soft limits (nv, rad or m).
    pub lower: Vec<f64>,
    /// Upper soft limits (nv, > lower).
    pub upper: Vec<f64>,
    /// K_p (1/s², > 0).
    pub kp: f64,
    /// K_v (1/s, > 0).
    pub kv: f64,
    /// W_c per joint (nv, ≥ 0).
    pub weight: Vec<f64>,
}

impl JointLimitAvoidance {
    /// Checks the lengths against nv and the values.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`ControlError::InvalidGain`] for K_p, K_v ≤ 0, negative weights,
    /// non-finite values; [`ControlError::InvalidOption`] unless lower < upper.
    pub fn validate(&self, nv: usize) -> Result<(), ControlError> {
        crate::error::check_len("soft lower limits", nv, self.lower.len())?;
        crate::error::check_len("soft upper limits", nv, self.upper.len())?;
        positive("joint-limit K_p", self.kp)?;
        positive("joint-limit K_v", self.kv)?;
        weights("joint-limit weight", &self.weight, nv)?;
        for (&lo, &hi) in self.lower.iter().zip(&self.upper) {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(ControlError::InvalidOption {
                    name: "soft joint limits",
                    value: hi - lo,
                    reason: "need finite lower < upper",
                });
            }
        }
        Ok(())
    }

    /// Adds `J_cᵀ W_c J_c` to `a` and `J_cᵀ W_c q̈_c` to `b` for the joints past a soft limit.
    pub(crate) fn accumulate(
        &self,
        q: &[f64],
        v: &[f64],
        a: &mut DMatrix<f64>,
        b: &mut DVector<f64>,
    ) {
        for i in 0..q.len() {
            let soft = if q[i] > self.upper[i] {
                self.upper[i]
            } else if q[i] < self.lower[i] {
                self.lower[i]
            } else {
                continue;
            };
            let target = -self.kp * (q[i] - soft) - self.kv * v[i];
            a[(i, i)] += self.weight[i];
            b[i] += self.weight[i] * target;
        }
    }
}

/// Posture: `q̈_c = K_p (q_0 − q) − K_v q̇`, weight per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct PostureTask {
    /// The posture q_0 (nv).
    pub q0: Vec<f64>,
    /// K_p (1/s², > 0).
    pub kp: f64,
    /// K_v (1/s, > 0).
    pub kv: f64,
    /// W_c per joint (nv, ≥ 0).
    pub weight: Vec<f64>,
}

impl PostureTask {
    /// Checks the lengths against nv and the values.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`ControlError::InvalidGain`]; `NonFinite` for q_0.
    pub fn validate(&self, nv: usize) -> Result<(), ControlError> {
        crate::error::check_len("posture q0", nv, self.q0.len())?;
        crate::error::check_finite("posture q0", &self.q0)?;
        positive("posture K_p", self.kp)?;
        positive("posture K_v", self.kv)?;
        weights("posture weight", &self.weight, nv)
    }

    pub(crate) fn accumulate(
        &self,
        q: &[f64],
        v: &[f64],
        a: &mut DMatrix<f64>,
        b: &mut DVector<f64>,
    ) {
        for i in 0..q.len() {
            let target = self.kp * (self.q0[i] - q[i]) - self.kv * v[i];
            a[(i, i)] += self.weight[i];
            b[i] += self.weight[i] * target;
        }
    }
}

/// Joint-velocity damping as an additional task, `q̈_c = −K_v q̇` with a weight per joint
/// (§5.1: the control of the self-motion). Resolving redundancy at the acceleration level
/// leaves the velocity along the self-motion free (nothing in `A q̈ = b` acts on it once the
/// other tasks hold), so an arm with spare joints drifts along its self-motion while the tool
/// follows its task; this task damps that velocity. It does not give the self-motion a place
/// to return to: a closed tool path still leaves a small net self-motion per period, which a
/// weak [`PostureTask`] removes (crates/tether-control/tests/ahic_tasks.rs measures both).
/// The weights are small against W_e, so on the tool rows it costs a tracking lag of the
/// order of `W_c K_v q̇ / (σ² W_e)` (σ a singular value of J_e).
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotionDamping {
    /// K_v (1/s, > 0).
    pub kv: f64,
    /// W_c per joint (nv, ≥ 0).
    pub weight: Vec<f64>,
}

impl SelfMotionDamping {
    /// Checks the length against nv and the values.
    ///
    /// # Errors
    /// `DimensionMismatch`; [`ControlError::InvalidGain`].
    pub fn validate(&self, nv: usize) -> Result<(), ControlError> {
        positive("self-motion K_v", self.kv)?;
        weights("self-motion weight", &self.weight, nv)
    }

    pub(crate) fn accumulate(&self, v: &[f64], a: &mut DMatrix<f64>, b: &mut DVector<f64>) {
        for i in 0..v.len() {
            a[(i, i)] += self.weight[i];
            b[i] -= self.weight[i] * self.kv * v[i];
        }
    }
}

/// Solves `A x = b` for symmetric positive-definite A in place: A is overwritten by its
/// Cholesky factor L (lower triangle, `A = L Lᵀ`), b by x (forward then back substitution).
/// Returns false when a pivot is not positive and finite.
pub(crate) fn cholesky_solve_in_place(a: &mut DMatrix<f64>, b: &mut DVector<f64>) -> bool {
    let n = a.nrows();
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if !(d.is_finite() && d > 0.0) {
            return false;
        }
        let l = d.sqrt();
        a[(j, j)] = l;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / l;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_in_place_cholesky_solves_a_positive_definite_system() {
        let m = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0]);
        let x = DVector::from_column_slice(&[1.0, -2.0, 0.5]);
        let mut a = m.clone();
        let mut b = &m * &x;
        assert!(cholesky_solve_in_place(&mut a, &mut b));
        assert!((b - x).amax() < 1e-14);
        let mut bad = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        let mut rhs = DVector::from_column_slice(&[1.0, 1.0]);
        assert!(!cholesky_solve_in_place(&mut bad, &mut rhs));
    }
}
