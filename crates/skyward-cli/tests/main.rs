//! Binary tests: run the real `skyward` and check values, JSON keys and exit codes.

use assert_cmd::Command;
use serde_json::Value;

fn skyward() -> Command {
    Command::cargo_bin("skyward").expect("binary built")
}

/// Run, expect `code`, and make sure nothing panicked.
fn run(args: &[&str], code: i32) -> (String, String) {
    let out = skyward().args(args).output().expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        out.status.code(),
        Some(code),
        "args {args:?}\nstdout:\n{stdout}\nstderr:\n{stderr}"
    );
    assert!(
        !stdout.contains("panicked") && !stderr.contains("panicked"),
        "{stderr}"
    );
    (stdout, stderr)
}

fn json(args: &[&str]) -> Value {
    let (stdout, _) = run(args, 0);
    serde_json::from_str(&stdout).expect("valid JSON")
}

/// A path in the repository (`examples/…`) as a string argument.
fn example_path(path: &str) -> String {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
        .to_string_lossy()
        .into_owned()
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

mod atmos {
    use super::*;

    #[test]
    fn json_has_exactly_the_contract_keys_and_tropopause_values() {
        let v = json(&["atmos", "--alt-ft", "36089", "--json"]);
        let obj = v.as_object().unwrap();
        let mut keys: Vec<&str> = obj.keys().map(|k| k.as_str()).collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "altitude_m",
                "density_kg_m3",
                "dynamic_viscosity_pa_s",
                "model",
                "pressure_pa",
                "speed_of_sound_m_s",
                "temperature_k"
            ]
        );
        // 36,089 ft = 10,999.9 m geometric ≈ 10,981 m geopotential: T = 288.15 − 6.5·10.981 K.
        let z = 36_089.0 * 0.3048;
        let h = 6_356_766.0 * z / (6_356_766.0 + z);
        let t = 288.15 - 0.0065 * h;
        assert!(rel(v["temperature_k"].as_f64().unwrap(), t) < 1e-12);
        let p = 101_325.0 * (t / 288.15f64).powf(9.80665 * 28.9644 / (8314.32 * 0.0065));
        assert!(rel(v["pressure_pa"].as_f64().unwrap(), p) < 1e-12);
        assert_eq!(v["model"], "us1976");
    }

    #[test]
    fn isa_deviation_warms_the_air_and_keeps_pressure() {
        let std = json(&["atmos", "--alt-m", "5000", "--json"]);
        let hot = json(&["atmos", "--alt-m", "5000", "--isa-dev-k", "10", "--json"]);
        let d = hot["temperature_k"].as_f64().unwrap() - std["temperature_k"].as_f64().unwrap();
        assert!((d - 10.0).abs() < 1e-9);
        assert_eq!(hot["pressure_pa"], std["pressure_pa"]);
        assert!(hot["density_kg_m3"].as_f64().unwrap() < std["density_kg_m3"].as_f64().unwrap());
    }

    #[test]
    fn table_is_csv_with_unit_suffixed_columns() {
        let (stdout, _) = run(&["atmos", "--table", "0:65000:1000"], 0);
        let lines: Vec<&str> = stdout.lines().collect();
        assert_eq!(lines.len(), 1 + 66);
        assert!(lines[0].starts_with("altitude_ft,altitude_m,temperature_k,pressure_pa"));
        let first: Vec<f64> = lines[1].split(',').map(|c| c.parse().unwrap()).collect();
        assert!((first[2] - 288.15).abs() < 1e-6);
        assert!(rel(first[3], 101_325.0) < 1e-9);
    }

    #[test]
    fn seed000_fast_model_is_selectable() {
        let v = json(&[
            "atmos",
            "--alt-ft",
            "20000",
            "--model",
            "seed000-fast",
            "--json",
        ]);
        assert_eq!(v["model"], "seed000-fast");
        // eq 3-4: a = 1116.4 ft/s × (1 − 3.683e-6 × 20,000)
        let a = 1116.4 * (1.0 - 3.683e-6 * 20_000.0) * 0.3048;
        assert!(rel(v["speed_of_sound_m_s"].as_f64().unwrap(), a) < 1e-3);
    }

    #[test]
    fn bad_inputs_exit_2_with_a_message_naming_the_argument() {
        for (args, needle) in [
            (vec!["atmos", "--alt-ft", "abc"], "--alt-ft"),
            (vec!["atmos", "--alt-ft", "NaN"], "--alt-ft"),
            (vec!["atmos", "--alt-ft", "1e9"], "--alt-ft"),
            (vec!["atmos", "--alt-m", "-6000"], "--alt-m"),
            (vec!["atmos"], "--alt-ft"),
            (vec!["atmos", "--alt-ft", "1", "--alt-m", "1"], "--alt-m"),
            (vec!["atmos", "--table", "0:10"], "--table"),
            (vec!["atmos", "--table", "0:10:-1"], "--table"),
            (vec!["atmos", "--table", "0:400000:1000"], "--table"),
            (
                vec!["atmos", "--alt-ft", "0", "--isa-dev-k", "-300"],
                "--isa-dev-k",
            ),
            (vec!["atmos", "--alt-ft", "0", "--model", "nope"], "--model"),
            (vec!["nonsense"], "nonsense"),
        ] {
            let (_, stderr) = run(&args, 2);
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
    }

    #[test]
    fn a_table_out_of_range_prints_nothing_and_exits_2() {
        let (stdout, stderr) = run(&["atmos", "--table", "0:300000:1000"], 2);
        assert!(
            stdout.is_empty(),
            "partial table: {} lines",
            stdout.lines().count()
        );
        // Reported in the table's unit (ft), with the model's range in ft.
        assert!(stderr.contains("--table"), "{stderr}");
        assert!(stderr.contains("300000 ft"), "{stderr}");
        assert!(stderr.contains("282152.230971 ft"), "{stderr}");
        let (stdout, _) = run(&["atmos", "--table", "-5000:86000:1000", "--table-in-m"], 0);
        assert_eq!(stdout.lines().count(), 1 + 92);
        let (stdout, _) = run(&["atmos", "--table", "0:86001:1000", "--table-in-m"], 0);
        assert_eq!(
            stdout.lines().count(),
            1 + 87,
            "86001 is not a row: 0…86000"
        );
        let (stdout, _) = run(&["atmos", "--table", "0:86001:86001", "--table-in-m"], 2);
        assert!(stdout.is_empty());
    }

    #[test]
    fn altitude_and_isa_deviation_end_points_are_accepted() {
        let top = json(&["atmos", "--alt-m", "86000", "--isa-dev-k", "-100", "--json"]);
        // US 1976 at 86 km (= 84.852 km' geopotential, the top layer base): molecular-scale
        // temperature 186.946 K (NOAA-S/T 76-1562 Table 4), minus 100 K.
        assert!(
            (top["temperature_k"].as_f64().unwrap() - 86.946).abs() < 1e-3,
            "{top}"
        );
        let bottom = json(&["atmos", "--alt-m", "-5000", "--isa-dev-k", "100", "--json"]);
        // −5 km is −4,996.07 km' geopotential: 288.15 + 6.5·4.99607 + 100 K.
        let t = 288.15 + 0.0065 * 6_356_766.0 * 5_000.0 / (6_356_766.0 - 5_000.0) + 100.0;
        assert!(
            (bottom["temperature_k"].as_f64().unwrap() - t).abs() < 1e-9,
            "{bottom}"
        );
        let fast = json(&[
            "atmos",
            "--alt-ft",
            "45000",
            "--model",
            "seed000-fast",
            "--json",
        ]);
        assert!((fast["altitude_m"].as_f64().unwrap() - 13_716.0).abs() < 1e-9);
        for (args, needle) in [
            (vec!["atmos", "--alt-m", "86000.001"], "86000.001 m"),
            (vec!["atmos", "--alt-m", "-5000.001"], "-5000.001 m"),
            (
                vec!["atmos", "--alt-ft", "45000.01", "--model", "seed000-fast"],
                "45000.01 ft",
            ),
            (
                vec!["atmos", "--alt-ft", "0", "--isa-dev-k", "100.001"],
                "100.001 K",
            ),
            (
                vec!["atmos", "--alt-ft", "0", "--isa-dev-k", "-286"],
                "-286 K",
            ),
            (vec!["atmos", "--alt-ft", "-inf"], "--alt-ft"),
            (vec!["atmos", "--alt-ft", "1e400"], "--alt-ft"),
            (
                vec!["atmos", "--alt-ft", "0", "--isa-dev-k", "nan"],
                "--isa-dev-k",
            ),
        ] {
            let (_, stderr) = run(&args, 2);
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
    }

    #[test]
    fn minus_zero_is_never_printed() {
        let (stdout, _) = run(&["atmos", "--alt-ft", "1000", "--isa-dev-k", "-0"], 0);
        assert!(
            stdout.starts_with("atmosphere: us1976 (ISA+0 K)"),
            "{stdout}"
        );
    }

    #[test]
    fn a_closed_pipe_ends_quietly_with_exit_0() {
        use std::io::{BufRead, BufReader};
        use std::process::Stdio;
        // 65,001 rows (several MB): far more than a pipe buffers, so the writer meets the
        // closed pipe (`skyward atmos --table 0:65000:1 | head -1`).
        let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("skyward"))
            .args(["atmos", "--table", "0:65000:1"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut first)
            .unwrap();
        assert!(first.starts_with("altitude_ft,"), "{first}");
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{stderr}");
        assert!(stderr.is_empty(), "{stderr}");
    }
}

mod airspeed {
    use super::*;

    #[test]
    fn json_keys_and_cas_mach_values() {
        let v = json(&["airspeed", "--alt-ft", "30000", "--cas-kt", "300", "--json"]);
        let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        keys.sort();
        assert_eq!(keys, ["cas_kt", "eas_kt", "mach", "qbar_pa", "tas_kt"]);
        assert!((v["cas_kt"].as_f64().unwrap() - 300.0).abs() < 1e-9);
        // Independent: qc = p0[(1 + 0.2 (Vc/a0)²)^3.5 − 1], M = sqrt(5[((qc/p)+1)^(2/7) − 1]).
        let p0 = 101_325.0f64;
        let a0 = (1.4f64 * 287.052_87 * 288.15).sqrt();
        let vc = 300.0 * 1852.0 / 3600.0;
        let qc = p0 * ((1.0 + 0.2 * (vc / a0).powi(2)).powf(3.5) - 1.0);
        let z = 30_000.0 * 0.3048;
        let h = 6_356_766.0 * z / (6_356_766.0 + z);
        let t = 288.15 - 0.0065 * h;
        let p = p0 * (t / 288.15f64).powf(9.80665 * 28.9644 / (8314.32 * 0.0065));
        let mach = (5.0 * ((qc / p + 1.0).powf(2.0 / 7.0) - 1.0)).sqrt();
        assert!(rel(v["mach"].as_f64().unwrap(), mach) < 1e-6, "{v}");
        let tas_kt = mach * (1.4f64 * 287.052_87 * t).sqrt() * 3600.0 / 1852.0;
        assert!(rel(v["tas_kt"].as_f64().unwrap(), tas_kt) < 1e-6);
    }

    #[test]
    fn supersonic_mach_round_trips_through_cas() {
        let a = json(&["airspeed", "--alt-ft", "40000", "--mach", "2.0", "--json"]);
        let cas = a["cas_kt"].as_f64().unwrap().to_string();
        let b = json(&["airspeed", "--alt-ft", "40000", "--cas-kt", &cas, "--json"]);
        assert!((b["mach"].as_f64().unwrap() - 2.0).abs() < 1e-9);
    }

    #[test]
    fn bad_inputs_exit_2() {
        for (args, needle) in [
            (vec!["airspeed", "--alt-ft", "30000"], "--cas-kt"),
            (
                vec![
                    "airspeed", "--alt-ft", "30000", "--cas-kt", "300", "--mach", "0.8",
                ],
                "--mach",
            ),
            (
                vec!["airspeed", "--alt-ft", "30000", "--cas-kt", "-5"],
                "--cas-kt",
            ),
            (
                vec!["airspeed", "--alt-ft", "30000", "--mach", "inf"],
                "--mach",
            ),
            (vec!["airspeed", "--cas-kt", "300"], "--alt-ft"),
        ] {
            let (_, stderr) = run(&args, 2);
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
    }

    #[test]
    fn mach_5_is_accepted_and_gives_q_of_0_7_p_m2() {
        let air = json(&["atmos", "--alt-ft", "40000", "--json"]);
        let v = json(&["airspeed", "--alt-ft", "40000", "--mach", "5", "--json"]);
        // q̄ = ½ρV² = (γ/2)·p·M², γ = 1.4 (independent of the pitot formulas).
        let q = 0.7 * air["pressure_pa"].as_f64().unwrap() * 25.0;
        assert!(rel(v["qbar_pa"].as_f64().unwrap(), q) < 1e-12, "{v}");
        let zero = json(&["airspeed", "--alt-ft", "40000", "--cas-kt", "0", "--json"]);
        for key in ["tas_kt", "eas_kt", "cas_kt", "mach", "qbar_pa"] {
            assert_eq!(zero[key].as_f64(), Some(0.0), "{key}: {zero}");
        }
    }

    #[test]
    fn speeds_outside_their_range_exit_2_in_the_unit_given() {
        for (args, needles) in [
            (
                vec!["--mach", "5.0001"],
                vec!["--mach", "expected 0…5, found 5.0001"],
            ),
            (vec!["--mach", "1e100"], vec!["--mach", "found 1e100"]),
            (vec!["--mach", "-1"], vec!["--mach", "found -1"]),
            (vec!["--cas-kt", "-100"], vec!["--cas-kt", "found -100 kt"]),
            (vec!["--cas-kt", "1e50"], vec!["--cas-kt", "found 1e50 kt"]),
            (
                vec!["--cas-kt", "1e100"],
                vec!["--cas-kt", "found 1e100 kt"],
            ),
            (vec!["--eas-kt", "5000.1"], vec!["--eas-kt", "0…5000 kt"]),
            (vec!["--tas-kt", "-0.5"], vec!["--tas-kt", "found -0.5 kt"]),
            // In the flag's range, faster than Mach 5 once converted.
            (
                vec!["--cas-kt", "4000"],
                vec!["--cas-kt", "4000 kt is Mach", "above Mach 5"],
            ),
            (vec!["--tas-kt", "5000"], vec!["--tas-kt", "above Mach 5"]),
            (vec!["--cas-kt", "NaN"], vec!["--cas-kt", "finite"]),
            (vec!["--eas-kt", "inf"], vec!["--eas-kt", "finite"]),
            (vec!["--tas-kt", "-inf"], vec!["--tas-kt", "finite"]),
        ] {
            let mut full = vec!["airspeed", "--alt-ft", "30000"];
            full.extend(&args);
            let (stdout, stderr) = run(&full, 2);
            assert!(stdout.is_empty(), "{args:?}: {stdout}");
            for n in needles {
                assert!(stderr.contains(n), "{args:?}: {n}: {stderr}");
            }
            // Never SI where the user gave knots, never the unit "1" of Mach, never 300 digits.
            assert!(
                !stderr.contains("m/s") && !stderr.contains(" 1 "),
                "{stderr}"
            );
            assert!(stderr.len() < 300, "{stderr}");
        }
        let (_, stderr) = run(
            &[
                "airspeed",
                "--alt-ft",
                "0",
                "--isa-dev-k",
                "-286",
                "--mach",
                "0.5",
            ],
            2,
        );
        assert!(
            stderr.contains("--isa-dev-k") && stderr.contains("-100…100 K"),
            "{stderr}"
        );
    }
}

mod demo {
    use super::*;

    #[test]
    fn demo_runs_and_prints_the_tour() {
        let out = std::env::temp_dir().join(format!("skyward-demo-tour-{}", std::process::id()));
        let (stdout, _) = run(&["demo", "--out", out.to_str().unwrap()], 0);
        assert!(stdout.contains("US Standard Atmosphere 1976"));
        assert!(stdout.contains("Airspeeds"));
    }

    #[test]
    fn help_explains_each_command() {
        let (stdout, _) = run(&["--help"], 0);
        // Each subcommand opens a line of the command list, followed by its explanation
        // (a word inside another command's text does not count).
        for cmd in [
            "atmos", "airspeed", "b707", "nav", "aircraft", "nesc", "demo",
        ] {
            let line = stdout
                .lines()
                .find(|l| l.split_whitespace().next() == Some(cmd))
                .unwrap_or_else(|| panic!("no line starts with {cmd}:\n{stdout}"));
            assert!(
                line.split_whitespace().count() > 2,
                "{cmd} has no explanation: {line}"
            );
        }
    }

    #[test]
    fn out_that_is_a_file_exits_2_before_the_runs() {
        let file = std::env::temp_dir().join(format!("skyward-demo-file-{}", std::process::id()));
        std::fs::write(&file, "not a directory").unwrap();
        let (stdout, stderr) = run(&["demo", "--out", file.to_str().unwrap()], 2);
        assert!(stderr.contains("--out"), "{stderr}");
        assert!(stderr.contains(file.to_str().unwrap()), "{stderr}");
        assert!(stdout.is_empty(), "ran before the check: {stdout}");
        std::fs::remove_file(file).unwrap();
    }
}

mod aircraft_files {
    use super::*;

    const GLIDER: &str = include_str!("../../../data/aircraft/example-glider.toml");

    fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("skyward-cli-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn bundled_and_example_files_check_ok() {
        let (stdout, _) = run(&["aircraft", "check", "b707-320b"], 0);
        assert!(stdout.contains("Boeing 707-320B"));
        let (stdout, _) = run(
            &[
                "aircraft",
                "check",
                "../../data/aircraft/example-glider.toml",
            ],
            0,
        );
        assert!(stdout.contains("10.50 m²"), "{stdout}");
        let (stdout, _) = run(&["aircraft", "list"], 0);
        assert!(stdout.contains("b707-320b") && stdout.contains("example-glider"));
    }

    #[test]
    fn broken_files_exit_2_naming_file_line_and_field() {
        let cases = [
            ("missing", None, "cannot read"),
            (
                "malformed.toml",
                Some(GLIDER.replace("[geometry]", "[geometry")),
                "malformed.toml:",
            ),
            (
                "wrong-type.toml",
                Some(GLIDER.replace("span_ft = 49.2", "span_ft = \"long\"")),
                "geometry.span_ft",
            ),
            (
                "unknown.toml",
                Some(GLIDER.replace("span_ft = 49.2", "span_ft = 49.2\nwingspan_ft = 1")),
                "wingspan_ft",
            ),
            (
                "missing-field.toml",
                Some(GLIDER.replace("cd0 = 0.010", "")),
                "aero.drag.cd0",
            ),
            (
                "table-size.toml",
                Some(GLIDER.replace("cl = [-0.50, -0.10,", "cl = [-0.10,")),
                "aero.lift.cl",
            ),
        ];
        for (name, text, needle) in cases {
            let path = match &text {
                Some(t) => temp_file(name, t),
                None => std::env::temp_dir().join("skyward-no-such-dir/plane.toml"),
            };
            let (_, stderr) = run(&["aircraft", "check", path.to_str().unwrap()], 2);
            assert!(stderr.contains(needle), "{name}: {stderr}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn an_endless_or_huge_file_is_refused_with_exit_2() {
        let (_, stderr) = run(&["aircraft", "check", "/dev/zero"], 2);
        assert!(
            stderr.contains("/dev/zero") && stderr.contains("4 MiB"),
            "{stderr}"
        );
        let big = temp_file("big.toml", &" ".repeat(4 * 1024 * 1024 + 1));
        let (_, stderr) = run(&["aircraft", "check", big.to_str().unwrap()], 2);
        assert!(
            stderr.contains("big.toml") && stderr.contains("4 MiB"),
            "{stderr}"
        );
        let (_, stderr) = run(&["nav", "run", "/dev/zero"], 2);
        assert!(stderr.contains("4 MiB"), "{stderr}");
    }

    #[test]
    fn all_physical_problems_are_reported_at_once() {
        let text = GLIDER
            .replace("wing_area_ft2 = 113.0", "wing_area_ft2 = -113.0")
            .replace("alpha_deg = [-8.0, -4.0,", "alpha_deg = [-8.0, -9.0,")
            .replace("cl = [-0.50, -0.10,", "cl = [-0.10,");
        let path = temp_file("three-problems.toml", &text);
        let (_, stderr) = run(&["aircraft", "check", path.to_str().unwrap()], 2);
        for needle in [
            "geometry.wing_area_ft2",
            "aero.lift.alpha_deg[1]",
            "aero.lift.cl",
        ] {
            assert!(stderr.contains(needle), "{needle}: {stderr}");
        }
        assert!(stderr.contains("3 problem"), "{stderr}");
    }
}

mod b707 {
    /// The seed scheme is `--integrator seed000`; the earlier name `ab2` still selects it
    /// (the same Table 5-1 run bit for bit, and not RK4's).
    #[test]
    fn seed_scheme_is_seed000_and_ab2_still_selects_it() {
        let decel = |integrator: &str| {
            super::json(&[
                "b707",
                "decel",
                "--alt-ft",
                "10000",
                "--from-kt",
                "433",
                "--to-kt",
                "240",
                "--integrator",
                integrator,
                "--json",
            ])
        };
        let (seed, ab2, rk4) = (decel("seed000"), decel("ab2"), decel("rk4"));
        assert_eq!(seed, ab2);
        assert_ne!(seed, rk4);
    }

    use super::*;

    /// Issue 9 item 12: a 1,000 lb 707 cannot be trimmed at max thrust (it would climb
    /// steeper than the trim's γ range); the message names the weight, not the altitude.
    #[test]
    fn regress_issue_9_vmax_light_weight_blames_the_weight() {
        let (_, stderr) = run(
            &["b707", "vmax", "--alt-ft", "35000", "--weight-lb", "1000"],
            1,
        );
        assert!(
            stderr.contains("weight of 1000 lb") && stderr.contains("--weight-lb"),
            "{stderr}"
        );
        assert!(
            stderr.contains("flight path at its limit 0.500"),
            "{stderr}"
        );
        assert!(!stderr.contains("altitude_m"), "{stderr}");
    }

    /// Issue 9 item 1: `incidence_deg = 30` (a typo for 3.0) reversed the trim's α range and
    /// `f64::clamp` panicked (exit 101). The solver now refuses unchecked bounds: no panic,
    /// and an error (1 from the solver, or 2 once the file's cross-field checks reject it).
    #[test]
    fn regress_issue_9_incidence_30_does_not_panic() {
        let text = std::fs::read_to_string(
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../../data/aircraft/b707-320b.toml"),
        )
        .unwrap();
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with("incidence_deg"))
            .expect("incidence_deg in the bundled file");
        let bad = text.replace(line, "incidence_deg = 30.0");
        let dir = std::env::temp_dir().join(format!("skyward-issue9-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("b707-incidence-30.toml");
        std::fs::write(&file, bad).unwrap();
        let path = file.to_string_lossy().into_owned();
        let out = skyward()
            .args([
                "b707",
                "trim",
                "--aircraft",
                &path,
                "--alt-ft",
                "35000",
                "--mach",
                "0.78",
            ])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(matches!(out.status.code(), Some(1 | 2)), "{out:?}");
        if out.status.code() == Some(1) {
            assert!(stderr.contains("bounds of alpha_rad"), "{stderr}");
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn trim_json_contract_and_residual() {
        let v = json(&[
            "b707", "trim", "--alt-ft", "35000", "--mach", "0.78", "--json",
        ]);
        let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "alpha_deg",
                "converged",
                "drag_lbf",
                "elevator_deg",
                "residual_g",
                "spoiler_deg",
                "theta_deg",
                "throttle",
                "thrust_lbf"
            ]
        );
        assert_eq!(v["converged"], true);
        assert!(v["residual_g"].as_f64().unwrap() < 1e-6);
        // Level flight, thrust along body x: T·cos α = D (independent of the model's details).
        let (t, d, a) = (
            v["thrust_lbf"].as_f64().unwrap(),
            v["drag_lbf"].as_f64().unwrap(),
            v["alpha_deg"].as_f64().unwrap().to_radians(),
        );
        assert!(rel(t * a.cos(), d) < 1e-6, "T {t} D {d}");
        // Lift = weight within the thrust component: L/D of a 707 at cruise ≈ 17–20.
        assert!(
            (15.0..21.0).contains(&(225_000.0 / d)),
            "L/D {}",
            225_000.0 / d
        );
    }

    #[test]
    fn vmax_is_about_mach_0_86_at_25000_and_35000_ft() {
        for alt in ["25000", "35000"] {
            let v = json(&["b707", "vmax", "--alt-ft", alt, "--json"]);
            let m = v["mach"].as_f64().unwrap();
            assert!((0.84..0.88).contains(&m), "{alt}: {v}");
            assert!(v["tas_kt"].as_f64().unwrap() > v["cas_kt"].as_f64().unwrap());
        }
    }

    #[test]
    fn decel_json_contract_and_thesis_columns() {
        let v = json(&[
            "b707",
            "decel",
            "--alt-ft",
            "10000",
            "--from-kt",
            "433",
            "--to-kt",
            "240",
            "--json",
        ]);
        assert_eq!(v["altitude_ft"], 10000.0);
        let b = v["breakpoints"].as_array().unwrap();
        let kts: Vec<f64> = b.iter().map(|p| p["tas_kt"].as_f64().unwrap()).collect();
        assert_eq!(kts, [433.0, 348.0, 258.0, 240.0]);
        let mit: Vec<f64> = b
            .iter()
            .map(|p| p["thesis_mit_s"].as_f64().unwrap())
            .collect();
        assert_eq!(mit, [0.0, 62.0, 159.0, 176.0]);
        assert_eq!(b[3]["thesis_airline_s"], 155.0);
        for p in &b[1..] {
            let (ours, m) = (
                p["time_s"].as_f64().unwrap(),
                p["thesis_mit_s"].as_f64().unwrap(),
            );
            assert!(((ours - m) / m).abs() <= 0.10, "{p}");
        }
    }

    #[test]
    fn decel_table_5_1_has_six_rows() {
        let v = json(&["b707", "decel", "--table-5-1", "--json"]);
        let rows = v["rows"].as_array().unwrap();
        let alts: Vec<f64> = rows
            .iter()
            .map(|r| r["altitude_ft"].as_f64().unwrap())
            .collect();
        assert_eq!(alts, [35000.0, 25000.0, 20000.0, 15000.0, 10000.0, 5000.0]);
    }

    #[test]
    fn climb_table_5_2_meets_the_acceptance_band() {
        let v = json(&["b707", "climb", "--table-5-2", "--json"]);
        let rows = v["rows"].as_array().unwrap();
        let last = rows.last().unwrap();
        assert_eq!(last["altitude_ft"], 35000.0);
        let (t, d) = (
            last["time_min"].as_f64().unwrap(),
            last["distance_nmi"].as_f64().unwrap(),
        );
        assert!((13.0..=16.0).contains(&t), "{t} min");
        assert!((95.0..=110.0).contains(&d), "{d} nmi");
        assert_eq!(last["thesis_sim_min"], 15.0);
        assert_eq!(last["manual_nmi"], 103.0);
        for key in [
            "time_min",
            "distance_nmi",
            "thesis_sim_min",
            "thesis_sim_nmi",
            "manual_min",
            "manual_nmi",
        ] {
            assert!(last.get(key).is_some(), "{key}");
        }
    }

    #[test]
    fn fly_writes_a_unit_suffixed_history() {
        let dir = std::env::temp_dir().join(format!("skyward-fly-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("fly.csv");
        let (stdout, _) = run(
            &[
                "b707",
                "fly",
                "../../examples/b707/cruise-descent.toml",
                "--csv",
                csv.to_str().unwrap(),
            ],
            0,
        );
        assert!(stdout.contains("601 samples"), "{stdout}");
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(&header[..4], ["time_s", "north_m", "east_m", "altitude_ft"]);
        let last: Vec<f64> = lines
            .last()
            .unwrap()
            .split(',')
            .map(|c| c.parse().unwrap())
            .collect();
        // 600 s at the commanded −2,000 ft/min from 35,000 ft ends near 15,000 ft (the first
        // seconds are the push-over), at the commanded 300 KCAS.
        assert!((last[3] - 15_000.0).abs() < 300.0, "{}", last[3]);
        assert!((last[5] - 300.0).abs() < 5.0, "{}", last[5]);
    }

    #[test]
    fn bad_707_inputs_exit_2() {
        for (args, needle) in [
            (
                vec!["b707", "trim", "--alt-ft", "35000", "--mach", "3"],
                "--mach",
            ),
            (
                vec!["b707", "trim", "--alt-ft", "90000", "--mach", "0.8"],
                "--alt-ft",
            ),
            (
                vec![
                    "b707",
                    "vmax",
                    "--alt-ft",
                    "25000",
                    "--aircraft",
                    "example-glider",
                ],
                "aircraft.model",
            ),
            (
                vec![
                    "b707",
                    "decel",
                    "--alt-ft",
                    "10000",
                    "--from-kt",
                    "200",
                    "--to-kt",
                    "300",
                ],
                "--from-kt",
            ),
            (vec!["b707", "decel"], "--alt-ft"),
            (
                vec!["b707", "fly", "no-such-scenario.toml"],
                "no-such-scenario.toml",
            ),
            (
                vec![
                    "b707",
                    "trim",
                    "--alt-ft",
                    "35000",
                    "--mach",
                    "0.8",
                    "--weight-lb",
                    "-5",
                ],
                "--weight-lb",
            ),
        ] {
            let (_, stderr) = run(&args, 2);
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
    }

    #[test]
    fn messages_quote_values_shortly_in_the_unit_given() {
        for (args, needles) in [
            (
                vec![
                    "trim",
                    "--alt-ft",
                    "35000",
                    "--mach",
                    "0.8",
                    "--weight-lb",
                    "1e300",
                ],
                vec!["--weight-lb", "found 1e300 lb", "1000…2000000 lb"],
            ),
            (
                vec!["trim", "--alt-ft", "35000", "--mach", "-1"],
                vec!["--mach", "0.05…0.98, found -1"],
            ),
            (
                vec!["trim", "--alt-ft", "35000", "--cas-kt", "-100"],
                vec!["--cas-kt", "found -100 kt"],
            ),
            (
                vec![
                    "trim",
                    "--alt-ft",
                    "35000",
                    "--mach",
                    "0.8",
                    "--gamma-deg",
                    "15.5",
                ],
                vec!["--gamma-deg", "-15…15 deg, found 15.5 deg"],
            ),
            (
                vec![
                    "trim",
                    "--alt-ft",
                    "20000",
                    "--cas-kt",
                    "300",
                    "--bank-deg",
                    "-61",
                ],
                vec!["--bank-deg", "found -61 deg"],
            ),
            (
                vec!["vmax", "--alt-ft", "45000.5"],
                vec!["--alt-ft", "0…45000 ft, found 45000.5 ft"],
            ),
            (
                vec!["vmax", "--alt-ft", "25000", "--dt-s", "0.5"],
                vec!["--dt-s", "0.0001…0.2 s, found 0.5 s"],
            ),
            (
                vec![
                    "decel",
                    "--alt-ft",
                    "10000",
                    "--from-kt",
                    "300",
                    "--to-kt",
                    "-0",
                ],
                vec!["--to-kt", "0 < v ≤ 700 kt, found 0 kt"],
            ),
            (
                vec![
                    "decel",
                    "--alt-ft",
                    "10000",
                    "--from-kt",
                    "701",
                    "--to-kt",
                    "300",
                ],
                vec!["--from-kt", "found 701 kt"],
            ),
        ] {
            let mut full = vec!["b707"];
            full.extend(&args);
            let (_, stderr) = run(&full, 2);
            for n in needles {
                assert!(stderr.contains(n), "{args:?}: {n}: {stderr}");
            }
            assert!(!stderr.contains("-0 ") && stderr.len() < 300, "{stderr}");
        }
    }

    #[test]
    fn fly_csv_path_is_checked_before_the_run() {
        let (stdout, stderr) = run(
            &[
                "b707",
                "fly",
                "../../examples/b707/cruise-descent.toml",
                "--csv",
                "/nonexistent-dir/fly.csv",
            ],
            2,
        );
        assert!(stdout.is_empty());
        assert!(
            stderr.contains("--csv") && stderr.contains("/nonexistent-dir/fly.csv"),
            "{stderr}"
        );
    }

    #[test]
    fn an_impossible_trim_fails_with_exit_1_and_says_why() {
        let (_, stderr) = run(&["b707", "trim", "--alt-ft", "35000", "--mach", "0.95"], 1);
        assert!(stderr.contains("cannot trim"), "{stderr}");
        assert!(stderr.contains("throttle"), "{stderr}");
    }
}

mod nav {
    use super::*;

    fn tmp(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("skyward-nav-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    const TEST_1A: &str = "../../examples/nav/test-1a.toml";

    #[test]
    fn run_json_contract_csv_and_svg() {
        let csv = tmp("1a.csv");
        let svg = tmp("plots");
        let (stdout, _) = run(
            &[
                "nav",
                "run",
                TEST_1A,
                "--json",
                "--csv",
                csv.to_str().unwrap(),
                "--svg",
                svg.to_str().unwrap(),
            ],
            0,
        );
        let v: Value = serde_json::from_str(&stdout).unwrap();
        for key in [
            "epta_s",
            "lpta_s",
            "ata_s",
            "arrival_time_s",
            "arrival_error_s",
            "arrival_cas_kt",
            "airspeed_error_kt",
            "arrival_altitude_ft",
            "feasible",
        ] {
            assert!(v.get(key).is_some(), "missing {key}: {v}");
        }
        // Thesis test 1A: EPTA 17+10, LPTA 26+10 (Table 5-3), table-calibrated profile.
        assert!(
            (v["epta_s"].as_f64().unwrap() - 1030.0).abs() <= 10.0,
            "{v}"
        );
        assert!(
            (v["lpta_s"].as_f64().unwrap() - 1570.0).abs() <= 10.0,
            "{v}"
        );
        assert!(v["arrival_error_s"].as_f64().unwrap().abs() <= 15.0);
        assert!(v["airspeed_error_kt"].as_f64().unwrap().abs() <= 10.0);
        assert_eq!(v["feasible"], true);
        let text = std::fs::read_to_string(&csv).unwrap();
        let header = text.lines().next().unwrap();
        for col in [
            "time_s",
            "distance_to_go_nmi",
            "altitude_ft",
            "tas_kt",
            "cas_kt",
            "mach",
            "commanded_tas_kt",
            "commanded_descent_rate_ft_min",
            "descent_rate_ft_min",
            "epta_s",
            "lpta_s",
            "epta_stage",
            "segment",
        ] {
            assert!(header.split(',').any(|c| c == col), "missing column {col}");
        }
        for f in ["window.svg", "vertical.svg", "speed.svg"] {
            let s = std::fs::read_to_string(svg.join(f)).unwrap();
            assert!(
                s.contains("<svg") && s.contains("EPTA") || f != "window.svg",
                "{f}"
            );
        }
    }

    #[test]
    fn infeasible_ata_is_flagged_with_the_predicted_miss_and_the_run_completes() {
        let text = std::fs::read_to_string(TEST_1A)
            .unwrap()
            .replace("assigned_time_s = 1320.0", "assigned_time_s = 700.0");
        let path = tmp("early.toml");
        std::fs::write(&path, text).unwrap();
        let v = json(&["nav", "run", path.to_str().unwrap(), "--json"]);
        assert_eq!(v["feasible"], false);
        let miss = v["predicted_miss_s"].as_f64().unwrap();
        let epta = v["epta_s"].as_f64().unwrap();
        // Asked for 700 s, the earliest possible is EPTA: the predicted miss is EPTA − ATA (late).
        assert!((miss - (epta - 700.0)).abs() < 1.0, "{v}");
        assert_eq!(v["completed"], true);
        assert!(v["arrival_error_s"].as_f64().unwrap() > 0.5 * miss, "{v}");
    }

    #[test]
    fn table_5_3_json_has_fifteen_tests_within_the_acceptance() {
        let v = json(&["nav", "table-5-3", "--json"]);
        let rows = v.as_array().unwrap();
        assert_eq!(rows.len(), 15);
        for r in rows {
            for key in [
                "test",
                "distance_nmi",
                "epta_s",
                "lpta_s",
                "thesis_epta_s",
                "thesis_lpta_s",
                "ata_s",
                "arrival_error_s",
                "thesis_arrival_error_s",
                "airspeed_error_kt",
            ] {
                assert!(r.get(key).is_some(), "{key}");
            }
            if r["valid_in_thesis"] == true {
                assert!(r["arrival_error_s"].as_f64().unwrap().abs() <= 15.0, "{r}");
                assert!(
                    r["airspeed_error_kt"].as_f64().unwrap().abs() <= 10.0,
                    "{r}"
                );
            }
        }
    }

    #[test]
    fn batch_is_identical_on_one_and_two_threads() {
        let args = [
            "nav",
            "batch",
            "../../examples/nav/monte-carlo.toml",
            "--runs",
            "6",
            "--seed",
            "7",
            "--json",
        ];
        let one = skyward()
            .args(args)
            .env("RAYON_NUM_THREADS", "1")
            .output()
            .unwrap();
        let two = skyward()
            .args(args)
            .env("RAYON_NUM_THREADS", "2")
            .output()
            .unwrap();
        assert_eq!(
            one.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&one.stderr)
        );
        assert_eq!(one.stdout, two.stdout);
        let v: Value = serde_json::from_slice(&one.stdout).unwrap();
        for key in [
            "runs",
            "mean_error_s",
            "sd_error_s",
            "worst_error_s",
            "within_10s_fraction",
        ] {
            assert!(v.get(key).is_some(), "{key}");
        }
        assert_eq!(
            v["runs"].as_u64().unwrap() + v["failed_runs"].as_u64().unwrap(),
            6
        );
        let other = json(&[
            "nav",
            "batch",
            "../../examples/nav/monte-carlo.toml",
            "--runs",
            "6",
            "--seed",
            "8",
            "--json",
        ]);
        assert_ne!(v["mean_error_s"], other["mean_error_s"]);
    }

    #[test]
    fn bad_scenarios_exit_2_naming_the_field() {
        let base = std::fs::read_to_string(TEST_1A).unwrap();
        for (name, text, needle) in [
            (
                "typo.toml",
                base.replace("distance_nmi", "distanse_nmi"),
                "distanse_nmi",
            ),
            (
                "type.toml",
                base.replace("assigned_time_s = 1320.0", "assigned_time_s = \"soon\""),
                "waypoint.assigned_time_s",
            ),
            (
                "profile.toml",
                base.replace("table-calibrated", "fast"),
                "controller.profile",
            ),
            (
                "aircraft.toml",
                base.replace("file = \"b707-320b\"", "file = \"no-such-plane.toml\""),
                "no-such-plane.toml",
            ),
        ] {
            let path = tmp(name);
            std::fs::write(&path, text).unwrap();
            let (_, stderr) = run(&["nav", "run", path.to_str().unwrap()], 2);
            assert!(stderr.contains(needle), "{name}: {stderr}");
        }
        let (_, stderr) = run(
            &["nav", "run", TEST_1A, "--csv", "/nonexistent-dir/x.csv"],
            2,
        );
        assert!(stderr.contains("--csv"), "{stderr}");
        let (_, stderr) = run(&["nav", "batch", TEST_1A], 2);
        assert!(stderr.contains("[random]"), "{stderr}");
        let (_, stderr) = run(
            &[
                "nav",
                "batch",
                "../../examples/nav/monte-carlo.toml",
                "--runs",
                "0",
            ],
            2,
        );
        assert!(
            stderr.contains("--runs") && stderr.contains("1…1000000"),
            "{stderr}"
        );
    }

    #[test]
    fn svg_path_that_is_a_file_exits_2_before_the_run() {
        let file = tmp("plots-file");
        std::fs::write(&file, "not a directory").unwrap();
        let (stdout, stderr) = run(
            &[
                "nav",
                "run",
                TEST_1A,
                "--json",
                "--svg",
                file.to_str().unwrap(),
            ],
            2,
        );
        assert!(stdout.is_empty(), "ran before the check: {stdout}");
        assert!(stderr.contains("--svg"), "{stderr}");
        assert!(stderr.contains(file.to_str().unwrap()), "{stderr}");
        assert!(stderr.contains("not a directory"), "{stderr}");
    }

    #[test]
    fn a_time_lost_to_unforecast_wind_is_reported_from_that_moment_on() {
        // Test 1B geometry, ATA 800 s (EPTA 762 s), a 60-kt headwind the controller does not
        // know about: feasible at the start, infeasible later, late at the fix.
        let text = std::fs::read_to_string("../../examples/nav/headwind.toml")
            .unwrap()
            .replace("assigned_time_s = 1080.0", "assigned_time_s = 800.0")
            .replace(
                "forecast_along_track_kt = -10.0",
                "forecast_along_track_kt = 0.0",
            )
            .replace("along_track_kt = -40.0", "along_track_kt = -60.0");
        let path = tmp("lost.toml");
        std::fs::write(&path, text).unwrap();
        let csv = tmp("lost.csv");
        let (stdout, _) = run(
            &[
                "nav",
                "run",
                path.to_str().unwrap(),
                "--csv",
                csv.to_str().unwrap(),
            ],
            0,
        );
        assert!(stdout.contains("became NOT achievable"), "{stdout}");
        let v = json(&["nav", "run", path.to_str().unwrap(), "--json"]);
        assert_eq!(v["feasible"], true);
        let late = v["arrival_error_s"].as_f64().unwrap();
        assert!(late > 15.0, "{v}");
        assert!(v["became_infeasible_at_s"].as_f64().unwrap() > 0.0);
        let last = v["last_predicted_miss_s"].as_f64().unwrap();
        assert!(last > 0.0 && last <= late + 15.0, "{v}");
        let text = std::fs::read_to_string(&csv).unwrap();
        assert!(text
            .lines()
            .next()
            .unwrap()
            .ends_with("feasible,predicted_miss_s"));
    }

    #[test]
    fn demo_writes_plots_and_an_index() {
        let out = tmp("demo");
        let (stdout, _) = run(&["demo", "--out", out.to_str().unwrap()], 0);
        assert!(stdout.contains("index.html"), "{stdout}");
        let html = std::fs::read_to_string(out.join("index.html")).unwrap();
        for f in ["window.svg", "vertical.svg", "speed.svg", "table_5_1.svg"] {
            assert!(out.join(f).exists(), "{f}");
            assert!(html.contains(f), "{f} not in index");
        }
    }

    #[test]
    fn wrong_wind_forecast_and_a_delayed_pilot_still_meet_the_time() {
        // examples/nav/headwind.toml: 40-kt headwind forecast as 10 kt (30-kt error).
        let v = json(&["nav", "run", "../../examples/nav/headwind.toml", "--json"]);
        assert_eq!(v["feasible"], true);
        assert!(v["arrival_error_s"].as_f64().unwrap().abs() <= 15.0, "{v}");
        // A layered jet forecast 30 % too weak, wind-aware controller.
        let v = json(&[
            "nav",
            "run",
            "../../examples/nav/wind-layers.toml",
            "--json",
        ]);
        assert!(v["arrival_error_s"].as_f64().unwrap().abs() <= 15.0, "{v}");
        // The same with the §9 pilot: 1-s reaction delay, ±2 kt dead band, 3 Hz display.
        let text = std::fs::read_to_string("../../examples/nav/headwind.toml").unwrap()
            + "\n[pilot]\nreaction_delay_s = 1.0\nspeed_dead_band_kt = 2.0\ndisplay_interval_s = 0.333333\n";
        let path = tmp("pilot.toml");
        std::fs::write(&path, text).unwrap();
        let v = json(&["nav", "run", path.to_str().unwrap(), "--json"]);
        assert!(v["arrival_error_s"].as_f64().unwrap().abs() <= 15.0, "{v}");
        assert!(
            v["airspeed_error_kt"].as_f64().unwrap().abs() <= 10.0,
            "{v}"
        );
    }
}

/// Issue 14: the speed bug as a reported figure; `[controller] ramp_entry` from the file.
mod issue_14 {
    use super::*;

    fn tmp(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("skyward-issue14-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d.join(name)
    }

    fn headwind_with(controller: &str) -> String {
        let text = std::fs::read_to_string("../../examples/nav/headwind.toml").unwrap()
            + "\n[controller]\n"
            + controller
            + "\n";
        let path = tmp(&format!("headwind-{}.toml", controller.len()));
        std::fs::write(&path, text).unwrap();
        path.to_string_lossy().into_owned()
    }

    /// `nav run --json`: the largest cycle-to-cycle step of the bug, when, where and at which
    /// decision point. Headwind example, listing ramp entry: the 51.7-kt drop at the switch to
    /// the deceleration segment, 15.13 nmi out; outside the decision points 1.4 kt (the
    /// latched final change: no flip-flop). With `ramp_entry = "continuous"` the largest step
    /// of the whole flight is under 1 kt (0.33).
    #[test]
    fn nav_run_reports_the_largest_bug_step() {
        let v = json(&["nav", "run", "../../examples/nav/headwind.toml", "--json"]);
        let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
        assert!((f("max_command_step_kt") - 51.7).abs() < 0.1, "{v}");
        assert!(
            (f("max_command_step_distance_to_go_nmi") - 15.13).abs() < 0.02,
            "{v}"
        );
        assert!((f("max_command_step_time_s") - 883.3).abs() < 0.5, "{v}");
        assert_eq!(v["max_command_step_decision"], "deceleration-segment");
        assert!(f("max_command_step_outside_decisions_kt") < 10.0, "{v}");
        let v = json(&[
            "nav",
            "run",
            &headwind_with("ramp_entry = \"continuous\""),
            "--json",
        ]);
        assert!(v["max_command_step_kt"].as_f64().unwrap() < 1.0, "{v}");
        assert!(v["max_command_step_decision"].is_null(), "{v}");
        // The text summary says it too.
        let (stdout, _) = run(&["nav", "run", "../../examples/nav/headwind.toml"], 0);
        assert!(
            stdout.contains("largest change between navigation cycles 51.7 kt CAS")
                && stdout.contains("(decision point: deceleration-segment)"),
            "{stdout}"
        );
    }

    /// A ramp entry that is neither listing nor continuous is bad input at its line.
    #[test]
    fn unknown_ramp_entry_is_refused_at_its_line() {
        let path = headwind_with("ramp_entry = \"smooth\"");
        let (_, stderr) = run(&["nav", "run", &path, "--json"], 2);
        assert!(stderr.contains("ramp_entry"), "{stderr}");
        assert!(stderr.contains(&format!("{path}:")), "{stderr}");
    }

    /// `nav batch --json`: mean and worst over the runs of each run's largest bug step; the
    /// listing profile's jump at the deceleration segment (30–70 kt) is in every run.
    #[test]
    fn nav_batch_reports_mean_and_worst_bug_step() {
        let scenario = example_path("examples/nav/monte-carlo.toml");
        let v = json(&[
            "nav", "batch", &scenario, "--runs", "4", "--seed", "1", "--json", "--quiet",
        ]);
        let mean = v["mean_max_command_step_kt"].as_f64().unwrap();
        let worst = v["worst_max_command_step_kt"].as_f64().unwrap();
        assert!(25.0 < mean && mean <= worst && worst < 80.0, "{v}");
    }

    /// `nav batch --json` with the bundled Monte Carlo's own sensor noise: the worst step
    /// outside the decision points is reported; with the default settings the closing window
    /// swings the bug by far more than 10 kt (65.5 kt in 64 runs, VALIDATION.md), and with
    /// `[controller] bug_slew = "listing"` (spec §11 item 15) no step exceeds 10 kt (≤ 0.74 kt
    /// in 64 runs; here 8), every run completed.
    #[test]
    fn nav_batch_reports_steps_outside_decisions_and_bug_slew_bounds_them() {
        let scenario = example_path("examples/nav/monte-carlo.toml");
        let args = |path: &str| {
            json(&[
                "nav", "batch", path, "--runs", "8", "--seed", "2024", "--json", "--quiet",
            ])
        };
        let v = args(&scenario);
        let outside = v["worst_max_command_step_outside_decisions_kt"]
            .as_f64()
            .unwrap();
        assert!(10.0 < outside && outside <= v["worst_max_command_step_kt"].as_f64().unwrap());
        let text = std::fs::read_to_string(&scenario).unwrap()
            + "\n[controller]\nbug_slew = \"listing\"\n";
        let slewed = tmp("monte-carlo-slew.toml");
        std::fs::write(&slewed, text).unwrap();
        let v = args(slewed.to_str().unwrap());
        let outside = v["worst_max_command_step_outside_decisions_kt"]
            .as_f64()
            .unwrap();
        assert_eq!(v["completed_runs"], 8, "{v}");
        assert!(outside <= 10.0 && v["worst_max_command_step_kt"].as_f64().unwrap() <= 10.0);
    }

    /// The demo's speed chart marks the controller's decision points (test 1A: top of
    /// descent, deceleration segment, final change).
    #[test]
    fn demo_speed_chart_marks_decision_points() {
        let out = tmp("demo");
        run(&["demo", "--out", out.to_str().unwrap()], 0);
        let svg = std::fs::read_to_string(out.join("speed.svg")).unwrap();
        assert!(svg.contains("decision points"), "no legend entry");
        let html = std::fs::read_to_string(out.join("index.html")).unwrap();
        assert!(html.contains("decision points"), "not explained");
    }
}

/// Issue 9 items 3–7: runs stream their rows and survive an interrupt; output is bounded; a
/// late arrival completes; Monte Carlo reports its failures; no false alarm on time.
mod issue_9 {
    use super::*;
    use std::path::PathBuf;
    use std::time::{Duration, Instant};

    fn tmp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("skyward-issue9-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    /// A copy of a bundled scenario with replacements, the aircraft by bundled name.
    fn scenario(from: &str, name: &str, edits: &[(&str, &str)]) -> PathBuf {
        let mut text = std::fs::read_to_string(from).unwrap().replace(
            "file = \"../../data/aircraft/b707-320b.toml\"",
            "file = \"b707-320b\"",
        );
        for (a, b) in edits {
            assert!(text.contains(a), "{from} has no {a:?}");
            text = text.replace(a, b);
        }
        let path = tmp(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    /// Spawns the real binary, waits until `csv` holds a header and a row (the rows stream:
    /// they are in the file while the run goes on), sends SIGINT and returns (code, stderr).
    fn interrupt_after_first_rows(args: &[&str], csv: &std::path::Path) -> (Option<i32>, String) {
        let bin = assert_cmd::cargo::cargo_bin("skyward");
        let child = std::process::Command::new(bin)
            .args(args)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        loop {
            let rows = std::fs::read_to_string(csv).map_or(0, |t| t.lines().count());
            if rows >= 2 && start.elapsed() >= Duration::from_secs(1) {
                break;
            }
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "no streamed rows in {} after 30 s",
                csv.display()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        let status = std::process::Command::new("kill")
            .args(["-INT", &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let out = child.wait_with_output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    }

    /// `skyward COMMAND SUBCOMMAND SCENARIO --csv CSV`, interrupted once rows stream: asserts
    /// exit 130 and a complete CSV (`header_starts`, `columns`); returns (rows, stderr).
    fn interrupted_rows(
        command: [&str; 2],
        scenario: &std::path::Path,
        csv: &std::path::Path,
        header_starts: &str,
        columns: usize,
    ) -> (usize, String) {
        let args = [
            command[0],
            command[1],
            scenario.to_str().unwrap(),
            "--csv",
            csv.to_str().unwrap(),
        ];
        let (code, stderr) = interrupt_after_first_rows(&args, csv);
        assert_eq!(code, Some(130), "{stderr}");
        (assert_complete_csv(csv, header_starts, columns), stderr)
    }

    fn assert_complete_csv(csv: &std::path::Path, header_starts: &str, columns: usize) -> usize {
        let text = std::fs::read_to_string(csv).unwrap();
        assert!(text.ends_with('\n'), "last line incomplete");
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines[0].starts_with(header_starts), "{}", lines[0]);
        assert!(lines.len() >= 2, "no row");
        for l in &lines {
            assert_eq!(l.split(',').count(), columns, "{l}");
        }
        for c in lines.last().unwrap().split(',') {
            assert!(c.parse::<f64>().unwrap().is_finite());
        }
        lines.len() - 1
    }

    #[test]
    fn regress_issue_9_sigint_keeps_the_fly_rows_and_exits_130() {
        // 10^6 s of level cruise (50 million steps): far longer than the test waits.
        let path = scenario(
            "../../examples/b707/cruise-descent.toml",
            "long.toml",
            &[
                ("duration_s = 600.0", "duration_s = 1000000.0"),
                ("vertical_speed_fpm = -2000.0", "altitude_ft = 35000.0"),
            ],
        );
        let csv = tmp("long.csv");
        std::fs::write(&csv, "what the file held before\n").unwrap();
        let (rows, stderr) = interrupted_rows(
            ["b707", "fly"],
            &path,
            &csv,
            "time_s,north_m,east_m,altitude_ft",
            18,
        );
        assert!(
            stderr.contains("interrupted at t = ")
                && stderr.contains("of 1000000 s")
                && stderr.contains(&format!("({rows} rows kept in {})", csv.display())),
            "{stderr}"
        );
        assert!(!stderr.contains("panicked"), "{stderr}");
    }

    #[test]
    fn regress_issue_9_sigint_keeps_the_nav_rows_and_exits_130() {
        // Test 1A at 1000 nmi with a 1-ms step: about 7 million steps.
        let path = scenario(
            "../../examples/nav/test-1a.toml",
            "slow-nav.toml",
            &[
                ("distance_nmi = 125.4", "distance_nmi = 1000.0"),
                ("output_interval_s = 10.0", "output_interval_s = 1.0"),
                ("[controller]", "[sim]\ndt_s = 0.001\n\n[controller]"),
            ],
        );
        let csv = tmp("slow-nav.csv");
        let (rows, stderr) =
            interrupted_rows(["nav", "run"], &path, &csv, "time_s,distance_to_go_nmi", 22);
        assert!(
            stderr.contains("interrupted at t = ")
                && stderr.contains("nmi before the waypoint")
                && stderr.contains(&format!("({rows} history rows kept in")),
            "{stderr}"
        );
    }

    #[test]
    fn sigint_stops_a_batch_with_the_runs_so_far_and_exits_130() {
        let scenario = example_path("examples/nav/monte-carlo.toml");
        let bin = assert_cmd::cargo::cargo_bin("skyward");
        let child = std::process::Command::new(bin)
            .args([
                "nav", "batch", &scenario, "--runs", "100000", "--json", "--quiet",
            ])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(1500));
        let status = std::process::Command::new("kill")
            .args(["-INT", &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(130), "{stderr}");
        let v: Value = serde_json::from_slice(&out.stdout).expect("the summary so far, as JSON");
        let (done, skipped) = (
            v["completed_runs"].as_u64().unwrap(),
            v["skipped_runs"].as_u64().unwrap(),
        );
        assert!(done >= 1 && skipped >= 1, "{v}");
        assert_eq!(done + v["failed_runs"].as_u64().unwrap() + skipped, 100_000);
        assert!(v["mean_error_s"].as_f64().unwrap().is_finite());
        assert!(
            stderr.contains("interrupted after") && stderr.contains("not started"),
            "{stderr}"
        );
    }

    #[test]
    fn regress_issue_9_a_run_that_fails_keeps_its_rows() {
        // Descending at 3,000 ft/min from 3,000 ft: ground contact after about a minute.
        let path = scenario(
            "../../examples/b707/cruise-descent.toml",
            "crash.toml",
            &[
                (
                    "altitude_ft = 35000.0\nmach = 0.78",
                    "altitude_ft = 3000.0\ncas_kt = 250.0",
                ),
                (
                    "vertical_speed_fpm = -2000.0",
                    "vertical_speed_fpm = -3000.0",
                ),
            ],
        );
        let csv = tmp("crash.csv");
        let (_, stderr) = run(
            &[
                "b707",
                "fly",
                path.to_str().unwrap(),
                "--csv",
                csv.to_str().unwrap(),
            ],
            1,
        );
        let rows = assert_complete_csv(&csv, "time_s,", 18);
        assert!(rows > 10 && stderr.contains("ground contact"), "{stderr}");
        assert!(
            stderr.contains(&format!("the {rows} samples before it were kept")),
            "{stderr}"
        );
    }

    #[test]
    fn regress_issue_9_output_over_ten_million_rows_is_refused_before_the_run() {
        // dt_s = output_interval_s = 0.0001 over 10^6 s: 10^10 rows (the 1.4 TB allocation).
        let path = scenario(
            "../../examples/b707/cruise-descent.toml",
            "huge.toml",
            &[
                ("duration_s = 600.0", "duration_s = 1000000.0"),
                ("dt_s = 0.02", "dt_s = 0.0001"),
                ("output_interval_s = 1.0", "output_interval_s = 0.0001"),
            ],
        );
        let start = Instant::now();
        let (_, stderr) = run(&["b707", "fly", path.to_str().unwrap()], 2);
        assert!(start.elapsed() < Duration::from_secs(10));
        assert!(
            stderr.contains("huge.toml")
                && stderr.contains("output_interval_s")
                && stderr.contains("10000000"),
            "{stderr}"
        );
        // nav run: a 1-ms history over a 10^6-s limit is refused too, naming the field.
        let path = scenario(
            "../../examples/nav/test-1a.toml",
            "huge-nav.toml",
            &[(
                "output_interval_s = 10.0",
                "output_interval_s = 0.001\ntime_limit_s = 1000000.0",
            )],
        );
        let (_, stderr) = run(&["nav", "run", path.to_str().unwrap()], 2);
        assert!(stderr.contains("output_interval_s"), "{stderr}");
    }

    #[test]
    fn regress_issue_9_late_arrival_completes_and_says_so() {
        let path = scenario(
            "../../examples/nav/test-1a.toml",
            "late.toml",
            &[("distance_nmi = 125.4", "distance_nmi = 400.0")],
        );
        let v = json(&["nav", "run", path.to_str().unwrap(), "--json"]);
        assert_eq!(v["completed"], true, "{v}");
        assert_eq!(v["feasible"], false);
        assert_eq!(v["arrival_on_time"], false);
        // Flown at the fastest schedule: late by about EPTA − ATA.
        let late = v["arrival_error_s"].as_f64().unwrap();
        let expected = v["epta_s"].as_f64().unwrap() - 1320.0;
        assert!(
            late > 2520.0 - 1320.0 && (late - expected).abs() < 0.05 * expected,
            "{v}"
        );
        let (stdout, _) = run(&["nav", "run", path.to_str().unwrap()], 0);
        assert!(
            stdout.contains("s late: the ATA was not achievable at the start"),
            "{stdout}"
        );
    }

    #[test]
    fn regress_issue_9_on_time_is_not_a_false_alarm() {
        let (stdout, _) = run(&["nav", "run", "../../examples/nav/test-1a.toml"], 0);
        assert!(stdout.contains("error +0.000 s"), "{stdout}");
        assert!(!stdout.contains("NOT achievable"), "{stdout}");
        let v = json(&["nav", "run", "../../examples/nav/test-1a.toml", "--json"]);
        assert_eq!(v["became_infeasible_at_s"], Value::Null);
        assert_eq!(v["arrival_on_time"], true);
        // The raw controller figure is unchanged: 2.4 ms at the last cycle.
        assert!(v["last_predicted_miss_s"].as_f64().unwrap() < 0.01);
        let (stdout, _) = run(&["demo", "--out", tmp("demo").to_str().unwrap()], 0);
        assert!(!stdout.contains("NOT achievable"), "{stdout}");
    }

    const MC: &str = "../../examples/nav/monte-carlo.toml";

    #[test]
    fn regress_issue_9_short_random_forms_give_the_same_batch() {
        let short = scenario(
            MC,
            "short.toml",
            &[
                ("{ distribution = \"normal\", sd = 10.0 }", "{ sd = 10.0 }"),
                (
                    "{ distribution = \"uniform\", min = 0.5, max = 1.5 }",
                    "{ min = 0.5, max = 1.5 }",
                ),
                (
                    "{ distribution = \"normal\", mean = 225000.0, sd = 10000.0 }",
                    "{ mean = 225000.0, sd = 10000.0 }",
                ),
            ],
        );
        let args = |p: &str| -> Vec<String> {
            ["nav", "batch", p, "--runs", "4", "--seed", "7", "--json"]
                .map(String::from)
                .to_vec()
        };
        let a: Vec<String> = args(MC);
        let b: Vec<String> = args(short.to_str().unwrap());
        let a = json(&a.iter().map(String::as_str).collect::<Vec<_>>());
        let b = json(&b.iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!(a, b);
        // Unknown or mixed fields in the inline tables are refused with file:line and field.
        for (name, edit, needle) in [
            ("stdev.toml", "{ sd = 10.0, stdev = 1.0 }", "stdev"),
            ("mixed.toml", "{ sd = 10.0, max = 1.0 }", "max"),
        ] {
            let p = scenario(
                MC,
                name,
                &[("{ distribution = \"normal\", sd = 10.0 }", edit)],
            );
            let (_, stderr) = run(&["nav", "batch", p.to_str().unwrap()], 2);
            assert!(
                stderr.contains(&format!("{name}:")) && stderr.contains(needle),
                "{stderr}"
            );
        }
    }

    #[test]
    fn regress_issue_9_draws_likely_outside_their_range_are_refused() {
        for (name, from, to, field) in [
            (
                "heavy.toml",
                "{ distribution = \"normal\", mean = 225000.0, sd = 10000.0 }",
                "{ mean = 225000.0, sd = 60000.0 }",
                "random.weight_lb",
            ),
            (
                "delay.toml",
                "{ distribution = \"uniform\", min = 0.5, max = 1.5 }",
                "{ mean = 1.0, sd = 1.0 }",
                "random.pilot_delay_s",
            ),
        ] {
            let p = scenario(MC, name, &[(from, to)]);
            let (_, stderr) = run(&["nav", "batch", p.to_str().unwrap(), "--runs", "2"], 2);
            assert!(
                stderr.contains(field) && stderr.contains("likely"),
                "{stderr}"
            );
        }
    }

    #[test]
    fn regress_issue_9_failed_runs_are_counted_grouped_and_replayable() {
        // A 100-s limit: no run reaches the fix.
        let p = scenario(
            MC,
            "timeout.toml",
            &[(
                "output_interval_s = 30.0",
                "output_interval_s = 30.0\ntime_limit_s = 100.0",
            )],
        );
        let path = p.to_str().unwrap();
        let (stdout, stderr) = run(
            &["nav", "batch", path, "--runs", "3", "--seed", "7", "--json"],
            1,
        );
        let v: Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["requested_runs"], 3);
        assert_eq!(v["completed_runs"], 0);
        assert_eq!(v["runs"], 0);
        assert_eq!(v["failed_runs"], 3);
        assert_eq!(v["mean_error_s"], Value::Null);
        let f = v["failures"].as_array().unwrap();
        assert_eq!(f.len(), 1, "{v}");
        assert_eq!(f[0]["runs"], serde_json::json!([0, 1, 2]));
        assert!(
            f[0]["reason"]
                .as_str()
                .unwrap()
                .contains("not passed within … s"),
            "{v}"
        );
        assert!(stderr.contains("3 of 3 runs failed"), "{stderr}");
        let (stdout, _) = run(&["nav", "batch", path, "--runs", "3", "--seed", "7"], 1);
        assert!(
            stdout.contains("failed, 3 runs: ") && stdout.contains("(runs 0, 1, 2;"),
            "{stdout}"
        );
        assert!(stdout.contains("--replay 0"), "{stdout}");
        // Replaying run 1 alone: its draws, and the same failure.
        let (stdout, stderr) = run(
            &[
                "nav", "batch", path, "--seed", "7", "--replay", "1", "--json",
            ],
            1,
        );
        let r: Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(r["run"], 1);
        assert!(r["inputs"]["weight_lb"].as_f64().is_some(), "{r}");
        assert!(
            stderr.contains("run 1: the waypoint was not passed within 100 s"),
            "{stderr}"
        );
        // The successful replay of a normal batch's run gives that run's arrival, bit for bit.
        let whole = json(&["nav", "batch", MC, "--runs", "1", "--seed", "7", "--json"]);
        let one = json(&["nav", "batch", MC, "--seed", "7", "--replay", "0", "--json"]);
        assert_eq!(whole["mean_error_s"], one["arrival_error_s"]);
    }
}

#[test]
fn architecture_lists_every_workspace_crate() {
    let manifest = std::fs::read_to_string("../../Cargo.toml").unwrap();
    let arch = std::fs::read_to_string("../../ARCHITECTURE.md").unwrap();
    let members: Vec<&str> = manifest
        .lines()
        .filter_map(|l| l.trim().strip_prefix("\"crates/"))
        .map(|l| l.trim_end_matches("\",").trim_end_matches('"'))
        .collect();
    assert!(members.len() >= 7, "{members:?}");
    for m in members {
        assert!(
            arch.contains(&format!("`{m}`")),
            "ARCHITECTURE.md does not list {m}"
        );
    }
}

/// `skyward perf point` (issue 10 item 5, first slice): the JSON contract keys with spec
/// perf-tvc §13.3's reference values for the simple model, and exit 2 naming the flag.
/// `perf envelope` and the demo's performance section (issue 10 item 5).
mod perf_envelope;
/// `perf` options: `--method` on tables, default envelope load factors, part-power SFC.
mod perf_options;

mod perf {
    use super::*;

    fn point_json(args: &[&str]) -> Value {
        let mut all = vec![
            "perf", "point", "--mach", "0.8", "--alt-ft", "30000", "--json",
        ];
        all.extend_from_slice(args);
        let (stdout, _) = run(&all, 0);
        serde_json::from_str(&stdout).unwrap()
    }

    fn near(v: &Value, reference: f64) {
        let x = v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"));
        assert!(
            ((x - reference) / reference).abs() < 5e-4,
            "{x} vs {reference}"
        );
    }

    #[test]
    fn point_json_keys_and_spec_13_3_values() {
        let j = point_json(&["--power", "mil"]);
        for key in [
            "mach",
            "altitude_ft",
            "power",
            "case",
            "ps_fps",
            "sustained_load_factor",
            "sustained_turn_rate_dps",
            "instantaneous_turn_rate_dps",
            "corner_speed_kt",
            "thrust_required_pct_3g",
            "nozzle_deg",
            "limited_by",
        ] {
            assert!(j.get(key).is_some(), "missing key {key}: {j}");
        }
        assert_eq!(j["power"], "mil");
        assert_eq!(j["case"], 3);
        near(&j["ps_fps"]["1"], 130.56);
        near(&j["ps_fps"]["3"], -185.04);
        near(&j["ps_fps"]["5"], -817.21);
        // 9 g needs C_L 1.84 > C_Lmax 1.6 here: not attainable.
        assert!(j["ps_fps"]["9"].is_null(), "{j}");
        near(&j["sustained_load_factor"], 2.0762);
        near(&j["sustained_turn_rate_dps"], 4.215);
        assert_eq!(j["limited_by"], "thrust");
        // A 3 g turn cannot be sustained at military power (P_s(3 g) < 0).
        assert!(j["thrust_required_pct_3g"].is_null());
        let j = point_json(&["--power", "max-ab", "--case", "1"]);
        near(&j["ps_fps"]["1"], 403.67);
        near(&j["ps_fps"]["3"], 78.27);
        near(&j["sustained_load_factor"], 3.3052);
        near(&j["sustained_turn_rate_dps"], 7.298);
        assert_eq!(j["nozzle_deg"], 0.0);
        assert_eq!(j["instantaneous_limited_by"], "cl_max");
        // The seed's optimiser reproduces §13.3 as well; the ±20° hardware range does not bind.
        for extra in [&["--method", "seed"][..], &["--nozzle", "hardware"][..]] {
            let mut args = vec!["--power", "max-ab"];
            args.extend_from_slice(extra);
            let j = point_json(&args);
            near(&j["ps_fps"]["3"], 100.85);
            near(&j["sustained_load_factor"], 3.4115);
            near(&j["sustained_turn_rate_dps"], 7.556);
        }
    }

    #[test]
    fn bad_input_exits_2_naming_the_argument() {
        let base = ["perf", "point", "--alt-ft", "30000", "--power", "mil"];
        for (extra, needle) in [
            (&["--mach", "2.6"][..], "--mach"),
            (&["--mach", "0"][..], "--mach"),
            (&["--mach", "2.0", "--alt-ft", "0"][..], "dynamic pressure"),
            (&["--mach", "0.8", "--case", "4"][..], "--case"),
            (&["--mach", "0.8", "--weight-lb", "-5"][..], "--weight-lb"),
            (
                &["--mach", "0.8", "--aircraft", "b707-320b"][..],
                "--aircraft",
            ),
            (
                &["--mach", "0.8", "--aircraft", "no-such-fighter"][..],
                "no-such-fighter",
            ),
        ] {
            let mut args: Vec<&str> = base.to_vec();
            if extra.contains(&"--alt-ft") {
                args.truncate(2);
                args.extend_from_slice(&["--power", "mil"]);
            }
            args.extend_from_slice(extra);
            let (_, stderr) = run(&args, 2);
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
        let (_, stderr) = run(
            &[
                "perf", "point", "--mach", "0.8", "--alt-ft", "200000", "--power", "mil",
            ],
            2,
        );
        assert!(
            stderr.contains("--alt-ft") && stderr.contains("100000"),
            "{stderr}"
        );
        let (_, stderr) = run(
            &[
                "perf", "point", "--mach", "0.8", "--alt-ft", "1", "--power", "full",
            ],
            2,
        );
        assert!(stderr.contains("--power"), "{stderr}");
    }

    #[test]
    fn text_output_names_the_limits() {
        let (stdout, _) = run(
            &[
                "perf", "point", "--mach", "0.8", "--alt-ft", "30000", "--power", "mil",
            ],
            0,
        );
        assert!(
            stdout.contains("limited by thrust") && stdout.contains("limited by cl_max"),
            "{stdout}"
        );
        assert!(stdout.contains("130.56"), "{stdout}");
        let (stdout, _) = run(&["aircraft", "list"], 0);
        assert!(stdout.contains("f15-stol-simple"), "{stdout}");
    }
}

/// Issue 8 item 7: every figure the project printed before the one-engine restructuring is
/// unchanged, bit for bit. The fixtures under `tests/fixtures/figures-before-issue-8/` were
/// written by the landed binary before the change (commit 963526c) with the arguments below.
/// A fixture's keys (JSON) and columns (CSV) must be present with the same value; outputs may
/// gain keys or columns (issue 9 adds failure counts to the batch summary). One value was
/// changed on purpose, by issue 9 item 7: test 1A's `became_infeasible_*` keys are `null`
/// (a 2.4-ms predicted miss is on time; see VALIDATION.md).
mod figures_unchanged {
    use super::*;
    use std::path::PathBuf;

    fn fixture(name: &str) -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/figures-before-issue-8")
            .join(name)
    }

    /// Every key of `before` is in `now` with an identical value (numbers compared as f64
    /// bits through serde_json's shortest round-trip text).
    fn assert_contains(before: &Value, now: &Value, path: &str) {
        match (before, now) {
            (Value::Object(b), Value::Object(n)) => {
                for (k, v) in b {
                    let nv = n
                        .get(k)
                        .unwrap_or_else(|| panic!("{path}.{k}: key missing now"));
                    assert_contains(v, nv, &format!("{path}.{k}"));
                }
            }
            (Value::Array(b), Value::Array(n)) => {
                assert_eq!(b.len(), n.len(), "{path}: array length changed");
                for (i, (bv, nv)) in b.iter().zip(n).enumerate() {
                    assert_contains(bv, nv, &format!("{path}[{i}]"));
                }
            }
            _ => assert_eq!(before, now, "{path}: value changed"),
        }
    }

    fn check_json(name: &str, args: &[&str]) {
        let before: Value =
            serde_json::from_str(&std::fs::read_to_string(fixture(name)).unwrap()).unwrap();
        let now = json(args);
        assert_contains(&before, &now, name);
    }

    /// Every column of the fixture CSV is in the new CSV with the same text in every row.
    fn check_csv(name: &str, written: &std::path::Path) {
        let before = std::fs::read_to_string(fixture(name)).unwrap();
        let now = std::fs::read_to_string(written).unwrap();
        let table = |s: &str| -> Vec<Vec<String>> {
            s.lines()
                .map(|l| l.split(',').map(str::to_owned).collect())
                .collect()
        };
        let (b, n) = (table(&before), table(&now));
        assert_eq!(b.len(), n.len(), "{name}: row count changed");
        for (col, head) in b[0].iter().enumerate() {
            let ncol = n[0]
                .iter()
                .position(|h| h == head)
                .unwrap_or_else(|| panic!("{name}: column {head} missing now"));
            for (row, (br, nr)) in b.iter().zip(&n).enumerate().skip(1) {
                assert_eq!(br[col], nr[ncol], "{name}: row {row} column {head}");
            }
        }
    }

    #[test]
    fn table_5_1_json() {
        check_json(
            "decel_table_5_1.json",
            &["b707", "decel", "--table-5-1", "--json"],
        );
    }

    #[test]
    fn table_5_2_json() {
        check_json(
            "climb_table_5_2.json",
            &["b707", "climb", "--table-5-2", "--json"],
        );
    }

    #[test]
    fn table_5_3_json() {
        check_json("nav_table_5_3.json", &["nav", "table-5-3", "--json"]);
    }

    #[test]
    fn trim_json() {
        check_json(
            "trim_fl350_m078.json",
            &[
                "b707", "trim", "--alt-ft", "35000", "--mach", "0.78", "--json",
            ],
        );
        check_json(
            "trim_turn.json",
            &[
                "b707",
                "trim",
                "--alt-ft",
                "20000",
                "--cas-kt",
                "300",
                "--bank-deg",
                "30",
                "--json",
            ],
        );
    }

    #[test]
    fn vmax_json() {
        check_json(
            "vmax_25000.json",
            &["b707", "vmax", "--alt-ft", "25000", "--json"],
        );
        check_json(
            "vmax_35000.json",
            &["b707", "vmax", "--alt-ft", "35000", "--json"],
        );
    }

    #[test]
    fn monte_carlo_64_runs_json() {
        let scenario = example_path("examples/nav/monte-carlo.toml");
        check_json(
            "nav_batch_64.json",
            &[
                "nav", "batch", &scenario, "--runs", "64", "--seed", "7", "--json", "--quiet",
            ],
        );
    }

    /// `skyward COMMAND SUBCOMMAND SCENARIO --json --csv TMP`: both outputs against their fixtures.
    fn check_scenario_run(command: [&str; 2], scenario: &str, fixture_stem: &str) {
        let dir =
            std::env::temp_dir().join(format!("skyward-fig-{fixture_stem}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("history.csv");
        let scenario = example_path(scenario);
        let args = [
            command[0],
            command[1],
            &scenario,
            "--json",
            "--csv",
            csv.to_str().unwrap(),
        ];
        check_json(&format!("{fixture_stem}.json"), &args);
        check_csv(&format!("{fixture_stem}.csv"), &csv);
    }

    #[test]
    fn nav_run_test_1a_json_and_csv() {
        check_scenario_run(["nav", "run"], "examples/nav/test-1a.toml", "nav_test_1a");
    }

    #[test]
    fn fly_cruise_descent_json_and_csv() {
        check_scenario_run(
            ["b707", "fly"],
            "examples/b707/cruise-descent.toml",
            "fly_cruise",
        );
    }
}

/// The mutation test through the real binary (issue 9 item 13): exit codes and messages. The
/// in-process part with many more cases is skyward-studies' `fuzz` test; the long run its
/// `fuzz_inputs` example.
mod fuzz_binary {
    use super::*;
    use skyward_data::mutate::mutate;
    use std::time::Duration;

    const B707: &str = include_str!("../../../data/aircraft/b707-320b.toml");
    const FLY: &str = include_str!("../../../examples/b707/cruise-descent.toml");

    fn dir() -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("skyward-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// Runs `args`; returns the exit code and stderr after checking the contract: no signal,
    /// no panic, no timeout; exit 2 says file:line:col (or names the unreadable file); exit 0
    /// JSON holds no null (NaN/∞); exit 1 names a physical failure.
    fn contract(args: &[&str], case: &str) -> i32 {
        let out = skyward()
            .args(args)
            .timeout(Duration::from_secs(120))
            .output()
            .expect("runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let code = out
            .status
            .code()
            .unwrap_or_else(|| panic!("{case}: signal or timeout"));
        assert!(!stderr.contains("panicked"), "{case}: {stderr}");
        match code {
            0 => {
                if args.contains(&"--json") {
                    let v: Value = serde_json::from_str(&stdout).expect("JSON");
                    let text = v.to_string();
                    assert!(
                        !text.contains("null") || text.contains("\"error\":null"),
                        "{case}: {text}"
                    );
                }
            }
            2 => {
                let located = stderr.lines().filter(|l| l.contains(".toml")).all(|l| {
                    l.contains("cannot read") || l.contains("problem(s) found") || {
                        // file:line:col: …
                        let after = l.split(".toml:").nth(1).unwrap_or("");
                        after.split(':').take(2).all(|n| n.parse::<usize>().is_ok())
                    }
                });
                // An unreadable aircraft reference names the file it could not read.
                let unreadable = stderr.contains("cannot read ");
                assert!(
                    (located && stderr.contains(".toml")) || unreadable,
                    "{case}: {stderr}"
                );
            }
            1 => {
                let physical = ["trim", "alpha", "ground", "α", "atmosphere", "altitude"];
                assert!(
                    physical.iter().any(|w| stderr.to_lowercase().contains(w)),
                    "{case}: exit 1 without a physical reason: {stderr}"
                );
            }
            other => panic!("{case}: exit {other}: {stderr}"),
        }
        code
    }

    #[test]
    fn mutated_files_exit_0_1_or_2_by_the_contract() {
        let d = dir();
        let short_fly = FLY.replace("duration_s = 600.0", "duration_s = 3.0");
        let mut codes = std::collections::BTreeMap::new();
        for seed in 0..48u64 {
            // An aircraft file, checked and flown for 3 s.
            let (aircraft, m) = mutate(B707, seed);
            let ac = d.join(format!("ac{seed}.toml"));
            std::fs::write(&ac, &aircraft).unwrap();
            let case = format!("b707-320b.toml seed {seed} {m:?}");
            let c = contract(&["aircraft", "check", ac.to_str().unwrap()], &case);
            *codes.entry(("aircraft check", c)).or_insert(0) += 1;
            let sc = d.join(format!("fly-ac{seed}.toml"));
            std::fs::write(
                &sc,
                short_fly.replace("../../data/aircraft/b707-320b.toml", ac.to_str().unwrap()),
            )
            .unwrap();
            let c = contract(&["b707", "fly", sc.to_str().unwrap(), "--json"], &case);
            *codes.entry(("fly (aircraft)", c)).or_insert(0) += 1;
            // A fly scenario (the aircraft by bundled name).
            let (scenario, m) = mutate(
                &short_fly.replace("../../data/aircraft/b707-320b.toml", "b707-320b"),
                seed,
            );
            if scenario.contains("duration_s = 1e5") || scenario.contains("duration_s = 30") {
                continue; // a valid but long run: not a door test
            }
            let sc = d.join(format!("fly{seed}.toml"));
            std::fs::write(&sc, &scenario).unwrap();
            let case = format!("cruise-descent.toml seed {seed} {m:?}");
            let c = contract(&["b707", "fly", sc.to_str().unwrap(), "--json"], &case);
            *codes.entry(("fly (scenario)", c)).or_insert(0) += 1;
        }
        println!("{codes:?}");
        // Every exit code occurs: the test sees refusals and runs alike.
        assert!(codes.keys().any(|(_, c)| *c == 0) && codes.keys().any(|(_, c)| *c == 2));
    }

    #[test]
    fn regress_issue_9_bad_relations_and_inline_fields_exit_2_at_their_line() {
        let d = dir();
        for (name, from, to, field) in [
            (
                "incidence",
                "incidence_deg = 1.9",
                "incidence_deg = 30",
                "aero.lift.incidence_deg",
            ),
            (
                "ki",
                "speed_ki_per_m = 0.01",
                "speed_ki_per_m = 1e308",
                "autopilot.speed_ki_per_m",
            ),
            (
                "k",
                "offset = 0.0524",
                "offset = -0.0524",
                "aero.drag.k_bands[0].offset",
            ),
        ] {
            let ac = d.join(format!("rel-{name}.toml"));
            std::fs::write(&ac, B707.replace(from, to)).unwrap();
            let (_, stderr) = run(&["aircraft", "check", ac.to_str().unwrap()], 2);
            assert!(stderr.contains(&format!("field '{field}'")), "{stderr}");
            assert!(!stderr.contains("000000000"), "{stderr}");
            let sc = d.join(format!("rel-{name}-fly.toml"));
            std::fs::write(
                &sc,
                FLY.replace("../../data/aircraft/b707-320b.toml", ac.to_str().unwrap()),
            )
            .unwrap();
            run(&["b707", "fly", sc.to_str().unwrap()], 2);
            run(
                &[
                    "b707",
                    "fly",
                    sc.to_str().unwrap(),
                    "--csv",
                    d.join("x.csv").to_str().unwrap(),
                ],
                2,
            );
        }
        for (from, to, field) in [
            (
                "atmosphere = { model = \"seed000-fast\" }",
                "atmosphere = { model = \"us1976\", isa_dev = 15 }",
                "unknown field `isa_dev`",
            ),
            (
                "atmosphere = { model = \"seed000-fast\" }",
                "atmosphere = { model = \"seed000-fast\", isa_dev_k = 15 }",
                "needs model = \"us1976\"",
            ),
            (
                "heading_deg = 90.0\n\n[autopilot]",
                "heading_deg = nan\n\n[autopilot]",
                "initial.heading_deg",
            ),
            ("cas_kt = 300.0", "cas_kt = -300.0", "autopilot.cas_kt"),
            ("cas_kt = 300.0", "mach = 2.0", "autopilot.mach"),
        ] {
            let sc = d.join("bad-fly.toml");
            let text = FLY
                .replace("../../data/aircraft/b707-320b.toml", "b707-320b")
                .replace(from, to);
            assert_ne!(text, FLY, "{from}");
            std::fs::write(&sc, text).unwrap();
            let (_, stderr) = run(&["b707", "fly", sc.to_str().unwrap()], 2);
            assert!(stderr.contains(field), "{stderr}");
            assert!(stderr.contains("bad-fly.toml:"), "{stderr}");
        }
    }
}

/// `skyward perf` on the tabular `f15-stol` (issue 10 items 1, 5, 6, 8): `perf point` on any
/// point-performance aircraft, `perf tables` JSON rows against the seed's Tables I–IX,
/// `perf calibrate` printing and writing the calibrated file, and bad input exit 2 naming
/// the argument and the data's range.
mod perf_data {
    use super::*;

    #[test]
    fn point_dispatches_the_tabular_f15_and_keeps_the_contract_keys() {
        let j = json(&[
            "perf",
            "point",
            "--aircraft",
            "f15-stol",
            "--mach",
            "0.8",
            "--alt-ft",
            "10000",
            "--power",
            "max-ab",
            "--case",
            "1",
            "--json",
        ]);
        for key in [
            "mach",
            "altitude_ft",
            "power",
            "case",
            "ps_fps",
            "sustained_load_factor",
            "sustained_turn_rate_dps",
            "instantaneous_turn_rate_dps",
            "corner_speed_kt",
            "thrust_required_pct_3g",
            "nozzle_deg",
            "limited_by",
            "level_acceleration_fps2",
            "climb_rate_ft_min",
            "cruise_throttle_pct",
            "specific_range_nmi_per_lb",
        ] {
            assert!(j.get(key).is_some(), "missing {key}: {j}");
        }
        // Table II, max A/B, Case 1: P_s(1 g) 794 ft/s, sustained n 7.59 (seed), ±5 %.
        let ps1 = j["ps_fps"]["1"].as_f64().unwrap();
        assert!(rel(ps1, 794.0) < 0.05, "{ps1}");
        assert!(
            rel(j["sustained_load_factor"].as_f64().unwrap(), 7.59) < 0.05,
            "{j}"
        );
        // Climb rate = P_s(1 g)·60; level acceleration = g·P_s/V (V = 0.8·1077.4 ft/s).
        assert!((j["climb_rate_ft_min"].as_f64().unwrap() - 60.0 * ps1).abs() < 1e-6);
        let v_fps = 0.8 * 1077.39;
        let accel = j["level_acceleration_fps2"].as_f64().unwrap();
        assert!(rel(accel, 32.174 * ps1 / v_fps) < 1e-3, "{accel}");
        // Vectoring (Case 3) sustains more than Case 1, as Table II (8.43 vs 7.59).
        let j3 = json(&[
            "perf",
            "point",
            "--aircraft",
            "f15-stol",
            "--mach",
            "0.8",
            "--alt-ft",
            "10000",
            "--power",
            "max-ab",
            "--json",
        ]);
        let n3 = j3["sustained_load_factor"].as_f64().unwrap();
        assert!(
            n3 > j["sustained_load_factor"].as_f64().unwrap() + 0.3,
            "{n3}"
        );
        assert!(j3["nozzle_deg"].as_f64().unwrap() > 5.0, "{j3}");
        // Cruise at military: a throttle below 100 % and a positive specific range.
        let cruise = j3["cruise_throttle_pct"].as_f64().unwrap();
        assert!(cruise > 10.0 && cruise < 100.0, "{cruise}");
        assert!(j3["specific_range_nmi_per_lb"].as_f64().unwrap() > 0.0);
    }

    #[test]
    fn tables_json_rows_hold_every_entry_case_and_the_seed_values() {
        let v = json(&["perf", "tables", "--json"]);
        let rows = v.as_array().unwrap();
        assert_eq!(rows.len(), 99 * 3);
        for key in [
            "table",
            "mach",
            "altitude_ft",
            "power",
            "quantity",
            "case",
            "seed_value",
            "value",
            "seed_nozzle_deg",
            "nozzle_deg",
        ] {
            assert!(rows[0].get(key).is_some(), "missing {key}");
        }
        // Table III max A/B sustained load factor, Case 3: the seed's 9.00 (cap), ours 9.
        let r = rows
            .iter()
            .find(|r| {
                r["table"] == "III"
                    && r["power"] == "max-ab"
                    && r["quantity"] == "sustained_load_factor"
                    && r["case"] == 3
            })
            .unwrap();
        assert_eq!(r["seed_value"], 9.0);
        assert!((r["value"].as_f64().unwrap() - 9.0).abs() < 1e-9, "{r}");
        assert_eq!(r["seed_nozzle_deg"], 17.0);
        let (stdout, _) = run(&["perf", "tables"], 0);
        assert!(stdout.contains("Table IX — M 1.40, 30000 ft"), "{stdout}");
        assert!(stdout.contains("[pass] Case 1 within"), "{stdout}");
        assert!(stdout.contains("miss "), "{stdout}");
    }

    #[test]
    fn calibrate_prints_parameters_and_residuals_and_writes_the_bundled_file() {
        let dir = std::env::temp_dir().join(format!("skyward-cal-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("f15.toml");
        let out_s = out.to_string_lossy().to_string();
        let (stdout, _) = run(&["perf", "calibrate", "--write", &out_s], 0);
        assert!(
            stdout.contains("cd0 fit") && stdout.contains("after %"),
            "{stdout}"
        );
        assert!(stdout.contains("73 equations"), "{stdout}");
        // The bundled file is the calibration's fixed point: writing it again gives it back.
        let bundled = std::fs::read_to_string(example_path("data/aircraft/f15-stol.toml")).unwrap();
        assert_eq!(std::fs::read_to_string(&out).unwrap(), bundled);
        let (stdout, _) = run(&["aircraft", "check", &out_s], 0);
        assert!(stdout.contains("fighter_tvc"), "{stdout}");
        let (_, stderr) = run(&["perf", "calibrate", "--aircraft", "f15-stol-simple"], 2);
        assert!(
            stderr.contains("--aircraft") && stderr.contains("fighter_tvc"),
            "{stderr}"
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn bad_input_exits_2_naming_the_argument_and_the_data_range() {
        let base = ["perf", "point", "--aircraft", "f15-stol", "--power", "mil"];
        for (extra, needles) in [
            // Military tables end at Mach 1.5 and 50,000 ft.
            (
                &["--mach", "1.8", "--alt-ft", "30000"][..],
                &["--mach", "1.5", "mil data"][..],
            ),
            (
                &["--mach", "0.8", "--alt-ft", "55000"][..],
                &["--alt-ft", "50000"][..],
            ),
            (
                &["--mach", "0.8", "--alt-ft", "-500"][..],
                &["--alt-ft", "0"][..],
            ),
        ] {
            let mut args = base.to_vec();
            args.extend_from_slice(extra);
            let (_, stderr) = run(&args, 2);
            for n in needles {
                assert!(stderr.contains(n), "{args:?}: {stderr}");
            }
        }
        let (_, stderr) = run(
            &[
                "perf",
                "point",
                "--aircraft",
                "f16",
                "--mach",
                "0.8",
                "--alt-ft",
                "1",
                "--power",
                "mil",
            ],
            2,
        );
        // Every bundled point-performance aircraft is offered, the AML fighters included.
        assert!(
            stderr.contains("--aircraft")
                && stderr
                    .contains("expected one of f15-stol, f4e, f15-stol-simple, generic-fighter"),
            "{stderr}"
        );
        // A table whose row does not match its axes: file, line and field.
        let dir = std::env::temp_dir().join(format!("skyward-bad-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("bad.toml");
        let text = std::fs::read_to_string(example_path("data/aircraft/f15-stol.toml")).unwrap();
        let broken = text.replacen("values = [\n    [", "values = [\n    [1.0, ", 1);
        std::fs::write(&bad, broken).unwrap();
        let bad_s = bad.to_string_lossy().to_string();
        let (_, stderr) = run(
            &[
                "perf",
                "point",
                "--aircraft",
                &bad_s,
                "--mach",
                "0.8",
                "--alt-ft",
                "1",
                "--power",
                "mil",
            ],
            2,
        );
        assert!(
            stderr.contains("bad.toml:")
                && stderr.contains("aero.polar.cd.values[0]")
                && stderr.contains("28 values (one per y breakpoint)"),
            "{stderr}"
        );
        std::fs::remove_dir_all(&dir).ok();
        // A load factor ≤ 0: exit 2 naming --load-factor and its range.
        let (_, stderr) = run(
            &[
                "perf",
                "point",
                "--aircraft",
                "f15-stol",
                "--mach",
                "0.8",
                "--alt-ft",
                "10000",
                "--power",
                "mil",
                "--load-factor",
                "0",
            ],
            2,
        );
        assert!(
            stderr.contains("--load-factor") && stderr.contains("0 < v ≤ 20 g"),
            "{stderr}"
        );
        // --load-factor 3 gives the same P_s as the "3" key.
        let j = json(&[
            "perf",
            "point",
            "--aircraft",
            "f15-stol",
            "--mach",
            "0.8",
            "--alt-ft",
            "10000",
            "--power",
            "mil",
            "--load-factor",
            "3",
            "--json",
        ]);
        assert_eq!(j["ps_at_load_factor_fps"], j["ps_fps"]["3"]);
    }
}

/// `skyward nesc run|check` (issue 12): NASA NESC check-cases on the rotating-earth 6-DOF.
mod nesc {
    use super::*;

    fn tmp(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("skyward-nesc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn run_case_6_json_final_state_in_nasa_units() {
        let v = json(&["nesc", "run", "6", "--json"]);
        assert_eq!(v["case"], 6);
        assert_eq!(v["completed"], true);
        assert_eq!(v["samples"], 301);
        assert!(v["run_time_s"].as_f64().unwrap() > 0.0);
        let s = &v["final_state"];
        assert_eq!(s["time"], 30.0);
        // Spec §6 at 30 s: 16,284.45 ft [16,283.83 … 16,284.72], V_D 864.0102 ft/s,
        // roll −0.1253956°, longitude 5.33798e-5°.
        let h = s["altitudeMsl_ft"].as_f64().unwrap();
        assert!((h - 16_284.45).abs() < 0.3, "{h}");
        assert!((s["feVelocity_ft_s_Z"].as_f64().unwrap() - 864.0102).abs() < 0.01);
        assert!((s["eulerAngle_deg_Roll"].as_f64().unwrap() + 0.125_395_6).abs() < 1e-6);
        assert!((s["longitude_deg"].as_f64().unwrap() - 5.337_98e-5).abs() < 3e-10);
        // Gravity magnitude without the centrifugal term, ft/s² (J2, near the equator).
        let g = s["localGravity_ft_s2"].as_f64().unwrap();
        assert!(g > 32.10 && g < 32.20, "{g}");
    }

    #[test]
    fn run_csv_has_time_and_the_nasa_columns_every_tenth_of_a_second() {
        let csv = tmp("case-01.csv");
        let (stdout, _) = run(&["nesc", "run", "1", "--csv", csv.to_str().unwrap()], 0);
        assert!(stdout.contains("301 samples"), "{stdout}");
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap();
        assert!(header.starts_with(
            "time,altitudeMsl_ft,latitude_deg,longitude_deg,feVelocity_ft_s_X,feVelocity_ft_s_Y,\
             feVelocity_ft_s_Z,eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,eulerAngle_deg_Roll,\
             bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,bodyAngularRateWrtEi_deg_s_Yaw"
        ), "{header}");
        assert!(header.ends_with("mach,dynamicPressure_lbf_ft2,trueAirspeed_nmi_h"));
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), 301);
        // First row: 30,000 ft at rest on the equator; ECI velocity east 1,528.1098 ft/s.
        let names: Vec<&str> = header.split(',').collect();
        let first: Vec<f64> = rows[0].split(',').map(|x| x.parse().unwrap()).collect();
        let col = |n: &str| names.iter().position(|c| *c == n).unwrap();
        assert_eq!(first[col("altitudeMsl_ft")], 30_000.0);
        assert!((first[col("eiVelocity_ft_s_Y")] - 1_528.109_8).abs() < 1e-4);
        assert!((first[col("localGravity_ft_s2")] - 32.106_535_951_9).abs() < 1e-8);
        let t1: f64 = rows[1].split(',').next().unwrap().parse().unwrap();
        assert!((t1 - 0.1).abs() < 1e-9);
    }

    #[test]
    fn check_passes_every_case_with_reference_data_and_draws_the_plots() {
        let svg = tmp("svg");
        let v = json(&["nesc", "check", "--json", "--svg", svg.to_str().unwrap()]);
        assert_eq!(v["pass"], true, "{v}");
        let cases: Vec<u64> = v["cases"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["case"].as_u64().unwrap())
            .collect();
        assert_eq!(cases, [1, 2, 3, 4, 5, 6, 7, 9]);
        assert_eq!(v["without_reference"], serde_json::json!([8, 10]));
        for c in v["cases"].as_array().unwrap() {
            assert_eq!(c["variables"].as_array().unwrap().len(), 12);
            for var in c["variables"].as_array().unwrap() {
                assert!(var["worst_fraction"].as_f64().unwrap() <= 1.0, "{var}");
                assert!(var["margin"].as_f64().unwrap() > 0.0);
            }
        }
        assert!(svg.join("case-06-altitudeMsl_ft.svg").exists());
        assert!(std::fs::read_to_string(svg.join("index.html"))
            .unwrap()
            .contains("case-09-longitude_deg.svg"));
        let (stdout, _) = run(&["nesc", "check"], 0);
        assert!(stdout.contains("case 6: PASS"), "{stdout}");
        assert!(
            stdout.contains("no reference data for case(s) 8, 10"),
            "{stdout}"
        );
    }

    #[test]
    fn bad_scenario_exits_2_with_file_line_and_field() {
        let good = std::fs::read_to_string(example_path("examples/nesc/case-06.toml")).unwrap();
        let bad = tmp("bad.toml");
        std::fs::write(&bad, good.replace("dt_s = 0.01", "dt_s = 0.03")).unwrap();
        let (_, stderr) = run(&["nesc", "run", bad.to_str().unwrap()], 2);
        let line = good
            .lines()
            .position(|l| l.starts_with("output_interval_s"))
            .unwrap()
            + 1;
        assert!(stderr.contains(&format!("bad.toml:{line}:")), "{stderr}");
        assert!(
            stderr.contains("run.output_interval_s") && stderr.contains("whole number of steps"),
            "{stderr}"
        );
        // A vehicle file that does not exist: the file is named, exit 2.
        std::fs::write(&bad, good.replace("cannonball_aero.dml", "missing.dml")).unwrap();
        let (_, stderr) = run(&["nesc", "run", bad.to_str().unwrap()], 2);
        assert!(stderr.contains("missing.dml"), "{stderr}");
        let (_, stderr) = run(&["nesc", "run", "11"], 2);
        assert!(stderr.contains("1 to 10"), "{stderr}");
        let (_, stderr) = run(&["nesc", "check", "--data", "/nonexistent/nesc"], 2);
        assert!(stderr.contains("--data"), "{stderr}");
    }
}

mod combat {
    use super::*;

    fn tmp(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("skyward-combat-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn run_json_contract_csv_and_acmi() {
        let csv = tmp("offensive.csv");
        let acmi = tmp("offensive.acmi");
        let v = json(&[
            "combat",
            "run",
            &example_path("examples/combat/offensive.toml"),
            "--json",
            "--csv",
            csv.to_str().unwrap(),
            "--acmi",
            acmi.to_str().unwrap(),
        ]);
        assert_eq!(v["duration_s"], 120.0);
        assert_eq!(v["completed"], true);
        for side in ["attacker", "target"] {
            for key in ["offensive_time_s", "final_altitude_ft", "final_mach"] {
                assert!(v[side][key].is_f64(), "{side}.{key}: {v}");
            }
            assert_eq!(v[side]["weapon_time_s"].as_array().unwrap().len(), 3);
        }
        assert!(v["min_range_ft"].as_f64().unwrap() > 0.0);
        // Offensive start: the attacker holds the advantage.
        assert!(
            v["attacker"]["offensive_time_s"].as_f64().unwrap()
                > v["target"]["offensive_time_s"].as_f64().unwrap()
        );
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap();
        assert!(
            header.starts_with("time_s,range_ft,range_rate_ft_s,a_x_ft"),
            "{header}"
        );
        assert_eq!(lines.count(), 1921);
        let replay = std::fs::read_to_string(&acmi).unwrap();
        assert!(replay.starts_with("FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime="));
        assert_eq!(replay.matches("\n#").count(), 1921);
        assert!(replay
            .contains("101,T=0|0|6096|0|0|0,Name=GENF (attacker),Color=Blue,Type=Air+FixedWing"));
        assert!(replay.contains("Event=Message|101|"), "no envelope event");
    }

    /// One parsed ACMI 2.2 file: global properties (object 0 before the first frame), frames
    /// of `(time, [(id, T components)])`, the events and every object's latest properties.
    /// One object's `T=` in a frame: its id and components (`None` = unchanged).
    type ObjectState = (u64, Vec<Option<f64>>);

    #[derive(Default)]
    struct Acmi {
        globals: std::collections::HashMap<String, String>,
        frames: Vec<(f64, Vec<ObjectState>)>,
        events: Vec<(String, Vec<u64>, String)>,
        objects: std::collections::HashMap<u64, std::collections::HashMap<String, String>>,
    }

    /// A validator written from Tacview's "Technical Reference – ACMI flight recordings 2.2",
    /// independent of the writer: UTF-8 with an optional BOM; the two header lines first; then
    /// lines that are a time frame `#seconds` (never decreasing), an object removal `-id`, a
    /// comment `//…`, or `id,Key=Value,…` with the id in hexadecimal (no prefix, no leading
    /// zeros), commas inside values escaped `\,` and a value continued on the next line by a
    /// trailing backslash; `T=` with 3, 5, 6 or 9 `|`-separated components, each a number or
    /// empty (unchanged), longitude/latitude in degrees relative to ReferenceLongitude/
    /// ReferenceLatitude, altitude in metres; `ReferenceTime` ISO 8601 UTC; events
    /// `0,Event=Type|id|…|text` with a known type.
    fn parse_acmi(text: &str) -> Result<Acmi, String> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.contains('\r') {
            return Err("CR in a file written with LF line endings".into());
        }
        // Logical lines: a trailing (unescaped) backslash continues the value.
        let mut lines: Vec<String> = Vec::new();
        let mut pending = String::new();
        for raw in text.split_terminator('\n') {
            let trailing = raw.len() - raw.trim_end_matches('\\').len();
            if trailing % 2 == 1 {
                pending.push_str(&raw[..raw.len() - 1]);
                pending.push('\n');
            } else {
                pending.push_str(raw);
                lines.push(std::mem::take(&mut pending));
            }
        }
        if !pending.is_empty() {
            return Err("file ends inside a continued line".into());
        }
        if lines.first().map(String::as_str) != Some("FileType=text/acmi/tacview")
            || lines.get(1).map(String::as_str) != Some("FileVersion=2.2")
        {
            return Err(format!("bad header: {:?}", &lines[..lines.len().min(2)]));
        }
        // Split at unescaped commas and unescape `\,` and `\\`.
        let split = |line: &str| -> Vec<String> {
            let mut out = vec![String::new()];
            let mut chars = line.chars();
            while let Some(c) = chars.next() {
                match c {
                    '\\' => match chars.next() {
                        Some(n @ (',' | '\\')) => out.last_mut().unwrap().push(n),
                        Some(n) => {
                            out.last_mut().unwrap().push('\\');
                            out.last_mut().unwrap().push(n);
                        }
                        None => out.last_mut().unwrap().push('\\'),
                    },
                    ',' => out.push(String::new()),
                    c => out.last_mut().unwrap().push(c),
                }
            }
            out
        };
        let hex_id = |s: &str| -> Result<u64, String> {
            let ok = !s.is_empty()
                && s.chars()
                    .all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())
                && (s == "0" || !s.starts_with('0'));
            if !ok {
                return Err(format!("object id '{s}' is not lower-case hexadecimal"));
            }
            u64::from_str_radix(s, 16).map_err(|e| format!("id '{s}': {e}"))
        };
        let mut acmi = Acmi::default();
        for (n, line) in lines.iter().enumerate().skip(2) {
            let at = |m: String| format!("line {}: {m}: {line}", n + 1);
            if line.starts_with("//") {
                continue;
            }
            if let Some(t) = line.strip_prefix('#') {
                let t: f64 = t.parse().map_err(|_| at("bad time frame".into()))?;
                if !t.is_finite() || acmi.frames.last().is_some_and(|f| t < f.0) {
                    return Err(at("time frames must be finite and non-decreasing".into()));
                }
                acmi.frames.push((t, Vec::new()));
                continue;
            }
            if let Some(id) = line.strip_prefix('-') {
                let id = hex_id(id).map_err(at)?;
                acmi.objects
                    .remove(&id)
                    .ok_or_else(|| at("removing an unknown object".into()))?;
                continue;
            }
            let fields = split(line);
            let id = hex_id(&fields[0]).map_err(at)?;
            if fields.len() < 2 {
                return Err(at("an object line needs at least one property".into()));
            }
            for field in &fields[1..] {
                let (key, value) = field
                    .split_once('=')
                    .ok_or_else(|| at(format!("property '{field}' has no '='")))?;
                if !(key.starts_with(|c: char| c.is_ascii_alphabetic())
                    && key.chars().all(|c| c.is_ascii_alphanumeric()))
                {
                    return Err(at(format!("bad property name '{key}'")));
                }
                if id == 0 {
                    if key == "Event" {
                        let parts: Vec<&str> = value.split('|').collect();
                        let kinds = [
                            "Message",
                            "Bookmark",
                            "Debug",
                            "LeftArea",
                            "Destroyed",
                            "TakenOff",
                            "Landed",
                            "Timeout",
                        ];
                        if parts.len() < 2 || !kinds.contains(&parts[0]) {
                            return Err(at(format!("bad event '{value}'")));
                        }
                        let ids = parts[1..parts.len() - 1]
                            .iter()
                            .map(|s| hex_id(s))
                            .collect::<Result<Vec<u64>, String>>()
                            .map_err(at)?;
                        if let Some(u) = ids.iter().find(|i| !acmi.objects.contains_key(i)) {
                            return Err(at(format!("event names unknown object {u:x}")));
                        }
                        acmi.events.push((
                            parts[0].to_string(),
                            ids,
                            parts[parts.len() - 1].to_string(),
                        ));
                    } else if acmi.frames.is_empty() {
                        acmi.globals.insert(key.to_string(), value.to_string());
                    }
                    continue;
                }
                let Some(frame) = acmi.frames.last_mut() else {
                    return Err(at("object state before the first time frame".into()));
                };
                if key == "T" {
                    let t: Vec<Option<f64>> = value
                        .split('|')
                        .map(|c| {
                            if c.is_empty() {
                                Ok(None)
                            } else {
                                c.parse::<f64>()
                                    .ok()
                                    .filter(|v| v.is_finite())
                                    .map(Some)
                                    .ok_or(())
                            }
                        })
                        .collect::<Result<_, ()>>()
                        .map_err(|()| at(format!("T component not a number: {value}")))?;
                    if ![3, 5, 6, 9].contains(&t.len()) {
                        return Err(at(format!("T has {} components", t.len())));
                    }
                    frame.1.push((id, t));
                }
                acmi.objects
                    .entry(id)
                    .or_default()
                    .insert(key.to_string(), value.to_string());
            }
        }
        Ok(acmi)
    }

    #[test]
    fn acmi_replay_passes_an_independent_2_2_validator_and_matches_the_csv() {
        let csv = tmp("validate.csv");
        let acmi = tmp("validate.acmi");
        run(
            &[
                "combat",
                "run",
                &example_path("examples/combat/offensive.toml"),
                "--csv",
                csv.to_str().unwrap(),
                "--acmi",
                acmi.to_str().unwrap(),
            ],
            0,
        );
        let text = std::fs::read_to_string(&acmi).unwrap();
        let a = parse_acmi(&text).unwrap();
        // Global properties: ISO 8601 UTC reference time and a reference point in degrees.
        let time = &a.globals["ReferenceTime"];
        let b = time.as_bytes();
        assert!(
            time.len() == 20
                && b[4] == b'-'
                && b[7] == b'-'
                && b[10] == b'T'
                && b[13] == b':'
                && b[16] == b':'
                && time.ends_with('Z'),
            "{time}"
        );
        let lon0: f64 = a.globals["ReferenceLongitude"].parse().unwrap();
        let lat0: f64 = a.globals["ReferenceLatitude"].parse().unwrap();
        assert!((-180.0..=180.0).contains(&lon0) && (-90.0..=90.0).contains(&lat0));
        assert_eq!(
            a.globals["Title"],
            "generic fighter vs generic fighter, offensive start"
        );
        // Both aircraft, introduced with name, type tags, colour and coalition.
        assert_eq!(a.objects.len(), 2);
        for (id, color, coalition) in [(0x101, "Blue", "Allies"), (0x102, "Red", "Enemies")] {
            let o = &a.objects[&id];
            assert!(o["Name"].starts_with("GENF"), "{o:?}");
            assert_eq!(o["Type"], "Air+FixedWing");
            assert_eq!(o["Color"], color);
            assert_eq!(o["Coalition"], coalition);
        }
        // One frame per CSV row, at the CSV's times, each with both aircraft's full T.
        let rows: Vec<Vec<f64>> = std::fs::read_to_string(&csv)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        assert_eq!(a.frames.len(), rows.len());
        assert_eq!(a.frames.len(), 1921);
        // The tangent-plane placement, independently: Δlat = x/R, Δlon = y/(R cos lat0), with
        // R = 6,371 km; altitude m; roll, pitch, yaw deg. The writer rounds to 1e-7 deg
        // (1.1 cm) and 0.1 m / 0.1 deg.
        let r = 6_371_000.0;
        let ft = 0.3048;
        let mut worst = [0.0f64; 6];
        for (frame, row) in a.frames.iter().zip(&rows) {
            assert!((frame.0 - row[0]).abs() < 1e-4, "{} vs {}", frame.0, row[0]);
            assert_eq!(frame.1.len(), 2);
            for (side, (id, t)) in frame.1.iter().enumerate() {
                assert_eq!(*id, 0x101 + side as u64);
                assert_eq!(t.len(), 6);
                let t: Vec<f64> = t.iter().map(|c| c.unwrap()).collect();
                let c = 3 + 15 * side; // a_x_ft or t_x_ft
                let expect = [
                    (row[c + 1] * ft / (r * lat0.to_radians().cos())).to_degrees(),
                    (row[c] * ft / r).to_degrees(),
                    row[c + 2] * ft,
                    row[c + 8],
                    row[c + 7],
                    row[c + 6],
                ];
                for k in 0..6 {
                    worst[k] = worst[k].max((t[k] - expect[k]).abs());
                }
                assert!((-180.0..=180.0).contains(&(lon0 + t[0])));
                assert!((-90.0..=90.0).contains(&(lat0 + t[1])));
                assert!((-180.0..=180.0).contains(&t[3]) && (-90.0..=90.0).contains(&t[4]));
            }
        }
        assert!(worst[0] <= 5.1e-8 && worst[1] <= 5.1e-8, "{worst:?}");
        assert!(
            worst[2] <= 0.051 && worst[3..].iter().all(|w| *w <= 0.051),
            "{worst:?}"
        );
        // Events: the weapon-envelope and offensive-cone messages name an aircraft.
        assert!(a.events.len() > 2, "{}", a.events.len());
        for (kind, ids, text) in &a.events {
            assert_eq!(kind, "Message");
            assert_eq!(ids.len(), 1);
            assert!(
                text.ends_with(" entered") || text.ends_with(" left"),
                "{text}"
            );
        }
        // The validator itself rejects what the grammar forbids.
        let head = "FileType=text/acmi/tacview\nFileVersion=2.2\n";
        for bad in [
            "FileVersion=2.2\nFileType=text/acmi/tacview\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n101,T=1|2|3\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n#1\n#0.5\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n#0\n0x101,T=1|2|3\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n#0\n101,T=1|2|3|4\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n#0\n101,Name=a,b\n",
            "FileType=text/acmi/tacview\nFileVersion=2.2\n#0\n0,Event=Message|102|x\n",
            "FileType=text/acmi/tacview\r\nFileVersion=2.2\r\n",
        ] {
            assert!(parse_acmi(bad).is_err(), "accepted {bad:?}");
        }
        let ok = parse_acmi(&format!(
            "\u{feff}{head}0,Title=a\\, b\\\ncontinued\n#0\n1a,T=1||3,Name=x\n-1a\n"
        ))
        .unwrap();
        assert_eq!(ok.globals["Title"], "a, b\ncontinued");
        assert!(ok.objects.is_empty());
    }

    #[test]
    fn print_shows_the_three_figures() {
        let (out, _) = run(
            &[
                "combat",
                "run",
                &example_path("examples/combat/offensive.toml"),
                "--print",
            ],
            0,
        );
        assert_eq!(out.matches("AIRCRAFT DATA AT TIME = ").count(), 120);
        assert_eq!(out.matches("TACTICAL SITUATION AT TIME = ").count(), 120);
        assert!(out.contains("TRYNXT RETURNS KROTST, NTRYT, ROTST ="));
        assert!(out.contains("TARGET SELECTS TRIAL MANEUVER NUMBER"));
        assert!(out.contains("15 WILL I HAVE AN ENERGY ADVANTAGE"));
    }

    #[test]
    fn bad_engagement_and_aircraft_files_exit_2_with_file_line_and_field() {
        let text = std::fs::read_to_string(example_path("examples/combat/offensive.toml")).unwrap();
        let bad = tmp("bad.toml");
        std::fs::write(
            &bad,
            text.replace("heading_deg = 30.0", "heading_deg = 30.0\nbank = 1.0"),
        )
        .unwrap();
        let (_, err) = run(&["combat", "run", bad.to_str().unwrap()], 2);
        assert!(
            err.contains("bad.toml:") && err.contains("field 'target.initial.bank'"),
            "{err}"
        );
        std::fs::write(
            &bad,
            text.replacen("\"generic-fighter\"", "\"no-such.toml\"", 1),
        )
        .unwrap();
        let (_, err) = run(&["combat", "run", bad.to_str().unwrap()], 2);
        assert!(err.contains("no-such.toml"), "{err}");
        let ac = tmp("broken-fighter.toml");
        let fighter =
            std::fs::read_to_string(example_path("data/aircraft/generic-fighter.toml")).unwrap();
        std::fs::write(&ac, fighter.replacen("wing_area_ft2", "wing_area", 1)).unwrap();
        std::fs::write(
            &bad,
            text.replacen("\"generic-fighter\"", "\"broken-fighter.toml\"", 1),
        )
        .unwrap();
        let (_, err) = run(&["combat", "run", bad.to_str().unwrap()], 2);
        assert!(
            err.contains("broken-fighter.toml:") && err.contains("wing_area"),
            "{err}"
        );
    }

    #[test]
    fn leaving_the_data_envelope_exits_1_naming_the_table_and_keeps_the_rows() {
        let text = std::fs::read_to_string(example_path("examples/combat/offensive.toml")).unwrap();
        let slow = tmp("slow.toml");
        std::fs::write(
            &slow,
            text.replacen(
                "altitude_ft = 20000.0\nspeed = { mach = 0.9 }\nheading_deg = 0.0",
                "altitude_ft = 45000.0\nspeed = { mach = 0.3 }\nheading_deg = 0.0\npitch_deg = 70.0",
                1,
            ),
        )
        .unwrap();
        let csv = tmp("slow.csv");
        let (_, err) = run(
            &[
                "combat",
                "run",
                slow.to_str().unwrap(),
                "--csv",
                csv.to_str().unwrap(),
            ],
            1,
        );
        assert!(
            err.contains("attacker") && err.contains("outside table"),
            "{err}"
        );
        assert!(err.contains("were kept"), "{err}");
        let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
        assert!(rows > 2, "{rows}");
    }

    #[test]
    fn batch_is_bit_identical_on_one_and_two_threads() {
        let args = [
            "combat",
            "batch",
            &example_path("examples/combat/offensive.toml"),
            "--runs",
            "40",
            "--seed",
            "1",
            "--json",
        ];
        let one = skyward()
            .env("RAYON_NUM_THREADS", "1")
            .args(args)
            .output()
            .unwrap();
        let two = skyward()
            .env("RAYON_NUM_THREADS", "2")
            .args(args)
            .output()
            .unwrap();
        assert_eq!(one.status.code(), Some(0));
        assert_eq!(one.stdout, two.stdout);
        let v: Value = serde_json::from_slice(&one.stdout).unwrap();
        assert_eq!(v["requested_runs"], 40);
        let stats = v["statistics"].as_array().unwrap();
        assert_eq!(stats.len(), 14);
        assert_eq!(stats[0]["field"], "duration_s");
        for s in stats {
            assert!(s["min"].as_f64().unwrap() <= s["mean"].as_f64().unwrap());
            assert!(s["mean"].as_f64().unwrap() <= s["max"].as_f64().unwrap() + 1e-9);
        }
    }
}
