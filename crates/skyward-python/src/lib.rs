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

mod combat_env;

use std::path::{Path, PathBuf};

use numpy::{IntoPyArray, PyReadonlyArray1};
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
fn py_err(e: CliError) -> PyErr {
    match e.exit_code() {
        2 => DataError::new_err(e.to_string()),
        130 => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => RunError::new_err(e.to_string()),
    }
}

fn json_text<T: serde::Serialize>(report: &T) -> PyResult<String> {
    // Through a `Value`, as the CLI prints it (sorted keys).
    serde_json::to_value(report)
        .and_then(|v| serde_json::to_string(&v))
        .map_err(|e| RunError::new_err(e.to_string()))
}

/// Where a scenario comes from: a file, or TOML text (named `name` in messages; aircraft
/// paths relative to `dir`).
enum Source {
    File(PathBuf),
    Text {
        text: String,
        name: String,
        dir: PathBuf,
    },
}

impl Source {
    fn new(source: String, is_text: bool, base_dir: Option<String>) -> Self {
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
    fn dir(&self) -> &Path {
        match self {
            Source::File(p) => p.parent().unwrap_or(Path::new(".")),
            Source::Text { dir, .. } => dir,
        }
    }

    fn label(&self) -> String {
        match self {
            Source::File(p) => p.display().to_string(),
            Source::Text { name, .. } => name.clone(),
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
fn columns_dict<'py, T>(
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

/// `f` at every input on all cores, as five columns in input order; the first error in input
/// order is returned (each value is computed alone, so the values do not depend on the
/// thread count).
fn in_parallel<X: Sync>(
    inputs: &[X],
    f: impl Fn(&X) -> Result<[f64; 5], CliError> + Sync,
) -> Result<[Vec<f64>; 5], CliError> {
    const CHUNK: usize = 8192;
    let parts: Vec<Result<[Vec<f64>; 5], CliError>> = inputs
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut out: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(chunk.len()));
            for x in chunk {
                for (column, value) in out.iter_mut().zip(f(x)?) {
                    column.push(value);
                }
            }
            Ok(out)
        })
        .collect();
    let mut all: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(inputs.len()));
    for part in parts {
        for (column, values) in all.iter_mut().zip(part?) {
            column.extend(values);
        }
    }
    Ok(all)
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
    let h: Vec<f64> = altitude_m.as_array().iter().copied().collect();
    let columns = py
        .detach(|| {
            in_parallel(&h, |&v| {
                let a = air_at(
                    &model,
                    checked_altitude_m(&model, v, AltitudeUnit::M, "altitude_m")?,
                )?;
                Ok([
                    a.temperature_k,
                    a.pressure_pa,
                    a.density_kg_m3,
                    a.speed_of_sound_m_s,
                    a.dynamic_viscosity_pa_s(),
                ])
            })
        })
        .map_err(py_err)?;
    let d = PyDict::new(py);
    let names = [
        "temperature_k",
        "pressure_pa",
        "density_kg_m3",
        "speed_of_sound_m_s",
        "dynamic_viscosity_pa_s",
    ];
    for (name, v) in names.into_iter().zip(columns) {
        d.set_item(name, v.into_pyarray(py))?;
    }
    Ok(d)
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
    let h: Vec<f64> = altitude_m.as_array().iter().copied().collect();
    let x: Vec<f64> = value.as_array().iter().copied().collect();
    if h.len() != x.len() {
        return Err(DataError::new_err(format!(
            "altitude_m has {} values and {kind} {}",
            h.len(),
            x.len()
        )));
    }
    let pairs: Vec<(f64, f64)> = h.into_iter().zip(x).collect();
    let columns = py
        .detach(|| {
            in_parallel(&pairs, |&(hm, v)| {
                let air = air_at(
                    &model,
                    checked_altitude_m(&model, hm, AltitudeUnit::M, "altitude_m")?,
                )?;
                let s = airspeeds_from_args(&speed(v)?, &air)?;
                Ok([
                    m_s_to_kt(s.tas_m_s),
                    m_s_to_kt(s.eas_m_s),
                    m_s_to_kt(s.cas_m_s),
                    s.mach,
                    s.qbar_pa,
                ])
            })
        })
        .map_err(py_err)?;
    let d = PyDict::new(py);
    for (name, v) in ["tas_kt", "eas_kt", "cas_kt", "mach", "qbar_pa"]
        .into_iter()
        .zip(columns)
    {
        d.set_item(name, v.into_pyarray(py))?;
    }
    Ok(d)
}

/// What a flight returns to the package: the report's JSON, the history's columns, and the
/// CLI's failure message when the run failed (the package raises `RunError` with the rows).
type RunResult<'py> = (String, Bound<'py, PyDict>, Option<String>);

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

/// `skyward b707 trim --json` with these flags (e.g. `["--alt-ft", "30000", "--mach", "0.8"]`):
/// the trim report's JSON. The flags are parsed by the CLI's own parser, so the names, ranges
/// and messages are the CLI's.
#[pyfunction]
fn b707_trim(py: Python<'_>, flags: Vec<String>) -> PyResult<String> {
    let argv = ["skyward", "b707", "trim"]
        .into_iter()
        .map(String::from)
        .chain(flags);
    let cli = Cli::try_parse_from(argv).map_err(|e| DataError::new_err(e.render().to_string()))?;
    let Command::B707(B707Command::Trim(a)) = cli.command else {
        return Err(DataError::new_err(
            "b707 trim: the flags name another command",
        ));
    };
    let (report, _) = py.detach(|| trim_report(&a)).map_err(py_err)?;
    json_text(&report)
}

