//! The text input parser from the outside: every accepted format (fixtures
//! in `tests/parse/`) and every error message, with its line and column.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use rototrans::parse::{parse_pairs, parse_points, parse_two_tables, ParseError, Table};
use rototrans::PointPair;

fn fixture(name: &str) -> String {
    let path = format!("{}/../tests/parse/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"))
}

/// The three pairs every format fixture holds, written as Rust literals.
fn reference() -> Vec<PointPair> {
    vec![
        PointPair::new(
            "P1",
            [4157222.543, 664789.307, 4774952.099],
            [4157870.237, 664818.678, 4775416.524],
        ),
        PointPair::new(
            "St. 2",
            [4149043.336, 688836.443, 4778632.188],
            [4149691.049, 688865.785, 4779096.588],
        ),
        PointPair::new("P3", [-1.5e3, 0.0, 12.0], [1.0, 2.25, -3e-2]),
    ]
}

#[test]
fn baden_wuerttemberg_reads_exactly() {
    let parsed = parse_pairs(&fixture("baden-wuerttemberg-7.csv")).unwrap();
    assert_eq!(parsed.pairs.len(), 7);
    assert_eq!(parsed.lines, [7, 8, 9, 10, 11, 12, 13]);
    assert!(!parsed.has_weights);
    assert!(parsed.unmatched.is_empty());
    let ids: Vec<&str> = parsed.pairs.iter().map(|p| p.id.as_str()).collect();
    assert_eq!(ids, ["1", "2", "3", "4", "5", "6", "7"]);
    let first = &parsed.pairs[0];
    assert_eq!(
        first.source.as_slice(),
        [4157222.543, 664789.307, 4774952.099]
    );
    assert_eq!(
        first.target.as_slice(),
        [4157870.237, 664818.678, 4775416.524]
    );
    let last = &parsed.pairs[6];
    assert_eq!(last.source.x, 4138759.902);
    assert_eq!(
        last.target.as_slice(),
        [4139407.506, 702700.227, 4786016.645]
    );
    assert!(parsed.pairs.iter().all(|p| p.used && p.weight == 1.0));
}

