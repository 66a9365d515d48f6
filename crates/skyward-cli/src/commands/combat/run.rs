//! `skyward combat run`.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;
use skyward_batch::rng_for_run;
use skyward_studies::seed002::file::EngagementFile;
use skyward_studies::seed002::summary::EngagementSummary;
use skyward_studies::seed002::{
    run_engagement, EngagementRun, EngagementSample, EngagementSetup, Printout,
};
use skyward_studies::sink::RunEnd;

use super::output::{AcmiStream, Printer, Tee, COMBAT_COLUMNS};
use crate::error::CliError;
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::writers::stream::probe_output_file;
use crate::writers::CsvStream;

/// `skyward combat run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Engagement TOML file (see examples/combat/).
    engagement: PathBuf,
    /// Print the report's Figure 11 (aircraft data) and Figure 12 (tactical situation) every
    /// `[run] print_every_steps`, and a Figure 13 (trial maneuvers) per decision when
    /// `print_trials`.
    #[arg(long)]
    print: bool,
    /// Write the time history (CSV, unit-suffixed columns, one row every
    /// `[run] plot_every_steps`).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write a Tacview ACMI 2.2 replay (both aircraft, weapon-envelope events).
    #[arg(long, value_name = "FILE")]
    acmi: Option<PathBuf>,
    /// The engagement summary as JSON on stdout.
    #[arg(long)]
    json: bool,
}

/// `combat run --json`: the summary (times s, altitudes ft) and how the run ended (the JSON
/// keys are a contract; the Python binding hands the same report over).
#[derive(Debug, Serialize)]
pub struct RunReport<'a> {
    title: &'a str,
    seed: u64,
    completed: bool,
    error: Option<String>,
    #[serde(flatten)]
    summary: &'a EngagementSummary,
}

impl<'a> RunReport<'a> {
    /// The report of `run`, flown from `setup`.
    pub fn new(setup: &'a EngagementSetup, run: &'a EngagementRun) -> Self {
        RunReport {
            title: &setup.title,
            seed: setup.seed,
            completed: matches!(run.outcome, Ok(RunEnd::Completed)),
            error: run.outcome.as_ref().err().map(|e| e.to_string()),
            summary: &run.summary,
        }
    }
}

/// Fly `setup` as `combat run` does: run 0 of a batch with the file's seed (`combat batch
/// --seed S` run 0 is the same engagement), samples to `sink`, printouts to `printouts`.
pub fn fly_engagement(
    setup: &EngagementSetup,
    sink: impl skyward_studies::sink::Sink<EngagementSample>,
    printouts: impl skyward_studies::sink::Sink<Printout>,
) -> EngagementRun {
    run_engagement(setup, &mut rng_for_run(setup.seed, 0), sink, printouts)
}

pub fn run(a: &RunArgs) -> Result<(), CliError> {
    let file = EngagementFile::load(&a.engagement)?;
    let dir = a.engagement.parent().unwrap_or(std::path::Path::new("."));
    let setup = EngagementSetup::new(&file, dir)?;
    if let Some(p) = &a.acmi {
        probe_output_file(p).map_err(|e| CliError::bad_argument("--acmi", e))?;
    }
    let interrupt = Interrupt::install()?;
    let csv = CsvStream::new(a.csv.as_deref(), COMBAT_COLUMNS, interrupt.clone())?;
    let ids = [
        setup.sides[0].aircraft.id.clone(),
        setup.sides[1].aircraft.id.clone(),
    ];
    let acmi = AcmiStream::new(a.acmi.as_deref(), &setup.title, [&ids[0], &ids[1]])?;
    let mut tee = Tee(csv, acmi);
    let mut out = Stdout::new();
    let mut printer = Printer {
        out: a.print.then_some(&mut out),
        ids: ids.clone(),
        error: None,
    };
    let run = fly_engagement(&setup, &mut tee, &mut printer);
    if let Some(e) = printer.error.take() {
        return Err(e);
    }
    let Tee(csv, acmi) = tee;
    let interrupted = csv.interrupted();
    let (rows, _) = csv.finish()?;
    acmi.finish()?;
    let s = &run.summary;
    if a.json {
        out.finish()?;
        print_json(&RunReport::new(&setup, &run))?;
    } else {
        out.line(&format!(
            "{} ({}): {} s in {} steps, {} decisions",
            a.engagement.display(),
            setup.title,
            s.duration_s,
            s.steps,
            s.decisions
        ))?;
        out.line(&format!(
            "closest approach {:.0} ft at t = {:.2} s",
            s.min_range_ft, s.min_range_time_s
        ))?;
        for (name, side, id) in [
            ("attacker", &s.attacker, &ids[0]),
            ("target", &s.target, &ids[1]),
        ] {
            out.line(&format!(
                "{name:<8} {id:<6} offensive {:>8.4} s, weapons {:.4} / {:.4} / {:.4} s, first weapon {}, final {:.0} ft, Mach {:.2}",
                side.offensive_time_s,
                side.weapon_time_s[0],
                side.weapon_time_s[1],
                side.weapon_time_s[2],
                side.first_weapon_time_s.map_or("never".to_string(), |t| format!("at {t:.2} s")),
                side.final_altitude_ft,
                side.final_mach
            ))?;
        }
        if let Some(p) = &a.csv {
            out.line(&format!("time history: {} ({rows} rows)", p.display()))?;
        }
        if let Some(p) = &a.acmi {
            out.line(&format!("Tacview replay: {}", p.display()))?;
        }
        out.finish()?;
    }
    match run.outcome {
        Ok(RunEnd::Completed) => Ok(()),
        Ok(RunEnd::Stopped { t_s }) if interrupted => Err(CliError::Interrupted(format!(
            "at t = {t_s:.2} s ({} samples written)",
            run.samples
        ))),
        Ok(RunEnd::Stopped { t_s }) => Err(CliError::Interrupted(format!(
            "at t = {t_s:.2} s: an output could not be written"
        ))),
        Err(e) => Err(CliError::run_failed_keeping(
            crate::error::RunError::Combat(Box::new(e)),
            run.samples,
            "samples",
        )),
    }
}
