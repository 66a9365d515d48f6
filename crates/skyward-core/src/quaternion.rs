//! Attitude quaternions (body relative to NED) and their kinematics.
//!
//! **Convention.** Hamilton quaternions, scalar first, as in nalgebra
//! (`Quaternion::new(w, x, y, z)`). The attitude quaternion `q` is the active rotation that
//! takes NED axes onto body axes, so it maps **body components to NED components**:
//!
//! ```text
//! v_ned  = q ⊗ (0, v_body) ⊗ q*       (nalgebra: `q * v_body`,  q.to_rotation_matrix() = C_ned←body)
//! v_body = q* ⊗ (0, v_ned) ⊗ q        (nalgebra: `q.inverse() * v_ned`)
//! q      = q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ)   (3-2-1 Euler angles, spec nav4d-707 §2.3)
//! q̇      = ½ q ⊗ (0, ω_body)          (ω_body = (p, q, r), rad/s, body axes)
//! ```
//!
//! `q` and `−q` are the same attitude; functions here do not canonicalise the sign.
//! [`dcm_from_quat`] returns the body-from-NED DCM of [`crate::rotation`] (the transpose of
//! nalgebra's rotation matrix).

use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

use crate::rotation::EulerAngles;

/// Attitude quaternion (body relative to NED, see the module docs) from 3-2-1 Euler angles (rad).
///
/// Closed form of `q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ)`; equals nalgebra's
/// `UnitQuaternion::from_euler_angles(roll, pitch, yaw)`.
pub fn quat_from_euler(euler: &EulerAngles) -> UnitQuaternion<f64> {
    let (sr, cr) = (0.5 * euler.roll_rad).sin_cos();
    let (sp, cp) = (0.5 * euler.pitch_rad).sin_cos();
    let (sy, cy) = (0.5 * euler.yaw_rad).sin_cos();
    UnitQuaternion::new_unchecked(Quaternion::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ))
}

/// 3-2-1 Euler angles (rad) of an attitude quaternion.
///
/// The same as [`crate::rotation::euler_from_dcm_body_from_ned`]`(`[`dcm_from_quat`]`(q))` — same ranges and
/// gimbal-lock convention (roll = 0, yaw absorbs the rotation) — from the seven DCM entries it
/// needs, written out from the quaternion (`C = Rᵀ`, R the NED-from-body matrix of q).
#[inline]
pub fn euler_from_quat(q: &UnitQuaternion<f64>) -> EulerAngles {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    crate::rotation::euler_from_dcm_entries(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y + w * z),
        2.0 * (x * z - w * y),
        2.0 * (x * y - w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// Attitude quaternion from a body-from-NED DCM (`v_body = C · v_ned`).
///
/// `C` must be orthonormal with det +1 (not checked). Sign of the result is unspecified.
pub fn quat_from_dcm(dcm_body_from_ned: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        dcm_body_from_ned.transpose(),
    ))
}

/// Body-from-NED DCM (`v_body = C · v_ned`) of an attitude quaternion.
pub fn dcm_from_quat(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    q.to_rotation_matrix().into_inner().transpose()
}

/// Time derivative of the attitude quaternion, `q̇ = ½ q ⊗ (0, ω_body)`, in 1/s.
///
/// `omega_body_rad_s` = (p, q, r), the body rates relative to NED in body axes, rad/s.
/// `q` need not be exactly unit (useful inside a Runge–Kutta stage).
#[inline(always)]
pub fn quat_derivative(q: &Quaternion<f64>, omega_body_rad_s: &Vector3<f64>) -> Quaternion<f64> {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (p, qr, r) = (omega_body_rad_s.x, omega_body_rad_s.y, omega_body_rad_s.z);
    Quaternion::new(
        -0.5 * (x * p + y * qr + z * r),
        0.5 * (w * p + y * r - z * qr),
        0.5 * (w * qr + z * p - x * r),
        0.5 * (w * r + x * qr - y * p),
    )
}

