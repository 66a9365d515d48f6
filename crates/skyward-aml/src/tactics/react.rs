//! The decision: per-trial evaluation, selection with the tie rule (REACT, spec aml-combat
//! §4.16, §5.2–§5.3), and the pipeline that spreads a decision over three integration cycles
//! or runs it at once (§5.1).
//!
//! [`decide`] is pure: own state, opponent observation, the opponent's extrapolated state and
//! this decision's draws in; a [`Decision`] out (the chosen maneuver, the trial table for the
//! Figure 13 printout and each trial's STATET answers for Figure 12). [`Tactician`] is the thin
//! stateful wrapper a simulator steps: it keeps the opponent history, the next decision time
//! and the pipeline stage. Nothing here allocates after construction.

use super::aircraft::TacticalAircraft;
use super::energy::{specific_energy_m, specific_excess_power_m_s};
use super::extrt::{extrapolate, Extrapolated, OpponentHistory};
use super::predict::{predict_straight, predict_turn, turn_normal_acceleration_m_s2};
use super::radify::RadifyCode;
use super::settings::TacticsConfig;
use super::statet::{evaluate, CellState, QuestionInputs, SideParams, SideView};
use super::thrtl::Throttle;
use super::trynxt::{
    dive_recovery_set, pullout_altitude_loss_m, set_up_trials, BlackoutCheck, Trial, TrialClass,
    TrialInputs, TrialKind, MAX_TRIALS,
};
pub use super::view::{OpponentState, OwnState};
use crate::command::{ManeuverCommand, SpeedBrake};
use crate::geometry::{
    relative_geometry, Kinematics, PathAngles, PreviousDeviation, RelativeGeometry,
};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// The draws of one decision (RADIFY DTPR, TIMEP, GLEVL, in this order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DecisionDraws {
    /// Decision interval until the next decision, s.
    pub decision_interval_s: f64,
    /// Prediction time T_p, s.
    pub prediction_time_s: f64,
    /// First trial's load-factor ratio.
    pub first_trial_ratio: f64,
}

impl DecisionDraws {
    /// Draw DTPR ×U(0.8, 1.2), TIMEP ×U(0.8, 1.2) and GLEVL ∈ the settings' range (nominal
    /// = its upper end) for the codes enabled in `c` (Table I; spec §4.15 draw order).
    pub fn draw<R: Rng + ?Sized>(c: &TacticsConfig, rng: &mut R) -> Self {
        let r = c.randomized;
        let (lo, hi) = c.first_trial_lf_ratio;
        Self {
            decision_interval_s: r.scale(RadifyCode::Dtpr, c.decision_interval_s, 0.8, 1.2, rng),
            prediction_time_s: r.scale(RadifyCode::Timep, c.prediction_time_s, 0.8, 1.2, rng),
            first_trial_ratio: r.radify(RadifyCode::Glevl, hi, lo, hi, rng),
        }
    }
}

/// One evaluated trial (a row of Figure 13's two tables).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialOutcome {
    /// The trial.
    pub trial: Trial,
    /// Specific excess power at the trial's load factor, m/s (`P SUB S`).
    pub ps_m_s: f64,
    /// Predicted geometry (own predicted state vs. the opponent's extrapolated one),
    /// unperturbed.
    pub geometry: RelativeGeometry,
    /// Range as STATET used it (RANG-randomised), m (`RANGE`).
    pub range_m: f64,
    /// Range rate as STATET used it, m/s (`RATE`).
    pub range_rate_m_s: f64,
    /// STATET's answers, cell number and value.
    pub cell: CellState,
    /// With the pull-out check on: the predicted state is diving where a pull-out at n_max
    /// (after the delay) would bottom out below the margin; such a trial is not selected
    /// while another is left.
    pub ground_risk: bool,
}

