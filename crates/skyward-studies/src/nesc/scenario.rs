//! A check-case scenario file (`examples/nesc/case-NN.toml`): vehicle files, earth, gravity,
//! atmosphere, wind, initial geodetic position, NED velocity, Euler angles, body rates and
//! their frame, duration, step and output interval ([`NescScenario`]). Read with
//! skyward-data (file:line:column:field errors; every physical problem in one report) and
//! turned into a rotating-earth simulation ([`NescScenario::setup`]).
//!
//! ```toml
//! title = "Dropped sphere over the rotating ellipsoid, no wind"
//! case = 6                              # NESC case number (its reference data), optional
//!
//! [vehicle]                             # DAVE-ML files, relative to this file
//! aero = "../../data/nesc/models/cannonball_aero.dml"
//! inertia = "../../data/nesc/models/cannonball_inertia.dml"
//! override_outputs = { CD = 0.0 }       # optional: fix aero outputs (varID or AIAA name)
//!
//! [earth]
//! shape = "wgs84"                       # "wgs84" | "sphere" (radius_m, default 6,371,007.1809) | "flat"
//! rotating = true                       # at ω_E = 7.292115e-5 rad/s
//! gravitation = "j2"                    # "j2" | "point-mass" | "uniform" (gravity_m_s2, default 9.80665)
//!
//! atmosphere = { model = "us1976" }     # optional (default), at the geodetic altitude
//! [wind]                                # optional: kind = "calm" (default) | "constant" | "layers"
//! kind = "constant"
//! velocity_ned_ft_s = [0.0, 20.0, 0.0]  # toward which the air moves (20 ft/s from the west)
//!
//! [initial]
//! latitude_deg = 0.0                    # geodetic
//! longitude_deg = 0.0
//! altitude_ft = 30000.0                 # above the ellipsoid (sphere, ground)
//! velocity_ned_ft_s = [0.0, 0.0, 0.0]   # relative to the earth
//! yaw_deg = 0.0                         # 3-2-1 Euler angles relative to NED
//! pitch_deg = 0.0
//! roll_deg = 0.0
//! rates_deg_s = [0.0, 0.0, 0.0]         # p, q, r, body axes
//! rates_wrt = "eci"                     # "eci" (inertial) | "earth"
//!
//! [run]
//! duration_s = 30.0
//! dt_s = 0.01                           # RK4 step; must divide output_interval_s
//! output_interval_s = 0.1               # optional (default 0.1 s)
//! ```
//!
//! A `layers` wind: `layers = [{ altitude_ft = 0.0, velocity_ne_ft_s = [0.0, -20.0] }, …]`
//! (up to 8, lowest first; linear in the geodetic altitude between layers, held beyond).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::Vector3;
use serde::Deserialize;
use skyward_atmos::AtmosphereModel;
use skyward_core::rotation::EulerAngles;
use skyward_core::units::{G0_M_S2, M_PER_FT};
use skyward_data::{check, Range, Validate, ValidationReport};
use skyward_earth::constants::{OMEGA_EARTH_RAD_S, SPHERE_RADIUS_M};
use skyward_earth::{EarthModel, EarthShape, Geodetic, Gravitation};
use skyward_sim::{
    EarthEnvironment, EarthInitial, EarthSixDof, EarthState, InitialRates, SimSettings, SimSetup,
    Wind, WindLayerNed, MAX_WIND_LAYERS,
};

use crate::nesc::error::NescError;
use crate::nesc::vehicle::DamlVehicle;

