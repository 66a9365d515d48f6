//! The documented range of every numeric flag, checked before anything is computed.
//!
//! Each [`FlagRange`] names its flag, unit and end points; [`FlagRange::check`] rejects a
//! value outside it with exit 2, quoting value and range in the unit the user typed
//! ([`skyward_data::format::num`]). End points are accepted unless a range says `min_open`
//! (written `0 < v ≤ max`). The README's command sections list the same ranges.
//!
//! Why these ends:
//! - altitudes: the atmosphere model's own range (US 1976: −5,000…86,000 m; the seed 000 fits:
//!   −1,000 m…45,000 ft), converted to the flag's unit;
//! - ISA deviation −100…+100 K: every recorded day lies well inside ±60 K of standard, and
//!   −100 K keeps the coldest standard temperature below 86 km (186.87 K) positive;
//! - Mach 0…5: both pitot formulas (isentropic below Mach 1, Rayleigh above) assume a
//!   calorically perfect gas with γ = 1.4; at Mach 5, the conventional start of hypersonic
//!   flow, the stagnation temperature is 6× the static one and that model stops being fair;
//! - CAS, EAS, TAS 0…5,000 kt: a cap that bounds the arithmetic (no overflow to `inf`/NaN);
//!   no speed at or below Mach 5 exceeds it anywhere in the altitude and ISA-deviation range,
//!   so the binding limit is Mach 5, checked on the converted speed;
//! - `perf point`: pressure altitude −1,000…100,000 ft (the span of fighter performance charts),
//!   weight that of the fighter model form, Mach up to the aircraft's own limit;
//! - the 707 flags keep the ranges of the 707 model and of the thesis' runs (see each one).

use crate::error::CliError;
use skyward_data::format::num;

/// A closed (or left-open) interval for one flag, in the flag's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlagRange {
    /// The flag, e.g. `--mach`.
    pub flag: &'static str,
    /// Lowest accepted value (excluded when `min_open`).
    pub min: f64,
    /// Highest accepted value (included).
    pub max: f64,
    /// The flag's unit as printed after a value (`kt`, `ft`, `K`; empty for Mach).
    pub unit: &'static str,
    /// `min` itself is rejected (`min < v ≤ max`).
    pub min_open: bool,
}

impl FlagRange {
    /// A closed range `min…max`.
    pub const fn closed(flag: &'static str, min: f64, max: f64, unit: &'static str) -> Self {
        FlagRange {
            flag,
            min,
            max,
            unit,
            min_open: false,
        }
    }

    /// True when `value` is inside the range (never for NaN).
    pub fn contains(&self, value: f64) -> bool {
        let above_min = if self.min_open {
            value > self.min
        } else {
            value >= self.min
        };
        above_min && value <= self.max
    }

    /// `value` when inside, else [`CliError::BadArgument`] naming the flag, value and range.
    pub fn check(&self, value: f64) -> Result<f64, CliError> {
        if self.contains(value) {
            Ok(value)
        } else {
            Err(CliError::bad_argument(
                self.flag,
                format!(
                    "expected {}, found {}",
                    self.describe(),
                    with_unit(value, self.unit)
                ),
            ))
        }
    }

    /// The range in words: `0…5000 kt`, or `0 < v ≤ 700 kt` when the lower end is open.
    pub fn describe(&self) -> String {
        if self.min_open {
            format!("{} < v ≤ {}", num(self.min), with_unit(self.max, self.unit))
        } else {
            format!("{}…{}", num(self.min), with_unit(self.max, self.unit))
        }
    }
}

/// `value unit` (`250 kt`), or just the number for a unitless quantity.
pub fn with_unit(value: f64, unit: &str) -> String {
    if unit.is_empty() {
        num(value)
    } else {
        format!("{} {unit}", num(value))
    }
}

/// `--isa-dev-k` of `atmos` and `airspeed`.
pub const ISA_DEV_K: FlagRange = FlagRange::closed("--isa-dev-k", -100.0, 100.0, "K");
/// `airspeed --mach`.
pub const MACH: FlagRange = FlagRange::closed("--mach", 0.0, 5.0, "");
/// `airspeed --cas-kt`.
pub const CAS_KT: FlagRange = FlagRange::closed("--cas-kt", 0.0, 5_000.0, "kt");
/// `airspeed --eas-kt`.
pub const EAS_KT: FlagRange = FlagRange::closed("--eas-kt", 0.0, 5_000.0, "kt");
/// `airspeed --tas-kt`.
pub const TAS_KT: FlagRange = FlagRange::closed("--tas-kt", 0.0, 5_000.0, "kt");

