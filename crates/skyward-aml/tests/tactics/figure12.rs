//! Figure 12 (tactical situation at t = 58 s), spec §9.1 items 14–21: RELGN on the printed
//! Figure 11 states, LOS = 180° − the opponent's angle off, the state questions, cell numbers
//! and values.

use super::common::{deg, ft};
use super::figure11::{ATTACKER, TARGET};
use nalgebra::Vector3;
use skyward_aml::geometry::{relative_geometry, Kinematics, RelativeGeometry};
use skyward_aml::tactics::fircon::{placeholder_envelopes, Weapon, WEAPON_COUNT};
use skyward_aml::tactics::settings::QuestionThresholds;
use skyward_aml::tactics::statet::{
    answers, answers_from_digits, CellState, QuestionInputs, SideView, QUESTION_COUNT,
};
use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};

/// Printed Figure 11 positions, velocities and Euler angles (θ, φ, ψ in degrees).
fn kinematics(
    x_ft: f64,
    y_ft: f64,
    p: &super::figure11::Printed,
    theta: f64,
    phi: f64,
    psi: f64,
) -> Kinematics {
    Kinematics {
        position_ned_m: Vector3::new(ft(x_ft), ft(y_ft), -ft(p.alt_ft)),
        velocity_ned_m_s: Vector3::new(ft(p.xedot), ft(p.yedot), -ft(p.altdot)),
        dcm_body_from_ned: dcm_body_from_ned(&EulerAngles::new(deg(phi), deg(theta), deg(psi))),
    }
}

fn sample_geometry() -> RelativeGeometry {
    let a = kinematics(-4838.9, 4919.7, &ATTACKER, -52.10, 111.84, 128.39);
    let t = kinematics(-4453.7, 3817.3, &TARGET, -50.65, -63.01, 106.64);
    relative_geometry(&a, &t, None)
}

#[test]
fn val_seed002_fig12_range_range_rate_and_deviation_angles() {
    let g = sample_geometry();
    println!(
        "Figure 12: R {:.2} (2167.9) ft, Rdot {:.2} (189.2) ft/s, dev {:.3} (167.29) / {:.3} (15.27) deg",
        g.range_m / ft(1.0),
        g.range_rate_m_s / ft(1.0),
        g.first.deviation_rad.to_degrees(),
        g.second.deviation_rad.to_degrees()
    );
    // Item 14: RANGE 2167.9 ft, RANGE RATE 189.2 ft/s (opening).
    assert!(
        (g.range_m / ft(1.0) - 2167.89).abs() < 0.05,
        "{}",
        g.range_m / ft(1.0)
    );
    assert!(
        (g.range_rate_m_s / ft(1.0) - 189.18).abs() < 0.1,
        "{}",
        g.range_rate_m_s / ft(1.0)
    );
    // Item 15: DEVIATION ANGLE = angle(v_own, r_own→opp): 167.29° / 15.27°.
    assert!((g.first.deviation_rad.to_degrees() - 167.29).abs() < 0.02);
    assert!((g.second.deviation_rad.to_degrees() - 15.27).abs() < 0.02);
}

#[test]
fn val_seed002_fig12_los_azimuth_elevation_and_angle_off() {
    let g = sample_geometry();
    println!(
        "Figure 12 target: AZ {:.3} (-5.41) EL {:.3} (-4.34) LOS {:.3} (6.93); attacker AO {:.3} (173.07) deg",
        g.second.azimuth_rad.to_degrees(),
        g.second.elevation_rad.to_degrees(),
        g.second.los_rad.to_degrees(),
        g.first.angle_off_rad.to_degrees()
    );
    // Item 18: the target's AZ/EL/LOS from its printed Euler angles: −5.41°, −4.34°, 6.93°.
    assert!((g.second.azimuth_rad.to_degrees() + 5.41).abs() < 0.02);
    assert!((g.second.elevation_rad.to_degrees() + 4.34).abs() < 0.02);
    assert!((g.second.los_rad.to_degrees() - 6.93).abs() < 0.02);
    // Item 19: the attacker's ANGLE OFF from the target's attitude: 173.07°.
    assert!((g.first.angle_off_rad.to_degrees() - 173.07).abs() < 0.02);
    // Item 16: LOS = acos(cos AZ · cos EL) for the printed attacker column (169.25°).
    let los_a = (deg(-169.93).cos() * deg(3.78).cos()).acos().to_degrees();
    assert!((los_a - 169.25).abs() < 0.01);
    // Item 17: LOS_A = 180° − AO_T and LOS_T = 180° − AO_A, printed and computed.
    assert!((169.25 + 10.75 - 180.0f64).abs() < 1e-9 && (6.93 + 173.07 - 180.0f64).abs() < 1e-9);
    for (me, other) in [(g.first, g.second), (g.second, g.first)] {
        assert!((me.los_rad + other.angle_off_rad - core::f64::consts::PI).abs() < 1e-12);
    }
}

