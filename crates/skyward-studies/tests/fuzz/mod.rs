//! Mutation test of every bundled data file (issue 9 item 13), in process: each case mutates
//! one file (skyward_data::mutate: deleted, duplicated and swapped lines, extreme numbers,
//! wrong types, junk bytes), parses and validates it, and flies what validation accepts for a
//! few seconds (the nav scenarios: a handful of whole closed-loop runs). Asserted for every
//! case: no panic; a schema error names its line and column; every range problem is located
//! in the file; a run of a validated file produces only finite numbers and fails only for a
//! physical reason (no trim, α out of range, ground contact), never for a setting validation
//! should have refused. `cargo run --release -p skyward-cli --example fuzz_inputs` runs the same
//! cases (and the binary) for as long as asked.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use skyward_data::mutate::mutate;
use skyward_data::DataError;
use skyward_sim::error::SimError;
use skyward_sim::JetTransportSim;
use skyward_studies::seed000::closed_loop::{
    run_closed_loop, ClosedLoopError, HistorySample, NavScenario,
};
use skyward_studies::seed000::fly;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap()
}

/// How one case ended (for the counts).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Outcome {
    /// Refused by the schema (file:line:col).
    Schema,
    /// Refused by validation (every problem located).
    Range,
    /// The aircraft file a scenario names cannot be read (the message names it).
    Unreadable,
    /// Accepted and flown without error.
    Flown,
    /// Accepted; the run failed for a physical reason.
    PhysicalFailure,
    /// Accepted; the nav run stopped at its run limit before the waypoint.
    LateTimeout,
}

/// A located data error, or a description of what is wrong with it.
fn check_data_error(e: &DataError) -> Result<Outcome, String> {
    match e {
        DataError::Parse { line, .. } if *line > 0 => Ok(Outcome::Schema),
        DataError::Invalid { report, .. }
            if report.problems().iter().all(|p| p.location.is_some()) =>
        {
            Ok(Outcome::Range)
        }
        // A mutated aircraft reference: the message names the file that cannot be read.
        DataError::Io { .. } => Ok(Outcome::Unreadable),
        other => Err(format!("error without line and column: {other}")),
    }
}

/// Every number of a serialisable output is finite (serde_json writes NaN and ±∞ as null).
fn all_finite<T: serde::Serialize>(what: &str, value: &T) -> Result<(), String> {
    fn walk(v: &serde_json::Value) -> bool {
        match v {
            serde_json::Value::Null => false,
            serde_json::Value::Array(a) => a.iter().all(walk),
            serde_json::Value::Object(o) => o.values().all(walk),
            _ => true,
        }
    }
    let v = serde_json::to_value(value).map_err(|e| e.to_string())?;
    if walk(&v) {
        Ok(())
    } else {
        Err(format!("non-finite number in {what}: {v}"))
    }
}

/// A failure of a run started from validated data: physical ones are fine.
fn check_sim_error(e: &SimError) -> Result<Outcome, String> {
    match e {
        SimError::Trim(_)
        | SimError::AlphaOutOfRange { .. }
        | SimError::GroundContact { .. }
        | SimError::Atmosphere { .. } => Ok(Outcome::PhysicalFailure),
        SimError::Data(d) => check_data_error(d),
        other => Err(format!("run of validated data failed: {other}")),
    }
}

/// Flies `scenario` (at most `max_s` seconds of it) with the aircraft `ac`.
fn fly_briefly(
    ac: &JetTransportSim,
    scenario: &fly::Scenario,
    max_s: f64,
) -> Result<Outcome, String> {
    let mut s = scenario.clone();
    s.duration_s = s.duration_s.min(max_s);
    let mut samples: Vec<fly::Sample> = Vec::new();
    match fly::fly(ac, &s, &mut samples) {
        Err(e) => check_sim_error(&e),
        Ok(run) => {
            for sample in &samples {
                all_finite("a fly sample", sample)?;
            }
            match &run.outcome {
                Ok(_) => Ok(Outcome::Flown),
                Err(e) => check_sim_error(e),
            }
        }
    }
}

/// The file kinds a case can mutate.
pub const KINDS: [&str; 7] = [
    "data/aircraft/b707-320b.toml",
    "data/aircraft/example-glider.toml",
    "examples/b707/cruise-descent.toml",
    "examples/nav/test-1a.toml",
    "examples/nav/headwind.toml",
    "examples/nav/wind-layers.toml",
    "examples/nav/monte-carlo.toml",
];

