//! Seed 000 fast atmosphere approximations (Corley 1974, Chapter III; spec nav4d-707 §6.1–§6.3).
//!
//! Only **density** (eq 3-2) and **speed of sound** (eq 3-4) are the seed's. The seed defines no
//! temperature or pressure, so [`seed000_fast`] fills `temperature_k` and `pressure_pa` (and so
//! the viscosity) from the standard-day US 1976 model ([`crate::us1976()`]); the result
//! is therefore *not* thermodynamically consistent (`p ≠ ρ·R·T` by up to the density error).
//!
//! Imperial constants keep the seed's value and unit in a comment and are converted to SI once,
//! with the exact factors of [`skyward_core::units`].
//!
//! Measured error vs US 1976 (standard day), checked by the unit tests below:
//!
//! | quantity | band | max \|error\| |
//! |---|---|---|
//! | density (eq 3-2) | 0 … 40 000 ft | 2.26 % (+2.26 % at 40 kft, −1.68 % at 35 kft) |
//! | density (eq 3-2) | −1 000 m … 45 000 ft | 8.8 % (at 45 kft) |
//! | speed of sound (eq 3-4, listing constants) | −1 000 m … 45 000 ft | 0.27 % |
//!
//! The density error is relative to the US 1976 density itself (ρ0 differs too: 1.2256 vs
//! 1.2250 kg/m³).

use skyward_core::units::{kt_to_m_s, m_s_to_kt, m_to_ft, KG_M3_PER_SLUG_FT3, M_PER_FT};

use crate::{AirData, AtmosError};

/// Seed 000 sea-level density ρ0, kg/m³ (seed §3.1: 0.002378 slug/ft³; listing 0.0023766).
pub const DENSITY_SL_SEED000_KG_M3: f64 = 0.002_378 * KG_M3_PER_SLUG_FT3;
/// Altitude scale of eq 3-2, m (seed: 65 536 ft = 2^16 ft, chosen for binary scaling).
pub const DENSITY_FIT_SCALE_M: f64 = 65_536.0 * M_PER_FT;
/// Seed 000 sea-level speed of sound a0, m/s (seed §3.2: 1116.4 ft/s).
pub const SPEED_OF_SOUND_SL_SEED000_M_S: f64 = 1_116.4 * M_PER_FT;
/// Tropopause altitude of eq 3-3/3-4, m (seed: 36 089 ft).
pub const TROPOPAUSE_SEED000_M: f64 = 36_089.0 * M_PER_FT;
/// Lowest altitude of the seed model, m (the linear sound-speed fit is 0.5 % off at −5 km, so
/// the range stops at −1 000 m, where it is 0.23 %).
pub const ALTITUDE_MIN_M: f64 = -1_000.0;
/// Highest altitude of the seed model, m (45 000 ft: the density fit turns back up above
/// ~60 kft and is already +9 % off at 45 kft; spec nav4d-707 errata limit the model to 45 kft).
pub const ALTITUDE_MAX_M: f64 = 45_000.0 * M_PER_FT;

/// Constants of the linear speed-of-sound fit, eq 3-4: `a/a0 = 1 − k·h` below the tropopause,
/// constant above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundSpeedFit {
    /// Slope k, 1/m.
    pub slope_per_m: f64,
    /// Constant speed of sound above the tropopause, m/s.
    pub stratosphere_m_s: f64,
}

impl SoundSpeedFit {
    /// The thesis text (eq 3-4): k = 3.683e-6 /ft, a = 0.867·a0 above 36 089 ft (continuous).
    pub const TEXT: Self = Self {
        slope_per_m: 3.683e-6 / M_PER_FT,
        stratosphere_m_s: 0.867 * SPEED_OF_SOUND_SL_SEED000_M_S,
    };
    /// The ACSM2/FOURD listing (routine SOUND): k = 3.6826e-6 /ft, a = 967.5 ft/s above the
    /// tropopause (a 0.055 % step down at 36 089 ft). Used by [`seed000_fast`], as the program
    /// that produced the seed's results ran with it (spec nav4d-707 errata, §6.2).
    pub const LISTING: Self = Self {
        slope_per_m: 3.6826e-6 / M_PER_FT,
        stratosphere_m_s: 967.5 * M_PER_FT,
    };
}

/// Density, kg/m³, from the seed's polynomial fit (seed 000 eq 3-2, spec nav4d-707 §6.1):
/// `ρ/ρ0 = 1 − 1.835·x + x²`, `x = h/65 536 ft`, ρ0 = 0.002378 slug/ft³. `altitude_m` in m.
///
/// No range check (the polynomial is positive everywhere, but meaningful only below ~45 kft).
#[inline]
pub fn density_kg_m3(altitude_m: f64) -> f64 {
    // h / scale as h · (1/scale) (the reciprocal is a constant): equal within rounding.
    let x = altitude_m * (1.0 / DENSITY_FIT_SCALE_M);
    DENSITY_SL_SEED000_KG_M3 * (1.0 - 1.835 * x + x * x)
}

