//! The maneuver command the tactics hand the dynamics (spec aml-combat §1.2, §3.1 `command`,
//! Table II): type, maneuver-plane rotation ρ and its unit normal a_n, load-factor ratio,
//! throttle, speed brake.
//!
//! A command is *installed* (spec §4.3 B: the transition roll to the new bank starts) when its
//! [`ManeuverCommand::serial`] differs from the installed one; otherwise the dynamics keeps
//! flying the installed plane and only the throttle and speed-brake settings are taken from
//! the command each step (THRTL runs every cycle, spec §4.21). Frames: the earth frame of spec
//! §2.1 (x north, y east, z down).

use crate::geometry::PathAngles;
use nalgebra::Vector3;

pub use skyward_aircraft::aml_fighter::Throttle;

/// Trial / command type ISTRYT (Table II): 1 straight upright, −1 straight inverted, 0 turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ManeuverKind {
    /// Straight upright flight, n = cos θ_m, wind roll 0 (ISTRYT = 1).
    #[default]
    StraightUpright,
    /// Straight inverted flight, n = −cos θ_m, wind roll 180° (ISTRYT = −1).
    StraightInverted,
    /// Turn in the maneuver plane with normal a_n at `load_factor_ratio · n_max` (ISTRYT = 0).
    Turn,
}

impl ManeuverKind {
    /// The printed ISTRYT flag: 1, −1 or 0.
    pub fn istryt(self) -> i32 {
        match self {
            Self::StraightUpright => 1,
            Self::StraightInverted => -1,
            Self::Turn => 0,
        }
    }
}

/// Speed-brake use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SpeedBrake {
    /// AERF4's rule (spec §4.1 step 3): at idle the brakes are out to their permissible
    /// fraction SBDEF(M, H), otherwise retracted.
    #[default]
    AtIdle,
    /// Never deployed (e.g. an aircraft whose idle table already holds the brake drag).
    Retracted,
}

/// One maneuver command (spec §3.1), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverCommand {
    /// Straight upright, straight inverted or turn.
    pub kind: ManeuverKind,
    /// Maneuver-plane rotation ρ (ROTRYT), rad: 0 = pull-up plane, +90° level right turn
    /// (spec §2.4 sign convention). Informational for straight flight.
    pub rho_rad: f64,
    /// Number of Δρ increments from the unrotated plane (ICTRYT; printed, not used by the
    /// dynamics).
    pub rho_increments: i32,
    /// Unit normal a_n of the maneuver plane in earth axes (y_m; NORPLN of the velocity at the
    /// decision). The dynamics re-orthogonalises it against the velocity each step (spec §4.3
    /// proposal). Ignored for straight flight.
    pub plane_normal: Vector3<f64>,
    /// Commanded load factor / maximum permissible load factor, in [0, 1]; the dynamics
    /// multiplies it by n_max(M, H) every step (spec §4.3 A). Ignored for straight flight.
    pub load_factor_ratio: f64,
    /// Throttle for this step (THRTL).
    pub throttle: Throttle,
    /// Speed-brake rule.
    pub speed_brake: SpeedBrake,
    /// The opponent's y coordinate in own body axes at the decision, m: its sign picks the
    /// roll direction when the bank change is 180° (canopy toward the opponent, spec §4.3 B.3).
    pub opponent_body_y_m: f64,
    /// Identifies the decision that issued the command; a command with a different serial
    /// than the installed one is installed (new plane, transition roll).
    pub serial: u64,
}

impl Default for ManeuverCommand {
    /// Straight upright at afterburner, serial 0.
    fn default() -> Self {
        Self::straight(true, Throttle::Afterburner)
    }
}

impl ManeuverCommand {
    /// Straight flight, upright (`upright = true`) or inverted, at `throttle`; serial 0.
    pub fn straight(upright: bool, throttle: Throttle) -> Self {
        Self {
            kind: if upright {
                ManeuverKind::StraightUpright
            } else {
                ManeuverKind::StraightInverted
            },
            rho_rad: 0.0,
            rho_increments: 0,
            plane_normal: Vector3::zeros(),
            load_factor_ratio: 0.0,
            throttle,
            speed_brake: SpeedBrake::AtIdle,
            opponent_body_y_m: 0.0,
            serial: 0,
        }
    }

    /// A turn in the plane rotated `rho_rad` about the velocity `velocity_m_s` (earth axes),
    /// at `load_factor_ratio · n_max`, at `throttle`; the normal from [`plane_normal`].
    /// Serial 0. `None` if the velocity is zero.
    pub fn turn(
        velocity_m_s: &Vector3<f64>,
        rho_rad: f64,
        load_factor_ratio: f64,
        throttle: Throttle,
    ) -> Option<Self> {
        Some(Self {
            kind: ManeuverKind::Turn,
            rho_rad,
            plane_normal: plane_normal(velocity_m_s, rho_rad)?,
            load_factor_ratio,
            ..Self::straight(true, throttle)
        })
    }

    /// The same command with `serial`.
    pub fn with_serial(mut self, serial: u64) -> Self {
        self.serial = serial;
        self
    }
}

/// Unit normal a_n of the maneuver plane rotated `rho_rad` about the velocity (spec §2.4,
/// NORPLN in its defining form), earth axes: [`crate::geometry::plane_normal`] at the
/// velocity's path angles ([`PathAngles::of_velocity`], heading 0 in vertical flight).
/// `None` for a zero or non-finite velocity.
pub fn plane_normal(velocity_m_s: &Vector3<f64>, rho_rad: f64) -> Option<Vector3<f64>> {
    if !(velocity_m_s.norm_squared() > 0.0 && velocity_m_s.iter().all(|v| v.is_finite())) {
        return None;
    }
    Some(crate::geometry::plane_normal(
        &PathAngles::of_velocity(velocity_m_s, 0.0),
        rho_rad,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn level_right_turn_plane_points_down() {
        // Level flight north, ρ = +90°: y_m points down, so −z_m (concave side) is east.
        let n = plane_normal(&Vector3::new(200.0, 0.0, 0.0), FRAC_PI_2).unwrap();
        assert!((n - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15, "{n}");
        // ρ = 0 in level flight: the pull-up plane, normal along +y (east).
        let n0 = plane_normal(&Vector3::new(200.0, 0.0, 0.0), 0.0).unwrap();
        assert!((n0 - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15, "{n0}");
        assert!(plane_normal(&Vector3::zeros(), 0.0).is_none());
    }

    #[test]
    fn figure_13_straight_trial_normal() {
        // Spec §9.2 item 2: ψ_m = −113.26°, θ_m = −6.23°, ρ = 0 → (0.919, −0.395, 0.000).
        let (psi, theta) = (-113.26f64.to_radians(), -6.23f64.to_radians());
        let v = Vector3::new(
            theta.cos() * psi.cos(),
            theta.cos() * psi.sin(),
            -theta.sin(),
        );
        let n = plane_normal(&v, 0.0).unwrap();
        assert!((n - Vector3::new(0.919, -0.395, 0.0)).norm() < 1e-3, "{n}");
        // ρ = 80°: (0.202, 0.030, 0.979).
        let n80 = plane_normal(&v, 80f64.to_radians()).unwrap();
        assert!(
            (n80 - Vector3::new(0.202, 0.030, 0.979)).norm() < 1.5e-3,
            "{n80}"
        );
    }
}