#[test]
fn val_seed002_fig12_cell_numbers_and_values() {
    // Item 20: the printed answers → cell number / value (all weights 1).
    let w = [1.0; QUESTION_COUNT];
    let a = CellState::from_answers(
        answers_from_digits(&[0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0]),
        &w,
    );
    let t = CellState::from_answers(
        answers_from_digits(&[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0]),
        &w,
    );
    assert_eq!((a.number, a.value), (3232, 4.0));
    assert_eq!((t.number, t.value), (16383, 14.0));
}

/// STATET inputs from the printed Figure 12 column of `own` against `opp`.
struct Column {
    los: f64,
    dev: f64,
    dev_rate: f64,
    ao: f64,
    v_fps: f64,
    n_max: f64,
    n_sust: f64,
    e_ft: f64,
    ps_fps: f64,
}

const ATK: Column = Column {
    los: 169.25,
    dev: 167.29,
    dev_rate: 14.28,
    ao: 173.07,
    v_fps: 837.9,
    n_max: 5.46,
    n_sust: 3.64,
    e_ft: 29_008.0,
    ps_fps: -753.85,
};
const TGT: Column = Column {
    los: 6.93,
    dev: 15.27,
    dev_rate: -5.00,
    ao: 10.75,
    v_fps: 651.2,
    n_max: 4.00,
    n_sust: 2.49,
    e_ft: 26_514.0,
    ps_fps: -760.54,
};

fn view<'a>(c: &Column, w: &'a [Weapon; WEAPON_COUNT]) -> SideView<'a> {
    SideView {
        los_rad: deg(c.los),
        deviation_rad: deg(c.dev),
        deviation_rate_rad_s: deg(c.dev_rate),
        angle_off_rad: deg(c.ao),
        tas_m_s: ft(c.v_fps),
        n_max: c.n_max,
        n_sustained: c.n_sust,
        weapons: w,
    }
}

fn printed_answers(own: &Column, opp: &Column) -> [bool; QUESTION_COUNT] {
    let w = placeholder_envelopes();
    let x = QuestionInputs {
        range_m: ft(2167.9),
        range_rate_m_s: ft(189.2),
        own: view(own, &w),
        opponent: view(opp, &w),
        // E_opp − (E_own + P_s,own·T_p) with T_p = 3 s (Figure 13's prediction time).
        energy_difference_m: ft(opp.e_ft - (own.e_ft + own.ps_fps * 3.0)),
        prediction_time_s: 3.0,
    };
    answers(&x, &QuestionThresholds::default())
}

#[test]
fn val_seed002_fig12_questions_from_the_printed_geometry() {
    // The spec §6 definitions reproduce the target's printed column (all but Q15 = 1).
    let t = printed_answers(&TGT, &ATK);
    assert_eq!(
        t,
        answers_from_digits(&[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0])
    );
    // ... and 11 of the attacker's 15: Q6, Q8, Q11, Q12 are printed 1 although the target is
    // inside its W1 envelope with the attacker in its 60° cone now (the sample seems to print
    // the attacker's predicted trial state; spec §6, §8.2).
    let a = printed_answers(&ATK, &TGT);
    let printed = answers_from_digits(&[0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0]);
    let differ: Vec<usize> = (0..QUESTION_COUNT)
        .filter(|&i| a[i] != printed[i])
        .map(|i| i + 1)
        .collect();
    assert_eq!(differ, [6, 8, 11, 12]);
}

