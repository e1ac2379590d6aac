//! What the constraint families of this folder share: their name and frame ([`Label`]) and the
//! [`HolonomicConstraint`] implementation of a scleronomic family (`Φ_t = 0`: every row from the
//! frame's placement and twist alone, with the row data of [`crate::constraint`]), so that a
//! family file holds only its geometry ([`Family::rows`]).
//!
//! Families also give the first derivatives of their rows ([`Family::row_derivatives`]), so
//! every constraint of this folder has [`HolonomicConstraint::has_derivatives`].
//!
//! Row names: a one-row family names its row after the constraint; a family of several rows
//! names row `i` `name[suffix_i]` ([`Family::ROWS`]).

use nalgebra::{Isometry3, Vector3, Vector6};

use crate::constraint::{ConstraintRow, HolonomicConstraint, RowDerivatives};
use crate::ConstrainedError;

/// The constraint's name (used in errors) and the model frame it acts on.
#[derive(Debug, Clone)]
pub struct Label {
    /// The constraint's name.
    pub name: String,
    /// The model frame the constraint acts on.
    pub frame: String,
}

impl Label {
    /// The label of constraint `name` on frame `frame`.
    pub fn new(name: &str, frame: &str) -> Self {
        Self {
            name: name.to_string(),
            frame: frame.to_string(),
        }
    }
}

/// The constrained frame at one instant: its world placement and world-aligned twist `[V; Ω]`.
#[derive(Debug, Clone, Copy)]
pub struct FrameMotion<'a> {
    /// `(R, p)`.
    pub pose: &'a Isometry3<f64>,
    /// `[V; Ω]`.
    pub twist: &'a Vector6<f64>,
}

impl FrameMotion<'_> {
    /// The origin `p`.
    pub fn origin(&self) -> Vector3<f64> {
        self.pose.translation.vector
    }

    /// The angular velocity `Ω`.
    pub fn angular_velocity(&self) -> Vector3<f64> {
        self.twist.fixed_rows::<3>(3).into_owned()
    }
}

/// The geometry of a scleronomic constraint family. Not nameable outside the crate: external
/// constraints implement [`HolonomicConstraint`] directly.
pub trait Family: std::fmt::Debug + Send + Sync {
    /// Suffixes of the row names, one per row (`[""]` for a one-row family).
    const ROWS: &'static [&'static str];

    /// Name and frame.
    fn label(&self) -> &Label;

    /// Writes every row (`out` has one entry per [`Self::ROWS`]) for the frame at `at`.
    ///
    /// # Errors
    /// [`ConstrainedError::DegenerateGeometry`] where the gradient is undefined.
    fn rows(&self, at: FrameMotion<'_>, out: &mut [ConstraintRow]) -> Result<(), ConstrainedError>;

    /// Writes the derivatives of every row (one entry per [`Self::ROWS`]) for the frame at `at`
    /// (see [`RowDerivatives`]; `Φ_t = 0`, so the time-derivative gradient stays zero).
    ///
    /// # Errors
    /// As [`Self::rows`].
    fn row_derivatives(
        &self,
        at: FrameMotion<'_>,
        out: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError>;
}

impl<F: Family> HolonomicConstraint for F {
    fn frame_name(&self) -> &str {
        &self.label().frame
    }

    fn dim(&self) -> usize {
        F::ROWS.len()
    }

    fn row_name(&self, row: usize) -> String {
        match F::ROWS[row] {
            "" => self.label().name.clone(),
            suffix => format!("{}[{suffix}]", self.label().name),
        }
    }

    fn evaluate(
        &self,
        _t: f64,
        world_from_frame: &Isometry3<f64>,
        twist: &Vector6<f64>,
        rows: &mut [ConstraintRow],
    ) -> Result<(), ConstrainedError> {
        let at = FrameMotion {
            pose: world_from_frame,
            twist,
        };
        self.rows(at, rows)
    }

    fn has_derivatives(&self) -> bool {
        true
    }

    fn evaluate_derivatives(
        &self,
        _t: f64,
        world_from_frame: &Isometry3<f64>,
        twist: &Vector6<f64>,
        rows: &mut [RowDerivatives],
    ) -> Result<(), ConstrainedError> {
        let at = FrameMotion {
            pose: world_from_frame,
            twist,
        };
        self.row_derivatives(at, rows)
    }
}
