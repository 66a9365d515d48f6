//! Stages 2–5 of the flat-earth 6-DOF step: atmosphere → airflow → loads → rigid body
//! (seed 000 eqs 2-1…2-9, 2-14; order as spec nav4d-707 §3.10).
//!
//! The integrators call `evaluate_inlined` at every stage and keep only the derivative;
//! it is always inlined so the optimiser drops what the derivative does not read.

use nalgebra::{Quaternion, Vector3};
use skyward_atmos::AirData;
use skyward_core::quaternion::{gravity_body_m_s2, quat_derivative, rotate_body_to_ned};

use crate::airflow::Airflow;
use crate::error::{first_non_finite, SimError};
use crate::model::AircraftModel;
use crate::rigid_body::{angular_accel_rad_s2, translational_accel_inv_mass_m_s2};
use crate::six_dof::{AirMemo, DerivativeContext, Evaluation};
use crate::state::{AircraftState, StateDerivative};

/// Stage 2: binds the air data at `$altitude_m` to `$air` and evaluates `$then` with it, with
/// one copy of `$then` per atmosphere model: with the seed's fits the air data stays in
/// registers and the optimiser drops the fields `$then` does not read (the pressure's `powf`);
/// one shared copy would take the air data through memory. A macro, not a function taking a
/// closure: a closure called from two arms is not inlined, and the copy per model is the point
/// (measured: the 6-DOF RK4 step 2.4× slower with a closure). Used by the derivative and by
/// the measurements. The other models (US 1976) go through `$memo`, an
/// [`crate::six_dof::AirMemo`] (the seed's fits cost less than a memo's copy through memory).
/// Evaluates to `Result<_, SimError>`: [`SimError::Atmosphere`] at `$t_s` if the model rejects
/// the altitude, else `$then`.
macro_rules! with_air {
    ($atmosphere:expr, $memo:expr, $altitude_m:expr, $t_s:expr, |$air:ident| $then:expr) => {
        match $atmosphere {
            skyward_atmos::AtmosphereModel::Seed000Fast => {
                match skyward_atmos::seed000::seed000_fast($altitude_m) {
                    Ok($air) => $then,
                    Err(source) => Err($crate::error::SimError::Atmosphere { t_s: $t_s, source }),
                }
            }
            ref other => match $memo.at(other, $altitude_m) {
                Ok($air) => $then,
                Err(source) => Err($crate::error::SimError::Atmosphere { t_s: $t_s, source }),
            },
        }
    };
}
pub(crate) use with_air;

/// Stages 2–5: time derivative of the 6-DOF state (seed eqs 2-1…2-9, 2-14; spec §3.10 order).
pub fn evaluate<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    x: &AircraftState,
    u: &M::Controls,
    t_s: f64,
) -> Result<Evaluation, SimError> {
    let mut memo = AirMemo::default();
    evaluate_inlined(ctx, &mut memo, x, &ctx.model.hold_controls(u), t_s)
}

/// [`evaluate`], always inlined: the integrators call it at every stage and keep only the
/// derivative, so inlining lets the optimiser drop what the derivative does not use (for the
/// seed atmosphere: the pressure, temperature and viscosity of [`AirData`]). Stage 2 reads and
/// fills `memo` (the simulation's scratch; no effect on any value).
#[inline(always)]
pub(crate) fn evaluate_inlined<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    memo: &mut AirMemo,
    x: &AircraftState,
    u: &M::HeldControls,
    t_s: f64,
) -> Result<Evaluation, SimError> {
    // 2 atmosphere
    with_air!(ctx.env.atmosphere, memo, x.altitude_m(), t_s, |air| {
        evaluate_with_air(ctx, x, u, t_s, air)
    })
}

/// Stages 3–5 of [`evaluate_inlined`] with the air data of stage 2.
#[inline(always)]
fn evaluate_with_air<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    x: &AircraftState,
    u: &M::HeldControls,
    t_s: f64,
    air: AirData,
) -> Result<Evaluation, SimError> {
    let altitude_m = x.altitude_m();
    let flow = Airflow::from_state(x, &air); // 3
    let loads = ctx.model.loads_held(&flow, &air, u); // 4
                                                      // 5 rigid body
    let q = x.attitude.quaternion();
    let gravity_body = gravity_body_m_s2(q, ctx.env.gravity_m_s2);
    let air_velocity_ned = rotate_body_to_ned(q, &x.velocity_body_m_s);
    // Calm air and steady uniform wind have no rate: no rotation of a zero vector then. The
    // climb rate for the layer gradient is the air-relative one (the wind is horizontal).
    let (wind_ned, wind_rate_ned) =
        ctx.env
            .wind
            .velocity_and_rate_ned(altitude_m, -air_velocity_ned.z, t_s);
    let velocity_ned_m_s = air_velocity_ned + wind_ned;
    let wind_rate_body = match wind_rate_ned {
        None => Vector3::zeros(),
        Some(rate) => x.attitude.inverse() * rate,
    };
    let accel_body_m_s2 = translational_accel_inv_mass_m_s2(
        &loads.force_body_n,
        ctx.mass.mass_inverse_per_kg,
        &gravity_body,
        &x.omega_body_rad_s,
        &x.velocity_body_m_s,
        &wind_rate_body,
    );
    let omega_dot_body_rad_s2 = angular_accel_rad_s2(
        &loads.moment_body_n_m,
        &x.omega_body_rad_s,
        ctx.mass,
        ctx.moment_equations,
    );
    let attitude_dot: Quaternion<f64> = quat_derivative(q, &x.omega_body_rad_s);
    // Finiteness checks (stages 3–5) folded into one test on the accelerations: the forces
    // and moments enter them linearly (F/m, I⁻¹·M), so a non-finite force, moment, α or V̄
    // that reaches the loads makes them non-finite too. Only on failure are the fields
    // examined one by one, in stage order, to name the first non-finite one.
    let all = accel_body_m_s2.sum() + omega_dot_body_rad_s2.sum();
    if !all.is_finite() {
        if let Some(e) = first_non_finite(
            &flow,
            &loads,
            ("accel_body_m_s2", &accel_body_m_s2),
            &omega_dot_body_rad_s2,
            t_s,
        ) {
            return Err(e);
        }
    }
    Ok(Evaluation {
        air,
        flow,
        loads,
        derivative: StateDerivative {
            velocity_ned_m_s,
            accel_body_m_s2,
            omega_dot_body_rad_s2,
            attitude_dot,
        },
    })
}
