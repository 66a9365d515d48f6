//! The report's three printouts (seed 002 Figures 11–13, spec §8) as typed rows and their text.
//!
//! * [`AircraftData`] — Figure 11 (PRNTAC): one column per aircraft;
//! * [`TacticalSituation`] — Figure 12 (PRCELL): the geometry, the accumulated times and the
//!   15 answers of both aircraft, cell number and value;
//! * [`TrialTable`] — Figure 13 (REACT): one decision's trial maneuvers and the choice.
//!
//! The rows hold the printout's own units (knots, ft, ft/s, deg, lb): they are the boundary
//! where the engagement's SI state is converted, once. The text keeps the report's labels,
//! row order and number formats (two decimals for Mach, speeds in knots, angles, rates, load
//! factors and energies; one for positions, ft/s velocities and forces; four for the
//! accumulated times); the original column spacing is not recoverable from the transcription
//! (spec §8.3), so Figures 11 and 12 use fixed-width columns, and Figure 13 the spacing of
//! spec §8.3.

use std::fmt::Write as _;

use serde::Serialize;
use skyward_data::format::fixed;

/// The 15 state questions as the report prints them (Figure 12, spec §6): the tactics' own
/// table, so the printout and the questions cannot drift apart.
pub use skyward_aml::tactics::statet::QUESTION_NAMES;

/// Width of the label column of Figures 11 and 12.
const LABEL_WIDTH: usize = 40;
/// Width of the unit column.
const UNIT_WIDTH: usize = 10;
/// Width of each aircraft's value column.
const VALUE_WIDTH: usize = 16;

/// One aircraft's column of Figure 11 (units in the names; spec §8.1 gives each definition).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[allow(missing_docs)] // each field is the Figure 11 row of the same name, unit in the name
pub struct AircraftData {
    pub mach: f64,
    pub tas_kt: f64,
    /// INDICATED AIR SPEED: equivalent airspeed (spec §8.1, inferred from the sample).
    pub ias_kt: f64,
    pub alpha_deg: f64,
    pub sideslip_deg: f64,
    /// Commanded load factor.
    pub load_factor_g: f64,
    pub theta_deg: f64,
    pub phi_deg: f64,
    pub psi_deg: f64,
    pub xe_ft: f64,
    pub ye_ft: f64,
    pub altitude_ft: f64,
    pub xe_dot_fps: f64,
    pub ye_dot_fps: f64,
    pub alt_dot_fps: f64,
    pub velocity_fps: f64,
    pub p_dps: f64,
    pub q_dps: f64,
    pub r_dps: f64,
    pub u_fps: f64,
    pub v_fps: f64,
    pub w_fps: f64,
    pub n_max_g: f64,
    pub n_sustained_g: f64,
    /// 0 idle, 1 military, 2 afterburner.
    pub throttle: f64,
    /// Total thrust (all engines), lb.
    pub thrust_lb: f64,
    pub lift_lb: f64,
    pub drag_lb: f64,
    /// `n_cmd·W/(q̄ S)`.
    pub cl: f64,
    /// Specific energy `H + V²/2g`, ft (printed /1000).
    pub energy_ft: f64,
    /// `V (T − D)/W`, ft/s.
    pub energy_rate_fps: f64,
}

