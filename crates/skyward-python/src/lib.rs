//! `skyward._skyward`: the Python extension module behind the `skyward` package.
//!
//! A thin layer over the CLI library (`skyward_cli`): every function here calls the same
//! input checks, runners and typed reports as the `skyward` command, so Python gets the CLI's
//! error messages (file:line:col and field included), its JSON keys (reports are handed over
//! as the CLI's JSON text) and its CSV column names (time histories are handed over as one
//! numpy array per column, keyed by the column's name). The Python package (`python/skyward`)
//! turns the JSON into dicts and raises the exceptions.
//!
//! Errors: bad input (the CLI's exit 2) raises `skyward.DataError` (a `ValueError`); a run
//! that started and failed (exit 1) is returned to Python with the rows computed so far, which
//! raises `skyward.RunError` with them attached. Long calls release the GIL.

mod chunks;
mod combat;
mod combat_env;
mod nesc;
mod objects;
mod perf;

use std::path::{Path, PathBuf};

use numpy::{IntoPyArray, PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use clap::Parser;
use clap::ValueEnum;
use skyward_cli::args::{AtmosphereArg, Cli, Command, SpeedArg};
use skyward_cli::commands::airspeed::airspeeds_from_args;
use skyward_cli::commands::b707::{trim_report, B707Command, FlyReport, FLY_COLUMNS};
use skyward_cli::commands::common::atmosphere::{
    air_at, checked_altitude_m, model_from_args, AltitudeUnit,
};
use skyward_cli::commands::common::nav_run::{fly_scenario, NavRunReport, HISTORY_COLUMNS};
use skyward_cli::commands::nav::{batch_size_and_seed, BatchReport};
use skyward_cli::error::CliError;
use skyward_cli::writers::Columns;
use skyward_core::units::m_s_to_kt;
use skyward_studies::seed000::closed_loop::{
    monte_carlo_runs, run_monte_carlo, summarise_monte_carlo, BatchHooks, ClosedLoopError,
    DrawnInputs, NavScenario, RunFigures,
};
use skyward_studies::seed000::fly::{fly, Scenario};
use skyward_studies::sink::RunEnd;

create_exception!(
    _skyward,
    DataError,
    PyValueError,
    "Bad input: an argument out of range, or a data file that cannot be read, parsed or validated (the CLI's exit 2)."
);
create_exception!(
    _skyward,
    RunError,
    PyRuntimeError,
    "A run that started from valid input and failed (the CLI's exit 1); `rows` holds the time history computed so far."
);

/// The Python exception of a CLI error, by the CLI's exit code (2 → DataError, 130 →
/// KeyboardInterrupt, else RunError); the message is the CLI's.
pub(crate) fn py_err(e: CliError) -> PyErr {
    match e.exit_code() {
        2 => DataError::new_err(e.to_string()),
        130 => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => RunError::new_err(e.to_string()),
    }
}

pub(crate) fn json_text<T: serde::Serialize>(report: &T) -> PyResult<String> {
    // Through a `Value`, as the CLI prints it (sorted keys).
    serde_json::to_value(report)
        .and_then(|v| serde_json::to_string(&v))
        .map_err(|e| RunError::new_err(e.to_string()))
}

/// Where a scenario comes from: a file, or TOML text (named `name` in messages; aircraft
/// paths relative to `dir`).
pub(crate) enum Source {
    File(PathBuf),
    Text {
        text: String,
        name: String,
        dir: PathBuf,
    },
}

impl Source {
    pub(crate) fn new(source: String, is_text: bool, base_dir: Option<String>) -> Self {
        if is_text {
            Source::Text {
                text: source,
                name: "<toml>".into(),
                dir: PathBuf::from(base_dir.unwrap_or_else(|| ".".into())),
            }
        } else {
            Source::File(PathBuf::from(source))
        }
    }

    /// The directory aircraft paths are relative to.
    pub(crate) fn dir(&self) -> &Path {
        match self {
            Source::File(p) => p.parent().unwrap_or(Path::new(".")),
            Source::Text { dir, .. } => dir,
        }
    }

    pub(crate) fn label(&self) -> String {
        match self {
            Source::File(p) => p.display().to_string(),
            Source::Text { name, .. } => name.clone(),
        }
    }

    /// The document: `load(path)` of a file, `parse(text, name)` of text.
    pub(crate) fn read<T, E>(
        &self,
        load: impl FnOnce(&Path) -> Result<T, E>,
        parse: impl FnOnce(&str, &str) -> Result<T, E>,
    ) -> Result<T, E> {
        match self {
            Source::File(p) => load(p),
            Source::Text { text, name, .. } => parse(text, name),
        }
    }

    fn nav(&self) -> Result<NavScenario, CliError> {
        Ok(match self {
            Source::File(p) => NavScenario::load(p)?,
            Source::Text { text, name, .. } => NavScenario::parse(text, name)?,
        })
    }

    fn fly(&self) -> Result<Scenario, CliError> {
        Ok(match self {
            Source::File(p) => Scenario::load(p)?,
            Source::Text { text, name, .. } => Scenario::parse(text, name)?,
        })
    }
}

/// One numpy array per column of `columns`, over `rows`.
pub(crate) fn columns_dict<'py, T>(
    py: Python<'py>,
    columns: Columns<T>,
    rows: &[T],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, value) in columns.iter() {
        let v: Vec<f64> = rows.iter().map(value).collect();
        d.set_item(*name, v.into_pyarray(py))?;
    }
    Ok(d)
}

