//! Seed 001 acceptance (issue 10 item 6) on the bundled, calibrated `f15-stol`: Case 1 against
//! Tables I–IX, the *predicted* vectoring gains (Case 3 − Case 1, never fitted), the
//! identities of the seed's tables, and the calibration's fixed point. The thresholds are the
//! issue's; the current counts are in VALIDATION.md.

use skyward_aircraft::fighter_tvc::{FighterTvcFile, F15_STOL_FILE, F15_STOL_TOML};
use skyward_aircraft::{load_point_performance, parse_toml, PowerSetting};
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
    // Within a factor 1.5 for at least 70 % of the entries with a large seed gain.
    assert!(factor.total >= 50, "{}", factor.total);
    assert!(factor.ok(), "{}/{}", factor.passed, factor.total);
    // The seed's sign wherever the seed shows a gain; the three misses are P_s at 1 g where
    // the seed prints a zero gain and we predict 1–8 ft/s (VALIDATION.md).
    assert!(
        sign.passed + 3 >= sign.total,
        "{}/{}",
        sign.passed,
        sign.total
    );
    for m in &sign.misses {
        assert!(m.entry.ends_with("ps_1g_fps"), "{m:?}");
        assert!(m.reason.contains("seed +0.00"), "{m:?}");
    }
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
    // At 1 g the Cases agree within 1 ft/s at 12 of 18 points; the rest within 8 ft/s
    // (supersonic: VALIDATION.md explains the piecewise-linear polar's slope at C_L → 0).
    let one_g = by("P_s at 1 g");
    assert!(one_g.passed >= 12, "{}/{}", one_g.passed, one_g.total);
    for r in rows.chunks(3) {
        if r[0].quantity == Quantity::SpecificExcessPower(1) {
            let v: Vec<f64> = r.iter().map(|x| x.value.unwrap()).collect();
            let spread = v.iter().cloned().fold(f64::MIN, f64::max)
                - v.iter().cloned().fold(f64::MAX, f64::min);
            assert!(spread < 8.0, "{} {:?}", r[0].table, v);
        }
    }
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
