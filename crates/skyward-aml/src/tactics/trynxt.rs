//! Trial-maneuver set-up (TRYNXT, spec aml-combat §4.22, §5.4): dive recovery, else low-speed
//! recovery, else the standard set with the intercept trial; then the blackout check and the
//! feasibility test.
//!
//! The standard set and both recoveries are the spec's `[DESIGN PROPOSAL]`s (the report
//! describes them in its missing Volume I); the standard set reproduces the structure of
//! Figure 13. The set lives in a fixed-size array: no allocation on the decision path.

use super::aircraft::AircraftLimits;
use super::energy::G_SEED002_M_S2;
use super::settings::{FeasibilityTest, InterceptAccept, LowSpeedSet, StandardSet, TacticsConfig};
use crate::dynamics::blackout::{blackout_rate_per_s, LIMITED_LOAD_FACTOR, LIMIT_LEVEL};
use crate::geometry::{
    angle_between_rad, nearest_plane, plane_normal, plane_roll_rad, plane_rotation_through,
    PathAngles,
};
use nalgebra::Vector3;

/// Largest number of trials a set can hold (the symmetric standard set has 7).
pub const MAX_TRIALS: usize = 8;

/// The trial type is the command's: `ISTRYT` 1 straight upright, −1 straight inverted, 0 turn.
pub use crate::command::ManeuverKind as TrialKind;

/// Which priority class built the set (spec §4.22).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrialClass {
    /// Dive recovery: the single pull-up trial.
    DiveRecovery,
    /// Low-speed recovery.
    LowSpeedRecovery,
    /// The standard set.
    Standard,
}

/// One trial maneuver (a row of the Figure 13 trial table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trial {
    /// Type.
    pub kind: TrialKind,
    /// Plane rotation ρ, rad (`ROTRYT`; 0/π for straight flight).
    pub rho_rad: f64,
    /// Δρ increments of the nearest discrete plane (`ICTRYT`; 0 for straight upright).
    pub increments: i32,
    /// Plane unit normal a_n in NED (`AN1TRT…AN3TRT`).
    pub normal_ned: Vector3<f64>,
    /// Load factor, g (`G S`; cos θ_m for straight upright, −cos θ_m inverted).
    pub load_factor: f64,
    /// `true` for the intercept trial.
    pub intercept: bool,
    /// `true` when a recovery keeps the present turn's plane ([`held_recovery_plane`]): the
    /// installed command goes on (no new transition roll), at this trial's load factor.
    pub held: bool,
}

impl Trial {
    fn turn(path: &PathAngles, rho_rad: f64, increments: i32, load_factor: f64) -> Self {
        Self {
            kind: TrialKind::Turn,
            rho_rad,
            increments,
            normal_ned: plane_normal(path, rho_rad),
            load_factor,
            intercept: false,
            held: false,
        }
    }

    fn straight(path: &PathAngles, inverted: bool) -> Self {
        let ct = path.path_rad.cos();
        let (kind, rho, n, inc) = if inverted {
            (TrialKind::StraightInverted, core::f64::consts::PI, -ct, 0)
        } else {
            (TrialKind::StraightUpright, 0.0, ct, 0)
        };
        Self {
            kind,
            rho_rad: rho,
            increments: inc,
            normal_ned: plane_normal(path, rho),
            load_factor: n,
            intercept: false,
            held: false,
        }
    }

    fn same_as(&self, other: &Trial) -> bool {
        self.kind == other.kind
            && (self.rho_rad - other.rho_rad).abs() < 1e-9
            && (self.load_factor - other.load_factor).abs() < 1e-9
    }
}

/// The trial set TRYNXT returns (`NTRYT`, `KROTST`, `ROTST` and the trials).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialSet {
    trials: [Trial; MAX_TRIALS],
    len: usize,
    /// Index (0-based) of the priority trial for ties (`KROTST` − 1): the intercept trial when
    /// present, else the first.
    pub priority: usize,
    /// Rotation ρ_s of the plane through the opponent's extrapolated position, rad (`ROTST`).
    pub rho_s_rad: f64,
    /// The class that built the set.
    pub class: TrialClass,
}

