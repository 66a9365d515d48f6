//! Earliest and latest possible time of arrival (EPTA/LPTA).
//!
//! Seed 000 §4.2.2–4.2.3 (routines MXASP, MNASP, MXAVR, MNAVR); spec nav4d-707 §8.5. One core
//! routine serves both bounds: EPTA speeds up to the maximum-speed peaks, cruises, descends and
//! slows to V_f; LPTA mirrors it with the minimum-speed peaks. Three stages:
//! 1. the whole plan fits (full cruise at the peak);
//! 2. it does not fit: the three peaks are moved together toward V_f by the mildest shift that
//!    fits (clean bisection, optional pass cap; spec §11 item 4);
//! 3. even a zero-peak plan does not fit: a single change from the current speed to V_f.
//!
//! Times in wind use ground speed = TAS + forecast along-track wind (spec §8.9); zero wind is
//! the thesis behaviour exactly. SI: m, m/s, m/s², s.

use crate::config::{RampEntry, Stage3Extremes};
use crate::profile::{DescentProfile, Segment};
use crate::wind::WindForecast;
use serde::{Deserialize, Serialize};

/// Smallest ground speed used in a time division, m/s (guards an extreme forecast headwind).
pub const GROUND_SPEED_FLOOR_M_S: f64 = 1.0;

/// Which bound is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// Earliest (EPTA, routine MXASP): maximum speeds, accelerate first.
    Earliest,
    /// Latest (LPTA, routine MNASP): minimum speeds, decelerate first.
    Latest,
}

impl Bound {
    fn sign(self) -> f64 {
        match self {
            Bound::Earliest => 1.0,
            Bound::Latest => -1.0,
        }
    }
}

/// Stage of the EPTA/LPTA computation (spec §8.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WindowStage {
    /// Stage 1: speed change, cruise at the peak, descend, final change.
    Full,
    /// Stage 2: no room to cruise at the peak; reduced (EPTA) or raised (LPTA) peaks.
    PartialPeak,
    /// Stage 3: only the single change to V_f fits.
    FinalChange,
}

/// How the descent-ramp average speed is formed (eq 4-6 or eq 4-7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DescentAverage {
    /// Eq 4-6 across the breakpoint, eq 4-7 otherwise (listing MXAVR).
    #[doc(alias = "MXAVR")]
    BreakpointWeighted,
    /// Always eq 4-7, the simple mean of the end speeds (listing MNAVR; table-calibrated EPTA).
    #[doc(alias = "MNAVR")]
    SimpleMean,
}

/// Peak (extreme) speeds of one bound, m/s: X0 at the current altitude, X25 at the breakpoint,
/// X3 at the waypoint altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peaks {
    /// X0: extreme at the current altitude, m/s.
    pub current_m_s: f64,
    /// X25: extreme at the eq 4-6 breakpoint, m/s.
    pub breakpoint_m_s: f64,
    /// X3: extreme at the waypoint altitude, m/s.
    pub waypoint_m_s: f64,
}

impl Peaks {
    fn shifted(&self, by_m_s: f64) -> Self {
        Self {
            current_m_s: self.current_m_s + by_m_s,
            breakpoint_m_s: self.breakpoint_m_s + by_m_s,
            waypoint_m_s: self.waypoint_m_s + by_m_s,
        }
    }
}

/// Per-cycle set-up of PROFL (spec §8.5 "Per-cycle set-up").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowInputs {
    /// STG1: level distance at cruise before the ramp, m.
    pub level_to_descent_m: f64,
    /// STG3: distance available for the last speed change, m.
    pub final_change_distance_m: f64,
    /// H_INIT: altitude the ramp is entered from, m.
    pub ramp_entry_altitude_m: f64,
    /// h_wp, m.
    pub waypoint_altitude_m: f64,
    /// Current altitude h_m, m (for the wind at the first change).
    pub altitude_m: f64,
    /// Current TAS V, m/s.
    pub tas_m_s: f64,
    /// Waypoint TAS V_f, m/s.
    pub fix_tas_m_s: f64,
    /// Ground track in use, rad (0 north, clockwise): the forecast wind is resolved along it
    /// (+ tail).
    pub track_rad: f64,
}

