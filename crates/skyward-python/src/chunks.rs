//! The engine-neutral chunk format of every distributed batch (`nav`, `combat`): a chunk is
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

use crate::{DataError, RunError};

/// One run of a chunk: its index and its figures, or why it failed.
#[derive(Serialize, Deserialize)]
struct ChunkRun<T> {
    index: usize,
    figures: Option<T>,
    failure: Option<String>,
}

/// The runs of one chunk as text (skipped runs, `None`, are left out: a chunk never stops).
pub fn encode<I, T: Serialize>(runs: Vec<Option<Run<I, T>>>) -> PyResult<String> {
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
/// `DataError` for a text that is not a chunk (`what` names the chunk function), a run outside
/// `0..runs`, or a run no chunk covers.
pub fn merge<I, T: DeserializeOwned>(
    runs: usize,
    chunks: &[String],
    what: &str,
) -> PyResult<Vec<Option<Run<I, T>>>> {
    let mut slots: Vec<Option<Run<I, T>>> = (0..runs).map(|_| None).collect();
    for text in chunks {
        let chunk: Vec<ChunkRun<T>> = serde_json::from_str(text)
            .map_err(|e| DataError::new_err(format!("not a {what} result: {e}")))?;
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