impl TrialSet {
    fn new(class: TrialClass, rho_s_rad: f64) -> Self {
        Self {
            trials: [Trial::straight(&PathAngles::default(), false); MAX_TRIALS],
            len: 0,
            priority: 0,
            rho_s_rad,
            class,
        }
    }

    /// The trials (`NTRYT` = length).
    pub fn trials(&self) -> &[Trial] {
        &self.trials[..self.len]
    }

    /// Add a trial unless an identical one (type, plane, load factor) is already there.
    fn push_unique(&mut self, t: Trial) {
        if self.len < MAX_TRIALS && !self.trials().iter().any(|u| u.same_as(&t)) {
            self.trials[self.len] = t;
            self.len += 1;
        }
    }

    /// Keep the trials for which `keep` holds.
    fn retain(&mut self, mut keep: impl FnMut(&Trial) -> bool) {
        let mut j = 0;
        for i in 0..self.len {
            if keep(&self.trials[i]) {
                self.trials[j] = self.trials[i];
                j += 1;
            }
        }
        self.len = j;
    }
}

/// The present maneuver (the command being flown).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PresentManeuver {
    /// Straight upright (present plane ρ = 0).
    StraightUpright,
    /// Straight inverted (present plane ρ = 180°).
    StraightInverted,
    /// A turn in the plane with this fixed normal (present plane ρ = φ_m from it).
    Turn {
        /// The plane normal a_n, NED.
        normal_ned: Vector3<f64>,
    },
}

/// The blackout check's inputs (spec §4.22 `[DESIGN PROPOSAL]`: `K + K̇(n)·DTPR > 80` →
/// 4.99 g, with HUBLO's K̇).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlackoutCheck {
    /// Present blackout level K_BO.
    pub level: f64,
    /// The decision interval DTPR of this decision, s.
    pub decision_interval_s: f64,
}

/// TRYNXT's inputs: the own state, the vector to the opponent's extrapolated position, the
/// limits and this decision's draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialInputs {
    /// Own inertial velocity, NED, m/s.
    pub velocity_ned_m_s: Vector3<f64>,
    /// Own path angles.
    pub path: PathAngles,
    /// Own body roll angle φ, rad (chooses upright or inverted straight flight).
    pub body_roll_rad: f64,
    /// The present maneuver.
    pub present: PresentManeuver,
    /// Vector from own position to the opponent's extrapolated position, NED, m.
    pub to_opponent_ned_m: Vector3<f64>,
    /// Own limits at the present condition.
    pub limits: AircraftLimits,
    /// Own Mach number.
    pub mach: f64,
    /// Own altitude, m.
    pub altitude_m: f64,
    /// Load-factor ratio of the first trial (GLEVL, drawn in the settings' range).
    pub first_trial_ratio: f64,
    /// Blackout check, when the blackout model is on.
    pub blackout: Option<BlackoutCheck>,
}

/// Intercept load factors (spec §4.22): `n_req` from the arc through the point and `n_int =
/// 1.1·n_req + 0.1` (a_act = 1.1 a_des + 0.1 g: turn "inside" the opponent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterceptLoad {
    /// Required load factor, g.
    pub n_req: f64,
    /// Load factor flown, g.
    pub n_int: f64,
}

