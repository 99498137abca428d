//! Text input: point pairs and points from CSV-like text, read the same way
//! by the command line and, through WebAssembly, by the browser.
//!
//! # What is read
//! - Fields separated by commas, semicolons, tabs or runs of spaces, the
//!   delimiter detected from the first lines (rule in `delimiter.rs`: tab,
//!   then semicolon, then a comma between fields, else whitespace).
//! - An optional header row (a first row without numbers); columns found by
//!   name (`id`, `x`, `y`, `z`, `X`, `Y`, `Z`, `w`, …) or, without header or
//!   with unknown names, by position: `[id,] x, y, z, X, Y, Z[, weight]`.
//! - `#` comments (whole lines or after the data), blank lines, `"quoted"`
//!   fields with `""` for a quote, a UTF-8 byte order mark, CRLF line ends.
//! - Numbers with signs and exponents; a decimal comma (`4157222,543`)
//!   unless the fields are separated by commas. Thousands separators, NaN and
//!   infinities are refused.
//!
//! # Errors
//! Every [`ParseError`] names the line (1-based, as in the text) and the
//! column (the 1-based field number), e.g.
//! `line 4, column 3: expected a number, got "12,3.4"`.
//!
//! # Speed
//! One pass, fields borrowed from the text: only each id is copied.

mod delimiter;
mod error;
mod fields;
mod header;
mod layout;
mod lines;
mod match_tables;
mod number;
mod table;

pub use error::{ParseError, Table};

use crate::PointPair;
use layout::{PAIRS, POINTS};
use table::{check_unique_ids, read};

/// An id present in only one table of a two-table input.
///
/// # Examples
/// ```
/// use rototrans::parse::{parse_two_tables, Table};
/// let parsed = parse_two_tables("a 0 0 0\nb 1 0 0\n", "a 5 0 0\n").unwrap();
/// let unmatched = &parsed.unmatched[0];
/// assert_eq!((unmatched.id.as_str(), unmatched.table, unmatched.line), ("b", Table::Source, 2));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unmatched {
    /// The id.
    pub id: String,
    /// The table it is in.
    pub table: Table,
    /// Its line in that table.
    pub line: usize,
}

/// Point pairs read from text.
///
/// # Examples
/// ```
/// use rototrans::parse::parse_pairs;
/// let parsed = parse_pairs("id,x,y,z,X,Y,Z,w\nA,1,2,3,4,5,6,2\n").unwrap();
/// assert!(parsed.has_weights);
/// assert_eq!(parsed.pairs[0].weight, 2.0);
/// assert_eq!(parsed.lines, [2]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedPairs {
    /// The pairs in input order, all used, weight 1 unless given.
    pub pairs: Vec<PointPair>,
    /// Whether the input had a weight column.
    pub has_weights: bool,
    /// The line of each pair (in the source table for two-table input).
    pub lines: Vec<usize>,
    /// Two-table input only: ids present in one table only, source table
    /// first, each table in its own order.
    pub unmatched: Vec<Unmatched>,
}

/// A point to transform, with its id and line.
///
/// # Examples
/// ```
/// use rototrans::parse::parse_points;
/// let points = parse_points("P1 1,5 2 3\n").unwrap();
/// assert_eq!(points[0].id, "P1");
/// assert_eq!(points[0].point, [1.5, 2.0, 3.0]);
/// assert_eq!(points[0].line, 1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NamedPoint {
    /// The id as given, or the 1-based number of the data row without an id column.
    pub id: String,
    /// x, y, z.
    pub point: [f64; 3],
    /// The line of the text it was read from.
    pub line: usize,
}

/// Point pairs from one table: `[id,] x, y, z, X, Y, Z[, weight]` per row,
/// or columns named in a header. Duplicate ids are an error naming both
/// lines; without an id column the ids are the data row numbers `1`, `2`, ….
///
/// # Examples
/// ```
/// use rototrans::parse::parse_pairs;
/// let text = "# control points\nid;x;y;z;X;Y;Z\n\"St. 1\";0;0;0;10,5;0;0\n";
/// let parsed = parse_pairs(text).unwrap();
/// assert_eq!(parsed.pairs[0].id, "St. 1");
/// assert_eq!(parsed.pairs[0].target.x, 10.5);
/// assert_eq!(parsed.lines, [3]);
///
/// let error = parse_pairs("1,0,0,0,0,0,0\n1,0,0,0,0,0,0\n").unwrap_err();
/// assert_eq!(error.to_string(), "line 2, column 1: duplicate id \"1\" (also on line 1)");
/// ```
pub fn parse_pairs(text: &str) -> Result<ParsedPairs, ParseError> {
    let rows = read::<6>(text, &PAIRS)?;
    check_unique_ids(&rows)?;
    let has_weights = rows.layout.weight.is_some();
    let lines = rows.rows.iter().map(|row| row.line).collect();
    let pairs = rows
        .rows
        .into_iter()
        .map(|row| {
            let [x, y, z, tx, ty, tz] = row.coordinates;
            PointPair::new(row.id, [x, y, z], [tx, ty, tz]).with_weight(row.weight.unwrap_or(1.0))
        })
        .collect();
    Ok(ParsedPairs {
        pairs,
        has_weights,
        lines,
        unmatched: Vec::new(),
    })
}

/// Point pairs from two tables, `id, x, y, z[, weight]` each, matched by id.
/// Pairs follow the source table; either table may hold the weights, and if
/// both do they must agree. Errors name the table.
///
/// # Examples
/// ```
/// use rototrans::parse::parse_two_tables;
/// let source = "id,x,y,z\n1,0,0,0\n2,1,0,0\n3,0,1,0\n";
/// let target = "id\tX\tY\tZ\tw\n3\t5\t1\t0\t2\n1\t5\t0\t0\t1\n";
/// let parsed = parse_two_tables(source, target).unwrap();
/// let ids: Vec<&str> = parsed.pairs.iter().map(|p| p.id.as_str()).collect();
/// assert_eq!(ids, ["1", "3"]);
/// assert_eq!(parsed.pairs[1].weight, 2.0);
/// assert_eq!(parsed.unmatched[0].id, "2");
///
/// let error = parse_two_tables(source, "id X Y Z\n1 0 0\n").unwrap_err();
/// assert_eq!(error.to_string(), "target table, line 2: expected 4 fields (as on line 1), found 3");
/// ```
pub fn parse_two_tables(source: &str, target: &str) -> Result<ParsedPairs, ParseError> {
    match_tables::match_tables(source, target)
}

/// Points to transform: `[id,] x, y, z` per row, or columns named in a
/// header. Without an id column the ids are the data row numbers `1`, `2`,
/// …. Repeated ids are allowed.
///
/// # Examples
/// ```
/// use rototrans::parse::parse_points;
/// let points = parse_points("x y z\n1 2 3\n4 5 6e-1\n").unwrap();
/// assert_eq!(points[1].id, "2");
/// assert_eq!(points[1].point, [4.0, 5.0, 0.6]);
/// assert_eq!(points[1].line, 3);
/// ```
pub fn parse_points(text: &str) -> Result<Vec<NamedPoint>, ParseError> {
    Ok(read::<3>(text, &POINTS)?
        .rows
        .into_iter()
        .map(|row| NamedPoint {
            id: row.id,
            point: row.coordinates,
            line: row.line,
        })
        .collect())
}
