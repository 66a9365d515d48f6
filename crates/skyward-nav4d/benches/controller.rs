//! Benchmark of one navigation cycle (PROFL + MXASP + MNASP + CMSPC), EPTA/LPTA recomputed.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_core::units::{ft_to_m, kt_to_m_s, nmi_to_m};
use skyward_nav4d::*;
use std::hint::black_box;

fn controller(c: &mut Criterion) {
    let wp = TimedWaypoint {
        east_m: 0.0,
        north_m: 0.0,
        altitude_m: Some(ft_to_m(10_000.0)),
        cas_m_s: Some(kt_to_m_s(250.0)),
        ata_s: 1080.0,
    };
    let nav = NavController::new(
        ControllerConfig::default(),
        Route::direct(wp),
        WindForecast::None,
    )
    .unwrap();
    let meas = Measurement {
        t_s: 0.0,
        fix: HorizontalFix::DistanceToGo {
            distance_m: nmi_to_m(95.4),
        },
        altitude_m: ft_to_m(25_000.0),
        tas_m_s: ft_to_m(835.0),
        ground_speed_m_s: None,
        track_rad: None,
    };
    // Near the fix, where the stage-2 search runs.
    let near = Measurement {
        fix: HorizontalFix::DistanceToGo {
            distance_m: nmi_to_m(8.0),
        },
        altitude_m: ft_to_m(10_000.0),
        tas_m_s: ft_to_m(480.0),
        ..meas
    };
    let mut g = c.benchmark_group("controller");
    g.throughput(Throughput::Elements(1));
    let mut t = 0.0;
    g.bench_function("update_cruise", |b| {
        let mut state = NavState::default();
        b.iter(|| {
            t += 1.0 / 3.0; // every call is a due cycle: full recompute
            let m = Measurement { t_s: t, ..meas };
            black_box(nav.update(&mut state, black_box(&m)).unwrap())
        })
    });
    g.bench_function("update_stage2_search", |b| {
        let mut state = NavState::default();
        b.iter(|| {
            t += 1.0 / 3.0;
            let m = Measurement { t_s: t, ..near };
            black_box(nav.update(&mut state, black_box(&m)).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, controller);
criterion_main!(benches);
