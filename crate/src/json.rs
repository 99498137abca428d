//! The solution as JSON, in the stable schema `rototrans.solution/1` that
//! the command line writes, the browser exports and `apply` reads back.
//! The README documents every key.

use crate::{AngleConvention, PairResidual, PointPair, ScaleRule, Solution, Transform, Warning};
use nalgebra::{Matrix3, Vector3};
use serde_json::{json, Value};
use std::io::{self, Write};

/// The schema name written in every solution file.
pub const SOLUTION_SCHEMA: &str = "rototrans.solution/1";

/// The solution of `pairs` in the stable JSON schema (the ids come from
/// `pairs`, the solution's input, in the same order).
///
/// # Examples
/// ```
/// use rototrans::{solution_json, solve, Options, PointPair};
/// let pairs = [
///     PointPair::new("1", [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
///     PointPair::new("2", [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]),
///     PointPair::new("3", [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]),
/// ];
/// let json = solution_json(&solve(&pairs, &Options::default().with_k(f64::INFINITY))?, &pairs);
/// assert_eq!(json["k"], "inf");
/// assert_eq!(json["pairs"][1]["id"], "2");
/// # Ok::<(), rototrans::SolveError>(())
/// ```
pub fn solution_json(solution: &Solution, pairs: &[PointPair]) -> Value {
    let mut document = summary_json(solution);
    document["pairs"] = pairs
        .iter()
        .zip(&solution.pairs)
        .map(|(pair, fit)| pair_json(pair, fit))
        .collect();
    document
}

/// The solution document without its `pairs`: everything but the per-pair
/// results, small whatever the number of pairs.
pub fn summary_json(solution: &Solution) -> Value {
    let t = &solution.transform;
    let (scale_rule, fixed_scale) = match solution.scale_rule {
        ScaleRule::Estimated => ("estimated", Value::Null),
        ScaleRule::Horn => ("horn", Value::Null),
        ScaleRule::Fixed(v) => ("fixed", json!(v)),
    };
    json!({
        "schema": SOLUTION_SCHEMA,
        "scale": t.scale,
        "scale_ppm": solution.scale_ppm(),
        "quaternion": t.quaternion,
        "rotation": matrix(&t.rotation),
        "translation": vector(&t.translation),
        "k": k_json(solution.k),
        "scale_rule": scale_rule,
        "fixed_scale": fixed_scale,
        "eigenvalues": solution.eigenvalues,
        "eigen_gap": solution.eigen_gap(),
        "S": solution.s,
        "R": solution.r,
        "P": solution.p,
        "weight_sum": solution.weight_sum,
        "centroids": {
            "source": vector(&solution.source_centroid),
            "target": vector(&solution.target_centroid),
        },
        "used": solution.used,
        "omega": solution.omega,
        "dof": solution.dof,
        "sigma0": solution.sigma0,
        "sigma0_units": solution.sigma0_system.name(),
        "rms": solution.rms,
        "angles_arcsec": {
            "position_vector": solution.angles_arcsec(AngleConvention::PositionVector),
            "coordinate_frame": solution.angles_arcsec(AngleConvention::CoordinateFrame),
        },
        "inverse": transform_json(&solution.inverse()),
        "warnings": solution.warnings.iter().map(warning_json).collect::<Vec<_>>(),
    })
}

/// One entry of the document's `pairs`: input pair `pair` and its fit.
pub fn pair_json(pair: &PointPair, fit: &PairResidual) -> Value {
    json!({
        "id": pair.id,
        "used": pair.used,
        "weight": pair.weight,
        "predicted": vector(&fit.predicted),
        "misclosure": vector(&fit.misclosure),
        "misclosure_norm": fit.misclosure.norm(),
        "source_correction": vector(&fit.source_correction),
        "source_correction_norm": fit.source_correction.norm(),
        "target_correction": vector(&fit.target_correction),
        "target_correction_norm": fit.target_correction.norm(),
    })
}

