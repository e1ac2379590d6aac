//! The segment-wise hybrid task of a pre-programmed task file (Patel & Shadpey 2005, §5.2.1):
//! per segment the selection, the desired impedance and the desired wrench, switched at the
//! segment boundaries while the constraint frame stays the one of the configuration.

use nalgebra::Vector6;
use tether_constrained::AxisSelection;

use crate::error::check_finite;
use crate::{ControlError, Impedance, TaskFile};

/// One segment of the schedule: active on `[start, end)` of the previous segment's end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HybridSegment {
    /// End time (s); the last segment stays active after it.
    pub end: f64,
    /// Force or position control per axis of {C}.
    pub selection: AxisSelection,
    /// The desired impedance (diagonal in {C}).
    pub impedance: Impedance,
    /// The desired wrench the tool exerts on the environment ({C} axes).
    pub wrench: Vector6<f64>,
}

pub(crate) fn check_vector6(
    name: &'static str,
    x: &Vector6<f64>,
    ok: impl Fn(usize, f64) -> bool,
    reason: &'static str,
) -> Result<(), ControlError> {
    for (k, &value) in x.iter().enumerate() {
        if !(value.is_finite() && ok(k, value)) {
            return Err(ControlError::InvalidGain {
                name,
                value,
                reason,
            });
        }
    }
    Ok(())
}

impl HybridSegment {
    /// Checks the impedance and the wrench (see [`crate::AhicController`]).
    ///
    /// # Errors
    /// [`ControlError::InvalidGain`] for M_d, B_d ≤ 0 or K_d ≤ 0 on a position axis (< 0 on a
    /// force axis); `NonFinite` for the wrench.
    pub fn validate(&self) -> Result<(), ControlError> {
        let force_axis = self.selection.force_flags();
        let imp = &self.impedance;
        check_vector6("M_d", &imp.mass, |_, v| v > 0.0, "must be finite and > 0")?;
        check_vector6(
            "B_d",
            &imp.damping,
            |_, v| v > 0.0,
            "must be finite and > 0",
        )?;
        check_vector6(
            "K_d",
            &imp.stiffness,
            |k, v| v > 0.0 || (force_axis[k] && v == 0.0),
            "must be finite and > 0 on position axes (>= 0 on force axes)",
        )?;
        check_finite("desired wrench F_d", self.wrench.as_slice())
    }
}

/// Index of the segment active at `t`: the first whose end is after t, else the last.
pub(crate) fn active(segments: &[HybridSegment], t: f64) -> usize {
    segments
        .iter()
        .position(|s| t < s.end)
        .unwrap_or(segments.len() - 1)
}

impl TaskFile {
    /// The segments as a hybrid schedule: selection, impedance and force per segment, ending
    /// at the cumulated durations (t = 0 at the start of the task).
    pub fn hybrid_segments(&self) -> Vec<HybridSegment> {
        let mut end = 0.0;
        self.segments
            .iter()
            .map(|s| {
                end += s.duration;
                HybridSegment {
                    end,
                    selection: s.selection,
                    impedance: s.impedance,
                    wrench: s.force,
                }
            })
            .collect()
    }
}
