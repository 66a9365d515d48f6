//! Geodetic ↔ ECEF against an independent 192-bit reference (astro-float), over a dense grid
//! and a property test: −1 km … 100 km, every latitude, poles included, WGS-84 and the
//! sphere. The bound is the last rounding: every output within half an ulp of the exact value
//! (plus 1e-11 m, 1 % of the 1e-9 m budget, for the double-double's own error), and the
//! distance between the computed and the exact result ≤ 1e-9 m (for the geodetic triple,
//! where f64 radians can hold the position that closely; see `geodetic_bound_m`).

use astro_float::{BigFloat, Consts, Radix, RoundingMode};
use nalgebra::Vector3;
use proptest::prelude::*;
use skyward_earth::constants::{SPHERE_RADIUS_M, WGS84_A_M, WGS84_F};
use skyward_earth::{EarthShape, Geodetic};

const P: usize = 192;
const RM: RoundingMode = RoundingMode::ToEven;
/// The double-double's allowance beyond the last rounding, m.
const SLACK_M: f64 = 1e-11;
/// The bound on the distance between the computed and the exact result, m.
const BOUND_M: f64 = 1e-9;

/// A 192-bit evaluator.
struct Big {
    cc: Consts,
}

impl Big {
    fn new() -> Self {
        Self {
            cc: Consts::new().unwrap(),
        }
    }
    fn f(&self, x: f64) -> BigFloat {
        BigFloat::from_f64(x, P)
    }
    fn value_f64(&mut self, x: &BigFloat) -> f64 {
        if x.is_zero() {
            return 0.0;
        }
        let s = x.format(Radix::Dec, RM, &mut self.cc).unwrap();
        s.parse().unwrap_or_else(|_| panic!("{s}"))
    }
    fn sin(&mut self, x: &BigFloat) -> BigFloat {
        x.sin(P, RM, &mut self.cc)
    }
    fn cos(&mut self, x: &BigFloat) -> BigFloat {
        x.cos(P, RM, &mut self.cc)
    }
    /// atan2(y, x) from atan.
    fn atan2(&mut self, y: &BigFloat, x: &BigFloat) -> BigFloat {
        let pi = self.cc.pi(P, RM);
        if x.is_zero() {
            let half = pi.div(&self.f(2.0), P, RM);
            return if y.is_negative() { half.neg() } else { half };
        }
        let a = y.div(x, P, RM).atan(P, RM, &mut self.cc);
        if x.is_positive() {
            a
        } else if y.is_negative() {
            a.sub(&pi, P, RM)
        } else {
            a.add(&pi, P, RM)
        }
    }
}

fn add(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.add(b, P, RM)
}
fn sub(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.sub(b, P, RM)
}
fn mul(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.mul(b, P, RM)
}
fn div(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.div(b, P, RM)
}

/// e² and N(φ) = a/√(1 − e² sin² φ) exactly for the f64 constants a, f.
fn e2(big: &Big, f: f64) -> BigFloat {
    let f = big.f(f);
    sub(&mul(&big.f(2.0), &f), &mul(&f, &f))
}

/// The exact ECEF of `g`.
fn exact_ecef(big: &mut Big, a: f64, f: f64, g: &Geodetic) -> [BigFloat; 3] {
    let e2 = e2(big, f);
    let (lat, lon, h) = (
        big.f(g.latitude_rad),
        big.f(g.longitude_rad),
        big.f(g.altitude_m),
    );
    let (sl, cl) = (big.sin(&lat), big.cos(&lat));
    let (so, co) = (big.sin(&lon), big.cos(&lon));
    let one = big.f(1.0);
    let n = div(&big.f(a), &sub(&one, &mul(&e2, &mul(&sl, &sl))).sqrt(P, RM));
    let nh_cos = mul(&add(&n, &h), &cl);
    [
        mul(&nh_cos, &co),
        mul(&nh_cos, &so),
        mul(&add(&mul(&n, &sub(&one, &e2)), &h), &sl),
    ]
}

