//! `skyward._skyward.CombatStepper`: the engine of `skyward.combat.AmlEnv` (the Gymnasium
//! environment lives in `python/skyward/combat_env.py`).
//!
//! One engagement file, one side under the agent's control: each `step(action)` installs the
//! action's maneuver (or holds the installed one), flies `steps_per_action` integration steps
//! of the engagement's loop ([`EngagementStepper`], the same code as `combat run`) with the
//! AML tactician flying the other side, and returns the observation and the step's reward
//! terms. The generator of episode `i` after `reset(seed)` is `combat batch --seed seed`'s
//! run `i` (`rng_for_run(seed, i)`), so the first episode without a seed is `combat run`'s.
//!
//! Action (SI): `[rho_rad, load_factor_ratio, throttle]` — the maneuver plane's rotation ρ
//! about the velocity (0 pull-up plane, +π/2 level right turn, spec §2.4), the commanded load
//! factor as a fraction of n_max(M, H) (the dynamics re-evaluate n = ratio·n_max every step;
//! 0 is straight flight, upright for |ρ| ≤ π/2, else inverted), the throttle (rounded to 0
//! idle, 1 military, 2 afterburner). Values are clamped to those ranges. A (ρ, ratio) equal to
//! the previous step's keeps the installed maneuver (no new transition roll); the first action
//! of an episode always installs its own.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use skyward_aml::command::{ManeuverCommand, ManeuverKind, Throttle};
use skyward_aml::geometry::{relative_geometry, Kinematics};
use skyward_aml::tactics::{FlightCondition, TacticalAircraft};
use skyward_batch::{rng_for_run, ChaCha8Rng};
use skyward_cli::error::CliError;
use skyward_core::units::M_PER_FT;
use skyward_studies::seed002::file::EngagementFile;
use skyward_studies::seed002::{
    EngagementError, EngagementSetup, EngagementStepper, ExternalControl, Phase,
};

use crate::{json_text, py_err, DataError, Source};

/// Length of the observation vector.
const OBSERVATION_LEN: usize = 34;

/// The names of the observation's components, in order, with their units.
const OBSERVATION_NAMES: [&str; OBSERVATION_LEN] = [
    "own_altitude_m",
    "own_tas_m_s",
    "own_mach",
    "own_roll_rad",
    "own_pitch_rad",
    "own_yaw_rad",
    "own_flight_path_rad",
    "own_load_factor_g",
    "own_load_factor_max_g",
    "own_load_factor_sustained_g",
    "own_energy_height_m",
    "own_energy_rate_m_s",
    "own_throttle",
    "opponent_altitude_m",
    "opponent_tas_m_s",
    "opponent_mach",
    "opponent_roll_rad",
    "opponent_pitch_rad",
    "opponent_yaw_rad",
    "relative_north_m",
    "relative_east_m",
    "relative_down_m",
    "relative_v_north_m_s",
    "relative_v_east_m_s",
    "relative_v_down_m_s",
    "range_m",
    "range_rate_m_s",
    "own_deviation_rad",
    "own_angle_off_rad",
    "opponent_deviation_rad",
    "opponent_angle_off_rad",
    "time_s",
    "own_offensive",
    "opponent_offensive",
];

/// How an episode stands after a call.
#[derive(Debug, Clone, PartialEq)]
enum Status {
    Running,
    /// t_end reached.
    Truncated,
    /// The run failed (ground, an aircraft outside its data, a sanity check): the message.
    Terminated(String),
}

/// A steppable engagement for the Gymnasium environment (module docs).
#[pyclass(module = "skyward._skyward")]
pub struct CombatStepper {
    setup: EngagementSetup,
    stepper: EngagementStepper,
    rng: ChaCha8Rng,
    controlled: usize,
    steps_per_action: u64,
    /// The installed (ρ, ratio) of the controlled side's last action.
    held: (f64, f64),
    status: Status,
    last_observation: Vec<f64>,
    seed: u64,
    /// The episode's run index in the generator `seed` (`combat run --run`).
    run: usize,
}

fn load_setup(src: &Source) -> Result<EngagementSetup, CliError> {
    let file = src
        .read(EngagementFile::load, EngagementFile::parse)
        .map_err(EngagementError::from)?;
    Ok(EngagementSetup::new(&file, src.dir())?)
}

