//! The engagement file (spec aml-combat §7.3, a `[DESIGN PROPOSAL]` of the spec kept field for
//! field): title, seed, randomisation, atmosphere, run control, and for each of `[attacker]`
//! and `[target]` the aircraft, weight, blackout option, initial condition, tactics, question
//! thresholds and recovery settings.
//!
//! Loaded through skyward-data ([`EngagementFile::parse`], [`EngagementFile::load`]): a bad
//! TOML value, an unknown or a missing field names file, line, column and field; every
//! physical problem of the file is reported at once. Every field beyond the aircraft, its
//! weight, the initial condition and the run length has the spec's value as its default, so a
//! short file runs:
//!
//! ```
//! use skyward_studies::seed002::file::EngagementFile;
//! let text = r#"
//! [run]
//! t_end_s = 60.0
//! [attacker]
//! aircraft = "generic-fighter"
//! weight_lb = 40870.0
//! initial = { x_ft = 0.0, y_ft = 0.0, altitude_ft = 20000.0, speed = { mach = 0.9 }, heading_deg = 0.0 }
//! [target]
//! aircraft = "generic-fighter"
//! weight_lb = 40870.0
//! initial = { x_ft = 9000.0, y_ft = 0.0, altitude_ft = 20000.0, speed = { mach = 0.9 }, heading_deg = 0.0 }
//! "#;
//! let f = EngagementFile::parse(text, "short.toml")?;
//! assert_eq!(f.run.dt_s, 0.0625); // 1/16 s, the sample's step (spec §1.3)
//! assert_eq!(f.attacker.tactics.prediction_time_s, 3.0);
//! assert_eq!(f.target.tactics.weights, [1.0; 15]);
//! # Ok::<(), skyward_data::DataError>(())
//! ```
//!
//! Units at this edge are the spec's (ft, ft/s, deg, lb, kt); the setup converts once to SI.

use std::path::Path;

use serde::{Deserialize, Serialize};
use skyward_aml::tactics::settings::{QuestionsTable, RecoveryTable, TacticsTable};
use skyward_aml::tactics::Pipeline;
use skyward_data::{check, DataError, Validate, ValidationReport};

use crate::scenario::validate_speed_within;

/// The physical ranges of the engagement fields, stated once (README "Engagement files").
pub mod ranges {
    use skyward_data::Range;

    /// Initial horizontal position, either axis.
    pub const POSITION_FT: Range = Range::new(-1_000_000.0, 1_000_000.0, "ft");
    /// Initial altitude (inside the AML data's 0–60,000 ft, spec §4.1).
    pub const ALTITUDE_FT: Range = Range::new(100.0, 60_000.0, "ft");
    /// Aircraft weight of a fighter in combat.
    pub const WEIGHT_LB: Range = Range::new(5_000.0, 200_000.0, "lb");
    /// Initial Mach (the AML tables run 0.2–2.4).
    pub const MACH: Range = Range::new(0.1, 3.0, "");
    /// Initial calibrated airspeed.
    pub const CAS_KT: Range = Range::new(60.0, 1_000.0, "kt");
    /// Initial true airspeed.
    pub const TAS_KT: Range = Range::new(60.0, 1_800.0, "kt");
    /// Heading and bank.
    pub const ANGLE_DEG: Range = Range::new(-360.0, 360.0, "deg");
    /// Initial pitch (flight-path angle).
    pub const PITCH_DEG: Range = Range::new(-89.0, 89.0, "deg");
    /// Integration step (spec §1.3: 0.02–0.1 s to support).
    pub const DT_S: Range = Range::new(0.001, 0.1, "s");
    /// End of the engagement.
    pub const T_END_S: Range = Range::new(0.0, 100_000.0, "s");
    /// Steps between printouts or time-history records.
    pub const EVERY_STEPS: Range = Range::new(1.0, 1_000_000.0, "steps");
    /// ISA temperature deviation.
    pub const ISA_DEV_K: Range = Range::new(-80.0, 60.0, "K");
}

use ranges::*;

/// Default integration step, s: 1/16 s, the step every accumulated time of the sample
/// printout is a multiple of (spec §1.3; the errata: 1/32 s fits equally, keep it an input).
pub const DEFAULT_DT_S: f64 = 0.0625;

