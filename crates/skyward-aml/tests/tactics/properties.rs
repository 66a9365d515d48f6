//! Properties of the decision logic over many decisions (spec §9.3, §13 layer 3):
//! feasibility, determinism for a fixed seed, the pipeline, mirror symmetry, no NaN.
//!
//! The harness flies both aircraft with a constant-speed kinematic stand-in for EQMOTT
//! (the chosen plane held, normal acceleration of §4.13), so the tactics can be exercised on
//! their own; the engagement dynamics proper are tested with the dynamics.

use super::common::{deg, ft, TestJet};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use skyward_aml::geometry::{plane_roll_rad, Kinematics, PathAngles};
use skyward_aml::tactics::predict::turn_normal_acceleration_m_s2;
use skyward_aml::tactics::radify::RadifySet;
use skyward_aml::tactics::settings::TacticsConfig;
use skyward_aml::tactics::thrtl::Throttle;
use skyward_aml::tactics::trynxt::{PresentManeuver, TrialKind};
use skyward_aml::tactics::{
    AircraftLimits, Decision, FlightCondition, OpponentState, OwnState, Pipeline, TacticalAircraft,
    Tactician,
};
use skyward_core::rotation::euler_from_dcm_body_from_ned;

/// A kinematic aircraft: position, velocity, the maneuver flown.
#[derive(Clone, Copy)]
struct Body {
    p: Vector3<f64>,
    v: Vector3<f64>,
    present: PresentManeuver,
    load_factor: f64,
}

impl Body {
    fn path(&self) -> PathAngles {
        PathAngles::of_velocity(&self.v, 0.0)
    }

    fn dcm(&self) -> nalgebra::Matrix3<f64> {
        let path = self.path();
        let roll = match self.present {
            PresentManeuver::StraightUpright => 0.0,
            PresentManeuver::StraightInverted => core::f64::consts::PI,
            PresentManeuver::Turn { normal_ned } => plane_roll_rad(&path, &normal_ned),
        };
        path.plane_dcm(roll)
    }

    fn kinematics(&self) -> Kinematics {
        Kinematics {
            position_ned_m: self.p,
            velocity_ned_m_s: self.v,
            dcm_body_from_ned: self.dcm(),
        }
    }

    fn condition(&self) -> FlightCondition {
        let h = -self.p.z;
        let air = skyward_atmos::us1976(h.clamp(0.0, 20_000.0), 0.0).unwrap();
        let v = self.v.norm();
        FlightCondition {
            mach: v / air.speed_of_sound_m_s,
            altitude_m: h,
            tas_m_s: v,
            qbar_pa: 0.5 * air.density_kg_m3 * v * v,
            weight_n: skyward_core::units::lbf_to_n(40_873.0),
        }
    }

    /// One step at constant speed in the held plane.
    fn advance(&mut self, dt: f64) {
        if let PresentManeuver::Turn { normal_ned } = self.present {
            let x = self.v / self.v.norm();
            let y = (normal_ned - normal_ned.dot(&x) * x).normalize();
            let z = x.cross(&y);
            let path = self.path();
            let rho = plane_roll_rad(&path, &y);
            let an = turn_normal_acceleration_m_s2(self.load_factor, path.path_rad, rho).max(0.0);
            let speed = self.v.norm();
            self.p += self.v * dt - 0.5 * an * z * dt * dt;
            self.v = (self.v - an * z * dt).normalize() * speed;
        } else {
            self.p += self.v * dt;
        }
    }

    fn install(&mut self, d: &Decision) {
        let m = d.command(Throttle::Afterburner, 1);
        self.present = PresentManeuver::of(&m);
        self.load_factor = d.chosen().trial.load_factor;
    }
}

fn own_state(b: &Body) -> OwnState {
    let k = b.kinematics();
    OwnState {
        kinematics: k,
        euler: euler_from_dcm_body_from_ned(&k.dcm_body_from_ned),
        condition: b.condition(),
        throttle: Throttle::Afterburner,
        present: b.present,
        blackout_level: None,
    }
}

fn opponent_state<'a>(b: &Body, limits: AircraftLimits, jet: &'a TestJet) -> OpponentState<'a> {
    let k = b.kinematics();
    OpponentState {
        kinematics: k,
        roll_rad: euler_from_dcm_body_from_ned(&k.dcm_body_from_ned).roll_rad,
        condition: b.condition(),
        limits,
        weapons: jet.weapons(),
    }
}

struct Run {
    decisions: Vec<(Decision, PathAngles)>,
    final_positions: [Vector3<f64>; 2],
}

