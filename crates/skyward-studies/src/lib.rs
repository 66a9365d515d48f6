//! # skyward-studies
//!
//! The seeds' published studies and the scenario runners, built on the generic crates:
//! each study sets up a simulation (skyward-sim) of an aircraft model (skyward-aircraft),
//! flies it, possibly with a pure controller (skyward-nav4d) or over a Monte Carlo batch
//! (skyward-batch), and returns typed rows the CLI prints beside the published figures.
//! The generic crates hold no seed study; a study holds no physics of its own.
//!
//! | seed | study | here |
//! |---|---|---|
//! | 000 Table 5-1 | idle deceleration, altitude held | [`seed000::decel`] |
//! | 000 Table 5-2 | 320 KIAS / M 0.78 maximum-thrust climb | [`seed000::climb`] |
//! | 000 §7.2 | level V_max (thrust = drag) | [`seed000::vmax`] |
//! | 000 (scenario) | free flight of a scenario file with the autopilot | [`seed000::fly`] |
//! | 000 Chapter V, Table 5-3 | the 4-D controller flown by the 707 (closed loop), Table 5-3, Monte Carlo | [`seed000::closed_loop`], [`seed000::table_5_3`] |
//! | 002 §7.3, §8 | AML engagement files, summaries, the Figure 11–13 printouts | [`seed002`] |
//! | 001 Tables I–IX | thrust-vector point performance, seed vs ours, acceptance, Case-1 calibration | [`seed001`] |
//! | NESC | atmospheric check-cases 1–10 on the rotating-earth 6-DOF, against NASA's tools | [`nesc`] |
//!
//! Coming: `seed002` (AML engagements).
#![warn(missing_docs)]

pub mod nesc;
pub mod scenario;
pub mod seed000;
pub mod seed001;
pub mod seed002;
pub mod sink;
