//! SVG line charts with plotters (SVG backend only: no system fonts, no `ttf` feature).
//!
//! Text is emitted as SVG `<text>` elements in a generic `sans-serif` family, which every
//! viewer renders with its own fonts; plotters only estimates text widths for layout, so
//! long labels may sit slightly off-centre. Charts render to a string first and are
//! written in one `fs::write`, so a failed render never leaves a half-written file.
//!
//! Points with a non-finite coordinate are skipped, and a line is broken there (no segment
//! is drawn across the gap). A series with no finite point is left out, legend included;
//! a chart with no finite point at all is an error.

use std::path::Path;

use plotters::chart::MeshStyle;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{invalid_output, output_error};
use crate::error::CliError;

/// Chart size in pixels (SVG user units).
pub(crate) const SIZE_PX: (u32, u32) = (960, 600);

/// Tableau 10: distinct, print- and colour-blind-friendlier than primaries.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Palette colour `color` (wrapping around the 10 colours).
pub(crate) fn palette_color(color: usize) -> RGBColor {
    PALETTE[color % PALETTE.len()]
}

/// How a series is drawn; `color` indexes a fixed 10-colour palette (wrapping around).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesStyle {
    /// Continuous line.
    Solid {
        /// Palette index.
        color: usize,
    },
    /// Dashed line (references, limits, nominal runs).
    Dashed {
        /// Palette index.
        color: usize,
    },
    /// Unconnected circles (measurements, published data points).
    Points {
        /// Palette index.
        color: usize,
    },
    /// Dotted line (a third line kind beside solid and dashed, e.g. a third Case).
    Dotted {
        /// Palette index.
        color: usize,
    },
    /// Thin (1 px) continuous line: isolines and other background curves.
    Thin {
        /// Palette index.
        color: usize,
    },
    /// Large filled diamonds (a few marked points, e.g. corner speeds).
    Markers {
        /// Palette index.
        color: usize,
    },
}

impl SeriesStyle {
    fn color(self) -> RGBColor {
        let (SeriesStyle::Solid { color }
        | SeriesStyle::Dashed { color }
        | SeriesStyle::Points { color }
        | SeriesStyle::Dotted { color }
        | SeriesStyle::Thin { color }
        | SeriesStyle::Markers { color }) = self;
        palette_color(color)
    }
}

/// One named curve; coordinates in the chart's axis units (e.g. `(range_nmi, altitude_ft)`).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// `(x, y)` points in drawing order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Line or point style and colour.
    pub style: SeriesStyle,
}

/// A line chart: title, axis labels (with units, e.g. `altitude (ft)`), series and ranges.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Caption above the plot.
    pub title: String,
    /// x-axis description, with unit.
    pub x_label: String,
    /// y-axis description, with unit.
    pub y_label: String,
    /// The curves, drawn in order (later on top).
    pub series: Vec<Series>,
    /// Draw x decreasing to the right (distance-to-go axes: far left, threshold right).
    pub x_reversed: bool,
    /// Fixed x range `(min, max)`; `None` fits the data with a 5 % margin.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range `(min, max)`; `None` fits the data with a 5 % margin.
    pub y_range: Option<(f64, f64)>,
    /// Corner of the legend box (default upper right).
    pub legend: LegendCorner,
    /// Text placed at data coordinates (isoline values, limit names), drawn last.
    pub labels: Vec<TextLabel>,
}

/// A text label near a data point `(x, y)` of the chart: its left end 4 px right of and 7 px
/// above the point, so it does not cover the line it names.
#[derive(Debug, Clone, PartialEq)]
pub struct TextLabel {
    /// x, in the chart's x unit.
    pub x: f64,
    /// y, in the chart's y unit.
    pub y: f64,
    /// The text.
    pub text: String,
    /// Palette index of the text colour.
    pub color: usize,
}

/// Where the legend box goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendCorner {
    /// Upper right (default).
    #[default]
    UpperRight,
    /// Upper left (add the lower corners when a chart needs them).
    UpperLeft,
}