/// Fly a 60-s engagement at dt = 1/16 s from a neutral-ish start; `mirror` reflects the
/// initial geometry about the vertical north plane (y → −y).
fn engagement(seed: u64, config: TacticsConfig, pipeline: Pipeline, mirror: bool) -> Run {
    let s = if mirror { -1.0 } else { 1.0 };
    let mut bodies = [
        Body {
            p: Vector3::new(0.0, 0.0, -ft(20_000.0)),
            v: Vector3::new(ft(800.0), 0.0, 0.0),
            present: PresentManeuver::StraightUpright,
            load_factor: 1.0,
        },
        Body {
            p: Vector3::new(ft(9_000.0), s * ft(6_000.0), -ft(21_000.0)),
            v: Vector3::new(ft(300.0), s * ft(-650.0), 0.0),
            present: PresentManeuver::StraightUpright,
            load_factor: 1.0,
        },
    ];
    let jet = TestJet::default();
    let dt = 0.0625;
    let mut tacticians = [
        Tactician::new(config, pipeline, dt, 0.0),
        Tactician::new(config, pipeline, dt, 0.0),
    ];
    let mut rngs = [
        ChaCha8Rng::seed_from_u64(seed),
        ChaCha8Rng::seed_from_u64(seed ^ 0x5eed),
    ];
    let mut decisions = Vec::new();
    for k in 0..960 {
        let t = f64::from(k) * dt;
        let snapshot = bodies;
        for i in 0..2 {
            let (own, opp) = (&snapshot[i], &snapshot[1 - i]);
            tacticians[i].observe(t, &opp.kinematics());
            let opp_limits = jet.limits(&opp.condition()).unwrap();
            let d = tacticians[i]
                .step(
                    t,
                    &own_state(own),
                    &opponent_state(opp, opp_limits, &jet),
                    &jet,
                    &mut rngs[i],
                )
                .unwrap();
            if let Some(d) = d {
                if i == 0 {
                    decisions.push((d, own.path()));
                }
                bodies[i].install(&d);
            }
        }
        for b in bodies.iter_mut() {
            b.advance(dt);
        }
    }
    Run {
        decisions,
        final_positions: [bodies[0].p, bodies[1].p],
    }
}

#[test]
fn no_turn_trial_below_cos_theta_and_decisions_are_finite() {
    // Spec §13 layer 3: feasibility (no selected turn with n < |cos θ_m|), over several seeds.
    let mut count = 0;
    for seed in 1..=6 {
        let run = engagement(seed, TacticsConfig::default(), Pipeline::ThreeCycle, false);
        for (d, path) in &run.decisions {
            count += 1;
            for o in d.outcomes() {
                if o.trial.kind == TrialKind::Turn {
                    assert!(o.trial.load_factor >= path.path_rad.cos().abs() - 1e-12);
                }
                assert!(o.ps_m_s.is_finite() && o.range_m.is_finite() && o.cell.value.is_finite());
                assert!(o.trial.load_factor <= d.n_max + 1e-12, "never above n_max");
            }
            let m = d.command(Throttle::Afterburner, 1);
            assert!(m.plane_normal.iter().all(|x| x.is_finite()));
            assert!((m.plane_normal.norm() - 1.0).abs() < 1e-9);
            assert!((0.0..=1.0).contains(&m.load_factor_ratio));
        }
        assert!(run
            .final_positions
            .iter()
            .all(|p| p.iter().all(|x| x.is_finite())));
    }
    // Decisions every 0.8–1.2 s for 60 s, both pipelines' delay included.
    assert!((6 * 50..=6 * 76).contains(&count), "{count}");
}

#[test]
fn fixed_seed_is_deterministic_and_seeds_differ() {
    let a = engagement(42, TacticsConfig::default(), Pipeline::ThreeCycle, false);
    let b = engagement(42, TacticsConfig::default(), Pipeline::ThreeCycle, false);
    let c = engagement(43, TacticsConfig::default(), Pipeline::ThreeCycle, false);
    assert_eq!(a.decisions.len(), b.decisions.len());
    for (x, y) in a.decisions.iter().zip(&b.decisions) {
        assert_eq!(x.0, y.0);
    }
    assert_eq!(a.final_positions, b.final_positions);
    assert_ne!(a.final_positions, c.final_positions);
}

#[test]
fn randomisation_off_draws_the_nominal_values() {
    let config = TacticsConfig {
        randomized: RadifySet::NONE,
        ..TacticsConfig::default()
    };
    let run = engagement(7, config, Pipeline::Immediate, false);
    for (d, _) in &run.decisions {
        assert_eq!(d.draws.decision_interval_s, 1.0);
        assert_eq!(d.draws.prediction_time_s, 3.0);
        assert_eq!(d.draws.first_trial_ratio, 0.5);
    }
    // Immediate decisions at t = 0, 1, 2, … exactly (1 s = 16 steps of 1/16 s).
    for (k, (d, _)) in run.decisions.iter().enumerate() {
        assert_eq!(d.t_s, k as f64);
    }
    // Same seed, other seed: nothing random is left.
    let other = engagement(8, config, Pipeline::Immediate, false);
    assert_eq!(run.final_positions, other.final_positions);
}

