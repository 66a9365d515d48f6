//! `skyward demo`: a short tour of what is built, on the bundled defaults.

use skyward_atmos::{Airspeeds, AtmosphereModel};
use skyward_core::units::{ft_to_m, kt_to_m_s, m_s_to_kt};

use crate::args::DemoArgs;
use crate::commands::atmos::air_at;
use crate::error::CliError;
use crate::output::Stdout;

/// Run `skyward demo`.
pub fn run(_args: &DemoArgs) -> Result<(), CliError> {
    let mut out = Stdout::new();
    let std_day = AtmosphereModel::default();
    let fast = AtmosphereModel::Seed000Fast;
    out.line("Skyward demo")?;
    out.line("")?;
    out.line("1. US Standard Atmosphere 1976 vs the 707 thesis' fast fit (seed 000 eqs 3-2, 3-4)")?;
    out.line("   altitude_ft  temperature_k  pressure_pa  density_kg_m3  seed000_density  error_%  speed_of_sound_m_s  seed000_sound  error_%")?;
    for alt_ft in (0..=45_000).step_by(5_000) {
        let h = ft_to_m(alt_ft as f64);
        let a = air_at(&std_day, h, "demo")?;
        let f = air_at(&fast, h, "demo")?;
        out.line(&format!(
            "   {:>11}  {:>13.3}  {:>11.1}  {:>13.6}  {:>15.6}  {:>7.2}  {:>18.3}  {:>13.3}  {:>7.2}",
            alt_ft,
            a.temperature_k,
            a.pressure_pa,
            a.density_kg_m3,
            f.density_kg_m3,
            100.0 * (f.density_kg_m3 / a.density_kg_m3 - 1.0),
            a.speed_of_sound_m_s,
            f.speed_of_sound_m_s,
            100.0 * (f.speed_of_sound_m_s / a.speed_of_sound_m_s - 1.0),
        ))?;
    }
    out.line("")?;
    out.line("2. Airspeeds (US 1976): a 707 descent schedule, 280 KCAS / Mach 0.78")?;
    out.line("   altitude_ft  cas_kt   eas_kt   tas_kt    mach    qbar_pa")?;
    // (altitude_ft, given speed: Mach if `is_mach`, else CAS in kt)
    for (alt_ft, is_mach, value) in [
        (35_000.0, true, 0.78),
        (30_000.0, false, 280.0),
        (20_000.0, false, 280.0),
        (10_000.0, false, 250.0),
        (0.0, false, 250.0),
    ] {
        let air = air_at(&std_day, ft_to_m(alt_ft), "demo")?;
        let v = if is_mach {
            Airspeeds::from_mach(value, &air)
        } else {
            Airspeeds::from_cas(kt_to_m_s(value), &air)
        }
        .map_err(|e| CliError::RunFailed(e.to_string()))?;
        out.line(&format!(
            "   {:>11.0}  {:>6.1}  {:>7.1}  {:>7.1}  {:>6.4}  {:>9.1}",
            alt_ft,
            m_s_to_kt(v.cas_m_s),
            m_s_to_kt(v.eas_m_s),
            m_s_to_kt(v.tas_m_s),
            v.mach,
            v.qbar_pa
        ))?;
    }
    out.line("")?;
    out.line(
        "Try: skyward atmos --alt-ft 36089 --json | skyward airspeed --alt-ft 30000 --cas-kt 300",
    )?;
    out.finish()
}
