//! The earth a simulation flies over ([`EarthModel`]): shape, rotation and gravitation, and
//! the per-evaluation quantities the rotating-earth dynamics needs ([`EarthPoint`]).

use nalgebra::Vector3;
use skyward_core::frames::{Ecef, Eci, Ned, Rotation};

use crate::constants::OMEGA_EARTH_RAD_S;
use crate::error::EarthError;
use crate::frames::{ecef_from_eci_sin_cos, LocalLevel};
use crate::gravity::Gravitation;
use crate::shape::{EarthShape, Geodetic};

/// Shape, rotation rate and gravitation of the earth (immutable during a run).
///
/// Which to use: a flat, non-rotating earth with uniform gravity for flight near one place
/// over minutes (the seeds' transport and fighter problems: the flat-earth 6-DOF is that
/// model); the WGS-84 ellipsoid, rotating, with J2 for anything that must land where a real
/// vehicle would over longer distances or times (the NESC check-cases: the earth's rotation
/// moves a dropped sphere by 50 ft of altitude in 30 s and J2 by 23 ft); the sphere with a
/// point mass to compare with textbook results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthModel {
    /// Reference surface.
    pub shape: EarthShape,
    /// Rotation rate about ECEF z relative to ECI, rad/s (0: not rotating).
    pub omega_rad_s: f64,
    /// Gravitation.
    pub gravitation: Gravitation,
}

/// What one derivative evaluation needs of the earth at an inertial position and time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthPoint {
    /// C_ECEF←ECI at the time.
    pub ecef_from_eci: Rotation<Eci, Ecef>,
    /// Position in ECEF, m.
    pub position_ecef_m: Vector3<f64>,
    /// Height above the reference surface, m.
    pub altitude_m: f64,
    /// The local level (geodetic latitude and longitude as sines and cosines).
    pub level: LocalLevel,
}

impl EarthPoint {
    /// C_NED←ECEF at the point.
    #[inline]
    pub fn ned_from_ecef(&self) -> Rotation<Ecef, Ned> {
        self.level.ned_from_ecef()
    }

    /// C_NED←ECI at the point and time.
    #[inline]
    pub fn ned_from_eci(&self) -> Rotation<Eci, Ned> {
        self.ned_from_ecef() * self.ecef_from_eci
    }
}

impl EarthModel {
    /// WGS-84, rotating at ω_E, J2 gravitation (NESC cases 1–3, 6–10).
    pub const WGS84_ROTATING_J2: Self = Self {
        shape: EarthShape::WGS84,
        omega_rad_s: OMEGA_EARTH_RAD_S,
        gravitation: Gravitation::J2_WGS84,
    };

    /// A model, checked: a flat earth cannot rotate or attract as a point mass, the radius or
    /// semi-major axis must be positive, the flattening in [0, 1), ω finite.
    ///
    /// # Errors
    /// [`EarthError::Inconsistent`] naming the field.
    pub fn new(
        shape: EarthShape,
        omega_rad_s: f64,
        gravitation: Gravitation,
    ) -> Result<Self, EarthError> {
        let bad = |field, value, expected| {
            Err(EarthError::Inconsistent {
                field,
                value,
                expected,
            })
        };
        if !omega_rad_s.is_finite() {
            return bad("omega_rad_s", omega_rad_s, "a finite rotation rate");
        }
        match shape {
            EarthShape::Flat { .. } => {
                if omega_rad_s != 0.0 {
                    return bad("omega_rad_s", omega_rad_s, "0 on a flat earth");
                }
                if !matches!(gravitation, Gravitation::Uniform { .. }) {
                    return bad("gravitation", f64::NAN, "uniform gravity on a flat earth");
                }
            }
            EarthShape::Sphere { radius_m } => {
                if !(radius_m > 0.0 && radius_m.is_finite()) {
                    return bad("radius_m", radius_m, "a positive radius");
                }
            }
            EarthShape::Ellipsoid { a_m, f } => {
                if !(a_m > 0.0 && a_m.is_finite()) {
                    return bad("a_m", a_m, "a positive semi-major axis");
                }
                if !(0.0..1.0).contains(&f) {
                    return bad("f", f, "a flattening in [0, 1)");
                }
            }
        }
        Ok(Self {
            shape,
            omega_rad_s,
            gravitation,
        })
    }