/// Figure 11 for both aircraft at `time_s`: the text, one line per row.
pub fn aircraft_data_text(time_s: f64, ids: [&str; 2], data: [&AircraftData; 2]) -> String {
    type Row = (&'static str, &'static str, usize, fn(&AircraftData) -> f64);
    const ROWS: [Row; 31] = [
        ("MACH", "", 2, |d| d.mach),
        ("TRUE AIR SPEED", "KNOTS", 2, |d| d.tas_kt),
        ("INDICATED AIR SPEED", "KNOTS", 2, |d| d.ias_kt),
        ("ANGLE OF ATTACK", "DEG", 2, |d| d.alpha_deg),
        ("SIDESLIP ANGLE", "DEG", 2, |d| d.sideslip_deg),
        ("LOAD FACTOR", "G", 2, |d| d.load_factor_g),
        ("THETA (PITCH)", "DEG", 2, |d| d.theta_deg),
        ("PHI (ROLL)", "DEG", 2, |d| d.phi_deg),
        ("PSI (YAW)", "DEG", 2, |d| d.psi_deg),
        ("XE", "FEET", 1, |d| d.xe_ft),
        ("YE", "FEET", 1, |d| d.ye_ft),
        ("ALTITUDE", "FEET", 1, |d| d.altitude_ft),
        ("XEDOT", "FEET/SEC", 1, |d| d.xe_dot_fps),
        ("YEDOT", "FEET/SEC", 1, |d| d.ye_dot_fps),
        ("ALT DOT", "FEET/SEC", 1, |d| d.alt_dot_fps),
        ("VELOCITY", "FEET/SEC", 1, |d| d.velocity_fps),
        ("P", "DEG/SEC", 2, |d| d.p_dps),
        ("Q", "DEG/SEC", 2, |d| d.q_dps),
        ("R", "DEG/SEC", 2, |d| d.r_dps),
        ("U", "FEET/SEC", 1, |d| d.u_fps),
        ("V", "FEET/SEC", 1, |d| d.v_fps),
        ("W", "FEET/SEC", 1, |d| d.w_fps),
        ("MAX PERMISS. LDFCT.", "G", 2, |d| d.n_max_g),
        ("SUSTAINED LOAD FCT.", "G", 2, |d| d.n_sustained_g),
        ("THROTTLE POSITION", "N/A", 2, |d| d.throttle),
        ("THRUST", "POUNDS", 1, |d| d.thrust_lb),
        ("LIFT", "POUNDS", 1, |d| d.lift_lb),
        ("DRAG", "POUNDS", 1, |d| d.drag_lb),
        ("C SUB L", "N/A", 2, |d| d.cl),
        ("SPEC. ENERGY/1000", "FEET", 2, |d| d.energy_ft / 1000.0),
        ("SPEC. ENERGY RATE", "FEET/SEC", 2, |d| d.energy_rate_fps),
    ];
    let mut s = format!("AIRCRAFT DATA AT TIME = {} SECONDS\n\n", fixed(time_s, 4));
    id_line(&mut s, ids);
    for (label, unit, decimals, value) in ROWS {
        row(
            &mut s,
            label,
            unit,
            [
                fixed(value(data[0]), decimals),
                fixed(value(data[1]), decimals),
            ],
        );
    }
    s
}

fn id_line(s: &mut String, ids: [&str; 2]) {
    row(
        s,
        "AIRCRAFT ID.",
        "",
        [format!("ATTACKER {}", ids[0]), format!("TARGET {}", ids[1])],
    );
}

fn row(s: &mut String, label: &str, unit: &str, values: [String; 2]) {
    let _ = writeln!(
        s,
        "{label:<LABEL_WIDTH$}{unit:<UNIT_WIDTH$}{:>VALUE_WIDTH$}{:>VALUE_WIDTH$}",
        values[0], values[1]
    );
}

/// One aircraft's column of Figure 12 (spec §8.2, §4.17).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SideSituation {
    /// LINE OF SIGHT ANGLE μ (nose-referenced), deg.
    pub los_deg: f64,
    /// AZIMUTH OF LOS in body axes ξ, deg.
    pub azimuth_deg: f64,
    /// ELEVATION OF LOS in body axes η, deg.
    pub elevation_deg: f64,
    /// DEVIATION ANGLE λ (velocity-referenced), deg.
    pub deviation_deg: f64,
    /// DEVIATION ANGLE RATE λ̇, deg/s.
    pub deviation_rate_dps: f64,
    /// ANGLE OFF = 180° − the opponent's LOS, deg.
    pub angle_off_deg: f64,
    /// Accumulated offensive time, s.
    pub offensive_time_s: f64,
    /// Accumulated time in each weapon's envelope, s.
    pub weapon_time_s: [f64; 3],
    /// The 15 answers (1 = yes).
    pub answers: [bool; 15],
    /// Cell number Σ s_i·2^(i−1) (spec §4.20).
    pub cell_number: u32,
    /// Cell value Σ w_i·s_i.
    pub cell_value: f64,
}

/// Figure 12: the range and range rate (one value, printed in the target column) and both
/// aircraft's columns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TacticalSituation {
    /// RANGE, ft.
    pub range_ft: f64,
    /// RANGE RATE (+ opening), ft/s.
    pub range_rate_fps: f64,
    /// Attacker, target.
    pub sides: [SideSituation; 2],
}

