//! One module per `skyward` command; each exposes `run(&Args) -> Result<(), CliError>`.

pub mod aircraft;
pub mod airspeed;
pub mod b707;
pub mod atmos;
pub mod demo;
