//! Integration tests of skyward-studies: the seed-000 studies (Table 5-3 open loop and closed
//! loop). The Table 5-1/5-2/V_max runs are tested in skyward-sim's suite for now.

use skyward_core::units::{ft_to_m, kt_to_m_s, nmi_to_m};
use skyward_nav4d::*;
use skyward_studies::seed000::table_5_3::{table_5_3, Table53Row};

/// EPTA/LPTA at the initial condition of a Table 5-3 test (clock starts at 0).
fn initial_window(profile: ControllerProfile, row: &Table53Row) -> Guidance {
    let wp = TimedWaypoint {
        east_m: 0.0,
        north_m: 0.0,
        altitude_m: Some(ft_to_m(10_000.0)),
        cas_m_s: Some(kt_to_m_s(250.0)),
        ata_s: row.ata_s,
    };
    let nav = NavController::new(
        ControllerConfig::with_profile(profile),
        Route::direct(wp),
        WindForecast::None,
    )
    .unwrap();
    let start = Measurement {
        t_s: 0.0,
        fix: HorizontalFix::DistanceToGo {
            distance_m: nmi_to_m(row.distance_nmi),
        },
        altitude_m: ft_to_m(row.initial_altitude_ft),
        tas_m_s: ft_to_m(row.initial_tas_ft_s),
        ground_speed_m_s: None,
        track_rad: None,
    };
    nav.update(&mut NavState::default(), &start).unwrap()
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

mod closed_loop {
    use skyward_core::units::{kt_to_m_s, m_s_to_kt};

    /// Bad numbers and impossible combinations in a nav file are refused at load, each at
    /// its own line and column, with the range and its unit.
    #[test]
    fn regress_issue_9_nav_file_numbers_are_refused_at_their_line() {
        let base = scenario::TEST_1A_TOML;
        let line_of =
            |text: &str, needle: &str| text.lines().position(|l| l.contains(needle)).unwrap() + 1;
        for (from, to, field, expected) in [
            (
                "heading_deg = 53.1",
                "heading_deg = nan",
                "initial.heading_deg",
                "a value in [-360, 360] deg",
            ),
            (
                "weight_lb = 225000.0",
                "weight_lb = 1e308",
                "aircraft.weight_lb",
                "a value in [50000, 400000] lb",
            ),
            (
                "cas_kt = 250.0",
                "cas_kt = -300.0",
                "waypoint.cas_kt",
                "a value in [100, 399] kt",
            ),
            (
                "profile = \"table-calibrated\"",
                "profile = \"table-calibrated\"\nlookahead_s = 1e308",
                "controller.lookahead_s",
                "a value in [1, 600] s",
            ),
            (
                "[controller]",
                "[sim]\natmosphere = { model = \"us1976\", isa_dev_k = 200 }\n[controller]",
                "sim.atmosphere.isa_dev_k",
                "a value in [-80, 60] K",
            ),
        ] {
            let text = base.replace(from, to);
            assert_ne!(text, base, "{from}");
            let Err(ClosedLoopError::Data(skyward_aircraft::DataError::Invalid { report, .. })) =
                NavScenario::parse(&text, "t.toml")
            else {
                panic!("{to}: expected a validation error");
            };
            let p = report
                .problems()
                .iter()
                .find(|p| p.field == field)
                .unwrap_or_else(|| panic!("{to}: {report}"));
            assert_eq!(p.expected, expected);
            let key = field.rsplit('.').next().unwrap();
            let needle = to.lines().find(|l| l.contains(key)).unwrap();
            assert_eq!(
                p.location.map(|l| l.0),
                Some(line_of(&text, needle)),
                "{p:?}"
            );
        }
        // Inline tables deny unknown fields and the seed atmosphere's deviation.
        for (bad, says) in [
            (
                "{ model = \"us1976\", isa_dev = 15 }",
                "unknown field `isa_dev`",
            ),
            (
                "{ model = \"seed000-fast\", isa_dev_k = 15 }",
                "needs model = \"us1976\"",
            ),
        ] {
            let text = base.replace(
                "[controller]",
                &format!("[sim]\natmosphere = {bad}\n[controller]"),
            );
            let err = NavScenario::parse(&text, "t.toml").unwrap_err().to_string();
            let line = line_of(&text, "atmosphere =");
            assert!(
                err.contains(says) && err.contains(&format!("t.toml:{line}:")),
                "{err}"
            );
        }
        // Wind layers out of order: located at the offending layer.
        let text = scenario::TEST_1A_TOML.replace(
            "[controller]",
            "[wind]\nlayers = [\n  { altitude_ft = 20000.0, speed_kt = 20.0, from_deg = 260.0 },\n  { altitude_ft = 10000.0, speed_kt = 50.0, from_deg = 270.0 },\n]\n[controller]",
        );
        let Err(ClosedLoopError::Data(skyward_aircraft::DataError::Invalid { report, .. })) =
            NavScenario::parse(&text, "t.toml")
        else {
            panic!("expected a validation error");
        };
        let p = &report.problems()[0];
        assert_eq!(p.field, "wind.layers[1].altitude_ft");
        assert_eq!(p.found, "10000 after 20000");
        assert_eq!(
            p.location.map(|l| l.0),
            Some(line_of(&text, "altitude_ft = 10000.0, speed_kt = 50.0"))
        );
    }
    use skyward_studies::seed000::closed_loop::table::table_5_3_setup;
    use skyward_studies::seed000::closed_loop::*;
    use skyward_studies::seed000::table_5_3::table_5_3;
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
        let run = run_closed_loop(&setup, ()).unwrap();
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
            let run = run_closed_loop(&s, ()).unwrap();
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
            let run = run_closed_loop(&s, ()).unwrap();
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
        s.time_limit_s = Some(60.5);
        s.output_interval_s = 10.0;
        let mut history = Vec::new();
        let run = run_closed_loop(&s, &mut history).unwrap();
        assert!(matches!(run.outcome, Err(ClosedLoopError::Timeout { .. })));
        assert!(run.arrival.is_none());
        assert_eq!(history.len(), 7); // t = 0, 10, …, 60 s
        assert_eq!(run.samples, 7);
        assert_eq!(run.last.map(|h| h.t_s), history.last().map(|h| h.t_s));
    }

    /// Issue 9 item 5: 400 nmi with test 1A's ATA (1320 s) is unachievable late; the run
    /// limit follows the start window, so the run completes saturated and reports the miss.
    #[test]
    fn regress_issue_9_late_arrival_completes_saturated() {
        let path = examples_dir().join("test-1a.toml");
        let text = std::fs::read_to_string(&path)
            .unwrap()
            .replace("distance_nmi = 125.4", "distance_nmi = 400.0");
        let sc = NavScenario::parse(&text, "late.toml").unwrap();
        let setup = sc.setup(&examples_dir()).unwrap();
        let run = run_closed_loop(&setup, ()).unwrap();
        assert!(!run.start.feasible && run.start.predicted_miss_s > 0.0);
        // The limit is the later of ATA and LPTA plus 20 min, beyond the old ATA + 1200 s.
        assert_eq!(
            run.time_limit_s,
            run.start.lpta_s.max(1320.0)
                + skyward_studies::seed000::closed_loop::run::TIME_LIMIT_MARGIN_S
        );
        assert!(run.time_limit_s > 2520.0);
        let start = run.start;
        let a = run.arrived().unwrap();
        println!(
            "400 nmi: EPTA {:.0} s, predicted miss {:+.0} s, arrival error {:+.0} s",
            start.epta_s, start.predicted_miss_s, a.arrival_error_s
        );
        // Flying the fastest schedule, it arrives near the EPTA: later than the old limit.
        assert!(a.arrival_time_s > 2520.0);
        assert!((a.arrival_time_s - start.epta_s).abs() < 0.05 * start.epta_s);
    }

    /// Issue 9 item 7: test 1A arrives on time; the closing window's 2.4-ms rounding at the
    /// last cycle is not a lost ATA. The headwind of the CLI test is.
    #[test]
    fn regress_issue_9_on_time_arrival_is_not_a_lost_ata() {
        let (_, setup) = load("test-1a.toml");
        let mut history = Vec::new();
        let run = run_closed_loop(&setup, &mut history).unwrap();
        assert!(
            history.iter().any(|h| !h.feasible),
            "the controller's raw flag did trip"
        );
        assert!(run.feasibility.became_lost().is_none());
        assert!(
            run.feasibility.last_predicted_miss_s().unwrap().abs() < PREDICTED_MISS_TOLERANCE_S
        );
        assert!(run.arrival_error_s().unwrap().abs() < 0.01);
    }

    /// A sink that stops the run: the samples before it are delivered, the outcome says so.
    #[test]
    fn a_sink_can_stop_a_run_between_steps() {
        struct StopAfter(Vec<HistorySample>, f64);
        impl skyward_studies::sink::Sink<HistorySample> for StopAfter {
            fn sample(&mut self, h: &HistorySample) -> std::ops::ControlFlow<()> {
                self.0.push(*h);
                std::ops::ControlFlow::Continue(())
            }
            fn stop_requested(&self) -> bool {
                self.0.last().is_some_and(|h| h.t_s >= self.1)
            }
        }
        let (_, setup) = load("test-1a.toml");
        let mut sink = StopAfter(Vec::new(), 25.0);
        let run = run_closed_loop(&setup, &mut sink).unwrap();
        assert_eq!(sink.0.len(), 4); // t = 0, 10, 20, 30 s
        assert!(matches!(
            run.outcome,
            Ok(skyward_studies::sink::RunEnd::Stopped { .. })
        ));
        assert!(matches!(
            run.arrived(),
            Err(ClosedLoopError::Stopped { .. })
        ));
    }

    /// Issue 9 item 6: every run accounted for; a draw outside its range fails that run
    /// (listed with its index), a distribution that makes such draws likely is refused.
    #[test]
    fn regress_issue_9_monte_carlo_reports_and_range_checks_its_draws() {
        let (sc, setup) = load("monte-carlo.toml");
        let mut random = sc.random;
        // A wide weight distribution (mean ± 4 sd = -15,000…465,000 lb) is refused.
        random.weight_lb = Some(skyward_batch::RandomInput::normal(225_000.0, 60_000.0));
        let e = run_monte_carlo(&setup, &random, 4, 1, BatchHooks::default()).unwrap_err();
        assert!(
            matches!(
                e,
                ClosedLoopError::RandomInput {
                    field: "random.weight_lb",
                    ..
                }
            ),
            "{e}"
        );
        // A pilot delay that always draws -3 s: every run fails for that reason.
        let mut random = sc.random;
        random.pilot_delay_s = Some(skyward_batch::RandomInput::uniform(-3.0, -3.0));
        assert!(check_random(&random).is_err());
        // Past the check (as a draw in a 4-sd tail would be), the run itself fails.
        let mut rng = skyward_batch::rng_for_run(1, 0);
        let e = sample_setup(&setup, &random, &mut rng)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("random.pilot_delay_s") && e.contains("-3"),
            "{e}"
        );
        // A normal batch: requested = completed + failed, statistics over the completed.
        let s = run_monte_carlo(&setup, &sc.random, 3, 5, BatchHooks::default()).unwrap();
        assert_eq!(s.requested_runs, 3);
        assert_eq!(s.completed_runs + s.failed_runs, 3);
        assert_eq!(s.runs, s.completed_runs);
        assert_eq!(
            s.failures.iter().map(|g| g.runs.len()).sum::<usize>(),
            s.failed_runs
        );
        // Replaying run 2 alone gives its arrival error bit for bit.
        let (drawn, run) = replay_run(&setup, &sc.random, 5, 2, ()).unwrap();
        assert!(drawn.weight_lb.is_some() && drawn.pilot_delay_s.is_some());
        assert_eq!(
            run.arrival_error_s().map(f64::to_bits),
            s.errors_s[2].map(f64::to_bits)
        );
    }

    /// A stop request (the CLI's SIGINT) starts no further run: the started runs are exactly
    /// those of the whole batch, the rest are skipped, neither completed nor failed.
    #[test]
    fn stopped_batch_keeps_what_it_ran_and_skips_the_rest() {
        let (sc, setup) = load("monte-carlo.toml");
        let whole = run_monte_carlo(&setup, &sc.random, 6, 3, BatchHooks::default()).unwrap();
        assert_eq!(whole.skipped_runs, 0);
        let started = std::sync::atomic::AtomicUsize::new(0);
        let stop = || started.fetch_add(1, std::sync::atomic::Ordering::SeqCst) >= 2;
        let one_thread = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let part = one_thread.install(|| {
            let hooks = BatchHooks {
                progress: None,
                stop: Some(&stop),
            };
            run_monte_carlo(&setup, &sc.random, 6, 3, hooks).unwrap()
        });
        assert_eq!(part.requested_runs, 6);
        assert_eq!(part.skipped_runs, 4);
        assert_eq!(part.completed_runs + part.failed_runs, 2);
        for (i, e) in part.errors_s.iter().enumerate() {
            match e {
                Some(v) => assert_eq!(v.to_bits(), whole.errors_s[i].unwrap().to_bits()),
                None => assert!(i >= 2 || whole.errors_s[i].is_none(), "run {i}"),
            }
        }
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
                .install(|| {
                    run_monte_carlo(&setup, &sc.random, 8, 99, BatchHooks::default()).unwrap()
                })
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

/// The seed-000 validation runs (Table 5-1, Table 5-2, V_max) and the `fly` scenario runner.
mod seed000_runs {
    use skyward_core::units::{ft_to_m, m_s_to_ft_min, m_s_to_kt, m_to_ft, m_to_nmi};
    use skyward_sim::*;
    use skyward_studies::seed000::{climb, decel, fly, vmax};

    fn b707(weight_lb: f64) -> JetTransportSim {
        JetTransportSim::b707_320b()
            .unwrap()
            .with_weight_lb(weight_lb)
    }

    #[test]
    fn val_seed000_table_5_1_deceleration() {
        let ac = b707(225_000.0);
        let rows = decel::table_5_1(
            &ac,
            &Environment::seed000(),
            &SimSettings::seed000(),
            &AutopilotGains::default(),
        )
        .unwrap();
        // Known exception (documented in VALIDATION notes): 35,000 ft, 509 → 447 kt (M 0.88 → 0.78)
        // takes 60 s here, as in spec §10.5's own point-mass computation (60 s) and the AA column,
        // against the thesis MIT 54 s (+11 %). It is held to ±12 %; every other cell to ±10 %.
        let mut worst = 0.0f64;
        let mut worst_other = 0.0f64;
        println!("alt_ft  tas_kt  ours_s  mit_s  aa_s  err_vs_mit");
        for (case, r) in &rows {
            for i in 1..case.tas_kt.len() {
                let err = (r.times_s[i] - case.mit_s[i]) / case.mit_s[i];
                worst = worst.max(err.abs());
                if !(case.altitude_ft == 35_000.0 && i == 1) {
                    worst_other = worst_other.max(err.abs());
                }
                println!(
                    "{:6.0}  {:6.0}  {:6.1}  {:5.0}  {:4.0}  {:+6.1}%",
                    case.altitude_ft,
                    case.tas_kt[i],
                    r.times_s[i],
                    case.mit_s[i],
                    case.american_airlines_s[i],
                    100.0 * err
                );
            }
            println!("  (max altitude deviation {:.1} m)", r.max_altitude_error_m);
        }
        println!("worst |error| vs MIT column: {:.1}% (all cells), {:.1}% (without the 35 kft first cell; tolerance 10%)", 100.0 * worst, 100.0 * worst_other);
        assert!(worst_other <= 0.10 && worst <= 0.12);
        // Spec §10.9 item 4's stricter check: every cell within ±8 % of the spec's independent
        // point-mass computation of the same seed model (§10.5), which is what shows the model is
        // implemented as the seed defines it (the spec's computation also gives 60 s for the cell
        // above).
        let spec = skyward_core::reference::ReferenceTable::parse(
            "spec_nav4d_table_5_1_point_mass.csv",
            include_str!("../../../data/validation/spec_nav4d_table_5_1_point_mass.csv"),
        )
        .unwrap();
        let mut worst_spec = 0.0f64;
        let mut cells = 0;
        for row in spec.rows() {
            let alt_ft = row.f64("altitude_ft").unwrap();
            let tas_kt = row.f64("tas_kt").unwrap();
            let want_s = row.f64("time_s").unwrap();
            let (case, r) = rows
                .iter()
                .find(|(c, _)| c.altitude_ft == alt_ft)
                .expect("altitude of the spec table");
            let i = case.tas_kt.iter().position(|&v| v == tas_kt).unwrap();
            worst_spec = worst_spec.max(((r.times_s[i] - want_s) / want_s).abs());
            cells += 1;
        }
        println!(
            "worst |error| vs spec §10.5 computation: {:.1}% over {cells} cells (tolerance 8%)",
            100.0 * worst_spec
        );
        assert_eq!(cells, 20);
        assert!(worst_spec <= 0.08, "{worst_spec}");
    }

    #[test]
    fn val_seed000_table_5_2_climb() {
        let ac = b707(230_000.0);
        let marks = climb::max_thrust_climb(
            &ac,
            &Environment::seed000(),
            &SimSettings::seed000(),
            &AutopilotGains::default(),
            &climb::ClimbSchedule::table_5_2(),
        )
        .unwrap();
        let rows = climb::table_5_2_rows().unwrap();
        assert_eq!(marks.len(), rows.len());
        // Each altitude row against the thesis simulator column (increments from 11 kft). The
        // thesis prints whole minutes and nmi, so an increment carries up to ±1 min / ±1 nmi of
        // rounding; tolerance ±1.5 min and ±(12 % + 2 nmi) of the distance (the thesis' own
        // columns differ from the manual's by up to 11 nmi).
        println!("alt_kft  ours_min  sim_min  d_min  ours_nmi  sim_nmi  d_nmi  acft_min  acft_nmi  mach   (increments from 11 kft)");
        let (mut worst_min, mut worst_nmi) = (0.0f64, 0.0f64);
        for (m, r) in marks.iter().zip(&rows) {
            let (ours_min, ours_nmi) = (m.time_s / 60.0, m_to_nmi(m.distance_m));
            let sim_min = r.simulator_time_min - rows[0].simulator_time_min;
            let sim_nmi = r.simulator_distance_nmi - rows[0].simulator_distance_nmi;
            assert!((m_to_ft(m.altitude_m) / 1000.0 - r.altitude_kft).abs() < 1e-9);
            println!(
                "{:6.0}  {:8.2}  {:7.0}  {:+5.2}  {:8.1}  {:7.0}  {:+5.1}  {:8.0}  {:8.0}  {:.3}",
                r.altitude_kft,
                ours_min,
                sim_min,
                ours_min - sim_min,
                ours_nmi,
                sim_nmi,
                ours_nmi - sim_nmi,
                r.aircraft_time_min - rows[0].aircraft_time_min,
                r.aircraft_distance_nmi - rows[0].aircraft_distance_nmi,
                m.mach
            );
            worst_min = worst_min.max((ours_min - sim_min).abs());
            worst_nmi = worst_nmi.max((ours_nmi - sim_nmi).abs() - 0.12 * sim_nmi);
            assert!(
                (ours_min - sim_min).abs() <= 1.5,
                "{} kft: {ours_min:.2} vs {sim_min} min",
                r.altitude_kft
            );
            assert!(
                (ours_nmi - sim_nmi).abs() <= 0.12 * sim_nmi + 2.0,
                "{} kft: {ours_nmi:.1} vs {sim_nmi} nmi",
                r.altitude_kft
            );
        }
        println!("worst |Δt| {worst_min:.2} min (tolerance 1.5); worst |Δd| − 12 % {worst_nmi:.1} nmi (tolerance 2)");
        let last = marks.last().unwrap();
        let (min, nmi) = (last.time_s / 60.0, m_to_nmi(last.distance_m));
        println!("11→35 kft: {min:.2} min, {nmi:.1} nmi (bands 13–16 min, 95–110 nmi)");
        assert!((13.0..=16.0).contains(&min) && (95.0..=110.0).contains(&nmi));
    }

    #[test]
    fn val_seed000_vmax_near_mach_086() {
        let ac = b707(225_000.0);
        for alt_ft in [25_000.0, 35_000.0] {
            let v = vmax::level_max_speed(
                &ac,
                &Environment::seed000(),
                &SimSettings::seed000(),
                ft_to_m(alt_ft),
            )
            .unwrap();
            println!(
                "vmax at {alt_ft} ft: Mach {:.4}, {:.1} KTAS (spec ≈ M 0.86)",
                v.mach,
                m_s_to_kt(v.tas_m_s)
            );
            assert!((v.mach - 0.86).abs() <= 0.01);
        }
    }

    #[test]
    fn ground_contact_stops_with_partial_history() {
        let ac = b707(225_000.0);
        let scenario: fly::Scenario = toml_scenario("duration_s = 900.0\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 3000.0\ncas_kt = 250.0\n[autopilot]\ncas_kt = 250.0\nvertical_speed_fpm = -3000.0\n");
        let mut samples = Vec::new();
        let run = fly::fly(&ac, &scenario, &mut samples).unwrap();
        assert!(
            matches!(run.outcome, Err(SimError::GroundContact { .. })),
            "{:?}",
            run.outcome
        );
        assert!(samples.len() > 10);
        assert_eq!(run.samples, samples.len());
    }

    /// Issue 9 item 4: dt_s = output_interval_s = 1e-4 s over 1e6 s (1e10 samples, the 1.4 TB
    /// allocation) is refused at load, naming the field; memory no longer depends on it.
    #[test]
    fn regress_issue_9_output_over_the_sample_limit_is_refused_at_load() {
        // The smallest step and interval the ranges allow (1 ms), for a million seconds.
        let text = "duration_s = 1000000.0\ndt_s = 0.001\noutput_interval_s = 0.001\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 3000.0\ncas_kt = 250.0\n[autopilot]\ncas_kt = 250.0\naltitude_ft = 3000.0\n";
        let e = skyward_aircraft::parse_toml::<fly::Scenario>(text, "huge.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("output_interval_s") && e.contains("10000000"),
            "{e}"
        );
        // At the limit it loads: 1e7 - 1 intervals + the t = 0 sample.
        let ok = text.replace("duration_s = 1000000.0", "duration_s = 9999.999");
        skyward_aircraft::parse_toml::<fly::Scenario>(&ok, "ok.toml").unwrap();
    }

    /// A sink that asks to stop: the run ends after the current step with the samples so far.
    #[test]
    fn a_stop_request_ends_a_flight_between_steps() {
        struct StopAt(Vec<fly::Sample>);
        impl skyward_studies::sink::Sink<fly::Sample> for StopAt {
            fn sample(&mut self, s: &fly::Sample) -> std::ops::ControlFlow<()> {
                self.0.push(*s);
                std::ops::ControlFlow::Continue(())
            }
            fn stop_requested(&self) -> bool {
                self.0.len() >= 3
            }
        }
        let ac = b707(225_000.0);
        let scenario = toml_scenario("duration_s = 900.0\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 30000.0\nmach = 0.78\n[autopilot]\nmach = 0.78\naltitude_ft = 30000.0\n");
        let mut sink = StopAt(Vec::new());
        let run = fly::fly(&ac, &scenario, &mut sink).unwrap();
        assert_eq!(sink.0.len(), 3);
        assert_eq!(run.samples, 3);
        assert!(!run.completed());
        // Sampled every 1 s from 0: stopped at t = 2 s, before the step to 2.02 s.
        match run.outcome {
            Ok(skyward_studies::sink::RunEnd::Stopped { t_s }) => assert!((t_s - 2.0).abs() < 1e-9),
            other => panic!("{other:?}"),
        }
    }

    fn toml_scenario(text: &str) -> fly::Scenario {
        skyward_aircraft::parse_toml(text, "inline.toml").unwrap()
    }

    #[test]
    fn bundled_cruise_descent_scenario_runs() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/b707");
        let scenario = fly::Scenario::load(&dir.join("cruise-descent.toml")).unwrap();
        let ac = scenario.load_aircraft(&dir).unwrap();
        let mut samples = Vec::new();
        let run = fly::fly(&ac, &scenario, &mut samples).unwrap();
        assert!(run.completed());
        let last = samples.last().unwrap();
        println!(
            "after {} s: h = {:.0} m, CAS = {:.1} kt, ḣ = {:.0} ft/min",
            last.t_s,
            last.altitude_m,
            m_s_to_kt(last.cas_m_s),
            m_s_to_ft_min(last.climb_rate_m_s)
        );
        assert!((m_s_to_kt(last.cas_m_s) - 300.0).abs() < 5.0);
        assert!((m_s_to_ft_min(last.climb_rate_m_s) + 2000.0).abs() < 200.0);
    }

    /// The bundled one-hour cruise (FL350, M 0.78, 120 Hz, US 1976): the autopilot holds Mach and
    /// altitude, and the ground track is TAS × 1 h with TAS = M·sqrt(γ·R·T) at the US 1976
    /// temperature of 35,000 ft (geopotential 10,650 m: T = 288.15 − 6.5·10.650 = 218.93 K,
    /// a = 296.62 m/s, TAS = 231.36 m/s, 832.9 km east).
    #[test]
    fn bundled_cruise_1h_scenario_holds_mach_and_altitude() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/b707");
        let scenario = fly::Scenario::load(&dir.join("cruise-1h.toml")).unwrap();
        assert_eq!(scenario.settings().dt_s, 1.0 / 120.0);
        assert_eq!(
            scenario.environment().atmosphere,
            skyward_atmos::AtmosphereModel::Us1976 { isa_dev_k: 0.0 }
        );
        let ac = scenario.load_aircraft(&dir).unwrap();
        let mut samples = Vec::new();
        let run = fly::fly(&ac, &scenario, &mut samples).unwrap();
        assert!(run.completed());
        assert_eq!(samples.len(), 3601);
        let h = ft_to_m(35_000.0);
        for s in &samples {
            assert!(
                (s.altitude_m - h).abs() < ft_to_m(1.0),
                "h {} m at {} s",
                s.altitude_m,
                s.t_s
            );
            assert!((s.mach - 0.78).abs() < 1e-4, "M {} at {} s", s.mach, s.t_s);
        }
        let last = samples.last().unwrap();
        let tas_m_s = 0.78 * (1.4 * 287.052_87 * (288.15 - 6.5 * 10.650_2_f64)).sqrt();
        assert!(
            (last.east_m / (tas_m_s * 3600.0) - 1.0).abs() < 1e-3,
            "east {} m, TAS {tas_m_s} m/s",
            last.east_m
        );
        assert!(last.north_m.abs() < 1.0, "north {} m", last.north_m);
    }

    /// `fly` takes one (lean) measurement per step and hands it to the autopilot
    /// ([`AutoFlight::step_measured`]); its samples are bit for bit those of the plain loop
    /// of full measurements and [`AutoFlight::step`].
    #[test]
    fn fly_samples_equal_the_plain_autopilot_loop() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/b707");
        let scenario = fly::Scenario {
            duration_s: 120.0,
            output_interval_s: 0.25,
            ..fly::Scenario::load(&dir.join("cruise-1h.toml")).unwrap()
        };
        let ac = scenario.load_aircraft(&dir).unwrap();
        let mut samples = Vec::new();
        let run = fly::fly(&ac, &scenario, &mut samples).unwrap();
        assert!(run.completed());
        let settings = scenario.settings();
        let env = scenario.environment();
        let t = trim(&ac, &env, &settings, &scenario.trim_request()).unwrap();
        let mut flight =
            AutoFlight::from_trim(ac.clone(), env, settings, ac.autopilot_gains(), &t).unwrap();
        let targets = scenario.targets();
        let every = 30;
        assert_eq!(samples.len(), 120 * 120 / every + 1);
        for (i, sample) in samples.iter().enumerate() {
            let m = flight.sim.measurements().unwrap();
            assert_eq!(sample.t_s.to_bits(), m.t_s.to_bits());
            assert_eq!(sample.altitude_m.to_bits(), m.altitude_m.to_bits());
            assert_eq!(sample.mach.to_bits(), m.mach.to_bits());
            assert_eq!(sample.beta_rad.to_bits(), m.beta_rad.to_bits());
            assert_eq!(sample.heading_rad.to_bits(), m.heading_rad.to_bits());
            if i > 0 {
                let c = flight.sim.applied_controls;
                assert_eq!(sample.elevator_rad.to_bits(), c.elevator_rad.to_bits());
                assert_eq!(sample.throttle_norm.to_bits(), c.throttle_norm.to_bits());
            }
            if i + 1 < samples.len() {
                for _ in 0..every {
                    flight.step(&targets).unwrap();
                }
            }
        }
    }

    #[test]
    fn scenario_with_two_speeds_is_rejected() {
        let text = "duration_s = 10.0\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 3000.0\ncas_kt = 250.0\nmach = 0.5\n[autopilot]\ncas_kt = 250.0\naltitude_ft = 3000.0\n";
        let err = skyward_aircraft::parse_toml::<fly::Scenario>(text, "bad.toml").unwrap_err();
        println!("{err}");
        let skyward_data::DataError::Invalid { report, .. } = &err else {
            panic!("expected a validation report: {err}")
        };
        let p = report
            .problems()
            .iter()
            .find(|p| p.field == "initial")
            .unwrap_or_else(|| panic!("no problem on the field `initial`: {err}"));
        assert_eq!(p.expected, "exactly one of mach, cas_kt, tas_kt");
        assert_eq!(p.found, "2 given");
        assert_eq!(report.len(), 1, "only [initial] is wrong: {err}");
    }
}

