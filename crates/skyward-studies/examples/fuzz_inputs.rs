//! The long mutation run of the bundled data files, for use before a release (issue 9 item 13):
//! the same cases as the `fuzz` test of `cargo test` (tests/fuzz/mod.rs), drawn from a seed for
//! as long as asked, with every accepted nav scenario flown to its waypoint.
//!
//! ```text
//! cargo run --release -p skyward-studies --example fuzz_inputs -- --seed 1 --seconds 300
//! ```
//!
//! Prints the counts per file and outcome and every failure with the case's seed (replay one
//! with `--replay KIND:SEED`); exits 1 if any case failed.

#[path = "../tests/fuzz/mod.rs"]
#[allow(dead_code)]
mod fuzz;

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

fn arg(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seed: u64 = arg(&args, "--seed").map_or(0, |s| s.parse().expect("--seed N"));
    let seconds: u64 = arg(&args, "--seconds").map_or(60, |s| s.parse().expect("--seconds N"));
    std::panic::set_hook(Box::new(|_| {}));
    if let Some(r) = arg(&args, "--replay") {
        let (k, s) = r.split_once(':').expect("--replay KIND:SEED");
        let out = fuzz::case(k.parse().unwrap(), s.parse().unwrap(), true);
        println!("{out:?}");
        return;
    }
    let deadline = Instant::now() + Duration::from_secs(seconds);
    let mut counts: BTreeMap<(&str, String), u64> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut n = 0u64;
    while Instant::now() < deadline {
        // Case seeds follow from the run seed: case i of run S is (kind i mod 7, seed S·2³² + i).
        let kind = (n % fuzz::KINDS.len() as u64) as usize;
        let case_seed = (seed << 32) + n;
        match fuzz::case(kind, case_seed, true) {
            Ok(o) => {
                *counts
                    .entry((fuzz::KINDS[kind], format!("{o:?}")))
                    .or_default() += 1
            }
            Err(e) => {
                println!("FAIL (replay --replay {kind}:{case_seed}): {e}");
                failures.push(e);
            }
        }
        n += 1;
    }
    println!(
        "{n} cases in {seconds} s (seed {seed}), {} failures",
        failures.len()
    );
    for ((file, outcome), c) in &counts {
        println!("{file:40} {outcome:16} {c}");
    }
    if !failures.is_empty() {
        std::process::exit(1);
    }
}
