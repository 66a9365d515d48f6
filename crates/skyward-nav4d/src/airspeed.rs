//! The seed's own airspeed linearisations used by the navigation program.
//!
//! Seed 000 eq 3-4 (speed of sound), eq 3-7 (cockpit KIAS) and the FOURD waypoint variant
//! (spec nav4d-707 §6.2–6.3, §11 item 10: "each where the listing uses it"). They are kept here
//! rather than taken from `skyward-atmos` so the controller reproduces the listing exactly and
//! stays independent of the simulation's atmosphere choice. Inputs and outputs are SI.

use skyward_core::units::{M_PER_FT, M_S_PER_KT};

/// Sea-level speed of sound, m/s (seed §3.2: 1116.4 ft/s).
pub const A0_SEED000_M_S: f64 = 1116.4 * M_PER_FT;
/// Lapse coefficient of eq 3-4, per metre (listing: 3.6826e-6 per ft).
pub const A_LAPSE_SEED000_PER_M: f64 = 3.6826e-6 / M_PER_FT;
/// Tropopause altitude of eq 3-4, m (36,089 ft).
pub const TROPOPAUSE_SEED000_M: f64 = 36_089.0 * M_PER_FT;
/// Speed of sound above the tropopause, m/s (listing word: 967.5 ft/s, spec errata §6.2).
pub const A_STRATO_SEED000_M_S: f64 = 967.5 * M_PER_FT;

/// Speed of sound from the seed's linear fit, m/s.
///
/// Seed 000 eq 3-4 (routine SOUND, shared by the aircraft and navigation programs); spec §6.2:
/// `a = a0·(1 − 3.6826e-6·h[ft])` below 36,089 ft, 967.5 ft/s above.
#[doc(alias = "SOUND")]
pub fn speed_of_sound_seed_m_s(altitude_m: f64) -> f64 {
    if altitude_m < TROPOPAUSE_SEED000_M {
        A0_SEED000_M_S * (1.0 - A_LAPSE_SEED000_PER_M * altitude_m)
    } else {
        A_STRATO_SEED000_M_S
    }
}

/// Waypoint IAS → TAS with the FOURD linearisation, m/s.
///
/// Listing FOURD routine S63WP, spec §6.3 "navigation-program variant":
/// `M = IAS[kt] / (654 − 0.0086·h[ft])`, then `TAS = M·a(h)` with eq 3-4.
/// 250 KIAS at 10,000 ft gives 473.3 ft/s (280.4 kt).
#[doc(alias = "S63WP")]
pub fn waypoint_cas_to_tas_m_s(cas_m_s: f64, altitude_m: f64) -> f64 {
    let h_ft = altitude_m / M_PER_FT;
    let mach = (cas_m_s / M_S_PER_KT) / (654.0 - 0.0086 * h_ft);
    mach * speed_of_sound_seed_m_s(altitude_m)
}

/// Cockpit CAS (≡ IAS) for a TAS, m/s, with the aircraft-program linearisation.
///
/// Seed eq 3-7, spec §6.3 and §8.6 (bug display, listing FDESR):
/// `KIAS = M·(656 − 0.0091·h[ft])`, `M = TAS/a(h)` with eq 3-4.
#[doc(alias = "FDESR")]
pub fn cockpit_cas_from_tas_m_s(tas_m_s: f64, altitude_m: f64) -> f64 {
    let h_ft = altitude_m / M_PER_FT;
    let mach = tas_m_s / speed_of_sound_seed_m_s(altitude_m);
    mach * (656.0 - 0.0091 * h_ft) * M_S_PER_KT
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_PER_FT;

    #[test]
    fn fourd_250_kias_at_10000_ft_is_473_3_ft_s() {
        let tas_ft_s = waypoint_cas_to_tas_m_s(250.0 * M_S_PER_KT, 10_000.0 * M_PER_FT) / M_PER_FT;
        assert!((tas_ft_s - 473.3).abs() < 0.1, "{tas_ft_s}");
    }

    #[test]
    fn speed_of_sound_is_seed_values() {
        assert!((speed_of_sound_seed_m_s(0.0) / M_PER_FT - 1116.4).abs() < 1e-9);
        assert!((speed_of_sound_seed_m_s(40_000.0 * M_PER_FT) / M_PER_FT - 967.5).abs() < 1e-9);
        let a10k = speed_of_sound_seed_m_s(10_000.0 * M_PER_FT) / M_PER_FT;
        assert!((a10k - 1116.4 * (1.0 - 0.036826)).abs() < 1e-9);
    }
}
