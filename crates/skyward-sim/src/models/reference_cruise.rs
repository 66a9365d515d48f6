//! The reference cruise: the bundled 707-320B trimmed wings level at FL350 (35,000 ft),
//! Mach 0.78, level flight — the one starting point the crate doctest, the step and trim
//! tests, the step benches and the CLI demo share ([`cruise_request`], [`trimmed_cruise`]).

use skyward_core::units::ft_to_m;

use crate::environment::Environment;
use crate::error::SimError;
use crate::models::jet_transport::JetTransportSim;
use crate::six_dof::SixDof;
use crate::step::{SimSettings, Simulation};
use crate::trim::{trim, TrimRequest, TrimResult, TrimSpeed};

/// The reference cruise as a trim request: wings level at FL350, Mach 0.78, γ = 0, heading
/// north, thrust solved.
pub fn cruise_request() -> TrimRequest {
    TrimRequest::wings_level(ft_to_m(35_000.0), TrimSpeed::Mach(0.78), 0.0)
}

/// The bundled 707-320B (225,000 lb) trimmed at [`cruise_request`] in `env` with `settings`,
/// and a simulation started at the trim point with the trim controls.
///
/// # Errors
/// A trim failure or invalid settings (the bundled data and the seed-000 environment trim).
pub fn trimmed_cruise(
    env: Environment,
    settings: SimSettings,
) -> Result<(Simulation<SixDof<JetTransportSim>>, TrimResult), SimError> {
    let ac = JetTransportSim::b707_320b()?;
    let t = trim(&ac, &env, &settings, &cruise_request())?;
    let sim = Simulation::new(ac, env, settings, t.state, t.controls)?;
    Ok((sim, t))
}
