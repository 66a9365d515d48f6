//! Acceptance tests of skyward-perf on the seed-001 simple model `f15-stol-simple` (spec
//! perf-tvc §13.3, derived reference values; issue 10 item 6). Tolerances as the spec suggests:
//! 0.05 % relative, 0.05° for angles.

use skyward_aircraft::catalog::{load_aircraft, Aircraft};
use skyward_aircraft::fighter_tvc::FighterTvcSimple;
use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_core::units::{M_PER_FT, N_PER_LBF};
use skyward_perf::quantities::PerfPoint;
use skyward_perf::{Case, Constraint, FlightPoint, Method, NozzleBounds, OptimiserSettings};

/// Grids, envelope and doghouse (issue 10 items 5–6).
mod grids;

const FT_S_PER_M_S: f64 = 1.0 / M_PER_FT;
/// Spec §13.3 suggested tolerance, relative.
const REL: f64 = 5e-4;
/// Spec §13.3 suggested tolerance for angles, deg.
const DEG: f64 = 0.05;

fn f15() -> FighterTvcSimple {
    match load_aircraft("f15-stol-simple").unwrap() {
        Aircraft::FighterTvcSimple(a) => *a,
        other => panic!("unexpected model form {}", other.model_form()),
    }
}

/// M 0.8 at 30,000 ft pressure altitude, the point of spec §13.3.
fn point() -> FlightPoint {
    FlightPoint::new(0.8, 30_000.0 * M_PER_FT).unwrap()
}

fn perf<'a>(
    a: &'a FighterTvcSimple,
    power: PowerSetting,
    method: Method,
) -> PerfPoint<'a, FighterTvcSimple> {
    PerfPoint {
        aircraft: a,
        point: point(),
        power,
        weight_n: a.weight_n(),
        optimiser: OptimiserSettings {
            method,
            nozzle: NozzleBounds::Unconstrained,
        },
    }
}

fn close(what: &str, ours: f64, reference: f64, rel: f64) {
    let err = ((ours - reference) / reference).abs();
    println!("{what:<40} ours {ours:>12.5}  spec {reference:>12.5}  rel {err:.2e}");
    assert!(
        err <= rel,
        "{what}: ours {ours}, spec §13.3 {reference} (rel {err:.2e} > {rel:e})"
    );
}

fn close_deg(what: &str, ours_deg: f64, reference_deg: f64) {
    let err = (ours_deg - reference_deg).abs();
    println!("{what:<40} ours {ours_deg:>12.5}° spec {reference_deg:>12.5}° diff {err:.4}°");
    assert!(
        err <= DEG,
        "{what}: ours {ours_deg}°, spec §13.3 {reference_deg}° (> {DEG}°)"
    );
}

const METHODS: [(Method, &str); 2] = [
    (Method::Brent, "brent"),
    (Method::SeedSearch { step_deg: 2 }, "seed 2°"),
];

/// One row of spec §13.3's table: power, n, C_L (Case 1), D lbf, P_s Case 1, P_s δN = 0,
/// ε* deg, C_L,aero at ε*, α at ε* deg, δN* deg, P_s at ε* (ft/s).
type Row = (
    PowerSetting,
    f64,
    f64,
    f64,
    f64,
    f64,
    f64,
    f64,
    f64,
    f64,
    f64,
);

const TABLE_13_3: [Row; 6] = [
    (
        PowerSetting::Military,
        1.0,
        0.2045,
        5212.6,
        129.30,
        130.04,
        5.659,
        0.1982,
        1.964,
        3.695,
        130.56,
    ),
    (
        PowerSetting::Military,
        3.0,
        0.6134,
        19525.4,
        -196.10,
        -186.76,
        16.574,
        0.5952,
        9.905,
        6.669,
        -185.04,
    ),
    (
        PowerSetting::Military,
        5.0,
        1.0223,
        48151.0,
        -846.91,
        -820.23,
        26.427,
        0.9940,
        17.880,
        8.547,
        -817.21,
    ),
    (
        PowerSetting::MaxAfterburner,
        1.0,
        0.2045,
        5212.6,
        403.67,
        405.19,
        5.474,
        0.1917,
        1.833,
        3.641,
        406.22,
    ),
    (
        PowerSetting::MaxAfterburner,
        3.0,
        0.6134,
        19525.4,
        78.27,
        97.41,
        16.073,
        0.5763,
        9.525,
        6.548,
        100.85,
    ),
    (
        PowerSetting::MaxAfterburner,
        5.0,
        1.0223,
        48151.0,
        -572.54,
        -517.82,
        25.736,
        0.9641,
        17.282,
        8.454,
        -511.73,
    ),
];

