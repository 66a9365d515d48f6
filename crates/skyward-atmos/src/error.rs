//! The crate's single error type.

/// Everything that can go wrong in an atmosphere or airspeed computation.
///
/// Every variant carries the offending value with its unit (and the allowed range where one
/// exists). Library functions never panic and never return NaN for bad input.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AtmosError {
    /// Geometric altitude outside the model's range (or not finite).
    #[error("altitude {altitude_m} m is outside the model range {min_m}…{max_m} m")]
    AltitudeOutOfRange {
        /// Requested geometric altitude, m.
        altitude_m: f64,
        /// Lowest supported altitude, m.
        min_m: f64,
        /// Highest supported altitude, m.
        max_m: f64,
    },
    /// ISA temperature deviation that is not finite or makes the temperature non-positive.
    #[error(
        "ISA deviation {isa_dev_k} K is invalid (not finite, or temperature {temperature_k} K ≤ 0)"
    )]
    InvalidIsaDeviation {
        /// Requested deviation ΔT, K.
        isa_dev_k: f64,
        /// Resulting temperature T_std + ΔT, K.
        temperature_k: f64,
    },
    /// A speed (or Mach number) that is negative or not finite.
    #[error("{quantity} {value} {unit} is invalid (must be finite and ≥ 0)")]
    InvalidSpeed {
        /// Which speed: "TAS", "EAS", "CAS" or "Mach".
        quantity: &'static str,
        /// The offending value.
        value: f64,
        /// Its unit ("m/s" or "1" for Mach).
        unit: &'static str,
    },
    /// A pressure, density or temperature in the input air data / arguments that is not
    /// finite and positive (impact pressure may be zero).
    #[error("{quantity} {value} {unit} is invalid (must be finite and > 0)")]
    InvalidAirData {
        /// Which quantity: "static pressure", "impact pressure", "density", "temperature".
        quantity: &'static str,
        /// The offending value.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
}
