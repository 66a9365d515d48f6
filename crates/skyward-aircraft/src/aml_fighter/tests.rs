//! Tests of the AML fighter form: the bundled files load, lookups at nodes equal the file's
//! values, AERF4 blending and clamping, SBDEF/SLAPDF boundaries, validation errors with
//! file:line:field, and the envelope error naming the table.

use super::*;
use skyward_core::units::{ft_to_m, M_PER_FT, N_PER_LBF};
use skyward_data::load::parse_toml;

fn generic_file() -> AmlFighterFile {
    parse_toml(GENERIC_FIGHTER_TOML, GENERIC_FIGHTER_FILE).unwrap()
}
fn f4e_file() -> AmlFighterFile {
    parse_toml(F4E_TOML, F4E_FILE).unwrap()
}

#[test]
fn bundled_aircraft_load_with_their_identity() {
    let g = AmlFighter::from_toml(GENERIC_FIGHTER_TOML, GENERIC_FIGHTER_FILE).unwrap();
    assert_eq!(g.id, "GENF");
    assert!(g.name.contains("synthetic"), "{}", g.name);
    let f = AmlFighter::from_toml(F4E_TOML, F4E_FILE).unwrap();
    assert_eq!(f.id, "F-4E");
    // 530 ft² = 49.2386 m²; 40,870 lb.
    assert!((f.wing_area_m2 - 530.0 * M_PER_FT * M_PER_FT).abs() < 1e-12);
    assert!((f.reference_weight_n / N_PER_LBF - 40_870.0).abs() < 1e-9);
    assert_eq!(f.engine_count, 2);
    assert_eq!(f.weapons[0].name, "W1 M61A1 gun");
    assert!((f.rates.p_max_rad_s.to_degrees() - 90.0).abs() < 1e-12);
    assert!(crate::load_aml_fighter("f4e").is_ok());
    assert!(crate::load_aml_fighter("generic-fighter").is_ok());
    let err = crate::load_aml_fighter("example-glider").unwrap_err();
    assert!(err.to_string().contains("aml_fighter"), "{err}");
}

#[test]
fn lookups_at_nodes_equal_the_file_values() {
    let file = f4e_file();
    let a = file.to_si().unwrap();
    let g = &file.grids;
    for (i, &h_ft) in g.lf_alt_ft.iter().enumerate() {
        for (j, &m) in g.lf_mach.iter().enumerate() {
            let h = ft_to_m(h_ft);
            assert_eq!(
                a.load_factor_max(m, h).unwrap(),
                file.load_factor.max_g[i][j]
            );
            assert_eq!(
                a.load_factor_sustained(m, h).unwrap(),
                file.load_factor.sustained_g[i][j]
            );
        }
    }
    for (i, &h_ft) in g.thrust_alt_ft.iter().enumerate() {
        for (j, &m) in g.thrust_mach.iter().enumerate() {
            let h = ft_to_m(h_ft);
            let t = a.thrust_n(Throttle::Afterburner, m, h).unwrap() / N_PER_LBF;
            assert!((t - 2.0 * file.thrust.ab_lbf[i][j]).abs() < 1e-9, "{t}");
            let t = a.thrust_n(Throttle::Idle, m, h).unwrap() / N_PER_LBF;
            assert!((t - 2.0 * file.thrust.idle_lbf[i][j]).abs() < 1e-9, "{t}");
            let t = a.thrust_n(Throttle::Military, m, h).unwrap() / N_PER_LBF;
            assert!((t - 2.0 * file.thrust.mil_lbf[i][j]).abs() < 1e-9, "{t}");
        }
        assert_eq!(a.cl_max(g.thrust_mach[i]).unwrap(), file.limits.cl_max[i]);
    }
    // Aero at nodes: slats fully out (M ≤ 0.6 for the F-4E) gives the extended table, above
    // M 0.8 the retracted one; no speed brake.
    for (i, &cl) in g.aero_cl.iter().enumerate() {
        for (j, &m) in g.aero_mach.iter().enumerate() {
            let p = a.aero(cl, m, ft_to_m(20_000.0), 0.0).unwrap();
            if p.cl_clamped {
                continue;
            }
            let (alpha, cd) = if m <= 0.6 {
                (&file.aero.alpha_extended_deg, &file.aero.cd_extended)
            } else if m >= 0.8 {
                (&file.aero.alpha_retracted_deg, &file.aero.cd_retracted)
            } else {
                continue;
            };
            assert!((p.alpha_rad.to_degrees() - alpha[i][j]).abs() < 1e-12);
            assert_eq!(p.cd, cd[i][j]);
        }
    }
    // Dive-recovery table at nodes; none above 45,000 ft.
    let rec = a
        .dive_recovery_angle_rad(0.8, ft_to_m(20_000.0))
        .unwrap()
        .unwrap();
    assert!((rec.to_degrees() - file.limits.dive_recovery_deg[4][2]).abs() < 1e-12);
    assert_eq!(
        a.dive_recovery_angle_rad(0.8, ft_to_m(46_000.0)).unwrap(),
        None
    );
    let (lo, hi) = a.mach_limits(ft_to_m(30_000.0)).unwrap();
    assert_eq!((lo, hi), (file.limits.mach_min[6], file.limits.mach_max[6]));
}

