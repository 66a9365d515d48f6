//! `skyward.nesc`: the NASA NESC atmospheric check-cases on the rotating-earth 6-DOF, as
//! `skyward nesc run N|FILE --json --csv`.

use std::path::Path;
use std::time::Instant;

use pyo3::prelude::*;
use skyward_cli::commands::common::nesc::NESC_COLUMNS;
use skyward_cli::commands::nesc::{scenario_path, RunReport};
use skyward_cli::error::{CliError, RunError as CliRunError};
use skyward_studies::nesc::{run, NescScenario};

use crate::{columns_dict, py_err, RunResult, Source};

/// `skyward nesc run CASE --json --csv`: a bundled case number (`"1"`…`"10"`), a scenario
/// file, or TOML text. `(report_json, history, error)`: the report has the CLI's keys
/// (`final_state` in NASA's column names), the history one array per CSV column; on a failed
/// run the report is `"null"` and `error` the CLI's message.
#[pyfunction]
#[pyo3(signature = (source, is_text = false, base_dir = None))]
fn nesc_run(
    py: Python<'_>,
    source: String,
    is_text: bool,
    base_dir: Option<String>,
) -> PyResult<RunResult<'_>> {
    let src = if is_text {
        Source::new(source, true, base_dir)
    } else {
        let path = scenario_path(&source).map_err(py_err)?;
        Source::new(path.display().to_string(), false, None)
    };
    let (report, rows, error) = py
        .detach(|| -> Result<_, CliError> {
            let scenario = src.read(
                |p: &Path| NescScenario::load(p),
                |t: &str, n: &str| NescScenario::parse(t, n),
            )?;
            let setup = scenario.setup(src.dir())?;
            let mut rows = Vec::new();
            let started = Instant::now();
            let outcome = run(&setup, &mut rows);
            let run_time_s = started.elapsed().as_secs_f64();
            Ok(match outcome {
                Ok(end) => {
                    let report = RunReport::new(src.label(), &scenario, end, &rows, run_time_s);
                    (serde_json::to_value(report)?.to_string(), rows, None)
                }
                Err(e) => {
                    let samples = rows.len();
                    let error = CliError::run_failed_keeping(
                        CliRunError::Nesc(Box::new(e)),
                        samples,
                        "samples",
                    );
                    ("null".to_string(), rows, Some(error.to_string()))
                }
            })
        })
        .map_err(py_err)?;
    Ok((report, columns_dict(py, NESC_COLUMNS, &rows)?, error))
}

/// Add this module's functions to the extension.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(nesc_run, m)?)?;
    Ok(())
}
