//! An engagement file turned into its SI setup, once: both aircraft loaded (bundled stem or a
//! path relative to the engagement file), the initial states (QUATIN of the initial Euler
//! angles, spec §4.9), the tactics configurations and the run control.

use std::path::Path;

use nalgebra::Vector3;
use skyward_aircraft::aml_fighter::AmlFighter;
use skyward_aircraft::catalog::{load_aml_fighter, parse_aml_fighter};
use skyward_aml::command::ManeuverCommand;
use skyward_aml::dynamics::{DynamicsSettings, QuaternionStep, TranslationStep, G_SEED002_M_S2};
use skyward_aml::state::InitialConditions;
use skyward_aml::tactics::radify::RadifySet;
use skyward_aml::tactics::settings::{InitialManeuver, TacticsSettings};
use skyward_aml::tactics::{Pipeline, TacticsConfig};
use skyward_atmos::{airspeed, AtmosphereModel};
use skyward_core::units::{ft_to_m, kt_to_m_s, N_PER_LBF};

use super::error::EngagementError;
use super::file::{EngagementFile, QuaternionIntegrator, SideSection, TranslationIntegrator};

/// The labels of the two sides, attacker first (ATKR / TRGT).
pub const SIDE_NAMES: [&str; 2] = ["attacker", "target"];

/// One side's setup, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct SideSetup {
    /// The aircraft (its weapon envelopes included).
    pub aircraft: AmlFighter,
    /// Initial conditions (with the initial command).
    pub initial: InitialConditions,
    /// Tactics configuration (RADIFY codes emptied when the engagement is not randomised).
    pub tactics: TacticsConfig,
}

/// An engagement ready to fly, SI. Immutable; a run owns only its state.
#[derive(Debug, Clone, PartialEq)]
pub struct EngagementSetup {
    /// Title.
    pub title: String,
    /// Seed of the engagement's generator.
    pub seed: u64,
    /// Whether RADIFY draws.
    pub randomize: bool,
    /// Start time, s.
    pub t_start_s: f64,
    /// Integration step, s.
    pub dt_s: f64,
    /// Steps to fly (the run ends at t_start + steps·dt ≥ t_end).
    pub steps: u64,
    /// Steps between Figure 11/12 printouts.
    pub print_every_steps: u64,
    /// Print the Figure 13 trial tables.
    pub print_trials: bool,
    /// Steps between time-history samples.
    pub plot_every_steps: u64,
    /// Decision pipeline.
    pub pipeline: Pipeline,
    /// Dynamics settings (atmosphere, gravity 32.17 ft/s², integrators).
    pub dynamics: DynamicsSettings,
    /// Attacker, target.
    pub sides: [SideSetup; 2],
}

impl EngagementSetup {
    /// The setup of a parsed file whose aircraft paths are relative to `dir`.
    ///
    /// # Errors
    /// [`EngagementError::Data`] for an aircraft file that does not load (file, line, field);
    /// [`EngagementError::InvalidSetting`] for an initial speed the atmosphere refuses.
    pub fn new(file: &EngagementFile, dir: &Path) -> Result<Self, EngagementError> {
        let atmosphere = AtmosphereModel::Us1976 {
            isa_dev_k: file.atmosphere.isa_dev_k,
        };
        let dynamics = DynamicsSettings {
            atmosphere,
            gravity_m_s2: G_SEED002_M_S2,
            quaternion_step: match file.run.quaternion_integrator {
                QuaternionIntegrator::Exact => QuaternionStep::Exact,
                QuaternionIntegrator::Euler => QuaternionStep::Euler,
            },
            translation: match file.run.integrator {
                TranslationIntegrator::Taylor2 => TranslationStep::Taylor2,
                TranslationIntegrator::AdamsBashforth3 => TranslationStep::AdamsBashforth3,
            },
            blackout_hysteresis: false,
        };
        let side = |i: usize, s: &SideSection| -> Result<SideSetup, EngagementError> {
            let aircraft = match &s.aircraft_data {
                Some(table) => parse_aml_fighter(
                    &table.to_string(),
                    &format!("[{}.aircraft_data]", SIDE_NAMES[i]),
                )?,
                None => load_aml_fighter(&aircraft_path(&s.aircraft, dir))?,
            };
            let mut tactics = TacticsSettings {
                tactics: s.tactics.clone(),
                questions: s.questions.clone(),
                recovery: s.recovery.clone(),
            }
            .to_si();
            if !file.randomize {
                tactics.randomized = RadifySet::NONE;
            }
            let initial = initial_conditions(SIDE_NAMES[i], s, &atmosphere)?;
            Ok(SideSetup {
                aircraft,
                initial,
                tactics,
            })
        };
        Ok(Self {
            title: file.title.clone(),
            seed: file.seed,
            randomize: file.randomize,
            t_start_s: file.run.t_start_s,
            dt_s: file.run.dt_s,
            steps: file.step_count(),
            print_every_steps: file.run.print_every_steps,
            print_trials: file.run.print_trials,
            plot_every_steps: file.run.plot_every_steps,
            pipeline: file.run.pipeline,
            dynamics,
            sides: [side(0, &file.attacker)?, side(1, &file.target)?],
        })
    }

