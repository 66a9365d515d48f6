//! Closed-loop scenario files (TOML, imperial unit-suffixed fields at the edge, SI inside).
//!
//! Loaded with [`skyward_aircraft::parse_toml`] / [`skyward_aircraft::load_toml`]: schema errors
//! name file, line, column and field; [`Validate`] reports every physical problem at once.
//!
//! ```toml
//! output_interval_s = 10.0              # history interval (default 10 s)
//! time_limit_s = 3000.0                 # optional (default: max(ATA, LPTA at start) + 1200 s)
//! [aircraft]  file = "b707-320b"        # bundled name, or a path relative to this file
//!             weight_lb = 225000.0      # optional (default: the file's)
//! [initial]   altitude_ft = 35000.0, tas_kt = 476.4 (exactly one of mach | cas_kt | tas_kt),
//!             distance_nmi = 125.4, heading_deg = 53.1 (optional, default 0)
//! [waypoint]  altitude_ft = 10000.0, cas_kt = 250.0, assigned_time_s = 1320.0
//! [wind]      along_track_kt = -30.0  or  layers = [{altitude_ft, speed_kt, from_deg}, …]
//!             forecast_along_track_kt = 0.0  or  forecast_layers = […]      (optional)
//!             wind_aware = true|false  (optional)
//! [errors]    position_ft = {bias, sd}, altitude_ft = {…}, airspeed_kt = {…}, seed = 0
//! [pilot]     reaction_delay_s, speed_dead_band_kt, display_interval_s  (presence = pilot model)
//! [controller] every ControllerConfig field (listing defaults)
//! [autopilot] optional complete AutopilotGains set (SI; absent = the aircraft file's gains)
//! [sim]       dt_s = 0.02, integrator = "rk4", atmosphere = {model = "seed000-fast"},
//!             airspeed_law (default: follows the atmosphere)   (crate::scenario::SimSection)
//! [random]    runs, seed, wind_error_kt = {sd = 10}, airspeed_noise_kt, position_noise_ft,
//!             pilot_delay_s = {min = 0.5, max = 1.5}, weight_lb = {mean, sd}
//!             (skyward-batch RandomInput tables; the `distribution` tag is optional)
//! ```
//!
//! **Wind decision.** Without a `[wind]` table the air is calm. The *actual* wind is
//! `along_track_kt` (+ tailwind, on the inbound course) or `layers`. The controller is the
//! thesis' (zero wind assumed, TAS for ground speed) unless it is wind-aware; `wind_aware`
//! defaults to `true` when a `forecast_…` field is given and `false` otherwise. A wind-aware
//! controller without a forecast is given the actual wind as a perfect forecast; a forecast
//! with `wind_aware = false` is a validation error (it would be silently unused).

use std::path::Path;

use serde::{Deserialize, Serialize};
use skyward_aircraft::{Validate, ValidationReport};
use skyward_data::format::num;
use skyward_data::{check, Range};

use crate::scenario::{ranges, validate_initial_speed, validate_output_interval};