/// `b707 --weight-lb`: a wide bracket around the 707's weights (the model scales mass and
/// inertia; whether it can fly at a weight is the trim's answer, exit 1).
pub const B707_WEIGHT_LB: FlagRange = FlagRange::closed("--weight-lb", 1_000.0, 2_000_000.0, "lb");
/// `b707 --dt-s`: 0.1 ms … 0.2 s (the default is 0.02 s).
pub const B707_DT_S: FlagRange = FlagRange::closed("--dt-s", 1e-4, 0.2, "s");
/// `b707 … --alt-ft`: the 707 model's altitude range (its thrust and Mach tables).
pub const B707_ALT_FT: FlagRange = FlagRange::closed("--alt-ft", 0.0, 45_000.0, "ft");
/// `b707 decel --from-kt`: up to 700 kt TAS (above any 707 speed).
pub const B707_FROM_KT: FlagRange = FlagRange {
    flag: "--from-kt",
    min: 0.0,
    max: 700.0,
    unit: "kt",
    min_open: true,
};
/// `b707 decel --to-kt`: a positive TAS below `--from-kt`.
pub const B707_TO_KT: FlagRange = FlagRange {
    flag: "--to-kt",
    min: 0.0,
    max: 700.0,
    unit: "kt",
    min_open: true,
};
/// `b707 trim --mach`.
pub const TRIM_MACH: FlagRange = FlagRange::closed("--mach", 0.05, 0.98, "");
/// `b707 trim --cas-kt`.
pub const TRIM_CAS_KT: FlagRange = FlagRange::closed("--cas-kt", 30.0, 600.0, "kt");
/// `b707 trim --tas-kt`.
pub const TRIM_TAS_KT: FlagRange = FlagRange::closed("--tas-kt", 30.0, 700.0, "kt");
/// `b707 trim --gamma-deg`.
pub const TRIM_GAMMA_DEG: FlagRange = FlagRange::closed("--gamma-deg", -15.0, 15.0, "deg");
/// `b707 trim --bank-deg`.
pub const TRIM_BANK_DEG: FlagRange = FlagRange::closed("--bank-deg", -60.0, 60.0, "deg");
/// `nav batch --runs`.
/// `combat matrix --weight-lb` (the engagement file's `weight_lb` range).
pub const COMBAT_WEIGHT_LB: FlagRange = FlagRange::closed("--weight-lb", 5_000.0, 200_000.0, "lb");
/// `nav batch --runs` and `combat batch --runs`.
pub const NAV_RUNS: FlagRange = FlagRange::closed("--runs", 1.0, 1_000_000.0, "");

/// `perf point --alt-ft`: pressure altitude, −1,000…100,000 ft (the span of fighter performance
/// charts, well inside the US 1976 range).
pub const PERF_ALT_FT: FlagRange = FlagRange::closed("--alt-ft", -1_000.0, 100_000.0, "ft");
/// `perf point --load-factor`: 0 < n ≤ 20 g (a load factor ≤ 0 has no level turn).
pub const PERF_LOAD_FACTOR: FlagRange = FlagRange {
    min_open: true,
    ..FlagRange::closed("--load-factor", 0.0, 20.0, "g")
};
/// `perf point --weight-lb`: the fighter form's weight range.
pub const PERF_WEIGHT_LB: FlagRange = FlagRange::closed("--weight-lb", 1_000.0, 500_000.0, "lb");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn end_points_are_accepted_and_messages_use_the_flag_unit() {
        assert_eq!(MACH.check(0.0).unwrap(), 0.0);
        assert_eq!(MACH.check(5.0).unwrap(), 5.0);
        let e = CAS_KT.check(-100.0).unwrap_err().to_string();
        assert_eq!(
            e,
            "invalid value for --cas-kt: expected 0…5000 kt, found -100 kt"
        );
        let e = MACH.check(-1.0).unwrap_err().to_string();
        assert_eq!(e, "invalid value for --mach: expected 0…5, found -1");
        let e = B707_WEIGHT_LB.check(1e300).unwrap_err().to_string();
        assert!(e.ends_with("found 1e300 lb"), "{e}");
        assert!(!MACH.contains(f64::NAN));
    }

    #[test]
    fn an_open_lower_end_is_rejected_and_described() {
        assert!(!B707_TO_KT.contains(0.0));
        assert!(B707_TO_KT.contains(1e-9));
        assert!(B707_TO_KT.contains(700.0));
        assert_eq!(B707_TO_KT.describe(), "0 < v ≤ 700 kt");
    }
}