mod fuzz;

mod nesc;
#[path = "suite/seed001.rs"]
mod seed001;

/// Issue 14: the speed bug a pilot or an autothrottle can fly. Steps are CAS, measured at every
/// navigation cycle (3 Hz) by the runner (`ClosedLoopRun::smoothness`).
mod command_smoothness {
    use skyward_core::units::{m_s_to_kt, m_to_nmi};
    use skyward_nav4d::{BugSlew, DecisionPoint, FinalChange, RampEntry};
    use skyward_studies::seed000::closed_loop::table::table_5_3_setup;
    use skyward_studies::seed000::closed_loop::*;
    use skyward_studies::seed000::table_5_3::table_5_3;
    use std::path::Path;

    const BUNDLED: [&str; 4] = [
        "headwind.toml",
        "monte-carlo.toml",
        "test-1a.toml",
        "wind-layers.toml",
    ];

    fn bundled(name: &str) -> (NavScenario, ClosedLoopSetup) {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/nav")
            .join(name);
        let sc = NavScenario::load(&path).unwrap();
        let setup = sc.setup(path.parent().unwrap()).unwrap();
        (sc, setup)
    }

    /// Every Table 5-3 test's setup (default options: the thesis' profiles).
    fn table_setups() -> Vec<(String, ClosedLoopSetup)> {
        table_5_3()
            .unwrap()
            .iter()
            .map(|row| {
                let setup = table_5_3_setup(row, &Table53Options::default()).unwrap();
                (row.test.clone(), setup)
            })
            .collect()
    }

