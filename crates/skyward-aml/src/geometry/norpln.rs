//! Maneuver planes: the plane normal from the velocity and the plane rotation ρ (NORPLN), the
//! plane's roll angle from a fixed normal, and the rotation ρ_s of the plane through a point
//! (TRYNXT's "plane through the opponent's extrapolated position").
//!
//! Spec aml-combat §2.4 and §4.22. Sign convention of ρ (spec §2.4): for upright level flight
//! ρ = 0 pulls up in the vertical plane, +90° is a level right turn, −90° a level left turn,
//! 180° pulls toward the ground; for any velocity ρ = 0 has its concave side "up".

use super::frames::{PathAngles, VERTICAL_FLIGHT_RATIO};
use nalgebra::Vector3;
use skyward_core::fastmath;

/// Unit normal `a_n` (NED components) of the maneuver plane rotated by `rho_rad` about the
/// velocity: the second row of `R_T(ψ_m, θ_m, ρ)` (routine NORPLN, spec §2.4):
///
/// ```text
/// a_n1 = cos ψ_m sin θ_m sin ρ − sin ψ_m cos ρ
/// a_n2 = cos ψ_m cos ρ + sin ψ_m sin θ_m sin ρ
/// a_n3 = cos θ_m sin ρ
/// ```
#[doc(alias = "NORPLN")]
pub fn plane_normal(path: &PathAngles, rho_rad: f64) -> Vector3<f64> {
    let (sp, cp) = fastmath::sin_cos(path.heading_rad);
    let (st, ct) = fastmath::sin_cos(path.path_rad);
    let (sr, cr) = fastmath::sin_cos(rho_rad);
    Vector3::new(cp * st * sr - sp * cr, cp * cr + sp * st * sr, ct * sr)
}

/// NORPLN in the program's "efficient form" from the unit velocity direction `(x, y, z)`
/// (spec §2.4, with the corrected `F_k = V_h cos ρ`, `F_kk = V_h sin ρ`):
///
/// ```text
/// a_n3 = F_kk ,  a_n2 = (F_k x − a_n3 z y)/(x² + y²) ,  a_n1 = (−a_n3 x z − F_k y)/(x² + y²)
/// ```
///
/// `None` in vertical flight (`V_h < 1e-6`), where the form is singular; use
/// [`plane_normal`] with a fallback heading there.
pub fn plane_normal_from_direction(
    unit_velocity: &Vector3<f64>,
    rho_rad: f64,
) -> Option<Vector3<f64>> {
    let (x, y, z) = (unit_velocity.x, unit_velocity.y, unit_velocity.z);
    let h2 = x * x + y * y;
    let vh = h2.sqrt();
    if vh < VERTICAL_FLIGHT_RATIO {
        return None;
    }
    let (sr, cr) = fastmath::sin_cos(rho_rad);
    let (fk, fkk) = (vh * cr, vh * sr);
    let an3 = fkk;
    Some(Vector3::new(
        (-an3 * x * z - fk * y) / h2,
        (fk * x - an3 * z * y) / h2,
        an3,
    ))
}

/// Roll angle φ_m of the plane with fixed normal `a_n` for the present path angles, rad in
/// (−π, π] (spec §2.4):
/// `φ_m = atan2(a_n3, cos θ_m · (a_n2 cos ψ_m − a_n1 sin ψ_m))`.
pub fn plane_roll_rad(path: &PathAngles, normal_ned: &Vector3<f64>) -> f64 {
    let (sp, cp) = fastmath::sin_cos(path.heading_rad);
    let ct = fastmath::sin_cos(path.path_rad).1;
    fastmath::atan2(normal_ned.z, ct * (normal_ned.y * cp - normal_ned.x * sp))
}

