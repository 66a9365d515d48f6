//! The one aircraft resolver of every `skyward perf …` command: `--aircraft NAME|FILE` → any
//! aircraft whose model form implements [`skyward_aircraft::PointPerformance`]
//! (`f15-stol`, `f15-stol-simple`, or a `fighter_tvc`/`fighter_tvc_simple` TOML file), and
//! the range checks of a point against the aircraft's data and limits.
//!
//! Bad input is exit 2 naming the flag and the range: an unknown aircraft (listing the bundled
//! point-performance aircraft), a model form without point performance, a power setting the
//! data lacks, a Mach number or altitude outside the data tables.

use std::path::Path;

use skyward_aircraft::{
    bundled_point_performance_names, load_point_performance, PerfAircraft, PowerSetting,
};
use skyward_core::units::M_PER_FT;

use crate::error::CliError;
use crate::ranges::{self, FlagRange};

/// Load `--aircraft`: a bundled point-performance aircraft by name, or a TOML file path.
///
/// # Errors
/// Exit 2: `--aircraft` naming the bundled choices when it is neither a file nor a bundled
/// name; the file's own `file:line:col: field` error when it does not parse or validate, or
/// its model form has no point performance.
pub fn resolve_aircraft(name_or_path: &str) -> Result<PerfAircraft, CliError> {
    let bundled = bundled_point_performance_names();
    if !Path::new(name_or_path).exists() && !bundled.contains(&name_or_path) {
        let is_other_bundled = skyward_aircraft::catalog::BUNDLED
            .iter()
            .any(|(n, _, _)| *n == name_or_path);
        let what = if is_other_bundled {
            "has no point-performance model"
        } else {
            "is neither a bundled aircraft nor a file"
        };
        return Err(CliError::bad_argument(
            "--aircraft",
            format!(
                "\"{name_or_path}\" {what}; expected one of {} or a fighter_tvc TOML file",
                bundled.join(", ")
            ),
        ));
    }
    Ok(load_point_performance(name_or_path)?)
}

/// Check that the aircraft has data for `power` (exit 2 naming `--power`).
///
/// # Errors
/// [`CliError::BadArgument`] for `--power`.
pub fn check_power(aircraft: &PerfAircraft, power: PowerSetting) -> Result<(), CliError> {
    if aircraft.has_power(power) {
        return Ok(());
    }
    let have: Vec<&str> = [PowerSetting::Military, PowerSetting::MaxAfterburner]
        .into_iter()
        .filter(|p| aircraft.has_power(*p))
        .map(PowerSetting::as_str)
        .collect();
    Err(CliError::bad_argument(
        "--power",
        format!(
            "{} has no {} data; it has {}",
            aircraft.name(),
            power.as_str(),
            have.join(", ")
        ),
    ))
}

/// The accepted `--mach` and `--alt-ft` ranges for `aircraft` at `power`: the aircraft's data
/// span when it is tabular (inside the Mach limit), else 0 < M ≤ M_max and
/// [`ranges::PERF_ALT_FT`].
pub fn point_ranges(aircraft: &PerfAircraft, power: PowerSetting) -> (FlagRange, FlagRange) {
    let mach_max = aircraft.limits().mach_max;
    match aircraft.data_range(power) {
        Some(d) => {
            let mach = FlagRange {
                min_open: d.mach_min <= 0.0,
                ..FlagRange::closed("--mach", d.mach_min, d.mach_max.min(mach_max), "")
            };
            let alt = FlagRange::closed(
                "--alt-ft",
                (d.pressure_altitude_min_m / M_PER_FT).round(),
                (d.pressure_altitude_max_m / M_PER_FT).round(),
                "ft",
            );
            (mach, alt)
        }
        None => (
            FlagRange {
                min_open: true,
                ..FlagRange::closed("--mach", 0.0, mach_max, "")
            },
            ranges::PERF_ALT_FT,
        ),
    }
}

/// Check `--mach` and `--alt-ft` against [`point_ranges`], saying when the range is the
/// aircraft's data.
///
/// # Errors
/// [`CliError::BadArgument`] naming the flag and the range.
pub fn check_point(
    aircraft: &PerfAircraft,
    power: PowerSetting,
    mach: f64,
    alt_ft: f64,
) -> Result<(f64, f64), CliError> {
    let (mach_range, alt_range) = point_ranges(aircraft, power);
    let tabular = aircraft.data_range(power).is_some();
    let explain = |e: CliError| -> CliError {
        match e {
            CliError::BadArgument { argument, reason } if tabular => CliError::BadArgument {
                argument,
                reason: format!(
                    "{reason}: the span of the {} data tables of {}",
                    power.as_str(),
                    aircraft.name()
                ),
            },
            other => other,
        }
    };
    let mach = mach_range.check(mach).map_err(explain)?;
    let alt_ft = alt_range.check(alt_ft).map_err(explain)?;
    Ok((mach, alt_ft))
}