    fn fly(setup: &ClosedLoopSetup) -> ClosedLoopRun {
        let run = run_closed_loop(setup, ()).unwrap();
        run.outcome.as_ref().unwrap();
        run
    }

    fn kt(step: Option<CommandStep>) -> f64 {
        step.map_or(0.0, |s| m_s_to_kt(s.step_m_s))
    }

    fn describe(name: &str, run: &ClosedLoopRun) -> String {
        let at = |s: Option<CommandStep>| {
            s.map_or("-".into(), |s| {
                format!(
                    "{:.1} s, {:.2} nmi, {:?}",
                    s.t_s,
                    m_to_nmi(s.distance_to_go_m),
                    s.decision
                )
            })
        };
        let sm = &run.smoothness;
        format!(
            "{name:<18} largest {:6.2} kt ({}) | outside decisions {:5.2} kt ({}) | arrival {:+.3} s",
            kt(sm.max),
            at(sm.max),
            kt(sm.max_outside_decisions),
            at(sm.max_outside_decisions),
            run.arrival_error_s().unwrap_or(f64::NAN)
        )
    }

    /// Item 1, the issue's case: the headwind example (ATA lost about 3.6 nmi out) with the
    /// default controller. The listing flip-flopped 290 ↔ 248.7 KCAS on every cycle to the fix
    /// (54 raises and drops of the final-change flag); latched, the final change begins once
    /// and every sample after it commands V_f (280.4 KTAS), and no step outside the decision
    /// points exceeds 10 kt (1.4 kt).
    #[test]
    fn regress_issue_14_headwind_lost_time_commands_one_schedule() {
        let (_, mut setup) = bundled("headwind.toml");
        setup.output_interval_s = 1.0 / 3.0;
        let mut history = Vec::new();
        let run = run_closed_loop(&setup, &mut history).unwrap();
        run.outcome.as_ref().unwrap();
        println!("{}", describe("headwind", &run));
        let finals: Vec<&DecisionEvent> = run
            .smoothness
            .decisions
            .iter()
            .filter(|d| d.decision == DecisionPoint::FinalChange)
            .collect();
        assert_eq!(finals.len(), 1, "{:?}", run.smoothness.decisions);
        let begun = finals[0];
        println!(
            "final change begun at {:.1} s, {:.2} nmi, step {:.1} kt",
            begun.t_s,
            m_to_nmi(begun.distance_to_go_m),
            m_s_to_kt(begun.step_m_s)
        );
        assert!((3.0..4.0).contains(&m_to_nmi(begun.distance_to_go_m)));
        let after: Vec<f64> = history
            .iter()
            .filter(|h| h.t_s > begun.t_s + 0.5)
            .map(|h| m_s_to_kt(h.commanded_tas_m_s))
            .collect();
        assert!(after.len() > 100);
        assert!(after.iter().all(|&v| (v - 280.4).abs() < 0.05), "{after:?}");
        assert!(kt(run.smoothness.max_outside_decisions) < 10.0);
    }

