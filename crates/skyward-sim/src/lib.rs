//! # skyward-sim
//!
//! placeholder docs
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
pub use environment::{Environment, Wind, G_SEED000_M_S2};
pub use error::{SimError, Stage};
pub use model::{AircraftModel, Airflow, BodyLoads, ControlLimits, Controls, Inertia};
pub use rigid_body::{MassProperties, MomentEquations};
pub use state::{AircraftState, StateDerivative, StateVector};
pub use step::{AirspeedLaw, Measurements, SimSettings, Simulation};
