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
