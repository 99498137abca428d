//! Mirror images: one system left-handed (N,E,H against E,N,H).
//!
//! No proper rotation fits a reflection; the sign is `det M < 0` together
//! with a poor fit `1 − P/√(S·R)`. The likely cause is found by trying each
//! axis exchange or sign change on the source points: it permutes or negates
//! rows of M, and the one whose N has the largest eigenvalue fits best.

use crate::centroid::ReducedSums;
use crate::eigen::largest_eigenpair;
use crate::quaternion::horn_matrix;
use crate::{AxisSwap, Warning, MIRROR_MISFIT};
use nalgebra::Matrix3;

/// The mirror-image warning for these sums with largest eigenvalue `p`, if any.
pub(crate) fn mirror_warning(sums: &ReducedSums, p: f64) -> Option<Warning> {
    let misfit = 1.0 - p / (sums.s * sums.r).sqrt();
    if sums.m.determinant() >= 0.0 || misfit <= MIRROR_MISFIT {
        return None;
    }
    let fit = |swap: AxisSwap| {
        let m = changed_rows(&sums.m, swap);
        largest_eigenpair(horn_matrix(&m)).map_or(f64::NEG_INFINITY, |(values, _)| values[0])
    };
    let likely_swap = AxisSwap::ALL
        .into_iter()
        .max_by(|a, b| fit(*a).total_cmp(&fit(*b)))?;
    Some(Warning::MirrorImage {
        misfit,
        likely_swap,
    })
}

/// M of the source points changed by `swap` (its rows are the source axes).
fn changed_rows(m: &Matrix3<f64>, swap: AxisSwap) -> Matrix3<f64> {
    let mut out = *m;
    for column in 0..3 {
        let [x, y, z] = swap.apply([m[(0, column)], m[(1, column)], m[(2, column)]]);
        out[(0, column)] = x;
        out[(1, column)] = y;
        out[(2, column)] = z;
    }
    out
}