fn atmosphere_model(
    model: &str,
    isa_dev_k: f64,
) -> Result<skyward_atmos::AtmosphereModel, CliError> {
    let arg = AtmosphereArg::from_str(model, true).map_err(|_| {
        CliError::bad_argument(
            "model",
            format!("{model:?}: expected \"us1976\" or \"seed000-fast\""),
        )
    })?;
    model_from_args(arg, isa_dev_k)
}

/// Five new float arrays of length `n`, filled by `f(i)` for every index `i` on all cores,
/// written straight into the numpy buffers (no intermediate copies), in a dict under `names`.
/// The first error in index order is raised; each value is computed alone, so the values do
/// not depend on the thread count. The GIL is released while filling.
fn five_columns<'py>(
    py: Python<'py>,
    n: usize,
    names: [&str; 5],
    f: impl Fn(usize) -> Result<[f64; 5], CliError> + Sync,
) -> PyResult<Bound<'py, PyDict>> {
    const CHUNK: usize = 16_384;
    // SAFETY: every element is written below before the arrays reach Python; on an error the
    // arrays are dropped unread.
    let arrays: [Bound<'py, PyArray1<f64>>; 5] =
        std::array::from_fn(|_| unsafe { PyArray1::new(py, n, false) });
    {
        // SAFETY: the arrays are new, contiguous and not shared with Python yet.
        let mut slices: Vec<&mut [f64]> = Vec::with_capacity(5);
        for a in &arrays {
            slices.push(unsafe { a.as_slice_mut() }?);
        }
        let [c0, c1, c2, c3, c4]: [&mut [f64]; 5] = slices
            .try_into()
            .map_err(|_| RunError::new_err("five columns"))?;
        let fill = || -> Result<(), CliError> {
            c0.par_chunks_mut(CHUNK)
                .zip(c1.par_chunks_mut(CHUNK))
                .zip(c2.par_chunks_mut(CHUNK))
                .zip(c3.par_chunks_mut(CHUNK))
                .zip(c4.par_chunks_mut(CHUNK))
                .enumerate()
                .map(|(k, ((((c0, c1), c2), c3), c4))| {
                    for j in 0..c0.len() {
                        let [v0, v1, v2, v3, v4] = f(k * CHUNK + j)?;
                        (c0[j], c1[j], c2[j], c3[j], c4[j]) = (v0, v1, v2, v3, v4);
                    }
                    Ok(())
                })
                .collect::<Vec<Result<(), CliError>>>()
                .into_iter()
                .collect()
        };
        py.detach(fill).map_err(py_err)?;
    }
    let d = PyDict::new(py);
    for (name, a) in names.into_iter().zip(arrays) {
        d.set_item(name, a)?;
    }
    Ok(d)
}

/// The standard atmosphere at each altitude (geometric, m): the four arrays
/// `temperature_k, pressure_pa, density_kg_m3, speed_of_sound_m_s`, plus
/// `dynamic_viscosity_pa_s`. Every altitude is checked against the model's range first.
#[pyfunction]
#[pyo3(signature = (altitude_m, model = "us1976", isa_dev_k = 0.0))]
fn atmosphere<'py>(
    py: Python<'py>,
    altitude_m: PyReadonlyArray1<'py, f64>,
    model: &str,
    isa_dev_k: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let model = atmosphere_model(model, isa_dev_k).map_err(py_err)?;
    let h = altitude_m.as_slice()?;
    let names = [
        "temperature_k",
        "pressure_pa",
        "density_kg_m3",
        "speed_of_sound_m_s",
        "dynamic_viscosity_pa_s",
    ];
    five_columns(py, h.len(), names, |i| {
        let a = air_at(
            &model,
            checked_altitude_m(&model, h[i], AltitudeUnit::M, "altitude_m")?,
        )?;
        Ok([
            a.temperature_k,
            a.pressure_pa,
            a.density_kg_m3,
            a.speed_of_sound_m_s,
            a.dynamic_viscosity_pa_s(),
        ])
    })
}

