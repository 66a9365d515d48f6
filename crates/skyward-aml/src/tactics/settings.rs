//! Tactics settings: the engagement file's `[*.tactics]`, `[*.questions]` and `[*.recovery]`
//! tables (spec aml-combat §7.3) with the spec's values as defaults, validated all at once, and
//! their SI form [`TacticsConfig`].
//!
//! Field names are the spec's (§7.3), imperial with the unit in the name as the spec writes
//! them (`r_des_ft`, `close_max_fps`, `losrate_lim_dps`). Every threshold the report leaves to
//! its missing Volume I is a field here (spec `[DESIGN PROPOSAL]`s, README "AML tactics
//! settings"); two points the spec's review left open are fields too: the first trial
//! maneuver's load-factor range (`first_trial_lf_ratio`) and, in the runner's `[run]`, the
//! integration step.

use super::radify::{RadifyCode, RadifySet};
use super::statet::QUESTION_COUNT;
use super::thrtl::Throttle;
use crate::command::ManeuverCommand;
use crate::geometry::plane_increment_rad;
use serde::{Deserialize, Serialize};
use skyward_core::units::M_PER_FT;
use skyward_data::{check, Range, Validate, ValidationReport};

/// The maneuver flown from the start until the first decision (tactical card item 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialManeuver {
    /// Straight upright flight (legacy 1.0).
    #[default]
    StraightUpright,
    /// Straight inverted flight (legacy −1.0).
    StraightInverted,
    /// Turn in the plane `initial_rho_deg` at `initial_load_factor_ratio`·n_max (legacy 0.0).
    Turn,
}

/// Throttle until THRTL first runs, as written in the file (`"idle"`, `"mil"`, `"ab"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum InitialThrottle {
    /// Idle (legacy 0.0).
    #[serde(rename = "idle")]
    Idle,
    /// Military (legacy 1.0).
    #[serde(rename = "mil")]
    Military,
    /// Afterburner (legacy 2.0).
    #[default]
    #[serde(rename = "ab")]
    Afterburner,
}

impl InitialThrottle {
    /// The throttle.
    pub fn throttle(self) -> Throttle {
        match self {
            Self::Idle => Throttle::Idle,
            Self::Military => Throttle::Military,
            Self::Afterburner => Throttle::Afterburner,
        }
    }
}

/// Spacing ΔT of the three opponent samples EXTRT fits (spec §1.3, §4.4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ExtrapolationSpacing {
    /// A fixed spacing, s.
    Seconds(f64),
    /// `"prediction_time"`: ΔT = the (randomised) prediction time of the decision (default).
    Named(SpacingName),
}

/// The named spacing of [`ExtrapolationSpacing`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpacingName {
    /// ΔT = T_p.
    PredictionTime,
}

impl Default for ExtrapolationSpacing {
    fn default() -> Self {
        Self::Named(SpacingName::PredictionTime)
    }
}

/// Which standard trial set TRYNXT builds (spec §5.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StandardSet {
    /// The six trials of Figure 13 (one neighbour plane, away from the opponent's).
    #[default]
    Sample6,
    /// Both neighbour planes `N_cur ± 1` (seven trials).
    Symmetric,
}

/// Which load factor of the intercept trial is compared with n_max (spec §12 item 24).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InterceptAccept {
    /// Add the trial iff `n_int = 1.1·n_req + 0.1 ≤ n_max` (spec recommendation).
    #[default]
    NInt,
    /// Add it iff `n_req ≤ n_max` (then fly `min(n_int, n_max)`).
    NReq,
}

/// The feasibility test of turn trials (spec §4.22, §12 item 25).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FeasibilityTest {
    /// As printed: `n ≥ |cos θ_m|`.
    #[default]
    Printed,
    /// Exact: lift can hold the plane and still bend the path, `√(n² − d̄23²) > d̄33`.
    Exact,
}

/// The low-speed recovery set (spec §5.4 `[DESIGN PROPOSAL]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LowSpeedSet {
    /// Climbing: only the nose-lowering turn (ρ = 180°); otherwise straight flight (default).
    #[default]
    Recover,
    /// The spec's set: straight flight and, climbing, the nose-lowering turn, chosen by value.
    Spec,
}