impl WindowInputs {
    /// PROFL set-up in `segment` (the controller's, latched: segments only advance,
    /// [`crate::NavState::segment`]; [`DescentProfile::segment`] for a fresh one) at distance
    /// to go `d_m` (spec §8.5), with the ramp entry on the descent ramp chosen by `ramp_entry`
    /// (the listing's measured altitude, or the profile altitude for `d_m`).
    #[doc(alias = "PROFL")]
    pub fn from_profile(
        profile: &DescentProfile,
        segment: Segment,
        ramp_entry: RampEntry,
        d_m: f64,
        altitude_m: f64,
        tas_m_s: f64,
        track_rad: f64,
    ) -> Self {
        let (stg1, stg3, h_init) = match segment {
            Segment::Cruise => (
                profile.level_to_descent_m(d_m),
                profile.decel_segment_m,
                profile.selection_altitude_m,
            ),
            Segment::Descent => (
                0.0,
                profile.decel_segment_m,
                match ramp_entry {
                    RampEntry::Listing => altitude_m,
                    RampEntry::Continuous => profile.profile_altitude_m(d_m),
                },
            ),
            Segment::Deceleration => (0.0, d_m, profile.waypoint_altitude_m),
        };
        Self {
            level_to_descent_m: stg1,
            final_change_distance_m: stg3,
            ramp_entry_altitude_m: h_init,
            waypoint_altitude_m: profile.waypoint_altitude_m,
            altitude_m,
            tas_m_s,
            fix_tas_m_s: profile.fix_tas_m_s,
            track_rad,
        }
    }
}

/// Parameters of the core routine (from [`crate::ControllerConfig`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowParams {
    /// ACCEL, m/s².
    pub accel_m_s2: f64,
    /// DECEL, m/s².
    pub decel_m_s2: f64,
    /// tan γ.
    pub tan_gamma: f64,
    /// TOLER, m.
    pub tolerance_m: f64,
    /// REACT, m.
    pub reaction_distance_m: f64,
    /// Eq 4-6 breakpoint altitude, m.
    pub breakpoint_m: f64,
    /// Descent average of this bound.
    pub average: DescentAverage,
    /// Bisection resolution, m/s.
    pub search_resolution_m_s: f64,
    /// Optional bisection pass cap.
    pub search_max_passes: Option<u32>,
    /// Stage-3 extremes rule.
    pub stage3: Stage3Extremes,
}

/// Result of one bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowResult {
    /// Time to go to the waypoint, s.
    pub time_to_go_s: f64,
    /// V'max (EPTA) or V'min (LPTA) for eq 4-8, m/s.
    pub extreme_tas_m_s: f64,
    /// Stage reached.
    pub stage: WindowStage,
    /// "Flag for CMSPC": inside the reaction distance or out of room (command V_f).
    pub final_flag: bool,
}

/// Average TAS on the descent ramp from `h0_m` to `h_wp_m`, m/s (eqs 4-6 / 4-7).
///
/// Seed 000 §4.2.3; `v0`, `v_bp`, `v_wp` are the peaks at the ramp entry, the breakpoint and
/// the waypoint altitude.
#[doc(alias = "MXAVR")]
pub fn descent_average_m_s(
    average: DescentAverage,
    h0_m: f64,
    h_wp_m: f64,
    breakpoint_m: f64,
    p: &Peaks,
) -> f64 {
    let (v0, v_bp, v_wp) = (p.current_m_s, p.breakpoint_m_s, p.waypoint_m_s);
    match average {
        DescentAverage::BreakpointWeighted if h0_m > breakpoint_m && h_wp_m < breakpoint_m => {
            ((v0 + v_bp) / 2.0 * (h0_m - breakpoint_m)
                + (v_bp + v_wp) / 2.0 * (breakpoint_m - h_wp_m))
                / (h0_m - h_wp_m) // eq 4-6
        }
        _ => (v0 + v_wp) / 2.0, // eq 4-7
    }
}

struct Pass {
    fits: bool,
    time_s: f64,
}

fn gs(v_m_s: f64, w_m_s: f64) -> f64 {
    (v_m_s + w_m_s).max(GROUND_SPEED_FLOOR_M_S)
}

