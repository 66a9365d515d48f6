//! Rigid-body equations of motion, body axes (spec §3.4, §3.5; seed eqs 2-3, 2-4).

use nalgebra::{Matrix3, Vector3};

use crate::model::Inertia;

/// Which moment equations to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MomentEquations {
    /// Full coupled Euler equations with Ixz: `I·ω̇ = M − ω × (I·ω)` (default).
    #[default]
    Coupled,
    /// The seed's decoupled form (listing EQMM, spec §3.5): Ixz·ṙ dropped from roll and
    /// Ixz·ṗ from yaw; for reproduction.
    #[doc(alias = "EQMM")]
    Seed000Decoupled,
}

/// Mass properties with the inverse inertia precomputed (built once per run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass, kg.
    pub mass_kg: f64,
    /// 1 / mass, 1/kg (the derivative multiplies by it instead of dividing).
    pub mass_inverse_per_kg: f64,
    /// Inertias, kg·m².
    pub inertia: Inertia,
    /// Inertia tensor, kg·m².
    pub tensor_kg_m2: Matrix3<f64>,
    /// Its inverse, 1/(kg·m²).
    pub tensor_inverse: Matrix3<f64>,
}

impl MassProperties {
    /// Precomputes the tensor and its inverse. Returns `None` if the tensor is singular.
    pub fn new(mass_kg: f64, inertia: Inertia) -> Option<Self> {
        let tensor_kg_m2 = inertia.tensor();
        let tensor_inverse = tensor_kg_m2.try_inverse()?;
        Some(Self {
            mass_kg,
            mass_inverse_per_kg: 1.0 / mass_kg,
            inertia,
            tensor_kg_m2,
            tensor_inverse,
        })
    }
}

impl MassProperties {
    /// Mass properties from a full inertia tensor (kg·m², body axes, symmetric; every product
    /// of inertia). [`MassProperties::inertia`] keeps its diagonal and −I₁₃ as Ixz. Returns
    /// `None` if the tensor is singular or not finite.
    pub fn from_tensor(mass_kg: f64, tensor_kg_m2: Matrix3<f64>) -> Option<Self> {
        let tensor_inverse = tensor_kg_m2.try_inverse()?;
        if !tensor_inverse.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(Self {
            mass_kg,
            mass_inverse_per_kg: 1.0 / mass_kg,
            inertia: Inertia {
                ixx_kg_m2: tensor_kg_m2[(0, 0)],
                iyy_kg_m2: tensor_kg_m2[(1, 1)],
                izz_kg_m2: tensor_kg_m2[(2, 2)],
                ixz_kg_m2: -tensor_kg_m2[(0, 2)],
            },
            tensor_kg_m2,
            tensor_inverse,
        })
    }
}

/// Angular acceleration for a full inertia tensor, `ω̇ = I⁻¹·(M − ω × (I·ω))`, rad/s², body
/// axes (spec nesc-checkcases §4.3): the full matrix products, every product of inertia.
/// `omega_body_rad_s` is the angular velocity relative to inertial space.
#[inline(always)]
pub fn angular_accel_full_rad_s2(
    moment_body_n_m: &Vector3<f64>,
    omega_body_rad_s: &Vector3<f64>,
    mass: &MassProperties,
) -> Vector3<f64> {
    let h = mass.tensor_kg_m2 * omega_body_rad_s;
    mass.tensor_inverse * (moment_body_n_m - omega_body_rad_s.cross(&h))
}

/// Body-axis translational acceleration of the air-relative velocity, m/s² (eq 2-3, §3.4):
/// `v̇ = F·(1/m) + C_body←NED·(0, 0, g) − ω × v − C_body←NED·dW/dt`.
///
/// `force_body_n` excludes gravity; `gravity_body_m_s2` is g expressed in body axes. The force
/// is multiplied by `mass_inverse_per_kg` = 1/m (1/kg, [`MassProperties::mass_inverse_per_kg`])
/// instead of divided by m: no division in the derivative (equal to `F/m` within rounding).
#[inline(always)]
pub fn translational_accel_inv_mass_m_s2(
    force_body_n: &Vector3<f64>,
    mass_inverse_per_kg: f64,
    gravity_body_m_s2: &Vector3<f64>,
    omega_body_rad_s: &Vector3<f64>,
    velocity_body_m_s: &Vector3<f64>,
    wind_rate_body_m_s2: &Vector3<f64>,
) -> Vector3<f64> {
    // The force (the last term known in a simulation step) is added last.
    force_body_n * mass_inverse_per_kg
        + (gravity_body_m_s2 - omega_body_rad_s.cross(velocity_body_m_s) - wind_rate_body_m_s2)
}

