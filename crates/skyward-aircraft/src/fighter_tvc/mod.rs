//! Fighter model forms with thrust-vector control (seed 001, spec perf-tvc §4), each
//! implementing [`crate::performance::PointPerformance`].
//!
//! | `model` | schema | data |
//! |---|---|---|
//! | `fighter_tvc_simple` | [`simple::FighterTvcSimpleFile`] | `f15-stol-simple` (spec §4.3) |
//!
//! The tabular `f15-stol` form (spec §12, calibrated on Case 1) is still to come (issue 10).

pub mod simple;

pub use simple::{
    FighterTvcSimple, FighterTvcSimpleFile, F15_STOL_SIMPLE_FILE, F15_STOL_SIMPLE_TOML,
};
