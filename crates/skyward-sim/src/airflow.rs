//! Stage 3 of the step: the air-relative flow at the aircraft ([`Airflow`]) and its
//! constructor from the 6-DOF state and the air data.

use nalgebra::Vector3;
use skyward_atmos::AirData;

use crate::state::AircraftState;

/// Air-relative flow at the aircraft, SI (spec §3.2, eqs 2-1, 2-2, 2-10…2-13, exact forms).
///
/// Besides the angles it carries their sines and cosines (`sin_alpha` … `cos_beta`), taken
/// from the velocity components by [`Airflow::from_state`] (cos α cos β = u/V, sin β = v/V,
/// …) so that the wind→body rotation of [`crate::BodyLoads::from_wind_forces`] needs no trigonometry.
/// They must agree with `alpha_rad`/`beta_rad`: build an `Airflow` with
/// [`Airflow::from_state`], or set the angles through [`Airflow::set_angles`]. They are not
/// serialised.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Airflow {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    /// True airspeed V = |(u, v, w)|, m/s (air-relative).
    pub tas_m_s: f64,
    /// Fuselage angle of attack α = atan2(w, u), rad.
    pub alpha_rad: f64,
    /// Sideslip β = asin(v / V), rad.
    pub beta_rad: f64,
    /// Mach number V / a.
    pub mach: f64,
    /// Dynamic pressure q̄ = ½ρV², Pa.
    pub qbar_pa: f64,
    /// Body roll rate p, rad/s.
    pub p_rad_s: f64,
    /// Body pitch rate q, rad/s.
    pub q_rad_s: f64,
    /// Body yaw rate r, rad/s.
    pub r_rad_s: f64,
    /// sin α (dimensionless), consistent with `alpha_rad`.
    #[serde(skip)]
    pub sin_alpha: f64,
    /// cos α (dimensionless), consistent with `alpha_rad`.
    #[serde(skip)]
    pub cos_alpha: f64,
    /// sin β (dimensionless), consistent with `beta_rad`.
    #[serde(skip)]
    pub sin_beta: f64,
    /// cos β (dimensionless), consistent with `beta_rad`.
    #[serde(skip)]
    pub cos_beta: f64,
}

impl Default for Airflow {
    /// All zero (α = β = 0, so cos α = cos β = 1).
    fn default() -> Self {
        Self {
            altitude_m: 0.0,
            tas_m_s: 0.0,
            alpha_rad: 0.0,
            beta_rad: 0.0,
            mach: 0.0,
            qbar_pa: 0.0,
            p_rad_s: 0.0,
            q_rad_s: 0.0,
            r_rad_s: 0.0,
            sin_alpha: 0.0,
            cos_alpha: 1.0,
            sin_beta: 0.0,
            cos_beta: 1.0,
        }
    }
}

impl Airflow {
    /// Sets α and β (rad) together with their sines and cosines (by `sin_cos`).
    pub fn set_angles(&mut self, alpha_rad: f64, beta_rad: f64) {
        self.alpha_rad = alpha_rad;
        self.beta_rad = beta_rad;
        (self.sin_alpha, self.cos_alpha) = alpha_rad.sin_cos();
        (self.sin_beta, self.cos_beta) = beta_rad.sin_cos();
    }
}

impl Airflow {
    /// Stage 3: airflow from the state and air data (exact α = atan2(w, u), β = asin(v/V)).
    ///
    /// α comes from [`skyward_core::fastmath::atan2`] (no libm call; within 1 ulp of
    /// `f64::atan2` over the flight range, 2 ulp anywhere). The sines and cosines of α and β
    /// come straight from the velocity components (cos α = u/√(u²+w²), sin α = w/√(u²+w²),
    /// sin β = v/V, cos β = √(u²+w²)/V, one reciprocal each), equal to `sin_cos` of the angles
    /// within rounding; in symmetric flight (v = 0) V = √(u²+w²) and β = 0, cos β = 1 exactly.
    #[inline(always)]
    pub fn from_state(x: &AircraftState, air: &AirData) -> Self {
        Self::from_body_velocity(
            x.altitude_m(),
            &x.velocity_body_m_s,
            &x.omega_body_rad_s,
            air,
        )
    }

    /// Stage 3 from its inputs: altitude `altitude_m` (m), the air-relative velocity
    /// `v` = (u, v, w) in body axes (m/s), the body rates relative to the air mass `omega`
    /// (p, q, r; rad/s, body axes) and the air data. [`Airflow::from_state`] is this for the
    /// flat-earth state; the rotating-earth 6-DOF passes the velocity through the wind and
    /// the rates relative to the earth.
    #[inline(always)]
    pub fn from_body_velocity(
        altitude_m: f64,
        v: &Vector3<f64>,
        omega: &Vector3<f64>,
        air: &AirData,
    ) -> Self {
        let xz2 = v.x * v.x + v.z * v.z;
        let v_xz_m_s = xz2.sqrt();
        let alpha_rad = skyward_core::fastmath::atan2(v.z, v.x);
        let (sin_alpha, cos_alpha) = if v_xz_m_s > 0.0 {
            let inv = 1.0 / v_xz_m_s;
            (v.z * inv, v.x * inv)
        } else {
            alpha_rad.sin_cos()
        };
        let (tas_m_s, beta_rad, sin_beta, cos_beta) = if v.y == 0.0 {
            (v_xz_m_s, v.y, v.y, 1.0)
        } else {
            Self::sideslip(v.y, xz2, v_xz_m_s)
        };
        Self {
            altitude_m,
            tas_m_s,
            alpha_rad,
            beta_rad,
            mach: tas_m_s * (1.0 / air.speed_of_sound_m_s),
            qbar_pa: 0.5 * air.density_kg_m3 * tas_m_s * tas_m_s,
            p_rad_s: omega.x,
            q_rad_s: omega.y,
            r_rad_s: omega.z,
            sin_alpha,
            cos_alpha,
            sin_beta,
            cos_beta,
        }
    }

    /// (V, β, sin β, cos β) for v ≠ 0 (or NaN), from v, u² + w² and √(u² + w²).
    #[inline]
    fn sideslip(vy: f64, xz2: f64, v_xz_m_s: f64) -> (f64, f64, f64, f64) {
        let tas_m_s = (xz2 + vy * vy).sqrt();
        if tas_m_s > 0.0 {
            let inv = 1.0 / tas_m_s;
            let sin_beta = (vy * inv).clamp(-1.0, 1.0);
            (
                tas_m_s,
                skyward_core::fastmath::asin(sin_beta),
                sin_beta,
                (v_xz_m_s * inv).min(1.0),
            )
        } else {
            (tas_m_s, 0.0, 0.0, 1.0)
        }
    }
}