    /// C_ECEF←ECI at `t_s`.
    #[inline]
    pub fn ecef_from_eci(&self, t_s: f64) -> Rotation<Eci, Ecef> {
        if self.omega_rad_s == 0.0 {
            return Rotation::identity();
        }
        let (s, c) = skyward_core::fastmath::sin_cos(self.omega_rad_s * t_s);
        ecef_from_eci_sin_cos(s, c)
    }

    /// The earth at inertial position `position_eci_m` (m) and time `t_s` (s).
    #[inline]
    pub fn point(&self, position_eci_m: &Vector3<f64>, t_s: f64) -> EarthPoint {
        let ecef_from_eci = self.ecef_from_eci(t_s);
        let position_ecef_m = ecef_from_eci.transform(position_eci_m);
        let lp = self.shape.local_point(&position_ecef_m);
        EarthPoint {
            ecef_from_eci,
            position_ecef_m,
            altitude_m: lp.altitude_m,
            level: lp.level,
        }
    }

    /// Gravitational acceleration at the point, ECI components, m/s².
    #[inline]
    pub fn gravity_eci_m_s2(&self, position_eci_m: &Vector3<f64>, at: &EarthPoint) -> Vector3<f64> {
        match self.gravitation {
            Gravitation::Uniform { g_m_s2 } => at
                .ecef_from_eci
                .inverse()
                .transform(&(at.level.down_ecef() * g_m_s2)),
            // Symmetric about z: the same formula in ECI components.
            g => g.acceleration_m_s2(position_eci_m, &Vector3::zeros()),
        }
    }

    /// The earth's angular velocity relative to ECI, (0, 0, ω), ECI (= ECEF) components, rad/s.
    #[inline]
    pub fn omega_eci_rad_s(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, self.omega_rad_s)
    }

    /// Earth-relative velocity of a point moving at `velocity_eci_m_s` (m/s) through
    /// `position_eci_m` (m), ECI components: v − ω × r.
    #[inline]
    pub fn velocity_rel_eci_m_s(
        &self,
        position_eci_m: &Vector3<f64>,
        velocity_eci_m_s: &Vector3<f64>,
    ) -> Vector3<f64> {
        if self.omega_rad_s == 0.0 {
            return *velocity_eci_m_s;
        }
        let w = self.omega_rad_s;
        // ω × r with ω = (0, 0, w): (−w y, w x, 0).
        Vector3::new(
            velocity_eci_m_s.x + w * position_eci_m.y,
            velocity_eci_m_s.y - w * position_eci_m.x,
            velocity_eci_m_s.z,
        )
    }

    /// Geodetic coordinates at inertial position `position_eci_m` (m) and time `t_s` (s).
    pub fn geodetic(&self, position_eci_m: &Vector3<f64>, t_s: f64) -> Geodetic {
        self.shape
            .geodetic(&self.ecef_from_eci(t_s).transform(position_eci_m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resting_on_the_equator_moves_east_inertially() {
        // At rest at 30,000 ft on the equator: 1,528.1098 ft/s eastward in ECI (spec §5.1).
        let e = EarthModel::WGS84_ROTATING_J2;
        let r = e.shape.to_ecef(&Geodetic {
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            altitude_m: 9144.0,
        });
        let v_inertial = Vector3::new(0.0, e.omega_rad_s * r.x, 0.0);
        assert!((v_inertial.y / 0.3048 - 1_528.109_8).abs() < 1e-4);
        assert_eq!(e.velocity_rel_eci_m_s(&r, &v_inertial), Vector3::zeros());
    }

    #[test]
    fn a_flat_earth_cannot_rotate() {
        let flat = EarthShape::Flat {
            origin_latitude_rad: 0.0,
            origin_longitude_rad: 0.0,
        };
        let g = Gravitation::Uniform { g_m_s2: 9.80665 };
        assert!(EarthModel::new(flat, 7e-5, g).is_err());
        assert!(EarthModel::new(flat, 0.0, Gravitation::POINT_MASS).is_err());
        let ok = EarthModel::new(flat, 0.0, g).unwrap();
        // Uniform gravity on the flat earth is +z (down) of its NED axes.
        let at = ok.point(&Vector3::new(1.0, 2.0, -100.0), 5.0);
        assert_eq!(
            ok.gravity_eci_m_s2(&Vector3::zeros(), &at),
            Vector3::new(0.0, 0.0, 9.80665)
        );
    }
}
