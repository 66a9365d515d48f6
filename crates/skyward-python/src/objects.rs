//! What `skyward.Aircraft` and `skyward.Scenario` need from the engine: an aircraft file's
//! text by bundled name or path, and the validation of a document of each kind with the CLI's
//! loaders and messages (file:line:col and field; every physical problem at once).

use std::path::Path;

use pyo3::prelude::*;
use skyward_aircraft::catalog::aircraft_source;
use skyward_aircraft::parse_aircraft;
use skyward_cli::error::CliError;
use skyward_studies::nesc::NescScenario;
use skyward_studies::seed000::closed_loop::NavScenario;
use skyward_studies::seed000::fly::Scenario;
use skyward_studies::seed002::file::EngagementFile;
use skyward_studies::seed002::EngagementSetup;

use crate::py_err;

/// `(file, text)` of an aircraft: a bundled name (`b707-320b`, `f15-stol-simple`, …) or a
/// TOML file path.
#[pyfunction]
fn aircraft_text(name_or_path: &str) -> PyResult<(String, String)> {
    aircraft_source(name_or_path).map_err(|e| py_err(e.into()))
}

/// Check `text` (named `name` in messages) as a document of `kind` — `aircraft`, `nav`
/// (`nav run` scenario), `fly` (`b707 fly` scenario), `engagement` (`combat run`) or `nesc`
/// — as the command that runs it does, its aircraft loaded relative to `base_dir`.
#[pyfunction]
#[pyo3(signature = (kind, text, name = "<toml>", base_dir = "."))]
fn validate(py: Python<'_>, kind: &str, text: &str, name: &str, base_dir: &str) -> PyResult<()> {
    let dir = Path::new(base_dir);
    let check = || -> Result<(), CliError> {
        match kind {
            "aircraft" => drop(parse_aircraft(text, name)?),
            "nav" => drop(NavScenario::parse(text, name)?.setup(dir)?),
            "fly" => drop(Scenario::parse(text, name)?.load_aircraft(dir)?),
            "engagement" => drop(EngagementSetup::new(
                &EngagementFile::parse(text, name)?,
                dir,
            )?),
            "nesc" => drop(NescScenario::parse(text, name)?.setup(dir)?),
            other => {
                return Err(CliError::bad_argument(
                    "kind",
                    format!("{other:?}: expected aircraft, nav, fly, engagement or nesc"),
                ))
            }
        }
        Ok(())
    };
    py.detach(check).map_err(py_err)
}

/// Add this module's functions to the extension.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(aircraft_text, m)?)?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    Ok(())
}
