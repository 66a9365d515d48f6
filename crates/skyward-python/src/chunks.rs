//! The batches of every system (`nav`, `combat`) behind one set of functions — `batch`,
//! `batch_plan`, `batch_chunk`, `batch_merge`, each naming its system — and the
//! engine-neutral chunk format of every distributed batch: a chunk is
//! the runs `start..stop` of a batch, each drawn from its stream of the whole batch, as JSON
//! text that travels between processes (Ray tasks, Dask, a job array); merging the chunks that
//! cover `0..runs` puts the runs back in index order for the batch's own summary, so the
//! result is the local batch's bit for bit whatever the chunking.
//!
//! Floats cross as JSON numbers: serde_json writes the shortest text that reads back to the
//! same `f64`, and reads it back exactly (its `float_roundtrip` feature, on in this crate).

use pyo3::prelude::*;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use skyward_batch::Run;

use crate::{
    combat, json_text, nav_batch_report, nav_chunk_runs, nav_plan, nav_summary, py_err, DataError,
    RunError, Source,
};

/// `(runs, seed)` a batch of `system` (`"nav"` or `"combat"`) over `source` uses: the
/// arguments', else the file's or the command's defaults, checked as the CLI checks them.
#[pyfunction]
#[pyo3(signature = (system, source, is_text = false, base_dir = None, runs = None, seed = None))]
fn batch_plan(
    py: Python<'_>,
    system: &str,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
    runs: Option<usize>,
    seed: Option<u64>,
) -> PyResult<(usize, u64)> {
    let src = Source::new(source, is_text, base_dir);
    match system {
        "nav" => py.detach(|| nav_plan(&src, runs, seed)),
        "combat" => py.detach(|| combat::plan(&src, runs, seed).map(|(_, r, s)| (r, s))),
        other => return Err(unknown_system(other)),
    }
    .map_err(py_err)
}

/// `skyward nav batch --json` or `skyward combat batch --json` of `source`: the summary's
/// JSON, on all cores.
#[pyfunction]
#[pyo3(signature = (system, source, is_text = false, base_dir = None, runs = None, seed = None))]
fn batch(
    py: Python<'_>,
    system: &str,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
    runs: Option<usize>,
    seed: Option<u64>,
) -> PyResult<String> {
    let src = Source::new(source, is_text, base_dir);
    match system {
        "nav" => json_text(
            &py.detach(|| nav_batch_report(&src, runs, seed))
                .map_err(py_err)?,
        ),
        "combat" => json_text(
            &py.detach(|| combat::batch(&src, runs, seed))
                .map_err(py_err)?,
        ),
        other => Err(unknown_system(other)),
    }
}

/// Runs `start..stop` of the `system` (`"nav"` or `"combat"`) batch of `source` with `seed`,
/// as an opaque text for [`batch_merge`]: each run draws from its stream of the whole batch,
/// so merging every chunk of `0..runs` gives exactly the local batch's summary, whatever the
/// chunking and wherever the chunks ran (Ray tasks, Dask, a job array).
#[pyfunction]
#[pyo3(signature = (system, source, start, stop, seed, is_text = false, base_dir = None))]
#[allow(clippy::too_many_arguments)]
fn batch_chunk(
    py: Python<'_>,
    system: &str,
    source: String,
    start: usize,
    stop: usize,
    seed: u64,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<String> {
    let src = Source::new(source, is_text, base_dir);
    let indices = start..stop.max(start);
    match system {
        "nav" => encode(
            py.detach(|| nav_chunk_runs(&src, seed, indices))
                .map_err(py_err)?,
        ),
        "combat" => encode(
            py.detach(|| combat::chunk_runs(&src, seed, indices))
                .map_err(py_err)?,
        ),
        other => Err(unknown_system(other)),
    }
}

/// The `system` batch's `--json` summary of `runs` runs with `seed` from the chunks of
/// [`batch_chunk`] covering `0..runs` (any order of chunks; runs are put in index order).
#[pyfunction]
fn batch_merge(system: &str, runs: usize, seed: u64, chunks: Vec<String>) -> PyResult<String> {
    match system {
        "nav" => nav_summary(runs, seed, merge(runs, &chunks)?),
        "combat" => combat::summary(runs, seed, merge(runs, &chunks)?),
        other => Err(unknown_system(other)),
    }
}

fn unknown_system(system: &str) -> PyErr {
    DataError::new_err(format!("system {system:?}: expected \"nav\" or \"combat\""))
}

/// Add this module's functions to the extension.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(batch_plan, m)?)?;
    m.add_function(wrap_pyfunction!(batch, m)?)?;
    m.add_function(wrap_pyfunction!(batch_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(batch_merge, m)?)?;
    Ok(())
}

/// One run of a chunk: its index and its figures, or why it failed.
#[derive(Serialize, Deserialize)]
struct ChunkRun<T> {
    index: usize,
    figures: Option<T>,
    failure: Option<String>,
}

/// The runs of one chunk as text (skipped runs, `None`, are left out: a chunk never stops).
fn encode<I, T: Serialize>(runs: Vec<Option<Run<I, T>>>) -> PyResult<String> {
    let chunk: Vec<ChunkRun<T>> = runs
        .into_iter()
        .flatten()
        .map(|r| {
            let (figures, failure) = match r.outcome {
                Ok(f) => (Some(f), None),
                Err(e) => (None, Some(e)),
            };
            ChunkRun {
                index: r.index,
                figures,
                failure,
            }
        })
        .collect();
    serde_json::to_string(&chunk).map_err(|e| RunError::new_err(e.to_string()))
}

/// Every run of `0..runs` from `chunks` (any order), in index order.
///
/// # Errors
/// `DataError` for a text that is not a chunk of this system, a run outside `0..runs`, or a
/// run no chunk covers.
fn merge<I, T: DeserializeOwned>(
    runs: usize,
    chunks: &[String],
) -> PyResult<Vec<Option<Run<I, T>>>> {
    let mut slots: Vec<Option<Run<I, T>>> = (0..runs).map(|_| None).collect();
    for text in chunks {
        let chunk: Vec<ChunkRun<T>> = serde_json::from_str(text)
            .map_err(|e| DataError::new_err(format!("not a batch_chunk result: {e}")))?;
        for r in chunk {
            let slot = slots.get_mut(r.index).ok_or_else(|| {
                DataError::new_err(format!("chunk run {} is outside 0..{runs}", r.index))
            })?;
            *slot = Some(Run {
                index: r.index,
                inputs: None,
                outcome: match (r.figures, r.failure) {
                    (Some(f), _) => Ok(f),
                    (None, Some(e)) => Err(e),
                    (None, None) => Err("run returned nothing".into()),
                },
            });
        }
    }
    if let Some(missing) = slots.iter().position(Option::is_none) {
        return Err(DataError::new_err(format!(
            "the chunks do not cover every run: run {missing} of 0..{runs} is missing"
        )));
    }
    Ok(slots)
}
