//! `apply` across the boundary: a transformation (as JSON) on interleaved
//! points.

use crate::error::{input_error, Error};
use wasm_bindgen::prelude::*;

/// The images of `points` (interleaved x,y,z) under the transformation in
/// `transform` (JSON with `scale`, `quaternion`, `translation`), or under
/// its inverse.
#[wasm_bindgen]
pub fn apply(transform: &str, points: &[f64], inverse: bool) -> Result<Vec<f64>, JsValue> {
    let doc: serde_json::Value = serde_json::from_str(transform)
        .map_err(|e| input_error("transform", &format!("transform: {e}")))?;
    let forward = rototrans::transform_from_json(&doc).map_err(|e| input_error("transform", &e))?;
    let transform = if inverse { forward.inverse() } else { forward };
    if !points.chunks_exact(3).remainder().is_empty() {
        return Err(input_error(
            "points",
            &format!(
                "points: expected 3 coordinates per point, got {} numbers",
                points.len()
            ),
        ));
    }
    let mut images = Vec::with_capacity(points.len());
    for (index, p) in points.chunks_exact(3).enumerate() {
        if let Some(axis) = p.iter().position(|c| !c.is_finite()) {
            return Err(non_finite(index + 1, axis));
        }
        images.extend(transform.apply([p[0], p[1], p[2]]));
    }
    Ok(images)
}

fn non_finite(row: usize, axis: usize) -> JsValue {
    let name = ["x", "y", "z"].get(axis).copied().unwrap_or("?");
    let error = Error::new(&format!("point {row}: {name} is not a finite number"));
    error.set_kind("input");
    error.set_row(row as f64);
    error.set_field(name);
    error.into()
}
