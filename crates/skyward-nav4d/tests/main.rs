//! Integration tests of skyward-nav4d: Table 5-3 open-loop validation and controller behaviour.

use skyward_core::units::{ft_to_m, kt_to_m_s, nmi_to_m, M_PER_FT};
use skyward_nav4d::table_5_3::{table_5_3, Table53Row};
use skyward_nav4d::*;

fn waypoint(ata_s: f64) -> TimedWaypoint {
    TimedWaypoint {
        east_m: 0.0,
        north_m: 0.0,
        altitude_m: Some(ft_to_m(10_000.0)),
        cas_m_s: Some(kt_to_m_s(250.0)),
        ata_s,
    }
}

fn meas(t_s: f64, d_m: f64, h_m: f64, v_m_s: f64) -> Measurement {
    Measurement {
        t_s,
        fix: HorizontalFix::DistanceToGo { distance_m: d_m },
        altitude_m: h_m,
        tas_m_s: v_m_s,
        ground_speed_m_s: None,
        track_rad: None,
    }
}

/// EPTA/LPTA at the initial condition of a Table 5-3 test (clock starts at 0).
fn initial_window(profile: ControllerProfile, row: &Table53Row) -> Guidance {
    let nav = NavController::new(
        ControllerConfig::with_profile(profile),
        Route::direct(waypoint(row.ata_s)),
        WindForecast::None,
    )
    .unwrap();
    let m = meas(
        0.0,
        nmi_to_m(row.distance_nmi),
        ft_to_m(row.initial_altitude_ft),
        ft_to_m(row.initial_tas_ft_s),
    );
    nav.update(&mut NavState::default(), &m).unwrap()
}

fn mmss(t: f64) -> String {
    let s = t.round() as i64;
    format!("{}+{:02}", s / 60, s % 60)
}

