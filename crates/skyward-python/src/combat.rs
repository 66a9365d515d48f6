//! `skyward.combat`: AML engagements (seed 002) as `skyward combat run` and `combat batch`,
//! and the engine-neutral chunks of a batch for `skyward.distributed.combat_batch`.

use pyo3::prelude::*;
use skyward_cli::commands::combat::batch::{batch_setup, DEFAULT_RUNS};
use skyward_cli::commands::combat::output::COMBAT_COLUMNS;
use skyward_cli::commands::combat::run::{fly_engagement, RunReport};
use skyward_cli::error::{CliError, RunError as CliRunError};
use skyward_studies::seed002::batch::{
    combat_batch_runs, run_combat_batch, summarise_combat_batch, CombatBatchSummary,
};
use skyward_studies::seed002::file::EngagementFile;
use skyward_studies::seed002::summary::EngagementSummary;
use skyward_studies::seed002::EngagementSetup;
use skyward_studies::sink::{BatchHooks, RunEnd};

use crate::{columns_dict, json_text, py_err, RunResult, Source};

fn engagement(src: &Source) -> Result<EngagementFile, CliError> {
    Ok(src.read(EngagementFile::load, EngagementFile::parse)?)
}

/// `skyward combat run --json` and `--csv`: one engagement, run 0 of a batch with the file's
/// seed. `(report_json, history, error)`; `error` is the CLI's message when the run failed
/// (the package raises `RunError` with the rows).
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None))]
fn combat_run(
    py: Python<'_>,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<RunResult<'_>> {
    let src = Source::new(source, is_text, base_dir);
    let (report, rows, error) = py
        .detach(|| -> Result<_, CliError> {
            let setup = EngagementSetup::new(&engagement(&src)?, src.dir())?;
            let mut rows = Vec::new();
            let run = fly_engagement(&setup, &mut rows, ());
            let report = serde_json::to_value(RunReport::new(&setup, &run))?.to_string();
            let error = match run.outcome {
                Ok(RunEnd::Completed) => None,
                Ok(RunEnd::Stopped { t_s }) => Some(format!("stopped at t = {t_s:.2} s")),
                Err(e) => Some(
                    CliError::run_failed_keeping(
                        CliRunError::Combat(Box::new(e)),
                        run.samples,
                        "samples",
                    )
                    .to_string(),
                ),
            };
            Ok((report, rows, error))
        })
        .map_err(py_err)?;
    Ok((report, columns_dict(py, COMBAT_COLUMNS, &rows)?, error))
}

/// The setup, runs and seed of a `combat batch` of `runs` (default 1000) with `seed` (default
/// the file's), checked as the CLI checks them.
pub(crate) fn plan(
    src: &Source,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Result<(EngagementSetup, usize, u64), CliError> {
    let runs = runs.unwrap_or(DEFAULT_RUNS);
    let (setup, seed) = batch_setup(engagement(src)?, src.dir(), runs, seed)?;
    Ok((setup, runs, seed))
}

/// `skyward combat batch --json`: the statistics, on all cores.
pub(crate) fn batch(
    src: &Source,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Result<CombatBatchSummary, CliError> {
    let (setup, runs, seed) = plan(src, runs, seed)?;
    Ok(run_combat_batch(&setup, runs, seed, BatchHooks::default()))
}

/// Engagements `indices` of the batch with `seed`, each from its stream of the whole batch
/// (for [`chunks`]).
pub(crate) fn chunk_runs(
    src: &Source,
    seed: u64,
    indices: std::ops::Range<usize>,
) -> Result<Vec<Option<skyward_batch::Run<(), EngagementSummary>>>, CliError> {
    let (setup, _) = batch_setup(engagement(src)?, src.dir(), 1, Some(seed))?;
    Ok(combat_batch_runs(
        &setup,
        seed,
        indices,
        BatchHooks::default(),
    ))
}

/// The `combat batch --json` statistics of `runs` runs with `seed` from every run in index
/// order.
pub(crate) fn summary(
    runs: usize,
    seed: u64,
    slots: Vec<Option<skyward_batch::Run<(), EngagementSummary>>>,
) -> PyResult<String> {
    json_text(&summarise_combat_batch(runs, seed, slots))
}

/// Add this module's functions to the extension.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(combat_run, m)?)?;
    Ok(())
}