/// A cell value as printed: an integer when it is one (all weights 1), else two decimals.
pub fn cell_value_text(value: f64) -> String {
    if value.fract() == 0.0 && value.abs() < 1e9 {
        fixed(value, 0)
    } else {
        fixed(value, 2)
    }
}

/// Figure 12 at `time_s`: the text, one line per row.
pub fn tactical_situation_text(time_s: f64, ids: [&str; 2], t: &TacticalSituation) -> String {
    type Row = (&'static str, &'static str, usize, fn(&SideSituation) -> f64);
    const ANGLES: [Row; 6] = [
        ("LINE OF SIGHT ANGLE (LOS)", "DEG", 2, |d| d.los_deg),
        ("AZIMUTH OF LOS (IN BODY AXES)", "DEG", 2, |d| d.azimuth_deg),
        ("ELEVATION OF LOS (IN BODY AXES)", "DEG", 2, |d| {
            d.elevation_deg
        }),
        ("DEVIATION ANGLE", "DEG", 2, |d| d.deviation_deg),
        ("DEVIATION ANGLE RATE", "DEG/SEC", 2, |d| {
            d.deviation_rate_dps
        }),
        ("ANGLE OFF", "DEG", 2, |d| d.angle_off_deg),
    ];
    let mut s = format!(
        "TACTICAL SITUATION AT TIME = {} SECONDS\n\n",
        fixed(time_s, 4)
    );
    id_line(&mut s, ids);
    row(
        &mut s,
        "RANGE",
        "FEET",
        [String::new(), fixed(t.range_ft, 1)],
    );
    row(
        &mut s,
        "RANGE RATE",
        "FEET/SEC",
        [String::new(), fixed(t.range_rate_fps, 1)],
    );
    let [a, b] = &t.sides;
    for (label, unit, decimals, value) in ANGLES {
        row(
            &mut s,
            label,
            unit,
            [fixed(value(a), decimals), fixed(value(b), decimals)],
        );
    }
    row(
        &mut s,
        "ACCUMULATED OFFENSIVE TIME",
        "SEC",
        [fixed(a.offensive_time_s, 4), fixed(b.offensive_time_s, 4)],
    );
    for k in 0..3 {
        row(
            &mut s,
            &format!("ACCUMULATED TIME FOR WEAPON {}", k + 1),
            "SEC",
            [fixed(a.weapon_time_s[k], 4), fixed(b.weapon_time_s[k], 4)],
        );
    }
    for (i, name) in QUESTION_NAMES.iter().enumerate() {
        row(
            &mut s,
            &format!("{:02} {name}", i + 1),
            "",
            [
                u8::from(a.answers[i]).to_string(),
                u8::from(b.answers[i]).to_string(),
            ],
        );
    }
    row(
        &mut s,
        "CELL NUMBER",
        "",
        [a.cell_number.to_string(), b.cell_number.to_string()],
    );
    row(
        &mut s,
        "CELL VALUE",
        "",
        [cell_value_text(a.cell_value), cell_value_text(b.cell_value)],
    );
    s
}

/// The maneuver type flag ISTRYT of Table II.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum TrialKind {
    /// 1: straight flight upright.
    StraightUpright,
    /// −1: straight flight inverted.
    StraightInverted,
    /// 0: turn in a maneuver plane.
    Turn,
}

impl TrialKind {
    /// The printed flag.
    pub fn flag(self) -> i32 {
        match self {
            TrialKind::StraightUpright => 1,
            TrialKind::StraightInverted => -1,
            TrialKind::Turn => 0,
        }
    }
}

/// One trial maneuver's line pair of Figure 13 (Table II symbols).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrialRow {
    /// ISTRYT.
    pub kind: TrialKind,
    /// ICTRYT: Δρ increments from the unrotated plane.
    pub increments: i32,
    /// G S: trial load factor, g.
    pub load_factor_g: f64,
    /// ROTRYT: plane rotation angle, deg.
    pub rho_deg: f64,
    /// AN1TRT…AN3TRT: the plane's unit normal, earth axes.
    pub normal: [f64; 3],
    /// P SUB S: specific excess power V(T − D)/W, ft/s.
    pub ps_fps: f64,
    /// Predicted range at the end of the trial, ft.
    pub range_ft: f64,
    /// Predicted range rate, ft/s.
    pub range_rate_fps: f64,
    /// The 15 answers.
    pub answers: [bool; 15],
    /// STATE NO.
    pub cell_number: u32,
    /// STATE VALUE.
    pub cell_value: f64,
}

