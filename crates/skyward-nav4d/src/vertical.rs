//! Vertical navigation: commanded descent rate from the profile (routine PROFL).
//!
//! Seed 000 §4.1, eqs 4-1 and 4-2; spec nav4d-707 §8.4 and §11 item 7. On the ramp
//! `h_P(t+T) = h_wp + tan γ·max(0, (D − L_dec) − T·V)` and `ḣ_C = (h_P − h_m)/T` with the
//! look-ahead T = 32 s; a climb is never commanded. In SEG1 the command is 0; in SEG3 the
//! flare `−(h_m − h_wp)/T` continues (design proposal of §8.4). SI: m, m/s, s.

use crate::profile::{DescentProfile, Segment};

/// Output of the vertical law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerticalCommand {
    /// Commanded descent rate, m/s, ≥ 0 (positive = descending; never a climb).
    pub descent_rate_m_s: f64,
    /// Profile altitude for the current distance to go, m.
    pub target_altitude_m: f64,
    /// Profile segment.
    pub segment: Segment,
}

/// Commanded descent rate in PROFL's `segment` (the controller's, latched: segments only
/// advance, [`crate::NavState::segment`]; [`DescentProfile::segment`] for a fresh one) for
/// distance to go `d_m`, altitude `altitude_m` and the look-ahead speed `speed_m_s` (TAS in
/// the listing, ground speed optionally), limited to `max_descent_rate_m_s`.
#[doc(alias = "PROFL")]
pub fn descent_command(
    profile: &DescentProfile,
    segment: Segment,
    d_m: f64,
    altitude_m: f64,
    speed_m_s: f64,
    lookahead_s: f64,
    max_descent_rate_m_s: f64,
) -> VerticalCommand {
    let h_wp = profile.waypoint_altitude_m;
    let climb_rate_m_s = match segment {
        Segment::Cruise => 0.0,
        Segment::Descent => {
            let ahead_m = (d_m - profile.decel_segment_m) - lookahead_s * speed_m_s;
            let h_p = h_wp + profile.tan_gamma * ahead_m.max(0.0); // eq 4-2
            (h_p - altitude_m) / lookahead_s // eq 4-1
        }
        Segment::Deceleration => -(altitude_m - h_wp) / lookahead_s,
    };
    // "Prevent climb indication" (listing), then the display/design limit.
    let descent_rate_m_s = (-climb_rate_m_s.min(0.0)).min(max_descent_rate_m_s);
    VerticalCommand {
        descent_rate_m_s,
        target_altitude_m: profile.profile_altitude_m(d_m),
        segment,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_PER_FT;

    fn profile() -> DescentProfile {
        crate::profile::test_profile(0.0, 800.0)
    }

    const MAX: f64 = 30.48;

    #[test]
    fn on_profile_descent_rate_is_v_tan_gamma() {
        let p = profile();
        let v = 700.0 * M_PER_FT;
        let d = p.decel_segment_m + 0.6 * p.ramp_length_m;
        let h = p.profile_altitude_m(d);
        let c = descent_command(&p, p.segment(d), d, h, v, 32.0, MAX);
        assert_eq!(c.segment, Segment::Descent);
        // Spec §10.9 item 7: within 0.1 ft/s.
        assert!((c.descent_rate_m_s - v / 19.078).abs() < 0.1 * M_PER_FT);
        assert!((c.target_altitude_m - h).abs() < 1e-9);
    }

    #[test]
    fn altitude_error_decays_with_32_s_time_constant() {
        let p = profile();
        let v = 700.0 * M_PER_FT;
        let d = p.decel_segment_m + 0.6 * p.ramp_length_m;
        let h = p.profile_altitude_m(d);
        let on = descent_command(&p, p.segment(d), d, h, v, 32.0, MAX).descent_rate_m_s;
        let high = descent_command(&p, p.segment(d), d, h + 100.0 * M_PER_FT, v, 32.0, MAX)
            .descent_rate_m_s;
        assert!((high - on - 100.0 * M_PER_FT / 32.0).abs() < 1e-9);
    }

    #[test]
    fn flare_below_the_ramp_and_in_segment_3() {
        let p = profile();
        let v = 480.0 * M_PER_FT;
        // 10 s of flight before the ramp end: the look-ahead point is past the end → flare.
        let d = p.decel_segment_m + 10.0 * v;
        let h = p.profile_altitude_m(d);
        let c = descent_command(&p, p.segment(d), d, h, v, 32.0, MAX);
        assert!((c.descent_rate_m_s - (h - p.waypoint_altitude_m) / 32.0).abs() < 1e-9);
        let c3 = descent_command(
            &p,
            p.segment(1000.0),
            1000.0,
            p.waypoint_altitude_m + 320.0,
            v,
            32.0,
            MAX,
        );
        assert_eq!(c3.segment, Segment::Deceleration);
        assert!((c3.descent_rate_m_s - 10.0).abs() < 1e-9);
    }

    #[test]
    fn never_climb_and_limited() {
        let p = profile();
        let v = 700.0 * M_PER_FT;
        let d = p.decel_segment_m + 0.5 * p.ramp_length_m;
        let low = descent_command(
            &p,
            p.segment(d),
            d,
            p.waypoint_altitude_m - 1000.0,
            v,
            32.0,
            MAX,
        );
        assert_eq!(low.descent_rate_m_s, 0.0);
        let seg3_low = descent_command(
            &p,
            p.segment(10.0),
            10.0,
            p.waypoint_altitude_m - 500.0,
            v,
            32.0,
            MAX,
        );
        assert_eq!(seg3_low.descent_rate_m_s, 0.0);
        let very_high = descent_command(&p, p.segment(d), d, 20_000.0, v, 32.0, MAX);
        assert_eq!(very_high.descent_rate_m_s, MAX);
        let cruise = descent_command(&p, p.segment(1e7), 1e7, 25_000.0 * M_PER_FT, v, 32.0, MAX);
        assert_eq!(
            (cruise.segment, cruise.descent_rate_m_s),
            (Segment::Cruise, 0.0)
        );
    }
}
