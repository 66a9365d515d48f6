//! Unit constants and conversions, used only at the edges (files, flags, columns).
//!
//! Exact definitions: international foot (0.3048 m), international nautical mile (1852 m),
//! avoirdupois pound (0.45359237 kg), standard gravity (9.80665 m/s²).

/// Metres per international foot (exact).
pub const M_PER_FT: f64 = 0.3048;
/// Metres per international nautical mile (exact).
pub const M_PER_NMI: f64 = 1852.0;
/// Metres per second per knot (exact: 1852/3600).
pub const M_S_PER_KT: f64 = 1852.0 / 3600.0;
/// Metres per second per foot per minute (exact).
pub const M_S_PER_FT_MIN: f64 = M_PER_FT / 60.0;
/// Kilograms per avoirdupois pound (exact).
pub const KG_PER_LB: f64 = 0.453_592_37;
/// Standard acceleration of gravity, m/s² (exact, CGPM 1901).
pub const G0_M_S2: f64 = 9.806_65;
/// Newtons per pound-force (exact: 0.45359237 kg × 9.80665 m/s²).
pub const N_PER_LBF: f64 = KG_PER_LB * G0_M_S2;
/// Kilograms per slug (lbf·s²/ft).
pub const KG_PER_SLUG: f64 = N_PER_LBF / M_PER_FT;
/// Pascals per pound-force per square foot.
pub const PA_PER_PSF: f64 = N_PER_LBF / (M_PER_FT * M_PER_FT);
/// Square metres per square foot.
pub const M2_PER_FT2: f64 = M_PER_FT * M_PER_FT;
/// kg·m² per slug·ft².
pub const KG_M2_PER_SLUG_FT2: f64 = KG_PER_SLUG * M2_PER_FT2;
/// kg/m³ per slug/ft³.
pub const KG_M3_PER_SLUG_FT3: f64 = KG_PER_SLUG / (M_PER_FT * M_PER_FT * M_PER_FT);
/// Seconds per minute.
pub const S_PER_MIN: f64 = 60.0;
/// Kelvin offset of the Celsius scale.
pub const K_AT_0_C: f64 = 273.15;

/// Feet to metres.
#[inline]
pub fn ft_to_m(ft: f64) -> f64 {
    ft * M_PER_FT
}
/// Metres to feet.
#[inline]
pub fn m_to_ft(m: f64) -> f64 {
    m / M_PER_FT
}
/// Knots to metres per second.
#[inline]
pub fn kt_to_m_s(kt: f64) -> f64 {
    kt * M_S_PER_KT
}
/// Metres per second to knots.
#[inline]
pub fn m_s_to_kt(m_s: f64) -> f64 {
    m_s / M_S_PER_KT
}
/// Feet per second to metres per second.
#[inline]
pub fn ft_s_to_m_s(ft_s: f64) -> f64 {
    ft_s * M_PER_FT
}
/// Metres per second to feet per second.
#[inline]
pub fn m_s_to_ft_s(m_s: f64) -> f64 {
    m_s / M_PER_FT
}
/// Feet per minute to metres per second.
#[inline]
pub fn ft_min_to_m_s(ft_min: f64) -> f64 {
    ft_min * M_S_PER_FT_MIN
}
/// Metres per second to feet per minute.
#[inline]
pub fn m_s_to_ft_min(m_s: f64) -> f64 {
    m_s / M_S_PER_FT_MIN
}
/// Nautical miles to metres.
#[inline]
pub fn nmi_to_m(nmi: f64) -> f64 {
    nmi * M_PER_NMI
}
/// Metres to nautical miles.
#[inline]
pub fn m_to_nmi(m: f64) -> f64 {
    m / M_PER_NMI
}
/// Pounds (mass) to kilograms.
#[inline]
pub fn lb_to_kg(lb: f64) -> f64 {
    lb * KG_PER_LB
}
/// Kilograms to pounds (mass).
#[inline]
pub fn kg_to_lb(kg: f64) -> f64 {
    kg / KG_PER_LB
}
/// Pounds-force to newtons.
#[inline]
pub fn lbf_to_n(lbf: f64) -> f64 {
    lbf * N_PER_LBF
}
/// Newtons to pounds-force.
#[inline]
pub fn n_to_lbf(n: f64) -> f64 {
    n / N_PER_LBF
}
/// Degrees to radians.
#[inline]
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}
/// Radians to degrees.
#[inline]
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// A speed-per-altitude slope in kt per ft to (m/s) per m = 1/s (the seed's MIMAS lines and
/// the controller's speed lines are written in kt/ft).
#[inline]
pub fn kt_per_ft_to_per_s(kt_per_ft: f64) -> f64 {
    kt_per_ft * M_S_PER_KT / M_PER_FT
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_constants_match_published_values() {
        // NIST SP 811: 1 lbf = 4.448 221 615 260 5 N; 1 slug = 14.593 902 94 kg;
        // 1 psf = 47.880 26 Pa; 1 slug/ft³ = 515.378 8 kg/m³.
        assert!((N_PER_LBF - 4.448_221_615_260_5).abs() < 1e-12);
        assert!((KG_PER_SLUG - 14.593_902_94).abs() < 1e-7);
        assert!((PA_PER_PSF - 47.880_26).abs() < 1e-5);
        assert!((KG_M3_PER_SLUG_FT3 - 515.378_8).abs() < 1e-3);
    }

    #[test]
    fn round_trips() {
        for v in [-5.0, 0.0, 1.0, 36_089.0, 1e6] {
            assert!((m_to_ft(ft_to_m(v)) - v).abs() <= 1e-9 * v.abs().max(1.0));
            assert!((m_s_to_kt(kt_to_m_s(v)) - v).abs() <= 1e-9 * v.abs().max(1.0));
            assert!((kg_to_lb(lb_to_kg(v)) - v).abs() <= 1e-9 * v.abs().max(1.0));
        }
    }
}
