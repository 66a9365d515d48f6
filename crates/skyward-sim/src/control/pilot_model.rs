//! Optional pilot imperfections around the autopilot (spec §9: reaction delay ≈ 1 s, speed
//! dead band ≈ ±2 kt, bug/display update at 3 Hz). Deterministic, no allocation per step.

use crate::control::autopilot::{Autopilot, AutopilotTargets, SpeedTarget, VerticalTarget};
use crate::control::pilot::Pilot;
use crate::measurements::Measurements;
use crate::models::jet_transport::Controls;

/// Longest reaction delay supported, in steps (fixed ring buffer).
pub const MAX_DELAY_STEPS: usize = 256;

const PLACEHOLDER_TARGETS: AutopilotTargets = AutopilotTargets {
    speed: SpeedTarget::Throttle(0.0),
    vertical: VerticalTarget::VerticalSpeed(0.0),
    heading_rad: 0.0,
};

/// Pilot imperfection settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct PilotImperfections {
    /// Delay between seeing and acting, s (rounded to whole steps, ≤ 256 steps).
    pub reaction_delay_s: f64,
    /// Speed errors smaller than this are ignored, m/s (±2 kt ≈ 1.03 m/s).
    pub speed_dead_band_m_s: f64,
    /// Display (and bug) update interval, s (3 Hz → 1/3 s).
    pub display_interval_s: f64,
}

impl Default for PilotImperfections {
    fn default() -> Self {
        Self {
            reaction_delay_s: 1.0,
            speed_dead_band_m_s: skyward_core::units::kt_to_m_s(2.0),
            display_interval_s: 1.0 / 3.0,
        }
    }
}

/// An autopilot flown "like a pilot" (design choice, spec §9 leaves it open): the pilot follows
/// the *bugs* imperfectly, the attitude loops stay tight.
///
/// - **Display rate:** the speed and descent bugs the pilot sees are sampled every
///   `display_interval_s` and held in between.
/// - **Reaction delay:** a bug change is acted on `reaction_delay_s` later, and the throttle and
///   spoiler the speed loop decides reach the levers `reaction_delay_s` later (the slow,
///   hand-flown loop).
/// - **Dead band:** speed errors smaller than `speed_dead_band_m_s` are ignored (the throttle is
///   left where it is).
///
/// Elevator, aileron and rudder come from the inner attitude loops on the current
/// measurements, undelayed: delaying the pitch-attitude loop by a second destabilises the
/// short-period mode of any transport, which is not what the thesis' pilots did.
#[derive(Debug, Clone)]
pub struct PilotModel {
    /// The control laws.
    pub autopilot: Autopilot,
    /// Imperfections.
    pub imperfections: PilotImperfections,
    shown_targets: Option<AutopilotTargets>,
    next_display_t_s: f64,
    targets: [AutopilotTargets; MAX_DELAY_STEPS],
    levers: [(f64, f64); MAX_DELAY_STEPS],
    head: usize,
    filled: usize,
}

impl PilotModel {
    /// Wraps an engaged autopilot.
    pub fn new(autopilot: Autopilot, imperfections: PilotImperfections) -> Self {
        Self {
            autopilot,
            imperfections,
            shown_targets: None,
            next_display_t_s: 0.0,
            // Placeholder entries; `aged` never reads past what has been written.
            targets: [PLACEHOLDER_TARGETS; MAX_DELAY_STEPS],
            levers: [(0.0, 0.0); MAX_DELAY_STEPS],
            head: 0,
            filled: 0,
        }
    }

    /// Index of the entry written `age` updates ago (0 = this update).
    fn aged(&self, age: usize) -> usize {
        (self.head + MAX_DELAY_STEPS - 1 - age.min(self.filled - 1)) % MAX_DELAY_STEPS
    }