/// Writes the solution document of `pairs` to `out`, indented, one pair per line, and
/// without ever holding the whole document in memory (1e6 pairs stream).
/// It parses to the same value as [`solution_json`].
///
/// # Examples
/// ```
/// use rototrans::{solution_json, solve, write_solution_json, Options, PointPair};
/// let pairs = [
///     PointPair::new("1", [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
///     PointPair::new("2", [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]),
///     PointPair::new("3", [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]),
/// ];
/// let solution = solve(&pairs, &Options::default())?;
/// let mut text = Vec::new();
/// write_solution_json(&solution, &pairs, &mut text)?;
/// let parsed: serde_json::Value = serde_json::from_slice(&text)?;
/// assert_eq!(parsed, solution_json(&solution, &pairs));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_solution_json(
    solution: &Solution,
    pairs: &[PointPair],
    out: &mut dyn Write,
) -> io::Result<()> {
    let summary = serde_json::to_string_pretty(&summary_json(solution))?;
    let head = summary.strip_suffix('}').unwrap_or(&summary).trim_end();
    write!(out, "{head},\n  \"pairs\": [")?;
    for (index, (pair, fit)) in pairs.iter().zip(&solution.pairs).enumerate() {
        let separator = if index == 0 { "" } else { "," };
        write!(out, "{separator}\n    ")?;
        serde_json::to_writer(&mut *out, &pair_json(pair, fit))?;
    }
    let close = if solution.pairs.is_empty() {
        ""
    } else {
        "\n  "
    };
    writeln!(out, "{close}]\n}}")
}

/// A transformation alone: `scale`, `quaternion`, `rotation`, `translation`.
pub fn transform_json(t: &Transform) -> Value {
    json!({
        "scale": t.scale,
        "quaternion": t.quaternion,
        "rotation": matrix(&t.rotation),
        "translation": vector(&t.translation),
    })
}

/// Reads the transformation back from a solution (or [`transform_json`])
/// document: its `scale`, `quaternion` and `translation`.
///
/// # Examples
/// ```
/// let doc = serde_json::json!({"scale": 2.0, "quaternion": [1, 0, 0, 0], "translation": [1, 2, 3]});
/// let t = rototrans::transform_from_json(&doc)?;
/// assert_eq!(t.apply([1.0, 0.0, 0.0]), [3.0, 2.0, 3.0]);
/// # Ok::<(), String>(())
/// ```
pub fn transform_from_json(doc: &Value) -> Result<Transform, String> {
    let number = |value: &Value, key: &str| {
        value
            .as_f64()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("solution: \"{key}\" must be a finite number"))
    };
    let array = |key: &str, len: usize| -> Result<Vec<f64>, String> {
        let items = doc[key]
            .as_array()
            .filter(|items| items.len() == len)
            .ok_or_else(|| format!("solution: \"{key}\" must be an array of {len} numbers"))?;
        items.iter().map(|item| number(item, key)).collect()
    };
    let scale = number(&doc["scale"], "scale")?;
    if scale <= 0.0 {
        return Err("solution: \"scale\" must be greater than 0".into());
    }
    let q = array("quaternion", 4)?;
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    if (norm - 1.0).abs() > 1e-6 {
        return Err(format!(
            "solution: \"quaternion\" must be a unit quaternion, its norm is {norm}"
        ));
    }
    let b = array("translation", 3)?;
    Ok(Transform::new(
        scale,
        [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm],
        [b[0], b[1], b[2]],
    ))
}

/// `k` as JSON: a number, or the string `"inf"`.
pub fn k_json(k: f64) -> Value {
    if k == f64::INFINITY {
        json!("inf")
    } else {
        json!(k)
    }
}

fn warning_json(warning: &Warning) -> Value {
    let mut value = json!({ "code": warning.code(), "message": warning.to_string() });
    match warning {
        Warning::WeakGeometry { eigen_gap } => value["eigen_gap"] = json!(eigen_gap),
        Warning::MirrorImage {
            misfit,
            likely_swap,
        } => {
            value["misfit"] = json!(misfit);
            value["likely_swap"] = json!(likely_swap.code());
        }
    }
    value
}

fn vector(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn matrix(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}
