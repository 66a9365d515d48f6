//! Integration tests: validation against seed 000 Tables 5-1 and 5-2, energy, quaternion norm,
//! free-flight sanity, scenario loading.

use nalgebra::Vector3;
use skyward_atmos::AirData;
use skyward_core::integrator::IntegratorKind;
use skyward_core::reference::ReferenceTable;
use skyward_core::rotation::EulerAngles;
use skyward_core::units::{ft_to_m, m_s_to_kt, m_to_ft, m_to_nmi};
use skyward_sim::runs::{climb, decel, fly, vmax};
use skyward_sim::*;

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
    let spec = ReferenceTable::parse(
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
    // rounding; tolerance ±1.5 min and ±12 % of the distance + 2 nmi (its own columns differ
    // from the manual's by up to 11 nmi).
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

/// Test-only aircraft: lift perpendicular to the air velocity (no drag, no thrust, no
/// moments), so with calm air the total energy ½m|v|² + ½ωᵀIω + m·g·h is an invariant.
#[derive(Clone)]
struct LiftOnly;

impl AircraftModel for LiftOnly {
    fn mass_kg(&self) -> f64 {
        100_000.0
    }
    fn inertia(&self) -> Inertia {
        Inertia {
            ixx_kg_m2: 5.2e6,
            iyy_kg_m2: 6.6e6,
            izz_kg_m2: 11.0e6,
            ixz_kg_m2: 5.0e5,
        }
    }
    type HeldControls = Controls;
    fn hold_controls(&self, controls: &Controls) -> Controls {
        *controls
    }
    fn loads_held(&self, flow: &Airflow, _air: &AirData, _c: &Controls) -> BodyLoads {
        let lift = flow.qbar_pa * 280.0 * 5.0 * (flow.alpha_rad + 0.02);
        BodyLoads::from_wind_forces(flow, lift, 0.0, 0.0, Vector3::zeros(), 0.0)
    }
    fn control_limits(&self) -> ControlLimits {
        ControlLimits {
            elevator_min_rad: -0.4,
            elevator_max_rad: 0.4,
            aileron_max_rad: 0.3,
            rudder_max_rad: 0.4,
            flap_max_rad: 0.0,
            flap_rate_rad_s: 0.0,
        }
    }
    fn spoiler_limit_rad(&self, _cas_m_s: f64) -> f64 {
        0.0
    }
    fn alpha_range_rad(&self) -> (f64, f64) {
        (-1.5, 1.5)
    }
    fn thrust_range_n(&self, _h: f64, _m: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
}

fn energy_j(sim: &Simulation<LiftOnly>) -> f64 {
    let x = &sim.state;
    let i = sim.mass.tensor_kg_m2;
    0.5 * sim.mass.mass_kg * x.velocity_body_m_s.norm_squared()
        + 0.5 * x.omega_body_rad_s.dot(&(i * x.omega_body_rad_s))
        + sim.mass.mass_kg * sim.env.gravity_m_s2 * x.altitude_m()
}

#[test]
fn energy_conserved_without_thrust_and_drag_rk4_50hz_100s() {
    let state = AircraftState::from_euler(
        Vector3::new(0.0, 0.0, -8_000.0),
        Vector3::new(220.0, 3.0, 8.0),
        Vector3::zeros(),
        &EulerAngles::new(0.1, 0.05, 0.3),
    );
    let mut sim = Simulation::new(
        LiftOnly,
        Environment::default(),
        SimSettings::default(),
        state,
        0.0,
    )
    .unwrap();
    let e0 = energy_j(&sim);
    for _ in 0..5_000 {
        sim.step(&Controls::default(), 0.0).unwrap();
    }
    let rel = (energy_j(&sim) - e0).abs() / e0;
    println!("relative energy error after 100 s: {rel:.3e}");
    assert!(rel < 1e-9);
}

#[test]
fn quaternion_norm_after_a_million_steps() {
    let state = AircraftState::from_euler(
        Vector3::new(0.0, 0.0, -1.0e7),
        Vector3::zeros(),
        Vector3::new(0.3, -0.2, 0.1),
        &EulerAngles::new(0.1, 0.2, 0.3),
    );
    // Zero-speed torque-free tumbling body high up (no loads: V = 0 → q̄ = 0); gravity off.
    let env = Environment {
        gravity_m_s2: 0.0,
        ..Environment::default()
    };
    struct Free;
    impl AircraftModel for Free {
        fn mass_kg(&self) -> f64 {
            1.0e5
        }
        fn inertia(&self) -> Inertia {
            LiftOnly.inertia()
        }
        type HeldControls = Controls;
        fn hold_controls(&self, controls: &Controls) -> Controls {
            *controls
        }
        fn loads_held(&self, _f: &Airflow, _a: &AirData, _c: &Controls) -> BodyLoads {
            BodyLoads::default()
        }
        fn control_limits(&self) -> ControlLimits {
            LiftOnly.control_limits()
        }
        fn spoiler_limit_rad(&self, _c: f64) -> f64 {
            0.0
        }
        fn alpha_range_rad(&self) -> (f64, f64) {
            (-4.0, 4.0)
        }
        fn thrust_range_n(&self, _h: f64, _m: f64) -> (f64, f64) {
            (0.0, 0.0)
        }
    }
    // Altitude must stay inside the atmosphere range: use 10 km.
    let mut state = state;
    state.position_ned_m.z = -10_000.0;
    let mut sim = Simulation::new(Free, env, SimSettings::default(), state, 0.0).unwrap();
    for _ in 0..1_000_000 {
        sim.step(&Controls::default(), 0.0).unwrap();
    }
    let n = sim.state.attitude.quaternion().norm();
    println!("|q| − 1 after 1e6 steps: {:.3e}", n - 1.0);
    assert!((n - 1.0).abs() < 1e-12);
}

#[test]
fn free_flight_trimmed_start_stays_trimmed_60s() {
    for integrator in [IntegratorKind::Rk4, IntegratorKind::Ab2] {
        let ac = b707(225_000.0);
        let env = Environment::seed000();
        let settings = SimSettings {
            integrator,
            ..SimSettings::seed000()
        };
        let t = trim(
            &ac,
            &env,
            &settings,
            &TrimRequest::wings_level(ft_to_m(35_000.0), TrimSpeed::Mach(0.78), 0.0),
        )
        .unwrap();
        let mut sim = Simulation::new(ac, env, settings, t.state, 0.0).unwrap();
        for _ in 0..3_000 {
            sim.step(&t.controls, 0.0).unwrap();
        }
        let m = sim.measurements().unwrap();
        let dh = m.altitude_m - ft_to_m(35_000.0);
        let dv = m.tas_m_s - t.tas_m_s;
        println!("{integrator:?}: after 60 s open loop Δh = {dh:.3} m, ΔV = {dv:.4} m/s, Δα = {:.2e} rad", m.alpha_rad - t.alpha_rad);
        assert!(dh.abs() < 1.0 && dv.abs() < 0.1);
    }
}

#[test]
fn ground_contact_stops_with_partial_history() {
    let ac = b707(225_000.0);
    let scenario: fly::Scenario = toml_scenario("duration_s = 900.0\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 3000.0\ncas_kt = 250.0\n[autopilot]\ncas_kt = 250.0\nvertical_speed_fpm = -3000.0\n");
    let run = fly::fly(&ac, &scenario).unwrap();
    assert!(
        matches!(run.outcome, Err(SimError::GroundContact { .. })),
        "{:?}",
        run.outcome
    );
    assert!(run.samples.len() > 10);
}

fn toml_scenario(text: &str) -> fly::Scenario {
    skyward_aircraft::parse_toml(text, "inline.toml").unwrap()
}

#[test]
fn bundled_cruise_descent_scenario_runs() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/b707");
    let scenario = fly::Scenario::load(&dir.join("cruise-descent.toml")).unwrap();
    let ac = scenario.load_aircraft(&dir).unwrap();
    let run = fly::fly(&ac, &scenario).unwrap();
    run.outcome.as_ref().unwrap();
    let last = run.samples.last().unwrap();
    println!(
        "after {} s: h = {:.0} m, CAS = {:.1} kt, ḣ = {:.0} ft/min",
        last.t_s,
        last.altitude_m,
        m_s_to_kt(last.cas_m_s),
        last.climb_rate_m_s / 0.00508
    );
    assert!((m_s_to_kt(last.cas_m_s) - 300.0).abs() < 5.0);
    assert!((last.climb_rate_m_s / 0.00508 + 2000.0).abs() < 200.0);
}

#[test]
fn scenario_with_two_speeds_is_rejected() {
    let text = "duration_s = 10.0\n[aircraft]\nfile = \"x\"\n[initial]\naltitude_ft = 3000.0\ncas_kt = 250.0\nmach = 0.5\n[autopilot]\ncas_kt = 250.0\naltitude_ft = 3000.0\n";
    let err = skyward_aircraft::parse_toml::<fly::Scenario>(text, "bad.toml").unwrap_err();
    println!("{err}");
    let skyward_aircraft::DataError::Invalid { report, .. } = &err else {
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

#[test]
fn control_measurements_equal_full_ones_but_for_the_report_fields() {
    use skyward_atmos::AtmosphereModel;
    for atmosphere in [
        AtmosphereModel::Seed000Fast,
        AtmosphereModel::Us1976 { isa_dev_k: 5.0 },
    ] {
        for airspeed_law in [AirspeedLaw::Seed000Linear, AirspeedLaw::Exact] {
            for (vy, roll_deg) in [(0.0, 0.0), (3.5, 25.0), (-2.0, -10.0)] {
                let env = Environment {
                    atmosphere,
                    wind: Wind::Constant {
                        velocity_ned_m_s: [5.0, -12.0, 0.0],
                    },
                    ..Environment::seed000()
                };
                let settings = SimSettings {
                    airspeed_law,
                    ..SimSettings::seed000()
                };
                let state = AircraftState::from_euler(
                    Vector3::new(1_000.0, -2_000.0, -ft_to_m(31_000.0)),
                    Vector3::new(230.0, vy, 9.0),
                    Vector3::new(0.01, -0.02, 0.003),
                    &EulerAngles {
                        roll_rad: f64::to_radians(roll_deg),
                        pitch_rad: 0.04,
                        yaw_rad: 1.2,
                    },
                );
                let sim = Simulation::new(b707(225_000.0), env, settings, state, 0.0).unwrap();
                let full = sim.measurements().unwrap();
                let lean = sim.control_measurements().unwrap();
                assert!(lean.ground_speed_m_s.is_nan());
                assert!(lean.beta_rad.is_nan() && lean.flight_path_rad.is_nan());
                let patched = Measurements {
                    ground_speed_m_s: full.ground_speed_m_s,
                    beta_rad: full.beta_rad,
                    flight_path_rad: full.flight_path_rad,
                    ..lean
                };
                assert_eq!(patched, full, "{atmosphere:?} {airspeed_law:?} vy {vy}");
            }
        }
    }
}
