//! `skyward nesc …`: the NASA NESC atmospheric check-cases 1–10 on the rotating-earth 6-DOF.
//!
//! * `nesc run N|FILE [--csv FILE] [--json]` — a bundled case (`examples/nesc/case-NN.toml`)
//!   or any scenario file; CSV with `time` and the spec §2 columns in NASA's names and units,
//!   one row per output interval (0.1 s by default); `--json` the final state and run time.
//! * `nesc check [--json] [--svg DIR] [--data DIR]` — every bundled case whose reference
//!   trajectories are in the data folder (default: the bundled `data/nesc`, a copy of `shared/data/nesc`),
//!   per case and variable the worst excursion outside the core tools' envelope as a fraction
//!   of the margin (spec §7.4), pass/fail (exit 1 if any case fails); `--svg` NASA's
//!   difference plots (ours and each tool minus the tools' mean).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args, Subcommand};
use serde::Serialize;
use skyward_sim::EarthOutputs;
use skyward_studies::nesc::reference::{default_data_dir, load_case};
use skyward_studies::nesc::{
    bundled_case, check_case, differences, run, run_on_grid, CaseCheck, NescScenario,
};
use skyward_studies::sink::RunEnd;

use crate::commands::common::nesc::{write_difference_plot, NESC_COLUMNS};
use crate::commands::common::paths::prepare_output_dir;
use crate::error::{CliError, RunError};
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::writers::{write_index, CsvStream};

/// `skyward nesc …` subcommands.
#[derive(Debug, Subcommand)]
pub enum NescCommand {
    /// Run one check-case: a bundled case number (1–10) or a scenario file.
    Run(RunArgs),
    /// Run the cases that have reference data and compare them with NASA's tools (spec §7.4).
    Check(CheckArgs),
}

/// `nesc run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Case number 1–10 (examples/nesc/case-NN.toml) or a scenario TOML file.
    pub case: String,
    /// Write the time history (NASA column names and units) to this CSV file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print the final state and the run time as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `nesc check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write NASA-style difference plots (SVG, with an index.html) into this directory.
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// Folder with the reference trajectories (Atmos_NN_*/Atmos_NN_sim_KK.csv.gz); default
    /// the bundled data/nesc (a copy of shared/data/nesc).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
}

/// Run a `nesc` subcommand.
pub fn run_cmd(c: &NescCommand) -> Result<(), CliError> {
    match c {
        NescCommand::Run(a) => run_one(a),
        NescCommand::Check(a) => check(a),
    }
}

/// The scenario path of `N` (a bundled case) or a file.
///
/// # Errors
/// Exit 2 naming `CASE` for a case number without a bundled file.
pub fn scenario_path(arg: &str) -> Result<PathBuf, CliError> {
    match arg.parse::<u32>() {
        Ok(n) => bundled_case(n).map_err(|e| CliError::bad_argument("CASE", e)),
        Err(_) => Ok(PathBuf::from(arg)),
    }
}

/// `nesc run --json`: the final state (the CSV columns' names and units) and the run time (the
/// JSON keys are a contract; the Python binding hands the same report over).
#[derive(Debug, Serialize)]
pub struct RunReport {
    scenario: String,
    title: String,
    case: Option<u32>,
    completed: bool,
    samples: usize,
    /// Wall-clock time of the simulation (setup excluded), s.
    run_time_s: f64,
    final_state: BTreeMap<&'static str, f64>,
}

impl RunReport {
    /// The report of a run of `scenario` (named `label`) that ended with `end`, its samples
    /// and its wall-clock time, s.
    pub fn new(
        label: String,
        scenario: &NescScenario,
        end: RunEnd,
        samples: &[EarthOutputs],
        run_time_s: f64,
    ) -> Self {
        RunReport {
            scenario: label,
            title: scenario.title.clone(),
            case: scenario.case,
            completed: end == RunEnd::Completed,
            samples: samples.len(),
            run_time_s,
            final_state: samples
                .last()
                .map(|o| NESC_COLUMNS.iter().map(|(n, f)| (*n, f(o))).collect())
                .unwrap_or_default(),
        }
    }
}