/// Distance from the start to the waypoint, `[initial] distance_nmi`.
pub const DISTANCE_NMI: Range = Range::new(1.0, 1_000.0, "nmi");
/// `[waypoint] altitude_ft` (below the initial altitude too).
pub const WAYPOINT_ALTITUDE_FT: Range = Range::new(0.0, 39_900.0, "ft");
/// `[waypoint] cas_kt`.
pub const WAYPOINT_CAS_KT: Range = Range::new(100.0, 399.0, "kt");
/// `[waypoint] assigned_time_s`.
pub const ASSIGNED_TIME_S: Range = Range::new(0.0, 100_000.0, "s");
/// Along-track winds (+ tailwind).
pub const ALONG_TRACK_KT: Range = Range::new(-300.0, 300.0, "kt");
/// Wind-layer altitudes.
pub const LAYER_ALTITUDE_FT: Range = Range::new(-1_000.0, 60_000.0, "ft");
/// Wind-layer speeds.
pub const LAYER_SPEED_KT: Range = Range::new(0.0, 300.0, "kt");
/// Direction the wind blows from.
pub const DIRECTION_DEG: Range = Range::new(0.0, 360.0, "deg");
/// Position measurement bias and noise.
pub const POSITION_BIAS_FT: Range = Range::new(-60_000.0, 60_000.0, "ft");
/// Position measurement noise (sd).
pub const POSITION_SD_FT: Range = Range::new(0.0, 60_000.0, "ft");
/// Altitude measurement bias.
pub const ALTITUDE_BIAS_FT: Range = Range::new(-5_000.0, 5_000.0, "ft");
/// Altitude measurement noise (sd).
pub const ALTITUDE_SD_FT: Range = Range::new(0.0, 5_000.0, "ft");
/// Airspeed measurement bias.
pub const AIRSPEED_BIAS_KT: Range = Range::new(-100.0, 100.0, "kt");
/// Airspeed measurement noise (sd).
pub const AIRSPEED_SD_KT: Range = Range::new(0.0, 100.0, "kt");
/// Pilot reaction delay.
pub const REACTION_DELAY_S: Range = Range::new(0.0, 5.0, "s");
/// Pilot speed dead band.
pub const DEAD_BAND_KT: Range = Range::new(0.0, 50.0, "kt");
/// Pilot display update interval.
pub const DISPLAY_INTERVAL_S: Range = Range::new(0.0, 10.0, "s");

/// The physical ranges of the `[controller]` fields (their signs and the V_max > V_min
/// relation are also checked by [`ControllerConfig::problems`]).
struct ControllerRanges<'a>(&'a ControllerConfig);

impl Validate for ControllerRanges<'_> {
    fn validate(&self, r: &mut ValidationReport) {
        let c = self.0;
        check!(r, within, c.descent_cot_gamma, &Range::new(5.0, 60.0, ""));
        check!(
            r,
            within,
            c.decel_segment_ft,
            &Range::new(0.0, 500_000.0, "ft")
        );
        check!(r, within, c.accel_ft_s2, &Range::new(0.1, 20.0, "ft/s²"));
        check!(r, within, c.decel_ft_s2, &Range::new(0.1, 20.0, "ft/s²"));
        check!(r, within, c.lookahead_s, &Range::new(1.0, 600.0, "s"));
        check!(r, within, c.tolerance_ft, &Range::new(0.0, 20_000.0, "ft"));
        check!(
            r,
            within,
            c.reaction_distance_ft,
            &Range::new(0.0, 50_000.0, "ft")
        );
        check!(r, within, c.command_exponent, &Range::new(0.5, 4.0, ""));
        check!(
            r,
            within,
            c.search_resolution_ft_s,
            &Range::new(0.01, 100.0, "ft/s")
        );
        check!(r, within, c.update_rate_hz, &Range::new(0.1, 100.0, "Hz"));
        check!(r, within, c.window_closed_s, &Range::new(0.0, 60.0, "s"));
        check!(
            r,
            within,
            c.max_descent_rate_ft_min,
            &Range::new(500.0, 20_000.0, "ft/min")
        );
        check!(
            r,
            within,
            c.cockpit_mach_above_ft,
            &Range::new(0.0, 45_000.0, "ft")
        );
        let speed = Range::new(10.0, 2_500.0, "ft/s");
        let slope = Range::new(-0.1, 0.1, "kt/ft");
        for (name, value, range) in [
            ("vmin_sl_ft_s", c.vmin_sl_ft_s, &speed),
            ("vmin_slope_kt_per_ft", c.vmin_slope_kt_per_ft, &slope),
            (
                "vmax_breakpoint_ft",
                c.vmax_breakpoint_ft,
                &Range::new(0.0, 100_000.0, "ft"),
            ),
            ("vmax_at_breakpoint_ft_s", c.vmax_at_breakpoint_ft_s, &speed),
            (
                "vmax_slope_below_kt_per_ft",
                c.vmax_slope_below_kt_per_ft,
                &slope,
            ),
            (
                "vmax_slope_above_kt_per_ft",
                c.vmax_slope_above_kt_per_ft,
                &slope,
            ),
            (
                "search_max_passes",
                c.search_max_passes.map(f64::from),
                &Range::new(1.0, 1_000.0, "passes"),
            ),
        ] {
            if let Some(v) = value {
                r.within(name, v, range);
            }
        }
    }
}
use skyward_batch::RandomInput;
use skyward_core::units::{deg_to_rad, ft_to_m, kt_to_m_s, nmi_to_m};
use skyward_sim::{AutopilotGains, PilotImperfections, TrimSpeed};

