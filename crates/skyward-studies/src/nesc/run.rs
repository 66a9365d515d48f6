//! Running a check-case scenario: one [`EarthOutputs`] sample at t = 0 and after every output
//! interval, handed to a [`Sink`] as it is computed (an interrupted or failed run keeps what
//! was sunk).

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use skyward_sim::{EarthOutputs, EarthSixDof, Simulation};

use crate::nesc::vehicle::DamlVehicle;

use crate::nesc::error::NescError;
use crate::nesc::scenario::NescSetup;
use crate::sink::{RunEnd, Sink};

/// Runs `setup` from t = 0 to its duration, sampling every output interval into `sink`.
///
/// # Errors
/// [`NescError::Sim`] if a step fails (the samples before it were sunk).
pub fn run(setup: &NescSetup, sink: &mut impl Sink<EarthOutputs>) -> Result<RunEnd, NescError> {
    let r = &setup.scenario.run;
    let steps = (r.duration_s / r.dt_s).round() as u64;
    let per_sample = ((r.output_interval_s / r.dt_s).round() as u64).max(1);
    let mut sim = Simulation::from_setup(setup.setup.clone(), setup.initial_state, ());
    let sample = |sim: &Simulation<EarthSixDof<DamlVehicle>>| {
        sim.dynamics().outputs(sim.t_s, &sim.state, &())
    };
    if sink.sample(&sample(&sim)?) == ControlFlow::Break(()) {
        return Ok(RunEnd::Stopped { t_s: 0.0 });
    }
    for k in 1..=steps {
        sim.step(&(), 0.0)?;
        // Time as k·Δt, not a running sum of Δt (no drift of the sample times and of the
        // earth's rotation angle).
        sim.t_s = k as f64 * r.dt_s;
        if (k % per_sample == 0 || k == steps)
            && (sink.sample(&sample(&sim)?) == ControlFlow::Break(()) || sink.stop_requested())
        {
            return Ok(RunEnd::Stopped { t_s: sim.t_s });
        }
    }
    Ok(RunEnd::Completed)
}

/// The repository's `examples/nesc/` folder (bundled check-case scenarios).
pub fn bundled_cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/nesc")
}

/// The bundled scenario file of case `case` (1–10): `examples/nesc/case-NN.toml`.
///
/// # Errors
/// [`NescError::UnknownCase`] outside 1–10.
pub fn bundled_case(case: u32) -> Result<PathBuf, NescError> {
    if !(1..=10).contains(&case) {
        return Err(NescError::UnknownCase { case });
    }
    let path = bundled_cases_dir().join(format!("case-{case:02}.toml"));
    Ok(path.canonicalize().unwrap_or(path))
}
