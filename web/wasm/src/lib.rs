//! The WebAssembly binding of the rototrans core, and the only place
//! wasm-bindgen appears.
//!
//! Thin by design: it converts between JavaScript values and the core and
//! holds no solver logic. Coordinates cross as `Float64Array`s
//! (interleaved x,y,z), ids as one string joined by U+001F, the solution
//! summary as JSON in schema `rototrans.solution/1` (without `pairs`, whose
//! columns come back as typed arrays). Nothing a user passes can panic: a
//! panic would kill the module for the life of the page. Every failure is
//! a JavaScript `Error` with the core's message and structured fields (see
//! [`error`]).

mod apply;
mod error;
mod ids;
mod parse;
mod reserve;
mod solve;

pub use apply::apply;
pub use parse::{
    parse_pairs, parse_points, parse_two_tables, ParsedPairsOutput, ParsedPointsOutput,
};
pub use solve::{solve, SolveOutput};

use wasm_bindgen::prelude::*;

/// The character between two ids in a joined id string (U+001F).
#[wasm_bindgen]
pub fn id_separator() -> String {
    ids::ID_SEPARATOR.to_string()
}
