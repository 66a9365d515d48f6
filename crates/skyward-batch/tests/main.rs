//! Integration tests of skyward-batch (single test binary, style §1).

use rand::Rng;
use rayon::ThreadPoolBuilder;
use skyward_batch::{run_batch, RandomInput, Summary};

/// A run that consumes a data-dependent amount of randomness, so any sharing of generators
/// between runs or dependence on scheduling would show up.
fn noisy_run(index: usize, rng: &mut skyward_batch::ChaCha8Rng) -> Vec<u64> {
    let wind = RandomInput::normal(0.0, 3.0).sampler().unwrap();
    let steps = 5 + (rng.random::<u32>() % 50) as usize + index % 7;
    let mut out = Vec::with_capacity(steps);
    let mut x = 0.0f64;
    for _ in 0..steps {
        x += wind.sample(rng);
        out.push(x.to_bits());
    }
    out
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

#[test]
fn determinism_same_seed_same_bits_on_1_and_4_threads() {
    let one = in_pool(1, || run_batch(500, 77, None, noisy_run));
    let four = in_pool(4, || run_batch(500, 77, None, noisy_run));
    assert_eq!(one.len(), 500);
    assert_eq!(one, four);
    // And the fallible variant agrees with the infallible one.
    let tried = in_pool(4, || {
        run_batch(500, 77, None, |i, rng| Ok::<_, String>(noisy_run(i, rng)))
    });
    assert!(tried.iter().zip(&one).all(|(t, o)| t.as_ref() == Ok(o)));
}

#[test]
fn determinism_progress_reaches_total_on_4_threads() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let max_seen = AtomicUsize::new(0);
    let progress = |done: usize| {
        max_seen.fetch_max(done, Ordering::Relaxed);
    };
    let out = in_pool(4, || run_batch(64, 1, Some(&progress), |i, _| i * 2));
    assert_eq!(out, (0..64).map(|i| i * 2).collect::<Vec<_>>());
    assert_eq!(max_seen.load(Ordering::Relaxed), 64);
}

#[test]
fn different_seeds_differ() {
    let a = run_batch(50, 1, None, noisy_run);
    let b = run_batch(50, 2, None, noisy_run);
    assert_ne!(a, b);
    // Every run differs, not just one.
    assert!(a.iter().zip(&b).all(|(x, y)| x != y));
}

#[test]
fn runs_within_a_batch_are_independent_streams() {
    let draws = run_batch(1000, 3, None, |_, rng| rng.random::<f64>());
    let mut sorted = draws.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    assert_eq!(sorted.len(), 1000, "no two runs share a stream");
    let s = Summary::from_values(&draws).unwrap();
    assert!(
        (s.mean - 0.5).abs() < 0.03,
        "mean of U(0,1) over runs: {}",
        s.mean
    );
}

#[test]
fn monte_carlo_summary_end_to_end() {
    let error = RandomInput::normal(1.0, 2.0).sampler().unwrap();
    let results = in_pool(4, || {
        run_batch(2000, 11, None, |i, rng| {
            if i % 100 == 0 {
                Err(format!("run {i} diverged"))
            } else {
                Ok(error.sample(rng))
            }
        })
    });
    let (s, failed) = Summary::from_results(&results).unwrap();
    assert_eq!(failed, 20);
    assert_eq!(s.runs, 1980);
    assert!((s.mean - 1.0).abs() < 0.15, "{}", s.mean);
    assert!((s.sd - 2.0).abs() < 0.15, "{}", s.sd);
}