    /// Item 1 across every bundled example, every Table 5-3 test and a 50-run Monte Carlo
    /// batch, with `final_change = "ramp"` (the listing ramp entry kept): outside the decision
    /// points the bug never changes by more than 10 kt from one cycle to the next. The batch
    /// is the bundled monte-carlo.toml's wind error, pilot delay and weight; it and the
    /// example are flown without their sensor noise, which moves the bug by itself and is not
    /// a flip-flop of the logic (VALIDATION.md, issue 14).
    #[test]
    fn issue_14_bug_steps_outside_decision_points_at_most_10_kt() {
        let ramp = |mut s: ClosedLoopSetup| {
            s.controller.final_change = Some(FinalChange::Ramp);
            s
        };
        let mut worst = Vec::new();
        let mut check = |name: String, run: &ClosedLoopRun| {
            println!("{}", describe(&name, run));
            worst.push((kt(run.smoothness.max_outside_decisions), name));
        };
        for name in BUNDLED {
            let (_, mut setup) = bundled(name);
            if setup.errors != MeasurementErrors::default() {
                // monte-carlo.toml's 20-ft altitude noise alone moves the listing ramp entry
                // (H_INIT = measured altitude) by 20 × 19.078 ft: a 10.3-kt step 18 nmi out.
                println!(
                    "{}",
                    describe(&format!("{name} (noise)"), &fly(&ramp(setup.clone())))
                );
                setup.errors = MeasurementErrors::default();
            }
            check(name.to_string(), &fly(&ramp(setup)));
        }
        for (test, setup) in table_setups() {
            check(format!("Table 5-3 {test}"), &fly(&ramp(setup)));
        }
        let (sc, mut base) = bundled("monte-carlo.toml");
        base.errors = MeasurementErrors::default();
        let random = RandomSection {
            airspeed_noise_kt: None,
            position_noise_ft: None,
            ..sc.random
        };
        let base = ramp(base);
        for i in 0..50 {
            let mut rng = skyward_batch::rng_for_run(2024, i);
            let (setup, _) = sample_setup(&base, &random, &mut rng).unwrap();
            check(format!("batch run {i}"), &fly(&setup));
        }
        worst.sort_by(|a, b| b.0.total_cmp(&a.0));
        println!("largest outside the decision points: {:?}", &worst[..3]);
        assert_eq!(worst.len(), 4 + 15 + 50);
        assert!(worst[0].0 <= 10.0, "{:?}", worst[0]);
    }

