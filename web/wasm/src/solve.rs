//! `solve` across the boundary: columnar typed arrays in, the summary as
//! JSON and the per-pair results as typed arrays out.

use crate::error::{option_error, solve_error, Fault};
use crate::ids::split_ids;
use crate::reserve::{reserve, solve_peak};
use rototrans::{summary_json, Options, PointPair, ScaleRule, Solution};
use wasm_bindgen::prelude::*;

/// A solved roto-translation held in wasm memory until the wrapper has
/// taken its parts; free it right after.
#[wasm_bindgen]
pub struct SolveOutput {
    summary: String,
    predicted: Vec<f64>,
    misclosure: Vec<f64>,
    misclosure_norm: Vec<f64>,
    source_correction: Vec<f64>,
    source_correction_norm: Vec<f64>,
    target_correction: Vec<f64>,
    target_correction_norm: Vec<f64>,
}

#[wasm_bindgen]
impl SolveOutput {
    /// The solution in schema `rototrans.solution/1` without `pairs`, as JSON.
    pub fn summary(&self) -> String {
        self.summary.clone()
    }

    /// `b + ρBr` per pair, interleaved (3 per pair); leaves it empty here.
    pub fn take_predicted(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.predicted)
    }

    /// `e = s − b − ρBr` per pair, interleaved; leaves it empty here.
    pub fn take_misclosure(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.misclosure)
    }

    /// `|e|` per pair; leaves it empty here.
    pub fn take_misclosure_norm(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.misclosure_norm)
    }

    /// `v` per pair, interleaved; leaves it empty here.
    pub fn take_source_correction(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.source_correction)
    }

    /// `|v|` per pair; leaves it empty here.
    pub fn take_source_correction_norm(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.source_correction_norm)
    }

    /// `w` per pair, interleaved; leaves it empty here.
    pub fn take_target_correction(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.target_correction)
    }

    /// `|w|` per pair; leaves it empty here.
    pub fn take_target_correction_norm(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.target_correction_norm)
    }
}

/// Solves for `s = b + ρBr` from columnar pairs: `ids` joined by U+001F,
/// `source` and `target` interleaved (3 per pair), `weights` and `used`
/// (0 or 1) one per pair; `scale` is `"estimated"`, `"horn"` or `"fixed"`
/// (then `fixed_scale` is the scale).
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
pub fn solve(
    ids: &str,
    source: &[f64],
    target: &[f64],
    weights: &[f64],
    used: &[u8],
    k: f64,
    scale: &str,
    fixed_scale: f64,
) -> Result<SolveOutput, JsValue> {
    reserve(solve_peak(weights.len()));
    let rule = scale_rule(scale, fixed_scale)
        .map_err(|message| option_error("bad-scale-rule", "scale", &message))?;
    let options = Options::default().with_k(k).with_scale(rule);
    let pairs = point_pairs(ids, source, target, weights, used).map_err(Fault::into_js)?;
    let solution = rototrans::solve(&pairs, &options).map_err(|e| solve_error(&e))?;
    drop(pairs);
    Ok(output(solution))
}

fn scale_rule(scale: &str, fixed_scale: f64) -> Result<ScaleRule, String> {
    match scale {
        "estimated" => Ok(ScaleRule::Estimated),
        "horn" => Ok(ScaleRule::Horn),
        "fixed" => Ok(ScaleRule::Fixed(fixed_scale)),
        other => Err(format!(
            "scale must be \"estimated\", \"horn\" or \"fixed\", got \"{other}\""
        )),
    }
}

fn point_pairs(
    ids: &str,
    source: &[f64],
    target: &[f64],
    weights: &[f64],
    used: &[u8],
) -> Result<Vec<PointPair>, Fault> {
    let count = weights.len();
    let check = |field: &'static str, len: usize, per_pair: usize| {
        if len == per_pair * count {
            Ok(())
        } else {
            Err(Fault::new(
                field,
                format!(
                    "{field}: expected {} numbers for {count} pairs, got {len}",
                    per_pair * count
                ),
            ))
        }
    };
    check("source", source.len(), 3)?;
    check("target", target.len(), 3)?;
    check("used", used.len(), 1)?;
    let ids = split_ids(ids, count)?;
    Ok(ids
        .into_iter()
        .zip(source.chunks_exact(3).zip(target.chunks_exact(3)))
        .zip(weights.iter().zip(used))
        .map(|((id, (r, s)), (&weight, &used))| {
            PointPair::new(id, [r[0], r[1], r[2]], [s[0], s[1], s[2]])
                .with_weight(weight)
                .with_used(used != 0)
        })
        .collect())
}

