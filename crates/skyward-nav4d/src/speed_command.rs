//! Commanded airspeed (routine CMSPC — code not in the listing).
//!
//! Seed 000 §4.2.4, eq 4-8 as reconstructed in spec nav4d-707 §8.6 (§11 items 3 and 16):
//! `V_C = (T1ⁿ·V'min + T2ⁿ·V'max)/(T1ⁿ + T2ⁿ)` with `T1 = ATA − EPTA`, `T2 = LPTA − ATA`, n = 2.
//! Outside [EPTA, LPTA] the command saturates at V'max (late) or V'min (early). The TAS command
//! is shown as Mach above 25,000 ft and as KIAS below (listing FDESR). SI: m/s, s.

use crate::airspeed::{cockpit_cas_from_tas_m_s, speed_of_sound_seed_m_s};
use serde::{Deserialize, Serialize};

/// The airspeed-bug quantity shown in the cockpit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CockpitSpeed {
    /// Mach bug (above the switch altitude).
    Mach(f64),
    /// CAS (≡ IAS) bug, m/s (below the switch altitude).
    CasMS(f64),
}

/// Result of eq 4-8.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedCommand {
    /// Commanded TAS, m/s.
    pub tas_m_s: f64,
    /// EPTA ≤ ATA ≤ LPTA.
    pub feasible: bool,
    /// Predicted arrival error if the extreme is flown, s (+ late, − early; 0 when feasible).
    pub predicted_miss_s: f64,
}

/// Eq 4-8 with the §8.6 edge cases.
///
/// `t1_s = ATA − EPTA`, `t2_s = LPTA − ATA`; `final_flag` forces V_f (`fix_tas_m_s`).
#[doc(alias = "CMSPC")]
pub fn commanded_tas(
    t1_s: f64,
    t2_s: f64,
    vmin_prime_m_s: f64,
    vmax_prime_m_s: f64,
    fix_tas_m_s: f64,
    final_flag: bool,
    exponent: f64,
) -> SpeedCommand {
    let feasible = t1_s >= 0.0 && t2_s >= 0.0;
    let predicted_miss_s = if t1_s < 0.0 {
        -t1_s // ATA before EPTA: late by EPTA − ATA
    } else if t2_s < 0.0 {
        t2_s // ATA after LPTA: early by ATA − LPTA
    } else {
        0.0
    };
    let lo = vmin_prime_m_s.min(vmax_prime_m_s);
    let hi = vmin_prime_m_s.max(vmax_prime_m_s);
    let tas_m_s = if final_flag {
        fix_tas_m_s
    } else if t1_s <= 0.0 && t2_s <= 0.0 {
        if t1_s == 0.0 && t2_s == 0.0 {
            fix_tas_m_s
        } else if t1_s < t2_s {
            vmax_prime_m_s // the more violated side decides
        } else {
            vmin_prime_m_s
        }
    } else if t1_s <= 0.0 {
        vmax_prime_m_s
    } else if t2_s <= 0.0 {
        vmin_prime_m_s
    } else {
        let (w1, w2) = (t1_s.powf(exponent), t2_s.powf(exponent));
        ((w1 * vmin_prime_m_s + w2 * vmax_prime_m_s) / (w1 + w2)).clamp(lo, hi)
    };
    SpeedCommand {
        tas_m_s,
        feasible,
        predicted_miss_s,
    }
}

/// One navigation cycle of the ramped final change (`final_change = "ramp"`, issue 14), m/s.
///
/// The bug moves from its last value `previous_tas_m_s` toward V_f (`fix_tas_m_s`) by
/// `a·dt_s`, where `a` is the planned rate of the change (DECEL `decel_m_s2` when slowing,
/// ACCEL `accel_m_s2` when speeding up; spec §8.5) or, when larger, the constant rate that
/// still reaches V_f at the fix in the distance to go, `|V² − V_f²| / (2·D)` (TAS kinematics
/// in still air); it never overshoots V_f. At or past the fix (D ≤ 0) the bug is V_f.
pub fn final_change_ramp_tas(
    previous_tas_m_s: f64,
    fix_tas_m_s: f64,
    accel_m_s2: f64,
    decel_m_s2: f64,
    distance_to_go_m: f64,
    dt_s: f64,
) -> f64 {
    let gap = previous_tas_m_s - fix_tas_m_s;
    if distance_to_go_m <= 0.0 || gap == 0.0 {
        return fix_tas_m_s;
    }
    let planned = if gap > 0.0 { decel_m_s2 } else { accel_m_s2 };
    let needed = (previous_tas_m_s.powi(2) - fix_tas_m_s.powi(2)).abs() / (2.0 * distance_to_go_m);
    let step = planned.max(needed) * dt_s.max(0.0);
    if gap.abs() <= step {
        fix_tas_m_s
    } else {
        previous_tas_m_s - gap.signum() * step
    }
}

