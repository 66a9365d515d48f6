//! Who flies the aircraft: the [`Pilot`] trait and its two implementations, the
//! bug-following [`autopilot`] and the imperfect [`pilot_model`] around it (spec nav4d-707 §9).

pub mod autopilot;
pub mod pilot;
pub mod pilot_model;

pub use pilot::Pilot;
