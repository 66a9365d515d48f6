//! One simulation step as explicit stages, written once for every [`Dynamics`] (style §2;
//! order from spec nav4d-707 §3.10). The one stage numbering of the project (ARCHITECTURE.md,
//! the crate docs and [`crate::Stage`] use it):
//!
//! ```text
//! per step (once):   1 controls    ── Dynamics::process_controls + hold (limits, rates; held)
//! per RK stage:      2 atmosphere  ── env.atmosphere at h                 → AirData
//!                    3 airflow     ── Airflow::from_state (exact α, β)    → Airflow
//!                    4 loads       ── AircraftModel::loads_held           → BodyLoads
//!                    5 rigid body  ── rigid_body (eqs 2-3, 2-4), q̇, ṗos   → StateDerivative
//! per step (once):   6 integrate   ── StepScheme: RK4 / Euler (core, on the state struct) or
//!                                     the seed scheme
//!                    7 checks      ── finite, altitude > 0, α in range, quaternion renormalised
//! ```
//!
//! Ordering constraints: controls are sampled before the derivative and held over the step
//! (zero-order hold, as the listing samples once per frame); the atmosphere needs altitude
//! only; the airflow needs the atmosphere (Mach, q̄); the loads need airflow and controls; the
//! rigid body needs the loads. The seed scheme integrates rates and velocities first and
//! positions last with the just-updated velocity (listing EQMM → FORCE → EULER/SICOS →
//! DIRCS/INTGV).
//!
//! * [`integrate`] — stage 6 ([`StepScheme`]).
//! * [`checks`] — stage 7.
//! * Stages 2–5 of the flat-earth 6-DOF: [`crate::six_dof::derivative`].
//!
//! Configuration and state are split: [`SimSetup`] (the dynamics with its model, mass and
//! environment, and the [`SimSettings`]) is immutable and shared (an [`Arc`]); a
//! [`Simulation`] is the running state, time, last controls and the seed scheme's history,
//! plus the derivative's scratch ([`Dynamics::Scratch`]; for the 6-DOF a one-entry memo of the
//! air data, [`crate::six_dof::AirMemo`]), which saves work but never changes a value.

pub mod checks;
pub mod integrate;
mod scratch_cell;

use std::sync::Arc;

use skyward_atmos::{AirData, AirspeedLaw, AtmosphereModel};

use scratch_cell::ScratchCell;

use crate::dynamics::Dynamics;
use crate::environment::Environment;
use crate::error::SimError;
use crate::measurements::Measurements;
use crate::model::AircraftModel;
use crate::rigid_body::{MassProperties, MomentEquations};
use crate::six_dof::{evaluate, Evaluation, SixDof};
use crate::state::AircraftState;

pub use integrate::StepScheme;

/// Numerical settings of a run (immutable once built).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimSettings {
    /// Step size, s (default 1/50 s; the seed used 1/15 s).
    pub dt_s: f64,
    /// Integration scheme: `Rk4` (default) and `Euler` act on the whole state; `Seed000` is
    /// the seed scheme (AB2 on velocities and rates, eq A-1-1; exact quaternion step with the
    /// averaged rate, like SICOS; rectangular position with the just-updated velocity, eq A-1-2).
    pub integrator: StepScheme,
    /// Moment equations (coupled by default; seed's decoupled EQMM as an option).
    pub moment_equations: MomentEquations,
    /// CAS ↔ Mach relation of the cockpit.
    pub airspeed_law: AirspeedLaw,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            dt_s: 1.0 / 50.0,
            integrator: StepScheme::Rk4,
            moment_equations: MomentEquations::Coupled,
            airspeed_law: AirspeedLaw::Exact,
        }
    }
}

impl SimSettings {
    /// Settings for reproducing the seed: RK4 at 50 Hz with the seed's cockpit KIAS (eq 3-7).
    pub fn seed000() -> Self {
        Self {
            airspeed_law: AirspeedLaw::Seed000Linear,
            ..Self::default()
        }
    }
}

/// The immutable configuration of a run: the dynamics (model, mass, environment) and the
/// settings. Shared by every [`Simulation`] built from it (e.g. the runs of a batch).
#[derive(Debug, Clone)]
pub struct SimSetup<D> {
    /// The dynamics.
    pub dynamics: D,
    /// Settings.
    pub settings: SimSettings,
}

impl<D> SimSetup<D> {
    /// A setup, with `settings.dt_s` checked.
    ///
    /// # Errors
    /// `dt_s` not in (0, 1] s.
    pub fn new(dynamics: D, settings: SimSettings) -> Result<Self, SimError> {
        if !(settings.dt_s > 0.0 && settings.dt_s <= 1.0) {
            return Err(SimError::InvalidSetting {
                field: "dt_s",
                value: settings.dt_s,
                expected: "0 < dt_s ≤ 1 s",
            });
        }
        Ok(Self { dynamics, settings })
    }
}

/// A running simulation: shared setup plus current state, time, the controls applied over the
/// last step and the seed scheme's history, and scratch. [`Simulation::step`] allocates nothing.
///
/// The scratch is in a cell ([`std::cell::Cell`], taken out and put back) so that the measurements (`&self`) fill it as well: a step's
/// first RK stage then finds the air data the measurement before it computed at the same
/// state. It is a memo only: a clone, or a fresh simulation at the same state, gives the same
/// values bit for bit.
#[derive(Debug, Clone)]
pub struct Simulation<D: Dynamics> {
    setup: Arc<SimSetup<D>>,
    /// Current state.
    pub state: D::State,
    /// Current time, s.
    pub t_s: f64,
    /// Controls applied during the last step (after processing); at the start, the initial
    /// controls given to the constructor.
    pub applied_controls: D::Controls,
    seed: D::SeedHistory,
    scratch: ScratchCell<D::Scratch>,
}

