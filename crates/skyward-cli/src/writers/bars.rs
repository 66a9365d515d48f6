//! SVG grouped bar charts with plotters: one group of bars per category (e.g. an initial
//! geometry), one bar per series in each group (e.g. each aircraft), the value printed above
//! each bar, a legend naming the series.
//!
//! Like the line charts ([`super::svg`]) the text is SVG `<text>` in a generic `sans-serif`
//! family and the chart is rendered to a string before one `fs::write`. A non-finite value
//! (a missing outcome) leaves its bar out and prints `–` at its place; a chart with no finite
//! value at all is an error.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::svg::{draw_legend, house_mesh, palette_color, round_tick, SIZE_PX};
use super::{invalid_output, output_error};
use crate::error::CliError;

/// Share of a category's width taken by its bars (the rest separates the groups).
const GROUP_FILL: f64 = 0.8;

/// One series: a bar in every category.
#[derive(Debug, Clone, PartialEq)]
pub struct BarSeries {
    /// Legend text.
    pub label: String,
    /// One value per category, in the chart's y unit (non-finite: no bar).
    pub values: Vec<f64>,
    /// Palette index of the fill colour.
    pub color: usize,
}

/// A grouped bar chart: title, axis labels with units, categories and series.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Caption above the plot.
    pub title: String,
    /// Category-axis description.
    pub x_label: String,
    /// Value-axis description, with unit.
    pub y_label: String,
    /// Category names, left to right.
    pub categories: Vec<String>,
    /// The series, drawn left to right within each group.
    pub series: Vec<BarSeries>,
    /// Fixed value range `(min, max)`; `None` runs from 0 to 35 % above the largest value
    /// (room for the legend above the bars).
    pub y_range: Option<(f64, f64)>,
    /// Decimals of the value printed above each bar.
    pub value_decimals: usize,
}

impl BarChart {
    /// A chart with these categories and no series.
    pub fn new(title: &str, x_label: &str, y_label: &str, categories: Vec<String>) -> Self {
        BarChart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            categories,
            series: Vec::new(),
            y_range: None,
            value_decimals: 1,
        }
    }

    /// Add a series (builder style).
    pub fn with_series(mut self, label: &str, values: Vec<f64>, color: usize) -> Self {
        self.series.push(BarSeries {
            label: label.to_string(),
            values,
            color,
        });
        self
    }

    /// The x extent `[x0, x1]` of bar `s` of category `c` in category units (category `c`
    /// spans `[c, c + 1]`).
    fn bar_span(&self, c: usize, s: usize) -> (f64, f64) {
        let w = GROUP_FILL / self.series.len() as f64;
        let x0 = c as f64 + 0.5 * (1.0 - GROUP_FILL) + s as f64 * w;
        (x0, x0 + w)
    }
}

/// Render `chart` and write it to `path` as SVG.
pub fn write_bar_svg(chart: &BarChart, path: &Path) -> Result<(), CliError> {
    let svg = render_bar_svg(chart).map_err(|message| invalid_output(path, message))?;
    std::fs::write(path, svg).map_err(|e| output_error(path, e))
}

/// Render `chart` to SVG text; the error is a message (no finite value, a series whose length
/// is not the category count, a bad range, or a plotters drawing error).
pub fn render_bar_svg(chart: &BarChart) -> Result<String, String> {
    let n = chart.categories.len();
    if let Some(s) = chart.series.iter().find(|s| s.values.len() != n) {
        return Err(format!(
            "bar chart '{}': series '{}' has {} values for {n} categories",
            chart.title,
            s.label,
            s.values.len()
        ));
    }
    let top = chart
        .series
        .iter()
        .flat_map(|s| s.values.iter().copied())
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    if !top.is_finite() {
        return Err(format!(
            "bar chart '{}' has no finite value to plot",
            chart.title
        ));
    }
    let y_range = match chart.y_range {
        Some((lo, hi)) if lo.is_finite() && hi.is_finite() && lo < hi => (lo, hi),
        Some((lo, hi)) => {
            return Err(format!(
                "y range [{lo}, {hi}] must be finite with min < max"
            ))
        }
        None if top > 0.0 => (0.0, 1.35 * top),
        None => (0.0, 1.0),
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        draw(chart, &root, y_range).map_err(|e| format!("drawing failed: {e}"))?;
        root.present().map_err(|e| format!("drawing failed: {e}"))?;
    }
    Ok(svg)
}

