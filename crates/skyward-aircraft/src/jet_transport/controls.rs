//! Control-surface deflections, their limits (seed Table 2-3) and the spoiler blow-down law
//! (seed eq 2-18).
//!
//! Sign conventions (spec nav4d-707 §2.5): elevator trailing edge down positive; aileron right
//! trailing edge up positive (rolls right); rudder trailing edge left positive (nose left);
//! spoiler and flap extension positive. All angles in rad.

use skyward_core::units::M_S_PER_KT;

/// Control-surface deflections, rad (signs as in the module doc).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ControlDeflections {
    /// Elevator δE, rad, trailing edge down positive.
    pub elevator_rad: f64,
    /// Aileron δA (inboard and outboard lumped), rad, right trailing edge up positive.
    pub aileron_rad: f64,
    /// Rudder δR, rad, trailing edge left positive.
    pub rudder_rad: f64,
    /// Spoiler (speed brake) δB, rad, extension positive.
    pub spoiler_rad: f64,
    /// Flap δF, rad, extension positive.
    pub flap_rad: f64,
}

/// Spoiler blow-down law (seed 000 eq 2-18, listing VCD1; spec §4.4):
/// `δB,max = δB,full` for KIAS ≤ onset, else `δB,full − slope·(KIAS − onset)`, never below 0
/// (the floor is a spec design proposal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpoilerBlowdown {
    /// Full spoiler extension δB,full, rad (Table 2-3: 60°).
    pub full_rad: f64,
    /// Blow-down onset, calibrated (≡ indicated) airspeed, m/s (eq 2-18: 188 KIAS).
    pub onset_cas_m_s: f64,
    /// Deflection lost per unit CAS above the onset, rad per (m/s) (eq 2-18: 0.283°/kt).
    pub slope_rad_per_m_s: f64,
}

impl SpoilerBlowdown {
    /// Maximum spoiler deflection, rad, at calibrated airspeed `cas_m_s` (m/s; the seed's KIAS,
    /// position error ignored). Seed 000 eq 2-18. In the seed the KIAS comes from the linear
    /// eq 3-7; see [`super::JetTransport::spoiler_limit_at_rad`].
    #[inline]
    pub fn max_spoiler_rad(&self, cas_m_s: f64) -> f64 {
        let excess_m_s = (cas_m_s - self.onset_cas_m_s).max(0.0);
        (self.full_rad - self.slope_rad_per_m_s * excess_m_s).max(0.0)
    }

    /// Maximum spoiler deflection, deg, at `kias_kt` knots (eq 2-18 in the seed's own units).
    pub fn max_spoiler_deg_at_kias(&self, kias_kt: f64) -> f64 {
        self.max_spoiler_rad(kias_kt * M_S_PER_KT).to_degrees()
    }
}

/// Control deflection limits (seed Table 2-3; spec §2.5, §11 item 14), rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlLimits {
    /// Most negative elevator (trailing edge up), rad (≤ 0).
    pub elevator_min_rad: f64,
    /// Most positive elevator (trailing edge down), rad (≥ 0).
    pub elevator_max_rad: f64,
    /// Aileron authority, rad, symmetric ±.
    pub aileron_max_rad: f64,
    /// Rudder authority, rad, symmetric ±.
    pub rudder_max_rad: f64,
    /// Flap full extension, rad.
    pub flap_max_rad: f64,
    /// Flap travel rate, rad/s (Table 2-3: full travel in 30 s).
    pub flap_rate_rad_s: f64,
    /// Spoiler limits: full extension and the blow-down law.
    pub spoiler: SpoilerBlowdown,
}

impl ControlLimits {
    /// Elevator clamped to `[elevator_min_rad, elevator_max_rad]`, rad.
    #[inline]
    pub fn clamp_elevator_rad(&self, elevator_rad: f64) -> f64 {
        elevator_rad.clamp(self.elevator_min_rad, self.elevator_max_rad)
    }

    /// Aileron clamped to ±`aileron_max_rad`, rad.
    #[inline]
    pub fn clamp_aileron_rad(&self, aileron_rad: f64) -> f64 {
        aileron_rad.clamp(-self.aileron_max_rad, self.aileron_max_rad)
    }

    /// Rudder clamped to ±`rudder_max_rad`, rad.
    #[inline]
    pub fn clamp_rudder_rad(&self, rudder_rad: f64) -> f64 {
        rudder_rad.clamp(-self.rudder_max_rad, self.rudder_max_rad)
    }

    /// Flap clamped to `[0, flap_max_rad]`, rad.
    #[inline]
    pub fn clamp_flap_rad(&self, flap_rad: f64) -> f64 {
        flap_rad.clamp(0.0, self.flap_max_rad)
    }

    /// Spoiler clamped to `[0, δB,max(CAS)]`, rad, with the blow-down limit of eq 2-18 at
    /// calibrated airspeed `cas_m_s` (m/s).
    #[inline]
    pub fn clamp_spoiler_rad(&self, spoiler_rad: f64, cas_m_s: f64) -> f64 {
        spoiler_rad.clamp(0.0, self.spoiler.max_spoiler_rad(cas_m_s))
    }

    /// All five deflections clamped (spoiler at calibrated airspeed `cas_m_s`, m/s).
    /// The flap is only range-clamped; use [`ControlLimits::flap_step_rad`] for its travel.
    #[inline]
    pub fn clamp(&self, d: &ControlDeflections, cas_m_s: f64) -> ControlDeflections {
        ControlDeflections {
            elevator_rad: self.clamp_elevator_rad(d.elevator_rad),
            aileron_rad: self.clamp_aileron_rad(d.aileron_rad),
            rudder_rad: self.clamp_rudder_rad(d.rudder_rad),
            spoiler_rad: self.clamp_spoiler_rad(d.spoiler_rad, cas_m_s),
            flap_rad: self.clamp_flap_rad(d.flap_rad),
        }
    }

    /// Flap position after `dt_s` seconds moving from `flap_rad` toward `commanded_rad` at
    /// `flap_rate_rad_s` (listing VCD1: the lever commands a position, the flap follows at
    /// 50°/30 s). Result clamped to `[0, flap_max_rad]`, rad.
    #[inline]
    pub fn flap_step_rad(&self, flap_rad: f64, commanded_rad: f64, dt_s: f64) -> f64 {
        let target = self.clamp_flap_rad(commanded_rad);
        let max_step = self.flap_rate_rad_s * dt_s.max(0.0);
        let step = (target - flap_rad).clamp(-max_step, max_step);
        self.clamp_flap_rad(flap_rad + step)
    }
}