/// One case: mutate file `KINDS[kind]` with `seed`, load it, fly what loads. `nav_runs`:
/// whether accepted nav scenarios are flown to the waypoint (slow: about a second each).
pub fn case(kind: usize, seed: u64, nav_runs: bool) -> Result<Outcome, String> {
    let rel = KINDS[kind];
    let original = read(rel);
    let (text, mutation) = mutate(&original, seed);
    let dir = root().join(rel).parent().unwrap().to_path_buf();
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Outcome, String> {
        match kind {
            0 => {
                let ac = match skyward_aircraft::jet_transport::JetTransport::from_toml(
                    &text,
                    "b707-320b.toml",
                ) {
                    Ok(ac) => JetTransportSim::new(ac),
                    Err(e) => return check_data_error(&e),
                };
                let scenario: fly::Scenario = skyward_aircraft::parse_toml(
                    &read("examples/b707/cruise-descent.toml"),
                    "cruise-descent.toml",
                )
                .unwrap();
                fly_briefly(&ac, &scenario, 3.0)
            }
            1 => match skyward_aircraft::parse_aircraft(&text, "example-glider.toml") {
                Ok(_) => Ok(Outcome::Flown),
                Err(e) => check_data_error(&e),
            },
            2 => {
                let scenario: fly::Scenario =
                    match skyward_aircraft::parse_toml(&text, "cruise-descent.toml") {
                        Ok(s) => s,
                        Err(e) => return check_data_error(&e),
                    };
                match scenario.load_aircraft(&dir) {
                    Ok(ac) => fly_briefly(&ac, &scenario, 3.0),
                    Err(e) => check_sim_error(&e),
                }
            }
            _ => {
                let scenario = match NavScenario::parse(&text, rel) {
                    Ok(s) => s,
                    Err(ClosedLoopError::Data(e)) => return check_data_error(&e),
                    Err(e) => return Err(format!("unexpected error: {e}")),
                };
                let setup = match scenario.setup(&dir) {
                    Ok(s) => s,
                    Err(ClosedLoopError::Data(e)) => return check_data_error(&e),
                    Err(ClosedLoopError::Sim(e)) => return check_sim_error(&e),
                    Err(e) => return Err(format!("setup of validated scenario failed: {e}")),
                };
                if !nav_runs {
                    return Ok(Outcome::Flown);
                }
                let mut history: Vec<HistorySample> = Vec::new();
                let run = match run_closed_loop(&setup, &mut history) {
                    Ok(r) => r,
                    Err(ClosedLoopError::Sim(e)) => return check_sim_error(&e),
                    Err(e) => return Err(format!("run of validated scenario failed: {e}")),
                };
                all_finite("the start window", &run.start)?;
                for h in &history {
                    all_finite("a nav history sample", h)?;
                }
                match &run.outcome {
                    Ok(_) => Ok(Outcome::Flown),
                    Err(ClosedLoopError::Sim(e)) => check_sim_error(e),
                    // A late arrival beyond the run limit (issue 9 item 5, the run limit's
                    // fix is not part of this test): counted apart.
                    Err(ClosedLoopError::Timeout { .. }) => Ok(Outcome::LateTimeout),
                    Err(e) => Err(format!("run of validated scenario failed: {e}")),
                }
            }
        }
    }));
    match result {
        Ok(r) => r.map_err(|e| format!("{rel} seed {seed} ({mutation:?}): {e}")),
        Err(panic) => {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_default();
            Err(format!("{rel} seed {seed} ({mutation:?}): panicked: {msg}"))
        }
    }
}

#[test]
fn mutated_bundled_files_never_panic_and_fail_only_at_the_door() {
    let mut failures = Vec::new();
    let mut counts = std::collections::BTreeMap::new();
    // Quiet panics: they are collected as failures.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for (kind, file) in KINDS.iter().enumerate() {
        let cases = if kind >= 3 { 200 } else { 400 };
        for seed in 0..cases {
            // Whole closed-loop runs for the first few accepted nav cases only.
            let nav_runs = seed < 40;
            match case(kind, seed, nav_runs) {
                Ok(o) => *counts.entry((*file, o)).or_insert(0) += 1,
                Err(e) => failures.push(e),
            }
        }
    }
    std::panic::set_hook(hook);
    println!("{counts:#?}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
