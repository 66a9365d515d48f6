//! The engagement loop of [`super::run`] as a resumable state machine, one integration step
//! at a time, so that one aircraft's maneuver can come from outside (a learning agent, a
//! Gymnasium environment) while the AML tactician flies the other.
//!
//! Each step k splits in two:
//!
//! ```text
//! prepare   1 snapshot both aircraft, 2 RELGN and the closest approach at t_k (at k = steps:
//!             the final sample, Finished), MEINTL,
//!           4 both tacticians decide from that snapshot (the controlled side's decision is
//!             kept as advice, not installed)
//! advance   the controlled side's ExternalControl (install a maneuver, throttle),
//!           5–7 dynamics and sanity, 3 output, 8 THRTL for both, commit
//! ```
//!
//! [`super::run_engagement`] is this loop with no external control, so a run and a stepped
//! engagement are the same code. The controlled side's tactician keeps running as a shadow:
//! it draws from the run's one generator in `combat run`'s order (its decisions are the
//! agent's advice), so an agent that installs the advice when it is fresh, at THRTL's
//! throttle, flies `combat run`'s engagement bit for bit (tested). An agent that flies
//! otherwise changes the geometry, hence the number of trials evaluated and the draws each
//! tactician takes from the shared stream: the opponent's later draws differ from the run's,
//! but the engagement stays a function of the seed and the agent's actions.

use rand::Rng;
use skyward_aml::command::ManeuverCommand;
use skyward_aml::dynamics;
use skyward_aml::geometry::{relative_geometry, Kinematics, PreviousDeviation, RelativeGeometry};
use skyward_aml::state::FighterState;
use skyward_aml::tactics::meintl::EngagementTimes;
use skyward_aml::tactics::statet::CellState;
use skyward_aml::tactics::thrtl::{self, Throttle};
use skyward_aml::tactics::trynxt::PresentManeuver;
use skyward_aml::tactics::{FlightCondition, OpponentState, OwnState, TacticalAircraft, Tactician};
use skyward_aml::AmlError;
use skyward_core::rotation::EulerAngles;
use skyward_core::units::{m_to_ft, M_PER_FT};

use super::error::EngagementError;
use super::run::{sample, sanity, situation, trial_table, EngagementSample, Printout};
use super::setup::{EngagementSetup, SIDE_NAMES};
use super::summary::{EngagementSummary, SideSummary};
use crate::sink::{RunEnd, Sink};

/// Mutable state of one side during the run.
pub(super) struct Side {
    pub(super) state: FighterState,
    pub(super) tactician: Tactician,
    /// The command flown (its throttle is this step's).
    pub(super) command: ManeuverCommand,
    /// THRTL's throttle (latched on its own previous value).
    pub(super) throttle: Throttle,
    pub(super) times: EngagementTimes,
    pub(super) cell: Option<CellState>,
    pub(super) serial: u64,
    pub(super) first_weapon_s: Option<f64>,
    pub(super) fire: [bool; 3],
}

/// The same-step snapshot of one aircraft.
#[derive(Clone, Copy)]
pub(super) struct Snapshot {
    pub(super) kinematics: Kinematics,
    pub(super) euler: EulerAngles,
    pub(super) condition: FlightCondition,
}

fn snapshot(s: &FighterState, setup: &EngagementSetup) -> Result<Snapshot, AmlError> {
    Ok(Snapshot {
        kinematics: Kinematics::of(s),
        euler: s.euler(),
        condition: FlightCondition::of(s, &setup.dynamics.atmosphere)?,
    })
}

/// The geometry seen from aircraft 2 (its view first).
fn swapped(g: &RelativeGeometry) -> RelativeGeometry {
    RelativeGeometry {
        first: g.second,
        second: g.first,
        ..*g
    }
}

fn fail(i: usize, t_s: f64) -> impl Fn(AmlError) -> EngagementError {
    move |source| EngagementError::Aircraft {
        side: SIDE_NAMES[i],
        t_s,
        source,
    }
}

