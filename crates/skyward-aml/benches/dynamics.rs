//! Benchmark of the AML dynamics step (EQMOTT + FILTRT + integration): one aircraft flying
//! 120 s at 1/16 s with a new command every second (a share of the issue-11 target of 5 ms
//! for a whole two-aircraft engagement with decisions).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::Vector3;
use skyward_aircraft::aml_fighter::{AmlFighter, F4E_TOML};
use skyward_aml::command::{ManeuverCommand, Throttle};
use skyward_aml::dynamics::{step, DynamicsSettings};
use skyward_aml::state::{FighterState, InitialConditions};
use skyward_core::units::{ft_to_m, lb_to_kg};
use std::hint::black_box;

const DT: f64 = 0.0625;
const STEPS: usize = 1920;

fn fly(a: &AmlFighter, settings: &DynamicsSettings, s0: &FighterState) -> FighterState {
    let mut s = *s0;
    let mut cmd = ManeuverCommand::straight(true, Throttle::Afterburner);
    for k in 0..STEPS {
        if k % 16 == 0 {
            let rho = [1.2, -1.0, 0.3, 1.9, -1.6][(k / 16) % 5];
            cmd = ManeuverCommand::turn(&s.velocity_m_s, rho, 0.35, Throttle::Afterburner)
                .expect("moving")
                .with_serial(k as u64 + 1);
        }
        s = step(a, &s, &cmd, settings, DT).expect("in the envelope");
    }
    s
}

fn dynamics(c: &mut Criterion) {
    let a = AmlFighter::from_toml(F4E_TOML, "f4e.toml").unwrap();
    let settings = DynamicsSettings::default();
    let h = ft_to_m(15_000.0);
    let sound = settings.atmosphere.at(h).unwrap().speed_of_sound_m_s;
    let s0 = FighterState::new(&InitialConditions {
        position_m: Vector3::new(0.0, 0.0, -h),
        speed_m_s: 0.9 * sound,
        heading_rad: 0.0,
        pitch_rad: 0.0,
        bank_rad: 0.0,
        mass_kg: lb_to_kg(40_870.0),
        gravity_m_s2: settings.gravity_m_s2,
        blackout_model: true,
        command: ManeuverCommand::default(),
    });
    let mut g = c.benchmark_group("aml_dynamics");
    g.throughput(Throughput::Elements(STEPS as u64));
    g.bench_function("f4e_120s_1920_steps", |b| {
        b.iter(|| fly(black_box(&a), black_box(&settings), black_box(&s0)))
    });
    g.finish();
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
