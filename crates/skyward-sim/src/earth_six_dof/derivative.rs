//! Stages 2–5 of the rotating-earth 6-DOF (spec nesc-checkcases §5): earth point →
//! atmosphere → airflow → loads → rigid body, in inertial components.

use nalgebra::Vector3;
use skyward_atmos::AirData;
use skyward_core::quaternion::quat_derivative;
use skyward_earth::{EarthPoint, Gravitation};

use crate::airflow::Airflow;
use crate::earth_six_dof::{EarthScratch, EarthSixDof, EarthState, EarthStateDerivative};
use crate::environment::Wind;
use crate::error::{first_non_finite, SimError};
use crate::loads::BodyLoads;
use crate::model::AircraftModel;
use crate::model_scratch::ModelScratch;
use crate::rigid_body::angular_accel_full_rad_s2;
use crate::six_dof::derivative::with_air;

/// One evaluation: the derivative and the stage results behind it (for outputs).
#[derive(Debug, Clone, Copy)]
pub struct EarthEvaluation {
    /// Geodetic altitude, m.
    pub altitude_m: f64,
    /// Earth-relative velocity, ECI components, m/s.
    pub velocity_rel_eci_m_s: Vector3<f64>,
    /// Gravitational acceleration, ECI, m/s².
    pub gravity_eci_m_s2: Vector3<f64>,
    /// Air data (stage 2).
    pub air: AirData,
    /// Airflow (stage 3; rates relative to the earth).
    pub flow: Airflow,
    /// Loads about the CM, body axes (stage 4).
    pub loads: BodyLoads,
    /// The derivative (stage 5).
    pub derivative: EarthStateDerivative,
}

/// Stages 2–5 at `(t_s, x)` with held controls, with the run's scratch.
///
/// # Errors
/// The atmosphere rejects the altitude, or a stage produced a non-finite value.
#[inline(always)]
pub fn evaluate<M: AircraftModel>(
    d: &EarthSixDof<M>,
    scratch: &mut EarthScratch,
    t_s: f64,
    x: &EarthState,
    held: &M::HeldControls,
) -> Result<EarthEvaluation, SimError> {
    let earth = &d.env.earth;
    // The local level is needed only to turn a wind or a uniform gravity from NED; else the
    // altitude alone (no rotation to ECEF: it depends on p = √(x² + y²) and z only).
    let needs_level = !matches!(d.env.wind, Wind::Calm)
        || matches!(earth.gravitation, Gravitation::Uniform { .. });
    let (altitude_m, point) = if needs_level {
        let p = earth.point(&x.position_eci_m, t_s);
        (p.altitude_m, Some(p))
    } else {
        (earth.shape.altitude_m(&x.position_eci_m), None)
    };
    let EarthScratch { air: memo, model } = scratch;
    with_air!(d.env.atmosphere, memo, altitude_m, t_s, |air| {
        evaluate_with_air(d, model, t_s, x, held, altitude_m, point.as_ref(), air)
    })
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn evaluate_with_air<M: AircraftModel>(
    d: &EarthSixDof<M>,
    model_scratch: &mut ModelScratch,
    t_s: f64,
    x: &EarthState,
    held: &M::HeldControls,
    altitude_m: f64,
    point: Option<&EarthPoint>,
    air: AirData,
) -> Result<EarthEvaluation, SimError> {
    let earth = &d.env.earth;
    let q = &x.attitude;
    // 3 airflow: earth-relative, then air-relative velocity (wind in NED, spec §3.5).
    let velocity_rel_eci_m_s = earth.velocity_rel_eci_m_s(&x.position_eci_m, &x.velocity_eci_m_s);
    let air_velocity_eci = match (d.env.wind, point) {
        (Wind::Calm, _) | (_, None) => velocity_rel_eci_m_s,
        (w, Some(p)) => {
            let wind_ned = w.velocity_ned_m_s(altitude_m, t_s);
            velocity_rel_eci_m_s - p.ned_from_eci().inverse().transform(&wind_ned)
        }
    };
    let air_velocity_body = q.inverse_transform_vector(&air_velocity_eci);
    let omega_rel_body = if earth.omega_rad_s == 0.0 {
        x.omega_body_rad_s
    } else {
        x.omega_body_rad_s - q.inverse_transform_vector(&earth.omega_eci_rad_s())
    };
    let flow = Airflow::from_body_velocity(altitude_m, &air_velocity_body, &omega_rel_body, &air);
    // 4 loads
    let loads = d.model.loads_held_scratch(model_scratch, &flow, &air, held);
    // 5 rigid body
    // (The point is there whenever the gravity is uniform.)
    let gravity_eci_m_s2 = match point {
        Some(p) => earth.gravity_eci_m_s2(&x.position_eci_m, p),
        None => earth
            .gravitation
            .acceleration_m_s2(&x.position_eci_m, &Vector3::zeros()),
    };
    let accel_eci_m_s2 = gravity_eci_m_s2 + q * (loads.force_body_n * d.mass.mass_inverse_per_kg);
    let omega_dot_body_rad_s2 =
        angular_accel_full_rad_s2(&loads.moment_body_n_m, &x.omega_body_rad_s, &d.mass);
    let attitude_dot = quat_derivative(q.quaternion(), &x.omega_body_rad_s);
    if !(accel_eci_m_s2.sum() + omega_dot_body_rad_s2.sum()).is_finite() {
        if let Some(e) = first_non_finite(
            &flow,
            &loads,
            ("accel_eci_m_s2", &accel_eci_m_s2),
            &omega_dot_body_rad_s2,
            t_s,
        ) {
            return Err(e);
        }
    }
    Ok(EarthEvaluation {
        altitude_m,
        velocity_rel_eci_m_s,
        gravity_eci_m_s2,
        air,
        flow,
        loads,
        derivative: EarthStateDerivative {
            velocity_eci_m_s: x.velocity_eci_m_s,
            accel_eci_m_s2,
            omega_dot_body_rad_s2,
            attitude_dot,
        },
    })
}