/// A decision: the trial table, the choice and what led to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// Time of the decision's first stage, s.
    pub t_s: f64,
    /// The draws.
    pub draws: DecisionDraws,
    /// The opponent's extrapolated state.
    pub opponent: Extrapolated,
    /// Class of the trial set.
    pub class: TrialClass,
    /// Priority trial index (`KROTST` − 1).
    pub priority: usize,
    /// ρ_s, rad (`ROTST`).
    pub rho_s_rad: f64,
    /// Own n_max at the decision, g.
    pub n_max: f64,
    /// The opponent's y coordinate in own body axes at the decision, m (picks the roll
    /// direction of a 180° bank change, spec §4.3 B.3).
    pub opponent_body_y_m: f64,
    outcomes: [TrialOutcome; MAX_TRIALS],
    len: usize,
    /// Index of the selected trial.
    pub selected: usize,
}

impl Decision {
    /// The evaluated trials (`NTRYT` rows).
    pub fn outcomes(&self) -> &[TrialOutcome] {
        &self.outcomes[..self.len]
    }

    /// The selected trial.
    pub fn chosen(&self) -> &TrialOutcome {
        &self.outcomes[self.selected]
    }

    /// `true` when the chosen trial keeps the installed turn (a recovery holding its plane):
    /// the runner then passes the command on with the installed serial, so no new transition
    /// roll starts, and only the load-factor ratio changes.
    pub fn keeps_installed(&self) -> bool {
        self.chosen().trial.held
    }

    /// The chosen maneuver as the command the dynamics fly, at `throttle` (THRTL's) and with
    /// `serial` (a new serial installs it, spec §4.3 B). The load-factor ratio is n/n_max of
    /// the decision (the dynamics re-evaluate n = ratio·n_max every step).
    pub fn command(&self, throttle: Throttle, serial: u64) -> ManeuverCommand {
        let t = self.chosen().trial;
        let ratio = if self.n_max > 0.0 {
            t.load_factor / self.n_max
        } else {
            0.0
        };
        ManeuverCommand {
            kind: t.kind,
            rho_rad: t.rho_rad,
            rho_increments: t.increments,
            plane_normal: t.normal_ned,
            load_factor_ratio: ratio.clamp(0.0, 1.0),
            throttle,
            speed_brake: SpeedBrake::AtIdle,
            opponent_body_y_m: self.opponent_body_y_m,
            serial,
        }
    }
}

/// The tactical situation of the current geometry (Figure 12 with `situation_state =
/// "current"`, spec §8.2): RELGN between the two observed states (deviation rates from
/// `previous`), then STATET without randomisation, the own energy projected with its present
/// energy rate `own_energy_rate_m_s` over `prediction_time_s`.
///
/// # Errors
/// A limit lookup of the own aircraft outside its data.
pub fn current_situation<A: TacticalAircraft>(
    own: &OwnState,
    opponent: &OpponentState,
    previous: Option<&PreviousDeviation>,
    own_energy_rate_m_s: f64,
    prediction_time_s: f64,
    aircraft: &A,
    c: &TacticsConfig,
) -> Result<(RelativeGeometry, CellState), A::Error> {
    let geometry = relative_geometry(&own.kinematics, &opponent.kinematics, previous);
    let limits = aircraft.limits(&own.condition)?;
    let own_p = SideParams {
        tas_m_s: own.condition.tas_m_s,
        n_max: limits.n_max,
        n_sustained: limits.n_sustained,
        weapons: aircraft.weapons(),
    };
    let opp_p = SideParams {
        tas_m_s: opponent.condition.tas_m_s,
        n_max: opponent.limits.n_max,
        n_sustained: opponent.limits.n_sustained,
        weapons: opponent.weapons,
    };
    let e_own = specific_energy_m(own.condition.altitude_m, own.condition.tas_m_s);
    let e_opp = specific_energy_m(opponent.condition.altitude_m, opponent.condition.tas_m_s);
    let x = QuestionInputs::from_geometry(
        &geometry,
        &own_p,
        &opp_p,
        e_opp - (e_own + own_energy_rate_m_s * prediction_time_s),
        prediction_time_s,
    );
    Ok((geometry, evaluate(&x, &c.questions, &c.weights)))
}

/// Selection (spec §5.3): the highest cell value; among several at the top value the
/// priority trial `KROTST` if it is one of them, else the lowest index.
pub fn select(values: impl Iterator<Item = f64> + Clone, priority: usize) -> usize {
    let best = values.clone().fold(f64::NEG_INFINITY, f64::max);
    let mut first = None;
    for (i, v) in values.enumerate() {
        if v == best {
            if i == priority {
                return i;
            }
            first.get_or_insert(i);
        }
    }
    first.unwrap_or(0)
}

