//! Seed 001 acceptance (issue 10 item 6) on the bundled, calibrated `f15-stol`: Case 1 against
//! Tables I–IX, the *predicted* vectoring gains (Case 3 − Case 1, never fitted), the
//! identities of the seed's tables, and the calibration's fixed point. The thresholds are the
//! issue's; the current counts are in VALIDATION.md.

use skyward_aircraft::fighter_tvc::{FighterTvcFile, F15_STOL_FILE, F15_STOL_TOML};
use skyward_aircraft::{load_point_performance, parse_toml, PointPerformance, PowerSetting};
use skyward_core::units::{ft_to_m, M_PER_FT};
use skyward_perf::{FlightPoint, OptimiserSettings};
use skyward_studies::seed001::acceptance::{all_checks, case1_fit, gains, identities, Check};
use skyward_studies::seed001::calibrate::calibrate;
use skyward_studies::seed001::reference::Quantity;
use skyward_studies::seed001::tables::{compare, ComparisonRow};

fn rows() -> Vec<ComparisonRow> {
    let f15 = load_point_performance("f15-stol").unwrap();
    compare(f15.as_ref(), OptimiserSettings::default()).unwrap()
}

fn show(c: &Check) {
    println!("{}: {}/{} worst {}", c.name, c.passed, c.total, c.worst);
    for m in &c.misses {
        println!("   miss {}: {}", m.entry, m.reason);
    }
}

#[test]
fn val_seed001_tables_case1_within_5_percent_for_80_percent() {
    let rows = rows();
    let c = case1_fit(&rows);
    show(&c);
    assert_eq!(c.total, 99);
    assert!(c.ok(), "{}/{} within tolerance", c.passed, c.total);
    // 83/99 since the low-lift polar is read as its rows' parabolas (81/99 before).
    assert!(c.passed >= 83, "{}/{}", c.passed, c.total);
    // Independent check of one Case-1 value (eq 45 by hand from the model's own tables):
    // Table II, max A/B, 1 g: P_s = V (F_N − q̄S·C_D(W/q̄S)) / W.
    let f15 = load_point_performance("f15-stol").unwrap();
    let p = FlightPoint::new(0.8, ft_to_m(10_000.0)).unwrap();
    let qs = p.qbar_pa * f15.wing_area_m2();
    let w = f15.weight_n();
    let cl = w / qs;
    let drag = qs * f15.drag_coefficient_at(cl, 0.8, p.pressure_altitude_m);
    let t = f15.thrust(0.8, p.pressure_altitude_m, PowerSetting::MaxAfterburner);
    let ps_fps = p.tas_m_s * (t.net_n - drag) / w / M_PER_FT;
    let ours = rows
        .iter()
        .find(|r| {
            r.table == "II"
                && r.case == 1
                && r.power == PowerSetting::MaxAfterburner
                && r.quantity == Quantity::SpecificExcessPower(1)
        })
        .unwrap();
    assert!(
        (ours.value.unwrap() - ps_fps).abs() < 1e-9,
        "{ours:?} vs {ps_fps}"
    );
    assert!((ps_fps - 794.0).abs() < 0.05 * 794.0, "{ps_fps}");
}