/// The exact geodetic (φ, λ, h) of the f64 point `r`: Newton on
/// F(φ) = p sin φ − z cos φ − e² N sin φ cos φ with its exact derivative, from the
/// geocentric-like start atan2(z, p(1 − e²)) (five quadratic steps from ~1e-3 rad: ~1e-90, below the 192-bit precision).
fn exact_geodetic(big: &mut Big, a: f64, f: f64, r: &Vector3<f64>) -> [BigFloat; 3] {
    let e2 = e2(big, f);
    let one = big.f(1.0);
    let (x, y, z) = (big.f(r.x), big.f(r.y), big.f(r.z));
    let p = add(&mul(&x, &x), &mul(&y, &y)).sqrt(P, RM);
    let lon = if p.is_zero() {
        big.f(0.0)
    } else {
        big.atan2(&y, &x)
    };
    let mut lat = big.atan2(&z, &mul(&p, &sub(&one, &e2)));
    let big_a = big.f(a);
    for _ in 0..5 {
        let (s, c) = (big.sin(&lat), big.cos(&lat));
        let w2 = sub(&one, &mul(&e2, &mul(&s, &s)));
        let n = div(&big_a, &w2.sqrt(P, RM));
        let sc = mul(&s, &c);
        let fv = sub(&sub(&mul(&p, &s), &mul(&z, &c)), &mul(&mul(&e2, &n), &sc));
        // N′ = N e² s c/(1 − e² s²); F′ = p c + z s − e²(N′ s c + N (c² − s²)).
        let n_prime = div(&mul(&mul(&n, &e2), &sc), &w2);
        let c2_s2 = sub(&mul(&c, &c), &mul(&s, &s));
        let fp = sub(
            &add(&mul(&p, &c), &mul(&z, &s)),
            &mul(&e2, &add(&mul(&n_prime, &sc), &mul(&n, &c2_s2))),
        );
        lat = sub(&lat, &div(&fv, &fp));
    }
    let (s, c) = (big.sin(&lat), big.cos(&lat));
    let w = sub(&one, &mul(&e2, &mul(&s, &s))).sqrt(P, RM);
    let h = sub(&add(&mul(&p, &c), &mul(&z, &s)), &mul(&big_a, &w));
    [lat, lon, h]
}

/// Half the spacing of f64 values at `x`.
fn half_ulp(x: f64) -> f64 {
    let m = x.abs();
    if m == 0.0 {
        return 0.0;
    }
    0.5 * (f64::from_bits(m.to_bits() + 1) - m)
}

/// Worst figures over a set of points.
#[derive(Debug, Default)]
struct Worst {
    /// Forward: distance between computed and exact ECEF, m.
    ecef_m: f64,
    /// Inverse: distance between computed and exact geodetic, m.
    geodetic_m: f64,
    /// Inverse, where f64 radians allow 1e-9 m.
    geodetic_representable_m: f64,
    /// Largest error beyond the half ulp of any component, m.
    beyond_rounding_m: f64,
}

/// Checks one point both ways; returns the figures.
fn check_point(big: &mut Big, shape: EarthShape, g: &Geodetic, worst: &mut Worst) {
    let (a, f) = match shape {
        EarthShape::Ellipsoid { a_m, f } => (a_m, f),
        EarthShape::Sphere { radius_m } => (radius_m, 0.0),
        EarthShape::Flat { .. } => unreachable!(),
    };
    // Forward.
    let r = shape.to_ecef(g);
    let exact = exact_ecef(big, a, f, g);
    let mut d2 = 0.0;
    for (i, e) in exact.iter().enumerate() {
        let err = big.value_f64(&sub(&big.f(r[i]), e)).abs();
        let beyond = err - half_ulp(r[i]);
        assert!(
            beyond <= SLACK_M,
            "{g:?} axis {i}: {err:e} m, half ulp {:e}",
            half_ulp(r[i])
        );
        worst.beyond_rounding_m = worst.beyond_rounding_m.max(beyond);
        d2 += err * err;
    }
    let d = d2.sqrt();
    assert!(d <= BOUND_M, "{g:?}: ECEF off by {d:e} m");
    worst.ecef_m = worst.ecef_m.max(d);
    // Inverse, of the f64 point r.
    let back = shape.geodetic(&r);
    let [lat, lon, h] = exact_geodetic(big, a, f, &r);
    let err_lat = big.value_f64(&sub(&big.f(back.latitude_rad), &lat)).abs();
    let err_lon = big.value_f64(&sub(&big.f(back.longitude_rad), &lon)).abs();
    let err_h = big.value_f64(&sub(&big.f(back.altitude_m), &h)).abs();
    // Metres per radian along the meridian and the parallel (bounds, enough for scaling).
    let e2f = f * (2.0 - f);
    let s2 = back.latitude_rad.sin().powi(2);
    let n = a / (1.0 - e2f * s2).sqrt();
    let m_lat = n * (1.0 - e2f) / (1.0 - e2f * s2) + back.altitude_m;
    let m_lon = (n + back.altitude_m) * back.latitude_rad.cos();
    for (name, err, value, scale) in [
        ("latitude", err_lat, back.latitude_rad, m_lat),
        ("longitude", err_lon, back.longitude_rad, m_lon),
        ("altitude", err_h, back.altitude_m, 1.0),
    ] {
        let beyond = (err - half_ulp(value)) * scale;
        assert!(
            beyond <= SLACK_M,
            "{g:?} {name}: {err:e} (half ulp {:e}) × {scale} m",
            half_ulp(value)
        );
        worst.beyond_rounding_m = worst.beyond_rounding_m.max(beyond);
    }
    let dist = ((err_lat * m_lat).powi(2) + (err_lon * m_lon).powi(2) + err_h * err_h).sqrt();
    let rounding = ((half_ulp(back.latitude_rad) * m_lat).powi(2)
        + (half_ulp(back.longitude_rad) * m_lon).powi(2)
        + half_ulp(back.altitude_m).powi(2))
    .sqrt();
    worst.geodetic_m = worst.geodetic_m.max(dist);
    if rounding <= BOUND_M - SLACK_M {
        assert!(dist <= BOUND_M, "{g:?}: geodetic off by {dist:e} m");
        worst.geodetic_representable_m = worst.geodetic_representable_m.max(dist);
    } else {
        assert!(
            dist <= rounding + SLACK_M,
            "{g:?}: {dist:e} m, rounding {rounding:e}"
        );
    }
}