/// An engagement file (spec §7.3).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EngagementFile {
    /// Title, printed in the headers (default empty).
    #[serde(default)]
    pub title: String,
    /// Seed of the engagement's ChaCha8 generator (RADIFY draws, spec §4.15).
    #[serde(default)]
    pub seed: u64,
    /// `false`: RADIFY returns the nominal values (no random draw at all).
    #[serde(default = "yes")]
    pub randomize: bool,
    /// The atmosphere.
    #[serde(default)]
    pub atmosphere: AtmosphereSection,
    /// Run control (card 10).
    pub run: RunSection,
    /// Aircraft 1 (ATKR).
    pub attacker: SideSection,
    /// Aircraft 2 (TRGT).
    pub target: SideSection,
}

fn yes() -> bool {
    true
}

/// `[atmosphere]`: `source = "isa"` — the standard atmosphere (skyward-atmos' US 1976, equal
/// to the 1962 standard the spec names below 65,000 ft, §4.2), optionally ISA+ΔT. The legacy
/// 121-point table (`source = "table"`) is not supported: the importer's decks carry it, and
/// it is reported as an unsupported source.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereSection {
    /// `"isa"`.
    #[serde(default = "isa")]
    pub source: String,
    /// Temperature deviation from the standard day, K.
    #[serde(default)]
    pub isa_dev_k: f64,
}

fn isa() -> String {
    "isa".into()
}

impl Default for AtmosphereSection {
    fn default() -> Self {
        Self {
            source: isa(),
            isa_dev_k: 0.0,
        }
    }
}

/// Translational integration (spec §3.3 step 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TranslationIntegrator {
    /// `v += a·dt; p += v·dt + ½·a·dt²` (exact for constant acceleration).
    #[default]
    Taylor2,
    /// The DMS' third-order Adams–Bashforth on velocity.
    AdamsBashforth3,
}

/// Attitude integration (spec §2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QuaternionIntegrator {
    /// Closed form for constant body rates over the step (the DMS').
    #[default]
    Exact,
    /// First order, `b + h·A·b` (AMLOFL's).
    Euler,
}

/// `[run]`: run control (legacy card 10).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// Start time, s.
    #[serde(default)]
    pub t_start_s: f64,
    /// End time, s (the run stops at the first step with t ≥ t_end_s).
    pub t_end_s: f64,
    /// Integration step, s.
    #[serde(default = "default_dt_s")]
    pub dt_s: f64,
    /// Steps between the Figure 11/12 printouts (`--print`).
    #[serde(default = "sixteen")]
    pub print_every_steps: u64,
    /// Print each decision's trial maneuvers (Figure 13) with `--print`.
    #[serde(default = "yes")]
    pub print_trials: bool,
    /// Steps between time-history records (`--csv`, `--acmi`). The legacy 0 ("no plot
    /// tape") is the absence of the flag; here at least 1.
    #[serde(default = "one")]
    pub plot_every_steps: u64,
    /// Decision stages over three cycles or one.
    #[serde(default)]
    pub pipeline: Pipeline,
    /// Translational integration.
    #[serde(default)]
    pub integrator: TranslationIntegrator,
    /// Quaternion integration.
    #[serde(default)]
    pub quaternion_integrator: QuaternionIntegrator,
}

impl RunSection {
    /// The run control of a file that gives only `t_end_s` (every other field its default).
    pub fn ending_at(t_end_s: f64) -> Self {
        Self {
            t_start_s: 0.0,
            t_end_s,
            dt_s: DEFAULT_DT_S,
            print_every_steps: sixteen(),
            print_trials: true,
            plot_every_steps: one(),
            pipeline: Pipeline::default(),
            integrator: TranslationIntegrator::default(),
            quaternion_integrator: QuaternionIntegrator::default(),
        }
    }
}

fn default_dt_s() -> f64 {
    DEFAULT_DT_S
}
fn sixteen() -> u64 {
    16
}
fn one() -> u64 {
    1
}

