//! # skyward-sim
//!
//! Rigid-body 6-DOF flight simulation on a flat, non-rotating earth, trim, and a
//! bug-following autopilot/pilot model. The seed 000 (Corley, MIT 1974, Boeing 707-320B)
//! validation runs built on it are studies (skyward-studies). Everything inside is SI; frames are NED (earth),
//! body (x fwd, y right, z down) and wind axes (skyward-core).
//!
//! ```
//! use skyward_sim::{trim, Environment, JetTransportSim, SimSettings, Simulation, TrimRequest, TrimSpeed};
//! let ac = JetTransportSim::b707_320b()?;
//! let env = Environment::seed000();
//! let settings = SimSettings::seed000();
//! let t = trim(&ac, &env, &settings, &TrimRequest::wings_level(10_668.0, TrimSpeed::Mach(0.78), 0.0))?;
//! assert!(t.residual_g.iter().all(|r| r.abs() < 1e-6));
//! let mut sim = Simulation::new(ac, env, settings, t.state, 0.0)?;
//! for _ in 0..50 { sim.step(&t.controls, 130.0)?; }
//! assert!((sim.state.altitude_m() - 10_668.0).abs() < 0.1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Stage pipeline ([`step`], spec nav4d-707 §3.10)
//!
//! ```text
//!  autopilot/pilot ─▶ 1 process_controls (limits, blow-down eq 2-18, flap travel)   once per step
//!                       + AircraftModel::hold_controls (the controls' share of the loads)
//!                     ┌──────────────── per RK stage (evaluate) ─────────────────┐
//!                     │ 2 atmosphere.at(h) → AirData                              │
//!                     │ 3 Airflow::from_state → TAS, α=atan2(w,u), β=asin(v/V), M, q̄│
//!                     │ 4 AircraftModel::loads_held → BodyLoads (eq 2-14 + thrust)│
//!                     │ 5 rigid_body → v̇ (eq 2-3), ω̇ (eq 2-4), q̇, ṗos (eq 2-9)     │
//!                     └───────────────────────────────────────────────────────────┘
//!                     6 integrate (RK4 / Euler / seed AB2 scheme)  7 checks (finite, α, h>0)
//! ```
//!
//! ## Seed-equation map
//!
//! | Seed 000 / spec | Here |
//! |---|---|
//! | eqs 2-1, 2-2, 2-10…2-13 (V, α, β; exact forms) | [`Airflow::from_state`] |
//! | eq 2-14 (wind → body forces), thrust on body x | [`BodyLoads::from_wind_forces`] |
//! | eq 2-3 (force equations) | [`rigid_body::translational_accel_m_s2`] |
//! | eq 2-4 (moments; coupled with Ixz, or seed EQMM decoupled) | [`rigid_body::angular_accel_rad_s2`], [`MomentEquations`] |
//! | eqs 2-5…2-8 (Euler rates, SICOS) | replaced by the quaternion ([`state`]) |
//! | eq 2-9, A-1-2 (position) | [`step::evaluate`] (RK4) / seed scheme in [`Simulation::step`] |
//! | eq A-1-1 (AB2 "trapezoidal") | `IntegratorKind::Ab2` seed scheme |
//! | eqs 2-15…2-26 (aero, engines) | skyward-aircraft, via [`b707`] |
//! | eq 3-7 (cockpit KIAS) | [`AirspeedLaw::Seed000Linear`] |
//! | §9 pilot stand-in | [`autopilot`], [`pilot`] |
//! | Table 5-1, Table 5-2, §7.2 V_max | `skyward_studies::seed000::{decel, climb, vmax}` |
#![warn(missing_docs)]

pub mod b707;
pub mod environment;
pub mod error;
pub mod model;
pub mod rigid_body;
pub mod state;
pub mod step;
pub mod trim;

pub use b707::JetTransportSim;
pub use environment::{Environment, Wind, WindLayerNed, G_SEED000_M_S2, MAX_WIND_LAYERS};
pub use error::{SimError, Stage};
pub use model::{AircraftModel, Airflow, BodyLoads, ControlLimits, Controls, Inertia};
pub use rigid_body::{MassProperties, MomentEquations};
pub use state::{AircraftState, StateDerivative, StateVector};
pub use step::{AirspeedLaw, Measurements, SimSettings, Simulation};
pub mod auto_flight;
pub mod autopilot;
pub mod pilot;
pub use auto_flight::AutoFlight;
pub use autopilot::{Autopilot, AutopilotGains, AutopilotTargets, SpeedTarget, VerticalTarget};
pub use pilot::{PilotImperfections, PilotModel};
pub use trim::{
    trim, LimitedControl, TrimControl, TrimFailure, TrimRequest, TrimResidual, TrimResult,
    TrimSpeed, TrimThrust, TrimTurn,
};