/// Squared half-angle below which [`quat_step_exact`] uses the Taylor series
/// (|ω|·dt/2 < 0.0316, i.e. |ω| < 3.2 rad/s at 50 Hz). Truncation error of the x⁶ series there
/// is below x⁸/8! ≈ 2.5e-17.
const SERIES_MAX_HALF_ANGLE_SQ: f64 = 1e-3;

/// Exact attitude step for body rates held constant over `dt_s`:
/// `q(t + dt) = q(t) ⊗ (cos(|ω|dt/2), sin(|ω|dt/2)·ω/|ω|)`.
///
/// `omega_body_rad_s` in rad/s (body axes), `dt_s` in s (may be negative). For
/// |ω|·dt/2 < 0.0316 the increment uses Taylor series of cos x and sin x / x to x⁶ (no trig,
/// no square root, error < 1e-16); otherwise `sin_cos`.
///
/// **Normalisation policy:** rounding alone makes the norm drift almost linearly (measured
/// 4e-11 after 10⁶ steps at 1/15 s without correction), so the product is multiplied by the
/// first-order Newton factor (3 − |q|²)/2 — no square root, about 10 flops — which keeps
/// |q| − 1 at rounding level (≈1e-16) indefinitely. An input far from unit norm is pulled
/// towards 1 but not normalised in one step; use [`renormalize`] for that.
#[inline]
pub fn quat_step_exact(
    q: &UnitQuaternion<f64>,
    omega_body_rad_s: &Vector3<f64>,
    dt_s: f64,
) -> UnitQuaternion<f64> {
    let v = omega_body_rad_s * (0.5 * dt_s);
    let x2 = v.norm_squared();
    let (c, s) = if x2 < SERIES_MAX_HALF_ANGLE_SQ {
        // cos x and sin(x)/x to x⁶.
        let c = 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0)));
        let s = 1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 * (1.0 / 5040.0)));
        (c, s)
    } else {
        let x = x2.sqrt();
        let (sx, cx) = x.sin_cos();
        (cx, sx / x)
    };
    let dq = Quaternion::new(c, s * v.x, s * v.y, s * v.z);
    let p = q.quaternion() * dq;
    UnitQuaternion::new_unchecked(p * (0.5 * (3.0 - p.norm_squared())))
}

/// `v_ned = q ⊗ (0, v_body) ⊗ q*` for an attitude quaternion `q` that may be slightly off unit
/// length (an RK stage): nalgebra's `UnitQuaternion * Vector3` with nalgebra's operations in
/// nalgebra's order (t = 2·u × v; v' = w·t + u × t + v, so the same values), always inlined.
#[inline(always)]
pub fn rotate_body_to_ned(q: &Quaternion<f64>, v_body: &Vector3<f64>) -> Vector3<f64> {
    let u = q.vector();
    let t = u.cross(v_body) * 2.0;
    let c = u.cross(&t);
    t * q.w + c + v_body
}

/// Gravity (0, 0, g) NED in body axes, C_body←NED·(0, 0, g), m/s² for `g` in m/s², for the
/// attitude quaternion `q`: nalgebra's inverse rotation written out for a vector along z (the
/// same operations without the products with the zero components: the same values for finite
/// input, up to signs of zero).
#[inline(always)]
pub fn gravity_body_m_s2(q: &Quaternion<f64>, g_m_s2: f64) -> Vector3<f64> {
    // Inverse rotation: vector part u = −(q1, q2, q3); t = 2·u × (0, 0, g);
    // result = (0, 0, g) + w·t + u × t.
    let (w, ux, uy, uz) = (q.w, -q.i, -q.j, -q.k);
    let tx = (uy * g_m_s2) * 2.0;
    let ty = -(ux * g_m_s2) * 2.0;
    let cx = -(uz * ty);
    let cy = uz * tx;
    let cz = ux * ty - uy * tx;
    Vector3::new(w * tx + cx, w * ty + cy, g_m_s2 + cz)
}

