//! The energy-maneuverability charts of `perf envelope` and `demo` (issue 10 item 5): P_s
//! contours on Mach × pressure altitude, the sustained envelope per load factor, and the
//! turn-rate-vs-Mach doghouse with Cases 1–3 overlaid. Isolines come from the `contour` crate
//! ([`crate::writers::contour`]), cut where the point is not attainable; every limit line is
//! labelled on the chart, so the SVG reads without the CSV.
//!
//! Styles: in the maps P_s > 0 blue, P_s < 0 orange, P_s = 0 (the sustained boundary) red; in
//! the envelope and doghouse charts Case 1 dotted, Case 2 dashed, Case 3 solid (envelope: one
//! colour per load factor; doghouse: one colour per Case); limits grey.

use std::path::Path;

use skyward_aircraft::PerformanceLimits;
use skyward_core::units::{M_PER_FT, PA_PER_PSF};
use skyward_perf::doghouse::Doghouse;
use skyward_perf::envelope::SustainedEnvelope;
use skyward_perf::grid::PsGrid;
use skyward_perf::{Case, FlightPoint};

use crate::error::{CliError, RunError};
use crate::writers::contour::{isolines, GridField, Isoline};
use crate::writers::{invalid_output, LegendCorner, LineChart, SeriesStyle, TextLabel};

/// Spacing of the P_s isolines, ft/s.
pub const PS_LEVEL_STEP_FPS: f64 = 200.0;
/// Palette index of limit lines (grey).
const GREY: usize = 7;

/// A Case as shown in legends.
pub fn case_label(case: Case) -> &'static str {
    match case {
        Case::Traditional => "Case 1 (traditional eqs)",
        Case::Complete => "Case 2 (no vectoring)",
        Case::Vectored => "Case 3 (optimum nozzle)",
    }
}

/// The line style of a Case in the overlaid charts.
fn case_style(case: Case, color: usize) -> SeriesStyle {
    match case {
        Case::Traditional => SeriesStyle::Dotted { color },
        Case::Complete => SeriesStyle::Dashed { color },
        Case::Vectored => SeriesStyle::Solid { color },
    }
}

/// A chart that cannot be built is an output error of its file.
fn chart_error(path: &Path) -> impl Fn(String) -> CliError + '_ {
    move |message| invalid_output(path, message)
}

/// The Mach at which q reaches q_max at pressure altitude `altitude_m` (q = 0.7·p·M²).
fn qbar_limit_mach(limits: &PerformanceLimits, altitude_m: f64) -> Result<f64, CliError> {
    let at_mach_1 = FlightPoint::new(1.0, altitude_m).map_err(RunError::Perf)?;
    Ok((limits.qbar_max_pa / at_mach_1.qbar_pa).sqrt())
}

/// The q-limit and Mach-limit lines over the grid's altitudes, with their labels.
fn add_limit_lines(
    chart: &mut LineChart,
    grid: &PsGrid,
    limits: &PerformanceLimits,
) -> Result<(), CliError> {
    let (mach, alt) = (grid.spec.mach, grid.spec.pressure_altitude_m);
    let mut q_line = Vec::new();
    for h_m in alt.values() {
        let m = qbar_limit_mach(limits, h_m)?;
        q_line.push(if m <= mach.max {
            (m, h_m / M_PER_FT)
        } else {
            (f64::NAN, f64::NAN)
        });
    }
    if let Some(&(m, h)) = q_line.iter().find(|p| p.0.is_finite()) {
        chart.labels.push(TextLabel {
            x: m + 0.02 * (mach.max - mach.min),
            y: h + 0.03 * (alt.max - alt.min) / M_PER_FT,
            text: format!("q limit {:.0} lb/ft²", limits.qbar_max_pa / PA_PER_PSF),
            color: GREY,
        });
    }
    *chart = std::mem::replace(chart, LineChart::new("", "", "")).with_series(
        "q limit",
        q_line,
        SeriesStyle::Dashed { color: GREY },
    );
    if limits.mach_max <= mach.max {
        let (lo, hi) = (alt.min / M_PER_FT, alt.max / M_PER_FT);
        *chart = std::mem::replace(chart, LineChart::new("", "", "")).with_series(
            "Mach limit",
            vec![(limits.mach_max, lo), (limits.mach_max, hi)],
            SeriesStyle::Solid { color: GREY },
        );
        chart.labels.push(TextLabel {
            x: limits.mach_max - 0.12 * (mach.max - mach.min),
            y: lo + 0.04 * (hi - lo),
            text: format!("M {} limit", limits.mach_max),
            color: GREY,
        });
    }
    Ok(())
}

