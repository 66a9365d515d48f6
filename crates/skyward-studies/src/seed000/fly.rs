//! Free run from a trimmed start with the autopilot holding targets; scenario files.

use std::path::Path;

use serde::Deserialize;
use skyward_aircraft::{Validate, ValidationReport};
use skyward_data::check;

use crate::scenario::{
    exactly_one, ranges, validate_initial_speed, validate_output_interval, SimSection,
};
use skyward_atmos::AtmosphereModel;
use skyward_core::units::{deg_to_rad, ft_min_to_m_s, ft_to_m, kt_to_m_s};

use skyward_sim::auto_flight::AutoFlight;
use skyward_sim::control::autopilot::{
    AutopilotGains, AutopilotTargets, SpeedTarget, VerticalTarget,
};
use skyward_sim::environment::Environment;
use skyward_sim::error::SimError;
use skyward_sim::models::jet_transport::JetTransportSim;
use skyward_sim::models::jet_transport::TransportModel;
use skyward_sim::step::{SimSettings, StepScheme};
use skyward_sim::trim::{trim, TrimRequest, TrimSpeed};

use crate::sink::{output_samples, RunEnd, Sink, MAX_OUTPUT_SAMPLES};

/// A `b707 fly` scenario file (TOML; unit-suffixed imperial fields at the edge, converted once).
///
/// The shared sections (`[aircraft]`, the initial speed, `[sim]`) and their ranges are
/// [`crate::scenario`]'s. The older top-level `dt_s`, `integrator` and `atmosphere` are still
/// read as a `[sim]` table (not both at once).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Interval between output samples, s (default 1).
    #[serde(default = "default_output_interval_s")]
    pub output_interval_s: f64,
    /// `[sim]`: step, integrator, atmosphere, airspeed law ([`SimSection`] defaults).
    #[serde(default)]
    pub sim: Option<SimSection>,
    /// Step size, s: the older top-level spelling of `sim.dt_s`.
    #[serde(default)]
    pub dt_s: Option<f64>,
    /// Integrator: the older top-level spelling of `sim.integrator`.
    #[serde(default)]
    pub integrator: Option<StepScheme>,
    /// Atmosphere: the older top-level spelling of `sim.atmosphere`.
    #[serde(default)]
    pub atmosphere: Option<AtmosphereModel>,
    /// Aircraft.
    pub aircraft: ScenarioAircraft,
    /// Initial (trimmed, level) condition.
    pub initial: ScenarioInitial,
    /// Autopilot targets.
    pub autopilot: ScenarioAutopilot,
}

fn default_output_interval_s() -> f64 {
    1.0
}

pub use crate::scenario::initial_speed;
/// `[aircraft]` of any scenario file (`b707 fly`, `nav run`): the shared [`AircraftRef`].
pub use crate::scenario::AircraftRef as ScenarioAircraft;

/// `[initial]`: exactly one of `mach`, `cas_kt`, `tas_kt`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioInitial {
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// Mach.
    #[serde(default)]
    pub mach: Option<f64>,
    /// Calibrated airspeed, kt.
    #[serde(default)]
    pub cas_kt: Option<f64>,
    /// True airspeed, kt.
    #[serde(default)]
    pub tas_kt: Option<f64>,
    /// Heading, deg.
    #[serde(default)]
    pub heading_deg: f64,
}

/// `[autopilot]`: exactly one of `cas_kt`/`mach` and one of `vertical_speed_fpm`/`altitude_ft`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioAutopilot {
    /// Speed bug, CAS kt.
    #[serde(default)]
    pub cas_kt: Option<f64>,
    /// Speed bug, Mach.
    #[serde(default)]
    pub mach: Option<f64>,
    /// Vertical-speed bug, ft/min.
    #[serde(default)]
    pub vertical_speed_fpm: Option<f64>,
    /// Altitude hold, ft.
    #[serde(default)]
    pub altitude_ft: Option<f64>,
    /// Heading to hold, deg (absent: the initial heading).
    #[serde(default)]
    pub heading_deg: Option<f64>,
    /// A complete gain set replacing the aircraft file's `[autopilot]` table for this run
    /// (absent: the aircraft's gains). Fields left out of this table take the built-in
    /// defaults, not the aircraft file's values.
    #[serde(default)]
    pub gains: Option<AutopilotGains>,
}

impl Validate for ScenarioInitial {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.altitude_ft, &ranges::ALTITUDE_FT);
        check!(r, within, self.heading_deg, &ranges::HEADING_DEG);
        validate_initial_speed(r, "", self.mach, self.cas_kt, self.tas_kt);
    }
}