/// `[attacker]` / `[target]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SideSection {
    /// Bundled aircraft stem (`"f4e"`, `"generic-fighter"`) or a path relative to the
    /// engagement file (or absolute). Exactly one of `aircraft` and `aircraft_data`.
    #[serde(default)]
    pub aircraft: String,
    /// The aircraft file's tables inline (`[attacker.aircraft_data]`, the whole aircraft
    /// document), so an aircraft edited in memory (Python's `skyward.Aircraft`) flies
    /// without a file. Errors in it are reported in `[<side>.aircraft_data]`.
    #[serde(default)]
    pub aircraft_data: Option<toml::Table>,
    /// Weight, lb.
    pub weight_lb: f64,
    /// Limit the load factor by the pilot-blackout model HUBLO (spec §4.8).
    #[serde(default)]
    pub blackout_model: bool,
    /// Initial condition.
    pub initial: InitialSection,
    /// Tactics (cards 4–5; skyward-aml's table, spec defaults).
    #[serde(default)]
    pub tactics: TacticsTable,
    /// Question thresholds (spec §6).
    #[serde(default)]
    pub questions: QuestionsTable,
    /// Recovery triggers (spec §5.4).
    #[serde(default)]
    pub recovery: RecoveryTable,
}

/// `[*.initial]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// North position, ft.
    pub x_ft: f64,
    /// East position, ft.
    pub y_ft: f64,
    /// Altitude, ft.
    pub altitude_ft: f64,
    /// Initial speed: exactly one of `{ mach }`, `{ cas_kt }`, `{ tas_kt }`.
    pub speed: SpeedSection,
    /// Heading ψ, deg (0 north, 90 east).
    pub heading_deg: f64,
    /// Pitch θ = flight-path angle at the start, deg.
    #[serde(default)]
    pub pitch_deg: f64,
    /// Bank φ, deg.
    #[serde(default)]
    pub bank_deg: f64,
}

/// `speed = { mach = 0.9 }` (or `cas_kt`, or `tas_kt`): exactly one.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedSection {
    /// Mach number.
    #[serde(default)]
    pub mach: Option<f64>,
    /// Calibrated airspeed, kt.
    #[serde(default)]
    pub cas_kt: Option<f64>,
    /// True airspeed, kt.
    #[serde(default)]
    pub tas_kt: Option<f64>,
}

impl Validate for EngagementFile {
    fn validate(&self, r: &mut ValidationReport) {
        r.check("atmosphere", &self.atmosphere);
        r.check("run", &self.run);
        r.check("attacker", &self.attacker);
        r.check("target", &self.target);
        let (a, t) = (&self.attacker.initial, &self.target.initial);
        if a.x_ft == t.x_ft && a.y_ft == t.y_ft && a.altitude_ft == t.altitude_ft {
            r.push(
                "target.initial",
                "a position apart from the attacker's (the geometry needs a range)",
                "the attacker's position",
            );
        }
    }
}

impl Validate for AtmosphereSection {
    fn validate(&self, r: &mut ValidationReport) {
        if self.source != "isa" {
            r.push(
                "source",
                "\"isa\" (the legacy 121-point table is not supported)",
                format!("{:?}", self.source),
            );
        }
        check!(r, within, self.isa_dev_k, &ISA_DEV_K);
    }
}

impl Validate for RunSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.t_end_s, &T_END_S);
        check!(r, within, self.t_start_s, &T_END_S);
        if self.t_start_s.is_finite() && self.t_end_s.is_finite() && self.t_end_s < self.t_start_s {
            r.push(
                "t_end_s",
                format!(
                    "at least t_start_s ({} s)",
                    skyward_data::format::num(self.t_start_s)
                ),
                skyward_data::format::num(self.t_end_s),
            );
        }
        check!(r, within, self.dt_s, &DT_S);
        for (name, v) in [
            ("print_every_steps", self.print_every_steps),
            ("plot_every_steps", self.plot_every_steps),
        ] {
            r.within(name, v as f64, &EVERY_STEPS);
        }
    }
}

impl Validate for SideSection {
    fn validate(&self, r: &mut ValidationReport) {
        // Reported at the side's table (it exists, so the message has its line).
        crate::scenario::exactly_one(
            r,
            "",
            "aircraft (a bundled aircraft name or a file), aircraft_data (the aircraft inline)",
            &[
                !self.aircraft.trim().is_empty(),
                self.aircraft_data.is_some(),
            ],
        );
        check!(r, within, self.weight_lb, &WEIGHT_LB);
        r.check("initial", &self.initial);
        r.check("tactics", &self.tactics);
        r.check("questions", &self.questions);
        r.check("recovery", &self.recovery);
    }
}

