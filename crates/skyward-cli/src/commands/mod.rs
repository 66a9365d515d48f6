//! One module per `skyward` command; each exposes `run(&Args) -> Result<(), CliError>`.

pub mod aircraft;
pub mod airspeed;
pub mod atmos;
pub mod b707;
pub mod demo;
pub mod nav;
