//! Point ids across the boundary as one string: the ids joined by
//! [`ID_SEPARATOR`] (U+001F, the ASCII unit separator), one copy instead of
//! a million small strings.

use crate::error::input_error;
use wasm_bindgen::JsValue;

/// The character between two ids in a joined id string.
pub const ID_SEPARATOR: char = '\u{1F}';

/// The `count` ids of a joined id string (`""` holds no id when `count` is 0).
pub fn split_ids(joined: &str, count: usize) -> Result<Vec<String>, JsValue> {
    if count == 0 {
        return if joined.is_empty() {
            Ok(Vec::new())
        } else {
            Err(input_error("ids", "ids: 0 pairs but some ids were given"))
        };
    }
    let ids: Vec<String> = joined.split(ID_SEPARATOR).map(str::to_owned).collect();
    if ids.len() == count {
        Ok(ids)
    } else {
        Err(input_error(
            "ids",
            &format!("ids: expected {count} ids, got {}", ids.len()),
        ))
    }
}

/// The ids joined by [`ID_SEPARATOR`]; an error if an id holds the separator.
pub fn join_ids<'a>(ids: impl Iterator<Item = &'a str>) -> Result<String, JsValue> {
    let mut joined = String::new();
    for (index, id) in ids.enumerate() {
        if id.contains(ID_SEPARATOR) {
            return Err(input_error(
                "ids",
                &format!("id {}: contains the control character U+001F", index + 1),
            ));
        }
        if index > 0 {
            joined.push(ID_SEPARATOR);
        }
        joined.push_str(id);
    }
    Ok(joined)
}
