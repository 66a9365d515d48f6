//! The 6-DOF state as a plain struct ([`AircraftState`]) and its time derivative
//! ([`StateDerivative`]); the integrators of `skyward_core::integrator` run on them directly
//! through [`OdeState`] (no packed vector).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use skyward_core::integrator::OdeState;
use skyward_core::quaternion::{
    dcm_from_quat, euler_from_quat, quat_from_euler, renormalize_by_reciprocal,
};
use skyward_core::rotation::EulerAngles;

/// Rigid-body state on a flat, non-rotating earth (spec §3.1, with a quaternion for attitude
/// instead of the seed's sine/cosine pairs of §3.7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AircraftState {
    /// CG position, NED from the origin, m (down = −altitude).
    pub position_ned_m: Vector3<f64>,
    /// Air-relative velocity (u, v, w), body axes, m/s (the seed's u, v, w, spec §3.1).
    pub velocity_body_m_s: Vector3<f64>,
    /// Body rates relative to NED (p, q, r), body axes, rad/s.
    pub omega_body_rad_s: Vector3<f64>,
    /// Attitude quaternion, body relative to NED (skyward-core convention).
    pub attitude: UnitQuaternion<f64>,
}

impl AircraftState {
    /// A state from NED position (m), body velocity (m/s), body rates (rad/s) and Euler angles.
    pub fn from_euler(
        position_ned_m: Vector3<f64>,
        velocity_body_m_s: Vector3<f64>,
        omega_body_rad_s: Vector3<f64>,
        euler: &EulerAngles,
    ) -> Self {
        Self {
            position_ned_m,
            velocity_body_m_s,
            omega_body_rad_s,
            attitude: quat_from_euler(euler),
        }
    }

    /// Geometric altitude, m (= −down).
    #[inline]
    pub fn altitude_m(&self) -> f64 {
        -self.position_ned_m.z
    }

    /// 3-2-1 Euler angles (φ, θ, ψ), rad.
    pub fn euler(&self) -> EulerAngles {
        euler_from_quat(&self.attitude)
    }

    /// Air-relative velocity in NED components, m/s (eq 2-9, §3.8).
    #[inline]
    pub fn air_velocity_ned_m_s(&self) -> Vector3<f64> {
        self.attitude * self.velocity_body_m_s
    }

    /// The same state with a unit quaternion (renormalisation policy: once per step).
    /// Returns `None` if the quaternion is degenerate (zero or non-finite).
    #[inline]
    pub fn renormalized(&self) -> Option<Self> {
        Some(Self {
            attitude: renormalize_by_reciprocal(self.attitude.quaternion())?,
            ..*self
        })
    }

    /// Body-from-NED DCM of the attitude.
    pub fn dcm_body_from_ned(&self) -> nalgebra::Matrix3<f64> {
        dcm_from_quat(&self.attitude)
    }
}

/// Time derivative of [`AircraftState`] (same layout), SI per second.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateDerivative {
    /// Inertial velocity (air-relative + wind), NED, m/s.
    pub velocity_ned_m_s: Vector3<f64>,
    /// d(u, v, w)/dt, body axes, m/s².
    pub accel_body_m_s2: Vector3<f64>,
    /// d(p, q, r)/dt, body axes, rad/s².
    pub omega_dot_body_rad_s2: Vector3<f64>,
    /// Quaternion rate q̇ = ½ q ⊗ (0, ω), 1/s.
    pub attitude_dot: Quaternion<f64>,
}

/// `x + h·ẋ` field by field (`x + ẋ·h` per component; the quaternion is not renormalised:
/// the step renormalises once, after the integrator).
impl OdeState for AircraftState {
    type Derivative = StateDerivative;

    #[inline(always)]
    fn add_scaled(&self, d: &StateDerivative, h: f64) -> Self {
        Self {
            position_ned_m: self.position_ned_m + d.velocity_ned_m_s * h,
            velocity_body_m_s: self.velocity_body_m_s + d.accel_body_m_s2 * h,
            omega_body_rad_s: self.omega_body_rad_s + d.omega_dot_body_rad_s2 * h,
            attitude: UnitQuaternion::new_unchecked(
                self.attitude.quaternion() + d.attitude_dot * h,
            ),
        }
    }
}
