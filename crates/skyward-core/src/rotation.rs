//! Direction-cosine matrices (DCMs) between the NED, body, wind and stability frames, and
//! Euler angles.
//!
//! Spec nav4d-707 §2.2–§2.4 (seed 000 §2.1–§2.3). A DCM named `dcm_b_from_a` maps the
//! components of a vector in frame `a` to its components in frame `b`:
//! `v_b = dcm_b_from_a · v_a` (a *passive* rotation, a change of coordinates). The inverse is
//! the transpose. Frame definitions are in [`crate::frames`].
//!
//! Elementary frame rotations by an angle `x` (all right-handed):
//!
//! ```text
//! R1(x) = [1 0 0; 0 c s; 0 -s c]   R2(x) = [c 0 -s; 0 1 0; s 0 c]   R3(x) = [c s 0; -s c 0; 0 0 1]
//! ```

use nalgebra::{Matrix3, Vector3};

/// Aircraft attitude relative to NED as 3-2-1 Euler angles, radians (spec nav4d-707 §2.3).
///
/// Rotation sequence from NED to body: yaw ψ about NED z (down), then pitch θ about the new y,
/// then roll φ about the resulting x (body x). Ranges produced by
/// [`euler_from_dcm_body_from_ned`]: φ, ψ ∈ (−π, π], θ ∈ [−π/2, π/2].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EulerAngles {
    /// Bank angle φ, rad; positive right wing down.
    pub roll_rad: f64,
    /// Elevation angle θ, rad; positive nose up.
    pub pitch_rad: f64,
    /// Azimuth (heading) ψ, rad; positive clockwise seen from above, 0 = north.
    pub yaw_rad: f64,
}

