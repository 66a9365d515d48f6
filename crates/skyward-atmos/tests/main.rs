//! Integration and validation tests of skyward-atmos (the crate's single test binary).

use proptest::prelude::*;
use skyward_atmos::airspeed::{
    cas_from_mach, dynamic_pressure_pa, eas_from_tas, impact_pressure_pa, mach_from_cas,
    mach_from_impact_pressure, tas_from_eas,
};
use skyward_atmos::seed000::{seed000_cas_from_mach_linear, seed000_fast};
use skyward_atmos::{us1976, AirData, Airspeeds, AtmosError, AtmosphereModel};
use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

// ---------------------------------------------------------------------------------------------
// Independent re-derivation of the 1976 standard: integrate the hydrostatic equation
// d(ln p)/dH = −g0·M0/(R*·T_M(H)) numerically (composite Simpson, per layer), with the
// standard's defining constants pinned here, not taken from the crate.
// ---------------------------------------------------------------------------------------------

const R_STAR: f64 = 8_314.32; // J/(kmol·K), NOAA-S/T 76-1562 Table 2
const M0: f64 = 28.9644; // kg/kmol
const G0: f64 = 9.806_65; // m²/(s²·m')
const R0: f64 = 6_356_766.0; // m
const H_B: [f64; 8] = [0.0, 11e3, 20e3, 32e3, 47e3, 51e3, 71e3, 84_852.0];
const T_B: [f64; 8] = [
    288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65, 186.946,
];

/// Molecular temperature as a piecewise-linear interpolation of the base temperatures
/// (Table 4 of the standard), extended downward with the first gradient.
fn t_m_reference(h: f64) -> f64 {
    let i = (0..7).rev().find(|&i| h >= H_B[i]).unwrap_or(0);
    let slope = (T_B[i + 1] - T_B[i]) / (H_B[i + 1] - H_B[i]);
    T_B[i] + slope * (h - H_B[i])
}

/// ∫ dH/T_M from 0 to `h`, by composite Simpson with 2 000 intervals per layer piece.
fn integral_inverse_temperature(h: f64) -> f64 {
    let simpson = |a: f64, b: f64| {
        let n = 2_000;
        let step = (b - a) / n as f64;
        let mut sum = 1.0 / t_m_reference(a) + 1.0 / t_m_reference(b);
        for k in 1..n {
            let w = if k % 2 == 1 { 4.0 } else { 2.0 };
            sum += w / t_m_reference(a + step * k as f64);
        }
        sum * step / 3.0
    };
    if h <= 0.0 {
        return -simpson(h, 0.0);
    }
    let mut total = 0.0;
    for i in 0..7 {
        if h <= H_B[i] {
            break;
        }
        let top = if i == 6 { h } else { h.min(H_B[i + 1]) };
        total += simpson(H_B[i], top);
    }
    total
}

fn reference_air(z: f64) -> (f64, f64, f64, f64, f64) {
    let h = R0 * z / (R0 + z);
    let t = t_m_reference(h);
    let p = 101_325.0 * (-G0 * M0 / R_STAR * integral_inverse_temperature(h)).exp();
    let rho = p * M0 / (R_STAR * t);
    let a = (1.4 * R_STAR / M0 * t).sqrt();
    let mu = 1.458e-6 * t.powf(1.5) / (t + 110.4);
    (t, p, rho, a, mu)
}

#[test]
fn val_us1976_closed_form_vs_hydrostatic_integration() {
    let mut worst = 0.0_f64;
    let mut z = -5_000.0;
    while z <= 86_000.0 {
        let air = us1976(z, 0.0).unwrap();
        let (t, p, rho, a, mu) = reference_air(z);
        for (ours, theirs) in [
            (air.temperature_k, t),
            (air.pressure_pa, p),
            (air.density_kg_m3, rho),
            (air.speed_of_sound_m_s, a),
            (air.dynamic_viscosity_pa_s(), mu),
        ] {
            if rel(ours, theirs) > 1e-12 {
                println!("z {z}: ours {ours:e} reference {theirs:e}");
            }
            worst = worst.max(rel(ours, theirs));
        }
        z += 250.0;
    }
    println!("worst relative difference vs hydrostatic integration: {worst:.3e}");
    assert!(worst <= 1e-12, "{worst}");
}

