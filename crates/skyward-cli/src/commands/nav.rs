//! `skyward nav …`: the time-controlled 4-D navigation controller of seed 000 flying the 707
//! 6-DOF model — one scenario, the thesis' Table 5-3, and Monte Carlo batches.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde::Serialize;
use skyward_batch::{BatchError, FailureGroup, Summary};
use skyward_core::units::{m_s_to_kt, m_to_nmi};
use skyward_studies::seed000::closed_loop::feasibility::is_lost;
use skyward_studies::seed000::closed_loop::{
    replay_run, run_monte_carlo, table_5_3_closed_loop, BatchHooks, ClosedLoopError,
    ClosedLoopSetup, DrawnInputs, NavScenario, Table53ClosedLoopRow, Table53Options,
};
use skyward_studies::sink::RunEnd;

use crate::commands::common::batch_text::{counts_line, failure_lines, outcome, BatchCounts};
use crate::commands::common::nav_run::{fly_scenario, history_stream, write_plots, NavRunReport};
use crate::commands::common::paths::prepare_output_dir;
use crate::error::{CliError, RunError};
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::ranges::NAV_RUNS;
use crate::writers::Progress;
use skyward_data::format::{fixed, signed};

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
    /// Fly only run INDEX of the batch (same seed ⇒ the same draws), printing the inputs it
    /// drew: to look into one failure of the batch summary.
    #[arg(long, value_name = "INDEX")]
    replay: Option<usize>,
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
            "arrival {} s, error {} s; {} KCAS (error {} kt), altitude {} ft, cross-track {} ft",
            fixed(arrival_time_s, 2),
            signed(v.arrival_error_s.unwrap_or(nan), 3),
            fixed(v.arrival_cas_kt.unwrap_or(nan), 1),
            signed(v.airspeed_error_kt.unwrap_or(nan), 2),
            fixed(v.arrival_altitude_ft.unwrap_or(nan), 0),
            fixed(v.cross_track_ft.unwrap_or(nan), 0),
        ))?,
    }
    if let (Some(t_s), Some(d_nmi)) = (
        v.max_command_step_time_s,
        v.max_command_step_distance_to_go_nmi,
    ) {
        out.line(&format!(
            "speed bug: largest change between navigation cycles {} kt CAS at t = {} s, {} nmi to go{}; {} kt outside the decision points",
            fixed(v.max_command_step_kt, 1),
            fixed(t_s, 1),
            fixed(d_nmi, 2),
            v.max_command_step_decision
                .map_or(String::new(), |d| format!(" (decision point: {d})")),
            fixed(v.max_command_step_outside_decisions_kt, 1),
        ))?;
    }
    Ok(())
}

/// The late or early arrival of a run whose ATA was not achievable at the start (issue 9
/// item 5: the run completes saturated on the fastest or slowest schedule and says so).
fn saturated_arrival_line(v: &NavRunReport) -> Option<String> {
    let error_s = v.arrival_error_s?;
    if v.feasible || !is_lost(error_s) {
        return None;
    }
    let (side, bound, schedule) = if error_s > 0.0 {
        ("late", format!("EPTA {:.0} s > ATA", v.epta_s), "fastest")
    } else {
        ("early", format!("LPTA {:.0} s < ATA", v.lpta_s), "slowest")
    };
    Some(format!(
        "arrived {:.1} s {side}: the ATA was not achievable at the start ({bound} {:.0} s), so the {schedule} schedule was flown",
        error_s.abs(),
        v.ata_s
    ))
}