    /// Item 1 in a Monte Carlo batch *with* its sensor noise: the bundled monte-carlo.toml, 64
    /// runs of its own `[random]` inputs (wind error, 2-kt airspeed and 300-ft position noise,
    /// pilot delay, weight) and its 20-ft altitude noise, batch seed 2024.
    ///
    /// Default settings: PROFL's segment is latched, so no run crosses a segment boundary
    /// twice (before the latch 300 ft of position noise took 32 of these runs back and forth
    /// across the deceleration segment and 27 across the top of descent, 23 with their largest
    /// step there, 7.9–61.0 kt); what is left is the
    /// closing window: 60 of the 64 runs step by more than 10 kt outside the decision points,
    /// all but one within 7 nmi of the fix, where EPTA and LPTA are a few seconds apart and
    /// the noise (≈ 1 s in T1 and T2 a cycle) swings eq 4-8's weights (worst 65.5 kt, run 44,
    /// 4.85 nmi; VALIDATION.md); run 40's 11.1 kt is 15.15 nmi out.
    ///
    /// `bug_slew = "listing"` (spec §11 item 15): every run's steps outside the decision
    /// points stay ≤ 10 kt (0.74 kt), and every run still arrives within 20 s (the slewed bug
    /// lags the final change: −18.9 … +1.7 s).
    #[test]
    fn issue_14_monte_carlo_with_sensor_noise() {
        let (sc, base) = bundled("monte-carlo.toml");
        assert!(base.errors.has_noise());
        assert_eq!(sc.random.seed, Some(2024));
        let runs = 64;
        let mut steps = Vec::new();
        for i in 0..runs {
            let mut rng = skyward_batch::rng_for_run(2024, i);
            let (setup, _) = sample_setup(&base, &sc.random, &mut rng).unwrap();
            let run = fly(&setup);
            let count = |d: DecisionPoint| {
                let n = run.smoothness.decisions.iter();
                n.filter(|e| e.decision == d).count()
            };
            assert_eq!(count(DecisionPoint::TopOfDescent), 1, "run {i}");
            assert_eq!(count(DecisionPoint::DecelerationSegment), 1, "run {i}");
            let out = run.smoothness.max_outside_decisions.unwrap();
            steps.push((i, m_s_to_kt(out.step_m_s), m_to_nmi(out.distance_to_go_m)));
        }
        let over: Vec<_> = steps.iter().filter(|s| s.1 > 10.0).collect();
        let far: Vec<_> = over.iter().filter(|s| s.2 > 7.0).collect();
        let worst = *steps.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        println!(
            "default: {} of {runs} runs step more than 10 kt outside the decision points, \
             farther than 7 nmi out: {far:?}; worst {:.2} kt (run {}, {:.2} nmi)",
            over.len(),
            worst.1,
            worst.0,
            worst.2
        );
        // Run 40's 11.1 kt at 15.15 nmi is the 20-ft altitude noise on the listing ramp entry.
        assert_eq!((over.len(), far.len(), far[0].0), (60, 1, 40), "{steps:?}");
        assert!((worst.1 - 65.5).abs() < 0.5 && worst.0 == 44, "{worst:?}");

        let mut slewed = base.clone();
        slewed.controller.bug_slew = BugSlew::Listing;
        let s = run_monte_carlo(&slewed, &sc.random, runs, 2024, BatchHooks::default()).unwrap();
        let outside_kt = m_s_to_kt(s.worst_max_command_step_outside_decisions_m_s.unwrap());
        println!(
            "bug_slew = listing: worst step outside decision points {outside_kt:.2} kt, worst arrival error {:.1} s",
            s.worst_error_s.unwrap()
        );
        assert_eq!(s.completed_runs, runs);
        assert!(outside_kt <= 10.0, "{outside_kt}");
        assert!(s.worst_error_s.unwrap() < 20.0);
    }