use crate::seed000::closed_loop::batch::{
    PILOT_DELAY_RANGE_S, WEIGHT_RANGE_LB, WIND_ERROR_RANGE_KT,
};
use crate::seed000::closed_loop::error::ClosedLoopError;
use crate::seed000::closed_loop::setup::{
    ChannelError, ClosedLoopSetup, InitialCondition, MeasurementErrors, WaypointConstraint,
};
use skyward_nav4d::config::ControllerConfig;
use skyward_nav4d::wind::{WindForecast, WindLayer, WindProfile};

/// Thesis test 1A (`examples/nav/test-1a.toml`), embedded for `skyward demo`.
pub const TEST_1A_TOML: &str = include_str!("../../../../../examples/nav/test-1a.toml");

/// A closed-loop scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NavScenario {
    /// History interval, s (default 10).
    #[serde(default = "default_output_interval_s")]
    pub output_interval_s: f64,
    /// Height above the waypoint altitude where the altitude is captured, ft (default 50).
    #[serde(default = "default_capture_ft")]
    pub altitude_capture_ft: f64,
    /// Simulated-time limit of a run, s (default: the later of the ATA and the start
    /// window's LPTA, plus 20 min; a run that has not passed the waypoint by then fails).
    #[serde(default)]
    pub time_limit_s: Option<f64>,
    /// `[aircraft]`.
    pub aircraft: AircraftSection,
    /// `[initial]`.
    pub initial: InitialSection,
    /// `[waypoint]`.
    pub waypoint: WaypointSection,
    /// `[wind]` (default calm).
    #[serde(default)]
    pub wind: WindSection,
    /// `[errors]` (default none).
    #[serde(default)]
    pub errors: ErrorsSection,
    /// `[pilot]`: present = the pilot model around the autopilot.
    #[serde(default)]
    pub pilot: Option<PilotSection>,
    /// `[controller]`: the controller configuration (listing defaults).
    #[serde(default)]
    pub controller: ControllerConfig,
    /// `[autopilot]`: a complete gain set (SI) replacing the aircraft file's `[autopilot]`
    /// table (absent: the aircraft's gains; fields left out take the built-in defaults).
    #[serde(default)]
    pub autopilot: Option<AutopilotGains>,
    /// `[sim]`.
    #[serde(default)]
    pub sim: SimSection,
    /// `[random]` (Monte Carlo inputs).
    #[serde(default)]
    pub random: RandomSection,
}

fn default_output_interval_s() -> f64 {
    10.0
}
fn default_capture_ft() -> f64 {
    50.0
}

/// `[aircraft]`: the same section as every scenario file's.
pub use crate::scenario::AircraftRef as AircraftSection;

/// `[initial]`: exactly one of `mach`, `cas_kt`, `tas_kt`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// Mach.
    #[serde(default)]
    pub mach: Option<f64>,
    /// CAS, kt.
    #[serde(default)]
    pub cas_kt: Option<f64>,
    /// TAS, kt.
    #[serde(default)]
    pub tas_kt: Option<f64>,
    /// Distance to the waypoint, nmi.
    pub distance_nmi: f64,
    /// Heading = inbound course, deg (default 0).
    #[serde(default)]
    pub heading_deg: f64,
}

/// `[waypoint]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSection {
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// CAS (≡ IAS), kt.
    pub cas_kt: f64,
    /// Assigned time of arrival, s on the run's clock (0 at the start).
    pub assigned_time_s: f64,
}