/// `[*.tactics]`: initial maneuver, decision timing, planes, weights and the trial options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TacticsTable {
    /// Maneuver until the first decision.
    pub initial_maneuver: InitialManeuver,
    /// Plane rotation of an initial turn, deg.
    pub initial_rho_deg: f64,
    /// Load-factor ratio n/n_max of an initial turn (straight flight sets its own).
    pub initial_load_factor_ratio: f64,
    /// Throttle until THRTL first runs.
    pub initial_throttle: InitialThrottle,
    /// Nominal decision interval DTPR, s (randomised ×U(0.8, 1.2) by DTPR).
    pub decision_interval_s: f64,
    /// Nominal prediction time TIMEP, s (randomised ×U(0.8, 1.2) by TIMEP; sample 3.0 s).
    pub prediction_time_s: f64,
    /// EXTRT sample spacing: `"prediction_time"` or seconds.
    pub extrapolation_dt_s: ExtrapolationSpacing,
    /// Plane resolution N: Δρ = 90°/(N + 1) (sample N = 8, Δρ = 10°).
    pub rho_resolution_n: u32,
    /// The 15 question weights (Figure 12/13 sample: all 1).
    pub weights: [f64; QUESTION_COUNT],
    /// `"sample6"` or `"symmetric"` (spec §5.4).
    pub standard_set: StandardSet,
    /// RADIFY code families enabled (Table I); the engagement's `randomize = false` overrides.
    pub randomized: Vec<RadifyCode>,
    /// Load-factor ratio range [lower, upper] of the first trial T1 (GLEVL): `[0.25, 0.5]`
    /// fits the sample (0.432), `[0.125, 0.25]` is the literal reading of Table I note 3.
    /// Randomised uniformly in the range; the upper end is the nominal (randomisation off).
    pub first_trial_lf_ratio: [f64; 2],
    /// `"n_int"` (default) or `"n_req"` compared with n_max for the intercept trial.
    pub intercept_accept: InterceptAccept,
    /// Intercept trial only when the own deviation angle is below this, deg (source: 90°).
    pub intercept_max_deviation_deg: f64,
    /// `"printed"` (default) or `"exact"` feasibility test.
    pub feasibility: FeasibilityTest,
    /// Keep idle while the opponent stays ahead within 5000 ft once THRTL chose idle (spec
    /// §4.21 option; default off = the literal rule).
    pub throttle_latch: bool,
}

impl Default for TacticsTable {
    fn default() -> Self {
        Self {
            initial_maneuver: InitialManeuver::default(),
            initial_rho_deg: 0.0,
            initial_load_factor_ratio: 0.5,
            initial_throttle: InitialThrottle::Afterburner,
            decision_interval_s: 1.0,
            prediction_time_s: 3.0,
            extrapolation_dt_s: ExtrapolationSpacing::default(),
            rho_resolution_n: 8,
            weights: [1.0; QUESTION_COUNT],
            standard_set: StandardSet::default(),
            randomized: RadifyCode::ALL.to_vec(),
            first_trial_lf_ratio: [0.25, 0.5],
            intercept_accept: InterceptAccept::default(),
            intercept_max_deviation_deg: 90.0,
            feasibility: FeasibilityTest::default(),
            throttle_latch: false,
        }
    }
}

impl TacticsTable {
    /// The command flown from the start until the first decision is installed (tactical card
    /// items 1–3): straight upright/inverted, or a turn in the plane `initial_rho_deg` about the
    /// initial velocity at `initial_load_factor_ratio`, at `initial_throttle`; serial 0. A turn
    /// with a zero velocity falls back to straight upright flight.
    pub fn initial_command(&self, velocity_ned_m_s: &nalgebra::Vector3<f64>) -> ManeuverCommand {
        let throttle = self.initial_throttle.throttle();
        match self.initial_maneuver {
            InitialManeuver::StraightUpright => ManeuverCommand::straight(true, throttle),
            InitialManeuver::StraightInverted => ManeuverCommand::straight(false, throttle),
            InitialManeuver::Turn => ManeuverCommand::turn(
                velocity_ned_m_s,
                self.initial_rho_deg.to_radians(),
                self.initial_load_factor_ratio,
                throttle,
            )
            .unwrap_or_else(|| ManeuverCommand::straight(true, throttle)),
        }
    }
}

