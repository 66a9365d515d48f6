//! Controller configuration: every parameter of the descent profile, vertical law, EPTA/LPTA
//! logic and speed command, with the listing values as defaults.
//!
//! File-level names are imperial with unit suffixes, as the seed states them (spec §2.1);
//! [`ControllerConfig`] converts them to SI once, through its accessor methods.

use crate::error::{ConfigProblem, NavError};
use crate::limits::SpeedLimits;
use serde::{Deserialize, Serialize};
use skyward_core::units::kt_per_ft_to_per_s;
use skyward_core::units::{M_PER_FT, M_S_PER_FT_MIN};

/// Named controller profile (spec §11 item 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerProfile {
    /// As coded in the listing: EPTA descent average by eq 4-6 (MXAVR).
    #[default]
    Listing,
    /// Spec §11 item 1 option (b): listing slope, EPTA descent average = simple mean (eq 4-7).
    TableCalibrated,
}

/// Which speeds stand for "V_MAX(25K)"/"V_MIN(25K)" in eq 4-6 (spec §11 item 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BreakpointSpeeds {
    /// MIMAS evaluated at the breakpoint (spec recommendation).
    #[default]
    Mimas,
    /// The listing's per-cycle constants 901.25 / 481.1 ft/s.
    ListingConstant,
}

/// Stage-3 extremes V'max/V'min (spec §8.6, §11 item 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stage3Extremes {
    /// Listing: EPTA holds speed / LPTA changes now; V_f only when inside the reaction distance.
    #[default]
    Listing,
    /// Thesis text: both extremes equal V_f in stage 3.
    Text,
}

/// How distance to go is measured (spec §8.2, §11 item 22).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DistanceMode {
    /// Straight-line horizontal distance to the waypoint (listing DISTC).
    #[default]
    StraightLine,
    /// Along the route legs (via the route points) to the waypoint.
    AlongRoute,
}

/// Altitude the EPTA/LPTA plans enter the descent ramp from while on it (SEG2; issue 14).
///
/// The listing (PROFL, SEG2 "change initial altitude"; spec nav4d-707 §8.5 per-cycle set-up)
/// plans the ramp from the *measured* altitude: `H_INIT = h_m`, so MXASP/MNASP count a ramp of
/// `(h_m − h_wp)·cot γ` while only `D − L_dec` is left. The 32-s flare of eq 4-2 leaves the
/// aircraft a few hundred feet above the profile at the bottom of the ramp, so the plans count
/// a phantom distance `(h_m − h_P(D))·cot γ` (about 1 nmi) that vanishes when SEG3 resets
/// `H_INIT = h_wp`: EPTA, LPTA and the speed command jump there (seed 000 §5.2.2 reports
/// "three discontinuous jumps" at its decision points).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RampEntry {
    /// As the listing: the measured altitude on the ramp (the thesis' tables).
    #[default]
    Listing,
    /// The profile altitude for the distance to go, `h_P(D) = h_wp + tan γ·(D − L_dec)`: the
    /// planned ramp is exactly the distance left on it, so EPTA, LPTA and the command are
    /// continuous across the switch to the deceleration segment.
    Continuous,
}

/// How the speed bug reaches V_f in the final change (issue 14).
///
/// The final change is CMSPC's "flag" (spec nav4d-707 §8.5 stage 3, §8.6): not even the single
/// change to V_f still fits, or it fits only inside the reaction distance. Either way it is
/// *latched*: once begun, a final change is never undone. The listing re-decides it every
/// cycle, and a late aircraft whose deceleration then runs ahead of the planned rate makes it
/// fit again, so the command flip-flopped between V'max and V_f on every cycle (the headwind
/// example, about 3.6 nmi out: 290 ↔ 248.7 KCAS); the latch is the hysteresis that ends it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FinalChange {
    /// As the listing: the bug is set to V_f at once when the flag is raised (latched), and
    /// until then eq 4-8 and its saturation decide each cycle (the thesis' tables).
    #[default]
    Step,
    /// The final change also begins when the window has closed onto the ATA (EPTA and LPTA
    /// both within [`ControllerConfig::window_closed_s`] of it: every schedule left arrives on
    /// time, and eq 4-8's weights are ratios of two sub-second numbers); from then the bug
    /// moves from its last value toward V_f at the planned rate (DECEL or ACCEL), or at the
    /// rate that still reaches V_f at the fix when that is larger, never back.
    Ramp,
}

