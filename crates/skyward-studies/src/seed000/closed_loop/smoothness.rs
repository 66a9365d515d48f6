//! The speed bug's steadiness over a closed-loop run: its largest change from one navigation
//! cycle to the next, where it happened, and the controller's decision points (issue 14).
//!
//! Fed every navigation cycle (3 Hz, not the output interval) by the runner, so the figure does
//! not depend on `output_interval_s`. Steps are CAS, m/s, with a Mach bug converted at the
//! current (measured) altitude ([`skyward_nav4d::smoothness::bug_step_cas_m_s`]). Memory is
//! bounded: at most [`MAX_DECISION_EVENTS`] decision events are kept.

use serde::Serialize;
use skyward_nav4d::controller::Guidance;
use skyward_nav4d::smoothness::{bug_step_cas_m_s, decision_point, DecisionPoint};

/// Decision events kept per run (a noisy position can cross a segment boundary more than once;
/// the first ones are what the charts mark).
pub const MAX_DECISION_EVENTS: usize = 16;

/// One cycle-to-cycle change of the speed bug.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CommandStep {
    /// Size of the change, m/s CAS (≥ 0).
    pub step_m_s: f64,
    /// Time of the cycle that made it, s.
    pub t_s: f64,
    /// True along-course distance to go then, m.
    pub distance_to_go_m: f64,
    /// The decision point crossed at that cycle, if any.
    pub decision: Option<DecisionPoint>,
}

/// A decision point of a run, for the charts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DecisionEvent {
    /// Which decision.
    pub decision: DecisionPoint,
    /// Time of the cycle, s.
    pub t_s: f64,
    /// True along-course distance to go, m.
    pub distance_to_go_m: f64,
    /// Commanded TAS after the decision, m/s.
    pub commanded_tas_m_s: f64,
    /// The bug's change at that cycle, m/s CAS.
    pub step_m_s: f64,
}

/// Running record of the bug's steps over a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CommandSmoothness {
    prev: Option<Guidance>,
    /// The largest step of the whole run (`None` before the second cycle).
    pub max: Option<CommandStep>,
    /// The largest step at a cycle that crossed no decision point.
    pub max_outside_decisions: Option<CommandStep>,
    /// The decision points crossed, in flight order (at most [`MAX_DECISION_EVENTS`]).
    pub decisions: Vec<DecisionEvent>,
    /// Navigation cycles seen.
    pub cycles: usize,
}

impl CommandSmoothness {
    /// Takes the guidance of the next navigation cycle, computed at `altitude_m` (the altitude
    /// given to the controller) with `distance_to_go_m` to go (true along-course), m.
    pub fn observe(&mut self, g: &Guidance, altitude_m: f64, distance_to_go_m: f64) {
        self.cycles += 1;
        let Some(prev) = self.prev.replace(*g) else {
            return;
        };
        let decision = decision_point(&prev, g);
        let step = CommandStep {
            step_m_s: bug_step_cas_m_s(prev.cockpit, g.cockpit, altitude_m),
            t_s: g.computed_at_s,
            distance_to_go_m,
            decision,
        };
        let larger = |best: &Option<CommandStep>| best.map_or(true, |b| step.step_m_s > b.step_m_s);
        if larger(&self.max) {
            self.max = Some(step);
        }
        match decision {
            None if larger(&self.max_outside_decisions) => {
                self.max_outside_decisions = Some(step);
            }
            Some(decision) if self.decisions.len() < MAX_DECISION_EVENTS => {
                self.decisions.push(DecisionEvent {
                    decision,
                    t_s: g.computed_at_s,
                    distance_to_go_m,
                    commanded_tas_m_s: g.commanded_tas_m_s,
                    step_m_s: step.step_m_s,
                });
            }
            _ => {}
        }
    }

    /// The largest step of the run, m/s CAS (0 for a run of a single cycle).
    pub fn max_step_m_s(&self) -> f64 {
        self.max.map_or(0.0, |s| s.step_m_s)
    }

    /// The largest step outside the decision points, m/s CAS.
    pub fn max_step_outside_decisions_m_s(&self) -> f64 {
        self.max_outside_decisions.map_or(0.0, |s| s.step_m_s)
    }
}
