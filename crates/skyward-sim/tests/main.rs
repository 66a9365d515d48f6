//! Integration tests: energy, quaternion norm, free-flight sanity, measurements. (The seed 000
//! Table 5-1/5-2, V_max and scenario runs are tested in skyward-studies.)

use nalgebra::Vector3;
use skyward_atmos::AirData;
use skyward_core::rotation::EulerAngles;
use skyward_core::units::ft_to_m;
use skyward_sim::*;

mod earth_six_dof;

fn b707(weight_lb: f64) -> JetTransportSim {
    JetTransportSim::b707_320b()
        .unwrap()
        .with_weight_lb(weight_lb)
}

/// Test-only aircraft: lift perpendicular to the air velocity (no drag, no thrust, no
/// moments), so with calm air the total energy ½m|v|² + ½ωᵀIω + m·g·h is an invariant.
#[derive(Clone)]
struct LiftOnly;

impl AircraftModel for LiftOnly {
    type Controls = Controls;
    type HeldControls = Controls;
    type Envelope = Self;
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
    fn envelope(&self) -> &Self {
        self
    }
    fn process_controls(&self, command: &Controls, _a: &Controls, _c: f64, _dt: f64) -> Controls {
        *command
    }
    fn hold_controls(&self, controls: &Controls) -> Controls {
        *controls
    }
    fn loads_held(&self, flow: &Airflow, _air: &AirData, _c: &Controls) -> BodyLoads {
        let lift = flow.qbar_pa * 280.0 * 5.0 * (flow.alpha_rad + 0.02);
        BodyLoads::from_wind_forces(flow, lift, 0.0, 0.0, Vector3::zeros(), &Thrust::NONE)
    }
}

impl FlightEnvelope for LiftOnly {
    fn alpha_range_rad(&self) -> (f64, f64) {
        (-1.5, 1.5)
    }
    fn thrust_range_n(&self, _h: f64, _m: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
}

fn energy_j(sim: &Simulation<SixDof<LiftOnly>>) -> f64 {
    let x = &sim.state;
    let mass = sim.mass();
    let i = mass.tensor_kg_m2;
    0.5 * mass.mass_kg * x.velocity_body_m_s.norm_squared()
        + 0.5 * x.omega_body_rad_s.dot(&(i * x.omega_body_rad_s))
        + mass.mass_kg * sim.env().gravity_m_s2 * x.altitude_m()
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
        Controls::default(),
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
        type Controls = Controls;
        type HeldControls = Controls;
        type Envelope = Self;
        fn mass_kg(&self) -> f64 {
            1.0e5
        }
        fn inertia(&self) -> Inertia {
            LiftOnly.inertia()
        }
        fn envelope(&self) -> &Self {
            self
        }
        fn process_controls(&self, c: &Controls, _a: &Controls, _v: f64, _dt: f64) -> Controls {
            *c
        }
        fn hold_controls(&self, controls: &Controls) -> Controls {
            *controls
        }
        fn loads_held(&self, _f: &Airflow, _a: &AirData, _c: &Controls) -> BodyLoads {
            BodyLoads::default()
        }
    }
    impl FlightEnvelope for Free {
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
    let mut sim = Simulation::new(
        Free,
        env,
        SimSettings::default(),
        state,
        Controls::default(),
    )
    .unwrap();
    for _ in 0..1_000_000 {
        sim.step(&Controls::default(), 0.0).unwrap();
    }
    let n = sim.state.attitude.quaternion().norm();
    println!("|q| − 1 after 1e6 steps: {:.3e}", n - 1.0);
    assert!((n - 1.0).abs() < 1e-12);
}

#[test]
fn free_flight_trimmed_start_stays_trimmed_60s() {
    for integrator in [StepScheme::Rk4, StepScheme::Seed000] {
        let settings = SimSettings {
            integrator,
            ..SimSettings::seed000()
        };
        let (mut sim, t) = models::trimmed_cruise(Environment::seed000(), settings).unwrap();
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
                let sim =
                    Simulation::new(b707(225_000.0), env, settings, state, Controls::default())
                        .unwrap();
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
