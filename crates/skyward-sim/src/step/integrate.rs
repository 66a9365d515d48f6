//! Stage 6 of the step: the integration scheme ([`StepScheme`]). RK4 and Euler are core's
//! generic integrators run on the dynamics' own state struct (`skyward_core::integrator`,
//! through [`skyward_core::integrator::OdeState`]); the seed's scheme is the dynamics' own
//! ([`Dynamics::seed000_step`]).

use skyward_core::integrator::{Euler, FixedStep, RungeKutta4};

use crate::dynamics::Dynamics;
use crate::error::SimError;
use crate::step::SimSettings;

/// Integration scheme of a run, e.g. from a scenario file (`"rk4"`, `"euler"`, `"seed000"`).
///
/// `"ab2"` is accepted for [`StepScheme::Seed000`] (the name earlier files used): it is not
/// core's [`skyward_core::integrator::AdamsBashforth2`], which applies AB2 to the whole state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StepScheme {
    /// Classical Runge–Kutta 4 on the whole state ([`RungeKutta4`]); the default.
    #[default]
    Rk4,
    /// Explicit Euler on the whole state ([`Euler`]).
    Euler,
    /// The seed's scheme (seed 000 eq A-1-1 on velocities and rates, exact quaternion step
    /// with the averaged rate like SICOS, rectangular position with the just-updated velocity,
    /// eq A-1-2; see [`crate::six_dof::seed_scheme`]).
    #[serde(alias = "ab2")]
    Seed000,
}

/// The state after one step of `settings.integrator` from `(t_s, x)` over `settings.dt_s`,
/// held controls `held`.
///
/// # Errors
/// The first derivative evaluation that fails (`seed` is then left unchanged).
#[inline(always)]
pub(crate) fn integrate<D: Dynamics>(
    dynamics: &D,
    settings: &SimSettings,
    seed: &mut D::SeedHistory,
    scratch: &mut D::Scratch,
    t_s: f64,
    x: &D::State,
    held: &D::Held,
) -> Result<D::State, SimError> {
    let dt_s = settings.dt_s;
    // The RK4 closure is the derivative's only call site there, so it is inlined into the
    // step; Euler (a rarely used option) runs out of line, so its copy of the derivative does
    // not sit between the hot code of the RK4 step (measured: 8 % slower with all inline).
    match settings.integrator {
        StepScheme::Rk4 => RungeKutta4.step(
            |t, x| dynamics.derivative(scratch, t, x, held),
            t_s,
            x,
            dt_s,
        ),
        StepScheme::Euler => euler(dynamics, scratch, t_s, x, held, dt_s),
        StepScheme::Seed000 => dynamics.seed000_step(seed, scratch, t_s, x, held, dt_s),
    }
}

/// One explicit Euler step (core's [`Euler`] on the dynamics' state), out of line.
#[inline(never)]
fn euler<D: Dynamics>(
    dynamics: &D,
    scratch: &mut D::Scratch,
    t_s: f64,
    x: &D::State,
    held: &D::Held,
    dt_s: f64,
) -> Result<D::State, SimError> {
    Euler.step(
        |t, x| dynamics.derivative(scratch, t, x, held),
        t_s,
        x,
        dt_s,
    )
}
