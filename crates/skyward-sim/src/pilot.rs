//! Optional pilot imperfections around the autopilot (spec §9: reaction delay ≈ 1 s, speed
//! dead band ≈ ±2 kt, bug/display update at 3 Hz). Deterministic, no allocation per step.

use crate::autopilot::{Autopilot, AutopilotTargets, SpeedTarget};
use crate::model::Controls;
use crate::step::Measurements;

/// Longest reaction delay supported, in steps (fixed ring buffer).
pub const MAX_DELAY_STEPS: usize = 256;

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
            speed_dead_band_m_s: 2.0 * 1852.0 / 3600.0,
            display_interval_s: 1.0 / 3.0,
        }
    }
}

/// An autopilot flown "like a pilot": sees the instruments at the display rate, ignores small
/// speed errors, and acts after a delay.
#[derive(Debug, Clone)]
pub struct PilotModel {
    /// The control laws.
    pub autopilot: Autopilot,
    /// Imperfections.
    pub imperfections: PilotImperfections,
    shown: Option<Measurements>,
    next_display_t_s: f64,
    buffer: [Controls; MAX_DELAY_STEPS],
    head: usize,
    filled: usize,
}

impl PilotModel {
    /// Wraps an engaged autopilot.
    pub fn new(autopilot: Autopilot, imperfections: PilotImperfections) -> Self {
        Self {
            autopilot,
            imperfections,
            shown: None,
            next_display_t_s: 0.0,
            buffer: [Controls::default(); MAX_DELAY_STEPS],
            head: 0,
            filled: 0,
        }
    }

    /// One update: returns the controls decided `reaction_delay_s` ago (the first ones until
    /// the buffer fills).
    pub fn update(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
        dt_s: f64,
        flap_rad: f64,
    ) -> Controls {
        if self.shown.is_none() || m.t_s + 1e-9 >= self.next_display_t_s {
            self.shown = Some(*m);
            self.next_display_t_s = m.t_s + self.imperfections.display_interval_s;
        }
        let shown = self.shown.unwrap_or(*m);
        let mut t = *targets;
        let band = self.imperfections.speed_dead_band_m_s;
        t.speed = match targets.speed {
            SpeedTarget::Cas(c) if (c - shown.cas_m_s).abs() < band => {
                SpeedTarget::Cas(shown.cas_m_s)
            }
            other => other,
        };
        let decided = self.autopilot.update(&shown, &t, dt_s, flap_rad);
        let delay_steps = ((self.imperfections.reaction_delay_s / dt_s).round() as usize)
            .min(MAX_DELAY_STEPS - 1);
        self.buffer[self.head] = decided;
        self.head = (self.head + 1) % MAX_DELAY_STEPS;
        self.filled = (self.filled + 1).min(MAX_DELAY_STEPS);
        if self.filled <= delay_steps {
            return self.buffer[(self.head + MAX_DELAY_STEPS - self.filled) % MAX_DELAY_STEPS];
        }
        self.buffer[(self.head + MAX_DELAY_STEPS - 1 - delay_steps) % MAX_DELAY_STEPS]
    }
}
