//! Airspeed conversions: TAS, EAS, CAS and Mach, subsonic and supersonic, any altitude, ISA + ΔT.
//!
//! Compressible pitot relations for γ = 1.4 (seed 000 eq 3-6 generalised; spec nav4d-707 §6.3;
//! NACA 1135 eqs 48 and 100 `[GENERAL KNOWLEDGE]`):
//!
//! * subsonic (M ≤ 1): `qc/p = (1 + 0.2·M²)^3.5 − 1` (isentropic);
//! * supersonic (M > 1): `qc/p = (1.2·M²)^3.5·(6/(7·M² − 1))^2.5 − 1` (Rayleigh pitot formula:
//!   normal shock ahead of the probe, then isentropic compression).
//!
//! CAS is the speed that produces the same impact pressure `qc` at sea-level standard
//! conditions (p0 = 101 325 Pa, a0 = sqrt(γ·R·T0) ≈ 340.294 m/s), using the same two branches
//! with Vc/a0 in place of M. EAS = TAS·sqrt(ρ/ρ0) with ρ0 = p0/(R·T0) ≈ 1.225 kg/m³.
//! Position error is ignored, so IAS ≡ CAS (seed §3.3).
//!
//! The two branches meet continuously at M = 1 (both give qc/p = 1.2^3.5 − 1). The subsonic
//! branch is evaluated with `ln_1p`/`exp_m1`, so low speeds keep full relative precision; the
//! supersonic inverse is solved by Newton's method to machine precision.

use crate::us1976::{density_sl_std_kg_m3, speed_of_sound_sl_std_m_s, PRESSURE_SL_STD_PA};
use crate::{AirData, AtmosError};

/// 1.2^3.5 = 1.728·sqrt(1.2): total-to-static pressure ratio at M = 1 (checked in a test).
const PITOT_RATIO_AT_MACH_1: f64 = 1.728 * 1.095_445_115_010_332_2;

fn check_speed(quantity: &'static str, value: f64, unit: &'static str) -> Result<f64, AtmosError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(AtmosError::InvalidSpeed {
            quantity,
            value,
            unit,
        })
    }
}

fn check_positive(
    quantity: &'static str,
    value: f64,
    unit: &'static str,
) -> Result<f64, AtmosError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AtmosError::InvalidAirData {
            quantity,
            value,
            unit,
        })
    }
}

/// `qc/p` for a Mach number already known to be finite and ≥ 0.
#[inline]
fn pitot_excess_ratio(mach: f64) -> f64 {
    let m2 = mach * mach;
    if mach <= 1.0 {
        (3.5 * (0.2 * m2).ln_1p()).exp_m1()
    } else {
        (1.2 * m2).powf(3.5) * (6.0 / (7.0 * m2 - 1.0)).powf(2.5) - 1.0
    }
}

/// Inverse of [`pitot_excess_ratio`] for a ratio already known to be finite and ≥ 0.
#[inline]
fn mach_from_pitot_excess_ratio(excess: f64) -> f64 {
    if excess <= PITOT_RATIO_AT_MACH_1 - 1.0 {
        return (5.0 * (excess.ln_1p() / 3.5).exp_m1()).sqrt();
    }
    // Newton on g(M) = ln(qc/p + 1) − [3.5·ln(1.2·M²) + 2.5·ln(6/(7·M² − 1))], which is
    // monotonic for M > 1. Start from the large-M asymptote r ≈ 1.28756·M².
    let ln_r = excess.ln_1p();
    let mut m = ((excess + 1.0) / 1.287_56).sqrt().max(1.0);
    for _ in 0..60 {
        let m2 = m * m;
        let g = 3.5 * (1.2 * m2).ln() + 2.5 * (6.0 / (7.0 * m2 - 1.0)).ln() - ln_r;
        let dg = 7.0 / m - 35.0 * m / (7.0 * m2 - 1.0);
        let step = g / dg;
        m = (m - step).max(1.0);
        if step.abs() <= 2.0 * f64::EPSILON * m {
            break;
        }
    }
    m
}