/// One wind layer of a scenario file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LayerSection {
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// Speed, kt (≥ 0).
    pub speed_kt: f64,
    /// Direction the wind blows from, deg true.
    pub from_deg: f64,
}

/// `[wind]`; see the module docs for the forecast decision.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindSection {
    /// Actual along-track wind, kt (+ tailwind).
    #[serde(default)]
    pub along_track_kt: Option<f64>,
    /// Actual wind layers (≤ 8, altitudes increasing).
    #[serde(default)]
    pub layers: Option<Vec<LayerSection>>,
    /// Forecast along-track wind, kt.
    #[serde(default)]
    pub forecast_along_track_kt: Option<f64>,
    /// Forecast layers.
    #[serde(default)]
    pub forecast_layers: Option<Vec<LayerSection>>,
    /// Wind-aware controller (default: whether a forecast is given).
    #[serde(default)]
    pub wind_aware: Option<bool>,
}

/// Bias and noise of one channel, in the unit of the field name.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseSection {
    /// Constant bias.
    #[serde(default)]
    pub bias: f64,
    /// Per-cycle noise standard deviation (≥ 0).
    #[serde(default)]
    pub sd: f64,
}

/// `[errors]`: measurement errors (see [`MeasurementErrors`] for their meaning).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ErrorsSection {
    /// Position, ft (bias along the inbound course toward the fix).
    #[serde(default)]
    pub position_ft: NoiseSection,
    /// Altitude, ft.
    #[serde(default)]
    pub altitude_ft: NoiseSection,
    /// Airspeed, kt.
    #[serde(default)]
    pub airspeed_kt: NoiseSection,
    /// Seed of the noise generator.
    #[serde(default)]
    pub seed: u64,
}

/// `[pilot]`: the §9 imperfections (defaults: 1 s, ±2 kt, 1/3 s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PilotSection {
    /// Reaction delay, s.
    pub reaction_delay_s: f64,
    /// Speed dead band, kt.
    pub speed_dead_band_kt: f64,
    /// Display update interval, s.
    pub display_interval_s: f64,
}

impl Default for PilotSection {
    fn default() -> Self {
        let p = PilotImperfections::default();
        Self {
            reaction_delay_s: p.reaction_delay_s,
            speed_dead_band_kt: p.speed_dead_band_m_s / kt_to_m_s(1.0),
            display_interval_s: p.display_interval_s,
        }
    }
}

/// `[sim]`: the section every scenario file shares ([`crate::scenario::SimSection`]).
pub use crate::scenario::SimSection;

/// `[random]`: inputs drawn once per Monte Carlo run (skyward-batch `RandomInput`).
///
/// `wind_error_kt` is added to the actual along-track wind (to every layer, along the course);
/// `airspeed_noise_kt` and `position_noise_ft` are the per-cycle measurement error
/// distributions (normal only: mean = extra bias, sd = extra noise, combined with `[errors]`);
/// `pilot_delay_s` replaces the pilot's reaction delay (implies the pilot model);
/// `weight_lb` replaces the gross weight.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomSection {
    /// Number of runs (default 100).
    #[serde(default)]
    pub runs: Option<usize>,
    /// Batch seed (default 0).
    #[serde(default)]
    pub seed: Option<u64>,
    /// Along-track wind error, kt.
    #[serde(default)]
    pub wind_error_kt: Option<RandomInput>,
    /// Airspeed measurement error, kt (normal).
    #[serde(default)]
    pub airspeed_noise_kt: Option<RandomInput>,
    /// Position measurement error, ft (normal).
    #[serde(default)]
    pub position_noise_ft: Option<RandomInput>,
    /// Pilot reaction delay, s.
    #[serde(default)]
    pub pilot_delay_s: Option<RandomInput>,
    /// Gross weight, lb.
    #[serde(default)]
    pub weight_lb: Option<RandomInput>,
}

impl RandomSection {
    /// Whether any input is random.
    pub fn is_empty(&self) -> bool {
        self.wind_error_kt.is_none()
            && self.airspeed_noise_kt.is_none()
            && self.position_noise_ft.is_none()
            && self.pilot_delay_s.is_none()
            && self.weight_lb.is_none()
    }
}

