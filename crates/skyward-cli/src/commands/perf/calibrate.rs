//! `skyward perf calibrate [--aircraft A] [--write FILE]`: fit a tabular fighter's drag polar
//! on Case 1 of Tables I–IX (the traditional equations), print the fitted parameters before
//! and after and every Case-1 residual side by side, and optionally write the calibrated
//! TOML (the bundled `data/aircraft/f15-stol.toml` is this command's output).

use std::path::PathBuf;

use clap::Args;
use skyward_aircraft::catalog::aircraft_source;
use skyward_aircraft::fighter_tvc::FighterTvcFile;
use skyward_aircraft::parse_toml;
use skyward_perf::{Case, OptimiserSettings};
use skyward_studies::seed001::calibrate::calibrate;
use skyward_studies::seed001::reference::seed_tables;
use skyward_studies::seed001::tables::{compare_entries, ComparisonRow};

use crate::error::{CliError, RunError};
use crate::output::Stdout;

/// `skyward perf calibrate`.
#[derive(Debug, Args)]
pub struct CalibrateArgs {
    /// A `fighter_tvc` aircraft: bundled name or TOML file.
    #[arg(long, default_value = "f15-stol")]
    pub aircraft: String,
    /// Write the calibrated aircraft file here.
    #[arg(long, value_name = "FILE")]
    pub write: Option<PathBuf>,
}

fn seed_error(e: skyward_studies::seed001::Seed001Error) -> CliError {
    RunError::Seed001(Box::new(e)).into()
}

fn case1_rows(file: &FighterTvcFile) -> Result<Vec<ComparisonRow>, CliError> {
    let model = file.to_si().map_err(|e| {
        CliError::bad_argument("--aircraft", format!("its tables do not build: {e}"))
    })?;
    let entries = seed_tables().map_err(seed_error)?;
    compare_entries(
        &model,
        &entries,
        skyward_aircraft::PointPerformance::weight_n(&model),
        OptimiserSettings::default(),
        &[Case::Traditional],
    )
    .map_err(seed_error)
}

/// Run `skyward perf calibrate`.
pub fn run(args: &CalibrateArgs) -> Result<(), CliError> {
    let (file_name, text) = aircraft_source(&args.aircraft)?;
    let header: skyward_aircraft::schema::AircraftId = parse_toml_header(&text, &file_name)?;
    if header.model != skyward_aircraft::fighter_tvc::tabular::MODEL_FORM {
        return Err(CliError::bad_argument(
            "--aircraft",
            format!(
                "\"{}\" is a {} aircraft; calibrate needs a fighter_tvc one (e.g. f15-stol)",
                args.aircraft, header.model
            ),
        ));
    }
    let file: FighterTvcFile = parse_toml(&text, &file_name)?;
    let cal = calibrate(&file).map_err(seed_error)?;
    let before = case1_rows(&file)?;
    let after = case1_rows(&cal.file)?;
    let mut out = Stdout::new();
    out.line(&format!(
        "Case-1 calibration of {} on seed 001 Tables I–IX ({} equations)",
        file.aircraft.name, cal.equations
    ))?;
    out.line("")?;
    out.line(&format!(
        "{:>6} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>8}",
        "Mach", "cd0 was", "cd0 fit", "scale was", "scale fit", "cl4 was", "cl4 fit", "entries"
    ))?;
    for p in &cal.parameters {
        out.line(&format!(
            "{:>6.2} {:>10.5} {:>10.5} {:>10.4} {:>10.4} {:>10.5} {:>10.5} {:>8}",
            p.mach,
            p.cd0_before,
            p.cd0_after,
            p.scale_before,
            p.scale_after,
            p.cl4_before,
            p.cl4_after,
            p.entries
        ))?;
    }
    out.line("")?;
    out.line(&format!(
        "{:<5} {:<7} {:<24} {:>9} {:>9} {:>9} {:>8}",
        "table", "power", "quantity", "seed", "before", "after", "after %"
    ))?;
    let cell = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{v:.2}"));
    for (b, a) in before.iter().zip(&after) {
        let pct = match (a.seed_value, a.value) {
            (Some(s), Some(v)) if s != 0.0 => format!("{:+.1}", 100.0 * (v - s) / s.abs()),
            _ => String::new(),
        };
        out.line(&format!(
            "{:<5} {:<7} {:<24} {:>9} {:>9} {:>9} {:>8}",
            a.table,
            a.power.as_str(),
            a.quantity.key(),
            cell(a.seed_value),
            cell(b.value),
            cell(a.value),
            pct
        ))?;
    }
    if let Some(path) = &args.write {
        let text_out = calibrated_text(&text, &cal.file).map_err(|e| CliError::Output {
            path: path.display().to_string(),
            source: std::io::Error::other(e.to_string()),
        })?;
        std::fs::write(path, text_out).map_err(|source| CliError::Output {
            path: path.display().to_string(),
            source,
        })?;
        out.line("")?;
        out.line(&format!("wrote {}", path.display()))?;
    }
    out.finish()
}

#[derive(serde::Deserialize)]
struct Header {
    aircraft: skyward_aircraft::schema::AircraftId,
}

fn parse_toml_header(
    text: &str,
    file: &str,
) -> Result<skyward_aircraft::schema::AircraftId, CliError> {
    let h: Header = skyward_aircraft::parse_toml_unvalidated(text, file)?;
    Ok(h.aircraft)
}

/// The calibrated file's text: the input text with its `[aero.calibration]` section replaced
/// by the fitted one (comments, layout and every other table kept as they were); the whole
/// file serialised when the input has no such section header.
fn calibrated_text(text: &str, file: &FighterTvcFile) -> Result<String, toml::ser::Error> {
    const HEADER: &str = "[aero.calibration]";
    let section = toml::to_string(&file.aero.calibration)?;
    let Some(start) = text.find(HEADER) else {
        return toml::to_string(file);
    };
    let after = start + HEADER.len();
    let end = text[after..]
        .find("\n[")
        .map_or(text.len(), |i| after + i + 1);
    Ok(format!(
        "{}{HEADER}\n{section}\n{}",
        &text[..start],
        &text[end..]
    ))
}
