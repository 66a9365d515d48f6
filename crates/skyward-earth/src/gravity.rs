//! Gravitation: the mass attraction of the earth only (no centrifugal term: on a rotating
//! earth the dynamics integrate in the inertial frame, where the centrifugal and Coriolis
//! effects appear by themselves). Spec nesc-checkcases §3.3.

use nalgebra::Vector3;

use crate::constants::{J2_EARTH, MU_EARTH_M3_S2, WGS84_A_M};

/// A gravitation model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gravitation {
    /// Uniform gravity of magnitude `g_m_s2` (m/s²) along the local down (the flat-earth
    /// 6-DOF's model).
    Uniform {
        /// Magnitude, m/s².
        g_m_s2: f64,
    },
    /// Point mass: g = −μ r/|r|³.
    PointMass {
        /// μ = GM, m³/s².
        mu_m3_s2: f64,
    },
    /// Point mass plus the J2 zonal term (symmetric about z, so it applies in ECI or ECEF
    /// components alike):
    ///
    /// ```text
    /// g_x = −μ x/r³ · [1 + 3/2 J2 (a/r)² (1 − 5 z²/r²)]
    /// g_y = −μ y/r³ · [1 + 3/2 J2 (a/r)² (1 − 5 z²/r²)]
    /// g_z = −μ z/r³ · [1 + 3/2 J2 (a/r)² (3 − 5 z²/r²)]
    /// ```
    J2 {
        /// μ = GM, m³/s².
        mu_m3_s2: f64,
        /// J2 (dimensionless).
        j2: f64,
        /// Reference radius a, m.
        radius_m: f64,
    },
}

impl Gravitation {
    /// Point mass with the WGS-84 μ.
    pub const POINT_MASS: Self = Self::PointMass {
        mu_m3_s2: MU_EARTH_M3_S2,
    };
    /// WGS-84 μ, J2 = 1.08262982e-3 and a (spec §3.3).
    pub const J2_WGS84: Self = Self::J2 {
        mu_m3_s2: MU_EARTH_M3_S2,
        j2: J2_EARTH,
        radius_m: WGS84_A_M,
    };

    /// Gravitational acceleration (m/s²) at the geocentric position `r_m` (m), in the
    /// components of `r_m` (ECI or ECEF). `down` is the local down unit vector in the same
    /// components, used by [`Gravitation::Uniform`] only.
    #[inline]
    pub fn acceleration_m_s2(&self, r_m: &Vector3<f64>, down: &Vector3<f64>) -> Vector3<f64> {
        match *self {
            Self::Uniform { g_m_s2 } => down * g_m_s2,
            Self::PointMass { mu_m3_s2 } => {
                let r2 = r_m.norm_squared();
                let r = r2.sqrt();
                r_m * (-mu_m3_s2 / (r2 * r))
            }
            Self::J2 {
                mu_m3_s2,
                j2,
                radius_m,
            } => {
                let r2 = r_m.norm_squared();
                let inv_r = 1.0 / r2.sqrt();
                let inv_r2 = inv_r * inv_r;
                let k = -mu_m3_s2 * inv_r2 * inv_r;
                let j = 1.5 * j2 * radius_m * radius_m * inv_r2;
                let z2 = 5.0 * r_m.z * r_m.z * inv_r2;
                let xy = k * (1.0 + j * (1.0 - z2));
                Vector3::new(xy * r_m.x, xy * r_m.y, k * (1.0 + j * (3.0 - z2)) * r_m.z)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::M_PER_FT;

    #[test]
    fn spec_check_values() {
        // |g| = 32.1065359519 ft/s² at 30,000 ft on the equator, 32.1988102141 at sea level
        // (spec §3.3, printed by sims 03–06).
        let down = Vector3::new(-1.0, 0.0, 0.0);
        for (h_ft, want) in [(30_000.0, 32.106_535_951_9), (0.0, 32.198_810_214_1)] {
            let r = Vector3::new(WGS84_A_M + h_ft * M_PER_FT, 0.0, 0.0);
            let g = Gravitation::J2_WGS84.acceleration_m_s2(&r, &down);
            assert!(
                (g.norm() / M_PER_FT - want).abs() < 2e-9,
                "{h_ft}: {}",
                g.norm() / M_PER_FT
            );
        }
        // Point mass on the sphere at 30,000 ft: 32.1263120705 ft/s² (spec §3.2).
        let r = Vector3::new(crate::constants::SPHERE_RADIUS_M + 9144.0, 0.0, 0.0);
        let g = Gravitation::POINT_MASS.acceleration_m_s2(&r, &down);
        assert!((g.norm() / M_PER_FT - 32.126_312_070_5).abs() < 2e-9);
    }

    #[test]
    fn j2_pulls_towards_the_equatorial_plane_off_the_equator() {
        // At 45° geocentric the J2 z-term is stronger than the x-term relative to the point mass.
        let r = Vector3::new(4.5e6, 0.0, 4.5e6);
        let pm = Gravitation::POINT_MASS.acceleration_m_s2(&r, &Vector3::zeros());
        let j2 = Gravitation::J2_WGS84.acceleration_m_s2(&r, &Vector3::zeros());
        assert!(j2.z / pm.z > j2.x / pm.x);
    }
}