/// The physical ranges of a check-case scenario's fields.
pub mod ranges {
    use skyward_data::Range;
    /// Geodetic latitude.
    pub const LATITUDE_DEG: Range = Range::new(-90.0, 90.0, "deg");
    /// Longitude.
    pub const LONGITUDE_DEG: Range = Range::new(-180.0, 180.0, "deg");
    /// Initial altitude: −1 km … 100 km (the geodesy's tested range).
    pub const ALTITUDE_FT: Range = Range::new(-3_280.0, 328_000.0, "ft");
    /// Each initial velocity component.
    pub const VELOCITY_FT_S: Range = Range::new(-30_000.0, 30_000.0, "ft/s");
    /// Yaw and roll.
    pub const ANGLE_DEG: Range = Range::new(-360.0, 360.0, "deg");
    /// Pitch.
    pub const PITCH_DEG: Range = Range::new(-90.0, 90.0, "deg");
    /// Each body rate.
    pub const RATE_DEG_S: Range = Range::new(-3_600.0, 3_600.0, "deg/s");
    /// Integration step.
    pub const DT_S: Range = Range::new(1e-4, 0.1, "s");
    /// Duration.
    pub const DURATION_S: Range = Range::new(0.0, 86_400.0, "s");
    /// Output interval.
    pub const OUTPUT_INTERVAL_S: Range = Range::new(1e-4, 86_400.0, "s");
    /// Sphere radius.
    pub const RADIUS_M: Range = Range::new(1.0e6, 1.0e8, "m");
    /// Uniform gravity.
    pub const GRAVITY_M_S2: Range = Range::new(0.0, 100.0, "m/s²");
    /// Wind component.
    pub const WIND_FT_S: Range = Range::new(-1_000.0, 1_000.0, "ft/s");
}
use ranges::*;

/// A check-case scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NescScenario {
    /// What the case verifies.
    pub title: String,
    /// The NESC case number (names its reference data), if any.
    #[serde(default)]
    pub case: Option<u32>,
    /// The vehicle.
    pub vehicle: VehicleSection,
    /// The earth.
    pub earth: EarthSection,
    /// Atmosphere (default US 1976 standard day).
    #[serde(default = "us1976")]
    pub atmosphere: AtmosphereModel,
    /// Wind (default calm).
    #[serde(default)]
    pub wind: WindSection,
    /// Initial condition.
    pub initial: InitialSection,
    /// Duration, step, output interval.
    pub run: RunSection,
}

fn us1976() -> AtmosphereModel {
    AtmosphereModel::Us1976 { isa_dev_k: 0.0 }
}

/// `[vehicle]`: the DAVE-ML files.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// Aerodynamic model (relative to the scenario file, or absolute).
    pub aero: String,
    /// Mass-properties model.
    pub inertia: String,
    /// Aero outputs fixed at values (varID or AIAA name → value in the file's units).
    #[serde(default)]
    pub override_outputs: BTreeMap<String, f64>,
}

/// Earth shape names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShapeName {
    /// WGS-84 ellipsoid.
    Wgs84,
    /// Sphere (`radius_m`).
    Sphere,
    /// Flat ground.
    Flat,
}

/// Gravitation names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GravitationName {
    /// Point mass plus J2.
    J2,
    /// Point mass.
    PointMass,
    /// Uniform along the local down (`gravity_m_s2`).
    Uniform,
}

/// `[earth]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EarthSection {
    /// Shape.
    pub shape: ShapeName,
    /// Sphere radius, m (sphere only; default 6,371,007.1809 m).
    #[serde(default)]
    pub radius_m: Option<f64>,
    /// Rotating at ω_E = 7.292115e-5 rad/s.
    pub rotating: bool,
    /// Gravitation.
    pub gravitation: GravitationName,
    /// Uniform gravity, m/s² (uniform only; default 9.80665).
    #[serde(default)]
    pub gravity_m_s2: Option<f64>,
}

/// Wind kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum WindKind {
    /// No wind.
    #[default]
    Calm,
    /// Steady, uniform (`velocity_ned_ft_s`).
    Constant,
    /// By altitude (`layers`).
    Layers,
}

/// One wind layer.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindLayerSection {
    /// Geodetic altitude, ft.
    pub altitude_ft: f64,
    /// (north, east) wind, ft/s.
    pub velocity_ne_ft_s: [f64; 2],
}

/// `[wind]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct WindSection {
    /// Kind.
    #[serde(default)]
    pub kind: WindKind,
    /// Constant wind, NED, ft/s (toward which the air moves).
    #[serde(default)]
    pub velocity_ned_ft_s: Option<[f64; 3]>,
    /// Layers, lowest first.
    #[serde(default)]
    pub layers: Vec<WindLayerSection>,
}

