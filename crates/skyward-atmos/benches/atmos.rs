//! Benchmarks of `skyward_atmos` (results in elements/s; numbers go in notes, not asserts).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_atmos::{airspeed, seed000, us1976};

/// Deterministic altitudes spread over the whole US 1976 range (a fixed LCG, seed 1976).
fn altitudes(n: usize, lo_m: f64, hi_m: f64) -> Vec<f64> {
    let mut state: u64 = 1976;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            lo_m + (hi_m - lo_m) * ((state >> 11) as f64 / (1u64 << 53) as f64)
        })
        .collect()
}

/// Sum of every field, so a benchmark pays for the whole evaluation.
fn all_fields(a: &skyward_atmos::AirData) -> f64 {
    a.temperature_k
        + a.pressure_pa
        + a.density_kg_m3
        + a.speed_of_sound_m_s
        + a.dynamic_viscosity_pa_s()
}

fn bench_atmos(c: &mut Criterion) {
    const N: usize = 1024;
    let mut group = c.benchmark_group("skyward_atmos");
    group.throughput(Throughput::Elements(N as u64));

    let zs = altitudes(N, us1976::ALTITUDE_MIN_M, us1976::ALTITUDE_MAX_M);
    group.bench_function("us1976_at_altitude", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &z in &zs {
                // Consume every field so no part of the evaluation is optimised away.
                acc += us1976(black_box(z), 0.0).map_or(0.0, |a| all_fields(&black_box(a)));
            }
            black_box(acc)
        })
    });

    let zs_seed = altitudes(N, seed000::ALTITUDE_MIN_M, seed000::ALTITUDE_MAX_M);
    group.bench_function("seed000_fast", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &z in &zs_seed {
                acc +=
                    seed000::seed000_fast(black_box(z)).map_or(0.0, |a| all_fields(&black_box(a)));
            }
            black_box(acc)
        })
    });

    let airs: Vec<_> = altitudes(N, 0.0, 20_000.0)
        .into_iter()
        .map(|z| us1976(z, 0.0).expect("in range"))
        .collect();
    // 50…300 m/s CAS (97…583 kt): the subsonic-CAS branch; the supersonic Newton branch costs more.
    let cas: Vec<f64> = altitudes(N, 50.0, 300.0);
    group.bench_function("cas_to_mach", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for (air, &v) in airs.iter().zip(&cas) {
                acc += airspeed::mach_from_cas(black_box(v), air).unwrap_or(0.0);
            }
            black_box(acc)
        })
    });
    group.finish();
}

criterion_group!(benches, bench_atmos);
criterion_main!(benches);