/// Figure 13: one decision of one aircraft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialTable {
    /// `"ATTACKER"` or `"TARGET"`.
    pub side: &'static str,
    /// Time of the decision, s.
    pub time_s: f64,
    /// Prediction time of the decision, s.
    pub prediction_time_s: f64,
    /// KROTST: the priority trial for ties (1-based).
    pub priority: usize,
    /// ROTST: the plane through the opponent's extrapolated position, deg.
    pub rho_s_deg: f64,
    /// The trials (NTRYT = their number).
    pub trials: Vec<TrialRow>,
    /// The selected trial (1-based).
    pub selected: usize,
}

/// Figure 13 text (the spacing of spec §8.3).
pub fn trial_table_text(t: &TrialTable) -> String {
    let mut s = format!(
        "TRYNXT RETURNS KROTST, NTRYT, ROTST ={:>7}{:>6}{:>10}\n",
        t.priority,
        t.trials.len(),
        fixed(t.rho_s_deg, 3)
    );
    s.push_str("   I ISTRYT ICTRYT    G S    ROTRYT  AN1TRT  AN2TRT  AN3TRT   P SUB S\n");
    for (i, r) in t.trials.iter().enumerate() {
        let _ = writeln!(
            s,
            "{:>4}{:>5}{:>7}{:>10}{:>9}{:>8}{:>8}{:>8}{:>10}",
            i + 1,
            r.kind.flag(),
            r.increments,
            fixed(r.load_factor_g, 4),
            fixed(r.rho_deg, 3),
            fixed(r.normal[0], 3),
            fixed(r.normal[1], 3),
            fixed(r.normal[2], 3),
            fixed(r.ps_fps, 3),
        );
    }
    let _ = writeln!(
        s,
        "{} TACTICS PREDICTS IN{:>6} SECONDS FROM CURRENT TIME{:>9} SECONDS",
        t.side,
        fixed(t.prediction_time_s, 2),
        fixed(t.time_s, 4)
    );
    s.push_str(
        " COMAND   RANGE FEET  RATE FPS  CELL STATE                      STATE NO  STATE VALUE\n",
    );
    for r in &t.trials {
        let bits: Vec<&str> = r
            .answers
            .iter()
            .map(|&b| if b { "1" } else { "0" })
            .collect();
        let _ = writeln!(
            s,
            "{:>3}{:>3}{:>11}{:>11}    {}{:>9}{:>9}",
            r.kind.flag(),
            r.increments,
            fixed(r.range_ft, 0),
            fixed(r.range_rate_fps, 0),
            bits.join(" "),
            r.cell_number,
            cell_value_text(r.cell_value)
        );
    }
    let _ = writeln!(
        s,
        "{} SELECTS TRIAL MANEUVER NUMBER{:>3}",
        t.side, t.selected
    );
    s
}

