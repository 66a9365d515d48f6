//! `skyward nav …`: the time-controlled 4-D navigation controller of seed 000 flying the 707
//! 6-DOF model — one scenario, the thesis' Table 5-3, and Monte Carlo batches.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde::Serialize;
use skyward_batch::Summary;
use skyward_core::units::m_to_nmi;
use skyward_studies::seed000::closed_loop::{
    run_monte_carlo, table_5_3_closed_loop, NavScenario, Table53ClosedLoopRow, Table53Options,
};

use crate::commands::common::nav_run::{
    first_infeasible, fly_scenario, open_history, write_plots, NavRunReport,
};
use crate::commands::common::paths::prepare_output_dir;
use crate::error::CliError;
use crate::output::{print_json, Stdout};
use crate::ranges::NAV_RUNS;
use crate::writers::Progress;

/// `skyward nav …` subcommands.
#[derive(Debug, Subcommand)]
pub enum NavCommand {
    /// Fly one scenario: trimmed start, the 4-D controller's speed and descent bugs flown by
    /// the autopilot, until the waypoint is passed; EPTA/LPTA, arrival time and speed errors.
    Run(RunArgs),
    /// The 15 tests of the thesis' Table 5-3 in closed loop, ours beside the thesis.
    #[command(name = "table-5-3")]
    Table53(Table53Args),
    /// Monte Carlo over the scenario's `[random]` inputs, on all cores, with a progress bar.
    Batch(BatchArgs),
}

/// `skyward nav run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario TOML file (see examples/nav/).
    scenario: PathBuf,
    /// JSON summary on stdout.
    #[arg(long)]
    json: bool,
    /// Write the time history (CSV, one row per output interval); created before the run
    /// (exit 2 when it cannot be).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write SVG plots into this directory (window, vertical profile, speed); created and
    /// checked before the run (exit 2 when it cannot be written).
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
}

/// `skyward nav table-5-3`.
#[derive(Debug, Args)]
pub struct Table53Args {
    /// JSON array on stdout.
    #[arg(long)]
    json: bool,
}

/// `skyward nav batch`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// Scenario TOML file with a `[random]` table.
    scenario: PathBuf,
    /// Number of runs, 1…1,000,000 (default: the scenario's `[random] runs`, else 100).
    #[arg(long)]
    runs: Option<usize>,
    /// Batch seed (default: the scenario's `[random] seed`, else 0). Same seed ⇒ same result
    /// bit for bit on any number of threads.
    #[arg(long)]
    seed: Option<u64>,
    /// JSON summary on stdout.
    #[arg(long)]
    json: bool,
    /// No progress bar (it is also hidden when stderr is not a terminal).
    #[arg(long)]
    quiet: bool,
}

/// Run `skyward nav …`.
pub fn run(cmd: &NavCommand) -> Result<(), CliError> {
    match cmd {
        NavCommand::Run(a) => run_cmd(a),
        NavCommand::Table53(a) => table_cmd(a),
        NavCommand::Batch(a) => batch_cmd(a),
    }
}

/// Crossing the fix further than this from the waypoint altitude gets a warning, ft.
const ALTITUDE_MISS_WARN_FT: f64 = 300.0;

fn print_run_summary(out: &mut Stdout, v: &NavRunReport) -> Result<(), CliError> {
    let mmss = |t: f64| {
        let s = t.round();
        format!("{}+{:02}", (s / 60.0).floor(), s.rem_euclid(60.0) as u32)
    };
    let nan = f64::NAN;
    out.line(&format!(
        "window at the start: EPTA {} ({:.1} s), LPTA {} ({:.1} s); ATA {} ({:.0} s) — {}",
        mmss(v.epta_s),
        v.epta_s,
        mmss(v.lpta_s),
        v.lpta_s,
        mmss(v.ata_s),
        v.ata_s,
        if v.feasible {
            "feasible".to_string()
        } else {
            format!(
                "NOT achievable: predicted miss {:+.1} s (+ late)",
                v.predicted_miss_s
            )
        }
    ))?;
    match v.arrival_time_s {
        None => out.line("did not reach the waypoint")?,
        Some(arrival_time_s) => out.line(&format!(
            "arrival {:.2} s, error {:+.3} s; {:.1} KCAS (error {:+.2} kt), altitude {:.0} ft, cross-track {:.0} ft",
            arrival_time_s,
            v.arrival_error_s.unwrap_or(nan),
            v.arrival_cas_kt.unwrap_or(nan),
            v.airspeed_error_kt.unwrap_or(nan),
            v.arrival_altitude_ft.unwrap_or(nan),
            v.cross_track_ft.unwrap_or(nan),
        ))?,
    }
    Ok(())
}

