//! Seed 002 (Burgin & Owens, NASA CR-2583, 1975: the Adaptive Maneuvering Logic program):
//! one-on-one air-combat engagements flown by the AML tactics of `skyward-aml`.
//!
//! - [`file`]: the engagement file (spec §7.3), its defaults and validation;
//! - [`summary`]: the engagement summary (duration, closest approach, offensive and weapon
//!   times, final state);
//! - [`printouts`]: the report's Figures 11–13 as typed rows and text.

pub mod batch;
pub mod error;
pub mod file;
pub mod matrix;
pub mod printouts;
pub mod run;
pub mod setup;
pub mod stepper;
pub mod summary;

pub use error::EngagementError;
pub use run::{run_engagement, EngagementRun, EngagementSample, Printout, SideSample};
pub use setup::{EngagementSetup, SideSetup};
pub use stepper::{EngagementStepper, ExternalControl, Phase};
