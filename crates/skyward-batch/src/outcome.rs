//! What became of every run of a batch: requested, completed and failed runs, and the
//! failures grouped by reason with their run indices, so that each can be replayed alone
//! ([`crate::rng_for_run`]`(seed, index)` gives a run its draws again).

use serde::Serialize;

/// One run of a batch: its index, the inputs it drew and its outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Run<I, R> {
    /// Run index (its random stream, see [`crate::rng_for_run`]).
    pub index: usize,
    /// The inputs the run drew (`None` when drawing them failed).
    pub inputs: Option<I>,
    /// Result of the run, or why it failed (as text: the failures of a batch are grouped and
    /// printed, not matched on).
    pub outcome: Result<R, String>,
}

/// Failed runs that share a reason.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct FailureGroup {
    /// The reason, with the numbers that differ from run to run replaced by `…`.
    pub reason: String,
    /// The full message of the first run of the group.
    pub example: String,
    /// Indices of the runs, ascending.
    pub runs: Vec<usize>,
}

/// The failures of `runs`, grouped by [`reason_key`] in order of their first run.
pub fn group_failures<I, R>(runs: &[Run<I, R>]) -> Vec<FailureGroup> {
    let mut groups: Vec<FailureGroup> = Vec::new();
    for run in runs {
        let Err(message) = &run.outcome else { continue };
        let reason = reason_key(message);
        match groups.iter_mut().find(|g| g.reason == reason) {
            Some(g) => g.runs.push(run.index),
            None => groups.push(FailureGroup {
                reason,
                example: message.clone(),
                runs: vec![run.index],
            }),
        }
    }
    groups
}

/// A failure message with every number (a word that parses as a number: `12.5`, `-3.2e-5`)
/// replaced by `…`, so that "diverged at t = 12.5 s" and "diverged at t = 830 s" share a
/// reason. Words are separated by white space and `,;:=()[]{}"'…`; names such as `b707-320b`
/// or `FL350` are kept.
pub fn reason_key(message: &str) -> String {
    let is_separator = |c: char| c.is_whitespace() || ",;:=()[]{}\"'…".contains(c);
    let mut out = String::with_capacity(message.len());
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        let number = word.chars().any(|c| c.is_ascii_digit())
            && word.trim_end_matches('.').parse::<f64>().is_ok();
        if number {
            out.push('…');
            if word.ends_with('.') {
                out.push('.');
            }
        } else {
            out.push_str(word);
        }
        word.clear();
    };
    for c in message.chars() {
        if is_separator(c) {
            flush(&mut word, &mut out);
            out.push(c);
        } else {
            word.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_masked_but_names_kept() {
        assert_eq!(
            reason_key("diverged at t = 12.5 s (alpha_rad -3.2e-5, stage 4)"),
            "diverged at t = … s (alpha_rad …, stage …)"
        );
        assert_eq!(
            reason_key("b707-320b: x2 at FL350"),
            "b707-320b: x2 at FL350"
        );
        assert_eq!(
            reason_key("drew -3.1, outside 0 to 5."),
            "drew …, outside … to …."
        );
    }

    #[test]
    fn failures_group_by_reason_in_order_of_first_run() {
        let runs: Vec<Run<f64, f64>> = vec![
            Run {
                index: 0,
                inputs: Some(1.0),
                outcome: Ok(0.5),
            },
            Run {
                index: 1,
                inputs: Some(2.0),
                outcome: Err("timeout after 2520 s".into()),
            },
            Run {
                index: 2,
                inputs: None,
                outcome: Err("drew -3, outside 0…5".into()),
            },
            Run {
                index: 3,
                inputs: Some(4.0),
                outcome: Err("timeout after 2600.5 s".into()),
            },
        ];
        let g = group_failures(&runs);
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].reason, "timeout after … s");
        assert_eq!(g[0].example, "timeout after 2520 s");
        assert_eq!(g[0].runs, [1, 3]);
        assert_eq!(g[1].runs, [2]);
    }
}