/// Speed of sound, m/s, from the seed's linear fit (seed 000 eq 3-4, spec nav4d-707 §6.2) with
/// the chosen constants `fit`. `altitude_m` in m. No range check.
#[doc(alias = "SOUND")]
#[inline]
pub fn speed_of_sound_m_s(altitude_m: f64, fit: SoundSpeedFit) -> f64 {
    if altitude_m < TROPOPAUSE_SEED000_M {
        SPEED_OF_SOUND_SL_SEED000_M_S * (1.0 - fit.slope_per_m * altitude_m)
    } else {
        fit.stratosphere_m_s
    }
}

/// Air data of the seed 000 fast model at geometric altitude `altitude_m`, m.
///
/// Density from eq 3-2 and speed of sound from eq 3-4 ([`SoundSpeedFit::LISTING`]); temperature,
/// pressure and viscosity from standard-day US 1976 (the seed defines none). Range
/// −1 000 m … 45 000 ft (13 716 m). Errors: see the module table.
///
/// # Errors
/// [`AtmosError::AltitudeOutOfRange`] outside the range or for non-finite altitude.
#[inline(always)]
pub fn seed000_fast(altitude_m: f64) -> Result<AirData, AtmosError> {
    if !(ALTITUDE_MIN_M..=ALTITUDE_MAX_M).contains(&altitude_m) {
        return Err(AtmosError::AltitudeOutOfRange {
            altitude_m,
            min_m: ALTITUDE_MIN_M,
            max_m: ALTITUDE_MAX_M,
        });
    }
    // Same values as `us1976(altitude_m, 0.0)` for T, p and μ (T_std + 0 K = T_std), without
    // its second range check and ISA-deviation check. Everything here is inlined, so a caller
    // that reads only density and speed of sound (the 6-DOF derivative) lets the optimiser
    // drop the pressure's `powf` and the viscosity's square root.
    // The range tops out at 13 716 m (geopotential 13 686 m), inside the two lowest layers.
    let (temperature_k, pressure_pa) =
        crate::us1976::standard_temperature_pressure_below_20km(altitude_m);
    Ok(AirData {
        altitude_m,
        temperature_k,
        pressure_pa,
        density_kg_m3: density_kg_m3(altitude_m),
        speed_of_sound_m_s: speed_of_sound_m_s(altitude_m, SoundSpeedFit::LISTING),
    })
}

/// Calibrated airspeed, m/s, from Mach by the seed's linearised relation used in the aircraft
/// simulation (seed 000 eq 3-7, spec nav4d-707 §6.3): `V_C [kt] = (656 − 0.0091·h [ft])·M`.
/// `altitude_m` in m. No checks (pure formula).
///
/// Accuracy vs the exact relation (spec `[MY COMPUTATION]`, confirmed in the tests): −0.8 % at
/// sea level, −0.2 … +5.6 % at 10–30 kft (largest at low Mach), down to −4.7 % at 40 kft, M 0.88.
#[doc(alias = "M2IAS")]
#[inline]
pub fn seed000_cas_from_mach_linear(mach: f64, altitude_m: f64) -> f64 {
    kt_to_m_s((656.0 - 0.0091 * m_to_ft(altitude_m)) * mach)
}

