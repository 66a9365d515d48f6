//! Standard output for the commands: buffered lines whose write errors are reported (a closed
//! pipe included, which `main` ends quietly), and JSON printing of typed reports.

use std::io::{BufWriter, StdoutLock, Write};

use serde::Serialize;

use crate::error::CliError;

/// Buffered standard output; write errors become [`CliError::Output`].
pub struct Stdout {
    inner: BufWriter<StdoutLock<'static>>,
}

impl Default for Stdout {
    fn default() -> Self {
        Self::new()
    }
}

impl Stdout {
    /// Lock stdout for the command's lifetime.
    pub fn new() -> Self {
        Stdout {
            inner: BufWriter::new(std::io::stdout().lock()),
        }
    }

    /// Write one line.
    pub fn line(&mut self, text: &str) -> Result<(), CliError> {
        writeln!(self.inner, "{text}").map_err(stdout_error)
    }

    /// Flush; call once at the end.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.inner.flush().map_err(stdout_error)
    }
}

fn stdout_error(source: std::io::Error) -> CliError {
    CliError::Output {
        path: "stdout".into(),
        source,
    }
}

/// Print a report as one pretty JSON object on stdout.
///
/// The report struct is the JSON contract (its field names are the keys). It goes through a
/// `serde_json::Value`, whose map is ordered by key, so the keys are printed in sorted order
/// whatever the field order: the text is stable and identical to what the commands printed
/// before they had typed reports.
pub fn print_json<T: Serialize>(report: &T) -> Result<(), CliError> {
    let value = serde_json::to_value(report)?;
    let text = serde_json::to_string_pretty(&value)?;
    let mut out = Stdout::new();
    out.line(&text)?;
    out.finish()
}
