//! Failures as JavaScript `Error` objects with structured fields.
//!
//! The message is always the core's `Display` text; the extra own
//! properties let the TypeScript wrapper build its typed errors:
//! `kind` (`"parse"`, `"solve"`, `"input"`), for parse errors `line`,
//! `column` and `table`, for solve errors `code` and, where one pair or
//! option is at fault, `row`, `id` and `field`.

use rototrans::SolveError;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsValue;

#[wasm_bindgen]
extern "C" {
    /// The global JavaScript `Error` class.
    pub(crate) type Error;

    #[wasm_bindgen(constructor)]
    pub(crate) fn new(message: &str) -> Error;

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_kind(this: &Error, kind: &str);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_code(this: &Error, code: &str);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_line(this: &Error, line: f64);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_column(this: &Error, column: f64);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_table(this: &Error, table: &str);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_row(this: &Error, row: f64);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_id(this: &Error, id: &str);

    #[wasm_bindgen(method, setter)]
    pub(crate) fn set_field(this: &Error, field: &str);
}

/// A plain input failure (wrong array lengths, bad transform, …): an
/// `Error` of kind `"input"` naming `field`.
pub(crate) fn input_error(field: &str, message: &str) -> JsValue {
    let error = Error::new(message);
    error.set_kind("input");
    error.set_field(field);
    error.into()
}

/// The solve failure `code` on option `field`, for failures the core has
/// no variant for (an unknown scale rule).
pub(crate) fn option_error(code: &str, field: &str, message: &str) -> JsValue {
    let error = Error::new(message);
    error.set_kind("solve");
    error.set_code(code);
    error.set_field(field);
    error.into()
}

/// A solve error, with its code and the pair or option at fault.
pub(crate) fn solve_error(failure: &SolveError) -> JsValue {
    let error = Error::new(&failure.to_string());
    error.set_kind("solve");
    match failure {
        SolveError::TooFewPairs { .. } => error.set_code("too-few-pairs"),
        SolveError::NonFinite { row, id, field } => {
            error.set_code("non-finite");
            error.set_row(*row as f64);
            error.set_id(id);
            error.set_field(&field.to_string());
        }
        SolveError::BadWeight { row, id, .. } => {
            error.set_code("bad-weight");
            error.set_row(*row as f64);
            error.set_id(id);
            error.set_field("weight");
        }
        SolveError::BadK(_) => {
            error.set_code("bad-k");
            error.set_field("k");
        }
        SolveError::BadFixedScale(_) => {
            error.set_code("bad-fixed-scale");
            error.set_field("fixedScale");
        }
        SolveError::RotationUndetermined { .. } => error.set_code("rotation-undetermined"),
    }
    error.into()
}