/// Mach from indicated (≡ calibrated) airspeed `ias_m_s`, m/s, by the navigation program's
/// linearisation (listing FOURD routine S63WP, spec nav4d-707 §6.3):
/// `M = IAS [kt]/(654 − 0.0086·h [ft])`. `altitude_m` in m. No checks (pure formula).
///
/// Accuracy: 250 KIAS at 10 000 ft gives M 0.4401 (TAS 280.4 kt with eq 3-4) against the exact
/// standard-atmosphere 288.6 kt, i.e. about −2.9 % there.
#[doc(alias = "S63WP")]
#[inline]
pub fn seed000_nav_mach_from_ias_linear(ias_m_s: f64, altitude_m: f64) -> f64 {
    m_s_to_kt(ias_m_s) / (654.0 - 0.0086 * m_to_ft(altitude_m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::us1976;
    use skyward_core::units::ft_to_m;

    /// Max relative error of the seed model vs US 1976 over [lo, hi] ft, (density, sound).
    fn max_errors(lo_ft: f64, hi_ft: f64) -> (f64, f64) {
        let (mut ed, mut ea) = (0.0_f64, 0.0_f64);
        let n = 2_000;
        for i in 0..=n {
            let z = ft_to_m(lo_ft + (hi_ft - lo_ft) * i as f64 / n as f64);
            let s = seed000_fast(z).unwrap();
            let r = us1976(z, 0.0).unwrap();
            ed = ed.max((s.density_kg_m3 / r.density_kg_m3 - 1.0).abs());
            ea = ea.max((s.speed_of_sound_m_s / r.speed_of_sound_m_s - 1.0).abs());
        }
        (ed, ea)
    }

    #[test]
    fn measured_errors_vs_us1976() {
        let (d40, a40) = max_errors(0.0, 40_000.0);
        let (dall, aall) = max_errors(m_to_ft(ALTITUDE_MIN_M), 45_000.0);
        println!(
            "0–40 kft: density {:.4} %, sound {:.4} %",
            d40 * 100.0,
            a40 * 100.0
        );
        println!(
            "full range: density {:.4} %, sound {:.4} %",
            dall * 100.0,
            aall * 100.0
        );
        assert!(d40 < 0.023, "density error below 40 kft {d40}");
        assert!(dall < 0.089, "density error full range {dall}");
        assert!(aall < 0.0027, "speed of sound error {aall}");
        assert!(a40 < 0.003);
    }

    #[test]
    fn spec_quoted_density_errors() {
        // spec nav4d-707 §6.1 [MY COMPUTATION]: +0.5 % at 5–15 kft, −1.2 % at 30 kft, −1.5 % at
        // 35 kft, +2.6 % at 40 kft. We reproduce the shape to ±0.4 percentage points (ours:
        // +0.68, −1.34, −1.68, +2.26 %); the spec's reference atmosphere is not stated.
        for (h_ft, err) in [
            (10_000.0, 0.005),
            (30_000.0, -0.012),
            (35_000.0, -0.015),
            (40_000.0, 0.026),
        ] {
            let z = ft_to_m(h_ft);
            let e = density_kg_m3(z) / us1976(z, 0.0).unwrap().density_kg_m3 - 1.0;
            println!(
                "{h_ft} ft: ours {:+.3} %, spec {:+.1} %",
                e * 100.0,
                err * 100.0
            );
            assert!((e - err).abs() < 0.004, "{h_ft}: {e}");
        }
    }

    #[test]
    fn sound_fits_at_the_tropopause() {
        let below = TROPOPAUSE_SEED000_M - 1e-9;
        let text = speed_of_sound_m_s(below, SoundSpeedFit::TEXT);
        assert!((text / SoundSpeedFit::TEXT.stratosphere_m_s - 1.0).abs() < 1.5e-4);
        let listing = speed_of_sound_m_s(below, SoundSpeedFit::LISTING);
        assert!((listing / SoundSpeedFit::LISTING.stratosphere_m_s - 1.0).abs() < 6e-4);
        assert_eq!(
            speed_of_sound_m_s(0.0, SoundSpeedFit::LISTING),
            ft_to_m(1_116.4)
        );
    }

    #[test]
    fn nav_variant_worked_example() {
        // spec nav4d-707 §6.3: 250 KIAS at 10 000 ft → TAS 473.3 ft/s = 280.4 kt.
        let z = ft_to_m(10_000.0);
        let m = seed000_nav_mach_from_ias_linear(kt_to_m_s(250.0), z);
        let tas_ft_s = m * speed_of_sound_m_s(z, SoundSpeedFit::LISTING) / M_PER_FT;
        assert!((tas_ft_s - 473.3).abs() < 0.05, "{tas_ft_s}");
        assert!((m_s_to_kt(tas_ft_s * M_PER_FT) - 280.4).abs() < 0.05);
    }

    #[test]
    fn linear_cas_at_sea_level() {
        // eq 3-7 at h = 0: 656 kt per Mach.
        assert!((m_s_to_kt(seed000_cas_from_mach_linear(0.5, 0.0)) - 328.0).abs() < 1e-9);
    }

    #[test]
    fn temperature_pressure_viscosity_are_us1976_bit_for_bit() {
        for i in 0..=1_000 {
            let z = ALTITUDE_MIN_M + (ALTITUDE_MAX_M - ALTITUDE_MIN_M) * i as f64 / 1_000.0;
            let s = seed000_fast(z).unwrap();
            let r = us1976(z, 0.0).unwrap();
            assert_eq!(s.altitude_m, r.altitude_m);
            assert_eq!(s.temperature_k, r.temperature_k, "{z}");
            assert_eq!(s.pressure_pa, r.pressure_pa, "{z}");
            assert_eq!(
                s.dynamic_viscosity_pa_s(),
                r.dynamic_viscosity_pa_s(),
                "{z}"
            );
        }
    }

    #[test]
    fn range() {
        assert!(seed000_fast(ALTITUDE_MAX_M + 1.0).is_err());
        assert!(seed000_fast(f64::NAN).is_err());
        assert!(seed000_fast(ALTITUDE_MIN_M).is_ok());
    }
}
