//! The rotating-earth 6-DOF state ([`EarthState`]): inertial position and velocity, attitude
//! and body rates relative to ECI (spec nesc-checkcases §5), and its derivative.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use skyward_core::frames::{Body, Eci, Rotation};
use skyward_core::integrator::OdeState;
use skyward_core::quaternion::{dcm_from_quat, renormalize_by_reciprocal};

/// Rigid-body state relative to inertial space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthState {
    /// CM position, ECI components, m.
    pub position_eci_m: Vector3<f64>,
    /// CM inertial velocity, ECI components, m/s.
    pub velocity_eci_m_s: Vector3<f64>,
    /// Body angular velocity relative to ECI (p, q, r), body axes, rad/s.
    pub omega_body_rad_s: Vector3<f64>,
    /// Attitude quaternion, body relative to ECI (skyward-core convention: `q * v_body` gives
    /// ECI components).
    pub attitude: UnitQuaternion<f64>,
}

impl EarthState {
    /// C_Body←ECI of the attitude.
    pub fn body_from_eci(&self) -> Rotation<Eci, Body> {
        Rotation::from_dcm_unchecked(dcm_from_quat(&self.attitude))
    }

    /// The same state with a unit quaternion; `None` if it is degenerate.
    #[inline]
    pub fn renormalized(&self) -> Option<Self> {
        Some(Self {
            attitude: renormalize_by_reciprocal(self.attitude.quaternion())?,
            ..*self
        })
    }
}

/// Time derivative of [`EarthState`], SI per second.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthStateDerivative {
    /// ṙ = v, ECI, m/s.
    pub velocity_eci_m_s: Vector3<f64>,
    /// v̇ = g + F/m, ECI, m/s².
    pub accel_eci_m_s2: Vector3<f64>,
    /// ω̇, body axes, rad/s².
    pub omega_dot_body_rad_s2: Vector3<f64>,
    /// q̇ = ½ q ⊗ (0, ω), 1/s.
    pub attitude_dot: Quaternion<f64>,
}

/// Field by field `x + ẋ·h` (the quaternion is renormalised once per step, by the checks).
impl OdeState for EarthState {
    type Derivative = EarthStateDerivative;

    #[inline(always)]
    fn add_scaled(&self, d: &EarthStateDerivative, h: f64) -> Self {
        Self {
            position_eci_m: self.position_eci_m + d.velocity_eci_m_s * h,
            velocity_eci_m_s: self.velocity_eci_m_s + d.accel_eci_m_s2 * h,
            omega_body_rad_s: self.omega_body_rad_s + d.omega_dot_body_rad_s2 * h,
            attitude: UnitQuaternion::new_unchecked(
                self.attitude.quaternion() + d.attitude_dot * h,
            ),
        }
    }
}
