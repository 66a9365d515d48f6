//! Route-time profile and descent geometry.
//!
//! Seed 000 §1.1.1 (Figure 1-1), §4.1; listing S60WP/S62WP/S63WP and PROFL; spec nav4d-707
//! §8.2–8.4: a level cruise, a linear descent ramp at γ (cot γ = 19.078, 3°) from the selection
//! altitude to the waypoint altitude, then a level deceleration segment of length L_dec ending at
//! the waypoint. Frame: flat earth, east/north in m. Distances m, speeds m/s, times s.

use crate::airspeed::waypoint_cas_to_tas_m_s;
use crate::config::ControllerConfig;
use crate::error::NavError;
use crate::limits::SpeedLimits;
use serde::{Deserialize, Serialize};

/// A 4-D waypoint of the route-time profile (spec §8.1, §8.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedWaypoint {
    /// East coordinate, m.
    pub east_m: f64,
    /// North coordinate, m.
    pub north_m: f64,
    /// Assigned altitude, m; `None` = the altitude at selection (S62WP).
    pub altitude_m: Option<f64>,
    /// Airspeed constraint as CAS (≡ IAS), m/s; `None` = the TAS at selection (S63WP).
    pub cas_m_s: Option<f64>,
    /// Assigned time of arrival on the simulation clock, s.
    pub ata_s: f64,
}

/// The active waypoint and the route points flown before it (used only for along-route distance).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Route {
    /// Intermediate route points (east_m, north_m), in flying order, before the waypoint.
    #[serde(default)]
    pub route_points_en_m: Vec<(f64, f64)>,
    /// The timed waypoint.
    pub waypoint: TimedWaypoint,
}

impl Route {
    /// A route of a single timed waypoint (as in every thesis test).
    pub fn direct(waypoint: TimedWaypoint) -> Self {
        Self {
            route_points_en_m: Vec::new(),
            waypoint,
        }
    }

    /// Checks every number is finite and the speed constraint positive.
    pub fn validate(&self) -> Result<(), NavError> {
        let w = &self.waypoint;
        let bad = |field, value, expected| {
            Err(NavError::InvalidRoute {
                field,
                value,
                expected,
            })
        };
        for (field, v) in [
            ("east_m", w.east_m),
            ("north_m", w.north_m),
            ("ata_s", w.ata_s),
        ] {
            if !v.is_finite() {
                return bad(field, v, "finite");
            }
        }
        if let Some(h) = w.altitude_m.filter(|h| !h.is_finite()) {
            return bad("altitude_m", h, "finite");
        }
        if let Some(v) = w.cas_m_s.filter(|v| !(v.is_finite() && *v > 0.0)) {
            return bad("cas_m_s", v, "finite, > 0");
        }
        for &(e, n) in &self.route_points_en_m {
            if !(e.is_finite() && n.is_finite()) {
                return bad(
                    "route_points_en_m",
                    if e.is_finite() { n } else { e },
                    "finite",
                );
            }
        }
        Ok(())
    }
}

/// Flight segment of the profile (PROFL SEG1/SEG2/SEG3, spec §8.4), ordered as flown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Segment {
    /// SEG1: level cruise before top of descent.
    #[default]
    Cruise,
    /// SEG2: on the descent ramp.
    Descent,
    /// SEG3: inside the level deceleration segment.
    Deceleration,
}

/// Data derived when the waypoint is selected (listing S60WP/S62WP/S63WP, spec §8.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DescentProfile {
    /// Waypoint altitude h_wp, m.
    pub waypoint_altitude_m: f64,
    /// Waypoint TAS V_f, m/s (assigned CAS through the FOURD linearisation).
    pub fix_tas_m_s: f64,
    /// Selection ("initial") altitude h_sel, m.
    pub selection_altitude_m: f64,
    /// Ramp length SLOPE = (h_sel − h_wp)·cot γ, m (≥ 0).
    pub ramp_length_m: f64,
    /// Deceleration segment length L_dec, m.
    pub decel_segment_m: f64,
    /// tan γ of the ramp.
    pub tan_gamma: f64,
    /// cot γ of the ramp.
    pub cot_gamma: f64,
    /// V_max(h_wp), m/s.
    pub vmax_waypoint_m_s: f64,
    /// V_min(h_wp), m/s.
    pub vmin_waypoint_m_s: f64,
}

impl DescentProfile {
    /// Derived data at selection, from the current altitude and TAS.
    #[doc(alias = "S63WP")]
    pub fn select(
        cfg: &ControllerConfig,
        limits: &SpeedLimits,
        wp: &TimedWaypoint,
        altitude_m: f64,
        tas_m_s: f64,
    ) -> Self {
        let h_wp = wp.altitude_m.unwrap_or(altitude_m);
        let v_f = wp
            .cas_m_s
            .map_or(tas_m_s, |cas| waypoint_cas_to_tas_m_s(cas, h_wp));
        let cot = cfg.descent_cot_gamma;
        Self {
            waypoint_altitude_m: h_wp,
            fix_tas_m_s: v_f,
            selection_altitude_m: altitude_m,
            ramp_length_m: ((altitude_m - h_wp) * cot).max(0.0),
            decel_segment_m: cfg.decel_segment_m(),
            tan_gamma: 1.0 / cot,
            cot_gamma: cot,
            vmax_waypoint_m_s: limits.max_tas_m_s(h_wp),
            vmin_waypoint_m_s: limits.min_tas_m_s(h_wp),
        }
    }

    /// Segment for distance to go `d_m` (PROFL, spec §8.4).
    #[doc(alias = "PROFL")]
    pub fn segment(&self, d_m: f64) -> Segment {
        if d_m - self.decel_segment_m < 0.0 {
            Segment::Deceleration
        } else if d_m - self.decel_segment_m - self.ramp_length_m < 0.0 {
            Segment::Descent
        } else {
            Segment::Cruise
        }
    }

