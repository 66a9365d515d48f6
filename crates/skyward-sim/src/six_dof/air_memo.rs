//! A one-entry memo of stage 2, the air data ([`AirMemo`]): scratch of a running
//! [`crate::Simulation`], never configuration and never global.
//!
//! Within one RK4 step of level flight the four stage altitudes, and the altitude the next
//! measurement reads, are usually the same `f64` (the climb rate times the step moves the
//! altitude by less than half its last bit). The US 1976 pressure (a `powf`) is then computed
//! once instead of five times. The memo returns the stored [`AirData`] only when the
//! altitude's bits and the atmosphere model are equal to those it was computed for, and the
//! atmosphere models are pure functions of the altitude, so every value it gives is the value
//! the model would compute: results are bit for bit those without it.

use skyward_atmos::{AirData, AtmosError, AtmosphereModel};

/// The last air data computed, with its key (the altitude's exact bits and the model).
/// Empty at first; errors are never stored.
#[derive(Debug, Clone, Copy, Default)]
pub struct AirMemo {
    entry: Option<Entry>,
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
}
