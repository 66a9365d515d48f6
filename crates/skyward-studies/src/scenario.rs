//! The sections every scenario file shares (`b707 fly` and `nav run`/`nav batch` files): the
//! aircraft reference, the one initial speed (exactly one of `mach`, `cas_kt`, `tas_kt`), the
//! `[sim]` table, and one set of physical ranges for all of them.
//!
//! They live here, not in `skyward-data`, because they name simulation types (the trim speed,
//! the integrator, the atmosphere and airspeed-law choices, the aircraft loader); the generic
//! pieces they are made of (`Range`, `ValidationReport`, the `check!` macro) are in
//! `skyward-data`. `docs/scenario-files.md` documents every range below.

use std::path::Path;

use serde::{Deserialize, Serialize};
use skyward_atmos::AtmosphereModel;
use skyward_core::units::kt_to_m_s;
use skyward_data::{check, Range, Validate, ValidationReport};
use skyward_sim::environment::Environment;
use skyward_sim::error::SimError;
use skyward_sim::JetTransportSim;
use skyward_sim::{AirspeedLaw, SimSettings, StepScheme, TrimSpeed};

/// The physical ranges of scenario fields, one set for every scenario file.
pub mod ranges {
    use skyward_data::Range;

    /// Altitudes of initial conditions and autopilot targets (above ground contact, below the
    /// 707's ceiling; inside both atmosphere models).
    pub const ALTITUDE_FT: Range = Range::new(100.0, 45_000.0, "ft");
    /// Gross weight of `[aircraft] weight_lb`: a transport aircraft (the only model form a
    /// scenario flies; the Monte Carlo weight draws use the same range).
    pub const WEIGHT_LB: Range = Range::new(50_000.0, 400_000.0, "lb");
    /// Mach of an initial condition or a speed bug (subsonic: the seed model form's range).
    pub const MACH: Range = Range::new(0.1, 0.95, "");
    /// CAS of an initial condition or a speed bug.
    pub const CAS_KT: Range = Range::new(80.0, 450.0, "kt");
    /// TAS of an initial condition.
    pub const TAS_KT: Range = Range::new(80.0, 650.0, "kt");
    /// Headings (a course and its wrap-arounds).
    pub const HEADING_DEG: Range = Range::new(-360.0, 360.0, "deg");
    /// Vertical-speed bug.
    pub const VERTICAL_SPEED_FPM: Range = Range::new(-8_000.0, 8_000.0, "ft/min");
    /// Integration step `[sim] dt_s` (1 kHz to 5 Hz).
    pub const DT_S: Range = Range::new(0.001, 0.2, "s");
    /// Interval between output samples (at least `dt_s` too).
    pub const OUTPUT_INTERVAL_S: Range = Range::new(0.001, 100_000.0, "s");
    /// ISA temperature deviation of `atmosphere = { model = "us1976", isa_dev_k }`.
    pub const ISA_DEV_K: Range = Range::new(-80.0, 60.0, "K");
    /// Simulated duration of a free run.
    pub const DURATION_S: Range = Range::new(0.0, 1_000_000.0, "s");
}

use ranges::*;

/// Default integration step, s.
pub const DEFAULT_DT_S: f64 = 0.02;

/// `[aircraft]` of any scenario file: which aircraft, at what weight.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftRef {
    /// Aircraft file relative to the scenario file (or absolute), or a bundled name
    /// (`"b707-320b"`) when no such file exists. Exactly one of `file` and `data`.
    #[serde(default)]
    pub file: String,
    /// The aircraft file's tables inline (`[aircraft.data]`, the whole aircraft document),
    /// so an aircraft edited in memory (Python's `skyward.Aircraft`) flies without a file.
    /// Errors in it are reported in `[aircraft.data]`.
    #[serde(default)]
    pub data: Option<toml::Table>,
    /// Gross weight, lb (default: the file's).
    #[serde(default)]
    pub weight_lb: Option<f64>,
}

