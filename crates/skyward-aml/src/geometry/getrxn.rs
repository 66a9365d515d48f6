//! The nearest discrete maneuver plane (GETRXN, spec aml-combat §4.7).

/// A discrete maneuver plane: `increments`·Δρ from the unrotated plane (Table II `ICTRYT`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscretePlane {
    /// Plane rotation ρ = N·Δρ, rad (FORTRAN `ROTX`).
    pub rho_rad: f64,
    /// Number of Δρ increments N (FORTRAN `ICOMD`), negative for negative ρ.
    pub increments: i32,
}

/// Plane increment Δρ = 90°/(N_res + 1) in rad for the input resolution `N_res` (spec §4.7;
/// N_res = 8 gives the sample's 10°).
pub fn plane_increment_rad(resolution_n: u32) -> f64 {
    core::f64::consts::FRAC_PI_2 / f64::from(resolution_n + 1)
}

/// The discrete plane nearest to `rho_des_rad` for the increment `drho_rad` (GETRXN):
///
/// ```text
/// N = floor(|ρ_des|/Δρ), ρ0 = N·Δρ;  if ρ0 + Δρ/2 ≤ |ρ_des| { ρ0 += Δρ; N += 1 }
/// ρ = sign(ρ_des)·ρ0, N = sign(ρ_des)·N        (an exact half rounds away from zero)
/// ```
///
/// Spec §4.7 checks: `GETRXN(83.274°, 10°) = (80°, 8)`, `GETRXN(104.765°, 10°) = (100°, 10)`.
#[doc(alias = "GETRXN")]
pub fn nearest_plane(rho_des_rad: f64, drho_rad: f64) -> DiscretePlane {
    let a = rho_des_rad.abs();
    let mut n = (a / drho_rad).floor();
    if n * drho_rad + 0.5 * drho_rad <= a {
        n += 1.0;
    }
    // |ρ| ≤ π and Δρ ≥ 1° (N_res ≤ 89) keep N within ±180: the cast cannot truncate.
    let n = n as i32;
    let n = if rho_des_rad < 0.0 { -n } else { n };
    DiscretePlane {
        rho_rad: f64::from(n) * drho_rad,
        increments: n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_checks() {
        let d = plane_increment_rad(8);
        assert!((d.to_degrees() - 10.0).abs() < 1e-12);
        let p = nearest_plane(83.274f64.to_radians(), d);
        assert_eq!(p.increments, 8);
        assert!((p.rho_rad.to_degrees() - 80.0).abs() < 1e-12);
        let p = nearest_plane(104.765f64.to_radians(), d);
        assert_eq!(p.increments, 10);
        assert!((p.rho_rad.to_degrees() - 100.0).abs() < 1e-12);
        let p = nearest_plane((-104.765f64).to_radians(), d);
        assert_eq!(p.increments, -10);
    }

    #[test]
    fn within_half_an_increment_and_exact_half_rounds_away_from_zero() {
        let d = 0.25;
        for k in -400..=400 {
            let rho = f64::from(k) * 0.0079;
            let p = nearest_plane(rho, d);
            assert!((p.rho_rad - rho).abs() <= 0.5 * d + 1e-15, "{rho}");
        }
        assert_eq!(nearest_plane(0.375, d).increments, 2);
        assert_eq!(nearest_plane(-0.375, d).increments, -2);
        assert_eq!(nearest_plane(0.374, d).increments, 1);
    }
}
