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
//!             airspeed_law = "seed000-linear"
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
use skyward_atmos::AtmosphereModel;
use skyward_batch::RandomInput;
use skyward_core::units::{deg_to_rad, ft_to_m, kt_to_m_s, nmi_to_m};
use skyward_sim::{
    AirspeedLaw, AutopilotGains, PilotImperfections, SimSettings, StepScheme, TrimSpeed,
    G_SEED000_M_S2,
};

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
pub use crate::seed000::fly::ScenarioAircraft as AircraftSection;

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

/// `[sim]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimSection {
    /// Step, s (default 0.02).
    pub dt_s: f64,
    /// Integrator (default `"rk4"`).
    pub integrator: StepScheme,
    /// Atmosphere (default `{ model = "seed000-fast" }`, with the seed's 32.2 ft/s² gravity;
    /// US 1976 uses standard gravity).
    pub atmosphere: AtmosphereModel,
    /// Cockpit CAS ↔ Mach law (default `"seed000-linear"`, eq 3-7).
    pub airspeed_law: AirspeedLaw,
}

impl Default for SimSection {
    fn default() -> Self {
        Self {
            dt_s: 0.02,
            integrator: StepScheme::Rk4,
            atmosphere: AtmosphereModel::Seed000Fast,
            airspeed_law: AirspeedLaw::Seed000Linear,
        }
    }
}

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
                r.in_range("altitude_ft", l.altitude_ft, -1_000.0, 60_000.0);
                r.in_range("speed_kt", l.speed_kt, 0.0, 300.0);
                r.finite("from_deg", l.from_deg);
            });
        }
        let alts: Vec<f64> = layers.iter().map(|l| l.altitude_ft).collect();
        r.strictly_increasing("altitude_ft", &alts);
    });
}

impl Validate for NavScenario {
    fn validate(&self, r: &mut ValidationReport) {
        r.in_range("output_interval_s", self.output_interval_s, 1e-3, 1e4);
        if let Some(t) = self.time_limit_s {
            r.in_range("time_limit_s", t, 1.0, 1e6);
        }
        r.in_range(
            "altitude_capture_ft",
            self.altitude_capture_ft,
            0.0,
            2_000.0,
        );
        if let Some(w) = self.aircraft.weight_lb {
            r.in_range(
                "aircraft.weight_lb",
                w,
                WEIGHT_RANGE_LB.0,
                WEIGHT_RANGE_LB.1,
            );
        }
        let i = &self.initial;
        r.in_range("initial.altitude_ft", i.altitude_ft, 1_000.0, 45_000.0);
        r.in_range("initial.distance_nmi", i.distance_nmi, 1.0, 1_000.0);
        r.finite("initial.heading_deg", i.heading_deg);
        let n = [i.mach.is_some(), i.cas_kt.is_some(), i.tas_kt.is_some()]
            .iter()
            .filter(|p| **p)
            .count();
        if n != 1 {
            r.push(
                "initial",
                "exactly one of mach, cas_kt, tas_kt",
                format!("{n} given"),
            );
        }
        if let Some(m) = i.mach {
            r.in_range("initial.mach", m, 0.1, 0.95);
        }
        if let Some(c) = i.cas_kt {
            r.in_range("initial.cas_kt", c, 100.0, 450.0);
        }
        if let Some(t) = i.tas_kt {
            r.in_range("initial.tas_kt", t, 100.0, 600.0);
        }
        let w = &self.waypoint;
        r.in_range("waypoint.altitude_ft", w.altitude_ft, 0.0, 39_900.0);
        if w.altitude_ft >= i.altitude_ft {
            r.push(
                "waypoint.altitude_ft",
                format!("below initial.altitude_ft ({})", i.altitude_ft),
                w.altitude_ft.to_string(),
            );
        }
        r.in_range("waypoint.cas_kt", w.cas_kt, 100.0, 399.0);
        r.in_range("waypoint.assigned_time_s", w.assigned_time_s, 0.0, 1e5);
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
            r.in_range("wind.along_track_kt", a, -300.0, 300.0);
        }
        if let Some(a) = wind.forecast_along_track_kt {
            r.in_range("wind.forecast_along_track_kt", a, -300.0, 300.0);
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
        for (name, c) in [
            ("errors.position_ft", e.position_ft),
            ("errors.altitude_ft", e.altitude_ft),
            ("errors.airspeed_kt", e.airspeed_kt),
        ] {
            r.nested(name, |r| {
                r.finite("bias", c.bias);
                r.non_negative("sd", c.sd);
            });
        }
        if let Some(p) = &self.pilot {
            r.in_range(
                "pilot.reaction_delay_s",
                p.reaction_delay_s,
                PILOT_DELAY_RANGE_S.0,
                PILOT_DELAY_RANGE_S.1,
            );
            r.non_negative("pilot.speed_dead_band_kt", p.speed_dead_band_kt);
            r.in_range("pilot.display_interval_s", p.display_interval_s, 0.0, 10.0);
        }
        for p in self.controller.problems() {
            r.push(
                &format!("controller.{}", p.field),
                p.expected,
                p.value.to_string(),
            );
        }
        r.check("autopilot", &self.autopilot);
        r.in_range("sim.dt_s", self.sim.dt_s, 1e-3, 0.2);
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
        let speed = crate::seed000::fly::initial_speed(i.mach, i.cas_kt, i.tas_kt)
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
        s.atmosphere = self.sim.atmosphere;
        s.gravity_m_s2 = match self.sim.atmosphere {
            AtmosphereModel::Seed000Fast => G_SEED000_M_S2,
            _ => skyward_core::units::G0_M_S2,
        };
        s.settings = SimSettings {
            dt_s: self.sim.dt_s,
            integrator: self.sim.integrator,
            airspeed_law: self.sim.airspeed_law,
            ..SimSettings::seed000()
        };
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
