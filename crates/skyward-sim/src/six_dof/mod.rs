//! The flat-earth, non-rotating rigid-body 6-DOF ([`SixDof`]): the first [`Dynamics`]
//! (seed 000 §2; spec nav4d-707 §3). Its configuration — model, mass properties, environment,
//! moment equations, and the α check derived from the model — is built once and never
//! changes, so nothing derived can go stale.
//!
//! * [`derivative`] — stages 2–5 (atmosphere → airflow → loads → rigid body).
//! * [`air_memo`] — the one-entry memo of stage 2 a running simulation keeps as scratch.
//! * [`seed_scheme`] — stage 6 by the seed's own scheme (eqs A-1-1, A-1-2).
//! * stage 7 — [`crate::step::checks`].

pub mod air_memo;
pub mod derivative;
pub mod seed_scheme;

use skyward_atmos::AirData;

use crate::airflow::Airflow;
use crate::dynamics::Dynamics;
use crate::environment::Environment;
use crate::error::SimError;
use crate::loads::BodyLoads;
use crate::model::{AircraftModel, FlightEnvelope};
use crate::rigid_body::{MassProperties, MomentEquations};
use crate::state::{AircraftState, StateDerivative};
use crate::step::checks::{check_six_dof_state, AlphaCheck};

pub use air_memo::AirMemo;
pub use derivative::evaluate;
pub use seed_scheme::SeedHistory;

/// Everything the derivative needs besides state and controls.
#[derive(Debug, Clone, Copy)]
pub struct DerivativeContext<'a, M: AircraftModel> {
    /// The aircraft.
    pub model: &'a M,
    /// Mass properties (precomputed inverse inertia).
    pub mass: &'a MassProperties,
    /// Environment.
    pub env: &'a Environment,
    /// Moment equations.
    pub moment_equations: MomentEquations,
}

/// Output of one derivative evaluation: the derivative and the stage results behind it.
#[derive(Debug, Clone, Copy)]
pub struct Evaluation {
    /// Air data (stage 2).
    pub air: AirData,
    /// Airflow (stage 3).
    pub flow: Airflow,
    /// Loads (stage 4).
    pub loads: BodyLoads,
    /// Derivative (stage 5).
    pub derivative: StateDerivative,
}

/// Rigid-body 6-DOF of an [`AircraftModel`] on a flat, non-rotating earth (immutable).
#[derive(Debug, Clone)]
pub struct SixDof<M: AircraftModel> {
    model: M,
    env: Environment,
    mass: MassProperties,
    moment_equations: MomentEquations,
    alpha_check: AlphaCheck,
}

impl<M: AircraftModel> SixDof<M> {
    /// The 6-DOF of `model` in `env` with the given moment equations.
    ///
    /// # Errors
    /// A singular inertia tensor.
    pub fn new(
        model: M,
        env: Environment,
        moment_equations: MomentEquations,
    ) -> Result<Self, SimError> {
        let mass = MassProperties::new(model.mass_kg(), model.inertia()).ok_or(
            SimError::InvalidSetting {
                field: "inertia_kg_m2",
                value: model.inertia().ixx_kg_m2,
                expected: "a positive-definite inertia tensor",
            },
        )?;
        let (min_rad, max_rad) = model.envelope().alpha_range_rad();
        Ok(Self {
            alpha_check: AlphaCheck::new(min_rad, max_rad),
            model,
            env,
            mass,
            moment_equations,
        })
    }

    /// The aircraft.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The environment (atmosphere, wind, gravity).
    pub fn env(&self) -> &Environment {
        &self.env
    }

    /// Mass properties derived from the model (precomputed inverse inertia).
    pub fn mass(&self) -> &MassProperties {
        &self.mass
    }

    /// The moment equations.
    pub fn moment_equations(&self) -> MomentEquations {
        self.moment_equations
    }

    /// The borrowed context of the derivative functions.
    #[inline(always)]
    pub fn context(&self) -> DerivativeContext<'_, M> {
        DerivativeContext {
            model: &self.model,
            mass: &self.mass,
            env: &self.env,
            moment_equations: self.moment_equations,
        }
    }
}

impl<M: AircraftModel> Dynamics for SixDof<M> {
    type State = AircraftState;
    type Controls = M::Controls;
    type Held = M::HeldControls;
    type SeedHistory = SeedHistory;
    type Scratch = AirMemo;

    #[inline]
    fn process_controls(
        &self,
        command: &M::Controls,
        applied: &M::Controls,
        cas_m_s: f64,
        dt_s: f64,
    ) -> M::Controls {
        self.model.process_controls(command, applied, cas_m_s, dt_s)
    }

    #[inline(always)]
    fn hold(&self, controls: &M::Controls) -> M::HeldControls {
        self.model.hold_controls(controls)
    }

    #[inline(always)]
    fn derivative(
        &self,
        scratch: &mut AirMemo,
        t_s: f64,
        x: &AircraftState,
        held: &M::HeldControls,
    ) -> Result<StateDerivative, SimError> {
        Ok(derivative::evaluate_inlined(&self.context(), scratch, x, held, t_s)?.derivative)
    }

    #[inline(always)]
    fn seed000_step(
        &self,
        history: &mut SeedHistory,
        scratch: &mut AirMemo,
        t_s: f64,
        x: &AircraftState,
        held: &M::HeldControls,
        dt_s: f64,
    ) -> Result<AircraftState, SimError> {
        seed_scheme::step(&self.context(), history, scratch, t_s, x, held, dt_s)
    }

    #[inline(always)]
    fn check(&self, t_s: f64, x: AircraftState) -> Result<AircraftState, SimError> {
        check_six_dof_state(&self.alpha_check, t_s, x)
    }
}
