//! The rotating-earth 6-DOF against the NESC check-case values of the spec (a drag sphere
//! defined here from spec §4.1; the DAVE-ML vehicles are tested in skyward-studies) and
//! against the flat-earth 6-DOF on a flat, non-rotating earth.

use std::sync::Arc;

use nalgebra::Vector3;
use skyward_atmos::{AirData, AtmosphereModel};
use skyward_core::rotation::EulerAngles;
use skyward_core::units::{KG_M2_PER_SLUG_FT2, KG_PER_SLUG, M2_PER_FT2, M_PER_FT};
use skyward_earth::{EarthModel, EarthShape, Geodetic, Gravitation};
use skyward_sim::*;

/// The NESC sphere (spec §4.1): 1 slug, 3.6 slug·ft², S = 0.1963495 ft², drag only.
#[derive(Clone, Copy)]
struct Sphere {
    cd: f64,
}

impl FlightEnvelope for Sphere {
    fn alpha_range_rad(&self) -> (f64, f64) {
        (-4.0, 4.0)
    }
    fn thrust_range_n(&self, _h: f64, _m: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
}

impl AircraftModel for Sphere {
    type Controls = ();
    type HeldControls = ();
    type Envelope = Self;
    fn mass_kg(&self) -> f64 {
        KG_PER_SLUG
    }
    fn inertia(&self) -> Inertia {
        let i = 3.6 * KG_M2_PER_SLUG_FT2;
        Inertia {
            ixx_kg_m2: i,
            iyy_kg_m2: i,
            izz_kg_m2: i,
            ixz_kg_m2: 0.0,
        }
    }
    fn envelope(&self) -> &Self {
        self
    }
    fn process_controls(&self, _c: &(), _a: &(), _cas: f64, _dt: f64) {}
    fn hold_controls(&self, _c: &()) {}
    fn loads_held(&self, flow: &Airflow, _air: &AirData, _held: &()) -> BodyLoads {
        let drag_n = flow.qbar_pa * 0.196_349_5 * M2_PER_FT2 * self.cd;
        BodyLoads::from_wind_forces(flow, 0.0, drag_n, 0.0, Vector3::zeros(), &Thrust::NONE)
    }
}

fn earth_sim(
    cd: f64,
    earth: EarthModel,
    wind: Wind,
    init: &EarthInitial,
    dt_s: f64,
) -> Simulation<EarthSixDof<Sphere>> {
    let env = EarthEnvironment {
        earth,
        atmosphere: AtmosphereModel::Us1976 { isa_dev_k: 0.0 },
        wind,
    };
    let d = EarthSixDof::new(Sphere { cd }, env).unwrap();
    let x0 = d.initial_state(init);
    let settings = SimSettings {
        dt_s,
        ..SimSettings::default()
    };
    Simulation::from_setup(Arc::new(SimSetup::new(d, settings).unwrap()), x0, ())
}

fn dropped(rates_deg_s: [f64; 3]) -> EarthInitial {
    EarthInitial {
        geodetic: Geodetic {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            altitude_m: 30_000.0 * M_PER_FT,
        },
        velocity_ned_m_s: Vector3::zeros(),
        euler: EulerAngles::default(),
        rates: InitialRates::WrtEci(Vector3::from(rates_deg_s.map(f64::to_radians))),
    }
}

fn run_30_s(sim: &mut Simulation<EarthSixDof<Sphere>>) -> EarthOutputs {
    let n = (30.0 / sim.settings().dt_s).round() as usize;
    for _ in 0..n {
        sim.step(&(), 0.0).unwrap();
    }
    sim.dynamics().outputs(sim.t_s, &sim.state, &()).unwrap()
}

fn ft(m: f64) -> f64 {
    m / M_PER_FT
}

#[test]
fn val_nesc_case_01_dropped_sphere_no_drag_30_s() {
    // Spec §6: 15,598.904 ft [… 15,598.906], lon 5.74552e-5°, V_E 2.10101, V_D 960.2931 ft/s,
    // roll −0.1253997° (median of the tools at 30 s).
    let mut sim = earth_sim(
        0.0,
        EarthModel::WGS84_ROTATING_J2,
        Wind::Calm,
        &dropped([0.0; 3]),
        0.01,
    );
    let o = run_30_s(&mut sim);
    assert!(
        (ft(o.geodetic.altitude_m) - 15_598.905).abs() < 0.01,
        "{}",
        ft(o.geodetic.altitude_m)
    );
    assert!((o.geodetic.longitude_rad.to_degrees() - 5.745_52e-5).abs() < 3e-10);
    assert!((ft(o.velocity_ned_m_s.y) - 2.101_01).abs() < 1e-4);
    assert!((ft(o.velocity_ned_m_s.z) - 960.293_1).abs() < 1e-3);
    assert!((o.euler.roll_rad.to_degrees() + 0.125_399_7).abs() < 1e-6);
    assert!(o.geodetic.latitude_rad.abs() < 1e-15);
}

#[test]
fn val_nesc_case_04_05_06_dropped_sphere_with_drag_30_s() {
    // Case 4: non-rotating sphere, point mass: 16,231.31 ft (core 16,231.306 … 16,231.317),
    // V_D 867.104 ft/s, Euler 37.4532, 17.7466, 17.9253°.
    let sphere =
        |omega| EarthModel::new(EarthShape::NESC_SPHERE, omega, Gravitation::POINT_MASS).unwrap();
    let o = run_30_s(&mut earth_sim(
        0.1,
        sphere(0.0),
        Wind::Calm,
        &dropped([10.0, 20.0, 30.0]),
        0.01,
    ));
    assert!(
        (ft(o.geodetic.altitude_m) - 16_231.311).abs() < 0.02,
        "{}",
        ft(o.geodetic.altitude_m)
    );
    assert!((ft(o.velocity_ned_m_s.z) - 867.104).abs() < 2e-3);
    let e = o.euler;
    assert!((e.yaw_rad.to_degrees() - 37.4532).abs() < 2e-4, "{e:?}");
    assert!((e.pitch_rad.to_degrees() - 17.7466).abs() < 2e-4);
    assert!((e.roll_rad.to_degrees() - 17.9253).abs() < 2e-4);
    // Case 5: rotating: 16,276.39 ft (16,276.385 … 16,276.395), V_E 1.84390 ft/s.
    let o = run_30_s(&mut earth_sim(
        0.1,
        sphere(skyward_earth::constants::OMEGA_EARTH_RAD_S),
        Wind::Calm,
        &dropped([10.0, 20.0, 30.0]),
        0.01,
    ));
    assert!(
        (ft(o.geodetic.altitude_m) - 16_276.39).abs() < 0.02,
        "{}",
        ft(o.geodetic.altitude_m)
    );
    assert!((ft(o.velocity_ned_m_s.y) - 1.843_90).abs() < 1e-4);
    // Case 6: WGS-84 rotating, J2: 16,284.45 ft [16,283.83 … 16,284.72], V_D 864.0102.
    let o = run_30_s(&mut earth_sim(
        0.1,
        EarthModel::WGS84_ROTATING_J2,
        Wind::Calm,
        &dropped([0.0; 3]),
        0.01,
    ));
    assert!(
        (ft(o.geodetic.altitude_m) - 16_284.45).abs() < 0.3,
        "{}",
        ft(o.geodetic.altitude_m)
    );
    assert!((ft(o.velocity_ned_m_s.z) - 864.010_2).abs() < 0.01);
    assert!((o.euler.roll_rad.to_degrees() + 0.125_395_6).abs() < 1e-6);
}

/// A flat, non-rotating earth with uniform gravity: the rotating-earth dynamics (inertial
/// velocity) and the flat-earth 6-DOF (body-axis air-relative velocity) integrate the same
/// motion of the tumbling drag sphere; after 30 s at 100 Hz they agree to 1e-9 (relative).
#[test]
fn flat_nonrotating_earth_reproduces_the_flat_earth_six_dof() {
    let g = skyward_core::units::G0_M_S2;
    let flat = EarthModel::new(
        EarthShape::Flat {
            origin_latitude_rad: 0.0,
            origin_longitude_rad: 0.0,
        },
        0.0,
        Gravitation::Uniform { g_m_s2: g },
    )
    .unwrap();
    let euler = EulerAngles::new(0.1, 0.2, 0.3);
    let rates = Vector3::new(10f64, 20.0, 30.0).map(f64::to_radians);
    let v_ned = Vector3::new(120.0, -40.0, 15.0);
    let init = EarthInitial {
        geodetic: Geodetic {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            altitude_m: 9144.0,
        },
        velocity_ned_m_s: v_ned,
        euler,
        rates: InitialRates::WrtEci(rates),
    };
    let mut earth = earth_sim(0.1, flat, Wind::Calm, &init, 0.01);
    let env = Environment {
        atmosphere: AtmosphereModel::Us1976 { isa_dev_k: 0.0 },
        wind: Wind::Calm,
        gravity_m_s2: g,
    };
    let x0 = AircraftState::from_euler(
        Vector3::new(0.0, 0.0, -9144.0),
        skyward_core::rotation::dcm_body_from_ned(&euler) * v_ned,
        rates,
        &euler,
    );
    let settings = SimSettings {
        dt_s: 0.01,
        ..SimSettings::default()
    };
    let mut flat6 = Simulation::new(Sphere { cd: 0.1 }, env, settings, x0, ()).unwrap();
    for _ in 0..3000 {
        earth.step(&(), 0.0).unwrap();
        flat6.step(&(), 0.0).unwrap();
    }
    let (a, b) = (&earth.state, &flat6.state);
    let v_flat_ned = b.attitude * b.velocity_body_m_s;
    let dp = (a.position_eci_m - b.position_ned_m).norm() / b.position_ned_m.norm();
    let dv = (a.velocity_eci_m_s - v_flat_ned).norm() / v_flat_ned.norm();
    let dw = (a.omega_body_rad_s - b.omega_body_rad_s).norm() / b.omega_body_rad_s.norm();
    let dq = a.attitude.angle_to(&b.attitude);
    println!(
        "relative differences: position {dp:e}, velocity {dv:e}, rates {dw:e}, attitude {dq:e} rad"
    );
    assert!(
        dp < 1e-9 && dv < 1e-9 && dw < 1e-9 && dq < 1e-9,
        "{dp:e} {dv:e} {dw:e} {dq:e}"
    );
    // The motion is not trivial: it fell 4 km and turned.
    assert!(b.altitude_m() < 6_000.0);
}
