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
    /// A quantity that must be finite is NaN or infinite.
    #[error("{quantity} is not finite: {value}")]
    NonFinite {
        /// Name of the quantity, with its unit suffix (e.g. `"tas_m_s"`).
        quantity: &'static str,
        /// The offending value.
        value: f64,
    },
}
