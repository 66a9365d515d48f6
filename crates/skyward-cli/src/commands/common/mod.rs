//! Helpers shared by several commands (so no command imports another command's internals):
//! the atmosphere from the flags, output directories checked before a run, and the closed-loop
//! navigation run with its report, history CSV and plots (used by `nav run` and `demo`).

pub mod atmosphere;
pub mod batch_text;
pub mod nav_run;
pub mod nesc;
pub mod paths;
pub mod perf_charts;