/// The intercept load factor for the plane `(ψ_m, θ_m, ρ_s)` (spec §4.22):
///
/// ```text
/// z_A = −(D̄ t)_z, Dst = |t|, a_geom = 2 V² z_A/Dst², a_I = a_geom + g d̄33, a_II = g |d̄23|
/// n_req = √(a_I² + a_II²)/g
/// ```
pub fn intercept_load(
    path: &PathAngles,
    rho_s_rad: f64,
    speed_m_s: f64,
    to_point_ned_m: &Vector3<f64>,
) -> InterceptLoad {
    let g = G_SEED002_M_S2;
    let d = path.plane_dcm(rho_s_rad);
    let tm = d * to_point_ned_m;
    let z_a = (-tm.z).max(0.0);
    let dst2 = to_point_ned_m.norm_squared();
    let a_geom = if dst2 > 0.0 {
        2.0 * speed_m_s * speed_m_s * z_a / dst2
    } else {
        0.0
    };
    let a_i = a_geom + g * d[(2, 2)];
    let a_ii = g * d[(1, 2)].abs();
    let n_req = a_i.hypot(a_ii) / g;
    InterceptLoad {
        n_req,
        n_int: 1.1 * n_req + 0.1,
    }
}

/// The present turn's plane normal when a recovery keeps it instead of commanding its plane
/// ρ (0 pull-up, π nose-lowering) afresh: on a path steeper than the settings'
/// `steep_path_rad`.
///
/// Skyward's reading of the recoveries' "turn in plane ρ" (spec §5.4 `[DESIGN PROPOSAL]`):
/// near the vertical the heading ψ_m, and with it ρ, is set by a small horizontal velocity
/// that the pull itself swings round, so ρ recomputed at each decision jumps by tens of
/// degrees; each new plane starts another transition roll at p_max that holds the pre-roll
/// forces (§4.3 C), and the aircraft corkscrews about the vertical at a constant path angle
/// until it meets the ground or the minimum Mach. Any turn plane through a near-vertical
/// velocity bends the path away from the vertical, and a fixed plane containing the velocity
/// becomes the plane ρ as the path leaves it, so the plane in hand is kept.
pub fn held_recovery_plane(
    path: &PathAngles,
    present: &PresentManeuver,
    rec: &super::settings::RecoveryConfig,
) -> Option<Vector3<f64>> {
    match present {
        PresentManeuver::Turn { normal_ned } if path.path_rad.abs() >= rec.steep_path_rad => {
            Some(*normal_ned)
        }
        _ => None,
    }
}

/// The dive-recovery set: one turn in the pull-up plane at n_max (spec §5.4): ρ = 0, or the
/// present plane when [`held_recovery_plane`] keeps it.
pub fn dive_recovery_set(
    x_path: &PathAngles,
    n_max: f64,
    rho_s_rad: f64,
    present: &PresentManeuver,
    rec: &super::settings::RecoveryConfig,
) -> TrialSet {
    let mut set = TrialSet::new(TrialClass::DiveRecovery, rho_s_rad);
    set.push_unique(recovery_turn(x_path, present, 0.0, 0, n_max, rec));
    set
}

/// A recovery's turn in plane `rho_rad` (`increments` of Δρ) at `n`, or in the present plane
/// when [`held_recovery_plane`] keeps it.
fn recovery_turn(
    path: &PathAngles,
    present: &PresentManeuver,
    rho_rad: f64,
    increments: i32,
    n: f64,
    rec: &super::settings::RecoveryConfig,
) -> Trial {
    match held_recovery_plane(path, present, rec) {
        Some(normal_ned) => Trial {
            rho_rad: plane_roll_rad(path, &normal_ned),
            normal_ned,
            held: true,
            ..Trial::turn(path, rho_rad, increments, n)
        },
        None => Trial::turn(path, rho_rad, increments, n),
    }
}

/// Altitude lost by a pull-out from the dive angle `dive_rad` at speed `speed_m_s` begun after
/// `delay_s`, m: `V sin γ · delay + R (1 − cos γ)` with the pull-out radius `R = V²/(g (n − 1))`
/// at `n = n_max` (constant speed, wings level in the pull-up plane; infinite for n ≤ 1).
/// Skyward's check beside RECANG (README "AML tactics settings").
pub fn pullout_altitude_loss_m(speed_m_s: f64, dive_rad: f64, n_max: f64, delay_s: f64) -> f64 {
    if n_max <= 1.0 {
        return f64::INFINITY;
    }
    let radius = speed_m_s * speed_m_s / (G_SEED002_M_S2 * (n_max - 1.0));
    speed_m_s * dive_rad.sin() * delay_s + radius * (1.0 - dive_rad.cos())
}