#[test]
fn every_format_reads_the_same_pairs() {
    for (name, lines) in [
        ("comma-header.csv", [3, 4, 5]),
        ("semicolon-decimal-comma.csv", [2, 3, 4]),
        ("tab.tsv", [1, 3, 4]),
        ("whitespace.txt", [2, 3, 4]),
        ("whitespace-decimal-comma.txt", [2, 3, 4]),
        ("named-columns.csv", [2, 3, 4]),
    ] {
        let parsed = parse_pairs(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(parsed.pairs, reference(), "{name}");
        assert_eq!(parsed.lines, lines, "{name}");
        assert!(!parsed.has_weights, "{name}");
    }
}

#[test]
fn the_semicolon_fixture_really_has_a_bom_and_crlf() {
    let text = fixture("semicolon-decimal-comma.csv");
    assert!(text.starts_with('\u{feff}'));
    assert!(text.contains("\r\n"));
    assert!(text.contains("4157222,543"));
}

#[test]
fn a_weight_column_is_read_by_name_or_by_position() {
    let weights = [1.0, 2.5, 0.5];
    let named = parse_pairs(&fixture("weights.csv")).unwrap();
    assert!(named.has_weights);
    let expected: Vec<PointPair> = reference()
        .into_iter()
        .zip(weights)
        .map(|(pair, p)| pair.with_weight(p))
        .collect();
    assert_eq!(named.pairs, expected);
    let positional = parse_pairs("a 0 0 0 1 1 1 3\nb 1 0 0 2 1 1 0,25\n").unwrap();
    assert!(positional.has_weights);
    assert_eq!(positional.pairs[0].weight, 3.0);
    assert_eq!(positional.pairs[1].weight, 0.25);
    let header = "id,x,y,z,X,Y,Z,p\na,0,0,0,1,1,1,4\n";
    assert_eq!(parse_pairs(header).unwrap().pairs[0].weight, 4.0);
    let first = "W,x,y,z,X,Y,Z\n4,0,0,0,1,1,1\n";
    assert_eq!(parse_pairs(first).unwrap().pairs[0].weight, 4.0);
    assert_eq!(parse_pairs(first).unwrap().pairs[0].id, "1");
}

#[test]
fn bom_crlf_comments_and_quotes_inline() {
    let text = "\u{feff}# pairs\r\nid,x,y,z,X,Y,Z\r\n\r\n\"a \"\"b\"\", #1\",1,2,3,4,5,6 # c\r\n";
    let parsed = parse_pairs(text).unwrap();
    assert_eq!(parsed.pairs[0].id, "a \"b\", #1");
    assert_eq!(parsed.pairs[0].target.z, 6.0);
    assert_eq!(parsed.lines, [4]);
    // Without a header and without an id column: ids are the row numbers.
    let parsed = parse_pairs("1 2 3 4 5 6\n# gap\n7 8 9 10 11 12\n").unwrap();
    let ids: Vec<&str> = parsed.pairs.iter().map(|p| p.id.as_str()).collect();
    assert_eq!(ids, ["1", "2"]);
    assert_eq!(parsed.lines, [1, 3]);
    // A header whose names are all unknown is skipped, columns stay positional.
    let parsed = parse_pairs("Punkt;Rechts;Hoch;Höhe;R2;H2;Höhe2\nA;1;2;3;4;5;6\n").unwrap();
    assert_eq!(parsed.pairs[0].id, "A");
    assert_eq!(parsed.pairs[0].source.z, 3.0);
    // Rows of empty fields are skipped like blank lines.
    let parsed = parse_pairs("A;1;2;3;4;5;6\n;;;;;;\n").unwrap();
    assert_eq!(parsed.pairs.len(), 1);
}

#[test]
fn two_tables_match_by_id() {
    let parsed = parse_two_tables(
        &fixture("two-tables-source.txt"),
        &fixture("two-tables-target.csv"),
    )
    .unwrap();
    let expected: Vec<PointPair> = reference()
        .into_iter()
        .zip([1.0, 2.5, 0.5])
        .map(|(pair, p)| pair.with_weight(p))
        .collect();
    assert_eq!(parsed.pairs, expected);
    assert!(parsed.has_weights);
    assert_eq!(parsed.lines, [3, 4, 5]);
    let unmatched: Vec<_> = parsed
        .unmatched
        .iter()
        .map(|u| (u.id.as_str(), u.table, u.line))
        .collect();
    assert_eq!(
        unmatched,
        [
            ("only-in-source", Table::Source, 6),
            ("only-in-target", Table::Target, 2)
        ]
    );
}

#[test]
fn two_tables_take_weights_from_either_and_check_both() {
    let plain = "a 0 0 0\nb 1 0 0\n";
    let weighted = "a 0 0 0 2\nb 1 0 0 3\n";
    let from_source = parse_two_tables(weighted, plain).unwrap();
    let from_target = parse_two_tables(plain, weighted).unwrap();
    let from_both = parse_two_tables(weighted, weighted).unwrap();
    for parsed in [&from_source, &from_target, &from_both] {
        assert!(parsed.has_weights);
        assert_eq!(parsed.pairs[0].weight, 2.0);
        assert_eq!(parsed.pairs[1].weight, 3.0);
    }
    let neither = parse_two_tables(plain, plain).unwrap();
    assert!(!neither.has_weights);
    assert_eq!(neither.pairs[1].weight, 1.0);
}

#[test]
fn points_to_transform() {
    let points = parse_points(&fixture("points.txt")).unwrap();
    let read: Vec<_> = points
        .iter()
        .map(|p| (p.id.as_str(), p.point, p.line))
        .collect();
    assert_eq!(
        read,
        [
            ("1", [1.0, 2.0, 3.0], 3),
            ("2", [4.5, 5.5, 6.5], 4),
            ("3", [-70.0, 8.0, 0.9], 6)
        ]
    );
    let named = parse_points("name,z,x,y\nA,3,1,2\nA,6,4,5\n").unwrap();
    assert_eq!(named[0].point, [1.0, 2.0, 3.0]);
    assert_eq!(named[1].id, "A");
}

/// `(line, column, Display)` of the error for `text`, checked to agree.
fn pairs_error(text: &str) -> (usize, usize, String) {
    let error = parse_pairs(text).expect_err(text);
    assert_eq!(error.table, None);
    (error.line, error.column, error.to_string())
}

#[test]
fn empty_input_errors() {
    for (text, message) in [
        ("", "the input is empty"),
        ("\u{feff}\r\n   \r\n\t\n", "the input is empty"),
        (
            "# nothing\n\n",
            "no data rows (only comments and blank lines)",
        ),
        (";;;\n", "no data rows (only comments and blank lines)"),
        (
            "id,x,y,z,X,Y,Z\n# none\n",
            "no data rows after the header on line 1",
        ),
    ] {
        assert_eq!(pairs_error(text), (0, 0, message.to_string()), "{text:?}");
    }
}

#[test]
fn field_count_errors() {
    let cases = [
        (
            "1,2,3,4,5\n",
            (1, 0, "line 1: expected 6, 7 or 8 fields ([id,] x, y, z, X, Y, Z[, weight]), found 5"),
        ),
        (
            "# c\na 1 2 3 4 5 6\n\nb 1 2 3 4 5\n",
            (4, 0, "line 4: expected 7 fields (as on line 2), found 6"),
        ),
        (
            "id,x,y,z,X,Y,Z\na,1,2,3,4,5,6,7\n",
            (2, 0, "line 2: expected 7 fields (as on line 1), found 8 (with commas between the fields, numbers need a decimal point)"),
        ),
        (
            "a,1,5,2,5,3,5,4,5,5,5,6,5\n",
            (1, 0, "line 1: expected 6, 7 or 8 fields ([id,] x, y, z, X, Y, Z[, weight]), found 13 (with commas between the fields, numbers need a decimal point)"),
        ),
        (
            "a;b;c\n",
            (1, 0, "line 1: expected 6, 7 or 8 fields ([id,] x, y, z, X, Y, Z[, weight]), found 3"),
        ),
    ];
    for (text, (line, column, message)) in cases {
        assert_eq!(
            pairs_error(text),
            (line, column, message.to_string()),
            "{text:?}"
        );
    }
}

#[test]
fn number_errors() {
    let comma = "(a decimal comma is not possible in comma-separated text: use a decimal point, \
                 or separate the fields with semicolons, tabs or spaces)";
    let cases = [
        (
            "a,1,2,x,4,5,6",
            4,
            "expected a number, got \"x\"".to_string(),
        ),
        (
            "a;1;2;12,3.4;4;5;6",
            4,
            "expected a number, got \"12,3.4\"".to_string(),
        ),
        (
            "a,1,2,,4,5,6",
            4,
            "expected a number, got an empty field".to_string(),
        ),
        (
            "a,1,2,\"3,5\",4,5,6",
            4,
            format!("expected a number, got \"3,5\" {comma}"),
        ),
        (
            "a;1;2;1.234,5;4;5;6",
            4,
            "expected a number, got \"1.234,5\" (thousands separators are not allowed)".into(),
        ),
        (
            "a\t1\t2\t3\t4\t5\t6 543",
            7,
            "expected a number, got \"6 543\" (thousands separators are not allowed)".into(),
        ),
        (
            "a\t1\t2\t3\t4.5 1\t5\t6",
            5,
            "expected a number, got \"4.5 1\" (the fields are separated by tabs here)".into(),
        ),
        ("a 1 2 NaN 4 5 6", 4, "not a finite number: \"NaN\"".into()),
        (
            "a 1 2 3 -inf 5 6",
            5,
            "not a finite number: \"-inf\"".into(),
        ),
        (
            "a 1 2 3 4 5 1e400",
            7,
            "not a finite number: \"1e400\" (out of range)".into(),
        ),
    ];
    for (text, column, message) in cases {
        assert_eq!(
            pairs_error(text),
            (1, column, format!("line 1, column {column}: {message}")),
            "{text:?}"
        );
    }
}

#[test]
fn weight_id_and_quote_errors() {
    let cases = [
        ("a,1,2,3,4,5,6,0", 8, "a weight must be positive, got \"0\""),
        (
            "a;1;2;3;4;5;6;-0,5",
            8,
            "a weight must be positive, got \"-0,5\"",
        ),
        ("a,1,2,3,4,5,6,heavy", 8, "expected a number, got \"heavy\""),
        ("a,1,2,3,4,5,6,nan", 8, "not a finite number: \"nan\""),
        ("\"\",1,2,3,4,5,6", 1, "the id is empty"),
        (",1,2,3,4,5,6", 1, "the id is empty"),
        ("\"a,1,2,3,4,5,6", 1, "a quote is opened but not closed"),
        (
            "\"a\"b,1,2,3,4,5,6",
            1,
            "unexpected text after the closing quote",
        ),
        ("a 1 2 3 4 5 \"6", 7, "a quote is opened but not closed"),
    ];
    for (text, column, message) in cases {
        assert_eq!(
            pairs_error(text),
            (1, column, format!("line 1, column {column}: {message}")),
            "{text:?}"
        );
    }
}

#[test]
fn duplicate_ids_name_both_lines() {
    assert_eq!(
        pairs_error("a 1 2 3 4 5 6\nb 1 2 3 4 5 6\n# c\na 1 2 3 4 5 6\n"),
        (
            4,
            1,
            "line 4, column 1: duplicate id \"a\" (also on line 1)".into()
        )
    );
    assert_eq!(
        pairs_error("x,y,z,X,Y,Z,id\n1,2,3,4,5,6,a\n1,2,3,4,5,6,a\n"),
        (
            3,
            7,
            "line 3, column 7: duplicate id \"a\" (also on line 2)".into()
        )
    );
}

#[test]
fn header_errors() {
    let known = "(known: id, name, point, station; x, y, z, X, Y, Z or x_source … z_target; \
                 w, weight, p)";
    let cases = [
        (
            "Punkt,x,y,z,X,Y,Z\n",
            1,
            format!("unknown column name \"Punkt\" {known}"),
        ),
        (
            "id,x,y,z,X,Y\n",
            0,
            "the header names no column for Z (target)".into(),
        ),
        (
            "id,x,y,z,X,Y,Z,x\n",
            8,
            "column 5 already holds X (target)".into(),
        ),
        (
            "id,x_s,y,z,X,Y,Z,xs\n",
            8,
            "column 2 already holds x (source)".into(),
        ),
        (
            "id,name,x,y,z,X,Y,Z\n",
            2,
            "column 1 already holds the id".into(),
        ),
        (
            "id,x,y,z,X,Y,Z,w,p\n",
            9,
            "column 8 already holds the weight".into(),
        ),
        (
            "a,b,c\n",
            0,
            "expected 6, 7 or 8 fields ([id,] x, y, z, X, Y, Z[, weight]), found 3".into(),
        ),
    ];
    for (text, column, message) in cases {
        let place = if column == 0 {
            "line 1".to_string()
        } else {
            format!("line 1, column {column}")
        };
        assert_eq!(
            pairs_error(text),
            (1, column, format!("{place}: {message}")),
            "{text:?}"
        );
    }
}

#[test]
fn points_errors() {
    let error = |text: &str| {
        let e = parse_points(text).unwrap_err();
        (e.line, e.column, e.to_string())
    };
    assert_eq!(
        error("1 2\n"),
        (
            1,
            0,
            "line 1: expected 3 or 4 fields ([id,] x, y, z), found 2".into()
        )
    );
    assert_eq!(
        error("id,x,y,z,w\n"),
        (
            1,
            5,
            "line 1, column 5: \"w\" names a weight column, but these points carry no weight"
                .into()
        )
    );
    assert_eq!(
        error("a 1 2 3\nb 1 x 3\n"),
        (
            2,
            3,
            "line 2, column 3: expected a number, got \"x\"".into()
        )
    );
    assert_eq!(error(""), (0, 0, "the input is empty".into()));
}

#[test]
fn two_table_errors_name_the_table() {
    let good = "a 0 0 0\nb 1 0 0\n";
    let error = |source: &str, target: &str| -> ParseError {
        parse_two_tables(source, target).unwrap_err()
    };
    let cases = [
        (
            error("a 0 x 0\n", good),
            (Table::Source, 1, 3),
            "source table, line 1, column 3: expected a number, got \"x\"",
        ),
        (
            error(good, "a 0 0 0\n# c\na 1 0 0\n"),
            (Table::Target, 3, 1),
            "target table, line 3, column 1: duplicate id \"a\" (also on line 1)",
        ),
        (
            error("a 0 0 0 1\n", "id X Y Z w\na 0 0 0 2\n"),
            (Table::Target, 2, 5),
            "target table, line 2, column 5: the weight 2 of \"a\" differs from its weight 1 \
             in the source table (line 1)",
        ),
        (
            error("x,y,z\n1,2,3\n", good),
            (Table::Source, 1, 0),
            "source table, line 1: the header names no id column (id, name, point or station)",
        ),
        (
            error("1 2 3\n", good),
            (Table::Source, 1, 0),
            "source table, line 1: expected 4 or 5 fields (id, x, y, z[, weight]), found 3",
        ),
        (
            error(good, "a 0 0 0 1 2\n"),
            (Table::Target, 1, 0),
            "target table, line 1: expected 4 or 5 fields (id, x, y, z[, weight]), found 6",
        ),
        (
            error(good, "a 0 0 0 0\n"),
            (Table::Target, 1, 5),
            "target table, line 1, column 5: a weight must be positive, got \"0\"",
        ),
        (
            error(good, ""),
            (Table::Target, 0, 0),
            "target table: the input is empty",
        ),
    ];
    for (error, (table, line, column), message) in cases {
        assert_eq!(error.table, Some(table), "{message}");
        assert_eq!((error.line, error.column), (line, column), "{message}");
        assert_eq!(error.to_string(), message);
    }
}

#[test]
fn errors_are_std_errors() {
    let error: Box<dyn std::error::Error> = Box::new(parse_pairs("").unwrap_err());
    assert_eq!(error.to_string(), "the input is empty");
}

/// `cargo test --release -p rototrans --test parse -- --ignored`: a million
/// pairs (~85 MB) must parse in well under 2 s.
#[test]
#[ignore = "a timing test: run it with --release"]
fn a_million_lines_parse_quickly() {
    use std::fmt::Write;
    let mut text = String::from("id,x,y,z,X,Y,Z,w\n");
    for i in 0..1_000_000u32 {
        let f = f64::from(i);
        writeln!(
            text,
            "P{i},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},1",
            4157222.543 + f,
            664789.307 - f,
            4774952.099 + f * 0.5,
            4157870.237 + f,
            664818.678 - f,
            4775416.524 + f * 0.5
        )
        .unwrap();
    }
    // For comparison: the least any reader must do, split lines and fields
    // and read every number.
    let start = std::time::Instant::now();
    let naive: f64 = text
        .lines()
        .skip(1)
        .flat_map(|line| line.split(',').skip(1))
        .map(|field| field.parse::<f64>().unwrap_or(0.0))
        .sum();
    eprintln!(
        "split and parse alone: {:.3} s ({naive:e})",
        start.elapsed().as_secs_f64()
    );
    // The best of three runs: the machine may be busy with other work.
    let mut seconds = f64::INFINITY;
    let mut parsed = None;
    for _ in 0..3 {
        let start = std::time::Instant::now();
        let run = parse_pairs(&text).unwrap();
        seconds = seconds.min(start.elapsed().as_secs_f64());
        parsed = Some(run);
    }
    let parsed = parsed.unwrap();
    eprintln!("{} MB parsed in {seconds:.3} s", text.len() / 1_000_000);
    assert_eq!(parsed.pairs.len(), 1_000_000);
    let last_x: f64 = format!("{:.3}", 4157222.543 + 999_999.0).parse().unwrap();
    assert_eq!(parsed.pairs[999_999].source.x, last_x);
    assert!(seconds < 2.0, "took {seconds} s");
}
