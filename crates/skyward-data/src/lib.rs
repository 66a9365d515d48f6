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

/// Run a [`ValidationReport`] check helper on a struct field, naming the field after the
/// expression so the name is written once: `check!(r, within, self.dt_s, &DT_S)` is
/// `r.within("dt_s", self.dt_s, &DT_S)`.
///
/// ```
/// use skyward_data::{check, Range, ValidationReport};
/// struct Leg { distance_nmi: f64 }
/// let leg = Leg { distance_nmi: -1.0 };
/// let mut r = ValidationReport::new();
/// check!(r, within, leg.distance_nmi, &Range::new(1.0, 1_000.0, "nmi"));
/// assert_eq!(r.problems()[0].field, "distance_nmi");
/// assert_eq!(r.problems()[0].expected, "a value in [1, 1000] nmi");
/// ```
#[macro_export]
macro_rules! check {
    ($r:expr, $helper:ident, $s:ident . $field:ident $(, $arg:expr)* $(,)?) => {
        $r.$helper(stringify!($field), $s.$field $(, $arg)*)
    };
}

pub mod error;
pub mod format;
pub mod load;
#[cfg(feature = "mutate")]
pub mod mutate;
pub mod report;

pub use error::DataError;
pub use load::{load_toml, parse_toml, parse_toml_unvalidated};
pub use report::{Problem, Range, Validate, ValidationReport};
