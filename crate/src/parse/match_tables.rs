//! Two tables, one per system, matched by id.
//!
//! Each table is `id, x, y, z[, weight]` (or named columns, see
//! [`crate::parse::header`]). Ids are compared exactly (case and inner spaces
//! count). Pairs come in the order of the source table. Either table may
//! carry the weights; when both do, the weights of every matched id must be
//! equal. Ids found in one table only are listed, not refused: whether the
//! remaining pairs suffice is for the solver to say.

use std::collections::HashMap;

use crate::parse::error::{ParseError, Table};
use crate::parse::layout::TAGGED_POINTS;
use crate::parse::table::{check_unique_ids, read, Rows};
use crate::parse::{ParsedPairs, Unmatched};
use crate::PointPair;

/// Reads both tables and pairs their rows by id.
pub(crate) fn match_tables(source: &str, target: &str) -> Result<ParsedPairs, ParseError> {
    let source = table(source, Table::Source)?;
    let target = table(target, Table::Target)?;
    let mut target_rows: HashMap<&str, usize> = target
        .rows
        .iter()
        .enumerate()
        .map(|(index, row)| (row.id.as_str(), index))
        .collect();
    let mut parsed = ParsedPairs {
        pairs: Vec::with_capacity(source.rows.len()),
        has_weights: source.layout.weight.is_some() || target.layout.weight.is_some(),
        lines: Vec::with_capacity(source.rows.len()),
        unmatched: Vec::new(),
    };
    for r in &source.rows {
        let Some(index) = target_rows.remove(r.id.as_str()) else {
            parsed.unmatched.push(Unmatched {
                id: r.id.clone(),
                table: Table::Source,
                line: r.line,
            });
            continue;
        };
        let s = &target.rows[index];
        let weight = match (r.weight, s.weight) {
            (Some(p), Some(q)) if p != q => {
                let column = target.layout.weight.map_or(0, |c| c + 1);
                return Err(ParseError::at(
                    s.line,
                    column,
                    format!(
                        "the weight {q} of \"{}\" differs from its weight {p} in the source \
                         table (line {})",
                        s.id, r.line
                    ),
                )
                .in_table(Table::Target));
            }
            (p, q) => p.or(q).unwrap_or(1.0),
        };
        parsed
            .pairs
            .push(PointPair::new(r.id.clone(), r.coordinates, s.coordinates).with_weight(weight));
        parsed.lines.push(r.line);
    }
    let mut left: Vec<usize> = target_rows.into_values().collect();
    left.sort_unstable();
    parsed
        .unmatched
        .extend(left.into_iter().map(|index| Unmatched {
            id: target.rows[index].id.clone(),
            table: Table::Target,
            line: target.rows[index].line,
        }));
    Ok(parsed)
}

fn table(text: &str, which: Table) -> Result<Rows<3>, ParseError> {
    let rows = read::<3>(text, &TAGGED_POINTS).map_err(|error| error.in_table(which))?;
    check_unique_ids(&rows).map_err(|error| error.in_table(which))?;
    Ok(rows)
}