#[test]
fn aero_blends_clamps_and_adds_the_speed_brake() {
    let file = f4e_file();
    let a = file.to_si().unwrap();
    let h = ft_to_m(20_000.0);
    // M 0.7: slat fraction (0.8 − 0.7)/(0.8 − 0.6) = 0.5; between Mach nodes 0.5 and 0.8.
    let p = a.aero(0.5, 0.7, h, 0.0).unwrap();
    assert!((p.flap_fraction - 0.5).abs() < 1e-12);
    let lerp = |t: &[Vec<f64>]| {
        let i = 5; // C_L = 0.5
        let (lo, hi) = (t[i][1], t[i][2]); // M 0.5, 0.8
        lo + (0.7 - 0.5) / 0.3 * (hi - lo)
    };
    let cd = lerp(&file.aero.cd_retracted)
        + 0.5 * (lerp(&file.aero.cd_extended) - lerp(&file.aero.cd_retracted));
    assert!((p.cd - cd).abs() < 1e-12, "{} vs {cd}", p.cd);
    // Above C_Lmax the request is clamped and reported.
    let cl_max = a.cl_max(0.9).unwrap();
    let q = a.aero(1.9, 0.9, h, 0.0).unwrap();
    assert!(q.cl_clamped && q.cl == cl_max && q.cl_max == cl_max);
    // Negative C_L: α = C_L/C_Lα with C_Lα = 0.2/(α(0.3) − α(0.1)); C_D of |C_L|.
    let neg = a.aero(-0.2, 0.9, h, 0.0).unwrap();
    let al = &file.aero.alpha_retracted_deg;
    let slope_per_deg = 0.2 / (al[3][3] - al[1][3]);
    assert!((neg.alpha_rad.to_degrees() - (-0.2 / slope_per_deg)).abs() < 1e-12);
    assert_eq!(neg.cd, a.aero(0.2, 0.9, h, 0.0).unwrap().cd);
    // Speed brake: fraction × SBCDR(M).
    let sb = a.aero(0.5, 0.9, h, 0.4).unwrap();
    let base = a.aero(0.5, 0.9, h, 0.0).unwrap();
    let inc = 0.4 * a.speed_brake_cd_full(0.9).unwrap();
    assert!((sb.cd - base.cd - inc).abs() < 1e-15 && sb.cd_speed_brake == inc);
}

