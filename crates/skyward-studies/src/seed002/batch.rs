//! Monte Carlo over one engagement (issue 11 item 4): RADIFY on, each run with its own
//! ChaCha8 stream from skyward-batch ([`skyward_batch::rng_for_run`]`(seed, i)`), so a batch is
//! bit-identical for a seed whatever the number of threads, and run `i` can be flown alone
//! with [`replay_run`].
//!
//! The statistics (mean, sd, min, max) are over the runs that completed; a run that failed
//! (an aircraft left its data's envelope) is counted and listed by reason with its index.

use serde::Serialize;
use skyward_batch::{group_failures, rng_for_run, run_batch_range, FailureGroup, Run, Summary};

use super::run::{run_engagement, EngagementRun};
use super::setup::EngagementSetup;
use super::summary::{statistic_fields, EngagementSummary};
use crate::sink::{BatchHooks, RunEnd};

/// Statistics of one summary field over the completed runs (the field's unit).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldStatistics {
    /// The summary field, as its JSON path (`attacker.weapon_time_s[0]`).
    pub field: &'static str,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

/// What a batch did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CombatBatchSummary {
    /// Runs asked for.
    pub requested_runs: usize,
    /// Runs that flew to t_end.
    pub completed_runs: usize,
    /// Runs that failed.
    pub failed_runs: usize,
    /// Runs not started because the batch was stopped.
    pub skipped_runs: usize,
    /// The batch seed.
    pub seed: u64,
    /// Statistics of every summary field over the completed runs (empty when none did).
    pub statistics: Vec<FieldStatistics>,
    /// Share of completed runs in which the attacker had more offensive time than the target.
    pub attacker_advantage_share: Option<f64>,
    /// The failures grouped by reason, with their run indices.
    pub failures: Vec<FailureGroup>,
}

fn one_run(
    setup: &EngagementSetup,
    index: usize,
    rng: &mut skyward_batch::ChaCha8Rng,
    stop: Option<&(dyn Fn() -> bool + Sync)>,
) -> Option<Run<(), EngagementSummary>> {
    if stop.is_some_and(|stop| stop()) {
        return None;
    }
    let run = run_engagement(setup, rng, (), ());
    Some(Run {
        index,
        inputs: None,
        outcome: match run.outcome {
            Ok(RunEnd::Completed) => Ok(run.summary),
            Ok(RunEnd::Stopped { t_s }) => Err(format!("stopped at t = {t_s} s")),
            Err(e) => Err(e.to_string()),
        },
    })
}

/// `runs` engagements of `setup` with randomisation as the setup has it, batch `seed`.
///
/// `hooks.progress` is called once per finished run; once `hooks.stop` returns `true` no
/// further run starts. Same seed ⇒ bit-identical result on any rayon thread count.
pub fn run_combat_batch(
    setup: &EngagementSetup,
    runs: usize,
    seed: u64,
    hooks: BatchHooks<'_>,
) -> CombatBatchSummary {
    summarise_combat_batch(runs, seed, combat_batch_runs(setup, seed, 0..runs, hooks))
}

/// Runs `indices` of the batch with `seed` (run `i` from stream `i` of the whole batch), in
/// index order; `None` for a run not started because `hooks.stop` said so. Chunks of
/// `0..runs` run anywhere (threads, processes, a cluster) and merged in index order give
/// exactly [`run_combat_batch`]'s summary through [`summarise_combat_batch`].
pub fn combat_batch_runs(
    setup: &EngagementSetup,
    seed: u64,
    indices: std::ops::Range<usize>,
    hooks: BatchHooks<'_>,
) -> Vec<Option<Run<(), EngagementSummary>>> {
    run_batch_range(indices, seed, hooks.progress, |i, rng| {
        one_run(setup, i, rng, hooks.stop)
    })
}