impl<D: Dynamics> Simulation<D> {
    /// A simulation of `setup` starting at `state` at t = 0 with `controls` applied.
    pub fn from_setup(setup: Arc<SimSetup<D>>, state: D::State, controls: D::Controls) -> Self {
        Self {
            setup,
            state,
            t_s: 0.0,
            applied_controls: controls,
            seed: D::SeedHistory::default(),
            scratch: ScratchCell::default(),
        }
    }

    /// The shared configuration.
    pub fn setup(&self) -> &Arc<SimSetup<D>> {
        &self.setup
    }

    /// The dynamics.
    #[inline]
    pub fn dynamics(&self) -> &D {
        &self.setup.dynamics
    }

    /// The settings.
    #[inline]
    pub fn settings(&self) -> &SimSettings {
        &self.setup.settings
    }

    /// Advances one step of `settings.dt_s` with the commanded controls (stages 1–7).
    /// `cas_m_s` is the cockpit CAS for airspeed-dependent control limits (the 707's spoiler
    /// blow-down).
    ///
    /// On error the state, time and applied controls are left as before the step (the seed
    /// scheme's history too, unless only the stage-7 checks failed).
    pub fn step(&mut self, command: &D::Controls, cas_m_s: f64) -> Result<(), SimError> {
        let setup = &*self.setup;
        let d = &setup.dynamics;
        let dt_s = setup.settings.dt_s;
        let t_s = self.t_s;
        // 1 controls. Held over the step: their share of the loads is formed once, not per
        // RK stage.
        let u = d.process_controls(command, &self.applied_controls, cas_m_s, dt_s);
        let held = d.hold(&u);
        // 2–5 inside, at every stage; 6 integrate (the seed scheme's history is updated
        // once its derivative succeeded, before the checks, as the listing keeps it). The
        // scratch holds only correct values, so it is kept on error too.
        let mut scratch = self.scratch.take();
        let next = integrate::integrate(
            d,
            &setup.settings,
            &mut self.seed,
            &mut scratch,
            t_s,
            &self.state,
            &held,
        );
        self.scratch.set(scratch);
        let next = next?;
        let t1 = t_s + dt_s;
        // 7 checks
        let next = d.check(t1, next)?;
        self.state = next;
        self.t_s = t1;
        self.applied_controls = u;
        Ok(())
    }

    /// Forgets integrator history (after a discontinuity or a reset of the state).
    pub fn reset_history(&mut self) {
        self.seed = D::SeedHistory::default();
    }
}

impl<M: AircraftModel> Simulation<SixDof<M>> {
    /// A flat-earth 6-DOF simulation of `model` starting at `state` at t = 0 with `controls`
    /// applied (e.g. the trim controls).
    ///
    /// # Errors
    /// `dt_s` not in (0, 1] s, or a singular inertia tensor.
    pub fn new(
        model: M,
        env: Environment,
        settings: SimSettings,
        state: AircraftState,
        controls: M::Controls,
    ) -> Result<Self, SimError> {
        let dynamics = SixDof::new(model, env, settings.moment_equations)?;
        let setup = SimSetup::new(dynamics, settings)?;
        Ok(Self::from_setup(Arc::new(setup), state, controls))
    }

    /// The aircraft.
    #[inline]
    pub fn model(&self) -> &M {
        self.dynamics().model()
    }

    /// The environment.
    #[inline]
    pub fn env(&self) -> &Environment {
        self.dynamics().env()
    }

    /// Mass properties derived from the model.
    pub fn mass(&self) -> &MassProperties {
        self.dynamics().mass()
    }

    /// Cockpit quantities of the current state.
    pub fn measurements(&self) -> Result<Measurements, SimError> {
        self.measure::<true>()
    }

    /// [`Simulation::measurements`] for an autopilot: see
    /// [`Measurements::for_control_from_state`] (reports-only fields left NaN).
    pub fn control_measurements(&self) -> Result<Measurements, SimError> {
        self.measure::<false>()
    }

    /// The full (`FULL`) or the control measurements, the air data through the scratch memo.
    #[inline(always)]
    fn measure<const FULL: bool>(&self) -> Result<Measurements, SimError> {
        let mut memo = self.scratch.take();
        let m = Measurements::from_state_for::<FULL>(
            self.env(),
            self.settings().airspeed_law,
            &mut memo,
            &self.state,
            self.t_s,
        );
        self.scratch.set(memo);
        m
    }

    /// Derivative (and stage outputs) at the current state with controls `u`.
    pub fn evaluate(&self, u: &M::Controls) -> Result<Evaluation, SimError> {
        evaluate(&self.dynamics().context(), &self.state, u, self.t_s)
    }
}

/// Atmosphere at `altitude_m` as a [`SimError`] (time 0), for setup code.
pub fn air_at(atmosphere: &AtmosphereModel, altitude_m: f64) -> Result<AirData, SimError> {
    atmosphere
        .at(altitude_m)
        .map_err(|source| SimError::Atmosphere { t_s: 0.0, source })
}
