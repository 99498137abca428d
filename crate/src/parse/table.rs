//! Reading one table into rows: delimiter, header, fields, numbers, in one
//! pass over the text.
//!
//! Blank lines, comment lines and rows whose fields are all empty (`;;;`)
//! are skipped. Every data row must have as many fields as the first one (or
//! the header). Without an id column a row's id is its 1-based number among
//! the data rows. Weights must be positive.

use std::collections::HashMap;

use crate::parse::delimiter::{self, Delimiter};
use crate::parse::error::ParseError;
use crate::parse::fields::{self, Field};
use crate::parse::header;
use crate::parse::layout::{Layout, Spec};
use crate::parse::lines::numbered_lines;
use crate::parse::number::parse_number;

/// One data row.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Row<const N: usize> {
    pub id: String,
    pub coordinates: [f64; N],
    pub weight: Option<f64>,
    pub line: usize,
}

/// The rows of one table and where its columns are.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rows<const N: usize> {
    pub rows: Vec<Row<N>>,
    pub layout: Layout,
}

/// Reads `text` as a table of kind `spec`, whose `coordinates` must be `N`.
pub(crate) fn read<const N: usize>(text: &str, spec: &Spec) -> Result<Rows<N>, ParseError> {
    let delimiter = delimiter::detect(text);
    let mut fields: Vec<Field<'_>> = Vec::with_capacity(16);
    let mut layout: Option<(Layout, usize)> = None;
    let mut rows = Vec::with_capacity(line_count(text));
    let mut blank_only = true;
    for (line, content) in numbered_lines(text) {
        if content.is_empty() {
            continue;
        }
        fields::split(line, content, delimiter, &mut fields)?;
        if fields
            .iter()
            .all(|field| field.text.is_empty() && !field.quoted)
        {
            blank_only &= content.trim().is_empty();
            continue;
        }
        blank_only = false;
        let (layout, first_line) = match layout {
            Some(ref known) => known,
            None if header::is_header(&fields) => {
                layout = Some((header::layout(line, &fields, spec)?, line));
                continue;
            }
            None => layout.insert((first_layout(line, &fields, spec, delimiter)?, line)),
        };
        if fields.len() != layout.width {
            return Err(ParseError::row(
                line,
                format!(
                    "expected {} fields (as on line {first_line}), found {}{}",
                    layout.width,
                    fields.len(),
                    comma_hint(delimiter, fields.len() > layout.width)
                ),
            ));
        }
        rows.push(row(line, &mut fields, layout, rows.len() + 1, delimiter)?);
    }
    match layout {
        Some((layout, _)) if !rows.is_empty() => Ok(Rows { rows, layout }),
        Some((_, header_line)) => Err(ParseError::input(format!(
            "no data rows after the header on line {header_line}"
        ))),
        None if blank_only => Err(ParseError::input("the input is empty")),
        None => Err(ParseError::input(
            "no data rows (only comments and blank lines)",
        )),
    }
}

/// How many lines `text` has: room for every row, reserved at once.
fn line_count(text: &str) -> usize {
    text.bytes().filter(|&b| b == b'\n').count() + 1
}

/// The positional layout fixed by the first data row.
fn first_layout(
    line: usize,
    fields: &[Field<'_>],
    spec: &Spec,
    delimiter: Delimiter,
) -> Result<Layout, ParseError> {
    spec.positional(fields.len()).ok_or_else(|| {
        let too_many = fields.len() > spec.coordinates + 2;
        ParseError::row(
            line,
            format!(
                "expected {}, found {}{}",
                spec.describe(),
                fields.len(),
                comma_hint(delimiter, too_many)
            ),
        )
    })
}

/// A hint for comma-separated rows with too many fields: decimal commas.
fn comma_hint(delimiter: Delimiter, too_many: bool) -> &'static str {
    if delimiter == Delimiter::Comma && too_many {
        " (with commas between the fields, numbers need a decimal point)"
    } else {
        ""
    }
}

fn row<const N: usize>(
    line: usize,
    fields: &mut [Field<'_>],
    layout: &Layout,
    number: usize,
    delimiter: Delimiter,
) -> Result<Row<N>, ParseError> {
    let mut coordinates = [0.0; N];
    for (value, &column) in coordinates.iter_mut().zip(&layout.coordinates) {
        *value = parse_number(&fields[column].text, delimiter)
            .map_err(|message| ParseError::at(line, column + 1, message))?;
    }
    let weight = match layout.weight {
        Some(column) => {
            let text = &fields[column].text;
            let weight = parse_number(text, delimiter)
                .map_err(|message| ParseError::at(line, column + 1, message))?;
            if weight <= 0.0 {
                return Err(ParseError::at(
                    line,
                    column + 1,
                    format!("a weight must be positive, got \"{text}\""),
                ));
            }
            Some(weight)
        }
        None => None,
    };
    let id = match layout.id {
        Some(column) if fields[column].text.is_empty() => {
            return Err(ParseError::at(line, column + 1, "the id is empty"))
        }
        Some(column) => std::mem::take(&mut fields[column].text).into_owned(),
        None => number.to_string(),
    };
    Ok(Row {
        id,
        coordinates,
        weight,
        line,
    })
}

/// An error if two rows share an id, naming both lines.
pub(crate) fn check_unique_ids<const N: usize>(rows: &Rows<N>) -> Result<(), ParseError> {
    let Some(column) = rows.layout.id else {
        return Ok(());
    };
    let mut seen: HashMap<&str, usize> = HashMap::with_capacity(rows.rows.len());
    for row in &rows.rows {
        if let Some(first) = seen.insert(&row.id, row.line) {
            return Err(ParseError::at(
                row.line,
                column + 1,
                format!("duplicate id \"{}\" (also on line {first})", row.id),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::parse::layout::{PAIRS, POINTS};

    #[test]
    fn reads_rows_and_skips_what_holds_nothing() {
        let rows = read::<3>("\n# c\n;;\n1;2;3\n\n4;5,5;6 # end\n", &POINTS).unwrap();
        let ids: Vec<&str> = rows.rows.iter().map(|row| row.id.as_str()).collect();
        assert_eq!(ids, ["1", "2"]);
        assert_eq!(rows.rows[1].coordinates, [4.0, 5.5, 6.0]);
        assert_eq!((rows.rows[0].line, rows.rows[1].line), (4, 6));
    }

    #[test]
    fn says_what_is_missing() {
        assert_eq!(
            read::<3>("", &POINTS).unwrap_err(),
            ParseError::input("the input is empty")
        );
        assert_eq!(
            read::<3>(" \n\t\n", &POINTS).unwrap_err(),
            ParseError::input("the input is empty")
        );
        assert_eq!(
            read::<3>("# only\n\n", &POINTS).unwrap_err(),
            ParseError::input("no data rows (only comments and blank lines)")
        );
        assert_eq!(
            read::<3>("\nx y z\n", &POINTS).unwrap_err(),
            ParseError::input("no data rows after the header on line 2")
        );
    }

    #[test]
    fn duplicate_ids_name_both_lines() {
        let rows = read::<6>("a 1 2 3 4 5 6\nb 1 2 3 4 5 6\na 1 2 3 4 5 6", &PAIRS).unwrap();
        assert_eq!(
            check_unique_ids(&rows).unwrap_err(),
            ParseError::at(3, 1, "duplicate id \"a\" (also on line 1)")
        );
    }
}