/// One pass of the stage-1 plan with the given peaks (spec §8.5 core routine).
fn plan(
    bound: Bound,
    inp: &WindowInputs,
    prm: &WindowParams,
    wind: &WindForecast,
    p: &Peaks,
) -> Pass {
    let s = bound.sign();
    let (r_first, r_last) = match bound {
        Bound::Earliest => (prm.accel_m_s2, prm.decel_m_s2),
        Bound::Latest => (prm.decel_m_s2, prm.accel_m_s2),
    };
    let v = inp.tas_m_s;
    let (x0, x3, vf) = (p.current_m_s, p.waypoint_m_s, inp.fix_tas_m_s);
    let w0 = wind.along_track_m_s(inp.ramp_entry_altitude_m, inp.track_rad);
    let t0 = (s * (x0 - v)).max(0.0) / r_first;
    let d0 = t0 * gs((x0 + v) / 2.0, w0);
    let mut dcd = inp.final_change_distance_m;
    let (t1, h_e) = if d0 < inp.level_to_descent_m {
        (
            (inp.level_to_descent_m - d0) / gs(x0, w0),
            inp.ramp_entry_altitude_m,
        )
    } else {
        (
            0.0,
            inp.ramp_entry_altitude_m - (d0 - inp.level_to_descent_m) * prm.tan_gamma,
        )
    };
    let h_wp = inp.waypoint_altitude_m;
    let mut ramp_m = (h_e - h_wp) / prm.tan_gamma;
    if ramp_m < 0.0 {
        dcd += ramp_m; // the first change also uses up deceleration-segment distance
        ramp_m = 0.0;
    }
    let t2 = if ramp_m > 0.0 {
        let v_av = descent_average_m_s(prm.average, h_e, h_wp, prm.breakpoint_m, p);
        ramp_m / gs(v_av, wind.mean_along_track_m_s(h_e, h_wp, inp.track_rad))
    } else {
        0.0
    };
    let w3 = wind.along_track_m_s(h_wp, inp.track_rad);
    let t3 = (s * (x3 - vf)).max(0.0) / r_last;
    let d3 = t3 * gs((x3 + vf) / 2.0, w3);
    let fits = dcd - d3 + prm.tolerance_m >= 0.0;
    let t4 = (dcd - d3) / gs(x3, w3);
    Pass {
        fits,
        time_s: t0 + t1 + t2 + t3 + t4,
    }
}

/// Stage 3: a single change from the current speed to V_f (listing label "…LS").
fn final_change(
    bound: Bound,
    inp: &WindowInputs,
    prm: &WindowParams,
    wind: &WindForecast,
) -> WindowResult {
    let (v, vf) = (inp.tas_m_s, inp.fix_tas_m_s);
    let w = wind.along_track_m_s(inp.waypoint_altitude_m, inp.track_rad);
    let t3 = if v > vf {
        (v - vf) / prm.decel_m_s2
    } else {
        (vf - v) / prm.accel_m_s2
    };
    let d3 = t3 * gs((v + vf) / 2.0, w);
    let rem = inp.final_change_distance_m - d3;
    let (t4, mut x_ext, final_flag) = if rem < 0.0 || rem - prm.reaction_distance_m < 0.0 {
        (0.0, vf, true)
    } else {
        let hold = (rem / gs(v, w), v);
        let change_now = (rem / gs(vf, w), vf);
        let (t4, x) = match (bound, v > vf) {
            (Bound::Earliest, true) | (Bound::Latest, false) => hold,
            _ => change_now,
        };
        (t4, x, false)
    };
    if prm.stage3 == Stage3Extremes::Text {
        x_ext = vf;
    }
    WindowResult {
        time_to_go_s: t3 + t4,
        extreme_tas_m_s: x_ext,
        stage: WindowStage::FinalChange,
        final_flag,
    }
}

