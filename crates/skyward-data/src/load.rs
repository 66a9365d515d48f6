//! Reading TOML data files into schema types: parse, then validate, with errors that name
//! file, line, column and field.
//!
//! Parsing uses `toml` with [`serde_path_to_error`] so a type error names the dotted field
//! path (`aero.lift.cl[3]`); the byte span from `toml` becomes a 1-based line and column.
//! After parsing, [`Validate`] collects every physical problem into one
//! [`ValidationReport`]; each problem is then located in the text when its path can be
//! found there.
//!
//! Files are read through [`read_data_file`], which stops at [`MAX_DATA_FILE_BYTES`] (4 MiB):
//! a data file is a few KiB (the 707 is 16 KiB), and an unbounded read of a huge file or of a
//! device such as `/dev/zero` would grow without limit before any parsing.

use std::io::Read;
use std::path::Path;

use serde::de::DeserializeOwned;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::error::DataError;
use crate::report::{Validate, ValidationReport};

/// Parse `text` as TOML into `T` and validate it; `file` names the source in errors.
///
/// Errors: [`DataError::Parse`] for bad TOML, wrong types, unknown or missing fields;
/// [`DataError::Invalid`] with every physical problem when validation fails.
pub fn parse_toml<T: DeserializeOwned + Validate>(text: &str, file: &str) -> Result<T, DataError> {
    let value: T = parse_toml_unvalidated(text, file)?;
    let mut report = ValidationReport::new();
    value.validate(&mut report);
    if !report.is_empty() {
        locate_problems(text, &mut report);
    }
    report.into_result(file)?;
    Ok(value)
}

/// Largest data file the loaders read, bytes (4 MiB: about 250 times the bundled 707).
pub const MAX_DATA_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// The text of the data file at `path`, read with a cap of [`MAX_DATA_FILE_BYTES`] (never
/// more than one byte past it is read, whatever the file is: regular, pipe or device).
///
/// Errors: [`DataError::TooLarge`] above the cap; [`DataError::Io`] when the file cannot be
/// opened or read, or is not UTF-8.
pub fn read_data_file(path: &Path) -> Result<String, DataError> {
    let io = |source| DataError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(MAX_DATA_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_DATA_FILE_BYTES {
        return Err(DataError::TooLarge {
            path: path.to_path_buf(),
            limit_bytes: MAX_DATA_FILE_BYTES,
        });
    }
    String::from_utf8(bytes)
        .map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
}

/// Read the file at `path` ([`read_data_file`]), then [`parse_toml`] it (the path, as
/// displayed, names the file in errors).
///
/// Errors: [`DataError::TooLarge`] or [`DataError::Io`] when the file cannot be read, else as
/// [`parse_toml`].
pub fn load_toml<T: DeserializeOwned + Validate>(path: &Path) -> Result<T, DataError> {
    let text = read_data_file(path)?;
    parse_toml(&text, &path.display().to_string())
}

/// Parse `text` as TOML into `T` without physical validation (schema errors only).
///
/// Useful for types that validate against other data, or to inspect a file that fails
/// validation. Errors: [`DataError::Parse`].
pub fn parse_toml_unvalidated<T: DeserializeOwned>(text: &str, file: &str) -> Result<T, DataError> {
    let deserializer =
        toml::Deserializer::parse(text).map_err(|e| parse_error(text, file, String::new(), &e))?;
    serde_path_to_error::deserialize(deserializer).map_err(|e| {
        let path = e.path().to_string();
        let mut field = if path == "." { String::new() } else { path };
        let inner = e.into_inner();
        // serde names a missing field only in the message; make it part of the path.
        if let Some(missing) = backquoted_after(inner.message(), "missing field ") {
            field = join(&field, missing);
        }
        parse_error(text, file, field, &inner)
    })
}

fn join(prefix: &str, field: &str) -> String {
    if prefix.is_empty() {
        field.to_owned()
    } else {
        format!("{prefix}.{field}")
    }
}

/// The text between backquotes right after `lead`, e.g. `x` in "missing field `x`".
fn backquoted_after<'a>(message: &'a str, lead: &str) -> Option<&'a str> {
    let rest = message.strip_prefix(lead)?.strip_prefix('`')?;
    rest.split_once('`').map(|(name, _)| name)
}

