//! `skyward nav …`: the time-controlled 4-D navigation controller of seed 000 flying the 707
//! 6-DOF model — one scenario, the thesis' Table 5-3, and Monte Carlo batches.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde_json::{json, Value};
use skyward_core::units::{m_s_to_ft_min, m_s_to_kt, m_to_ft, m_to_nmi, nmi_to_m, rad_to_deg};
use skyward_nav4d::{CockpitSpeed, Segment, WindowStage};
use skyward_studies::seed000::closed_loop::feasibility::is_lost;
use skyward_studies::seed000::closed_loop::{
    replay_run, run_closed_loop, run_monte_carlo, table_5_3_closed_loop, Arrival, ClosedLoopError,
    ClosedLoopRun, HistorySample, NavScenario, Table53Options,
};
use skyward_studies::sink::{RunEnd, Sink};

use crate::error::CliError;
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::writers::{write_svg, CsvStream, Figure, LineChart, Progress, SeriesStyle};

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
    /// Write the time history (CSV, one row per output interval).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write SVG plots into this directory (window, vertical profile, speed).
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
    /// Number of runs (default: the scenario's `[random] runs`, else 100).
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
    /// Fly only run INDEX of the batch (same seed and runs ⇒ the same draws), printing the
    /// inputs it drew: to look into one failure of the batch summary.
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

/// Data-file and setting problems are bad input (exit 2); the rest are failed runs (exit 1).
pub fn nav_error(e: ClosedLoopError) -> CliError {
    match e {
        ClosedLoopError::Data(d) => CliError::Data(d),
        ClosedLoopError::Sim(skyward_sim::SimError::Data(d)) => CliError::Data(d),
        ClosedLoopError::InvalidSetting { .. }
        | ClosedLoopError::TooManySamples { .. }
        | ClosedLoopError::RandomInput { .. } => CliError::BadArgument {
            argument: "scenario".into(),
            reason: e.to_string(),
        },
        other => CliError::RunFailed(other.to_string()),
    }
}

/// Fly an already parsed scenario (aircraft paths relative to `dir`), streaming its history
/// into `sink`.
pub fn fly_parsed<K: Sink<HistorySample>>(
    scenario: &NavScenario,
    dir: &Path,
    sink: K,
) -> Result<ClosedLoopRun, CliError> {
    let setup = scenario.setup(dir).map_err(nav_error)?;
    run_closed_loop(&setup, sink).map_err(nav_error)
}

/// The JSON summary of a run (keys of the contract first).
pub fn summary(run: &ClosedLoopRun, ata_s: f64) -> Value {
    let a = run.arrival;
    json!({
        "epta_s": run.start.epta_s,
        "lpta_s": run.start.lpta_s,
        "ata_s": ata_s,
        "arrival_time_s": a.map(|a| a.arrival_time_s),
        "arrival_error_s": a.map(|a| a.arrival_error_s),
        "arrival_cas_kt": a.map(|a| m_s_to_kt(a.arrival_cas_m_s)),
        "airspeed_error_kt": a.map(|a| m_s_to_kt(a.airspeed_error_m_s)),
        "arrival_altitude_ft": a.map(|a| m_to_ft(a.arrival_altitude_m)),
        "feasible": run.start.feasible,
        "predicted_miss_s": run.start.predicted_miss_s,
        "cross_track_ft": a.map(|a| m_to_ft(a.cross_track_m)),
        "completed": matches!(run.outcome, Ok(RunEnd::Completed)),
        "error": match &run.outcome {
            Err(e) => Some(e.to_string()),
            Ok(RunEnd::Stopped { t_s }) => Some(format!("interrupted at t = {t_s:.1} s")),
            Ok(RunEnd::Completed) => None,
        },
    })
}

/// Crossing the fix further than this from the waypoint altitude gets a warning, ft.
const ALTITUDE_MISS_WARN_FT: f64 = 300.0;

