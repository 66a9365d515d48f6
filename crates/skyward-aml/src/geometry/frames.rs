//! The AML frames on top of skyward-core's rotations: path angles of a velocity, the
//! maneuver-plane DCM, and the angle between two vectors (CLOSS).
//!
//! Spec aml-combat §2.1–§2.2, §2.9. The AML earth frame is skyward-core's NED frame
//! (`x_e` north, `y_e` east, `z_e` down, altitude `H = −z_e`), and the source's 3-2-1 matrix
//! `R_T(ψ, θ, φ) = Rx(φ)·Ry(θ)·Rz(ψ)` (routine CMTRX, with the corrected `Rz`) is
//! [`skyward_core::rotation::dcm_body_from_ned`]: it maps inertial components to the rotated
//! frame's components, `v_frame = R_T · v_inertial`.

use nalgebra::{Matrix3, Vector3};
use skyward_core::fastmath;
use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};

/// Below this ratio of horizontal to total speed the flight is treated as vertical and the
/// heading falls back to a supplied value (spec §2.4 `[DESIGN PROPOSAL]`: `V_h < 1e-6·V`).
pub const VERTICAL_FLIGHT_RATIO: f64 = 1e-6;

/// Heading and path angle of a velocity (the "unrotated maneuverplane" angles ψ̄, θ̄).
///
/// `heading_rad` ψ_m = atan2(ẏ_e, ẋ_e) ∈ (−π, π]; `path_rad` θ_m = atan2(−ż_e, V_h) ∈
/// [−π/2, π/2] (positive climbing). Spec §2.4, EQMOTT step D.1.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathAngles {
    /// Velocity heading ψ_m, rad (0 = north, positive toward east).
    pub heading_rad: f64,
    /// Flight-path angle θ_m, rad (positive up).
    pub path_rad: f64,
}

impl PathAngles {
    /// Path angles of `velocity_ned_m_s`; in vertical flight (`V_h < 1e-6·V`) the heading is
    /// `fallback_heading_rad` (the body yaw of the previous step, spec §2.4).
    pub fn of_velocity(velocity_ned_m_s: &Vector3<f64>, fallback_heading_rad: f64) -> Self {
        let vh = velocity_ned_m_s.x.hypot(velocity_ned_m_s.y);
        let v = velocity_ned_m_s.norm();
        let heading_rad = if vh > VERTICAL_FLIGHT_RATIO * v {
            fastmath::atan2(velocity_ned_m_s.y, velocity_ned_m_s.x)
        } else {
            fallback_heading_rad
        };
        Self {
            heading_rad,
            path_rad: fastmath::atan2(-velocity_ned_m_s.z, vh),
        }
    }

    /// The DCM `R_T(ψ_m, θ_m, φ_m)` of the maneuver plane rolled by `roll_rad` about the
    /// velocity (`v_plane = D_m · v_ned`; spec §2.1 `D_m`, §2.2). Row 2 is the plane normal.
    pub fn plane_dcm(&self, roll_rad: f64) -> Matrix3<f64> {
        dcm_body_from_ned(&EulerAngles::new(roll_rad, self.path_rad, self.heading_rad))
    }
}

/// The angle between two vectors, rad in [0, π] (routine CLOSS, spec §2.9), the cosine
/// clamped to [−1, 1]; 0 when either vector is zero.
#[doc(alias = "CLOSS")]
pub fn angle_between_rad(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let denom = a.norm() * b.norm();
    if denom == 0.0 {
        return 0.0;
    }
    (a.dot(b) / denom).clamp(-1.0, 1.0).acos()
}

/// Wrap an angle into (−π, π], rad (the spec's convention for plane angles, §5.4).
pub fn wrap_half_open_pi(angle_rad: f64) -> f64 {
    let w = skyward_core::rotation::wrap_pi(angle_rad);
    if w <= -core::f64::consts::PI {
        w + core::f64::consts::TAU
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn path_angles_of_a_climbing_north_east_velocity() {
        let v = Vector3::new(100.0, 100.0, -100.0 * 2f64.sqrt());
        let p = PathAngles::of_velocity(&v, 0.0);
        assert!((p.heading_rad - PI / 4.0).abs() < 1e-15);
        assert!((p.path_rad - PI / 4.0).abs() < 1e-15);
    }

    #[test]
    fn vertical_flight_keeps_the_fallback_heading() {
        let p = PathAngles::of_velocity(&Vector3::new(0.0, 0.0, -200.0), 0.7);
        assert_eq!(p.heading_rad, 0.7);
        assert!((p.path_rad - FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn plane_dcm_is_orthonormal_with_x_along_velocity() {
        let v = Vector3::new(-120.0, 250.0, 40.0);
        let p = PathAngles::of_velocity(&v, 0.0);
        let d = p.plane_dcm(1.2);
        assert!((d * d.transpose() - Matrix3::identity()).norm() < 1e-14);
        assert!((d.determinant() - 1.0).abs() < 1e-14);
        let x: Vector3<f64> = d.row(0).transpose();
        assert!((x - v / v.norm()).norm() < 1e-14);
    }

    #[test]
    fn closs_is_the_angle_between_vectors() {
        let a = Vector3::new(1.0, 0.0, 0.0);
        assert!((angle_between_rad(&a, &Vector3::new(1.0, 1.0, 0.0)) - PI / 4.0).abs() < 1e-15);
        assert!((angle_between_rad(&a, &Vector3::new(-3.0, 0.0, 0.0)) - PI).abs() < 1e-15);
        assert_eq!(angle_between_rad(&a, &Vector3::zeros()), 0.0);
    }

    #[test]
    fn wrap_keeps_plus_pi() {
        assert_eq!(wrap_half_open_pi(PI), PI);
        assert!((wrap_half_open_pi(-PI) - PI).abs() < 1e-15);
        assert!((wrap_half_open_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
    }
}