#[test]
fn val_seed001_predicted_vectoring_gains() {
    let rows = rows();
    let (sign, factor) = gains(&rows);
    show(&sign);
    show(&factor);
    // Within a factor 1.5 for at least 70 % of the entries with a large seed gain (51/58).
    assert!(factor.total >= 50, "{}", factor.total);
    assert!(factor.ok(), "{}/{}", factor.passed, factor.total);
    assert!(factor.passed >= 51, "{}/{}", factor.passed, factor.total);
    // The seed's sign everywhere but Table IV at 1 g (86/88): there the seed prints a gain
    // of one print unit (−6 → −5 and 837 → 838 ft/s, a true gain between 0 and 2 ft/s) and
    // we predict Case 3 = Case 2 a few hundredths below Case 1, because our polar's drag
    // minimum (C_L 0.051) lies just below the 1 g C_L 0.0565, so the thrust tilt α costs more
    // along the path than it saves in induced drag (VALIDATION.md; the independent
    // computation is `val_seed001_case2_minus_case1_at_1g_is_the_thrust_tilt_balance`).
    assert!(
        sign.passed + 2 >= sign.total,
        "{}/{}",
        sign.passed,
        sign.total
    );
    for m in &sign.misses {
        assert!(
            m.entry.starts_with("IV ") && m.entry.ends_with("ps_1g_fps"),
            "{m:?}"
        );
        assert!(m.reason.contains("seed +1.00"), "{m:?}");
    }
    for r in rows.chunks(3) {
        if r[0].table == "IV" && r[0].quantity == Quantity::SpecificExcessPower(1) {
            let gain = r[2].value.unwrap() - r[0].value.unwrap();
            assert!(gain.abs() < 0.1, "{} {gain}", r[0].power.as_str());
        }
    }
}

/// Each polar row below C_L 0.4 is its least-squares parabola through the row's cells with
/// C_L ≤ 0.4 (normal equations solved here by Cramer's rule, independent of the model's SVD):
/// the model's slope dC_D,polar/dC_L at Table IX's 1 g C_L (Mach 1.4 holds row 8, Mach 1.0)
/// is that parabola's, 0.009, where the chord of the two cells around it is 0.040.
#[test]
fn val_seed001_low_lift_polar_is_the_parabola_of_the_cells() {
    let file: FighterTvcFile = parse_toml(F15_STOL_TOML, F15_STOL_FILE).unwrap();
    let model = file.to_si().unwrap();
    let polar = &file.aero.polar;
    let fit = polar.low_lift.as_ref().unwrap();
    assert_eq!((fit.fit_cl_max, fit.blend_from_cl), (0.4, 0.3));
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    for (row, &mach) in polar.mach.iter().enumerate() {
        let cells: Vec<(f64, f64)> = polar
            .cl
            .iter()
            .zip(&polar.cd.values[row])
            .filter(|(c, _)| **c <= 0.4)
            .map(|(c, v)| (*c, *v))
            .collect();
        let sum = |k: i32, with_y: bool| -> f64 {
            cells
                .iter()
                .map(|(x, y)| x.powi(k) * if with_y { *y } else { 1.0 })
                .sum()
        };
        let m = [
            [sum(0, false), sum(1, false), sum(2, false)],
            [sum(1, false), sum(2, false), sum(3, false)],
            [sum(2, false), sum(3, false), sum(4, false)],
        ];
        let rhs = [sum(0, true), sum(1, true), sum(2, true)];
        let d = det3(m);
        let coef: Vec<f64> = (0..3)
            .map(|k| {
                let mut mk = m;
                for (i, r) in mk.iter_mut().enumerate() {
                    r[k] = rhs[i];
                }
                det3(mk) / d
            })
            .collect();
        let parabola = |x: f64| coef[0] + coef[1] * x + coef[2] * x * x;
        for x in [0.0, 0.0565, 0.0668, 0.1, 0.2, 0.3] {
            let ours = model.polar_cd(x, mach);
            assert!(
                (ours - parabola(x)).abs() < 1e-12,
                "row {row} C_L {x}: {ours}"
            );
        }
        // From C_L 0.4 on the table's own cells.
        for (j, &c) in polar.cl.iter().enumerate().filter(|(_, c)| **c >= 0.4) {
            let cell = polar.cd.values[row][j];
            assert!((model.polar_cd(c, mach) - cell).abs() < 1e-12, "{row} {c}");
        }
    }
    let h = 1e-6;
    let slope = (model.polar_cd(0.0668 + h, 1.4) - model.polar_cd(0.0668 - h, 1.4)) / (2.0 * h);
    let chord = (0.0389 - 0.0369) / 0.05;
    println!("row 8 slope at C_L 0.0668: parabola {slope:.5}, chord {chord:.5}");
    assert!((slope - 0.0090).abs() < 5e-4, "{slope}");
    assert!(slope < 0.25 * chord);
}

