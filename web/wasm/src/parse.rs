//! The core's parser across the boundary: text in, columns out (ids
//! joined by U+001F, coordinates interleaved, lines as `Uint32Array`).

use crate::error::{Error, Fault};
use crate::ids::join_ids;
use crate::reserve::{parse_peak, reserve};
use rototrans::parse::{self, ParseError, ParsedPairs, Table};
use serde_json::json;
use wasm_bindgen::prelude::*;

/// Point pairs read from text, held in wasm memory until the wrapper has
/// taken its parts; free it right after.
#[wasm_bindgen]
pub struct ParsedPairsOutput {
    ids: String,
    source: Vec<f64>,
    target: Vec<f64>,
    weights: Vec<f64>,
    lines: Vec<u32>,
    has_weights: bool,
    unmatched: String,
}

#[wasm_bindgen]
impl ParsedPairsOutput {
    /// Number of pairs.
    pub fn count(&self) -> usize {
        self.weights.len()
    }

    /// The ids joined by U+001F.
    pub fn ids(&self) -> String {
        self.ids.clone()
    }

    /// Source points, interleaved; leaves it empty here.
    pub fn take_source(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.source)
    }

    /// Target points, interleaved; leaves it empty here.
    pub fn take_target(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.target)
    }

    /// Weights (1 where not given); leaves it empty here.
    pub fn take_weights(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.weights)
    }

    /// The 1-based line of each pair (source table for two tables); leaves it empty here.
    pub fn take_lines(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.lines)
    }

    /// Whether the input had a weight column.
    pub fn has_weights(&self) -> bool {
        self.has_weights
    }

    /// Ids in one table only, as JSON `[{"id", "table", "line"}]`.
    pub fn unmatched(&self) -> String {
        self.unmatched.clone()
    }
}

/// Points read from text, held in wasm memory until taken; free it right after.
#[wasm_bindgen]
pub struct ParsedPointsOutput {
    ids: String,
    points: Vec<f64>,
    lines: Vec<u32>,
}

#[wasm_bindgen]
impl ParsedPointsOutput {
    /// Number of points.
    pub fn count(&self) -> usize {
        self.lines.len()
    }

    /// The ids joined by U+001F.
    pub fn ids(&self) -> String {
        self.ids.clone()
    }

    /// The points, interleaved; leaves it empty here.
    pub fn take_points(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.points)
    }

    /// The 1-based line of each point; leaves it empty here.
    pub fn take_lines(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.lines)
    }
}

/// Point pairs from one table of text.
#[wasm_bindgen]
pub fn parse_pairs(text: &str) -> Result<ParsedPairsOutput, JsValue> {
    reserve(parse_peak(text.len()));
    pairs_output(parse::parse_pairs(text).map_err(|e| parse_error(&e))?).map_err(Fault::into_js)
}

/// Point pairs from a source and a target table, matched by id.
#[wasm_bindgen]
pub fn parse_two_tables(source: &str, target: &str) -> Result<ParsedPairsOutput, JsValue> {
    reserve(parse_peak(source.len() + target.len()));
    pairs_output(parse::parse_two_tables(source, target).map_err(|e| parse_error(&e))?)
        .map_err(Fault::into_js)
}

/// Points to transform from text.
#[wasm_bindgen]
pub fn parse_points(text: &str) -> Result<ParsedPointsOutput, JsValue> {
    reserve(parse_peak(text.len()));
    let points = parse::parse_points(text).map_err(|e| parse_error(&e))?;
    Ok(ParsedPointsOutput {
        ids: join_ids(points.iter().map(|p| p.id.as_str())).map_err(Fault::into_js)?,
        points: points.iter().flat_map(|p| p.point).collect(),
        lines: points.iter().map(|p| line32(p.line)).collect(),
    })
}

fn pairs_output(parsed: ParsedPairs) -> Result<ParsedPairsOutput, Fault> {
    let n = parsed.pairs.len();
    let mut out = ParsedPairsOutput {
        ids: join_ids(parsed.pairs.iter().map(|p| p.id.as_str()))?,
        source: Vec::with_capacity(3 * n),
        target: Vec::with_capacity(3 * n),
        weights: Vec::with_capacity(n),
        lines: parsed.lines.iter().map(|&line| line32(line)).collect(),
        has_weights: parsed.has_weights,
        unmatched: json!(parsed
            .unmatched
            .iter()
            .map(|u| json!({ "id": u.id, "table": table_name(u.table), "line": u.line }))
            .collect::<Vec<_>>())
        .to_string(),
    };
    for pair in &parsed.pairs {
        out.source.extend(pair.source.iter());
        out.target.extend(pair.target.iter());
        out.weights.push(pair.weight);
    }
    Ok(out)
}

fn line32(line: usize) -> u32 {
    u32::try_from(line).unwrap_or(u32::MAX)
}

fn table_name(table: Table) -> &'static str {
    match table {
        Table::Source => "source",
        Table::Target => "target",
    }
}

/// A parse error as a JavaScript `Error` with `line`, `column` and `table`.
fn parse_error(failure: &ParseError) -> JsValue {
    let error = Error::new(&failure.to_string());
    error.set_kind("parse");
    error.set_line(failure.line as f64);
    error.set_column(failure.column as f64);
    if let Some(table) = failure.table {
        error.set_table(table_name(table));
    }
    error.into()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn pairs_become_columns() {
        let parsed =
            parse::parse_pairs("id,x,y,z,X,Y,Z,w\nA,1,2,3,4,5,6,2\nB,7,8,9,10,11,12,1\n").unwrap();
        let mut out = pairs_output(parsed).unwrap();
        assert_eq!(out.count(), 2);
        assert_eq!(out.ids(), "A\u{1F}B");
        assert!(out.has_weights());
        assert_eq!(out.take_source(), [1.0, 2.0, 3.0, 7.0, 8.0, 9.0]);
        assert_eq!(out.take_target(), [4.0, 5.0, 6.0, 10.0, 11.0, 12.0]);
        assert_eq!(out.take_weights(), [2.0, 1.0]);
        assert_eq!(out.take_lines(), [2, 3]);
        assert_eq!(out.unmatched(), "[]");
    }

    #[test]
    fn unmatched_ids_as_json() {
        let parsed = parse::parse_two_tables("a 0 0 0\nb 1 0 0\n", "a 5 0 0\nc 1 1 1\n").unwrap();
        let out = pairs_output(parsed).unwrap();
        let unmatched: serde_json::Value = serde_json::from_str(&out.unmatched()).unwrap();
        assert_eq!(
            unmatched,
            serde_json::json!([
                {"id": "b", "table": "source", "line": 2},
                {"id": "c", "table": "target", "line": 2}
            ])
        );
    }
}