impl Validate for InitialSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.x_ft, &POSITION_FT);
        check!(r, within, self.y_ft, &POSITION_FT);
        check!(r, within, self.altitude_ft, &ALTITUDE_FT);
        r.check("speed", &self.speed);
        check!(r, within, self.heading_deg, &ANGLE_DEG);
        check!(r, within, self.pitch_deg, &PITCH_DEG);
        check!(r, within, self.bank_deg, &ANGLE_DEG);
    }
}

impl Validate for SpeedSection {
    /// The shared rule of every scenario file's initial speed (exactly one, in its range).
    fn validate(&self, r: &mut ValidationReport) {
        validate_speed_within(
            r,
            "",
            [self.mach, self.cas_kt, self.tas_kt],
            [&MACH, &CAS_KT, &TAS_KT],
        );
    }
}

impl EngagementFile {
    /// Parses and validates an engagement file's text; `file` names it in errors.
    ///
    /// # Errors
    /// [`DataError::Parse`] (file:line:column, field) or [`DataError::Invalid`] (every
    /// problem at once).
    pub fn parse(text: &str, file: &str) -> Result<Self, DataError> {
        skyward_data::parse_toml(text, file)
    }

    /// Reads, parses and validates the engagement file at `path`.
    ///
    /// # Errors
    /// As [`EngagementFile::parse`], or [`DataError::Io`] / [`DataError::TooLarge`].
    pub fn load(path: &Path) -> Result<Self, DataError> {
        skyward_data::load_toml(path)
    }

    /// The two sides, attacker first.
    pub fn sides(&self) -> [&SideSection; 2] {
        [&self.attacker, &self.target]
    }

    /// The file with attacker and target exchanged (the mirror-symmetry test, spec §9.3).
    pub fn swapped(&self) -> Self {
        Self {
            attacker: self.target.clone(),
            target: self.attacker.clone(),
            ..self.clone()
        }
    }