/// Impact pressure qc = p_total − p, Pa, of a pitot probe at Mach `mach` in static pressure
/// `pressure_pa`, Pa (isentropic below M 1, Rayleigh pitot formula above).
///
/// # Errors
/// [`AtmosError::InvalidSpeed`] for negative/non-finite Mach; [`AtmosError::InvalidAirData`]
/// for non-positive/non-finite pressure.
pub fn impact_pressure_pa(mach: f64, pressure_pa: f64) -> Result<f64, AtmosError> {
    let mach = check_speed("Mach", mach, "1")?;
    let p = check_positive("static pressure", pressure_pa, "Pa")?;
    Ok(p * pitot_excess_ratio(mach))
}

/// Mach number from impact pressure `qc_pa`, Pa, and static pressure `pressure_pa`, Pa; the
/// inverse of [`impact_pressure_pa`] (closed form below M 1, Newton to machine precision above).
///
/// # Errors
/// [`AtmosError::InvalidAirData`] for negative/non-finite `qc_pa` or non-positive pressure.
pub fn mach_from_impact_pressure(qc_pa: f64, pressure_pa: f64) -> Result<f64, AtmosError> {
    if !(qc_pa.is_finite() && qc_pa >= 0.0) {
        return Err(AtmosError::InvalidAirData {
            quantity: "impact pressure",
            value: qc_pa,
            unit: "Pa",
        });
    }
    let p = check_positive("static pressure", pressure_pa, "Pa")?;
    Ok(mach_from_pitot_excess_ratio(qc_pa / p))
}

/// Calibrated airspeed, m/s, at Mach `mach` in the air `air` (only its pressure matters).
///
/// # Errors
/// Invalid Mach or air pressure.
#[inline]
pub fn cas_from_mach(mach: f64, air: &AirData) -> Result<f64, AtmosError> {
    let qc = impact_pressure_pa(mach, air.pressure_pa)?;
    Ok(speed_of_sound_sl_std_m_s() * mach_from_pitot_excess_ratio(qc / PRESSURE_SL_STD_PA))
}

/// Mach number at calibrated airspeed `cas_m_s`, m/s, in the air `air` (only its pressure
/// matters).
///
/// # Errors
/// Invalid CAS or air pressure.
#[inline]
pub fn mach_from_cas(cas_m_s: f64, air: &AirData) -> Result<f64, AtmosError> {
    let cas = check_speed("CAS", cas_m_s, "m/s")?;
    let p = check_positive("static pressure", air.pressure_pa, "Pa")?;
    let qc = PRESSURE_SL_STD_PA * pitot_excess_ratio(cas / speed_of_sound_sl_std_m_s());
    Ok(mach_from_pitot_excess_ratio(qc / p))
}

/// True airspeed, m/s, from equivalent airspeed `eas_m_s`, m/s: `TAS = EAS/sqrt(ρ/ρ0)`
/// (seed 000 eq 3-5).
///
/// # Errors
/// Invalid EAS or air density.
pub fn tas_from_eas(eas_m_s: f64, air: &AirData) -> Result<f64, AtmosError> {
    let eas = check_speed("EAS", eas_m_s, "m/s")?;
    let rho = check_positive("density", air.density_kg_m3, "kg/m³")?;
    Ok(eas / (rho / density_sl_std_kg_m3()).sqrt())
}

/// Equivalent airspeed, m/s, from true airspeed `tas_m_s`, m/s: `EAS = TAS·sqrt(ρ/ρ0)`.
///
/// # Errors
/// Invalid TAS or air density.
pub fn eas_from_tas(tas_m_s: f64, air: &AirData) -> Result<f64, AtmosError> {
    let tas = check_speed("TAS", tas_m_s, "m/s")?;
    let rho = check_positive("density", air.density_kg_m3, "kg/m³")?;
    Ok(tas * (rho / density_sl_std_kg_m3()).sqrt())
}

