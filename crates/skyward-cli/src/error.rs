//! The CLI's error type, the conversions from the libraries' errors, and the exit codes.
//!
//! Every library error converts with `From` (so commands write `?`): data-file problems
//! become [`CliError::Data`] (exit 2), setting problems of a scenario [`CliError::BadArgument`]
//! (exit 2), and everything else a typed [`CliError::RunFailed`] (exit 1) that keeps the
//! library error as its `source`.

use skyward_atmos::AtmosError;
use skyward_sim::SimError;
use skyward_studies::seed000::closed_loop::ClosedLoopError;
use thiserror::Error;

use skyward_data::format::num;

/// Everything a command can fail with. [`CliError::exit_code`] maps bad input to 2 and failed
/// runs to 1; [`CliError::is_broken_pipe`] marks a closed stdout, which `main` ends quietly
/// with exit 0 (as ripgrep does: `skyward atmos --table … | head -1`).
#[derive(Debug, Error)]
pub enum CliError {
    /// An argument value that parsed but is not acceptable (e.g. altitude out of range).
    #[error("invalid value for {argument}: {reason}")]
    BadArgument {
        /// The flag, e.g. `--alt-ft` (or `scenario` for a setting inside a scenario file).
        argument: String,
        /// Why it was rejected, including the allowed range, in the user's unit.
        reason: String,
    },
    /// A data file (aircraft, scenario) that cannot be read, parsed or validated.
    #[error("{0}")]
    Data(#[from] skyward_aircraft::DataError),
    /// A run that started from valid input but failed.
    #[error("run failed: {source}{}", kept_suffix(*kept))]
    RunFailed {
        /// What failed, from the library that failed.
        source: RunError,
        /// Output rows written before the failure (and kept), when the command writes any.
        kept: Option<Kept>,
    },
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

/// The library error behind a [`CliError::RunFailed`].
#[derive(Debug, Error)]
pub enum RunError {
    /// The 6-DOF simulation, trim or a seed-000 run failed.
    #[error(transparent)]
    Sim(SimError),
    /// A closed-loop navigation run, Table 5-3 or a batch failed.
    #[error(transparent)]
    ClosedLoop(ClosedLoopError),
    /// The atmosphere model failed on an altitude the run reached.
    #[error(transparent)]
    Atmos(#[from] AtmosError),
    /// The SIGINT/SIGTERM handler could not be installed.
    #[error("cannot install the SIGINT/SIGTERM handler: {0}")]
    SignalHandler(ctrlc::Error),
    /// Runs of a Monte Carlo batch failed (the report listing them was printed).
    #[error("{failed} of {requested} runs failed (listed in the report)")]
    BatchFailures {
        /// Failed runs.
        failed: usize,
        /// Runs asked for.
        requested: usize,
    },
    /// One run of a batch, replayed alone, failed.
    #[error("run {index}: {source}")]
    Replay {
        /// Run index.
        index: usize,
        /// Why.
        source: Box<ClosedLoopError>,
    },
    /// V_max: the max-thrust trim failed for another reason than a lack of thrust (issue 9
    /// item 12), reported in the user's units with the flag to change.
    #[error("no level-flight maximum speed at {} ft for a weight of {} lb: the max-thrust trim at Mach {mach:.2} fails ({source}); the weight (--weight-lb) is outside what the model can trim at this altitude", num(*alt_ft), num(*weight_lb))]
    MaxSpeedWeight {
        /// Altitude as given, ft.
        alt_ft: f64,
        /// Weight as given (or the file's), lb.
        weight_lb: f64,
        /// Mach of the failing trim.
        mach: f64,
        /// The trim failure.
        source: Box<skyward_sim::TrimFailure>,
    },
    /// An air-combat engagement failed (an aircraft left its data's envelope, a sanity check).
    #[error(transparent)]
    Combat(Box<skyward_studies::seed002::EngagementError>),
    /// A point-performance computation failed.
    #[error(transparent)]
    Perf(skyward_perf::PerfError),
    /// A seed-001 study (Tables I–IX, calibration) failed.
    #[error(transparent)]
    Seed001(Box<skyward_studies::seed001::Seed001Error>),
    /// A check-case run failed.
    #[error(transparent)]
    Nesc(Box<skyward_studies::nesc::NescError>),
    /// Check-cases outside the spec §7.4 bar (the report listing them was printed).
    #[error("check-case(s) {} outside the bar (listed in the report)", cases.iter().map(u32::to_string).collect::<Vec<_>>().join(", "))]
    CheckFailed {
        /// The failing case numbers.
        cases: Vec<u32>,
    },
    /// A report could not be serialised as JSON.
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
}

/// How many output rows a failed run kept, and what they are (`"samples"`, `"history rows"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Kept {
    /// Rows written before the failure.
    pub rows: usize,
    /// What a row is, plural, for the message.
    pub what: &'static str,
}

fn kept_suffix(kept: Option<Kept>) -> String {
    kept.map_or(String::new(), |k| {
        format!(" (the {} {} before it were kept)", k.rows, k.what)
    })
}

impl CliError {
    /// Process exit code: 2 for bad input, 1 for a failed run or failed output, 130 for an
    /// interrupted run (128 + SIGINT, as a shell reports it).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadArgument { .. } | CliError::Data(_) => 2,
            CliError::RunFailed { .. } | CliError::Output { .. } => 1,
            CliError::Interrupted(_) => 130,
        }
    }

