//! Benchmark of one AML engagement (issue 11 item 7): the bundled
//! `examples/combat/offensive.toml`, 120 s at 1/16-s steps (1920 steps, both aircraft),
//! decisions every 0.8–1.2 s with RADIFY on, samples and printouts discarded. Target ≤ 5 ms
//! single-threaded.
use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode, Throughput};
use skyward_batch::rng_for_run;
use skyward_studies::seed002::{run_engagement, EngagementSetup};
use skyward_studies::sink::RunEnd;
use std::hint::black_box;

fn engagement(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/combat/offensive.toml");
    let setup = EngagementSetup::load(&path).unwrap();
    let mut g = c.benchmark_group("engagement");
    g.sample_size(20);
    g.sampling_mode(SamplingMode::Flat);
    g.warm_up_time(Duration::from_millis(500));
    g.measurement_time(Duration::from_secs(3));
    g.throughput(Throughput::Elements(setup.steps));
    let mut index = 0;
    g.bench_function("offensive_120s_dt_1_16", |b| {
        b.iter(|| {
            // A different stream each iteration: the mean over randomised engagements.
            index += 1;
            let run = run_engagement(black_box(&setup), &mut rng_for_run(1, index), (), ());
            assert!(matches!(run.outcome, Ok(RunEnd::Completed)));
            black_box(run.summary)
        })
    });
    g.finish();
}

criterion_group!(benches, engagement);
criterion_main!(benches);