fn draw<DB: DrawingBackend>(
    chart: &BarChart,
    root: &DrawingArea<DB, Shift>,
    (y_lo, y_hi): (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let n = chart.categories.len();
    root.fill(&WHITE)?;
    let mut ctx = ChartBuilder::on(root)
        .caption(&chart.title, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(72)
        .build_cartesian_2d(0.0..n as f64, y_lo..y_hi)?;
    // The category names are drawn below the axis by hand, centred on their groups; the
    // numeric x ticks are blank.
    let y_ticks = |y: &f64| format!("{}", round_tick(*y));
    let mut mesh = ctx.configure_mesh();
    mesh.disable_x_mesh()
        .x_labels(0)
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .y_label_formatter(&y_ticks);
    house_mesh(&mut mesh).draw()?;
    let centred = |size: u32, v: VPos| {
        TextStyle::from(("sans-serif", size).into_font()).pos(Pos::new(HPos::Center, v))
    };
    for (s, series) in chart.series.iter().enumerate() {
        let color = palette_color(series.color);
        let fill = ShapeStyle::from(&color).filled();
        let bars = (0..n).filter_map(|c| {
            let v = series.values[c];
            v.is_finite().then(|| {
                let (x0, x1) = chart.bar_span(c, s);
                Rectangle::new([(x0, y_lo.max(0.0)), (x1, v.min(y_hi))], fill)
            })
        });
        ctx.draw_series(bars)?
            .label(series.label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], fill));
        let values = (0..n).map(|c| {
            let v = series.values[c];
            let (x0, x1) = chart.bar_span(c, s);
            let at = if v.is_finite() {
                v.clamp(y_lo, y_hi)
            } else {
                y_lo.max(0.0)
            };
            let text = if v.is_finite() {
                format!("{:.*}", chart.value_decimals, v)
            } else {
                "–".to_string()
            };
            EmptyElement::at((0.5 * (x0 + x1), at))
                + Text::new(text, (0, -4), centred(12, VPos::Bottom))
        });
        ctx.draw_series(values)?;
    }
    let names = chart.categories.iter().enumerate().map(|(c, name)| {
        EmptyElement::at((c as f64 + 0.5, y_lo))
            + Text::new(name.clone(), (0, 8), centred(14, VPos::Top))
    });
    ctx.draw_series(names)?;
    draw_legend(&mut ctx, SeriesLabelPosition::UpperRight)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::test_dir;

    fn chart() -> BarChart {
        BarChart::new(
            "Offensive time",
            "initial geometry",
            "offensive time, s",
            vec!["offensive".into(), "head-on".into()],
        )
        .with_series("A", vec![80.0, f64::NAN], 0)
        .with_series("B", vec![5.25, 40.0], 1)
    }

    #[test]
    fn bars_values_categories_and_legend_are_drawn() {
        let dir = test_dir("bars");
        let path = dir.join("bars.svg");
        write_bar_svg(&chart(), &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in [
            "Offensive time",
            "initial geometry",
            "offensive time, s",
            "offensive",
            "head-on",
            "80.0",
            "5.2",
            "40.0",
            "–",
            "A",
            "B",
        ] {
            // plotters writes each text on its own line inside <text>.
            assert!(svg.contains(&format!("\n{text}\n")), "{text} missing");
        }
        // Three bars plus two legend samples in the two series colours.
        let rects = |c: &str| svg.matches(&format!("fill=\"{c}\"")).count();
        assert_eq!(rects("#1F77B4"), 2);
        assert_eq!(rects("#FF7F0E"), 3);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn bar_spans_fill_80_percent_of_each_group() {
        let c = chart();
        for (c_s, (lo, hi)) in [
            ((0, 0), (0.1, 0.5)),
            ((0, 1), (0.5, 0.9)),
            ((1, 1), (1.5, 1.9)),
        ] {
            let (x0, x1) = c.bar_span(c_s.0, c_s.1);
            assert!(
                (x0 - lo).abs() < 1e-12 && (x1 - hi).abs() < 1e-12,
                "{c_s:?}"
            );
        }
    }

    #[test]
    fn bad_charts_are_errors() {
        let mut c = chart();
        c.series[1].values.pop();
        assert!(render_bar_svg(&c).unwrap_err().contains("1 values for 2"));
        let empty =
            BarChart::new("e", "x", "y", vec!["a".into()]).with_series("s", vec![f64::NAN], 0);
        assert!(render_bar_svg(&empty)
            .unwrap_err()
            .contains("no finite value"));
        let mut r = chart();
        r.y_range = Some((1.0, 1.0));
        assert!(render_bar_svg(&r).unwrap_err().contains("y range"));
    }
}
