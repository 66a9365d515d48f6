//! Aircraft model forms as the simulation sees them ([`crate::AircraftModel`] implementations).
//!
//! * [`jet_transport`] — the seed-000 jet transport (707-320B): transport [`Controls`]
//!   (surfaces, throttle, spoiler, flap, gear), thrust along body x.

pub mod jet_transport;

pub use jet_transport::{Controls, JetTransportSim, TransportModel, POST_STALL_MARGIN_RAD};
