//! What can stop an engagement: a bad aircraft or engagement file (bad input), or a run that
//! failed (an aircraft left its data's envelope, a sanity check, ground impact).

use skyward_aml::AmlError;
use skyward_data::DataError;

/// Error of the seed-002 studies.
#[derive(Debug, thiserror::Error)]
pub enum EngagementError {
    /// The engagement or an aircraft file cannot be read, parsed or validated (bad input).
    #[error(transparent)]
    Data(#[from] DataError),
    /// A setting that is valid alone but not for this engagement (bad input), e.g. an initial
    /// speed the atmosphere cannot convert.
    #[error("{field}: {reason}")]
    InvalidSetting {
        /// The engagement-file field.
        field: String,
        /// Why.
        reason: String,
    },
    /// One aircraft's dynamics or tactics failed during the run (a table left its envelope,
    /// a physical-sanity check, ground impact, a non-finite state).
    #[error("{side} at t = {t_s} s: {source}")]
    Aircraft {
        /// `"attacker"` or `"target"`.
        side: &'static str,
        /// Simulated time of the failing step, s.
        t_s: f64,
        /// What failed.
        source: AmlError,
    },
}
