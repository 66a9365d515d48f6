//! `skyward combat batch`.

use std::path::{Path, PathBuf};

use clap::Args;
use skyward_studies::seed002::batch::run_combat_batch;
use skyward_studies::seed002::file::EngagementFile;
use skyward_studies::seed002::EngagementSetup;
use skyward_studies::sink::BatchHooks;

use crate::commands::common::batch_text::{counts_line, failure_lines, outcome, BatchCounts};
use crate::error::CliError;
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::ranges::NAV_RUNS;
use crate::writers::Progress;

/// Engagements of a batch when `--runs` is not given.
pub const DEFAULT_RUNS: usize = 1000;

/// `skyward combat batch`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// Engagement TOML file (randomisation is switched on whatever its `randomize`).
    engagement: PathBuf,
    /// Number of engagements, 1…1,000,000.
    #[arg(long, default_value_t = DEFAULT_RUNS)]
    runs: usize,
    /// Batch seed (default: the file's `seed`). Run i uses ChaCha8 stream i of this seed:
    /// the same result bit for bit on any number of threads.
    #[arg(long)]
    seed: Option<u64>,
    /// The statistics as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// No progress bar (it is also hidden when stderr is not a terminal).
    #[arg(long)]
    quiet: bool,
}

/// The setup and seed of `combat batch` over `file` (aircraft relative to `dir`): randomisation
/// on whatever the file's `randomize`, `runs` checked on [`NAV_RUNS`], the seed `seed` else the
/// file's.
///
/// # Errors
/// Exit 2: `--runs` out of range, a bad engagement setting or aircraft file.
pub fn batch_setup(
    mut file: EngagementFile,
    dir: &Path,
    runs: usize,
    seed: Option<u64>,
) -> Result<(EngagementSetup, u64), CliError> {
    file.randomize = true;
    NAV_RUNS.check(runs as f64)?;
    let seed = seed.unwrap_or(file.seed);
    Ok((EngagementSetup::new(&file, dir)?, seed))
}

pub fn run(a: &BatchArgs) -> Result<(), CliError> {
    let (setup, seed) = batch_setup(
        EngagementFile::load(&a.engagement)?,
        a.engagement.parent().unwrap_or(Path::new(".")),
        a.runs,
        a.seed,
    )?;
    let progress = Progress::new(a.runs as u64, a.quiet || a.json);
    let callback = progress.callback();
    let interrupt = Interrupt::install()?;
    let stop = || interrupt.is_set();
    let s = run_combat_batch(
        &setup,
        a.runs,
        seed,
        BatchHooks {
            progress: Some(&callback),
            stop: Some(&stop),
        },
    );
    progress.finish();
    let counts = BatchCounts {
        requested: s.requested_runs,
        completed: s.completed_runs,
        failed: s.failed_runs,
        skipped: s.skipped_runs,
    };
    if a.json {
        print_json(&s)?;
    } else {
        let mut out = Stdout::new();
        out.line(&counts_line(
            &a.engagement.display().to_string(),
            "engagements",
            seed,
            counts,
        ))?;
        out.line(&format!(
            "{:<28} {:>12} {:>12} {:>12} {:>12}",
            "over the completed runs", "mean", "sd", "min", "max"
        ))?;
        for f in &s.statistics {
            out.line(&format!(
                "{:<28} {:>12.4} {:>12.4} {:>12.4} {:>12.4}",
                f.field, f.mean, f.sd, f.min, f.max
            ))?;
        }
        if let Some(share) = s.attacker_advantage_share {
            out.line(&format!(
                "attacker had more offensive time than the target in {:.1} % of the completed runs",
                100.0 * share
            ))?;
        }
        for line in failure_lines(&s.failures) {
            out.line(&line)?;
        }
        out.finish()?;
    }
    outcome(counts)
}