impl Validate for ScenarioAutopilot {
    fn validate(&self, r: &mut ValidationReport) {
        exactly_one(
            r,
            "",
            "cas_kt, mach",
            &[self.cas_kt.is_some(), self.mach.is_some()],
        );
        exactly_one(
            r,
            "",
            "vertical_speed_fpm, altitude_ft",
            &[
                self.vertical_speed_fpm.is_some(),
                self.altitude_ft.is_some(),
            ],
        );
        for (name, value, range) in [
            ("cas_kt", self.cas_kt, &ranges::CAS_KT),
            ("mach", self.mach, &ranges::MACH),
            (
                "vertical_speed_fpm",
                self.vertical_speed_fpm,
                &ranges::VERTICAL_SPEED_FPM,
            ),
            ("altitude_ft", self.altitude_ft, &ranges::ALTITUDE_FT),
            ("heading_deg", self.heading_deg, &ranges::HEADING_DEG),
        ] {
            if let Some(v) = value {
                r.within(name, v, range);
            }
        }
        r.check("gains", &self.gains);
    }
}

impl Validate for Scenario {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.duration_s, &ranges::DURATION_S);
        let legacy = self.dt_s.is_some() || self.integrator.is_some() || self.atmosphere.is_some();
        if self.sim.is_some() && legacy {
            r.push(
                "sim",
                "either a [sim] table or the top-level dt_s, integrator, atmosphere",
                "both",
            );
        }
        let sim = self.sim_section();
        let sim_field = if self.sim.is_some() { "sim" } else { "" };
        r.check(sim_field, &sim);
        validate_output_interval(r, self.output_interval_s, sim.dt_s);
        if let Some(n) = output_samples(self.duration_s, self.output_interval_s) {
            if n > MAX_OUTPUT_SAMPLES as f64 {
                r.push(
                    "output_interval_s",
                    format!(
                        "at most {MAX_OUTPUT_SAMPLES} output samples (duration_s / output_interval_s + 1)"
                    ),
                    format!(
                        "{n:.0} samples ({} s every {} s)",
                        self.duration_s, self.output_interval_s
                    ),
                );
            }
        }
        r.check("aircraft", &self.aircraft);
        r.check("initial", &self.initial);
        r.check("autopilot", &self.autopilot);
    }
}

impl Scenario {
    /// The run's `[sim]` section: the table, or the older top-level fields with the
    /// [`SimSection`] defaults for those left out.
    pub fn sim_section(&self) -> SimSection {
        self.sim.unwrap_or_else(|| {
            let d = SimSection::default();
            SimSection {
                dt_s: self.dt_s.unwrap_or(d.dt_s),
                integrator: self.integrator.unwrap_or(d.integrator),
                atmosphere: self.atmosphere.unwrap_or(d.atmosphere),
                airspeed_law: None,
            }
        })
    }

    /// Settings of the run ([`SimSection::settings`]).
    pub fn settings(&self) -> SimSettings {
        self.sim_section().settings()
    }

    /// Environment of the run ([`SimSection::environment`]).
    pub fn environment(&self) -> Environment {
        self.sim_section().environment()
    }

    /// Autopilot targets (SI).
    pub fn targets(&self) -> AutopilotTargets {
        let a = &self.autopilot;
        AutopilotTargets {
            speed: match (a.cas_kt, a.mach) {
                (Some(c), _) => SpeedTarget::Cas(kt_to_m_s(c)),
                (None, Some(m)) => SpeedTarget::Mach(m),
                (None, None) => SpeedTarget::Throttle(0.5),
            },
            vertical: match (a.vertical_speed_fpm, a.altitude_ft) {
                (Some(v), _) => VerticalTarget::VerticalSpeed(ft_min_to_m_s(v)),
                (None, Some(h)) => VerticalTarget::Altitude(ft_to_m(h)),
                (None, None) => VerticalTarget::VerticalSpeed(0.0),
            },
            heading_rad: deg_to_rad(a.heading_deg.unwrap_or(self.initial.heading_deg)),
        }
    }

    /// The initial trim request (level, wings level).
    pub fn trim_request(&self) -> TrimRequest {
        let i = &self.initial;
        let speed = initial_speed(i.mach, i.cas_kt, i.tas_kt).unwrap_or(TrimSpeed::Mach(0.5));
        let mut req = TrimRequest::wings_level(ft_to_m(i.altitude_ft), speed, 0.0);
        req.heading_rad = deg_to_rad(i.heading_deg);
        req
    }

    /// Loads and validates a scenario file.
    ///
    /// # Errors
    /// [`SimError::Data`] with file, line, column and field, or every validation problem.
    pub fn load(path: &Path) -> Result<Self, SimError> {
        Ok(skyward_aircraft::load_toml(path)?)
    }

    /// Parses and validates a scenario from TOML text; `file` names it in error messages.
    ///
    /// # Errors
    /// As [`Scenario::load`].
    pub fn parse(text: &str, file: &str) -> Result<Self, SimError> {
        Ok(skyward_data::parse_toml(text, file)?)
    }

    /// Loads the scenario's aircraft at its weight (see [`ScenarioAircraft::load`]).
    ///
    /// # Errors
    /// [`SimError::Data`] if the aircraft file fails to load or validate.
    pub fn load_aircraft(&self, scenario_dir: &Path) -> Result<JetTransportSim, SimError> {
        self.aircraft.load(scenario_dir)
    }
}

