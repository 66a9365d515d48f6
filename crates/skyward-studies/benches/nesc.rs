//! Benchmarks of the NESC check-cases (style §7): one rotating-earth RK4 step of the
//! cannonball (case 6: WGS-84, J2, US 1976, DAVE-ML aero), and all ten cases of 30 s.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_sim::Simulation;
use skyward_studies::nesc::{bundled_case, run, NescScenario};
use std::hint::black_box;

fn nesc(c: &mut Criterion) {
    let path = bundled_case(6).unwrap();
    let setup = NescScenario::load(&path)
        .unwrap()
        .setup(path.parent().unwrap())
        .unwrap();
    let mut g = c.benchmark_group("nesc");
    g.throughput(Throughput::Elements(1));
    let mut sim = Simulation::from_setup(setup.setup.clone(), setup.initial_state, ());
    g.bench_function("step_earth_6dof_cannonball_rk4", |b| {
        b.iter(|| {
            if sim.t_s > 29.0 {
                sim.state = setup.initial_state;
                sim.t_s = 0.0;
            }
            sim.step(black_box(&()), 0.0).unwrap();
        })
    });
    g.finish();
    let setups: Vec<_> = (1..=10)
        .map(|n| {
            let p = bundled_case(n).unwrap();
            NescScenario::load(&p)
                .unwrap()
                .setup(p.parent().unwrap())
                .unwrap()
        })
        .collect();
    let mut g = c.benchmark_group("nesc_cases");
    g.sample_size(20);
    g.throughput(Throughput::Elements(10));
    g.bench_function("ten_cases_30_s", |b| {
        b.iter(|| {
            for s in &setups {
                run(black_box(s), &mut ()).unwrap();
            }
        })
    });
    g.finish();
}

criterion_group!(benches, nesc);
criterion_main!(benches);