fn parse_error(text: &str, file: &str, field: String, error: &toml::de::Error) -> DataError {
    let (line, column) = error
        .span()
        .map(|span| line_column(text, span.start))
        .or_else(|| locate(text, &field))
        .unwrap_or((0, 0));
    // Syntax messages can span several lines; keep the error on one line.
    let message = error
        .message()
        .trim()
        .lines()
        .map(str::trim)
        .collect::<Vec<_>>()
        .join("; ");
    DataError::Parse {
        file: file.to_owned(),
        line,
        column,
        field,
        message,
    }
}

/// 1-based line and column (in characters) of byte `offset` in `text`; an offset past the
/// end or inside a character is moved back to the previous character boundary.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    (line, column)
}

/// Attach a `(line, column)` to every problem whose field path is found in `text`.
fn locate_problems(text: &str, report: &mut ValidationReport) {
    let Ok(root) = DeTable::parse(text) else {
        return;
    };
    for problem in report.problems_mut() {
        problem.location = locate_in(&root, &problem.field).map(|at| line_column(text, at));
    }
}

/// 1-based `(line, column)` of dotted `path` (e.g. `aero.lift.cl[3]`) in `text`.
pub fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    if path.is_empty() {
        return None;
    }
    let root = DeTable::parse(text).ok()?;
    locate_in(&root, path).map(|at| line_column(text, at))
}

enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

fn segments(path: &str) -> Option<Vec<Segment<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if !name.is_empty() {
            out.push(Segment::Key(name));
        }
        while let Some(inner) = rest.strip_prefix('[') {
            let (index, tail) = inner.split_once(']')?;
            out.push(Segment::Index(index.parse().ok()?));
            rest = tail;
        }
        if !rest.is_empty() {
            return None;
        }
    }
    Some(out)
}

/// Byte offset of the value at `path`, or of its key when the value is a table (whose
/// span may be the whole section).
fn locate_in(root: &Spanned<DeTable<'_>>, path: &str) -> Option<usize> {
    let mut value: Option<&Spanned<DeValue<'_>>> = None;
    let mut key_start = None;
    for segment in segments(path)? {
        let next = match (segment, value.map(Spanned::get_ref)) {
            (Segment::Key(name), None) => find_key(root.get_ref(), name),
            (Segment::Key(name), Some(DeValue::Table(t))) => find_key(t, name),
            (Segment::Index(i), Some(DeValue::Array(a))) => a.get(i).map(|v| (None, v)),
            _ => None,
        }?;
        key_start = next.0;
        value = Some(next.1);
    }
    let value = value?;
    match (value.get_ref(), key_start) {
        (DeValue::Table(_), Some(k)) => Some(k),
        _ if value.span().is_empty() => key_start,
        _ => Some(value.span().start),
    }
}

type Found<'t, 'i> = (Option<usize>, &'t Spanned<DeValue<'i>>);