    /// Item 2, documented: the jump of the bug at the switch to the deceleration segment with
    /// the listing ramp entry, per Table 5-3 test (VALIDATION.md, issue 14), kt CAS, ±0.1 kt.
    /// It is each run's largest step.
    #[test]
    fn issue_14_listing_deceleration_segment_jump_per_table_5_3_test() {
        let published = [
            ("1A", 46.8),
            ("1B", 45.0),
            ("1C", 67.7),
            ("1D", 35.3),
            ("2A", 56.0),
            ("2B", 56.5),
            ("2C", 29.7),
            ("2D", 32.9),
            ("2E", 53.9),
            ("3A", 49.6),
            ("3B", 44.9),
            ("3C", 43.8),
            ("4A", 41.8),
            ("4B", 62.7),
            ("4C", 64.4),
        ];
        let mut failures = Vec::new();
        for ((test, setup), (name, documented_kt)) in table_setups().into_iter().zip(published) {
            assert_eq!(test, name);
            let run = fly(&setup);
            let jump = run
                .smoothness
                .decisions
                .iter()
                .find(|d| d.decision == DecisionPoint::DecelerationSegment)
                .expect("the deceleration segment is entered");
            let jump_kt = m_s_to_kt(jump.step_m_s);
            println!(
                "{test}: {jump_kt:.2} kt at {:.1} s ({:.2} nmi); documented {documented_kt} kt",
                jump.t_s,
                m_to_nmi(jump.distance_to_go_m)
            );
            if (jump_kt - documented_kt).abs() > 0.1 || kt(run.smoothness.max) != jump_kt {
                failures.push(format!("{test}: {jump_kt:.2} kt"));
            }
        }
        assert!(failures.is_empty(), "{failures:?}");
    }

