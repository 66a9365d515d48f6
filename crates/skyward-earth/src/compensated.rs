//! Geodetic ↔ earth-fixed conversions in double-double arithmetic ([`twofloat::TwoFloat`]),
//! for an ellipsoid of revolution of semi-major axis a (m) and flattening f (f = 0: the
//! sphere of radius a). The method and its measured accuracy are in the [`crate::shape`]
//! module docs: the final rounding to `f64` is the only error left.

use nalgebra::Vector3;
use twofloat::TwoFloat;

use crate::shape::{Geodetic, LocalPoint};

/// e² = f(2 − f) = 2f − f², exact in double-double for an `f64` flattening.
#[inline]
fn eccentricity_squared(f: f64) -> TwoFloat {
    TwoFloat::from(2.0 * f) - TwoFloat::new_mul(f, f)
}

/// `num / den` to double-double precision: long division with exact residuals (twofloat's
/// own `TwoFloat / TwoFloat` forms 1 − d·(1/d) without a fused multiply-add and so keeps
/// only `f64` precision, measured 1e-16 relative).
#[inline]
fn div(num: TwoFloat, den: TwoFloat) -> TwoFloat {
    let q1 = num.hi() / den.hi();
    let r1 = num - den * q1;
    let q2 = r1.hi() / den.hi();
    let r2 = r1 - den * q2;
    let q3 = r2.hi() / den.hi();
    TwoFloat::new_add(q1, q2) + q3
}

/// The earth-fixed position (m) of `g` (spec nesc-checkcases §3.1):
/// x = (N + h) cos φ cos λ, y = (N + h) cos φ sin λ, z = (N(1 − e²) + h) sin φ,
/// N = a/√(1 − e² sin² φ).
pub fn to_ecef(a_m: f64, f: f64, g: &Geodetic) -> Vector3<f64> {
    let e2 = eccentricity_squared(f);
    let (sin_lat, cos_lat) = TwoFloat::from(g.latitude_rad).sin_cos();
    let (sin_lon, cos_lon) = TwoFloat::from(g.longitude_rad).sin_cos();
    let n = div(TwoFloat::from(a_m), (1.0 - e2 * sin_lat * sin_lat).sqrt());
    let nh_cos = (n + g.altitude_m) * cos_lat;
    Vector3::new(
        f64::from(nh_cos * cos_lon),
        f64::from(nh_cos * sin_lon),
        f64::from((n * (1.0 - e2) + g.altitude_m) * sin_lat),
    )
}

/// The geodetic coordinates of `r` (m), refining `start` (the `f64` Newton iteration's
/// latitude and longitude, good to a few ulp) by one double-double correction step each.
pub fn geodetic(a_m: f64, f: f64, r: &Vector3<f64>, start: &LocalPoint) -> Geodetic {
    let e2 = eccentricity_squared(f);
    let (x, y, z) = (r.x, r.y, r.z);
    let p2 = TwoFloat::new_mul(x, x) + TwoFloat::new_mul(y, y);
    let p = p2.sqrt();
    // Longitude: λ = λ₀ + δλ, δλ = (y cos λ₀ − x sin λ₀)/(x cos λ₀ + y sin λ₀) (the tangent
    // of the angle from λ₀ to the point's meridian).
    let longitude_rad = if p2.hi() > 0.0 {
        let lon0 = y.atan2(x);
        let (s, c) = TwoFloat::from(lon0).sin_cos();
        let num = c * y - s * x;
        let den = c * x + s * y;
        lon0 + f64::from(num) / f64::from(den)
    } else {
        0.0
    };
    // Latitude: one Newton step on F(φ) = p sin φ − z cos φ − e² N sin φ cos φ.
    let lv = &start.level;
    let lat0 = lv.sin_lat.atan2(lv.cos_lat);
    let (s, c) = TwoFloat::from(lat0).sin_cos();
    let w = (1.0 - e2 * s * s).sqrt();
    let n = div(TwoFloat::from(a_m), w);
    let e2_n = e2 * n;
    let fv = p * s - c * z - e2_n * s * c;
    let (sf, cf, e2_nf) = (f64::from(s), f64::from(c), f64::from(e2_n));
    let fp = f64::from(p) * cf + z * sf - e2_nf * (cf - sf) * (cf + sf);
    let latitude_rad = lat0 - f64::from(fv) / fp;
    // Height at φ₀ (stationary in φ).
    let h = p * c + s * z - w * a_m;
    Geodetic {
        latitude_rad,
        longitude_rad,
        altitude_m: f64::from(h),
    }
}
