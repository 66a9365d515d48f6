//! Specific excess power on a Mach × pressure-altitude grid, for several load factors and
//! Cases (issue 10 item 5, `perf envelope`; seed 001 §6.8: P_s = V·V̇/g at n g).
//!
//! The cells are independent points, evaluated in parallel through
//! [`skyward_batch::run_batch`] (rayon, results in index order), so a grid is the same bit for
//! bit whatever the thread count: each cell is a pure function of its (Mach, altitude).
//! Points outside the aircraft's Mach or q limit, or needing more than C_Lmax or n_max, are
//! still computed and marked by the constraint they break ([`PsSample::limited_by`]), so a
//! chart can draw the field and mask what is not attainable.

use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_core::SolveError;

use crate::case::{Case, Constraint};
use crate::error::PerfError;
use crate::optimise::OptimiserSettings;
use crate::point::FlightPoint;
use crate::quantities::PerfPoint;

/// The progress callback of the grid functions: called from worker threads with the number of
/// units finished so far (out of order by at most a few; keep the maximum).
pub type Progress<'a> = Option<&'a (dyn Fn(usize) + Sync)>;

/// A uniform axis of `count` values from `min` to `max` inclusive (units: the owner's name).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First value.
    pub min: f64,
    /// Last value.
    pub max: f64,
    /// Number of values, ≥ 2.
    pub count: usize,
}

impl Axis {
    /// The axis `min…max` with `count` values; `name` (unit-suffixed) is quoted in errors.
    ///
    /// # Errors
    /// [`PerfError::InvalidAxis`] unless `min < max`, both finite, and `count ≥ 2`.
    pub fn new(name: &'static str, min: f64, max: f64, count: usize) -> Result<Self, PerfError> {
        if !(min.is_finite() && max.is_finite() && min < max && count >= 2) {
            return Err(PerfError::InvalidAxis {
                axis: name,
                min,
                max,
                count,
            });
        }
        Ok(Self { min, max, count })
    }

    /// Spacing between neighbouring values.
    pub fn step(&self) -> f64 {
        (self.max - self.min) / (self.count - 1) as f64
    }

    /// The `i`-th value (`i = count − 1` gives `max` exactly).
    pub fn value(&self, i: usize) -> f64 {
        if i + 1 == self.count {
            self.max
        } else {
            self.min + self.step() * i as f64
        }
    }

    /// Every value, in order.
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.count).map(|i| self.value(i))
    }
}

/// Power, weight and optimiser shared by every point of a grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointSettings {
    /// Power setting (π = 1).
    pub power: PowerSetting,
    /// Weight W, N.
    pub weight_n: f64,
    /// How Case 3 optimises the nozzle angle.
    pub optimiser: OptimiserSettings,
}

impl PointSettings {
    /// The [`PerfPoint`] of `aircraft` at `point` with these settings.
    pub fn at<'a, A: PointPerformance + ?Sized>(
        &self,
        aircraft: &'a A,
        point: FlightPoint,
    ) -> PerfPoint<'a, A> {
        PerfPoint {
            aircraft,
            point,
            power: self.power,
            weight_n: self.weight_n,
            optimiser: self.optimiser,
        }
    }
}

/// What a P_s grid is computed over.
#[derive(Debug, Clone, PartialEq)]
pub struct PsGridSpec {
    /// Mach axis (columns).
    pub mach: Axis,
    /// Pressure-altitude axis, m (rows).
    pub pressure_altitude_m: Axis,
    /// Load factors n (each > 0).
    pub load_factors: Vec<f64>,
    /// Cases.
    pub cases: Vec<Case>,
    /// Power, weight, optimiser.
    pub settings: PointSettings,
}

