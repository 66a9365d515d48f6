//! State evaluation: the 15 yes/no questions, the cell number and the weighted cell value
//! (STATET, spec aml-combat §4.20, §6).
//!
//! The seed names the questions (Figure 12) but defines them in its missing Volume I; the
//! definitions here are the spec's §6 `[DESIGN PROPOSAL – not in source]`, every threshold a
//! field of [`QuestionThresholds`] (`[*.questions]`). They reproduce all 15 answers of the
//! Figure 12 target and 11 of 15 of the attacker (Q6, Q8, Q11, Q12 differ; the sample seems to
//! print the attacker's predicted trial state, spec §6), see the tests.

use super::energy::turn_rate_rad_s;
use super::fircon::{fire_solution, Weapon, WEAPON_COUNT};
use super::settings::QuestionThresholds;

/// Number of state questions.
pub const QUESTION_COUNT: usize = 15;

/// The question texts exactly as Figure 12 prints them.
pub const QUESTION_NAMES: [&str; QUESTION_COUNT] = [
    "IS OPPONENT IN FRONT OF ME",
    "AM I BEHIND OPPONENT",
    "CAN I SEE OPPONENT",
    "CAN OPPONENT NOT SEE ME",
    "CAN I FIRE AT OPPONENT",
    "CAN OPPONENT NOT FIRE AT ME",
    "IS OPPONENT WITHIN CERTAIN CONE OF ME",
    "AM I OUTSIDE CERTAIN CONE OF OPPONENT",
    "IS CLOSURE RATE FAVORABLE",
    "CAN I STAY IN WEAPONS DEL. ENVELOPE",
    "NOT DEFENSIVE OR OPPONENT CAN'T GET",
    "NOT DEFENSIVE OR OPPONENT CAN'T STAY",
    "LINE OF SIGHT ANGLE WITHIN LIMITS",
    "RATE OF LOS WITHIN LIMITS",
    "WILL I HAVE AN ENERGY ADVANTAGE",
];

/// What the questions need of one side (own or opponent), in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideView<'a> {
    /// Nose-referenced LOS angle μ to the other aircraft, rad.
    pub los_rad: f64,
    /// Deviation angle λ, rad (the own one possibly randomised by LOS).
    pub deviation_rad: f64,
    /// Deviation-angle rate λ̇, rad/s (the own one possibly randomised by LOS).
    pub deviation_rate_rad_s: f64,
    /// Angle off, rad.
    pub angle_off_rad: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Maximum permissible load factor, g.
    pub n_max: f64,
    /// Sustained load factor, g.
    pub n_sustained: f64,
    /// The side's weapon envelopes.
    pub weapons: &'a [Weapon; WEAPON_COUNT],
}

/// STATET's inputs: the geometry seen from the own aircraft (possibly randomised) and the
/// energy difference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuestionInputs<'a> {
    /// Range R, m (possibly randomised by RANG).
    pub range_m: f64,
    /// Range rate Ṙ, m/s, positive opening (possibly randomised by RANG).
    pub range_rate_m_s: f64,
    /// The own aircraft.
    pub own: SideView<'a>,
    /// The opponent.
    pub opponent: SideView<'a>,
    /// Specific-energy difference `E_opp − (E_own + P_s,own·T_p)`, m (possibly randomised by
    /// ENOP; spec §5.2 step 5: the opponent's energy is not projected).
    pub energy_difference_m: f64,
    /// Prediction time T_p of the decision, s.
    pub prediction_time_s: f64,
}

/// The aircraft-dependent part of a [`SideView`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideParams<'a> {
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Maximum permissible load factor, g.
    pub n_max: f64,
    /// Sustained load factor, g.
    pub n_sustained: f64,
    /// Weapon envelopes.
    pub weapons: &'a [Weapon; WEAPON_COUNT],
}