/// Angular acceleration (ṗ, q̇, ṙ), rad/s², body axes (eq 2-4, §3.5).
#[inline(always)]
pub fn angular_accel_rad_s2(
    moment_body_n_m: &Vector3<f64>,
    omega_body_rad_s: &Vector3<f64>,
    mass: &MassProperties,
    equations: MomentEquations,
) -> Vector3<f64> {
    match equations {
        MomentEquations::Coupled => {
            // `I·ω` and `I⁻¹·(M − ω × I·ω)` written out for the plane-symmetric tensor of
            // [`Inertia`] (only xx, yy, zz and the xz pair are non-zero, in the inverse too):
            // the matrix products in nalgebra's column order without the products with the
            // zero entries, so the same values for finite input.
            let t = &mass.tensor_kg_m2;
            let inv = &mass.tensor_inverse;
            let (p, q, r) = (omega_body_rad_s.x, omega_body_rad_s.y, omega_body_rad_s.z);
            let h = Vector3::new(
                t[(0, 0)] * p + t[(0, 2)] * r,
                t[(1, 1)] * q,
                t[(2, 0)] * p + t[(2, 2)] * r,
            );
            let e = moment_body_n_m - omega_body_rad_s.cross(&h);
            Vector3::new(
                inv[(0, 0)] * e.x + inv[(0, 2)] * e.z,
                inv[(1, 1)] * e.y,
                inv[(2, 0)] * e.x + inv[(2, 2)] * e.z,
            )
        }
        MomentEquations::Seed000Decoupled => {
            let i = &mass.inertia;
            let (p, q, r) = (omega_body_rad_s.x, omega_body_rad_s.y, omega_body_rad_s.z);
            let (l, m, n) = (moment_body_n_m.x, moment_body_n_m.y, moment_body_n_m.z);
            Vector3::new(
                l / i.ixx_kg_m2 - q * r * (i.izz_kg_m2 - i.iyy_kg_m2) / i.ixx_kg_m2
                    + p * q * i.ixz_kg_m2 / i.ixx_kg_m2,
                m / i.iyy_kg_m2
                    - p * r * (i.ixx_kg_m2 - i.izz_kg_m2) / i.iyy_kg_m2
                    - (p * p - r * r) * i.ixz_kg_m2 / i.iyy_kg_m2,
                n / i.izz_kg_m2
                    - p * q * (i.iyy_kg_m2 - i.ixx_kg_m2) / i.izz_kg_m2
                    - q * r * i.ixz_kg_m2 / i.izz_kg_m2,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mass() -> MassProperties {
        MassProperties::new(
            1.0e5,
            Inertia {
                ixx_kg_m2: 5.0e6,
                iyy_kg_m2: 6.5e6,
                izz_kg_m2: 11.0e6,
                ixz_kg_m2: 5.0e5,
            },
        )
        .unwrap()
    }

    #[test]
    fn coupled_matches_textbook_scalar_form() {
        // L = Ixx ṗ − Ixz ṙ + (Izz − Iyy) q r − Ixz p q; N = Izz ṙ − Ixz ṗ + (Iyy − Ixx) p q + Ixz q r.
        let m = mass();
        let i = m.inertia;
        let w = Vector3::new(0.1, -0.2, 0.3);
        let mom = Vector3::new(1.0e5, -2.0e5, 3.0e5);
        let a = angular_accel_rad_s2(&mom, &w, &m, MomentEquations::Coupled);
        let (p, q, r) = (w.x, w.y, w.z);
        let l = i.ixx_kg_m2 * a.x - i.ixz_kg_m2 * a.z + (i.izz_kg_m2 - i.iyy_kg_m2) * q * r
            - i.ixz_kg_m2 * p * q;
        let mm =
            i.iyy_kg_m2 * a.y + (i.ixx_kg_m2 - i.izz_kg_m2) * p * r + i.ixz_kg_m2 * (p * p - r * r);
        let n = i.izz_kg_m2 * a.z - i.ixz_kg_m2 * a.x
            + (i.iyy_kg_m2 - i.ixx_kg_m2) * p * q
            + i.ixz_kg_m2 * q * r;
        assert!((l - mom.x).abs() < 1e-6 && (mm - mom.y).abs() < 1e-6 && (n - mom.z).abs() < 1e-6);
    }

    #[test]
    fn coupled_written_out_equals_the_full_matrix_products_bit_for_bit() {
        let m = mass();
        for (i, j) in [(0, 1), (1, 0), (1, 2), (2, 1)] {
            assert_eq!(m.tensor_kg_m2[(i, j)], 0.0);
            assert_eq!(m.tensor_inverse[(i, j)], 0.0, "inverse ({i}, {j})");
        }
        for k in 0..200 {
            let x = k as f64 * 0.37;
            let w = Vector3::new(x.sin() * 0.3, (1.3 * x).cos() * 0.2, (0.7 * x).sin() * 0.4);
            let mom = Vector3::new(1.0e5 * x.cos(), -2.0e5 * x.sin(), 3.0e5 * (2.0 * x).cos());
            let h = m.tensor_kg_m2 * w;
            let full = m.tensor_inverse * (mom - w.cross(&h));
            let a = angular_accel_rad_s2(&mom, &w, &m, MomentEquations::Coupled);
            for c in 0..3 {
                assert_eq!(a[c].to_bits(), full[c].to_bits(), "{k} {c}");
            }
        }
    }

    #[test]
    fn decoupled_equals_coupled_when_ixz_is_zero() {
        let mut m = mass();
        m.inertia.ixz_kg_m2 = 0.0;
        let m = MassProperties::new(m.mass_kg, m.inertia).unwrap();
        let w = Vector3::new(0.1, -0.2, 0.3);
        let mom = Vector3::new(1.0e5, -2.0e5, 3.0e5);
        let a = angular_accel_rad_s2(&mom, &w, &m, MomentEquations::Coupled);
        let b = angular_accel_rad_s2(&mom, &w, &m, MomentEquations::Seed000Decoupled);
        assert!((a - b).norm() < 1e-12);
    }
}