impl EulerAngles {
    /// Euler angles from roll φ, pitch θ and yaw ψ, all in radians.
    pub const fn new(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> Self {
        Self {
            roll_rad,
            pitch_rad,
            yaw_rad,
        }
    }
}

/// Threshold on cos θ (= √(C₁₁² + C₁₂²)) below which [`euler_from_dcm_body_from_ned`]
/// treats the attitude as gimbal-locked (|θ| = 90° to within about 1e-9 rad).
pub const GIMBAL_LOCK_COS_PITCH: f64 = 1e-9;

/// DCM that maps NED components into body components, `v_body = C · v_ned`.
///
/// `C = R1(φ)·R2(θ)·R3(ψ)` (spec nav4d-707 §2.3; its transpose is eq 2-9, §3.8):
///
/// ```text
/// [ cθcψ            cθsψ            −sθ  ]
/// [ sφsθcψ − cφsψ   sφsθsψ + cφcψ   sφcθ ]
/// [ cφsθcψ + sφsψ   cφsθsψ − sφcψ   cφcθ ]
/// ```
pub fn dcm_body_from_ned(euler: &EulerAngles) -> Matrix3<f64> {
    let (sp, cp) = euler.roll_rad.sin_cos();
    let (st, ct) = euler.pitch_rad.sin_cos();
    let (sy, cy) = euler.yaw_rad.sin_cos();
    dcm_body_from_ned_sin_cos([sy, cy], [st, ct], [sp, cp])
}

/// [`dcm_body_from_ned`] from the sines and cosines `[sin, cos]` of yaw ψ, pitch θ and roll φ
/// (for callers that hold them already, e.g. built from vector components without
/// trigonometric calls).
#[inline]
pub fn dcm_body_from_ned_sin_cos(
    [sy, cy]: [f64; 2],
    [st, ct]: [f64; 2],
    [sp, cp]: [f64; 2],
) -> Matrix3<f64> {
    Matrix3::new(
        ct * cy,
        ct * sy,
        -st,
        sp * st * cy - cp * sy,
        sp * st * sy + cp * cy,
        sp * ct,
        cp * st * cy + sp * sy,
        cp * st * sy - sp * cy,
        cp * ct,
    )
}

/// DCM that maps body components into NED components, `v_ned = C · v_body` (eq 2-9, §3.8).
///
/// The transpose of [`dcm_body_from_ned`].
pub fn dcm_ned_from_body(euler: &EulerAngles) -> Matrix3<f64> {
    dcm_body_from_ned(euler).transpose()
}

/// 3-2-1 Euler angles (rad) from a body-from-NED DCM (the inverse of [`dcm_body_from_ned`]).
///
/// θ = atan2(−C₁₃, √(C₁₁² + C₁₂²)) (= asin(−C₁₃) for an orthonormal C; never NaN for slightly
/// non-orthonormal input), φ = atan2(C₂₃, C₃₃), ψ = atan2(C₁₂, C₁₁), all quadrant-correct
/// ([`crate::fastmath::atan2`], within 2 ulp of `f64::atan2`).
///
/// **Gimbal lock** (cos θ = √(C₁₁² + C₁₂²) < [`GIMBAL_LOCK_COS_PITCH`]): only φ − ψ (θ = +90°)
/// or φ + ψ (θ = −90°) is defined. Convention: roll is set to 0 and yaw absorbs the whole
/// rotation, ψ = atan2(−C₂₁, C₂₂); θ is returned as exactly ±π/2.
pub fn euler_from_dcm_body_from_ned(c: &Matrix3<f64>) -> EulerAngles {
    euler_from_dcm_entries(
        c[(0, 0)],
        c[(0, 1)],
        c[(0, 2)],
        c[(1, 0)],
        c[(1, 1)],
        c[(1, 2)],
        c[(2, 2)],
    )
}

/// `angle_rad` wrapped into [−π, π), rad (heading and bearing differences).
#[inline]
pub fn wrap_pi(angle_rad: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    let x = angle_rad + PI;
    // `rem_euclid` returns x itself on [0, 2π) (the common case): skip its `fmod` there.
    let t = if (0.0..TAU).contains(&x) {
        x
    } else {
        x.rem_euclid(TAU)
    };
    t - PI
}

/// [`euler_from_dcm_body_from_ned`] from the seven DCM entries it reads (C₁₁, C₁₂, C₁₃, C₂₁,
/// C₂₂, C₂₃, C₃₃ as 0-based `cRC`), so a quaternion can skip building the matrix.
#[inline]
pub(crate) fn euler_from_dcm_entries(
    c00: f64,
    c01: f64,
    c02: f64,
    c10: f64,
    c11: f64,
    c12: f64,
    c22: f64,
) -> EulerAngles {
    // cos θ² ≥ (2·threshold)² is far from gimbal lock whatever the rounding of the squares,
    // so the `hypot` (a libm call) is needed only near the lock (same decision as before).
    let clearly_unlocked =
        c00 * c00 + c01 * c01 >= 4.0 * GIMBAL_LOCK_COS_PITCH * GIMBAL_LOCK_COS_PITCH;
    if !clearly_unlocked && c00.hypot(c01) < GIMBAL_LOCK_COS_PITCH {
        let pitch_rad = if c02 < 0.0 {
            core::f64::consts::FRAC_PI_2
        } else {
            -core::f64::consts::FRAC_PI_2
        };
        return EulerAngles {
            roll_rad: 0.0,
            pitch_rad,
            yaw_rad: (-c10).atan2(c11),
        };
    }
    EulerAngles {
        roll_rad: crate::fastmath::atan2(c12, c22),
        // θ = atan2(−C₁₃, cos θ) with cos θ = √(C₁₁² + C₁₂²) > 0 here: equal to asin(−C₁₃)
        // for an orthonormal C, better conditioned near ±90° and cheaper than libm `asin`.
        pitch_rad: crate::fastmath::atan2(-c02, (c00 * c00 + c01 * c01).sqrt()),
        yaw_rad: crate::fastmath::atan2(c01, c00),
    }
}

/// DCM that maps wind-axis components into body components, `v_body = C · v_wind`.
///
/// Spec nav4d-707 §2.4 / eq 2-14: wind → body is −β about z, then α about y:
/// `C = R2(α)·R3(−β)`. The wind x axis (velocity direction) has body components
/// (cos α cos β, sin β, sin α cos β). Angles in radians.
///
/// ```text
/// [ cαcβ   −cαsβ   −sα ]
/// [ sβ      cβ      0  ]
/// [ sαcβ   −sαsβ    cα ]
/// ```
pub fn dcm_body_from_wind(alpha_rad: f64, beta_rad: f64) -> Matrix3<f64> {
    let (sa, ca) = alpha_rad.sin_cos();
    let (sb, cb) = beta_rad.sin_cos();
    Matrix3::new(ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca)
}

/// DCM that maps stability-axis components into body components, `v_body = C · v_stab`.
///
/// Stability axes are body axes rotated by α about body y (x along the projection of the
/// velocity on the plane of symmetry): `C = R2(α)`, α in radians. Equals
/// [`dcm_body_from_wind`] with β = 0.
pub fn dcm_body_from_stability(alpha_rad: f64) -> Matrix3<f64> {
    let (sa, ca) = alpha_rad.sin_cos();
    Matrix3::new(ca, 0.0, -sa, 0.0, 1.0, 0.0, sa, 0.0, ca)
}

/// Airspeed and aerodynamic angles from the air-relative velocity in body axes.
///
/// Spec nav4d-707 §3.2 (eqs 2-1, 2-2, exact forms): returns `(tas_m_s, alpha_rad, beta_rad)`
/// with V = |v|, α = atan2(w, u) ∈ (−π, π], β = asin(v/V) ∈ [−π/2, π/2] (argument clamped).
/// Input `v_body_m_s` = (u, v, w) in m/s, body axes, relative to the air mass.
///
/// At V = 0 the angles are undefined; this returns `(0, 0, 0)` (α = atan2(0, 0) = 0 and β is
/// set to 0) rather than NaN.
#[inline]
pub fn wind_angles_from_body_velocity(v_body_m_s: &Vector3<f64>) -> (f64, f64, f64) {
    let tas_m_s = v_body_m_s.norm();
    let alpha_rad = v_body_m_s.z.atan2(v_body_m_s.x);
    let beta_rad = if tas_m_s > 0.0 {
        let sin_beta = (v_body_m_s.y / tas_m_s).clamp(-1.0, 1.0);
        // asin(±0) = ±0: symmetric flight (v = 0) skips the libm call, same value.
        if sin_beta == 0.0 {
            sin_beta
        } else {
            sin_beta.asin()
        }
    } else {
        0.0
    };
    (tas_m_s, alpha_rad, beta_rad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_pi_maps_into_minus_pi_to_pi() {
        use core::f64::consts::PI;
        for (a, want) in [
            (0.0, 0.0),
            (3.0 * PI / 2.0, -PI / 2.0),
            (-3.0 * PI / 2.0, PI / 2.0),
            (7.0, 7.0 - 2.0 * PI),
            (-0.1, -0.1),
        ] {
            assert!((wrap_pi(a) - want).abs() < 1e-12, "{a}");
        }
        assert!((wrap_pi(PI) + PI).abs() < 1e-12);
        for k in -50..50 {
            let a = 0.37 * f64::from(k);
            let w = wrap_pi(a);
            assert!(
                (-PI..PI).contains(&w) && {
                    let turns = (a - w) / (2.0 * PI);
                    (turns - turns.round()).abs() < 1e-9
                }
            );
        }
    }
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    fn close(a: &Matrix3<f64>, b: &Matrix3<f64>, tol: f64) -> bool {
        (a - b).abs().max() <= tol
    }

    #[test]
    fn yaw_90_east_heading_puts_north_on_left_wing() {
        // Heading east: north is to the left, i.e. along −y body; east is straight ahead (+x).
        let c = dcm_body_from_ned(&EulerAngles::new(0.0, 0.0, FRAC_PI_2));
        let north_body = c * Vector3::new(1.0, 0.0, 0.0);
        let east_body = c * Vector3::new(0.0, 1.0, 0.0);
        assert!((north_body - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
        assert!((east_body - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn pitch_up_30_deg_gravity_has_forward_component_minus_half_g() {
        // u̇ contains −g·sinθ (eq 2-3): gravity (0,0,g) NED → body x = −g sin30° = −g/2.
        let c = dcm_body_from_ned(&EulerAngles::new(0.0, 30f64.to_radians(), 0.0));
        let g_body = c * Vector3::new(0.0, 0.0, 9.8);
        assert!((g_body.x + 4.9).abs() < 1e-12);
        assert!((g_body.z - 9.8 * 30f64.to_radians().cos()).abs() < 1e-12);
    }

    #[test]
    fn roll_right_30_deg_gravity_goes_to_plus_y_body() {
        // v̇ contains +g·cosθ·sinφ: right wing down → gravity has a +y body component.
        let c = dcm_body_from_ned(&EulerAngles::new(30f64.to_radians(), 0.0, 0.0));
        let g_body = c * Vector3::new(0.0, 0.0, 10.0);
        assert!((g_body.y - 5.0).abs() < 1e-12);
    }

    #[test]
    fn euler_round_trip_all_quadrants() {
        for &(r, p, y) in &[
            (0.3, -0.2, 2.9),
            (-2.5, 1.2, -3.0),
            (3.0, -1.5, 0.1),
            (-0.1, 0.0, -1.7),
        ] {
            let e = EulerAngles::new(r, p, y);
            let back = euler_from_dcm_body_from_ned(&dcm_body_from_ned(&e));
            assert!((back.roll_rad - r).abs() < 1e-12, "{back:?}");
            assert!((back.pitch_rad - p).abs() < 1e-12, "{back:?}");
            assert!((back.yaw_rad - y).abs() < 1e-12, "{back:?}");
        }
    }

    #[test]
    fn gimbal_lock_sets_roll_zero_and_keeps_dcm() {
        for &pitch in &[FRAC_PI_2, -FRAC_PI_2] {
            let e = EulerAngles::new(0.4, pitch, 1.0);
            let c = dcm_body_from_ned(&e);
            let back = euler_from_dcm_body_from_ned(&c);
            assert_eq!(back.roll_rad, 0.0);
            assert_eq!(back.pitch_rad, pitch);
            assert!(close(&dcm_body_from_ned(&back), &c, 1e-12), "{back:?}");
        }
    }

    #[test]
    fn slightly_non_orthonormal_input_gives_no_nan() {
        let mut c = dcm_body_from_ned(&EulerAngles::new(0.0, -FRAC_PI_2, 0.0));
        c[(0, 2)] = 1.0 + 1e-12;
        let e = euler_from_dcm_body_from_ned(&c);
        assert!(e.roll_rad.is_finite() && e.pitch_rad.is_finite() && e.yaw_rad.is_finite());
    }

    #[test]
    fn wind_to_body_matches_eq_2_14() {
        let (alpha, beta) = (0.1_f64, -0.05_f64);
        let (d, y, l) = (1000.0, 200.0, 50_000.0);
        let f = dcm_body_from_wind(alpha, beta) * Vector3::new(-d, y, -l);
        let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());
        assert!((f.x - (-d * ca * cb - y * ca * sb + l * sa)).abs() < 1e-9);
        assert!((f.y - (-d * sb + y * cb)).abs() < 1e-9);
        assert!((f.z - (-d * sa * cb - y * sa * sb - l * ca)).abs() < 1e-9);
    }

    #[test]
    fn wind_x_axis_is_velocity_direction() {
        let v = Vector3::new(200.0, 10.0, 20.0);
        let (tas, alpha, beta) = wind_angles_from_body_velocity(&v);
        assert!((tas - v.norm()).abs() < 1e-12);
        let x_wind_in_body = dcm_body_from_wind(alpha, beta) * Vector3::x();
        assert!((x_wind_in_body * tas - v).norm() < 1e-10);
        assert!(close(
            &dcm_body_from_stability(alpha),
            &dcm_body_from_wind(alpha, 0.0),
            0.0
        ));
    }

    #[test]
    fn wind_angles_hand_values_and_zero_speed() {
        let (tas, alpha, beta) = wind_angles_from_body_velocity(&Vector3::new(1.0, 0.0, 1.0));
        assert!((tas - 2f64.sqrt()).abs() < 1e-15);
        assert!((alpha - FRAC_PI_4).abs() < 1e-15);
        assert_eq!(beta, 0.0);
        // Flying backwards: α in the correct quadrant.
        let (_, alpha, _) = wind_angles_from_body_velocity(&Vector3::new(-1.0, 0.0, 1.0));
        assert!((alpha - 3.0 * FRAC_PI_4).abs() < 1e-15);
        assert_eq!(
            wind_angles_from_body_velocity(&Vector3::zeros()),
            (0.0, 0.0, 0.0)
        );
    }
}
