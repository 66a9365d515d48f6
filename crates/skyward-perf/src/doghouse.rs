//! The turn-rate-vs-Mach ("doghouse") chart data at one pressure altitude (issue 10 item 5;
//! seed 001 §6.7–6.10, §8): per Case, the sustained turn rate (P_s = 0), the lift-limited
//! instantaneous turn rate (C_Lmax, with the thrust lift of Cases 2–3), the corner speed; for
//! all Cases the structural (n_max) line and the q and Mach limits; and the P_s field over
//! (Mach, turn rate) from which P_s lines are contoured.
//!
//! Turn rates are level-turn rates χ̇ = g·√(n² − 1)/V ([`turn_rate_rad_s`]); a point of the
//! P_s field at turn rate ω flies n = √(1 + (ωV/g)²).

use skyward_aircraft::PointPerformance;

use crate::case::{Case, Constraint};
use crate::error::PerfError;
use crate::grid::{is_no_balance, ps_sample_within, Axis, PointSettings, Progress};
use crate::point::FlightPoint;
use crate::quantities::{turn_rate_rad_s, SustainedTurn};
use crate::G_M_S2;

/// What a doghouse is computed for.
#[derive(Debug, Clone, PartialEq)]
pub struct DoghouseSpec {
    /// Pressure altitude, m.
    pub pressure_altitude_m: f64,
    /// Mach axis of the lines and of the P_s field.
    pub mach: Axis,
    /// Number of turn-rate values of the P_s field (0 to [`Doghouse::turn_rate_axis_rad_s`]'s
    /// top, chosen from the lines), ≥ 2.
    pub turn_rate_count: usize,
    /// Cases.
    pub cases: Vec<Case>,
    /// Power, weight, optimiser.
    pub settings: PointSettings,
}

/// The lines of one Case at one Mach number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoghousePoint {
    /// Mach number.
    pub mach: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// The maximum sustained turn (P_s = 0, or capped by C_Lmax / n_max).
    pub sustained: SustainedTurn,
    /// Lift-limited load factor (C_Lmax, uncapped by n_max).
    pub lift_limit_load_factor: f64,
    /// Lift-limited turn rate, rad/s.
    pub lift_limit_turn_rate_rad_s: f64,
    /// Structure-limited turn rate (n_max), rad/s.
    pub structure_limit_turn_rate_rad_s: f64,
    /// The point's Mach or q limit, if it breaks one.
    pub outside: Option<Constraint>,
}

impl DoghousePoint {
    /// The instantaneous turn rate: the lower of the lift and structure limits, rad/s.
    pub fn instantaneous_turn_rate_rad_s(&self) -> f64 {
        self.lift_limit_turn_rate_rad_s
            .min(self.structure_limit_turn_rate_rad_s)
    }
}

/// The corner point: where the lift limit reaches n_max (spec §8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Mach number.
    pub mach: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Turn rate there, g·√(n_max² − 1)/V, rad/s.
    pub turn_rate_rad_s: f64,
}

/// The doghouse of one Case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseDoghouse {
    /// Case.
    pub case: Case,
    /// One point per Mach of the spec's axis.
    pub points: Vec<DoghousePoint>,
    /// Corner speed (`None`: the lift limit stays below n_max up to the Mach limit).
    pub corner: Option<Corner>,
    /// P_s, m/s, row-major over (turn-rate rows, Mach columns).
    pub ps_field_m_s: Vec<f64>,
    /// Whether each field cell is attainable (within C_Lmax, n_max, q and Mach limits).
    pub ps_attainable: Vec<bool>,
}

/// The doghouse data at one altitude (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Doghouse {
    /// What was computed.
    pub spec: DoghouseSpec,
    /// Turn-rate axis of the P_s fields, rad/s.
    pub turn_rate_axis_rad_s: Axis,
    /// Mach at which q reaches q_max at this altitude (`None` beyond the Mach axis).
    pub qbar_limit_mach: Option<f64>,
    /// Structural load factor n_max.
    pub load_factor_max: f64,
    /// One entry per Case of the spec.
    pub cases: Vec<CaseDoghouse>,
}