fn output(solution: Solution) -> SolveOutput {
    let pairs = &solution.pairs;
    let n = pairs.len();
    let mut out = SolveOutput {
        summary: summary_json(&solution).to_string(),
        predicted: Vec::with_capacity(3 * n),
        misclosure: Vec::with_capacity(3 * n),
        misclosure_norm: Vec::with_capacity(n),
        source_correction: Vec::with_capacity(3 * n),
        source_correction_norm: Vec::with_capacity(n),
        target_correction: Vec::with_capacity(3 * n),
        target_correction_norm: Vec::with_capacity(n),
    };
    for pair in pairs {
        out.predicted.extend(pair.predicted.iter());
        out.misclosure.extend(pair.misclosure.iter());
        out.misclosure_norm.push(pair.misclosure.norm());
        out.source_correction.extend(pair.source_correction.iter());
        out.source_correction_norm
            .push(pair.source_correction.norm());
        out.target_correction.extend(pair.target_correction.iter());
        out.target_correction_norm
            .push(pair.target_correction.norm());
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const SOURCE: [f64; 9] = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    const TARGET: [f64; 9] = [5.0, 0.0, 0.0, 5.0, 2.0, 0.0, 3.0, 0.0, 0.0];

    #[test]
    fn columns_become_pairs_in_order() {
        let pairs = point_pairs(
            "a\u{1F}b\u{1F}c",
            &SOURCE,
            &TARGET,
            &[1.0, 2.0, 3.0],
            &[1, 0, 1],
        )
        .unwrap();
        assert_eq!(pairs.len(), 3);
        assert_eq!(pairs[1].id, "b");
        assert_eq!(pairs[1].source.x, 1.0);
        assert_eq!(pairs[2].target.x, 3.0);
        assert_eq!(pairs[2].weight, 3.0);
        assert!(!pairs[1].used && pairs[2].used);
    }

    #[test]
    fn lengths_must_fit_the_count() {
        let fault =
            point_pairs("a\u{1F}b\u{1F}c", &SOURCE[..8], &TARGET, &[1.0; 3], &[1; 3]).unwrap_err();
        assert_eq!(fault.field, "source");
        assert_eq!(
            fault.message,
            "source: expected 9 numbers for 3 pairs, got 8"
        );
        let fault =
            point_pairs("a\u{1F}b\u{1F}c", &SOURCE, &TARGET, &[1.0; 3], &[1; 2]).unwrap_err();
        assert_eq!(fault.field, "used");
        let fault = point_pairs("a\u{1F}b", &SOURCE, &TARGET, &[1.0; 3], &[1; 3]).unwrap_err();
        assert_eq!(fault.field, "ids");
    }

    #[test]
    fn scale_rules_by_name() {
        assert_eq!(scale_rule("horn", 0.0), Ok(ScaleRule::Horn));
        assert_eq!(scale_rule("fixed", 2.0), Ok(ScaleRule::Fixed(2.0)));
        assert_eq!(
            scale_rule("Horn", 1.0),
            Err("scale must be \"estimated\", \"horn\" or \"fixed\", got \"Horn\"".into())
        );
    }

    #[test]
    fn output_has_the_summary_without_pairs_and_one_column_entry_per_pair() {
        let pairs = point_pairs("a\u{1F}b\u{1F}c", &SOURCE, &TARGET, &[1.0; 3], &[1; 3]).unwrap();
        let solution = rototrans::solve(&pairs, &Options::default()).unwrap();
        let expected = solution.pairs.clone();
        let mut out = output(solution);
        let summary: serde_json::Value = serde_json::from_str(&out.summary()).unwrap();
        assert_eq!(summary["schema"], "rototrans.solution/1");
        assert!(summary.get("pairs").is_none());
        assert!((summary["scale"].as_f64().unwrap() - 2.0).abs() < 1e-12);
        let misclosure = out.take_misclosure();
        let norms = out.take_target_correction_norm();
        assert_eq!(misclosure.len(), 9);
        assert_eq!(misclosure[3..6], *expected[1].misclosure.as_slice());
        assert_eq!(norms[2], expected[2].target_correction.norm());
        assert_eq!(out.take_predicted().len(), 9);
        assert!(out.take_predicted().is_empty(), "taken once");
    }
}
