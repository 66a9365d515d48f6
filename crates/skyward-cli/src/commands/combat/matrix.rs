//! `skyward combat matrix`.

use std::path::PathBuf;

use clap::Args;
use skyward_studies::seed002::matrix::{run_matrix, Geometry, MatrixCell, ENERGIES};

use crate::args::finite_f64;
use crate::commands::common::paths::prepare_output_dir;
use crate::error::CliError;
use crate::output::{print_json, Stdout};
use crate::writers::{write_svg, LineChart, SeriesStyle};

/// `skyward combat matrix`.
#[derive(Debug, Args)]
pub struct MatrixArgs {
    /// Aircraft A (the attacker of every cell): a bundled name (`f4e`, `generic-fighter`) or
    /// a file.
    #[arg(long)]
    aircraft: String,
    /// Aircraft B.
    #[arg(long)]
    versus: String,
    /// Weight of both aircraft, lb (5,000…200,000).
    #[arg(long = "weight-lb", default_value_t = 40870.0, value_parser = finite_f64)]
    weight_lb: f64,
    /// Write the chart (offensive-time share per geometry and energy) into this directory.
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
    /// The cells as JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &MatrixArgs) -> Result<(), CliError> {
    crate::ranges::COMBAT_WEIGHT_LB.check(a.weight_lb)?;
    if let Some(dir) = &a.svg {
        prepare_output_dir("--svg", dir)?;
    }
    let cells = run_matrix(
        &a.aircraft,
        &a.versus,
        [a.weight_lb; 2],
        std::path::Path::new("."),
    )?;
    if let Some(dir) = &a.svg {
        write_chart(dir, &a.aircraft, &a.versus, &cells)?;
    }
    if a.json {
        return print_json(&cells);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "{} (A) vs {} (B), {} lb each, {} s per engagement, nominal tactics (no randomisation)",
        a.aircraft,
        a.versus,
        a.weight_lb,
        skyward_studies::seed002::matrix::MATRIX_DURATION_S
    ))?;
    out.line("geometry   energy  A offensive s  B offensive s  A share  A first weapon s  B first weapon s  note")?;
    let opt = |x: Option<f64>| x.map_or("-".to_string(), |t| format!("{t:.2}"));
    for c in &cells {
        out.line(&format!(
            "{:<10} {:<6} {:>14.4} {:>14.4} {:>8} {:>17} {:>17}  {}",
            c.geometry.name(),
            c.energy,
            c.a_offensive_time_s,
            c.b_offensive_time_s,
            c.a_offensive_share
                .map_or("-".to_string(), |s| format!("{:.1} %", 100.0 * s)),
            opt(c.a_first_weapon_time_s),
            opt(c.b_first_weapon_time_s),
            c.stopped.as_deref().unwrap_or("")
        ))?;
    }
    if let Some(dir) = &a.svg {
        out.line(&format!("chart: {}", dir.join("matrix.svg").display()))?;
    }
    out.finish()
}

/// The offensive-time share of A per geometry (1 offensive … 4 head-on), one series per energy.
fn write_chart(
    dir: &std::path::Path,
    a: &str,
    b: &str,
    cells: &[MatrixCell],
) -> Result<(), CliError> {
    let mut chart = LineChart::new(
        &format!("{a} vs {b}: A's share of the offensive time (1 offensive, 2 defensive, 3 neutral, 4 head-on)"),
        "initial geometry",
        "A offensive time / (A + B), %",
    );
    chart.y_range = Some((0.0, 100.0));
    chart.x_range = Some((0.5, 4.5));
    for (k, e) in ENERGIES.iter().enumerate() {
        let points = Geometry::ALL
            .iter()
            .enumerate()
            .filter_map(|(g, geo)| {
                cells
                    .iter()
                    .find(|c| c.geometry == *geo && c.energy == e.name)
                    .and_then(|c| c.a_offensive_share)
                    .map(|s| ((g + 1) as f64, 100.0 * s))
            })
            .collect();
        chart = chart.with_series(
            &format!("{} energy ({:.0} ft, M {})", e.name, e.altitude_ft, e.mach),
            points,
            SeriesStyle::Points { color: k },
        );
    }
    write_svg(&chart, &dir.join("matrix.svg"))
}