    /// Reads and sets up the engagement file at `path`.
    ///
    /// # Errors
    /// As [`EngagementFile::load`] and [`EngagementSetup::new`].
    pub fn load(path: &Path) -> Result<Self, EngagementError> {
        let file = EngagementFile::load(path)?;
        Self::new(&file, path.parent().unwrap_or(Path::new(".")))
    }
}

/// `name` as a path relative to `dir` when such a file exists, else as given (a bundled stem
/// or an absolute path).
fn aircraft_path(name: &str, dir: &Path) -> String {
    let p = dir.join(name);
    if p.is_file() {
        p.display().to_string()
    } else {
        name.to_owned()
    }
}

/// The SI initial conditions of one side (speed converted with the run's atmosphere).
fn initial_conditions(
    side: &str,
    s: &SideSection,
    atmosphere: &AtmosphereModel,
) -> Result<InitialConditions, EngagementError> {
    let i = &s.initial;
    let h_m = ft_to_m(i.altitude_ft);
    let bad = |reason: String| EngagementError::InvalidSetting {
        field: format!("{side}.initial.speed"),
        reason,
    };
    let air = atmosphere.at(h_m).map_err(|e| bad(e.to_string()))?;
    let speed_m_s = match (i.speed.mach, i.speed.cas_kt, i.speed.tas_kt) {
        (Some(m), _, _) => m * air.speed_of_sound_m_s,
        (None, Some(cas), _) => {
            airspeed::mach_from_cas(kt_to_m_s(cas), &air).map_err(|e| bad(e.to_string()))?
                * air.speed_of_sound_m_s
        }
        (None, None, Some(tas)) => kt_to_m_s(tas),
        (None, None, None) => return Err(bad("no speed given".into())),
    };
    let (heading, pitch) = (i.heading_deg.to_radians(), i.pitch_deg.to_radians());
    let (sh, ch) = heading.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let velocity = Vector3::new(cp * ch, cp * sh, -sp) * speed_m_s;
    let t = &s.tactics;
    let throttle = t.initial_throttle.throttle();
    let command = match t.initial_maneuver {
        InitialManeuver::StraightUpright => ManeuverCommand::straight(true, throttle),
        InitialManeuver::StraightInverted => ManeuverCommand::straight(false, throttle),
        InitialManeuver::Turn => ManeuverCommand::turn(
            &velocity,
            t.initial_rho_deg.to_radians(),
            t.initial_load_factor_ratio,
            throttle,
        )
        .ok_or_else(|| bad("a turn needs a non-zero speed".into()))?,
    };
    let weight_n = s.weight_lb * N_PER_LBF;
    Ok(InitialConditions {
        position_m: Vector3::new(ft_to_m(i.x_ft), ft_to_m(i.y_ft), -h_m),
        speed_m_s,
        heading_rad: heading,
        pitch_rad: pitch,
        bank_rad: i.bank_deg.to_radians(),
        mass_kg: weight_n / G_SEED002_M_S2,
        gravity_m_s2: G_SEED002_M_S2,
        blackout_model: s.blackout_model,
        command,
    })
}