    /// Level distance to top of descent STG1 = D − L_dec − SLOPE, m (0 outside SEG1).
    pub fn level_to_descent_m(&self, d_m: f64) -> f64 {
        (d_m - self.decel_segment_m - self.ramp_length_m).max(0.0)
    }

    /// Profile altitude for distance to go `d_m`, m: the altitude the aircraft should be at.
    ///
    /// `h_wp + tan γ·max(0, D − L_dec)`, capped at the selection altitude (spec §8.4, eq 4-2
    /// with zero look-ahead).
    pub fn profile_altitude_m(&self, d_m: f64) -> f64 {
        let on_ramp =
            self.waypoint_altitude_m + self.tan_gamma * (d_m - self.decel_segment_m).max(0.0);
        on_ramp.min(self.selection_altitude_m.max(self.waypoint_altitude_m))
    }
}

/// Straight-line horizontal distance, m.
pub fn straight_line_m(from_en_m: (f64, f64), to_en_m: (f64, f64)) -> f64 {
    (to_en_m.0 - from_en_m.0).hypot(to_en_m.1 - from_en_m.1)
}

/// Bearing from one point to another, rad clockwise from north.
pub fn bearing_rad(from_en_m: (f64, f64), to_en_m: (f64, f64)) -> f64 {
    (to_en_m.0 - from_en_m.0).atan2(to_en_m.1 - from_en_m.1)
}

/// Along-route distance to go and the bearing to the next route point (spec §11 item 22 option).
///
/// `next_point` is the index of the first route point not yet passed (kept in the state); it is
/// advanced here when the aircraft has passed the point along the following leg.
pub fn along_route(route: &Route, pos_en_m: (f64, f64), next_point: &mut usize) -> (f64, f64) {
    let wp = (route.waypoint.east_m, route.waypoint.north_m);
    let pts = &route.route_points_en_m;
    let point = |i: usize| if i < pts.len() { pts[i] } else { wp };
    while *next_point < pts.len() {
        let p = point(*next_point);
        let q = point(*next_point + 1);
        let leg = (q.0 - p.0, q.1 - p.1);
        let rel = (pos_en_m.0 - p.0, pos_en_m.1 - p.1);
        if rel.0 * leg.0 + rel.1 * leg.1 > 0.0 {
            *next_point += 1;
        } else {
            break;
        }
    }
    let mut d = straight_line_m(pos_en_m, point(*next_point));
    for i in *next_point..pts.len() {
        d += straight_line_m(point(i), point(i + 1));
    }
    (d, bearing_rad(pos_en_m, point(*next_point)))
}

/// The test profile of the controller's unit tests: the listing configuration, a waypoint at
/// the origin with 10,000 ft and 250 KIAS, entered from 25,000 ft at `tas_ft_s`.
#[cfg(test)]
pub(crate) fn test_profile(ata_s: f64, tas_ft_s: f64) -> DescentProfile {
    use skyward_core::units::{M_PER_FT, M_S_PER_KT};
    let cfg = ControllerConfig::default();
    let wp = TimedWaypoint {
        east_m: 0.0,
        north_m: 0.0,
        altitude_m: Some(10_000.0 * M_PER_FT),
        cas_m_s: Some(250.0 * M_S_PER_KT),
        ata_s,
    };
    DescentProfile::select(
        &cfg,
        &cfg.speed_limits(),
        &wp,
        25_000.0 * M_PER_FT,
        tas_ft_s * M_PER_FT,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_PER_FT;

    fn profile() -> DescentProfile {
        test_profile(1000.0, 835.0)
    }

    #[test]
    fn ramp_and_segments_as_listing() {
        let p = profile();
        assert!((p.ramp_length_m / M_PER_FT - 15_000.0 * 19.078).abs() < 1e-6);
        assert!((p.fix_tas_m_s / M_PER_FT - 473.3).abs() < 0.1);
        let ft = |x: f64| x * M_PER_FT;
        assert_eq!(p.segment(ft(91_939.0)), Segment::Deceleration);
        assert_eq!(p.segment(ft(91_941.0)), Segment::Descent);
        assert_eq!(p.segment(ft(91_940.0 + 286_171.0)), Segment::Cruise);
        // Profile altitude: mid-ramp, cruise cap, deceleration segment.
        let mid = p.profile_altitude_m(ft(91_940.0 + 0.5 * 286_170.0)) / M_PER_FT;
        assert!((mid - 17_500.0).abs() < 1e-6);
        assert!((p.profile_altitude_m(ft(1e6)) / M_PER_FT - 25_000.0).abs() < 1e-9);
        assert!((p.profile_altitude_m(ft(5_000.0)) / M_PER_FT - 10_000.0).abs() < 1e-9);
    }

    #[test]
    fn along_route_sums_legs_and_advances() {
        let route = Route {
            route_points_en_m: vec![(1000.0, 0.0)],
            waypoint: TimedWaypoint {
                east_m: 1000.0,
                north_m: 1000.0,
                altitude_m: None,
                cas_m_s: None,
                ata_s: 0.0,
            },
        };
        let mut next = 0;
        let (d, _) = along_route(&route, (0.0, 0.0), &mut next);
        assert!((d - 2000.0).abs() < 1e-9);
        assert_eq!(next, 0);
        let (d, brg) = along_route(&route, (1000.0, 10.0), &mut next);
        assert_eq!(next, 1);
        assert!((d - 990.0).abs() < 1e-9);
        assert!(brg.abs() < 1e-12);
    }
}