/// Cockpit values for a TAS command at `altitude_m`: (Mach, CAS m/s, bug quantity).
#[doc(alias = "FDESR")]
pub fn cockpit_speed(tas_m_s: f64, altitude_m: f64, mach_above_m: f64) -> (f64, f64, CockpitSpeed) {
    let mach = tas_m_s / speed_of_sound_seed_m_s(altitude_m);
    let cas_m_s = cockpit_cas_from_tas_m_s(tas_m_s, altitude_m);
    let bug = if altitude_m > mach_above_m {
        CockpitSpeed::Mach(mach)
    } else {
        CockpitSpeed::CasMS(cas_m_s)
    };
    (mach, cas_m_s, bug)
}

#[cfg(test)]
mod tests {
    use super::*;

    const VMIN: f64 = 150.0;
    const VMAX: f64 = 250.0;
    const VF: f64 = 144.0;

    #[test]
    fn midpoint_when_balanced_and_limits_when_unbalanced() {
        let c = commanded_tas(100.0, 100.0, VMIN, VMAX, VF, false, 2.0);
        assert!((c.tas_m_s - 200.0).abs() < 1e-12);
        assert!(c.feasible && c.predicted_miss_s == 0.0);
        // T2 ≫ T1 → near V'max; T1 ≫ T2 → near V'min.
        assert!(commanded_tas(1.0, 1000.0, VMIN, VMAX, VF, false, 2.0).tas_m_s > 249.99);
        assert!(commanded_tas(1000.0, 1.0, VMIN, VMAX, VF, false, 2.0).tas_m_s < 150.01);
        // Hand value: T1 = 100, T2 = 200 → (1e4·150 + 4e4·250)/5e4 = 230.
        assert!(
            (commanded_tas(100.0, 200.0, VMIN, VMAX, VF, false, 2.0).tas_m_s - 230.0).abs() < 1e-12
        );
        // Linear fallback: (100·150 + 200·250)/300.
        let lin = commanded_tas(100.0, 200.0, VMIN, VMAX, VF, false, 1.0).tas_m_s;
        assert!((lin - 650.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn infeasible_saturates_and_reports_signed_miss() {
        // ATA 30 s before EPTA: fly V'max, 30 s late.
        let late = commanded_tas(-30.0, 500.0, VMIN, VMAX, VF, false, 2.0);
        assert_eq!(
            (late.tas_m_s, late.feasible, late.predicted_miss_s),
            (VMAX, false, 30.0)
        );
        // ATA 40 s after LPTA: fly V'min, 40 s early.
        let early = commanded_tas(500.0, -40.0, VMIN, VMAX, VF, false, 2.0);
        assert_eq!(
            (early.tas_m_s, early.feasible, early.predicted_miss_s),
            (VMIN, false, -40.0)
        );
        assert_eq!(
            commanded_tas(0.0, 0.0, VMIN, VMAX, VF, false, 2.0).tas_m_s,
            VF
        );
        assert_eq!(
            commanded_tas(50.0, 50.0, VMIN, VMAX, VF, true, 2.0).tas_m_s,
            VF
        );
    }

    /// Hand values: 1.75 ft/s² = 0.5334 m/s² for 1/3 s is 0.1778 m/s a cycle; 20 nmi out the
    /// needed rate (150² − 144²)/(2·37,040) = 0.0238 m/s² is below it; 100 m out it is
    /// 8.82 m/s², 2.94 m/s a cycle; it never overshoots V_f.
    #[test]
    fn final_change_ramp_moves_at_the_planned_or_the_needed_rate() {
        let (a, dt) = (0.5334, 1.0 / 3.0);
        let v = final_change_ramp_tas(VMIN, VF, a, a, 37_040.0, dt);
        assert!((VMIN - v - a * dt).abs() < 1e-12, "{v}");
        let v = final_change_ramp_tas(VMIN, VF, a, a, 100.0, dt);
        let needed = (VMIN * VMIN - VF * VF) / 200.0;
        assert!((VMIN - v - needed * dt).abs() < 1e-12, "{v}");
        // Speeding up uses ACCEL; the last step lands on V_f; past the fix the bug is V_f.
        let v = final_change_ramp_tas(VF - 0.1, VF, 2.0 * a, a, 37_040.0, dt);
        assert_eq!(v, VF);
        let v = final_change_ramp_tas(140.0, VF, 2.0 * a, a, 37_040.0, dt);
        assert!((v - 140.0 - 2.0 * a * dt).abs() < 1e-12);
        assert_eq!(final_change_ramp_tas(VMIN, VF, a, a, 0.0, dt), VF);
    }

    #[test]
    fn bug_is_mach_above_25000_ft_and_kias_below() {
        let (m, _, bug) = cockpit_speed(250.0, 10_000.0, 7_620.0);
        assert!(matches!(bug, CockpitSpeed::Mach(x) if x == m));
        let (_, cas, bug) = cockpit_speed(150.0, 3_000.0, 7_620.0);
        assert!(matches!(bug, CockpitSpeed::CasMS(x) if x == cas));
        assert!(cas < 150.0);
    }
}