fn run_one(a: &RunArgs) -> Result<(), CliError> {
    let path = scenario_path(&a.case)?;
    let scenario = NescScenario::load(&path)?;
    let setup = scenario.setup(path.parent().unwrap_or(Path::new(".")))?;
    let mut stream =
        CsvStream::new(a.csv.as_deref(), NESC_COLUMNS, Interrupt::install()?)?.keep_samples();
    let started = Instant::now();
    let outcome = run(&setup, &mut stream);
    let run_time_s = started.elapsed().as_secs_f64();
    let interrupted = stream.interrupted();
    let (rows, samples) = stream.finish()?;
    let end = match outcome {
        Ok(end) => end,
        Err(e) => {
            return Err(CliError::run_failed_keeping(
                RunError::Nesc(Box::new(e)),
                rows.max(samples.len()),
                "samples",
            ))
        }
    };
    let last: Option<&EarthOutputs> = samples.last();
    let report = RunReport::new(
        path.display().to_string(),
        &scenario,
        end,
        &samples,
        run_time_s,
    );
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!("{} — {}", report.scenario, report.title))?;
        if let Some(o) = last {
            let f = |name: &str| {
                NESC_COLUMNS
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map_or(f64::NAN, |(_, g)| g(o))
            };
            out.line(&format!(
                "t = {:.1} s: altitude {:.3} ft, latitude {:.9}°, longitude {:.9}° (geodetic)",
                o.t_s,
                f("altitudeMsl_ft"),
                f("latitude_deg"),
                f("longitude_deg")
            ))?;
            out.line(&format!(
                "  velocity N/E/D {:.4} / {:.4} / {:.4} ft/s (relative to the earth)",
                f("feVelocity_ft_s_X"),
                f("feVelocity_ft_s_Y"),
                f("feVelocity_ft_s_Z")
            ))?;
            out.line(&format!(
                "  yaw/pitch/roll {:.6} / {:.6} / {:.6}°; p/q/r {:.6} / {:.6} / {:.6} deg/s (w.r.t. ECI)",
                f("eulerAngle_deg_Yaw"),
                f("eulerAngle_deg_Pitch"),
                f("eulerAngle_deg_Roll"),
                f("bodyAngularRateWrtEi_deg_s_Roll"),
                f("bodyAngularRateWrtEi_deg_s_Pitch"),
                f("bodyAngularRateWrtEi_deg_s_Yaw")
            ))?;
        }
        out.line(&format!(
            "{} samples in {:.2} ms{}",
            report.samples,
            run_time_s * 1e3,
            a.csv.as_ref().map_or(String::new(), |p| format!(
                "; time history: {}",
                p.display()
            ))
        ))?;
        out.finish()?;
    }
    match end {
        RunEnd::Completed => Ok(()),
        RunEnd::Stopped { t_s } if interrupted => Err(CliError::Interrupted(format!(
            "at t = {t_s:.1} s ({rows} rows kept)"
        ))),
        RunEnd::Stopped { t_s } => Err(CliError::Interrupted(format!("at t = {t_s:.1} s"))),
    }
}

/// `nesc check --json`.
#[derive(Debug, Serialize)]
struct CheckReport {
    data_dir: String,
    cases: Vec<CaseCheck>,
    /// Bundled cases with no reference data in the folder (run from their definitions only).
    without_reference: Vec<u32>,
    /// Wall-clock time of the simulations of the checked cases, s.
    run_time_s: f64,
    pass: bool,
}

fn check(a: &CheckArgs) -> Result<(), CliError> {
    let data = a.data.clone().unwrap_or_else(default_data_dir);
    if !data.is_dir() {
        return Err(CliError::bad_argument(
            "--data",
            format!(
                "{}: not a directory with the NESC reference data",
                data.display()
            ),
        ));
    }
    if let Some(dir) = &a.svg {
        prepare_output_dir("--svg", dir)?;
    }
    let mut cases = Vec::new();
    let mut without = Vec::new();
    let mut figures = Vec::new();
    let mut run_time_s = 0.0;
    for n in 1..=10 {
        let runs = load_case(&data, n)?;
        if runs.is_empty() {
            without.push(n);
            continue;
        }
        let started = Instant::now();
        let ours = run_on_grid(&bundled_case(n)?)?;
        run_time_s += started.elapsed().as_secs_f64();
        cases.push(check_case(n, &ours, &runs));
        if let Some(dir) = &a.svg {
            for d in differences(&ours, &runs) {
                figures.push(write_difference_plot(dir, n, &d)?.1);
            }
        }
    }
    if let Some(dir) = &a.svg {
        write_index(
            dir,
            "Skyward: NESC check-case difference plots",
            "Every compared variable of every check-case with reference data: each NASA tool \
             and Skyward minus the tools' mean (NASA/TM-2015-218675's difference plots).",
            &figures,
        )?;
    }
    let report = CheckReport {
        data_dir: data.display().to_string(),
        pass: cases.iter().all(|c| c.pass),
        cases,
        without_reference: without,
        run_time_s,
    };
    if a.json {
        print_json(&report)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!(
            "NESC check-cases against {} (bar: core tools 04/05/06 ± max(their spread, floor); spec §7.4)",
            report.data_dir
        ))?;
        out.line(
            "case  variable                            worst/margin   margin        at t    result",
        )?;
        for c in &report.cases {
            for v in &c.variables {
                out.line(&format!(
                    "{:>4}  {:34} {:>12.4}   {:>9.3e} {:5} {:>5.1} s  {}",
                    c.case,
                    v.column,
                    v.worst_fraction,
                    v.margin,
                    v.unit,
                    v.worst_t_s,
                    if v.pass { "pass" } else { "FAIL" }
                ))?;
            }
            let worst = match c.worst() {
                Some(v) if v.worst_fraction >= 5e-5 => format!(
                    "worst {} at {:.2} % of its margin",
                    v.column,
                    v.worst_fraction * 100.0
                ),
                _ => "inside the core envelope to < 0.01 % of the margins".into(),
            };
            let sims: Vec<String> = c.sims.iter().map(|s| format!("{s:02}")).collect();
            out.line(&format!(
                "case {}: {} (tools {}; {worst})",
                c.case,
                if c.pass { "PASS" } else { "FAIL" },
                sims.join(" ")
            ))?;
        }
        if !report.without_reference.is_empty() {
            out.line(&format!(
                "no reference data for case(s) {} (run them with skyward nesc run N)",
                report
                    .without_reference
                    .iter()
                    .map(u32::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))?;
        }
        out.line(&format!(
            "{} case(s) checked, simulations {:.1} ms{}",
            report.cases.len(),
            report.run_time_s * 1e3,
            a.svg.as_ref().map_or(String::new(), |d| format!(
                "; plots: {}/index.html",
                d.display()
            ))
        ))?;
        out.finish()?;
    }
    let failed: Vec<u32> = report
        .cases
        .iter()
        .filter(|c| !c.pass)
        .map(|c| c.case)
        .collect();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(RunError::CheckFailed { cases: failed }.into())
    }
}
