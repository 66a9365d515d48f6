//! Benchmarks of rotation, quaternion and table kernels (criterion; results in elements/s).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use nalgebra::Vector3;
use skyward_core::quaternion::{quat_derivative, quat_from_euler, quat_step_exact};
use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};
use skyward_core::table::{OutOfRange, Table2D};
use std::hint::black_box;

fn rotation(c: &mut Criterion) {
    let mut g = c.benchmark_group("rotation");
    g.throughput(Throughput::Elements(1));
    let e = EulerAngles::new(0.1, 0.05, 1.2);
    g.bench_function("dcm_from_euler", |b| {
        b.iter(|| dcm_body_from_ned(black_box(&e)))
    });
    g.finish();
}

fn quaternion(c: &mut Criterion) {
    let mut g = c.benchmark_group("quaternion");
    g.throughput(Throughput::Elements(1));
    let q = quat_from_euler(&EulerAngles::new(0.1, 0.05, 1.2));
    // Typical 6-DOF rates at the seed's 1/15 s step (series branch) and a fast roll (trig branch).
    for (name, w) in [
        ("series", Vector3::new(0.05, 0.02, -0.01)),
        ("trig", Vector3::new(3.0, 1.0, 0.5)),
    ] {
        g.bench_with_input(BenchmarkId::new("quat_step_exact", name), &w, |b, w| {
            b.iter(|| quat_step_exact(black_box(&q), black_box(w), black_box(1.0 / 15.0)))
        });
    }
    let w = Vector3::new(0.05, 0.02, -0.01);
    g.bench_function("quat_derivative", |b| {
        b.iter(|| quat_derivative(black_box(q.quaternion()), black_box(&w)))
    });
    g.finish();
}

fn table(c: &mut Criterion) {
    let mut g = c.benchmark_group("table");
    // 20 α × 10 Mach grid, seeded query pattern (deterministic LCG).
    let x: Vec<f64> = (0..20).map(|i| -0.1 + 0.02 * i as f64).collect();
    let y: Vec<f64> = (0..10).map(|i| 0.1 * i as f64).collect();
    let values: Vec<f64> = (0..200).map(|i| (i as f64 * 0.37).sin()).collect();
    let t = Table2D::new(x, y, values, OutOfRange::Clamp).unwrap();
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let queries: Vec<(f64, f64)> = (0..1024)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let a = (state >> 11) as f64 / (1u64 << 53) as f64;
            let b = ((state >> 3) & 0xffff) as f64 / 65536.0;
            (-0.1 + 0.38 * a, 0.9 * b)
        })
        .collect();
    g.throughput(Throughput::Elements(queries.len() as u64));
    g.bench_function("table2d_eval", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &(a, m) in black_box(&queries) {
                s += t.eval(a, m).unwrap_or(0.0);
            }
            s
        })
    });
    g.finish();
}

criterion_group!(benches, rotation, quaternion, table);
criterion_main!(benches);