/// What the controlled side flies for one integration step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExternalControl {
    /// A maneuver to install at this step (it gets a new serial: the transition roll to its
    /// plane starts, spec §4.3 B); `None` keeps flying the installed one.
    pub install: Option<ManeuverCommand>,
    /// The throttle of this step.
    pub throttle: Throttle,
}

/// Where a stepped engagement stands after [`EngagementStepper::prepare`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Step k is prepared; call [`EngagementStepper::advance`].
    Ready,
    /// t_end is reached (the final sample is out).
    Finished,
}

/// The state of step k between prepare and advance.
#[derive(Clone, Copy)]
struct Prepared {
    t_s: f64,
    geo: RelativeGeometry,
    snap: [Snapshot; 2],
    /// Both sides' MEINTL times before this step's accumulation.
    times_before: [EngagementTimes; 2],
}

/// One engagement of an [`EngagementSetup`], stepped from outside (module docs). The setup
/// and the generator are passed to every call (the stepper owns only the run's state).
pub struct EngagementStepper {
    sides: [Side; 2],
    summary: EngagementSummary,
    previous: Option<PreviousDeviation>,
    k: u64,
    controlled: Option<usize>,
    prepared: Option<Prepared>,
    advice: ManeuverCommand,
    advice_fresh: bool,
    samples: usize,
}

impl EngagementStepper {
    /// The engagement at t_start, side `controlled` (0 attacker, 1 target; `None` or another
    /// index: both flown by their tacticians) taking [`ExternalControl`]s.
    pub fn new(setup: &EngagementSetup, controlled: Option<usize>) -> Self {
        let sides: [Side; 2] = std::array::from_fn(|i| {
            let s = &setup.sides[i];
            let mut state = FighterState::new(&s.initial);
            state.time_s = setup.t_start_s;
            Side {
                state,
                tactician: Tactician::new(s.tactics, setup.pipeline, setup.dt_s, setup.t_start_s),
                command: s.initial.command,
                throttle: s.initial.command.throttle,
                times: EngagementTimes::default(),
                cell: None,
                serial: 0,
                first_weapon_s: None,
                fire: [false; 3],
            }
        });
        let controlled = controlled.filter(|&i| i < 2);
        let advice = controlled.map_or_else(ManeuverCommand::default, |i| sides[i].command);
        Self {
            sides,
            summary: EngagementSummary {
                duration_s: 0.0,
                steps: 0,
                min_range_ft: f64::INFINITY,
                min_range_time_s: setup.t_start_s,
                decisions: 0,
                attacker: empty_side(),
                target: empty_side(),
            },
            previous: None,
            k: 0,
            controlled,
            prepared: None,
            advice,
            advice_fresh: false,
            samples: 0,
        }
    }