#[test]
fn sbdef_boundaries_and_continuity() {
    let a = generic_file().to_si().unwrap();
    let s = &a.speed_brake;
    // Spec §4.18: 0.70/0.88/1.44 at sea level, 2.485/2.545/3.15 at 60,000 ft.
    let sl = (
        s.full.mach_at(0.0),
        s.change.mach_at(0.0),
        s.zero.mach_at(0.0),
    );
    assert!(
        (sl.0 - 0.70).abs() < 1e-12 && (sl.1 - 0.88).abs() < 1e-12 && (sl.2 - 1.44).abs() < 1e-12
    );
    let top = ft_to_m(60_000.0);
    let hi = (
        s.full.mach_at(top),
        s.change.mach_at(top),
        s.zero.mach_at(top),
    );
    assert!(
        (hi.0 - 2.485).abs() < 1e-12 && (hi.1 - 2.545).abs() < 1e-12 && (hi.2 - 3.15).abs() < 1e-12
    );
    // Continuous at 30,000 ft.
    let p = ft_to_m(30_000.0);
    for line in [s.full, s.change, s.zero] {
        assert!((line.mach_at(p - 1e-6) - line.mach_at(p + 1e-6)).abs() < 1e-9);
    }
    // Fraction 1 at/below M_m, 0 at/above M_0, f_c = 0.5 on M_c, linear between.
    assert_eq!(a.speed_brake_fraction(0.70, 0.0), 1.0);
    assert_eq!(a.speed_brake_fraction(0.3, 0.0), 1.0);
    assert_eq!(a.speed_brake_fraction(1.44, 0.0), 0.0);
    assert_eq!(a.speed_brake_fraction(2.0, 0.0), 0.0);
    assert!((a.speed_brake_fraction(0.88, 0.0) - 0.5).abs() < 1e-12);
    assert!((a.speed_brake_fraction(0.79, 0.0) - 0.75).abs() < 1e-12);
    assert!((a.speed_brake_fraction(1.16, 0.0) - 0.25).abs() < 1e-12);
}

#[test]
fn slapdf_boundaries() {
    let f = f4e_file().to_si().unwrap();
    assert_eq!(f.flap_fraction(0.6, 1000.0), 1.0);
    assert_eq!(f.flap_fraction(0.3, 1000.0), 1.0);
    assert_eq!(f.flap_fraction(0.8, 1000.0), 0.0);
    assert_eq!(f.flap_fraction(1.5, 1000.0), 0.0);
    assert!((f.flap_fraction(0.75, 1000.0) - 0.25).abs() < 1e-12);
    // No slats: always retracted.
    let g = generic_file().to_si().unwrap();
    assert_eq!(g.flap_fraction(0.2, 0.0), 0.0);
    assert_eq!(g.flap_fraction(0.0, 0.0), 0.0);
}

#[test]
fn leaving_the_envelope_names_the_table_and_value() {
    let a = f4e_file().to_si().unwrap();
    let e = a.load_factor_max(0.8, ft_to_m(58_000.0)).unwrap_err();
    assert_eq!(e.table, "load_factor.max_g");
    assert_eq!(e.argument, TableArgument::AltitudeFt);
    assert!((e.value - 58_000.0).abs() < 1e-6 && e.max == 55_000.0);
    assert_eq!(
        e.to_string(),
        format!(
            "F-4E: altitude {} ft is outside table 'load_factor.max_g' (0…55000 ft)",
            e.value
        )
    );
    let e = a.aero(0.5, 2.1, 1000.0, 0.0).unwrap_err();
    assert_eq!(
        (e.table, e.argument, e.value),
        ("aero.cd_retracted", TableArgument::Mach, 2.1)
    );
    let e = a.thrust_n(Throttle::Idle, 0.1, 1000.0).unwrap_err();
    assert_eq!((e.table, e.value, e.min), ("thrust.idle_lbf", 0.1, 0.2));
    // Negative altitude: AERF4's error exit 4.
    let e = a.thrust_n(Throttle::Idle, 0.5, -10.0).unwrap_err();
    assert_eq!(e.argument, TableArgument::AltitudeFt);
    // With out_of_range = "clamp" the edge value is held.
    let clamped = F4E_TOML.replace("out_of_range = \"error\"", "out_of_range = \"clamp\"");
    let c = AmlFighter::from_toml(&clamped, "c.toml").unwrap();
    assert_eq!(
        c.load_factor_max(0.8, ft_to_m(58_000.0)).unwrap(),
        c.load_factor_max(0.8, ft_to_m(55_000.0)).unwrap()
    );
}

