//! The closed loop's error type.
//!
//! Kept apart from [`NavError`] on purpose: the pure controller's error is `Clone + PartialEq`
//! (plain data that tests compare), while the closed loop wraps the simulation's and the data
//! loader's errors, which carry I/O sources and are neither.

use skyward_aircraft::DataError;
use skyward_batch::BatchError;
use skyward_nav4d::error::NavError;
use skyward_sim::SimError;

/// Everything a closed-loop run, scenario, Table 5-3 run or batch can fail with.
#[derive(Debug, thiserror::Error)]
pub enum ClosedLoopError {
    /// The 6-DOF simulation (trim or a step) failed.
    #[error("simulation: {0}")]
    Sim(#[from] SimError),
    /// The navigation controller rejected its configuration or a measurement.
    #[error("navigation controller: {0}")]
    Nav(#[from] NavError),
    /// A scenario or aircraft file could not be read, parsed or validated.
    #[error(transparent)]
    Data(#[from] DataError),
    /// A random input of a batch has bad parameters.
    #[error("batch: {0}")]
    Batch(#[from] BatchError),
    /// A `[random]` input of a batch is unusable: bad parameters, likely draws outside its
    /// physical range (before the batch), or one draw outside it (that run fails).
    #[error("{field}: {source}")]
    RandomInput {
        /// Field name (`random.weight_lb`).
        field: &'static str,
        /// What is wrong, with the values.
        source: BatchError,
    },
    /// A setup value is outside its allowed range.
    #[error("invalid closed-loop setting {field} = {value}: expected {expected}")]
    InvalidSetting {
        /// Field name (unit-suffixed).
        field: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, in words.
        expected: &'static str,
    },
    /// The waypoint was not passed within the time limit.
    #[error(
        "the waypoint was not passed within {limit_s} s (distance to go {distance_to_go_m:.0} m)"
    )]
    Timeout {
        /// Time limit, s.
        limit_s: f64,
        /// Along-course distance to go when the limit was reached, m.
        distance_to_go_m: f64,
    },
    /// The run was stopped (by its sink: an interrupt, a write error) before the waypoint.
    #[error("the run was stopped at t = {t_s:.1} s before reaching the waypoint")]
    Stopped {
        /// Simulated time when it stopped, s.
        t_s: f64,
    },
    /// The configuration would produce more output samples than a run may.
    #[error("output_interval_s = {output_interval_s} s over a run of up to {time_limit_s:.0} s gives {samples:.0} history samples; at most {max} are allowed")]
    TooManySamples {
        /// History interval, s.
        output_interval_s: f64,
        /// The run's time limit, s.
        time_limit_s: f64,
        /// Samples it would give.
        samples: f64,
        /// The limit ([`crate::sink::MAX_OUTPUT_SAMPLES`]).
        max: u64,
    },
    /// One test of the Table 5-3 closed-loop runner failed.
    #[error("Table 5-3 test {test}: {source}")]
    TableTest {
        /// Test name (e.g. `1B`).
        test: String,
        /// What went wrong.
        source: Box<ClosedLoopError>,
    },
}