/// CSV columns of `nav run --csv`.
pub const HISTORY_COLUMNS: [&str; 22] = [
    "time_s",
    "distance_to_go_nmi",
    "altitude_ft",
    "profile_altitude_ft",
    "tas_kt",
    "cas_kt",
    "mach",
    "ground_speed_kt",
    "commanded_tas_kt",
    "commanded_cockpit",
    "cockpit_is_mach",
    "commanded_descent_rate_ft_min",
    "descent_rate_ft_min",
    "epta_s",
    "lpta_s",
    "epta_stage",
    "lpta_stage",
    "segment",
    "throttle_norm",
    "spoiler_deg",
    "feasible",
    "predicted_miss_s",
];

fn stage_number(s: WindowStage) -> f64 {
    match s {
        WindowStage::Full => 1.0,
        WindowStage::PartialPeak => 2.0,
        WindowStage::FinalChange => 3.0,
    }
}

fn segment_number(s: Segment) -> f64 {
    match s {
        Segment::Cruise => 0.0,
        Segment::Descent => 1.0,
        Segment::Deceleration => 2.0,
    }
}

fn history_row(h: &HistorySample) -> [f64; 22] {
    let (cockpit, is_mach) = match h.commanded_cockpit {
        CockpitSpeed::Mach(m) => (m, 1.0),
        CockpitSpeed::CasMS(c) => (m_s_to_kt(c), 0.0),
    };
    [
        h.t_s,
        m_to_nmi(h.distance_to_go_m),
        m_to_ft(h.altitude_m),
        m_to_ft(h.profile_altitude_m),
        m_s_to_kt(h.tas_m_s),
        m_s_to_kt(h.cas_m_s),
        h.mach,
        m_s_to_kt(h.ground_speed_m_s),
        m_s_to_kt(h.commanded_tas_m_s),
        cockpit,
        is_mach,
        m_s_to_ft_min(h.commanded_descent_rate_m_s),
        m_s_to_ft_min(h.descent_rate_m_s),
        h.epta_s,
        h.lpta_s,
        stage_number(h.epta_stage),
        stage_number(h.lpta_stage),
        segment_number(h.segment),
        h.throttle_norm,
        rad_to_deg(h.spoiler_rad),
        if h.feasible { 1.0 } else { 0.0 },
        h.predicted_miss_s,
    ]
}

/// A history stream for `nav run --csv` (and `demo`): [`HISTORY_COLUMNS`] rows.
pub fn history_stream(
    path: Option<&Path>,
    interrupt: Interrupt,
) -> Result<CsvStream<'static, HistorySample, 22>, CliError> {
    CsvStream::new(path, &HISTORY_COLUMNS, history_row, interrupt)
}

