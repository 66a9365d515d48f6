//! # skyward-data
//!
//! The data-file infrastructure every Skyward file type shares (aircraft, scenarios, batch
//! inputs, and the coming performance decks and engagements): TOML loading with errors that
//! name file, line, column and field ([`load`], [`error`]), and the all-at-once physical
//! validation report ([`report`]). It knows nothing about aircraft: model forms live in
//! `skyward-aircraft`, scenario files in `skyward-studies`.
//!
//! ```text
//! text ──toml + serde_path_to_error──▶ T (schema)   bad TOML / type / unknown / missing
//!                                       │            field → DataError::Parse {line, column, field}
//!                                       ▼
//!                             T::validate(&mut report)  every problem → DataError::Invalid
//!                                       │
//!                                       ▼
//!                                 T::to_si() … model
//! ```
//!
//! ```
//! use serde::Deserialize;
//! use skyward_data::{parse_toml, DataError, Validate, ValidationReport};
//!
//! #[derive(Debug, Deserialize)]
//! #[serde(deny_unknown_fields)]
//! struct Leg { distance_nmi: f64 }
//! impl Validate for Leg {
//!     fn validate(&self, r: &mut ValidationReport) {
//!         r.positive("distance_nmi", self.distance_nmi);
//!     }
//! }
//!
//! let leg: Leg = parse_toml("distance_nmi = 95.4", "leg.toml")?;
//! assert_eq!(leg.distance_nmi, 95.4);
//! match parse_toml::<Leg>("distance_nmi = -1.0", "bad.toml") {
//!     Err(DataError::Invalid { report, .. }) => {
//!         assert_eq!(report.problems()[0].field, "distance_nmi");
//!     }
//!     other => panic!("expected Invalid, got {other:?}"),
//! }
//! # Ok::<(), DataError>(())
//! ```
#![warn(missing_docs)]

pub mod error;
pub mod load;
pub mod report;

pub use error::DataError;
pub use load::{load_toml, parse_toml, parse_toml_unvalidated};
pub use report::{Problem, Validate, ValidationReport};