#[test]
fn val_perf_13_3_flight_point_v_and_q() {
    let p = point();
    close("V ft/s", p.tas_m_s * FT_S_PER_M_S, 795.73, REL);
    let q_psf = p.qbar_pa / skyward_core::units::PA_PER_PSF;
    close("q lb/ft²", q_psf, 281.54, REL);
    let a = f15();
    close(
        "q·S lbf",
        p.qbar_pa * a.wing_area_m2() / N_PER_LBF,
        171_175.6,
        REL,
    );
}

#[test]
fn val_perf_13_3_table_case_1_case_2_and_optimum_both_optimisers() {
    let a = f15();
    for (power, n, cl1, d_lbf, ps1, ps2, eps, cl_eps, alpha, nozzle, ps3) in TABLE_13_3 {
        let tag = format!("{} n={n}", power.as_str());
        let p = perf(&a, power, Method::Brent);
        let c1 = p.specific_excess_power(n, Case::Traditional).unwrap();
        close(&format!("{tag} C_L case 1"), c1.balance.cl_aero, cl1, REL);
        close(
            &format!("{tag} D lbf"),
            c1.balance.drag_n / N_PER_LBF,
            d_lbf,
            REL,
        );
        close(
            &format!("{tag} Ps case 1"),
            c1.ps_m_s * FT_S_PER_M_S,
            ps1,
            REL,
        );
        let c2 = p.specific_excess_power(n, Case::Complete).unwrap();
        close(
            &format!("{tag} Ps δN=0"),
            c2.ps_m_s * FT_S_PER_M_S,
            ps2,
            REL,
        );
        for (method, name) in METHODS {
            let c3 = perf(&a, power, method)
                .specific_excess_power(n, Case::Vectored)
                .unwrap();
            let tag = format!("{tag} {name}");
            close_deg(
                &format!("{tag} ε*"),
                c3.balance.thrust_aoa_rad.to_degrees(),
                eps,
            );
            close(
                &format!("{tag} C_L,aero at ε*"),
                c3.balance.cl_aero,
                cl_eps,
                REL,
            );
            close_deg(
                &format!("{tag} α at ε*"),
                c3.balance.alpha_rad.to_degrees(),
                alpha,
            );
            close_deg(&format!("{tag} δN*"), c3.nozzle_rad.to_degrees(), nozzle);
            close(
                &format!("{tag} Ps at ε*"),
                c3.ps_m_s * FT_S_PER_M_S,
                ps3,
                REL,
            );
            assert!(c3.ps_m_s >= c2.ps_m_s, "{tag}: Case 3 below Case 2");
            assert_eq!(c3.limited_by, None, "{tag}: interior optimum");
        }
    }
}

/// Spec §13.3 analytic check: with a parabolic polar and no trim the optimum satisfies
/// tan ε* = 2·K·C_L,aero — to 4 digits (|Δ| ≤ 5e-5 on tan ε*, which lies in 0.09…0.5).
#[test]
fn val_perf_13_3_optimum_tan_eps_equals_2_k_cl_both_optimisers() {
    let a = f15();
    let mut worst = 0.0f64;
    for (power, n, ..) in TABLE_13_3 {
        for (method, name) in METHODS {
            let c3 = perf(&a, power, method)
                .specific_excess_power(n, Case::Vectored)
                .unwrap();
            let tan_eps = c3.balance.thrust_aoa_rad.tan();
            let two_k_cl = 2.0 * a.k * c3.balance.cl_aero;
            let diff = (tan_eps - two_k_cl).abs();
            worst = worst.max(diff);
            println!(
                "{} n={n} {name}: tan ε* {tan_eps:.6}  2KC_L {two_k_cl:.6}  |Δ| {diff:.1e}",
                power.as_str()
            );
            assert!(
                diff <= 5e-5,
                "{} n={n} {name}: tan ε* {tan_eps} vs 2KC_L {two_k_cl}",
                power.as_str()
            );
        }
    }
    println!("worst |tan ε* − 2KC_L| = {worst:.1e}");
}

#[test]
fn val_perf_13_3_sustained_turn_case_1_and_optimum() {
    let a = f15();
    // (power, n Case 1, rate Case 1 deg/s, n Case 3, rate Case 3 deg/s)
    for (power, n1, r1, n3, r3) in [
        (PowerSetting::Military, 2.0442, 4.130, 2.0762, 4.215),
        (PowerSetting::MaxAfterburner, 3.3052, 7.298, 3.4115, 7.556),
    ] {
        let tag = power.as_str();
        let s1 = perf(&a, power, Method::Brent)
            .sustained_turn(Case::Traditional)
            .unwrap();
        close(
            &format!("{tag} sustained n case 1"),
            s1.load_factor.unwrap(),
            n1,
            REL,
        );
        close(
            &format!("{tag} sustained rate case 1"),
            s1.turn_rate_rad_s.to_degrees(),
            r1,
            REL,
        );
        assert_eq!(s1.limited_by, Constraint::Thrust);
        for (method, name) in METHODS {
            let s3 = perf(&a, power, method)
                .sustained_turn(Case::Vectored)
                .unwrap();
            close(
                &format!("{tag} {name} sustained n case 3"),
                s3.load_factor.unwrap(),
                n3,
                REL,
            );
            close(
                &format!("{tag} {name} sustained rate case 3"),
                s3.turn_rate_rad_s.to_degrees(),
                r3,
                REL,
            );
            assert_eq!(s3.limited_by, Constraint::Thrust);
        }
    }
}

