//! The tactics' cost (issue 11 item 7: a 120-s engagement with decisions every second ≤ 5 ms
//! with the dynamics): one full decision (TRYNXT, six trials each with P_s, PRETNW, RELGN,
//! RADIFY, STATET, and the selection) on `generic-fighter`, and EXTRT.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use skyward_aml::command::ManeuverCommand;
use skyward_aml::dynamics::{DynamicsSettings, G_SEED002_M_S2};
use skyward_aml::state::{FighterState, InitialConditions};
use skyward_aml::tactics::extrt::extrapolate;
use skyward_aml::tactics::settings::TacticsConfig;
use skyward_aml::tactics::{decide, DecisionDraws, OpponentState, OwnState};
use skyward_core::units::{lb_to_kg, M_PER_FT};

fn state(x_ft: f64, y_ft: f64, alt_ft: f64, v_fps: f64, heading_deg: f64) -> FighterState {
    let h = heading_deg.to_radians();
    FighterState::new(&InitialConditions {
        position_m: Vector3::new(x_ft, y_ft, -alt_ft) * M_PER_FT,
        speed_m_s: v_fps * M_PER_FT,
        heading_rad: h,
        pitch_rad: 0.0,
        bank_rad: 0.0,
        mass_kg: lb_to_kg(40_870.0),
        gravity_m_s2: G_SEED002_M_S2,
        blackout_model: false,
        command: ManeuverCommand::default(),
    })
}

fn bench(c: &mut Criterion) {
    let a = skyward_aircraft::catalog::load_aml_fighter("generic-fighter").expect("bundled");
    let atm = DynamicsSettings::default().atmosphere;
    let own_s = state(0.0, 0.0, 25_000.0, 800.0, 0.0);
    let opp_s = state(9_000.0, 4_000.0, 25_500.0, 750.0, 200.0);
    let own = OwnState::of(&own_s, &atm).expect("in the atmosphere");
    let opp = OpponentState::of(&opp_s, &a, &atm).expect("in the tables");
    let config = TacticsConfig::default();
    let p0 = opp.kinematics.position_ned_m;
    let v = opp.kinematics.velocity_ned_m_s;
    let ext = extrapolate(&p0, &(p0 - 3.0 * v), &(p0 - 6.0 * v), 3.0, 3.0, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    c.bench_function("tactics/decide_generic_fighter", |b| {
        b.iter(|| {
            let draws = DecisionDraws::draw(&config, &mut rng);
            decide(0.0, &own, &opp, &ext, &draws, &a, &config, &mut rng).expect("decides")
        })
    });
    c.bench_function("tactics/extrt", |b| {
        b.iter(|| {
            extrapolate(
                &p0,
                &(p0 - 3.0 * v),
                &(p0 - 6.0 * v),
                3.0,
                std::hint::black_box(3.0),
                0.0,
            )
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