/// `true` when lift can hold the trial's plane and bend the path toward `−z_m` (spec §4.22).
pub fn feasible(trial: &Trial, path: &PathAngles, test: FeasibilityTest) -> bool {
    if trial.kind != TrialKind::Turn {
        return true;
    }
    let ct = path.path_rad.cos();
    match test {
        FeasibilityTest::Printed => trial.load_factor >= ct.abs(),
        FeasibilityTest::Exact => {
            let d23 = ct * trial.rho_rad.sin();
            let d33 = ct * trial.rho_rad.cos();
            let n2 = trial.load_factor * trial.load_factor - d23 * d23;
            n2 >= 0.0 && n2.sqrt() > d33
        }
    }
}

/// Wrap a plane increment count into (−n_half, n_half] (plane angles in (−180°, 180°]).
fn wrap_increments(n: i32, n_half: i32) -> i32 {
    (n + n_half - 1).rem_euclid(2 * n_half) - n_half + 1
}

/// TRYNXT: the trial set for this decision (spec §4.22, §5.4).
///
/// 1. Dive recovery (altitude ≤ the RECANG ceiling and dive angle −θ_m ≥ RECANG(M, H), or
///    descending below `min_altitude`, or, with the pull-out check, a pull-out at n_max after
///    the delay would bottom out below the margin): one turn in the pull-up plane ρ = 0 at
///    n_max.
/// 2. Low-speed recovery (n_max < `lowspeed_nmax_g`, or M < F4MMI(H) when enabled): climbing,
///    a turn in the plane ρ = 180° at n_max (with `lowspeed_set = "spec"` at
///    `min(n_max, 1.1|cos θ_m| + 0.1)` and also straight flight), else straight flight.
///    Recovery trials take the exact feasibility test.
/// 3. The standard set: T1 present plane at GLEVL·n_max; T2 its discrete plane at n_max; T3 the
///    neighbour one increment away from the opponent's plane (or both, `symmetric`); T4
///    straight (upright if |φ| ≤ 90°); T5 the opponent's discrete plane at n_max; T6 the
///    intercept (own deviation below 90°, n_int ≤ n_max).
///
/// Duplicates are dropped keeping the first, then the blackout check and the feasibility test
/// run. `priority` is the intercept trial when present, else the first.
#[doc(alias = "TRYNXT")]
pub fn set_up_trials(x: &TrialInputs, c: &TacticsConfig) -> TrialSet {
    let path = &x.path;
    let n_max = x.limits.n_max;
    let rho_s = plane_rotation_through(&x.velocity_ned_m_s, &x.to_opponent_ned_m);
    let ct = path.path_rad.cos();
    let rec = &c.recovery;

    let dive_angle = -path.path_rad;
    let dive_table = x.altitude_m <= rec.dive_recovery_ceiling_m
        && x.limits.dive_recovery_rad.is_some_and(|a| dive_angle >= a);
    let floor = rec.min_altitude_m > 0.0 && x.altitude_m < rec.min_altitude_m && dive_angle > 0.0;
    let pullout = rec.pullout.is_some_and(|(delay_s, margin_m)| {
        dive_angle > 0.0
            && x.altitude_m
                - pullout_altitude_loss_m(x.velocity_ned_m_s.norm(), dive_angle, n_max, delay_s)
                < margin_m
    });
    let low_speed = n_max < rec.lowspeed_nmax_g || (rec.use_mach_min && x.mach < x.limits.mach_min);

    let mut set;
    if dive_table || floor || pullout {
        set = dive_recovery_set(path, n_max, rho_s, &x.present, rec);
    } else if low_speed {
        set = TrialSet::new(TrialClass::LowSpeedRecovery, rho_s);
        let climbing = path.path_rad > 0.0;
        let straight = Trial::straight(path, x.body_roll_rad.abs() > core::f64::consts::FRAC_PI_2);
        // Skyward's default (`lowspeed_set = "recover"`): climbing, only the nose-lowering
        // turn; the spec's set also offers straight flight, which the cell values tend to
        // prefer, so the climb goes on until the data's envelope ends.
        if !climbing || rec.lowspeed_set == LowSpeedSet::Spec {
            set.push_unique(straight);
        }
        if climbing {
            let n_half = (core::f64::consts::PI / c.plane_increment_rad).round() as i32;
            let n = if rec.lowspeed_set == LowSpeedSet::Spec {
                n_max.min(1.1 * ct.abs() + 0.1)
            } else {
                n_max
            };
            set.push_unique(recovery_turn(
                path,
                &x.present,
                core::f64::consts::PI,
                n_half,
                n,
                rec,
            ));
        }
    } else {
        set = standard_set(x, c, rho_s);
    }

    if let Some(b) = x.blackout {
        for t in set.trials[..set.len].iter_mut() {
            if t.kind == TrialKind::Turn
                && b.level + blackout_rate_per_s(t.load_factor) * b.decision_interval_s
                    > LIMIT_LEVEL
            {
                t.load_factor = t.load_factor.min(LIMITED_LOAD_FACTOR);
            }
        }
    }
    // Recovery trials take the exact test: the printed one is conservative for planes with the
    // concave side down and would drop the nose-lowering pull that gravity helps (§12 item 25).
    let test = if set.class == TrialClass::Standard {
        c.feasibility
    } else {
        FeasibilityTest::Exact
    };
    set.retain(|t| feasible(t, path, test));
    if set.len == 0 {
        set.push_unique(Trial::straight(
            path,
            x.body_roll_rad.abs() > core::f64::consts::FRAC_PI_2,
        ));
    }
    set.priority = set.trials().iter().position(|t| t.intercept).unwrap_or(0);
    set
}

