//! The one-dimensional nozzle-angle optimiser (seed 001 §9): Brent's bounded minimiser from
//! `skyward_core::solve::brent` (the default) or the seed's equal-interval search with one
//! three-point quadratic step ([`seed_search`], eqs 88–97). Either way the result is the best of
//! **all** points evaluated, so Case 3 is never worse than the δN = 0 of Case 2 when 0 lies in
//! the bounds (spec Errata).

pub mod seed_search;

use skyward_core::solve::brent::minimise;

use crate::error::PerfError;

/// Which optimiser searches the nozzle angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Brent's bounded minimiser (golden section + parabolic steps), tolerance 1e-9 rad.
    Brent,
    /// The seed's equal-interval search plus one three-point quadratic step (§9.2) with the
    /// given step, deg (spec §14 item 12: 2°).
    SeedSearch {
        /// Search step, deg.
        step_deg: u32,
    },
}

/// The range searched for the nozzle deflection δN (spec §8, §14 item 12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NozzleBounds {
    /// −60°…+60°, the unconstrained search of Tables I–IX.
    Unconstrained,
    /// ± the aircraft's hardware limit (±20° for the F-15 STOL/MTD).
    Hardware,
}

/// Unconstrained nozzle search range, deg (spec §9.2 recommendation).
pub const UNCONSTRAINED_NOZZLE_DEG: f64 = 60.0;

/// How Case 3 optimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OptimiserSettings {
    /// The optimiser.
    pub method: Method,
    /// The δN range.
    pub nozzle: NozzleBounds,
}

impl Default for OptimiserSettings {
    /// Brent, unconstrained (as the seed's tables).
    fn default() -> Self {
        Self {
            method: Method::Brent,
            nozzle: NozzleBounds::Unconstrained,
        }
    }
}

/// The best point an optimiser found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optimum {
    /// Argument, rad.
    pub x_rad: f64,
    /// Objective there (maximised).
    pub value: f64,
    /// Whether `x_rad` is one of the bounds (the bound constrains the optimum).
    pub at_bound: bool,
    /// Objective evaluations used.
    pub evaluations: usize,
}

/// Objective value of an untrimmable nozzle angle.
pub const INFEASIBLE: f64 = -1e30;

/// Brent tolerance on the angle, rad.
const BRENT_TOLERANCE_RAD: f64 = 1e-9;
/// Brent iteration cap.
const BRENT_MAX_ITERATIONS: usize = 200;

/// Maximise `f` over `lower_rad…upper_rad` with `method`, returning the best point evaluated
/// (δN = 0 included whenever it lies in the bounds).
///
/// # Errors
/// `f`'s error or the solver's ([`PerfError::Solve`]).
pub fn maximise<F>(
    method: Method,
    lower_rad: f64,
    upper_rad: f64,
    mut f: F,
) -> Result<Optimum, PerfError>
where
    F: FnMut(f64) -> Result<f64, PerfError>,
{
    let mut best = Optimum {
        x_rad: f64::NAN,
        value: f64::NEG_INFINITY,
        at_bound: false,
        evaluations: 0,
    };
    let mut tracked = |x: f64| -> Result<f64, PerfError> {
        // A nozzle angle the canard cannot trim is infeasible: it scores below every
        // feasible one (a finite value, so Brent's parabolic steps stay finite).
        let v = match f(x) {
            Err(PerfError::Trim(_)) => INFEASIBLE,
            other => other?,
        };
        best.evaluations += 1;
        if v > best.value {
            best.value = v;
            best.x_rad = x;
        }
        Ok(v)
    };
    // δN = 0 (Case 2) is always a candidate, so Case 3 is never worse than Case 2.
    if lower_rad <= 0.0 && 0.0 <= upper_rad {
        tracked(0.0)?;
    }
    match method {
        Method::Brent => {
            minimise(
                lower_rad,
                upper_rad,
                BRENT_TOLERANCE_RAD,
                BRENT_MAX_ITERATIONS,
                |x| tracked(x).map(|v| -v),
            )?;
        }
        Method::SeedSearch { step_deg } => {
            let step_rad = f64::from(step_deg.max(1)).to_radians();
            seed_search::search_max(lower_rad, upper_rad, step_rad, &mut tracked)?;
        }
    }
    best.at_bound = best.x_rad == lower_rad || best.x_rad == upper_rad;
    Ok(best)
}