// ---------------------------------------------------------------------------------------------
// Published tables.
// ---------------------------------------------------------------------------------------------

const TABLE: &str = include_str!("../../../data/validation/us1976_table.csv");

#[test]
fn val_us1976_table_geometric() {
    let table = skyward_core::reference::ReferenceTable::parse("us1976_table.csv", TABLE).unwrap();
    let mut rows = 0;
    println!(
        "{:>7} {:>22} {:>24} {:>24} {:>18} {:>22}",
        "z m", "T K ours|table", "p Pa", "rho kg/m3", "a m/s", "mu Pa s"
    );
    for row in table.rows() {
        let num = |name| row.f64(name).unwrap_or_else(|e| panic!("{e}"));
        let (z, t, p, rho, a, mu) = (
            num("altitude_m"),
            num("temperature_k"),
            num("pressure_pa"),
            num("density_kg_m3"),
            num("speed_of_sound_m_s"),
            num("dynamic_viscosity_pa_s"),
        );
        let air = us1976(z, 0.0).unwrap();
        println!(
            "{z:>7} {:>10.3}|{t:<10.3} {:>11.6e}|{p:<11.6e} {:>11.6e}|{rho:<11.6e} {:>8.2}|{a:<8.2} {:>10.4e}|{mu:<10.4e}",
            air.temperature_k, air.pressure_pa, air.density_kg_m3, air.speed_of_sound_m_s, air.dynamic_viscosity_pa_s()
        );
        // Tolerances follow the printed digits: T to 0.001 K, p and ρ to 6 significant figures,
        // a to 0.01 m/s, μ to 5 significant figures. Above 80 km the table's T (and μ) are
        // kinetic, ours molecular-scale (≤ 0.042 % apart, documented in us1976.rs).
        let high = z > 80_000.0;
        let t_tol = if high { 0.09 } else { 6e-4 };
        assert!((air.temperature_k - t).abs() <= t_tol, "T at {z}");
        assert!(rel(air.pressure_pa, p) <= 1e-5, "p at {z}");
        assert!(rel(air.density_kg_m3, rho) <= 1e-5, "rho at {z}");
        assert!((air.speed_of_sound_m_s - a).abs() <= 6e-3, "a at {z}");
        assert!(
            rel(air.dynamic_viscosity_pa_s(), mu) <= if high { 4e-4 } else { 5e-5 },
            "mu at {z}"
        );
        rows += 1;
    }
    assert!(rows >= 12);
}

#[test]
fn val_us1976_sea_level_constants() {
    let air = us1976(0.0, 0.0).unwrap();
    assert!(rel(air.density_kg_m3, 1.225) < 1e-5);
    assert!(rel(air.speed_of_sound_m_s, 340.294) < 2e-6);
    assert!(rel(air.dynamic_viscosity_pa_s(), 1.7894e-5) < 3e-5);
}

// ---------------------------------------------------------------------------------------------
// Airspeeds.
// ---------------------------------------------------------------------------------------------

/// Seed 000 eq 3-6 / NACA 1135 written independently, in knots, with a0 in kt.
fn cas_kt_subsonic_reference(mach: f64, delta: f64) -> f64 {
    let a0_kt = (1.4 * R_STAR / M0 * 288.15).sqrt() / (1852.0 / 3600.0);
    let qc_p0 = delta * ((1.0 + 0.2 * mach * mach).powf(3.5) - 1.0);
    a0_kt * (5.0 * ((qc_p0 + 1.0).powf(2.0 / 7.0) - 1.0)).sqrt()
}

/// General-γ Rayleigh pitot formula p02/p − 1.
fn rayleigh_reference(m: f64) -> f64 {
    let g: f64 = 1.4;
    let m2 = m * m;
    ((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0))
        * (1.0 - g + 2.0 * g * m2)
        / (g + 1.0)
        - 1.0
}

