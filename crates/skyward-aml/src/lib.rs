//! # skyward-aml
//!
//! Adaptive Maneuvering Logic (seed 002, spec `aml-combat.md`): one-on-one air combat in which
//! each aircraft's logic evaluates trial maneuvers in maneuver planes and flies the best one.
//!
//! * [`state`] / [`command`] — per-aircraft engagement state (spec §3.1) and the maneuver
//!   command the tactics hand the dynamics;
//! * [`dynamics`] — EQMOTT (spec §4.3), FILTRT (§4.5), HUBLO (§4.8), quaternion steps (§2.7),
//!   the step of §3.3 item 7;
//! * `geometry` / `tactics` — RELGN, NORPLN, GETRXN, EXTRT, TRYNXT, PRESR/PRETNW, STATET,
//!   FIRCON, MEINTL, THRTL, RADIFY and the REACT pipeline (spec §4–§6); pure.
//! * [`error`] — [`AmlError`], the crate's one error type.
#![warn(missing_docs)]

pub mod command;
pub mod dynamics;
pub mod error;
pub mod state;

pub use error::AmlError;