    /// True when stdout (or another output) was closed by its reader: not a failure of ours.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, CliError::Output { source, .. }
            if source.kind() == std::io::ErrorKind::BrokenPipe)
    }

    /// Shorthand for a rejected argument.
    pub fn bad_argument(argument: &str, reason: impl std::fmt::Display) -> Self {
        CliError::BadArgument {
            argument: argument.to_string(),
            reason: reason.to_string(),
        }
    }

    /// A failed run that kept `rows` output rows of kind `what`.
    pub fn run_failed_keeping(
        source: impl Into<RunError>,
        rows: usize,
        what: &'static str,
    ) -> Self {
        CliError::RunFailed {
            source: source.into(),
            kept: Some(Kept { rows, what }),
        }
    }
}

impl From<SimError> for RunError {
    fn from(e: SimError) -> Self {
        RunError::Sim(e)
    }
}

impl From<ClosedLoopError> for RunError {
    fn from(e: ClosedLoopError) -> Self {
        RunError::ClosedLoop(e)
    }
}

impl From<RunError> for CliError {
    fn from(source: RunError) -> Self {
        CliError::RunFailed { source, kept: None }
    }
}

/// Data-file problems are bad input (exit 2), the rest failed runs (exit 1).
impl From<SimError> for CliError {
    fn from(e: SimError) -> Self {
        match e {
            SimError::Data(d) => CliError::Data(d),
            other => RunError::Sim(other).into(),
        }
    }
}

/// Data-file and scenario-setting problems are bad input (exit 2); the rest failed runs (1).
impl From<ClosedLoopError> for CliError {
    fn from(e: ClosedLoopError) -> Self {
        match e {
            ClosedLoopError::Data(d) => CliError::Data(d),
            ClosedLoopError::Sim(SimError::Data(d)) => CliError::Data(d),
            ClosedLoopError::InvalidSetting { .. }
            | ClosedLoopError::TooManySamples { .. }
            | ClosedLoopError::RandomInput {
                source:
                    skyward_batch::BatchError::LikelyOutOfRange { .. }
                    | skyward_batch::BatchError::BadNormal { .. }
                    | skyward_batch::BatchError::BadUniform { .. },
                ..
            } => CliError::BadArgument {
                argument: "scenario".into(),
                reason: e.to_string(),
            },
            other => RunError::ClosedLoop(other).into(),
        }
    }
}

/// Scenario and model-file problems are bad input (exit 2); the rest failed runs (1).
impl From<skyward_studies::nesc::NescError> for CliError {
    fn from(e: skyward_studies::nesc::NescError) -> Self {
        use skyward_studies::nesc::NescError;
        match e {
            NescError::Data(d) | NescError::Sim(SimError::Data(d)) => CliError::Data(d),
            e if e.is_bad_input() => CliError::BadArgument {
                argument: "scenario".into(),
                reason: e.to_string(),
            },
            other => RunError::Nesc(Box::new(other)).into(),
        }
    }
}

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        RunError::Json(e).into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_failures_keep_their_source_and_rows() {
        let e = CliError::run_failed_keeping(
            AtmosError::AltitudeOutOfRange {
                altitude_m: 9e4,
                min_m: -5e3,
                max_m: 8.6e4,
            },
            12,
            "samples",
        );
        assert_eq!(e.exit_code(), 1);
        assert_eq!(
            e.to_string(),
            "run failed: altitude 90000 m is outside the model range -5000…86000 m \
             (the 12 samples before it were kept)"
        );
        assert!(matches!(
            e,
            CliError::RunFailed {
                source: RunError::Atmos(_),
                ..
            }
        ));
    }

    #[test]
    fn only_a_closed_pipe_is_a_broken_pipe() {
        let out = |kind| CliError::Output {
            path: "stdout".into(),
            source: std::io::Error::from(kind),
        };
        assert!(out(std::io::ErrorKind::BrokenPipe).is_broken_pipe());
        assert!(!out(std::io::ErrorKind::PermissionDenied).is_broken_pipe());
        assert!(!CliError::bad_argument("--x", "y").is_broken_pipe());
    }
}