/// The listing's bug slew limits (spec §11 item 15; [`crate::slew`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BugSlew {
    /// No limit: each bug shows the cycle's command (the thesis' tables).
    #[default]
    Off,
    /// The speed bug moves at most 0.5625 ft/s TAS and the descent bug at most 1 ft/s per
    /// navigation update (words CHNGR and VERRT).
    Listing,
}

/// Speed used for the 32-s look-ahead of eq 4-2 (spec §8.4, §8.9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LookaheadSpeed {
    /// Measured TAS (listing).
    #[default]
    Tas,
    /// Measured ground speed when the measurement has one, else TAS + forecast along-track wind.
    GroundSpeed,
}

/// All controller parameters; defaults are the listing values (spec §8, §11).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerConfig {
    /// Named profile (`"listing"` or `"table-calibrated"`).
    pub profile: ControllerProfile,
    /// cot γ of the descent ramp (listing 19.078, γ = 3°).
    pub descent_cot_gamma: f64,
    /// Level deceleration-segment length, ft (listing L_dec = 91,940 ft; 0 allowed; §11 item 6).
    pub decel_segment_ft: f64,
    /// Planned acceleration, ft/s² (listing ACCEL 1.75).
    pub accel_ft_s2: f64,
    /// Planned deceleration, ft/s² (listing DECEL 1.75).
    pub decel_ft_s2: f64,
    /// Vertical-law look-ahead, s (listing 32 s, eq 4-1/4-2).
    pub lookahead_s: f64,
    /// Fit tolerance of the final speed change, ft (listing TOLER 800).
    pub tolerance_ft: f64,
    /// Reaction distance of stage 3, ft (listing REACT 2,000).
    pub reaction_distance_ft: f64,
    /// MIMAS speed lines (spec §7.2). Each of the six `vmin_*`/`vmax_*` fields is an optional
    /// override; absent fields come from the base lines — the aircraft file's `[envelope]` in a
    /// closed-loop run ([`ControllerConfig::base_limits`]), else the listing words
    /// ([`SpeedLimits::SEED000_LISTING`]).
    ///
    /// V_min at sea level, ft/s (decoded 261.94).
    pub vmin_sl_ft_s: Option<f64>,
    /// V_min slope, kt per ft (decoded 0.005466).
    pub vmin_slope_kt_per_ft: Option<f64>,
    /// V_max breakpoint altitude, ft (25,000; also eq 4-6's breakpoint).
    pub vmax_breakpoint_ft: Option<f64>,
    /// V_max at the breakpoint, ft/s (decoded 874.19).
    pub vmax_at_breakpoint_ft_s: Option<f64>,
    /// V_max slope below the breakpoint, kt per ft (decoded +0.008932).
    pub vmax_slope_below_kt_per_ft: Option<f64>,
    /// V_max slope above the breakpoint, kt per ft (decoded −0.002399; §11 item 1).
    pub vmax_slope_above_kt_per_ft: Option<f64>,
    /// Ramp-entry altitude of the EPTA/LPTA plans on the ramp (`"listing"` or `"continuous"`;
    /// issue 14).
    pub ramp_entry: RampEntry,
    /// How the bug reaches V_f (`"step"` or `"ramp"`; issue 14). Absent: `"step"` with the
    /// listing ramp entry, `"ramp"` with `ramp_entry = "continuous"`
    /// ([`ControllerConfig::final_change_mode`]).
    pub final_change: Option<FinalChange>,
    /// With `final_change = "ramp"`, the final change begins once EPTA and LPTA are both
    /// within this of the ATA, s (default 0.25 s: under one navigation cycle, 1/3 s, and far
    /// above the ~0.02 s at which the stage-2 search's 0.5-ft/s resolution turns T1 and T2
    /// into noise; the ramp's arrival error is about 0.85 of it in Table 5-3).
    pub window_closed_s: f64,
    /// Bug slew limits (`"off"` or `"listing"`; spec §11 item 15; issue 14).
    pub bug_slew: BugSlew,
    /// Breakpoint speeds in eq 4-6 (`"mimas"` or `"listing-constant"`; §11 item 2).
    pub breakpoint_speeds: BreakpointSpeeds,
    /// Base MIMAS lines under the overrides (not a file field: the closed loop sets it to
    /// the aircraft's envelope). `None`: [`SpeedLimits::SEED000_LISTING`].
    #[serde(skip)]
    pub base_limits: Option<SpeedLimits>,
    /// Exponent of the eq 4-8 weights (2 = squared; 1 = linear fallback; §11 item 3).
    pub command_exponent: f64,
    /// Stage-3 extremes (`"listing"` or `"text"`; §11 item 5).
    pub stage3_extremes: Stage3Extremes,
    /// Stage-2 bisection resolution on the peak shift, ft/s (spec recommendation 0.5).
    pub search_resolution_ft_s: f64,
    /// Optional cap on stage-2 bisection passes (listing: 6). Absent = no cap.
    pub search_max_passes: Option<u32>,
    /// Distance to go (`"straight-line"` or `"along-route"`; §11 item 22).
    pub distance_mode: DistanceMode,
    /// Speed in the look-ahead of eq 4-2 (`"tas"` or `"ground-speed"`).
    pub lookahead_speed: LookaheadSpeed,
    /// Navigation update rate, Hz (listing FORD1: 3).
    pub update_rate_hz: f64,
    /// Largest descent rate ever commanded, ft/min (design proposal: 6,000 = VVI peg, §8.4).
    pub max_descent_rate_ft_min: f64,
    /// Above this altitude the speed bug shows Mach, below it KIAS, ft (listing FDESR 25,000).
    pub cockpit_mach_above_ft: f64,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            profile: ControllerProfile::Listing,
            descent_cot_gamma: 19.078,
            decel_segment_ft: 91_940.0,
            accel_ft_s2: 1.75,
            decel_ft_s2: 1.75,
            lookahead_s: 32.0,
            tolerance_ft: 800.0,
            reaction_distance_ft: 2_000.0,
            vmin_sl_ft_s: None,
            vmin_slope_kt_per_ft: None,
            vmax_breakpoint_ft: None,
            vmax_at_breakpoint_ft_s: None,
            vmax_slope_below_kt_per_ft: None,
            vmax_slope_above_kt_per_ft: None,
            base_limits: None,
            ramp_entry: RampEntry::Listing,
            final_change: None,
            window_closed_s: 0.25,
            bug_slew: BugSlew::Off,
            breakpoint_speeds: BreakpointSpeeds::Mimas,
            command_exponent: 2.0,
            stage3_extremes: Stage3Extremes::Listing,
            search_resolution_ft_s: 0.5,
            search_max_passes: None,
            distance_mode: DistanceMode::StraightLine,
            lookahead_speed: LookaheadSpeed::Tas,
            update_rate_hz: 3.0,
            max_descent_rate_ft_min: 6_000.0,
            cockpit_mach_above_ft: 25_000.0,
        }
    }
}

