//! # skyward-atmos
//!
//! Atmosphere and airspeed models for Skyward: the U.S. Standard Atmosphere 1976
//! (NOAA-S/T 76-1562) from −5 km to 86 km with exact equations and an ISA + ΔT option, the
//! seed 000 fast density / speed-of-sound fits as a named model, and TAS/EAS/CAS/Mach
//! conversions (subsonic and supersonic). Everything is SI: m, kg, s, Pa, K.
//!
//! ```text
//! altitude_m ──► AtmosphereModel::at ──► AirData ──► Airspeeds::from_{tas,eas,cas,mach}
//!                 ├─ us1976 (exact, ISA+ΔT)
//!                 └─ seed000_fast (eqs 3-2, 3-4)
//! ```
//!
//! | Seed 000 / spec nav4d-707 | Here |
//! |---|---|
//! | eq 3-1 (exact density), eq 3-3 (exact sound speed) | [`us1976()`] (1976 standard, 7 layers) |
//! | eq 3-2 density fit, §6.1 | [`seed000::density_kg_m3`] |
//! | eq 3-4 speed-of-sound fit, §6.2 (routine SOUND) | [`seed000::speed_of_sound_m_s`] |
//! | eq 3-5 TAS = EAS/sqrt(σ) | [`airspeed::tas_from_eas`] |
//! | eq 3-6 exact CAS–Mach, §6.3 | [`airspeed::mach_from_cas`], [`airspeed::cas_from_mach`] |
//! | listing MIMAS (TAS limit lines, §7.2) | [`SpeedLimits`] |
//! | eq 3-7 linear CAS–Mach (M2IAS) | [`seed000::seed000_cas_from_mach_linear`] |
//! | cockpit CAS ↔ Mach choice (eq 3-6 or eq 3-7) | [`AirspeedLaw`] |
//! | FOURD S63WP linear IAS→Mach | [`seed000::seed000_nav_mach_from_ias_linear`] |
//!
//! ```
//! use skyward_atmos::{AtmosphereModel, Airspeeds};
//! use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};
//!
//! let air = AtmosphereModel::default().at(ft_to_m(10_000.0))?;
//! assert!((air.temperature_k - 268.34).abs() < 0.01);
//! let speeds = Airspeeds::from_cas(kt_to_m_s(250.0), &air)?;
//! assert!((m_s_to_kt(speeds.tas_m_s) - 288.6).abs() < 0.1);
//! # Ok::<(), skyward_atmos::AtmosError>(())
//! ```
#![warn(missing_docs)]

pub mod airspeed;
pub mod airspeed_law;
mod error;
mod model;
pub mod seed000;
pub mod speed_limits;
pub mod us1976;

pub use airspeed::Airspeeds;
pub use airspeed_law::AirspeedLaw;
pub use error::AtmosError;
pub use model::AtmosphereModel;
pub use speed_limits::SpeedLimits;
pub use us1976::us1976;

/// Thermodynamic state of the air at one point, SI.
///
/// The dynamic viscosity is derived on demand ([`AirData::dynamic_viscosity_pa_s`], Sutherland's
/// law of the temperature) rather than stored: the 6-DOF derivative reads only density and
/// speed of sound, and a stored viscosity cost a square root and a division at every RK stage.
/// It is still serialised as the field `dynamic_viscosity_pa_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirData {
    /// Geometric altitude the state was evaluated at, m.
    pub altitude_m: f64,
    /// Temperature, K (US 1976: molecular-scale temperature T_M, plus ΔT).
    pub temperature_k: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
}

impl AirData {
    /// Dynamic viscosity, Pa·s, by Sutherland's law at [`AirData::temperature_k`] (US 1976
    /// eq 51; every atmosphere model here uses it).
    #[inline]
    pub fn dynamic_viscosity_pa_s(&self) -> f64 {
        us1976::dynamic_viscosity_pa_s(self.temperature_k)
    }
}

impl serde::Serialize for AirData {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut s = serializer.serialize_struct("AirData", 6)?;
        s.serialize_field("altitude_m", &self.altitude_m)?;
        s.serialize_field("temperature_k", &self.temperature_k)?;
        s.serialize_field("pressure_pa", &self.pressure_pa)?;
        s.serialize_field("density_kg_m3", &self.density_kg_m3)?;
        s.serialize_field("speed_of_sound_m_s", &self.speed_of_sound_m_s)?;
        s.serialize_field("dynamic_viscosity_pa_s", &self.dynamic_viscosity_pa_s())?;
        s.end()
    }
}
