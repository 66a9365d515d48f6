//! Aircraft model forms as the simulation sees them ([`crate::AircraftModel`] implementations).
//!
//! * [`jet_transport`] — the seed-000 jet transport (707-320B): transport [`Controls`]
//!   (surfaces, throttle, spoiler, flap, gear), thrust along body x.
//! * [`reference_cruise`] — the 707 trimmed at FL350, Mach 0.78: the shared starting point of
//!   the doctest, tests, benches and the demo.

pub mod jet_transport;
pub mod reference_cruise;

pub use jet_transport::{Controls, JetTransportSim, TransportModel, POST_STALL_MARGIN_RAD};
pub use reference_cruise::{cruise_request, trimmed_cruise};