/// The standard set (spec §5.4 `[DESIGN PROPOSAL]`, the structure of Figure 13).
fn standard_set(x: &TrialInputs, c: &TacticsConfig, rho_s: f64) -> TrialSet {
    let path = &x.path;
    let n_max = x.limits.n_max;
    let drho = c.plane_increment_rad;
    let n_half = (core::f64::consts::PI / drho).round() as i32;
    let disc = |n: i32| -> (f64, i32) {
        let n = wrap_increments(n, n_half);
        (f64::from(n) * drho, n)
    };
    let rho_cur = match x.present {
        PresentManeuver::StraightUpright => 0.0,
        PresentManeuver::StraightInverted => core::f64::consts::PI,
        PresentManeuver::Turn { normal_ned } => plane_roll_rad(path, &normal_ned),
    };
    let n_cur = nearest_plane(rho_cur, drho).increments;
    let n_s = nearest_plane(rho_s, drho).increments;
    // Away from the opponent's plane, measured the short way round. When both round to the
    // same discrete plane (or to opposite ones) the spec takes +1; Skyward takes the side of
    // the continuous present plane relative to ρ_s (then away from ρ = 0), which keeps the
    // logic mirror-symmetric (spec §9.3; README "AML tactics settings").
    let diff = wrap_increments(n_cur - n_s, n_half);
    let s = if diff != 0 && diff != n_half {
        diff.signum()
    } else {
        let d = crate::geometry::wrap_half_open_pi(rho_cur - rho_s);
        let d = if diff == n_half { -d } else { d };
        if d > 0.0 || (d == 0.0 && n_cur >= 0) {
            1
        } else {
            -1
        }
    };

    let mut set = TrialSet::new(TrialClass::Standard, rho_s);
    set.push_unique(Trial::turn(
        path,
        rho_cur,
        n_cur,
        x.first_trial_ratio * n_max,
    ));
    let (r2, k2) = disc(n_cur);
    set.push_unique(Trial::turn(path, r2, k2, n_max));
    let (r3, k3) = disc(n_cur + s);
    set.push_unique(Trial::turn(path, r3, k3, n_max));
    if c.standard_set == StandardSet::Symmetric {
        let (r3b, k3b) = disc(n_cur - s);
        set.push_unique(Trial::turn(path, r3b, k3b, n_max));
    }
    set.push_unique(Trial::straight(
        path,
        x.body_roll_rad.abs() > core::f64::consts::FRAC_PI_2,
    ));
    let (r5, k5) = disc(n_s);
    set.push_unique(Trial::turn(path, r5, k5, n_max));

    let deviation = angle_between_rad(&x.velocity_ned_m_s, &x.to_opponent_ned_m);
    if deviation < c.intercept_max_deviation_rad {
        let load = intercept_load(path, rho_s, x.velocity_ned_m_s.norm(), &x.to_opponent_ned_m);
        let accepted = match c.intercept_accept {
            InterceptAccept::NInt => load.n_int <= n_max,
            InterceptAccept::NReq => load.n_req <= n_max,
        };
        if accepted {
            let mut t = Trial::turn(path, r5, k5, load.n_int.min(n_max));
            t.intercept = true;
            set.push_unique(t);
        }
    }
    set
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn increments_wrap_into_the_half_open_circle() {
        assert_eq!(wrap_increments(18, 18), 18);
        assert_eq!(wrap_increments(-18, 18), 18);
        assert_eq!(wrap_increments(19, 18), -17);
        assert_eq!(wrap_increments(-19, 18), 17);
        assert_eq!(wrap_increments(0, 18), 0);
    }

    fn inputs(path_deg: f64, n_max: f64) -> TrialInputs {
        let path = PathAngles {
            heading_rad: 0.3,
            path_rad: path_deg.to_radians(),
        };
        TrialInputs {
            velocity_ned_m_s: path.plane_dcm(0.0).transpose() * Vector3::new(150.0, 0.0, 0.0),
            path,
            body_roll_rad: 0.0,
            present: PresentManeuver::StraightUpright,
            to_opponent_ned_m: Vector3::new(3000.0, 1000.0, 0.0),
            limits: AircraftLimits {
                n_max,
                n_sustained: 1.0,
                dive_recovery_rad: Some(30f64.to_radians()),
                mach_min: 0.2,
            },
            mach: 0.5,
            altitude_m: 5000.0,
            first_trial_ratio: 0.4,
            blackout: None,
        }
    }

    #[test]
    fn recoveries_take_priority_over_the_standard_set() {
        let c = TacticsConfig::default();
        // Diving 35° > RECANG 30°: the single pull-up at n_max in the plane ρ = 0.
        let set = set_up_trials(&inputs(-35.0, 6.0), &c);
        assert_eq!(set.class, TrialClass::DiveRecovery);
        assert_eq!(set.trials().len(), 1);
        assert_eq!(
            (set.trials()[0].rho_rad, set.trials()[0].load_factor),
            (0.0, 6.0)
        );
        // Climbing 60° with n_max 0.4 < cos 60°: only the nose-lowering turn, kept by the
        // exact test although n < |cos θ_m|.
        let set = set_up_trials(&inputs(60.0, 0.4), &c);
        assert_eq!(set.class, TrialClass::LowSpeedRecovery);
        assert_eq!(set.trials().len(), 1);
        let t = set.trials()[0];
        assert!((t.rho_rad - core::f64::consts::PI).abs() < 1e-12 && t.load_factor == 0.4);
        // Level at low speed: straight flight.
        let set = set_up_trials(&inputs(0.0, 1.5), &c);
        assert_eq!(set.trials()[0].kind, TrialKind::StraightUpright);
        assert_eq!(set.trials().len(), 1);
    }

    #[test]
    fn recoveries_keep_the_present_plane_only_on_a_steep_path() {
        let c = TacticsConfig::default();
        assert_eq!(c.recovery.steep_path_rad, 80f64.to_radians());
        // The present turn: a plane 120° round from the pull-up plane.
        let present = |x: &TrialInputs| PresentManeuver::Turn {
            normal_ned: plane_normal(&x.path, 120f64.to_radians()),
        };
        // Diving 85° (steeper than 80°): the dive recovery keeps that plane, held, at n_max.
        let mut x = inputs(-85.0, 6.0);
        x.present = present(&x);
        let set = set_up_trials(&x, &c);
        assert_eq!(set.class, TrialClass::DiveRecovery);
        let t = set.trials()[0];
        let PresentManeuver::Turn { normal_ned } = x.present else {
            unreachable!()
        };
        assert!(t.held && t.normal_ned == normal_ned && t.load_factor == 6.0);
        assert!(
            (t.rho_rad - 120f64.to_radians()).abs() < 1e-9,
            "{}",
            t.rho_rad
        );
        // Diving 60°: the spec's pull-up plane ρ = 0 afresh (RECANG 30° < 60°).
        let mut x = inputs(-60.0, 6.0);
        x.present = present(&x);
        let t = set_up_trials(&x, &c).trials()[0];
        assert!(!t.held && t.rho_rad == 0.0);
        assert!((t.normal_ned - plane_normal(&x.path, 0.0)).norm() < 1e-15);
        // Climbing 85° at n_max 0.4: the low-speed recovery keeps the plane too.
        let mut x = inputs(85.0, 0.4);
        x.present = present(&x);
        let set = set_up_trials(&x, &c);
        assert_eq!(set.class, TrialClass::LowSpeedRecovery);
        assert!(set.trials()[0].held);
        // A straight present maneuver has no plane to keep.
        let x = inputs(-85.0, 6.0);
        assert!(!set_up_trials(&x, &c).trials()[0].held);
        // steep_path_deg = 90: never kept.
        let mut never = c;
        never.recovery.steep_path_rad = core::f64::consts::FRAC_PI_2;
        let mut x = inputs(-85.0, 6.0);
        x.present = present(&x);
        assert!(!set_up_trials(&x, &never).trials()[0].held);
    }

    #[test]
    fn blackout_check_reduces_trials_that_would_black_out() {
        let mut x = inputs(0.0, 9.0);
        x.blackout = Some(BlackoutCheck {
            level: 75.0,
            decision_interval_s: 1.0,
        });
        let set = set_up_trials(&x, &TacticsConfig::default());
        for t in set.trials() {
            // 9 g: K̇ ≈ 9.6/s → 75 + 9.6 > 80 → 4.99 g; the 0.4·9 = 3.6 g trial is kept.
            assert!(t.kind != TrialKind::Turn || t.load_factor <= 4.99 || t.load_factor == 3.6);
        }
        assert!(set.trials().iter().any(|t| t.load_factor == 4.99));
    }

    #[test]
    fn printed_feasibility_is_n_at_least_cos_theta() {
        let path = PathAngles {
            heading_rad: 0.0,
            path_rad: 0.5,
        };
        let mut t = Trial::turn(&path, 2.0, 0, 0.5f64.cos() - 1e-9);
        assert!(!feasible(&t, &path, FeasibilityTest::Printed));
        t.load_factor = 0.5f64.cos();
        assert!(feasible(&t, &path, FeasibilityTest::Printed));
        // The exact test accepts a plane with the concave side down at lower n.
        let down = Trial::turn(&path, core::f64::consts::PI, 0, 0.2);
        assert!(!feasible(&down, &path, FeasibilityTest::Printed));
        assert!(feasible(&down, &path, FeasibilityTest::Exact));
    }
}
