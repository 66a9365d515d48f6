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

/// A controller for 250 KIAS / 10,000 ft selected at 25,000 ft, 95 nmi out, with `config`:
/// the state after that first (selection) cycle.
fn selected(config: ControllerConfig, ata_s: f64) -> (NavController, NavState) {
    let nav =
        NavController::new(config, Route::direct(waypoint(ata_s)), WindForecast::None).unwrap();
    let mut state = NavState::default();
    let m0 = meas(0.0, nmi_to_m(95.0), ft_to_m(25_000.0), ft_to_m(835.0));
    nav.cycle(&mut state, &m0).unwrap();
    (nav, state)
}

/// Issue 14 item 1: the listing re-decides CMSPC's final-change flag every cycle, so a late
/// aircraft decelerating faster than the planned 1.75 ft/s² makes the change fit again and
/// the bug flip-flops between V'max and V_f. Found here by scanning: cycle A (543 ft/s,
/// 10,000 ft, in the deceleration segment) raises the flag; cycle B, 30 m on and slower, would
/// not raise it on its own. After A the flag is latched: B commands V_f.
#[test]
fn regress_issue_14_final_change_is_latched() {
    let (nav, selected_state) = selected(ControllerConfig::default(), 700.0);
    let h = ft_to_m(10_000.0);
    let fresh = |d_m: f64, v_m_s: f64| {
        let mut s = selected_state;
        nav.cycle(&mut s, &meas(900.0, d_m, h, v_m_s)).unwrap()
    };
    let v_a = ft_to_m(543.0);
    let d_a = (0..2000)
        .map(|k| nmi_to_m(4.0) - 20.0 * k as f64)
        .find(|&d| fresh(d, v_a).final_flag)
        .expect("the flag rises on the way in");
    let d_b = d_a - 30.0;
    let v_b = (1..400)
        .map(|k| v_a - 0.05 * k as f64)
        .find(|&v| !fresh(d_b, v).final_flag)
        .expect("a slower aircraft fits the change again");
    let listing_b = fresh(d_b, v_b);
    let mut s = selected_state;
    let a = nav.cycle(&mut s, &meas(900.0, d_a, h, v_a)).unwrap();
    let b = nav.cycle(&mut s, &meas(900.33, d_b, h, v_b)).unwrap();
    let vf = kt_to_m_s(280.4);
    println!(
        "A {:.0} m, {:.2} m/s: flag {}, command {:.1} m/s; B {:.0} m, {:.2} m/s alone: flag {}, command {:.1} m/s; after A: flag {}, command {:.1} m/s",
        d_a, v_a, a.final_flag, a.commanded_tas_m_s, d_b, v_b, listing_b.final_flag,
        listing_b.commanded_tas_m_s, b.final_flag, b.commanded_tas_m_s
    );
    assert!(a.final_flag && b.final_flag && s.final_change_begun);
    assert!((a.commanded_tas_m_s - vf).abs() < 0.1 && b.commanded_tas_m_s == a.commanded_tas_m_s);
    // Without the latch B's command is V'max, more than 10 kt away from V_f.
    assert!(listing_b.commanded_tas_m_s - b.commanded_tas_m_s > kt_to_m_s(10.0));
}

/// Issue 14, noise at a segment boundary: PROFL's segment is latched. A fix 30 m inside the
/// deceleration segment, then a noisy one 30 m back outside it (300 ft of position noise is
/// 91 m): the listing would return to the ramp, bring back the phantom ramp of an aircraft
/// 300 ft above h_wp and move EPTA by more than 5 s (9.66 s at the switch, VALIDATION.md);
/// latched, the second cycle stays in SEG3 and EPTA moves by the 1/3 s between the cycles
/// and 60 m at 480 ft/s (0.41 s) only, within 0.1 s.
#[test]
fn regress_issue_14_segment_never_goes_back() {
    let (nav, state) = selected(ControllerConfig::default(), 1080.0);
    let (h, v) = (ft_to_m(10_300.0), ft_to_m(480.0));
    let l_dec = ft_to_m(91_940.0);
    let mut s = state;
    let inside = nav.cycle(&mut s, &meas(800.0, l_dec - 30.0, h, v)).unwrap();
    let back = nav
        .cycle(&mut s, &meas(800.33, l_dec + 30.0, h, v))
        .unwrap();
    let mut fresh = state;
    let listing = nav
        .cycle(&mut fresh, &meas(800.33, l_dec + 30.0, h, v))
        .unwrap();
    println!(
        "EPTA inside {:.2} s, back out latched {:.2} s, back out as the listing {:.2} s",
        inside.epta_s, back.epta_s, listing.epta_s
    );
    assert_eq!(
        (inside.segment, back.segment, listing.segment),
        (
            Segment::Deceleration,
            Segment::Deceleration,
            Segment::Descent
        )
    );
    let flown_s = 0.33 + 60.0 / v;
    assert!((back.epta_s - inside.epta_s - flown_s).abs() < 0.1);
    assert!(listing.epta_s - back.epta_s > 5.0);
}

