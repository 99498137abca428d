//! What a solve refuses, as values: every error names the pair (its id and
//! its 1-based position in the input) or the option at fault.

use std::fmt;

/// The coordinate field a non-finite number was found in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// Source x, y or z (0, 1, 2).
    Source(usize),
    /// Target X, Y or Z (0, 1, 2).
    Target(usize),
    /// The weight.
    Weight,
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const SOURCE: [&str; 3] = ["x", "y", "z"];
        const TARGET: [&str; 3] = ["X", "Y", "Z"];
        match *self {
            Field::Source(i) => write!(f, "source {}", SOURCE.get(i).unwrap_or(&"?")),
            Field::Target(i) => write!(f, "target {}", TARGET.get(i).unwrap_or(&"?")),
            Field::Weight => write!(f, "weight"),
        }
    }
}

/// Why a solve was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// Fewer than three pairs take part in the fit.
    TooFewPairs {
        /// How many pairs are used.
        used: usize,
    },
    /// A coordinate or a weight is NaN or infinite.
    NonFinite {
        /// 1-based position of the pair in the input.
        row: usize,
        /// The pair's id.
        id: String,
        /// Which field.
        field: Field,
    },
    /// A weight is zero or negative.
    BadWeight {
        /// 1-based position of the pair in the input.
        row: usize,
        /// The pair's id.
        id: String,
        /// The weight given.
        weight: f64,
    },
    /// `k` is negative or NaN.
    BadK(f64),
    /// A fixed scale that is not a positive finite number.
    BadFixedScale(f64),
    /// The points do not determine the rotation: coincident or collinear
    /// points (the two largest eigenvalues of N coincide).
    RotationUndetermined {
        /// The relative eigen-gap `(λ1 − λ2)/λ1` found.
        eigen_gap: f64,
    },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::TooFewPairs { used } => write!(
                f,
                "at least 3 used point pairs are needed, {used} {} used",
                if *used == 1 { "is" } else { "are" }
            ),
            SolveError::NonFinite { row, id, field } => write!(
                f,
                "pair {row} (id \"{id}\"): {field} is not a finite number"
            ),
            SolveError::BadWeight { row, id, weight } => write!(
                f,
                "pair {row} (id \"{id}\"): weight must be greater than 0, got {weight}"
            ),
            SolveError::BadK(k) => write!(f, "k must be a number in [0, inf], got {k}"),
            SolveError::BadFixedScale(v) => {
                write!(f, "a fixed scale must be a positive finite number, got {v}")
            }
            SolveError::RotationUndetermined { eigen_gap } => write!(
                f,
                "the rotation is undetermined: the used points are coincident or collinear \
                 (relative eigen-gap {eigen_gap:.1e})"
            ),
        }
    }
}

impl std::error::Error for SolveError {}