/// The runs and seed a `nav batch` of this scenario uses (the arguments', else the
/// scenario's `[random]` table's, else 100 and 0), checked as the CLI checks them.
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None, runs = None, seed = None))]
fn nav_batch_plan(
    source: String,
    is_text: bool,
    base_dir: Option<String>,
    runs: Option<usize>,
    seed: Option<u64>,
) -> PyResult<(usize, u64)> {
    let src = Source::new(source, is_text, base_dir);
    let scenario = src.nav().map_err(py_err)?;
    batch_size_and_seed(&scenario, &src.label(), runs, seed).map_err(py_err)
}

/// `skyward nav batch --json`: the Monte Carlo summary's JSON, on all cores.
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None, runs = None, seed = None))]
fn nav_batch(
    py: Python<'_>,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
    runs: Option<usize>,
    seed: Option<u64>,
) -> PyResult<String> {
    let src = Source::new(source, is_text, base_dir);
    let report = py
        .detach(|| -> Result<_, CliError> {
            let scenario = src.nav()?;
            let (runs, seed) = batch_size_and_seed(&scenario, &src.label(), runs, seed)?;
            let setup = scenario.setup(src.dir())?;
            let s = run_monte_carlo(&setup, &scenario.random, runs, seed, BatchHooks::default())?;
            Ok(BatchReport::new(s, seed))
        })
        .map_err(py_err)?;
    json_text(&report)
}

/// One run of a chunk as it travels between processes: the arrival error's and the largest
/// speed-bug step's bits (exact), or the failure message.
#[derive(serde::Serialize, serde::Deserialize)]
struct ChunkRun {
    index: usize,
    error_s_bits: Option<u64>,
    max_command_step_m_s_bits: Option<u64>,
    failure: Option<String>,
}

/// Runs `start..stop` of the Monte Carlo `nav_batch` would fly with `runs` and `seed`, as an
/// opaque text for [`nav_batch_merge`]: each run draws from its stream of the whole batch,
/// so merging every chunk of `0..runs` gives exactly the local batch's summary, whatever the
/// chunking and wherever the chunks ran (Ray tasks, Dask, a job array).
#[pyfunction]
#[pyo3(signature = (source, start, stop, seed, is_text = false, base_dir = None))]
fn nav_batch_chunk(
    py: Python<'_>,
    source: String,
    start: usize,
    stop: usize,
    seed: u64,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<String> {
    let src = Source::new(source, is_text, base_dir);
    let runs = py
        .detach(|| -> Result<_, CliError> {
            let scenario = src.nav()?;
            let setup = scenario.setup(src.dir())?;
            Ok(monte_carlo_runs(
                &setup,
                &scenario.random,
                seed,
                start..stop.max(start),
                BatchHooks::default(),
            )?)
        })
        .map_err(py_err)?;
    let chunk: Vec<ChunkRun> = runs
        .into_iter()
        .flatten()
        .map(|r| ChunkRun {
            index: r.index,
            error_s_bits: r.outcome.as_ref().ok().map(|f| f.arrival_error_s.to_bits()),
            max_command_step_m_s_bits: r
                .outcome
                .as_ref()
                .ok()
                .map(|f| f.max_command_step_m_s.to_bits()),
            failure: r.outcome.err(),
        })
        .collect();
    serde_json::to_string(&chunk).map_err(|e| RunError::new_err(e.to_string()))
}

/// The `nav batch --json` summary of `runs` runs with `seed` from the chunks of
/// [`nav_batch_chunk`] covering `0..runs` (any order of chunks; runs are put in index order).
#[pyfunction]
fn nav_batch_merge(runs: usize, seed: u64, chunks: Vec<String>) -> PyResult<String> {
    let mut slots: Vec<Option<skyward_batch::Run<DrawnInputs, RunFigures>>> = vec![None; runs];
    for text in &chunks {
        let chunk: Vec<ChunkRun> = serde_json::from_str(text)
            .map_err(|e| DataError::new_err(format!("not a nav_batch_chunk result: {e}")))?;
        for r in chunk {
            let slot = slots.get_mut(r.index).ok_or_else(|| {
                DataError::new_err(format!("chunk run {} is outside 0..{runs}", r.index))
            })?;
            *slot = Some(skyward_batch::Run {
                index: r.index,
                inputs: None,
                outcome: match (r.error_s_bits, r.max_command_step_m_s_bits, r.failure) {
                    (Some(error), Some(step), _) => Ok(RunFigures {
                        arrival_error_s: f64::from_bits(error),
                        max_command_step_m_s: f64::from_bits(step),
                    }),
                    (_, _, Some(f)) => Err(f),
                    _ => Err("run returned nothing".into()),
                },
            });
        }
    }
    if let Some(missing) = slots.iter().position(Option::is_none) {
        return Err(DataError::new_err(format!(
            "the chunks do not cover every run: run {missing} of 0..{runs} is missing"
        )));
    }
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
    m.add_function(wrap_pyfunction!(nav_batch_plan, m)?)?;
    m.add_function(wrap_pyfunction!(nav_batch, m)?)?;
    m.add_function(wrap_pyfunction!(nav_batch_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(nav_batch_merge, m)?)?;
    m.add_class::<combat_env::CombatStepper>()?;
    Ok(())
}