/// The batch summary of `runs` runs with `seed` from every run's result in index order
/// (`None`: skipped).
pub fn summarise_combat_batch(
    runs: usize,
    seed: u64,
    maybe: Vec<Option<Run<(), EngagementSummary>>>,
) -> CombatBatchSummary {
    let skipped_runs = maybe.iter().filter(|r| r.is_none()).count();
    let all: Vec<Run<(), EngagementSummary>> = maybe.into_iter().flatten().collect();
    let done: Vec<&EngagementSummary> =
        all.iter().filter_map(|r| r.outcome.as_ref().ok()).collect();
    let statistics = if done.is_empty() {
        Vec::new()
    } else {
        let fields: Vec<[(&'static str, f64); 14]> =
            done.iter().map(|s| statistic_fields(s)).collect();
        (0..14)
            .filter_map(|f| {
                let values: Vec<f64> = fields.iter().map(|x| x[f].1).collect();
                Summary::from_values(&values).ok().map(|s| FieldStatistics {
                    field: fields[0][f].0,
                    mean: s.mean,
                    sd: s.sd,
                    min: s.min,
                    max: s.max,
                })
            })
            .collect()
    };
    let attacker_advantage_share = (!done.is_empty()).then(|| {
        done.iter()
            .filter(|s| s.attacker.offensive_time_s > s.target.offensive_time_s)
            .count() as f64
            / done.len() as f64
    });
    CombatBatchSummary {
        requested_runs: runs,
        completed_runs: done.len(),
        failed_runs: all.len() - done.len(),
        skipped_runs,
        seed,
        statistics,
        attacker_advantage_share,
        failures: group_failures(&all),
    }
}

/// Run `index` of a batch with `seed`, alone (the same stream, the same engagement).
pub fn replay_run(setup: &EngagementSetup, seed: u64, index: usize) -> EngagementRun {
    run_engagement(setup, &mut rng_for_run(seed, index), (), ())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seed002::file::EngagementFile;
    use std::path::Path;

    #[test]
    fn a_batch_is_the_same_on_one_thread_and_on_four_and_replays_a_run() {
        let f = EngagementFile::parse(
            include_str!("../../../../examples/combat/offensive.toml"),
            "offensive.toml",
        )
        .unwrap();
        let mut f = f;
        f.run.t_end_s = 20.0;
        let setup = EngagementSetup::new(&f, Path::new(".")).unwrap();
        let pool = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
        };
        let one = pool(1).install(|| run_combat_batch(&setup, 12, 5, BatchHooks::default()));
        let four = pool(4).install(|| run_combat_batch(&setup, 12, 5, BatchHooks::default()));
        assert_eq!(one, four);
        assert_eq!(one.completed_runs + one.failed_runs, 12);
        assert_eq!(one.statistics.len(), 14);
        assert_eq!(one.statistics[0].field, "duration_s");
        // Every completed run lasts the 20 s.
        assert_eq!((one.statistics[0].mean, one.statistics[0].sd), (20.0, 0.0));
        // The runs differ (RADIFY draws from each run's stream).
        let off = &one.statistics[2];
        assert_eq!(off.field, "attacker.offensive_time_s");
        assert!(off.max > off.min, "{off:?}");
        // Run 3 alone is run 3 of the batch: its value is inside the batch's range.
        let r = replay_run(&setup, 5, 3);
        let t = r.summary.attacker.offensive_time_s;
        assert!(t >= off.min && t <= off.max);
        // Another seed, another batch.
        let other = run_combat_batch(&setup, 12, 6, BatchHooks::default());
        assert_ne!(other.statistics, one.statistics);
        // Chunks of 0..12 merged in index order are the whole batch, bit for bit.
        let mut chunks = Vec::new();
        for range in [0..5, 5..7, 7..12] {
            chunks.extend(combat_batch_runs(&setup, 5, range, BatchHooks::default()));
        }
        assert_eq!(summarise_combat_batch(12, 5, chunks), one);
    }
}