#[test]
fn val_perf_13_3_cruise_throttle_and_fuel_flow() {
    let a = f15();
    let p = perf(&a, PowerSetting::Military, Method::Brent);
    close(
        "1 g cruise throttle case 1",
        p.cruise_throttle_traditional().unwrap(),
        0.4782,
        REL,
    );
    let lbm_hr = |power| {
        let t = a.thrust(0.8, point().pressure_altitude_m, power).net_n;
        let kg_s = a.fuel_flow_kg_s(t, power);
        (
            kg_s * 3600.0 / skyward_core::units::KG_PER_LB,
            kg_s * 3600.0 / skyward_core::units::KG_PER_LB / (t / N_PER_LBF),
        )
    };
    let (mil, sfc_mil) = lbm_hr(PowerSetting::Military);
    let (ab, sfc_ab) = lbm_hr(PowerSetting::MaxAfterburner);
    close("fuel flow mil lbm/hr", mil, 10_079.7, REL);
    close("sfc mil", sfc_mil, 0.9247, REL);
    close("fuel flow max A/B lbm/hr", ab, 50_197.5, REL);
    close("sfc max A/B", sfc_ab, 2.1855, REL);
}

/// Independent atmosphere (spec §3's NASA 1962 constants, imperial, in this test): V and q at
/// M 0.8, 30,000 ft.
fn independent_v_q() -> (f64, f64) {
    let (t0, p0, lapse, r, g): (f64, f64, f64, f64, f64) =
        (518.67, 2116.22, 0.003_566_16, 1716.56, 32.174);
    let t = t0 - lapse * 30_000.0;
    let p = p0 * (t / t0).powf(g / (r * lapse));
    let v = 0.8 * (1.4 * r * t).sqrt();
    (v, 0.7 * p * 0.8 * 0.8)
}

/// Issue 10 item 6, physical cross-checks computed here, not by the code under test:
/// P_s(1 g) = V·(T − D)/W and the sustained turn rate = g·√(n² − 1)/V.
#[test]
fn val_perf_identities_ps_1g_and_sustained_turn_rate() {
    let a = f15();
    let (v_ft_s, q_psf) = independent_v_q();
    let (s_ft2, w_lb, cd0, k) = (608.0, 35_000.0, 0.02, 0.25);
    for (power, t_lbf) in [
        (PowerSetting::Military, 10_900.0),
        (PowerSetting::MaxAfterburner, 22_968.0),
    ] {
        let p = perf(&a, power, Method::Brent);
        let cl = w_lb / (q_psf * s_ft2);
        let d_lbf = q_psf * s_ft2 * (cd0 + k * cl * cl);
        let ps_indep = v_ft_s * (t_lbf - d_lbf) / w_lb;
        let ps = p
            .specific_excess_power(1.0, Case::Traditional)
            .unwrap()
            .ps_m_s
            * FT_S_PER_M_S;
        close(
            &format!("{} Ps(1 g) = V(T−D)/W", power.as_str()),
            ps,
            ps_indep,
            1e-4,
        );
        for case in [Case::Traditional, Case::Complete, Case::Vectored] {
            let s = p.sustained_turn(case).unwrap();
            let n = s.load_factor.unwrap();
            let rate_indep = 32.174 * (n * n - 1.0).sqrt() / v_ft_s;
            close(
                &format!("{} case {} χ̇ = g√(n²−1)/V", power.as_str(), case.number()),
                s.turn_rate_rad_s,
                rate_indep,
                1e-4,
            );
        }
    }
}

