//! `skyward perf point`: every point-performance quantity of `skyward-perf` at one Mach
//! number, pressure altitude and power setting, for one Case (default 3, the optimum nozzle
//! angle), as text or JSON (issue 10 item 5; the JSON keys are a contract).
//!
//! Inputs are checked before anything is computed ([`aircraft`]): `--mach` and `--alt-ft` on
//! the aircraft's data span (tabular forms) or 0 < M ≤ its Mach limit and [`ranges::PERF_ALT_FT`], `--weight-lb` on [`ranges::PERF_WEIGHT_LB`],
//! the point against the aircraft's q limit (exit 2 naming the flags), `--case` 1…3 by clap.

use std::collections::BTreeMap;

pub mod aircraft;
pub mod calibrate;
pub mod envelope;
pub mod tables;

use clap::{Args, Subcommand, ValueEnum};
use serde::Serialize;
use skyward_aircraft::{PerfAircraft, PointPerformance, PowerSetting};
use skyward_core::units::{
    ft_to_m, m_s_to_kt, KG_PER_LB, M_PER_FT, M_PER_NMI, N_PER_LBF, PA_PER_PSF,
};
use skyward_perf::quantities::PerfPoint;
use skyward_perf::{
    Case, Constraint, FlightPoint, Method, NozzleBounds, OptimiserSettings, PerfError,
};

use crate::error::{CliError, RunError};
use crate::output::{print_json, Stdout};
use crate::ranges;
use skyward_data::format::num;

/// Load factors of the `ps_fps` object.
const PS_LOAD_FACTORS: [u8; 4] = [1, 3, 5, 9];
/// Load factor of `thrust_required_pct_3g`.
const THRUST_REQUIRED_LOAD_FACTOR: f64 = 3.0;

/// `skyward perf …`.
#[derive(Debug, Subcommand)]
pub enum PerfCommand {
    /// Every performance quantity at one point: P_s at 1, 3, 5, 9 g, sustained load factor and
    /// turn rate, instantaneous turn rate, corner speed, thrust required for a 3 g sustained
    /// turn, the optimum nozzle angle and the limiting constraint.
    Point(PointArgs),
    /// P_s on a Mach × pressure-altitude grid for several load factors and Cases 1–3, the
    /// sustained envelope (P_s = 0) per load factor and turn-rate-vs-Mach doghouse charts, as
    /// text, CSV and SVG.
    Envelope(Box<envelope::EnvelopeArgs>),
    /// The seed's Tables I–IX, every row and Case, seed vs ours side by side, and the
    /// acceptance checks with every entry that misses and why.
    Tables(tables::TablesArgs),
    /// Fit a tabular fighter's drag polar on Case 1 of Tables I–IX; print the fitted
    /// parameters and the residuals; `--write FILE` writes the calibrated aircraft file.
    Calibrate(calibrate::CalibrateArgs),
}

/// Power setting flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PowerArg {
    /// Military (maximum dry) power.
    Mil,
    /// Maximum afterburner.
    MaxAb,
}

/// Optimiser flag (`--method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Brent's bounded minimiser (default).
    Brent,
    /// The seed's equal-interval search (2° step) with one three-point quadratic step.
    Seed,
}

/// Nozzle range flag (`--nozzle`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NozzleArg {
    /// −60°…+60°, as the seed's Tables I–IX.
    Unconstrained,
    /// ± the aircraft's hardware limit (±20° for the F-15 STOL/MTD).
    Hardware,
}

