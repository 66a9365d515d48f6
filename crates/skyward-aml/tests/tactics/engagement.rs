//! The tactics driving the AML dynamics on the bundled aircraft: a two-aircraft loop in the
//! order of spec §3.3 (snapshot, RELGN + MEINTL, decisions from the same snapshot, EQMOTT
//! step, THRTL last). The engagement runner proper lives in skyward-studies; this loop checks
//! that the tactics work on real data and measures their cost.

use super::common::ft;
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use skyward_aircraft::aml_fighter::AmlFighter;
use skyward_aml::dynamics::{self, DynamicsSettings};
use skyward_aml::geometry::{relative_geometry, Kinematics, PathAngles};
use skyward_aml::state::{FighterState, InitialConditions};
use skyward_aml::tactics::meintl::EngagementTimes;
use skyward_aml::tactics::radify::RadifySet;
use skyward_aml::tactics::settings::{TacticsConfig, TacticsSettings};
use skyward_aml::tactics::thrtl::throttle;
use skyward_aml::tactics::trynxt::{TrialClass, TrialKind};
use skyward_aml::tactics::{OpponentState, OwnState, Pipeline, TacticalAircraft, Tactician};
use skyward_aml::AmlError;

/// What one engagement leaves behind.
pub struct Outcome {
    pub times: [EngagementTimes; 2],
    pub min_range_m: f64,
    pub decisions: usize,
    pub final_states: [FighterState; 2],
    pub selected_turns_below_cos_theta: usize,
    pub load_factor_excess: f64,
    pub distinct_planes: usize,
    /// Wall time in the tactics (views, decisions) and in the dynamics steps, s.
    pub tactics_s: f64,
    pub dynamics_s: f64,
}

fn initial(
    x_ft: f64,
    y_ft: f64,
    alt_ft: f64,
    mach_speed_fps: f64,
    heading_deg: f64,
    weight_lb: f64,
) -> InitialConditions {
    let mass = skyward_core::units::lb_to_kg(weight_lb);
    let v = Vector3::new(
        heading_deg.to_radians().cos(),
        heading_deg.to_radians().sin(),
        0.0,
    ) * ft(mach_speed_fps);
    InitialConditions {
        position_m: Vector3::new(ft(x_ft), ft(y_ft), -ft(alt_ft)),
        speed_m_s: ft(mach_speed_fps),
        heading_rad: heading_deg.to_radians(),
        pitch_rad: 0.0,
        bank_rad: 0.0,
        mass_kg: mass,
        gravity_m_s2: dynamics::G_SEED002_M_S2,
        blackout_model: false,
        command: TacticsSettings::default().tactics.initial_command(&v),
    }
}

/// Fly `t_end_s` at `dt_s` with both aircraft `aircraft`, seeds `seed` / `seed + 1`, from the
/// standard start of these tests.
pub fn fly(
    aircraft: &AmlFighter,
    seed: u64,
    t_end_s: f64,
    dt_s: f64,
    pipeline: Pipeline,
) -> Result<Outcome, AmlError> {
    let start = [
        initial(0.0, 0.0, 25_000.0, 800.0, 0.0, 40_870.0),
        initial(9_000.0, 4_000.0, 25_500.0, 750.0, 200.0, 40_870.0),
    ];
    fly_from(
        aircraft,
        &start,
        [seed, seed + 1],
        TacticsSettings::default().to_si(),
        t_end_s,
        dt_s,
        pipeline,
    )
}

