//! Bug-following autopilot (spec nav4d-707 §9 design proposal; every gain configurable).
//!
//! ```text
//! speed:    CAS/Mach error ──PI──▶ throttle τ ∈ [0,1]; at idle and too fast → spoilers ≤ δB,max
//! vertical: altitude error ──K_h──▶ ḣ cmd ──▶ γ cmd = asin(ḣ/V) + PI(ḣ err) (±pitch_change_limit)
//!           θ cmd = γ cmd + α (low-passed) ──PI on θ + q damping──▶ elevator (PI = auto-trim)
//! climb:    SpeedOnPitch: speed error ──PI──▶ γ cmd (throttle fixed), same pitch loop
//! lateral:  heading error ──K_ψ──▶ φ cmd (±bank_limit) ──P + p damping──▶ aileron;
//!           yaw damper: rudder = K_r·(r − g·sinφ·cosθ/V)
//! ```
//! Deterministic; state is only the integrators and a filter, owned by [`Autopilot`].

use crate::control::pilot::Pilot;
use crate::measurements::Measurements;
use crate::models::jet_transport::Controls;

pub use skyward_aircraft::autopilot_gains::AutopilotGains;

/// Speed target (the 4-D controller's speed bug).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedTarget {
    /// Calibrated airspeed, m/s.
    Cas(f64),
    /// Mach number.
    Mach(f64),
    /// Fixed throttle τ (no speed control; e.g. the idle deceleration), spoilers retracted.
    Throttle(f64),
}

/// Vertical target (the descent-rate bug).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VerticalTarget {
    /// Vertical speed ḣ, m/s (positive up).
    VerticalSpeed(f64),
    /// Altitude, m.
    Altitude(f64),
    /// Climb/descent mode: the *speed* target is held on pitch and the throttle is fixed at
    /// `throttle_norm` (a max-thrust climb holds CAS then Mach on the elevator).
    SpeedOnPitch {
        /// Throttle τ, 0…1.
        throttle_norm: f64,
    },
}

/// Targets set from outside (e.g. by the 4-D navigation controller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutopilotTargets {
    /// Speed bug.
    pub speed: SpeedTarget,
    /// Vertical bug.
    pub vertical: VerticalTarget,
    /// Heading, rad.
    pub heading_rad: f64,
}

/// A saturating PI integrator state with conditional anti-windup.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Pi {
    integral: f64,
}

/// The autopilot's dynamic state: integrators and the α filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autopilot {
    /// Gains.
    pub gains: AutopilotGains,
    throttle: Pi,
    climb: Pi,
    speed_pitch: Pi,
    pitch: Pi,
    alpha_filtered_rad: f64,
    throttle_base: f64,
    elevator_base_rad: f64,
    gamma_base_rad: f64,
}

impl Autopilot {
    /// Engages on a flight condition with the current (trim) controls: bumpless transfer.
    pub fn engage(gains: AutopilotGains, m: &Measurements, controls: &Controls) -> Self {
        Self {
            gains,
            throttle: Pi::default(),
            climb: Pi::default(),
            speed_pitch: Pi::default(),
            pitch: Pi::default(),
            alpha_filtered_rad: m.alpha_rad,
            throttle_base: controls.throttle_norm,
            elevator_base_rad: controls.elevator_rad,
            gamma_base_rad: m.flight_path_rad,
        }
    }