fn run_cmd(a: &RunArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario)?;
    // Every output path is checked before the run (exit 2, naming the flag); the rows then
    // stream to the file as they are computed.
    let mut stream = history_stream(a.csv.as_deref(), Interrupt::install()?)?;
    if let Some(dir) = &a.svg {
        prepare_output_dir("--svg", dir)?;
        stream = stream.keep_samples();
    }
    let ata_s = scenario.waypoint.assigned_time_s;
    let run = fly_scenario(
        &scenario,
        a.scenario.parent().unwrap_or(Path::new(".")),
        &mut stream,
    )?;
    let interrupted = stream.interrupted();
    let (rows, history) = stream.finish()?;
    if let Some(dir) = &a.svg {
        write_plots(dir, &history, &run, ata_s)?;
    }
    let report = NavRunReport::new(&run, ata_s);
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!("{}", a.scenario.display()))?;
        print_run_summary(&mut out, &report)?;
        if let Some(line) = saturated_arrival_line(&report) {
            out.line(&line)?;
        }
        if let Some(h_ft) = report.arrival_altitude_ft {
            let miss_ft = h_ft - scenario.waypoint.altitude_ft;
            if miss_ft.abs() > ALTITUDE_MISS_WARN_FT {
                out.line(&format!(
                    "warning: the waypoint altitude was not reached: crossed the fix {miss_ft:+.0} ft from {:.0} ft (too little distance for the descent profile?)",
                    scenario.waypoint.altitude_ft
                ))?;
            }
        }
        if let Some(h) = run.feasibility.became_lost() {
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
        Ok(RunEnd::Completed) => Ok(()),
        Ok(RunEnd::Stopped { t_s }) if interrupted => Err(CliError::Interrupted(format!(
            "at t = {t_s:.1} s, {:.1} nmi before the waypoint ({})",
            run.last.map_or(f64::NAN, |h| m_to_nmi(h.distance_to_go_m)),
            match &a.csv {
                Some(p) => format!("{rows} history rows kept in {}", p.display()),
                None => format!("{} history samples", run.samples),
            }
        ))),
        Ok(RunEnd::Stopped { t_s }) => Err(ClosedLoopError::Stopped { t_s }.into()),
        Err(e) => Err(CliError::run_failed_keeping(e, run.samples, "history rows")),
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

/// `nav batch --json`: the Monte Carlo summary. Errors s (over the completed runs; `null`
/// when none completed).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BatchReport {
    /// Runs that reached the waypoint (summarised); = `completed_runs`.
    pub runs: usize,
    /// Runs asked for.
    pub requested_runs: usize,
    /// Runs that reached the waypoint.
    pub completed_runs: usize,
    /// Runs that failed (not summarised).
    pub failed_runs: usize,
    /// Runs never started because the batch was interrupted (exit 130).
    pub skipped_runs: usize,
    /// The failures grouped by reason, with their run indices (`--replay INDEX`).
    pub failures: Vec<FailureGroup>,
    /// The batch seed.
    pub seed: u64,
    pub mean_error_s: Option<f64>,
    pub sd_error_s: Option<f64>,
    pub worst_error_s: Option<f64>,
    pub within_10s_fraction: Option<f64>,
    /// Mean over the completed runs of each run's largest cycle-to-cycle change of the speed
    /// bug, kt CAS (`nav run`'s `max_command_step_kt`).
    pub mean_max_command_step_kt: Option<f64>,
    /// The largest of those, kt CAS.
    pub worst_max_command_step_kt: Option<f64>,
    /// The largest over the completed runs of each run's step outside the decision points
    /// (`nav run`'s `max_command_step_outside_decisions_kt`), kt CAS.
    pub worst_max_command_step_outside_decisions_kt: Option<f64>,
}

impl BatchReport {
    /// The report of a Monte Carlo summary flown with `seed`.
    pub fn new(s: skyward_studies::seed000::closed_loop::MonteCarloSummary, seed: u64) -> Self {
        BatchReport {
            runs: s.runs,
            requested_runs: s.requested_runs,
            completed_runs: s.completed_runs,
            failed_runs: s.failed_runs,
            skipped_runs: s.skipped_runs,
            failures: s.failures,
            seed,
            mean_error_s: s.mean_error_s,
            sd_error_s: s.sd_error_s,
            worst_error_s: s.worst_error_s,
            within_10s_fraction: s.within_10s_fraction,
            mean_max_command_step_kt: s.mean_max_command_step_m_s.map(m_s_to_kt),
            worst_max_command_step_kt: s.worst_max_command_step_m_s.map(m_s_to_kt),
            worst_max_command_step_outside_decisions_kt: s
                .worst_max_command_step_outside_decisions_m_s
                .map(m_s_to_kt),
        }
    }
}

/// `nav batch --replay INDEX --json`: one run of a batch, alone.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ReplayReport {
    /// Run index.
    run: usize,
    /// The batch seed.
    seed: u64,
    /// What the run drew.
    inputs: DrawnInputs,
    /// The run, as `nav run --json` reports it.
    #[serde(flatten)]
    report: NavRunReport,
}

/// The number of runs and the seed of a `nav batch`: the flags', else the scenario's
/// `[random]` table's, else 100 runs and seed 0; `label` names the scenario in the error.
///
/// # Errors
/// A scenario without `[random]` inputs, or a run count outside [`NAV_RUNS`] (exit 2).
pub fn batch_size_and_seed(
    scenario: &NavScenario,
    label: &str,
    runs: Option<usize>,
    seed: Option<u64>,
) -> Result<(usize, u64), CliError> {
    if scenario.random.is_empty() {
        return Err(CliError::BadArgument {
            argument: label.to_string(),
            reason: "the scenario has no [random] inputs (wind_error_kt, airspeed_noise_kt, position_noise_ft, pilot_delay_s, weight_lb)".into(),
        });
    }
    let runs = runs.or(scenario.random.runs).unwrap_or(100);
    NAV_RUNS.check(runs as f64)?;
    Ok((runs, seed.or(scenario.random.seed).unwrap_or(0)))
}

