//! The earth's shape and the conversions between geodetic coordinates and earth-fixed
//! positions ([`EarthShape`]): flat, spherical, or an ellipsoid of revolution (WGS-84).
//!
//! Spec nesc-checkcases §3.1 (forward: N = a/√(1 − e² sin²φ); x = (N + h) cosφ cosλ,
//! y = (N + h) cosφ sinλ, z = (N(1 − e²) + h) sinφ) and §3.2 (sphere: h = |r| − R, latitude =
//! geocentric = geodetic).
//!
//! **ECEF → geodetic on the ellipsoid.** Newton's method on the reduced (parametric) latitude β
//! of the foot point, in sines and cosines only (no trigonometric call): the foot point
//! (a cos β, b sin β) is where the normal through the point meets the meridian ellipse,
//! F(β) = a p sin β − b z cos β − (a² − b²) sin β cos β = 0, p = √(x² + y²). The start
//! (sin β, cos β) ∝ (a z, b p) is exact on the surface; its error is about e²·h/a (5e-5 rad at
//! 100 km), so two Newton steps reach rounding level (measured: 2e-12 rad after the second at
//! 100 km; then d² ≈ 1e-23) — the loop stops after a step below 1e-9 rad, at most
//! [`MAX_NEWTON_STEPS`]. Each step turns (sin β, cos β) by the Newton correction and
//! renormalises (an exact rotation by atan(Δ), so still quadratic; for small steps by the
//! series of 1/√(1 + Δ²), no square root). Then
//! tan φ = (a/b) tan β and h = p cos φ + z sin φ − a√(1 − e² sin² φ) (h is stationary in φ
//! there, so a latitude error of δ moves it by ~a δ² only). Valid at the poles (p = 0:
//! β = ±90°, longitude set to 0) and down to the centre's neighbourhood (not at r = 0).
//!
//! **Accuracy of the output conversions.** [`EarthShape::to_ecef`] and
//! [`EarthShape::geodetic`] (sphere and ellipsoid) are compensated: they evaluate in
//! double-double arithmetic ([`twofloat`], error-free sums and products, ~106 bits) so that the
//! final rounding to `f64` is the only error left. Forward: sin/cos of φ and λ, N, (N + h) and
//! the products in double-double, rounded once per coordinate. Inverse: the Newton iteration
//! above gives φ₀ and libm's `atan2` gives λ₀ to a few ulp; one correction step each in
//! double-double then removes that error: δλ = (y cos λ₀ − x sin λ₀)/(x cos λ₀ + y sin λ₀)
//! and δφ = −F(φ₀)/F′(φ₀) with F(φ) = p sin φ − z cos φ − e² N sin φ cos φ (zero on the
//! normal through the point; F′ ≈ p cos φ + z sin φ − e² N cos 2φ is needed to a few digits
//! only), and h = p cos φ₀ + z sin φ₀ − a√(1 − e² sin² φ₀) in double-double (h is stationary
//! in φ, so φ₀'s error of ~1e-16 rad moves it by ~1e-26 m). Measured against a 256-bit
//! reference (astro-float, in the crate's tests) over a dense grid and 20,000 random points,
//! −1 km … 100 km, every latitude, poles included: every output within 0.5 ulp (+ 1e-20
//! relative) of the exact value, i.e. the distance between the computed and the exact result
//! is that of the last rounding alone: ≤ 6.7e-10 m for ECEF (1 ulp of 6.4e6 m is 9.3e-10 m),
//! and, for the geodetic triple, ≤ 1e-9 m wherever `f64` radians can hold a position that
//! closely (a longitude |λ| ≥ 2 rad at the equator has an ulp of 2.8e-9 m: there the bound
//! is that half ulp).
//!
//! The hot path ([`EarthShape::local_point`], [`EarthShape::altitude_m`]) stays in `f64`:
//! within a few ulp (≤ 5e-9 m), which is far inside any dynamics tolerance.
//!
//! **Flat earth.** The earth-fixed axes are the north-east-down axes of an origin on the
//! ground (x north, y east, z down), so the local NED frame is those axes everywhere and the
//! altitude is −z. Latitude and longitude are printed as the origin's plus the north and east
//! displacement over the sphere radius [`crate::constants::SPHERE_RADIUS_M`] (a display
//! convention: nothing in the flat dynamics depends on them).

use nalgebra::Vector3;

