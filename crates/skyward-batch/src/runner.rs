//! The deterministic parallel runner: one independent random stream per run index.
//!
//! Run `i` of a batch with seed `s` always receives the generator [`rng_for_run`]`(s, i)`:
//! a [`ChaCha8Rng`] seeded with `seed_from_u64(s)` on stream `i`. The stream depends only
//! on `(seed, index)`, never on which thread runs it or in which order runs finish, so a
//! batch is bit-identical on 1 thread and on N (style §6, determinism). Results come back
//! in index order.
//!
//! A panic inside a run is propagated by rayon to the caller after the other runs stop;
//! runs that can fail on user input return `Result` (`R = Result<T, E>`): every run is attempted
//! and every result kept, in index order, and a failed run does not stop or change the others
//! (each has its own random stream), so `results[i]` is the same whether or not run `j` failed.

use std::sync::atomic::{AtomicUsize, Ordering};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// The random generator of run `index` in a batch seeded with `seed`.
///
/// `ChaCha8Rng::seed_from_u64(seed)` with `set_stream(index)`: 2⁶⁴ independent streams per
/// seed, each with a period far beyond any simulation. Exposed so a single run can be
/// replayed outside the batch (e.g. to debug run 417 of 1000).
pub fn rng_for_run(seed: u64, index: usize) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index as u64);
    rng
}

/// Run `f(index, rng)` for every index in `0..runs` in parallel (rayon's current pool) and
/// return the results in index order.
///
/// Each run gets its own generator [`rng_for_run`]`(seed, index)`, so the output depends
/// only on `(runs, seed, f)`, not on the thread count. `progress`, when given, is called
/// once per finished run with the number of runs finished so far (1…`runs`, from an atomic
/// counter). It is called from worker threads, so two calls may arrive slightly out of
/// order (4 after 5); a display should keep the maximum it has seen.
///
/// ```
/// use rand::Rng;
/// let draws = skyward_batch::run_batch(4, 7, None, |i, rng| (i, rng.random::<f64>()));
/// assert_eq!(draws.iter().map(|d| d.0).collect::<Vec<_>>(), [0, 1, 2, 3]);
/// assert_eq!(draws, skyward_batch::run_batch(4, 7, None, |i, rng| (i, rng.random::<f64>())));
/// // Runs that can fail: every result is kept, in index order.
/// let results = skyward_batch::run_batch(3, 1, None, |i, _rng| {
///     if i == 1 { Err(format!("run {i} diverged")) } else { Ok(i * 10) }
/// });
/// assert_eq!(results, [Ok(0), Err("run 1 diverged".to_string()), Ok(20)]);
/// ```
pub fn run_batch<R, F>(
    runs: usize,
    seed: u64,
    progress: Option<&(dyn Fn(usize) + Sync)>,
    f: F,
) -> Vec<R>
where
    R: Send,
    F: Fn(usize, &mut ChaCha8Rng) -> R + Sync,
{
    run_batch_range(0..runs, seed, progress, f)
}

/// [`run_batch`] over the run indices `indices` only: run `i` gets the same generator
/// [`rng_for_run`]`(seed, i)` as in the whole batch, so splitting `0..runs` into chunks (run on
/// other processes or machines, e.g. a cluster engine's tasks) and concatenating the chunks'
/// results in index order gives exactly `run_batch(runs, seed, …)`. `progress` counts the runs
/// finished in this call (1…`indices.len()`).
pub fn run_batch_range<R, F>(
    indices: std::ops::Range<usize>,
    seed: u64,
    progress: Option<&(dyn Fn(usize) + Sync)>,
    f: F,
) -> Vec<R>
where
    R: Send,
    F: Fn(usize, &mut ChaCha8Rng) -> R + Sync,
{
    let finished = AtomicUsize::new(0);
    indices
        .into_par_iter()
        .map(|index| {
            let mut rng = rng_for_run(seed, index);
            let result = f(index, &mut rng);
            if let Some(report) = progress {
                report(finished.fetch_add(1, Ordering::Relaxed) + 1);
            }
            result
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;
    use std::sync::atomic::AtomicUsize;

    #[test]
    fn rng_depends_only_on_seed_and_index() {
        let a: u64 = rng_for_run(3, 5).random();
        let b: u64 = rng_for_run(3, 5).random();
        let c: u64 = rng_for_run(3, 6).random();
        let d: u64 = rng_for_run(4, 5).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }

    #[test]
    fn results_in_index_order_and_progress_counts_every_run() {
        let calls = AtomicUsize::new(0);
        let max_seen = AtomicUsize::new(0);
        let progress = |done: usize| {
            calls.fetch_add(1, Ordering::Relaxed);
            max_seen.fetch_max(done, Ordering::Relaxed);
        };
        let out = run_batch(100, 0, Some(&progress), |i, _| i);
        assert_eq!(out, (0..100).collect::<Vec<_>>());
        assert_eq!(calls.load(Ordering::Relaxed), 100);
        assert_eq!(max_seen.load(Ordering::Relaxed), 100);
    }

    #[test]
    fn zero_runs_is_empty() {
        let out: Vec<u8> = run_batch(0, 0, None, |_, _| 1);
        assert!(out.is_empty());
    }

    #[test]
    fn failed_runs_are_kept_and_others_unchanged() {
        let all_ok = run_batch(10, 9, None, |_, rng| Ok::<f64, String>(rng.random()));
        let some_fail = run_batch(10, 9, None, |i, rng| {
            let x: f64 = rng.random();
            if i % 3 == 0 {
                Err(format!("run {i}"))
            } else {
                Ok(x)
            }
        });
        assert_eq!(some_fail.len(), 10);
        for (i, (a, b)) in all_ok.iter().zip(&some_fail).enumerate() {
            if i % 3 == 0 {
                assert_eq!(b, &Err(format!("run {i}")));
            } else {
                assert_eq!(a, b);
            }
        }
    }

    #[test]
    fn chunks_concatenated_in_index_order_are_the_whole_batch() {
        let f = |i: usize, rng: &mut ChaCha8Rng| (i, rng.random::<f64>());
        let whole = run_batch(10, 42, None, f);
        let mut chunks = run_batch_range(0..3, 42, None, f);
        chunks.extend(run_batch_range(3..4, 42, None, f));
        chunks.extend(run_batch_range(4..10, 42, None, f));
        assert_eq!(chunks, whole);
        assert!(run_batch_range(5..5, 42, None, f).is_empty());
    }
}