/// P_s at one grid cell, load factor and Case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PsSample {
    /// Specific excess power, m/s: computed beyond the Mach and q limits too, NaN where the
    /// load factor needs more lift than C_Lmax gives (no force balance exists there).
    pub ps_m_s: f64,
    /// Nozzle deflection, rad (δN* in Case 3, else 0).
    pub nozzle_rad: f64,
    /// The lift-limited load factor at the point (C_Lmax plus, in Cases 2–3, the thrust lift;
    /// Case 3 at the nozzle angle maximising it), independent of the sample's load factor.
    pub lift_limit_load_factor: f64,
    /// The limit the point breaks ([`Constraint::Mach`], [`Constraint::DynamicPressure`],
    /// [`Constraint::ClMax`], [`Constraint::LoadFactor`]), or [`Constraint::Nozzle`] when δN*
    /// sits on a search bound (attainable), or `None`.
    pub limited_by: Option<Constraint>,
}

impl PsSample {
    /// Whether the load factor can be flown at the point: within the Mach and q limits,
    /// C_Lmax and n_max.
    pub fn attainable(&self) -> bool {
        !matches!(
            self.limited_by,
            Some(
                Constraint::Mach
                    | Constraint::DynamicPressure
                    | Constraint::ClMax
                    | Constraint::LoadFactor
            )
        )
    }
}

/// P_s over a Mach × pressure-altitude grid (see [`ps_grid`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PsGrid {
    /// What was computed.
    pub spec: PsGridSpec,
    /// Samples, index `((altitude · n_mach + mach) · n_load + load) · n_case + case`.
    samples: Vec<PsSample>,
}

impl PsGrid {
    /// The sample at altitude row `alt`, Mach column `mach`, load factor `load` and Case `case`
    /// (indices into the spec's axes and lists).
    pub fn sample(&self, alt: usize, mach: usize, load: usize, case: usize) -> &PsSample {
        let s = &self.spec;
        &self.samples
            [((alt * s.mach.count + mach) * s.load_factors.len() + load) * s.cases.len() + case]
    }

    /// The P_s field of one load factor and Case, m/s, row-major (altitude rows, Mach columns),
    /// the layout contouring crates take.
    pub fn field(&self, load: usize, case: usize) -> Vec<f64> {
        self.cells()
            .map(|(a, m)| self.sample(a, m, load, case).ps_m_s)
            .collect()
    }

    /// The lift-limited load factor of each cell of [`PsGrid::field`] for Case `case` (the
    /// lift-limit line at n g is its isoline at n).
    pub fn lift_limit_field(&self, case: usize) -> Vec<f64> {
        self.cells()
            .map(|(a, m)| self.sample(a, m, 0, case).lift_limit_load_factor)
            .collect()
    }

    /// Whether each cell of [`PsGrid::field`] is attainable ([`PsSample::attainable`]).
    pub fn attainable(&self, load: usize, case: usize) -> Vec<bool> {
        self.cells()
            .map(|(a, m)| self.sample(a, m, load, case).attainable())
            .collect()
    }

    fn cells(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let n_mach = self.spec.mach.count;
        (0..self.spec.pressure_altitude_m.count * n_mach).map(move |i| (i / n_mach, i % n_mach))
    }
}

/// Whether `e` says that no angle of attack in the solver's bracket balances the lift: the
/// load factor cannot be flown at the point (at very low q the lift balance, dominated by the
/// thrust's sin ε, may have no root), as opposed to a failure.
pub fn is_no_balance(e: &PerfError) -> bool {
    matches!(e, PerfError::Solve(SolveError::NotBracketed { .. }))
}

/// The lift-limited load factor of `p` in `case` that [`ps_sample`] checks the load factor
/// against: at δN = 0 in Cases 1–2, maximised over δN in Case 3 (uncapped by n_max).
///
/// # Errors
/// The solvers' or the canard trim's errors.
pub fn lift_limit<A: PointPerformance + ?Sized>(
    p: &PerfPoint<'_, A>,
    case: Case,
) -> Result<f64, PerfError> {
    match case {
        Case::Traditional | Case::Complete => p.load_factor_at_cl_max(0.0, case),
        Case::Vectored => Ok(p.lift_limited_load_factor(case)?.0),
    }
}

/// P_s of `aircraft` at one point for one load factor and Case, marked with the limit it breaks
/// (the point's own Mach and q limits first, then C_Lmax and n_max).
///
/// # Errors
/// The point's ([`PerfError::Atmos`], [`PerfError::InvalidMach`]) or the solvers' errors.
pub fn ps_sample<A: PointPerformance + ?Sized>(
    p: &PerfPoint<'_, A>,
    load_factor: f64,
    case: Case,
) -> Result<PsSample, PerfError> {
    ps_sample_within(p, load_factor, case, lift_limit(p, case)?)
}

