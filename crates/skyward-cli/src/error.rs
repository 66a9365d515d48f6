//! The CLI's error type and its mapping to exit codes.

use thiserror::Error;

/// Everything a command can fail with. [`CliError::exit_code`] maps bad input to 2 and failed
/// runs to 1.
#[derive(Debug, Error)]
pub enum CliError {
    /// An argument value that parsed but is not acceptable (e.g. altitude out of range).
    #[error("invalid value for {argument}: {reason}")]
    BadArgument {
        /// The flag, e.g. `--alt-ft`.
        argument: String,
        /// Why it was rejected, including the allowed range.
        reason: String,
    },
    /// A data file (aircraft, scenario) that cannot be read, parsed or validated.
    #[error("{0}")]
    Data(#[from] skyward_aircraft::DataError),
    /// A run that started from valid input but failed.
    #[error("run failed: {0}")]
    RunFailed(String),
    /// The run was stopped by SIGINT/SIGTERM; the message says how far it got.
    #[error("interrupted {0}")]
    Interrupted(String),
    /// Writing output (stdout, CSV, SVG) failed.
    #[error("cannot write {path}: {source}")]
    Output {
        /// Where we tried to write.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl CliError {
    /// Process exit code: 2 for bad input, 1 for a failed run or failed output, 130 for an
    /// interrupted run (128 + SIGINT, as a shell reports it).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadArgument { .. } | CliError::Data(_) => 2,
            CliError::RunFailed(_) | CliError::Output { .. } => 1,
            CliError::Interrupted(_) => 130,
        }
    }

    /// Shorthand for a rejected argument.
    pub fn bad_argument(argument: &str, reason: impl std::fmt::Display) -> Self {
        CliError::BadArgument {
            argument: argument.to_string(),
            reason: reason.to_string(),
        }
    }
}