/// `[*.questions]`: the thresholds of the 15 state questions (spec §6, all
/// `[DESIGN PROPOSAL – not in source]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QuestionsTable {
    /// Q3/Q4 visibility limit on the nose-referenced LOS, deg (135).
    pub vis_max_deg: f64,
    /// Q7/Q8 cone on the deviation angle, deg (60).
    pub cone_deg: f64,
    /// Q9 desired range, ft (3000).
    pub r_des_ft: f64,
    /// Q9 largest favourable closure rate, ft/s (300).
    pub close_max_fps: f64,
    /// Q10/Q12 look-ahead for staying in the envelope, s (2).
    pub t_stay_s: f64,
    /// Q13 deviation-angle limit, deg (30).
    pub los_lim_deg: f64,
    /// Q14 deviation-rate limit, deg/s (10).
    pub losrate_lim_dps: f64,
    /// Q15 energy advantage threshold, ft (500).
    pub de_min_ft: f64,
}

impl Default for QuestionsTable {
    fn default() -> Self {
        Self {
            vis_max_deg: 135.0,
            cone_deg: 60.0,
            r_des_ft: 3000.0,
            close_max_fps: 300.0,
            t_stay_s: 2.0,
            los_lim_deg: 30.0,
            losrate_lim_dps: 10.0,
            de_min_ft: 500.0,
        }
    }
}

/// `[*.recovery]`: dive and low-speed recovery triggers (spec §5.4 `[DESIGN PROPOSAL]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RecoveryTable {
    /// Low-speed recovery when n_max(M, H) falls below this, g (2.0).
    pub lowspeed_nmax_g: f64,
    /// Also trigger low-speed recovery below the minimum Mach table F4MMI(H).
    pub use_mach_min: bool,
    /// Dive recovery also whenever descending below this altitude, ft (0 = no floor).
    pub min_altitude_ft: f64,
    /// RECANG applies up to this altitude, ft ("no limit above 45,000 ft").
    pub dive_recovery_ceiling_ft: f64,
    /// `"recover"` (default) or `"spec"` low-speed recovery set.
    pub lowspeed_set: LowSpeedSet,
    /// Also start the dive recovery when a pull-out at n_max begun after `pullout_delay_s`
    /// would bottom out below `pullout_margin_ft` (Skyward's addition; `false` = RECANG only).
    pub pullout_check: bool,
    /// Delay before the pull-out bites (pipeline and roll to the pull-up plane), s.
    pub pullout_delay_s: f64,
    /// Lowest acceptable bottom of the pull-out, ft above the ground.
    pub pullout_margin_ft: f64,
    /// On a path steeper than this, |θ_m| ≥ it, the recoveries keep the present turn's plane
    /// instead of commanding ρ = 0 (dive) or ρ = 180° (low speed) afresh, deg; 90 = never
    /// (Skyward's choice, README "AML tactics settings").
    pub steep_path_deg: f64,
}

impl Default for RecoveryTable {
    fn default() -> Self {
        Self {
            lowspeed_nmax_g: 2.0,
            use_mach_min: false,
            min_altitude_ft: 0.0,
            dive_recovery_ceiling_ft: 45_000.0,
            lowspeed_set: LowSpeedSet::Recover,
            pullout_check: true,
            pullout_delay_s: 2.0,
            pullout_margin_ft: 1000.0,
            steep_path_deg: 80.0,
        }
    }
}

/// The three tables of one aircraft's tactics, as the runner deserialises them.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TacticsSettings {
    /// `[*.tactics]`.
    pub tactics: TacticsTable,
    /// `[*.questions]`.
    pub questions: QuestionsTable,
    /// `[*.recovery]`.
    pub recovery: RecoveryTable,
}