    /// Item 2: with `ramp_entry = "continuous"` (and with it `final_change = "ramp"`) every
    /// Table 5-3 test still arrives within 1 s of its ATA and 2 kt of 250 KIAS, and the bug's
    /// largest cycle-to-cycle change over the whole flight is at most 10 kt.
    #[test]
    fn issue_14_continuous_table_5_3_on_time_and_smooth() {
        let mut failures = Vec::new();
        for (test, mut setup) in table_setups() {
            setup.controller.ramp_entry = RampEntry::Continuous;
            assert_eq!(setup.controller.final_change_mode(), FinalChange::Ramp);
            let run = fly(&setup);
            let a = run.arrival.unwrap();
            let ias_kt = m_s_to_kt(a.airspeed_error_m_s);
            println!("{} | IAS {ias_kt:+.2} kt", describe(&test, &run));
            if a.arrival_error_s.abs() > 1.0 || ias_kt.abs() > 2.0 || kt(run.smoothness.max) > 10.0
            {
                failures.push(test);
            }
        }
        assert!(failures.is_empty(), "{failures:?}");
    }

    /// `nav batch` figures: mean and worst of the runs' largest steps, over the completed runs.
    #[test]
    fn monte_carlo_reports_mean_and_worst_bug_step() {
        let (sc, setup) = bundled("monte-carlo.toml");
        let s = run_monte_carlo(&setup, &sc.random, 6, 3, BatchHooks::default()).unwrap();
        let steps: Vec<f64> = s.max_command_steps_m_s.iter().flatten().copied().collect();
        assert_eq!(steps.len(), s.completed_runs);
        let mean = steps.iter().sum::<f64>() / steps.len() as f64;
        let worst = steps.iter().copied().fold(0.0, f64::max);
        assert_eq!(s.worst_max_command_step_m_s, Some(worst));
        assert!((s.mean_max_command_step_m_s.unwrap() - mean).abs() < 1e-12);
        // Every run of the listing profile jumps at the deceleration segment (30–70 kt).
        assert!(steps.iter().all(|&v| (25.0..80.0).contains(&m_s_to_kt(v))));
    }
}