/// An aircraft with the printed Figure 11 limits (n_max, n_sust) and the placeholder weapons.
struct Printed11 {
    n_max: f64,
    n_sust: f64,
    weapons: [Weapon; WEAPON_COUNT],
}

impl skyward_aml::tactics::TacticalAircraft for Printed11 {
    type Error = std::convert::Infallible;
    fn limits(
        &self,
        _c: &skyward_aml::tactics::FlightCondition,
    ) -> Result<skyward_aml::tactics::AircraftLimits, Self::Error> {
        Ok(skyward_aml::tactics::AircraftLimits {
            n_max: self.n_max,
            n_sustained: self.n_sust,
            dive_recovery_rad: None,
            mach_min: 0.2,
        })
    }
    fn thrust_n(
        &self,
        _c: &skyward_aml::tactics::FlightCondition,
        _t: skyward_aml::tactics::thrtl::Throttle,
    ) -> Result<f64, Self::Error> {
        Ok(0.0)
    }
    fn drag_n(
        &self,
        _c: &skyward_aml::tactics::FlightCondition,
        _n: f64,
        _t: skyward_aml::tactics::thrtl::Throttle,
    ) -> Result<f64, Self::Error> {
        Ok(0.0)
    }
    fn weapons(&self) -> &[Weapon; WEAPON_COUNT] {
        &self.weapons
    }
}

#[test]
fn val_seed002_fig12_target_situation_from_the_printed_states() {
    // End to end: the printed Figure 11 states → RELGN → the §6 questions → the printed target
    // column 1…1 0, cell 16383, value 14 (deviation rate −5.00°/s over one 1/16-s step, energy
    // rate −760.54 ft/s over T_p = 3 s).
    use skyward_aml::geometry::PreviousDeviation;
    use skyward_aml::tactics::trynxt::PresentManeuver;
    use skyward_aml::tactics::{
        current_situation, FlightCondition, OpponentState, OwnState, TacticsConfig,
    };
    let a = kinematics(-4838.9, 4919.7, &ATTACKER, -52.10, 111.84, 128.39);
    let t = kinematics(-4453.7, 3817.3, &TARGET, -50.65, -63.01, 106.64);
    let cond = |p: &super::figure11::Printed| FlightCondition {
        mach: p.mach,
        altitude_m: ft(p.alt_ft),
        tas_m_s: ft(p.velocity),
        qbar_pa: 1.0,
        weight_n: skyward_core::units::lbf_to_n(40_873.0),
    };
    let target_ac = Printed11 {
        n_max: 4.00,
        n_sust: 2.49,
        weapons: placeholder_envelopes(),
    };
    let attacker_ac = Printed11 {
        n_max: 5.46,
        n_sust: 3.64,
        weapons: placeholder_envelopes(),
    };
    let own = OwnState {
        kinematics: t,
        euler: skyward_core::rotation::euler_from_dcm_body_from_ned(&t.dcm_body_from_ned),
        condition: cond(&TARGET),
        throttle: skyward_aml::tactics::thrtl::Throttle::Idle,
        present: PresentManeuver::StraightUpright,
        blackout_level: None,
    };
    let opp = OpponentState {
        kinematics: a,
        roll_rad: 0.0,
        condition: cond(&ATTACKER),
        limits: skyward_aml::tactics::TacticalAircraft::limits(&attacker_ac, &cond(&ATTACKER))
            .unwrap(),
        weapons: &attacker_ac.weapons,
    };
    let now = relative_geometry(&t, &a, None);
    let dt = 0.0625;
    let previous = PreviousDeviation {
        first_rad: now.first.deviation_rad - deg(-5.00) * dt,
        second_rad: now.second.deviation_rad - deg(14.28) * dt,
        interval_s: dt,
    };
    let (g, cell) = current_situation(
        &own,
        &opp,
        Some(&previous),
        ft(-760.54),
        3.0,
        &target_ac,
        &TacticsConfig::default(),
    )
    .unwrap();
    assert!((g.first.deviation_rate_rad_s.to_degrees() + 5.00).abs() < 1e-9);
    assert_eq!(
        cell.answers,
        answers_from_digits(&[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0])
    );
    assert_eq!((cell.number, cell.value), (16383, 14.0));
}