const DECISION_INTERVAL_S: Range = Range::new(0.05, 60.0, "s");
const PREDICTION_TIME_S: Range = Range::new(0.1, 30.0, "s");
const ANGLE_DEG: Range = Range::new(0.0, 180.0, "deg");
const RHO_DEG: Range = Range::new(-180.0, 180.0, "deg");
const UNIT_RATIO: Range = Range::new(0.0, 1.0, "");
const DISTANCE_FT: Range = Range::new(0.0, 1.0e6, "ft");
const SPEED_FPS: Range = Range::new(0.0, 1.0e4, "ft/s");
const RATE_DPS: Range = Range::new(0.0, 1.0e3, "deg/s");
const LOAD_FACTOR_G: Range = Range::new(0.0, 20.0, "g");
const ALTITUDE_FT: Range = Range::new(0.0, 100_000.0, "ft");
const WEIGHT: Range = Range::new(-1.0e6, 1.0e6, "");

impl Validate for TacticsTable {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.initial_rho_deg, &RHO_DEG);
        check!(r, within, self.initial_load_factor_ratio, &UNIT_RATIO);
        check!(r, within, self.decision_interval_s, &DECISION_INTERVAL_S);
        check!(r, within, self.prediction_time_s, &PREDICTION_TIME_S);
        if let ExtrapolationSpacing::Seconds(s) = self.extrapolation_dt_s {
            r.within("extrapolation_dt_s", s, &PREDICTION_TIME_S);
        }
        if self.rho_resolution_n > 89 {
            r.push(
                "rho_resolution_n",
                "an integer in [0, 89] (Δρ = 90°/(N + 1) ≥ 1°)",
                self.rho_resolution_n.to_string(),
            );
        }
        for (i, w) in self.weights.iter().enumerate() {
            r.within(&format!("weights[{i}]"), *w, &WEIGHT);
        }
        let [lo, hi] = self.first_trial_lf_ratio;
        r.within("first_trial_lf_ratio[0]", lo, &UNIT_RATIO);
        r.within("first_trial_lf_ratio[1]", hi, &UNIT_RATIO);
        if lo > hi {
            r.push(
                "first_trial_lf_ratio",
                "[lower, upper] with lower ≤ upper",
                format!("[{lo}, {hi}]"),
            );
        }
        check!(r, within, self.intercept_max_deviation_deg, &ANGLE_DEG);
    }
}

impl Validate for QuestionsTable {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.vis_max_deg, &ANGLE_DEG);
        check!(r, within, self.cone_deg, &ANGLE_DEG);
        check!(r, within, self.r_des_ft, &DISTANCE_FT);
        check!(r, within, self.close_max_fps, &SPEED_FPS);
        check!(r, within, self.t_stay_s, &PREDICTION_TIME_S);
        check!(r, within, self.los_lim_deg, &ANGLE_DEG);
        check!(r, within, self.losrate_lim_dps, &RATE_DPS);
        r.within(
            "de_min_ft",
            self.de_min_ft,
            &Range::new(-1.0e5, 1.0e5, "ft"),
        );
    }
}

impl Validate for RecoveryTable {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.lowspeed_nmax_g, &LOAD_FACTOR_G);
        check!(r, within, self.min_altitude_ft, &ALTITUDE_FT);
        check!(r, within, self.dive_recovery_ceiling_ft, &ALTITUDE_FT);
        check!(r, within, self.pullout_delay_s, &Range::new(0.0, 30.0, "s"));
        check!(r, within, self.pullout_margin_ft, &ALTITUDE_FT);
        check!(
            r,
            within,
            self.steep_path_deg,
            &Range::new(45.0, 90.0, "deg")
        );
    }
}

impl Validate for TacticsSettings {
    fn validate(&self, r: &mut ValidationReport) {
        r.check("tactics", &self.tactics);
        r.check("questions", &self.questions);
        r.check("recovery", &self.recovery);
    }
}

/// The question thresholds in SI (spec §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuestionThresholds {
    /// Q3/Q4 visibility limit on μ, rad.
    pub vis_max_rad: f64,
    /// Q7/Q8 deviation cone, rad.
    pub cone_rad: f64,
    /// Q9 desired range, m.
    pub r_des_m: f64,
    /// Q9 largest favourable closure rate, m/s.
    pub close_max_m_s: f64,
    /// Q10/Q12 look-ahead, s.
    pub t_stay_s: f64,
    /// Q13 deviation limit, rad.
    pub los_lim_rad: f64,
    /// Q14 deviation-rate limit, rad/s.
    pub losrate_lim_rad_s: f64,
    /// Q15 energy-height threshold, m.
    pub de_min_m: f64,
}