impl Validate for AircraftRef {
    fn validate(&self, r: &mut ValidationReport) {
        // Reported at the table (it exists, so the message has its line) when neither is given.
        exactly_one(
            r,
            "",
            "file (an aircraft file or bundled name), data (the aircraft inline)",
            &[!self.file.trim().is_empty(), self.data.is_some()],
        );
        if let Some(w) = self.weight_lb {
            r.within("weight_lb", w, &WEIGHT_LB);
        }
    }
}

impl AircraftRef {
    /// Loads the aircraft (a path relative to `scenario_dir`, else a bundled name) at the
    /// section's weight.
    ///
    /// # Errors
    /// [`SimError::Data`] if the aircraft file fails to load or validate.
    pub fn load(&self, scenario_dir: &Path) -> Result<JetTransportSim, SimError> {
        let aircraft = match &self.data {
            Some(table) => {
                skyward_aircraft::parse_jet_transport(&table.to_string(), "[aircraft.data]")?
            }
            None => {
                let path = scenario_dir.join(&self.file);
                let source = if path.exists() {
                    path.display().to_string()
                } else {
                    self.file.clone()
                };
                skyward_aircraft::load_jet_transport(&source)?
            }
        };
        let ac = JetTransportSim::new(aircraft);
        Ok(match self.weight_lb {
            Some(w) => ac.with_weight_lb(w),
            None => ac,
        })
    }
}

/// Pushes "exactly one of `names`" at `field` unless exactly one of `present` is true.
pub fn exactly_one(r: &mut ValidationReport, field: &str, names: &str, present: &[bool]) {
    let n = present.iter().filter(|p| **p).count();
    if n != 1 {
        r.push(
            field,
            format!("exactly one of {names}"),
            format!("{n} given"),
        );
    }
}

/// Checks an initial speed given as the fields `mach`, `cas_kt`, `tas_kt` of one table:
/// exactly one present (reported at `table`), and that one in the transport scenarios'
/// ranges ([`ranges::MACH`], [`ranges::CAS_KT`], [`ranges::TAS_KT`]).
pub fn validate_initial_speed(
    r: &mut ValidationReport,
    table: &str,
    mach: Option<f64>,
    cas_kt: Option<f64>,
    tas_kt: Option<f64>,
) {
    validate_speed_within(r, table, [mach, cas_kt, tas_kt], [&MACH, &CAS_KT, &TAS_KT]);
}

/// The rule of every scenario file's initial speed, with the file's own ranges: of
/// `[mach, cas_kt, tas_kt]` exactly one present (reported at `table`), and that one within
/// its range (`ranges` in the same order).
pub fn validate_speed_within(
    r: &mut ValidationReport,
    table: &str,
    speeds: [Option<f64>; 3],
    ranges: [&Range; 3],
) {
    exactly_one(
        r,
        table,
        "mach, cas_kt, tas_kt",
        &speeds.map(|v| v.is_some()),
    );
    r.nested(table, |r| {
        for ((name, value), range) in ["mach", "cas_kt", "tas_kt"]
            .into_iter()
            .zip(speeds)
            .zip(ranges)
        {
            if let Some(v) = value {
                r.within(name, v, range);
            }
        }
    });
}

/// The one initial speed of a table (`mach`, `cas_kt` or `tas_kt`, checked by
/// [`validate_initial_speed`] to be exactly one); `None` if none is given.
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

fn default_dt_s() -> f64 {
    DEFAULT_DT_S
}

fn default_atmosphere() -> AtmosphereModel {
    AtmosphereModel::Seed000Fast
}