#[test]
fn validation_reports_every_problem_with_file_line_and_field() {
    let text = F4E_TOML
        .replace("wing_area_ft2 = 530.0", "wing_area_ft2 = -530.0")
        .replace("p_max_deg_s = 90.0", "p_max_deg_s = 0.0")
        .replace("range_max_ft = 3000.0", "range_max_ft = 100.0")
        .replace("fraction_at_mc = 0.5", "fraction_at_mc = 1.5");
    let text = text.replacen("lf_mach = [0.2, 0.5, 0.8", "lf_mach = [0.2, 0.9, 0.8", 1);
    let Err(DataError::Invalid { report, file }) = AmlFighter::from_toml(&text, "bad.toml") else {
        panic!("expected Invalid");
    };
    assert_eq!(file, "bad.toml");
    let fields: Vec<_> = report.problems().iter().map(|p| p.field.as_str()).collect();
    assert_eq!(
        fields,
        [
            "reference.wing_area_ft2",
            "grids.lf_mach[2]",
            "speed_brake.fraction_at_mc",
            "rates.p_max_deg_s",
            "weapon[0].range_max_ft",
        ]
    );
    let line_of = |needle: &str| text[..text.find(needle).unwrap()].matches('\n').count() + 1;
    assert_eq!(
        report.problems()[0].location.map(|l| l.0),
        Some(line_of("wing_area_ft2 = -530"))
    );
    assert_eq!(
        report.problems()[3].location.map(|l| l.0),
        Some(line_of("p_max_deg_s = 0.0"))
    );
    let rendered = report.render("bad.toml");
    assert!(
        rendered.starts_with(&format!("bad.toml:{}:", line_of("wing_area_ft2 = -530"))),
        "{rendered}"
    );
    // A ragged table and a wrong count of weapons.
    let ragged = F4E_TOML.replacen("[0.96, 5.76, ", "[5.76, ", 1);
    let Err(DataError::Invalid { report, .. }) = AmlFighter::from_toml(&ragged, "r.toml") else {
        panic!("expected Invalid");
    };
    assert_eq!(report.problems()[0].field, "load_factor.max_g[0]");
    // Unknown fields are schema errors with line and field.
    let unknown = F4E_TOML.replace("engine_count = 2", "engine_count = 2\nengines = 2");
    match AmlFighter::from_toml(&unknown, "u.toml") {
        Err(DataError::Parse { field, line, .. }) => {
            assert_eq!(field, "reference.engines");
            assert_eq!(
                line,
                unknown[..unknown.find("engines = 2").unwrap()]
                    .matches('\n')
                    .count()
                    + 1
            );
        }
        other => panic!("expected Parse, got {other:?}"),
    }
}

/// The bundled F-4E-class tables against the seed's Figure 11 (t = 58 s): the aircraft-data
/// values the sample prints at the two flight conditions (spec §10). The tables are a model
/// fitted to these points among public figures, so they agree within the fit, not exactly.
#[test]
fn val_f4e_tables_against_figure_11() {
    let a = f4e_file().to_si().unwrap();
    // (Mach, altitude ft, n_max, n_sust, two-engine thrust lb, throttle) as printed.
    let rows = [
        (
            "attacker",
            0.80,
            18_096.4,
            5.46,
            3.64,
            23_474.6,
            Throttle::Afterburner,
        ),
        ("target", 0.63, 19_922.9, 4.00, 2.49, -617.8, Throttle::Idle),
    ];
    println!("Figure 11 vs data/aircraft/f4e.toml: n_max, n_sust, thrust (printed → ours)");
    for (who, m, h_ft, n_max, n_sus, thrust, throttle) in rows {
        let h = ft_to_m(h_ft);
        let ours = (
            a.load_factor_max(m, h).unwrap(),
            a.load_factor_sustained(m, h).unwrap(),
            a.thrust_n(throttle, m, h).unwrap() / N_PER_LBF,
        );
        println!(
            "  {who:<8} M {m} / {h_ft} ft: n_max {n_max} → {:.2}, n_sust {n_sus} → {:.2}, T {thrust} → {:.1} lb",
            ours.0, ours.1, ours.2
        );
        assert!((ours.0 - n_max).abs() < 0.35, "{who} n_max {}", ours.0);
        assert!((ours.1 - n_sus).abs() < 0.45, "{who} n_sust {}", ours.1);
        assert!(
            (ours.2 - thrust).abs() < 0.05 * thrust.abs().max(10_000.0),
            "{who} T {}",
            ours.2
        );
    }
}
