//! The tactical logic of AML (spec aml-combat §4–§6): pure functions and small state, with the
//! RNG passed in, so another simulator or a learning agent can drive it.
//!
//! ```text
//! stage 1  DecisionDraws::draw (RADIFY DTPR, TIMEP, GLEVL) → EXTRT (extrt)
//! stage 2  TRYNXT (trynxt) → per trial: P_s (energy), PRESR/PRETNW (predict), RELGN,
//!          RADIFY (RANG, LOS, ENOP), STATET (statet, with FIRCON fircon)
//! stage 3  selection with the tie rule (react::select) → Decision
//! every cycle: MEINTL (meintl), THRTL (thrtl, last)
//! ```
//!
//! | module | routine | spec |
//! |---|---|---|
//! | [`settings`] | `[*.tactics]`, `[*.questions]`, `[*.recovery]` | §7.3 |
//! | [`aircraft`] | what the tactics read of an aircraft (AERF4 outputs) | §4.1 |
//! | [`extrt`] | EXTRT, opponent history | §4.4 |
//! | [`trynxt`] | TRYNXT, intercept, blackout check, feasibility | §4.22, §5.4 |
//! | [`predict`] | PRESR, PRETNW | §4.12–§4.13 |
//! | [`statet`] | STATET, the 15 questions | §4.20, §6 |
//! | [`fircon`] | FIRCON | §4.6 |
//! | [`meintl`] | MEINTL | §4.10 |
//! | [`thrtl`] | THRTL | §4.21 |
//! | [`radify`] | RADIFY | §4.15 |
//! | [`react`] | REACT: evaluation, selection, the 3-cycle pipeline | §4.16, §5 |
//! | [`energy`] | specific energy, P_s, C_L | §8.1 |
//! | [`view`] | the tactics' view of an engagement state | §3.1 |

//!
//! Driving the logic from another simulator: one [`Tactician`] per aircraft, stepped every
//! integration cycle from the same snapshot of both states; its [`Decision`] carries the
//! command to fly, the Figure 13 trial table and each trial's 15 answers.
//!
//! ```
//! use nalgebra::Vector3;
//! use rand::SeedableRng;
//! use skyward_aml::command::{ManeuverCommand, ManeuverKind};
//! use skyward_aml::dynamics::{DynamicsSettings, G_SEED002_M_S2};
//! use skyward_aml::geometry::Kinematics;
//! use skyward_aml::state::{FighterState, InitialConditions};
//! use skyward_aml::tactics::{OpponentState, OwnState, Pipeline, Tactician, TacticsConfig};
//!
//! let aircraft = skyward_aircraft::catalog::load_aml_fighter("generic-fighter")?;
//! let atmosphere = DynamicsSettings::default().atmosphere;
//! let start = |x_m: f64, heading_rad: f64| {
//!     FighterState::new(&InitialConditions {
//!         position_m: Vector3::new(x_m, 0.0, -7000.0),
//!         speed_m_s: 240.0,
//!         heading_rad,
//!         pitch_rad: 0.0,
//!         bank_rad: 0.0,
//!         mass_kg: 18_500.0,
//!         gravity_m_s2: G_SEED002_M_S2,
//!         blackout_model: false,
//!         command: ManeuverCommand::default(),
//!     })
//! };
//! // Head-on, 6 km apart.
//! let (me, him) = (start(0.0, 0.0), start(6000.0, std::f64::consts::PI));
//! let mut tactician = Tactician::new(TacticsConfig::default(), Pipeline::Immediate, 0.0625, 0.0);
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! tactician.observe(0.0, &Kinematics::of(&him));
//! let own = OwnState::of(&me, &atmosphere)?;
//! let opponent = OpponentState::of(&him, &aircraft, &atmosphere)?;
//! let decision = tactician.step(0.0, &own, &opponent, &aircraft, &mut rng)?.expect("decides at t = 0");
//! assert!(decision.outcomes().len() >= 4);
//! let command = decision.command(me.throttle, 1);
//! assert!(matches!(command.kind, ManeuverKind::Turn | ManeuverKind::StraightUpright));
//! assert!((0.0..=1.0).contains(&command.load_factor_ratio));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod aircraft;
pub mod energy;
pub mod extrt;
pub mod fircon;
pub mod meintl;
pub mod predict;
pub mod radify;
pub mod react;
pub mod settings;
pub mod statet;
pub mod thrtl;
pub mod trynxt;
pub mod view;

pub use aircraft::{AircraftLimits, FlightCondition, TacticalAircraft};
pub use react::{
    current_situation, decide, select, Decision, DecisionDraws, OpponentState, OwnState, Pipeline,
    Tactician, TrialOutcome,
};
pub use settings::{TacticsConfig, TacticsSettings};
