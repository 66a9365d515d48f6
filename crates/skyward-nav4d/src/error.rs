//! Error types of `skyward-nav4d`: one enum, every variant with the offending value and context.

/// One problem found by [`crate::ControllerConfig::validate`] (all problems are collected).
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigProblem {
    /// Field name as spelled in the configuration file (e.g. `accel_ft_s2`).
    pub field: &'static str,
    /// Offending value, in the file's unit.
    pub value: f64,
    /// What was expected (e.g. "> 0").
    pub expected: &'static str,
}

impl std::fmt::Display for ConfigProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} (expected {})",
            self.field, self.value, self.expected
        )
    }
}

/// Errors of the 4-D navigation controller.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NavError {
    /// The controller configuration has one or more invalid fields.
    #[error("invalid controller configuration: {}", .problems.iter().map(|p| p.to_string()).collect::<Vec<_>>().join("; "))]
    InvalidConfig {
        /// Every problem found.
        problems: Vec<ConfigProblem>,
    },
    /// A route or waypoint field is not finite or out of range.
    #[error("route field {field} = {value} is invalid (expected {expected})")]
    InvalidRoute {
        /// Field name.
        field: &'static str,
        /// Offending value (SI).
        value: f64,
        /// Expected range.
        expected: &'static str,
    },
    /// A wind-profile layer is invalid (non-finite, or altitudes not strictly increasing).
    #[error("wind layer {index}: {field} = {value} is invalid (expected {expected})")]
    InvalidWind {
        /// Layer index (0-based).
        index: usize,
        /// Field name.
        field: &'static str,
        /// Offending value (SI).
        value: f64,
        /// Expected range.
        expected: &'static str,
    },
    /// A measurement field is not finite (or physically impossible).
    #[error("measurement field {field} = {value} at t = {t_s} s is invalid (expected {expected})")]
    InvalidMeasurement {
        /// Field name.
        field: &'static str,
        /// Offending value (SI).
        value: f64,
        /// Measurement time, s.
        t_s: f64,
        /// Expected range.
        expected: &'static str,
    },
    /// A bundled validation CSV could not be read (file, line, column, field).
    #[error(transparent)]
    Reference(Box<skyward_core::ReferenceError>),
}

impl From<skyward_core::ReferenceError> for NavError {
    fn from(e: skyward_core::ReferenceError) -> Self {
        Self::Reference(Box::new(e))
    }
}
