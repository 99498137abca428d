//! rototrans: the 3D roto-translation with scale (7-parameter similarity,
//! "Helmert") between two sets of corresponding points, solved in closed
//! form the way Sansò (1976) does it: quaternions, centroid reduction, the
//! extreme eigenpair of a 4×4 matrix, least squares on the corrections of
//! both systems with per-point weights p and weight ratio k.
//!
//! # Conventions
//! `s = b + ρBr`: source point r, target point s, translation b, scale ρ,
//! proper rotation B (active, right-handed) from the unit quaternion
//! `q = (q0, q1, q2, q3)`, scalar first, `q0 ≥ 0`. Corrections are added to
//! the observed values. See [`rotation_angles`] for the angle conventions.
//!
//! # Examples
//! ```
//! use rototrans::{solve, Options, PointPair};
//! let pairs = [
//!     PointPair::new("1", [0.0, 0.0, 0.0], [5.0, 0.0, 0.0]),
//!     PointPair::new("2", [1.0, 0.0, 0.0], [5.0, 1.0, 0.0]),
//!     PointPair::new("3", [0.0, 1.0, 0.0], [4.0, 0.0, 0.0]),
//! ];
//! let solution = solve(&pairs, &Options::default())?;
//! let s = solution.transform.apply([2.0, 0.0, 0.0]);
//! assert!((s[1] - 2.0).abs() < 1e-12);
//! # Ok::<(), rototrans::SolveError>(())
//! ```

mod angles;
mod centroid;
mod eigen;
mod error;
mod json;
mod mirror;
mod options;
mod pair;
pub mod parse;
mod quaternion;
mod residuals;
mod scale;
mod solution;
mod solve;
mod transform;
mod warning;

/// The linear-algebra crate of the public types (`Vector3`, `Matrix3`).
pub use nalgebra;

pub use angles::{rotation_angles, AngleConvention, ARCSEC_PER_RADIAN};
pub use centroid::ReducedSums;
pub use error::{Field, SolveError};
pub use json::{
    k_json, pair_json, solution_json, summary_json, transform_from_json, transform_json,
    write_solution_json, SOLUTION_SCHEMA,
};
pub use options::{
    Options, ScaleRule, DEGENERATE_EIGEN_GAP, MIRROR_IMPROVEMENT, MIRROR_MIN_MISFIT, WEAK_EIGEN_GAP,
};
pub use pair::PointPair;
pub use parse::{
    parse_pairs, parse_points, parse_two_tables, NamedPoint, ParseError, ParsedPairs, Table,
    Unmatched,
};
pub use quaternion::{horn_matrix, rotation_matrix};
pub use residuals::corrections;
pub use scale::scale;
pub use solution::{PairResidual, Solution, System};
pub use solve::solve;
pub use transform::Transform;
pub use warning::{AxisSwap, Warning};
