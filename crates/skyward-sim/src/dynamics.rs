//! The [`Dynamics`] trait: what a time-stepped system gives [`crate::Simulation`] so that the
//! step pipeline (controls → atmosphere → airflow → loads → rigid body → integrate → checks,
//! [`crate::step`]) and the integrators are written once for every vehicle.
//!
//! Implementations: [`crate::six_dof::SixDof`] (rigid body on a flat, non-rotating earth,
//! seed 000) and [`crate::earth_six_dof::EarthSixDof`] (rigid body on a rotating earth,
//! inertial state; NESC check cases). The point mass with attitude (seed 002 EQMOTT) is the
//! next; each brings its own state and controls types.

use skyward_core::integrator::OdeState;

use crate::error::SimError;

/// A system of ODEs with held inputs, as the step engine drives it (nyx's `Dynamics::eom`,
/// without allocator bounds).
///
/// The configuration (model, mass, environment, settings) belongs to the implementor and is
/// immutable once built; everything that changes during a run is in [`crate::Simulation`]:
/// the state, and the scratch the derivative is handed ([`Dynamics::Scratch`]).
pub trait Dynamics {
    /// The state the integrators advance (a struct; [`OdeState`] gives `x + h·ẋ`).
    type State: OdeState + Copy + core::fmt::Debug;
    /// The controls the vehicle applies over a step (after processing).
    type Controls: Copy + core::fmt::Debug;
    /// The controls' share of the derivative, formed once per step (zero-order hold).
    type Held: Copy;
    /// History the seed scheme keeps between steps (previous rates), if any.
    type SeedHistory: Copy + Default + core::fmt::Debug;
    /// Working memory of the derivative (memos such as [`crate::six_dof::AirMemo`]), kept by
    /// [`crate::Simulation`] between calls. It may save work but never changes a result: a
    /// fresh (`Default`) scratch gives the same values bit for bit. (`Clone`, not `Copy`: it
    /// may own storage, such as a vehicle's [`crate::ModelScratch`].)
    type Scratch: Clone + Default + core::fmt::Debug;

    /// Stage 1: the controls applied over the next step of `dt_s` (s) from the command, the
    /// controls applied over the last step and the cockpit calibrated airspeed `cas_m_s` (m/s).
    fn process_controls(
        &self,
        command: &Self::Controls,
        applied: &Self::Controls,
        cas_m_s: f64,
        dt_s: f64,
    ) -> Self::Controls;

    /// Stage 1 (continued): the held form of processed controls.
    fn hold(&self, controls: &Self::Controls) -> Self::Held;

    /// Stages 2–5: the time derivative at `(t_s, x)` with held controls. Called at every
    /// integrator stage: must not allocate.
    ///
    /// # Errors
    /// The first stage that fails (atmosphere out of range, a non-finite value).
    fn derivative(
        &self,
        scratch: &mut Self::Scratch,
        t_s: f64,
        x: &Self::State,
        held: &Self::Held,
    ) -> Result<<Self::State as OdeState>::Derivative, SimError>;

    /// Stage 6 with the seed's own scheme (seed 000 Appendix A: multistep on the rates, the
    /// attitude and position integrated in the listing's order) instead of a generic
    /// integrator. `history` is updated only on success.
    ///
    /// # Errors
    /// As [`Dynamics::derivative`].
    fn seed000_step(
        &self,
        history: &mut Self::SeedHistory,
        scratch: &mut Self::Scratch,
        t_s: f64,
        x: &Self::State,
        held: &Self::Held,
        dt_s: f64,
    ) -> Result<Self::State, SimError>;

    /// Stage 7: the state after a step, checked (finite, within the model's validity range)
    /// and tidied (e.g. the quaternion renormalised), at time `t_s` (the step's end).
    ///
    /// # Errors
    /// The first check that fails.
    fn check(&self, t_s: f64, x: Self::State) -> Result<Self::State, SimError>;
}
