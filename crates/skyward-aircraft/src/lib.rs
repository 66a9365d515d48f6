//! # skyward-aircraft
//!
//! Aircraft and scenario data files: the TOML schema building blocks ([`schema`]), loading
//! with errors that name file, line, column and field ([`load`], [`error`]), and the
//! all-at-once physical validation report ([`report`]). Files use unit-suffixed field
//! names (`wing_area_ft2`, `weight_lb`); `to_si()` converts once, at this boundary.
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
//! use skyward_aircraft::{parse_toml, DataError, PointMassAircraft, EXAMPLE_GLIDER_TOML};
//!
//! let glider: PointMassAircraft = parse_toml(EXAMPLE_GLIDER_TOML, "example-glider.toml")?;
//! let geometry = glider.geometry.to_si();
//! assert!((geometry.span_m - 15.0).abs() < 0.01);
//!
//! // Physical problems are reported all at once, each with its field path.
//! let bad = EXAMPLE_GLIDER_TOML
//!     .replace("wing_area_ft2 = 113.0", "wing_area_ft2 = -113.0")
//!     .replace("weight_lb = 1000.0", "weight_lb = 0.0");
//! match parse_toml::<PointMassAircraft>(&bad, "bad.toml") {
//!     Err(DataError::Invalid { report, .. }) => {
//!         let fields: Vec<_> = report.problems().iter().map(|p| p.field.as_str()).collect();
//!         assert_eq!(fields, ["geometry.wing_area_ft2", "mass.weight_lb"]);
//!     }
//!     other => panic!("expected Invalid, got {other:?}"),
//! }
//! # Ok::<(), DataError>(())
//! ```
#![warn(missing_docs)]

pub mod autopilot_gains;
pub mod catalog;
pub mod error;
pub mod jet_transport;
pub mod load;
pub mod point_mass;
pub mod report;
pub mod schema;

pub use catalog::{load_aircraft, load_jet_transport, parse_aircraft, Aircraft};
pub use error::DataError;
pub use load::{load_toml, parse_toml, parse_toml_unvalidated};
pub use point_mass::{PointMassAircraft, EXAMPLE_GLIDER_TOML};
pub use report::{Problem, Validate, ValidationReport};
