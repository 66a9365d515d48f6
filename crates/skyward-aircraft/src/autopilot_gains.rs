//! Autopilot gains as data: the `[autopilot]` table of an aircraft file (spec nav4d-707 §9
//! design proposal — every gain configurable). The autopilot that uses them is
//! `skyward_sim::control::autopilot`; the gains live here so that aircraft files can carry them.

use skyward_data::report::{Validate, ValidationReport};

/// Autopilot gains (SI: rad, m/s, s). Serde with `deny_unknown_fields`; every field defaults.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct AutopilotGains {
    /// Throttle per m/s of speed error (1/(m/s)).
    pub speed_kp_per_m_s: f64,
    /// Throttle per m·s⁻¹·s of integrated speed error (1/m).
    pub speed_ki_per_m: f64,
    /// Speed excess (m/s) at idle beyond which spoilers extend.
    pub spoiler_margin_m_s: f64,
    /// Spoiler per m/s of speed excess beyond the margin, rad/(m/s).
    pub spoiler_per_m_s: f64,
    /// Altitude hold: commanded ḣ per m of altitude error, 1/s.
    pub altitude_gain_per_s: f64,
    /// Largest ḣ commanded by altitude hold, m/s.
    pub altitude_max_climb_rate_m_s: f64,
    /// Flight-path correction per m/s of ḣ error, rad/(m/s).
    pub climb_rate_kp_rad_per_m_s: f64,
    /// Flight-path correction per m of integrated ḣ error, rad/m.
    pub climb_rate_ki_rad_per_m: f64,
    /// Largest pitch correction of the vertical loop, rad (spec §9: ±5°).
    pub pitch_change_limit_rad: f64,
    /// Time constant of the α low-pass in the pitch command, s.
    pub alpha_filter_s: f64,
    /// Elevator per rad of pitch error, rad/rad.
    pub pitch_kp: f64,
    /// Elevator per rad·s of integrated pitch error (auto-trim), 1/s.
    pub pitch_ki_per_s: f64,
    /// Elevator per rad/s of pitch rate, s.
    pub pitch_rate_kd_s: f64,
    /// Speed-on-pitch (climb): γ per m/s of speed error, rad/(m/s).
    pub speed_on_pitch_kp_rad_per_m_s: f64,
    /// Speed-on-pitch: γ per m of integrated speed error, rad/m.
    pub speed_on_pitch_ki_rad_per_m: f64,
    /// Bank per rad of heading error, rad/rad.
    pub heading_kp: f64,
    /// Bank limit, rad (spec §9: 25°).
    pub bank_limit_rad: f64,
    /// Aileron per rad of bank error, rad/rad.
    pub roll_kp: f64,
    /// Aileron per rad/s of roll rate, s.
    pub roll_rate_kd_s: f64,
    /// Yaw damper: rudder per rad/s of yaw-rate excess, s.
    pub yaw_damper_s: f64,
}

impl Default for AutopilotGains {
    fn default() -> Self {
        Self {
            speed_kp_per_m_s: 0.15,
            speed_ki_per_m: 0.01,
            spoiler_margin_m_s: 1.0,
            spoiler_per_m_s: 0.1,
            altitude_gain_per_s: 0.1,
            altitude_max_climb_rate_m_s: 10.0,
            climb_rate_kp_rad_per_m_s: 0.004,
            climb_rate_ki_rad_per_m: 0.0004,
            pitch_change_limit_rad: 5f64.to_radians(),
            alpha_filter_s: 2.0,
            pitch_kp: 3.0,
            pitch_ki_per_s: 0.5,
            pitch_rate_kd_s: 2.0,
            speed_on_pitch_kp_rad_per_m_s: 0.01,
            speed_on_pitch_ki_rad_per_m: 0.0005,
            heading_kp: 1.0,
            bank_limit_rad: 25f64.to_radians(),
            roll_kp: 2.0,
            roll_rate_kd_s: 1.5,
            yaw_damper_s: 2.0,
        }
    }
}

impl Validate for AutopilotGains {
    fn validate(&self, report: &mut ValidationReport) {
        let fields = [
            ("speed_kp_per_m_s", self.speed_kp_per_m_s),
            ("speed_ki_per_m", self.speed_ki_per_m),
            ("spoiler_margin_m_s", self.spoiler_margin_m_s),
            ("spoiler_per_m_s", self.spoiler_per_m_s),
            ("altitude_gain_per_s", self.altitude_gain_per_s),
            (
                "altitude_max_climb_rate_m_s",
                self.altitude_max_climb_rate_m_s,
            ),
            ("climb_rate_kp_rad_per_m_s", self.climb_rate_kp_rad_per_m_s),
            ("climb_rate_ki_rad_per_m", self.climb_rate_ki_rad_per_m),
            ("pitch_change_limit_rad", self.pitch_change_limit_rad),
            ("alpha_filter_s", self.alpha_filter_s),
            ("pitch_kp", self.pitch_kp),
            ("pitch_ki_per_s", self.pitch_ki_per_s),
            ("pitch_rate_kd_s", self.pitch_rate_kd_s),
            (
                "speed_on_pitch_kp_rad_per_m_s",
                self.speed_on_pitch_kp_rad_per_m_s,
            ),
            (
                "speed_on_pitch_ki_rad_per_m",
                self.speed_on_pitch_ki_rad_per_m,
            ),
            ("heading_kp", self.heading_kp),
            ("bank_limit_rad", self.bank_limit_rad),
            ("roll_kp", self.roll_kp),
            ("roll_rate_kd_s", self.roll_rate_kd_s),
            ("yaw_damper_s", self.yaw_damper_s),
        ];
        for (name, value) in fields {
            report.non_negative(name, value);
        }
        report.in_range(
            "bank_limit_rad",
            self.bank_limit_rad,
            0.0,
            60f64.to_radians(),
        );
        report.in_range(
            "pitch_change_limit_rad",
            self.pitch_change_limit_rad,
            0.0,
            20f64.to_radians(),
        );
    }
}
