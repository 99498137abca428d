//! Weighted centroid reduction and the sums S, R, M of the reduced points,
//! in one pass (2.8, 3.2).
//!
//! Geocentric coordinates are ~6.4e6 m: sums of products of unreduced
//! coordinates lose every digit that matters. The sums are therefore
//! accumulated about the running weighted means (West's incremental
//! co-moment update), so no point is ever multiplied by another before its
//! centroid is taken off. One pass, no allocation.

use crate::PointPair;
use nalgebra::{Matrix3, Vector3};

/// The weighted centroids of the used pairs and the sums of the reduced
/// points `r' = r − r̄`, `s' = s − s̄`.
#[derive(Debug, Clone, PartialEq)]
pub struct ReducedSums {
    /// Number of used pairs.
    pub count: usize,
    /// `Σp` over the used pairs.
    pub weight_sum: f64,
    /// `r̄ = Σpr / Σp`.
    pub source_centroid: Vector3<f64>,
    /// `s̄ = Σps / Σp`.
    pub target_centroid: Vector3<f64>,
    /// `R = Σp|r'|²`.
    pub r: f64,
    /// `S = Σp|s'|²`.
    pub s: f64,
    /// `M = Σp r' s'ᵀ`, i.e. `M[(a, b)] = Σp r'_a s'_b`.
    pub m: Matrix3<f64>,
}

impl ReducedSums {
    /// Accumulates the used pairs of `pairs`.
    ///
    /// # Examples
    /// ```
    /// use rototrans::{PointPair, ReducedSums};
    /// let pairs = [
    ///     PointPair::new("a", [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
    ///     PointPair::new("b", [2.0, 0.0, 0.0], [3.0, 0.0, 0.0]),
    /// ];
    /// let sums = ReducedSums::of(&pairs);
    /// assert_eq!(sums.source_centroid.x, 1.0);
    /// assert_eq!(sums.r, 2.0);
    /// ```
    pub fn of(pairs: &[PointPair]) -> Self {
        let mut sums = ReducedSums {
            count: 0,
            weight_sum: 0.0,
            source_centroid: Vector3::zeros(),
            target_centroid: Vector3::zeros(),
            r: 0.0,
            s: 0.0,
            m: Matrix3::zeros(),
        };
        for pair in pairs.iter().filter(|pair| pair.used) {
            sums.add(pair.weight, &pair.source, &pair.target);
        }
        sums
    }

    fn add(&mut self, p: f64, r: &Vector3<f64>, s: &Vector3<f64>) {
        self.count += 1;
        self.weight_sum += p;
        let f = p / self.weight_sum;
        let dr = r - self.source_centroid;
        let ds = s - self.target_centroid;
        self.source_centroid += dr * f;
        self.target_centroid += ds * f;
        let dr_after = r - self.source_centroid;
        let ds_after = s - self.target_centroid;
        self.r += p * dr.dot(&dr_after);
        self.s += p * ds.dot(&ds_after);
        self.m += (dr * ds_after.transpose()) * p;
    }
}