/// Compute the doghouse of `spec`, in parallel; `progress` counts finished units (Mach points
/// per Case, then field cells per Case).
///
/// # Errors
/// [`PerfError::InvalidAxis`] for fewer than two turn rates; a failing point as
/// [`PerfError::AtPoint`].
pub fn doghouse<A: PointPerformance + Sync + ?Sized>(
    aircraft: &A,
    spec: DoghouseSpec,
    progress: Progress<'_>,
) -> Result<Doghouse, PerfError> {
    let altitude_m = spec.pressure_altitude_m;
    let limits = aircraft.limits();
    let n_mach = spec.mach.count;
    let n_case = spec.cases.len();
    let at = |mach: f64, n: f64, case: Case, e: PerfError| PerfError::AtPoint {
        mach,
        pressure_altitude_m: altitude_m,
        load_factor: n,
        case: case.number(),
        source: Box::new(e),
    };
    // 1. The lines, one job per (Case, Mach).
    let lines = skyward_batch::run_batch(n_case * n_mach, 0, progress, |i, _rng| {
        let (case, mach) = (spec.cases[i / n_mach], spec.mach.value(i % n_mach));
        let point = FlightPoint::new(mach, altitude_m).map_err(|e| at(mach, 1.0, case, e))?;
        let p = spec.settings.at(aircraft, point);
        let sustained = match p.sustained_turn(case) {
            Err(e) if is_no_balance(&e) => SustainedTurn {
                load_factor: None,
                turn_rate_rad_s: 0.0,
                nozzle_rad: 0.0,
                limited_by: Constraint::ClMax,
            },
            other => other.map_err(|e| at(mach, 1.0, case, e))?,
        };
        let (n_lift, _) = p
            .lift_limited_load_factor(case)
            .map_err(|e| at(mach, 1.0, case, e))?;
        let outside = match point.check_envelope(&limits) {
            Err(PerfError::OutsideEnvelope { limit, .. }) => Some(limit),
            _ => None,
        };
        Ok::<_, PerfError>(DoghousePoint {
            mach,
            tas_m_s: point.tas_m_s,
            sustained,
            lift_limit_load_factor: n_lift,
            lift_limit_turn_rate_rad_s: turn_rate_rad_s(n_lift, point.tas_m_s),
            structure_limit_turn_rate_rad_s: turn_rate_rad_s(limits.load_factor_max, point.tas_m_s),
            outside,
        })
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    // 2. The turn-rate axis: 0 to 10 % above the highest instantaneous rate within limits.
    let top = lines
        .iter()
        .filter(|p| p.outside.is_none())
        .map(DoghousePoint::instantaneous_turn_rate_rad_s)
        .fold(0.0_f64, f64::max);
    let top = if top > 0.0 { 1.1 * top } else { 0.1 };
    let turn_rate_axis_rad_s = Axis::new("turn_rate_rad_s", 0.0, top, spec.turn_rate_count)?;
    // 3. The P_s fields, one job per (Case, turn rate, Mach).
    let n_rate = turn_rate_axis_rad_s.count;
    let per_case = n_rate * n_mach;
    let done_lines = n_case * n_mach;
    let offset = |done: usize| {
        if let Some(report) = progress {
            report(done_lines + done);
        }
    };
    let cells = skyward_batch::run_batch(n_case * per_case, 0, Some(&offset), |i, _rng| {
        let case = spec.cases[i / per_case];
        let (rate, m) = ((i % per_case) / n_mach, i % n_mach);
        let mach = spec.mach.value(m);
        let line = &lines[(i / per_case) * n_mach + m];
        let omega = turn_rate_axis_rad_s.value(rate);
        let n = (1.0 + (omega * line.tas_m_s / G_M_S2).powi(2)).sqrt();
        let point = FlightPoint::new(mach, altitude_m).map_err(|e| at(mach, n, case, e))?;
        let p = spec.settings.at(aircraft, point);
        // The line's lift limit is the one ps_sample would compute (same Case, same point).
        let s = ps_sample_within(&p, n, case, line.lift_limit_load_factor)
            .map_err(|e| at(mach, n, case, e))?;
        Ok::<_, PerfError>((s.ps_m_s, s.attainable()))
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    // 4. Per Case: corner speed and the field.
    let mut cases = Vec::with_capacity(n_case);
    for (c, &case) in spec.cases.iter().enumerate() {
        let point = FlightPoint::new(spec.mach.value(0), altitude_m)
            .map_err(|e| at(spec.mach.value(0), 1.0, case, e))?;
        let p = spec.settings.at(aircraft, point);
        let corner = p
            .corner_speed_m_s(case)
            .map_err(|e| at(point.mach, limits.load_factor_max, case, e))?
            .map(|tas_m_s| Corner {
                mach: tas_m_s * point.mach / point.tas_m_s,
                tas_m_s,
                turn_rate_rad_s: turn_rate_rad_s(limits.load_factor_max, tas_m_s),
            });
        let field = &cells[c * per_case..(c + 1) * per_case];
        cases.push(CaseDoghouse {
            case,
            points: lines[c * n_mach..(c + 1) * n_mach].to_vec(),
            corner,
            ps_field_m_s: field.iter().map(|f| f.0).collect(),
            ps_attainable: field.iter().map(|f| f.1).collect(),
        });
    }
    // The q limit: q = 0.7·p·M² grows with M², so M_q = M·√(q_max/q) at any M of the axis.
    let probe = FlightPoint::new(spec.mach.max, altitude_m)
        .map_err(|e| at(spec.mach.max, 1.0, Case::Traditional, e))?;
    let qbar_limit_mach = Some(probe.mach * (limits.qbar_max_pa / probe.qbar_pa).sqrt())
        .filter(|m| *m <= spec.mach.max);
    Ok(Doghouse {
        spec,
        turn_rate_axis_rad_s,
        qbar_limit_mach,
        load_factor_max: limits.load_factor_max,
        cases,
    })
}