#[test]
fn val_cas_mach_08_tropopause() {
    let air = us1976(ft_to_m(36_089.0), 0.0).unwrap();
    let delta = air.pressure_pa / 101_325.0;
    let ours = m_s_to_kt(cas_from_mach(0.8, &air).unwrap());
    let theirs = cas_kt_subsonic_reference(0.8, delta);
    println!("M 0.8 at 36 089 ft: CAS ours {ours:.6} kt, reference {theirs:.6} kt");
    assert!(rel(ours, theirs) < 1e-12);
    assert!((ours - 265.59).abs() < 0.01);
}

#[test]
fn val_supersonic_cas_by_bisection() {
    // M 2.5 at 20 000 ft (supersonic flight Mach *and* supersonic CAS); CAS found by bisection
    // of the sea-level Rayleigh relation.
    let air = us1976(ft_to_m(20_000.0), 0.0).unwrap();
    let qc = air.pressure_pa * rayleigh_reference(2.5);
    assert!(rel(impact_pressure_pa(2.5, air.pressure_pa).unwrap(), qc) < 1e-13);
    let a0 = (1.4 * R_STAR / M0 * 288.15).sqrt();
    let target = qc / 101_325.0;
    let (mut lo, mut hi) = (1.0, 5.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if rayleigh_reference(mid) < target {
            lo = mid
        } else {
            hi = mid
        }
    }
    let theirs = 0.5 * (lo + hi) * a0;
    let ours = cas_from_mach(2.5, &air).unwrap();
    println!(
        "M 2.5 at 20 kft: CAS ours {:.9} kt, bisection {:.9} kt",
        m_s_to_kt(ours),
        m_s_to_kt(theirs)
    );
    assert!(ours > a0, "supersonic CAS");
    assert!(rel(ours, theirs) < 1e-13);
    // M 2 at 50 000 ft: supersonic flight, subsonic CAS (eq 3-6 inverse on the sea-level side).
    let air = us1976(ft_to_m(50_000.0), 0.0).unwrap();
    let qc_p0 = air.pressure_pa * rayleigh_reference(2.0) / 101_325.0;
    let theirs = a0 * (5.0 * ((qc_p0 + 1.0).powf(2.0 / 7.0) - 1.0)).sqrt();
    assert!(rel(cas_from_mach(2.0, &air).unwrap(), theirs) < 1e-13);
}

#[test]
fn airspeeds_struct_is_consistent() {
    let air = us1976(9_000.0, 12.0).unwrap();
    let s = Airspeeds::from_mach(0.82, &air).unwrap();
    assert!(rel(s.tas_m_s, 0.82 * air.speed_of_sound_m_s) < 1e-15);
    assert!(rel(s.qbar_pa, dynamic_pressure_pa(air.density_kg_m3, s.tas_m_s)) < 1e-15);
    assert!(rel(s.eas_m_s, eas_from_tas(s.tas_m_s, &air).unwrap()) < 1e-15);
    assert!(
        rel(
            s.impact_pressure_pa,
            impact_pressure_pa(0.82, air.pressure_pa).unwrap()
        ) < 1e-15
    );
    for other in [
        Airspeeds::from_tas(s.tas_m_s, &air).unwrap(),
        Airspeeds::from_cas(s.cas_m_s, &air).unwrap(),
        Airspeeds::from_eas(s.eas_m_s, &air).unwrap(),
    ] {
        assert!(rel(other.mach, s.mach) < 1e-13);
        assert!(rel(other.cas_m_s, s.cas_m_s) < 1e-13);
    }
    // qbar = 0.7·p·M² identity.
    assert!(rel(s.qbar_pa, 0.7 * air.pressure_pa * 0.82 * 0.82) < 1e-12);
}

