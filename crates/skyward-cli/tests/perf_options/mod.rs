//! `perf` options of issue 10's remainder: `--method` on `perf tables` (the seed's search
//! against Brent on a Table entry), the default `--load-factors` of `perf envelope` from the
//! aircraft's structural limit, and the part-power SFC of `f15-stol` in the cruise specific
//! range (against a value computed here from the file's tables).

use super::*;

/// The Case-3 row of `rows` for `table`, `power`, `quantity`.
fn case3<'a>(rows: &'a [Value], table: &str, power: &str, quantity: &str) -> &'a Value {
    rows.iter()
        .find(|r| {
            r["table"] == table
                && r["power"] == power
                && r["quantity"] == quantity
                && r["case"] == 3
        })
        .unwrap_or_else(|| panic!("no Case-3 row {table} {power} {quantity}"))
}

#[test]
fn tables_seed_search_never_beats_brent_and_cases_1_2_are_identical() {
    let brent = json(&["perf", "tables", "--json"]);
    let seed = json(&["perf", "tables", "--method", "seed", "--json"]);
    let (brent, seed) = (brent.as_array().unwrap(), seed.as_array().unwrap());
    assert_eq!(brent.len(), seed.len());
    // Table II (Mach 0.8, 10,000 ft), max A/B, Case 3 sustained load factor: the seed's
    // 2° equal-interval search with its quadratic step lands within one step of Brent's
    // optimum, and at the optimum the quantity is flat: the values agree to 0.1 %.
    for quantity in ["sustained_load_factor", "sustained_turn_rate_dps"] {
        let (b, s) = (
            case3(brent, "II", "max-ab", quantity),
            case3(seed, "II", "max-ab", quantity),
        );
        let (vb, vs) = (b["value"].as_f64().unwrap(), s["value"].as_f64().unwrap());
        let (nb, ns) = (
            b["nozzle_deg"].as_f64().unwrap(),
            s["nozzle_deg"].as_f64().unwrap(),
        );
        println!("{quantity}: Brent {vb} at {nb}°, seed {vs} at {ns}°");
        assert!(nb > 5.0, "{b}");
        // Found here: on this entry the seed's search from −60° stops at δN = 0 (7.77 g
        // against Brent's 8.31 g at 21.6°), so the two do NOT agree to the seed's 2° step;
        // what holds is that Brent is never worse (both keep δN = 0 as a candidate).
        assert!(
            vb >= vs - 1e-9,
            "{quantity}: Brent {vb} below the seed's {vs}"
        );
    }
    // Case 1 and 2 rows do not optimise: identical.
    for (b, s) in brent.iter().zip(seed) {
        if b["case"] != 3 {
            assert_eq!(b["value"], s["value"], "{b} vs {s}");
        }
    }
}

#[test]
fn tables_method_flag_rejects_an_unknown_optimiser() {
    let (_, stderr) = run(&["perf", "tables", "--method", "golden"], 2);
    assert!(stderr.contains("--method"), "{stderr}");
}

/// The `load factors [...]` of the envelope summary.
fn summary_load_factors(stdout: &str) -> Vec<f64> {
    let line = stdout.lines().next().unwrap();
    let list = line.split("load factors [").nth(1).unwrap();
    list.trim_end_matches(']')
        .split(", ")
        .map(|v| v.parse().unwrap())
        .collect()
}

#[test]
fn envelope_without_load_factors_takes_1_3_5_and_the_aircrafts_n_max() {
    let small = [
        "--mach-steps",
        "6",
        "--alt-steps",
        "4",
        "--doghouse-steps",
        "4",
        "--quiet",
    ];
    // The F-4E (n_max 7.33) ran only with --load-factors before.
    let f4e = skyward_aircraft::catalog::load_point_performance("f4e").unwrap();
    let n_max = f4e.limits().load_factor_max;
    assert!((n_max - 7.33).abs() < 1e-9, "{n_max}");
    for (aircraft, expected) in [
        ("f4e", vec![1.0, 3.0, 5.0, n_max]),
        ("generic-fighter", {
            let n = skyward_aircraft::catalog::load_point_performance("generic-fighter")
                .unwrap()
                .limits()
                .load_factor_max;
            let mut v: Vec<f64> = [1.0, 3.0, 5.0].into_iter().filter(|&m| m < n).collect();
            v.push(n);
            v
        }),
        // The F-15's 9 g keeps the former default 1,3,5,9.
        ("f15-stol-simple", vec![1.0, 3.0, 5.0, 9.0]),
    ] {
        let mut args = vec![
            "perf",
            "envelope",
            "--aircraft",
            aircraft,
            "--power",
            "max-ab",
        ];
        args.extend(small);
        let (stdout, _) = run(&args, 0);
        assert_eq!(
            summary_load_factors(&stdout),
            expected,
            "{aircraft}: {stdout}"
        );
    }
}

/// Linear interpolation of `ys` on `xs` at `x` (inside).
fn lerp_on(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.windows(2).position(|w| w[0] <= x && x <= w[1]).unwrap();
    ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i])
}

#[test]
fn cruise_specific_range_uses_the_part_power_sfc_of_the_file() {
    // Mach 0.8 at 20,000 ft, a node of the military table: only the power axis interpolates.
    let j = json(&[
        "perf",
        "point",
        "--aircraft",
        "f15-stol",
        "--mach",
        "0.8",
        "--alt-ft",
        "20000",
        "--power",
        "mil",
        "--case",
        "1",
        "--json",
    ]);
    let throttle_pct = j["cruise_throttle_pct"].as_f64().unwrap();
    assert!(throttle_pct > 20.0 && throttle_pct < 95.0, "{throttle_pct}");
    let file: skyward_aircraft::fighter_tvc::FighterTvcFile = skyward_data::load::parse_toml(
        skyward_aircraft::fighter_tvc::F15_STOL_TOML,
        "f15-stol.toml",
    )
    .unwrap();
    let mil = &file.engine.military;
    let (i, k) = (
        mil.mach.iter().position(|&m| m == 0.8).unwrap(),
        mil.altitude_ft.iter().position(|&h| h == 20_000.0).unwrap(),
    );
    let part = mil.part_power_sfc.as_ref().expect("f15-stol loads T02");
    let column: Vec<f64> = part.values.iter().map(|t| t[i][k]).collect();
    let sfc = lerp_on(&part.power_pct, &column, throttle_pct);
    let sfc_full = mil.sfc_lbm_lbf_hr.values[i][k];
    // The part-power SFC differs from the 100 % one at this throttle (else nothing is tested).
    assert!((sfc - sfc_full).abs() > 0.01, "{sfc} vs {sfc_full}");
    // Fuel flow = π·F_N·SFC (both engines), lb/hr; V from the standard atmosphere at
    // 20,000 ft: T = 288.15 − 0.0065·6096 K, a = √(1.4·287.053·T).
    let net_lbf = f64::from(file.reference.engines) * mil.net_thrust_lbf.values[i][k];
    let fuel_lb_hr = throttle_pct / 100.0 * net_lbf * sfc;
    let t_k: f64 = 288.15 - 0.0065 * 6096.0;
    let tas_kt = 0.8 * (1.4 * 287.053 * t_k).sqrt() / (1852.0 / 3600.0);
    let expected = tas_kt / fuel_lb_hr;
    let sr = j["specific_range_nmi_per_lb"].as_f64().unwrap();
    println!("throttle {throttle_pct} %, SFC {sfc} (100 %: {sfc_full}), SR {sr} vs {expected}");
    assert!(rel(sr, expected) < 1e-4, "{sr} vs {expected}");
}