use crate::compensated;
use crate::constants::{SPHERE_RADIUS_M, WGS84_A_M, WGS84_F};
use crate::frames::LocalLevel;

/// At most this many Newton steps in the ECEF → geodetic conversion (two suffice up to
/// 1,000 km; the loop ends as soon as a step is below 1e-9 rad).
pub const MAX_NEWTON_STEPS: usize = 6;

/// A geodetic position: geodetic latitude (normal to the ellipsoid), longitude east, height
/// above the ellipsoid (or sphere, or flat ground).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Geodetic {
    /// Geodetic latitude φ, rad, north positive, in [−π/2, π/2].
    pub latitude_rad: f64,
    /// Longitude λ, rad, east positive, in (−π, π].
    pub longitude_rad: f64,
    /// Height above the reference surface, m.
    pub altitude_m: f64,
}

/// What the dynamics needs of a position at every derivative evaluation: the altitude and the
/// local level (sines and cosines of φ and λ) — no angle is formed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalPoint {
    /// Height above the reference surface, m.
    pub altitude_m: f64,
    /// The local NED frame (see [`LocalLevel::ned_from_ecef`]).
    pub level: LocalLevel,
}

/// The reference surface of the earth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EarthShape {
    /// Flat ground; earth-fixed axes are NED of the origin (see the module docs).
    Flat {
        /// Latitude printed at the origin, rad.
        origin_latitude_rad: f64,
        /// Longitude printed at the origin, rad.
        origin_longitude_rad: f64,
    },
    /// A sphere of the given radius, m.
    Sphere {
        /// Radius R, m.
        radius_m: f64,
    },
    /// An ellipsoid of revolution about z.
    Ellipsoid {
        /// Semi-major axis a, m.
        a_m: f64,
        /// Flattening f.
        f: f64,
    },
}

/// The NED-equals-ECEF level of the flat earth: the formula of
/// [`LocalLevel::ned_from_ecef`] gives the identity for sin φ = −1, cos φ = 0, λ = 0.
const FLAT_LEVEL: LocalLevel = LocalLevel {
    sin_lat: -1.0,
    cos_lat: 0.0,
    sin_lon: 0.0,
    cos_lon: 1.0,
};

impl EarthShape {
    /// WGS-84 (spec §3.1).
    pub const WGS84: Self = Self::Ellipsoid {
        a_m: WGS84_A_M,
        f: WGS84_F,
    };
    /// The check-cases' sphere, R = 6,371,007.1809 m (spec §3.2).
    pub const NESC_SPHERE: Self = Self::Sphere {
        radius_m: SPHERE_RADIUS_M,
    };

    /// Earth-fixed position (m) of a geodetic point.
    pub fn to_ecef(&self, g: &Geodetic) -> Vector3<f64> {
        match *self {
            Self::Flat {
                origin_latitude_rad,
                origin_longitude_rad,
            } => Vector3::new(
                (g.latitude_rad - origin_latitude_rad) * SPHERE_RADIUS_M,
                (g.longitude_rad - origin_longitude_rad)
                    * SPHERE_RADIUS_M
                    * origin_latitude_rad.cos(),
                -g.altitude_m,
            ),
            Self::Sphere { radius_m } => compensated::to_ecef(radius_m, 0.0, g),
            Self::Ellipsoid { a_m, f } => compensated::to_ecef(a_m, f, g),
        }
    }

    /// Altitude and local level of the earth-fixed position `r_ecef_m` (m): the hot-path form
    /// of [`EarthShape::geodetic`] (no `atan2`).
    #[inline]
    pub fn local_point(&self, r_ecef_m: &Vector3<f64>) -> LocalPoint {
        match *self {
            Self::Flat { .. } => LocalPoint {
                altitude_m: -r_ecef_m.z,
                level: FLAT_LEVEL,
            },
            Self::Sphere { radius_m } => {
                let (x, y, z) = (r_ecef_m.x, r_ecef_m.y, r_ecef_m.z);
                let p = (x * x + y * y).sqrt();
                let r = (p * p + z * z).sqrt();
                let (sin_lon, cos_lon) = lon_sin_cos(x, y, p);
                let inv_r = 1.0 / r;
                LocalPoint {
                    altitude_m: r - radius_m,
                    level: LocalLevel {
                        sin_lat: z * inv_r,
                        cos_lat: p * inv_r,
                        sin_lon,
                        cos_lon,
                    },
                }
            }
            Self::Ellipsoid { a_m, f } => ellipsoid_local_point(a_m, f, r_ecef_m),
        }
    }