/// Normalises a quaternion to unit length, e.g. after integrating [`quat_derivative`].
///
/// Returns `None` if the norm is zero, subnormal or not finite (no attitude can be recovered).
#[inline]
pub fn renormalize(q: &Quaternion<f64>) -> Option<UnitQuaternion<f64>> {
    let n = q.norm();
    if n.is_finite() && n > f64::MIN_POSITIVE {
        Some(UnitQuaternion::new_unchecked(q / n))
    } else {
        None
    }
}

/// [`renormalize`] as `q · (1/|q|)`: one division instead of four (equal to it within
/// rounding, not bit for bit). The rigid-body states of skyward-sim (flat and rotating earth)
/// renormalise this way once per step; `None` as for [`renormalize`].
#[inline]
pub fn renormalize_by_reciprocal(q: &Quaternion<f64>) -> Option<UnitQuaternion<f64>> {
    let n = q.norm();
    if n.is_finite() && n > f64::MIN_POSITIVE {
        Some(UnitQuaternion::new_unchecked(q * (1.0 / n)))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::dcm_body_from_ned;
    use core::f64::consts::FRAC_PI_2;

    #[test]
    fn matches_nalgebra_and_dcm() {
        let e = EulerAngles::new(0.3, -0.4, 2.0);
        let q = quat_from_euler(&e);
        let qn = UnitQuaternion::from_euler_angles(0.3, -0.4, 2.0);
        assert!((q.quaternion() - qn.quaternion()).norm() < 1e-15);
        assert!((dcm_from_quat(&q) - dcm_body_from_ned(&e)).abs().max() < 1e-15);
        // v_body = q⁻¹ v_ned.
        let v_ned = Vector3::new(1.0, 2.0, 3.0);
        assert!((q.inverse() * v_ned - dcm_body_from_ned(&e) * v_ned).norm() < 1e-14);
    }

    #[test]
    fn euler_from_quat_equals_the_dcm_route() {
        use crate::rotation::euler_from_dcm_body_from_ned;
        for (r, p, y) in [
            (0.3, -0.4, 2.0),
            (-2.9, 1.2, -3.0),
            (0.0, 1.55, 0.4),
            (1.0, -0.2, 3.1),
        ] {
            let q = quat_from_euler(&EulerAngles::new(r, p, y));
            let a = euler_from_quat(&q);
            let b = euler_from_dcm_body_from_ned(&dcm_from_quat(&q));
            assert!((a.roll_rad - b.roll_rad).abs() < 1e-12, "{a:?} {b:?}");
            assert!((a.pitch_rad - b.pitch_rad).abs() < 1e-12, "{a:?} {b:?}");
            assert!((a.yaw_rad - b.yaw_rad).abs() < 1e-12, "{a:?} {b:?}");
        }
    }

    #[test]
    fn rotate_helpers_equal_nalgebra_bit_for_bit() {
        for (r, p, y) in [(0.3, -0.2, 1.1), (-2.0, 1.2, -3.0), (0.0, 0.0, 0.0)] {
            let q = quat_from_euler(&EulerAngles::new(r, p, y));
            let v = Vector3::new(230.0, -4.5, 12.25);
            assert_eq!(rotate_body_to_ned(q.quaternion(), &v), q * v);
            // The seed-000 g (32.2 ft/s²), as the 6-DOF uses it.
            let g_m_s2 = 32.2 * crate::units::M_PER_FT;
            let g = q.inverse() * Vector3::new(0.0, 0.0, g_m_s2);
            let mine = gravity_body_m_s2(q.quaternion(), g_m_s2);
            for i in 0..3 {
                // Equal values (signs of zero aside).
                assert!(mine[i] == g[i], "{mine:?} {g:?}");
            }
        }
        // Pitch 90° nose up: gravity points along −x body, magnitude g.
        let up = quat_from_euler(&EulerAngles::new(0.0, FRAC_PI_2, 0.0));
        let g = gravity_body_m_s2(up.quaternion(), 9.8);
        assert!((g - Vector3::new(-9.8, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn yaw_90_quaternion_hand_value() {
        // ψ = 90°: q = (cos 45°, 0, 0, sin 45°); body x points east.
        let q = quat_from_euler(&EulerAngles::new(0.0, 0.0, FRAC_PI_2));
        let h = 0.5f64.sqrt();
        assert!((q.quaternion() - Quaternion::new(h, 0.0, 0.0, h)).norm() < 1e-15);
        assert!((q * Vector3::x() - Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn derivative_of_pure_yaw_rate_is_yaw_rate() {
        // Wings level, r = 0.1 rad/s: ψ̇ = r, so q̇ = d/dt (cos ψ/2, 0, 0, sin ψ/2).
        let psi = 0.7_f64;
        let q = quat_from_euler(&EulerAngles::new(0.0, 0.0, psi));
        let dq = quat_derivative(q.quaternion(), &Vector3::new(0.0, 0.0, 0.1));
        let expected = Quaternion::new(
            -0.05 * (psi / 2.0).sin(),
            0.0,
            0.0,
            0.05 * (psi / 2.0).cos(),
        );
        assert!((dq - expected).norm() < 1e-15);
    }

    #[test]
    fn exact_step_pure_roll_both_branches() {
        for &(p, dt) in &[(0.5, 0.01), (2.0, 0.5), (-3.0, 1.0)] {
            let q = quat_step_exact(&UnitQuaternion::identity(), &Vector3::new(p, 0.0, 0.0), dt);
            let e = euler_from_quat(&q);
            assert!((e.roll_rad - p * dt).abs() < 1e-15, "{p} {dt} {e:?}");
            assert!(e.pitch_rad.abs() < 1e-15 && e.yaw_rad.abs() < 1e-15);
        }
    }

    #[test]
    fn series_and_trig_agree_at_the_switch() {
        let q0 = quat_from_euler(&EulerAngles::new(0.1, 0.2, 0.3));
        let w = Vector3::new(0.6, -0.8, 0.0); // |ω| = 1
        let below = quat_step_exact(&q0, &w, 0.2 * (1.0 - 1e-9));
        let above = quat_step_exact(&q0, &w, 0.2 * (1.0 + 1e-9));
        assert!((below.quaternion() - above.quaternion()).norm() < 1e-9);
    }

    #[test]
    fn renormalize_rejects_zero_and_nan() {
        assert!(renormalize(&Quaternion::new(0.0, 0.0, 0.0, 0.0)).is_none());
        assert!(renormalize_by_reciprocal(&Quaternion::new(0.0, 0.0, 0.0, 0.0)).is_none());
        assert!(
            renormalize_by_reciprocal(&Quaternion::new(f64::INFINITY, 0.0, 0.0, 0.0)).is_none()
        );
        // q·(1/5): 3·0.2 rounds to 0.6000000000000001, one ulp from q/5 = 0.6.
        let q34 = Quaternion::new(3.0, 0.0, 4.0, 0.0);
        let r = renormalize_by_reciprocal(&q34).unwrap();
        assert_eq!(*r.quaternion(), q34 * 0.2);
        assert_eq!(r.w, f64::from_bits(0.6_f64.to_bits() + 1));
        assert_eq!(r.j, 0.8);
        assert_eq!(
            *renormalize(&q34).unwrap().quaternion(),
            Quaternion::new(0.6, 0.0, 0.8, 0.0)
        );
        assert!(renormalize(&Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)).is_none());
        let q = renormalize(&Quaternion::new(2.0, 0.0, 0.0, 0.0)).unwrap();
        assert_eq!(*q.quaternion(), Quaternion::new(1.0, 0.0, 0.0, 0.0));
    }
}
