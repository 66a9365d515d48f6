//! A progress bar for long batches, on stderr.
//!
//! Hidden when the user asked for `--quiet` or when stderr is not a terminal (piped, CI,
//! tests), so logs and captured output never fill with bar redraws. [`Progress`] is `Sync`:
//! pass `Some(&progress.callback())` as the `progress` argument of
//! `skyward_batch::run_batch`, which reports the count of finished runs from worker threads.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A progress bar over `total` units (runs, steps). Drawing is throttled by indicatif.
pub struct Progress {
    bar: ProgressBar,
    /// Highest completed count reported so far; callbacks from worker threads can arrive
    /// slightly out of order, and the bar must never step back.
    done: AtomicU64,
    /// A bar drawn only once the work has run this long ([`Progress::delayed`]): when it
    /// started, the delay, and whether it is shown yet.
    delay: Option<(Instant, Duration, AtomicBool)>,
}

impl Progress {
    /// A bar over `total` units; hidden when `quiet` or stderr is not a terminal.
    pub fn new(total: u64, quiet: bool) -> Self {
        Self::with_visibility(total, !quiet && std::io::stderr().is_terminal())
    }

    fn with_visibility(total: u64, visible: bool) -> Self {
        Self::with_unit(total, visible, "runs", ProgressDrawTarget::stderr())
    }

    /// A bar drawn to `target` when `visible` (else hidden for good).
    fn with_unit(total: u64, visible: bool, unit: &str, target: ProgressDrawTarget) -> Self {
        let bar = if visible {
            let style = ProgressStyle::with_template(&format!(
                "{{bar:40.cyan/blue}} {{pos}}/{{len}} {unit}  {{elapsed_precise}} (eta {{eta}})"
            ))
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            ProgressBar::with_draw_target(Some(total), target).with_style(style)
        } else {
            ProgressBar::hidden()
        };
        bar.set_length(total);
        Progress {
            bar,
            done: AtomicU64::new(0),
            delay: None,
        }
    }

    /// A bar over `total` `unit`s (`"points"`) that appears only when the work is still
    /// running after `delay` (so quick runs print nothing); hidden as [`Progress::new`]
    /// otherwise.
    pub fn delayed(total: u64, quiet: bool, delay: Duration, unit: &str) -> Self {
        let visible = !quiet && std::io::stderr().is_terminal();
        // Drawn nowhere until the delay has passed (set_done switches it to stderr).
        let mut p = Self::with_unit(total, visible, unit, ProgressDrawTarget::hidden());
        if visible {
            p.delay = Some((Instant::now(), delay, AtomicBool::new(false)));
        }
        p
    }

    /// `true` when the bar is drawn.
    #[cfg(test)]
    fn is_visible(&self) -> bool {
        !self.bar.is_hidden()
    }

    /// Set the completed count (keeps the maximum seen, so out-of-order reports from
    /// parallel workers never move the bar back).
    pub fn set_done(&self, done: u64) {
        let previous = self.done.fetch_max(done, Ordering::Relaxed);
        if let Some((start, delay, shown)) = &self.delay {
            if start.elapsed() >= *delay && !shown.swap(true, Ordering::Relaxed) {
                self.bar.set_draw_target(ProgressDrawTarget::stderr());
            }
        }
        if done > previous {
            self.bar.set_position(done);
        }
    }

    /// Completed count so far.
    #[cfg(test)]
    fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }

    /// A callback for `skyward_batch::run_batch`'s `progress` argument.
    pub fn callback(&self) -> impl Fn(usize) + Sync + '_ {
        move |done| self.set_done(done as u64)
    }

    /// Finish and remove the bar from the terminal (the command prints its own summary).
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_sync<T: Sync>(_: &T) {}

    /// The shape of `run_batch`'s progress parameter.
    fn takes_progress(progress: Option<&(dyn Fn(usize) + Sync)>) {
        if let Some(report) = progress {
            for done in [1, 3, 2, 4] {
                report(done);
            }
        }
    }

    #[test]
    fn quiet_is_hidden_and_counts_still_work() {
        let p = Progress::new(4, true);
        assert!(!p.is_visible());
        assert_sync(&p);
        takes_progress(Some(&p.callback()));
        assert_eq!(p.done(), 4);
        p.finish();
    }

    #[test]
    fn out_of_order_reports_never_step_back() {
        let p = Progress::with_visibility(10, false);
        p.set_done(5);
        p.set_done(3);
        assert_eq!(p.done(), 5);
        std::thread::scope(|s| {
            for t in 0..4 {
                let p = &p;
                s.spawn(move || p.set_done(6 + t));
            }
        });
        assert_eq!(p.done(), 9);
    }

    #[test]
    fn test_stderr_is_not_a_terminal_so_bar_is_hidden() {
        // Under `cargo test` stderr is captured or piped; when run from a terminal with
        // --nocapture it may be visible, which is also correct.
        let p = Progress::new(3, false);
        assert_eq!(p.is_visible(), std::io::stderr().is_terminal());
        p.finish();
    }
}