/// Case 2 at 1 g without the code under test: with τ = 0 and the nozzle on the centre of
/// gravity's height (the bundled geometry) δN = 0 makes no nozzle moment, so no canard lift,
/// and Case 2 is q̄S·C_L(α) + F_g·sin α = W solved here by bisection on α, then
/// P_s = V·(F_g·cos α − D(C_L(α)) − (F_g − F_N))/W. It equals `perf tables`' Case 2 at every
/// 1 g entry, and Case 2 − Case 1 follows the small-angle balance F_g·α·(s − α/2)·V/W of the
/// thrust-lift saving (s = dC_D/dC_L times q̄S) against the axial loss: negative at Table IV,
/// where s < α/2.
#[test]
fn val_seed001_case2_minus_case1_at_1g_is_the_thrust_tilt_balance() {
    let file: FighterTvcFile = parse_toml(F15_STOL_TOML, F15_STOL_FILE).unwrap();
    assert_eq!(file.geometry.thrust_angle_deg, 0.0);
    assert_eq!(file.geometry.nozzle_z_ft, 0.0);
    let model = file.to_si().unwrap();
    let rows = rows();
    let mut checked = 0;
    for r in rows.chunks(3) {
        if r[0].quantity != Quantity::SpecificExcessPower(1) {
            continue;
        }
        let (mach, power) = (r[0].mach, r[0].power);
        let p = FlightPoint::new(mach, ft_to_m(r[0].altitude_ft)).unwrap();
        let h = p.pressure_altitude_m;
        let qs = p.qbar_pa * model.wing_area_m2();
        let w = model.weight_n();
        let t = model.thrust(mach, h, power);
        let lift = |a: f64| qs * model.lift_coefficient(a, mach) + t.gross_n * a.sin() - w;
        let (mut lo, mut hi) = (-0.3_f64, 0.3_f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if lift(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let alpha = 0.5 * (lo + hi);
        let cl = model.lift_coefficient(alpha, mach);
        let drag = qs * model.drag_coefficient_at(cl, mach, h);
        let axial = t.gross_n * alpha.cos() - drag - (t.gross_n - t.net_n);
        let case2_fps = p.tas_m_s * axial / w / M_PER_FT;
        let ours2 = r[1].value.unwrap();
        assert!(
            (ours2 - case2_fps).abs() < 1e-6,
            "{} {}: {ours2} vs {case2_fps}",
            r[0].table,
            power.as_str()
        );
        // Small-angle prediction of Case 2 − Case 1 from the local polar slope.
        let cl1 = w / qs;
        let dh = 1e-6;
        let s = (model.drag_coefficient_at(cl1 + dh, mach, h)
            - model.drag_coefficient_at(cl1 - dh, mach, h))
            / (2.0 * dh);
        let predicted = p.tas_m_s * t.gross_n * alpha * (s - alpha / 2.0) / w / M_PER_FT;
        let actual = ours2 - r[0].value.unwrap();
        println!(
            "{:5} {:6} alpha {:.3} deg, s {s:.4}: Case 2 − Case 1 {actual:+.3}, small-angle {predicted:+.3} ft/s",
            r[0].table,
            power.as_str(),
            alpha.to_degrees()
        );
        assert!((actual - predicted).abs() < 0.02, "{actual} vs {predicted}");
        if r[0].table == "IV" {
            assert!(s < alpha / 2.0 && actual < 0.0, "{s} {alpha} {actual}");
        }
        checked += 1;
    }
    assert_eq!(checked, 18);
}

#[test]
fn val_seed001_identities_of_the_tables() {
    let rows = rows();
    let checks = identities(&rows);
    for c in &checks {
        show(c);
    }
    let by = |name: &str| checks.iter().find(|c| c.name.starts_with(name)).unwrap();
    // Case 3 ≥ Case 2 everywhere, Case 2 ≥ Case 1 where the seed shows it.
    assert!(by("Case 3 ≥ Case 2").ok());
    assert!(by("Case 2 ≥ Case 1").ok());
    // The optimum nozzle angle grows with the load factor in every table and power.
    assert!(by("optimum nozzle").ok());
    // The 9 g cap binds in Table III max A/B, Cases 2 and 3.
    assert!(by("9 g cap").ok());
    // At 1 g the Cases agree within 1 ft/s at every point (18/18, worst 0.75 ft/s, Table V
    // max A/B) and the optimum nozzle angle is at most 1° (spec §13.1 item 3) at 16 of 18,
    // at most 1.8° at all (Table V 1.7°; the seed prints 1° at Tables IV–VI).
    let one_g = by("P_s at 1 g");
    assert!(one_g.ok(), "{}/{}", one_g.passed, one_g.total);
    assert_eq!(one_g.total, 18);
    let mut within_1_deg = 0;
    for r in rows.chunks(3) {
        if r[0].quantity == Quantity::SpecificExcessPower(1) {
            let v: Vec<f64> = r.iter().map(|x| x.value.unwrap()).collect();
            let spread = v.iter().cloned().fold(f64::MIN, f64::max)
                - v.iter().cloned().fold(f64::MAX, f64::min);
            assert!(spread <= 1.0, "{} {:?}", r[0].table, v);
            let nozzle = r[2].nozzle_deg;
            assert!(nozzle.abs() <= 1.8, "{} {nozzle}", r[0].table);
            within_1_deg += usize::from(nozzle.abs() <= 1.0);
        }
    }
    assert!(within_1_deg >= 16, "{within_1_deg}");
    assert_eq!(all_checks(&rows).len(), 8);
}

#[test]
fn val_seed001_sustained_turn_rate_is_kinematic() {
    let rows = rows();
    let mut n_checked = 0;
    for (n_row, rate_row) in rows
        .iter()
        .filter(|r| r.quantity == Quantity::SustainedLoadFactor)
        .zip(
            rows.iter()
                .filter(|r| r.quantity == Quantity::SustainedTurnRate),
        )
    {
        let (Some(n), Some(rate)) = (n_row.value, rate_row.value) else {
            continue;
        };
        let p = FlightPoint::new(n_row.mach, ft_to_m(n_row.altitude_ft)).unwrap();
        let expected = (skyward_perf::G_M_S2 * (n * n - 1.0).sqrt() / p.tas_m_s).to_degrees();
        assert!((rate - expected).abs() < 1e-9, "{rate} vs {expected}");
        n_checked += 1;
    }
    assert!(n_checked >= 40, "{n_checked}");
}

#[test]
fn calibration_is_case1_only_and_at_its_fixed_point() {
    let file: FighterTvcFile = parse_toml(F15_STOL_TOML, F15_STOL_FILE).unwrap();
    let cal = calibrate(&file).unwrap();
    assert_eq!(cal.equations, 73);
    // The bundled file is the calibration's output: re-fitting it changes nothing.
    for p in &cal.parameters {
        assert!((p.cd0_after - p.cd0_before).abs() < 1e-5, "{p:?}");
        assert!((p.scale_after - p.scale_before).abs() < 1e-4, "{p:?}");
        assert!((p.cl4_after - p.cl4_before).abs() < 1e-5, "{p:?}");
    }
    // Only the drag calibration differs from the input: geometry, weight, thrust untouched.
    let mut same = cal.file.clone();
    same.aero.calibration = file.aero.calibration.clone();
    assert_eq!(same, file);
    // The weight is the seed's 35,000 lb, not a fitted value.
    assert_eq!(file.reference.weight_lb, 35_000.0);
}
