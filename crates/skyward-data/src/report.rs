//! The all-at-once validation report: every physical problem of a data file, collected in
//! one pass and reported together (style §5).
//!
//! A schema type implements [`Validate`]; its `validate` pushes problems into a
//! [`ValidationReport`] through the check helpers ([`ValidationReport::positive`],
//! [`ValidationReport::strictly_increasing`], …). Helpers never stop at the first problem.
//! Nested structs validate under a field prefix with [`ValidationReport::nested`] or
//! [`ValidationReport::check`], so a problem deep in the file is named by its full dotted
//! path, e.g. `aero.lift.alpha_deg[3]`.

use std::fmt;

use crate::error::DataError;
use crate::format::num;

/// One physical problem in a data file: which field, what was expected, what was found.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Full dotted path of the field, e.g. `geometry.wing_area_ft2` or `aero.lift.cl[3]`.
    pub field: String,
    /// What a valid value looks like, e.g. `a positive number`.
    pub expected: String,
    /// What the file holds, e.g. `-160`.
    pub found: String,
    /// 1-based `(line, column)` of the field in the file, when it could be located
    /// ([`crate::load::parse_toml`] fills it in; `None` for reports built by hand).
    pub location: Option<(usize, usize)>,
}

impl Problem {
    /// Render the problem as one line: `file:line:column: field 'f': expected E, found F`.
    /// Without a location the line/column part is left out (`file: field 'f': …`).
    pub fn render(&self, file: &str) -> String {
        match self.location {
            Some((line, column)) => format!("{file}:{line}:{column}: {self}"),
            None => format!("{file}: {self}"),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "field '{}': expected {}, found {}",
            self.field, self.expected, self.found
        )
    }
}

/// A closed physical range with its unit, stated once and used by validation and docs
/// (`Range::new(100.0, 45_000.0, "ft")` → "a value in [100, 45000] ft").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Unit as written in the file (`"ft"`, `"kt"`, `""` for dimensionless).
    pub unit: &'static str,
}

impl Range {
    /// The range `[min, max]` in `unit`.
    pub const fn new(min: f64, max: f64, unit: &'static str) -> Self {
        Self { min, max, unit }
    }

    /// `true` when `value` lies in `[min, max]` (NaN never does).
    pub fn contains(&self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", num(self.min), num(self.max))?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// Every problem found while validating one file, in the order the checks ran.
///
/// The report also carries the current field prefix used by [`ValidationReport::nested`];
/// field names given to the check helpers are relative to it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ValidationReport {
    problems: Vec<Problem>,
    prefix: Vec<String>,
}

/// Join a prefix and a field: `a` + `b` → `a.b`, `a` + `[3]` → `a[3]`, `` + `b` → `b`.
fn join_path(prefix: &str, field: &str) -> String {
    if prefix.is_empty() {
        field.to_owned()
    } else if field.is_empty() {
        prefix.to_owned()
    } else if field.starts_with('[') {
        format!("{prefix}{field}")
    } else {
        format!("{prefix}.{field}")
    }
}

impl ValidationReport {
    /// An empty report with no prefix.
    pub fn new() -> Self {
        Self::default()
    }

    /// The current field prefix as a dotted path (empty at the top level).
    pub fn prefix(&self) -> String {
        self.prefix
            .iter()
            .fold(String::new(), |path, segment| join_path(&path, segment))
    }

    /// Full dotted path of `field` under the current prefix.
    pub fn path(&self, field: &str) -> String {
        join_path(&self.prefix(), field)
    }

    /// Record a problem with `field` relative to the current prefix.
    pub fn push(&mut self, field: &str, expected: impl Into<String>, found: impl Into<String>) {
        let field = self.path(field);
        self.problems.push(Problem {
            field,
            expected: expected.into(),
            found: found.into(),
            location: None,
        });
    }

