//! The cockpit's CAS ↔ Mach relation as a named choice ([`AirspeedLaw`]): the exact
//! compressible law, or the seed's linear fit. A run picks one at build time; the autopilot,
//! the spoiler blow-down and the reports all read airspeed through it.

use crate::AirData;

/// Which CAS ↔ Mach relation the cockpit (autopilot, spoiler blow-down, reports) uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AirspeedLaw {
    /// Exact compressible relation (eq 3-6) in the run's atmosphere.
    #[default]
    Exact,
    /// The seed's linear `V_C [kt] = (656 − 0.0091·h [ft])·M` (eq 3-7, listing KIAS).
    Seed000Linear,
}

impl AirspeedLaw {
    /// CAS, m/s, from Mach at `air` (NaN where the exact law has no solution).
    pub fn cas_from_mach_m_s(&self, mach: f64, air: &AirData) -> f64 {
        match self {
            Self::Exact => crate::airspeed::cas_from_mach(mach, air).unwrap_or(f64::NAN),
            Self::Seed000Linear => {
                crate::seed000::seed000_cas_from_mach_linear(mach, air.altitude_m)
            }
        }
    }

    /// Mach from CAS (m/s) at `air` (NaN where the exact law has no solution).
    pub fn mach_from_cas(&self, cas_m_s: f64, air: &AirData) -> f64 {
        match self {
            Self::Exact => crate::airspeed::mach_from_cas(cas_m_s, air).unwrap_or(f64::NAN),
            Self::Seed000Linear => {
                cas_m_s / crate::seed000::seed000_cas_from_mach_linear(1.0, air.altitude_m)
            }
        }
    }
}