/// [`ps_sample`] with the point's [`lift_limit`] `n_lift` already known (it does not depend
/// on the load factor, so a grid cell computes it once per Case).
///
/// # Errors
/// As [`ps_sample`].
pub fn ps_sample_within<A: PointPerformance + ?Sized>(
    p: &PerfPoint<'_, A>,
    load_factor: f64,
    case: Case,
    n_lift: f64,
) -> Result<PsSample, PerfError> {
    let unattainable = PsSample {
        ps_m_s: f64::NAN,
        nozzle_rad: 0.0,
        lift_limit_load_factor: n_lift,
        limited_by: Some(Constraint::ClMax),
    };
    if load_factor > n_lift || n_lift.is_nan() {
        return Ok(unattainable);
    }
    let ps = match p.specific_excess_power(load_factor, case) {
        // A nozzle angle tried by the Case-3 search that cannot lift n g at any α.
        Err(e) if is_no_balance(&e) => return Ok(unattainable),
        other => other?,
    };
    let envelope = match p.point.check_envelope(&p.aircraft.limits()) {
        Err(PerfError::OutsideEnvelope { limit, .. }) => Some(limit),
        _ => None,
    };
    Ok(PsSample {
        ps_m_s: ps.ps_m_s,
        nozzle_rad: ps.nozzle_rad,
        lift_limit_load_factor: n_lift,
        limited_by: envelope.or(ps.limited_by),
    })
}

/// Evaluate P_s on the grid of `spec`, in parallel; `progress` counts finished cells (one
/// cell = every load factor and Case at one Mach and altitude).
///
/// # Errors
/// [`PerfError::InvalidLoadFactor`] for a load factor ≤ 0; otherwise the first failing point
/// in grid order, as [`PerfError::AtPoint`].
pub fn ps_grid<A: PointPerformance + Sync + ?Sized>(
    aircraft: &A,
    spec: PsGridSpec,
    progress: Progress<'_>,
) -> Result<PsGrid, PerfError> {
    if let Some(&n) = spec
        .load_factors
        .iter()
        .find(|n| !(n.is_finite() && **n > 0.0))
    {
        return Err(PerfError::InvalidLoadFactor { load_factor: n });
    }
    let n_mach = spec.mach.count;
    let cells = spec.pressure_altitude_m.count * n_mach;
    let per_cell = spec.load_factors.len() * spec.cases.len();
    let results = skyward_batch::run_batch(cells, 0, progress, |i, _rng| {
        let (mach, altitude_m) = (
            spec.mach.value(i % n_mach),
            spec.pressure_altitude_m.value(i / n_mach),
        );
        let mut out = Vec::with_capacity(per_cell);
        let at = |load_factor: f64, case: Case, e: PerfError| PerfError::AtPoint {
            mach,
            pressure_altitude_m: altitude_m,
            load_factor,
            case: case.number(),
            source: Box::new(e),
        };
        let point =
            FlightPoint::new(mach, altitude_m).map_err(|e| at(1.0, Case::Traditional, e))?;
        let p = spec.settings.at(aircraft, point);
        // The lift limit of each Case, once per cell (it does not depend on n).
        let n_lift = spec
            .cases
            .iter()
            .map(|&case| lift_limit(&p, case).map_err(|e| at(spec.load_factors[0], case, e)))
            .collect::<Result<Vec<_>, _>>()?;
        for &n in &spec.load_factors {
            for (&case, &n_lift) in spec.cases.iter().zip(&n_lift) {
                out.push(ps_sample_within(&p, n, case, n_lift).map_err(|e| at(n, case, e))?);
            }
        }
        Ok::<_, PerfError>(out)
    });
    let mut samples = Vec::with_capacity(cells * per_cell);
    for cell in results {
        samples.extend(cell?);
    }
    Ok(PsGrid { spec, samples })
}