    /// Step k's first half (module docs): snapshot, geometry, decisions; at k = steps the
    /// final sample and [`Phase::Finished`]. Calling it again before
    /// [`Self::advance`] does nothing.
    ///
    /// # Errors
    /// An aircraft outside its data at the snapshot or in a decision.
    pub fn prepare<R: Rng, K: Sink<EngagementSample>, P: Sink<Printout>>(
        &mut self,
        setup: &EngagementSetup,
        rng: &mut R,
        samples: &mut K,
        printouts: &mut P,
    ) -> Result<Phase, EngagementError> {
        let (k, dt) = (self.k, setup.dt_s);
        if k > setup.steps {
            return Ok(Phase::Finished);
        }
        if self.prepared.is_some() {
            return Ok(Phase::Ready);
        }
        let t = setup.t_start_s + k as f64 * dt;
        let sides = &mut self.sides;
        let summary = &mut self.summary;
        // 1 snapshot.
        let snap = [
            snapshot(&sides[0].state, setup).map_err(fail(0, t))?,
            snapshot(&sides[1].state, setup).map_err(fail(1, t))?,
        ];
        // 2 RELGN on the current states (λ̇ over the last step).
        let geo = relative_geometry(
            &snap[0].kinematics,
            &snap[1].kinematics,
            self.previous.as_ref(),
        );
        self.previous = Some(PreviousDeviation {
            first_rad: geo.first.deviation_rad,
            second_rad: geo.second.deviation_rad,
            interval_s: dt,
        });
        let range_ft = geo.range_m / M_PER_FT;
        if range_ft < summary.min_range_ft {
            summary.min_range_ft = range_ft;
            summary.min_range_time_s = t;
        }
        if k == setup.steps {
            // The state at t_end: its last sample (EQMOTT's values of the last step).
            let s = sample(t, &geo, sides, &snap);
            self.samples += 1;
            let _ = samples.sample(&s);
            self.k += 1;
            return Ok(Phase::Finished);
        }
        let before = [sides[0].times, sides[1].times];
        let views = [geo, swapped(&geo)];
        for (i, side) in sides.iter_mut().enumerate() {
            let fire = side.times.accumulate(
                &views[i].first,
                geo.range_m,
                setup.sides[i].aircraft.weapons(),
                dt,
            );
            side.fire = fire.weapons;
            if fire.any() && side.first_weapon_s.is_none() {
                side.first_weapon_s = Some(t - setup.t_start_s);
            }
        }
        // 4 decisions, both from the same snapshot.
        self.advice_fresh = false;
        for i in 0..2 {
            let o = 1 - i;
            let own_ac = &setup.sides[i].aircraft;
            let opp_ac = &setup.sides[o].aircraft;
            let own_state = &sides[i].state;
            let own = OwnState {
                kinematics: snap[i].kinematics,
                euler: snap[i].euler,
                condition: snap[i].condition,
                throttle: sides[i].throttle,
                present: PresentManeuver::of(&own_state.command),
                blackout_level: own_state.blackout.enabled.then_some(own_state.blackout.k),
            };
            let opponent = OpponentState {
                kinematics: snap[o].kinematics,
                roll_rad: snap[o].euler.roll_rad,
                condition: snap[o].condition,
                limits: opp_ac.limits(&snap[o].condition).map_err(fail(o, t))?,
                weapons: opp_ac.weapons(),
            };
            let side = &mut sides[i];
            side.tactician.observe(t, &snap[o].kinematics);
            let decision = side
                .tactician
                .step(t, &own, &opponent, own_ac, rng)
                .map_err(fail(i, t))?;
            if let Some(d) = decision {
                side.cell = Some(d.chosen().cell);
                if self.controlled == Some(i) {
                    self.advice = d.command(side.throttle, 0);
                    self.advice_fresh = true;
                } else {
                    if d.keeps_installed() {
                        // A recovery holding its plane: same serial, only the load factor.
                        side.command.load_factor_ratio =
                            d.command(side.throttle, side.serial).load_factor_ratio;
                    } else {
                        side.serial += 1;
                        side.command = d.command(side.throttle, side.serial);
                    }
                    summary.decisions += 1;
                }
                if setup.print_trials {
                    let _ = printouts.sample(&Printout::Trials(trial_table(i, &d)));
                }
            }
        }
        self.prepared = Some(Prepared {
            t_s: t,
            geo,
            snap,
            times_before: before,
        });
        Ok(Phase::Ready)
    }

