//! Integration tests for skyward-aircraft: the bundled example, and broken files giving
//! errors that name file, line, column, field, expected and found.

/// The seed-000 jet transport (707-320B) tests.
#[path = "suite/jet_transport.rs"]
mod jet_transport;

use std::path::Path;

use proptest::prelude::*;
use skyward_aircraft::{
    load_toml, parse_toml, parse_toml_unvalidated, DataError, PointMassAircraft,
    EXAMPLE_GLIDER_TOML,
};

const FILE: &str = "examples/broken.toml";

/// The example with `from` replaced by `to` (the replacement must apply).
fn example_with(from: &str, to: &str) -> String {
    assert!(EXAMPLE_GLIDER_TOML.contains(from), "example lacks {from:?}");
    EXAMPLE_GLIDER_TOML.replacen(from, to, 1)
}

/// 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).expect("needle in text");
    text[..at].matches('\n').count() + 1
}

fn parse_err(text: &str) -> (usize, usize, String, String) {
    match parse_toml::<PointMassAircraft>(text, FILE) {
        Err(DataError::Parse {
            file,
            line,
            column,
            field,
            message,
        }) => {
            assert_eq!(file, FILE);
            (line, column, field, message)
        }
        other => panic!("expected DataError::Parse, got {other:?}"),
    }
}

#[test]
fn example_glider_parses_and_validates() {
    let glider: PointMassAircraft = parse_toml(EXAMPLE_GLIDER_TOML, "example-glider.toml").unwrap();
    assert_eq!(glider.aero.lift.alpha_deg.len(), glider.aero.lift.cl.len());
    let mass = glider.mass.to_si();
    assert!((mass.mass_kg - 453.592_37).abs() < 1e-9);
}

#[test]
fn example_glider_loads_from_disk() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/aircraft/example-glider.toml");
    let from_disk: PointMassAircraft = load_toml(&path).unwrap();
    let bundled: PointMassAircraft = parse_toml(EXAMPLE_GLIDER_TOML, "bundled").unwrap();
    assert_eq!(from_disk, bundled);
}

#[test]
fn malformed_toml_gives_line_and_column() {
    // Line 3 is missing its closing bracket: `[geometry` then a newline at column 10.
    let text = "name = \"g\"\n\n[geometry\nwing_area_ft2 = 1.0\n";
    let (line, column, field, message) = parse_err(text);
    assert_eq!((line, column), (3, 10), "{message}");
    assert_eq!(field, "");
    assert!(!message.is_empty());
    let shown = parse_toml::<PointMassAircraft>(text, FILE)
        .unwrap_err()
        .to_string();
    assert!(shown.starts_with("examples/broken.toml:3:10: "), "{shown}");
    assert!(!shown.contains('\n'), "{shown}");
}

#[test]
fn wrong_type_names_field_expected_and_found() {
    let text = example_with("span_ft = 49.2", "span_ft = \"long\"");
    let (line, column, field, message) = parse_err(&text);
    assert_eq!(field, "geometry.span_ft");
    assert_eq!(message, "invalid type: string \"long\", expected f64");
    assert_eq!(line, line_of(&text, "span_ft ="));
    assert_eq!(column, "span_ft = ".len() + 1);
}

#[test]
fn wrong_type_in_array_element_names_index() {
    let text = example_with("0.70, 1.10", "0.70, true");
    let (line, _, field, message) = parse_err(&text);
    assert_eq!(field, "aero.lift.cl[4]");
    assert!(
        message.contains("invalid type: boolean `true`"),
        "{message}"
    );
    assert!(message.contains("expected f64"), "{message}");
    assert_eq!(line, line_of(&text, "cl = ["));
}

#[test]
fn unknown_field_is_rejected_with_its_name() {
    let text = example_with("span_ft = 49.2", "span_ft = 49.2\nwingspan_ft = 49.2");
    let (line, column, field, message) = parse_err(&text);
    assert!(message.contains("unknown field `wingspan_ft`"), "{message}");
    assert!(
        message.contains("wing_area_ft2"),
        "lists expected fields: {message}"
    );
    assert!(field.starts_with("geometry"), "{field}");
    assert_eq!((line, column), (line_of(&text, "wingspan_ft"), 1));
}

#[test]
fn unknown_top_level_section_is_rejected() {
    let text = format!("{EXAMPLE_GLIDER_TOML}\n[engines]\ncount = 1\n");
    let (_, _, _, message) = parse_err(&text);
    assert!(message.contains("unknown field `engines`"), "{message}");
}