/// Frame of the initial body rates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RatesFrame {
    /// Relative to ECI.
    Eci,
    /// Relative to the earth.
    Earth,
}

/// `[initial]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// Geodetic latitude, deg.
    pub latitude_deg: f64,
    /// Longitude, deg.
    pub longitude_deg: f64,
    /// Altitude above the reference surface, ft.
    pub altitude_ft: f64,
    /// Earth-relative velocity (north, east, down), ft/s.
    pub velocity_ned_ft_s: [f64; 3],
    /// ψ, deg.
    pub yaw_deg: f64,
    /// θ, deg.
    pub pitch_deg: f64,
    /// φ, deg.
    pub roll_deg: f64,
    /// p, q, r, deg/s, body axes.
    pub rates_deg_s: [f64; 3],
    /// Frame the rates are relative to.
    pub rates_wrt: RatesFrame,
}

fn default_output_interval_s() -> f64 {
    0.1
}

/// `[run]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// Simulated duration, s.
    pub duration_s: f64,
    /// RK4 step, s.
    pub dt_s: f64,
    /// Interval between output samples, s (a whole number of steps).
    #[serde(default = "default_output_interval_s")]
    pub output_interval_s: f64,
}

impl Validate for NescScenario {
    fn validate(&self, r: &mut ValidationReport) {
        if self.title.trim().is_empty() {
            r.push("title", "a description", "\"\"");
        }
        if let Some(c) = self.case {
            if !(1..=99).contains(&c) {
                r.push("case", "a case number 1…99", c.to_string());
            }
        }
        r.nested("vehicle", |r| {
            for (name, v) in [
                ("aero", &self.vehicle.aero),
                ("inertia", &self.vehicle.inertia),
            ] {
                if v.trim().is_empty() {
                    r.push(name, "a DAVE-ML file", "\"\"");
                }
            }
            for (k, v) in &self.vehicle.override_outputs {
                if !v.is_finite() {
                    r.push(
                        &format!("override_outputs.{k}"),
                        "a finite value",
                        v.to_string(),
                    );
                }
            }
        });
        r.nested("earth", |r| self.earth.validate(r));
        if let AtmosphereModel::Us1976 { isa_dev_k } = self.atmosphere {
            r.within(
                "atmosphere.isa_dev_k",
                isa_dev_k,
                &Range::new(-80.0, 60.0, "K"),
            );
        }
        r.nested("wind", |r| self.wind.validate(r));
        r.nested("initial", |r| self.initial.validate(r));
        r.nested("run", |r| self.run.validate(r));
    }
}

impl Validate for EarthSection {
    fn validate(&self, r: &mut ValidationReport) {
        match self.shape {
            ShapeName::Sphere => {
                if let Some(radius) = self.radius_m {
                    r.within("radius_m", radius, &RADIUS_M);
                }
            }
            _ if self.radius_m.is_some() => {
                r.push("radius_m", "only with shape = \"sphere\"", "a radius")
            }
            _ => {}
        }
        if self.shape == ShapeName::Flat {
            if self.rotating {
                r.push("rotating", "false on a flat earth", "true");
            }
            if self.gravitation != GravitationName::Uniform {
                r.push(
                    "gravitation",
                    "\"uniform\" on a flat earth",
                    format!("{:?}", self.gravitation).to_lowercase(),
                );
            }
        }
        match (self.gravitation, self.gravity_m_s2) {
            (GravitationName::Uniform, Some(g)) => r.within("gravity_m_s2", g, &GRAVITY_M_S2),
            (_, Some(_)) => r.push(
                "gravity_m_s2",
                "only with gravitation = \"uniform\"",
                "a value",
            ),
            _ => {}
        }
    }
}

