//! The P_s grid of `perf envelope` (issue 10 item 7): a 20 × 20 Mach × altitude grid, four
//! load factors, three Cases, on `f15-stol-simple` at maximum afterburner (rayon's pool; the
//! 100 × 100 command is timed whole, see the README).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_aircraft::catalog::{load_aircraft, Aircraft};
use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_perf::grid::{ps_grid, Axis, PointSettings, PsGridSpec};
use skyward_perf::{Case, OptimiserSettings};

fn bench(c: &mut Criterion) {
    let Ok(Aircraft::FighterTvcSimple(a)) = load_aircraft("f15-stol-simple") else {
        panic!("bundled f15-stol-simple must load");
    };
    let spec = PsGridSpec {
        mach: Axis::new("mach", 0.2, 2.5, 20).expect("axis"),
        pressure_altitude_m: Axis::new("pressure_altitude_m", 0.0, 18_288.0, 20).expect("axis"),
        load_factors: vec![1.0, 3.0, 5.0, 9.0],
        cases: vec![Case::Traditional, Case::Complete, Case::Vectored],
        settings: PointSettings {
            power: PowerSetting::MaxAfterburner,
            weight_n: a.weight_n(),
            optimiser: OptimiserSettings::default(),
        },
    };
    let mut group = c.benchmark_group("grid");
    group.throughput(Throughput::Elements(400));
    group.sample_size(20);
    group.bench_function("ps_grid_20x20_4n_3cases", |b| {
        b.iter(|| ps_grid(&*a, std::hint::black_box(spec.clone()), None))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