/// `[sim]` of any scenario file: step, integrator, atmosphere and cockpit airspeed law.
///
/// Defaults: `dt_s = 0.02`, `integrator = "rk4"`, `atmosphere = { model = "seed000-fast" }`
/// (the seed's fits with its 32.2 ft/s² gravity, as every `b707` command), and an airspeed
/// law that follows the atmosphere (`"seed000-linear"`, eq 3-7, with `seed000-fast`;
/// `"exact"` with `us1976`). US 1976 runs with standard gravity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSection {
    /// Step, s.
    #[serde(default = "default_dt_s")]
    pub dt_s: f64,
    /// Integrator.
    #[serde(default)]
    pub integrator: StepScheme,
    /// Atmosphere.
    #[serde(default = "default_atmosphere")]
    pub atmosphere: AtmosphereModel,
    /// Cockpit CAS ↔ Mach law (absent: follows the atmosphere).
    #[serde(default)]
    pub airspeed_law: Option<AirspeedLaw>,
}

impl Default for SimSection {
    fn default() -> Self {
        Self {
            dt_s: DEFAULT_DT_S,
            integrator: StepScheme::default(),
            atmosphere: default_atmosphere(),
            airspeed_law: None,
        }
    }
}

impl Validate for SimSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.dt_s, &DT_S);
        if let AtmosphereModel::Us1976 { isa_dev_k } = self.atmosphere {
            r.within("atmosphere.isa_dev_k", isa_dev_k, &ISA_DEV_K);
        }
    }
}

impl SimSection {
    /// The cockpit airspeed law: as given, else the one that goes with the atmosphere.
    pub fn airspeed_law(&self) -> AirspeedLaw {
        self.airspeed_law.unwrap_or(match self.atmosphere {
            AtmosphereModel::Seed000Fast => AirspeedLaw::Seed000Linear,
            AtmosphereModel::Us1976 { .. } => AirspeedLaw::Exact,
        })
    }

    /// Settings of the run (coupled moment equations).
    pub fn settings(&self) -> SimSettings {
        SimSettings {
            dt_s: self.dt_s,
            integrator: self.integrator,
            airspeed_law: self.airspeed_law(),
            ..SimSettings::default()
        }
    }

    /// Environment of the run: calm, the seed gravity with the seed atmosphere, else
    /// standard gravity.
    pub fn environment(&self) -> Environment {
        match self.atmosphere {
            AtmosphereModel::Seed000Fast => Environment::seed000(),
            a => Environment {
                atmosphere: a,
                ..Environment::default()
            },
        }
    }
}

/// Checks `output_interval_s`: in [`OUTPUT_INTERVAL_S`] and at least one step.
pub fn validate_output_interval(r: &mut ValidationReport, output_interval_s: f64, dt_s: f64) {
    r.within("output_interval_s", output_interval_s, &OUTPUT_INTERVAL_S);
    if OUTPUT_INTERVAL_S.contains(output_interval_s) && output_interval_s < dt_s {
        r.push(
            "output_interval_s",
            format!("at least sim.dt_s ({} s)", skyward_data::format::num(dt_s)),
            skyward_data::format::num(output_interval_s),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_seed_setup() {
        let s = SimSection::default();
        assert_eq!(s.settings(), {
            let mut want = SimSettings::seed000();
            want.dt_s = 0.02;
            want
        });
        assert_eq!(s.environment().gravity_m_s2, skyward_sim::G_SEED000_M_S2);
        let us = SimSection {
            atmosphere: AtmosphereModel::Us1976 { isa_dev_k: 0.0 },
            ..s
        };
        assert_eq!(us.airspeed_law(), AirspeedLaw::Exact);
        assert_eq!(us.environment().gravity_m_s2, skyward_core::units::G0_M_S2);
    }

    #[test]
    fn initial_speed_needs_exactly_one_in_range() {
        let mut r = ValidationReport::new();
        validate_initial_speed(&mut r, "initial", Some(2.0), None, None);
        validate_initial_speed(&mut r, "initial", None, Some(-300.0), Some(400.0));
        let got: Vec<String> = r.problems().iter().map(|p| p.to_string()).collect();
        assert_eq!(
            got,
            [
                "field 'initial.mach': expected a value in [0.1, 0.95], found 2",
                "field 'initial': expected exactly one of mach, cas_kt, tas_kt, found 2 given",
                "field 'initial.cas_kt': expected a value in [80, 450] kt, found -300",
            ]
        );
    }
}