impl Validate for WindSection {
    fn validate(&self, r: &mut ValidationReport) {
        match self.kind {
            WindKind::Calm => {
                if self.velocity_ned_ft_s.is_some() || !self.layers.is_empty() {
                    r.push(
                        "kind",
                        "\"constant\" or \"layers\" when a wind is given",
                        "\"calm\"",
                    );
                }
            }
            WindKind::Constant => match self.velocity_ned_ft_s {
                None => r.push(
                    "velocity_ned_ft_s",
                    "the wind (north, east, down) in ft/s",
                    "nothing",
                ),
                Some(v) => {
                    for (i, c) in v.iter().enumerate() {
                        r.within(&format!("velocity_ned_ft_s[{i}]"), *c, &WIND_FT_S);
                    }
                }
            },
            WindKind::Layers => {
                if self.layers.is_empty() || self.layers.len() > MAX_WIND_LAYERS {
                    r.push("layers", "1 to 8 layers", self.layers.len().to_string());
                }
                for (i, l) in self.layers.iter().enumerate() {
                    r.within(
                        &format!("layers[{i}].altitude_ft"),
                        l.altitude_ft,
                        &ALTITUDE_FT,
                    );
                    for (k, c) in l.velocity_ne_ft_s.iter().enumerate() {
                        r.within(
                            &format!("layers[{i}].velocity_ne_ft_s[{k}]"),
                            *c,
                            &WIND_FT_S,
                        );
                    }
                    if i > 0 && l.altitude_ft <= self.layers[i - 1].altitude_ft {
                        r.push(
                            &format!("layers[{i}].altitude_ft"),
                            "above the layer before",
                            skyward_data::format::num(l.altitude_ft),
                        );
                    }
                }
            }
        }
    }
}

impl Validate for InitialSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.latitude_deg, &LATITUDE_DEG);
        check!(r, within, self.longitude_deg, &LONGITUDE_DEG);
        check!(r, within, self.altitude_ft, &ALTITUDE_FT);
        for (i, v) in self.velocity_ned_ft_s.iter().enumerate() {
            r.within(&format!("velocity_ned_ft_s[{i}]"), *v, &VELOCITY_FT_S);
        }
        check!(r, within, self.yaw_deg, &ANGLE_DEG);
        check!(r, within, self.pitch_deg, &PITCH_DEG);
        check!(r, within, self.roll_deg, &ANGLE_DEG);
        for (i, v) in self.rates_deg_s.iter().enumerate() {
            r.within(&format!("rates_deg_s[{i}]"), *v, &RATE_DEG_S);
        }
    }
}

impl Validate for RunSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.duration_s, &DURATION_S);
        check!(r, within, self.dt_s, &DT_S);
        check!(r, within, self.output_interval_s, &OUTPUT_INTERVAL_S);
        if DT_S.contains(self.dt_s) && OUTPUT_INTERVAL_S.contains(self.output_interval_s) {
            let n = self.output_interval_s / self.dt_s;
            if (n - n.round()).abs() > 1e-9 * n.max(1.0) || n.round() < 1.0 {
                r.push(
                    "output_interval_s",
                    format!(
                        "a whole number of steps of dt_s = {} s",
                        skyward_data::format::num(self.dt_s)
                    ),
                    skyward_data::format::num(self.output_interval_s),
                );
            }
        }
    }
}

/// A scenario ready to run: the simulation setup and its initial state.
#[derive(Debug, Clone)]
pub struct NescSetup {
    /// The scenario as read.
    pub scenario: NescScenario,
    /// Dynamics and settings.
    pub setup: Arc<SimSetup<EarthSixDof<DamlVehicle>>>,
    /// State at t = 0.
    pub initial_state: EarthState,
}

impl NescScenario {
    /// Reads and validates a scenario file.
    ///
    /// # Errors
    /// [`NescError::Data`] with file, line, column and field.
    pub fn load(path: &Path) -> Result<Self, NescError> {
        Ok(skyward_data::load_toml(path)?)
    }

    /// Parses and validates scenario text (`file` names it in errors).
    ///
    /// # Errors
    /// As [`NescScenario::load`].
    pub fn parse(text: &str, file: &str) -> Result<Self, NescError> {
        Ok(skyward_data::parse_toml(text, file)?)
    }

