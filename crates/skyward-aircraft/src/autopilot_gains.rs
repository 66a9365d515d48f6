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

/// Physical ranges of the gains (SI, as the field names say): every gain ≥ 0 and bounded
/// well above any tuning that flies, so no gain can overflow the autopilot's arithmetic.
pub mod ranges {
    use skyward_data::Range;

    /// Throttle per m/s of speed error.
    pub const SPEED_KP_PER_M_S: Range = Range::new(0.0, 10.0, "1/(m/s)");
    /// Throttle per m of integrated speed error.
    pub const SPEED_KI_PER_M: Range = Range::new(0.0, 1.0, "1/m");
    /// Spoiler margin.
    pub const SPOILER_MARGIN_M_S: Range = Range::new(0.0, 50.0, "m/s");
    /// Spoiler per m/s.
    pub const SPOILER_PER_M_S: Range = Range::new(0.0, 10.0, "rad/(m/s)");
    /// Altitude-hold gain.
    pub const ALTITUDE_GAIN_PER_S: Range = Range::new(0.0, 10.0, "1/s");
    /// Largest ḣ of altitude hold.
    pub const MAX_CLIMB_RATE_M_S: Range = Range::new(0.1, 100.0, "m/s");
    /// Flight-path correction gains (per m/s and per m).
    pub const CLIMB_RATE_GAIN: Range = Range::new(0.0, 1.0, "rad/(m/s) or rad/m");
    /// Largest pitch correction (spec §9: ±5°; at most 20°).
    pub const PITCH_CHANGE_LIMIT_RAD: Range = Range::new(0.0, 0.349_065_850_398_865_9, "rad");
    /// α low-pass time constant.
    pub const ALPHA_FILTER_S: Range = Range::new(0.0, 100.0, "s");
    /// Inner-loop gains (pitch, roll, yaw damper: rad/rad, 1/s, s).
    pub const INNER_LOOP_GAIN: Range = Range::new(0.0, 100.0, "rad/rad, 1/s or s");
    /// Speed-on-pitch gains.
    pub const SPEED_ON_PITCH_GAIN: Range = Range::new(0.0, 1.0, "rad/(m/s) or rad/m");
    /// Bank per rad of heading error.
    pub const HEADING_KP: Range = Range::new(0.0, 10.0, "rad/rad");
    /// Bank limit (at most 60°).
    pub const BANK_LIMIT_RAD: Range = Range::new(0.0, 1.047_197_551_196_597_6, "rad");
}

impl Validate for AutopilotGains {
    fn validate(&self, r: &mut ValidationReport) {
        use ranges::*;
        use skyward_data::check;
        check!(r, within, self.speed_kp_per_m_s, &SPEED_KP_PER_M_S);
        check!(r, within, self.speed_ki_per_m, &SPEED_KI_PER_M);
        check!(r, within, self.spoiler_margin_m_s, &SPOILER_MARGIN_M_S);
        check!(r, within, self.spoiler_per_m_s, &SPOILER_PER_M_S);
        check!(r, within, self.altitude_gain_per_s, &ALTITUDE_GAIN_PER_S);
        check!(
            r,
            within,
            self.altitude_max_climb_rate_m_s,
            &MAX_CLIMB_RATE_M_S
        );
        check!(r, within, self.climb_rate_kp_rad_per_m_s, &CLIMB_RATE_GAIN);
        check!(r, within, self.climb_rate_ki_rad_per_m, &CLIMB_RATE_GAIN);
        check!(
            r,
            within,
            self.pitch_change_limit_rad,
            &PITCH_CHANGE_LIMIT_RAD
        );
        check!(r, within, self.alpha_filter_s, &ALPHA_FILTER_S);
        check!(r, within, self.pitch_kp, &INNER_LOOP_GAIN);
        check!(r, within, self.pitch_ki_per_s, &INNER_LOOP_GAIN);
        check!(r, within, self.pitch_rate_kd_s, &INNER_LOOP_GAIN);
        check!(
            r,
            within,
            self.speed_on_pitch_kp_rad_per_m_s,
            &SPEED_ON_PITCH_GAIN
        );
        check!(
            r,
            within,
            self.speed_on_pitch_ki_rad_per_m,
            &SPEED_ON_PITCH_GAIN
        );
        check!(r, within, self.heading_kp, &HEADING_KP);
        check!(r, within, self.bank_limit_rad, &BANK_LIMIT_RAD);
        check!(r, within, self.roll_kp, &INNER_LOOP_GAIN);
        check!(r, within, self.roll_rate_kd_s, &INNER_LOOP_GAIN);
        check!(r, within, self.yaw_damper_s, &INNER_LOOP_GAIN);
    }
}