#[test]
fn missing_field_is_named() {
    let text = example_with("cd0 = 0.010\n", "");
    let (line, _, field, message) = parse_err(&text);
    assert_eq!(field, "aero.drag.cd0");
    assert!(message.contains("missing field `cd0`"), "{message}");
    assert!(line > 0);
}

#[test]
fn three_physical_problems_are_reported_at_once() {
    let text = example_with("wing_area_ft2 = 113.0", "wing_area_ft2 = -113.0");
    let text = text.replacen("4.0, 8.0, 12.0", "4.0, 3.0, 12.0", 1);
    let text = text.replacen("1.42, 1.30]", "1.42]", 1);
    let err = parse_toml::<PointMassAircraft>(&text, FILE).unwrap_err();
    let DataError::Invalid { file, report } = &err else {
        panic!("expected DataError::Invalid, got {err:?}");
    };
    assert_eq!(file, FILE);
    let got: Vec<_> = report
        .problems()
        .iter()
        .map(|p| (p.field.as_str(), p.expected.as_str(), p.found.as_str()))
        .collect();
    assert_eq!(
        got,
        [
            (
                "geometry.wing_area_ft2",
                "a value in [1, 100000] ft²",
                "-113"
            ),
            ("aero.lift.alpha_deg[4]", "values increasing", "3 after 4"),
            (
                "aero.lift.cl",
                "8 values (one per alpha_deg point)",
                "7 values"
            ),
        ]
    );
    // Each problem is located in the file.
    let area_line = line_of(&text, "wing_area_ft2");
    assert_eq!(report.problems()[0].location, Some((area_line, 17)));
    assert_eq!(
        report.problems()[1].location.map(|l| l.0),
        Some(line_of(&text, "alpha_deg = ["))
    );
    // The message lists every problem, one per line, with file and field.
    let shown = err.to_string();
    assert_eq!(shown.lines().count(), 4, "{shown}");
    assert!(
        shown.starts_with("examples/broken.toml: 3 problem(s) found:"),
        "{shown}"
    );
    assert!(shown.contains(&format!(
        "examples/broken.toml:{area_line}:17: field 'geometry.wing_area_ft2': expected a value in [1, 100000] ft², found -113"
    )), "{shown}");
    assert!(
        shown.contains(
            "field 'aero.lift.alpha_deg[4]': expected values increasing, found 3 after 4"
        ),
        "{shown}"
    );
}

#[test]
fn non_finite_numbers_are_rejected() {
    let text = example_with("cd0 = 0.010", "cd0 = nan");
    let err = parse_toml::<PointMassAircraft>(&text, FILE).unwrap_err();
    assert!(
        err.to_string()
            .contains("field 'aero.drag.cd0': expected a value in [0.0001, 1], found NaN"),
        "{err}"
    );
    let text = example_with("ixz_slug_ft2 defaults to 0", "x\nixz_slug_ft2 = inf");
    let err = parse_toml::<PointMassAircraft>(&text, FILE).unwrap_err();
    assert!(
        err.to_string().contains(
            "field 'mass.ixz_slug_ft2': expected a value in [-1e10, 1e10] slug·ft², found inf"
        ),
        "{err}"
    );
}

#[test]
fn unvalidated_parse_skips_physical_checks() {
    let text = example_with("wing_area_ft2 = 113.0", "wing_area_ft2 = -113.0");
    let g: PointMassAircraft = parse_toml_unvalidated(&text, FILE).unwrap();
    assert_eq!(g.geometry.wing_area_ft2, -113.0);
}

#[test]
fn missing_file_gives_io_error_naming_path() {
    let path = Path::new("no/such/dir/aircraft.toml");
    let err = load_toml::<PointMassAircraft>(path).unwrap_err();
    assert!(
        matches!(&err, DataError::Io { path: p, .. } if p == path),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .starts_with("cannot read no/such/dir/aircraft.toml: "),
        "{err}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Arbitrary text never panics, and every error renders.
    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,200}") {
        if let Err(e) = parse_toml::<PointMassAircraft>(&text, "fuzz.toml") {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    /// Mutating one byte-range of the example never panics.
    #[test]
    fn mutated_example_never_panics(at in 0usize..2000, len in 0usize..20, insert in "[\\[\\]=\"a-z0-9.,\\n -]{0,8}") {
        let base = EXAMPLE_GLIDER_TOML;
        let mut start = at.min(base.len());
        while !base.is_char_boundary(start) { start -= 1; }
        let mut end = (start + len).min(base.len());
        while !base.is_char_boundary(end) { end -= 1; }
        let text = format!("{}{}{}", &base[..start], insert, &base[end..]);
        if let Err(e) = parse_toml::<PointMassAircraft>(&text, "fuzz.toml") {
            prop_assert!(!e.to_string().is_empty());
        }
    }
}