/// Issue 14, `bug_slew = "listing"` (spec §11 item 15): across the listing's jump at the
/// deceleration segment (a TAS drop of more than 10 kt, 300 ft above h_wp, ATA inside the
/// window) the speed bug moves by exactly CHNGR, 0.5625 ft/s, per update; when the flare of
/// 300 ft / 32 s = 9.4 ft/s ends (back on h_wp) the descent bug moves by VERRT, 1 ft/s. Off,
/// both bugs jump.
#[test]
fn bug_slew_limits_move_the_bugs_by_the_listing_words_per_update() {
    let l_dec = ft_to_m(91_940.0);
    let v = ft_to_m(480.0);
    let three_updates = |bug_slew: BugSlew| {
        let config = ControllerConfig {
            bug_slew,
            ..ControllerConfig::default()
        };
        let nav = NavController::new(config, Route::direct(waypoint(1080.0)), WindForecast::None)
            .unwrap();
        let mut s = NavState::default();
        let m0 = meas(0.0, nmi_to_m(95.0), ft_to_m(25_000.0), ft_to_m(835.0));
        nav.update(&mut s, &m0).unwrap();
        let high = ft_to_m(10_300.0);
        let mut at = |t_s: f64, d_m: f64, h_m: f64| nav.update(&mut s, &meas(t_s, d_m, h_m, v));
        let a = at(885.0, l_dec + 100.0, high).unwrap();
        let b = at(885.34, l_dec - 100.0, high).unwrap();
        let c = at(885.68, l_dec - 200.0, ft_to_m(10_000.0)).unwrap();
        assert!(a.feasible && b.feasible);
        (
            (a.commanded_tas_m_s - b.commanded_tas_m_s).abs(),
            (b.commanded_descent_rate_m_s - c.commanded_descent_rate_m_s).abs(),
        )
    };
    let (speed_jump, descent_jump) = three_updates(BugSlew::Off);
    println!("off: speed bug {speed_jump:.3} m/s, descent bug {descent_jump:.3} m/s");
    assert!(speed_jump > kt_to_m_s(10.0));
    assert!((descent_jump - ft_to_m(300.0) / 32.0).abs() < ft_to_m(0.01));
    let (speed_step, descent_step) = three_updates(BugSlew::Listing);
    println!("listing slew: speed bug {speed_step:.5} m/s, descent bug {descent_step:.5} m/s");
    assert!((speed_step - 0.5625 * M_PER_FT).abs() < 1e-9);
    assert!((descent_step - 1.0 * M_PER_FT).abs() < 1e-9);
}

/// Issue 14 item 2: at the switch to the deceleration segment the listing's plans lose the
/// phantom ramp `(h − h_wp)·cot γ` of an aircraft 300 ft above the waypoint altitude (the
/// flare): 300 × 19.078 ft = 1,744 m, worth up to 1,744 m / V_f of EPTA and at least 70 % of
/// 1,744 m / V_max(h_wp) (the plan's first speed change spills onto the phantom ramp and
/// shortens its share). With `ramp_entry = "continuous"` 100 m either side of the switch differ only by the
/// 200 m flown: at EPTA's speeds (V_f … V_max(h_wp)) and at LPTA's (V_min(h_wp) … V_f).
#[test]
fn continuous_ramp_entry_has_no_phantom_ramp() {
    let h = ft_to_m(10_300.0);
    let v = ft_to_m(480.0);
    let jump = |ramp_entry: RampEntry| {
        let config = ControllerConfig {
            ramp_entry,
            ..ControllerConfig::default()
        };
        let (nav, state) = selected(config, 1080.0);
        let at = |d_m: f64| {
            let mut s = state;
            nav.cycle(&mut s, &meas(800.0, d_m, h, v)).unwrap()
        };
        let l_dec = ft_to_m(91_940.0);
        let (before, after) = (at(l_dec + 100.0), at(l_dec - 100.0));
        assert_eq!(
            (before.segment, after.segment),
            (Segment::Descent, Segment::Deceleration)
        );
        (before.epta_s - after.epta_s, before.lpta_s - after.lpta_s)
    };
    let (listing_epta, listing_lpta) = jump(RampEntry::Listing);
    let (cont_epta, cont_lpta) = jump(RampEntry::Continuous);
    let phantom_m = 300.0 * 19.078 * M_PER_FT;
    let limits = ControllerConfig::default().speed_limits();
    let h_wp = ft_to_m(10_000.0);
    let (vmax_wp, vmin_wp) = (limits.max_tas_m_s(h_wp), limits.min_tas_m_s(h_wp));
    let vf = kt_to_m_s(280.4);
    println!(
        "EPTA jump listing {listing_epta:.2} s, continuous {cont_epta:.2} s; LPTA {listing_lpta:.2} s / {cont_lpta:.2} s; phantom {phantom_m:.0} m"
    );
    let within = |x: f64, lo: f64, hi: f64| lo - 0.01 < x && x < hi + 0.01;
    assert!(
        within(cont_epta, 200.0 / vmax_wp, 200.0 / vf),
        "{cont_epta}"
    );
    assert!(
        within(cont_lpta, 200.0 / vf, 200.0 / vmin_wp),
        "{cont_lpta}"
    );
    let phantom_s = listing_epta - cont_epta;
    assert!(
        0.7 * phantom_m / vmax_wp < phantom_s && phantom_s < phantom_m / vf,
        "{phantom_s}"
    );
    assert!(listing_lpta - cont_lpta > phantom_m / vf);
}