    /// Step k's second half (module docs): MEINTL, the controlled side's `control` (`None`:
    /// its tactician's fresh advice is installed, at THRTL's throttle, as in `combat run`),
    /// dynamics, output, THRTL. `Some(end)` when a sink asked to stop. Without a prepared
    /// step (not prepared, or finished) it does nothing.
    ///
    /// # Errors
    /// An aircraft outside its data, on the ground, or failing a sanity check; the stepper
    /// stays at step k (its summary is the run's to the last completed step).
    pub fn advance<K: Sink<EngagementSample>, P: Sink<Printout>>(
        &mut self,
        setup: &EngagementSetup,
        control: Option<ExternalControl>,
        samples: &mut K,
        printouts: &mut P,
    ) -> Result<Option<RunEnd>, EngagementError> {
        let Some(Prepared {
            t_s: t, geo, snap, ..
        }) = self.prepared
        else {
            return Ok(None);
        };
        let (k, dt) = (self.k, setup.dt_s);
        let views = [geo, swapped(&geo)];
        let external = control.is_some();
        if let Some(i) = self.controlled {
            let side = &mut self.sides[i];
            let (install, throttle) = match control {
                Some(c) => (c.install, c.throttle),
                None => (self.advice_fresh.then_some(self.advice), side.throttle),
            };
            if let Some(c) = install {
                side.serial += 1;
                side.command = c.with_serial(side.serial);
                self.summary.decisions += 1;
            }
            side.command.throttle = throttle;
            self.advice_fresh = false;
        }
        let sides = &mut self.sides;
        // 5–7 dynamics.
        let mut next = [sides[0].state, sides[1].state];
        for (i, n) in next.iter_mut().enumerate() {
            let ac = &setup.sides[i].aircraft;
            *n = dynamics::step(ac, &sides[i].state, &sides[i].command, &setup.dynamics, dt)
                .map_err(fail(i, t))?;
            sanity(ac, &sides[i].state, n, &snap[i]).map_err(fail(i, t))?;
        }
        // 3 output at t with EQMOTT's values at t.
        let mut end = None;
        if k % setup.plot_every_steps == 0 {
            let mut s = sample(t, &geo, sides, &snap);
            for (i, side) in s.sides.iter_mut().enumerate() {
                side.load_factor = next[i].readout.load_factor;
            }
            self.samples += 1;
            if samples.sample(&s).is_break() {
                end = Some(RunEnd::Stopped { t_s: t + dt });
            }
        }
        if end.is_none() {
            if k % setup.print_every_steps == 0 {
                let p = situation(setup, t, &geo, sides, &snap, &next).map_err(fail(0, t))?;
                let _ = printouts.sample(&p);
            }
            // 8 THRTL last.
            for (i, side) in sides.iter_mut().enumerate() {
                let path = (-snap[i].kinematics.velocity_ned_m_s.z)
                    .atan2(snap[i].kinematics.velocity_ned_m_s.xy().norm());
                side.throttle = thrtl::throttle(
                    &views[i],
                    path,
                    side.throttle,
                    setup.sides[i].tactics.throttle_latch,
                );
                // The agent's throttle stays until its next control.
                if !(external && self.controlled == Some(i)) {
                    side.command.throttle = side.throttle;
                }
            }
        }
        sides[0].state = next[0];
        sides[1].state = next[1];
        self.summary.steps = k + 1;
        self.summary.duration_s = (k + 1) as f64 * dt;
        self.k += 1;
        self.prepared = None;
        if end.is_none() && (samples.stop_requested() || printouts.stop_requested()) {
            end = Some(RunEnd::Stopped { t_s: t + dt });
        }
        Ok(end)
    }

    /// The summary to the last completed step, with each side's final altitude and Mach.
    pub fn summary(&self, setup: &EngagementSetup) -> EngagementSummary {
        let mut summary = self.summary.clone();
        for (i, out) in [&mut summary.attacker, &mut summary.target]
            .into_iter()
            .enumerate()
        {
            let s = &self.sides[i];
            out.offensive_time_s = s.times.offensive_s;
            out.weapon_time_s = s.times.weapon_s;
            out.first_weapon_time_s = s.first_weapon_s;
            out.final_altitude_ft = m_to_ft(s.state.altitude_m());
            out.final_mach = s.state.mach(&setup.dynamics.atmosphere).unwrap_or(f64::NAN);
        }
        if !summary.min_range_ft.is_finite() {
            summary.min_range_ft = 0.0;
        }
        summary
    }

    /// Samples handed to the sample sink.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The next step's index k (its time is t_start + k·dt).
    pub fn step_index(&self) -> u64 {
        self.k
    }

    /// The state of side `i` (0 attacker, 1 target).
    pub fn state(&self, i: usize) -> &FighterState {
        &self.sides[i].state
    }

    /// The command side `i` flies (its throttle: this step's).
    pub fn command(&self, i: usize) -> &ManeuverCommand {
        &self.sides[i].command
    }

    /// THRTL's throttle of side `i` for the prepared step.
    pub fn thrtl_throttle(&self, i: usize) -> Throttle {
        self.sides[i].throttle
    }

    /// Side `i`'s MEINTL times so far (s), the prepared step's included.
    pub fn times(&self, i: usize) -> &EngagementTimes {
        &self.sides[i].times
    }

