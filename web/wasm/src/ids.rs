//! Point ids across the boundary as one string: the ids joined by
//! [`ID_SEPARATOR`] (U+001F, the ASCII unit separator), one copy instead of
//! a million small strings.

use crate::error::Fault;

/// The character between two ids in a joined id string.
pub const ID_SEPARATOR: char = '\u{1F}';

/// The `count` ids of a joined id string (`""` holds no id when `count` is 0).
pub(crate) fn split_ids(joined: &str, count: usize) -> Result<Vec<String>, Fault> {
    let ids: Vec<String> = if count == 0 && joined.is_empty() {
        Vec::new()
    } else {
        joined.split(ID_SEPARATOR).map(str::to_owned).collect()
    };
    if ids.len() == count {
        Ok(ids)
    } else {
        Err(Fault::new(
            "ids",
            format!("ids: expected {count} ids, got {}", ids.len()),
        ))
    }
}

/// The ids joined by [`ID_SEPARATOR`]; a fault if an id holds the separator.
pub(crate) fn join_ids<'a>(ids: impl Iterator<Item = &'a str>) -> Result<String, Fault> {
    let mut joined = String::new();
    for (index, id) in ids.enumerate() {
        if id.contains(ID_SEPARATOR) {
            return Err(Fault::new(
                "ids",
                format!("id {}: contains the control character U+001F", index + 1),
            )
            .at(index + 1));
        }
        if index > 0 {
            joined.push(ID_SEPARATOR);
        }
        joined.push_str(id);
    }
    Ok(joined)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn split_and_join_are_inverse() {
        let ids = ["a", "", "St. 1", "ü,x"];
        let joined = join_ids(ids.iter().copied()).unwrap();
        assert_eq!(split_ids(&joined, 4).unwrap(), ids);
        assert_eq!(split_ids("", 0).unwrap(), Vec::<String>::new());
        assert_eq!(split_ids("", 1).unwrap(), [""]);
    }

    #[test]
    fn counts_must_agree() {
        let fault = split_ids("a\u{1F}b", 3).unwrap_err();
        assert_eq!(fault.message, "ids: expected 3 ids, got 2");
        assert_eq!(split_ids("a", 0).unwrap_err().field, "ids");
    }

    #[test]
    fn an_id_holding_the_separator_is_named() {
        let fault = join_ids(["a", "b\u{1F}c"].into_iter()).unwrap_err();
        assert_eq!(fault.row, Some(2));
        assert_eq!(fault.message, "id 2: contains the control character U+001F");
    }
}