#[test]
fn mirror_geometry_mirrors_the_decisions() {
    // Spec §9.3 mirror symmetry (randomisation off): reflecting the start about the vertical
    // north plane reflects every chosen plane (ρ → −ρ) and keeps every cell value.
    let config = TacticsConfig {
        randomized: RadifySet::NONE,
        ..TacticsConfig::default()
    };
    let a = engagement(1, config, Pipeline::ThreeCycle, false);
    let b = engagement(1, config, Pipeline::ThreeCycle, true);
    assert_eq!(a.decisions.len(), b.decisions.len());
    for ((x, _), (y, _)) in a.decisions.iter().zip(&b.decisions) {
        assert_eq!(x.selected, y.selected);
        for (o, p) in x.outcomes().iter().zip(y.outcomes()) {
            assert_eq!(o.cell.number, p.cell.number);
            assert!((o.trial.load_factor - p.trial.load_factor).abs() < 1e-6);
            if o.trial.kind == TrialKind::Turn && o.trial.rho_rad.abs() < deg(179.0) {
                assert!(
                    (o.trial.rho_rad + p.trial.rho_rad).abs() < 1e-6,
                    "{} {}: {:?} / {:?}",
                    x.t_s,
                    o.trial.increments,
                    x.outcomes()
                        .iter()
                        .map(|o| o.trial.increments)
                        .collect::<Vec<_>>(),
                    y.outcomes()
                        .iter()
                        .map(|o| o.trial.increments)
                        .collect::<Vec<_>>()
                );
                assert_eq!(o.trial.increments, -p.trial.increments);
            }
        }
    }
    let (pa, pb) = (a.final_positions[0], b.final_positions[0]);
    assert!((pa.x - pb.x).abs() < 1e-3 && (pa.y + pb.y).abs() < 1e-3 && (pa.z - pb.z).abs() < 1e-3);
}

#[test]
fn three_cycle_pipeline_installs_two_cycles_after_immediate() {
    let jet = TestJet::default();
    let own = Body {
        p: Vector3::new(0.0, 0.0, -ft(15_000.0)),
        v: Vector3::new(ft(700.0), ft(100.0), 0.0),
        present: PresentManeuver::StraightUpright,
        load_factor: 1.0,
    };
    let opp = Body {
        p: Vector3::new(ft(8_000.0), ft(3_000.0), -ft(16_000.0)),
        v: Vector3::new(ft(-200.0), ft(600.0), 0.0),
        present: PresentManeuver::StraightUpright,
        load_factor: 1.0,
    };
    let lim = jet.limits(&opp.condition()).unwrap();
    let config = TacticsConfig::default();
    let mut fast = Tactician::new(config, Pipeline::Immediate, 0.0625, 0.0);
    let mut slow = Tactician::new(config, Pipeline::ThreeCycle, 0.0625, 0.0);
    let mut r1 = ChaCha8Rng::seed_from_u64(3);
    let mut r2 = ChaCha8Rng::seed_from_u64(3);
    let step = |t: &mut Tactician, r: &mut ChaCha8Rng, time: f64| {
        t.step(
            time,
            &own_state(&own),
            &opponent_state(&opp, lim, &jet),
            &jet,
            r,
        )
        .unwrap()
    };
    let d_fast = step(&mut fast, &mut r1, 0.0).expect("immediate decides at once");
    assert!(step(&mut slow, &mut r2, 0.0).is_none());
    assert!(step(&mut slow, &mut r2, 0.0625).is_none());
    let d_slow = step(&mut slow, &mut r2, 0.125).expect("stage 3");
    // The same state and draws give the same decision, stamped with stage 1's time.
    assert_eq!(d_fast, d_slow);
    assert_eq!(d_slow.t_s, 0.0);
    assert!(slow.next_decision_s() >= 0.8 && slow.next_decision_s() <= 1.2);
}

#[test]
fn radify_draws_come_in_the_documented_order_and_number() {
    // Spec §4.15 proposal: per decision DTPR, TIMEP, GLEVL, then per trial range, range rate,
    // deviation angle, its rate, energy difference: 3 + 5·NTRYT draws of one f64 (two 32-bit
    // words of the ChaCha stream each); with randomisation off, none.
    let jet = TestJet::default();
    let own = Body {
        p: Vector3::new(0.0, 0.0, -ft(15_000.0)),
        v: Vector3::new(ft(700.0), ft(100.0), 0.0),
        present: PresentManeuver::StraightUpright,
        load_factor: 1.0,
    };
    let opp = Body {
        p: Vector3::new(ft(8_000.0), ft(3_000.0), -ft(16_000.0)),
        v: Vector3::new(ft(-200.0), ft(600.0), 0.0),
        present: PresentManeuver::StraightUpright,
        load_factor: 1.0,
    };
    let lim = jet.limits(&opp.condition()).unwrap();
    for (config, per_trial) in [
        (TacticsConfig::default(), 5),
        (
            TacticsConfig {
                randomized: RadifySet::NONE,
                ..TacticsConfig::default()
            },
            0,
        ),
    ] {
        let mut t = Tactician::new(config, Pipeline::Immediate, 0.0625, 0.0);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let d = t
            .step(
                0.0,
                &own_state(&own),
                &opponent_state(&opp, lim, &jet),
                &jet,
                &mut rng,
            )
            .unwrap()
            .unwrap();
        let per_decision = if per_trial == 0 { 0 } else { 3 };
        let draws = per_decision + per_trial * d.outcomes().len() as u128;
        assert_eq!(
            rng.get_word_pos(),
            2 * draws,
            "{} trials",
            d.outcomes().len()
        );
    }
}