/// Stages 2 and 3 of a decision (spec §5.2–§5.3): TRYNXT, then for each trial P_s, the
/// prediction (PRESR/PRETNW), RELGN against the opponent's extrapolated state, RADIFY
/// (RANG range, RANG rate, LOS angle, LOS rate, ENOP) and STATET; then the selection.
#[allow(clippy::too_many_arguments)]
pub fn decide<A: TacticalAircraft, R: Rng + ?Sized>(
    t_s: f64,
    own: &OwnState,
    opponent: &OpponentState,
    extrapolated: &Extrapolated,
    draws: &DecisionDraws,
    aircraft: &A,
    c: &TacticsConfig,
    rng: &mut R,
) -> Result<Decision, A::Error> {
    let k = &own.kinematics;
    let path = PathAngles::of_velocity(&k.velocity_ned_m_s, own.euler.yaw_rad);
    let limits = aircraft.limits(&own.condition)?;
    let ext = &extrapolated.kinematics;
    let set = set_up_trials(
        &TrialInputs {
            velocity_ned_m_s: k.velocity_ned_m_s,
            path,
            body_roll_rad: own.euler.roll_rad,
            present: own.present,
            to_opponent_ned_m: ext.position_ned_m - k.position_ned_m,
            limits,
            mach: own.condition.mach,
            altitude_m: own.condition.altitude_m,
            first_trial_ratio: draws.first_trial_ratio,
            blackout: own.blackout_level.map(|level| BlackoutCheck {
                level,
                decision_interval_s: draws.decision_interval_s,
            }),
        },
        c,
    );
    let tp = draws.prediction_time_s;
    // λ_old = the current deviation angles, ΔT = T_p (spec §4.17 `[DESIGN PROPOSAL]`).
    let now = relative_geometry(k, &opponent.kinematics, None);
    let previous = PreviousDeviation {
        first_rad: now.first.deviation_rad,
        second_rad: now.second.deviation_rad,
        interval_s: tp,
    };
    let own_params = SideParams {
        tas_m_s: own.condition.tas_m_s,
        n_max: limits.n_max,
        n_sustained: limits.n_sustained,
        weapons: aircraft.weapons(),
    };
    let opp_params = SideParams {
        tas_m_s: ext.velocity_ned_m_s.norm(),
        n_max: opponent.limits.n_max,
        n_sustained: opponent.limits.n_sustained,
        weapons: opponent.weapons,
    };
    let e_own = specific_energy_m(own.condition.altitude_m, own.condition.tas_m_s);
    let e_opp = specific_energy_m(opponent.condition.altitude_m, opponent.condition.tas_m_s);
    let r = c.randomized;

    // Thrust is the same for every trial; trials at the same load factor (n_max) share a drag.
    let thrust_n = aircraft.thrust_n(&own.condition, own.throttle)?;
    let mut last_drag = (f64::NAN, 0.0);
    let mut eval = |trial: &Trial| -> Result<TrialOutcome, A::Error> {
        if trial.load_factor.to_bits() != last_drag.0.to_bits() {
            last_drag = (
                trial.load_factor,
                aircraft.drag_n(&own.condition, trial.load_factor, own.throttle)?,
            );
        }
        let ps = specific_excess_power_m_s(
            own.condition.tas_m_s,
            thrust_n,
            last_drag.1,
            own.condition.weight_n,
        );
        let predicted = match trial.kind {
            TrialKind::StraightUpright | TrialKind::StraightInverted => predict_straight(
                &k.position_ned_m,
                &k.velocity_ned_m_s,
                &path,
                trial.kind == TrialKind::StraightInverted,
                tp,
            ),
            TrialKind::Turn => predict_turn(
                &k.position_ned_m,
                &k.velocity_ned_m_s,
                &path,
                trial.rho_rad,
                turn_normal_acceleration_m_s2(trial.load_factor, path.path_rad, trial.rho_rad),
                tp,
            ),
        };
        let ground_risk = pullout_short(&predicted, limits.n_max, c);
        let geometry = relative_geometry(&predicted, ext, Some(&previous));
        let mut x = QuestionInputs::from_geometry(&geometry, &own_params, &opp_params, 0.0, tp);
        x.range_m = r.scale(RadifyCode::Rang, geometry.range_m, 0.9, 1.1, rng);
        x.range_rate_m_s = r.scale(RadifyCode::Rang, geometry.range_rate_m_s, 0.9, 1.1, rng);
        x.own = SideView {
            deviation_rad: r.scale(RadifyCode::Los, geometry.first.deviation_rad, 0.9, 1.1, rng),
            deviation_rate_rad_s: r.scale(
                RadifyCode::Los,
                geometry.first.deviation_rate_rad_s,
                0.9,
                1.1,
                rng,
            ),
            ..x.own
        };
        x.energy_difference_m = r.scale(RadifyCode::Enop, e_opp - (e_own + ps * tp), 0.9, 1.1, rng);
        Ok(TrialOutcome {
            trial: *trial,
            ps_m_s: ps,
            geometry,
            range_m: x.range_m,
            range_rate_m_s: x.range_rate_m_s,
            cell: evaluate(&x, &c.questions, &c.weights),
            ground_risk,
        })
    };
    // TRYNXT always returns at least one trial (a straight one when nothing else is feasible).
    let mut set = set;
    let mut outcomes = [eval(&set.trials()[0])?; MAX_TRIALS];
    let mut len = set.trials().len();
    for (slot, trial) in outcomes[1..len].iter_mut().zip(&set.trials()[1..]) {
        *slot = eval(trial)?;
    }
    // Pull-out check on the predicted states (Skyward's addition): when every standard trial
    // ends where a pull-out could not bottom out above the margin, fly the dive recovery now.
    if set.class == TrialClass::Standard && outcomes[..len].iter().all(|o| o.ground_risk) {
        set = dive_recovery_set(
            &path,
            limits.n_max,
            set.rho_s_rad,
            &own.present,
            &c.recovery,
        );
        outcomes[0] = eval(&set.trials()[0])?;
        len = 1;
    }
    // Trials with a ground risk are chosen only when nothing else is left.
    let any_safe = outcomes[..len].iter().any(|o| !o.ground_risk);
    let selected = select(
        outcomes[..len].iter().map(|o| {
            if o.ground_risk && any_safe {
                f64::NEG_INFINITY
            } else {
                o.cell.value
            }
        }),
        set.priority,
    );
    Ok(Decision {
        t_s,
        draws: *draws,
        opponent: *extrapolated,
        class: set.class,
        priority: set.priority,
        rho_s_rad: set.rho_s_rad,
        n_max: limits.n_max,
        opponent_body_y_m: now.first.other_in_body_m.y,
        outcomes,
        len,
        selected,
    })
}