#[test]
fn isa_deviation_changes_tas_not_cas_mach_relation() {
    let cold = us1976(6_000.0, -20.0).unwrap();
    let hot = us1976(6_000.0, 20.0).unwrap();
    let m_cold = mach_from_cas(kt_to_m_s(280.0), &cold).unwrap();
    let m_hot = mach_from_cas(kt_to_m_s(280.0), &hot).unwrap();
    assert_eq!(m_cold, m_hot);
    let tas_cold = Airspeeds::from_cas(kt_to_m_s(280.0), &cold)
        .unwrap()
        .tas_m_s;
    let tas_hot = Airspeeds::from_cas(kt_to_m_s(280.0), &hot).unwrap().tas_m_s;
    assert!(tas_hot > tas_cold);
}

#[test]
fn seed_linear_cas_accuracy_sea_level() {
    // spec nav4d-707 §6.3: eq 3-7 is −0.8 % at sea level.
    let air = us1976(0.0, 0.0).unwrap();
    for m in [0.2, 0.4, 0.6] {
        let exact = cas_from_mach(m, &air).unwrap();
        let e = seed000_cas_from_mach_linear(m, 0.0) / exact - 1.0;
        assert!((e + 0.008).abs() < 0.001, "M {m}: {e}");
    }
}

proptest! {
    #[test]
    fn prop_cas_mach_cas_round_trip(z in -5_000.0..86_000.0_f64, dt in -60.0..60.0_f64, cas_kt in 0.0..1_500.0_f64) {
        let air = us1976(z, dt).unwrap();
        let m = mach_from_cas(kt_to_m_s(cas_kt), &air).unwrap();
        let back = m_s_to_kt(cas_from_mach(m, &air).unwrap());
        prop_assert!((back - cas_kt).abs() <= 1e-9, "{cas_kt} → M {m} → {back}");
    }

    #[test]
    fn prop_mach_impact_pressure_round_trip(m in 0.0..20.0_f64, p in 0.1..2e5_f64) {
        let qc = impact_pressure_pa(m, p).unwrap();
        let back = mach_from_impact_pressure(qc, p).unwrap();
        prop_assert!((back - m).abs() <= 1e-13 * m.max(1e-3), "{m} → {back}");
    }

    #[test]
    fn prop_tas_eas_round_trip(z in -5_000.0..86_000.0_f64, tas in 0.0..3_000.0_f64) {
        let air = us1976(z, 0.0).unwrap();
        let back = tas_from_eas(eas_from_tas(tas, &air).unwrap(), &air).unwrap();
        prop_assert!((back - tas).abs() <= 1e-12 * tas.max(1.0));
    }

    #[test]
    fn prop_pressure_decreases_with_altitude(z in -5_000.0..85_999.0_f64, dz in 0.01..1_000.0_f64) {
        let lo = us1976(z, 0.0).unwrap();
        let hi = us1976((z + dz).min(86_000.0), 0.0).unwrap();
        prop_assert!(hi.pressure_pa < lo.pressure_pa);
    }
}

// ---------------------------------------------------------------------------------------------
// Errors.
// ---------------------------------------------------------------------------------------------

#[test]
fn out_of_range_is_an_error_with_context() {
    let err = us1976(90_000.0, 0.0).unwrap_err();
    assert_eq!(
        err,
        AtmosError::AltitudeOutOfRange {
            altitude_m: 90_000.0,
            min_m: -5_000.0,
            max_m: 86_000.0
        }
    );
    assert!(err.to_string().contains("90000"));
    assert!(AtmosphereModel::default().at(-6_000.0).is_err());
    assert!(matches!(
        seed000_fast(20_000.0),
        Err(AtmosError::AltitudeOutOfRange { .. })
    ));
    assert!(matches!(
        us1976(0.0, -300.0),
        Err(AtmosError::InvalidIsaDeviation { .. })
    ));
}

#[test]
fn air_data_serialises_with_unit_suffixed_keys() {
    let air: AirData = us1976(0.0, 0.0).unwrap();
    let json = serde_json::to_string(&air).unwrap();
    for key in [
        "altitude_m",
        "temperature_k",
        "pressure_pa",
        "density_kg_m3",
        "speed_of_sound_m_s",
        "dynamic_viscosity_pa_s",
    ] {
        assert!(json.contains(key), "{json}");
    }
}
