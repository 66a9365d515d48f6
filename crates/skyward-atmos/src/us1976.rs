//! U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), exact equations, −5 km … 86 km.
//!
//! Closed form per layer of linear molecular-scale temperature in geopotential height
//! (NOAA-S/T 76-1562 §1.2, eqs 18, 23, 33a/b, 42, 50, 51):
//!
//! * geopotential height `H = r0·z/(r0 + z)` (eq 18, r0 = 6 356 766 m),
//! * `T_M = T_b + L_b·(H − H_b)` (eq 23),
//! * `p = p_b·(T_b/T_M)^(g0·M0/(R*·L_b))` for `L_b ≠ 0` (eq 33a),
//!   `p = p_b·exp(−g0·M0·(H − H_b)/(R*·T_b))` for `L_b = 0` (eq 33b),
//! * `ρ = p·M0/(R*·T_M)` (eq 42), `a = sqrt(γ·R*·T_M/M0)` (eq 50),
//!   `μ = β·T^1.5/(T + S)` (eq 51).
//!
//! **Molecular vs kinetic temperature above 80 km.** The standard distinguishes the
//! molecular-scale temperature `T_M` (linear in H, used for p, ρ and a) from the kinetic
//! temperature `T = T_M·M/M0`, where `M/M0` falls from 1 at 80 km to 0.999579 at 86 km
//! (a tabulated ratio, Table 8). We do **not** apply that ratio: `temperature_k` is `T_M`
//! everywhere, which is exact up to 80 km and at most 0.042 % high (0.08 K at 86 km) above.
//! Pressure, density and speed of sound are exact as defined by the standard (they use `T_M`);
//! viscosity uses `T_M` instead of `T`, an error ≤ 0.03 %.
//!
//! **Layer bases** (`H_b`, `T_b`, `p_b`) are computed once from the same equations, from the
//! sea-level values upward, and cached in a [`LazyLock`] table; each call then needs one
//! `powf` (or one `exp`) and two `sqrt`s.

use std::sync::LazyLock;

use crate::{AirData, AtmosError};

/// Effective Earth radius for the geopotential conversion r0, m (NOAA-S/T 76-1562 eq 18).
pub const EARTH_RADIUS_M: f64 = 6_356_766.0;
/// Sea-level standard temperature T0, K.
pub const TEMPERATURE_SL_STD_K: f64 = 288.15;
/// Sea-level standard pressure p0, Pa.
pub const PRESSURE_SL_STD_PA: f64 = 101_325.0;
/// Universal gas constant R* as defined by the 1976 standard, J/(kmol·K).
pub const GAS_CONSTANT_UNIVERSAL_J_KMOL_K: f64 = 8_314.32;
/// Sea-level mean molecular weight M0, kg/kmol.
pub const MOLAR_MASS_SL_KG_KMOL: f64 = 28.9644;
/// Specific gas constant of air R = R*/M0, J/(kg·K) (≈ 287.052 87).
pub const GAS_CONSTANT_AIR_J_KG_K: f64 = GAS_CONSTANT_UNIVERSAL_J_KMOL_K / MOLAR_MASS_SL_KG_KMOL;
/// Standard gravity g0 (geopotential metre definition), m/s²; the exact value from
/// [`skyward_core::units::G0_M_S2`].
pub const G0_M_S2: f64 = skyward_core::units::G0_M_S2;
/// Ratio of specific heats γ of air (dimensionless).
pub const GAMMA: f64 = 1.4;
/// Sutherland viscosity coefficient β, kg/(s·m·K^½).
pub const SUTHERLAND_BETA: f64 = 1.458e-6;
/// Sutherland constant S, K.
pub const SUTHERLAND_S_K: f64 = 110.4;
/// Lowest geometric altitude of the model, m.
pub const ALTITUDE_MIN_M: f64 = -5_000.0;
/// Highest geometric altitude of the model, m (the top of the homogeneously mixed region).
pub const ALTITUDE_MAX_M: f64 = 86_000.0;

/// Base geopotential heights H_b of the seven layers, m' (geopotential metres).
pub const LAYER_BASE_GEOPOTENTIAL_M: [f64; 7] = [
    0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0,
];
/// Molecular-scale temperature gradients L_b of the seven layers, K/m'.
pub const LAYER_LAPSE_K_M: [f64; 7] = [-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002];

/// g0·M0/R*, K/m' — the hydrostatic constant of eq 33.
const HYDROSTATIC_K_M: f64 = G0_M_S2 * MOLAR_MASS_SL_KG_KMOL / GAS_CONSTANT_UNIVERSAL_J_KMOL_K;

