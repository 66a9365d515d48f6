//! Seed 000 (Corley, MIT 1974: the Boeing 707-320B and time-controlled 4-D navigation):
//! the validation runs of Chapter V as library functions (spec nav4d-707 §10.5, §10.6, §10.9)
//! and the scenario runners.
//!
//! - [`decel`]: Table 5-1, level idle deceleration; [`climb`]: Table 5-2; [`vmax`]: §7.2 /
//!   §10.9 item 3; [`fly`]: free run of a scenario file;
//! - [`closed_loop`]: the 4-D controller flown by the 6-DOF 707 with the bug-following
//!   autopilot (scenario files, Table 5-3 closed loop, Monte Carlo); [`table_5_3`]: the
//!   thesis' Table 5-3 as published.

pub mod climb;
pub mod closed_loop;
pub mod decel;
pub mod fly;
pub mod table_5_3;
pub mod vmax;

/// Linear interpolation of the time at which `f` crosses `level` between two samples.
pub(crate) fn crossing_time(t0: f64, f0: f64, t1: f64, f1: f64, level: f64) -> f64 {
    if (f1 - f0).abs() < 1e-15 {
        t1
    } else {
        t0 + (level - f0) / (f1 - f0) * (t1 - t0)
    }
}