impl Default for QuestionThresholds {
    fn default() -> Self {
        QuestionsTable::default().to_si()
    }
}

impl QuestionsTable {
    /// The SI thresholds.
    pub fn to_si(&self) -> QuestionThresholds {
        QuestionThresholds {
            vis_max_rad: self.vis_max_deg.to_radians(),
            cone_rad: self.cone_deg.to_radians(),
            r_des_m: self.r_des_ft * M_PER_FT,
            close_max_m_s: self.close_max_fps * M_PER_FT,
            t_stay_s: self.t_stay_s,
            los_lim_rad: self.los_lim_deg.to_radians(),
            losrate_lim_rad_s: self.losrate_lim_dps.to_radians(),
            de_min_m: self.de_min_ft * M_PER_FT,
        }
    }
}

/// The recovery triggers in SI (spec §5.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecoveryConfig {
    /// Low-speed recovery below this n_max, g.
    pub lowspeed_nmax_g: f64,
    /// Also below F4MMI(H).
    pub use_mach_min: bool,
    /// Floor altitude for dive recovery, m (0 = none).
    pub min_altitude_m: f64,
    /// RECANG ceiling, m.
    pub dive_recovery_ceiling_m: f64,
    /// Low-speed recovery set.
    pub lowspeed_set: LowSpeedSet,
    /// Pull-out check on, with its delay (s) and margin (m).
    pub pullout: Option<(f64, f64)>,
    /// |θ_m| beyond which the recoveries keep the present turn's plane, rad.
    pub steep_path_rad: f64,
}

/// One aircraft's tactics in SI, built once from [`TacticsSettings`] (spec §5, §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TacticsConfig {
    /// Nominal decision interval, s.
    pub decision_interval_s: f64,
    /// Nominal prediction time, s.
    pub prediction_time_s: f64,
    /// EXTRT spacing, s; `None` = the decision's prediction time.
    pub extrapolation_dt_s: Option<f64>,
    /// Plane increment Δρ, rad.
    pub plane_increment_rad: f64,
    /// Question weights.
    pub weights: [f64; QUESTION_COUNT],
    /// Standard trial set.
    pub standard_set: StandardSet,
    /// Enabled RADIFY codes.
    pub randomized: RadifySet,
    /// First trial's load-factor ratio range (lower, upper); upper = nominal.
    pub first_trial_lf_ratio: (f64, f64),
    /// Intercept acceptance rule.
    pub intercept_accept: InterceptAccept,
    /// Intercept only below this own deviation angle, rad.
    pub intercept_max_deviation_rad: f64,
    /// Feasibility test.
    pub feasibility: FeasibilityTest,
    /// THRTL idle latch.
    pub throttle_latch: bool,
    /// Question thresholds.
    pub questions: QuestionThresholds,
    /// Recovery triggers.
    pub recovery: RecoveryConfig,
}

impl Default for TacticsConfig {
    fn default() -> Self {
        TacticsSettings::default().to_si()
    }
}

