//! The errors of the check-case study ([`NescError`]).

use std::path::PathBuf;

use skyward_data::DataError;
use skyward_daveml::DaveError;
use skyward_sim::SimError;

/// Everything a check-case run or check can fail with.
#[derive(Debug, thiserror::Error)]
pub enum NescError {
    /// The scenario file cannot be read, parsed or validated (file:line:col: field).
    #[error(transparent)]
    Data(#[from] DataError),
    /// A DAVE-ML file the reader rejects (file:line:col: element).
    #[error(transparent)]
    Model(#[from] DaveError),
    /// A DAVE-ML model that reads but does not make a check-case vehicle.
    #[error("{file}: {problem}")]
    Vehicle {
        /// The model file.
        file: String,
        /// What is missing or not understood.
        problem: String,
    },
    /// The simulation failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// A reference trajectory file cannot be read or lacks a column.
    #[error("{}: {problem}", path.display())]
    Reference {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        problem: String,
    },
    /// No bundled case has this number.
    #[error("no check-case {case}: the bundled cases are 1 to 10")]
    UnknownCase {
        /// The number asked for.
        case: u32,
    },
}

impl NescError {
    /// True for bad input (scenario or model files, an unknown case): exit 2 in the CLI.
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            Self::Data(_) | Self::Model(_) | Self::Vehicle { .. } | Self::UnknownCase { .. }
        ) || matches!(self, Self::Sim(SimError::Data(_)))
    }
}
