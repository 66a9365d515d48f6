//! One performance point with the nozzle-angle optimisation (issue 10 item 7: ≤ 20 µs):
//! P_s at 3 g, Case 3, on `f15-stol-simple` and the tabular `f15-stol` (canard trim in every
//! force balance) at M 0.8 / 30,000 ft, Brent and the seed's search.

use criterion::{criterion_group, criterion_main, Criterion};
use skyward_aircraft::catalog::{load_aircraft, load_point_performance, Aircraft};
use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_perf::quantities::PerfPoint;
use skyward_perf::{Case, FlightPoint, Method, NozzleBounds, OptimiserSettings};

fn bench_aircraft(c: &mut Criterion, prefix: &str, a: &dyn PointPerformance) {
    let point = FlightPoint::new(0.8, 9144.0).expect("valid point");
    for (method, name) in [
        (Method::Brent, "ps_3g_case3_brent"),
        (
            Method::SeedSearch { step_deg: 2 },
            "ps_3g_case3_seed_search",
        ),
    ] {
        let p = PerfPoint {
            aircraft: a,
            point,
            power: PowerSetting::Military,
            weight_n: a.weight_n(),
            optimiser: OptimiserSettings {
                method,
                nozzle: NozzleBounds::Unconstrained,
            },
        };
        c.bench_function(&format!("{prefix}{name}"), |b| {
            b.iter(|| p.specific_excess_power(std::hint::black_box(3.0), Case::Vectored))
        });
    }
}

fn bench(c: &mut Criterion) {
    let Ok(Aircraft::FighterTvcSimple(simple)) = load_aircraft("f15-stol-simple") else {
        panic!("bundled f15-stol-simple must load");
    };
    bench_aircraft(c, "", &*simple);
    let tabular = load_point_performance("f15-stol").expect("bundled f15-stol must load");
    bench_aircraft(c, "tabular_", tabular.as_ref());
}

criterion_group!(benches, bench);
criterion_main!(benches);
