//! Offensive time and weapons time (MEINTL, spec aml-combat §4.10).

use super::fircon::{fire_solution, Weapon, WEAPON_COUNT};
use crate::geometry::SideGeometry;

/// Offensive cone of MEINTL: |deviation| and |angle off| both below 60° (source value).
pub const OFFENSIVE_CONE_RAD: f64 = 60.0 * core::f64::consts::PI / 180.0;

/// One aircraft's accumulated times, s (Figure 12 "ACCUMULATED …").
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EngagementTimes {
    /// Time with |deviation| < 60° and |angle off| < 60°, s.
    pub offensive_s: f64,
    /// Time inside each weapon's FIRCON envelope, s.
    pub weapon_s: [f64; WEAPON_COUNT],
}

impl EngagementTimes {
    /// MEINTL for one integration step of `dt_s`: adds `dt_s` to the offensive time and to each
    /// weapon whose envelope holds in the current geometry `own` at range `range_m`
    /// (accumulation per step, spec §4.10 `[UNCERTAIN]`; the sample's times are multiples of
    /// dt). Returns the step's fire solution (for events such as envelope entries).
    #[doc(alias = "MEINTL")]
    pub fn accumulate(
        &mut self,
        own: &SideGeometry,
        range_m: f64,
        weapons: &[Weapon; WEAPON_COUNT],
        dt_s: f64,
    ) -> super::fircon::FireSolution {
        if own.deviation_rad.abs() < OFFENSIVE_CONE_RAD
            && own.angle_off_rad.abs() < OFFENSIVE_CONE_RAD
        {
            self.offensive_s += dt_s;
        }
        let fire = fire_solution(weapons, range_m, own.deviation_rad, own.angle_off_rad);
        for (t, on) in self.weapon_s.iter_mut().zip(fire.weapons) {
            if on {
                *t += dt_s;
            }
        }
        fire
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tactics::fircon::placeholder_envelopes;
    use skyward_core::units::M_PER_FT;

    #[test]
    fn figure_12_target_accrues_offensive_and_weapon_1_time_in_multiples_of_dt() {
        // Figure 12: target dev 15.27°, AO 10.75° at 2167.9 ft is offensive and inside W1;
        // the attacker (167.29°, 173.07°) is neither. 67 and 354 steps of 1/16 s give the
        // printed 4.1875 s and 22.125 s.
        let target = SideGeometry {
            deviation_rad: 15.27f64.to_radians(),
            angle_off_rad: 10.75f64.to_radians(),
            ..Default::default()
        };
        let attacker = SideGeometry {
            deviation_rad: 167.29f64.to_radians(),
            angle_off_rad: 173.07f64.to_radians(),
            ..Default::default()
        };
        let w = placeholder_envelopes();
        let (mut t, mut a) = (EngagementTimes::default(), EngagementTimes::default());
        for _ in 0..67 {
            t.accumulate(&target, 2167.9 * M_PER_FT, &w, 0.0625);
            a.accumulate(&attacker, 2167.9 * M_PER_FT, &w, 0.0625);
        }
        assert_eq!(t.offensive_s, 4.1875);
        assert_eq!(t.weapon_s, [4.1875, 0.0, 0.0]);
        assert_eq!(a, EngagementTimes::default());
        assert_eq!(354.0 * 0.0625, 22.125);
    }
}