impl LineChart {
    /// A chart with no series, automatic ranges and a normal x axis.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        LineChart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            series: Vec::new(),
            x_reversed: false,
            x_range: None,
            y_range: None,
            legend: LegendCorner::UpperRight,
            labels: Vec::new(),
        }
    }

    /// Add a series (builder style).
    pub fn with_series(mut self, label: &str, points: Vec<(f64, f64)>, style: SeriesStyle) -> Self {
        self.series.push(Series {
            label: label.to_string(),
            points,
            style,
        });
        self
    }
}

/// Render `chart` and write it to `path` as SVG.
pub fn write_svg(chart: &LineChart, path: &Path) -> Result<(), CliError> {
    let svg = render_svg(chart).map_err(|message| invalid_output(path, message))?;
    std::fs::write(path, svg).map_err(|e| output_error(path, e))
}

/// Render `chart` to SVG text; the error is a message (no finite points, bad range, or a
/// plotters drawing error).
pub fn render_svg(chart: &LineChart) -> Result<String, String> {
    let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let all: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().filter(finite).copied())
        .collect();
    if all.is_empty() {
        return Err(format!(
            "chart '{}' has no finite points to plot ({} series)",
            chart.title,
            chart.series.len()
        ));
    }
    let x_range = axis_range(chart.x_range, all.iter().map(|p| p.0), "x")?;
    let y_range = axis_range(chart.y_range, all.iter().map(|p| p.1), "y")?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        draw(chart, &root, x_range, y_range).map_err(|e| format!("drawing failed: {e}"))?;
        root.present().map_err(|e| format!("drawing failed: {e}"))?;
    }
    Ok(svg)
}

/// The axis range: given (checked) or fitted to the data with a 5 % margin each side; a
/// zero-width span is widened to ±1 (or ±5 % of the value) so a flat line still plots.
fn axis_range(
    fixed: Option<(f64, f64)>,
    values: impl Iterator<Item = f64>,
    axis: &str,
) -> Result<(f64, f64), String> {
    if let Some((lo, hi)) = fixed {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!(
                "{axis} range [{lo}, {hi}] must be finite with min < max"
            ));
        }
        return Ok((lo, hi));
    }
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    let span = hi - lo;
    if span > 0.0 {
        Ok((lo - 0.05 * span, hi + 0.05 * span))
    } else {
        let pad = (0.05 * lo.abs()).max(1.0);
        Ok((lo - pad, hi + pad))
    }
}

