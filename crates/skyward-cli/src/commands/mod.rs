//! One module per `skyward` command; each exposes `run(&Args) -> Result<(), CliError>`.
//! What several commands share lives in [`common`], so no command imports another's
//! internals.

pub mod aircraft;
pub mod airspeed;
pub mod atmos;
pub mod b707;
pub mod combat;
pub mod common;
pub mod demo;
pub mod nav;
pub mod nesc;
pub mod perf;
