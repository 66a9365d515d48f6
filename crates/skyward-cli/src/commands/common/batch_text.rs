//! What every Monte Carlo command (`nav batch`, `combat batch`) prints and returns around its
//! own statistics: the counts line, the failure groups with their run indices, and the outcome
//! (interrupted → exit 130, failed runs → exit 1, after the summary was printed).

use skyward_batch::FailureGroup;

use crate::error::{CliError, RunError};

/// How many runs a batch asked for, finished, failed and never started.
#[derive(Debug, Clone, Copy)]
pub struct BatchCounts {
    /// Runs asked for.
    pub requested: usize,
    /// Runs that finished and are summarised.
    pub completed: usize,
    /// Runs that failed (not summarised).
    pub failed: usize,
    /// Runs never started because the batch was interrupted.
    pub skipped: usize,
}

/// `"FILE: N runs requested (seed S), C completed, F failed[, K not started (interrupted)]"`;
/// `noun` names a run (`runs`, `engagements`).
pub fn counts_line(label: &str, noun: &str, seed: u64, c: BatchCounts) -> String {
    format!(
        "{label}: {} {noun} requested (seed {seed}), {} completed, {} failed{}",
        c.requested,
        c.completed,
        c.failed,
        if c.skipped > 0 {
            format!(", {} not started (interrupted)", c.skipped)
        } else {
            String::new()
        }
    )
}

/// One line per failure group: its count, reason, every run index and an example message.
pub fn failure_lines(groups: &[FailureGroup]) -> Vec<String> {
    groups
        .iter()
        .map(|g| {
            let list: Vec<String> = g.runs.iter().map(usize::to_string).collect();
            format!(
                "failed, {} run{}: {} (runs {}; e.g. {})",
                g.runs.len(),
                if g.runs.len() == 1 { "" } else { "s" },
                g.reason,
                list.join(", "),
                g.example
            )
        })
        .collect()
}

/// The command's outcome once its summary is printed: exit 130 when runs were never started,
/// exit 1 when runs failed, else success.
pub fn outcome(c: BatchCounts) -> Result<(), CliError> {
    if c.skipped > 0 {
        return Err(CliError::Interrupted(format!(
            "after {} of {} runs ({} not started); the summary above is over the runs that finished",
            c.requested - c.skipped,
            c.requested,
            c.skipped
        )));
    }
    if c.failed > 0 {
        return Err(RunError::BatchFailures {
            failed: c.failed,
            requested: c.requested,
        }
        .into());
    }
    Ok(())
}