/// Seed 000 Table 5-3 (thesis p. 97), spec §10.9 item 6: delay spread LPTA − EPTA at the initial
/// condition. Tolerances: 25,000-ft tests ±20 s (4A ±35 s) with the listing profile; 35,000-ft
/// tests ±20 s with the table-calibrated profile; 1B absolute EPTA and LPTA ±10 s.
#[test]
fn val_seed000_table_5_3_delay_spread() {
    let rows = table_5_3().unwrap();
    println!("test  h0_ft  D_nmi | profile          | EPTA ours/thesis | LPTA ours/thesis | spread ours/thesis  err_s | tol_s");
    let mut worst: f64 = 0.0;
    let mut failures = Vec::new();
    for row in &rows {
        let high = row.initial_altitude_ft > 30_000.0;
        let profile = if high {
            ControllerProfile::TableCalibrated
        } else {
            ControllerProfile::Listing
        };
        let g = initial_window(profile, row);
        let spread = g.lpta_s - g.epta_s;
        let thesis_spread = row.thesis_lpta_s - row.thesis_epta_s;
        let err = spread - thesis_spread;
        let tol = if row.test == "4A" { 35.0 } else { 20.0 };
        println!(
            "{:4} {:6} {:6.1} | {:16} | {:>7} / {:>6} | {:>7} / {:>6} | {:7.1} / {:6.1}  {:+6.1} | ±{}",
            row.test,
            row.initial_altitude_ft,
            row.distance_nmi,
            format!("{profile:?}"),
            mmss(g.epta_s),
            mmss(row.thesis_epta_s),
            mmss(g.lpta_s),
            mmss(row.thesis_lpta_s),
            spread,
            thesis_spread,
            err,
            tol
        );
        // Listing profile on the 35,000-ft tests for the record (known gap, §11 item 1).
        if high {
            let l = initial_window(ControllerProfile::Listing, row);
            println!(
                "      listing profile: EPTA {} LPTA {} spread err {:+.1} s (known §11 item 1 gap)",
                mmss(l.epta_s),
                mmss(l.lpta_s),
                l.lpta_s - l.epta_s - thesis_spread
            );
        }
        worst = worst.max(err.abs());
        if err.abs() > tol {
            failures.push(format!("{}: spread error {err:+.1} s > ±{tol} s", row.test));
        }
        if row.test == "1B" {
            let (de, dl) = (g.epta_s - row.thesis_epta_s, g.lpta_s - row.thesis_lpta_s);
            println!("      1B absolute: EPTA {de:+.1} s, LPTA {dl:+.1} s (tol ±10 s)");
            if de.abs() > 10.0 || dl.abs() > 10.0 {
                failures.push(format!(
                    "1B absolute EPTA {de:+.1} s / LPTA {dl:+.1} s > ±10 s"
                ));
            }
        }
    }
    println!("worst |spread error| = {worst:.1} s");
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Spec §10.9 item 6: 1A absolute with the table-calibrated profile 17+11 / 26+11 vs 17+10 / 26+10.
#[test]
fn val_seed000_table_5_3_test_1a_absolute_table_calibrated() {
    let rows = table_5_3().unwrap();
    let row = rows.iter().find(|r| r.test == "1A").unwrap();
    let g = initial_window(ControllerProfile::TableCalibrated, row);
    println!(
        "1A ours {} / {}  thesis {} / {}",
        mmss(g.epta_s),
        mmss(g.lpta_s),
        mmss(row.thesis_epta_s),
        mmss(row.thesis_lpta_s)
    );
    assert!((g.epta_s - row.thesis_epta_s).abs() < 10.0);
    assert!((g.lpta_s - row.thesis_lpta_s).abs() < 10.0);
}

#[test]
fn every_table_ata_is_feasible_at_the_start() {
    for row in table_5_3().unwrap() {
        let profile = if row.initial_altitude_ft > 30_000.0 {
            ControllerProfile::TableCalibrated
        } else {
            ControllerProfile::Listing
        };
        let g = initial_window(profile, &row);
        assert!(g.feasible, "{}", row.test);
        assert!(
            g.commanded_tas_m_s >= g.vmin_prime_m_s - 1e-9
                && g.commanded_tas_m_s <= g.vmax_prime_m_s + 1e-9
        );
        // Both initial conditions are above 25,000 ft or at it: 35k → Mach bug, 25k → KIAS bug.
        match g.cockpit {
            CockpitSpeed::Mach(m) => {
                assert!(row.initial_altitude_ft > 25_000.0 && m > 0.4 && m < 0.9)
            }
            CockpitSpeed::CasMS(c) => assert!(
                row.initial_altitude_ft <= 25_000.0 && c > kt_to_m_s(200.0) && c < kt_to_m_s(400.0)
            ),
        }
    }
}

fn nav(ata_s: f64) -> NavController {
    NavController::new(
        ControllerConfig::default(),
        Route::direct(waypoint(ata_s)),
        WindForecast::None,
    )
    .unwrap()
}

#[test]
fn infeasible_ata_saturates_and_reports_miss() {
    let m = meas(0.0, nmi_to_m(95.4), ft_to_m(25_000.0), ft_to_m(835.0));
    // ATA 10 min: earlier than EPTA (~12+42) → V'max, late by EPTA − ATA.
    let g = nav(600.0).update(&mut NavState::default(), &m).unwrap();
    assert!(!g.feasible);
    assert_eq!(g.commanded_tas_m_s, g.vmax_prime_m_s);
    assert!((g.predicted_miss_s - (g.epta_s - 600.0)).abs() < 1e-9 && g.predicted_miss_s > 0.0);
    // ATA 30 min: after LPTA → V'min, early (negative miss).
    let g = nav(1800.0).update(&mut NavState::default(), &m).unwrap();
    assert!(!g.feasible);
    assert_eq!(g.commanded_tas_m_s, g.vmin_prime_m_s);
    assert!((g.predicted_miss_s - (g.lpta_s - 1800.0)).abs() < 1e-9 && g.predicted_miss_s < 0.0);
    assert!(g.commanded_tas_m_s > kt_to_m_s(250.0) && g.commanded_tas_m_s < kt_to_m_s(350.0));
}

#[test]
fn recomputes_at_3_hz_on_its_own_schedule() {
    let nav = nav(1080.0);
    let mut state = NavState::default();
    let mut cycles = 0;
    let mut last_t = f64::NAN;
    for k in 0..=45 {
        // 15 Hz dynamics steps for 3 s.
        let t = k as f64 / 15.0;
        let d = nmi_to_m(95.4) - ft_to_m(835.0) * t;
        let g = nav
            .update(&mut state, &meas(t, d, ft_to_m(25_000.0), ft_to_m(835.0)))
            .unwrap();
        if g.computed_at_s != last_t {
            cycles += 1;
            last_t = g.computed_at_s;
            assert!(
                (t * 3.0 - (t * 3.0).round()).abs() < 1e-9,
                "cycle at t = {t}"
            );
        }
    }
    assert_eq!(cycles, 10); // t = 0, 1/3, …, 3
}

#[test]
fn never_commands_a_climb_along_a_flight() {
    let nav = nav(1080.0);
    let mut state = NavState::default();
    let d0 = nmi_to_m(95.4);
    for k in 0..3000 {
        let t = k as f64 / 3.0;
        let d = (d0 - 250.0 * t).max(0.0);
        // Wild altitudes, some far below the profile.
        let h = ft_to_m(25_000.0) - (k as f64 * 13.0) % 6_000.0;
        let g = nav.update(&mut state, &meas(t, d, h, 200.0)).unwrap();
        assert!(g.commanded_descent_rate_m_s >= 0.0);
        assert!(g.commanded_descent_rate_m_s <= nav.config().max_descent_rate_m_s() + 1e-12);
        assert!(
            g.commanded_tas_m_s.is_finite()
                && g.commanded_tas_m_s > 100.0
                && g.commanded_tas_m_s < 300.0
        );
        // EPTA ≤ LPTA is not guaranteed far off the profile (e.g. 10,000 ft high inside the
        // deceleration segment, where the listing's 800-ft tolerance lets the bounds cross by
        // a fraction of a second); the command must still stay between the extremes.
        assert!(
            g.epta_s.is_finite() && g.lpta_s.is_finite(),
            "{k} d={d} h={h} {g:?}"
        );
        let (lo, hi) = (
            g.vmin_prime_m_s.min(g.vmax_prime_m_s),
            g.vmin_prime_m_s.max(g.vmax_prime_m_s),
        );
        assert!(
            g.commanded_tas_m_s >= lo - 1e-9 && g.commanded_tas_m_s <= hi + 1e-9 || g.final_flag
        );
    }
}

#[test]
fn position_fix_gives_the_listing_distance_for_ic_2() {
    // Appendix B: IC 2 → Gardner is 95.0 nmi.
    let wp = TimedWaypoint {
        east_m: ft_to_m(-195_520.0),
        north_m: ft_to_m(180_140.0),
        ..waypoint(1080.0)
    };
    let nav = NavController::new(
        ControllerConfig::default(),
        Route::direct(wp),
        WindForecast::None,
    )
    .unwrap();
    let m = Measurement {
        fix: HorizontalFix::Position {
            east_m: ft_to_m(-742_359.0),
            north_m: ft_to_m(364_611.0),
        },
        ..meas(0.0, 0.0, ft_to_m(25_000.0), ft_to_m(835.0))
    };
    let g = nav.update(&mut NavState::default(), &m).unwrap();
    assert!((g.distance_to_go_m / nmi_to_m(1.0) - 95.0).abs() < 0.05);
}

#[test]
fn zero_wind_is_the_thesis_and_headwind_delays() {
    let m = meas(0.0, nmi_to_m(95.4), ft_to_m(25_000.0), ft_to_m(835.0));
    let calm = nav(1080.0).update(&mut NavState::default(), &m).unwrap();
    let layers = |speed_m_s: f64| {
        WindForecast::Layers(
            WindProfile::new(vec![
                WindLayer {
                    altitude_m: 0.0,
                    speed_m_s,
                    from_rad: 0.0,
                },
                WindLayer {
                    altitude_m: 10_000.0,
                    speed_m_s,
                    from_rad: 0.0,
                },
            ])
            .unwrap(),
        )
    };
    let mk = |w| {
        NavController::new(
            ControllerConfig::default(),
            Route::direct(waypoint(1080.0)),
            w,
        )
        .unwrap()
    };
    let zero = mk(layers(0.0))
        .update(
            &mut NavState::default(),
            &Measurement {
                track_rad: Some(0.3),
                ..m
            },
        )
        .unwrap();
    assert_eq!((calm.epta_s, calm.lpta_s), (zero.epta_s, zero.lpta_s));
    // 30 m/s from the north, flying north: headwind → both bounds later.
    let head = mk(layers(30.0))
        .update(
            &mut NavState::default(),
            &Measurement {
                track_rad: Some(0.0),
                ..m
            },
        )
        .unwrap();
    assert!(head.epta_s > calm.epta_s + 30.0 && head.lpta_s > calm.lpta_s + 60.0);
    let tail = mk(WindForecast::AlongTrack { speed_m_s: 30.0 })
        .update(&mut NavState::default(), &m)
        .unwrap();
    assert!(tail.epta_s < calm.epta_s - 30.0);
}

#[test]
fn config_from_toml_kebab_case_and_unknown_fields_rejected() {
    let c: ControllerConfig = toml::from_str(
        "profile = \"table-calibrated\"\ndecel_segment_ft = 91142.0\nsearch_max_passes = 6\n",
    )
    .unwrap();
    assert_eq!(c.profile, ControllerProfile::TableCalibrated);
    assert_eq!(c.decel_segment_ft, 91_142.0);
    assert_eq!(c.search_max_passes, Some(6));
    assert_eq!(c.accel_ft_s2, 1.75);
    assert!(toml::from_str::<ControllerConfig>("accel_ft_s = 1.0").is_err());
    let bad: ControllerConfig = toml::from_str("accel_ft_s2 = -1.0\nlookahead_s = 0.0").unwrap();
    match NavController::new(bad, Route::direct(waypoint(0.0)), WindForecast::None) {
        Err(NavError::InvalidConfig { problems }) => assert_eq!(problems.len(), 2),
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_measurement_is_an_error_not_a_panic() {
    let m = meas(0.0, f64::NAN, ft_to_m(25_000.0), ft_to_m(835.0));
    assert!(matches!(
        nav(1080.0).update(&mut NavState::default(), &m),
        Err(NavError::InvalidMeasurement {
            field: "distance_m",
            ..
        })
    ));
}

#[test]
fn zero_length_deceleration_segment() {
    let cfg = ControllerConfig {
        decel_segment_ft: 0.0,
        ..ControllerConfig::default()
    };
    let nav = NavController::new(cfg, Route::direct(waypoint(1080.0)), WindForecast::None).unwrap();
    let g = nav
        .update(
            &mut NavState::default(),
            &meas(0.0, nmi_to_m(95.4), ft_to_m(25_000.0), ft_to_m(835.0)),
        )
        .unwrap();
    assert_eq!(g.segment, Segment::Cruise);
    assert!(g.epta_s.is_finite() && g.epta_s < g.lpta_s);
    let _ = M_PER_FT;
}

// ---------------------------------------------------------------------------------------------
// Closed loop (6-DOF 707 + autopilot flying the bugs): issue 4 acceptance, spec §10.9 item 8.
// ---------------------------------------------------------------------------------------------

mod closed_loop {
    use skyward_core::units::{kt_to_m_s, m_s_to_kt};
    use skyward_nav4d::closed_loop::table::table_5_3_setup;
    use skyward_nav4d::closed_loop::*;
    use skyward_nav4d::table_5_3::table_5_3;
    use std::path::{Path, PathBuf};

    fn examples_dir() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/nav")
    }

    fn load(name: &str) -> (NavScenario, ClosedLoopSetup) {
        let path = examples_dir().join(name);
        let sc = NavScenario::load(&path).unwrap();
        let setup = sc.setup(path.parent().unwrap()).unwrap();
        (sc, setup)
    }

    fn mean_sd(xs: &[f64]) -> (f64, f64) {
        let n = xs.len() as f64;
        let m = xs.iter().sum::<f64>() / n;
        let v = xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
        (m, v.sqrt())
    }

    /// Seed 000 Table 5-3 flown in closed loop, zero wind (spec §10.9 item 8; issue 4 gate):
    /// every valid test |arrival error| ≤ 15 s and arrival CAS within ±10 kt of 250 KIAS.
    /// Ours (mean, sd) is printed beside the thesis pilots' +19 s ± 5 s (not a gate).
    #[test]
    fn val_seed000_table_5_3_closed_loop_zero_wind() {
        let rows = table_5_3_closed_loop(&Table53Options::default()).unwrap();
        println!("test  D_nmi | EPTA ours/thesis | LPTA ours/thesis |  ATA | arrival err ours/thesis | IAS err ours/thesis kt");
        let mut failures = Vec::new();
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for r in &rows {
            println!(
                "{:4} {:6.1} | {:7.0} / {:6.0} | {:7.0} / {:6.0} | {:4.0} | {:+9.2} / {:+4.0}{} | {:+6.2} / {:+4.0}",
                r.test, r.distance_nmi, r.epta_s, r.thesis_epta_s, r.lpta_s, r.thesis_lpta_s,
                r.ata_s, r.arrival_error_s, r.thesis_arrival_error_s,
                if r.valid { "" } else { " (invalid in thesis)" },
                r.airspeed_error_kt, r.thesis_airspeed_error_kt
            );
            assert!(r.feasible_at_start, "{}", r.test);
            if !r.valid {
                continue;
            }
            ours.push(r.arrival_error_s);
            theirs.push(r.thesis_arrival_error_s);
            if r.arrival_error_s.abs() > 15.0 {
                failures.push(format!(
                    "{}: arrival error {:+.1} s > ±15 s",
                    r.test, r.arrival_error_s
                ));
            }
            if r.airspeed_error_kt.abs() > 10.0 {
                failures.push(format!(
                    "{}: airspeed error {:+.1} kt > ±10 kt",
                    r.test, r.airspeed_error_kt
                ));
            }
        }
        let (m, s) = mean_sd(&ours);
        let (tm, ts) = mean_sd(&theirs);
        println!("14 valid tests: ours {m:+.2} s ± {s:.2} s; thesis pilots {tm:+.1} s ± {ts:.1} s (+19 ± 5)");
        assert!(failures.is_empty(), "{failures:#?}");
    }

    /// Wind (spec §8.9): 40-kt headwind forecast as 10 kt (30-kt error), feasible ATA.
    #[test]
    fn closed_loop_headwind_with_30_kt_forecast_error_meets_time() {
        let (sc, setup) = load("headwind.toml");
        assert!(setup.wind_aware);
        let err_kt = sc.wind.along_track_kt.unwrap() - sc.wind.forecast_along_track_kt.unwrap();
        assert_eq!(err_kt, -30.0);
        let run = run_closed_loop(&setup).unwrap();
        run.outcome.as_ref().unwrap();
        let a = run.arrival.unwrap();
        println!(
            "headwind 40 kt, forecast 10 kt: start EPTA {:.0} LPTA {:.0} (ATA {:.0}, feasible {}); \
             arrival error {:+.2} s, IAS error {:+.2} kt",
            run.start.epta_s, run.start.lpta_s, setup.waypoint.ata_s, run.start.feasible,
            a.arrival_error_s, m_s_to_kt(a.airspeed_error_m_s)
        );
        assert!(run.start.feasible);
        assert!(a.arrival_error_s.abs() <= 15.0, "{}", a.arrival_error_s);
        assert!(m_s_to_kt(a.airspeed_error_m_s).abs() <= 10.0);
    }

    /// Layered wind (altitude profile) in the sim; thesis controller (no forecast) and a
    /// wind-aware controller whose layered forecast is 30 kt too weak at every layer.
    #[test]
    fn closed_loop_layered_wind_forecast_wrong_by_30_kt() {
        let rows = table_5_3().unwrap();
        let row = rows.iter().find(|r| r.test == "1B").unwrap();
        let layers = |k: f64| {
            WindForecastLayers::build(&[
                (0.0, 20.0 * k),
                (15_000.0, 40.0 * k),
                (30_000.0, 60.0 * k),
            ])
        };
        for (name, aware, forecast) in [
            (
                "thesis controller, no forecast",
                false,
                skyward_nav4d::WindForecast::None,
            ),
            ("wind-aware, forecast 30 kt weak", true, layers_minus_30()),
        ] {
            let mut s = table_5_3_setup(row, &Table53Options::default()).unwrap();
            // Headwind: the wind blows from the course (107°).
            s.actual_wind = layers(1.0);
            s.forecast_wind = forecast;
            s.wind_aware = aware;
            let run = run_closed_loop(&s).unwrap();
            run.outcome.as_ref().unwrap();
            let a = run.arrival.unwrap();
            println!(
                "{name}: start feasible {} EPTA {:.0} LPTA {:.0}; arrival error {:+.2} s, IAS {:+.2} kt",
                run.start.feasible, run.start.epta_s, run.start.lpta_s, a.arrival_error_s,
                m_s_to_kt(a.airspeed_error_m_s)
            );
            assert!(
                a.arrival_error_s.abs() <= 15.0,
                "{name}: {}",
                a.arrival_error_s
            );
        }
    }

    struct WindForecastLayers;
    impl WindForecastLayers {
        fn build(alt_ft_speed_kt: &[(f64, f64)]) -> skyward_nav4d::WindForecast {
            skyward_nav4d::WindForecast::Layers(
                skyward_nav4d::WindProfile::new(
                    alt_ft_speed_kt
                        .iter()
                        .map(|&(h, v)| skyward_nav4d::WindLayer {
                            altitude_m: h * skyward_core::units::M_PER_FT,
                            speed_m_s: kt_to_m_s(v),
                            from_rad: 107f64.to_radians(),
                        })
                        .collect(),
                )
                .unwrap(),
            )
        }
    }
    fn layers_minus_30() -> skyward_nav4d::WindForecast {
        WindForecastLayers::build(&[(0.0, 0.0), (15_000.0, 10.0), (30_000.0, 30.0)])
    }

    /// Spec §11 item 16: an ATA before EPTA (or after LPTA) is flagged at the start with the
    /// predicted miss, and the run still completes.
    #[test]
    fn infeasible_ata_flagged_at_start_and_run_completes() {
        let rows = table_5_3().unwrap();
        let row = rows.iter().find(|r| r.test == "1B").unwrap();
        for ata_s in [600.0, 1500.0] {
            let mut s = table_5_3_setup(row, &Table53Options::default()).unwrap();
            s.waypoint.ata_s = ata_s;
            let run = run_closed_loop(&s).unwrap();
            run.outcome.as_ref().unwrap();
            let a = run.arrival.unwrap();
            println!(
                "ATA {ata_s}: feasible {} predicted miss {:+.1} s, actual {:+.1} s (EPTA {:.0}, LPTA {:.0})",
                run.start.feasible, run.start.predicted_miss_s, a.arrival_error_s,
                run.start.epta_s, run.start.lpta_s
            );
            assert!(!run.start.feasible);
            if ata_s < run.start.epta_s {
                assert!(run.start.predicted_miss_s > 0.0 && a.arrival_error_s > 0.0);
            } else {
                assert!(run.start.predicted_miss_s < 0.0 && a.arrival_error_s < 0.0);
            }
        }
    }

    #[test]
    fn stopped_run_keeps_its_history_and_error() {
        let rows = table_5_3().unwrap();
        let mut s = table_5_3_setup(&rows[1], &Table53Options::default()).unwrap();
        s.time_limit_s = 60.5;
        s.output_interval_s = 10.0;
        let run = run_closed_loop(&s).unwrap();
        assert!(matches!(run.outcome, Err(ClosedLoopError::Timeout { .. })));
        assert!(run.arrival.is_none());
        assert_eq!(run.history.len(), 7); // t = 0, 10, …, 60 s
    }

    /// Style §6 determinism: same seed ⇒ bit-identical batch on 1 and on 2 threads.
    #[test]
    fn det_monte_carlo_same_on_1_and_2_threads() {
        let (sc, setup) = load("monte-carlo.toml");
        let go = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| run_monte_carlo(&setup, &sc.random, 8, 99, None).unwrap())
        };
        let (a, b) = (go(1), go(2));
        println!("8-run batch: {a:?}");
        assert_eq!(a.runs + a.failed_runs, 8);
        assert_eq!(a, b);
        let bits = |s: &MonteCarloSummary| {
            s.errors_s
                .iter()
                .map(|e| e.map(f64::to_bits))
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&a), bits(&b));
    }

    #[test]
    fn bundled_scenarios_load_and_test_1a_is_embedded() {
        for f in ["test-1a.toml", "headwind.toml", "monte-carlo.toml"] {
            load(f);
        }
        let sc = NavScenario::parse(scenario::TEST_1A_TOML, "test-1a.toml").unwrap();
        assert_eq!(sc.waypoint.assigned_time_s, 1320.0);
        let (_, mc) = load("monte-carlo.toml");
        assert!(mc.pilot.is_some());
    }

    #[test]
    fn scenario_errors_name_line_and_field_and_come_all_at_once() {
        let text =
            scenario::TEST_1A_TOML.replace("tas_kt = 476.36", "tas_kt = 476.36\nspeed_kt = 3.0");
        let e = NavScenario::parse(&text, "x.toml").unwrap_err().to_string();
        assert!(e.contains("x.toml:") && e.contains("speed_kt"), "{e}");
        let text = scenario::TEST_1A_TOML
            .replace("tas_kt = 476.36", "tas_kt = 476.36\nmach = 0.8")
            .replace("cas_kt = 250.0", "cas_kt = 9.0")
            + "\n[wind]\nalong_track_kt = 10.0\nforecast_along_track_kt = 0.0\nwind_aware = false\n\
               [random]\nposition_noise_ft = { distribution = \"uniform\", min = 0.0, max = 1.0 }\n";
        let e = NavScenario::parse(&text, "x.toml").unwrap_err().to_string();
        for field in [
            "initial",
            "waypoint.cas_kt",
            "wind.wind_aware",
            "random.position_noise_ft",
        ] {
            assert!(e.contains(field), "{field} missing in {e}");
        }
    }
}
