//! Rotations between the earth frames, frame-typed with core's
//! [`Rotation<From, To>`](skyward_core::frames::Rotation): ECI → ECEF at a time, and
//! ECEF → local NED at a geodetic point (spec nesc-checkcases §1.2).

use nalgebra::{Matrix3, Vector3};
use skyward_core::frames::{Ecef, Eci, Ned, Rotation};

/// C_ECEF←ECI at `t_s` for an earth turning at `omega_rad_s` about z: R₃(ω t)
/// (ECI = ECEF at t = 0).
///
/// ```text
/// [  cos ωt   sin ωt   0 ]
/// [ −sin ωt   cos ωt   0 ]
/// [    0        0      1 ]
/// ```
#[inline]
pub fn ecef_from_eci(omega_rad_s: f64, t_s: f64) -> Rotation<Eci, Ecef> {
    let (s, c) = (omega_rad_s * t_s).sin_cos();
    ecef_from_eci_sin_cos(s, c)
}

/// [`ecef_from_eci`] from sin ωt and cos ωt.
#[inline(always)]
pub fn ecef_from_eci_sin_cos(sin_wt: f64, cos_wt: f64) -> Rotation<Eci, Ecef> {
    Rotation::from_dcm_unchecked(Matrix3::new(
        cos_wt, sin_wt, 0.0, -sin_wt, cos_wt, 0.0, 0.0, 0.0, 1.0,
    ))
}

/// Sines and cosines of the geodetic latitude φ and the longitude λ of a point: what the
/// local NED frame needs (no angle is formed on the hot path).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalLevel {
    /// sin φ (geodetic latitude).
    pub sin_lat: f64,
    /// cos φ (≥ 0).
    pub cos_lat: f64,
    /// sin λ.
    pub sin_lon: f64,
    /// cos λ.
    pub cos_lon: f64,
}

impl LocalLevel {
    /// From the geodetic latitude and longitude, rad.
    pub fn from_angles(latitude_rad: f64, longitude_rad: f64) -> Self {
        let (sin_lat, cos_lat) = latitude_rad.sin_cos();
        let (sin_lon, cos_lon) = longitude_rad.sin_cos();
        Self {
            sin_lat,
            cos_lat,
            sin_lon,
            cos_lon,
        }
    }

    /// C_NED←ECEF at this point (spec §1.2):
    ///
    /// ```text
    /// [ −sinφ cosλ   −sinφ sinλ    cosφ ]
    /// [   −sinλ         cosλ        0   ]
    /// [ −cosφ cosλ   −cosφ sinλ   −sinφ ]
    /// ```
    #[inline]
    pub fn ned_from_ecef(&self) -> Rotation<Ecef, Ned> {
        let (sp, cp, sl, cl) = (self.sin_lat, self.cos_lat, self.sin_lon, self.cos_lon);
        Rotation::from_dcm_unchecked(Matrix3::new(
            -sp * cl,
            -sp * sl,
            cp,
            -sl,
            cl,
            0.0,
            -cp * cl,
            -cp * sl,
            -sp,
        ))
    }

    /// The local down direction (unit vector along −normal), ECEF components.
    #[inline]
    pub fn down_ecef(&self) -> Vector3<f64> {
        Vector3::new(
            -self.cos_lat * self.cos_lon,
            -self.cos_lat * self.sin_lon,
            -self.sin_lat,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ned_axes_at_the_origin_and_the_pole() {
        // At 0° N 0° E: north = +z ECEF, east = +y, down = −x.
        let c = LocalLevel::from_angles(0.0, 0.0).ned_from_ecef();
        assert!((c.transform(&Vector3::z()) - Vector3::x()).norm() < 1e-15);
        assert!((c.transform(&Vector3::y()) - Vector3::y()).norm() < 1e-15);
        assert!((c.transform(&Vector3::x()) - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        // At the north pole down is −z.
        let l = LocalLevel::from_angles(core::f64::consts::FRAC_PI_2, 0.3);
        assert!((l.down_ecef() - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        let d = l.ned_from_ecef().inverse().transform(&Vector3::z());
        assert!((d - l.down_ecef()).norm() < 1e-15);
    }

    #[test]
    fn earth_turns_eastward() {
        // A point fixed in ECI on the x axis appears at negative longitude after a while.
        let c = ecef_from_eci(OMEGA, 3600.0);
        let p = c.transform(&Vector3::x());
        assert!(p.y < 0.0);
        assert!((p.y.atan2(p.x) + OMEGA * 3600.0).abs() < 1e-15);
        let back = c.inverse().transform(&p);
        assert!((back - Vector3::x()).norm() < 1e-15);
    }

    const OMEGA: f64 = crate::constants::OMEGA_EARTH_RAD_S;
}
