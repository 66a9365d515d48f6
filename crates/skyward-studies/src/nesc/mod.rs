//! The NASA NESC atmospheric 6-DOF check-cases 1–10 (NASA/TM-2015-218675; spec
//! nesc-checkcases): scenario files, their DAVE-ML vehicles, runs on the rotating-earth 6-DOF
//! ([`skyward_sim::EarthSixDof`]) and the comparison with the published tools' trajectories.
//!
//! | module | concept | spec |
//! |---|---|---|
//! | [`scenario`] | the scenario file (`examples/nesc/case-NN.toml`) → simulation setup | §5.1, §6 |
//! | [`vehicle`] | a vehicle from DAVE-ML aero and inertia files | §4 |
//! | [`run`] | a run sampled into a sink; the bundled cases | §1.3 |
//! | [`reference`] | the tools' `.csv.gz` trajectories by column name, on the 0.1-s grid | §2.1 |
//! | [`check`] | the pass rule (core envelope ± max(S_core, floor)); NASA difference series | §7.4 |
//! | [`error`] | `NescError` | — |

pub mod check;
pub mod error;
pub mod reference;
pub mod run;
pub mod scenario;
pub mod vehicle;

pub use check::{check_case, differences, CaseCheck, Differences, VariableCheck, COMPARED};
pub use error::NescError;
pub use run::{bundled_case, run};
pub use scenario::{NescScenario, NescSetup};
pub use vehicle::DamlVehicle;

use std::path::Path;

use skyward_sim::EarthOutputs;

/// Loads scenario `path`, runs it and returns the samples on the 0.1-s comparison grid
/// (index k for t = k·0.1 s; samples off the grid are left out).
///
/// # Errors
/// As [`NescScenario::load`], [`NescScenario::setup`] and [`run()`].
pub fn run_on_grid(path: &Path) -> Result<Vec<(usize, EarthOutputs)>, NescError> {
    let scenario = NescScenario::load(path)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let setup = scenario.setup(dir)?;
    let mut samples: Vec<EarthOutputs> = Vec::new();
    run(&setup, &mut samples)?;
    Ok(samples
        .into_iter()
        .filter_map(|o| {
            let k = (o.t_s / reference::GRID_S).round();
            ((o.t_s - k * reference::GRID_S).abs() < 1e-6).then_some((k as usize, o))
        })
        .collect())
}
