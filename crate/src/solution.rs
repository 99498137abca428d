//! The result of a solve: the transformation, the sums behind it, the
//! per-pair misclosures and corrections, and the statistics of the fit.

use crate::{rotation_angles, AngleConvention, ScaleRule, Transform, Warning};
use nalgebra::Vector3;

/// Which system's units a quantity is expressed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum System {
    /// The source system R (of the points `r`).
    Source,
    /// The target system S (of the points `s`).
    Target,
}

impl System {
    /// `"source"` or `"target"`.
    pub fn name(self) -> &'static str {
        match self {
            System::Source => "source",
            System::Target => "target",
        }
    }
}

/// The fit at one pair: `solution.pairs[i]` belongs to input pair `i` (it
/// holds no copy of the id, so a solve allocates nothing per pair but this
/// one vector). For excluded pairs the misclosure is a check residual: how
/// well the solution predicts the pair; their corrections are those that
/// would make them fit, split by k as for used pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairResidual {
    /// `b + ρBr`: the target point the solution predicts.
    pub predicted: Vector3<f64>,
    /// `e = s − b − ρBr` (target system units).
    pub misclosure: Vector3<f64>,
    /// `v`, added to the source point (source units).
    pub source_correction: Vector3<f64>,
    /// `w`, added to the target point (target units).
    pub target_correction: Vector3<f64>,
}

/// A solved roto-translation with scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// `s = b + ρBr`.
    pub transform: Transform,
    /// The k used.
    pub k: f64,
    /// The scale rule used.
    pub scale_rule: ScaleRule,
    /// The eigenvalues of N, descending; the first is P.
    pub eigenvalues: [f64; 4],
    /// `S = Σp|s'|²`.
    pub s: f64,
    /// `R = Σp|r'|²`.
    pub r: f64,
    /// `P = λ_max(N) = Σp s'·(Br')`.
    pub p: f64,
    /// `Σp` of the used pairs.
    pub weight_sum: f64,
    /// Weighted centroid of the used source points.
    pub source_centroid: Vector3<f64>,
    /// Weighted centroid of the used target points.
    pub target_centroid: Vector3<f64>,
    /// Number of used pairs.
    pub used: usize,
    /// Ω, the minimised sum: `Σp(k|w|² + |v|²)`; at k = 0, `Σp|w|²`.
    pub omega: f64,
    /// The redundancy: `3n − 7`, or `3n − 6` with a fixed scale.
    pub dof: usize,
    /// `σ0 = √(Ω/dof)`, in the units of [`Solution::sigma0_system`].
    pub sigma0: f64,
    /// The system whose units σ0 is in: target at k = 0, source otherwise.
    pub sigma0_system: System,
    /// Root mean square of the misclosure norms of the used pairs (target units).
    pub rms: f64,
    /// One entry per input pair, in input order (`pairs[i]` is input pair i).
    pub pairs: Vec<PairResidual>,
    /// What the solve noticed but did not refuse.
    pub warnings: Vec<Warning>,
}

impl Solution {
    /// The scale as parts per million: `(ρ − 1)·10⁶`.
    pub fn scale_ppm(&self) -> f64 {
        (self.transform.scale - 1.0) * 1e6
    }

    /// The rotation angles `[rx, ry, rz]` in arc-seconds.
    pub fn angles_arcsec(&self, convention: AngleConvention) -> [f64; 3] {
        rotation_angles(&self.transform.rotation, convention)
    }

    /// The relative eigen-gap `(λ1 − λ2)/λ1` of N.
    pub fn eigen_gap(&self) -> f64 {
        (self.eigenvalues[0] - self.eigenvalues[1]) / self.eigenvalues[0]
    }

    /// The inverse transformation, target to source.
    pub fn inverse(&self) -> Transform {
        self.transform.inverse()
    }
}