/// The pull-out check of a (predicted) state: diving, and a pull-out at `n_max` after the
/// configured delay would bottom out below the margin (`[*.recovery] pullout_*`).
fn pullout_short(k: &Kinematics, n_max: f64, c: &TacticsConfig) -> bool {
    c.recovery.pullout.is_some_and(|(delay_s, margin_m)| {
        let path = PathAngles::of_velocity(&k.velocity_ned_m_s, 0.0);
        let dive = -path.path_rad;
        dive > 0.0
            && -k.position_ned_m.z
                - pullout_altitude_loss_m(k.velocity_ned_m_s.norm(), dive, n_max, delay_s)
                < margin_m
    })
}

/// How a decision is spread over integration cycles (spec §5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pipeline {
    /// Cycle 1 extrapolates, cycle 2 sets up and evaluates the trials, cycle 3 selects and
    /// installs the command (the source's real-time scheme).
    #[default]
    ThreeCycle,
    /// All stages in one cycle (unit tests, learning agents).
    Immediate,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Stage {
    Waiting,
    Extrapolated {
        t_s: f64,
        draws: DecisionDraws,
        ext: Extrapolated,
    },
    /// Evaluated; the decision waits in `Tactician::evaluated`.
    Evaluated,
}

/// One aircraft's decision maker across steps: opponent history, schedule and pipeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Tactician {
    config: TacticsConfig,
    pipeline: Pipeline,
    history: OpponentHistory,
    next_decision_s: f64,
    stage: Stage,
    evaluated: Option<Decision>,
}