fn run_cmd(a: &RunArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario)?;
    // Every output path is checked before the run (exit 2, naming the flag).
    let csv = match &a.csv {
        Some(p) => Some(open_history(p).map_err(|e| CliError::bad_argument("--csv", e))?),
        None => None,
    };
    if let Some(dir) = &a.svg {
        prepare_output_dir("--svg", dir)?;
    }
    let ata_s = scenario.waypoint.assigned_time_s;
    let run = fly_scenario(&scenario, a.scenario.parent().unwrap_or(Path::new(".")))?;
    if let Some(w) = csv {
        w.write_all_and_finish(&run.history)?;
    }
    if let Some(dir) = &a.svg {
        write_plots(dir, &run, ata_s)?;
    }
    let report = NavRunReport::new(&run, ata_s);
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!("{}", a.scenario.display()))?;
        print_run_summary(&mut out, &report)?;
        if let Some(h_ft) = report.arrival_altitude_ft {
            let miss_ft = h_ft - scenario.waypoint.altitude_ft;
            if miss_ft.abs() > ALTITUDE_MISS_WARN_FT {
                out.line(&format!(
                    "warning: the waypoint altitude was not reached: crossed the fix {miss_ft:+.0} ft from {:.0} ft (too little distance for the descent profile?)",
                    scenario.waypoint.altitude_ft
                ))?;
            }
        }
        if let Some(h) = first_infeasible(&run.history) {
            out.line(&format!(
                "the ATA became NOT achievable at t = {:.0} s ({:.1} nmi to go): predicted miss {:+.1} s then, {:+.1} s at the last recorded cycle (+ late)",
                h.t_s,
                m_to_nmi(h.distance_to_go_m),
                h.predicted_miss_s,
                report.last_predicted_miss_s.unwrap_or(f64::NAN)
            ))?;
        }
        if let Some(p) = &a.csv {
            out.line(&format!("time history: {}", p.display()))?;
        }
        if let Some(d) = &a.svg {
            out.line(&format!(
                "plots: {} (window.svg, vertical.svg, speed.svg)",
                d.display()
            ))?;
        }
        out.finish()?;
    }
    match run.outcome {
        Ok(()) => Ok(()),
        Err(e) => Err(CliError::run_failed_keeping(
            e,
            run.history.len(),
            "history rows",
        )),
    }
}

/// One row of `nav table-5-3 --json`: ours beside the thesis. Times s, speeds kt.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct Table53Report {
    test: String,
    distance_nmi: f64,
    epta_s: f64,
    lpta_s: f64,
    thesis_epta_s: f64,
    thesis_lpta_s: f64,
    ata_s: f64,
    arrival_error_s: f64,
    thesis_arrival_error_s: f64,
    airspeed_error_kt: f64,
    thesis_airspeed_error_kt: f64,
    /// The thesis marks some tests invalid (its pilots flew them wrongly).
    valid_in_thesis: bool,
    initial_altitude_ft: f64,
}

impl From<&Table53ClosedLoopRow> for Table53Report {
    fn from(r: &Table53ClosedLoopRow) -> Self {
        Table53Report {
            test: r.test.clone(),
            distance_nmi: r.distance_nmi,
            epta_s: r.epta_s,
            lpta_s: r.lpta_s,
            thesis_epta_s: r.thesis_epta_s,
            thesis_lpta_s: r.thesis_lpta_s,
            ata_s: r.ata_s,
            arrival_error_s: r.arrival_error_s,
            thesis_arrival_error_s: r.thesis_arrival_error_s,
            airspeed_error_kt: r.airspeed_error_kt,
            thesis_airspeed_error_kt: r.thesis_airspeed_error_kt,
            valid_in_thesis: r.valid,
            initial_altitude_ft: r.initial_altitude_ft,
        }
    }
}