impl TacticsSettings {
    /// The SI configuration (call after validation; the values are used as they are).
    pub fn to_si(&self) -> TacticsConfig {
        let t = &self.tactics;
        let r = &self.recovery;
        TacticsConfig {
            decision_interval_s: t.decision_interval_s,
            prediction_time_s: t.prediction_time_s,
            extrapolation_dt_s: match t.extrapolation_dt_s {
                ExtrapolationSpacing::Seconds(s) => Some(s),
                ExtrapolationSpacing::Named(SpacingName::PredictionTime) => None,
            },
            plane_increment_rad: plane_increment_rad(t.rho_resolution_n),
            weights: t.weights,
            standard_set: t.standard_set,
            randomized: RadifySet::from_codes(&t.randomized),
            first_trial_lf_ratio: (t.first_trial_lf_ratio[0], t.first_trial_lf_ratio[1]),
            intercept_accept: t.intercept_accept,
            intercept_max_deviation_rad: t.intercept_max_deviation_deg.to_radians(),
            feasibility: t.feasibility,
            throttle_latch: t.throttle_latch,
            questions: self.questions.to_si(),
            recovery: RecoveryConfig {
                lowspeed_nmax_g: r.lowspeed_nmax_g,
                use_mach_min: r.use_mach_min,
                min_altitude_m: r.min_altitude_ft * M_PER_FT,
                dive_recovery_ceiling_m: r.dive_recovery_ceiling_ft * M_PER_FT,
                lowspeed_set: r.lowspeed_set,
                pullout: r
                    .pullout_check
                    .then_some((r.pullout_delay_s, r.pullout_margin_ft * M_PER_FT)),
                steep_path_rad: r.steep_path_deg.to_radians(),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::parse_toml;

    #[test]
    fn empty_tables_give_the_spec_defaults() {
        let s: TacticsSettings = parse_toml("", "t.toml").unwrap();
        assert_eq!(s, TacticsSettings::default());
        let c = s.to_si();
        assert!((c.plane_increment_rad.to_degrees() - 10.0).abs() < 1e-12);
        assert_eq!(c.prediction_time_s, 3.0);
        assert_eq!(c.extrapolation_dt_s, None);
        assert_eq!(c.first_trial_lf_ratio, (0.25, 0.5));
        assert!((c.questions.r_des_m - 914.4).abs() < 1e-12);
        assert!((c.questions.close_max_m_s - 91.44).abs() < 1e-12);
        assert_eq!(c.randomized, RadifySet::ALL);
    }

    #[test]
    fn spec_layout_parses_and_literal_range_is_an_option() {
        let text = r#"
[tactics]
initial_maneuver = "turn"
initial_rho_deg = 90.0
initial_throttle = "mil"
extrapolation_dt_s = 1.5
rho_resolution_n = 5
weights = [2,1,1,1,1,1,1,1,1,1,1,1,1,1,1]
standard_set = "symmetric"
randomized = ["DTPR", "RANG"]
first_trial_lf_ratio = [0.125, 0.25]
[questions]
r_des_ft = 2500.0
[recovery]
use_mach_min = true
"#;
        let s: TacticsSettings = parse_toml(text, "t.toml").unwrap();
        let c = s.to_si();
        assert_eq!(c.extrapolation_dt_s, Some(1.5));
        assert!((c.plane_increment_rad.to_degrees() - 15.0).abs() < 1e-12);
        assert_eq!(c.first_trial_lf_ratio, (0.125, 0.25));
        assert_eq!(c.weights[0], 2.0);
        assert!(
            c.randomized.contains(RadifyCode::Dtpr) && !c.randomized.contains(RadifyCode::Glevl)
        );
        assert_eq!(s.tactics.initial_throttle.throttle(), Throttle::Military);
        assert!(c.recovery.use_mach_min);
        // An initial right turn in level flight north: the plane normal points down.
        let cmd = s
            .tactics
            .initial_command(&nalgebra::Vector3::new(200.0, 0.0, 0.0));
        assert_eq!(cmd.kind, crate::command::ManeuverKind::Turn);
        assert!((cmd.plane_normal - nalgebra::Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-12);
        assert_eq!(
            (cmd.load_factor_ratio, cmd.throttle),
            (0.5, Throttle::Military)
        );
    }

    #[test]
    fn unknown_fields_and_bad_values_are_reported_together() {
        let err =
            parse_toml::<TacticsSettings>("[questions]\nvis_max = 3\n", "t.toml").unwrap_err();
        assert!(err.to_string().contains("vis_max"), "{err}");
        let bad = "[tactics]\nprediction_time_s = -1\nrho_resolution_n = 200\nfirst_trial_lf_ratio = [0.5, 0.25]\n[questions]\ncone_deg = 400\n";
        match parse_toml::<TacticsSettings>(bad, "t.toml") {
            Err(skyward_data::DataError::Invalid { report, .. }) => {
                let fields: Vec<_> = report.problems().iter().map(|p| p.field.as_str()).collect();
                assert_eq!(
                    fields,
                    [
                        "tactics.prediction_time_s",
                        "tactics.rho_resolution_n",
                        "tactics.first_trial_lf_ratio",
                        "questions.cone_deg"
                    ]
                );
            }
            other => panic!("expected Invalid, got {other:?}"),
        }
    }
}
