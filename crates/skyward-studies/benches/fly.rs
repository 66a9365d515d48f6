//! Benchmarks of the `b707 fly` runner on the bundled one-hour cruise
//! (`examples/b707/cruise-1h.toml`: FL350, M 0.78, 120 Hz, US 1976, autopilot holding Mach and
//! altitude), for 1 and for 10 hours (style §7). The throughput is in steps: equal rates for the
//! two mean the cost of a step does not grow with simulated time.
use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode, Throughput};
use skyward_studies::seed000::fly::{fly, Scenario};
use std::hint::black_box;

fn cruise(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/b707");
    let one_hour = Scenario::load(&dir.join("cruise-1h.toml")).unwrap();
    let model = one_hour.load_aircraft(&dir).unwrap();
    let mut g = c.benchmark_group("fly");
    // One flight per iteration, ten iterations: a 10-hour flight is seconds long.
    g.sample_size(10);
    g.sampling_mode(SamplingMode::Flat);
    g.warm_up_time(Duration::from_millis(500));
    for (name, hours, budget_s) in [("cruise_1h_120hz", 1.0, 5), ("cruise_10h_120hz", 10.0, 30)] {
        let scenario = Scenario {
            duration_s: 3600.0 * hours,
            ..one_hour.clone()
        };
        let steps = (scenario.duration_s / scenario.settings().dt_s).round() as u64;
        g.throughput(Throughput::Elements(steps));
        g.measurement_time(Duration::from_secs(budget_s));
        g.bench_function(name, |b| {
            b.iter(|| {
                // The samples go to a discarding sink: the bench times the run, not storage.
                let run = fly(&model, black_box(&scenario), ()).unwrap();
                assert!(run.completed());
                black_box(run.last)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, cruise);
criterion_main!(benches);