impl ControllerConfig {
    /// The default (listing) configuration with a named profile.
    pub fn with_profile(profile: ControllerProfile) -> Self {
        Self {
            profile,
            ..Self::default()
        }
    }

    /// Every problem of the configuration (empty = valid).
    pub fn problems(&self) -> Vec<ConfigProblem> {
        let mut p = Vec::new();
        let mut check = |field: &'static str, value: f64, ok: bool, expected: &'static str| {
            if !(value.is_finite() && ok) {
                p.push(ConfigProblem {
                    field,
                    value,
                    expected,
                });
            }
        };
        check(
            "descent_cot_gamma",
            self.descent_cot_gamma,
            self.descent_cot_gamma > 0.0,
            "> 0",
        );
        check(
            "decel_segment_ft",
            self.decel_segment_ft,
            self.decel_segment_ft >= 0.0,
            ">= 0",
        );
        check(
            "accel_ft_s2",
            self.accel_ft_s2,
            self.accel_ft_s2 > 0.0,
            "> 0",
        );
        check(
            "decel_ft_s2",
            self.decel_ft_s2,
            self.decel_ft_s2 > 0.0,
            "> 0",
        );
        check(
            "lookahead_s",
            self.lookahead_s,
            self.lookahead_s > 0.0,
            "> 0",
        );
        check(
            "tolerance_ft",
            self.tolerance_ft,
            self.tolerance_ft >= 0.0,
            ">= 0",
        );
        check(
            "reaction_distance_ft",
            self.reaction_distance_ft,
            self.reaction_distance_ft >= 0.0,
            ">= 0",
        );
        if let Some(v) = self.vmin_sl_ft_s {
            check("vmin_sl_ft_s", v, v > 0.0, "> 0");
        }
        for (name, value) in [
            ("vmin_slope_kt_per_ft", self.vmin_slope_kt_per_ft),
            (
                "vmax_slope_below_kt_per_ft",
                self.vmax_slope_below_kt_per_ft,
            ),
            (
                "vmax_slope_above_kt_per_ft",
                self.vmax_slope_above_kt_per_ft,
            ),
        ] {
            if let Some(v) = value {
                check(name, v, true, "finite");
            }
        }
        if let Some(v) = self.vmax_breakpoint_ft {
            check("vmax_breakpoint_ft", v, v >= 0.0, ">= 0");
        }
        let lines = self.speed_limits();
        let vmax_bp_ft_s = lines.vmax_break_m_s / M_PER_FT;
        check(
            "vmax_at_breakpoint_ft_s",
            vmax_bp_ft_s,
            lines.vmax_break_m_s > lines.vmin_sl_m_s,
            "> vmin_sl_ft_s",
        );
        check(
            "command_exponent",
            self.command_exponent,
            self.command_exponent > 0.0,
            "> 0",
        );
        check(
            "window_closed_s",
            self.window_closed_s,
            self.window_closed_s >= 0.0,
            ">= 0",
        );
        check(
            "search_resolution_ft_s",
            self.search_resolution_ft_s,
            self.search_resolution_ft_s > 0.0,
            "> 0",
        );
        if let Some(n) = self.search_max_passes {
            check("search_max_passes", f64::from(n), n >= 1, ">= 1");
        }
        check(
            "update_rate_hz",
            self.update_rate_hz,
            self.update_rate_hz > 0.0,
            "> 0",
        );
        check(
            "max_descent_rate_ft_min",
            self.max_descent_rate_ft_min,
            self.max_descent_rate_ft_min > 0.0,
            "> 0",
        );
        check(
            "cockpit_mach_above_ft",
            self.cockpit_mach_above_ft,
            true,
            "finite",
        );
        p
    }

