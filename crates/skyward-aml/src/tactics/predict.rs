//! Predicted own state after a trial maneuver: straight (PRESR) and circular-arc (PRETNW)
//! flight, spec aml-combat §4.12–§4.13.

use super::energy::G_SEED002_M_S2;
use crate::geometry::{plane_roll_rad, Kinematics, PathAngles};
use nalgebra::Vector3;

/// PRESR: constant velocity for `prediction_time_s`; attitude `R_T(ψ_m, θ_m, 0 or 180°)`
/// (spec §4.12).
#[doc(alias = "PRESR")]
pub fn predict_straight(
    position_ned_m: &Vector3<f64>,
    velocity_ned_m_s: &Vector3<f64>,
    path: &PathAngles,
    inverted: bool,
    prediction_time_s: f64,
) -> Kinematics {
    let roll = if inverted { core::f64::consts::PI } else { 0.0 };
    Kinematics {
        position_ned_m: position_ned_m + velocity_ned_m_s * prediction_time_s,
        velocity_ned_m_s: *velocity_ned_m_s,
        dcm_body_from_ned: path.plane_dcm(roll),
    }
}

/// Normal acceleration that bends the path in the plane `ρ` at load factor `n`, m/s²
/// (spec §4.13 `[DESIGN PROPOSAL]`, consistent with the TRYNXT intercept derivation): lift
/// first cancels the out-of-plane gravity `g d̄23`, the in-plane rest minus the gravity along
/// `z_m` bends the path,
/// `a_n = √((n g)² − (g d̄23)²) − g d̄33`, `d̄23 = cos θ_m sin ρ`, `d̄33 = cos θ_m cos ρ`.
/// Negative when gravity wins (the caller predicts straight flight below 1e-3 g).
pub fn turn_normal_acceleration_m_s2(load_factor: f64, path_rad: f64, rho_rad: f64) -> f64 {
    let g = G_SEED002_M_S2;
    let d23 = path_rad.cos() * rho_rad.sin();
    let d33 = path_rad.cos() * rho_rad.cos();
    let in_plane2 = (load_factor * load_factor - d23 * d23).max(0.0);
    g * (in_plane2.sqrt() - d33)
}

/// PRETNW: circular arc of constant speed `V` and normal acceleration `a_n` in the trial plane
/// (plane DCM `D_m = R_T(ψ_m, θ_m, ρ)`, normal `a_n` its second row), tangent to the present
/// velocity and concave toward `−z_m` (spec §4.13):
///
/// ```text
/// R_t = V²/a_n, Ω = (V/R_t)·T_p
/// Δp = D_mᵀ (R_t sin Ω, 0, −R_t (1 − cos Ω)),  v_new = D_mᵀ (V cos Ω, 0, −V sin Ω)
/// CNEW = R_T(ψ_p, θ_p, φ_p), φ_p from the plane normal at the new path angles
/// ```
///
/// With `a_n ≤ 1e-3 g` the prediction is straight flight in the plane (`φ` = its roll).
#[doc(alias = "PRETNW")]
pub fn predict_turn(
    position_ned_m: &Vector3<f64>,
    velocity_ned_m_s: &Vector3<f64>,
    path: &PathAngles,
    rho_rad: f64,
    normal_acceleration_m_s2: f64,
    prediction_time_s: f64,
) -> Kinematics {
    let v = velocity_ned_m_s.norm();
    let dm = path.plane_dcm(rho_rad);
    let normal = Vector3::new(dm[(1, 0)], dm[(1, 1)], dm[(1, 2)]);
    if normal_acceleration_m_s2 <= 1e-3 * G_SEED002_M_S2 || v == 0.0 {
        return Kinematics {
            position_ned_m: position_ned_m + velocity_ned_m_s * prediction_time_s,
            velocity_ned_m_s: *velocity_ned_m_s,
            dcm_body_from_ned: dm,
        };
    }
    let radius = v * v / normal_acceleration_m_s2;
    let omega = v / radius * prediction_time_s;
    let (s, c) = omega.sin_cos();
    let dmt = dm.transpose();
    let dp = dmt * Vector3::new(radius * s, 0.0, -radius * (1.0 - c));
    let v_new = dmt * Vector3::new(v * c, 0.0, -v * s);
    let new_path = PathAngles::of_velocity(&v_new, path.heading_rad);
    let roll = plane_roll_rad(&new_path, &normal);
    Kinematics {
        position_ned_m: position_ned_m + dp,
        velocity_ned_m_s: v_new,
        dcm_body_from_ned: new_path.plane_dcm(roll),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pretnw_end_point_lies_in_the_plane_on_the_chord() {
        // Spec §9.3: a_n·Δp = 0, |Δp| = 2 R_t sin(Ω/2), |v_new| = V.
        let p0 = Vector3::new(0.0, 0.0, -6000.0);
        let v0 = Vector3::new(150.0, -180.0, 30.0);
        let path = PathAngles::of_velocity(&v0, 0.0);
        let rho = 1.3;
        let an = 45.0;
        let k = predict_turn(&p0, &v0, &path, rho, an, 3.0);
        let dp = k.position_ned_m - p0;
        let normal = crate::geometry::plane_normal(&path, rho);
        let v = v0.norm();
        let radius = v * v / an;
        let omega = v / radius * 3.0;
        assert!(normal.dot(&dp).abs() < 1e-9);
        assert!((dp.norm() - 2.0 * radius * (omega / 2.0).sin()).abs() < 1e-9);
        assert!((k.velocity_ned_m_s.norm() - v).abs() < 1e-9);
        // The new attitude has x_b along v_new and the wings (y_b) along the plane normal.
        let c = k.dcm_body_from_ned;
        assert!(((c * k.velocity_ned_m_s) / v - Vector3::x()).norm() < 1e-12);
        assert!(((c * normal) - Vector3::y()).norm() < 1e-9);
    }

    #[test]
    fn level_turn_normal_acceleration_is_g_sqrt_n2_minus_1() {
        let g = G_SEED002_M_S2;
        let a = turn_normal_acceleration_m_s2(2.0, 0.0, core::f64::consts::FRAC_PI_2);
        assert!((a - g * 3f64.sqrt()).abs() < 1e-12);
        // Straight upright n = cos θ_m in the ρ = 0 plane bends nothing.
        let th = -6.23f64.to_radians();
        assert!(turn_normal_acceleration_m_s2(th.cos(), th, 0.0).abs() < 1e-12);
    }

    #[test]
    fn presr_flies_straight_with_the_wings_level_or_inverted() {
        let v = Vector3::new(0.0, 200.0, 0.0);
        let path = PathAngles::of_velocity(&v, 0.0);
        let k = predict_straight(&Vector3::zeros(), &v, &path, true, 3.0);
        assert_eq!(k.position_ned_m, Vector3::new(0.0, 600.0, 0.0));
        assert!(
            (k.dcm_body_from_ned[(2, 2)] + 1.0).abs() < 1e-12,
            "z_b points up when inverted"
        );
    }
}