    /// Run `f` with `segment` appended to the field prefix (`"aero"`, or `"[2]"` for an
    /// array element), then restore the prefix.
    pub fn nested<R>(&mut self, segment: &str, f: impl FnOnce(&mut Self) -> R) -> R {
        self.prefix.push(segment.to_owned());
        let result = f(self);
        self.prefix.pop();
        result
    }

    /// Validate a nested value under `segment`: shorthand for
    /// `self.nested(segment, |r| value.validate(r))`.
    pub fn check<V: Validate + ?Sized>(&mut self, segment: &str, value: &V) {
        self.nested(segment, |r| value.validate(r));
    }

    /// `true` when no problem was found.
    pub fn is_empty(&self) -> bool {
        self.problems.is_empty()
    }

    /// Number of problems found.
    pub fn len(&self) -> usize {
        self.problems.len()
    }

    /// The problems, in the order the checks ran.
    pub fn problems(&self) -> &[Problem] {
        &self.problems
    }

    /// Mutable access to the problems (used to attach file locations after validation).
    pub fn problems_mut(&mut self) -> &mut [Problem] {
        &mut self.problems
    }

    /// `Ok(())` when empty, else [`DataError::Invalid`] naming `file`.
    pub fn into_result(self, file: &str) -> Result<(), DataError> {
        if self.is_empty() {
            Ok(())
        } else {
            Err(DataError::Invalid {
                file: file.to_owned(),
                report: self,
            })
        }
    }

    /// Render every problem, one per line, each prefixed with `file` (and its line and
    /// column when known).
    pub fn render(&self, file: &str) -> String {
        self.problems
            .iter()
            .map(|p| p.render(file))
            .collect::<Vec<_>>()
            .join("\n")
    }

    // ---- check helpers: each pushes at most one problem and returns nothing ----

    /// `value` must be finite and strictly greater than zero (masses, areas, lengths).
    pub fn positive(&mut self, field: &str, value: f64) {
        if !(value.is_finite() && value > 0.0) {
            self.push(field, "a positive finite number", num(value));
        }
    }

    /// `value` must be finite and zero or greater.
    pub fn non_negative(&mut self, field: &str, value: f64) {
        if !(value.is_finite() && value >= 0.0) {
            self.push(field, "a non-negative finite number", num(value));
        }
    }

    /// `value` must be finite (not NaN nor ±infinity).
    pub fn finite(&mut self, field: &str, value: f64) {
        if !value.is_finite() {
            self.push(field, "a finite number", num(value));
        }
    }

    /// Every element of `values` must be finite; reports the first offender as `field[i]`.
    pub fn all_finite(&mut self, field: &str, values: &[f64]) {
        if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            self.push(&format!("{field}[{i}]"), "a finite number", num(*v));
        }
    }

    /// `value` must lie in the closed interval `[min, max]` (NaN is out of range).
    pub fn in_range(&mut self, field: &str, value: f64, min: f64, max: f64) {
        if !(value >= min && value <= max) {
            self.push(
                field,
                format!("a value in [{}, {}]", num(min), num(max)),
                num(value),
            );
        }
    }

    /// `value` must lie in the physical `range`; the message states the range and its unit.
    pub fn within(&mut self, field: &str, value: f64, range: &Range) {
        if !range.contains(value) {
            self.push(field, format!("a value in {range}"), num(value));
        }
    }

