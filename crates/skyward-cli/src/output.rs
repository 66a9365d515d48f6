//! Writers shared by the commands: buffered stdout that reports (not panics on) broken pipes,
//! and JSON printing.

use std::io::{BufWriter, StdoutLock, Write};

use crate::error::CliError;

/// Buffered standard output; write errors become [`CliError::Output`].
pub struct Stdout {
    inner: BufWriter<StdoutLock<'static>>,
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

/// Print a JSON value, pretty, on stdout.
pub fn print_json(value: &serde_json::Value) -> Result<(), CliError> {
    let mut out = Stdout::new();
    let text =
        serde_json::to_string_pretty(value).map_err(|e| CliError::RunFailed(e.to_string()))?;
    out.line(&text)?;
    out.finish()
}
