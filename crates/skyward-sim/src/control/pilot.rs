//! The [`Pilot`] trait: one control update per simulation step from what the cockpit shows
//! and the bugs set from outside. Implemented by [`Autopilot`](super::autopilot::Autopilot)
//! and [`PilotModel`](super::pilot_model::PilotModel), so a closed loop holds a
//! `Box<dyn Pilot>` (or a generic `P: Pilot`) instead of matching on which one flies.

use crate::control::autopilot::AutopilotTargets;
use crate::measurements::Measurements;
use crate::models::jet_transport::Controls;

/// Something that flies the transport: measurements and targets in, commanded controls out.
pub trait Pilot {
    /// One control update, held over the next step of `dt_s` (s). `applied` are the controls
    /// the aircraft applied over the last step (after processing: e.g. the flap position it
    /// has reached); `spoiler_max_rad` is the largest spoiler deflection the aircraft allows
    /// now (rad, its blow-down at the true CAS:
    /// [`TransportModel::spoiler_limit_rad`](crate::TransportModel::spoiler_limit_rad)), which
    /// the spoiler command does not exceed. The result is a *command*: the model's control
    /// processing still applies its limits and rates.
    fn update(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
        dt_s: f64,
        applied: &Controls,
        spoiler_max_rad: f64,
    ) -> Controls;
}