    /// `values` (a table axis) must be finite and strictly increasing. Reports the first
    /// offending index only: `field[3]: expected values increasing, found 4 after 5`.
    pub fn strictly_increasing(&mut self, field: &str, values: &[f64]) {
        if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            self.push(&format!("{field}[{i}]"), "a finite number", num(*v));
            return;
        }
        if let Some(i) = (1..values.len()).find(|&i| values[i] <= values[i - 1]) {
            self.push(
                &format!("{field}[{i}]"),
                "values increasing",
                format!("{} after {}", num(values[i]), num(values[i - 1])),
            );
        }
    }

    /// A list must hold `expected_len` entries, one per `what` (e.g. `"alpha_deg point"`).
    pub fn len_matches(&mut self, field: &str, found_len: usize, expected_len: usize, what: &str) {
        if found_len != expected_len {
            self.push(
                field,
                format!("{expected_len} values (one per {what})"),
                format!("{found_len} values"),
            );
        }
    }

    /// `at_least` entries are required (tables need two breakpoints to interpolate).
    pub fn min_len(&mut self, field: &str, found_len: usize, at_least: usize) {
        if found_len < at_least {
            self.push(
                field,
                format!("at least {at_least} values"),
                format!("{found_len} values"),
            );
        }
    }

    /// At most `at_most` entries are allowed.
    pub fn max_len(&mut self, field: &str, found_len: usize, at_most: usize) {
        if found_len > at_most {
            self.push(
                field,
                format!("at most {at_most} values"),
                format!("{found_len} values"),
            );
        }
    }

    /// A 2-D table stored as rows (one row per x breakpoint, `ny` values each) must have
    /// `nx` rows of `ny` values. Reports the row count, then the first row of wrong length
    /// (`field[i]`), so one bad table gives at most one problem.
    pub fn table_shape_2d<R: AsRef<[f64]>>(
        &mut self,
        field: &str,
        nx: usize,
        ny: usize,
        rows: &[R],
    ) {
        if rows.len() != nx {
            self.push(
                field,
                format!("{nx} rows (one per x breakpoint)"),
                format!("{} rows", rows.len()),
            );
        } else if let Some((i, row)) = rows
            .iter()
            .enumerate()
            .find(|(_, row)| row.as_ref().len() != ny)
        {
            self.push(
                &format!("{field}[{i}]"),
                format!("{ny} values (one per y breakpoint)"),
                format!("{} values", row.as_ref().len()),
            );
        }
    }
}

impl fmt::Display for ValidationReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

/// Physical validation of a deserialized schema value.
///
/// Implementations push every problem they find into `report` (never stop early), naming
/// fields relative to the report's current prefix, and delegate to nested values with
/// [`ValidationReport::check`].
pub trait Validate {
    /// Check `self`, pushing each problem into `report`.
    fn validate(&self, report: &mut ValidationReport);
}

impl<T: Validate> Validate for [T] {
    /// Validate each element under `[i]`.
    fn validate(&self, report: &mut ValidationReport) {
        for (i, item) in self.iter().enumerate() {
            report.check(&format!("[{i}]"), item);
        }
    }
}

impl<T: Validate> Validate for Vec<T> {
    fn validate(&self, report: &mut ValidationReport) {
        self.as_slice().validate(report);
    }
}

