//! Free run from a trimmed start with the autopilot holding targets; scenario files.

use std::path::Path;

use serde::Deserialize;
use skyward_aircraft::{Validate, ValidationReport};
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

/// A scenario file (TOML; unit-suffixed imperial fields at the edge, converted once).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Step size, s (default 0.02).
    #[serde(default = "default_dt_s")]
    pub dt_s: f64,
    /// Interval between output samples, s (default 1).
    #[serde(default = "default_output_interval_s")]
    pub output_interval_s: f64,
    /// Integrator (`"rk4"` default, `"seed000"` seed scheme (`"ab2"` accepted), `"euler"`).
    #[serde(default)]
    pub integrator: Option<StepScheme>,
    /// Atmosphere (`{ model = "seed000-fast" }` or `{ model = "us1976", isa_dev_k = 0 }`);
    /// default US 1976.
    #[serde(default)]
    pub atmosphere: Option<AtmosphereModel>,
    /// Aircraft.
    pub aircraft: ScenarioAircraft,
    /// Initial (trimmed, level) condition.
    pub initial: ScenarioInitial,
    /// Autopilot targets.
    pub autopilot: ScenarioAutopilot,
}

fn default_dt_s() -> f64 {
    0.02
}
fn default_output_interval_s() -> f64 {
    1.0
}

/// `[aircraft]` of any scenario file (`b707 fly`, `nav run`): which aircraft, at what weight.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioAircraft {
    /// Aircraft file relative to the scenario file (or absolute), or a bundled name
    /// (`"b707-320b"`) when no such file exists.
    pub file: String,
    /// Gross weight, lb (default: the file's).
    #[serde(default)]
    pub weight_lb: Option<f64>,
}

impl Validate for ScenarioAircraft {
    fn validate(&self, report: &mut ValidationReport) {
        if let Some(w) = self.weight_lb {
            report.in_range("weight_lb", w, 1_000.0, 2_000_000.0);
        }
    }
}

impl ScenarioAircraft {
    /// Loads the aircraft (a path relative to `scenario_dir`, else a bundled name) at the
    /// section's weight.
    ///
    /// # Errors
    /// [`SimError::Data`] if the aircraft file fails to load or validate.
    pub fn load(&self, scenario_dir: &Path) -> Result<JetTransportSim, SimError> {
        let path = scenario_dir.join(&self.file);
        let source = if path.exists() {
            path.display().to_string()
        } else {
            self.file.clone()
        };
        let ac = JetTransportSim::new(skyward_aircraft::load_jet_transport(&source)?);
        Ok(match self.weight_lb {
            Some(w) => ac.with_weight_lb(w),
            None => ac,
        })
    }
}

/// The one initial speed of an `[initial]` table (`mach`, `cas_kt` or `tas_kt`, checked by
/// validation to be exactly one); `None` if none is given.
pub fn initial_speed(
    mach: Option<f64>,
    cas_kt: Option<f64>,
    tas_kt: Option<f64>,
) -> Option<TrimSpeed> {
    match (mach, cas_kt, tas_kt) {
        (Some(m), _, _) => Some(TrimSpeed::Mach(m)),
        (None, Some(c), _) => Some(TrimSpeed::Cas(kt_to_m_s(c))),
        (None, None, Some(t)) => Some(TrimSpeed::Tas(kt_to_m_s(t))),
        _ => None,
    }
}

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

fn exactly_one(report: &mut ValidationReport, field: &str, names: &str, present: &[bool]) {
    let n = present.iter().filter(|p| **p).count();
    if n != 1 {
        report.push(
            field,
            format!("exactly one of {names}"),
            format!("{n} given"),
        );
    }
}

impl Validate for Scenario {
    fn validate(&self, report: &mut ValidationReport) {
        report.in_range("duration_s", self.duration_s, 0.0, 1.0e6);
        report.in_range("dt_s", self.dt_s, 1e-4, 1.0);
        report.in_range(
            "output_interval_s",
            self.output_interval_s,
            self.dt_s,
            1.0e6,
        );
        if let Some(n) = output_samples(self.duration_s, self.output_interval_s) {
            if n > MAX_OUTPUT_SAMPLES as f64 {
                report.push(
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
        report.check("aircraft", &self.aircraft);
        let i = &self.initial;
        report.in_range("initial.altitude_ft", i.altitude_ft, 100.0, 45_000.0);
        exactly_one(
            report,
            "initial",
            "mach, cas_kt, tas_kt",
            &[i.mach.is_some(), i.cas_kt.is_some(), i.tas_kt.is_some()],
        );
        let a = &self.autopilot;
        exactly_one(
            report,
            "autopilot",
            "cas_kt, mach",
            &[a.cas_kt.is_some(), a.mach.is_some()],
        );
        exactly_one(
            report,
            "autopilot",
            "vertical_speed_fpm, altitude_ft",
            &[a.vertical_speed_fpm.is_some(), a.altitude_ft.is_some()],
        );
        report.check("autopilot.gains", &a.gains);
    }
}

impl Scenario {
    /// Settings of the run.
    pub fn settings(&self) -> SimSettings {
        // The seed atmosphere goes with the seed's cockpit CAS law (eq 3-7), as in `b707`.
        let base = match self.atmosphere {
            Some(AtmosphereModel::Seed000Fast) => SimSettings::seed000(),
            _ => SimSettings::default(),
        };
        SimSettings {
            dt_s: self.dt_s,
            integrator: self.integrator.unwrap_or_default(),
            ..base
        }
    }

    /// Environment of the run (calm; seed gravity with the seed atmosphere, else standard).
    pub fn environment(&self) -> Environment {
        match self.atmosphere {
            Some(AtmosphereModel::Seed000Fast) => Environment::seed000(),
            Some(a) => Environment {
                atmosphere: a,
                ..Environment::default()
            },
            None => Environment::default(),
        }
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