/// One layer of the table: base values and the precomputed pressure exponent.
#[derive(Debug, Clone, Copy)]
struct Layer {
    base_h_m: f64,
    base_t_k: f64,
    lapse_k_m: f64,
    base_p_pa: f64,
    /// `g0·M0/(R*·L_b)` for gradient layers, `g0·M0/(R*·T_b)` for isothermal ones.
    exponent: f64,
}

/// The first (tropospheric) layer as a constant, so the common case needs no [`LazyLock`]
/// access (identical values: the table below starts from the same constants).
const LAYER_0: Layer = Layer {
    base_h_m: 0.0,
    base_t_k: TEMPERATURE_SL_STD_K,
    lapse_k_m: LAYER_LAPSE_K_M[0],
    base_p_pa: PRESSURE_SL_STD_PA,
    exponent: HYDROSTATIC_K_M / LAYER_LAPSE_K_M[0],
};

/// The second (isothermal, 11–20 km') layer as a constant. Its base pressure is the value the
/// table computes (`101 325·(288.15/T_b1)^(g0·M0/(R*·L_0))`, printed to round-trip exactly);
/// a unit test checks every field against the table bit for bit. With the first two layers
/// constant, the whole seed 000 range (−1 km … 13.7 km) is a pure function of altitude.
const LAYER_1: Layer = {
    let base_h_m = LAYER_BASE_GEOPOTENTIAL_M[1];
    let base_t_k = TEMPERATURE_SL_STD_K + LAYER_LAPSE_K_M[0] * base_h_m;
    Layer {
        base_h_m,
        base_t_k,
        lapse_k_m: LAYER_LAPSE_K_M[1],
        base_p_pa: 22_632.063_973_462_91,
        exponent: HYDROSTATIC_K_M / base_t_k,
    }
};

static LAYERS: LazyLock<[Layer; 7]> = LazyLock::new(|| {
    let mut layers = [Layer {
        base_h_m: 0.0,
        base_t_k: TEMPERATURE_SL_STD_K,
        lapse_k_m: 0.0,
        base_p_pa: PRESSURE_SL_STD_PA,
        exponent: 0.0,
    }; 7];
    let (mut t, mut p) = (TEMPERATURE_SL_STD_K, PRESSURE_SL_STD_PA);
    for i in 0..7 {
        let h_b = LAYER_BASE_GEOPOTENTIAL_M[i];
        let lapse = LAYER_LAPSE_K_M[i];
        let exponent = if lapse == 0.0 {
            HYDROSTATIC_K_M / t
        } else {
            HYDROSTATIC_K_M / lapse
        };
        layers[i] = Layer {
            base_h_m: h_b,
            base_t_k: t,
            lapse_k_m: lapse,
            base_p_pa: p,
            exponent,
        };
        if i + 1 < 7 {
            let dh = LAYER_BASE_GEOPOTENTIAL_M[i + 1] - h_b;
            let t_top = t + lapse * dh;
            p = layer_pressure(&layers[i], t_top, dh);
            t = t_top;
        }
    }
    layers
});

/// Pressure inside `layer` at molecular temperature `t_k`, `dh_m` above the layer base.
#[inline(always)]
fn layer_pressure(layer: &Layer, t_k: f64, dh_m: f64) -> f64 {
    if layer.lapse_k_m == 0.0 {
        layer.base_p_pa * (-layer.exponent * dh_m).exp()
    } else {
        layer.base_p_pa * (layer.base_t_k / t_k).powf(layer.exponent)
    }
}

/// Geopotential height H, m', of geometric altitude `altitude_m`, m (NOAA-S/T 76-1562 eq 18).
#[inline(always)]
pub fn geopotential_height_m(altitude_m: f64) -> f64 {
    EARTH_RADIUS_M * altitude_m / (EARTH_RADIUS_M + altitude_m)
}

/// Standard-day molecular temperature (K) and pressure (Pa) at geometric altitude `altitude_m`.
///
/// Errors with [`AtmosError::AltitudeOutOfRange`] outside −5 000 … 86 000 m or if not finite.
#[inline]
pub fn standard_temperature_pressure(altitude_m: f64) -> Result<(f64, f64), AtmosError> {
    // The negated form also rejects NaN.
    if !(ALTITUDE_MIN_M..=ALTITUDE_MAX_M).contains(&altitude_m) {
        return Err(AtmosError::AltitudeOutOfRange {
            altitude_m,
            min_m: ALTITUDE_MIN_M,
            max_m: ALTITUDE_MAX_M,
        });
    }
    Ok(standard_temperature_pressure_in_range(altitude_m))
}