    /// Side `i`'s MEINTL times of the steps advanced so far (s): [`Self::times`] without the
    /// prepared step's, so that differences between env steps sum to the summary's times.
    pub fn advanced_times(&self, i: usize) -> EngagementTimes {
        self.prepared
            .as_ref()
            .map_or(self.sides[i].times, |p| p.times_before[i])
    }

    /// The controlled side's tactician's latest choice (before its first decision: the
    /// initial command), at the throttle it was decided with, and whether it was decided at
    /// the prepared step.
    pub fn advice(&self) -> (ManeuverCommand, bool) {
        (self.advice, self.advice_fresh)
    }

    /// The prepared step's time (s), geometry (attacker's view first) and flight conditions,
    /// `None` when not prepared.
    pub fn prepared(&self) -> Option<(f64, &RelativeGeometry, [FlightCondition; 2])> {
        self.prepared
            .as_ref()
            .map(|p| (p.t_s, &p.geo, [p.snap[0].condition, p.snap[1].condition]))
    }
}

fn empty_side() -> SideSummary {
    SideSummary {
        offensive_time_s: 0.0,
        weapon_time_s: [0.0; 3],
        first_weapon_time_s: None,
        final_altitude_ft: 0.0,
        final_mach: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seed002::file::EngagementFile;
    use crate::seed002::run::run_engagement;
    use rand_chacha::ChaCha8Rng;
    use skyward_batch::rng_for_run;
    use std::path::Path;

    const OFFENSIVE: &str = include_str!("../../../../examples/combat/offensive.toml");

    fn setup(text: &str) -> EngagementSetup {
        let f = EngagementFile::parse(text, "engagement.toml").unwrap();
        EngagementSetup::new(&f, Path::new(".")).unwrap()
    }

    /// Flies `setup` with side `controlled` under `policy`, collecting samples and printouts.
    fn stepped(
        setup: &EngagementSetup,
        controlled: usize,
        mut policy: impl FnMut(&EngagementStepper) -> Option<ExternalControl>,
    ) -> (
        EngagementSummary,
        Result<RunEnd, EngagementError>,
        Vec<EngagementSample>,
        Vec<Printout>,
    ) {
        let mut rng: ChaCha8Rng = rng_for_run(setup.seed, 0);
        let (mut kept, mut prints) = (Vec::new(), Vec::new());
        let mut st = EngagementStepper::new(setup, Some(controlled));
        let outcome = loop {
            match st.prepare(setup, &mut rng, &mut kept, &mut prints) {
                Ok(Phase::Finished) => break Ok(RunEnd::Completed),
                Ok(Phase::Ready) => {}
                Err(e) => break Err(e),
            }
            let control = policy(&st);
            if let Err(e) = st.advance(setup, control, &mut kept, &mut prints) {
                break Err(e);
            }
        };
        (st.summary(setup), outcome, kept, prints)
    }

    #[test]
    fn replaying_the_tacticians_own_choices_flies_combat_runs_engagement_bit_for_bit() {
        let mut text = OFFENSIVE.replace("[run]\n", "[run]\nprint_trials = true\n");
        text.push('\n');
        let s = setup(&text);
        let (mut kept, mut prints) = (Vec::new(), Vec::new());
        let run = run_engagement(&s, &mut rng_for_run(s.seed, 0), &mut kept, &mut prints);
        assert!(matches!(run.outcome, Ok(RunEnd::Completed)));
        for controlled in 0..2 {
            // The agent installs the advice when it is fresh, at THRTL's throttle.
            let replay = |st: &EngagementStepper| {
                let (advice, fresh) = st.advice();
                Some(ExternalControl {
                    install: fresh.then_some(advice),
                    throttle: st.thrtl_throttle(controlled),
                })
            };
            let (summary, outcome, samples, printouts) = stepped(&s, controlled, replay);
            assert_eq!(summary, run.summary, "side {controlled}");
            assert!(matches!(outcome, Ok(RunEnd::Completed)));
            assert_eq!(samples, kept, "every sample equal, side {controlled}");
            assert_eq!(printouts, prints);
            // No control at all is the tactician's own flight, too.
            let (summary, _, samples, _) = stepped(&s, controlled, |_| None);
            assert_eq!((summary, samples), (run.summary.clone(), kept.clone()));
        }
        // 1920 steps, 1921 samples (the bundled example's 120 s at 1/16 s).
        assert_eq!((run.summary.steps, kept.len()), (1920, 1921));
    }

    #[test]
    fn an_agent_at_idle_loses_energy_every_step_and_its_flight_is_a_function_of_the_seed() {
        let mut text = OFFENSIVE.replace("[run]\n", "[run]\nprint_trials = true\nt_end_s = 20.0\n");
        text = text.replace("t_end_s = 120.0\n", "");
        let s = setup(&text);
        let (_, _, tactician_samples, _) = stepped(&s, 0, |_| None);
        // The agent holds straight and level at idle from the start.
        let idle = |st: &EngagementStepper| {
            Some(ExternalControl {
                install: (st.step_index() == 0)
                    .then(|| ManeuverCommand::straight(true, Throttle::Idle)),
                throttle: Throttle::Idle,
            })
        };
        let (summary, outcome, samples, prints) = stepped(&s, 0, idle);
        assert!(outcome.is_ok(), "{outcome:?}");
        assert_eq!(summary.steps, 320);
        assert_eq!(stepped(&s, 0, idle).2, samples);
        // Idle with the speed brakes out: T < D, so the energy height h + V²/2g falls at
        // every step (dE/dt = V(T − D)/W < 0), and ends well below the tactician's flight.
        let g = s.dynamics.gravity_m_s2;
        let energy = |x: &EngagementSample| {
            let v = x.sides[0].velocity_m_s;
            -x.sides[0].position_m[2] + (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / (2.0 * g)
        };
        assert!(samples.windows(2).all(|w| energy(&w[1]) < energy(&w[0])));
        let (e0, e1) = (energy(&samples[0]), energy(samples.last().unwrap()));
        let e_tactician = energy(tactician_samples.last().unwrap());
        assert!(e1 < e0 - 500.0, "{e0} → {e1} m");
        assert!(e1 < e_tactician - 500.0, "{e1} vs {e_tactician} m");
        assert!(samples.iter().all(|x| x.sides[0].throttle == 0));
        // One installed decision for the agent, and every one of the target's.
        let target = prints
            .iter()
            .filter(|p| matches!(p, Printout::Trials(t) if t.side == "TARGET"))
            .count();
        assert!(target >= 15, "{target}");
        assert_eq!(summary.decisions as usize, 1 + target);
    }

    #[test]
    fn a_full_pull_in_the_level_turn_plane_flies_the_maximum_permissible_load_factor() {
        let s = setup(OFFENSIVE);
        let mut st = EngagementStepper::new(&s, Some(0));
        let mut rng: ChaCha8Rng = rng_for_run(s.seed, 0);
        let v0 = st.state(0).velocity_m_s;
        let pull =
            ManeuverCommand::turn(&v0, 90f64.to_radians(), 1.0, Throttle::Afterburner).unwrap();
        for k in 0..48 {
            assert_eq!(
                st.prepare(&s, &mut rng, &mut (), &mut ()).unwrap(),
                Phase::Ready
            );
            let control = ExternalControl {
                install: (k == 0).then_some(pull),
                throttle: Throttle::Afterburner,
            };
            st.advance(&s, Some(control), &mut (), &mut ()).unwrap();
        }
        // After the transition roll (3 s at 1/16 s): n = 1·n_max(M, H), the table's value.
        let r = &st.state(0).readout;
        let ac = &s.sides[0].aircraft;
        let c = FlightCondition::of(st.state(0), &s.dynamics.atmosphere).unwrap();
        assert!(!st.state(0).in_transition());
        assert_eq!(r.load_factor, r.load_factor_max);
        let n_max = ac.limits(&c).unwrap().n_max;
        assert!(
            (r.load_factor_max - n_max).abs() < 0.05 * n_max,
            "{} vs {n_max}",
            r.load_factor_max
        );
        assert!(r.load_factor > 4.0, "{}", r.load_factor);
    }
}
