//! Throttle logic (THRTL, spec aml-combat §4.21), called last in every integration cycle.

pub use crate::command::Throttle;
use crate::geometry::RelativeGeometry;
use skyward_core::units::M_PER_FT;

/// THRTL thresholds (source values, spec §4.21).
pub mod limits {
    use super::M_PER_FT;
    /// 60° cone on angle off and deviation (condition 1) and deviation (condition 2), rad.
    pub const CONE_RAD: f64 = 60.0 * core::f64::consts::PI / 180.0;
    /// Lower deviation bound of condition 2, rad (10°).
    pub const DEV_MIN_RAD: f64 = 10.0 * core::f64::consts::PI / 180.0;
    /// Condition 1 range band, m (3000–5000 ft).
    pub const RANGE_1_M: (f64, f64) = (3000.0 * M_PER_FT, 5000.0 * M_PER_FT);
    /// Condition 2 maximum range, m (1500 ft).
    pub const RANGE_2_M: f64 = 1500.0 * M_PER_FT;
    /// Closure rate −Ṙ above which both conditions apply, m/s (300 ft/s).
    pub const CLOSURE_M_S: f64 = 300.0 * M_PER_FT;
    /// Condition 1 only when the own path angle is below this, rad (60°).
    pub const PATH_MAX_RAD: f64 = 60.0 * core::f64::consts::PI / 180.0;
}

/// THRTL: afterburner unless (1) closing fast from behind inside 3000–5000 ft (avoid an
/// overshoot) or (2) a close fast pursuer is behind (throttle chop to make it overshoot):
///
/// ```text
/// 1: X_opp > 0, |AO| < 60°, |dev| < 60°, 3000 < R < 5000 ft, −Ṙ > 300 ft/s, θ_m < 60°
/// 2: X_opp < 0, 10° < |dev_opp| < 60°, R < 1500 ft, −Ṙ > 300 ft/s
/// ```
///
/// `geometry.first` is the own aircraft's view. With `latch` (spec §4.21 option), a previous
/// idle is kept while the opponent stays ahead within 5000 ft.
#[doc(alias = "THRTL")]
pub fn throttle(
    geometry: &RelativeGeometry,
    own_path_rad: f64,
    previous: Throttle,
    latch: bool,
) -> Throttle {
    use limits::*;
    let own = &geometry.first;
    let opp = &geometry.second;
    let r = geometry.range_m;
    let closing = -geometry.range_rate_m_s > CLOSURE_M_S;
    let ahead = own.other_in_body_m.x > 0.0;
    let cond1 = ahead
        && own.angle_off_rad.abs() < CONE_RAD
        && own.deviation_rad.abs() < CONE_RAD
        && r > RANGE_1_M.0
        && r < RANGE_1_M.1
        && closing
        && own_path_rad < PATH_MAX_RAD;
    let cond2 = own.other_in_body_m.x < 0.0
        && opp.deviation_rad.abs() > DEV_MIN_RAD
        && opp.deviation_rad.abs() < CONE_RAD
        && r < RANGE_2_M
        && closing;
    let latched = latch && previous == Throttle::Idle && ahead && r < RANGE_1_M.1;
    if cond1 || cond2 || latched {
        Throttle::Idle
    } else {
        Throttle::Afterburner
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::SideGeometry;
    use nalgebra::Vector3;

    fn chase(range_ft: f64, rate_fps: f64, dev_deg: f64) -> RelativeGeometry {
        RelativeGeometry {
            range_m: range_ft * M_PER_FT,
            range_rate_m_s: rate_fps * M_PER_FT,
            first: SideGeometry {
                other_in_body_m: Vector3::new(range_ft * M_PER_FT, 0.0, 0.0),
                deviation_rad: dev_deg.to_radians(),
                angle_off_rad: 20f64.to_radians(),
                ..Default::default()
            },
            second: SideGeometry {
                other_in_body_m: Vector3::new(-range_ft * M_PER_FT, 0.0, 0.0),
                deviation_rad: 170f64.to_radians(),
                ..Default::default()
            },
        }
    }

    #[test]
    fn each_boundary_of_condition_1_switches_once() {
        let idle = |g: &RelativeGeometry, th: f64| {
            throttle(g, th, Throttle::Afterburner, false) == Throttle::Idle
        };
        assert!(idle(&chase(4000.0, -400.0, 10.0), 0.0));
        assert!(!idle(&chase(2999.0, -400.0, 10.0), 0.0));
        assert!(idle(&chase(3001.0, -400.0, 10.0), 0.0));
        assert!(idle(&chase(4999.0, -400.0, 10.0), 0.0));
        assert!(!idle(&chase(5001.0, -400.0, 10.0), 0.0));
        assert!(!idle(&chase(4000.0, -299.0, 10.0), 0.0));
        assert!(idle(&chase(4000.0, -301.0, 10.0), 0.0));
        assert!(!idle(&chase(4000.0, -400.0, 61.0), 0.0));
        assert!(idle(&chase(4000.0, -400.0, 59.0), 0.0));
        assert!(!idle(&chase(4000.0, -400.0, 10.0), 61f64.to_radians()));
    }

    #[test]
    fn condition_2_chops_the_throttle_for_a_close_fast_pursuer() {
        // Own view: the opponent is behind (x < 0), 1200 ft, closing 350 ft/s, its deviation 30°.
        let mut g = chase(1200.0, -350.0, 170.0);
        g.first.other_in_body_m.x = -g.first.other_in_body_m.x;
        g.second.deviation_rad = 30f64.to_radians();
        assert_eq!(
            throttle(&g, 0.0, Throttle::Afterburner, false),
            Throttle::Idle
        );
        g.second.deviation_rad = 9f64.to_radians();
        assert_eq!(
            throttle(&g, 0.0, Throttle::Afterburner, false),
            Throttle::Afterburner
        );
        g.second.deviation_rad = 30f64.to_radians();
        g.range_m = 1501.0 * M_PER_FT;
        assert_eq!(
            throttle(&g, 0.0, Throttle::Afterburner, false),
            Throttle::Afterburner
        );
    }

    #[test]
    fn latch_keeps_idle_ahead_within_5000_ft() {
        // Figure 11 target: idle at 2167.9 ft, opening 189.2 ft/s, where neither condition holds.
        let g = chase(2167.9, 189.2, 15.27);
        assert_eq!(
            throttle(&g, 0.0, Throttle::Idle, false),
            Throttle::Afterburner
        );
        assert_eq!(throttle(&g, 0.0, Throttle::Idle, true), Throttle::Idle);
    }
}
