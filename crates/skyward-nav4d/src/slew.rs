//! The listing's bug slew limits (spec nav4d-707 §8.4, §8.6, §11 item 15; optional, issue 14).
//!
//! Two data words of the listing decode to a largest change of each bug per navigation update:
//! CHNGR (11 B10) = 0.5625 ft/s for the speed bug (TAS; about 1.7 ft/s², ≈ 1 kt/s at 3 Hz) and
//! VERRT (40 B9) = 1.0 ft/s for the descent-rate bug. The spec reads them as display smoothing
//! `[UNCERTAIN]`: off by default ([`crate::BugSlew::Off`]); with [`crate::BugSlew::Listing`]
//! each bug moves from its last value toward the new command by at most that much per update,
//! so measurement noise is averaged instead of shown (the decision points' jumps become ramps
//! too). SI: m/s.

use skyward_core::units::M_PER_FT;

/// CHNGR: largest change of the speed bug (TAS) per navigation update, m/s (0.5625 ft/s).
pub const SPEED_BUG_SLEW_M_S: f64 = 0.5625 * M_PER_FT;

/// VERRT: largest change of the descent-rate bug per navigation update, m/s (1.0 ft/s).
pub const DESCENT_BUG_SLEW_M_S: f64 = 1.0 * M_PER_FT;

/// `target` limited to `previous ± max_step` (both in the same unit; `max_step` ≥ 0).
pub fn slew_toward(previous: f64, target: f64, max_step: f64) -> f64 {
    target.clamp(previous - max_step, previous + max_step)
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_S_PER_KT;

    /// 0.5625 ft/s = 0.17145 m/s = 0.3333 kt per update (1.0 kt/s at 3 Hz); a 46.8-kt TAS
    /// step (test 1A's deceleration-segment jump in CAS, here as TAS) takes
    /// ⌈46.8 / 0.3333⌉ = 141 updates; a change inside the limit passes unchanged.
    #[test]
    fn speed_bug_moves_at_most_0_5625_ft_s_per_update() {
        assert!((SPEED_BUG_SLEW_M_S - 0.171_45).abs() < 1e-12);
        assert!((SPEED_BUG_SLEW_M_S / M_S_PER_KT - 0.333_27).abs() < 1e-4);
        let (start, target) = (150.0, 150.0 - 46.8 * M_S_PER_KT);
        let mut v = start;
        let mut updates = 0;
        while v != target {
            let next = slew_toward(v, target, SPEED_BUG_SLEW_M_S);
            assert!((v - next).abs() <= SPEED_BUG_SLEW_M_S + 1e-12);
            v = next;
            updates += 1;
        }
        assert_eq!(updates, 141);
        assert_eq!(slew_toward(150.0, 150.1, SPEED_BUG_SLEW_M_S), 150.1);
        assert_eq!(slew_toward(10.0, 0.0, DESCENT_BUG_SLEW_M_S), 10.0 - 0.3048);
    }
}