/// The orderings the seed's tables show (spec §13.1 items 2 and 4: P_s and sustained turn
/// rate Case 1 ≤ 2 ≤ 3, δN* growing with n) hold on the simple model, and
/// (item 3, 1 g agreement within 1 ft/s, is a property of the trimmed tabular model: the simple
/// model's §13.3 values themselves differ by 2.6 ft/s at max A/B, checked above), and
/// the instantaneous turn is lift-limited at M 0.8 / 30,000 ft (n = 1.6·q·S/W = 7.825 < 9).
#[test]
fn case_ordering_and_instantaneous_limit() {
    let a = f15();
    for power in [PowerSetting::Military, PowerSetting::MaxAfterburner] {
        let p = perf(&a, power, Method::Brent);
        for n in [1.0, 3.0, 5.0] {
            let ps: Vec<f64> = [Case::Traditional, Case::Complete, Case::Vectored]
                .map(|c| p.specific_excess_power(n, c).unwrap().ps_m_s)
                .to_vec();
            assert!(ps[0] <= ps[1] && ps[1] <= ps[2], "{ps:?}");
        }
        let i1 = p.instantaneous_turn(Case::Traditional).unwrap();
        let (v_ft_s, q_psf) = independent_v_q();
        let n_indep = 1.6 * q_psf * 608.0 / 35_000.0;
        close("instantaneous n case 1", i1.load_factor, n_indep, 1e-4);
        assert_eq!(i1.limited_by, Constraint::ClMax);
        // 9 g needs C_L = 9·W/(q·S) = 1.84 > 1.6: computed, flagged as not attainable.
        let ps9 = p.specific_excess_power(9.0, Case::Traditional).unwrap();
        assert_eq!(ps9.limited_by, Some(Constraint::ClMax));
        assert_eq!(
            p.specific_excess_power(5.0, Case::Traditional)
                .unwrap()
                .limited_by,
            None
        );
        let rate = 32.174 * (n_indep * n_indep - 1.0).sqrt() / v_ft_s;
        close("instantaneous rate case 1", i1.turn_rate_rad_s, rate, 1e-4);
        // Spec §13.1 item 4: the optimum nozzle angle grows with the load factor.
        let nozzle: Vec<f64> = [1.0, 3.0, 5.0]
            .map(|n| {
                p.specific_excess_power(n, Case::Vectored)
                    .unwrap()
                    .nozzle_rad
            })
            .to_vec();
        assert!(nozzle[0] < nozzle[1] && nozzle[1] < nozzle[2], "{nozzle:?}");
        // Sustained turn: Case 1 ≤ Case 2 ≤ Case 3.
        let sustained: Vec<f64> = [Case::Traditional, Case::Complete, Case::Vectored]
            .map(|c| p.sustained_turn(c).unwrap().turn_rate_rad_s)
            .to_vec();
        assert!(
            sustained[0] <= sustained[1] && sustained[1] <= sustained[2],
            "{sustained:?}"
        );
        let i3 = p.instantaneous_turn(Case::Vectored).unwrap();
        assert!(i3.load_factor >= p.instantaneous_turn(Case::Complete).unwrap().load_factor);
    }
}

#[test]
fn point_outside_the_mach_or_q_limit_names_the_limit() {
    let a = f15();
    let err = FlightPoint::new(2.6, 12_000.0)
        .unwrap()
        .check_envelope(&a.limits())
        .unwrap_err();
    assert!(err.to_string().starts_with("mach limit"), "{err}");
    let err = FlightPoint::new(2.0, 0.0)
        .unwrap()
        .check_envelope(&a.limits())
        .unwrap_err();
    assert!(
        err.to_string().starts_with("dynamic_pressure limit"),
        "{err}"
    );
    assert!(FlightPoint::new(0.8, 9144.0)
        .unwrap()
        .check_envelope(&a.limits())
        .is_ok());
}

/// Corner speed: q_c = n_max·W/(C_Lmax·S) (Case 1), M_c = √(q_c/(0.7·p)), V_c = M_c·a, with p and
/// a from the independent atmosphere; throttle required for a 1 g cruise equals the §13.3 cruise
/// throttle (Case 1) and Case 3 needs no more than Case 2.
#[test]
fn corner_speed_and_throttle_required_independent() {
    let a = f15();
    let p = perf(&a, PowerSetting::Military, Method::Brent);
    let (v_ft_s, q_psf) = independent_v_q();
    let pressure_psf = q_psf / (0.7 * 0.64);
    let a_ft_s = v_ft_s / 0.8;
    let q_corner = 9.0 * 35_000.0 / (1.6 * 608.0);
    let v_corner = (q_corner / (0.7 * pressure_psf)).sqrt() * a_ft_s;
    let ours = p.corner_speed_m_s(Case::Traditional).unwrap().unwrap() * FT_S_PER_M_S;
    close("corner speed case 1 ft/s", ours, v_corner, 1e-4);
    let c1 = p
        .throttle_required(1.0, Case::Traditional)
        .unwrap()
        .unwrap();
    close("throttle required 1 g case 1", c1, 0.4782, REL);
    let c2 = p.throttle_required(1.5, Case::Complete).unwrap().unwrap();
    let c3 = p.throttle_required(1.5, Case::Vectored).unwrap().unwrap();
    assert!(c3 <= c2 && c2 < 1.0, "{c2} {c3}");
    // 3 g cannot be sustained at military power here (P_s at 3 g is −196 ft/s).
    assert_eq!(p.throttle_required(3.0, Case::Vectored).unwrap(), None);
}
