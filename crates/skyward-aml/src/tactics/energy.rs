//! Specific energy, specific excess power and the lift coefficient of a load factor, as the
//! tactics and the printouts use them (spec aml-combat §5.2, §8.1).

pub use crate::dynamics::G_SEED002_M_S2;

/// Specific energy (energy height) `E = H + V²/(2g)`, m (Figure 11 "SPEC. ENERGY").
pub fn specific_energy_m(altitude_m: f64, tas_m_s: f64) -> f64 {
    altitude_m + tas_m_s * tas_m_s / (2.0 * G_SEED002_M_S2)
}

/// Specific excess power `P_s = V (T − D)/W`, m/s (Figure 11 "SPEC. ENERGY RATE", Figure 13
/// "P SUB S"): thrust taken along the path, as the sample shows (spec §8.1 note, §9.1 item 7).
pub fn specific_excess_power_m_s(tas_m_s: f64, thrust_n: f64, drag_n: f64, weight_n: f64) -> f64 {
    tas_m_s * (thrust_n - drag_n) / weight_n
}

/// Lift coefficient of a load factor, `C_L = n W/(q̄ S)` (Figure 11 "C SUB L", §5.2 step 1).
pub fn lift_coefficient(load_factor: f64, weight_n: f64, qbar_pa: f64, wing_area_m2: f64) -> f64 {
    load_factor * weight_n / (qbar_pa * wing_area_m2)
}

/// Wind-roll-free turn rate of a load factor, `ω = g √(n² − 1)/V`, rad/s (0 for n ≤ 1): the
/// sustained (n_sust) or maximum (n_max) horizontal turn rate the questions use (spec §6).
pub fn turn_rate_rad_s(load_factor: f64, tas_m_s: f64) -> f64 {
    if load_factor <= 1.0 || tas_m_s <= 0.0 {
        0.0
    } else {
        G_SEED002_M_S2 * (load_factor * load_factor - 1.0).sqrt() / tas_m_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_PER_FT;

    #[test]
    fn energy_height_in_feet() {
        // 10,000 ft at 500 ft/s: 10,000 + 250,000/64.34 = 13,885.6 ft.
        let e = specific_energy_m(10_000.0 * M_PER_FT, 500.0 * M_PER_FT) / M_PER_FT;
        assert!((e - 13_885.607_7).abs() < 1e-3, "{e}");
    }
}
