//! `skyward combat matrix`.

use std::path::PathBuf;

use clap::Args;
use skyward_studies::seed002::matrix::{run_matrix, Geometry, MatrixCell, ENERGIES};

use crate::args::finite_f64;
use crate::commands::common::paths::prepare_output_dir;
use crate::error::CliError;
use crate::output::{print_json, Stdout};
use crate::writers::{write_bar_svg, BarChart};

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

/// Grouped bars of the offensive time of A and B per initial geometry, one pair of bars per
/// energy (a missing cell leaves its bar out).
fn write_chart(
    dir: &std::path::Path,
    a: &str,
    b: &str,
    cells: &[MatrixCell],
) -> Result<(), CliError> {
    let mut chart = BarChart::new(
        &format!(
            "{a} (A) vs {b} (B): offensive time per initial geometry, {} s engagements",
            skyward_studies::seed002::matrix::MATRIX_DURATION_S
        ),
        "initial geometry, as A sees it (B ahead, behind, abeam, head-on)",
        "offensive time, s",
        Geometry::ALL.iter().map(|g| g.name().to_string()).collect(),
    );
    // A in blues, B in oranges/browns; the lighter shade of each is the low energy.
    let colors = [[0, 9], [1, 5]];
    for (k, e) in ENERGIES.iter().enumerate() {
        for (side, name) in [a, b].into_iter().enumerate() {
            let values = Geometry::ALL
                .iter()
                .map(|geo| {
                    cells
                        .iter()
                        .find(|c| c.geometry == *geo && c.energy == e.name)
                        .map_or(f64::NAN, |c| {
                            [c.a_offensive_time_s, c.b_offensive_time_s][side]
                        })
                })
                .collect();
            chart = chart.with_series(
                &format!(
                    "{} {name}, {} energy ({:.0} ft, M {})",
                    ["A", "B"][side],
                    e.name,
                    e.altitude_ft,
                    e.mach
                ),
                values,
                colors[side][k],
            );
        }
    }
    write_bar_svg(&chart, &dir.join("matrix.svg"))
}
