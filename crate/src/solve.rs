//! The closed form of the paper, end to end: checks, centroid reduction,
//! N and its largest eigenpair, scale, translation, corrections, statistics.

use crate::centroid::ReducedSums;
use crate::eigen::largest_eigenpair;
use crate::error::Field;
use crate::mirror::mirror_warning;
use crate::quaternion::{canonical, horn_matrix};
use crate::residuals::omega_term;
use crate::{
    corrections, scale, Options, PairResidual, PointPair, ScaleRule, Solution, SolveError, System,
    Transform, Warning, DEGENERATE_EIGEN_GAP, WEAK_EIGEN_GAP,
};

/// Solves for `s = b + ρBr` from the used pairs, least squares on the
/// corrections of both systems weighted by p and k (§2–§4 of the paper).
///
/// # Examples
/// ```
/// use rototrans::{solve, Options, PointPair};
/// let pairs = [
///     PointPair::new("1", [0.0, 0.0, 0.0], [10.0, 0.0, 0.0]),
///     PointPair::new("2", [1.0, 0.0, 0.0], [10.0, 2.0, 0.0]),
///     PointPair::new("3", [0.0, 1.0, 0.0], [8.0, 0.0, 0.0]),
///     PointPair::new("4", [0.0, 0.0, 1.0], [10.0, 0.0, 2.0]),
/// ];
/// let solution = solve(&pairs, &Options::default())?;
/// assert!((solution.transform.scale - 2.0).abs() < 1e-12);
/// assert!(solution.sigma0 < 1e-12);
/// # Ok::<(), rototrans::SolveError>(())
/// ```
pub fn solve(pairs: &[PointPair], options: &Options) -> Result<Solution, SolveError> {
    check_options(options)?;
    check_pairs(pairs)?;
    let sums = ReducedSums::of(pairs);
    if sums.count < 3 {
        return Err(SolveError::TooFewPairs { used: sums.count });
    }
    let k = options.k;

    let (eigenvalues, vector) = largest_eigenpair(horn_matrix(&sums.m))
        .ok_or(SolveError::RotationUndetermined { eigen_gap: 0.0 })?;
    let p = eigenvalues[0];
    let eigen_gap = (eigenvalues[0] - eigenvalues[1]) / p;
    let correlation = p / (sums.s * sums.r).sqrt();
    if !(p > 0.0 && correlation > DEGENERATE_EIGEN_GAP && eigen_gap > DEGENERATE_EIGEN_GAP) {
        return Err(SolveError::RotationUndetermined {
            eigen_gap: if eigen_gap.is_finite() {
                eigen_gap
            } else {
                0.0
            },
        });
    }

    let quaternion = canonical(vector);
    let rho = scale(options.scale, k, sums.s, sums.r, p);
    let mut transform = Transform::new(rho, quaternion, [0.0; 3]);
    transform.translation = sums.target_centroid - transform.rotation * sums.source_centroid * rho;

    let mut omega = 0.0;
    let mut misclosure_sq = 0.0;
    let residuals: Vec<PairResidual> = pairs
        .iter()
        .map(|pair| {
            let e = (pair.target - sums.target_centroid)
                - transform.rotation * (pair.source - sums.source_centroid) * rho;
            let (v, w) = corrections(&e, rho, &transform.rotation, k);
            if pair.used {
                omega += omega_term(pair.weight, k, &v, &w);
                misclosure_sq += e.norm_squared();
            }
            PairResidual {
                predicted: pair.target - e,
                misclosure: e,
                source_correction: v,
                target_correction: w,
            }
        })
        .collect();

    let parameters = if matches!(options.scale, ScaleRule::Fixed(_)) {
        6
    } else {
        7
    };
    let dof = 3 * sums.count - parameters;
    let mut warnings = Vec::new();
    if eigen_gap < WEAK_EIGEN_GAP {
        warnings.push(Warning::WeakGeometry { eigen_gap });
    }
    warnings.extend(mirror_warning(&sums, p));

    Ok(Solution {
        transform,
        k,
        scale_rule: options.scale,
        eigenvalues,
        s: sums.s,
        r: sums.r,
        p,
        weight_sum: sums.weight_sum,
        source_centroid: sums.source_centroid,
        target_centroid: sums.target_centroid,
        used: sums.count,
        omega,
        dof,
        sigma0: (omega / dof as f64).sqrt(),
        sigma0_system: if k == 0.0 {
            System::Target
        } else {
            System::Source
        },
        rms: (misclosure_sq / sums.count as f64).sqrt(),
        pairs: residuals,
        warnings,
    })
}

fn check_options(options: &Options) -> Result<(), SolveError> {
    if options.k.is_nan() || options.k < 0.0 {
        return Err(SolveError::BadK(options.k));
    }
    if let ScaleRule::Fixed(value) = options.scale {
        if !(value.is_finite() && value > 0.0) {
            return Err(SolveError::BadFixedScale(value));
        }
    }
    Ok(())
}

fn check_pairs(pairs: &[PointPair]) -> Result<(), SolveError> {
    for (index, pair) in pairs.iter().enumerate() {
        let fault = |field| SolveError::NonFinite {
            row: index + 1,
            id: pair.id.clone(),
            field,
        };
        for axis in 0..3 {
            if !pair.source[axis].is_finite() {
                return Err(fault(Field::Source(axis)));
            }
            if !pair.target[axis].is_finite() {
                return Err(fault(Field::Target(axis)));
            }
        }
        if !pair.weight.is_finite() {
            return Err(fault(Field::Weight));
        }
        if pair.weight <= 0.0 {
            return Err(SolveError::BadWeight {
                row: index + 1,
                id: pair.id.clone(),
                weight: pair.weight,
            });
        }
    }
    Ok(())
}