    /// `Ok` if valid, else [`NavError::InvalidConfig`] with every problem.
    pub fn validate(&self) -> Result<(), NavError> {
        let problems = self.problems();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(NavError::InvalidConfig { problems })
        }
    }

    /// The MIMAS lines in SI: the base lines with this configuration's overrides.
    pub fn speed_limits(&self) -> SpeedLimits {
        let b = self.base_limits.unwrap_or(SpeedLimits::SEED000_LISTING);
        SpeedLimits {
            vmin_sl_m_s: self.vmin_sl_ft_s.map_or(b.vmin_sl_m_s, |v| v * M_PER_FT),
            vmin_slope_per_s: self
                .vmin_slope_kt_per_ft
                .map_or(b.vmin_slope_per_s, kt_per_ft_to_per_s),
            vmax_break_altitude_m: self
                .vmax_breakpoint_ft
                .map_or(b.vmax_break_altitude_m, |v| v * M_PER_FT),
            vmax_break_m_s: self
                .vmax_at_breakpoint_ft_s
                .map_or(b.vmax_break_m_s, |v| v * M_PER_FT),
            vmax_slope_below_per_s: self
                .vmax_slope_below_kt_per_ft
                .map_or(b.vmax_slope_below_per_s, kt_per_ft_to_per_s),
            vmax_slope_above_per_s: self
                .vmax_slope_above_kt_per_ft
                .map_or(b.vmax_slope_above_per_s, kt_per_ft_to_per_s),
        }
    }

    /// The final-change mode in use: `final_change`, else `Step` with the listing ramp entry
    /// and `Ramp` with the continuous one (so `ramp_entry = "continuous"` alone gives a
    /// command without jumps).
    pub fn final_change_mode(&self) -> FinalChange {
        self.final_change.unwrap_or(match self.ramp_entry {
            RampEntry::Listing => FinalChange::Step,
            RampEntry::Continuous => FinalChange::Ramp,
        })
    }

    /// tan γ of the ramp.
    pub fn tan_gamma(&self) -> f64 {
        1.0 / self.descent_cot_gamma
    }
    /// Deceleration segment length, m.
    pub fn decel_segment_m(&self) -> f64 {
        self.decel_segment_ft * M_PER_FT
    }
    /// Planned acceleration, m/s².
    pub fn accel_m_s2(&self) -> f64 {
        self.accel_ft_s2 * M_PER_FT
    }
    /// Planned deceleration, m/s².
    pub fn decel_m_s2(&self) -> f64 {
        self.decel_ft_s2 * M_PER_FT
    }
    /// Fit tolerance, m.
    pub fn tolerance_m(&self) -> f64 {
        self.tolerance_ft * M_PER_FT
    }
    /// Reaction distance, m.
    pub fn reaction_distance_m(&self) -> f64 {
        self.reaction_distance_ft * M_PER_FT
    }
    /// Stage-2 search resolution, m/s.
    pub fn search_resolution_m_s(&self) -> f64 {
        self.search_resolution_ft_s * M_PER_FT
    }
    /// Navigation period, s.
    pub fn update_period_s(&self) -> f64 {
        1.0 / self.update_rate_hz
    }
    /// Maximum commanded descent rate, m/s.
    pub fn max_descent_rate_m_s(&self) -> f64 {
        self.max_descent_rate_ft_min * M_S_PER_FT_MIN
    }
    /// Mach/KIAS bug switch altitude, m.
    pub fn cockpit_mach_above_m(&self) -> f64 {
        self.cockpit_mach_above_ft * M_PER_FT
    }
    /// The eq 4-6 breakpoint speeds (V_MAX25, V_MIN25), m/s (spec §11 item 2).
    pub fn breakpoint_speeds_m_s(&self) -> (f64, f64) {
        match self.breakpoint_speeds {
            BreakpointSpeeds::Mimas => {
                let l = self.speed_limits();
                let h = l.vmax_break_altitude_m;
                (l.max_tas_m_s(h), l.min_tas_m_s(h))
            }
            // Listing words reset every cycle: 901.25 ft/s (534.0 KTAS), 481.1 ft/s (285.0 KTAS).
            BreakpointSpeeds::ListingConstant => (901.25 * M_PER_FT, 481.1 * M_PER_FT),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        assert!(ControllerConfig::default().validate().is_ok());
    }

    #[test]
    fn validation_reports_every_problem() {
        let c = ControllerConfig {
            accel_ft_s2: 0.0,
            lookahead_s: f64::NAN,
            decel_segment_ft: -1.0,
            ..ControllerConfig::default()
        };
        let fields: Vec<_> = c.problems().iter().map(|p| p.field).collect();
        assert_eq!(fields, ["decel_segment_ft", "accel_ft_s2", "lookahead_s"]);
    }

    #[test]
    fn zero_decel_segment_allowed() {
        let c = ControllerConfig {
            decel_segment_ft: 0.0,
            ..ControllerConfig::default()
        };
        assert!(c.validate().is_ok());
    }
}
