//! The closed loop: the 4-D controller flown by the 6-DOF 707-320B (skyward-sim) with its
//! bug-following autopilot, scenario files, the Table 5-3 closed-loop runner and Monte Carlo.
//!
//! Seed 000 Chapter V (the piloted tests), spec nav4d-707 §8.9 (wind), §9 (pilot stand-in),
//! §10.7–10.9 (Table 5-3, acceptance). The controller itself (skyward-nav4d) stays pure; this
//! study feeds it the simulated measurements.
//!
//! ```text
//!  scenario.rs  NavScenario (TOML) ──setup()──► ClosedLoopSetup (SI)        setup.rs
//!  run.rs       run_closed_loop(&setup, sink) ──► ClosedLoopRun {start, arrival, outcome};
//!               every history sample ──► sink (crate::sink::Sink) as it is computed
//!  smoothness.rs  every navigation cycle: the bug's step (CAS) and the decision points
//!  table.rs     table_5_3_closed_loop(&options) ──► 15 rows, ours vs thesis
//!  batch.rs     run_monte_carlo(&setup, &random, runs, seed, progress) ──► MonteCarloSummary
//! ```

pub mod batch;
pub mod error;
pub mod feasibility;
pub mod run;
pub mod scenario;
pub mod setup;
pub mod smoothness;
pub mod table;

pub use batch::{
    check_random, monte_carlo_runs, replay_run, run_monte_carlo, sample_setup,
    summarise_monte_carlo, BatchHooks, DrawnInputs, MonteCarloSummary, RunFigures,
};
pub use error::ClosedLoopError;
pub use feasibility::{FeasibilityWatch, PREDICTED_MISS_TOLERANCE_S};
pub use run::{
    derived_time_limit_s, run_closed_loop, Arrival, ClosedLoopRun, HistorySample, StartWindow,
    TIME_LIMIT_MARGIN_S,
};
pub use scenario::{NavScenario, RandomSection};
pub use setup::{
    sim_wind, ChannelError, ClosedLoopSetup, InitialCondition, MeasurementErrors,
    WaypointConstraint,
};
pub use smoothness::{CommandSmoothness, CommandStep, DecisionEvent};
pub use table::{table_5_3_closed_loop, Table53ClosedLoopRow, Table53Options};
