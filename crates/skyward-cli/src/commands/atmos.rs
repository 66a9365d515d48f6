//! `skyward atmos`: the standard atmosphere at one altitude, or a CSV table.
//!
//! Every input is checked before the first line is printed: the altitude (or the whole
//! `--table` range) against the model's range, in the unit given, and `--isa-dev-k` against
//! −100…+100 K ([`crate::ranges`]).

use serde::Serialize;
use skyward_atmos::{AirData, AtmosphereModel};
use skyward_core::units::m_to_ft;

use crate::args::AtmosArgs;
use crate::commands::common::atmosphere::{
    air_at, altitude_m_from_args, checked_altitude_m, model_from_args, AltitudeUnit,
};
use crate::error::CliError;
use crate::output::{print_json, Stdout};

/// Largest number of rows `--table` will print (guards against `0:1e9:1e-3`).
const MAX_TABLE_ROWS: usize = 100_000;

/// `atmos --json`: the air at one altitude, SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct AtmosReport {
    /// Geometric altitude, m.
    altitude_m: f64,
    temperature_k: f64,
    pressure_pa: f64,
    density_kg_m3: f64,
    speed_of_sound_m_s: f64,
    dynamic_viscosity_pa_s: f64,
    /// `us1976` or `seed000-fast`.
    model: &'static str,
}

impl AtmosReport {
    fn new(air: &AirData, model: &AtmosphereModel) -> Self {
        AtmosReport {
            altitude_m: air.altitude_m,
            temperature_k: air.temperature_k,
            pressure_pa: air.pressure_pa,
            density_kg_m3: air.density_kg_m3,
            speed_of_sound_m_s: air.speed_of_sound_m_s,
            dynamic_viscosity_pa_s: air.dynamic_viscosity_pa_s(),
            model: model.name(),
        }
    }
}

/// Run `skyward atmos`.
pub fn run(args: &AtmosArgs) -> Result<(), CliError> {
    let model = model_from_args(args.model, args.isa_dev_k)?;
    if let Some(spec) = &args.table {
        return table(&model, spec, args.table_in_m);
    }
    let altitude_m = altitude_m_from_args(&model, &args.altitude)?;
    let air = air_at(&model, altitude_m)?;
    let r = AtmosReport::new(&air, &model);
    if args.json {
        return print_json(&r);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "atmosphere: {} (ISA{:+} K)",
        r.model, args.isa_dev_k
    ))?;
    out.line(&format!(
        "altitude          {:>14.3} m    {:>12.1} ft",
        r.altitude_m,
        m_to_ft(r.altitude_m)
    ))?;
    out.line(&format!(
        "temperature       {:>14.4} K    {:>12.3} °C",
        r.temperature_k,
        r.temperature_k - skyward_core::units::K_AT_0_C
    ))?;
    out.line(&format!(
        "pressure          {:>14.4} Pa   {:>12.4} hPa",
        r.pressure_pa,
        r.pressure_pa / 100.0
    ))?;
    out.line(&format!(
        "density           {:>14.7} kg/m³",
        r.density_kg_m3
    ))?;
    out.line(&format!(
        "speed of sound    {:>14.4} m/s  {:>12.3} kt",
        r.speed_of_sound_m_s,
        skyward_core::units::m_s_to_kt(r.speed_of_sound_m_s)
    ))?;
    out.line(&format!(
        "dynamic viscosity {:>14.5e} Pa·s",
        r.dynamic_viscosity_pa_s
    ))?;
    out.finish()
}

/// The altitudes of a `--table` (in the table's unit), each one checked against the model's
/// range before any row is printed.
fn table_altitudes(
    model: &AtmosphereModel,
    spec: &str,
    unit: AltitudeUnit,
) -> Result<Vec<f64>, CliError> {
    let (start, end, step) = parse_range(spec)?;
    let rows = ((end - start) / step + 1e-9).floor() as usize + 1;
    let values: Vec<f64> = (0..rows).map(|i| start + i as f64 * step).collect();
    // The rows increase, so the first and the last bound them all; checking those two
    // values (as computed) is checking every row.
    for &v in [values[0], values[rows - 1]].iter() {
        checked_altitude_m(model, v, unit, "--table")?;
    }
    Ok(values)
}

fn table(model: &AtmosphereModel, spec: &str, in_m: bool) -> Result<(), CliError> {
    let unit = if in_m {
        AltitudeUnit::M
    } else {
        AltitudeUnit::Ft
    };
    let altitudes = table_altitudes(model, spec, unit)?;
    let mut out = Stdout::new();
    out.line("altitude_ft,altitude_m,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s,dynamic_viscosity_pa_s")?;
    for v in altitudes {
        let air = air_at(model, unit.to_m(v))?;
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
    out.finish()
}

/// Parse `START:END:STEP` (STEP > 0, END ≥ START, at most [`MAX_TABLE_ROWS`] rows).
fn parse_range(spec: &str) -> Result<(f64, f64, f64), CliError> {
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
