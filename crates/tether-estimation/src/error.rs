//! The errors of identification.

use tether_rbd::RbdError;

/// What can go wrong in identification.
#[derive(Debug, thiserror::Error)]
pub enum EstimationError {
    /// The data do not excite some parameter combinations: the stacked regressor has rank
    /// `rank` of `columns`; `directions` names the parameters left without excitation (the
    /// columns that the pivoted QR puts last).
    #[error("rank-deficient data: rank {rank} of {columns}; not excited: {}", directions.join(", "))]
    RankDeficient {
        /// Numerical rank.
        rank: usize,
        /// Number of columns (parameters).
        columns: usize,
        /// Names of the unexcited parameters.
        directions: Vec<String>,
    },
    /// A sample holds a NaN or infinite value.
    #[error("sample {sample}: non-finite {what}")]
    NonFinite {
        /// Index of the sample.
        sample: usize,
        /// Which quantity.
        what: &'static str,
    },
    /// Wrong lengths.
    #[error("dimension mismatch for {what}: expected {expected}, got {got}")]
    DimensionMismatch {
        /// Which quantity.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// An option outside its range.
    #[error("invalid option {name} = {value}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is refused.
        reason: &'static str,
    },
    /// Too few samples for the number of parameters.
    #[error("{rows} regressor rows for {columns} parameters")]
    TooFewSamples {
        /// Rows.
        rows: usize,
        /// Parameters.
        columns: usize,
    },
    /// The dynamics library refused an input.
    #[error(transparent)]
    Model(#[from] RbdError),
}

pub(crate) fn check_len(
    what: &'static str,
    expected: usize,
    got: usize,
) -> Result<(), EstimationError> {
    if expected == got {
        Ok(())
    } else {
        Err(EstimationError::DimensionMismatch {
            what,
            expected,
            got,
        })
    }
}
