//! Integration tests of skyward-nav4d: controller behaviour (the Table 5-3 validations, which
//! need the published table and the closed loop, are in skyward-studies).

use skyward_core::units::{ft_to_m, kt_to_m_s, nmi_to_m, M_PER_FT};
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