/// The three plots of a run, written into `dir`; returns their figures for an index page.
pub fn write_plots(
    dir: &Path,
    h: &[HistorySample],
    arrival: Option<Arrival>,
    ata_s: f64,
) -> Result<Vec<Figure>, CliError> {
    std::fs::create_dir_all(dir).map_err(|source| CliError::Output {
        path: dir.display().to_string(),
        source,
    })?;
    let d = |s: &HistorySample| m_to_nmi(s.distance_to_go_m);
    let mut arrival_pts = Vec::new();
    if let Some(a) = arrival {
        arrival_pts.push((0.0, a.arrival_time_s / 60.0));
    }
    let d0 = h.first().map(d).unwrap_or(m_to_nmi(nmi_to_m(100.0)));
    let window = LineChart::new(
        "Arrival window: EPTA and LPTA against distance to go (thesis Figs 1-3, 1-4)",
        "distance to go, nmi",
        "time of arrival on the simulation clock, min",
    )
    .with_series(
        "EPTA (earliest possible)",
        h.iter().map(|s| (d(s), s.epta_s / 60.0)).collect(),
        SeriesStyle::Solid { color: 0 },
    )
    .with_series(
        "LPTA (latest possible)",
        h.iter().map(|s| (d(s), s.lpta_s / 60.0)).collect(),
        SeriesStyle::Solid { color: 1 },
    )
    .with_series(
        "ATA (assigned)",
        vec![(d0, ata_s / 60.0), (0.0, ata_s / 60.0)],
        SeriesStyle::Dashed { color: 2 },
    )
    .with_series(
        "actual arrival",
        arrival_pts,
        SeriesStyle::Points { color: 3 },
    );
    let mut window = window;
    window.x_reversed = true;
    let mut vertical = LineChart::new(
        "Vertical profile: altitude against distance to go",
        "distance to go, nmi",
        "altitude, ft",
    )
    .with_series(
        "planned profile (3° descent, level deceleration)",
        h.iter()
            .map(|s| (d(s), m_to_ft(s.profile_altitude_m)))
            .collect(),
        SeriesStyle::Dashed { color: 2 },
    )
    .with_series(
        "flown",
        h.iter().map(|s| (d(s), m_to_ft(s.altitude_m))).collect(),
        SeriesStyle::Solid { color: 0 },
    );
    vertical.x_reversed = true;
    let speed = LineChart::new("Speed against command", "time, min", "airspeed, kt")
        .with_series(
            "commanded TAS (speed bug)",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.commanded_tas_m_s)))
                .collect(),
            SeriesStyle::Dashed { color: 1 },
        )
        .with_series(
            "flown TAS",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.tas_m_s)))
                .collect(),
            SeriesStyle::Solid { color: 0 },
        )
        .with_series(
            "flown CAS",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.cas_m_s)))
                .collect(),
            SeriesStyle::Solid { color: 4 },
        );
    let files = [
        ("window.svg", &window, "The arrival window. At every navigation cycle the controller computes the earliest (EPTA) and latest (LPTA) times it could still reach the waypoint at, flying the fastest and slowest allowed speed schedules; the assigned time (ATA, dashed) must stay between them. As the distance shrinks the window closes onto the ATA, and the dot marks the actual arrival."),
        ("vertical.svg", &vertical, "The vertical profile. The dashed line is the planned descent: cruise, the 3° linear descent that ends at the waypoint altitude one deceleration segment early, then level flight while slowing to 250 KIAS. The solid line is the altitude the 6-DOF 707 flew on the descent-rate bug."),
        ("speed.svg", &speed, "Speed against command. The dashed line is the commanded true airspeed (the speed bug is shown to the pilot as Mach above 25,000 ft and as CAS below); the solid lines are the flown TAS and CAS. The command rises or falls as the controller trades the remaining time against the remaining distance."),
    ];
    let mut figures = Vec::new();
    for (file, chart, explanation) in files {
        write_svg(chart, &dir.join(file))?;
        figures.push(Figure {
            file: file.to_string(),
            caption: chart.title.clone(),
            explanation: explanation.to_string(),
        });
    }
    Ok(figures)
}

fn print_run_summary(out: &mut Stdout, v: &Value) -> Result<(), CliError> {
    let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    let mmss = |t: f64| {
        let s = t.round();
        format!("{}+{:02}", (s / 60.0).floor(), s.rem_euclid(60.0) as u32)
    };
    out.line(&format!(
        "window at the start: EPTA {} ({:.1} s), LPTA {} ({:.1} s); ATA {} ({:.0} s) — {}",
        mmss(f("epta_s")),
        f("epta_s"),
        mmss(f("lpta_s")),
        f("lpta_s"),
        mmss(f("ata_s")),
        f("ata_s"),
        if v["feasible"] == true {
            "feasible".to_string()
        } else {
            format!(
                "NOT achievable: predicted miss {:+.1} s (+ late)",
                f("predicted_miss_s")
            )
        }
    ))?;
    if v["arrival_time_s"].is_null() {
        out.line("did not reach the waypoint")?;
    } else {
        out.line(&format!(
            "arrival {:.2} s, error {:+.3} s; {:.1} KCAS (error {:+.2} kt), altitude {:.0} ft, cross-track {:.0} ft",
            f("arrival_time_s"),
            f("arrival_error_s"),
            f("arrival_cas_kt"),
            f("airspeed_error_kt"),
            f("arrival_altitude_ft"),
            f("cross_track_ft"),
        ))?;
    }
    Ok(())
}

