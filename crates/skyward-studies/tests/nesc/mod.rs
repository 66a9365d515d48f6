//! NASA NESC check-cases 1–10 (spec nesc-checkcases): every public case 1–7 and 9 passes the
//! §7.4 bar against the tools' trajectories in `shared/data/nesc/`; cases 8 and 10 (no
//! reference shared) are checked against physics; bad scenario input names file, line, field.

use std::path::Path;

use skyward_core::units::M_PER_FT;
use skyward_sim::EarthOutputs;
use skyward_studies::nesc::reference::{default_data_dir, load_case};
use skyward_studies::nesc::{
    bundled_case, check_case, run, run_on_grid, NescError, NescScenario, NescSetup,
};

fn case(n: u32) -> Vec<(usize, EarthOutputs)> {
    run_on_grid(&bundled_case(n).unwrap()).unwrap()
}

fn last(n: u32) -> EarthOutputs {
    case(n).last().unwrap().1
}

#[test]
fn val_nesc_cases_1_to_7_and_9_pass_the_core_envelope_bar() {
    let data = default_data_dir();
    assert!(
        data.is_dir(),
        "reference data not found at {}",
        data.display()
    );
    for n in [1, 2, 3, 4, 5, 6, 7, 9] {
        let runs = load_case(&data, n).unwrap();
        assert!(runs.len() >= 4, "case {n}: {} tools", runs.len());
        let ours = case(n);
        assert_eq!(ours.len(), 301, "case {n}");
        let c = check_case(n, &ours, &runs);
        for v in &c.variables {
            println!(
                "case {n:2} {:34} worst {:8.4} of m = {:.3e} {} at t = {:4.1} s (all tools {:.4}), {} samples",
                v.column, v.worst_fraction, v.margin, v.unit, v.worst_t_s, v.worst_fraction_all, v.samples
            );
            assert!(
                v.samples >= 300,
                "case {n} {}: {} samples",
                v.column,
                v.samples
            );
        }
        let w = c.worst().unwrap();
        assert!(
            c.pass,
            "case {n} fails: {} at {} of the margin",
            w.column, w.worst_fraction
        );
    }
}

#[test]
fn val_nesc_case_08_wind_shear_carries_the_sphere_east() {
    // No reference shared: physics. The sphere starts at rest relative to the earth in a
    // 70 ft/s wind from the west (W_E(30,000 ft)); drag accelerates it eastward toward the
    // local wind, which weakens with altitude (W_E = −20 + 90 h/30,000 ft/s), and the
    // horizontal wind barely changes the fall (case 6: 16,284.45 ft at 30 s).
    let c8 = case(8);
    let c6 = last(6);
    let o = c8.last().unwrap().1;
    let h_ft = o.geodetic.altitude_m / M_PER_FT;
    let w_e = -20.0 + 90.0 * h_ft / 30_000.0;
    let v_e = o.velocity_ned_m_s.y / M_PER_FT;
    assert!(
        v_e > 0.0 && v_e < w_e + 1.0,
        "V_E {v_e} ft/s, wind {w_e} ft/s at {h_ft} ft"
    );
    // The wind adds to the airspeed, so to the drag, and the fall is a little slower than in
    // still air (case 6; case 7's 20 ft/s wind: +0.7 ft).
    let dh_ft = h_ft - c6.geodetic.altitude_m / M_PER_FT;
    assert!(dh_ft > 0.7 && dh_ft < 20.0, "{dh_ft}");
    assert!(o.geodetic.longitude_rad > c6.geodetic.longitude_rad + 1e-7);
    // At t = 0 the airspeed is the wind at 30,000 ft: 70 ft/s.
    let tas0 = c8[0].1.flow.tas_m_s / M_PER_FT;
    assert!((tas0 - 70.0).abs() < 1e-9, "{tas0}");
    // Above the point where W_E = V_E the air pushes east: the eastward speed rises at first.
    assert!(c8[50].1.velocity_ned_m_s.y > c8[10].1.velocity_ned_m_s.y);
}

