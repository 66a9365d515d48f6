//! The crate's error type: what went wrong reading, parsing or validating a data file.

use std::path::PathBuf;

use crate::report::ValidationReport;

/// Error from loading a TOML data file (aircraft or scenario).
///
/// Every variant names the file; `Parse` adds line, column and field path, `Invalid` holds
/// every physical problem of the file at once.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    /// The file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The path as given.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },

    /// The file is larger than [`crate::load::MAX_DATA_FILE_BYTES`]; it was not read past
    /// the limit (a device such as `/dev/zero` included).
    #[error(
        "cannot read {}: larger than the {} MiB limit of a data file (aircraft and scenario files are a few KiB)",
        path.display(),
        limit_bytes / (1024 * 1024)
    )]
    TooLarge {
        /// The path as given.
        path: PathBuf,
        /// The limit, bytes.
        limit_bytes: u64,
    },

    /// The text is not valid TOML, or does not match the schema (wrong type, unknown or
    /// missing field). Displays as `file:line:column: field 'a.b': message`.
    #[error("{}", render_parse(file, *line, *column, field, message))]
    Parse {
        /// File name used in messages.
        file: String,
        /// 1-based line of the offending text; 0 when unknown.
        line: usize,
        /// 1-based column (in characters) of the offending text; 0 when unknown.
        column: usize,
        /// Dotted path of the field, e.g. `aero.lift.cl[3]`; empty for TOML syntax errors
        /// and problems at the document root.
        field: String,
        /// What was expected and what was found, e.g.
        /// `invalid type: string "abc", expected f64`.
        message: String,
    },

    /// The file parsed but failed physical checks; the report lists all problems.
    #[error("{file}: {} problem(s) found:\n{}", report.len(), report.render(file))]
    Invalid {
        /// File name used in messages.
        file: String,
        /// Every problem found, in check order.
        report: ValidationReport,
    },
}

fn render_parse(file: &str, line: usize, column: usize, field: &str, message: &str) -> String {
    let location = if line == 0 {
        file.to_owned()
    } else {
        format!("{file}:{line}:{column}")
    };
    if field.is_empty() {
        format!("{location}: {message}")
    } else {
        format!("{location}: field '{field}': {message}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_display_matches_the_issue_format() {
        let e = DataError::Parse {
            file: "examples/x.toml".into(),
            line: 12,
            column: 5,
            field: "initial.altitude_ft".into(),
            message: "invalid type: string \"abc\", expected f64".into(),
        };
        assert_eq!(
            e.to_string(),
            "examples/x.toml:12:5: field 'initial.altitude_ft': invalid type: string \"abc\", expected f64"
        );
    }

    #[test]
    fn parse_display_without_field_or_location() {
        let e = DataError::Parse {
            file: "a.toml".into(),
            line: 0,
            column: 0,
            field: String::new(),
            message: "oops".into(),
        };
        assert_eq!(e.to_string(), "a.toml: oops");
    }

    #[test]
    fn io_display_names_path() {
        let e = DataError::Io {
            path: "no/such.toml".into(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "not found"),
        };
        assert_eq!(e.to_string(), "cannot read no/such.toml: not found");
    }
}