/// The action `[ρ, ratio, throttle]` of a command (straight flight: ratio 0, ρ 0 or π).
fn action_of(c: &ManeuverCommand) -> [f64; 3] {
    let (rho, ratio) = match c.kind {
        ManeuverKind::Turn => (c.rho_rad, c.load_factor_ratio),
        ManeuverKind::StraightUpright => (0.0, 0.0),
        ManeuverKind::StraightInverted => (PI, 0.0),
    };
    [rho, ratio, f64::from(c.throttle.position())]
}

fn throttle_of(x: f64) -> Throttle {
    match x.round() {
        v if v <= 0.0 => Throttle::Idle,
        v if v < 2.0 => Throttle::Military,
        _ => Throttle::Afterburner,
    }
}

/// The command of `(ρ, ratio)` at the velocity `v` (earth axes) and `throttle`.
fn command_of(rho: f64, ratio: f64, v: &Vector3<f64>, throttle: Throttle) -> ManeuverCommand {
    if ratio > 0.0 {
        if let Some(c) = ManeuverCommand::turn(v, rho, ratio, throttle) {
            return c;
        }
    }
    ManeuverCommand::straight(rho.abs() <= FRAC_PI_2, throttle)
}

impl CombatStepper {
    fn fresh(&mut self, seed: u64, run: usize) -> PyResult<()> {
        let c = self.controlled;
        self.stepper = EngagementStepper::new(&self.setup, Some(c));
        self.rng = rng_for_run(seed, run);
        self.seed = seed;
        self.run = run;
        // Nothing held: the first action installs its maneuver, replacing the file's.
        self.held = (f64::NAN, f64::NAN);
        self.status = Status::Running;
        self.last_observation = Vec::new();
        self.prepare();
        if let Status::Terminated(m) = &self.status {
            return Err(DataError::new_err(format!(
                "the engagement cannot start: {m}"
            )));
        }
        self.last_observation = self.observe()?;
        Ok(())
    }

    /// Prepares the next step, recording how the episode ends.
    fn prepare(&mut self) {
        match self
            .stepper
            .prepare(&self.setup, &mut self.rng, &mut (), &mut ())
        {
            Ok(Phase::Ready) => {}
            Ok(Phase::Finished) => self.status = Status::Truncated,
            Err(e) => self.status = Status::Terminated(e.to_string()),
        }
    }

    /// The observation of the current states (names in [`OBSERVATION_NAMES`]).
    fn observe(&self) -> PyResult<Vec<f64>> {
        let (c, o) = (self.controlled, 1 - self.controlled);
        let atm = &self.setup.dynamics.atmosphere;
        let (own, opp) = (self.stepper.state(c), self.stepper.state(o));
        let cond = |s| FlightCondition::of(s, atm).map_err(|e| DataError::new_err(e.to_string()));
        let (oc, pc) = (cond(own)?, cond(opp)?);
        let (ke, kp) = (Kinematics::of(own), Kinematics::of(opp));
        let geo = relative_geometry(&ke, &kp, None);
        let (mine, theirs) = (geo.first, geo.second);
        let (ee, ep) = (own.euler(), opp.euler());
        let v = own.velocity_m_s;
        let ac = &self.setup.sides[c].aircraft;
        let g = self.setup.dynamics.gravity_m_s2;
        // The tables at the current state (outside its data: the last step's n_max, and 0).
        let (n_max, n_sustained) = ac
            .limits(&oc)
            .map_or((own.readout.load_factor_max, 0.0), |l| {
                (l.n_max, l.n_sustained)
            });
        let rel_p = opp.position_m - own.position_m;
        let rel_v = opp.velocity_m_s - own.velocity_m_s;
        let cone = skyward_aml::tactics::meintl::OFFENSIVE_CONE_RAD;
        let offensive = |s: &skyward_aml::geometry::SideGeometry| {
            f64::from(u8::from(
                s.deviation_rad.abs() < cone && s.angle_off_rad.abs() < cone,
            ))
        };
        let t = self.setup.t_start_s
            + self.stepper.step_index().min(self.setup.steps) as f64 * self.setup.dt_s;
        Ok(vec![
            oc.altitude_m,
            oc.tas_m_s,
            oc.mach,
            ee.roll_rad,
            ee.pitch_rad,
            ee.yaw_rad,
            (-v.z).atan2(v.xy().norm()),
            own.readout.load_factor,
            n_max,
            n_sustained,
            own.energy_height_m(g),
            own.readout.energy_rate_m_s,
            f64::from(self.stepper.command(c).throttle.position()),
            pc.altitude_m,
            pc.tas_m_s,
            pc.mach,
            ep.roll_rad,
            ep.pitch_rad,
            ep.yaw_rad,
            rel_p.x,
            rel_p.y,
            rel_p.z,
            rel_v.x,
            rel_v.y,
            rel_v.z,
            geo.range_m,
            geo.range_rate_m_s,
            mine.deviation_rad,
            mine.angle_off_rad,
            theirs.deviation_rad,
            theirs.angle_off_rad,
            t,
            offensive(&mine),
            offensive(&theirs),
        ])
    }