/// `skyward perf point`.
#[derive(Debug, Args)]
pub struct PointArgs {
    /// Aircraft: a bundled point-performance aircraft (`f15-stol-simple`, `f15-stol`) or a
    /// `fighter_tvc`/`fighter_tvc_simple` TOML file.
    #[arg(long, default_value = "f15-stol-simple")]
    pub aircraft: String,
    /// Mach number, 0 < M ≤ the aircraft's Mach limit (2.5 for the F-15).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub mach: f64,
    /// Pressure altitude, ft, −1,000…100,000.
    #[arg(long = "alt-ft", value_name = "FT", allow_hyphen_values = true)]
    pub alt_ft: f64,
    /// Power setting.
    #[arg(long, value_enum)]
    pub power: PowerArg,
    /// Case: 1 traditional equations, 2 complete without vectoring, 3 optimum nozzle angle.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(1..=3))]
    pub case: u8,
    /// Weight, lb (default: the aircraft file's), 1,000…500,000.
    #[arg(long = "weight-lb", value_name = "LB", allow_hyphen_values = true)]
    pub weight_lb: Option<f64>,
    /// An extra load factor for P_s (key `ps_at_load_factor_fps`), 0 < n ≤ 20.
    #[arg(long = "load-factor", value_name = "N", allow_hyphen_values = true)]
    pub load_factor: Option<f64>,
    /// Case-3 optimiser of the nozzle angle.
    #[arg(long, value_enum, default_value_t = MethodArg::Brent)]
    pub method: MethodArg,
    /// Nozzle-angle range of the Case-3 optimisation.
    #[arg(long, value_enum, default_value_t = NozzleArg::Unconstrained)]
    pub nozzle: NozzleArg,
    /// Print one JSON object (keys: mach, altitude_ft, power, case, ps_fps, …).
    #[arg(long)]
    pub json: bool,
}

/// The `perf point --json` report (issue 10 item 5). `null` marks a quantity that does not
/// exist at the point (a turn that cannot be sustained, no corner speed below M_max).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointReport {
    mach: f64,
    /// Pressure altitude, ft.
    altitude_ft: f64,
    /// `mil` or `max-ab`.
    power: &'static str,
    case: u8,
    /// P_s, ft/s, keyed by load factor `"1"`, `"3"`, `"5"`, `"9"`; `null` where the load
    /// factor is not attainable (it needs more than C_Lmax, or exceeds n_max).
    ps_fps: BTreeMap<String, Option<f64>>,
    sustained_load_factor: Option<f64>,
    sustained_turn_rate_dps: f64,
    instantaneous_turn_rate_dps: f64,
    corner_speed_kt: Option<f64>,
    /// Military throttle, %, for a sustained 3 g turn (`null`: not sustainable at military).
    thrust_required_pct_3g: Option<f64>,
    /// Nozzle deflection of the sustained turn, deg (0 in Cases 1–2).
    nozzle_deg: f64,
    /// What limits the sustained turn: `thrust`, `cl_max`, `load_factor`, `nozzle`.
    limited_by: &'static str,
    /// What limits the instantaneous turn: `cl_max` or `load_factor`.
    instantaneous_limited_by: &'static str,
    /// Level acceleration at 1 g, V̇ = g·P_s(1 g)/V, ft/s² (§6.2; Case 3 at its δN*).
    level_acceleration_fps2: f64,
    /// Rate of climb at this true airspeed (non-accelerating climb, eqs 55/58: ḣ = P_s(1 g)),
    /// ft/min.
    climb_rate_ft_min: f64,
    /// Military throttle for level 1 g cruise, % (§6.2–6.3; Case 3 minimised over δN);
    /// `null` when military thrust cannot hold level flight.
    cruise_throttle_pct: Option<f64>,
    /// Nozzle deflection of that cruise, deg.
    cruise_nozzle_deg: Option<f64>,
    /// Specific range at that cruise, V / fuel flow, nmi per lb of fuel.
    specific_range_nmi_per_lb: Option<f64>,
    /// What limits the cruise: `null`, or `thrust` when it is not possible at military.
    cruise_limited_by: Option<&'static str>,
    /// P_s at `--load-factor`, ft/s (absent without the flag).
    #[serde(skip_serializing_if = "Option::is_none")]
    ps_at_load_factor_fps: Option<f64>,
}

/// Run `skyward perf …`.
pub fn run(cmd: &PerfCommand) -> Result<(), CliError> {
    match cmd {
        PerfCommand::Point(args) => point(args),
        PerfCommand::Envelope(args) => envelope::run(args),
        PerfCommand::Tables(args) => tables::run(args),
        PerfCommand::Calibrate(args) => calibrate::run(args),
    }
}