    /// The earth model of `[earth]`, with the initial point as the flat earth's origin.
    pub fn earth_model(&self) -> EarthModel {
        let e = &self.earth;
        let shape = match e.shape {
            ShapeName::Wgs84 => EarthShape::WGS84,
            ShapeName::Sphere => EarthShape::Sphere {
                radius_m: e.radius_m.unwrap_or(SPHERE_RADIUS_M),
            },
            ShapeName::Flat => EarthShape::Flat {
                origin_latitude_rad: self.initial.latitude_deg.to_radians(),
                origin_longitude_rad: self.initial.longitude_deg.to_radians(),
            },
        };
        let gravitation = match e.gravitation {
            GravitationName::J2 => Gravitation::J2_WGS84,
            GravitationName::PointMass => Gravitation::POINT_MASS,
            GravitationName::Uniform => Gravitation::Uniform {
                g_m_s2: e.gravity_m_s2.unwrap_or(G0_M_S2),
            },
        };
        EarthModel {
            shape,
            omega_rad_s: if e.rotating { OMEGA_EARTH_RAD_S } else { 0.0 },
            gravitation,
        }
    }

    /// The wind of `[wind]`, SI.
    ///
    /// # Errors
    /// Layers the simulator rejects (validated before, so not expected).
    pub fn wind(&self) -> Result<Wind, NescError> {
        Ok(match self.wind.kind {
            WindKind::Calm => Wind::Calm,
            WindKind::Constant => Wind::Constant {
                velocity_ned_m_s: self
                    .wind
                    .velocity_ned_ft_s
                    .unwrap_or([0.0; 3])
                    .map(|v| v * M_PER_FT),
            },
            WindKind::Layers => {
                let layers: Vec<WindLayerNed> = self
                    .wind
                    .layers
                    .iter()
                    .map(|l| WindLayerNed {
                        altitude_m: l.altitude_ft * M_PER_FT,
                        velocity_ne_m_s: l.velocity_ne_ft_s.map(|v| v * M_PER_FT),
                    })
                    .collect();
                Wind::from_layers(&layers)?
            }
        })
    }

    /// The initial condition, SI.
    pub fn initial(&self) -> EarthInitial {
        let i = &self.initial;
        let rates = Vector3::from(i.rates_deg_s.map(f64::to_radians));
        EarthInitial {
            geodetic: Geodetic {
                latitude_rad: i.latitude_deg.to_radians(),
                longitude_rad: i.longitude_deg.to_radians(),
                altitude_m: i.altitude_ft * M_PER_FT,
            },
            velocity_ned_m_s: Vector3::from(i.velocity_ned_ft_s.map(|v| v * M_PER_FT)),
            euler: EulerAngles::new(
                i.roll_deg.to_radians(),
                i.pitch_deg.to_radians(),
                i.yaw_deg.to_radians(),
            ),
            rates: match i.rates_wrt {
                RatesFrame::Eci => InitialRates::WrtEci(rates),
                RatesFrame::Earth => InitialRates::WrtEarth(rates),
            },
        }
    }

    /// Loads the vehicle (paths relative to `scenario_dir`) and builds the simulation.
    ///
    /// # Errors
    /// [`NescError::Model`] / [`NescError::Vehicle`] for the DAVE-ML files, [`NescError::Sim`]
    /// for a setup the simulator rejects.
    pub fn setup(&self, scenario_dir: &Path) -> Result<NescSetup, NescError> {
        let resolve = |p: &str| -> PathBuf { scenario_dir.join(p) };
        let vehicle = DamlVehicle::load(
            &resolve(&self.vehicle.aero),
            &resolve(&self.vehicle.inertia),
            &self.vehicle.override_outputs,
        )?;
        let env = EarthEnvironment {
            earth: self.earth_model(),
            atmosphere: self.atmosphere,
            wind: self.wind()?,
        };
        let dynamics = EarthSixDof::new(vehicle, env)?;
        let initial_state = dynamics.initial_state(&self.initial());
        let settings = SimSettings {
            dt_s: self.run.dt_s,
            ..SimSettings::default()
        };
        // The vehicle is immutable (its aero workspace is the simulation's scratch): the setup
        // is `Send + Sync`, shared by simulations on any thread.
        let setup = Arc::new(SimSetup::new(dynamics, settings)?);
        Ok(NescSetup {
            scenario: self.clone(),
            setup,
            initial_state,
        })
    }
}