    /// (own offensive s, opponent offensive s, own weapon s (W1+W2+W3), min range ft).
    fn tallies(&self) -> [f64; 4] {
        let (c, o) = (self.controlled, 1 - self.controlled);
        // A failed run's summary keeps the failing step's MEINTL (as `combat run`'s does).
        let times = |i| match self.status {
            Status::Terminated(_) => *self.stepper.times(i),
            _ => self.stepper.advanced_times(i),
        };
        let (me, them) = (times(c), times(o));
        let min = self.stepper.summary(&self.setup).min_range_ft;
        [
            me.offensive_s,
            them.offensive_s,
            me.weapon_s.iter().sum(),
            min,
        ]
    }

    /// Flies `steps_per_action` integration steps with the controls `control(j)` (j = 0 is
    /// the first), returning as `step`.
    #[allow(clippy::type_complexity)]
    fn fly(
        &mut self,
        py: Python<'_>,
        control: impl Fn(u64) -> Option<ExternalControl> + Send + Sync,
    ) -> PyResult<(Vec<f64>, [f64; 4], bool, bool, Option<String>)> {
        if self.status != Status::Running {
            let (te, tr, m) = self.status_tuple();
            return Ok((self.last_observation.clone(), [0.0; 4], te, tr, m));
        }
        let before = self.tallies();
        let n = self.steps_per_action;
        py.detach(|| {
            for j in 0..n {
                if let Err(e) = self
                    .stepper
                    .advance(&self.setup, control(j), &mut (), &mut ())
                {
                    self.status = Status::Terminated(e.to_string());
                    return;
                }
                self.prepare();
                if self.status != Status::Running {
                    return;
                }
            }
        });
        let after = self.tallies();
        if !matches!(self.status, Status::Terminated(_)) {
            self.last_observation = self.observe()?;
        }
        let terms = [
            after[0] - before[0],
            after[1] - before[1],
            after[2] - before[2],
            before[3] - after[3],
        ];
        let (te, tr, m) = self.status_tuple();
        Ok((self.last_observation.clone(), terms, te, tr, m))
    }

    fn status_tuple(&self) -> (bool, bool, Option<String>) {
        match &self.status {
            Status::Running => (false, false, None),
            Status::Truncated => (false, true, None),
            Status::Terminated(m) => (true, false, Some(m.clone())),
        }
    }
}

#[pymethods]
impl CombatStepper {
    /// The engagement at `source` (a path, or TOML text when `is_text`, its aircraft paths
    /// relative to `base_dir`), side `controlled` ("attacker" or "target") taking actions,
    /// `decision_interval_s` per action (default: the side's nominal DTPR), rounded to whole
    /// integration steps (at least one).
    #[new]
    #[pyo3(signature = (source, controlled = "attacker", decision_interval_s = None, is_text = false, base_dir = None))]
    fn new(
        py: Python<'_>,
        source: String,
        controlled: &str,
        decision_interval_s: Option<f64>,
        is_text: bool,
        base_dir: Option<String>,
    ) -> PyResult<Self> {
        let src = Source::new(source, is_text, base_dir);
        let setup = py.detach(|| load_setup(&src)).map_err(py_err)?;
        let controlled = match controlled {
            "attacker" => 0,
            "target" => 1,
            other => {
                return Err(DataError::new_err(format!(
                    "controlled: {other:?}: expected \"attacker\" or \"target\""
                )))
            }
        };
        let interval =
            decision_interval_s.unwrap_or(setup.sides[controlled].tactics.decision_interval_s);
        if !(interval.is_finite() && interval > 0.0) {
            return Err(DataError::new_err(format!(
                "decision_interval_s: {interval} s: expected a positive number of seconds"
            )));
        }
        let steps_per_action = ((interval / setup.dt_s).round() as u64).max(1);
        let stepper = EngagementStepper::new(&setup, Some(controlled));
        let seed = setup.seed;
        let mut s = Self {
            rng: rng_for_run(seed, 0),
            setup,
            stepper,
            controlled,
            steps_per_action,
            held: (0.0, 0.0),
            status: Status::Running,
            last_observation: Vec::new(),
            seed,
            run: 0,
        };
        s.fresh(seed, 0)?;
        Ok(s)
    }

