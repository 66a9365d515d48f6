//! The crate's single error type (spec aml-combat §8.6 proposal: an `AmlError` enum with the
//! legacy causes plus the modern ones). Each variant carries the offending value and unit.

use skyward_aircraft::aml_fighter::AmlTableError;
use skyward_atmos::AtmosError;

/// Everything that can stop an AML computation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AmlError {
    /// A table lookup left the aircraft data's envelope (names the table and the value;
    /// legacy error exit 4 for a negative Mach number or altitude).
    #[error(transparent)]
    Table(#[from] AmlTableError),

    /// The atmosphere model refused the altitude.
    #[error(transparent)]
    Atmosphere(#[from] AtmosError),

    /// A state or intermediate quantity became NaN or infinite.
    #[error("{quantity} is not finite ({value}) at t = {time_s} s")]
    NonFinite {
        /// What was computed, e.g. "inertial acceleration".
        quantity: &'static str,
        /// The value found.
        value: f64,
        /// Simulated time, s.
        time_s: f64,
    },

    /// The speed is too low for the point-mass equations (no dynamic pressure, no heading).
    #[error("speed {speed_m_s} m/s at t = {time_s} s is below the minimum {min_m_s} m/s")]
    SpeedTooLow {
        /// Inertial speed, m/s.
        speed_m_s: f64,
        /// Smallest speed the equations accept, m/s.
        min_m_s: f64,
        /// Simulated time, s.
        time_s: f64,
    },

    /// The aircraft went below the ground (altitude < 0).
    #[error("ground impact at t = {time_s} s (altitude {altitude_m} m)")]
    GroundImpact {
        /// Altitude reached, m (negative).
        altitude_m: f64,
        /// Simulated time, s.
        time_s: f64,
    },

    /// A maneuver command field outside its range.
    #[error("maneuver command: {field} = {value} is invalid (expected {expected})")]
    InvalidCommand {
        /// Field name, e.g. "load_factor_ratio".
        field: &'static str,
        /// The value given.
        value: f64,
        /// What is accepted.
        expected: &'static str,
    },

    /// An integration step outside the supported range.
    #[error("integration step {dt_s} s is outside {min_s}…{max_s} s")]
    InvalidStep {
        /// The step given, s.
        dt_s: f64,
        /// Smallest accepted step, s.
        min_s: f64,
        /// Largest accepted step, s.
        max_s: f64,
    },

    /// A physical-sanity check failed (issue 11 item 6): a bug, never expected from data.
    #[error("sanity check failed at t = {time_s} s: {check} ({value} > {limit})")]
    Sanity {
        /// Which check, e.g. "C_L ≤ C_Lmax".
        check: &'static str,
        /// The value found.
        value: f64,
        /// The limit.
        limit: f64,
        /// Simulated time, s.
        time_s: f64,
    },
}
