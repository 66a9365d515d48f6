//! Benchmarks of the closed loop (style §7): one 6-DOF descent flown on the 4-D controller's
//! bugs, and a small Monte Carlo batch (for the 1,000-run estimate: ×1000/16 of its time).
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_studies::seed000::closed_loop::table::table_5_3_setup;
use skyward_studies::seed000::closed_loop::*;
use skyward_studies::seed000::table_5_3::table_5_3;
use std::hint::black_box;

fn closed_loop(c: &mut Criterion) {
    let rows = table_5_3().unwrap();
    // Test 1A: 35,000 ft, 125.4 nmi, ATA 22+00 (a 22-minute descent; the longest valid ATA,
    // 2C at 25+00, is ~14 % longer).
    let row = rows.iter().find(|r| r.test == "1A").unwrap();
    let setup = table_5_3_setup(row, &Table53Options::default()).unwrap();
    let mut g = c.benchmark_group("closed_loop");
    g.sample_size(20);
    g.throughput(Throughput::Elements(1));
    g.bench_function("closed_loop_test_1a_descent", |b| {
        b.iter(|| black_box(run_closed_loop(black_box(&setup), ()).unwrap().arrival))
    });
    // Test 2C: 35,000 ft, 122.8 nmi, ATA 25+00 — the "25-minute descent" target.
    let row_2c = rows.iter().find(|r| r.test == "2C").unwrap();
    let setup_2c = table_5_3_setup(row_2c, &Table53Options::default()).unwrap();
    g.bench_function("closed_loop_25_min_descent_test_2c", |b| {
        b.iter(|| black_box(run_closed_loop(black_box(&setup_2c), ()).unwrap().arrival))
    });
    let random = RandomSection {
        wind_error_kt: Some(skyward_batch::RandomInput::normal(0.0, 10.0)),
        airspeed_noise_kt: Some(skyward_batch::RandomInput::normal(0.0, 2.0)),
        ..RandomSection::default()
    };
    g.throughput(Throughput::Elements(16));
    g.sample_size(10);
    g.bench_function("monte_carlo_16_runs", |b| {
        b.iter(|| {
            black_box(run_monte_carlo(&setup, &random, 16, 1, BatchHooks::default()).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, closed_loop);
criterion_main!(benches);