/// The late or early arrival of a run whose ATA was not achievable at the start (issue 9
/// item 5: the run completes saturated on the fastest or slowest schedule and says so).
fn saturated_arrival_line(v: &Value) -> Option<String> {
    let error_s = v["arrival_error_s"].as_f64()?;
    if v["feasible"] == true || !is_lost(error_s) {
        return None;
    }
    let (side, bound, schedule) = if error_s > 0.0 {
        (
            "late",
            format!("EPTA {:.0} s > ATA", v["epta_s"].as_f64()?),
            "fastest",
        )
    } else {
        (
            "early",
            format!("LPTA {:.0} s < ATA", v["lpta_s"].as_f64()?),
            "slowest",
        )
    };
    Some(format!(
        "arrived {:.1} s {side}: the ATA was not achievable at the start ({bound} {:.0} s), so the {schedule} schedule was flown",
        error_s.abs(),
        v["ata_s"].as_f64()?
    ))
}

fn run_cmd(a: &RunArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario).map_err(nav_error)?;
    // Rows stream to the file as they are computed (a bad path is exit 2, found first).
    let mut stream = history_stream(a.csv.as_deref(), Interrupt::install()?)?;
    if a.svg.is_some() {
        stream = stream.keep_samples();
    }
    let run = fly_parsed(
        &scenario,
        a.scenario.parent().unwrap_or(Path::new(".")),
        &mut stream,
    )?;
    let interrupted = stream.interrupted();
    let (rows, history) = stream.finish()?;
    if let Some(dir) = &a.svg {
        write_plots(
            dir,
            &history,
            run.arrival,
            scenario.waypoint.assigned_time_s,
        )?;
    }
    let mut v = summary(&run, scenario.waypoint.assigned_time_s);
    let lost = run.feasibility.became_lost();
    v["became_infeasible_at_s"] = json!(lost.map(|h| h.t_s));
    v["became_infeasible_miss_s"] = json!(lost.map(|h| h.predicted_miss_s));
    let last_miss = run.feasibility.last_predicted_miss_s();
    v["last_predicted_miss_s"] = json!(last_miss);
    v["arrival_on_time"] = json!(run.arrival_error_s().map(|e| !is_lost(e)));
    if a.json {
        print_json(&v)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!("{}", a.scenario.display()))?;
        print_run_summary(&mut out, &v)?;
        if let Some(line) = saturated_arrival_line(&v) {
            out.line(&line)?;
        }
        if let Some(h_ft) = v["arrival_altitude_ft"].as_f64() {
            let miss_ft = h_ft - scenario.waypoint.altitude_ft;
            if miss_ft.abs() > ALTITUDE_MISS_WARN_FT {
                out.line(&format!(
                    "warning: the waypoint altitude was not reached: crossed the fix {miss_ft:+.0} ft from {:.0} ft (too little distance for the descent profile?)",
                    scenario.waypoint.altitude_ft
                ))?;
            }
        }
        if let Some(h) = lost {
            out.line(&format!(
                "the ATA became NOT achievable at t = {:.0} s ({:.1} nmi to go): predicted miss {:+.1} s then, {:+.1} s at the last recorded cycle (+ late)",
                h.t_s,
                m_to_nmi(h.distance_to_go_m),
                h.predicted_miss_s,
                last_miss.unwrap_or(f64::NAN)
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
        Ok(RunEnd::Stopped { t_s }) => {
            Err(CliError::RunFailed(format!("stopped at t = {t_s:.1} s")))
        }
        Err(e) => Err(CliError::RunFailed(format!(
            "{e} (the {} history rows before it were kept)",
            run.samples
        ))),
    }
}

fn table_cmd(a: &Table53Args) -> Result<(), CliError> {
    let rows = table_5_3_closed_loop(&Table53Options::default()).map_err(nav_error)?;
    if a.json {
        let v: Vec<Value> = rows
            .iter()
            .map(|r| {
                json!({
                    "test": r.test,
                    "distance_nmi": r.distance_nmi,
                    "epta_s": r.epta_s,
                    "lpta_s": r.lpta_s,
                    "thesis_epta_s": r.thesis_epta_s,
                    "thesis_lpta_s": r.thesis_lpta_s,
                    "ata_s": r.ata_s,
                    "arrival_error_s": r.arrival_error_s,
                    "thesis_arrival_error_s": r.thesis_arrival_error_s,
                    "airspeed_error_kt": r.airspeed_error_kt,
                    "thesis_airspeed_error_kt": r.thesis_airspeed_error_kt,
                    "valid_in_thesis": r.valid,
                    "initial_altitude_ft": r.initial_altitude_ft,
                })
            })
            .collect();
        return print_json(&Value::Array(v));
    }
    let mut out = Stdout::new();
    out.line(
        "Thesis Table 5-3 in closed loop: 707-320B 6-DOF + bug-following autopilot, zero wind",
    )?;
    out.line("(35,000-ft tests use the table-calibrated profile, 25,000-ft tests the listing profile; spec nav4d-707 §11 item 1)")?;
    out.line("test  h0_ft   D_nmi |  EPTA ours/thesis |  LPTA ours/thesis |   ATA | arrival err ours/thesis s | IAS err ours/thesis kt")?;
    let valid: Vec<f64> = rows
        .iter()
        .filter(|r| r.valid)
        .map(|r| r.arrival_error_s)
        .collect();
    let thesis: Vec<f64> = rows
        .iter()
        .filter(|r| r.valid)
        .map(|r| r.thesis_arrival_error_s)
        .collect();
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
            if r.valid { "" } else { " (invalid)" },
            r.airspeed_error_kt,
            r.thesis_airspeed_error_kt,
        ))?;
    }
    let (m, sd) = mean_sd(&valid);
    let (tm, tsd) = mean_sd(&thesis);
    out.line(&format!(
        "{} valid tests: arrival error ours {m:+.3} s ± {sd:.3} s; thesis pilots {tm:+.1} s ± {tsd:.1} s",
        valid.len()
    ))?;
    out.finish()
}

