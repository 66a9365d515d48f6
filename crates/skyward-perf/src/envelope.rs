//! The sustained envelope at a load factor (issue 10 item 5): the region of Mach × pressure
//! altitude where a level turn at n g is sustained, P_s ≥ 0 (seed 001 §6.8–6.9), and
//! attainable (within C_Lmax, n_max and the q and Mach limits of spec §8).
//!
//! Along each altitude row of a [`PsGrid`] the region is a set of Mach intervals; each end is
//! bracketed by two grid samples and refined (safeguarded Newton on the inside margin) on Mach to [`MACH_TOLERANCE`] with
//! the full point computation, so the boundary does not depend on the grid spacing. Each end
//! names what bounds it: [`Constraint::Thrust`] where P_s = 0, or the limit broken just
//! outside it. The rows are refined in parallel (index order, deterministic).

use skyward_aircraft::PointPerformance;
use skyward_core::solve::bisect::newton_refine;

use crate::case::{Case, Constraint};
use crate::error::PerfError;
use crate::grid::{lift_limit, ps_sample_within, Progress, PsGrid, PsSample};
use crate::point::FlightPoint;

/// Width of the final Mach bracket of a boundary.
pub const MACH_TOLERANCE: f64 = 1e-7;

/// One end of a sustained interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boundary {
    /// Mach number of the end.
    pub mach: f64,
    /// What bounds it: [`Constraint::Thrust`] (P_s = 0), a limit broken just outside, or
    /// `None` where the interval reaches the end of the grid's Mach axis.
    pub limited_by: Option<Constraint>,
}

/// A sustained Mach interval at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Low-speed end.
    pub low: Boundary,
    /// High-speed end.
    pub high: Boundary,
}

/// The sustained intervals at one altitude row.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeRow {
    /// Pressure altitude, m.
    pub pressure_altitude_m: f64,
    /// Sustained Mach intervals, low to high (empty above the ceiling).
    pub intervals: Vec<Interval>,
}

/// The sustained envelope (P_s ≥ 0 and attainable) of one load factor and Case.
#[derive(Debug, Clone, PartialEq)]
pub struct SustainedEnvelope {
    /// Load factor n.
    pub load_factor: f64,
    /// Case.
    pub case: Case,
    /// One row per altitude of the grid, low to high.
    pub rows: Vec<EnvelopeRow>,
}

impl SustainedEnvelope {
    /// The highest grid altitude, m, with a sustained interval (`None`: nowhere sustained).
    pub fn ceiling_row_m(&self) -> Option<f64> {
        self.rows
            .iter()
            .rev()
            .find(|r| !r.intervals.is_empty())
            .map(|r| r.pressure_altitude_m)
    }
}

/// The sustained envelopes of every load factor and Case of `grid` (load factors outer, Cases
/// inner, as in the grid's spec). `progress` counts refined rows (altitude rows × load factors
/// × Cases).
///
/// # Errors
/// The first failing point in order, as [`PerfError::AtPoint`].
pub fn sustained_envelopes<A: PointPerformance + Sync + ?Sized>(
    aircraft: &A,
    grid: &PsGrid,
    progress: Progress<'_>,
) -> Result<Vec<SustainedEnvelope>, PerfError> {
    let spec = &grid.spec;
    let (n_alt, n_case) = (spec.pressure_altitude_m.count, spec.cases.len());
    let jobs = spec.load_factors.len() * n_case * n_alt;
    let rows = skyward_batch::run_batch(jobs, 0, progress, |i, _rng| {
        let (load, case, alt) = (i / (n_case * n_alt), (i / n_alt) % n_case, i % n_alt);
        envelope_row(aircraft, grid, load, case, alt)
    });
    let mut rows = rows.into_iter();
    let mut out = Vec::with_capacity(spec.load_factors.len() * n_case);
    for &load_factor in &spec.load_factors {
        for &case in &spec.cases {
            let rows = rows.by_ref().take(n_alt).collect::<Result<Vec<_>, _>>()?;
            out.push(SustainedEnvelope {
                load_factor,
                case,
                rows,
            });
        }
    }
    Ok(out)
}

/// How far inside the sustained envelope a sample is, continuous across both kinds of
/// boundary: min(P_s [m/s], n_lift − n) where the load factor is attainable (P_s = 0 at a
/// thrust end, n_lift = n at a C_Lmax end), n_lift − n (< 0) where it needs more than C_Lmax,
/// −1 where another limit (Mach, q, n_max) is broken. Positive inside.
fn inside_margin(s: &PsSample, load_factor: f64) -> f64 {
    let lift_margin = s.lift_limit_load_factor - load_factor;
    if s.attainable() {
        s.ps_m_s.min(lift_margin)
    } else if s.limited_by == Some(Constraint::ClMax) && lift_margin < 0.0 {
        lift_margin
    } else {
        -1.0
    }
}

