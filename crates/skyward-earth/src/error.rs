//! The crate's error type.

/// An earth model that cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EarthError {
    /// A field is out of range or inconsistent with another (a rotating flat earth).
    #[error("earth model: {field} = {value}: expected {expected}")]
    Inconsistent {
        /// Field name.
        field: &'static str,
        /// The offending value (NaN when the field is not a number).
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
}
