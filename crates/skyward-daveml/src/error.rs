//! Errors of `skyward-daveml`: one enum, [`DaveError`], for every way a file can be wrong.
//!
//! Reading never panics on a file. A file that is not XML gives [`DaveError::Xml`] with the
//! parser's line and column; a well-formed file that is not a model this reader can compile
//! gives [`DaveError::Invalid`] with the [`Location`] (file, 1-based line and column, element
//! name) of the offending element and the [`Problem`], which carries the offending values.

use std::fmt;

/// Where in a DAVE-ML file a problem is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// File name as given to the reader (a path, or the name passed to `Model::from_str`).
    pub file: String,
    /// 1-based line of the element's start tag.
    pub line: u32,
    /// 1-based column of the element's start tag.
    pub col: u32,
    /// Local name of the element (`variableDef`, `apply`, `ci`, `griddedTableDef`, …).
    pub element: String,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: <{}>",
            self.file, self.line, self.col, self.element
        )
    }
}

/// Any error reading or compiling a DAVE-ML file.
#[derive(Debug, thiserror::Error)]
pub enum DaveError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        /// File name as given.
        file: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The text is not well-formed XML.
    #[error("{file}:{line}:{col}: not well-formed XML: {message}")]
    Xml {
        /// File name as given.
        file: String,
        /// 1-based line reported by the XML parser.
        line: u32,
        /// 1-based column reported by the XML parser.
        col: u32,
        /// The XML parser's message.
        message: String,
    },
    /// Well-formed XML that is not a model this reader can compile.
    #[error("{at}: {problem}")]
    Invalid {
        /// The offending element (boxed: keeps `Result<_, DaveError>` small).
        at: Box<Location>,
        /// What is wrong with it.
        problem: Box<Problem>,
    },
}

impl DaveError {
    /// The location of an [`DaveError::Invalid`] error (`None` for I/O and XML errors).
    pub fn location(&self) -> Option<&Location> {
        match self {
            DaveError::Invalid { at, .. } => Some(at),
            _ => None,
        }
    }

    /// The problem of an [`DaveError::Invalid`] error (`None` for I/O and XML errors).
    pub fn problem(&self) -> Option<&Problem> {
        match self {
            DaveError::Invalid { problem, .. } => Some(problem),
            _ => None,
        }
    }
}

/// What is wrong with an element of a well-formed DAVE-ML file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    /// The root element is not `DAVEfunc`.
    #[error("the root element is <{found}>; a DAVE-ML model file starts with <DAVEfunc>")]
    NotDaveFunc {
        /// The root element's name.
        found: String,
    },
    /// A `ci`, `independentVarRef`, `dependentVarRef` or check signal names no `variableDef`.
    #[error("unknown variable `{var_id}` (no variableDef has this varID)")]
    UnknownVariable {
        /// The reference as written.
        var_id: String,
    },
    /// A `bpRef` names no `breakpointDef`.
    #[error("unknown breakpoint set `{bp_id}` (no breakpointDef has this bpID)")]
    UnknownBreakpoint {
        /// The bpID as written.
        bp_id: String,
    },
    /// A `griddedTableRef` names no `griddedTableDef`.
    #[error("unknown gridded table `{gt_id}` (no griddedTableDef has this gtID)")]
    UnknownTable {
        /// The gtID as written.
        gt_id: String,
    },
    /// Two definitions share one identifier.
    #[error("{kind} `{id}` is defined twice (first at line {first_line})")]
    Duplicate {
        /// What kind of identifier (`varID`, `bpID`, `gtID`).
        kind: &'static str,
        /// The identifier.
        id: String,
        /// Line of the first definition.
        first_line: u32,
    },
    /// A required attribute is absent.
    #[error("missing attribute `{attribute}`")]
    MissingAttribute {
        /// Attribute name.
        attribute: &'static str,
    },
    /// A required child element is absent.
    #[error("missing child element <{child}>")]
    MissingElement {
        /// Child element name.
        child: &'static str,
    },
    /// Text that should be a finite number is not.
    #[error("`{text}` is not a finite number")]
    BadNumber {
        /// The text as written.
        text: String,
    },
    /// An attribute value outside the supported set.
    #[error("{attribute}=\"{value}\" is not supported (supported: {supported})")]
    BadAttribute {
        /// Attribute name.
        attribute: &'static str,
        /// The value as written.
        value: String,
        /// The values this reader supports.
        supported: &'static str,
    },
    /// An element outside the supported DAVE-ML / MathML subset (README: "DAVE-ML subset
    /// supported").
    #[error(
        "unsupported element <{name}> (not in the DAVE-ML/MathML subset this reader compiles)"
    )]
    UnsupportedElement {
        /// The element's name (for a `csymbol`, its text).
        name: String,
    },
    /// A MathML operator applied to the wrong number of arguments.
    #[error("<{operator}> takes {expected} argument(s), found {found}")]
    Arity {
        /// The operator element's name.
        operator: String,
        /// The accepted argument counts, in words (`"1"`, `"1 or 2"`, `"at least 1"`).
        expected: &'static str,
        /// The number of arguments found.
        found: usize,
    },
    /// The variables depend on each other in a circle.
    #[error("dependency cycle: {}", chain.join(" → "))]
    Cycle {
        /// The varIDs around the cycle, the first repeated at the end.
        chain: Vec<String>,
    },
    /// A variable is given a value by two definitions (two functions, or a function and a
    /// calculation).
    #[error("variable `{var_id}` is computed twice: by {first} and by {second}")]
    ComputedTwice {
        /// The variable.
        var_id: String,
        /// The first definition (`"its calculation"`, `"function `name`"`).
        first: String,
        /// The second definition.
        second: String,
    },
    /// A gridded table's value count does not match the product of its breakpoint counts.
    #[error("table `{table}` has {found} value(s); its breakpoints ({shape}) require {expected}")]
    TableSize {
        /// The table's gtID or name.
        table: String,
        /// Product of the breakpoint counts.
        expected: usize,
        /// Number of values in the `dataTable`.
        found: usize,
        /// The breakpoint counts, e.g. `"5 × 12"`.
        shape: String,
    },
    /// A function's independent variables do not match its table's dimensions.
    #[error(
        "the function has {refs} independent variable(s) but its table has {dims} dimension(s)"
    )]
    DimensionMismatch {
        /// Number of `independentVarRef`s.
        refs: usize,
        /// Number of `bpRef`s of the table.
        dims: usize,
    },
    /// A breakpoint set is empty or not strictly increasing.
    #[error("breakpoints of `{bp_id}` must be strictly increasing and non-empty; {detail}")]
    BadBreakpoints {
        /// The bpID (or the varID of an `independentVarPts`).
        bp_id: String,
        /// What is wrong, with the values.
        detail: String,
    },
    /// A `min` attribute above the `max` attribute.
    #[error("min {min} is greater than max {max}")]
    MinAboveMax {
        /// The lower limit as given.
        min: f64,
        /// The upper limit as given.
        max: f64,
    },
    /// A check-case input names a variable that the model computes.
    #[error("check input `{signal}` is not an input of the model (it is computed)")]
    NotAnInput {
        /// The signal name or varID.
        signal: String,
    },
    /// A check signal's units differ from the variable's.
    #[error("signal `{signal}` is in `{found}` but the variable is in `{expected}`")]
    UnitsMismatch {
        /// The signal name or varID.
        signal: String,
        /// The variable's units.
        expected: String,
        /// The signal's units.
        found: String,
    },
}