/// [`standard_temperature_pressure`] without the range check, for callers that have checked
/// `altitude_m` against a range inside −5 000 … 86 000 m themselves (the seed 000 model).
/// Always inlined so that a caller that uses only the temperature lets the optimiser drop the
/// pressure's `powf`.
#[inline(always)]
pub(crate) fn standard_temperature_pressure_in_range(altitude_m: f64) -> (f64, f64) {
    let h = geopotential_height_m(altitude_m);
    if h < 11_000.0 {
        let t = LAYER_0.base_t_k + LAYER_0.lapse_k_m * h;
        return (t, layer_pressure(&LAYER_0, t, h));
    }
    if h < 20_000.0 {
        let dh = h - LAYER_1.base_h_m;
        let t = LAYER_1.base_t_k + LAYER_1.lapse_k_m * dh;
        return (t, layer_pressure(&LAYER_1, t, dh));
    }
    let layers = &*LAYERS;
    let i = match h {
        h if h < 32_000.0 => 2,
        h if h < 47_000.0 => 3,
        h if h < 51_000.0 => 4,
        h if h < 71_000.0 => 5,
        _ => 6,
    };
    let layer = &layers[i];
    let dh = h - layer.base_h_m;
    let t = layer.base_t_k + layer.lapse_k_m * dh;
    (t, layer_pressure(layer, t, dh))
}

/// [`standard_temperature_pressure_in_range`] restricted to geometric altitudes whose
/// geopotential height is below 20 km (the two lowest layers, which need no table): the same
/// values there. With no lazily built table behind it, the whole computation is pure, so a
/// caller that reads neither value (the seed model inside the 6-DOF derivative) drops it.
#[inline(always)]
pub(crate) fn standard_temperature_pressure_below_20km(altitude_m: f64) -> (f64, f64) {
    let h = geopotential_height_m(altitude_m);
    debug_assert!(h < 20_000.0, "{altitude_m} m is above the second layer");
    if h < 11_000.0 {
        let t = LAYER_0.base_t_k + LAYER_0.lapse_k_m * h;
        return (t, layer_pressure(&LAYER_0, t, h));
    }
    let dh = h - LAYER_1.base_h_m;
    let t = LAYER_1.base_t_k + LAYER_1.lapse_k_m * dh;
    (t, layer_pressure(&LAYER_1, t, dh))
}

/// Speed of sound `a = sqrt(γ·R·T)`, m/s, at temperature `temperature_k`, K (eq 50).
#[inline]
pub fn speed_of_sound_m_s(temperature_k: f64) -> f64 {
    (GAMMA * GAS_CONSTANT_AIR_J_KG_K * temperature_k).sqrt()
}

/// Dynamic viscosity `μ = β·T^1.5/(T + S)`, Pa·s, at temperature `temperature_k`, K
/// (Sutherland's law, eq 51).
#[inline(always)]
pub fn dynamic_viscosity_pa_s(temperature_k: f64) -> f64 {
    SUTHERLAND_BETA * temperature_k * temperature_k.sqrt() / (temperature_k + SUTHERLAND_S_K)
}

/// Air data of the U.S. Standard Atmosphere 1976 at geometric altitude `altitude_m` (m) on an
/// ISA + ΔT day (`isa_dev_k`, K).
///
/// **ISA + ΔT convention:** `altitude_m` is taken as *pressure altitude*, so the pressure is the
/// standard pressure at that altitude; the temperature is `T = T_std + ΔT`; then
/// `ρ = p/(R·T)`, `a = sqrt(γ·R·T)` and `μ` follows from `T` (Sutherland). Heights are not
/// corrected for the non-standard column (no hypsometric correction).
///
/// Valid from −5 000 m to 86 000 m geometric; see the module docs for the `T_M` vs kinetic
/// temperature choice above 80 km.
///
/// # Errors
/// [`AtmosError::AltitudeOutOfRange`] for non-finite or out-of-range altitude;
/// [`AtmosError::InvalidIsaDeviation`] for non-finite ΔT or ΔT making T ≤ 0.
#[doc(alias = "ISA")]
#[inline]
pub fn us1976(altitude_m: f64, isa_dev_k: f64) -> Result<AirData, AtmosError> {
    let (t_std, pressure_pa) = standard_temperature_pressure(altitude_m)?;
    let temperature_k = t_std + isa_dev_k;
    // T_std is finite, so once ΔT is finite the sum is too (no NaN reaches the comparison).
    if !isa_dev_k.is_finite() || temperature_k <= 0.0 {
        return Err(AtmosError::InvalidIsaDeviation {
            isa_dev_k,
            temperature_k,
        });
    }
    Ok(AirData {
        altitude_m,
        temperature_k,
        pressure_pa,
        density_kg_m3: pressure_pa / (GAS_CONSTANT_AIR_J_KG_K * temperature_k),
        speed_of_sound_m_s: speed_of_sound_m_s(temperature_k),
    })
}