/// Every airspeed at each (altitude m, speed) pair, US 1976 with ISA+`isa_dev_k`: the arrays
/// `tas_kt, eas_kt, cas_kt, mach, qbar_pa`. `kind` is the given speed's name: `cas_kt`,
/// `eas_kt`, `tas_kt` or `mach` (the two arrays have one length; the package broadcasts).
#[pyfunction]
#[pyo3(signature = (altitude_m, kind, value, isa_dev_k = 0.0))]
fn airspeed<'py>(
    py: Python<'py>,
    altitude_m: PyReadonlyArray1<'py, f64>,
    kind: &str,
    value: PyReadonlyArray1<'py, f64>,
    isa_dev_k: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let model = atmosphere_model("us1976", isa_dev_k).map_err(py_err)?;
    let speed = |v: f64| -> Result<SpeedArg, CliError> {
        let mut s = SpeedArg {
            cas_kt: None,
            eas_kt: None,
            tas_kt: None,
            mach: None,
        };
        match kind {
            "cas_kt" => s.cas_kt = Some(v),
            "eas_kt" => s.eas_kt = Some(v),
            "tas_kt" => s.tas_kt = Some(v),
            "mach" => s.mach = Some(v),
            _ => {
                return Err(CliError::bad_argument(
                    "speed",
                    format!("{kind:?}: give one of cas_kt, eas_kt, tas_kt, mach"),
                ))
            }
        }
        Ok(s)
    };
    let h = altitude_m.as_slice()?;
    let x = value.as_slice()?;
    if h.len() != x.len() {
        return Err(DataError::new_err(format!(
            "altitude_m has {} values and {kind} {}",
            h.len(),
            x.len()
        )));
    }
    let names = ["tas_kt", "eas_kt", "cas_kt", "mach", "qbar_pa"];
    five_columns(py, h.len(), names, |i| {
        let air = air_at(
            &model,
            checked_altitude_m(&model, h[i], AltitudeUnit::M, "altitude_m")?,
        )?;
        let s = airspeeds_from_args(&speed(x[i])?, &air)?;
        Ok([
            m_s_to_kt(s.tas_m_s),
            m_s_to_kt(s.eas_m_s),
            m_s_to_kt(s.cas_m_s),
            s.mach,
            s.qbar_pa,
        ])
    })
}

/// What a flight returns to the package: the report's JSON, the history's columns, and the
/// CLI's failure message when the run failed (the package raises `RunError` with the rows).
pub(crate) type RunResult<'py> = (String, Bound<'py, PyDict>, Option<String>);