/// P_s levels every [`PS_LEVEL_STEP_FPS`] over the finite values of `field_fps` where `keep`.
fn ps_levels(field_fps: &[f64], keep: &[bool]) -> Vec<f64> {
    let (lo, hi) = field_fps
        .iter()
        .zip(keep)
        .filter(|(v, k)| **k && v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (v, _)| {
            (lo.min(*v), hi.max(*v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let first = (lo / PS_LEVEL_STEP_FPS).ceil() as i64;
    let last = (hi / PS_LEVEL_STEP_FPS).floor() as i64;
    (first..=last)
        .map(|k| k as f64 * PS_LEVEL_STEP_FPS)
        .collect()
}

/// An isoline's value as printed on the chart, ft/s, with a true minus sign.
fn level_text(level_fps: f64) -> String {
    let text = format!("{:.0}", level_fps.abs());
    if level_fps < 0.0 {
        format!("−{text}")
    } else {
        text
    }
}

/// Add P_s isolines (levels in ft/s) to `chart`, with a value label on each.
fn add_ps_isolines(chart: &mut LineChart, lines: &[Isoline], zero_label: &str) {
    let mut legend_pos = false;
    let mut legend_neg = false;
    for line in lines {
        if line.pieces.is_empty() {
            continue;
        }
        let (style, label, color) = if line.level == 0.0 {
            (SeriesStyle::Solid { color: 3 }, zero_label.to_string(), 3)
        } else if line.level > 0.0 {
            let l = if legend_pos {
                ""
            } else {
                "P_s > 0 isolines (ft/s)"
            };
            legend_pos = true;
            (SeriesStyle::Thin { color: 0 }, l.to_string(), 0)
        } else {
            let l = if legend_neg {
                ""
            } else {
                "P_s < 0 isolines (ft/s)"
            };
            legend_neg = true;
            (SeriesStyle::Thin { color: 1 }, l.to_string(), 1)
        };
        for (x, y) in line.label_points(12) {
            chart.labels.push(TextLabel {
                x,
                y,
                text: level_text(line.level),
                color,
            });
        }
        chart.series.push(crate::writers::svg::Series {
            label,
            points: line.points_with_breaks(),
            style,
        });
    }
}

/// The P_s map of load factor `load` and Case `case` (indices into the grid's spec): P_s
/// isolines every 200 ft/s where the point is attainable, the lift limit at n g, the q and Mach
/// limits.
///
/// # Errors
/// A contouring failure (an output error naming `path`) or an atmosphere error.
pub fn ps_map_chart(
    path: &Path,
    title: &str,
    grid: &PsGrid,
    load: usize,
    case: usize,
    limits: &PerformanceLimits,
) -> Result<LineChart, CliError> {
    let spec = &grid.spec;
    let n = spec.load_factors[load];
    let field_fps: Vec<f64> = grid
        .field(load, case)
        .iter()
        .map(|v| v / M_PER_FT)
        .collect();
    let keep = grid.attainable(load, case);
    let field = GridField {
        values: &field_fps,
        columns: spec.mach.count,
        rows: spec.pressure_altitude_m.count,
        x_min: spec.mach.min,
        x_step: spec.mach.step(),
        y_min: spec.pressure_altitude_m.min / M_PER_FT,
        y_step: spec.pressure_altitude_m.step() / M_PER_FT,
        keep: Some(&keep),
    };
    let mut chart = LineChart::new(title, "Mach number", "pressure altitude (ft)");
    chart.x_range = Some((spec.mach.min, spec.mach.max));
    chart.y_range = Some((field.y_min, spec.pressure_altitude_m.max / M_PER_FT));
    let lines = isolines(&field, &ps_levels(&field_fps, &keep)).map_err(chart_error(path))?;
    add_ps_isolines(&mut chart, &lines, "P_s = 0: sustained envelope");
    // The lift limit: the isoline n_lift = n of the lift-limit field.
    let lift = grid.lift_limit_field(case);
    let lift_line = isolines(
        &GridField {
            values: &lift,
            keep: None,
            ..field
        },
        &[n],
    )
    .map_err(chart_error(path))?;
    for line in &lift_line {
        if let Some((x, y)) = line.label_point() {
            chart.labels.push(TextLabel {
                x: x + 0.01 * (spec.mach.max - spec.mach.min),
                y,
                text: format!("C_Lmax at {n} g"),
                color: 4,
            });
        }
        chart = chart.with_series(
            &format!("lift limit (C_Lmax) at {n} g"),
            line.points_with_breaks(),
            SeriesStyle::Dashed { color: 4 },
        );
    }
    add_limit_lines(&mut chart, grid, limits)?;
    chart.legend = LegendCorner::UpperRight;
    Ok(chart)
}

/// The outline of a sustained envelope: low ends upwards, then high ends downwards, in
/// (Mach, ft); empty where nothing is sustained. Where the envelope reaches the grid's top
/// the two sides are not joined (the top row is the grid's end, not a ceiling).
fn envelope_outline(env: &SustainedEnvelope) -> Vec<(f64, f64)> {
    let rows: Vec<_> = env
        .rows
        .iter()
        .filter(|r| !r.intervals.is_empty())
        .collect();
    let mut out: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.intervals[0].low.mach, r.pressure_altitude_m / M_PER_FT))
        .collect();
    let top_row = env.rows.last().map(|r| r.pressure_altitude_m);
    if rows.last().map(|r| r.pressure_altitude_m) == top_row {
        out.push((f64::NAN, f64::NAN));
    }
    out.extend(rows.iter().rev().map(|r| {
        let last = r.intervals[r.intervals.len() - 1];
        (last.high.mach, r.pressure_altitude_m / M_PER_FT)
    }));
    out
}

/// The sustained envelopes (P_s ≥ 0 and attainable) of every load factor (colour) and Case
/// (line style), with the q and Mach limits.
///
/// # Errors
/// An atmosphere error (run failure).
pub fn envelope_chart(
    title: &str,
    grid: &PsGrid,
    envelopes: &[SustainedEnvelope],
    limits: &PerformanceLimits,
) -> Result<LineChart, CliError> {
    let spec = &grid.spec;
    let mut chart = LineChart::new(title, "Mach number", "pressure altitude (ft)");
    chart.x_range = Some((spec.mach.min, spec.mach.max));
    chart.y_range = Some((
        spec.pressure_altitude_m.min / M_PER_FT,
        spec.pressure_altitude_m.max / M_PER_FT,
    ));
    for env in envelopes {
        let load = spec
            .load_factors
            .iter()
            .position(|n| *n == env.load_factor)
            .unwrap_or(0);
        let outline = envelope_outline(env);
        if outline.is_empty() {
            continue;
        }
        if env.case == *spec.cases.last().unwrap_or(&Case::Vectored) {
            // On the low-speed boundary, half-way up, with what bounds the envelope there
            // and at the high-speed end of the same row.
            let rows: Vec<_> = env
                .rows
                .iter()
                .filter(|r| !r.intervals.is_empty())
                .collect();
            let row = rows[rows.len() / 2];
            let (low, high) = (
                row.intervals[0].low,
                row.intervals[row.intervals.len() - 1].high,
            );
            let name = |b: skyward_perf::envelope::Boundary| {
                b.limited_by.map_or("grid end", |c| c.as_str())
            };
            chart.labels.push(TextLabel {
                x: low.mach,
                y: row.pressure_altitude_m / M_PER_FT,
                text: format!("{} g: {} / {}", env.load_factor, name(low), name(high)),
                color: load,
            });
        }
        // A short legend: one entry per load factor (its Case-3 line) and, on the first load
        // factor only, one per line style.
        let label = match (load, env.case) {
            (_, Case::Vectored) if load > 0 => format!("{} g", env.load_factor),
            (0, case) => format!("{} g: {}", env.load_factor, case_label(case)),
            _ => String::new(),
        };
        chart = chart.with_series(&label, outline, case_style(env.case, load));
    }
    add_limit_lines(&mut chart, grid, limits)?;
    Ok(chart)
}

/// The doghouse: turn rate (deg/s) vs Mach at one altitude, Cases 1–3 overlaid (sustained
/// line, lift limit, P_s isolines, corner speed), the structural n_max line and the q limit.
///
/// # Errors
/// A contouring failure (an output error naming `path`).
pub fn doghouse_chart(path: &Path, title: &str, d: &Doghouse) -> Result<LineChart, CliError> {
    let mach = d.spec.mach;
    let rate = d.turn_rate_axis_rad_s;
    let mut chart = LineChart::new(title, "Mach number", "turn rate (deg/s)");
    // Nothing is flown beyond the q limit: end the axis a little past it.
    let x_max = d
        .qbar_limit_mach
        .map_or(mach.max, |m| (m + 0.1 * (m - mach.min)).min(mach.max));
    chart.x_range = Some((mach.min, x_max));
    // Head room above the highest instantaneous turn rate (the field's top is 1.1 × it) for
    // the legend.
    let y_top = 1.45 / 1.1 * rate.max.to_degrees();
    chart.y_range = Some((0.0, y_top));
    let m_q = d.qbar_limit_mach.unwrap_or(f64::INFINITY);
    // Points beyond the q limit or above the chart are left out (no line along the border).
    let cut = |m: f64, v: f64| {
        if m <= m_q && v <= y_top {
            (m, v)
        } else {
            (f64::NAN, f64::NAN)
        }
    };
    // Structure line (common to every Case).
    if let Some(first) = d.cases.first() {
        chart = chart.with_series(
            &format!("structural limit n = {}", d.load_factor_max),
            first
                .points
                .iter()
                .map(|p| cut(p.mach, p.structure_limit_turn_rate_rad_s.to_degrees()))
                .collect(),
            SeriesStyle::Solid { color: GREY },
        );
        if let Some(p) = first.points.iter().rev().find(|p| p.mach <= m_q) {
            chart.labels.push(TextLabel {
                x: p.mach - 0.16 * (mach.max - mach.min),
                y: p.structure_limit_turn_rate_rad_s.to_degrees() + 0.02 * rate.max.to_degrees(),
                text: format!("n = {} (structure)", d.load_factor_max),
                color: GREY,
            });
        }
    }
    if let Some(m) = d.qbar_limit_mach {
        chart = chart.with_series(
            "q limit",
            vec![(m, 0.0), (m, rate.max.to_degrees())],
            SeriesStyle::Dashed { color: GREY },
        );
        chart.labels.push(TextLabel {
            x: m + 0.01 * (mach.max - mach.min),
            y: 0.9 * rate.max.to_degrees(),
            text: "q limit".into(),
            color: GREY,
        });
    }
    for (c, cd) in d.cases.iter().enumerate() {
        let name = case_label(cd.case);
        let color = match cd.case {
            Case::Traditional => 0,
            Case::Complete => 1,
            Case::Vectored => 2,
        };
        // P_s isolines (ft/s) over (Mach, turn rate), cut where not attainable; P_s = 0 is the
        // sustained line drawn below.
        let field_fps: Vec<f64> = cd.ps_field_m_s.iter().map(|v| v / M_PER_FT).collect();
        let field = GridField {
            values: &field_fps,
            columns: mach.count,
            rows: rate.count,
            x_min: mach.min,
            x_step: mach.step(),
            y_min: 0.0,
            y_step: rate.step().to_degrees(),
            keep: Some(&cd.ps_attainable),
        };
        let levels: Vec<f64> = ps_levels(&field_fps, &cd.ps_attainable)
            .into_iter()
            .filter(|l| *l != 0.0)
            .collect();
        let lines = isolines(&field, &levels).map_err(chart_error(path))?;
        let mut first = true;
        for line in &lines {
            if line.pieces.is_empty() {
                continue;
            }
            let pts: Vec<(f64, f64)> = line
                .points_with_breaks()
                .into_iter()
                .map(|(m, r)| cut(m, r))
                .collect();
            if c == d.cases.len() - 1 {
                if let Some((x, y)) = line.label_point() {
                    chart.labels.push(TextLabel {
                        x,
                        y,
                        text: level_text(line.level),
                        color,
                    });
                }
            }
            let label = if first && c == 0 {
                "thin lines: P_s isolines every 200 ft/s (labelled) and lift limit (C_Lmax)"
                    .to_string()
            } else {
                String::new()
            };
            first = false;
            chart.series.push(crate::writers::svg::Series {
                label,
                points: pts,
                style: SeriesStyle::Thin { color },
            });
        }
        let corner_text = cd.corner.map_or(String::new(), |k| {
            format!(
                "; corner ◆ M {:.3}, {:.1} deg/s",
                k.mach,
                k.turn_rate_rad_s.to_degrees()
            )
        });
        chart = chart.with_series(
            &format!("{name}: sustained (P_s = 0){corner_text}"),
            cd.points
                .iter()
                .map(|p| match p.sustained.load_factor {
                    Some(_) => cut(p.mach, p.sustained.turn_rate_rad_s.to_degrees()),
                    None => (f64::NAN, f64::NAN), // not even 1 g sustained
                })
                .collect(),
            case_style(cd.case, color),
        );
        // The lift limit up to just past the corner (beyond it the structure line binds).
        let corner_m = cd.corner.map_or(f64::INFINITY, |k| k.mach);
        if c == 0 {
            if let Some(p) = cd
                .points
                .iter()
                .find(|p| p.mach >= 0.75 * corner_m.min(x_max))
            {
                chart.labels.push(TextLabel {
                    x: p.mach,
                    y: p.lift_limit_turn_rate_rad_s.to_degrees(),
                    text: "lift limit (C_Lmax)".into(),
                    color: GREY,
                });
            }
        }
        chart = chart.with_series(
            "",
            cd.points
                .iter()
                .filter(|p| p.mach <= corner_m + 0.08 * (mach.max - mach.min))
                .map(|p| cut(p.mach, p.lift_limit_turn_rate_rad_s.to_degrees()))
                .collect(),
            SeriesStyle::Thin { color },
        );
        if let Some(k) = cd.corner {
            chart = chart.with_series(
                "",
                vec![(k.mach, k.turn_rate_rad_s.to_degrees())],
                SeriesStyle::Markers { color },
            );
        }
    }
    chart.legend = LegendCorner::UpperRight;
    Ok(chart)
}