/// Rotation ρ_s (rad, (−π, π]) of the maneuver plane that contains the velocity and the point
/// `to_point_ned_m` (vector from own position to it), with the point on the concave side
/// (TRYNXT, spec §4.22):
///
/// ```text
/// ρ_s = atan2( −ẏ t_x + ẋ t_y ,  (ẋ ż t_x + ẏ ż t_y − V_h² t_z) / V )
/// ```
#[doc(alias = "ROTST")]
pub fn plane_rotation_through(
    velocity_ned_m_s: &Vector3<f64>,
    to_point_ned_m: &Vector3<f64>,
) -> f64 {
    let (vx, vy, vz) = (velocity_ned_m_s.x, velocity_ned_m_s.y, velocity_ned_m_s.z);
    let (tx, ty, tz) = (to_point_ned_m.x, to_point_ned_m.y, to_point_ned_m.z);
    let vh2 = vx * vx + vy * vy;
    let v = velocity_ned_m_s.norm();
    fastmath::atan2(
        -vy * tx + vx * ty,
        (vx * vz * tx + vy * vz * ty - vh2 * tz) / v,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    fn level_north() -> PathAngles {
        PathAngles::default()
    }

    #[test]
    fn sign_convention_of_rho_for_level_flight() {
        // ρ = 0: normal along +y (east) = right wing; the plane is vertical (pull-up).
        assert!((plane_normal(&level_north(), 0.0) - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        // ρ = +90°: normal points down (z_e), the plane is horizontal (level right turn).
        let n = plane_normal(&level_north(), FRAC_PI_2);
        assert!((n - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15);
    }

    #[test]
    fn efficient_form_equals_the_row_of_r_t() {
        for (vx, vy, vz) in [(1.0, 2.0, -0.5), (-3.0, 0.2, 1.0), (0.1, -1.0, -2.0)] {
            let v = Vector3::new(vx, vy, vz);
            let p = PathAngles::of_velocity(&v, 0.0);
            for rho_deg in [-170.0, -90.0, -10.0, 0.0, 33.0, 90.0, 150.0, 180.0] {
                let rho = f64::to_radians(rho_deg);
                let a = plane_normal(&p, rho);
                let b = plane_normal_from_direction(&(v / v.norm()), rho).unwrap();
                assert!((a - b).norm() < 1e-14, "{v:?} {rho_deg}: {a:?} vs {b:?}");
                assert!((a.norm() - 1.0).abs() < 1e-14);
                assert!(
                    a.dot(&v).abs() < 1e-13,
                    "normal is perpendicular to the velocity"
                );
            }
        }
    }

    #[test]
    fn roll_from_normal_inverts_norpln() {
        let v = Vector3::new(-100.0, -230.0, 25.0);
        let p = PathAngles::of_velocity(&v, 0.0);
        for rho_deg in [-179.0, -120.0, -45.0, 0.0, 10.0, 83.0, 135.0, 180.0] {
            let rho = f64::to_radians(rho_deg);
            let phi = plane_roll_rad(&p, &plane_normal(&p, rho));
            let d = crate::geometry::frames::wrap_half_open_pi(phi - rho);
            assert!(d.abs() < 1e-12, "{rho_deg}: {}", phi.to_degrees());
        }
    }

    #[test]
    fn rho_s_puts_the_point_in_the_plane_on_the_concave_side() {
        // Spec §9.3: the range vector's y_m component is zero and its z_m component ≤ 0.
        let v = Vector3::new(180.0, -60.0, 30.0);
        let p = PathAngles::of_velocity(&v, 0.0);
        for t in [
            Vector3::new(3000.0, 2000.0, -500.0),
            Vector3::new(-1500.0, 400.0, 900.0),
            Vector3::new(100.0, -4000.0, 0.0),
            Vector3::new(2000.0, -600.0, 2500.0),
        ] {
            let rho_s = plane_rotation_through(&v, &t);
            let tm = p.plane_dcm(rho_s) * t;
            assert!(tm.y.abs() < 1e-9 * t.norm(), "{t:?}: {tm:?}");
            assert!(tm.z <= 1e-9 * t.norm(), "{t:?}: {tm:?}");
        }
        // Level north, a point to the east and level: a right turn plane (ρ_s = +90°).
        let rho =
            plane_rotation_through(&Vector3::new(200.0, 0.0, 0.0), &Vector3::new(1.0, 1.0, 0.0));
        assert!((rho - FRAC_PI_2).abs() < 1e-15);
        // ... a point straight below: the split-S plane ρ = 180°.
        let rho =
            plane_rotation_through(&Vector3::new(200.0, 0.0, 0.0), &Vector3::new(1.0, 0.0, 1.0));
        assert!((rho.abs() - PI).abs() < 1e-15);
    }
}
