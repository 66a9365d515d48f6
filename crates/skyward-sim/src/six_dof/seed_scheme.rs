//! Stage 6 by the seed's own scheme (seed 000 Appendix A; listing EQMM → FORCE → EULER/SICOS →
//! DIRCS/INTGV): second-order Adams–Bashforth on the body velocities and rates (eq A-1-1), an
//! exact quaternion step with the averaged rate (as SICOS), and a rectangular position step
//! with the just-updated velocity and the wind at the step's end (eq A-1-2).
//!
//! It is not core's `AdamsBashforth2` (which would apply AB2 to every component, position and
//! quaternion included): hence its own name, `StepScheme::Seed000`.

use nalgebra::Vector3;
use skyward_core::quaternion::quat_step_exact;

use crate::error::SimError;
use crate::model::AircraftModel;
use crate::six_dof::derivative::evaluate_inlined;
use crate::six_dof::AirMemo;
use crate::six_dof::DerivativeContext;
use crate::state::AircraftState;

/// History of the seed scheme: the previous step's body accelerations and angular
/// accelerations (m/s², rad/s²); `None` before the first step (which then is an Euler step on
/// them, as core's AB2 start-up).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeedHistory {
    previous: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// One step of the seed scheme from `(t_s, x)` over `dt_s` with held controls.
///
/// # Errors
/// As the derivative; `history` is then left unchanged.
#[inline(always)]
pub(crate) fn step<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    history: &mut SeedHistory,
    memo: &mut AirMemo,
    t_s: f64,
    x: &AircraftState,
    held: &M::HeldControls,
    dt_s: f64,
) -> Result<AircraftState, SimError> {
    let d = evaluate_inlined(ctx, memo, x, held, t_s)?.derivative;
    let (v_prev, w_prev) = history
        .previous
        .unwrap_or((d.accel_body_m_s2, d.omega_dot_body_rad_s2));
    let omega_new = x.omega_body_rad_s + (d.omega_dot_body_rad_s2 * 1.5 - w_prev * 0.5) * dt_s;
    let vel_new = x.velocity_body_m_s + (d.accel_body_m_s2 * 1.5 - v_prev * 0.5) * dt_s;
    let attitude = quat_step_exact(&x.attitude, &((x.omega_body_rad_s + omega_new) * 0.5), dt_s);
    let wind = ctx.env.wind.velocity_ned_m_s(x.altitude_m(), t_s + dt_s);
    let position = x.position_ned_m + (attitude * vel_new + wind) * dt_s;
    history.previous = Some((d.accel_body_m_s2, d.omega_dot_body_rad_s2));
    Ok(AircraftState {
        position_ned_m: position,
        velocity_body_m_s: vel_new,
        omega_body_rad_s: omega_new,
        attitude,
    })
}