fn layers_problems(report: &mut ValidationReport, field: &str, layers: &[LayerSection]) {
    if layers.is_empty() || layers.len() > skyward_sim::MAX_WIND_LAYERS {
        report.push(field, "1 to 8 layers", layers.len().to_string());
    }
    report.nested(field, |r| {
        for (i, l) in layers.iter().enumerate() {
            r.nested(&format!("[{i}]"), |r| {
                r.within("altitude_ft", l.altitude_ft, &LAYER_ALTITUDE_FT);
                r.within("speed_kt", l.speed_kt, &LAYER_SPEED_KT);
                r.within("from_deg", l.from_deg, &DIRECTION_DEG);
            });
        }
        // Ordering is reported at the offending layer, so the message carries its line.
        for i in 1..layers.len() {
            let (prev, this) = (layers[i - 1].altitude_ft, layers[i].altitude_ft);
            if prev.is_finite() && this.is_finite() && this <= prev {
                r.push(
                    &format!("[{i}].altitude_ft"),
                    "layer altitudes increasing",
                    format!("{} after {}", num(this), num(prev)),
                );
            }
        }
    });
}

impl Validate for NavScenario {
    fn validate(&self, r: &mut ValidationReport) {
        validate_output_interval(r, self.output_interval_s, self.sim.dt_s);
        if let Some(t) = self.time_limit_s {
            r.in_range("time_limit_s", t, 1.0, 1e6);
        }
        r.in_range(
            "altitude_capture_ft",
            self.altitude_capture_ft,
            0.0,
            2_000.0,
        );
        r.check("aircraft", &self.aircraft);
        let i = &self.initial;
        r.nested("initial", |r| {
            check!(r, within, i.altitude_ft, &ranges::ALTITUDE_FT);
            check!(r, within, i.distance_nmi, &DISTANCE_NMI);
            check!(r, within, i.heading_deg, &ranges::HEADING_DEG);
        });
        validate_initial_speed(r, "initial", i.mach, i.cas_kt, i.tas_kt);
        let w = &self.waypoint;
        r.within("waypoint.altitude_ft", w.altitude_ft, &WAYPOINT_ALTITUDE_FT);
        if w.altitude_ft >= i.altitude_ft {
            r.push(
                "waypoint.altitude_ft",
                format!("below initial.altitude_ft ({})", i.altitude_ft),
                w.altitude_ft.to_string(),
            );
        }
        r.within("waypoint.cas_kt", w.cas_kt, &WAYPOINT_CAS_KT);
        r.within(
            "waypoint.assigned_time_s",
            w.assigned_time_s,
            &ASSIGNED_TIME_S,
        );
        let wind = &self.wind;
        if wind.along_track_kt.is_some() && wind.layers.is_some() {
            r.push("wind", "at most one of along_track_kt, layers", "both");
        }
        if wind.forecast_along_track_kt.is_some() && wind.forecast_layers.is_some() {
            r.push(
                "wind",
                "at most one of forecast_along_track_kt, forecast_layers",
                "both",
            );
        }
        if let Some(a) = wind.along_track_kt {
            r.within("wind.along_track_kt", a, &ALONG_TRACK_KT);
        }
        if let Some(a) = wind.forecast_along_track_kt {
            r.within("wind.forecast_along_track_kt", a, &ALONG_TRACK_KT);
        }
        if let Some(l) = &wind.layers {
            layers_problems(r, "wind.layers", l);
        }
        if let Some(l) = &wind.forecast_layers {
            layers_problems(r, "wind.forecast_layers", l);
        }
        let has_forecast = wind.forecast_along_track_kt.is_some() || wind.forecast_layers.is_some();
        if has_forecast && wind.wind_aware == Some(false) {
            r.push(
                "wind.wind_aware",
                "true (or absent) when a forecast is given",
                "false",
            );
        }
        let e = &self.errors;
        for (name, c, bias, sd) in [
            (
                "errors.position_ft",
                e.position_ft,
                &POSITION_BIAS_FT,
                &POSITION_SD_FT,
            ),
            (
                "errors.altitude_ft",
                e.altitude_ft,
                &ALTITUDE_BIAS_FT,
                &ALTITUDE_SD_FT,
            ),
            (
                "errors.airspeed_kt",
                e.airspeed_kt,
                &AIRSPEED_BIAS_KT,
                &AIRSPEED_SD_KT,
            ),
        ] {
            r.nested(name, |r| {
                r.within("bias", c.bias, bias);
                r.within("sd", c.sd, sd);
            });
        }
        if let Some(p) = &self.pilot {
            r.nested("pilot", |r| {
                check!(r, within, p.reaction_delay_s, &REACTION_DELAY_S);
                check!(r, within, p.speed_dead_band_kt, &DEAD_BAND_KT);
                check!(r, within, p.display_interval_s, &DISPLAY_INTERVAL_S);
            });
        }
        r.check("controller", &ControllerRanges(&self.controller));
        // The relation the ranges cannot see: V_max above V_min at the breakpoint.
        for p in self
            .controller
            .problems()
            .into_iter()
            .filter(|p| p.field == "vmax_at_breakpoint_ft_s")
        {
            r.push(
                &format!("controller.{}", p.field),
                p.expected,
                p.value.to_string(),
            );
        }
        r.check("autopilot", &self.autopilot);
        r.check("sim", &self.sim);
        let rs = &self.random;
        if let Some(n) = rs.runs {
            r.in_range("random.runs", n as f64, 1.0, 1e6);
        }
        for (name, v) in [
            ("random.wind_error_kt", rs.wind_error_kt),
            ("random.airspeed_noise_kt", rs.airspeed_noise_kt),
            ("random.position_noise_ft", rs.position_noise_ft),
            ("random.pilot_delay_s", rs.pilot_delay_s),
            ("random.weight_lb", rs.weight_lb),
        ] {
            if let Some(v) = v {
                r.check(name, &v);
            }
        }
        for (name, v, (min, max)) in [
            (
                "random.wind_error_kt",
                rs.wind_error_kt,
                WIND_ERROR_RANGE_KT,
            ),
            (
                "random.pilot_delay_s",
                rs.pilot_delay_s,
                PILOT_DELAY_RANGE_S,
            ),
            ("random.weight_lb", rs.weight_lb, WEIGHT_RANGE_LB),
        ] {
            if let Some(v) = v.filter(|v| v.sampler().is_ok()) {
                let (low, high) = v.likely_range();
                if v.check_range(min, max).is_err() {
                    r.push(
                        name,
                        format!("likely draws (mean ± 4 sd, or min…max) within {min}…{max}"),
                        format!("{low}…{high}"),
                    );
                }
            }
        }
        for (name, v) in [
            ("random.airspeed_noise_kt", rs.airspeed_noise_kt),
            ("random.position_noise_ft", rs.position_noise_ft),
        ] {
            if let Some(RandomInput::Uniform(_)) = v {
                r.push(
                    name,
                    "distribution = \"normal\" (a per-cycle noise)",
                    "uniform",
                );
            }
        }
    }
}