    /// Height above the reference surface (m) of the earth-fixed position `r_m` (m) — or of
    /// an ECI position: the ellipsoid and the sphere are symmetric about z, so only
    /// p = √(x² + y²) and z enter, which the earth's rotation leaves unchanged (flat earth:
    /// ECI = ECEF). The hot-path form of [`EarthShape::local_point`]'s altitude: one Newton
    /// step from the surface start and no latitude normalisation. h is stationary in the
    /// foot point's latitude, so the one-step error δ (below 2e-11 rad up to 100 km) moves it
    /// by about R·δ²/2 < 1e-12 m: the same altitude as [`EarthShape::local_point`] to
    /// rounding (tested to a few ulp of the radius, 5e-9 m).
    #[inline]
    pub fn altitude_m(&self, r_m: &Vector3<f64>) -> f64 {
        match *self {
            Self::Flat { .. } => -r_m.z,
            Self::Sphere { radius_m } => r_m.norm() - radius_m,
            Self::Ellipsoid { a_m, f } => {
                let a = a_m;
                let b = a * (1.0 - f);
                let a2_b2 = (a - b) * (a + b);
                let (z, p) = (r_m.z, (r_m.x * r_m.x + r_m.y * r_m.y).sqrt());
                let (s0, c0) = (a * z, b * p);
                let n = 1.0 / (s0 * s0 + c0 * c0).sqrt();
                let (s, c) = (s0 * n, c0 * n);
                let fv = a * p * s - b * z * c - a2_b2 * s * c;
                let fp = a * p * c + b * z * s - a2_b2 * (c * c - s * s);
                let d = fv / fp;
                let d2 = d * d;
                let k = 1.0 - d2 * (0.5 - 0.375 * d2);
                let (s, c) = ((s - d * c) * k, (c + d * s) * k);
                // Distance to the foot point (a cos β, b sin β) along the normal, signed.
                let (dp, dz) = (p - a * c, z - b * s);
                let h = (dp * dp + dz * dz).sqrt();
                // Outside when the offset points along the outward normal (b cos β, a sin β).
                if dp * (b * c) + dz * (a * s) >= 0.0 {
                    h
                } else {
                    -h
                }
            }
        }
    }

    /// `true` when the position is certainly above the reference surface, without the
    /// geodetic conversion: outside the sphere of the semi-major axis (every point of the
    /// ellipsoid is within `a` of the centre), outside the sphere, or above flat ground. The
    /// distance from the centre is the same in ECI and ECEF. `false` means "compute the
    /// altitude" (not "below").
    #[inline]
    pub fn surely_above_surface(&self, r_m: &Vector3<f64>) -> bool {
        match *self {
            Self::Flat { .. } => r_m.z < 0.0,
            Self::Sphere { radius_m } => r_m.norm_squared() > radius_m * radius_m,
            Self::Ellipsoid { a_m, .. } => r_m.norm_squared() > a_m * a_m,
        }
    }

    /// Geodetic coordinates of the earth-fixed position `r_ecef_m` (m).
    pub fn geodetic(&self, r_ecef_m: &Vector3<f64>) -> Geodetic {
        match *self {
            Self::Flat {
                origin_latitude_rad,
                origin_longitude_rad,
            } => Geodetic {
                latitude_rad: origin_latitude_rad + r_ecef_m.x / SPHERE_RADIUS_M,
                longitude_rad: origin_longitude_rad
                    + r_ecef_m.y / (SPHERE_RADIUS_M * origin_latitude_rad.cos()),
                altitude_m: -r_ecef_m.z,
            },
            Self::Sphere { radius_m } => compensated::geodetic(
                radius_m,
                0.0,
                r_ecef_m,
                &ellipsoid_local_point(radius_m, 0.0, r_ecef_m),
            ),
            Self::Ellipsoid { a_m, f } => {
                compensated::geodetic(a_m, f, r_ecef_m, &ellipsoid_local_point(a_m, f, r_ecef_m))
            }
        }
    }
}

/// (sin λ, cos λ) from x, y and p = √(x² + y²); λ = 0 on the axis (p = 0).
#[inline(always)]
fn lon_sin_cos(x: f64, y: f64, p: f64) -> (f64, f64) {
    if p > 0.0 {
        let inv = 1.0 / p;
        (y * inv, x * inv)
    } else {
        (0.0, 1.0)
    }
}

