//! Seed 001 (Fellows, AFIT 1985: the F-15 STOL/MTD and thrust-vector point performance): the
//! thesis' Tables I–IX as published, our values beside them, the acceptance checks of issue 10
//! item 6, and the Case-1 calibration of a tabular fighter's drag polar.
//!
//! - [`reference`]: Tables I–IX (`data/validation/seed001_tables_i_ix.csv`);
//! - [`tables`]: every entry computed for every Case, seed vs ours side by side;
//! - [`acceptance`]: the Case-1 fit, the predicted vectoring gains and the identities;
//! - [`calibrate`]: the Case-1 least-squares fit of the drag polar.

pub mod acceptance;
pub mod calibrate;
pub mod reference;
pub mod tables;

/// Errors of the seed-001 studies.
#[derive(Debug, thiserror::Error)]
pub enum Seed001Error {
    /// The reference CSV is malformed.
    #[error(transparent)]
    Reference(#[from] skyward_core::ReferenceError),
    /// A cell of the reference CSV holds an unknown name.
    #[error("{file}:{line}: {field}: unknown value \"{found}\", expected {expected}")]
    UnknownValue {
        /// File.
        file: &'static str,
        /// Line.
        line: usize,
        /// Column name.
        field: &'static str,
        /// The cell.
        found: String,
        /// What is accepted.
        expected: &'static str,
    },
    /// A performance computation failed.
    #[error("Table {table}, {quantity}, Case {case}: {source}")]
    Perf {
        /// Table (I…IX).
        table: String,
        /// Quantity key.
        quantity: &'static str,
        /// Case number.
        case: u8,
        /// The failure.
        source: skyward_perf::PerfError,
    },
    /// The calibration cannot be done on this aircraft.
    #[error("cannot calibrate: {0}")]
    Calibration(String),
}
