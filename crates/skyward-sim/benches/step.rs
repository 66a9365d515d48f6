//! Benchmarks of the 6-DOF step and trim (style §7).
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_sim::*;
use std::hint::black_box;

fn setup(integrator: StepScheme) -> (Simulation<SixDof<JetTransportSim>>, Controls) {
    let settings = SimSettings {
        integrator,
        ..SimSettings::seed000()
    };
    let (sim, t) = models::trimmed_cruise(Environment::seed000(), settings).unwrap();
    (sim, t.controls)
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    g.throughput(Throughput::Elements(1));
    for (name, kind) in [
        ("step_6dof_707_rk4", StepScheme::Rk4),
        ("step_6dof_707_ab2", StepScheme::Seed000),
    ] {
        let (mut sim, u) = setup(kind);
        let start = sim.state;
        g.bench_function(name, |b| {
            b.iter(|| {
                if sim.t_s > 100.0 {
                    sim.state = start;
                    sim.t_s = 0.0;
                }
                sim.step(black_box(&u), 130.0).unwrap();
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("flight");
    g.sample_size(10);
    g.throughput(Throughput::Elements(180_000));
    for (name, kind) in [
        ("one_hour_flight_50hz", StepScheme::Rk4),
        ("one_hour_flight_50hz_ab2", StepScheme::Seed000),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let (mut sim, u) = setup(kind);
                for _ in 0..180_000 {
                    sim.step(&u, 130.0).unwrap();
                }
                black_box(sim.state)
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("trim");
    let ac = JetTransportSim::b707_320b().unwrap();
    let env = Environment::seed000();
    let settings = SimSettings::seed000();
    g.bench_function("trim_707_cruise", |b| {
        b.iter(|| trim(&ac, &env, &settings, black_box(&models::cruise_request())).unwrap())
    });
    g.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
