//! `skyward.perf`: point performance of thrust-vectoring fighters (issue 10), as
//! `skyward perf point --json` and `skyward perf envelope --csv/--envelope-csv/--doghouse-csv`.
//!
//! The flags are parsed by the CLI's own parser (its names, ranges and messages). The aircraft
//! is `--aircraft NAME|FILE`, or TOML text (an edited `skyward.Aircraft`) given apart, named
//! `<toml>` in messages.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use skyward_aircraft::{parse_point_performance, PerfAircraft};
use skyward_cli::args::Command;
use skyward_cli::commands::perf::aircraft::resolve_aircraft;
use skyward_cli::commands::perf::envelope::{
    checked_request, compute, doghouse_rows, envelope_rows, grid_rows, DOGHOUSE_COLUMNS,
    ENVELOPE_COLUMNS, GRID_COLUMNS,
};
use skyward_cli::commands::perf::{point_report, PerfCommand};
use skyward_cli::error::CliError;
use skyward_cli::writers::Progress;

use crate::{columns_dict, json_text, parse_command, py_err, DataError};

/// The aircraft of a `perf` call: TOML text when given, else `--aircraft`'s name or file.
fn aircraft(name_or_path: &str, text: Option<&str>) -> Result<PerfAircraft, CliError> {
    match text {
        Some(t) => Ok(parse_point_performance(t, "<toml>")?),
        None => resolve_aircraft(name_or_path),
    }
}

/// `skyward perf point --json` with these flags (`["--mach", "0.9", "--alt-ft", "30000",
/// "--power", "mil"]`): the report's JSON (the CLI's keys).
#[pyfunction]
#[pyo3(signature = (flags, aircraft_text = None))]
fn perf_point(
    py: Python<'_>,
    flags: Vec<String>,
    aircraft_text: Option<String>,
) -> PyResult<String> {
    let Command::Perf(PerfCommand::Point(a)) = parse_command(&["perf", "point"], flags)? else {
        return Err(DataError::new_err(
            "perf point: the flags name another command",
        ));
    };
    let report = py
        .detach(|| point_report(&a, &aircraft(&a.aircraft, aircraft_text.as_deref())?))
        .map_err(py_err)?;
    json_text(&report)
}

/// `skyward perf envelope` with these flags: a dict of three tables, each a dict of arrays
/// keyed by its CSV's column names, rows in the CSV's order: `grid` (`--csv`), `envelope`
/// (`--envelope-csv`) and `doghouse` (`--doghouse-csv`). On all cores.
#[pyfunction]
#[pyo3(signature = (flags, aircraft_text = None))]
fn perf_envelope<'py>(
    py: Python<'py>,
    flags: Vec<String>,
    aircraft_text: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let Command::Perf(PerfCommand::Envelope(a)) = parse_command(&["perf", "envelope"], flags)?
    else {
        return Err(DataError::new_err(
            "perf envelope: the flags name another command",
        ));
    };
    let results = py
        .detach(|| -> Result<_, CliError> {
            let plane = aircraft(&a.aircraft, aircraft_text.as_deref())?;
            let request = checked_request(&a, &plane)?;
            compute(&*plane, &request, &Progress::new(0, true))
        })
        .map_err(py_err)?;
    let d = PyDict::new(py);
    d.set_item(
        "grid",
        columns_dict(py, GRID_COLUMNS, &grid_rows(&results.grid))?,
    )?;
    d.set_item(
        "envelope",
        columns_dict(py, ENVELOPE_COLUMNS, &envelope_rows(&results.envelopes))?,
    )?;
    d.set_item(
        "doghouse",
        columns_dict(py, DOGHOUSE_COLUMNS, &doghouse_rows(&results.doghouses))?,
    )?;
    Ok(d)
}

/// Add this module's functions to the extension.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(perf_point, m)?)?;
    m.add_function(wrap_pyfunction!(perf_envelope, m)?)?;
    Ok(())
}
