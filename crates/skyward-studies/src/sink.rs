//! Where a run's output goes as it is computed: a [`Sink`] receives every output sample the
//! moment it exists and may stop the run, so a runner holds no history of its own and its
//! memory does not grow with the simulated duration (issue 9 items 3 and 4).
//!
//! ```text
//!  runner loop:  step ─► (output due?) ─► sink.sample(&s) ─► Continue | Break (stop after it)
//!                 └─────── sink.stop_requested()? between steps (an interrupt flag) ─► stop
//! ```
//!
//! The CLI's sink writes a CSV row per sample and reads an interrupt flag that its own signal
//! handler sets (a library never installs a handler); a test collects samples in a `Vec`;
//! a Monte Carlo run that needs only the arrival passes `()`, which discards them.
//!
//! ```
//! use std::ops::ControlFlow;
//! use skyward_studies::sink::Sink;
//!
//! let mut kept: Vec<f64> = Vec::new();
//! assert_eq!(kept.sample(&1.5), ControlFlow::Continue(()));
//! assert!(!kept.stop_requested());
//! assert_eq!(kept, [1.5]);
//! ```

use std::ops::ControlFlow;

/// Most output samples (CSV rows) one run may produce. A configuration whose duration over
/// output interval exceeds it is refused before the run: at ~200 bytes a CSV row this is a
/// 2 GB file, and a plot of it would hold every sample in memory.
pub const MAX_OUTPUT_SAMPLES: u64 = 10_000_000;

/// Receives the output samples of a run as they are computed.
pub trait Sink<S> {
    /// One output sample. `Break` stops the run right after this sample (e.g. after a
    /// write error the sink keeps for its caller).
    fn sample(&mut self, sample: &S) -> ControlFlow<()>;

    /// Asked between simulation steps; `true` stops the run before the next step (an
    /// interrupt flag). Default: never.
    fn stop_requested(&self) -> bool {
        false
    }
}

/// Keeps every sample (tests, plots).
impl<S: Clone> Sink<S> for Vec<S> {
    fn sample(&mut self, sample: &S) -> ControlFlow<()> {
        self.push(sample.clone());
        ControlFlow::Continue(())
    }
}

/// Discards every sample (a batch run that needs only the outcome).
impl<S> Sink<S> for () {
    fn sample(&mut self, _: &S) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

impl<S, T: Sink<S> + ?Sized> Sink<S> for &mut T {
    fn sample(&mut self, sample: &S) -> ControlFlow<()> {
        (**self).sample(sample)
    }
    fn stop_requested(&self) -> bool {
        (**self).stop_requested()
    }
}

/// What a Monte Carlo caller passes besides the inputs (the nav batch, the combat batch): a
/// progress callback (called once per finished run with the count so far) and a stop request
/// (read before each run starts; a run in flight finishes). Both optional.
#[derive(Clone, Copy, Default)]
pub struct BatchHooks<'a> {
    /// Progress, e.g. the CLI's bar.
    pub progress: Option<&'a (dyn Fn(usize) + Sync)>,
    /// `true` once the batch should start no more runs (e.g. SIGINT).
    pub stop: Option<&'a (dyn Fn() -> bool + Sync)>,
}

/// How a run that did not fail ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunEnd {
    /// The run reached its end (the full duration, the waypoint).
    Completed,
    /// The sink stopped it (an interrupt, a write error) after the step that ended at `t_s`.
    Stopped {
        /// Simulated time of the last completed step, s.
        t_s: f64,
    },
}

/// Number of output samples a run of `duration_s` with one sample every `interval_s` gives
/// (the first at t = 0), or `None` when the interval is not positive and finite.
pub fn output_samples(duration_s: f64, interval_s: f64) -> Option<f64> {
    (interval_s.is_finite() && interval_s > 0.0).then(|| (duration_s / interval_s).floor() + 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Stopper(usize);
    impl Sink<u32> for Stopper {
        fn sample(&mut self, _: &u32) -> ControlFlow<()> {
            self.0 += 1;
            if self.0 >= 2 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
        fn stop_requested(&self) -> bool {
            self.0 > 5
        }
    }

    #[test]
    fn forwarding_through_a_mutable_reference_keeps_both_methods() {
        let mut s = Stopper(0);
        fn through<K: Sink<u32>>(mut k: K) -> (ControlFlow<()>, bool) {
            (k.sample(&1), k.stop_requested())
        }
        assert_eq!(through(&mut s), (ControlFlow::Continue(()), false));
        assert_eq!(through(&mut s), (ControlFlow::Break(()), false));
        s.0 = 6;
        assert!(through(&mut s).1);
        assert_eq!(().sample(&3u8), ControlFlow::Continue(()));
    }

    #[test]
    fn sample_count_includes_the_start() {
        // 600 s at 1 s: t = 0, 1, …, 600.
        assert_eq!(output_samples(600.0, 1.0), Some(601.0));
        // The issue's 1.4 TB case: 1e6 s every 1e-4 s is 1e10 + 1 samples.
        assert_eq!(output_samples(1e6, 1e-4), Some(1e10 + 1.0));
        assert_eq!(output_samples(10.0, 0.0), None);
    }
}
