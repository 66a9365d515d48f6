//! Figure 13 (the target's trial maneuvers at t = 4 s), spec §9.2: plane normals from heading,
//! path angle and plane rotation, nearest-plane rounding, the standard trial set, cell
//! numbers and values, the tie rule, Q15 against P SUB S.

use super::common::{deg, ft, TestJet};
use nalgebra::Vector3;
use skyward_aml::geometry::{
    nearest_plane, plane_increment_rad, plane_normal, plane_rotation_through, PathAngles,
};
use skyward_aml::tactics::fircon::placeholder_envelopes;
use skyward_aml::tactics::settings::{QuestionThresholds, TacticsConfig};
use skyward_aml::tactics::statet::{
    answers, answers_from_digits, CellState, QuestionInputs, SideView, QUESTION_COUNT,
};
use skyward_aml::tactics::thrtl::Throttle;
use skyward_aml::tactics::trynxt::{
    intercept_load, set_up_trials, PresentManeuver, TrialInputs, TrialKind,
};
use skyward_aml::tactics::{select, AircraftLimits, FlightCondition, TacticalAircraft};

/// The printed trial table: ISTRYT, ICTRYT, G, ROTRYT, AN1…AN3, P SUB S.
const ROWS: [(i32, i32, f64, f64, [f64; 3], f64); 6] = [
    (0, 10, 2.6036, 104.765, [-0.193, 0.197, 0.961], 277.765),
    (0, 10, 6.0284, 100.000, [-0.117, 0.167, 0.979], -882.046),
    (0, 11, 6.0284, 110.000, [-0.274, 0.229, 0.934], -882.046),
    (1, 0, 0.9941, 0.000, [0.919, -0.395, 0.000], 395.258),
    (0, 8, 6.0284, 80.000, [0.202, 0.030, 0.979], -882.046),
    (0, 8, 2.7306, 80.000, [0.202, 0.030, 0.979], 262.843),
];

/// The printed cell states of the six trials and their numbers and values.
const CELLS: [([u8; QUESTION_COUNT], u16, f64); 6] = [
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1], 31975, 11.0),
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 0], 7399, 9.0),
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0], 15591, 10.0),
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1], 23783, 10.0),
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 0], 7399, 9.0),
    ([1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1], 31975, 11.0),
];

/// ψ_m and θ_m of the sample (spec §9.2 item 2): the straight trial's normal
/// (0.919, −0.395, 0) = (−sin ψ_m, cos ψ_m, 0) and its G = cos θ_m = 0.9941, θ_m < 0.
fn sample_path() -> PathAngles {
    PathAngles {
        heading_rad: (-0.919f64).atan2(-0.395),
        path_rad: -(0.9941f64.acos()),
    }
}

#[test]
fn val_seed002_fig13_plane_normals_from_heading_path_angle_and_rotation() {
    let path = sample_path();
    assert!((path.heading_rad.to_degrees() + 113.26).abs() < 0.01);
    assert!((path.path_rad.to_degrees() + 6.23).abs() < 0.01);
    for (_, _, _, rho, an, _) in ROWS {
        let n = plane_normal(&path, deg(rho));
        let err = (n - Vector3::from(an)).amax();
        println!("Figure 13 ρ = {rho:7.3}: normal {n:.4?} printed {an:?}, max error {err:.5}");
        assert!(err < 0.0007, "ρ = {rho}: {n:?} vs {an:?}");
        // Item 1: unit vectors (printed to ±0.001).
        let printed = Vector3::from(an);
        assert!((printed.norm() - 1.0).abs() < 0.001);
    }
    // Item 3: the straight trial's G = cos θ_m and its normal is horizontal.
    assert!((path.path_rad.cos() - 0.9941).abs() < 1e-12);
    assert_eq!(plane_normal(&path, 0.0).z, 0.0);
}

#[test]
fn val_seed002_fig13_nearest_plane_rounding() {
    // Items 4–5: Δρ = 10° (N = 8); ROTST 83.274° → 8; 104.765° → 10; ROTRYT = ICTRYT·10°.
    let d = plane_increment_rad(8);
    assert_eq!(nearest_plane(deg(83.274), d).increments, 8);
    assert_eq!(nearest_plane(deg(104.765), d).increments, 10);
    for (istryt, ictryt, _, rho, _, _) in ROWS.iter().skip(1) {
        if *istryt == 0 {
            assert!((f64::from(*ictryt) * 10.0 - rho).abs() < 1e-9);
        }
    }
}

#[test]
fn val_seed002_fig13_cell_numbers_values_and_tie_rule() {
    // Items 8–10: numbers = binary value of the bits (Q1 = LSB), values = count of ones, and
    // the tie between trials 1 and 6 at 11 goes to KROTST = 6.
    let w = [1.0; QUESTION_COUNT];
    let cells: Vec<CellState> = CELLS
        .iter()
        .map(|(d, _, _)| CellState::from_answers(answers_from_digits(d), &w))
        .collect();
    for (c, (_, number, value)) in cells.iter().zip(CELLS) {
        assert_eq!((c.number, c.value), (number, value));
    }
    assert_eq!(
        select(cells.iter().map(|c| c.value), 5),
        5,
        "TARGET SELECTS TRIAL MANEUVER NUMBER 6"
    );
}

