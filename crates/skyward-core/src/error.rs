//! Error types of `skyward-core`.
//!
//! Every variant carries the offending value and the allowed range or the position of the
//! problem, so a caller can report it without re-deriving context. Nothing in this crate panics
//! on user input; invalid input is reported through these types.

/// Errors building or evaluating a lookup table ([`crate::table`]).
///
/// Axis numbers are 0-based (`0` = first argument of `eval`); indices are 0-based positions
/// in the axis or value vector. Units are those of the table's axes (SI by convention).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    /// An axis has fewer than the two points linear interpolation needs.
    #[error("axis {axis} has {found} point(s); at least {min} are required")]
    AxisTooShort {
        /// Axis number (0-based).
        axis: usize,
        /// Number of points given.
        found: usize,
        /// Minimum number of points (2).
        min: usize,
    },
    /// An axis is not strictly increasing: `value` at `index` is ≤ `previous` at `index - 1`.
    #[error("axis {axis} is not strictly increasing at index {index}: {value} follows {previous}")]
    AxisNotIncreasing {
        /// Axis number (0-based).
        axis: usize,
        /// Index of the offending breakpoint.
        index: usize,
        /// Breakpoint at `index - 1`.
        previous: f64,
        /// Breakpoint at `index`.
        value: f64,
    },
    /// The number of table values does not match the product of the axis lengths.
    #[error("table has {found} value(s); the axes require {expected}")]
    SizeMismatch {
        /// Number of values the axes require.
        expected: usize,
        /// Number of values given.
        found: usize,
    },
    /// A breakpoint or a table value is NaN or infinite (`axis` is `None` for table values).
    #[error("non-finite number {value} at index {index} of {}", match .axis { Some(a) => format!("axis {a}"), None => "the values".to_string() })]
    NonFinite {
        /// Axis number, or `None` when the offending number is a table value.
        axis: Option<usize>,
        /// Index of the offending number.
        index: usize,
        /// The offending number.
        value: f64,
    },
    /// A query argument is NaN or infinite.
    #[error("query argument {value} on axis {axis} is not finite")]
    NonFiniteQuery {
        /// Axis number (0-based).
        axis: usize,
        /// The offending argument.
        value: f64,
    },
    /// A query argument lies outside the axis and the table's policy is
    /// [`crate::table::OutOfRange::Error`].
    #[error("query argument {value} on axis {axis} is outside the table range {min}…{max}")]
    OutOfRange {
        /// Axis number (0-based).
        axis: usize,
        /// The offending argument.
        value: f64,
        /// First breakpoint of the axis.
        min: f64,
        /// Last breakpoint of the axis.
        max: f64,
    },
}

/// Crate-wide error of `skyward-core`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CoreError {
    /// A lookup-table error.
    #[error(transparent)]
    Table(#[from] TableError),
    /// A solver error.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A quantity that must be finite is NaN or infinite.
    #[error("{quantity} is not finite: {value}")]
    NonFinite {
        /// Name of the quantity, with its unit suffix (e.g. `"tas_m_s"`).
        quantity: &'static str,
        /// The offending value.
        value: f64,
    },
}

/// Which end of its interval an unknown sits at ([`crate::solve`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundSide {
    /// At the lower bound.
    Lower,
    /// At the upper bound.
    Upper,
}

impl core::fmt::Display for BoundSide {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            Self::Lower => "lower",
            Self::Upper => "upper",
        })
    }
}

/// An unknown of a bounded solve that ended at one of its bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtBound {
    /// Position of the unknown in the solver's vector (0-based).
    pub index: usize,
    /// Name of the unknown (unit-suffixed, e.g. `"alpha_rad"`).
    pub unknown: &'static str,
    /// Which bound.
    pub side: BoundSide,
    /// The unknown's value (= the bound), in the unknown's unit.
    pub value: f64,
}

/// Errors of the solvers in [`crate::solve`] (bounded Newton, bisection, Brent minimiser).
///
/// Values are in the units of the unknown or residual concerned (the name says which).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// An interval that is not finite or has its lower bound above its upper bound.
    #[error("bounds of {unknown} are {lower}…{upper}: expected finite bounds with lower ≤ upper")]
    InvalidBounds {
        /// Name of the unknown.
        unknown: &'static str,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },
    /// A starting value that is NaN or infinite.
    #[error("start value of {unknown} is not finite: {value}")]
    NonFiniteStart {
        /// Name of the unknown.
        unknown: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A solver setting out of its range (tolerances > 0 and finite).
    #[error("solver setting {setting} = {value}: expected {expected}")]
    InvalidSetting {
        /// Setting name.
        setting: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, in words.
        expected: &'static str,
    },
    /// The function returned NaN or infinity.
    #[error("the function is not finite at {at}: {value}")]
    NonFiniteValue {
        /// Argument, in the unknown's unit.
        at: f64,
        /// The value returned.
        value: f64,
    },
    /// The function has the same sign (by `f > 0`) at both ends of the interval.
    #[error("no sign change on {lower}…{upper}: f = {f_lower} and {f_upper}")]
    NotBracketed {
        /// Lower end.
        lower: f64,
        /// Upper end.
        upper: f64,
        /// Function value at the lower end.
        f_lower: f64,
        /// Function value at the upper end.
        f_upper: f64,
    },
    /// Newton stopped (iteration limit, singular Jacobian or no descent) with a residual
    /// above the tolerance.
    #[error("no convergence after {iterations} iteration(s): residual {residual} = {residual_value} (tolerance {tolerance}){}", match .at_bound { Some(b) => format!(", {} at its {} bound {}", b.unknown, b.side, b.value), None => String::new() })]
    NotConverged {
        /// Iterations used.
        iterations: usize,
        /// Name of the largest remaining residual.
        residual: &'static str,
        /// Its value (scaled as the residual function returns it).
        residual_value: f64,
        /// The tolerance on every residual.
        tolerance: f64,
        /// The first unknown that sits at a bound, if any.
        at_bound: Option<AtBound>,
    },
}

/// Errors reading a published reference table ([`crate::reference`]).
///
/// Lines and columns are 1-based as an editor shows them (the header is line 1).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    /// The file has no header line.
    #[error("{file}: empty file (expected a header line)")]
    Empty {
        /// File name.
        file: &'static str,
    },
    /// A column the reader needs is not in the header.
    #[error("{file}:1: no column {column} in the header ({header})")]
    MissingColumn {
        /// File name.
        file: &'static str,
        /// The column wanted.
        column: &'static str,
        /// The header as found.
        header: String,
    },
    /// A row with more or fewer cells than the header.
    #[error("{file}:{line}: {found} cell(s), the header has {expected}")]
    RowLength {
        /// File name.
        file: &'static str,
        /// Line number.
        line: usize,
        /// Number of header columns.
        expected: usize,
        /// Number of cells in the row.
        found: usize,
    },
    /// A cell that does not hold what its column needs.
    #[error("{file}:{line}:{column}: {field}: expected {expected}, found {found:?}")]
    BadCell {
        /// File name.
        file: &'static str,
        /// Line number.
        line: usize,
        /// Column number.
        column: usize,
        /// Column name.
        field: &'static str,
        /// What the column holds, in words.
        expected: &'static str,
        /// The cell as written.
        found: String,
    },
}