/// The sample at `mach`, `altitude_m` with the early exits of a refinement: a load factor
/// above the lift limit, or a point outside the Mach or q limits, is outside without its P_s
/// (the Case-3 optimisation of P_s is the costly part).
fn refine_sample<A: PointPerformance + ?Sized>(
    aircraft: &A,
    grid: &PsGrid,
    mach: f64,
    altitude_m: f64,
    load_factor: f64,
    case: Case,
) -> Result<PsSample, PerfError> {
    let p = grid
        .spec
        .settings
        .at(aircraft, FlightPoint::new(mach, altitude_m)?);
    let n_lift = lift_limit(&p, case)?;
    if let Err(PerfError::OutsideEnvelope { limit, .. }) =
        p.point.check_envelope(&aircraft.limits())
    {
        if load_factor <= n_lift {
            return Ok(PsSample {
                ps_m_s: f64::NAN,
                nozzle_rad: 0.0,
                lift_limit_load_factor: n_lift,
                limited_by: Some(limit),
            });
        }
    }
    ps_sample_within(&p, load_factor, case, n_lift)
}

/// Inside = sustained and attainable; `None` (inside) or the reason the sample is outside.
fn outside_reason(s: &PsSample) -> Option<Constraint> {
    if !s.attainable() {
        s.limited_by
    } else if s.ps_m_s < 0.0 {
        Some(Constraint::Thrust)
    } else {
        None
    }
}

fn envelope_row<A: PointPerformance + ?Sized>(
    aircraft: &A,
    grid: &PsGrid,
    load: usize,
    case_index: usize,
    alt: usize,
) -> Result<EnvelopeRow, PerfError> {
    let spec = &grid.spec;
    let altitude_m = spec.pressure_altitude_m.value(alt);
    let (load_factor, case) = (spec.load_factors[load], spec.cases[case_index]);
    let at = |mach: f64, e: PerfError| PerfError::AtPoint {
        mach,
        pressure_altitude_m: altitude_m,
        load_factor,
        case: case.number(),
        source: Box::new(e),
    };
    let inside = |m: usize| {
        let s = grid.sample(alt, m, load, case_index);
        s.attainable() && s.ps_m_s >= 0.0
    };
    // The end between grid columns `a` (inside) and `b` (outside), refined: a root of the
    // inside margin (continuous across P_s = 0 and C_Lmax ends), bracketed by the two grid
    // samples, by Newton steps on its secant slope with bisection as the safeguard.
    let refine = |a: usize, b: usize| -> Result<Boundary, PerfError> {
        let (ma, mb) = (spec.mach.value(a), spec.mach.value(b));
        let margin_at =
            |m: usize| inside_margin(grid.sample(alt, m, load, case_index), load_factor);
        // The inside end counts as positive: a margin of exactly 0 is inside.
        let (va, vb) = (margin_at(a).max(f64::MIN_POSITIVE), margin_at(b).min(0.0));
        let guess = if va.is_finite() && vb > -1.0 {
            ma + (mb - ma) * va / (va - vb)
        } else {
            0.5 * (ma + mb)
        };
        let mut last = (mb, vb);
        let margin = |m: f64| -> Result<(f64, f64), PerfError> {
            let s = refine_sample(aircraft, grid, m, altitude_m, load_factor, case)
                .map_err(|e| at(m, e))?;
            let v = inside_margin(&s, load_factor);
            let v = if outside_reason(&s).is_none() {
                v.max(f64::MIN_POSITIVE)
            } else {
                v.min(0.0)
            };
            let slope = (v - last.1) / (m - last.0);
            last = (m, v);
            Ok((v, slope))
        };
        let ((lo, f_lo), (hi, f_hi)) = if ma < mb {
            ((ma, va), (mb, vb))
        } else {
            ((mb, vb), (ma, va))
        };
        let root = newton_refine((lo, f_lo), (hi, f_hi), guess, MACH_TOLERANCE, margin)
            .map_err(|e| at(lo, e))?;
        // The inside end of the final bracket, and the reason at its outside end.
        let (inside_m, outside_m) = if ma < mb {
            (root.lower, root.upper)
        } else {
            (root.upper, root.lower)
        };
        let s = refine_sample(aircraft, grid, outside_m, altitude_m, load_factor, case)
            .map_err(|e| at(outside_m, e))?;
        Ok(Boundary {
            mach: inside_m,
            limited_by: outside_reason(&s),
        })
    };
    let edge = |m: usize| Boundary {
        mach: spec.mach.value(m),
        limited_by: (spec.mach.value(m) >= aircraft.limits().mach_max).then_some(Constraint::Mach),
    };
    let mut intervals = Vec::new();
    let n_mach = spec.mach.count;
    let mut m = 0;
    while m < n_mach {
        if !inside(m) {
            m += 1;
            continue;
        }
        let low = if m == 0 { edge(0) } else { refine(m, m - 1)? };
        let mut end = m;
        while end + 1 < n_mach && inside(end + 1) {
            end += 1;
        }
        let high = if end + 1 == n_mach {
            edge(end)
        } else {
            refine(end, end + 1)?
        };
        intervals.push(Interval { low, high });
        m = end + 1;
    }
    Ok(EnvelopeRow {
        pressure_altitude_m: altitude_m,
        intervals,
    })
}
