//! A simulation flown by the bug-following autopilot from a trim point: the preamble every
//! scenario runner and validation study shares (skyward-studies).

use crate::control::autopilot::{Autopilot, AutopilotGains, AutopilotTargets};
use crate::control::pilot::Pilot;
use crate::environment::Environment;
use crate::error::SimError;
use crate::measurements::Measurements;
use crate::models::jet_transport::TransportModel;
use crate::six_dof::SixDof;
use crate::step::{SimSettings, Simulation};
use crate::trim::{trim, TrimRequest, TrimResult};

/// A simulation with an engaged autopilot, started from a trim point.
#[derive(Debug, Clone)]
pub struct AutoFlight<M: TransportModel> {
    /// The simulation.
    pub sim: Simulation<SixDof<M>>,
    /// The autopilot.
    pub autopilot: Autopilot,
}

impl<M: TransportModel> AutoFlight<M> {
    /// Starts at `trim.state` with the autopilot engaged on `trim.controls`.
    ///
    /// # Errors
    /// Invalid settings.
    pub fn from_trim(
        model: M,
        env: Environment,
        settings: SimSettings,
        gains: AutopilotGains,
        trim: &TrimResult,
    ) -> Result<Self, SimError> {
        let sim = Simulation::new(model, env, settings, trim.state, trim.controls)?;
        let m = sim.measurements()?;
        Ok(Self {
            sim,
            autopilot: Autopilot::engage(gains, &m, &trim.controls),
        })
    }

    /// Trims `model` for `req` ([`trim`]) and engages the autopilot there
    /// ([`AutoFlight::from_trim`]): the preamble of a study that needs nothing of the trim
    /// point but the flight it starts.
    ///
    /// # Errors
    /// Trim failures and invalid settings.
    pub fn from_request(
        model: M,
        env: Environment,
        settings: SimSettings,
        gains: AutopilotGains,
        req: &TrimRequest,
    ) -> Result<Self, SimError> {
        let t = trim(&model, &env, &settings, req)?;
        Self::from_trim(model, env, settings, gains, &t)
    }

    /// One autopilot update and one simulation step. Returns the measurements *before* it.
    ///
    /// # Errors
    /// Any [`SimError`] of the step (state left unchanged).
    #[inline]
    pub fn step(&mut self, targets: &AutopilotTargets) -> Result<Measurements, SimError> {
        let m = self.sim.measurements()?;
        self.step_measured(&m, targets)?;
        Ok(m)
    }

    /// [`AutoFlight::step`] on measurements `m` the caller has taken of the current state
    /// (with [`Simulation::measurements`] or the lean [`Simulation::control_measurements`]:
    /// the autopilot reads neither `beta_rad`, `ground_speed_m_s` nor `flight_path_rad`, so
    /// both give the same step), so a caller that also records them takes them once.
    ///
    /// # Errors
    /// Any [`SimError`] of the step (state left unchanged).
    #[inline]
    pub fn step_measured(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
    ) -> Result<(), SimError> {
        let u = self.autopilot.update(
            m,
            targets,
            self.sim.settings().dt_s,
            &self.sim.applied_controls,
            self.sim.model().spoiler_limit_rad(m.cas_m_s),
        );
        self.sim.step(&u, m.cas_m_s)
    }
}
