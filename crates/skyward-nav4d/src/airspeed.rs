//! The seed's own airspeed linearisations as the navigation program uses them.
//!
//! Seed 000 eq 3-4 (speed of sound), eq 3-7 (cockpit KIAS) and the FOURD waypoint variant
//! (spec nav4d-707 §6.2–6.3, §11 item 10: "each where the listing uses it"). The formulas and
//! constants are those of [`skyward_atmos::seed000`] (pure functions of altitude, so they are
//! independent of the simulation's atmosphere choice); this module only composes them the way
//! the listing's routines do. Inputs and outputs are SI.

use skyward_atmos::seed000::{
    seed000_cas_from_mach_linear, seed000_nav_mach_from_ias_linear, speed_of_sound_m_s,
    SoundSpeedFit,
};

/// Speed of sound from the seed's linear fit with the listing constants, m/s.
///
/// Seed 000 eq 3-4 (routine SOUND, shared by the aircraft and navigation programs); spec §6.2:
/// `a = a0·(1 − 3.6826e-6·h[ft])` below 36,089 ft, 967.5 ft/s above.
#[doc(alias = "SOUND")]
#[inline]
pub fn speed_of_sound_seed_m_s(altitude_m: f64) -> f64 {
    speed_of_sound_m_s(altitude_m, SoundSpeedFit::LISTING)
}

/// Waypoint IAS → TAS with the FOURD linearisation, m/s.
///
/// Listing FOURD routine S63WP, spec §6.3 "navigation-program variant":
/// `M = IAS[kt] / (654 − 0.0086·h[ft])`, then `TAS = M·a(h)` with eq 3-4.
/// 250 KIAS at 10,000 ft gives 473.3 ft/s (280.4 kt).
#[doc(alias = "S63WP")]
pub fn waypoint_cas_to_tas_m_s(cas_m_s: f64, altitude_m: f64) -> f64 {
    seed000_nav_mach_from_ias_linear(cas_m_s, altitude_m) * speed_of_sound_seed_m_s(altitude_m)
}

/// Cockpit CAS (≡ IAS) for a TAS, m/s, with the aircraft-program linearisation.
///
/// Seed eq 3-7, spec §6.3 and §8.6 (bug display, listing FDESR):
/// `KIAS = M·(656 − 0.0091·h[ft])`, `M = TAS/a(h)` with eq 3-4.
#[doc(alias = "FDESR")]
pub fn cockpit_cas_from_tas_m_s(tas_m_s: f64, altitude_m: f64) -> f64 {
    seed000_cas_from_mach_linear(tas_m_s / speed_of_sound_seed_m_s(altitude_m), altitude_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::{M_PER_FT, M_S_PER_KT};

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

    #[test]
    fn cockpit_kias_is_eq_3_7_of_the_mach() {
        // M 0.78 at 35,000 ft: KIAS = 0.78·(656 − 0.0091·35,000) = 263.25 kt.
        let h = 35_000.0 * M_PER_FT;
        let tas = 0.78 * speed_of_sound_seed_m_s(h);
        let kias = cockpit_cas_from_tas_m_s(tas, h) / M_S_PER_KT;
        assert!((kias - 263.25).abs() < 1e-9, "{kias}");
    }
}