impl<'a> SideView<'a> {
    /// The view of a side from its RELGN geometry and its parameters.
    pub fn new(g: &crate::geometry::SideGeometry, p: &SideParams<'a>) -> Self {
        Self {
            los_rad: g.los_rad,
            deviation_rad: g.deviation_rad,
            deviation_rate_rad_s: g.deviation_rate_rad_s,
            angle_off_rad: g.angle_off_rad,
            tas_m_s: p.tas_m_s,
            n_max: p.n_max,
            n_sustained: p.n_sustained,
            weapons: p.weapons,
        }
    }
}

impl<'a> QuestionInputs<'a> {
    /// STATET's inputs from an unperturbed RELGN result (`first` = own aircraft): the
    /// printout's "current" tactical situation or a test.
    pub fn from_geometry(
        g: &crate::geometry::RelativeGeometry,
        own: &SideParams<'a>,
        opponent: &SideParams<'a>,
        energy_difference_m: f64,
        prediction_time_s: f64,
    ) -> Self {
        Self {
            range_m: g.range_m,
            range_rate_m_s: g.range_rate_m_s,
            own: SideView::new(&g.first, own),
            opponent: SideView::new(&g.second, opponent),
            energy_difference_m,
            prediction_time_s,
        }
    }
}

/// The answers of the 15 questions (index 0 = question 1).
pub type Answers = [bool; QUESTION_COUNT];

/// STATET's output: answers, cell number and cell value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellState {
    /// Answers, question 1 first.
    pub answers: Answers,
    /// Cell number Σ s_i 2^(i−1) (question 1 = least significant bit), 0…32767.
    pub number: u16,
    /// Cell value Σ w_i s_i.
    pub value: f64,
}

impl CellState {
    /// Cell number and value of `answers` with `weights` (spec §4.20).
    pub fn from_answers(answers: Answers, weights: &[f64; QUESTION_COUNT]) -> Self {
        let mut number = 0u16;
        let mut value = 0.0;
        for (i, (&s, &w)) in answers.iter().zip(weights).enumerate() {
            if s {
                number |= 1 << i;
                value += w;
            }
        }
        Self {
            answers,
            number,
            value,
        }
    }
}

/// `true` if some weapon of `side` can fire now with range `r`.
fn can_fire(side: &SideView, r: f64) -> bool {
    fire_solution(side.weapons, r, side.deviation_rad, side.angle_off_rad).any()
}

/// Q10 for `side`: it can fire now, some weapon satisfied now still has the range
/// `R + Ṙ·T_STAY` inside its band, and `|λ̇| ≤ ω_s = g√(n_sust² − 1)/V`.
fn can_stay(side: &SideView, r: f64, rdot: f64, q: &QuestionThresholds) -> bool {
    let fire = fire_solution(side.weapons, r, side.deviation_rad, side.angle_off_rad);
    let r_later = r + rdot * q.t_stay_s;
    let stays = side
        .weapons
        .iter()
        .zip(fire.weapons)
        .any(|(w, now)| now && super::fircon::in_range(w, r_later));
    stays && side.deviation_rate_rad_s.abs() <= turn_rate_rad_s(side.n_sustained, side.tas_m_s)
}

/// Q11's CANGET for `side`: within T_p some weapon's range band is reached
/// (`R + Ṙτ ∈ [R_min, R_max]` for some τ ∈ [0, T_p]), the angle off is inside it and the
/// deviation can be turned inside it at `ω_max = g√(n_max² − 1)/V`.
fn can_get(side: &SideView, r: f64, rdot: f64, tp: f64) -> bool {
    let (a, b) = (r.min(r + rdot * tp), r.max(r + rdot * tp));
    let turn = turn_rate_rad_s(side.n_max, side.tas_m_s) * tp;
    side.weapons.iter().any(|w| {
        a <= w.range_max_m
            && b >= w.range_min_m
            && side.angle_off_rad.abs() <= w.ao_max_rad
            && side.deviation_rad.abs() - turn <= w.dev_max_rad
    })
}