fn profile(layers: &[LayerSection]) -> Result<WindForecast, ClosedLoopError> {
    Ok(WindForecast::Layers(WindProfile::new(
        layers
            .iter()
            .map(|l| WindLayer {
                altitude_m: ft_to_m(l.altitude_ft),
                speed_m_s: kt_to_m_s(l.speed_kt),
                from_rad: deg_to_rad(l.from_deg),
            })
            .collect(),
    )?))
}

impl NavScenario {
    /// Parses and validates scenario text; `file` names it in errors.
    ///
    /// # Errors
    /// [`ClosedLoopError::Data`] with file, line, column and field, or every problem at once.
    pub fn parse(text: &str, file: &str) -> Result<Self, ClosedLoopError> {
        Ok(skyward_aircraft::parse_toml(text, file)?)
    }

    /// Loads and validates a scenario file.
    ///
    /// # Errors
    /// As [`NavScenario::parse`], or [`skyward_aircraft::DataError::Io`].
    pub fn load(path: &Path) -> Result<Self, ClosedLoopError> {
        Ok(skyward_aircraft::load_toml(path)?)
    }

    /// The actual wind.
    pub fn actual_wind(&self) -> Result<WindForecast, ClosedLoopError> {
        match (&self.wind.along_track_kt, &self.wind.layers) {
            (Some(a), _) => Ok(WindForecast::AlongTrack {
                speed_m_s: kt_to_m_s(*a),
            }),
            (None, Some(l)) => profile(l),
            (None, None) => Ok(WindForecast::None),
        }
    }

