//! Property tests of the geodetic conversions (round trips over −1 km … 100 km, every
//! latitude, poles included) and of the frame rotations.

use nalgebra::Vector3;
use proptest::prelude::*;
use skyward_earth::{EarthModel, EarthShape, Geodetic};

/// Bound on the hot-path altitude ([`EarthShape::altitude_m`], `f64` only), m: a few units
/// in the last place of an ECEF coordinate at the earth's radius (one ulp of 6.4e6 m is
/// 9.3e-10 m).
const ROUND_TRIP_M: f64 = 5e-9;
/// Round-trip bound of the compensated conversions, m: one rounding each way (each direction
/// alone is exact to its last rounding, ≤ 1e-9 m: see tests/exact.rs).
const EXACT_ROUND_TRIP_M: f64 = 2e-9;

fn latitude() -> impl Strategy<Value = f64> {
    prop_oneof![
        -core::f64::consts::FRAC_PI_2..=core::f64::consts::FRAC_PI_2,
        Just(core::f64::consts::FRAC_PI_2),
        Just(-core::f64::consts::FRAC_PI_2),
        Just(0.0),
        (1.0 - 1e-9..=1.0f64).prop_map(|f| f * core::f64::consts::FRAC_PI_2),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn wgs84_geodetic_ecef_round_trip(
        lat in latitude(),
        lon in -core::f64::consts::PI..=core::f64::consts::PI,
        h in -1_000.0..100_000.0f64,
    ) {
        let shape = EarthShape::WGS84;
        let g = Geodetic { latitude_rad: lat, longitude_rad: lon, altitude_m: h };
        let r = shape.to_ecef(&g);
        let back = shape.geodetic(&r);
        prop_assert!((back.altitude_m - h).abs() <= EXACT_ROUND_TRIP_M, "h {h} → {}", back.altitude_m);
        // Latitude error as a distance along the meridian (radius ≤ 6.4e6 m).
        let dlat_m = (back.latitude_rad - lat).abs() * 6.4e6;
        prop_assert!(dlat_m <= EXACT_ROUND_TRIP_M, "lat {lat}: {dlat_m} m");
        // The hot-path altitude equals the full conversion's, also from ECI components.
        prop_assert!((shape.altitude_m(&r) - back.altitude_m).abs() <= ROUND_TRIP_M, "{}", shape.altitude_m(&r) - back.altitude_m);
        let turned = EarthModel::WGS84_ROTATING_J2.ecef_from_eci(1234.5).inverse().transform(&r);
        prop_assert!((shape.altitude_m(&turned) - h).abs() <= ROUND_TRIP_M);
        // The cheap test never calls a point below the surface above it.
        if shape.surely_above_surface(&r) {
            prop_assert!(h > 0.0);
        }
        // ECEF → geodetic → ECEF.
        let r2 = shape.to_ecef(&back);
        prop_assert!((r2 - r).norm() <= EXACT_ROUND_TRIP_M, "{}", (r2 - r).norm());
    }

    #[test]
    fn sphere_round_trip(
        lat in latitude(),
        lon in -core::f64::consts::PI..=core::f64::consts::PI,
        h in -1_000.0..100_000.0f64,
    ) {
        let shape = EarthShape::NESC_SPHERE;
        let r = shape.to_ecef(&Geodetic { latitude_rad: lat, longitude_rad: lon, altitude_m: h });
        let back = shape.geodetic(&r);
        prop_assert!((back.altitude_m - h).abs() <= EXACT_ROUND_TRIP_M);
        prop_assert!((shape.to_ecef(&back) - r).norm() <= EXACT_ROUND_TRIP_M);
    }

    #[test]
    fn ned_rotation_is_orthonormal_and_up_is_the_normal(
        lat in latitude(),
        lon in -core::f64::consts::PI..=core::f64::consts::PI,
    ) {
        let shape = EarthShape::WGS84;
        let lp = shape.local_point(&shape.to_ecef(&Geodetic {
            latitude_rad: lat, longitude_rad: lon, altitude_m: 0.0 }));
        let c = *lp.level.ned_from_ecef().dcm();
        prop_assert!((c * c.transpose() - nalgebra::Matrix3::identity()).abs().max() < 1e-15);
        prop_assert!((c.determinant() - 1.0).abs() < 1e-15);
        // A point 1 km up along the local −down is 1 km higher, same latitude.
        let r0 = shape.to_ecef(&Geodetic { latitude_rad: lat, longitude_rad: lon, altitude_m: 0.0 });
        let up = shape.geodetic(&(r0 - lp.level.down_ecef() * 1000.0));
        prop_assert!((up.altitude_m - 1000.0).abs() < 1e-8);
        prop_assert!((up.latitude_rad - lat).abs() < 1e-14);
    }

    #[test]
    fn eci_ecef_round_trip(t in 0.0..1e6f64, x in -1e7..1e7f64, z in -1e7..1e7f64) {
        let e = EarthModel::WGS84_ROTATING_J2;
        let c = e.ecef_from_eci(t);
        let v = Vector3::new(x, 0.5 * x, z);
        prop_assert!((c.inverse().transform(&c.transform(&v)) - v).norm() < 1e-8);
        prop_assert_eq!(c.transform(&v).z, z);
    }
}

#[test]
fn newton_converges_in_two_steps_to_100_km() {
    // After two steps the correction is below 1e-9 rad, so the loop stops; the latitudes of
    // 2 and 6 steps agree to rounding.
    let shape = EarthShape::WGS84;
    for i in 0..=90 {
        let lat = (i as f64).to_radians();
        for h in [-1_000.0, 0.0, 10_000.0, 100_000.0] {
            let g = Geodetic {
                latitude_rad: lat,
                longitude_rad: 0.3,
                altitude_m: h,
            };
            let back = shape.geodetic(&shape.to_ecef(&g));
            assert!((back.latitude_rad - lat).abs() < 1e-15, "{i} {h}");
        }
    }
}