/// Dynamic pressure q̄ = ½·ρ·V², Pa, from density `density_kg_m3`, kg/m³, and true airspeed
/// `tas_m_s`, m/s. A pure formula: no checks.
#[inline]
pub fn dynamic_pressure_pa(density_kg_m3: f64, tas_m_s: f64) -> f64 {
    0.5 * density_kg_m3 * tas_m_s * tas_m_s
}

/// All airspeeds of one flight condition, SI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Airspeeds {
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Equivalent airspeed, m/s.
    pub eas_m_s: f64,
    /// Calibrated (≡ indicated) airspeed, m/s.
    pub cas_m_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure ½ρV², Pa.
    pub qbar_pa: f64,
    /// Pitot impact pressure qc, Pa.
    pub impact_pressure_pa: f64,
}

impl Airspeeds {
    /// Validates `air` (pressure, density, speed of sound finite and positive).
    fn check_air(air: &AirData) -> Result<(), AtmosError> {
        check_positive("static pressure", air.pressure_pa, "Pa")?;
        check_positive("density", air.density_kg_m3, "kg/m³")?;
        check_positive("speed of sound", air.speed_of_sound_m_s, "m/s")?;
        Ok(())
    }

    fn from_mach_tas(mach: f64, tas_m_s: f64, air: &AirData) -> Self {
        let qc = air.pressure_pa * pitot_excess_ratio(mach);
        Self {
            tas_m_s,
            eas_m_s: tas_m_s * (air.density_kg_m3 / density_sl_std_kg_m3()).sqrt(),
            cas_m_s: speed_of_sound_sl_std_m_s()
                * mach_from_pitot_excess_ratio(qc / PRESSURE_SL_STD_PA),
            mach,
            qbar_pa: dynamic_pressure_pa(air.density_kg_m3, tas_m_s),
            impact_pressure_pa: qc,
        }
    }

    /// All airspeeds from true airspeed `tas_m_s`, m/s, in `air`.
    ///
    /// # Errors
    /// Negative/non-finite TAS or invalid air data.
    pub fn from_tas(tas_m_s: f64, air: &AirData) -> Result<Self, AtmosError> {
        let tas = check_speed("TAS", tas_m_s, "m/s")?;
        Self::check_air(air)?;
        Ok(Self::from_mach_tas(tas / air.speed_of_sound_m_s, tas, air))
    }

    /// All airspeeds from Mach `mach` in `air`.
    ///
    /// # Errors
    /// Negative/non-finite Mach or invalid air data.
    pub fn from_mach(mach: f64, air: &AirData) -> Result<Self, AtmosError> {
        let mach = check_speed("Mach", mach, "1")?;
        Self::check_air(air)?;
        Ok(Self::from_mach_tas(
            mach,
            mach * air.speed_of_sound_m_s,
            air,
        ))
    }

    /// All airspeeds from calibrated airspeed `cas_m_s`, m/s, in `air`. The returned `cas_m_s`
    /// is the input itself.
    ///
    /// # Errors
    /// Negative/non-finite CAS or invalid air data.
    pub fn from_cas(cas_m_s: f64, air: &AirData) -> Result<Self, AtmosError> {
        Self::check_air(air)?;
        let mach = mach_from_cas(cas_m_s, air)?;
        Ok(Self {
            cas_m_s,
            ..Self::from_mach_tas(mach, mach * air.speed_of_sound_m_s, air)
        })
    }