/// Time to go for one bound with the stage-1/2/3 logic (spec §8.5).
#[doc(alias = "MXASP")]
#[doc(alias = "MNASP")]
pub fn time_to_go(
    bound: Bound,
    inp: &WindowInputs,
    prm: &WindowParams,
    wind: &WindForecast,
    peaks: &Peaks,
) -> WindowResult {
    let first = plan(bound, inp, prm, wind, peaks);
    if first.fits {
        return WindowResult {
            time_to_go_s: first.time_s,
            extreme_tas_m_s: peaks.current_m_s,
            stage: WindowStage::Full,
            final_flag: false,
        };
    }
    // Stage 2: shift all peaks toward V_f by δ ∈ (0, |X3 − V_f|] (EPTA lowers, LPTA raises).
    let toward = -bound.sign();
    let delta_max = (peaks.waypoint_m_s - inp.fix_tas_m_s).abs();
    let at = |delta: f64| plan(bound, inp, prm, wind, &peaks.shifted(toward * delta));
    let mut best = at(delta_max);
    if delta_max <= 0.0 || !best.fits {
        return final_change(bound, inp, prm, wind);
    }
    let (mut lo, mut hi) = (0.0, delta_max);
    let mut passes = 0u32;
    while hi - lo > prm.search_resolution_m_s
        && prm.search_max_passes.map_or(true, |cap| passes < cap)
    {
        let mid = 0.5 * (lo + hi);
        let trial = at(mid);
        if trial.fits {
            hi = mid;
            best = trial;
        } else {
            lo = mid;
        }
        passes += 1;
    }
    WindowResult {
        time_to_go_s: best.time_s,
        extreme_tas_m_s: peaks.current_m_s + toward * hi,
        stage: WindowStage::PartialPeak,
        final_flag: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ControllerConfig;
    use crate::profile::TimedWaypoint;
    use skyward_core::units::{M_PER_FT, M_PER_NMI, M_S_PER_KT};

    fn ft(x: f64) -> f64 {
        x * M_PER_FT
    }

    fn setup(
        cfg: &ControllerConfig,
        h_ft: f64,
        v_ft_s: f64,
        d_nmi: f64,
    ) -> (WindowInputs, DescentProfile) {
        let wp = TimedWaypoint {
            east_m: 0.0,
            north_m: 0.0,
            altitude_m: Some(ft(10_000.0)),
            cas_m_s: Some(250.0 * M_S_PER_KT),
            ata_s: 0.0,
        };
        let p = DescentProfile::select(cfg, &cfg.speed_limits(), &wp, ft(h_ft), ft(v_ft_s));
        (
            WindowInputs::from_profile(
                &p,
                p.segment(d_nmi * M_PER_NMI),
                RampEntry::Listing,
                d_nmi * M_PER_NMI,
                ft(h_ft),
                ft(v_ft_s),
                0.0,
            ),
            p,
        )
    }

    fn params(cfg: &ControllerConfig, average: DescentAverage) -> WindowParams {
        WindowParams {
            accel_m_s2: cfg.accel_m_s2(),
            decel_m_s2: cfg.decel_m_s2(),
            tan_gamma: cfg.tan_gamma(),
            tolerance_m: cfg.tolerance_m(),
            reaction_distance_m: cfg.reaction_distance_m(),
            breakpoint_m: cfg.speed_limits().vmax_break_altitude_m,
            average,
            search_resolution_m_s: cfg.search_resolution_m_s(),
            search_max_passes: cfg.search_max_passes,
            stage3: cfg.stage3_extremes,
        }
    }

    fn max_peaks(cfg: &ControllerConfig, h_ft: f64) -> Peaks {
        let l = cfg.speed_limits();
        Peaks {
            current_m_s: l.max_tas_m_s(ft(h_ft)),
            breakpoint_m_s: l.max_tas_m_s(ft(25_000.0)),
            waypoint_m_s: l.max_tas_m_s(ft(10_000.0)),
        }
    }

    fn min_peaks(cfg: &ControllerConfig, h_ft: f64) -> Peaks {
        let l = cfg.speed_limits();
        Peaks {
            current_m_s: l.min_tas_m_s(ft(h_ft)),
            breakpoint_m_s: l.min_tas_m_s(ft(25_000.0)),
            waypoint_m_s: l.min_tas_m_s(ft(10_000.0)),
        }
    }

    /// Listing-profile EPTA and LPTA (s to go, with their stages) at `h_ft`, `tas_ft_s` and
    /// `distance_nmi`, no wind: EPTA with the breakpoint-weighted descent average toward the
    /// maximum speeds, LPTA with the simple mean toward the minimum speeds.
    fn listing_window(h_ft: f64, tas_ft_s: f64, distance_nmi: f64) -> (WindowResult, WindowResult) {
        let cfg = ControllerConfig::default();
        let (inp, _) = setup(&cfg, h_ft, tas_ft_s, distance_nmi);
        let w = WindForecast::None;
        let bound =
            |b, average, peaks: &Peaks| time_to_go(b, &inp, &params(&cfg, average), &w, peaks);
        (
            bound(
                Bound::Earliest,
                DescentAverage::BreakpointWeighted,
                &max_peaks(&cfg, h_ft),
            ),
            bound(
                Bound::Latest,
                DescentAverage::SimpleMean,
                &min_peaks(&cfg, h_ft),
            ),
        )
    }

    /// Spec §8.8 worked example, test 1B: EPTA 763.4 s and LPTA 1263.7 s with the rounded
    /// §7.2 table; the decoded words move each by ±1–3 s (spec errata), so ±3 s.
    #[test]
    fn worked_example_1b() {
        let (e, l) = listing_window(25_000.0, 835.0, 95.4);
        assert_eq!((e.stage, l.stage), (WindowStage::Full, WindowStage::Full));
        assert!(
            (e.time_to_go_s - 763.4).abs() < 3.0,
            "EPTA {}",
            e.time_to_go_s
        );
        assert!(
            (l.time_to_go_s - 1263.7).abs() < 3.0,
            "LPTA {}",
            l.time_to_go_s
        );
    }

    /// Spec §8.8, test 1A: listing EPTA 986.2 s, LPTA 1567.9 s.
    #[test]
    fn worked_example_1a_listing() {
        let (e, l) = listing_window(35_000.0, 804.0, 125.4);
        assert!(
            (e.time_to_go_s - 986.2).abs() < 3.0,
            "EPTA {}",
            e.time_to_go_s
        );
        assert!(
            (l.time_to_go_s - 1567.9).abs() < 3.0,
            "LPTA {}",
            l.time_to_go_s
        );
    }

    /// Hand computation (decoded words) of the 1B EPTA terms: t0 = (874.19 − 835)/1.75 s.
    #[test]
    fn worked_example_1b_terms_by_hand() {
        let cfg = ControllerConfig::default();
        let (inp, p) = setup(&cfg, 25_000.0, 835.0, 95.4);
        let x0 = 874.19;
        let x3 = 874.19 - 0.008932 * (M_S_PER_KT / M_PER_FT) * 15_000.0;
        let vf = p.fix_tas_m_s / M_PER_FT;
        let t0 = (x0 - 835.0) / 1.75;
        let d0 = t0 * (x0 + 835.0) / 2.0;
        let stg1 = inp.level_to_descent_m / M_PER_FT;
        let t1 = (stg1 - d0) / x0;
        let t2 = 15_000.0 * 19.078 / ((x0 + x3) / 2.0);
        let t3 = (x3 - vf) / 1.75;
        let t4 = (91_940.0 - t3 * (x3 + vf) / 2.0) / x3;
        let e = time_to_go(
            Bound::Earliest,
            &inp,
            &params(&cfg, DescentAverage::BreakpointWeighted),
            &WindForecast::None,
            &max_peaks(&cfg, 25_000.0),
        );
        assert!((e.time_to_go_s - (t0 + t1 + t2 + t3 + t4)).abs() < 1e-6);
    }

    #[test]
    fn stage_2_and_3_near_the_waypoint() {
        let cfg = ControllerConfig::default();
        let prm = params(&cfg, DescentAverage::BreakpointWeighted);
        let w = WindForecast::None;
        // In the deceleration segment at 480 ft/s with 8 nmi to go: the full change to V_max
        // and back does not fit → reduced peak.
        let (_, p) = setup(&cfg, 10_000.0, 480.0, 40.0);
        let inp = WindowInputs::from_profile(
            &p,
            p.segment(8.0 * M_PER_NMI),
            RampEntry::Listing,
            8.0 * M_PER_NMI,
            ft(10_000.0),
            ft(480.0),
            0.0,
        );
        let e = time_to_go(Bound::Earliest, &inp, &prm, &w, &max_peaks(&cfg, 10_000.0));
        assert_eq!(e.stage, WindowStage::PartialPeak);
        assert!(e.extreme_tas_m_s < max_peaks(&cfg, 10_000.0).current_m_s);
        assert!(e.extreme_tas_m_s > ft(480.0));
        // 1,000 ft to go, slower than V_f: not even the single change to V_f fits → stage 3,
        // out of room → command V_f, flagged.
        let inp3 = WindowInputs::from_profile(
            &p,
            p.segment(ft(1_000.0)),
            RampEntry::Listing,
            ft(1_000.0),
            ft(10_000.0),
            ft(400.0),
            0.0,
        );
        let e3 = time_to_go(Bound::Earliest, &inp3, &prm, &w, &max_peaks(&cfg, 10_000.0));
        assert_eq!(e3.stage, WindowStage::FinalChange);
        assert!(e3.final_flag);
        assert_eq!(e3.extreme_tas_m_s, p.fix_tas_m_s);
        let t3 = (p.fix_tas_m_s - ft(400.0)) / cfg.accel_m_s2();
        assert!((e3.time_to_go_s - t3).abs() < 1e-9);
        // 5 nmi to go at 400 ft/s: the change fits beyond the reaction distance; EPTA speeds up
        // now (X_ext = V_f), LPTA holds speed and speeds up late (X_ext = V).
        let inp4 = WindowInputs::from_profile(
            &p,
            p.segment(5.0 * M_PER_NMI),
            RampEntry::Listing,
            5.0 * M_PER_NMI,
            ft(10_000.0),
            ft(400.0),
            0.0,
        );
        let l4 = final_change(Bound::Latest, &inp4, &prm, &w);
        assert_eq!((l4.extreme_tas_m_s, l4.final_flag), (ft(400.0), false));
        let e4 = final_change(Bound::Earliest, &inp4, &prm, &w);
        assert_eq!((e4.extreme_tas_m_s, e4.final_flag), (p.fix_tas_m_s, false));
        assert!(e4.time_to_go_s < l4.time_to_go_s);
    }

    /// A 20 m/s along-track tailwind shortens the EPTA and the LPTA (test 1B, 95.4 nmi): a
    /// zero wind changes nothing, and each bound shrinks by about the time the wind carries
    /// the aircraft, Δt ≈ T·w / (V̄ + w) with V̄ = D / T the bound's mean ground speed in calm
    /// air (±20 %: the profile's speeds vary along it); the slower LPTA gains more.
    #[test]
    fn tailwind_shortens_both_bounds() {
        let cfg = ControllerConfig::default();
        let (inp, _) = setup(&cfg, 25_000.0, 835.0, 95.4);
        let distance_m = 95.4 * M_PER_NMI;
        let w_m_s = 20.0;
        let mut shortening_s = Vec::new();
        for (bound, average, peaks) in [
            (
                Bound::Earliest,
                DescentAverage::BreakpointWeighted,
                max_peaks(&cfg, 25_000.0),
            ),
            (
                Bound::Latest,
                DescentAverage::SimpleMean,
                min_peaks(&cfg, 25_000.0),
            ),
        ] {
            let prm = params(&cfg, average);
            let at = |wind: &WindForecast| time_to_go(bound, &inp, &prm, wind, &peaks);
            let calm = at(&WindForecast::None);
            let zero = at(&WindForecast::AlongTrack { speed_m_s: 0.0 });
            let tail = at(&WindForecast::AlongTrack { speed_m_s: w_m_s });
            assert_eq!(calm.time_to_go_s, zero.time_to_go_s, "{bound:?}");
            let mean_m_s = distance_m / calm.time_to_go_s;
            let expected_s = calm.time_to_go_s * w_m_s / (mean_m_s + w_m_s);
            let got_s = calm.time_to_go_s - tail.time_to_go_s;
            println!(
                "{bound:?}: calm {:.1} s, tailwind {:.1} s, shorter by {got_s:.1} s (≈ {expected_s:.1} s)",
                calm.time_to_go_s, tail.time_to_go_s
            );
            assert!(got_s > 10.0, "{bound:?}: {got_s}");
            assert!(
                (got_s / expected_s - 1.0).abs() < 0.2,
                "{bound:?}: {got_s} vs {expected_s}"
            );
            shortening_s.push(got_s);
        }
        assert!(shortening_s[1] > shortening_s[0], "{shortening_s:?}");
    }
}
