//! Errors of the performance computations.

use skyward_atmos::AtmosError;
use skyward_core::SolveError;

use crate::case::Constraint;

/// A performance computation that cannot be done, with the values that made it so.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PerfError {
    /// The point lies outside a limit of the aircraft (Mach or dynamic pressure).
    #[error("{limit} limit: {value} exceeds the aircraft's {max} ({unit})")]
    OutsideEnvelope {
        /// Which limit.
        limit: Constraint,
        /// The point's value.
        value: f64,
        /// The limit's value.
        max: f64,
        /// Unit of both.
        unit: &'static str,
    },
    /// A Mach number that is not positive and finite.
    #[error("mach is {mach}: expected a finite value > 0")]
    InvalidMach {
        /// The value given.
        mach: f64,
    },
    /// A load factor that is not positive and finite.
    #[error("load factor is {load_factor}: expected a finite value > 0")]
    InvalidLoadFactor {
        /// The value given.
        load_factor: f64,
    },
    /// A grid axis that is not a finite, increasing range of at least two values.
    #[error("{axis} axis {min}…{max} with {count} values: expected finite min < max and at least 2 values")]
    InvalidAxis {
        /// The axis, unit-suffixed (`mach`, `pressure_altitude_m`).
        axis: &'static str,
        /// First value.
        min: f64,
        /// Last value.
        max: f64,
        /// Number of values.
        count: usize,
    },
    /// A point of a grid failed; the point and the cause.
    #[error("at Mach {mach}, pressure altitude {pressure_altitude_m} m, n {load_factor}, case {case}: {source}")]
    AtPoint {
        /// Mach number.
        mach: f64,
        /// Pressure altitude, m.
        pressure_altitude_m: f64,
        /// Load factor.
        load_factor: f64,
        /// Case number (1–3).
        case: u8,
        /// What failed.
        source: Box<PerfError>,
    },
    /// The canard cannot trim the point (eq 26).
    #[error(transparent)]
    Trim(#[from] skyward_aircraft::TrimError),
    /// The atmosphere rejected the altitude.
    #[error(transparent)]
    Atmos(#[from] AtmosError),
    /// A solver failed (bounds, bracket, convergence).
    #[error(transparent)]
    Solve(#[from] SolveError),
}
