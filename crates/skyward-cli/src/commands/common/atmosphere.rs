//! The atmosphere model and altitude from the flags, checked against the model's documented
//! range in the unit the user gave (`--alt-ft` in ft, `--alt-m` in m) before any evaluation.

use skyward_atmos::{seed000, us1976, AirData, AtmosError, AtmosphereModel};
use skyward_core::units::{ft_to_m, m_to_ft};

use crate::args::{AltitudeArg, AtmosphereArg};
use crate::error::CliError;
use crate::ranges::ISA_DEV_K;
use skyward_data::format::num;

/// Build the atmosphere model from `--model`/`--atmosphere` and `--isa-dev-k` (checked
/// against its range, −100…+100 K).
pub fn model_from_args(model: AtmosphereArg, isa_dev_k: f64) -> Result<AtmosphereModel, CliError> {
    let isa_dev_k = ISA_DEV_K.check(isa_dev_k)?;
    match model {
        AtmosphereArg::Us1976 => Ok(AtmosphereModel::Us1976 { isa_dev_k }),
        AtmosphereArg::Seed000Fast if isa_dev_k != 0.0 => Err(CliError::bad_argument(
            "--isa-dev-k",
            "the seed000-fast model is a standard-day fit; use --model us1976 for ISA+ΔT days",
        )),
        AtmosphereArg::Seed000Fast => Ok(AtmosphereModel::Seed000Fast),
    }
}

/// The geometric altitude range of `model`, m (both ends accepted).
pub fn altitude_range_m(model: &AtmosphereModel) -> (f64, f64) {
    match model {
        AtmosphereModel::Us1976 { .. } => (us1976::ALTITUDE_MIN_M, us1976::ALTITUDE_MAX_M),
        AtmosphereModel::Seed000Fast => (seed000::ALTITUDE_MIN_M, seed000::ALTITUDE_MAX_M),
    }
}

/// A length unit of an altitude flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AltitudeUnit {
    /// Feet (`--alt-ft`, `--table` by default).
    Ft,
    /// Metres (`--alt-m`, `--table --table-in-m`).
    M,
}

impl AltitudeUnit {
    /// The altitude in metres.
    pub fn to_m(self, value: f64) -> f64 {
        match self {
            AltitudeUnit::Ft => ft_to_m(value),
            AltitudeUnit::M => value,
        }
    }

    fn of_m(self, altitude_m: f64) -> f64 {
        match self {
            AltitudeUnit::Ft => m_to_ft(altitude_m),
            AltitudeUnit::M => altitude_m,
        }
    }

    fn symbol(self) -> &'static str {
        match self {
            AltitudeUnit::Ft => "ft",
            AltitudeUnit::M => "m",
        }
    }
}

/// `value` (in `unit`, given with `flag`) as metres, or exit 2 when it is outside `model`'s
/// range; the message gives value and range in `unit`. The test is the library's own (in
/// metres, ends included), so what passes here evaluates.
pub fn checked_altitude_m(
    model: &AtmosphereModel,
    value: f64,
    unit: AltitudeUnit,
    flag: &str,
) -> Result<f64, CliError> {
    let altitude_m = unit.to_m(value);
    let (min_m, max_m) = altitude_range_m(model);
    if (min_m..=max_m).contains(&altitude_m) {
        Ok(altitude_m)
    } else {
        let u = unit.symbol();
        Err(CliError::bad_argument(
            flag,
            format!(
                "altitude {} {u} is outside the {} model range {}…{} {u}",
                num(value),
                model.name(),
                num(unit.of_m(min_m)),
                num(unit.of_m(max_m)),
            ),
        ))
    }
}

/// The altitude in metres from `--alt-ft` / `--alt-m`, checked against `model`'s range.
pub fn altitude_m_from_args(model: &AtmosphereModel, alt: &AltitudeArg) -> Result<f64, CliError> {
    match (alt.alt_ft, alt.alt_m) {
        (Some(ft), None) => checked_altitude_m(model, ft, AltitudeUnit::Ft, "--alt-ft"),
        (None, Some(m)) => checked_altitude_m(model, m, AltitudeUnit::M, "--alt-m"),
        _ => Err(CliError::bad_argument(
            "--alt-ft/--alt-m",
            "give the altitude with exactly one of --alt-ft or --alt-m",
        )),
    }
}

/// Evaluate the model; an altitude the flags did not check (a built-in tour, a run) that
/// fails is a failed run, not bad input.
pub fn air_at(model: &AtmosphereModel, altitude_m: f64) -> Result<AirData, CliError> {
    model
        .at(altitude_m)
        .map_err(|e: AtmosError| crate::error::RunError::from(e).into())
}