/// Draw on the backend. A reversed x axis is drawn as −x with tick labels negated back, so
/// plotters' tick placement works unchanged.
fn draw<DB: DrawingBackend>(
    chart: &LineChart,
    root: &DrawingArea<DB, Shift>,
    (x_lo, x_hi): (f64, f64),
    (y_lo, y_hi): (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let sign = if chart.x_reversed { -1.0 } else { 1.0 };
    let (x0, x1) = if chart.x_reversed {
        (-x_hi, -x_lo)
    } else {
        (x_lo, x_hi)
    };
    root.fill(&WHITE)?;
    let mut ctx = ChartBuilder::on(root)
        .caption(&chart.title, ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y_lo..y_hi)?;
    let x_ticks = |x: &f64| format!("{}", round_tick(sign * x));
    let y_ticks = |y: &f64| format!("{}", round_tick(*y));
    let mut mesh = ctx.configure_mesh();
    mesh.x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&x_ticks)
        .y_label_formatter(&y_ticks);
    house_mesh(&mut mesh).draw()?;

    let mut any_label = false;
    for series in &chart.series {
        let color = series.style.color();
        let line = ShapeStyle::from(&color).stroke_width(2);
        let mut labelled = false;
        for segment in finite_segments(&series.points) {
            let pts: Vec<(f64, f64)> = segment.iter().map(|&(x, y)| (sign * x, y)).collect();
            let annotation = match series.style {
                SeriesStyle::Solid { .. } => ctx.draw_series(LineSeries::new(pts, line))?,
                SeriesStyle::Dashed { .. } => {
                    ctx.draw_series(DashedLineSeries::new(pts, 8, 5, line))?
                }
                SeriesStyle::Points { .. } => ctx.draw_series(
                    pts.into_iter()
                        .map(|p| Circle::new(p, 3, ShapeStyle::from(&color).filled())),
                )?,
                SeriesStyle::Dotted { .. } => {
                    ctx.draw_series(DashedLineSeries::new(pts, 2, 4, line))?
                }
                SeriesStyle::Thin { .. } => ctx.draw_series(LineSeries::new(
                    pts,
                    ShapeStyle::from(&color).stroke_width(1),
                ))?,
                SeriesStyle::Markers { .. } => ctx.draw_series(pts.into_iter().map(|p| {
                    EmptyElement::at(p)
                        + Polygon::new(
                            [(0, -7), (7, 0), (0, 7), (-7, 0)],
                            ShapeStyle::from(&color).filled(),
                        )
                }))?,
            };
            if !labelled && !series.label.is_empty() {
                labelled = true;
                any_label = true;
                let anno = annotation.label(series.label.as_str());
                // Legend sample, 20 px wide at the legend entry's (x, y).
                match series.style {
                    SeriesStyle::Solid { .. } => {
                        anno.legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], line))
                    }
                    SeriesStyle::Dashed { .. } => anno.legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new([(0, 0), (7, 0)], line)
                            + PathElement::new([(12, 0), (20, 0)], line)
                    }),
                    SeriesStyle::Points { .. } => anno.legend(move |(x, y)| {
                        Circle::new((x + 10, y), 3, ShapeStyle::from(&color).filled())
                    }),
                    SeriesStyle::Dotted { .. } => anno.legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new([(0, 0), (2, 0)], line)
                            + PathElement::new([(6, 0), (8, 0)], line)
                            + PathElement::new([(12, 0), (14, 0)], line)
                            + PathElement::new([(18, 0), (20, 0)], line)
                    }),
                    SeriesStyle::Thin { .. } => anno.legend(move |(x, y)| {
                        PathElement::new(
                            [(x, y), (x + 20, y)],
                            ShapeStyle::from(&color).stroke_width(1),
                        )
                    }),
                    SeriesStyle::Markers { .. } => anno.legend(move |(x, y)| {
                        EmptyElement::at((x + 10, y))
                            + Polygon::new(
                                [(0, -6), (6, 0), (0, 6), (-6, 0)],
                                ShapeStyle::from(&color).filled(),
                            )
                    }),
                };
            }
        }
    }
    for label in &chart.labels {
        if !(label.x.is_finite() && label.y.is_finite()) {
            continue;
        }
        let color = PALETTE[label.color % PALETTE.len()];
        let style = TextStyle::from(("sans-serif", 13).into_font())
            .color(&color)
            .pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            ));
        // 4 px right of and 7 px above the point, so the text does not sit on the line it
        // names (a minus sign would vanish into it).
        ctx.draw_series(std::iter::once(
            EmptyElement::at((sign * label.x, label.y))
                + Text::new(label.text.clone(), (4, -7), style),
        ))?;
    }
    if any_label {
        draw_legend(
            &mut ctx,
            match chart.legend {
                LegendCorner::UpperRight => SeriesLabelPosition::UpperRight,
                LegendCorner::UpperLeft => SeriesLabelPosition::UpperLeft,
            },
        )?;
    }
    Ok(())
}

/// The mesh style every chart shares: axis-description and tick fonts, grid colours.
pub(crate) fn house_mesh<'m, 'a, 'b, X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB> {
    mesh.axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(200, 200, 200))
}

/// The legend box every chart shares, at `position`.
pub(crate) fn draw_legend<'a, DB: DrawingBackend + 'a>(
    ctx: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    position: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    ctx.configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
}

/// Runs of consecutive finite points, split at every non-finite point.
fn finite_segments(points: &[(f64, f64)]) -> impl Iterator<Item = &[(f64, f64)]> {
    points
        .split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|s| !s.is_empty())
}

