//! # skyward-batch
//!
//! Deterministic parallel batch and Monte Carlo runs for every Skyward system: the same
//! seed gives bit-identical results on 1 thread or on N (style §6).
//!
//! ```text
//! scenario file ──serde──▶ RandomInput (normal / uniform, Validate)   random.rs
//!                                 │ sampler()
//!                                 ▼
//! run_batch(runs, seed, progress, |index, rng| …)                     runner.rs
//!     run i ◀── rng_for_run(seed, i) = ChaCha8 seeded by `seed`, stream i
//!     rayon over 0..runs, results in index order, progress(done) per finished run
//!                                 │ Vec<R> / Vec<Result<R, E>>
//!                                 ▼
//! Summary::from_values(&errors) → runs, mean, sd, min, max, worst_abs,  stats.rs
//!                                 within_fraction(t), abs_quantile(p)
//! Run { index, inputs, outcome } → group_failures → FailureGroup        outcome.rs
//!                                 { reason, example, runs: [indices] }
//! ```
//!
//! This crate holds no physics and cites no seed equation; it is the harness that the
//! physics crates' Monte Carlo studies run in.
//!
//! ```
//! use skyward_batch::{run_batch, RandomInput, Summary};
//!
//! // 1000 runs with a 5 kt (1 sd) wind error; the "result" is just the sampled error here.
//! let wind_error_kt = RandomInput::normal(0.0, 5.0).sampler()?;
//! let errors_kt = run_batch(1000, 2024, None, |_index, rng| wind_error_kt.sample(rng));
//! let summary = Summary::from_values(&errors_kt)?;
//! assert_eq!(summary.runs, 1000);
//! assert!((summary.sd - 5.0).abs() < 0.5);
//! assert!(summary.within_fraction(10.0) > 0.9); // ~95 % within 2 sd
//!
//! // Same seed, same bits.
//! assert_eq!(errors_kt, run_batch(1000, 2024, None, |_, rng| wind_error_kt.sample(rng)));
//! # Ok::<(), skyward_batch::BatchError>(())
//! ```
#![warn(missing_docs)]

pub mod error;
pub mod outcome;
pub mod random;
pub mod runner;
pub mod stats;

pub use error::BatchError;
pub use outcome::{group_failures, reason_key, FailureGroup, Run};
pub use rand_chacha::ChaCha8Rng;
pub use random::{Normal, RandomInput, Sampler, Uniform};
pub use runner::{rng_for_run, run_batch, run_batch_range};
pub use stats::Summary;