/// The answers as bits, question 1 first, from a cell number (question 1 = least
/// significant bit, spec §4.20).
pub fn answers_from_cell(cell_number: u32) -> [bool; 15] {
    std::array::from_fn(|i| cell_number >> i & 1 == 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The report's Figure 11 (t = 58 s), as printed (spec §8.1).
    fn figure_11() -> [AircraftData; 2] {
        let a = AircraftData {
            mach: 0.80,
            tas_kt: 496.45,
            ias_kt: 374.29,
            alpha_deg: 14.95,
            sideslip_deg: -0.60,
            load_factor_g: 3.08,
            theta_deg: -52.10,
            phi_deg: 111.84,
            psi_deg: 128.39,
            xe_ft: -4838.9,
            ye_ft: 4919.7,
            altitude_ft: 18096.4,
            xe_dot_fps: -190.9,
            ye_dot_fps: 564.1,
            alt_dot_fps: -589.4,
            velocity_fps: 837.9,
            p_dps: 90.0,
            q_dps: 25.0,
            r_dps: 15.0,
            u_fps: 823.0,
            v_fps: -8.8,
            w_fps: 157.1,
            n_max_g: 5.46,
            n_sustained_g: 3.64,
            throttle: 2.0,
            thrust_lb: 23474.6,
            lift_lb: 222375.1,
            drag_lb: 60246.8,
            cl: 0.50,
            energy_ft: 29008.0,
            energy_rate_fps: -753.85,
        };
        let t = AircraftData {
            mach: 0.63,
            tas_kt: 385.81,
            ias_kt: 282.08,
            alpha_deg: 18.67,
            sideslip_deg: 0.0,
            load_factor_g: 3.81,
            theta_deg: -50.65,
            phi_deg: -63.01,
            psi_deg: 106.64,
            xe_ft: -4453.7,
            ye_ft: 3817.3,
            altitude_ft: 19922.9,
            xe_dot_fps: -269.0,
            ye_dot_fps: 251.6,
            alt_dot_fps: -537.0,
            velocity_fps: 651.2,
            p_dps: 0.58,
            q_dps: 10.98,
            r_dps: -1.51,
            u_fps: 616.9,
            v_fps: 0.0,
            w_fps: 208.4,
            n_max_g: 4.00,
            n_sustained_g: 2.49,
            throttle: 0.0,
            thrust_lb: -617.8,
            lift_lb: 155575.0,
            drag_lb: 47119.5,
            cl: 1.09,
            energy_ft: 26514.0,
            energy_rate_fps: -760.54,
        };
        [a, t]
    }

    /// The report's lines (seed 002 Figure 11, transcribed with tabs), as whitespace tokens.
    const FIGURE_11_SEED: &str = "AIRCRAFT DATA AT TIME = 58.0000 SECONDS
AIRCRAFT ID. ATTACKER F-4E TARGET F-4E
MACH 0.80 0.63
TRUE AIR SPEED KNOTS 496.45 385.81
INDICATED AIR SPEED KNOTS 374.29 282.08
ANGLE OF ATTACK DEG 14.95 18.67
SIDESLIP ANGLE DEG -0.60 0.00
LOAD FACTOR G 3.08 3.81
THETA (PITCH) DEG -52.10 -50.65
PHI (ROLL) DEG 111.84 -63.01
PSI (YAW) DEG 128.39 106.64
XE FEET -4838.9 -4453.7
YE FEET 4919.7 3817.3
ALTITUDE FEET 18096.4 19922.9
XEDOT FEET/SEC -190.9 -269.0
YEDOT FEET/SEC 564.1 251.6
ALT DOT FEET/SEC -589.4 -537.0
VELOCITY FEET/SEC 837.9 651.2
P DEG/SEC 90.00 0.58
Q DEG/SEC 25.00 10.98
R DEG/SEC 15.00 -1.51
U FEET/SEC 823.0 616.9
V FEET/SEC -8.8 0.0
W FEET/SEC 157.1 208.4
MAX PERMISS. LDFCT. G 5.46 4.00
SUSTAINED LOAD FCT. G 3.64 2.49
THROTTLE POSITION N/A 2.00 0.00
THRUST POUNDS 23474.6 -617.8
LIFT POUNDS 222375.1 155575.0
DRAG POUNDS 60246.8 47119.5
C SUB L N/A 0.50 1.09
SPEC. ENERGY/1000 FEET 29.01 26.51
SPEC. ENERGY RATE FEET/SEC -753.85 -760.54";

    const FIGURE_12_SEED: &str = "TACTICAL SITUATION AT TIME = 58.0000 SECONDS
AIRCRAFT ID. ATTACKER F-4E TARGET F-4E
RANGE FEET 2167.9
RANGE RATE FEET/SEC 189.2
LINE OF SIGHT ANGLE (LOS) DEG 169.25 6.93
AZIMUTH OF LOS (IN BODY AXES) DEG -169.93 -5.41
ELEVATION OF LOS (IN BODY AXES) DEG 3.78 -4.34
DEVIATION ANGLE DEG 167.29 15.27
DEVIATION ANGLE RATE DEG/SEC 14.28 -5.00
ANGLE OFF DEG 173.07 10.75
ACCUMULATED OFFENSIVE TIME SEC 0.0000 4.1875
ACCUMULATED TIME FOR WEAPON 1 SEC 1.0625 22.1250
ACCUMULATED TIME FOR WEAPON 2 SEC 0.0000 0.0000
ACCUMULATED TIME FOR WEAPON 3 SEC 0.0000 0.0000
01 IS OPPONENT IN FRONT OF ME 0 1
02 AM I BEHIND OPPONENT 0 1
03 CAN I SEE OPPONENT 0 1
04 CAN OPPONENT NOT SEE ME 0 1
05 CAN I FIRE AT OPPONENT 0 1
06 CAN OPPONENT NOT FIRE AT ME 1 1
07 IS OPPONENT WITHIN CERTAIN CONE OF ME 0 1
08 AM I OUTSIDE CERTAIN CONE OF OPPONENT 1 1
09 IS CLOSURE RATE FAVORABLE 0 1
10 CAN I STAY IN WEAPONS DEL. ENVELOPE 0 1
11 NOT DEFENSIVE OR OPPONENT CAN'T GET 1 1
12 NOT DEFENSIVE OR OPPONENT CAN'T STAY 1 1
13 LINE OF SIGHT ANGLE WITHIN LIMITS 0 1
14 RATE OF LOS WITHIN LIMITS 0 1
15 WILL I HAVE AN ENERGY ADVANTAGE 0 0
CELL NUMBER 3232 16383
CELL VALUE 4 14";

    fn tokens(text: &str) -> Vec<Vec<&str>> {
        text.lines()
            .map(|l| l.split_whitespace().collect::<Vec<_>>())
            .filter(|l| !l.is_empty())
            .collect()
    }

    #[test]
    fn figure_11_has_the_reports_rows_units_and_formats() {
        let [a, t] = figure_11();
        let text = aircraft_data_text(58.0, ["F-4E", "F-4E"], [&a, &t]);
        assert_eq!(tokens(&text), tokens(FIGURE_11_SEED));
        // Fixed-width columns: every value line ends at the same column.
        let widths: Vec<usize> = text.lines().skip(2).map(str::len).collect();
        assert!(widths
            .iter()
            .all(|&w| w == LABEL_WIDTH + UNIT_WIDTH + 2 * VALUE_WIDTH));
        assert_eq!(
            text.lines().nth(4).unwrap(),
            "TRUE AIR SPEED                          KNOTS               496.45          385.81"
        );
    }

    #[test]
    fn figure_12_has_the_reports_rows_and_the_sample_cells() {
        // The cell numbers are the printed bits (question 1 = least significant bit).
        let a_bits = answers_from_cell(3232);
        let t_bits = answers_from_cell(16383);
        let side =
            |los, az, el, dev, rate, ao, off, w1, bits: [bool; 15], cell, value| SideSituation {
                los_deg: los,
                azimuth_deg: az,
                elevation_deg: el,
                deviation_deg: dev,
                deviation_rate_dps: rate,
                angle_off_deg: ao,
                offensive_time_s: off,
                weapon_time_s: [w1, 0.0, 0.0],
                answers: bits,
                cell_number: cell,
                cell_value: value,
            };
        let t = TacticalSituation {
            range_ft: 2167.9,
            range_rate_fps: 189.2,
            sides: [
                side(
                    169.25,
                    -169.93,
                    3.78,
                    167.29,
                    14.28,
                    173.07,
                    0.0,
                    17.0 * 0.0625,
                    a_bits,
                    3232,
                    4.0,
                ),
                side(
                    6.93,
                    -5.41,
                    -4.34,
                    15.27,
                    -5.00,
                    10.75,
                    67.0 * 0.0625,
                    354.0 * 0.0625,
                    t_bits,
                    16383,
                    14.0,
                ),
            ],
        };
        let text = tactical_situation_text(58.0, ["F-4E", "F-4E"], &t);
        assert_eq!(tokens(&text), tokens(FIGURE_12_SEED));
        // Values: the number of yes answers with all weights 1 (spec §9.1 item 20).
        assert_eq!(a_bits.iter().filter(|b| **b).count(), 4);
        assert_eq!(t_bits.iter().filter(|b| **b).count(), 14);
    }

    #[test]
    fn figure_13_is_laid_out_as_spec_8_3() {
        let bits = |cell: u32| answers_from_cell(cell);
        let turn = |inc: i32,
                    g: f64,
                    rho: f64,
                    n: [f64; 3],
                    ps: f64,
                    range: f64,
                    rate: f64,
                    cell: u32,
                    value: f64| TrialRow {
            kind: TrialKind::Turn,
            increments: inc,
            load_factor_g: g,
            rho_deg: rho,
            normal: n,
            ps_fps: ps,
            range_ft: range,
            range_rate_fps: rate,
            answers: bits(cell),
            cell_number: cell,
            cell_value: value,
        };
        let mut straight = turn(
            0,
            0.9941,
            0.0,
            [0.919, -0.395, 0.0],
            395.258,
            14190.0,
            -459.0,
            23783,
            10.0,
        );
        straight.kind = TrialKind::StraightUpright;
        let table = TrialTable {
            side: "TARGET",
            time_s: 4.0,
            prediction_time_s: 3.0,
            priority: 6,
            rho_s_deg: 83.274,
            trials: vec![
                turn(
                    10,
                    2.6036,
                    104.765,
                    [-0.193, 0.197, 0.961],
                    277.765,
                    15754.0,
                    -593.0,
                    31975,
                    11.0,
                ),
                turn(
                    10,
                    6.0284,
                    100.0,
                    [-0.117, 0.167, 0.979],
                    -882.046,
                    14159.0,
                    -582.0,
                    7399,
                    9.0,
                ),
                turn(
                    11,
                    6.0284,
                    110.0,
                    [-0.274, 0.229, 0.934],
                    -882.046,
                    14183.0,
                    -488.0,
                    15591,
                    10.0,
                ),
                straight,
                turn(
                    8,
                    6.0284,
                    80.0,
                    [0.202, 0.030, 0.979],
                    -882.046,
                    15568.0,
                    -632.0,
                    7399,
                    9.0,
                ),
                turn(
                    8,
                    2.7306,
                    80.0,
                    [0.202, 0.030, 0.979],
                    262.843,
                    13677.0,
                    -575.0,
                    31975,
                    11.0,
                ),
            ],
            selected: 6,
        };
        let want = "\
TRYNXT RETURNS KROTST, NTRYT, ROTST =      6     6    83.274
   I ISTRYT ICTRYT    G S    ROTRYT  AN1TRT  AN2TRT  AN3TRT   P SUB S
   1    0     10    2.6036  104.765  -0.193   0.197   0.961   277.765
   2    0     10    6.0284  100.000  -0.117   0.167   0.979  -882.046
   3    0     11    6.0284  110.000  -0.274   0.229   0.934  -882.046
   4    1      0    0.9941    0.000   0.919  -0.395   0.000   395.258
   5    0      8    6.0284   80.000   0.202   0.030   0.979  -882.046
   6    0      8    2.7306   80.000   0.202   0.030   0.979   262.843
TARGET TACTICS PREDICTS IN  3.00 SECONDS FROM CURRENT TIME   4.0000 SECONDS
 COMAND   RANGE FEET  RATE FPS  CELL STATE                      STATE NO  STATE VALUE
  0 10      15754       -593    1 1 1 0 0 1 1 1 0 0 1 1 1 1 1    31975       11
  0 10      14159       -582    1 1 1 0 0 1 1 1 0 0 1 1 1 0 0     7399        9
  0 11      14183       -488    1 1 1 0 0 1 1 1 0 0 1 1 1 1 0    15591       10
  1  0      14190       -459    1 1 1 0 0 1 1 1 0 0 1 1 1 0 1    23783       10
  0  8      15568       -632    1 1 1 0 0 1 1 1 0 0 1 1 1 0 0     7399        9
  0  8      13677       -575    1 1 1 0 0 1 1 1 0 0 1 1 1 1 1    31975       11
TARGET SELECTS TRIAL MANEUVER NUMBER  6
";
        assert_eq!(trial_table_text(&table), want);
    }

    #[test]
    fn cell_values_print_as_integers_only_when_they_are() {
        assert_eq!(cell_value_text(14.0), "14");
        assert_eq!(cell_value_text(2.5), "2.50");
        assert_eq!(cell_value_text(-0.0), "0");
    }
}
