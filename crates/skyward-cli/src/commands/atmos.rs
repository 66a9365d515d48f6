//! `skyward atmos`: the standard atmosphere at one altitude, or a CSV table.

use skyward_atmos::{AirData, AtmosError, AtmosphereModel};
use skyward_core::units::{ft_to_m, m_to_ft};

use crate::args::{AltitudeArg, AtmosArgs, ModelArg};
use crate::error::CliError;
use crate::output::{print_json, Stdout};

/// Largest number of rows `--table` will print (guards against `0:1e9:1e-3`).
const MAX_TABLE_ROWS: usize = 100_000;

/// Build the atmosphere model from the flags.
pub fn model_from_args(model: ModelArg, isa_dev_k: f64) -> Result<AtmosphereModel, CliError> {
    match model {
        ModelArg::Us1976 => Ok(AtmosphereModel::Us1976 { isa_dev_k }),
        ModelArg::Seed000Fast if isa_dev_k != 0.0 => Err(CliError::bad_argument(
            "--isa-dev-k",
            "the seed000-fast model is a standard-day fit; use --model us1976 for ISA+ΔT days",
        )),
        ModelArg::Seed000Fast => Ok(AtmosphereModel::Seed000Fast),
    }
}

/// The altitude in metres from `--alt-ft` / `--alt-m`, with the flag that gave it.
pub fn altitude_m_from_args(alt: &AltitudeArg) -> Result<(f64, &'static str), CliError> {
    match (alt.alt_ft, alt.alt_m) {
        (Some(ft), None) => Ok((ft_to_m(ft), "--alt-ft")),
        (None, Some(m)) => Ok((m, "--alt-m")),
        _ => Err(CliError::bad_argument(
            "--alt-ft/--alt-m",
            "give the altitude with exactly one of --alt-ft or --alt-m",
        )),
    }
}

/// Evaluate the model, naming `flag` when the altitude is out of range (and `--isa-dev-k`
/// when the temperature deviation is impossible).
pub fn air_at(model: &AtmosphereModel, altitude_m: f64, flag: &str) -> Result<AirData, CliError> {
    model.at(altitude_m).map_err(|e| match e {
        AtmosError::InvalidIsaDeviation { .. } => CliError::bad_argument("--isa-dev-k", e),
        _ => CliError::bad_argument(flag, e),
    })
}

/// Run `skyward atmos`.
pub fn run(args: &AtmosArgs) -> Result<(), CliError> {
    let model = model_from_args(args.model, args.isa_dev_k)?;
    let mut out = Stdout::new();
    if let Some(spec) = &args.table {
        let (start, end, step) = parse_range(spec)?;
        let to_m = |v: f64| if args.table_in_m { v } else { ft_to_m(v) };
        out.line("altitude_ft,altitude_m,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s,dynamic_viscosity_pa_s")?;
        for i in 0..=((end - start) / step + 1e-9).floor() as usize {
            let v = start + i as f64 * step;
            let air = air_at(&model, to_m(v), "--table")?;
            out.line(&format!(
                "{:.3},{:.3},{:.6},{:.9e},{:.9e},{:.6},{:.9e}",
                m_to_ft(air.altitude_m),
                air.altitude_m,
                air.temperature_k,
                air.pressure_pa,
                air.density_kg_m3,
                air.speed_of_sound_m_s,
                air.dynamic_viscosity_pa_s()
            ))?;
        }
        return out.finish();
    }
    let (altitude_m, flag) = altitude_m_from_args(&args.altitude)?;
    let air = air_at(&model, altitude_m, flag)?;
    if args.json {
        return print_json(&serde_json::json!({
            "altitude_m": air.altitude_m,
            "temperature_k": air.temperature_k,
            "pressure_pa": air.pressure_pa,
            "density_kg_m3": air.density_kg_m3,
            "speed_of_sound_m_s": air.speed_of_sound_m_s,
            "dynamic_viscosity_pa_s": air.dynamic_viscosity_pa_s(),
            "model": model.name(),
        }));
    }
    out.line(&format!(
        "atmosphere: {} (ISA{:+} K)",
        model.name(),
        args.isa_dev_k
    ))?;
    out.line(&format!(
        "altitude          {:>14.3} m    {:>12.1} ft",
        air.altitude_m,
        m_to_ft(air.altitude_m)
    ))?;
    out.line(&format!(
        "temperature       {:>14.4} K    {:>12.3} °C",
        air.temperature_k,
        air.temperature_k - skyward_core::units::K_AT_0_C
    ))?;
    out.line(&format!(
        "pressure          {:>14.4} Pa   {:>12.4} hPa",
        air.pressure_pa,
        air.pressure_pa / 100.0
    ))?;
    out.line(&format!(
        "density           {:>14.7} kg/m³",
        air.density_kg_m3
    ))?;
    out.line(&format!(
        "speed of sound    {:>14.4} m/s  {:>12.3} kt",
        air.speed_of_sound_m_s,
        skyward_core::units::m_s_to_kt(air.speed_of_sound_m_s)
    ))?;
    out.line(&format!(
        "dynamic viscosity {:>14.5e} Pa·s",
        air.dynamic_viscosity_pa_s()
    ))?;
    out.finish()
}

/// Parse `START:END:STEP` (STEP > 0, END ≥ START).
pub fn parse_range(spec: &str) -> Result<(f64, f64, f64), CliError> {
    let bad = |why: &str| {
        CliError::bad_argument(
            "--table",
            format!("{why} (found '{spec}', expected START:END:STEP such as 0:65000:1000)"),
        )
    };
    let parts: Vec<&str> = spec.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected three numbers separated by ':'"));
    }
    let mut v = [0.0; 3];
    for (slot, text) in v.iter_mut().zip(&parts) {
        *slot = crate::args::finite_f64(text).map_err(|e| bad(&e))?;
    }
    let [start, end, step] = v;
    if step <= 0.0 {
        return Err(bad("STEP must be positive"));
    }
    if end < start {
        return Err(bad("END must not be below START"));
    }
    if (end - start) / step > MAX_TABLE_ROWS as f64 {
        return Err(bad(&format!("more than {MAX_TABLE_ROWS} rows")));
    }
    Ok((start, end, step))
}