/// Tick values like 0.30000000000000004 print as 0.3: round to 12 significant digits, and
/// turn −0 into 0.
pub(crate) fn round_tick(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return 0.0;
    }
    let digits = 12 - v.abs().log10().ceil() as i32;
    let scale = 10f64.powi(digits.clamp(-300, 300));
    (v * scale).round() / scale + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::test_dir;

    fn sample_chart() -> LineChart {
        LineChart::new(
            "Descent <profile> & speed",
            "distance to go (nmi)",
            "altitude (ft)",
        )
        .with_series(
            "flight path",
            (0..=40)
                .map(|i| (i as f64, 1000.0 * i as f64 / 3.0))
                .collect(),
            SeriesStyle::Solid { color: 0 },
        )
        .with_series(
            "3° reference",
            vec![
                (0.0, 0.0),
                (20.0, 6365.0),
                (f64::NAN, 1.0),
                (30.0, 9548.0),
                (40.0, 12730.0),
            ],
            SeriesStyle::Dashed { color: 1 },
        )
        .with_series(
            "published",
            vec![(10.0, 3300.0), (20.0, 6700.0)],
            SeriesStyle::Points { color: 2 },
        )
    }

    #[test]
    fn svg_contains_title_labels_and_series() {
        let dir = test_dir("svg");
        let path = dir.join("descent.svg");
        let mut chart = sample_chart();
        chart.x_reversed = true;
        write_svg(&chart, &path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains("<svg"));
        let texts = text_elements(&text);
        // plotters escapes text in the SVG.
        for label in [
            "Descent &lt;profile&gt; &amp; speed",
            "flight path",
            "3° reference",
            "published",
            "altitude (ft)",
            "distance to go (nmi)",
        ] {
            assert!(
                texts.iter().any(|t| t == label),
                "{label} missing: {texts:?}"
            );
        }
        assert!(!text.contains("NaN"));
        // Reversed axis: tick labels are the positive distances, largest first (left).
        let x40 = texts.iter().position(|t| t == "40").expect("tick 40");
        let x0 = texts.iter().rposition(|t| t == "0").expect("tick 0");
        assert!(x40 < x0);
        assert!(!texts.iter().any(|t| t.starts_with('-')), "{texts:?}");
        // The dashed reference is drawn as a dashed path, split at its NaN point.
        assert!(text.contains("#FF7F0E"), "reference colour missing");
        std::fs::remove_dir_all(dir).unwrap();
    }

    /// Contents of every `<text>` element, trimmed, in document order.
    fn text_elements(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| {
                let body = &t[t.find('>')? + 1..];
                Some(body[..body.find("</text>")?].trim().to_string())
            })
            .collect()
    }

    #[test]
    fn nothing_to_plot_is_an_error_and_writes_nothing() {
        let dir = test_dir("svg-empty");
        let path = dir.join("empty.svg");
        let chart = LineChart::new("t", "x (s)", "y (m)")
            .with_series(
                "nan",
                vec![(f64::NAN, 1.0)],
                SeriesStyle::Solid { color: 0 },
            )
            .with_series("empty", vec![], SeriesStyle::Points { color: 1 });
        let err = write_svg(&chart, &path).unwrap_err();
        assert!(err.to_string().contains("no finite points"), "{err}");
        assert!(!path.exists());
        assert!(write_svg(&LineChart::new("t", "x", "y"), &path).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn flat_single_point_and_fixed_ranges() {
        let chart = LineChart::new("one point", "x", "y").with_series(
            "p",
            vec![(5.0, 5.0)],
            SeriesStyle::Points { color: 12 },
        );
        assert!(render_svg(&chart).unwrap().contains("<svg"));
        let mut bad = chart.clone();
        bad.y_range = Some((1.0, 1.0));
        assert!(render_svg(&bad).unwrap_err().contains("y range"));
        assert_eq!(
            axis_range(None, [2.0, 2.0].into_iter(), "x"),
            Ok((1.0, 3.0))
        );
        assert_eq!(
            axis_range(None, [0.0, 10.0].into_iter(), "x"),
            Ok((-0.5, 10.5))
        );
    }

    #[test]
    fn ticks_are_rounded() {
        assert_eq!(round_tick(0.30000000000000004), 0.3);
        assert_eq!(round_tick(-0.0).to_string(), "0");
        assert_eq!(round_tick(-1250.0), -1250.0);
        assert_eq!(round_tick(1e-9), 1e-9);
    }

    #[test]
    fn segments_split_at_nan() {
        let pts = [
            (0.0, 0.0),
            (1.0, f64::NAN),
            (2.0, 2.0),
            (3.0, 3.0),
            (f64::INFINITY, 0.0),
        ];
        let segs: Vec<_> = finite_segments(&pts).collect();
        assert_eq!(segs, [&pts[0..1], &pts[2..4]]);
    }
}