fn perf_error(e: PerfError) -> CliError {
    match e {
        PerfError::OutsideEnvelope {
            limit: Constraint::DynamicPressure,
            value,
            max,
            ..
        } => CliError::bad_argument(
            "--mach/--alt-ft",
            format!(
                "dynamic pressure {} lb/ft² exceeds the aircraft's limit {} lb/ft²",
                num((value / PA_PER_PSF).round()),
                num((max / PA_PER_PSF).round())
            ),
        ),
        PerfError::OutsideEnvelope { .. } => CliError::bad_argument("--mach", e.to_string()),
        PerfError::InvalidMach { .. } => CliError::bad_argument("--mach", e.to_string()),
        other => RunError::Perf(other).into(),
    }
}

fn point(args: &PointArgs) -> Result<(), CliError> {
    let aircraft = aircraft::resolve_aircraft(&args.aircraft)?;
    let report = point_report(args, &aircraft)?;
    if args.json {
        return print_json(&report);
    }
    print_text(&report, aircraft.name())
}

/// The `perf point` report of `aircraft` (already resolved from `args.aircraft`, or given
/// otherwise, e.g. edited in Python) at the point `args` names, every input checked first.
///
/// # Errors
/// Exit 2 naming the flag for an input out of range, 1 for a failed computation.
pub fn point_report(args: &PointArgs, aircraft: &PerfAircraft) -> Result<PointReport, CliError> {
    let limits = aircraft.limits();
    let power = match args.power {
        PowerArg::Mil => PowerSetting::Military,
        PowerArg::MaxAb => PowerSetting::MaxAfterburner,
    };
    aircraft::check_power(aircraft, power)?;
    let (mach, alt_ft) = aircraft::check_point(aircraft, power, args.mach, args.alt_ft)?;
    let weight_n = match args.weight_lb {
        Some(w) => ranges::PERF_WEIGHT_LB.check(w)? * N_PER_LBF,
        None => aircraft.weight_n(),
    };
    let flight_point = FlightPoint::new(mach, ft_to_m(alt_ft)).map_err(perf_error)?;
    flight_point.check_envelope(&limits).map_err(perf_error)?;
    let case = Case::from_number(args.case).unwrap_or(Case::Vectored);
    let p = PerfPoint {
        aircraft: aircraft.as_ref(),
        point: flight_point,
        power,
        weight_n,
        optimiser: OptimiserSettings {
            method: match args.method {
                MethodArg::Brent => Method::Brent,
                MethodArg::Seed => Method::SeedSearch { step_deg: 2 },
            },
            nozzle: match args.nozzle {
                NozzleArg::Unconstrained => NozzleBounds::Unconstrained,
                NozzleArg::Hardware => NozzleBounds::Hardware,
            },
        },
    };
    let load_factor = args
        .load_factor
        .map(|n| ranges::PERF_LOAD_FACTOR.check(n))
        .transpose()?;
    let mut report = report(&p, alt_ft, args.case, case).map_err(perf_error)?;
    if let Some(n) = load_factor {
        let ps = p.specific_excess_power(n, case).map_err(perf_error)?;
        report.ps_at_load_factor_fps = Some(ps.ps_m_s / M_PER_FT);
    }
    Ok(report)
}

