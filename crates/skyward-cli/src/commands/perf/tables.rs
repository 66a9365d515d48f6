//! `skyward perf tables [--aircraft A] [--method brent|seed] [--json]`: the seed's Tables I–IX, every row, every
//! Case, both power settings, the seed's value, ours and the difference side by side, then
//! the acceptance checks of issue 10 item 6 with every entry that misses and why.
//!
//! JSON (the contract): an array of rows `{table, mach, altitude_ft, power, quantity, case,
//! seed_value, value, seed_nozzle_deg, nozzle_deg}` (`null` for "—"), plus `difference` and
//! `misses` (the reasons this row fails a check, empty when none).

use clap::Args;
use serde::Serialize;
use skyward_studies::seed001::acceptance::{all_checks, Check};
use skyward_studies::seed001::tables::{compare, ComparisonRow};

use super::aircraft::resolve_aircraft;
use super::{optimiser_settings, MethodArg, NozzleArg};
use crate::error::{CliError, RunError};
use crate::output::{print_json, Stdout};

/// `skyward perf tables`.
#[derive(Debug, Args)]
pub struct TablesArgs {
    /// Aircraft: a bundled point-performance aircraft or a fighter TOML file.
    #[arg(long, default_value = "f15-stol")]
    pub aircraft: String,
    /// Case-3 optimiser of the nozzle angle (over the seed's unconstrained ±60°): Brent, or
    /// the seed's equal-interval search with its quadratic step, to compare the two.
    #[arg(long, value_enum, default_value_t = MethodArg::Brent)]
    pub method: MethodArg,
    /// Print the rows as a JSON array.
    #[arg(long)]
    pub json: bool,
}

/// One JSON row.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct TableRow {
    table: String,
    mach: f64,
    altitude_ft: f64,
    power: &'static str,
    quantity: &'static str,
    case: u8,
    seed_value: Option<f64>,
    value: Option<f64>,
    seed_nozzle_deg: Option<f64>,
    nozzle_deg: f64,
    difference: Option<f64>,
    misses: Vec<String>,
}

fn row_label(r: &ComparisonRow) -> String {
    format!("{} {} {}", r.table, r.power.as_str(), r.quantity.key())
}

/// The reasons row `r` misses a check (Case-1 fit on Case-1 rows, gains on Case-3 rows).
fn misses_of(r: &ComparisonRow, checks: &[Check]) -> Vec<String> {
    let label = row_label(r);
    checks
        .iter()
        .filter(|c| {
            let case1 = c.name.starts_with("Case 1 within");
            (case1 && r.case == 1) || (!case1 && r.case == 3)
        })
        .flat_map(|c| c.misses.iter().filter(|m| m.entry == label))
        .map(|m| m.reason.clone())
        .collect()
}

/// Run `skyward perf tables`.
pub fn run(args: &TablesArgs) -> Result<(), CliError> {
    let aircraft = resolve_aircraft(&args.aircraft)?;
    let optimiser = optimiser_settings(args.method, NozzleArg::Unconstrained);
    let rows = compare(aircraft.as_ref(), optimiser)
        .map_err(|e| CliError::from(RunError::Seed001(Box::new(e))))?;
    let checks = all_checks(&rows);
    if args.json {
        let out: Vec<TableRow> = rows
            .iter()
            .map(|r| TableRow {
                table: r.table.clone(),
                mach: r.mach,
                altitude_ft: r.altitude_ft,
                power: r.power.as_str(),
                quantity: r.quantity.key(),
                case: r.case,
                seed_value: r.seed_value,
                value: r.value,
                seed_nozzle_deg: r.seed_nozzle_deg,
                nozzle_deg: r.nozzle_deg,
                difference: r.difference(),
                misses: misses_of(r, &checks),
            })
            .collect();
        return print_json(&out);
    }
    print_text(aircraft.name(), &rows, &checks)
}

fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".to_string(), |v| format!("{v:.digits$}"))
}

fn print_text(name: &str, rows: &[ComparisonRow], checks: &[Check]) -> Result<(), CliError> {
    let mut out = Stdout::new();
    out.line(&format!(
        "Seed 001 Tables I–IX against {name} (seed | ours | ours − seed; δN seed | ours, deg)"
    ))?;
    let mut last = String::new();
    for r in rows {
        if r.table != last {
            last = r.table.clone();
            out.line("")?;
            out.line(&format!(
                "Table {} — M {:.2}, {:.0} ft",
                r.table, r.mach, r.altitude_ft
            ))?;
            out.line(&format!(
                "  {:<7} {:<24} {:>4} {:>9} {:>9} {:>8} {:>6} {:>6}",
                "power", "quantity", "case", "seed", "ours", "diff", "δN", "δN"
            ))?;
        }
        let digits = match r.quantity.key() {
            "sustained_load_factor" => 2,
            k if k.starts_with("ps_") => 0,
            _ => 1,
        };
        let nozzle = if r.case == 3 {
            (cell(r.seed_nozzle_deg, 0), format!("{:.1}", r.nozzle_deg))
        } else {
            (String::new(), String::new())
        };
        out.line(&format!(
            "  {:<7} {:<24} {:>4} {:>9} {:>9} {:>8} {:>6} {:>6}",
            r.power.as_str(),
            r.quantity.key(),
            r.case,
            cell(r.seed_value, digits),
            cell(r.value, digits),
            cell(r.difference(), digits),
            nozzle.0,
            nozzle.1
        ))?;
    }
    out.line("")?;
    out.line("Acceptance (issue 10 item 6):")?;
    for c in checks {
        out.line(&format!(
            "  [{}] {}: {}/{} (worst: {})",
            if c.ok() { "pass" } else { "MISS" },
            c.name,
            c.passed,
            c.total,
            c.worst
        ))?;
        for m in &c.misses {
            out.line(&format!("      miss {}: {}", m.entry, m.reason))?;
        }
    }
    out.finish()
}
