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
