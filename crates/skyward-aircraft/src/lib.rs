//! # skyward-aircraft
//!
//! Aircraft data model forms (`point_mass`, `jet_transport_seed000`, `fighter_tvc_simple`, …) and the TOML schema
//! building blocks they share ([`schema`]), loaded and validated through `skyward-data`
//! (errors that name file, line, column and field; the all-at-once validation report; both
//! re-exported here for convenience). Files use unit-suffixed field names (`wing_area_ft2`,
//! `weight_lb`); `to_si()` converts once, at this boundary.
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

pub mod aml_fighter;
pub mod autopilot_gains;
pub mod catalog;
pub mod fighter_tvc;
pub mod jet_transport;
pub mod performance;
pub mod point_mass;
pub mod schema;

pub use catalog::{
    bundled_point_performance_names, load_aircraft, load_aml_fighter, load_jet_transport,
    load_point_performance, parse_aircraft, parse_aml_fighter, parse_jet_transport,
    parse_point_performance, Aircraft,
};
pub use performance::{
    CanardTrim, DataRange, PerfAircraft, PerformanceLimits, PointPerformance, PowerSetting, Thrust,
    TrimError,
};
pub use point_mass::{PointMassAircraft, EXAMPLE_GLIDER_TOML};
pub use skyward_data::{load_toml, parse_toml, parse_toml_unvalidated, DataError};
pub use skyward_data::{Problem, Validate, ValidationReport};
