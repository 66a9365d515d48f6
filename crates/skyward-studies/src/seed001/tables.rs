//! Every entry of Tables I–IX computed for every Case on one aircraft, beside the seed's value
//! (issue 10 item 5, `skyward perf tables`).
//!
//! Each quantity is the one the seed's program printed (spec §6, §11): P_s at n g (§6.8; the
//! traditional Case 1 evaluates the drag even beyond C_Lmax, as the seed's Case-1 9 g entries
//! do), the maximum sustained load factor and its turn rate (§6.9), and the military throttle
//! for a sustained 3 g turn. Case 3 is at the optimum nozzle angle for that quantity.

use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_core::units::{ft_to_m, M_PER_FT, N_PER_LBF};
use skyward_perf::quantities::PerfPoint;
use skyward_perf::{Case, FlightPoint, OptimiserSettings, PerfError};

use super::reference::{seed_tables, Quantity, SeedEntry};
use super::Seed001Error;

/// Load factor of the thrust-required entries.
pub const THRUST_REQUIRED_LOAD_FACTOR: f64 = 3.0;

/// One computed quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Computed {
    /// The value in the table's unit (`None`: not sustainable, the seed's "—").
    pub value: Option<f64>,
    /// Nozzle angle used, deg (0 in Cases 1–2).
    pub nozzle_deg: f64,
}

/// One comparison row: a table entry, one Case (the `perf tables --json` row).
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonRow {
    /// Table number (I…IX).
    pub table: String,
    /// Mach number.
    pub mach: f64,
    /// Pressure altitude, ft.
    pub altitude_ft: f64,
    /// Power setting.
    pub power: PowerSetting,
    /// Quantity.
    pub quantity: Quantity,
    /// Case 1, 2 or 3.
    pub case: u8,
    /// The seed's value (`None`: "—").
    pub seed_value: Option<f64>,
    /// Ours (`None`: not sustainable).
    pub value: Option<f64>,
    /// The seed's optimum nozzle angle (Case 3 rows only), deg.
    pub seed_nozzle_deg: Option<f64>,
    /// Our nozzle angle, deg.
    pub nozzle_deg: f64,
}

impl ComparisonRow {
    /// Ours − the seed's, when both exist.
    pub fn difference(&self) -> Option<f64> {
        Some(self.value? - self.seed_value?)
    }
}

/// The point of a table entry on `aircraft` at `weight_n` (N).
///
/// # Errors
/// [`PerfError`] from the atmosphere.
pub fn perf_point<'a, A: PointPerformance + ?Sized>(
    aircraft: &'a A,
    entry: &SeedEntry,
    weight_n: f64,
    optimiser: OptimiserSettings,
) -> Result<PerfPoint<'a, A>, PerfError> {
    Ok(PerfPoint {
        aircraft,
        point: FlightPoint::new(entry.mach, ft_to_m(entry.altitude_ft))?,
        power: entry.power,
        weight_n,
        optimiser,
    })
}

/// `quantity` at `p` in `case`.
///
/// # Errors
/// A solver's error.
pub fn compute<A: PointPerformance + ?Sized>(
    p: &PerfPoint<'_, A>,
    quantity: Quantity,
    case: Case,
) -> Result<Computed, PerfError> {
    Ok(match quantity {
        Quantity::SpecificExcessPower(n) => {
            let ps = p.specific_excess_power(f64::from(n), case)?;
            Computed {
                value: Some(ps.ps_m_s / M_PER_FT),
                nozzle_deg: ps.nozzle_rad.to_degrees(),
            }
        }
        Quantity::SustainedLoadFactor | Quantity::SustainedTurnRate => {
            let t = p.sustained_turn(case)?;
            let value = t.load_factor.filter(|n| *n > 1.0).map(|n| {
                if quantity == Quantity::SustainedLoadFactor {
                    n
                } else {
                    t.turn_rate_rad_s.to_degrees()
                }
            });
            Computed {
                value,
                nozzle_deg: t.nozzle_rad.to_degrees(),
            }
        }
        Quantity::ThrustRequired3g => {
            let mil = PerfPoint {
                power: PowerSetting::Military,
                ..*p
            };
            let t = mil.throttle_required_with_nozzle(THRUST_REQUIRED_LOAD_FACTOR, case)?;
            Computed {
                value: t.map(|(throttle, _)| 100.0 * throttle),
                nozzle_deg: t.map_or(0.0, |(_, d)| d.to_degrees()),
            }
        }
    })
}

/// Every entry of Tables I–IX, every Case, on `aircraft` at its own weight.
///
/// # Errors
/// [`Seed001Error`] for the reference file or a failed computation (naming table, quantity and
/// Case).
pub fn compare<A: PointPerformance + ?Sized>(
    aircraft: &A,
    optimiser: OptimiserSettings,
) -> Result<Vec<ComparisonRow>, Seed001Error> {
    let entries = seed_tables()?;
    compare_entries(
        aircraft,
        &entries,
        aircraft.weight_n(),
        optimiser,
        &ALL_CASES,
    )
}

/// Cases 1, 2, 3.
pub const ALL_CASES: [Case; 3] = [Case::Traditional, Case::Complete, Case::Vectored];

/// [`compare`] over given `entries` and `cases` at `weight_n` (N).
///
/// # Errors
/// As [`compare`].
pub fn compare_entries<A: PointPerformance + ?Sized>(
    aircraft: &A,
    entries: &[SeedEntry],
    weight_n: f64,
    optimiser: OptimiserSettings,
    cases: &[Case],
) -> Result<Vec<ComparisonRow>, Seed001Error> {
    let mut rows = Vec::with_capacity(entries.len() * cases.len());
    for e in entries {
        for &case in cases {
            let fail = |source| Seed001Error::Perf {
                table: e.table.clone(),
                quantity: e.quantity.key(),
                case: case.number(),
                source,
            };
            let p = perf_point(aircraft, e, weight_n, optimiser).map_err(fail)?;
            let c = compute(&p, e.quantity, case).map_err(fail)?;
            let i = usize::from(case.number() - 1);
            rows.push(ComparisonRow {
                table: e.table.clone(),
                mach: e.mach,
                altitude_ft: e.altitude_ft,
                power: e.power,
                quantity: e.quantity,
                case: case.number(),
                seed_value: e.cases[i],
                value: c.value,
                seed_nozzle_deg: if case == Case::Vectored {
                    e.nozzle_deg
                } else {
                    None
                },
                nozzle_deg: c.nozzle_deg,
            });
        }
    }
    Ok(rows)
}

/// The weight of a `weight_lb` input, N.
pub fn weight_n_of_lb(weight_lb: f64) -> f64 {
    weight_lb * N_PER_LBF
}