/// Fly from `start` with per-aircraft RNG seeds and one tactics configuration.
pub fn fly_from(
    aircraft: &AmlFighter,
    start: &[InitialConditions; 2],
    seeds: [u64; 2],
    config: TacticsConfig,
    t_end_s: f64,
    dt_s: f64,
    pipeline: Pipeline,
) -> Result<Outcome, AmlError> {
    let dyn_settings = DynamicsSettings::default();
    let atmosphere = &dyn_settings.atmosphere;
    let mut states = [FighterState::new(&start[0]), FighterState::new(&start[1])];
    let mut commands = [states[0].command, states[1].command];
    let mut tacticians = [
        Tactician::new(config, pipeline, dt_s, 0.0),
        Tactician::new(config, pipeline, dt_s, 0.0),
    ];
    let mut rngs = [
        ChaCha8Rng::seed_from_u64(seeds[0]),
        ChaCha8Rng::seed_from_u64(seeds[1]),
    ];
    let mut times = [EngagementTimes::default(); 2];
    let mut serials = [0u64; 2];
    let mut decisions = 0;
    let mut min_range_m = f64::INFINITY;
    let mut below = 0;
    let mut excess: f64 = 0.0;
    let mut planes = std::collections::BTreeSet::new();
    let steps = (t_end_s / dt_s).round() as usize;
    let (mut tactics_s, mut dynamics_s) = (0.0, 0.0);
    for k in 0..steps {
        let t = k as f64 * dt_s;
        let snap = states;
        let kin = [Kinematics::of(&snap[0]), Kinematics::of(&snap[1])];
        let geometry = relative_geometry(&kin[0], &kin[1], None);
        min_range_m = min_range_m.min(geometry.range_m);
        times[0].accumulate(&geometry.first, geometry.range_m, aircraft.weapons(), dt_s);
        times[1].accumulate(&geometry.second, geometry.range_m, aircraft.weapons(), dt_s);
        let clock = std::time::Instant::now();
        for i in 0..2 {
            tacticians[i].observe(t, &kin[1 - i]);
            if !tacticians[i].needs_input(t) {
                continue;
            }
            let own = OwnState::of(&snap[i], atmosphere)?;
            let opp = OpponentState::of(&snap[1 - i], aircraft, atmosphere)?;
            if let Some(d) = tacticians[i].step(t, &own, &opp, aircraft, &mut rngs[i])? {
                decisions += 1;
                serials[i] += 1;
                let chosen = d.chosen().trial;
                let path = PathAngles::of_velocity(&snap[i].velocity_m_s, 0.0);
                // The printed test applies to the standard set; recovery trials take the
                // exact one (a nose-lowering pull below |cos θ_m| is flyable).
                if d.class == TrialClass::Standard
                    && chosen.kind == TrialKind::Turn
                    && chosen.load_factor < path.path_rad.cos().abs() - 1e-12
                {
                    below += 1;
                }
                planes.insert(chosen.increments);
                if d.keeps_installed() {
                    // As the engagement runner: a held recovery plane keeps its serial.
                    serials[i] -= 1;
                    commands[i].load_factor_ratio = d
                        .command(commands[i].throttle, serials[i])
                        .load_factor_ratio;
                } else {
                    commands[i] = d.command(commands[i].throttle, serials[i]);
                }
            }
        }
        tactics_s += clock.elapsed().as_secs_f64();
        let clock = std::time::Instant::now();
        for i in 0..2 {
            states[i] = dynamics::step(aircraft, &snap[i], &commands[i], &dyn_settings, dt_s)?;
            let r = &states[i].readout;
            excess = excess.max(r.load_factor - r.load_factor_max);
        }
        dynamics_s += clock.elapsed().as_secs_f64();
        // THRTL last in the cycle, on the new states.
        let kin = [Kinematics::of(&states[0]), Kinematics::of(&states[1])];
        for i in 0..2 {
            let g = relative_geometry(&kin[i], &kin[1 - i], None);
            let path = PathAngles::of_velocity(&states[i].velocity_m_s, 0.0);
            commands[i].throttle = throttle(
                &g,
                path.path_rad,
                commands[i].throttle,
                config.throttle_latch,
            );
        }
    }
    Ok(Outcome {
        times,
        min_range_m,
        decisions,
        final_states: states,
        selected_turns_below_cos_theta: below,
        load_factor_excess: excess,
        distinct_planes: planes.len(),
        tactics_s,
        dynamics_s,
    })
}

fn generic_fighter() -> AmlFighter {
    skyward_aircraft::catalog::load_aml_fighter("generic-fighter").unwrap()
}

#[test]
fn a_60_s_engagement_on_the_generic_fighter_decides_and_turns() {
    let a = generic_fighter();
    let o = fly(&a, 11, 60.0, 0.0625, Pipeline::ThreeCycle).unwrap();
    // Two aircraft deciding every 0.8–1.2 s for 60 s.
    assert!((2 * 50..=2 * 76).contains(&o.decisions), "{}", o.decisions);
    assert_eq!(o.selected_turns_below_cos_theta, 0);
    assert!(o.load_factor_excess <= 1e-9, "{}", o.load_factor_excess);
    assert!(
        o.distinct_planes >= 3,
        "the chosen planes change with the geometry"
    );
    for s in &o.final_states {
        assert!(s
            .position_m
            .iter()
            .chain(s.velocity_m_s.iter())
            .all(|x| x.is_finite()));
    }
    assert!(
        o.min_range_m < ft(10_000.0),
        "they close: {} ft",
        o.min_range_m / ft(1.0)
    );
    let total: f64 = o.times.iter().map(|t| t.offensive_s).sum();
    assert!(total > 0.0, "somebody gets offensive");
}

#[test]
fn swapping_the_aircraft_swaps_the_engagement() {
    // Spec §9.3 mirror symmetry: the same data, randomisation off, initial conditions swapped
    // → trajectories swapped (both decide from the same snapshot, so exactly).
    let a = generic_fighter();
    let config = TacticsConfig {
        randomized: RadifySet::NONE,
        ..TacticsConfig::default()
    };
    let p = initial(0.0, 0.0, 25_000.0, 800.0, 0.0, 40_870.0);
    let q = initial(9_000.0, 4_000.0, 25_500.0, 750.0, 200.0, 40_870.0);
    let x = fly_from(
        &a,
        &[p, q],
        [1, 2],
        config,
        60.0,
        0.0625,
        Pipeline::ThreeCycle,
    )
    .unwrap();
    let y = fly_from(
        &a,
        &[q, p],
        [3, 4],
        config,
        60.0,
        0.0625,
        Pipeline::ThreeCycle,
    )
    .unwrap();
    assert_eq!(x.final_states[0], y.final_states[1]);
    assert_eq!(x.final_states[1], y.final_states[0]);
    assert_eq!(x.times[0], y.times[1]);
}