#[test]
fn val_seed002_fig13_q15_is_one_exactly_for_positive_ps() {
    // Item 12: at t = 4 s the two energies are nearly equal; with E_opp = E_own the Q15
    // threshold (500 ft) over T_p = 3 s needs P_s > 166.7 ft/s, which the printed P SUB S
    // values satisfy exactly where Q15 = 1.
    let w = placeholder_envelopes();
    let side = SideView {
        los_rad: deg(20.0),
        deviation_rad: deg(20.0),
        deviation_rate_rad_s: 0.0,
        angle_off_rad: deg(20.0),
        tas_m_s: ft(800.0),
        n_max: 6.0284,
        n_sustained: 3.0,
        weapons: &w,
    };
    for ((.., ps), (digits, _, _)) in ROWS.iter().zip(CELLS) {
        let x = QuestionInputs {
            range_m: ft(15_000.0),
            range_rate_m_s: ft(-550.0),
            own: side,
            opponent: side,
            energy_difference_m: -ft(ps * 3.0),
            prediction_time_s: 3.0,
        };
        assert_eq!(
            answers(&x, &QuestionThresholds::default())[14],
            digits[14] == 1,
            "P_s = {ps}"
        );
    }
}

/// The own state of the sample decision: 800 ft/s along the sample path, turning in the
/// plane ρ = 104.765°, body bank 83° (spec §5.4 T4 note); the opponent's extrapolated position
/// 15,000 ft away in the plane ρ_s = 83.274° at the elevation in that plane that makes the
/// intercept's required load factor the sample's 2.3915 g.
fn sample_inputs() -> TrialInputs {
    let path = sample_path();
    let v = ft(800.0);
    let velocity = path.plane_dcm(0.0).transpose() * Vector3::new(v, 0.0, 0.0);
    let rho_s = deg(83.274);
    let point = |gamma: f64| {
        path.plane_dcm(rho_s).transpose()
            * (ft(15_000.0) * Vector3::new(gamma.cos(), 0.0, -gamma.sin()))
    };
    let gamma =
        skyward_core::solve::bisect::bisect::<skyward_core::SolveError, _>(0.0, 1.5, 1e-13, |g| {
            Ok(intercept_load(&path, rho_s, v, &point(g)).n_req - 2.3915)
        })
        .unwrap()
        .x;
    TrialInputs {
        velocity_ned_m_s: velocity,
        path,
        body_roll_rad: deg(83.0),
        present: PresentManeuver::Turn {
            normal_ned: plane_normal(&path, deg(104.765)),
        },
        to_opponent_ned_m: point(gamma),
        limits: AircraftLimits {
            n_max: 6.0284,
            n_sustained: 3.0,
            dive_recovery_rad: Some(deg(40.0)),
            mach_min: 0.2,
        },
        mach: 0.75,
        altitude_m: ft(20_000.0),
        first_trial_ratio: 2.6036 / 6.0284,
        blackout: None,
    }
}

#[test]
fn val_seed002_fig13_standard_trial_set() {
    let x = sample_inputs();
    let set = set_up_trials(&x, &TacticsConfig::default());
    // "TRYNXT RETURNS KROTST, NTRYT, ROTST = 6 6 83.274"
    assert!((set.rho_s_rad.to_degrees() - 83.274).abs() < 1e-9);
    assert!(
        (plane_rotation_through(&x.velocity_ned_m_s, &x.to_opponent_ned_m).to_degrees() - 83.274)
            .abs()
            < 1e-9
    );
    assert_eq!(set.trials().len(), 6);
    assert_eq!(set.priority + 1, 6);
    for (t, (istryt, ictryt, g, rho, an, _)) in set.trials().iter().zip(ROWS) {
        assert_eq!(t.kind.istryt(), istryt);
        assert_eq!(t.increments, ictryt);
        assert!((t.load_factor - g).abs() < 1e-4, "{} vs {g}", t.load_factor);
        assert!(
            (t.rho_rad.to_degrees() - rho).abs() < 1e-3,
            "{} vs {rho}",
            t.rho_rad.to_degrees()
        );
        assert!((t.normal_ned - Vector3::from(an)).amax() < 0.0007);
    }
    // Item 11: the intercept flies 1.1·n_req + 0.1 = 1.1·2.3915 + 0.1 = 2.7306 g < n_max.
    let t6 = set.trials()[5];
    assert!(t6.intercept && t6.kind == TrialKind::Turn);
    assert!((t6.load_factor - (1.1 * 2.3915 + 0.1)).abs() < 1e-9);
}

#[test]
fn val_seed002_fig13_ps_equal_for_equal_g_and_falling_with_g() {
    // Items 6–7 with the synthetic test jet (its numbers are not the F-4E's): equal G → equal
    // P SUB S; P SUB S decreases as G grows (0.9941 > 2.6036 > 2.7306 > 6.0284 in the sample).
    let jet = TestJet::default();
    let air = skyward_atmos::us1976(ft(20_000.0), 0.0).unwrap();
    let v = ft(800.0);
    let c = FlightCondition {
        mach: v / air.speed_of_sound_m_s,
        altitude_m: ft(20_000.0),
        tas_m_s: v,
        qbar_pa: 0.5 * air.density_kg_m3 * v * v,
        weight_n: skyward_core::units::lbf_to_n(40_873.0),
    };
    let ps = |n: f64| {
        let thrust = jet.thrust_n(&c, Throttle::Afterburner).unwrap();
        let drag = jet.drag_n(&c, n, Throttle::Afterburner).unwrap();
        skyward_aml::tactics::energy::specific_excess_power_m_s(v, thrust, drag, c.weight_n)
    };
    let by_row: Vec<f64> = ROWS.iter().map(|r| ps(r.2)).collect();
    assert_eq!(by_row[1], by_row[2]);
    assert_eq!(by_row[1], by_row[4]);
    assert!(by_row[3] > by_row[0] && by_row[0] > by_row[5] && by_row[5] > by_row[1]);
}