    /// One update of the pilot at the simulation rate, the flap left at `flap_rad`, the
    /// spoiler lever at most `spoiler_max_rad` (rad, the blow-down limit now).
    pub fn controls(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
        dt_s: f64,
        flap_rad: f64,
        spoiler_max_rad: f64,
    ) -> Controls {
        if self.shown_targets.is_none() || m.t_s + 1e-9 >= self.next_display_t_s {
            self.shown_targets = Some(*targets);
            self.next_display_t_s = m.t_s + self.imperfections.display_interval_s;
        }
        let shown = self.shown_targets.unwrap_or(*targets);
        let delay_steps = ((self.imperfections.reaction_delay_s / dt_s).round() as usize)
            .min(MAX_DELAY_STEPS - 1);
        self.targets[self.head] = shown;
        self.head = (self.head + 1) % MAX_DELAY_STEPS;
        self.filled = (self.filled + 1).min(MAX_DELAY_STEPS);
        let mut acting = self.targets[self.aged(delay_steps)];
        let band = self.imperfections.speed_dead_band_m_s;
        acting.speed = match acting.speed {
            SpeedTarget::Cas(c) if (c - m.cas_m_s).abs() < band => SpeedTarget::Cas(m.cas_m_s),
            other => other,
        };
        let mut controls = self
            .autopilot
            .controls(m, &acting, dt_s, flap_rad, spoiler_max_rad);
        let now = (self.head + MAX_DELAY_STEPS - 1) % MAX_DELAY_STEPS;
        self.levers[now] = (controls.throttle_norm, controls.spoiler_rad);
        let (throttle_norm, spoiler_rad) = self.levers[self.aged(delay_steps)];
        controls.throttle_norm = throttle_norm;
        controls.spoiler_rad = spoiler_rad;
        controls
    }
}

impl Pilot for PilotModel {
    /// [`PilotModel::controls`] with the flap where it is.
    #[inline]
    fn update(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
        dt_s: f64,
        applied: &Controls,
        spoiler_max_rad: f64,
    ) -> Controls {
        self.controls(m, targets, dt_s, applied.flap_rad, spoiler_max_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::auto_flight::AutoFlight;
    use crate::trim::{trim, TrimRequest, TrimSpeed};
    use crate::{Environment, JetTransportSim, SimSettings};
    use skyward_core::units::{ft_to_m, kt_to_m_s};

    /// With a 1-s reaction delay, 3 Hz display and ±2 kt dead band the pilot still captures a
    /// new speed bug (300 → 280 KCAS) and holds altitude: the delay acts on the bugs and levers,
    /// not on the attitude loops.
    #[test]
    fn delayed_pilot_captures_a_speed_bug_and_holds_altitude() {
        let model = JetTransportSim::b707_320b().unwrap();
        let env = Environment::seed000();
        let settings = SimSettings::seed000();
        let h = ft_to_m(20_000.0);
        let req = TrimRequest::wings_level(h, TrimSpeed::Cas(kt_to_m_s(300.0)), 0.0);
        let t = trim(&model, &env, &settings, &req).unwrap();
        let gains = crate::TransportModel::autopilot_gains(&model);
        let mut flight = AutoFlight::from_trim(model, env, settings, gains, &t).unwrap();
        let mut pilot = PilotModel::new(flight.autopilot, PilotImperfections::default());
        let targets = AutopilotTargets {
            speed: SpeedTarget::Cas(kt_to_m_s(280.0)),
            vertical: VerticalTarget::Altitude(h),
            heading_rad: 0.0,
        };
        let mut max_dh: f64 = 0.0;
        let mut last = flight.sim.measurements().unwrap();
        for _ in 0..(240.0 / settings.dt_s) as usize {
            let m = flight.sim.measurements().unwrap();
            let c = pilot.update(
                &m,
                &targets,
                settings.dt_s,
                &flight.sim.applied_controls,
                crate::TransportModel::spoiler_limit_rad(flight.sim.model(), m.cas_m_s),
            );
            flight.sim.step(&c, m.cas_m_s).unwrap();
            max_dh = max_dh.max((m.altitude_m - h).abs());
            last = m;
        }
        assert!(
            (last.cas_m_s - kt_to_m_s(280.0)).abs() < kt_to_m_s(3.0),
            "{}",
            last.cas_m_s
        );
        assert!(max_dh < ft_to_m(100.0), "altitude excursion {max_dh} m");
    }
}
