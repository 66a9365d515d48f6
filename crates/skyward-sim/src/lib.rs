//! # skyward-sim
//!
//! Time-stepped flight dynamics written once for every vehicle: a [`Dynamics`] trait and the
//! step engine [`Simulation<D>`](Simulation); the rigid-body 6-DOF on a flat, non-rotating
//! earth ([`SixDof`]) as the first dynamics, the rigid body on a rotating earth
//! ([`EarthSixDof`]: ECI state, WGS-84/sphere/flat, J2; the NESC check-cases) as the second; trim; and a bug-following autopilot and pilot
//! model behind one [`Pilot`] trait. The seed 000 (Corley, MIT 1974, Boeing 707-320B)
//! validation runs built on it are studies (skyward-studies). Everything inside is SI; frames
//! are NED (earth), body (x fwd, y right, z down) and wind axes (skyward-core).
//!
//! ```
//! use skyward_sim::{models, trim, Environment, JetTransportSim, SimSettings, Simulation};
//! // The 707 trimmed at FL350, Mach 0.78 (10,668 m), by hand …
//! let ac = JetTransportSim::b707_320b()?;
//! let (env, settings) = (Environment::seed000(), SimSettings::seed000());
//! let t = trim(&ac, &env, &settings, &models::cruise_request())?;
//! assert!(t.residual_g.iter().all(|r| r.abs() < 1e-6));
//! let mut sim = Simulation::new(ac, env, settings, t.state, t.controls)?;
//! for _ in 0..50 { sim.step(&t.controls, 130.0)?; }
//! assert!((sim.state.altitude_m() - 10_668.0).abs() < 0.1);
//! // … or as the shared fixture.
//! let (fixture, _) = models::trimmed_cruise(env, settings)?;
//! assert_eq!(fixture.state.altitude_m(), t.state.altitude_m());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Stage pipeline ([`step`], spec nav4d-707 §3.10; the numbering of [`Stage`])
//!
//! ```text
//!  Pilot ─▶ 1 controls: Dynamics::process_controls (the model's own: limits, blow-down
//!             eq 2-18, flap travel) + hold (the controls' share of the loads)  once per step
//!           ┌──────────────── per RK stage (Dynamics::derivative) ─────────────────┐
//!           │ 2 atmosphere → AirData                                               │
//!           │ 3 airflow: Airflow::from_state → TAS, α=atan2(w,u), β=asin(v/V), M, q̄ │
//!           │ 4 loads: AircraftModel::loads_held → BodyLoads (eq 2-14 + thrust vector)│
//!           │ 5 rigid body → v̇ (eq 2-3), ω̇ (eq 2-4), q̇, ṗos (eq 2-9)                │
//!           └──────────────────────────────────────────────────────────────────────┘
//!           6 integrate (StepScheme: RK4 / Euler / seed scheme)   7 checks (finite, h>0, α)
//! ```
//!
//! ## Seed-equation map
//!
//! | Seed 000 / spec | Here |
//! |---|---|
//! | eqs 2-1, 2-2, 2-10…2-13 (V, α, β; exact forms) | [`Airflow::from_state`] |
//! | eq 2-14 (wind → body forces), thrust vector | [`BodyLoads::from_wind_forces`], [`Thrust`] |
//! | eq 2-3 (force equations) | [`rigid_body::translational_accel_inv_mass_m_s2`] |
//! | eq 2-4 (moments; coupled with Ixz, or seed EQMM decoupled) | [`rigid_body::angular_accel_rad_s2`], [`MomentEquations`] |
//! | eqs 2-5…2-8 (Euler rates, SICOS) | replaced by the quaternion ([`state`]) |
//! | eq 2-9 (position) | [`six_dof::derivative`] (RK4, Euler) |
//! | eqs A-1-1, A-1-2 (seed "trapezoidal" scheme) | [`StepScheme::Seed000`], [`six_dof::seed_scheme`] |
//! | eqs 2-15…2-26 (aero, engines), Table 2-3 limits, eq 2-18 blow-down | skyward-aircraft, via [`models::jet_transport`] |
//! | eq 3-7 (cockpit KIAS) | [`AirspeedLaw::Seed000Linear`] (skyward-atmos) |
//! | §9 pilot stand-in | [`control::autopilot`], [`control::pilot_model`] |
//! | Table 5-1, Table 5-2, §7.2 V_max | `skyward_studies::seed000::{decel, climb, vmax}` |
#![warn(missing_docs)]

pub mod airflow;
pub mod auto_flight;
pub mod control;
pub mod dynamics;
pub mod earth_six_dof;
pub mod environment;
pub mod error;
pub mod loads;
pub mod measurements;
pub mod model;
pub mod model_scratch;
pub mod models;
pub mod rigid_body;
pub mod six_dof;
pub mod state;
pub mod step;
pub mod trim;

pub use airflow::Airflow;
pub use auto_flight::AutoFlight;
pub use control::autopilot::{
    Autopilot, AutopilotGains, AutopilotTargets, SpeedTarget, VerticalTarget,
};
pub use control::pilot_model::{PilotImperfections, PilotModel};
pub use control::Pilot;
pub use dynamics::Dynamics;
pub use earth_six_dof::{
    EarthEnvironment, EarthInitial, EarthOutputs, EarthScratch, EarthSixDof, EarthState,
    InitialRates,
};
pub use environment::{Environment, Wind, WindLayerNed, G_SEED000_M_S2, MAX_WIND_LAYERS};
pub use error::{SimError, Stage};
pub use loads::{BodyLoads, Thrust};
pub use measurements::Measurements;
pub use model::{AircraftModel, FlightEnvelope, Inertia};
pub use model_scratch::ModelScratch;
pub use models::{Controls, JetTransportSim, TransportModel};
pub use rigid_body::{MassProperties, MomentEquations};
pub use six_dof::SixDof;
pub use skyward_atmos::AirspeedLaw;
pub use state::{AircraftState, StateDerivative};
pub use step::{SimSettings, SimSetup, Simulation, StepScheme};
pub use trim::{
    trim, LimitedControl, TrimControl, TrimFailure, TrimRequest, TrimResidual, TrimResult,
    TrimSpeed, TrimThrust, TrimTurn,
};