/// Mean and sample standard deviation.
fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let m = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 {
        v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (m, var.sqrt())
}

fn batch_cmd(a: &BatchArgs) -> Result<(), CliError> {
    let scenario = NavScenario::load(&a.scenario).map_err(nav_error)?;
    if scenario.random.is_empty() {
        return Err(CliError::BadArgument {
            argument: a.scenario.display().to_string(),
            reason: "the scenario has no [random] inputs (wind_error_kt, airspeed_noise_kt, position_noise_ft, pilot_delay_s, weight_lb)".into(),
        });
    }
    let runs = a.runs.or(scenario.random.runs).unwrap_or(100);
    if runs == 0 || runs > 1_000_000 {
        return Err(CliError::bad_argument(
            "--runs",
            format!("expected 1…1,000,000, found {runs}"),
        ));
    }
    let seed = a.seed.or(scenario.random.seed).unwrap_or(0);
    let setup = scenario
        .setup(a.scenario.parent().unwrap_or(Path::new(".")))
        .map_err(nav_error)?;
    if let Some(index) = a.replay {
        return replay_cmd(a, &scenario, &setup, seed, index);
    }
    let progress = Progress::new(runs as u64, a.quiet || a.json);
    let callback = progress.callback();
    let s = run_monte_carlo(&setup, &scenario.random, runs, seed, Some(&callback))
        .map_err(nav_error)?;
    progress.finish();
    if a.json {
        print_json(&json!({
            "runs": s.runs,
            "requested_runs": s.requested_runs,
            "completed_runs": s.completed_runs,
            "failed_runs": s.failed_runs,
            "failures": s.failures.iter().map(|g| json!({
                "reason": g.reason,
                "example": g.example,
                "runs": g.runs,
            })).collect::<Vec<_>>(),
            "seed": seed,
            "mean_error_s": s.mean_error_s,
            "sd_error_s": s.sd_error_s,
            "worst_error_s": s.worst_error_s,
            "within_10s_fraction": s.within_10s_fraction,
        }))?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!(
            "{}: {} runs requested (seed {seed}), {} completed, {} failed",
            a.scenario.display(),
            s.requested_runs,
            s.completed_runs,
            s.failed_runs
        ))?;
        match (s.mean_error_s, s.sd_error_s, s.worst_error_s, s.within_10s_fraction) {
            (Some(mean), Some(sd), Some(worst), Some(within)) => out.line(&format!(
                "arrival error over the {} completed runs: mean {mean:+.2} s, sd {sd:.2} s, worst {worst:.2} s; within ±10 s: {:.1} %",
                s.completed_runs,
                100.0 * within
            ))?,
            _ => out.line("arrival error: no run completed")?,
        }
        for g in &s.failures {
            let list: Vec<String> = g.runs.iter().map(usize::to_string).collect();
            out.line(&format!(
                "failed, {} run{}: {} (runs {}; e.g. {})",
                g.runs.len(),
                if g.runs.len() == 1 { "" } else { "s" },
                g.reason,
                list.join(", "),
                g.example
            ))?;
        }
        if let Some(g) = s.failures.first() {
            out.line(&format!(
                "replay one alone: skyward nav batch {} --seed {seed} --replay {}",
                a.scenario.display(),
                g.runs[0]
            ))?;
        }
        out.finish()?;
    }
    if s.failed_runs > 0 {
        return Err(CliError::RunFailed(format!(
            "{} of {} runs failed (listed above)",
            s.failed_runs, s.requested_runs
        )));
    }
    Ok(())
}

