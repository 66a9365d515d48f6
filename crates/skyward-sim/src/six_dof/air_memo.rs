//! A one-entry memo of stage 2, the air data ([`AirMemo`]), and of the cockpit's exact CAS
//! (what an air-data computer outputs): scratch of a running [`crate::Simulation`], never
//! configuration and never global.
//!
//! Within one RK4 step of level flight the four stage altitudes, and the altitude the next
//! measurement reads, are usually the same `f64` (the climb rate times the step moves the
//! altitude by less than half its last bit). The US 1976 pressure (a `powf`) is then computed
//! once instead of five times. The memo returns the stored [`AirData`] only when the
//! altitude's bits and the atmosphere model are equal to those it was computed for, and the
//! atmosphere models are pure functions of the altitude, so every value it gives is the value
//! the model would compute: results are bit for bit those without it.
//!
//! The exact CAS from Mach (eq 3-6: two `log1p` and two `expm1` in a chain) depends only on
//! the Mach number and the static pressure. In a settled cruise the Mach number's bits repeat
//! from step to step (the 1-hour cruise shows 76 distinct values in 3,600 samples), so the
//! measurement keeps its last CAS with that key too.

use skyward_atmos::{AirData, AirspeedLaw, AtmosError, AtmosphereModel};

/// The last air data computed, with its key (the altitude's exact bits and the model), and
/// the last exact CAS, with its key (the Mach number's and the static pressure's exact bits).
/// Empty at first; errors are never stored.
#[derive(Debug, Clone, Copy, Default)]
pub struct AirMemo {
    entry: Option<Entry>,
    cas: Option<CasEntry>,
}

#[derive(Debug, Clone, Copy)]
struct CasEntry {
    mach_bits: u64,
    pressure_bits: u64,
    cas_m_s: f64,
}

#[derive(Debug, Clone, Copy)]
struct Entry {
    altitude_bits: u64,
    model: AtmosphereModel,
    air: AirData,
}

impl AirMemo {
    /// `model.at(altitude_m)`, from the memo when the key matches (m; as
    /// [`AtmosphereModel::at`]).
    ///
    /// # Errors
    /// As [`AtmosphereModel::at`] (the memo is then left as it was).
    #[inline(always)]
    pub fn at(&mut self, model: &AtmosphereModel, altitude_m: f64) -> Result<AirData, AtmosError> {
        let altitude_bits = altitude_m.to_bits();
        if let Some(e) = &self.entry {
            if e.altitude_bits == altitude_bits && e.model == *model {
                return Ok(e.air);
            }
        }
        let air = model.at(altitude_m)?;
        self.entry = Some(Entry {
            altitude_bits,
            model: *model,
            air,
        });
        Ok(air)
    }

    /// `AirspeedLaw::Exact.cas_from_mach_m_s(mach, air)`, m/s, from the memo when the Mach
    /// number and `air.pressure_pa` (the only field the law reads) have the stored bits.
    #[inline(always)]
    pub fn cas_exact_m_s(&mut self, mach: f64, air: &AirData) -> f64 {
        let mach_bits = mach.to_bits();
        let pressure_bits = air.pressure_pa.to_bits();
        if let Some(e) = &self.cas {
            if e.mach_bits == mach_bits && e.pressure_bits == pressure_bits {
                return e.cas_m_s;
            }
        }
        let cas_m_s = AirspeedLaw::Exact.cas_from_mach_m_s(mach, air);
        self.cas = Some(CasEntry {
            mach_bits,
            pressure_bits,
            cas_m_s,
        });
        cas_m_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gives_the_models_value_and_recomputes_when_the_key_changes() {
        let std_day = AtmosphereModel::Us1976 { isa_dev_k: 0.0 };
        let hot_day = AtmosphereModel::Us1976 { isa_dev_k: 10.0 };
        let mut memo = AirMemo::default();
        // 10 668 m geometric, standard day, by US 1976 eqs 18, 23 and 33a in the first layer:
        // H = r0·h/(r0 + h) = 10 650.127 m, T = 288.15 − 0.0065·H = 218.924 K,
        // p = 101 325·(T/288.15)^(g0·M0/(R*·L)) = 23 908.9 Pa.
        let a = memo.at(&std_day, 10_668.0).unwrap();
        assert!(
            (a.temperature_k - 218.924).abs() < 1e-3,
            "{}",
            a.temperature_k
        );
        assert!((a.pressure_pa - 23_908.9).abs() < 0.5, "{}", a.pressure_pa);
        assert_eq!(memo.at(&std_day, 10_668.0).unwrap(), a);
        // One ulp higher: recomputed, equal to the model's own value.
        let h = f64::from_bits(10_668.0_f64.to_bits() + 1);
        assert_eq!(memo.at(&std_day, h).unwrap(), std_day.at(h).unwrap());
        // Same altitude, another model: recomputed (10 K warmer).
        let hot = memo.at(&hot_day, h).unwrap();
        assert_eq!(hot, hot_day.at(h).unwrap());
        assert!((hot.temperature_k - a.temperature_k - 10.0).abs() < 1e-9);
        // An error is returned, not stored: the memo still holds the hot-day entry.
        assert!(memo.at(&std_day, -1.0e6).is_err());
        assert_eq!(memo.at(&hot_day, h).unwrap(), hot);
    }

    #[test]
    fn cas_is_the_exact_laws_and_follows_mach_and_pressure() {
        let mut memo = AirMemo::default();
        let sl = AtmosphereModel::default().at(0.0).unwrap();
        // At sea level on a standard day CAS = TAS = M·a0 (a0 = 340.294 m/s).
        let cas = memo.cas_exact_m_s(0.5, &sl);
        assert!((cas - 0.5 * 340.294).abs() < 1e-3, "{cas}");
        assert_eq!(memo.cas_exact_m_s(0.5, &sl), cas);
        // Another pressure at the same Mach: recomputed (lower CAS aloft).
        let aloft = AtmosphereModel::default().at(10_668.0).unwrap();
        let cas_aloft = memo.cas_exact_m_s(0.5, &aloft);
        assert_eq!(cas_aloft, AirspeedLaw::Exact.cas_from_mach_m_s(0.5, &aloft));
        assert!(cas_aloft < 0.6 * cas, "{cas_aloft}");
        // Another Mach in the same air: recomputed.
        let m = f64::from_bits(0.5_f64.to_bits() + 1);
        assert_eq!(
            memo.cas_exact_m_s(m, &aloft),
            AirspeedLaw::Exact.cas_from_mach_m_s(m, &aloft)
        );
    }
}