/// The 15 answers (spec §6 table, `[DESIGN PROPOSAL]`).
#[doc(alias = "STATET")]
pub fn answers(x: &QuestionInputs, q: &QuestionThresholds) -> Answers {
    use core::f64::consts::FRAC_PI_2;
    let (r, rdot) = (x.range_m, x.range_rate_m_s);
    let own = &x.own;
    let opp = &x.opponent;
    let q1 = own.los_rad < FRAC_PI_2;
    let q2 = opp.los_rad > FRAC_PI_2;
    let q3 = own.los_rad <= q.vis_max_rad;
    let q4 = opp.los_rad > q.vis_max_rad;
    let q5 = can_fire(own, r);
    let q6 = !can_fire(opp, r);
    let q7 = own.deviation_rad.abs() < q.cone_rad;
    let q8 = opp.deviation_rad.abs() > q.cone_rad;
    let closing = -rdot;
    let q9 = q1
        && ((r > q.r_des_m && closing > 0.0 && closing <= q.close_max_m_s)
            || (r <= q.r_des_m && rdot >= 0.0));
    let q10 = can_stay(own, r, rdot, q);
    let defensive = opp.deviation_rad.abs() < q.cone_rad && opp.angle_off_rad.abs() < q.cone_rad;
    let q11 = !defensive || !can_get(opp, r, rdot, x.prediction_time_s);
    let q12 = !defensive || !can_stay(opp, r, rdot, q);
    let q13 = own.deviation_rad.abs() <= q.los_lim_rad;
    let q14 = own.deviation_rate_rad_s.abs() <= q.losrate_lim_rad_s;
    let q15 = -x.energy_difference_m > q.de_min_m;
    [
        q1, q2, q3, q4, q5, q6, q7, q8, q9, q10, q11, q12, q13, q14, q15,
    ]
}

/// STATET: answers, cell number and value.
pub fn evaluate(
    x: &QuestionInputs,
    q: &QuestionThresholds,
    weights: &[f64; QUESTION_COUNT],
) -> CellState {
    CellState::from_answers(answers(x, q), weights)
}

/// Answers from the printed 0/1 digits of Figures 12/13 (question 1 first).
pub fn answers_from_digits(digits: &[u8; QUESTION_COUNT]) -> Answers {
    digits.map(|d| d == 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_numbers_and_values_of_the_printed_states() {
        let w = [1.0; QUESTION_COUNT];
        // Figure 12 (t = 58 s): attacker and target columns.
        let a = CellState::from_answers(
            answers_from_digits(&[0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0]),
            &w,
        );
        assert_eq!((a.number, a.value), (3232, 4.0));
        let t = CellState::from_answers(
            answers_from_digits(&[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0]),
            &w,
        );
        assert_eq!((t.number, t.value), (16383, 14.0));
        // Figure 13 (target, t = 4 s): the four distinct trial states.
        for (digits, number, value) in [
            ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1], 31975, 11.0),
            ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 0], 7399, 9.0),
            ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0], 15591, 10.0),
            ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1], 23783, 10.0),
        ] {
            let c = CellState::from_answers(answers_from_digits(&digits), &w);
            assert_eq!((c.number, c.value), (number, value), "{digits:?}");
        }
    }

    #[test]
    fn equal_numbers_iff_equal_vectors_and_weights_apply() {
        let mut w = [1.0; QUESTION_COUNT];
        w[14] = 5.0;
        for n in [0u16, 1, 2, 3232, 16383, 32767] {
            let ans: Answers = core::array::from_fn(|i| n & (1 << i) != 0);
            let c = CellState::from_answers(ans, &w);
            assert_eq!(c.number, n);
            let ones = f64::from(n.count_ones());
            let expected = if n & (1 << 14) != 0 { ones + 4.0 } else { ones };
            assert_eq!(c.value, expected);
        }
    }
}
