//! Fighter model forms with thrust-vector control (seed 001, spec perf-tvc §4), each
//! implementing [`crate::performance::PointPerformance`].
//!
//! | `model` | schema | data |
//! |---|---|---|
//! | `fighter_tvc_simple` | [`simple::FighterTvcSimpleFile`] | `f15-stol-simple` (spec §4.3) |
//! | `fighter_tvc` | [`tabular::FighterTvcFile`] | `f15-stol` (spec §12, calibrated on Case 1) |

pub mod simple;
pub mod tabular;

pub use simple::{
    FighterTvcSimple, FighterTvcSimpleFile, F15_STOL_SIMPLE_FILE, F15_STOL_SIMPLE_TOML,
};
pub use tabular::{FighterTvc, FighterTvcFile, F15_STOL_FILE, F15_STOL_TOML};