    /// Number of integration steps of the run: the first step with t ≥ t_end_s ends it
    /// (spec §3.3), so ⌈(t_end − t_start)/dt⌉.
    pub fn step_count(&self) -> u64 {
        let span = (self.run.t_end_s - self.run.t_start_s) / self.run.dt_s;
        // A span that is a whole number of steps to rounding is that number (120 / 0.0625).
        let rounded = span.round();
        if (span - rounded).abs() < 1e-9 * rounded.max(1.0) {
            rounded as u64
        } else {
            span.ceil() as u64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) const SHORT: &str = r#"
title = "short"
[run]
t_end_s = 120.0
[attacker]
aircraft = "generic-fighter"
weight_lb = 40870.0
[attacker.initial]
x_ft = 0.0
y_ft = 0.0
altitude_ft = 20000.0
speed = { mach = 0.9 }
heading_deg = 0.0
[target]
aircraft = "generic-fighter"
weight_lb = 40870.0
[target.initial]
x_ft = 9000.0
y_ft = 0.0
altitude_ft = 20000.0
speed = { cas_kt = 400.0 }
heading_deg = 0.0
"#;

    #[test]
    fn a_short_file_gets_every_spec_default() {
        let f = EngagementFile::parse(SHORT, "short.toml").unwrap();
        assert!(f.randomize);
        assert_eq!(f.seed, 0);
        assert_eq!(f.atmosphere, AtmosphereSection::default());
        assert_eq!(f.run.t_start_s, 0.0);
        assert_eq!(f.run.dt_s, 0.0625);
        assert_eq!(f.run.print_every_steps, 16);
        assert!(f.run.print_trials);
        assert_eq!(f.run.pipeline, Pipeline::ThreeCycle);
        assert_eq!(f.run.quaternion_integrator, QuaternionIntegrator::Exact);
        let t = &f.attacker.tactics;
        assert_eq!(t, &TacticsTable::default());
        assert_eq!((t.decision_interval_s, t.prediction_time_s), (1.0, 3.0));
        assert_eq!(t.rho_resolution_n, 8);
        assert_eq!(t.randomized.len(), 6);
        assert_eq!(t.first_trial_lf_ratio, [0.25, 0.5]);
        let q = &f.target.questions;
        assert_eq!(
            (q.vis_max_deg, q.cone_deg, q.r_des_ft, q.close_max_fps),
            (135.0, 60.0, 3000.0, 300.0)
        );
        assert_eq!(
            (q.t_stay_s, q.los_lim_deg, q.losrate_lim_dps, q.de_min_ft),
            (2.0, 30.0, 10.0, 500.0)
        );
        assert_eq!(f.target.recovery.lowspeed_nmax_g, 2.0);
        assert_eq!(f.target.initial.speed.cas_kt, Some(400.0));
        // 120 s at 1/16 s.
        assert_eq!(f.step_count(), 1920);
    }

    #[test]
    fn an_unknown_field_names_file_line_and_field() {
        let text = SHORT.replace(
            "heading_deg = 0.0\n[target]",
            "heading_deg = 0.0\nbank = 3.0\n[target]",
        );
        let e = EngagementFile::parse(&text, "e.toml").unwrap_err();
        let DataError::Parse {
            line,
            field,
            message,
            ..
        } = &e
        else {
            panic!("{e:?}")
        };
        assert_eq!(*line, 14);
        assert_eq!(field, "attacker.initial.bank");
        assert!(message.contains("unknown field `bank`"), "{message}");
        assert!(e.to_string().starts_with("e.toml:14:"), "{e}");
    }

    #[test]
    fn every_physical_problem_is_reported_at_once_and_located() {
        let text = SHORT
            .replace(
                "speed = { mach = 0.9 }",
                "speed = { mach = 0.9, tas_kt = 500.0 }",
            )
            .replace(
                "altitude_ft = 20000.0\nspeed = { cas",
                "altitude_ft = 90000.0\nspeed = { cas",
            )
            .replace("t_end_s = 120.0", "t_end_s = 120.0\ndt_s = 0.5");
        let e = EngagementFile::parse(&text, "e.toml").unwrap_err();
        let DataError::Invalid { report, .. } = &e else {
            panic!("{e:?}")
        };
        let got: Vec<(&str, Option<(usize, usize)>)> = report
            .problems()
            .iter()
            .map(|p| (p.field.as_str(), p.location.map(|l| (l.0, 0))))
            .collect();
        assert_eq!(
            got,
            [
                ("run.dt_s", Some((5, 0))),
                ("attacker.initial.speed", Some((13, 0))),
                ("target.initial.altitude_ft", Some((21, 0))),
            ]
        );
        assert!(
            e.to_string().contains(
                "e.toml:5:8: field 'run.dt_s': expected a value in [0.001, 0.1] s, found 0.5"
            ),
            "{e}"
        );
    }

    #[test]
    fn swapping_exchanges_the_sides_only() {
        let f = EngagementFile::parse(SHORT, "short.toml").unwrap();
        let s = f.swapped();
        assert_eq!(s.attacker, f.target);
        assert_eq!(s.target, f.attacker);
        assert_eq!(s.run, f.run);
        assert_eq!(s.swapped(), f);
    }

    #[test]
    fn bad_codes_ranges_and_the_same_position_are_refused() {
        let text = SHORT
            .replace("x_ft = 9000.0", "x_ft = 0.0")
            .replace("[target.initial]", "[target.tactics]\nrandomized = [\"DTPR\", \"RANG\"]\nfirst_trial_lf_ratio = [0.5, 0.25]\n[target.initial]");
        let e = EngagementFile::parse(&text, "e.toml").unwrap_err();
        let DataError::Invalid { report, .. } = &e else {
            panic!("{e:?}")
        };
        let fields: Vec<&str> = report.problems().iter().map(|p| p.field.as_str()).collect();
        assert_eq!(
            fields,
            ["target.tactics.first_trial_lf_ratio", "target.initial"]
        );
    }

    #[test]
    fn step_count_rounds_a_whole_span_and_ceils_a_partial_one() {
        let mut f = EngagementFile::parse(SHORT, "short.toml").unwrap();
        f.run.t_end_s = 1.0;
        f.run.dt_s = 0.1;
        assert_eq!(f.step_count(), 10);
        f.run.t_end_s = 1.01;
        assert_eq!(f.step_count(), 11);
    }
}
