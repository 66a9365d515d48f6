//! The closed loop: the 4-D controller flown by the 6-DOF 707-320B (skyward-sim) with its
//! bug-following autopilot, scenario files, the Table 5-3 closed-loop runner and Monte Carlo.
//!
//! Seed 000 Chapter V (the piloted tests), spec nav4d-707 §8.9 (wind), §9 (pilot stand-in),
//! §10.7–10.9 (Table 5-3, acceptance). The controller itself (skyward-nav4d) stays pure; this
//! study feeds it the simulated measurements.
//!
//! ```text
//!  scenario.rs  NavScenario (TOML) ──setup()──► ClosedLoopSetup (SI)        setup.rs
//!  run.rs       run_closed_loop(&setup) ──► ClosedLoopRun {start, arrival, history, outcome}
//!  table.rs     table_5_3_closed_loop(&options) ──► 15 rows, ours vs thesis
//!  batch.rs     run_monte_carlo(&setup, &random, runs, seed, progress) ──► MonteCarloSummary
//! ```

pub mod batch;
pub mod error;
pub mod run;
pub mod scenario;
pub mod setup;
pub mod table;

pub use batch::{run_monte_carlo, MonteCarloSummary};
pub use error::ClosedLoopError;
pub use run::{run_closed_loop, Arrival, ClosedLoopRun, HistorySample, StartWindow};
pub use scenario::{NavScenario, RandomSection};
pub use setup::{
    sim_wind, ChannelError, ClosedLoopSetup, InitialCondition, MeasurementErrors,
    WaypointConstraint,
};
pub use table::{table_5_3_closed_loop, Table53ClosedLoopRow, Table53Options};