fn grid_latitudes() -> Vec<f64> {
    use core::f64::consts::FRAC_PI_2;
    let mut v: Vec<f64> = (-90..=90).map(|i| (i as f64).to_radians()).collect();
    v.extend([FRAC_PI_2, -FRAC_PI_2, 0.0, 1e-12, -1e-300]);
    for k in 1..=12 {
        let d = 10f64.powi(-k);
        v.extend([FRAC_PI_2 - d, -FRAC_PI_2 + d]);
    }
    v
}

const GRID_ALTITUDES_M: [f64; 7] = [-1_000.0, -0.5, 0.0, 1.0, 9_144.0, 50_000.0, 100_000.0];
const GRID_LONGITUDES_RAD: [f64; 4] = [0.0, 0.7, 2.5, -core::f64::consts::PI];

#[test]
fn wgs84_and_sphere_grid_against_192_bit_reference() {
    let mut big = Big::new();
    for shape in [EarthShape::WGS84, EarthShape::NESC_SPHERE] {
        let mut worst = Worst::default();
        let mut count = 0;
        for &lat in &grid_latitudes() {
            for lon in GRID_LONGITUDES_RAD {
                for h in GRID_ALTITUDES_M {
                    let g = Geodetic {
                        latitude_rad: lat,
                        longitude_rad: lon,
                        altitude_m: h,
                    };
                    check_point(&mut big, shape, &g, &mut worst);
                    count += 1;
                }
            }
        }
        eprintln!("{shape:?}: {count} grid points, worst {worst:?}");
        // The measured figures of the module docs.
        assert!(worst.ecef_m <= 6.7e-10, "{worst:?}");
        assert!(worst.geodetic_representable_m <= BOUND_M, "{worst:?}");
        assert!(worst.beyond_rounding_m <= SLACK_M, "{worst:?}");
    }
}

#[test]
fn the_constants_are_the_f64_ones_tested() {
    assert_eq!(
        EarthShape::WGS84,
        EarthShape::Ellipsoid {
            a_m: WGS84_A_M,
            f: WGS84_F
        }
    );
    assert_eq!(
        EarthShape::NESC_SPHERE,
        EarthShape::Sphere {
            radius_m: SPHERE_RADIUS_M
        }
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2_000))]

    #[test]
    fn random_points_against_192_bit_reference(
        lat in -core::f64::consts::FRAC_PI_2..=core::f64::consts::FRAC_PI_2,
        lon in -core::f64::consts::PI..=core::f64::consts::PI,
        h in -1_000.0..100_000.0f64,
        sphere in any::<bool>(),
    ) {
        let mut big = Big::new();
        let shape = if sphere { EarthShape::NESC_SPHERE } else { EarthShape::WGS84 };
        let g = Geodetic { latitude_rad: lat, longitude_rad: lon, altitude_m: h };
        check_point(&mut big, shape, &g, &mut Worst::default());
    }
}