    /// Starts episode `run` of the generator `seed` (`None`: the engagement file's seed);
    /// returns the first observation.
    #[pyo3(signature = (seed = None, run = 0))]
    fn reset(&mut self, seed: Option<u64>, run: usize) -> PyResult<Vec<f64>> {
        self.fresh(seed.unwrap_or(self.setup.seed), run)?;
        Ok(self.last_observation.clone())
    }

    /// One action (module docs): `(observation, terms, terminated, truncated, message)`, the
    /// terms the step's changes of `[own offensive s, opponent offensive s, own weapon s,
    /// closest approach ft]` (the last as the decrease of the running minimum, ≥ 0).
    #[allow(clippy::type_complexity)]
    fn step(
        &mut self,
        py: Python<'_>,
        action: [f64; 3],
    ) -> PyResult<(Vec<f64>, [f64; 4], bool, bool, Option<String>)> {
        let c = self.controlled;
        let rho = if action[0].is_finite() {
            action[0].clamp(-PI, PI)
        } else {
            0.0
        };
        let ratio = if action[1].is_finite() {
            action[1].clamp(0.0, 1.0)
        } else {
            0.0
        };
        let throttle = throttle_of(if action[2].is_finite() {
            action[2].clamp(0.0, 2.0)
        } else {
            2.0
        });
        let install = if (rho, ratio) != self.held {
            self.held = (rho, ratio);
            Some(command_of(
                rho,
                ratio,
                &self.stepper.state(c).velocity_m_s,
                throttle,
            ))
        } else {
            None
        };
        self.fly(py, |j| {
            Some(ExternalControl {
                install: if j == 0 { install } else { None },
                throttle,
            })
        })
    }

    /// One step of `steps_per_action` integration steps with the controlled side flown by its
    /// own tactician (its advice installed when fresh, THRTL's throttle): `combat run`'s
    /// engagement, for a baseline or to record the tactician's choices. Returns as
    /// [`Self::step`].
    #[allow(clippy::type_complexity)]
    fn step_tactician(
        &mut self,
        py: Python<'_>,
    ) -> PyResult<(Vec<f64>, [f64; 4], bool, bool, Option<String>)> {
        let out = self.fly(py, |_| None);
        let a = action_of(self.stepper.command(self.controlled));
        self.held = (a[0], a[1]);
        out
    }

    /// The controlled side's tactician's latest choice as an action, and whether it was
    /// decided at the current step (before its first decision: the initial command).
    fn tactician_action(&self) -> ([f64; 3], bool) {
        let (c, fresh) = self.stepper.advice();
        let mut a = action_of(&c);
        a[2] = f64::from(self.stepper.thrtl_throttle(self.controlled).position());
        (a, fresh)
    }

    /// The engagement summary so far as `combat run --json` prints it (title, seed, run,
    /// completed, error and the summary's keys).
    fn summary_json(&self) -> PyResult<String> {
        let mut v = serde_json::to_value(self.stepper.summary(&self.setup))
            .map_err(|e| DataError::new_err(e.to_string()))?;
        if let Some(m) = v.as_object_mut() {
            m.insert("title".into(), self.setup.title.clone().into());
            m.insert("seed".into(), self.seed.into());
            m.insert("run".into(), self.run.into());
            m.insert(
                "completed".into(),
                matches!(self.status, Status::Truncated).into(),
            );
            m.insert(
                "error".into(),
                match &self.status {
                    Status::Terminated(e) => e.clone().into(),
                    _ => serde_json::Value::Null,
                },
            );
        }
        json_text(&v)
    }

    /// Engagement facts: dt_s, steps_per_action, t_start_s, t_end_s (of the last step),
    /// steps, the controlled side's aircraft id and weight (N), initial range (ft), and the
    /// observation's component names.
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let s = &self.setup;
        d.set_item("dt_s", s.dt_s)?;
        d.set_item("steps_per_action", self.steps_per_action)?;
        d.set_item("t_start_s", s.t_start_s)?;
        d.set_item("t_end_s", s.t_start_s + s.steps as f64 * s.dt_s)?;
        d.set_item("steps", s.steps)?;
        d.set_item("aircraft", s.sides[self.controlled].aircraft.id.clone())?;
        let p = |i: usize| s.sides[i].initial.position_m;
        d.set_item("initial_range_ft", (p(1) - p(0)).norm() / M_PER_FT)?;
        d.set_item("observation_names", OBSERVATION_NAMES.to_vec())?;
        Ok(d)
    }
}