    /// One control update (held over the next step of `dt_s`), the flap left at `flap_rad`,
    /// the spoiler command at most `spoiler_max_rad` (rad: the aircraft's blow-down limit now,
    /// [`TransportModel::spoiler_limit_rad`](crate::TransportModel::spoiler_limit_rad)).
    /// Pure apart from `self`.
    pub fn controls(
        &mut self,
        m: &Measurements,
        targets: &AutopilotTargets,
        dt_s: f64,
        flap_rad: f64,
        spoiler_max_rad: f64,
    ) -> Controls {
        let g = &self.gains;
        let v = m.tas_m_s.max(1.0);
        // Speed error in CAS-equivalent m/s (Mach scaled by CAS per Mach).
        let speed_error_m_s = match targets.speed {
            SpeedTarget::Cas(c) => c - m.cas_m_s,
            SpeedTarget::Mach(mach) => (mach - m.mach) * m.cas_m_s / m.mach.max(1e-3),
            SpeedTarget::Throttle(_) => 0.0,
        };
        // --- throttle and spoilers ---
        let (throttle_norm, spoiler_rad) = match (targets.speed, targets.vertical) {
            (_, VerticalTarget::SpeedOnPitch { throttle_norm }) => (throttle_norm, 0.0),
            (SpeedTarget::Throttle(t), _) => (t, 0.0),
            _ => {
                let raw = self.throttle_base
                    + g.speed_kp_per_m_s * speed_error_m_s
                    + self.throttle.integral;
                let sat = raw.clamp(0.0, 1.0);
                if (raw - sat).abs() < 1e-12
                    || (raw > 1.0 && speed_error_m_s < 0.0)
                    || (raw < 0.0 && speed_error_m_s > 0.0)
                {
                    self.throttle.integral += g.speed_ki_per_m * speed_error_m_s * dt_s;
                }
                let excess = -speed_error_m_s - g.spoiler_margin_m_s;
                let spoiler = if sat <= 0.0 && excess > 0.0 {
                    (g.spoiler_per_m_s * excess).min(spoiler_max_rad)
                } else {
                    0.0
                };
                (sat, spoiler)
            }
        };
        // --- vertical: γ command ---
        let gamma_cmd = match targets.vertical {
            VerticalTarget::SpeedOnPitch { .. } => {
                // Too slow → lower the path. PI with the integral limited to ±20°.
                let e = speed_error_m_s;
                self.speed_pitch.integral = (self.speed_pitch.integral
                    - g.speed_on_pitch_ki_rad_per_m * e * dt_s)
                    .clamp(-0.35, 0.35);
                self.gamma_base_rad - g.speed_on_pitch_kp_rad_per_m_s * e
                    + self.speed_pitch.integral
            }
            vertical => {
                let climb_cmd = match vertical {
                    VerticalTarget::VerticalSpeed(h_dot) => h_dot,
                    VerticalTarget::Altitude(h) => (g.altitude_gain_per_s * (h - m.altitude_m))
                        .clamp(
                            -g.altitude_max_climb_rate_m_s,
                            g.altitude_max_climb_rate_m_s,
                        ),
                    VerticalTarget::SpeedOnPitch { .. } => 0.0,
                };
                let e = climb_cmd - m.climb_rate_m_s;
                let lim = g.pitch_change_limit_rad;
                let p_term = g.climb_rate_kp_rad_per_m_s * e;
                self.climb.integral =
                    (self.climb.integral + g.climb_rate_ki_rad_per_m * e * dt_s).clamp(-lim, lim);
                skyward_core::fastmath::asin((climb_cmd / v).clamp(-1.0, 1.0))
                    + (p_term + self.climb.integral).clamp(-lim, lim)
            }
        };
        // --- pitch loop ---
        let k = (dt_s / g.alpha_filter_s.max(dt_s)).min(1.0);
        self.alpha_filtered_rad += k * (m.alpha_rad - self.alpha_filtered_rad);
        let theta_cmd = gamma_cmd + self.alpha_filtered_rad;
        let pitch_error = m.pitch_rad - theta_cmd; // nose high → positive → TE-down elevator
        self.pitch.integral =
            (self.pitch.integral + g.pitch_ki_per_s * pitch_error * dt_s).clamp(-0.5, 0.5);
        let elevator_rad = self.elevator_base_rad
            + g.pitch_kp * pitch_error
            + self.pitch.integral
            + g.pitch_rate_kd_s * m.q_rad_s;
        // --- lateral ---
        let bank_cmd = (g.heading_kp
            * skyward_core::rotation::wrap_pi(targets.heading_rad - m.heading_rad))
        .clamp(-g.bank_limit_rad, g.bank_limit_rad);
        let aileron_rad = g.roll_kp * (bank_cmd - m.roll_rad) - g.roll_rate_kd_s * m.p_rad_s;
        // sin φ·cos θ without libm calls in normal flight (|φ|, |θ| ≤ 45°: fdlibm kernels).
        let sin_roll = skyward_core::fastmath::sin_cos(m.roll_rad).0;
        let cos_pitch = skyward_core::fastmath::sin_cos(m.pitch_rad).1;
        let r_turn = skyward_core::units::G0_M_S2 * sin_roll * cos_pitch / v;
        let rudder_rad = g.yaw_damper_s * (m.r_rad_s - r_turn);
        Controls {
            elevator_rad,
            aileron_rad,
            rudder_rad,
            throttle_norm,
            spoiler_rad,
            flap_rad,
            gear_down: false,
        }
    }
}

impl Pilot for Autopilot {
    /// [`Autopilot::controls`] with the flap where it is.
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