#[test]
fn same_seed_same_engagement() {
    let a = generic_fighter();
    let x = fly(&a, 5, 30.0, 0.0625, Pipeline::ThreeCycle).unwrap();
    let y = fly(&a, 5, 30.0, 0.0625, Pipeline::ThreeCycle).unwrap();
    assert_eq!(x.final_states, y.final_states);
    assert_eq!(x.times, y.times);
}

#[test]
fn regress_lowspeed_climb_recovers_instead_of_leaving_the_tables() {
    // Before the "recover" low-speed set, 26 of 40 seeds of this start climbed straight at
    // ~60° until Mach 0.2 (the edge of the data): the spec's set offers straight flight,
    // which the cell values preferred, and the printed feasibility test dropped the
    // nose-lowering pull once n_max < |cos θ_m|.
    let a = generic_fighter();
    for seed in 0..8 {
        let o = fly(&a, seed, 120.0, 0.0625, Pipeline::ThreeCycle).unwrap();
        assert_eq!(o.selected_turns_below_cos_theta, 0);
        assert!(o.load_factor_excess <= 1e-9);
    }
}

/// Run with `--ignored --nocapture` for the cost of a 120-s engagement (issue 11 item 7 target:
/// ≤ 5 ms at 1/16-s steps with decisions every second, dynamics included).
#[test]
#[ignore]
fn timing_120_s_engagement() {
    for name in ["generic-fighter", "f4e"] {
        let a = skyward_aircraft::catalog::load_aml_fighter(name).unwrap();
        let n = 40u32;
        let mut failed = Vec::new();
        let (mut tac, mut dynm) = (0.0, 0.0);
        let t0 = std::time::Instant::now();
        for seed in 0..n {
            match std::hint::black_box(fly(
                &a,
                u64::from(seed),
                120.0,
                0.0625,
                Pipeline::ThreeCycle,
            )) {
                Ok(o) => {
                    tac += o.tactics_s;
                    dynm += o.dynamics_s;
                }
                Err(e) => failed.push((seed, e)),
            }
        }
        let per = t0.elapsed().as_secs_f64() / f64::from(n);
        println!(
            "{name}: 120-s engagement, dt 1/16 s, decisions ~1 s: {:.3} ms wall (tactics {:.3} ms, dynamics {:.3} ms)",
            per * 1e3,
            tac / f64::from(n) * 1e3,
            dynm / f64::from(n) * 1e3
        );
        for (seed, e) in &failed {
            println!("  seed {seed}: {e}");
        }
    }
}

/// Random starts (altitude 5–35 kft, range 3–20 kft, any headings and bearing), 120 s each
/// on both bundled aircraft: every engagement stays inside the data and above the ground.
/// Before the pull-out check and the n_max nose-lowering pull, 9 of 100 starts on
/// `generic-fighter` and 5 of 100 on `f4e` stopped (ground impact, or Mach 0.2 after a
/// vertical climb). `--nocapture` prints any that stop.
#[test]
fn regress_random_starts_stay_in_the_envelope_and_above_the_ground() {
    use rand::Rng;
    for name in ["generic-fighter", "f4e"] {
        let a = skyward_aircraft::catalog::load_aml_fighter(name).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(2026);
        let mut stopped = 0;
        let n = 40;
        for k in 0..n {
            let alt = rng.random_range(5_000.0..35_000.0);
            let r = rng.random_range(3_000.0..20_000.0);
            let bearing: f64 = rng.random_range(0.0..360.0f64);
            let p = initial(
                0.0,
                0.0,
                alt,
                rng.random_range(500.0..900.0),
                rng.random_range(0.0..360.0),
                40_870.0,
            );
            let q = initial(
                r * bearing.to_radians().cos(),
                r * bearing.to_radians().sin(),
                alt + rng.random_range(-2_000.0..2_000.0),
                rng.random_range(500.0..900.0),
                rng.random_range(0.0..360.0),
                40_870.0,
            );
            let config = TacticsSettings::default().to_si();
            if let Err(e) = fly_from(
                &a,
                &[p, q],
                [k, k + 1000],
                config,
                120.0,
                0.0625,
                Pipeline::ThreeCycle,
            ) {
                stopped += 1;
                println!("{name} start {k} (alt {alt:.0} ft, range {r:.0} ft): {e}");
            }
        }
        println!("{name}: {stopped} of {n} random starts stopped");
        assert_eq!(stopped, 0, "{name}");
    }
}
