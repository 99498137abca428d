//! The input model: one point pair per control point.
//!
//! A pair holds a point `r` in the source system R (the paper's "model") and
//! the same point `s` in the target system S (the "ground"), a weight `p > 0`
//! and a flag saying whether it takes part in the fit. Excluded pairs still
//! get a predicted target and a check residual from the solution.
//!
//! # Units
//! Coordinates are in whatever unit the data uses (metres for geodetic
//! data); both systems may use different units, the scale absorbs it.

use nalgebra::Vector3;

/// One pair of corresponding points.
///
/// # Examples
/// ```
/// use rototrans::PointPair;
/// let pair = PointPair::new("A1", [0.0, 0.0, 0.0], [10.0, 20.0, 30.0]).with_weight(2.0);
/// assert_eq!(pair.weight, 2.0);
/// assert!(pair.used);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PointPair {
    /// The point's name, as the user gave it.
    pub id: String,
    /// `r`: the point in the source system (x, y, z).
    pub source: Vector3<f64>,
    /// `s`: the point in the target system (X, Y, Z).
    pub target: Vector3<f64>,
    /// `p > 0`: the weight of the point (§3 of the paper); 1 when not given.
    pub weight: f64,
    /// Whether the pair takes part in the fit.
    pub used: bool,
}

impl PointPair {
    /// A used pair of weight 1.
    pub fn new(id: impl Into<String>, source: [f64; 3], target: [f64; 3]) -> Self {
        PointPair {
            id: id.into(),
            source: Vector3::from(source),
            target: Vector3::from(target),
            weight: 1.0,
            used: true,
        }
    }

    /// The same pair with weight `p`.
    pub fn with_weight(mut self, weight: f64) -> Self {
        self.weight = weight;
        self
    }

    /// The same pair, used in the fit or not.
    pub fn with_used(mut self, used: bool) -> Self {
        self.used = used;
        self
    }
}
