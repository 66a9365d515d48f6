//! `skyward perf envelope` and the demo's performance section (issue 10 item 5): CSV columns
//! and values (spec §13.3 P_s at M 0.8 / 30,000 ft; the 1 g level maximum speed of
//! skyward-perf's closed-form test), chart files and their labels, exit 2 on bad flags.

use super::*;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("skyward-perf-envelope-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Rows of a CSV as header → values maps.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

const SMALL: [&str; 20] = [
    "perf",
    "envelope",
    "--power",
    "max-ab",
    "--mach-min",
    "0.2",
    "--mach-max",
    "2.4",
    "--mach-steps",
    "12",
    "--alt-max-ft",
    "30000",
    "--alt-steps",
    "4",
    "--load-factors",
    "1,3",
    "--doghouse-alt-ft",
    "10000",
    "--doghouse-steps",
    "15",
];

#[test]
fn envelope_csv_columns_values_and_charts() {
    let (grid, env, dog, svg) = (
        tmp("grid.csv"),
        tmp("envelope.csv"),
        tmp("doghouse.csv"),
        tmp("svg"),
    );
    let mut args: Vec<&str> = SMALL.to_vec();
    let paths = [&grid, &env, &dog, &svg].map(|p| p.to_str().unwrap().to_string());
    for (flag, path) in ["--csv", "--envelope-csv", "--doghouse-csv", "--svg"]
        .iter()
        .zip(&paths)
    {
        args.extend_from_slice(&[flag, path]);
    }
    let (stdout, _) = run(&args, 0);
    assert!(stdout.contains("12 × 4 grid"), "{stdout}");
    assert!(stdout.contains("charts written"), "{stdout}");

    let (h, rows) = read_csv(&grid);
    assert_eq!(
        h,
        [
            "mach",
            "altitude_ft",
            "load_factor",
            "case",
            "ps_fps",
            "nozzle_deg",
            "lift_limit_load_factor",
            "attainable"
        ]
    );
    // Spec §13.3, M 0.8 at 30,000 ft, max A/B, Case 1: P_s 403.67 ft/s at 1 g, 78.27 at 3 g.
    let find = |mach: f64, alt: f64, n: f64, case: f64| {
        rows.iter()
            .find(|r| {
                (r[0] - mach).abs() < 1e-9 && (r[1] - alt).abs() < 1e-6 && r[2] == n && r[3] == case
            })
            .unwrap_or_else(|| panic!("no row M {mach} {alt} ft n {n} case {case}"))
            .clone()
    };
    for (n, ps) in [(1.0, 403.67), (3.0, 78.27)] {
        let r = find(0.8, 30_000.0, n, 1.0);
        assert!(((r[4] - ps) / ps).abs() < 5e-4, "{r:?} vs {ps}");
        assert_eq!(r[7], 1.0);
        assert_eq!(r[5], 0.0);
        // Case 3 is never below Case 2.
        assert!(find(0.8, 30_000.0, n, 3.0)[4] >= find(0.8, 30_000.0, n, 2.0)[4]);
    }
    // 12 Machs × 4 altitudes × 2 load factors × 3 Cases, less the points where n g needs
    // more than C_Lmax can lift (no rows).
    assert!(rows.len() <= 288 && rows.len() > 200, "{}", rows.len());

    let (h, rows) = read_csv(&env);
    assert_eq!(
        h,
        [
            "load_factor",
            "case",
            "altitude_ft",
            "mach_low",
            "mach_high",
            "low_limit_code",
            "high_limit_code"
        ]
    );
    // 1 g, Case 1, 10,000 ft: from the grid's first Mach (code −1: the stall, M 0.188, lies
    // below M 0.2) to the level maximum speed (code 0), M 1.3536253 by bisection on thrust =
    // drag (skyward-perf's envelope test).
    let r = rows
        .iter()
        .find(|r| r[0] == 1.0 && r[1] == 1.0 && (r[2] - 10_000.0).abs() < 1e-6)
        .unwrap();
    assert!((r[4] - 1.353_625_3).abs() < 1e-6, "{r:?}");
    assert_eq!((r[3], r[5], r[6]), (0.2, -1.0, 0.0));

    let (h, rows) = read_csv(&dog);
    for name in [
        "altitude_ft",
        "case",
        "mach",
        "tas_kt",
        "sustained_load_factor",
        "sustained_turn_rate_dps",
        "lift_limit_turn_rate_dps",
        "structure_limit_turn_rate_dps",
        "instantaneous_turn_rate_dps",
        "within_limits",
    ] {
        col(&h, name);
    }
    assert_eq!(rows.len(), 3 * 15);
    // Sustained turn rate = g·√(n² − 1)/V, V from tas_kt (g = 32.174 ft/s²).
    let (n_i, rate_i, v_i) = (
        col(&h, "sustained_load_factor"),
        col(&h, "sustained_turn_rate_dps"),
        col(&h, "tas_kt"),
    );
    for r in &rows {
        let n = r[n_i];
        if n >= 1.0 {
            let v_fps = r[v_i] * 1852.0 / 3600.0 / 0.3048;
            let rate = (32.174_048_556 * (n * n - 1.0).sqrt() / v_fps).to_degrees();
            assert!((r[rate_i] - rate).abs() < 1e-9 * rate.max(1.0), "{r:?}");
        }
    }

    for f in [
        "ps_map_n1_case1.svg",
        "ps_map_n3_case3.svg",
        "envelope.svg",
        "doghouse_10000ft.svg",
    ] {
        let text = std::fs::read_to_string(svg.join(f)).unwrap();
        assert!(text.contains("Mach number"), "{f}");
        assert!(text.contains("q limit"), "{f}");
        assert!(!text.contains("NaN"), "{f}");
    }
    let dog = std::fs::read_to_string(svg.join("doghouse_10000ft.svg")).unwrap();
    for label in [
        "turn rate (deg/s)",
        "structural limit n = 9",
        "lift limit (C_Lmax)",
        "Case 3 (optimum nozzle): sustained (P_s = 0); corner",
    ] {
        assert!(dog.contains(label), "{label}");
    }
    let map = std::fs::read_to_string(svg.join("ps_map_n3_case3.svg")).unwrap();
    for label in [
        "pressure altitude (ft)",
        "P_s = 0: sustained envelope",
        "C_Lmax at 3 g",
    ] {
        assert!(map.contains(label), "{label}");
    }
}

#[test]
fn envelope_bad_input_exits_2_naming_the_flag_and_range() {
    let file = tmp("not-a-dir");
    std::fs::write(&file, "x").unwrap();
    for (extra, needles) in [
        (&["--mach-steps", "1"][..], &["--mach-steps", "2…1000"][..]),
        (&["--alt-steps", "5000"][..], &["--alt-steps", "2…1000"][..]),
        (
            &["--load-factors", "1,0"][..],
            &["--load-factors", "0 < v ≤ 9"][..],
        ),
        (
            &["--load-factors", "-2"][..],
            &["--load-factors", "0 < v ≤ 9"][..],
        ),
        (
            &["--load-factors", "12"][..],
            &["--load-factors", "9 g"][..],
        ),
        (&["--mach-max", "3"][..], &["--mach-max", "2.5"][..]),
        (
            &["--mach-min", "2", "--mach-max", "1"][..],
            &["--mach-min"][..],
        ),
        (
            &["--alt-max-ft", "200000"][..],
            &["--alt-max-ft", "100000"][..],
        ),
        (
            &["--doghouse-alt-ft", "-5000"][..],
            &["--doghouse-alt-ft", "-1000"][..],
        ),
        (
            &["--aircraft", "no-such-fighter"][..],
            &["--aircraft", "no-such-fighter"][..],
        ),
        (&["--aircraft", "b707-320b"][..], &["--aircraft"][..]),
        (&["--svg", file.to_str().unwrap()][..], &["--svg"][..]),
    ] {
        let mut args = vec!["perf", "envelope", "--power", "mil"];
        args.extend_from_slice(extra);
        let (stdout, stderr) = run(&args, 2);
        for needle in needles {
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
        assert!(
            stdout.is_empty(),
            "{args:?} computed before failing: {stdout}"
        );
    }
    let (_, stderr) = run(&["perf", "envelope", "--power", "full"], 2);
    assert!(stderr.contains("--power"), "{stderr}");
}

#[test]
fn demo_has_the_performance_charts_with_their_paragraphs() {
    let out = tmp("demo");
    let (stdout, _) = run(&["demo", "--out", out.to_str().unwrap()], 0);
    assert!(
        stdout.contains("5. Point performance with thrust vectoring"),
        "{stdout}"
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    for f in [
        "perf_doghouse_10000ft.svg",
        "perf_ps_map_3g_case2.svg",
        "perf_ps_map_3g_case3.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
        assert!(html.contains(f), "{f} not in index");
    }
    assert!(html.contains("The doghouse of an energy-maneuverability chart"));
    assert!(html.contains("without vectoring (Case 2)") && html.contains("(Case 3)"));
}

#[test]
fn envelope_on_the_tabular_f15_stol_keeps_case_3_above_case_2() {
    let grid = tmp("f15-stol-grid.csv");
    let (stdout, _) = run(
        &[
            "perf",
            "envelope",
            "--aircraft",
            "f15-stol",
            "--power",
            "max-ab",
            "--mach-steps",
            "8",
            "--alt-steps",
            "4",
            "--alt-max-ft",
            "40000",
            "--load-factors",
            "1,5",
            "--doghouse-alt-ft",
            "10000",
            "--doghouse-steps",
            "4",
            "--csv",
            grid.to_str().unwrap(),
        ],
        0,
    );
    assert!(stdout.contains("tabular"), "{stdout}");
    let (h, rows) = read_csv(&grid);
    let (ps, case) = (col(&h, "ps_fps"), col(&h, "case"));
    let mut pairs = 0;
    for r in rows.iter().filter(|r| r[case] == 2.0) {
        let same = |x: &Vec<f64>| x[0] == r[0] && x[1] == r[1] && x[2] == r[2];
        if let Some(r3) = rows.iter().find(|x| x[case] == 3.0 && same(x)) {
            assert!(r3[ps] >= r[ps], "{r3:?} below {r:?}");
            pairs += 1;
        }
    }
    assert!(pairs > 40, "{pairs}");
}