    /// All airspeeds from equivalent airspeed `eas_m_s`, m/s, in `air`. The returned `eas_m_s`
    /// is the input itself.
    ///
    /// # Errors
    /// Negative/non-finite EAS or invalid air data.
    pub fn from_eas(eas_m_s: f64, air: &AirData) -> Result<Self, AtmosError> {
        Self::check_air(air)?;
        let tas = tas_from_eas(eas_m_s, air)?;
        Ok(Self {
            eas_m_s,
            ..Self::from_mach_tas(tas / air.speed_of_sound_m_s, tas, air)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::us1976;
    use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};

    #[test]
    fn mach_1_constant() {
        assert!((PITOT_RATIO_AT_MACH_1 / 1.2_f64.powf(3.5) - 1.0).abs() <= 2.0 * f64::EPSILON);
        let below = pitot_excess_ratio(1.0);
        let above = pitot_excess_ratio(1.0 + 1e-12);
        assert!((below - above).abs() < 1e-10);
    }

    #[test]
    fn sea_level_cas_tas_eas_agree() {
        let air = us1976(0.0, 0.0).unwrap();
        for kt in [0.0, 1.0, 150.0, 661.0, 900.0] {
            let s = Airspeeds::from_tas(kt_to_m_s(kt), &air).unwrap();
            let v = kt_to_m_s(kt);
            assert!((s.cas_m_s - v).abs() <= 1e-11 * v.max(1.0), "{kt}: {s:?}");
            assert!((s.eas_m_s - v).abs() <= 1e-12 * v.max(1.0));
        }
    }

    #[test]
    fn mach_2_rayleigh_ratio() {
        // (4.8)^3.5·(6/27)^2.5 − 1 = 242.2636·0.023281 − 1 = 4.640 44 (hand computation;
        // NACA 1135 table: p02/p1 = 5.6404 at M 2).
        let r = impact_pressure_pa(2.0, 1.0).unwrap();
        assert!((r - 4.640_44).abs() < 1e-5, "{r}");
        assert!((mach_from_impact_pressure(r, 1.0).unwrap() - 2.0).abs() < 1e-15);
    }

    #[test]
    fn textbook_subsonic_ratio() {
        // M 0.5: (1.05)^3.5 − 1 = exp(3.5·0.048 790 16) − 1 = 0.186 21 (p0/p = 1.1862, NACA 1135).
        let r = impact_pressure_pa(0.5, 1.0).unwrap();
        assert!((r - 0.186_21).abs() < 1e-5, "{r}");
    }

    #[test]
    fn exact_250_kias_at_10000_ft() {
        // spec nav4d-707 §6.3 [MY COMPUTATION]: about 288.7 kt TAS.
        let air = us1976(ft_to_m(10_000.0), 0.0).unwrap();
        let s = Airspeeds::from_cas(kt_to_m_s(250.0), &air).unwrap();
        let tas_kt = m_s_to_kt(s.tas_m_s);
        assert!((tas_kt - 288.7).abs() < 0.2, "{tas_kt}");
    }

    #[test]
    fn rejects_bad_speeds() {
        let air = us1976(0.0, 0.0).unwrap();
        for v in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Airspeeds::from_tas(v, &air),
                Err(AtmosError::InvalidSpeed {
                    quantity: "TAS",
                    ..
                })
            ));
            assert!(matches!(
                Airspeeds::from_cas(v, &air),
                Err(AtmosError::InvalidSpeed {
                    quantity: "CAS",
                    ..
                })
            ));
            assert!(matches!(
                Airspeeds::from_eas(v, &air),
                Err(AtmosError::InvalidSpeed {
                    quantity: "EAS",
                    ..
                })
            ));
            assert!(matches!(
                Airspeeds::from_mach(v, &air),
                Err(AtmosError::InvalidSpeed {
                    quantity: "Mach",
                    ..
                })
            ));
            assert!(mach_from_impact_pressure(v, 1e5).is_err());
        }
        let bad = AirData {
            pressure_pa: 0.0,
            ..air
        };
        assert!(matches!(
            Airspeeds::from_tas(10.0, &bad),
            Err(AtmosError::InvalidAirData { .. })
        ));
        assert!(impact_pressure_pa(0.5, -1.0).is_err());
    }
}