/// `skyward b707 fly`: a scenario flown by the autopilot. `(report_json, history, error)`.
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None))]
fn b707_fly(
    py: Python<'_>,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<RunResult<'_>> {
    let src = Source::new(source, is_text, base_dir);
    let (run, rows) = py
        .detach(|| -> Result<_, CliError> {
            let scenario = src.fly()?;
            let model = scenario.load_aircraft(src.dir())?;
            let mut rows = Vec::new();
            let run = fly(&model, &scenario, &mut rows)?;
            Ok((run, rows))
        })
        .map_err(py_err)?;
    let report = json_text(&FlyReport::new(&run))?;
    let samples = run.samples;
    let error = match run.outcome {
        Err(e) => Some(CliError::run_failed_keeping(e, samples, "samples").to_string()),
        _ => None,
    };
    Ok((report, columns_dict(py, FLY_COLUMNS, &rows)?, error))
}

/// `skyward nav run`: the 4-D controller flying the 707 to its waypoint.
/// `(report_json, history, error)`.
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None))]
fn nav_run(
    py: Python<'_>,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<RunResult<'_>> {
    let src = Source::new(source, is_text, base_dir);
    let (scenario, run, rows) = py
        .detach(|| -> Result<_, CliError> {
            let scenario = src.nav()?;
            let mut rows = Vec::new();
            let run = fly_scenario(&scenario, src.dir(), &mut rows)?;
            Ok((scenario, run, rows))
        })
        .map_err(py_err)?;
    let report = json_text(&NavRunReport::new(&run, scenario.waypoint.assigned_time_s))?;
    let samples = run.samples;
    let error = match run.outcome {
        Ok(RunEnd::Completed) => None,
        Ok(RunEnd::Stopped { t_s }) => {
            Some(CliError::from(ClosedLoopError::Stopped { t_s }).to_string())
        }
        Err(e) => Some(CliError::run_failed_keeping(e, samples, "history rows").to_string()),
    };
    Ok((report, columns_dict(py, HISTORY_COLUMNS, &rows)?, error))
}

/// `skyward WORDS FLAGS…` parsed by the CLI's own parser (its flag names, ranges and
/// messages; a bad flag raises `DataError` with clap's message).
pub(crate) fn parse_command(words: &[&str], flags: Vec<String>) -> PyResult<Command> {
    let argv = std::iter::once("skyward")
        .chain(words.iter().copied())
        .map(String::from)
        .chain(flags);
    Ok(Cli::try_parse_from(argv)
        .map_err(|e| DataError::new_err(e.render().to_string()))?
        .command)
}

/// `skyward b707 trim --json` with these flags (e.g. `["--alt-ft", "30000", "--mach", "0.8"]`):
/// the trim report's JSON. The flags are parsed by the CLI's own parser, so the names, ranges
/// and messages are the CLI's. `aircraft_toml`: an aircraft edited in memory, instead of
/// `--aircraft`.
#[pyfunction]
#[pyo3(signature = (flags, aircraft_toml=None))]
fn b707_trim(
    py: Python<'_>,
    flags: Vec<String>,
    aircraft_toml: Option<String>,
) -> PyResult<String> {
    let Command::B707(B707Command::Trim(mut a)) = parse_command(&["b707", "trim"], flags)? else {
        return Err(DataError::new_err(
            "b707 trim: the flags name another command",
        ));
    };
    a.model.aircraft_toml = aircraft_toml;
    let (report, _) = py.detach(|| trim_report(&a)).map_err(py_err)?;
    json_text(&report)
}

/// The runs and seed a `nav batch` of this scenario uses (the arguments', else the
/// scenario's `[random]` table's, else 100 and 0), checked as the CLI checks them.
pub(crate) fn nav_plan(
    src: &Source,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Result<(usize, u64), CliError> {
    batch_size_and_seed(&src.nav()?, &src.label(), runs, seed)
}

/// `skyward nav batch --json`: the Monte Carlo summary, on all cores.
pub(crate) fn nav_batch_report(
    src: &Source,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Result<BatchReport, CliError> {
    let scenario = src.nav()?;
    let (runs, seed) = batch_size_and_seed(&scenario, &src.label(), runs, seed)?;
    let setup = scenario.setup(src.dir())?;
    let s = run_monte_carlo(&setup, &scenario.random, runs, seed, BatchHooks::default())?;
    Ok(BatchReport::new(s, seed))
}

/// Runs `indices` of the Monte Carlo `nav_batch` would fly with `seed`, each drawn from its
/// stream of the whole batch (for [`chunks`]).
pub(crate) fn nav_chunk_runs(
    src: &Source,
    seed: u64,
    indices: std::ops::Range<usize>,
) -> Result<Vec<Option<skyward_batch::Run<DrawnInputs, RunFigures>>>, CliError> {
    let scenario = src.nav()?;
    let setup = scenario.setup(src.dir())?;
    Ok(monte_carlo_runs(
        &setup,
        &scenario.random,
        seed,
        indices,
        BatchHooks::default(),
    )?)
}

/// The `nav batch --json` summary of `runs` runs with `seed` from every run in index order.
pub(crate) fn nav_summary(
    runs: usize,
    seed: u64,
    slots: Vec<Option<skyward_batch::Run<DrawnInputs, RunFigures>>>,
) -> PyResult<String> {
    let s = summarise_monte_carlo(runs, slots).map_err(|e| py_err(CliError::from(e)))?;
    json_text(&BatchReport::new(s, seed))
}

/// The extension module.
#[pymodule]
fn _skyward(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("DataError", m.py().get_type::<DataError>())?;
    m.add("RunError", m.py().get_type::<RunError>())?;
    m.add_function(wrap_pyfunction!(atmosphere, m)?)?;
    m.add_function(wrap_pyfunction!(airspeed, m)?)?;
    m.add_function(wrap_pyfunction!(b707_fly, m)?)?;
    m.add_function(wrap_pyfunction!(b707_trim, m)?)?;
    m.add_function(wrap_pyfunction!(nav_run, m)?)?;
    chunks::register(m)?;
    combat::register(m)?;
    nesc::register(m)?;
    objects::register(m)?;
    perf::register(m)?;
    m.add_class::<combat_env::CombatStepper>()?;
    Ok(())
}
