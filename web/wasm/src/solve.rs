//! `solve` across the boundary: columnar typed arrays in, the summary as
//! JSON and the per-pair results as typed arrays out.

use crate::error::{input_error, option_error, solve_error};
use crate::ids::split_ids;
use rototrans::{solution_json, Options, PointPair, ScaleRule, Solution};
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
    let options = Options::default()
        .with_k(k)
        .with_scale(scale_rule(scale, fixed_scale)?);
    let pairs = point_pairs(ids, source, target, weights, used)?;
    let solution = rototrans::solve(&pairs, &options).map_err(|e| solve_error(&e))?;
    drop(pairs);
    Ok(output(solution))
}

fn scale_rule(scale: &str, fixed_scale: f64) -> Result<ScaleRule, JsValue> {
    match scale {
        "estimated" => Ok(ScaleRule::Estimated),
        "horn" => Ok(ScaleRule::Horn),
        "fixed" => Ok(ScaleRule::Fixed(fixed_scale)),
        other => Err(option_error(
            "bad-scale-rule",
            "scale",
            &format!("scale must be \"estimated\", \"horn\" or \"fixed\", got \"{other}\""),
        )),
    }
}

fn point_pairs(
    ids: &str,
    source: &[f64],
    target: &[f64],
    weights: &[f64],
    used: &[u8],
) -> Result<Vec<PointPair>, JsValue> {
    let count = weights.len();
    let check = |field: &str, len: usize, per_pair: usize| {
        if len == per_pair * count {
            Ok(())
        } else {
            Err(input_error(
                field,
                &format!(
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

fn output(mut solution: Solution) -> SolveOutput {
    let pairs = std::mem::take(&mut solution.pairs);
    let mut summary = solution_json(&solution);
    if let Some(map) = summary.as_object_mut() {
        map.remove("pairs");
    }
    let n = pairs.len();
    let mut out = SolveOutput {
        summary: summary.to_string(),
        predicted: Vec::with_capacity(3 * n),
        misclosure: Vec::with_capacity(3 * n),
        misclosure_norm: Vec::with_capacity(n),
        source_correction: Vec::with_capacity(3 * n),
        source_correction_norm: Vec::with_capacity(n),
        target_correction: Vec::with_capacity(3 * n),
        target_correction_norm: Vec::with_capacity(n),
    };
    for pair in &pairs {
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
