//! How steady the speed bug is: its change from one navigation cycle to the next, and the
//! controller's decision points where the logic switches on purpose (issue 14).
//!
//! A pilot or an autothrottle follows the bug, so its cycle-to-cycle change is what they feel.
//! The bug shows Mach above 25,000 ft and CAS below (listing FDESR, spec nav4d-707 §8.6); a step
//! is measured in CAS, a Mach bug's values converted at the current altitude with the cockpit
//! law eq 3-7 (`KIAS = M·(656 − 0.0091·h[ft])`, the law the bug is displayed with). SI: m/s.
//!
//! The decision points are the cycles where the seed's logic changes branch once by design:
//! the top of descent (SEG1 → SEG2), the entry into the level deceleration segment (SEG2 →
//! SEG3, where the listing's ramp entry jumps; see [`crate::RampEntry`]) and the beginning of
//! the final change (CMSPC's flag raised, [`crate::FinalChange`]). Seed 000 §5.2.2 reports the
//! jumps of its readouts at its decision points.

use crate::controller::Guidance;
use crate::profile::Segment;
use crate::speed_command::CockpitSpeed;
use serde::{Deserialize, Serialize};
use skyward_atmos::seed000::seed000_cas_from_mach_linear;

/// A decision point of the controller between two consecutive cycles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DecisionPoint {
    /// Top of descent: the cruise segment ends (SEG1 → SEG2).
    TopOfDescent,
    /// The descent ramp ends and the level deceleration segment begins (SEG2 → SEG3).
    DecelerationSegment,
    /// The final change to V_f begins (CMSPC's flag raised; latched).
    FinalChange,
}

impl DecisionPoint {
    /// The kebab-case name used in JSON and text output.
    pub fn name(self) -> &'static str {
        match self {
            DecisionPoint::TopOfDescent => "top-of-descent",
            DecisionPoint::DecelerationSegment => "deceleration-segment",
            DecisionPoint::FinalChange => "final-change",
        }
    }
}

/// The decision point crossed from cycle `prev` to cycle `now`, if any (the first of them in
/// flight order when one cycle crosses several).
pub fn decision_point(prev: &Guidance, now: &Guidance) -> Option<DecisionPoint> {
    use Segment::{Cruise, Deceleration, Descent};
    match (prev.segment, now.segment) {
        (Cruise, Descent) => Some(DecisionPoint::TopOfDescent),
        (Cruise | Descent, Deceleration) => Some(DecisionPoint::DecelerationSegment),
        _ if now.final_flag && !prev.final_flag => Some(DecisionPoint::FinalChange),
        _ => None,
    }
}

/// The bug's value as CAS at `altitude_m`, m/s: a CAS bug as it is, a Mach bug through eq 3-7.
pub fn bug_cas_m_s(bug: CockpitSpeed, altitude_m: f64) -> f64 {
    match bug {
        CockpitSpeed::CasMS(cas_m_s) => cas_m_s,
        CockpitSpeed::Mach(mach) => seed000_cas_from_mach_linear(mach, altitude_m),
    }
}

/// Change of the speed bug from `prev` to `now`, m/s CAS, ≥ 0, both values converted at the
/// current altitude `altitude_m` (so a held Mach bug has no step while the aircraft descends).
pub fn bug_step_cas_m_s(prev: CockpitSpeed, now: CockpitSpeed, altitude_m: f64) -> f64 {
    (bug_cas_m_s(now, altitude_m) - bug_cas_m_s(prev, altitude_m)).abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::{M_PER_FT, M_S_PER_KT};

    /// M 0.80 → 0.79 at 30,000 ft: 0.01·(656 − 0.0091·30,000) = 3.83 kt; a CAS bug's step is
    /// the CAS difference; at the Mach/CAS switch the Mach converts at the current altitude.
    #[test]
    fn steps_in_cas_knots() {
        let h = 30_000.0 * M_PER_FT;
        let s = bug_step_cas_m_s(CockpitSpeed::Mach(0.80), CockpitSpeed::Mach(0.79), h);
        assert!((s / M_S_PER_KT - 3.83).abs() < 1e-9, "{}", s / M_S_PER_KT);
        let s = bug_step_cas_m_s(CockpitSpeed::CasMS(130.0), CockpitSpeed::CasMS(128.5), h);
        assert!((s - 1.5).abs() < 1e-12);
        let h = 25_000.0 * M_PER_FT;
        let mach_as_kt = 0.7 * (656.0 - 0.0091 * 25_000.0);
        let s = bug_step_cas_m_s(
            CockpitSpeed::Mach(0.7),
            CockpitSpeed::CasMS(300.0 * M_S_PER_KT),
            h,
        );
        assert!((s / M_S_PER_KT - (300.0 - mach_as_kt)).abs() < 1e-9);
    }
}