fn batch_cmd(a: &BatchArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario)?;
    let (runs, seed) =
        batch_size_and_seed(&scenario, &a.scenario.display().to_string(), a.runs, a.seed)?;
    let setup = scenario.setup(a.scenario.parent().unwrap_or(Path::new(".")))?;
    if let Some(index) = a.replay {
        return replay_cmd(a, &scenario, &setup, seed, index);
    }
    let progress = Progress::new(runs as u64, a.quiet || a.json);
    let callback = progress.callback();
    let interrupt = Interrupt::install()?;
    let stop = || interrupt.is_set();
    let hooks = BatchHooks {
        progress: Some(&callback),
        stop: Some(&stop),
    };
    let s = run_monte_carlo(&setup, &scenario.random, runs, seed, hooks)?;
    progress.finish();
    let report = BatchReport::new(s, seed);
    let counts = BatchCounts {
        requested: report.requested_runs,
        completed: report.completed_runs,
        failed: report.failed_runs,
        skipped: report.skipped_runs,
    };
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        out.line(&counts_line(
            &a.scenario.display().to_string(),
            "runs",
            seed,
            counts,
        ))?;
        match (
            report.mean_error_s,
            report.sd_error_s,
            report.worst_error_s,
            report.within_10s_fraction,
        ) {
            (Some(mean), Some(sd), Some(worst), Some(within)) => out.line(&format!(
                "arrival error over the {} completed runs: mean {mean:+.2} s, sd {sd:.2} s, worst {worst:.2} s; within ±10 s: {:.1} %",
                report.completed_runs,
                100.0 * within
            ))?,
            _ => out.line("arrival error: no run completed")?,
        }
        if let (Some(mean), Some(worst), Some(outside)) = (
            report.mean_max_command_step_kt,
            report.worst_max_command_step_kt,
            report.worst_max_command_step_outside_decisions_kt,
        ) {
            out.line(&format!(
                "largest speed-bug step per run (kt CAS, one navigation cycle to the next): mean {mean:.1} kt, worst {worst:.1} kt; outside the decision points worst {outside:.1} kt"
            ))?;
        }
        for line in failure_lines(&report.failures) {
            out.line(&line)?;
        }
        if let Some(g) = report.failures.first() {
            out.line(&format!(
                "replay one alone: skyward nav batch {} --seed {seed} --replay {}",
                a.scenario.display(),
                g.runs[0]
            ))?;
        }
        out.finish()?;
    }
    outcome(counts)
}

/// `nav batch --replay INDEX`: run `INDEX` of the batch alone, with its draws.
fn replay_cmd(
    a: &BatchArgs,
    scenario: &NavScenario,
    setup: &ClosedLoopSetup,
    seed: u64,
    index: usize,
) -> Result<(), CliError> {
    let (inputs, run) =
        replay_run(setup, &scenario.random, seed, index, ()).map_err(|e| match e {
            // A draw outside its range is this run's failure, not bad input.
            e @ ClosedLoopError::RandomInput {
                source: BatchError::DrawOutOfRange { .. },
                ..
            } => CliError::from(RunError::from(e)),
            e => CliError::from(e),
        })?;
    let report = ReplayReport {
        run: index,
        seed,
        inputs,
        report: NavRunReport::new(&run, scenario.waypoint.assigned_time_s),
    };
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        let show =
            |x: Option<f64>, unit: &str| x.map_or("-".to_string(), |x| format!("{x} {unit}"));
        out.line(&format!(
            "{} run {index} (seed {seed}): wind error {}, pilot delay {}, weight {}, noise seed {}",
            a.scenario.display(),
            show(inputs.wind_error_kt, "kt"),
            show(inputs.pilot_delay_s, "s"),
            show(inputs.weight_lb, "lb"),
            inputs.noise_seed
        ))?;
        print_run_summary(&mut out, &report.report)?;
        out.finish()?;
    }
    match run.outcome {
        Ok(_) => Ok(()),
        Err(e) => Err(RunError::Replay {
            index,
            source: Box::new(e),
        }
        .into()),
    }
}