impl Tactician {
    /// A tactician for steps of `dt_s`, deciding first at `first_decision_s` (the history
    /// is sized for the largest randomised spacing, allocated once here).
    pub fn new(
        config: TacticsConfig,
        pipeline: Pipeline,
        dt_s: f64,
        first_decision_s: f64,
    ) -> Self {
        let spacing = config
            .extrapolation_dt_s
            .unwrap_or(1.2 * config.prediction_time_s);
        Self {
            config,
            pipeline,
            history: OpponentHistory::with_capacity(OpponentHistory::capacity_for(spacing, dt_s)),
            next_decision_s: first_decision_s,
            stage: Stage::Waiting,
            evaluated: None,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &TacticsConfig {
        &self.config
    }

    /// Time of the next decision, s.
    pub fn next_decision_s(&self) -> f64 {
        self.next_decision_s
    }

    /// `true` when [`Self::step`] at `t_s` will use its state arguments (a decision stage is
    /// due or under way): a simulator can skip building [`OwnState`]/[`OpponentState`] (their
    /// atmosphere and table look-ups) on the other steps.
    pub fn needs_input(&self, t_s: f64) -> bool {
        !matches!(self.stage, Stage::Waiting) || t_s >= self.next_decision_s
    }

    /// Record the opponent's observed position (call once per step, before [`Self::step`]).
    pub fn observe(&mut self, t_s: f64, opponent: &Kinematics) {
        self.history
            .push(t_s, opponent.position_ned_m, opponent.velocity_ned_m_s);
    }

    /// Advance the pipeline by one integration cycle at `t_s`; returns the decision in the
    /// cycle its command is to be installed (stage 3, or the same cycle when immediate).
    pub fn step<A: TacticalAircraft, R: Rng + ?Sized>(
        &mut self,
        t_s: f64,
        own: &OwnState,
        opponent: &OpponentState,
        aircraft: &A,
        rng: &mut R,
    ) -> Result<Option<Decision>, A::Error> {
        match self.stage {
            Stage::Waiting => {
                if t_s < self.next_decision_s {
                    return Ok(None);
                }
                let draws = DecisionDraws::draw(&self.config, rng);
                self.next_decision_s = t_s + draws.decision_interval_s;
                let spacing = self
                    .config
                    .extrapolation_dt_s
                    .unwrap_or(draws.prediction_time_s);
                let p0 = opponent.kinematics.position_ned_m;
                let at = |dt: f64| {
                    self.history
                        .position_at(t_s - dt)
                        .unwrap_or(p0 - dt * opponent.kinematics.velocity_ned_m_s)
                };
                let ext = extrapolate(
                    &p0,
                    &at(spacing),
                    &at(2.0 * spacing),
                    spacing,
                    draws.prediction_time_s,
                    opponent.roll_rad,
                );
                if self.pipeline == Pipeline::Immediate {
                    return decide(
                        t_s,
                        own,
                        opponent,
                        &ext,
                        &draws,
                        aircraft,
                        &self.config,
                        rng,
                    )
                    .map(Some);
                }
                self.stage = Stage::Extrapolated { t_s, draws, ext };
                Ok(None)
            }
            Stage::Extrapolated {
                t_s: t0,
                draws,
                ext,
            } => {
                let d = decide(t0, own, opponent, &ext, &draws, aircraft, &self.config, rng)?;
                self.evaluated = Some(d);
                self.stage = Stage::Evaluated;
                Ok(None)
            }
            Stage::Evaluated => {
                self.stage = Stage::Waiting;
                Ok(self.evaluated.take())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tie_rule_prefers_the_priority_trial_else_the_lowest_index() {
        // Figure 13: values 11, 9, 10, 10, 9, 11 with KROTST = 6 → trial 6.
        let v = [11.0, 9.0, 10.0, 10.0, 9.0, 11.0];
        assert_eq!(select(v.iter().copied(), 5), 5);
        // KROTST not among the tied trials: the lowest index.
        assert_eq!(select(v.iter().copied(), 2), 0);
        assert_eq!(select([3.0, 7.0, 7.0].iter().copied(), 0), 1);
    }
}