fn table_cmd(a: &Table53Args) -> Result<(), CliError> {
    let rows: Vec<Table53Report> = table_5_3_closed_loop(&Table53Options::default())?
        .iter()
        .map(Table53Report::from)
        .collect();
    if a.json {
        return print_json(&rows);
    }
    let mut out = Stdout::new();
    out.line(
        "Thesis Table 5-3 in closed loop: 707-320B 6-DOF + bug-following autopilot, zero wind",
    )?;
    out.line("(35,000-ft tests use the table-calibrated profile, 25,000-ft tests the listing profile; spec nav4d-707 §11 item 1)")?;
    out.line("test  h0_ft   D_nmi |  EPTA ours/thesis |  LPTA ours/thesis |   ATA | arrival err ours/thesis s | IAS err ours/thesis kt")?;
    for r in &rows {
        out.line(&format!(
            "{:<4} {:>6.0} {:>7.1} | {:>7.1} / {:>6.0} | {:>7.1} / {:>6.0} | {:>5.0} | {:>+12.3} / {:>+5.0}{} | {:>+7.2} / {:>+4.0}",
            r.test,
            r.initial_altitude_ft,
            r.distance_nmi,
            r.epta_s,
            r.thesis_epta_s,
            r.lpta_s,
            r.thesis_lpta_s,
            r.ata_s,
            r.arrival_error_s,
            r.thesis_arrival_error_s,
            if r.valid_in_thesis { "" } else { " (invalid)" },
            r.airspeed_error_kt,
            r.thesis_airspeed_error_kt,
        ))?;
    }
    let valid: Vec<&Table53Report> = rows.iter().filter(|r| r.valid_in_thesis).collect();
    let ours: Vec<f64> = valid.iter().map(|r| r.arrival_error_s).collect();
    let thesis: Vec<f64> = valid.iter().map(|r| r.thesis_arrival_error_s).collect();
    match (Summary::from_values(&ours), Summary::from_values(&thesis)) {
        (Ok(o), Ok(t)) => out.line(&format!(
            "{} valid tests: arrival error ours {:+.3} s ± {:.3} s; thesis pilots {:+.1} s ± {:.1} s",
            valid.len(),
            o.mean,
            o.sd,
            t.mean,
            t.sd
        ))?,
        _ => out.line(&format!(
            "{} valid tests: no finite arrival errors to summarise",
            valid.len()
        ))?,
    }
    out.finish()
}

/// `nav batch --json`: the Monte Carlo summary. Errors s.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct BatchReport {
    /// Runs that reached the waypoint (summarised).
    runs: usize,
    /// Runs that failed (not summarised).
    failed_runs: usize,
    /// The batch seed.
    seed: u64,
    mean_error_s: f64,
    sd_error_s: f64,
    worst_error_s: f64,
    within_10s_fraction: f64,
}

fn batch_cmd(a: &BatchArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario)?;
    if scenario.random.is_empty() {
        return Err(CliError::BadArgument {
            argument: a.scenario.display().to_string(),
            reason: "the scenario has no [random] inputs (wind_error_kt, airspeed_noise_kt, position_noise_ft, pilot_delay_s, weight_lb)".into(),
        });
    }
    let runs = a.runs.or(scenario.random.runs).unwrap_or(100);
    NAV_RUNS.check(runs as f64)?;
    let seed = a.seed.or(scenario.random.seed).unwrap_or(0);
    let setup = scenario.setup(a.scenario.parent().unwrap_or(Path::new(".")))?;
    let progress = Progress::new(runs as u64, a.quiet || a.json);
    let callback = progress.callback();
    let s = run_monte_carlo(&setup, &scenario.random, runs, seed, Some(&callback))?;
    progress.finish();
    let report = BatchReport {
        runs: s.runs,
        failed_runs: s.failed_runs,
        seed,
        mean_error_s: s.mean_error_s,
        sd_error_s: s.sd_error_s,
        worst_error_s: s.worst_error_s,
        within_10s_fraction: s.within_10s_fraction,
    };
    if a.json {
        return print_json(&report);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "{}: {} runs (seed {seed}), {} failed",
        a.scenario.display(),
        report.runs + report.failed_runs,
        report.failed_runs
    ))?;
    out.line(&format!(
        "arrival error: mean {:+.2} s, sd {:.2} s, worst {:.2} s; within ±10 s: {:.1} %",
        report.mean_error_s,
        report.sd_error_s,
        report.worst_error_s,
        100.0 * report.within_10s_fraction
    ))?;
    out.finish()
}