/// Sea-level standard density ρ0 = p0/(R·T0), kg/m³ (≈ 1.225 0).
pub fn density_sl_std_kg_m3() -> f64 {
    PRESSURE_SL_STD_PA / (GAS_CONSTANT_AIR_J_KG_K * TEMPERATURE_SL_STD_K)
}

/// Sea-level standard speed of sound a0 = sqrt(γ·R·T0), m/s (≈ 340.294).
pub fn speed_of_sound_sl_std_m_s() -> f64 {
    speed_of_sound_m_s(TEMPERATURE_SL_STD_K)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// Geometric altitude of geopotential height `h` (inverse of eq 18).
    fn z_of_h(h: f64) -> f64 {
        EARTH_RADIUS_M * h / (EARTH_RADIUS_M - h)
    }

    #[test]
    fn layer_base_values_match_published_constants() {
        // NOAA-S/T 76-1562 Table 4 (P_b at the layer bases, geopotential heights).
        let published = [
            (11_000.0, 216.65, 22_632.06),
            (20_000.0, 216.65, 5_474.889),
            (32_000.0, 228.65, 868.0187),
            (47_000.0, 270.65, 110.9063),
            (51_000.0, 270.65, 66.93887),
            (71_000.0, 214.65, 3.956_420),
        ];
        for (h, t_pub, p_pub) in published {
            let (t, p) = standard_temperature_pressure(z_of_h(h)).unwrap();
            println!("H = {h:>6} m'  T {t:.6} vs {t_pub}  p {p:.7} vs {p_pub}");
            assert!(rel(t, t_pub) < 1e-12);
            assert!(rel(p, p_pub) < 5e-7, "p at {h}: {p} vs {p_pub}");
        }
    }

    #[test]
    fn constant_first_layers_equal_table() {
        for (a, b) in [(LAYER_0, LAYERS[0]), (LAYER_1, LAYERS[1])] {
            assert_eq!(a.base_h_m.to_bits(), b.base_h_m.to_bits());
            assert_eq!(a.base_t_k.to_bits(), b.base_t_k.to_bits());
            assert_eq!(a.lapse_k_m.to_bits(), b.lapse_k_m.to_bits());
            assert_eq!(a.base_p_pa.to_bits(), b.base_p_pa.to_bits());
            assert_eq!(a.exponent.to_bits(), b.exponent.to_bits());
        }
    }

    #[test]
    fn sea_level_values() {
        let air = us1976(0.0, 0.0).unwrap();
        assert_eq!(air.temperature_k, 288.15);
        assert_eq!(air.pressure_pa, 101_325.0);
        assert!((air.density_kg_m3 - 1.225).abs() < 5e-5);
        assert!((air.speed_of_sound_m_s - 340.294).abs() < 5e-4);
        assert!((air.dynamic_viscosity_pa_s() - 1.7894e-5).abs() < 5e-10);
    }

    #[test]
    fn pressure_is_continuous_at_layer_bases() {
        for &h in &LAYER_BASE_GEOPOTENTIAL_M[1..] {
            let z = z_of_h(h);
            let below = standard_temperature_pressure(z - 1e-6).unwrap();
            let above = standard_temperature_pressure(z + 1e-6).unwrap();
            assert!(rel(below.1, above.1) < 1e-9);
            assert!((below.0 - above.0).abs() < 1e-8);
        }
    }

    #[test]
    fn isa_deviation_keeps_pressure_and_changes_density() {
        let std = us1976(3_000.0, 0.0).unwrap();
        let hot = us1976(3_000.0, 15.0).unwrap();
        assert_eq!(std.pressure_pa, hot.pressure_pa);
        assert!(rel(hot.temperature_k, std.temperature_k + 15.0) < 1e-15);
        assert!(
            rel(
                hot.density_kg_m3 * hot.temperature_k,
                std.density_kg_m3 * std.temperature_k
            ) < 1e-14
        );
    }

    #[test]
    fn rejects_bad_input() {
        for z in [
            -5_000.1,
            86_000.1,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            assert!(matches!(
                us1976(z, 0.0),
                Err(AtmosError::AltitudeOutOfRange { .. })
            ));
        }
        assert!(us1976(-5_000.0, 0.0).is_ok());
        assert!(us1976(86_000.0, 0.0).is_ok());
        for dt in [f64::NAN, f64::INFINITY, -288.15, -400.0] {
            assert!(matches!(
                us1976(0.0, dt),
                Err(AtmosError::InvalidIsaDeviation { .. })
            ));
        }
    }
}
