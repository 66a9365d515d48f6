//! # skyward-nav4d
//!
//! Time-controlled (4-D) descent navigation after seed 000 (Corley, MIT 1974, Chapter IV and
//! Appendix B, program FOURD), specified in spec nav4d-707 §8. The controller is pure,
//! simulation-independent code: an immutable [`NavController`], a plain [`NavState`], and
//! [`NavController::update`]`(&self, &mut NavState, &Measurement) -> Result<Guidance, NavError>`.
//! All quantities are SI inside; the configuration file uses the seed's imperial units.
//!
//! The crate depends on skyward-core and skyward-atmos only, so another simulator (or a
//! flight-management prototype) can feed it. The closed loop that flies the controller on the
//! 6-DOF 707-320B with the bug-following autopilot, the scenario files, the Table 5-3 runners
//! and the Monte Carlo batches are a study: `skyward_studies::seed000::closed_loop`.
//!
//! ```text
//!  Measurement (t, position or DME, h, TAS[, GS, track])
//!      │ 3 Hz schedule (FORD1)
//!      ├─► profile.rs        segment, STG1/STG3, profile altitude          PROFL, S6xWP
//!      ├─► vertical.rs       ḣ_C, eqs 4-1/4-2, never a climb              PROFL
//!      ├─► arrival_window.rs EPTA/LPTA, 3 stages, eqs 4-6/4-7             MXASP MNASP MXAVR MNAVR
//!      │     limits.rs (MIMAS lines), wind.rs (forecast ground speed)
//!      ├─► speed_command.rs  eq 4-8, saturation, final change, Mach/KIAS  CMSPC FDESR
//!      └─► slew.rs           optional bug slew limits (CHNGR, VERRT words)
//!  Guidance ─► smoothness.rs  bug step (CAS) between cycles, decision points   (issue 14)
//! ```
//!
//! | Seed | Here |
//! |---|---|
//! | eq 3-4 (speed of sound), eq 3-7, S63WP IAS→TAS | [`airspeed`] |
//! | eq 4-1, 4-2 | [`vertical::descent_command`] |
//! | eq 4-3, 4-4 (T1, T2) | [`Guidance::t1_s`], [`Guidance::t2_s`] |
//! | eq 4-6, 4-7 | [`arrival_window::descent_average_m_s`] |
//! | eq 4-8 | [`speed_command::commanded_tas`] |
//! | Table 5-3, Chapter V piloted tests, §9 pilot stand-in, §8.9 wind | `skyward_studies::seed000` |
//!
//! ```
//! use skyward_nav4d::*;
//! use skyward_core::units::{ft_to_m, kt_to_m_s, nmi_to_m};
//!
//! let wp = TimedWaypoint { east_m: 0.0, north_m: 0.0, altitude_m: Some(ft_to_m(10_000.0)),
//!                          cas_m_s: Some(kt_to_m_s(250.0)), ata_s: 1080.0 };
//! let nav = NavController::new(ControllerConfig::default(), Route::direct(wp), WindForecast::None)?;
//! let mut state = NavState::default();
//! let meas = Measurement { t_s: 0.0, fix: HorizontalFix::DistanceToGo { distance_m: nmi_to_m(95.4) },
//!                          altitude_m: ft_to_m(25_000.0), tas_m_s: ft_to_m(835.0),
//!                          ground_speed_m_s: None, track_rad: None };
//! let g = nav.update(&mut state, &meas)?;
//! assert!(g.feasible && g.epta_s < 1080.0 && 1080.0 < g.lpta_s);
//! # Ok::<(), NavError>(())
//! ```
#![warn(missing_docs)]

pub mod airspeed;
pub mod arrival_window;
pub mod config;
pub mod controller;
pub mod error;
pub mod limits;
pub mod profile;
pub mod slew;
pub mod smoothness;
pub mod speed_command;
pub mod vertical;
pub mod wind;

pub use arrival_window::{Bound, WindowStage};
pub use config::{
    BreakpointSpeeds, BugSlew, ControllerConfig, ControllerProfile, DistanceMode, FinalChange,
    LookaheadSpeed, RampEntry, Stage3Extremes,
};
pub use controller::{Guidance, HorizontalFix, Measurement, NavController, NavState};
pub use error::{ConfigProblem, NavError};
pub use limits::SpeedLimits;
pub use profile::{DescentProfile, Route, Segment, TimedWaypoint};
pub use smoothness::DecisionPoint;
pub use speed_command::CockpitSpeed;
pub use wind::{WindForecast, WindLayer, WindProfile};