impl<T: Validate> Validate for Option<T> {
    /// `None` is valid; `Some(v)` validates `v` under the same prefix.
    fn validate(&self, report: &mut ValidationReport) {
        if let Some(v) = self {
            v.validate(report);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short_and_never_minus_zero() {
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(1e308), "1e308");
        assert_eq!(num(-2.5e-9), "-2.5e-9");
        assert_eq!(num(45_000.0), "45000");
        assert_eq!(num(0.001), "0.001");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::NEG_INFINITY), "-inf");
        let mut r = ValidationReport::new();
        r.within("cas_kt", -300.0, &Range::new(60.0, 450.0, "kt"));
        r.within("mach", 1e300, &Range::new(0.1, 0.95, ""));
        r.within("ok", 450.0, &Range::new(60.0, 450.0, "kt"));
        assert_eq!(
            r.to_string(),
            "field 'cas_kt': expected a value in [60, 450] kt, found -300\n\
             field 'mach': expected a value in [0.1, 0.95], found 1e300"
        );
    }

    #[test]
    fn strictly_increasing_reports_first_offender() {
        let mut r = ValidationReport::new();
        r.nested("aero", |r| {
            r.nested("lift", |r| {
                r.strictly_increasing("alpha_deg", &[0.0, 2.0, 5.0, 4.0, 3.0]);
            })
        });
        assert_eq!(r.len(), 1);
        let p = &r.problems()[0];
        assert_eq!(p.field, "aero.lift.alpha_deg[3]");
        assert_eq!(
            p.to_string(),
            "field 'aero.lift.alpha_deg[3]': expected values increasing, found 4 after 5"
        );
    }

    #[test]
    fn equal_neighbours_are_not_increasing() {
        let mut r = ValidationReport::new();
        r.strictly_increasing("x", &[1.0, 1.0]);
        assert_eq!(r.problems()[0].field, "x[1]");
    }

    #[test]
    fn nan_axis_is_reported_as_not_finite() {
        let mut r = ValidationReport::new();
        r.strictly_increasing("x", &[1.0, f64::NAN, 3.0]);
        assert_eq!(r.problems()[0].field, "x[1]");
        assert_eq!(r.problems()[0].expected, "a finite number");
    }

    #[test]
    fn helpers_collect_every_problem() {
        let mut r = ValidationReport::new();
        r.positive("a", -1.0);
        r.positive("b", 0.0);
        r.positive("c", f64::NAN);
        r.positive("ok", 1.0);
        r.non_negative("d", -0.5);
        r.non_negative("ok0", 0.0);
        r.finite("e", f64::INFINITY);
        r.in_range("f", 2.0, 0.0, 1.0);
        r.in_range("ok1", 1.0, 0.0, 1.0);
        r.len_matches("g", 3, 4, "x point");
        r.min_len("h", 1, 2);
        r.all_finite("i", &[0.0, f64::NAN]);
        let fields: Vec<_> = r.problems().iter().map(|p| p.field.as_str()).collect();
        assert_eq!(fields, ["a", "b", "c", "d", "e", "f", "g", "h", "i[1]"]);
        assert_eq!(r.problems()[6].expected, "4 values (one per x point)");
        assert_eq!(r.problems()[6].found, "3 values");
    }

    #[test]
    fn table_shape_2d_rows_then_columns() {
        let mut r = ValidationReport::new();
        r.table_shape_2d("t", 2, 3, &[vec![0.0; 3]]);
        r.table_shape_2d("u", 2, 3, &[vec![0.0; 3], vec![0.0; 2]]);
        r.table_shape_2d("ok", 2, 3, &[vec![0.0; 3], vec![0.0; 3]]);
        assert_eq!(r.len(), 2);
        assert_eq!(r.problems()[0].field, "t");
        assert_eq!(r.problems()[1].field, "u[1]");
    }

    #[test]
    fn into_result_and_render() {
        assert!(ValidationReport::new().into_result("f.toml").is_ok());
        let mut r = ValidationReport::new();
        r.positive("geometry.wing_area_ft2", -3.0);
        r.problems_mut()[0].location = Some((4, 17));
        r.positive("mass.weight_lb", 0.0);
        let text = r.render("f.toml");
        assert_eq!(
            text,
            "f.toml:4:17: field 'geometry.wing_area_ft2': expected a positive finite number, found -3\n\
             f.toml: field 'mass.weight_lb': expected a positive finite number, found 0"
        );
        assert!(matches!(
            r.into_result("f.toml"),
            Err(DataError::Invalid { .. })
        ));
    }

    #[test]
    fn prefix_is_restored_and_indices_join_without_dot() {
        let mut r = ValidationReport::new();
        r.nested("engines", |r| {
            r.nested("[1]", |r| r.positive("thrust_lbf", -1.0))
        });
        r.positive("top", -1.0);
        assert_eq!(r.problems()[0].field, "engines[1].thrust_lbf");
        assert_eq!(r.problems()[1].field, "top");
        assert_eq!(r.prefix(), "");
    }
}