/// `nav batch --replay INDEX`: run `INDEX` of the batch alone, with its draws.
fn replay_cmd(
    a: &BatchArgs,
    scenario: &NavScenario,
    setup: &skyward_studies::seed000::closed_loop::ClosedLoopSetup,
    seed: u64,
    index: usize,
) -> Result<(), CliError> {
    let (drawn, run) =
        replay_run(setup, &scenario.random, seed, index, ()).map_err(|e| match e {
            // A draw outside its range is this run's failure, not bad input.
            ClosedLoopError::RandomInput {
                source: skyward_batch::BatchError::DrawOutOfRange { .. },
                ..
            } => CliError::RunFailed(format!("run {index}: {e}")),
            e => nav_error(e),
        })?;
    let mut v = summary(&run, scenario.waypoint.assigned_time_s);
    v["run"] = json!(index);
    v["seed"] = json!(seed);
    v["inputs"] = json!(drawn);
    if a.json {
        print_json(&v)?;
    } else {
        let mut out = Stdout::new();
        let show =
            |x: Option<f64>, unit: &str| x.map_or("-".to_string(), |x| format!("{x} {unit}"));
        out.line(&format!(
            "{} run {index} (seed {seed}): wind error {}, pilot delay {}, weight {}, noise seed {}",
            a.scenario.display(),
            show(drawn.wind_error_kt, "kt"),
            show(drawn.pilot_delay_s, "s"),
            show(drawn.weight_lb, "lb"),
            drawn.noise_seed
        ))?;
        print_run_summary(&mut out, &v)?;
        out.finish()?;
    }
    match run.outcome {
        Ok(_) => Ok(()),
        Err(e) => Err(CliError::RunFailed(format!("run {index}: {e}"))),
    }
}
