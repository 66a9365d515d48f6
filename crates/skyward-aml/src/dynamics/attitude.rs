//! Quaternion attitude steps (spec aml-combat §2.7, routine QUAT): the exact (trigonometric,
//! DMS) step for body rates held constant over the step, and the first-order (Euler) step of
//! the off-line program, `b(t+h) = b + h·A·b`, normalised after every step.
//!
//! The seed's b1…b4 are core's (w, x, y, z) as (b1, b4, b3, b2); its matrix A is
//! `skyward_core::quaternion::quat_derivative` written in that order (tests check both
//! against an RK4 reference).

use nalgebra::{UnitQuaternion, Vector3};
use skyward_core::quaternion::{quat_derivative, quat_step_exact, renormalize};

/// Which quaternion step the attitude uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum QuaternionStep {
    /// Closed-form step for constant rates (the DMS; spec default).
    #[default]
    Exact,
    /// First-order step `b + h·A·b`, then normalised (AMLOFL fidelity).
    Euler,
}

/// The attitude after `dt_s` seconds at body rates `rates_rad_s` (p, q, r), rad/s.
/// `None` only if the Euler step produced a non-finite or zero quaternion.
#[doc(alias = "QUAT")]
#[inline]
pub fn attitude_step(
    attitude: &UnitQuaternion<f64>,
    rates_rad_s: &Vector3<f64>,
    dt_s: f64,
    scheme: QuaternionStep,
) -> Option<UnitQuaternion<f64>> {
    match scheme {
        QuaternionStep::Exact => Some(quat_step_exact(attitude, rates_rad_s, dt_s)),
        QuaternionStep::Euler => {
            let q = attitude.quaternion();
            renormalize(&(q + quat_derivative(q, rates_rad_s) * dt_s))
        }
    }
}
