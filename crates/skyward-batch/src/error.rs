//! The crate's one error type (style §5): each variant holds the offending value.

use thiserror::Error;

/// Everything `skyward-batch` can fail with.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BatchError {
    /// A statistics input was NaN or ±infinity. [`crate::Summary::from_values`] refuses
    /// such inputs instead of skipping them silently; `index` is the run index in the slice.
    #[error("run {index}: value {value} is not finite (statistics need finite values)")]
    NonFiniteValue {
        /// Position of the value in the input slice (the run index for batch results).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// Statistics of zero runs were requested.
    #[error("no runs to summarise (need at least 1 value)")]
    NoValues,
    /// A normal distribution whose standard deviation is negative or not finite, or whose
    /// mean is not finite.
    #[error("normal distribution: mean {mean} and sd {sd} must be finite with sd >= 0")]
    BadNormal {
        /// Mean, in the unit of the field it describes.
        mean: f64,
        /// Standard deviation, same unit.
        sd: f64,
    },
    /// A uniform distribution with `min > max` or a non-finite bound.
    #[error("uniform distribution: bounds [{min}, {max}] must be finite with min <= max")]
    BadUniform {
        /// Lower bound, in the unit of the field it describes.
        min: f64,
        /// Upper bound, same unit.
        max: f64,
    },
    /// A random input whose likely draws (mean ± 4 sd, or its bounds) leave the physical
    /// range of its field.
    #[error("draws from {low} to {high} are likely, outside the physical range {min}…{max}")]
    LikelyOutOfRange {
        /// Lowest likely draw, in the field's unit.
        low: f64,
        /// Highest likely draw.
        high: f64,
        /// Lowest physical value.
        min: f64,
        /// Highest physical value.
        max: f64,
    },
    /// One draw fell outside the physical range of its field.
    #[error("drew {value}, outside the physical range {min}…{max}")]
    DrawOutOfRange {
        /// The value drawn, in the field's unit.
        value: f64,
        /// Lowest physical value.
        min: f64,
        /// Highest physical value.
        max: f64,
    },
}
