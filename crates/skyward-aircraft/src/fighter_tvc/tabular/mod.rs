//! The seed-001 *tabular* fighter (`fighter_tvc`): the recovered Appendix A tables of the
//! F-15 STOL/MTD (engine F_g, F_N, SFC; flight-test drag polar; Reynolds ΔC_D; C_L–α; canard
//! polar and lift curve), each with its provenance and confidence, the quantities the seed
//! lost filled by documented estimates, and the drag polar calibrated on Case 1
//! (`skyward perf calibrate`). Canard trim (eq 26) is always on.

pub mod file;
pub mod low_lift;
pub mod model;

pub use file::{FighterTvcFile, MODEL_FORM};
pub use model::FighterTvc;

/// Where the bundled tabular F-15 STOL/MTD lives (shown in messages).
pub const F15_STOL_FILE: &str = "data/aircraft/f15-stol.toml";
/// The bundled tabular F-15 STOL/MTD (`data/aircraft/f15-stol.toml`).
pub const F15_STOL_TOML: &str = include_str!("../../../../../data/aircraft/f15-stol.toml");