fn report(
    p: &PerfPoint<'_, dyn PointPerformance + Send + Sync>,
    alt_ft: f64,
    case_number: u8,
    case: Case,
) -> Result<PointReport, PerfError> {
    let ft = |m: f64| m / M_PER_FT;
    let mut ps_fps = BTreeMap::new();
    for n in PS_LOAD_FACTORS {
        let ps = p.specific_excess_power(f64::from(n), case)?;
        let attainable = !matches!(
            ps.limited_by,
            Some(Constraint::ClMax | Constraint::LoadFactor)
        );
        ps_fps.insert(n.to_string(), attainable.then(|| ft(ps.ps_m_s)));
    }
    let sustained = p.sustained_turn(case)?;
    let instantaneous = p.instantaneous_turn(case)?;
    // The military throttle for a 3 g turn (spec §8: the afterburner is never throttled).
    let mil = PerfPoint {
        power: PowerSetting::Military,
        ..*p
    };
    let thrust_required = mil.throttle_required(THRUST_REQUIRED_LOAD_FACTOR, case)?;
    let one_g = p.specific_excess_power(1.0, case)?;
    let cruise = mil.throttle_required_with_nozzle(1.0, case)?;
    let specific_range = cruise.map(|(throttle, _)| {
        let full = p.aircraft.thrust(
            p.point.mach,
            p.point.pressure_altitude_m,
            PowerSetting::Military,
        );
        let fuel_kg_s = p.aircraft.fuel_flow_at_kg_s(
            throttle * full.net_n,
            throttle,
            PowerSetting::Military,
            p.point.mach,
            p.point.pressure_altitude_m,
        );
        // m per kg → nmi per lb.
        p.point.tas_m_s / fuel_kg_s / M_PER_NMI * KG_PER_LB
    });
    Ok(PointReport {
        mach: p.point.mach,
        altitude_ft: alt_ft,
        power: p.power.as_str(),
        case: case_number,
        ps_fps,
        sustained_load_factor: sustained.load_factor,
        sustained_turn_rate_dps: sustained.turn_rate_rad_s.to_degrees(),
        instantaneous_turn_rate_dps: instantaneous.turn_rate_rad_s.to_degrees(),
        corner_speed_kt: p.corner_speed_m_s(case)?.map(m_s_to_kt),
        thrust_required_pct_3g: thrust_required.map(|t| 100.0 * t),
        nozzle_deg: sustained.nozzle_rad.to_degrees(),
        limited_by: sustained.limited_by.as_str(),
        instantaneous_limited_by: instantaneous.limited_by.as_str(),
        level_acceleration_fps2: ft(skyward_perf::G_M_S2 * one_g.ps_m_s / p.point.tas_m_s),
        climb_rate_ft_min: ft(one_g.ps_m_s) * 60.0,
        cruise_throttle_pct: cruise.map(|(t, _)| 100.0 * t),
        cruise_nozzle_deg: cruise.map(|(_, d)| d.to_degrees()),
        specific_range_nmi_per_lb: specific_range,
        cruise_limited_by: cruise.is_none().then_some(Constraint::Thrust.as_str()),
        ps_at_load_factor_fps: None,
    })
}

fn print_text(r: &PointReport, name: &str) -> Result<(), CliError> {
    let mut out = Stdout::new();
    out.line(&format!(
        "{name}: Mach {:.3} at {:.0} ft pressure altitude, power {}, case {}",
        r.mach, r.altitude_ft, r.power, r.case
    ))?;
    let opt =
        |v: Option<f64>, digits: usize| v.map_or("—".to_string(), |v| format!("{v:.digits$}"));
    for (n, ps) in &r.ps_fps {
        out.line(&format!(
            "P_s at {n} g               {:>10} ft/s",
            opt(*ps, 2)
        ))?;
    }
    out.line(&format!(
        "sustained load factor    {:>10} (limited by {})",
        opt(r.sustained_load_factor, 4),
        r.limited_by
    ))?;
    out.line(&format!(
        "sustained turn rate      {:>10.3} deg/s",
        r.sustained_turn_rate_dps
    ))?;
    out.line(&format!(
        "instantaneous turn rate  {:>10.3} deg/s (limited by {})",
        r.instantaneous_turn_rate_dps, r.instantaneous_limited_by
    ))?;
    out.line(&format!(
        "corner speed             {:>10} kt",
        opt(r.corner_speed_kt, 1)
    ))?;
    out.line(&format!(
        "thrust required, 3 g     {:>10} % military",
        opt(r.thrust_required_pct_3g, 1)
    ))?;
    out.line(&format!(
        "nozzle angle (sustained) {:>10.3} deg",
        r.nozzle_deg
    ))?;
    out.line(&format!(
        "level acceleration, 1 g  {:>10.2} ft/s²",
        r.level_acceleration_fps2
    ))?;
    out.line(&format!(
        "climb rate at this TAS   {:>10.0} ft/min",
        r.climb_rate_ft_min
    ))?;
    out.line(&format!(
        "cruise throttle, 1 g     {:>10} % military{}",
        opt(r.cruise_throttle_pct, 1),
        r.cruise_limited_by
            .map_or(String::new(), |l| format!(" (limited by {l})"))
    ))?;
    out.line(&format!(
        "specific range           {:>10} nmi/lb",
        opt(r.specific_range_nmi_per_lb, 4)
    ))?;
    if let Some(ps) = r.ps_at_load_factor_fps {
        out.line(&format!("P_s at --load-factor     {ps:>10.2} ft/s"))?;
    }
    out.finish()
}