fn find_key<'t, 'i>(table: &'t DeTable<'i>, name: &str) -> Option<Found<'t, 'i>> {
    table
        .iter()
        .find(|(k, _)| k.get_ref() == name)
        .map(|(k, v)| (Some(k.span().start), v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Inner {
        altitude_ft: f64,
        values: Vec<f64>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Doc {
        name: String,
        initial: Inner,
    }

    impl Validate for Doc {
        fn validate(&self, r: &mut ValidationReport) {
            r.nested("initial", |r| {
                r.positive("altitude_ft", self.initial.altitude_ft);
                r.strictly_increasing("values", &self.initial.values);
            });
        }
    }

    #[test]
    fn line_column_counts_from_one_in_characters() {
        let text = "a = 1\nbé = 2\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 6), (2, 1));
        // Line 2 bytes: 'b' 6, 'é' 7..9, ' ' 9, '=' 10: columns count characters.
        assert_eq!(line_column(text, 9), (2, 3));
        assert_eq!(line_column(text, 10), (2, 4));
        // Byte 8 is inside 'é': moved back to its start.
        assert_eq!(line_column(text, 8), (2, 2));
        assert_eq!(line_column(text, 999), (3, 1));
    }

    #[test]
    fn valid_document_parses() {
        let text = "name = \"x\"\n[initial]\nvalues = [1.0, 2.0]\naltitude_ft = 5.0\n";
        let doc: Doc = parse_toml(text, "f.toml").unwrap();
        assert_eq!(doc.name, "x");
        assert_eq!(doc.initial.values, [1.0, 2.0]);
    }

    #[test]
    fn wrong_type_names_field_line_and_column() {
        let text = "name = \"x\"\n[initial]\nvalues = [1.0]\naltitude_ft = \"abc\"\n";
        let err = parse_toml::<Doc>(text, "examples/x.toml").unwrap_err();
        let DataError::Parse {
            line,
            column,
            field,
            message,
            ..
        } = &err
        else {
            panic!("expected Parse, got {err:?}");
        };
        assert_eq!((*line, *column), (4, 15));
        assert_eq!(field, "initial.altitude_ft");
        assert_eq!(message, "invalid type: string \"abc\", expected f64");
        assert_eq!(
            err.to_string(),
            "examples/x.toml:4:15: field 'initial.altitude_ft': invalid type: string \"abc\", expected f64"
        );
    }

    #[test]
    fn missing_field_is_named_with_its_path() {
        let text = "name = \"x\"\n[initial]\nvalues = [1.0]\n";
        let err = parse_toml::<Doc>(text, "f.toml").unwrap_err();
        let DataError::Parse { field, message, .. } = &err else {
            panic!("expected Parse, got {err:?}");
        };
        assert_eq!(field, "initial.altitude_ft");
        assert!(message.contains("missing field `altitude_ft`"), "{message}");
    }

    #[test]
    fn validation_problems_are_located() {
        let text = "name = \"x\"\n[initial]\nvalues = [1.0, 3.0, 2.0]\naltitude_ft = -5.0\n";
        let err = parse_toml::<Doc>(text, "f.toml").unwrap_err();
        let DataError::Invalid { report, .. } = &err else {
            panic!("expected Invalid, got {err:?}");
        };
        let got: Vec<_> = report
            .problems()
            .iter()
            .map(|p| (p.field.as_str(), p.location))
            .collect();
        assert_eq!(
            got,
            [
                ("initial.altitude_ft", Some((4, 15))),
                ("initial.values[2]", Some((3, 21)))
            ]
        );
    }

    #[test]
    fn locate_handles_bad_paths() {
        let text = "a = [1, 2]\n[b]\nc = 1\n";
        assert_eq!(locate(text, "a[1]"), Some((1, 9)));
        assert_eq!(locate(text, "b"), Some((2, 2)));
        assert_eq!(locate(text, "b.c"), Some((3, 5)));
        assert_eq!(locate(text, "a[9]"), None);
        assert_eq!(locate(text, "a[x]"), None);
        assert_eq!(locate(text, "a]"), None);
        assert_eq!(locate(text, "zz"), None);
        assert_eq!(locate(text, ""), None);
        assert_eq!(locate("not toml [", "a"), None);
    }

    #[test]
    fn files_above_the_cap_are_refused_without_reading_them_whole() {
        let dir = std::env::temp_dir().join(format!("skyward-load-cap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let at_cap = dir.join("at-cap.toml");
        // Exactly the cap: accepted (a TOML comment line padded with spaces).
        let mut text = "#".to_string();
        text.push_str(&" ".repeat(MAX_DATA_FILE_BYTES as usize - 1));
        std::fs::write(&at_cap, &text).unwrap();
        assert_eq!(
            read_data_file(&at_cap).unwrap().len() as u64,
            MAX_DATA_FILE_BYTES
        );
        let over = dir.join("over.toml");
        text.push(' ');
        std::fs::write(&over, &text).unwrap();
        match read_data_file(&over) {
            Err(DataError::TooLarge { path, limit_bytes }) => {
                assert_eq!(path, over);
                assert_eq!(limit_bytes, 4 * 1024 * 1024);
            }
            other => panic!("expected TooLarge, got {other:?}"),
        }
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn an_endless_device_is_refused() {
        let err = read_data_file(Path::new("/dev/zero")).unwrap_err();
        assert!(matches!(err, DataError::TooLarge { .. }), "{err:?}");
        assert_eq!(
            err.to_string(),
            "cannot read /dev/zero: larger than the 4 MiB limit of a data file \
             (aircraft and scenario files are a few KiB)"
        );
    }

    #[test]
    fn non_utf8_is_an_io_error_naming_the_file() {
        let path =
            std::env::temp_dir().join(format!("skyward-load-utf8-{}.toml", std::process::id()));
        std::fs::write(&path, [b'a', 0xff, b'\n']).unwrap();
        match read_data_file(&path) {
            Err(DataError::Io { path: p, source }) => {
                assert_eq!(p, path);
                assert_eq!(source.kind(), std::io::ErrorKind::InvalidData);
            }
            other => panic!("expected Io, got {other:?}"),
        }
        std::fs::remove_file(path).unwrap();
    }
}