/// The Newton iteration of the module docs.
#[inline]
fn ellipsoid_local_point(a: f64, f: f64, r: &Vector3<f64>) -> LocalPoint {
    let b = a * (1.0 - f);
    let e2 = f * (2.0 - f);
    let a2_b2 = (a - b) * (a + b);
    let (x, y, z) = (r.x, r.y, r.z);
    let p = (x * x + y * y).sqrt();
    let (sin_lon, cos_lon) = lon_sin_cos(x, y, p);
    // Start: exact on the surface.
    let (mut s, mut c) = (a * z, b * p);
    let n = 1.0 / (s * s + c * c).sqrt();
    s *= n;
    c *= n;
    for _ in 0..MAX_NEWTON_STEPS {
        let fv = a * p * s - b * z * c - a2_b2 * s * c;
        let fp = a * p * c + b * z * s - a2_b2 * (c * c - s * s);
        let d = fv / fp;
        let (s1, c1) = (s - d * c, c + d * s);
        // |(s1, c1)|² = 1 + d² for a unit (s, c): for a small step 1/√(1 + d²) is
        // 1 − d²/2 + 3d⁴/8 to within 5d⁶/16 (< 1e-18 for |d| < 1e-3), no square root.
        let d2 = d * d;
        let n = if d2 < 1e-6 {
            1.0 - d2 * (0.5 - 0.375 * d2)
        } else {
            1.0 / (s1 * s1 + c1 * c1).sqrt()
        };
        s = s1 * n;
        c = c1 * n;
        // (A NaN step ends the loop too.)
        if d.abs() <= 1e-9 || d.is_nan() {
            break;
        }
    }
    // Geodetic latitude: tan φ = (a/b) tan β.
    let (sp, cp) = (a * s, b * c);
    let n = 1.0 / (sp * sp + cp * cp).sqrt();
    let (sin_lat, cos_lat) = (sp * n, cp * n);
    let altitude_m = p * cos_lat + z * sin_lat - a * (1.0 - e2 * sin_lat * sin_lat).sqrt();
    LocalPoint {
        altitude_m,
        level: LocalLevel {
            sin_lat,
            cos_lat,
            sin_lon,
            cos_lon,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::WGS84_A_M;

    #[test]
    fn equator_and_pole_hand_values() {
        let w = EarthShape::WGS84;
        let r = w.to_ecef(&Geodetic {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            altitude_m: 9144.0,
        });
        assert_eq!(r, Vector3::new(WGS84_A_M + 9144.0, 0.0, 0.0));
        // 30,000 ft on the equator: 20,955,646.3255 ft from the centre (spec §3.1, sim 05).
        assert!((r.x / 0.3048 - 20_955_646.325_5).abs() < 1e-4);
        let pole = Vector3::new(0.0, 0.0, 6_356_752.314_245 + 100.0);
        let g = w.geodetic(&pole);
        assert_eq!(g.latitude_rad, core::f64::consts::FRAC_PI_2);
        assert_eq!(g.longitude_rad, 0.0);
        assert!((g.altitude_m - 100.0).abs() < 1e-6, "{g:?}");
    }

    #[test]
    fn sphere_altitude_is_radius_minus_r() {
        let s = EarthShape::NESC_SPHERE;
        let g = Geodetic {
            latitude_rad: 0.4,
            longitude_rad: -2.0,
            altitude_m: 9144.0,
        };
        let r = s.to_ecef(&g);
        assert!((r.norm() - SPHERE_RADIUS_M - 9144.0).abs() < 1e-8);
        let back = s.geodetic(&r);
        assert!((back.latitude_rad - 0.4).abs() < 1e-15);
        assert!((back.longitude_rad + 2.0).abs() < 1e-15);
    }

    #[test]
    fn flat_earth_is_ned_of_the_origin() {
        let f = EarthShape::Flat {
            origin_latitude_rad: 0.0,
            origin_longitude_rad: 0.0,
        };
        let lp = f.local_point(&Vector3::new(10.0, 20.0, -300.0));
        assert_eq!(lp.altitude_m, 300.0);
        let c = lp.level.ned_from_ecef();
        assert_eq!(*c.dcm(), nalgebra::Matrix3::identity());
    }
}