    /// The forecast given to the controller, and whether it is wind-aware.
    pub fn forecast(&self) -> Result<(WindForecast, bool), ClosedLoopError> {
        let w = &self.wind;
        let given = match (&w.forecast_along_track_kt, &w.forecast_layers) {
            (Some(a), _) => Some(WindForecast::AlongTrack {
                speed_m_s: kt_to_m_s(*a),
            }),
            (None, Some(l)) => Some(profile(l)?),
            (None, None) => None,
        };
        let aware = w.wind_aware.unwrap_or(given.is_some());
        Ok(match (aware, given) {
            (true, Some(f)) => (f, true),
            (true, None) => (self.actual_wind()?, true),
            (false, _) => (WindForecast::None, false),
        })
    }

    /// The SI setup; the aircraft is loaded relative to `scenario_dir` (or by bundled name).
    ///
    /// # Errors
    /// [`ClosedLoopError::Data`] if the aircraft cannot be loaded; wind errors.
    pub fn setup(&self, scenario_dir: &Path) -> Result<ClosedLoopSetup, ClosedLoopError> {
        let aircraft = self.aircraft.load(scenario_dir)?;
        let i = &self.initial;
        let speed = crate::scenario::initial_speed(i.mach, i.cas_kt, i.tas_kt)
            .unwrap_or(TrimSpeed::Mach(0.8));
        let initial = InitialCondition {
            altitude_m: ft_to_m(i.altitude_ft),
            speed,
            distance_m: nmi_to_m(i.distance_nmi),
            heading_rad: deg_to_rad(i.heading_deg),
        };
        let waypoint = WaypointConstraint {
            altitude_m: ft_to_m(self.waypoint.altitude_ft),
            cas_m_s: kt_to_m_s(self.waypoint.cas_kt),
            ata_s: self.waypoint.assigned_time_s,
        };
        let mut s = ClosedLoopSetup::seed000(aircraft, initial, waypoint);
        let env = self.sim.environment();
        s.atmosphere = env.atmosphere;
        s.gravity_m_s2 = env.gravity_m_s2;
        s.settings = self.sim.settings();
        if let Some(g) = self.autopilot {
            s.gains = g;
        }
        s.pilot = self.pilot.map(|p| PilotImperfections {
            reaction_delay_s: p.reaction_delay_s,
            speed_dead_band_m_s: kt_to_m_s(p.speed_dead_band_kt),
            display_interval_s: p.display_interval_s,
        });
        s.controller = self.controller.clone();
        s.actual_wind = self.actual_wind()?;
        let (forecast, aware) = self.forecast()?;
        s.forecast_wind = forecast;
        s.wind_aware = aware;
        let e = &self.errors;
        let ch = |n: NoiseSection, k: f64| ChannelError {
            bias: n.bias * k,
            sd: n.sd * k,
        };
        s.errors = MeasurementErrors {
            position_m: ch(e.position_ft, ft_to_m(1.0)),
            altitude_m: ch(e.altitude_ft, ft_to_m(1.0)),
            airspeed_m_s: ch(e.airspeed_kt, kt_to_m_s(1.0)),
        };
        s.noise_seed = e.seed;
        s.output_interval_s = self.output_interval_s;
        s.time_limit_s = self.time_limit_s;
        s.altitude_capture_m = ft_to_m(self.altitude_capture_ft);
        Ok(s)
    }
}