#[test]
fn val_nesc_case_10_northward_cannonball_pitches_with_the_geodetic_latitude() {
    // Launched north at 1,000 ft/s, up at 1,000 ft/s, body fixed to the earth (zero rates
    // relative to it): the body keeps its earth-fixed attitude, so its pitch relative to the
    // local geodetic NED equals the geodetic latitude change (spec §6 notes; a geocentric
    // latitude would be off by the factor 1 − e²), while ψ and φ stay 0. Rising, it is
    // deflected west by Coriolis (−2 ω × v with v up: −2 ω V_up toward the west).
    let c10 = case(10);
    let c9 = last(9);
    for (_, o) in &c10 {
        let lat_deg = o.geodetic.latitude_rad.to_degrees();
        let pitch_deg = o.euler.pitch_rad.to_degrees();
        assert!(
            (pitch_deg - lat_deg).abs() < 1e-9,
            "t {}: θ {pitch_deg} vs φ {lat_deg}",
            o.t_s
        );
        // The Coriolis drift west turns the local level about north by the longitude change:
        // that is the roll (an earth-fixed body), and the yaw stays 0.
        let (roll, dlon) = (o.euler.roll_rad, o.geodetic.longitude_rad);
        assert!(
            (roll + dlon).abs() <= 1e-6 * dlon.abs() + 1e-18,
            "t {}: φ {roll} λ {dlon}",
            o.t_s
        );
        assert!(o.euler.yaw_rad.abs() < 1e-12, "{:?}", o.euler);
    }
    let o = c10.last().unwrap().1;
    let lat_deg = o.geodetic.latitude_rad.to_degrees();
    // North travel: a little less than the 1,000 ft/s × 30 s the launch speed alone gives
    // (drag); 1° of geodetic latitude at the equator is 362,776 ft of meridian arc.
    let north_ft = lat_deg * 362_776.0;
    assert!(north_ft > 15_000.0 && north_ft < 30_000.0, "{north_ft} ft");
    assert!(o.velocity_ned_m_s.y < 0.0, "V_E {}", o.velocity_ned_m_s.y);
    // Same vertical problem as the eastward case 9, within the earth's-rotation effects.
    let dh_ft = (o.geodetic.altitude_m - c9.geodetic.altitude_m) / M_PER_FT;
    assert!(dh_ft.abs() < 50.0, "case 10 − case 9 altitude {dh_ft} ft");
    assert!(o.geodetic.longitude_rad < 0.0);
}

#[test]
fn bad_scenario_input_names_file_line_and_field() {
    let good = std::fs::read_to_string(bundled_case(6).unwrap()).unwrap();
    let bad = good.replace("altitude_ft = 30000.0", "altitude_ft = 900000.0");
    let err = NescScenario::parse(&bad, "case-06.toml").unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, NescError::Data(_)) && err.is_bad_input());
    assert!(
        text.contains("case-06.toml:") && text.contains("initial.altitude_ft"),
        "{text}"
    );
    let line = good
        .lines()
        .position(|l| l.starts_with("altitude_ft"))
        .unwrap()
        + 1;
    assert!(text.contains(&format!(":{line}:")), "{text}");
    let unknown = good.replace("rates_wrt = \"eci\"", "rates_wrt = \"eci\"\nspin = 3");
    let text = NescScenario::parse(&unknown, "x.toml")
        .unwrap_err()
        .to_string();
    assert!(text.contains("spin"), "{text}");
    let flat_rot = good.replace("shape = \"wgs84\"", "shape = \"flat\"");
    let text = NescScenario::parse(&flat_rot, "x.toml")
        .unwrap_err()
        .to_string();
    assert!(
        text.contains("earth.rotating") && text.contains("earth.gravitation"),
        "{text}"
    );
    // A vehicle file that is not DAVE-ML: the reader's error names the file and line.
    let dir = std::env::temp_dir().join(format!("skyward-nesc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("broken.dml"),
        "<DAVEfunc>\n<variableDef name=\"x\" varID=\"x\">\n",
    )
    .unwrap();
    let s = NescScenario::parse(
        &good.replace("../../data/nesc/models/cannonball_aero.dml", "broken.dml"),
        "x.toml",
    )
    .unwrap();
    let err = s.setup(&dir).unwrap_err();
    assert!(err.is_bad_input(), "{err}");
    assert!(err.to_string().contains("broken.dml:"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
    let _ = Path::new("");
}

#[test]
fn one_setup_flies_on_two_threads_at_once_with_the_same_results() {
    // The vehicle keeps no scratch of its own (the DAVE-ML workspace is the simulation's):
    // the setup is Send + Sync and one Arc of it serves simulations on several threads.
    fn send_sync<T: Send + Sync>() {}
    send_sync::<skyward_studies::nesc::DamlVehicle>();
    send_sync::<NescSetup>();
    // Case 2, the tumbling brick: every aero output and the moment transfer in use.
    let path = bundled_case(2).unwrap();
    let setup = NescScenario::load(&path)
        .unwrap()
        .setup(path.parent().unwrap())
        .unwrap();
    let mut alone: Vec<EarthOutputs> = Vec::new();
    run(&setup, &mut alone).unwrap();
    assert_eq!(alone.len(), 301);
    let both: Vec<Vec<EarthOutputs>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|_| {
                s.spawn(|| {
                    let mut out: Vec<EarthOutputs> = Vec::new();
                    run(&setup, &mut out).unwrap();
                    out
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for out in &both {
        assert_eq!(*out, alone);
    }
    // The brick tumbles: the pitch rate at 30 s is not its initial value.
    assert_ne!(
        alone[300].omega_body_eci_rad_s,
        alone[0].omega_body_eci_rad_s
    );
}