/// One output sample, SI (the CLI writes unit-suffixed CSV columns from these names).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// North, m.
    pub north_m: f64,
    /// East, m.
    pub east_m: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// TAS, m/s.
    pub tas_m_s: f64,
    /// CAS, m/s.
    pub cas_m_s: f64,
    /// Mach.
    pub mach: f64,
    /// Climb rate, m/s.
    pub climb_rate_m_s: f64,
    /// α, rad.
    pub alpha_rad: f64,
    /// β, rad.
    pub beta_rad: f64,
    /// Bank, rad.
    pub roll_rad: f64,
    /// Pitch, rad.
    pub pitch_rad: f64,
    /// Heading, rad.
    pub heading_rad: f64,
    /// Throttle.
    pub throttle_norm: f64,
    /// Elevator, rad.
    pub elevator_rad: f64,
    /// Aileron, rad.
    pub aileron_rad: f64,
    /// Rudder, rad.
    pub rudder_rad: f64,
    /// Spoiler, rad.
    pub spoiler_rad: f64,
}

/// How a run ended: samples delivered, the last of them, and whether it flew the full duration.
#[derive(Debug)]
pub struct FlightRun {
    /// Samples given to the sink, one per output interval (the first at t = 0).
    pub samples: usize,
    /// The last sample given to the sink.
    pub last: Option<Sample>,
    /// [`RunEnd::Completed`] if the full duration was flown, [`RunEnd::Stopped`] if the sink
    /// stopped it, else the error that stopped it (every sample before it was delivered).
    pub outcome: Result<RunEnd, SimError>,
}

impl FlightRun {
    /// Whether the full duration was flown.
    pub fn completed(&self) -> bool {
        matches!(self.outcome, Ok(RunEnd::Completed))
    }
}

/// Flies `scenario` with `model` from a level trim at the initial condition, handing every
/// output sample to `sink` as it is computed (pass `&mut Vec::new()` to keep them). Memory
/// does not grow with the duration; the sink's [`Sink::stop_requested`] is read between steps.
///
/// # Errors
/// Setup errors (trim, settings) are returned directly; errors during the flight end up in
/// [`FlightRun::outcome`] after the samples before them were delivered.
pub fn fly<M: TransportModel + Clone, K: Sink<Sample>>(
    model: &M,
    scenario: &Scenario,
    mut sink: K,
) -> Result<FlightRun, SimError> {
    let env = scenario.environment();
    let settings = scenario.settings();
    let t = trim(model, &env, &settings, &scenario.trim_request())?;
    let gains = scenario
        .autopilot
        .gains
        .unwrap_or_else(|| model.autopilot_gains());
    let mut flight = AutoFlight::from_trim(model.clone(), env, settings, gains, &t)?;
    let targets = scenario.targets();
    let steps = (scenario.duration_s / settings.dt_s).round() as usize;
    let every = ((scenario.output_interval_s / settings.dt_s).round() as usize).max(1);
    let mut run = FlightRun {
        samples: 0,
        last: None,
        outcome: Ok(RunEnd::Completed),
    };
    for i in 0..=steps {
        // One measurement per step, feeding both the sample and the autopilot: the full set
        // when a sample is taken, else the autopilot's lean set (the same control values).
        let sampled = i % every == 0;
        let measured = if sampled {
            flight.sim.measurements()
        } else {
            flight.sim.control_measurements()
        };
        let m = match measured {
            Ok(m) => m,
            Err(e) => {
                run.outcome = Err(e);
                break;
            }
        };
        if sampled {
            let c = flight.sim.applied_controls;
            let s = Sample {
                t_s: m.t_s,
                north_m: m.north_m,
                east_m: m.east_m,
                altitude_m: m.altitude_m,
                tas_m_s: m.tas_m_s,
                cas_m_s: m.cas_m_s,
                mach: m.mach,
                climb_rate_m_s: m.climb_rate_m_s,
                alpha_rad: m.alpha_rad,
                beta_rad: m.beta_rad,
                roll_rad: m.roll_rad,
                pitch_rad: m.pitch_rad,
                heading_rad: m.heading_rad,
                throttle_norm: if i == 0 {
                    t.controls.throttle_norm
                } else {
                    c.throttle_norm
                },
                elevator_rad: if i == 0 {
                    t.controls.elevator_rad
                } else {
                    c.elevator_rad
                },
                aileron_rad: c.aileron_rad,
                rudder_rad: c.rudder_rad,
                spoiler_rad: c.spoiler_rad,
            };
            run.samples += 1;
            run.last = Some(s);
            if sink.sample(&s).is_break() && i < steps {
                run.outcome = Ok(RunEnd::Stopped { t_s: m.t_s });
                break;
            }
        }
        if i == steps {
            break;
        }
        if sink.stop_requested() {
            run.outcome = Ok(RunEnd::Stopped { t_s: m.t_s });
            break;
        }
        if let Err(e) = flight.step_measured(&m, &targets) {
            run.outcome = Err(e);
            break;
        }
    }
    Ok(run)
}
