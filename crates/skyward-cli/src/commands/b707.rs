//! `skyward b707 …`: the Boeing 707-320B 6-DOF model of seed 000 — trim, level maximum speed,
//! the Table 5-1 idle decelerations and the Table 5-2 climb beside the thesis' numbers, and
//! free runs of a scenario file.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde::Serialize;
use skyward_atmos::AtmosphereModel;
use skyward_core::units::{
    deg_to_rad, ft_to_m, kg_to_lb, kt_to_m_s, m_s_to_ft_min, m_s_to_kt, m_to_ft, m_to_nmi,
    n_to_lbf, rad_to_deg,
};
use skyward_sim::{
    trim, Environment, JetTransportSim, SimError, SimSettings, TransportModel, TrimRequest,
    TrimResult, TrimSpeed, TrimTurn,
};
use skyward_studies::seed000::climb::{
    max_thrust_climb, table_5_2_rows, ClimbSchedule, ClimbTableRow,
};
use skyward_studies::seed000::decel::{level_idle_deceleration, table_5_1_cases, DecelCase};
use skyward_studies::seed000::fly::{fly, FlightRun, Sample, Scenario};
use skyward_studies::seed000::vmax::level_max_speed;
use skyward_studies::sink::RunEnd;

use crate::args::{finite_f64, AtmosphereArg, IntegratorArg};
use crate::error::{CliError, RunError};
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::ranges::{
    B707_ALT_FT, B707_DT_S, B707_FROM_KT, B707_TO_KT, B707_WEIGHT_LB, TRIM_BANK_DEG, TRIM_CAS_KT,
    TRIM_GAMMA_DEG, TRIM_MACH, TRIM_TAS_KT,
};
use crate::writers::{Columns, CsvStream};
use skyward_data::format::{fixed, num};

/// `skyward b707 …` subcommands.
#[derive(Debug, Subcommand)]
pub enum B707Command {
    /// Level-flight idle deceleration with altitude held by the autopilot (seed Table 5-1).
    ///
    /// Prints the cumulative time at each TAS breakpoint; at a Table 5-1 altitude also the
    /// thesis' MIT-simulator and airline-simulator times with our error.
    Decel(DecelArgs),
    /// Maximum-thrust climb at 320 KIAS then Mach 0.78 (seed Table 5-2).
    ///
    /// Time and distance from 11,000 ft at every 2,000 ft beside the thesis' simulator and the
    /// 707-300 operating-manual values (as increments from 11,000 ft, the thesis' own basis).
    Climb(ClimbArgs),
    /// Steady-state trim: α, θ, elevator, throttle (and spoilers) for an altitude, airspeed,
    /// flight-path angle and optional steady level turn.
    Trim(TrimArgs),
    /// Level-flight maximum speed (max thrust = drag) at an altitude.
    Vmax(VmaxArgs),
    /// Free run of a scenario file from a trimmed start with the autopilot holding targets.
    Fly(FlyArgs),
}

/// Model options shared by the 707 commands.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Aircraft file (jet_transport_seed000 model form) or bundled name.
    #[arg(long, value_name = "FILE|NAME", default_value = "b707-320b")]
    pub aircraft: String,
    /// The aircraft as TOML text instead of `aircraft` (no flag: set by the Python binding
    /// for an `Aircraft` edited in memory; errors name it `<toml>`).
    #[arg(skip)]
    pub aircraft_toml: Option<String>,
    /// Gross weight, lb, 1,000…2,000,000 (default: the command's thesis weight, else the
    /// file's).
    #[arg(long = "weight-lb", value_name = "LB", value_parser = finite_f64, allow_hyphen_values = true)]
    pub weight_lb: Option<f64>,
    /// Atmosphere: the thesis' fast fits (default, as in the validation) or US 1976.
    #[arg(long, value_enum, default_value_t = AtmosphereArg::Seed000Fast)]
    pub atmosphere: AtmosphereArg,
    /// Integrator: RK4 (default) or the seed's AB2/rectangular scheme.
    #[arg(long, value_enum, default_value_t = IntegratorArg::Rk4)]
    pub integrator: IntegratorArg,
    /// Step size, s, 0.0001…0.2.
    #[arg(long = "dt-s", value_name = "S", default_value_t = 0.02, value_parser = finite_f64, allow_hyphen_values = true)]
    pub dt_s: f64,
}

/// `skyward b707 decel`.
#[derive(Debug, Args)]
pub struct DecelArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitude, ft, 0…45,000 (a Table 5-1 altitude adds the thesis' times).
    #[arg(long = "alt-ft", value_parser = finite_f64, allow_hyphen_values = true, required_unless_present = "table_5_1")]
    alt_ft: Option<f64>,
    /// Starting TAS, kt, 0 < v ≤ 700.
    #[arg(long = "from-kt", value_parser = finite_f64, allow_hyphen_values = true, required_unless_present = "table_5_1")]
    from_kt: Option<f64>,
    /// Final TAS, kt, 0 < v < --from-kt.
    #[arg(long = "to-kt", value_parser = finite_f64, allow_hyphen_values = true, required_unless_present = "table_5_1")]
    to_kt: Option<f64>,
    /// Run all six rows of Table 5-1.
    #[arg(long = "table-5-1", conflicts_with_all = ["alt_ft", "from_kt", "to_kt"])]
    table_5_1: bool,
    /// JSON output.
    #[arg(long)]
    json: bool,
}

/// `skyward b707 climb`.
#[derive(Debug, Args)]
pub struct ClimbArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Compare with Table 5-2 (the schedule is always Table 5-2's: 320 KIAS, M 0.78,
    /// 11,000 → 35,000 ft, 230,000 lb unless --weight-lb).
    #[arg(long = "table-5-2")]
    table_5_2: bool,
    /// JSON output.
    #[arg(long)]
    json: bool,
}

/// Exactly one trim speed.
#[derive(Debug, Clone, Args)]
#[group(required = true, multiple = false)]
pub struct TrimSpeedArg {
    /// Mach number, 0.05…0.98.
    #[arg(long, value_parser = finite_f64, allow_hyphen_values = true)]
    mach: Option<f64>,
    /// Calibrated airspeed, kt, 30…600.
    #[arg(long = "cas-kt", value_parser = finite_f64, allow_hyphen_values = true)]
    cas_kt: Option<f64>,
    /// True airspeed, kt, 30…700.
    #[arg(long = "tas-kt", value_parser = finite_f64, allow_hyphen_values = true)]
    tas_kt: Option<f64>,
}

/// `skyward b707 trim`.
#[derive(Debug, Args)]
pub struct TrimArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Altitude, ft, 0…45,000.
    #[arg(long = "alt-ft", value_parser = finite_f64, allow_hyphen_values = true)]
    alt_ft: f64,
    #[command(flatten)]
    speed: TrimSpeedArg,
    /// Flight-path angle, deg (positive climbing), -15…15.
    #[arg(long = "gamma-deg", default_value_t = 0.0, value_parser = finite_f64, allow_hyphen_values = true)]
    gamma_deg: f64,
    /// Steady level turn at this bank angle, deg (positive right), -60…60.
    #[arg(long = "bank-deg", value_parser = finite_f64, allow_hyphen_values = true, conflicts_with = "gamma_deg")]
    bank_deg: Option<f64>,
    /// JSON output.
    #[arg(long)]
    json: bool,
}

/// `skyward b707 vmax`.
#[derive(Debug, Args)]
pub struct VmaxArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitude, ft, 0…45,000.
    #[arg(long = "alt-ft", value_parser = finite_f64, allow_hyphen_values = true)]
    alt_ft: f64,
    /// JSON output.
    #[arg(long)]
    json: bool,
}

/// `skyward b707 fly`.
#[derive(Debug, Args)]
pub struct FlyArgs {
    /// Scenario TOML file.
    scenario: PathBuf,
    /// Write the time history here (CSV, unit-suffixed columns, one row per output interval);
    /// created before the run (exit 2 when it cannot be).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// JSON summary on stdout.
    #[arg(long)]
    json: bool,
}

/// Run `skyward b707 …`.
pub fn run(cmd: &B707Command) -> Result<(), CliError> {
    match cmd {
        B707Command::Decel(a) => decel(a),
        B707Command::Climb(a) => climb(a),
        B707Command::Trim(a) => trim_cmd(a),
        B707Command::Vmax(a) => vmax(a),
        B707Command::Fly(a) => fly_cmd(a),
    }
}

/// The model, environment and settings from the shared flags, at `default_weight_lb` unless
/// `--weight-lb` is given.
fn setup(
    m: &ModelArgs,
    default_weight_lb: Option<f64>,
) -> Result<(JetTransportSim, Environment, SimSettings), CliError> {
    // Flags first (cheap, exit 2), then the file.
    let weight_lb = m.weight_lb.map(|w| B707_WEIGHT_LB.check(w)).transpose()?;
    let dt_s = B707_DT_S.check(m.dt_s)?;
    let aircraft = match &m.aircraft_toml {
        Some(text) => skyward_aircraft::parse_jet_transport(text, "<toml>")?,
        None => skyward_aircraft::load_jet_transport(&m.aircraft)?,
    };
    let mut model = JetTransportSim::new(aircraft);
    if let Some(w) = weight_lb.or(default_weight_lb) {
        model = model.with_weight_lb(w);
    }
    let (env, mut settings) = match m.atmosphere {
        AtmosphereArg::Seed000Fast => (Environment::seed000(), SimSettings::seed000()),
        AtmosphereArg::Us1976 => (
            Environment {
                atmosphere: AtmosphereModel::default(),
                ..Environment::default()
            },
            SimSettings::default(),
        ),
    };
    settings.dt_s = dt_s;
    settings.integrator = m.integrator.into();
    Ok((model, env, settings))
}

/// Table 5-1 thesis times at the chosen breakpoints, relative to the first one; `None` where a
/// breakpoint is not a table breakpoint.
fn thesis_times(case: Option<&DecelCase>, tas_kt: &[f64]) -> Vec<(Option<f64>, Option<f64>)> {
    let Some(c) = case else {
        return vec![(None, None); tas_kt.len()];
    };
    let find = |kt: f64| c.tas_kt.iter().position(|&t| (t - kt).abs() < 1e-9);
    let base = tas_kt.first().and_then(|&k| find(k));
    tas_kt
        .iter()
        .map(|&kt| match (base, find(kt)) {
            (Some(b), Some(i)) => (
                Some(c.mit_s[i] - c.mit_s[b]),
                Some(c.american_airlines_s[i] - c.american_airlines_s[b]),
            ),
            _ => (None, None),
        })
        .collect()
}

/// One idle deceleration (`b707 decel --json`, or one row of `--table-5-1`).
#[derive(Debug, Clone, PartialEq, Serialize)]
struct DecelReport {
    /// Altitude held, ft.
    altitude_ft: f64,
    /// Largest altitude deviation during the run, ft.
    max_altitude_error_ft: f64,
    /// Cumulative time at each TAS breakpoint.
    breakpoints: Vec<DecelBreakpoint>,
}

/// One TAS breakpoint of a deceleration: ours and the thesis' cumulative times, s.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct DecelBreakpoint {
    tas_kt: f64,
    time_s: f64,
    /// Thesis Table 5-1 column B (MIT simulator); none off the table's breakpoints.
    thesis_mit_s: Option<f64>,
    /// Thesis Table 5-1 column A (airline simulator).
    thesis_airline_s: Option<f64>,
}

/// `b707 decel --table-5-1 --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct Table51Report {
    rows: Vec<DecelReport>,
}

fn decel_row(
    model: &JetTransportSim,
    env: &Environment,
    settings: &SimSettings,
    alt_ft: f64,
    tas_kt: &[f64],
    case: Option<&DecelCase>,
) -> Result<DecelReport, CliError> {
    let tas: Vec<f64> = tas_kt.iter().map(|&k| kt_to_m_s(k)).collect();
    let r = level_idle_deceleration(
        model,
        env,
        settings,
        &model.autopilot_gains(),
        ft_to_m(alt_ft),
        &tas,
    )?;
    let thesis = thesis_times(case, tas_kt);
    let breakpoints = tas_kt
        .iter()
        .zip(&r.times_s)
        .zip(&thesis)
        .map(|((&tas_kt, &time_s), &(mit, aa))| DecelBreakpoint {
            tas_kt,
            time_s,
            thesis_mit_s: mit,
            thesis_airline_s: aa,
        })
        .collect();
    Ok(DecelReport {
        altitude_ft: alt_ft,
        max_altitude_error_ft: m_to_ft(r.max_altitude_error_m),
        breakpoints,
    })
}

fn print_decel(out: &mut Stdout, row: &DecelReport) -> Result<(), CliError> {
    out.line(&format!(
        "{:.0} ft (altitude held within {:.1} ft)",
        row.altitude_ft, row.max_altitude_error_ft
    ))?;
    out.line("  tas_kt   ours_s   thesis_mit_s   error_%   thesis_airline_s")?;
    for b in &row.breakpoints {
        let err = match b.thesis_mit_s {
            Some(m) if m > 0.0 => format!("{:+7.1}", 100.0 * (b.time_s - m) / m),
            _ => "      -".into(),
        };
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.0}"));
        out.line(&format!(
            "  {:>6.0}   {:>6.1}   {:>12}   {}   {:>16}",
            b.tas_kt,
            b.time_s,
            show(b.thesis_mit_s),
            err,
            show(b.thesis_airline_s)
        ))?;
    }
    Ok(())
}

fn decel(a: &DecelArgs) -> Result<(), CliError> {
    // Flags first: the breakpoints are checked before the model file is read.
    let single = if a.table_5_1 {
        None
    } else {
        let (Some(alt_ft), Some(from), Some(to)) = (a.alt_ft, a.from_kt, a.to_kt) else {
            return Err(CliError::bad_argument(
                "--alt-ft/--from-kt/--to-kt",
                "give all three, or --table-5-1",
            ));
        };
        B707_ALT_FT.check(alt_ft)?;
        B707_FROM_KT.check(from)?;
        B707_TO_KT.check(to)?;
        if to >= from {
            return Err(CliError::bad_argument(
                "--from-kt/--to-kt",
                format!(
                    "expected 700 kt ≥ from > to > 0 kt, found from {} kt, to {} kt",
                    num(from),
                    num(to)
                ),
            ));
        }
        Some((alt_ft, from, to))
    };
    // The MIT simulator flew every Table 5-1 row at 225,000 lb (spec §10.5).
    let (model, env, settings) = setup(&a.model, None)?;
    let cases = table_5_1_cases()?;
    let rows: Vec<DecelReport> = match single {
        None => cases
            .iter()
            .map(|c| decel_row(&model, &env, &settings, c.altitude_ft, &c.tas_kt, Some(c)))
            .collect::<Result<_, _>>()?,
        Some((alt_ft, from, to)) => {
            let case = cases.iter().find(|c| (c.altitude_ft - alt_ft).abs() < 1e-6);
            let mut tas_kt = vec![from];
            if let Some(c) = case {
                tas_kt.extend(c.tas_kt.iter().filter(|&&k| k < from && k > to));
            }
            tas_kt.push(to);
            vec![decel_row(&model, &env, &settings, alt_ft, &tas_kt, case)?]
        }
    };
    if a.json {
        return if a.table_5_1 {
            print_json(&Table51Report { rows })
        } else {
            print_json(&rows[0])
        };
    }
    let mut out = Stdout::new();
    out.line("Level idle deceleration, 707-320B at 225,000 lb, cumulative time from the first breakpoint")?;
    out.line("(thesis Table 5-1: MIT simulator = column B, airline simulator = column A; spec nav4d-707 §10.5)")?;
    for row in &rows {
        print_decel(&mut out, row)?;
    }
    out.finish()
}

/// One altitude mark of the Table 5-2 climb: ours, and with `--table-5-2` the thesis'
/// simulator and the operating manual as increments from 11,000 ft.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ClimbRow {
    altitude_ft: f64,
    time_min: f64,
    distance_nmi: f64,
    mach: f64,
    thesis_sim_min: Option<f64>,
    thesis_sim_nmi: Option<f64>,
    manual_min: Option<f64>,
    manual_nmi: Option<f64>,
}

/// `b707 climb --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ClimbReport {
    rows: Vec<ClimbRow>,
}

fn climb(a: &ClimbArgs) -> Result<(), CliError> {
    let (model, env, settings) = setup(&a.model, Some(230_000.0))?;
    let schedule = ClimbSchedule::table_5_2();
    let marks = max_thrust_climb(&model, &env, &settings, &model.autopilot_gains(), &schedule)?;
    let table = table_5_2_rows()?;
    let base = table.first().copied();
    let rows: Vec<ClimbRow> = marks
        .iter()
        .map(|m| {
            let kft = m_to_ft(m.altitude_m) / 1000.0;
            let t = table.iter().find(|r| (r.altitude_kft - kft).abs() < 0.01);
            let inc = |f: fn(&ClimbTableRow) -> f64| match (t, base) {
                (Some(t), Some(b)) if a.table_5_2 => Some(f(t) - f(&b)),
                _ => None,
            };
            ClimbRow {
                altitude_ft: m_to_ft(m.altitude_m).round(),
                time_min: m.time_s / 60.0,
                distance_nmi: m_to_nmi(m.distance_m),
                mach: m.mach,
                thesis_sim_min: inc(|r| r.simulator_time_min),
                thesis_sim_nmi: inc(|r| r.simulator_distance_nmi),
                manual_min: inc(|r| r.aircraft_time_min),
                manual_nmi: inc(|r| r.aircraft_distance_nmi),
            }
        })
        .collect();
    if a.json {
        return print_json(&ClimbReport { rows });
    }
    let mut out = Stdout::new();
    out.line("Maximum-thrust climb, 320 KIAS then Mach 0.78, from 11,000 ft (thesis Table 5-2, increments from 11,000 ft)")?;
    out.line("  altitude_ft   mach   time_min  thesis_sim_min  manual_min   distance_nmi  thesis_sim_nmi  manual_nmi")?;
    let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.0}"));
    for r in &rows {
        out.line(&format!(
            "  {:>11.0}  {:>5.3}  {:>9.2}  {:>14}  {:>10}   {:>12.1}  {:>14}  {:>10}",
            r.altitude_ft,
            r.mach,
            r.time_min,
            show(r.thesis_sim_min),
            show(r.manual_min),
            r.distance_nmi,
            show(r.thesis_sim_nmi),
            show(r.manual_nmi),
        ))?;
    }
    out.finish()
}

/// `b707 trim --json`: the trimmed state. Angles deg, forces lbf, throttle 0…1.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrimReport {
    pub alpha_deg: f64,
    pub theta_deg: f64,
    pub elevator_deg: f64,
    pub throttle: f64,
    pub spoiler_deg: f64,
    pub thrust_lbf: f64,
    pub drag_lbf: f64,
    /// Largest residual acceleration of any axis, g.
    pub residual_g: f64,
    pub converged: bool,
}

/// The trim speed from exactly one of `--mach`/`--cas-kt`/`--tas-kt`, checked.
fn trim_speed(s: &TrimSpeedArg) -> Result<TrimSpeed, CliError> {
    match (s.mach, s.cas_kt, s.tas_kt) {
        (Some(m), None, None) => Ok(TrimSpeed::Mach(TRIM_MACH.check(m)?)),
        (None, Some(c), None) => Ok(TrimSpeed::Cas(kt_to_m_s(TRIM_CAS_KT.check(c)?))),
        (None, None, Some(t)) => Ok(TrimSpeed::Tas(kt_to_m_s(TRIM_TAS_KT.check(t)?))),
        _ => Err(CliError::bad_argument(
            "--mach/--cas-kt/--tas-kt",
            "give exactly one",
        )),
    }
}

/// `b707 trim`: the checked inputs trimmed, as the report and the trim itself.
///
/// # Errors
/// Exit-2 errors naming the flag outside its range; a trim that cannot be computed.
pub fn trim_report(a: &TrimArgs) -> Result<(TrimReport, TrimResult), CliError> {
    B707_ALT_FT.check(a.alt_ft)?;
    let speed = trim_speed(&a.speed)?;
    TRIM_GAMMA_DEG.check(a.gamma_deg)?;
    let bank_deg = a.bank_deg.map(|b| TRIM_BANK_DEG.check(b)).transpose()?;
    let (model, env, settings) = setup(&a.model, None)?;
    let mut req = TrimRequest::wings_level(ft_to_m(a.alt_ft), speed, deg_to_rad(a.gamma_deg));
    if let Some(bank) = bank_deg {
        req.turn = TrimTurn::Bank(deg_to_rad(bank));
    }
    let t = trim(&model, &env, &settings, &req)?;
    let report = TrimReport {
        alpha_deg: rad_to_deg(t.alpha_rad),
        theta_deg: rad_to_deg(t.theta_rad),
        elevator_deg: rad_to_deg(t.elevator_rad),
        throttle: t.throttle_norm,
        spoiler_deg: rad_to_deg(t.spoiler_rad),
        thrust_lbf: n_to_lbf(t.thrust_n),
        drag_lbf: n_to_lbf(t.drag_n),
        residual_g: t.residual_g.iter().fold(0.0f64, |m, r| m.max(r.abs())),
        converged: t.converged,
    };
    Ok((report, t))
}

fn trim_cmd(a: &TrimArgs) -> Result<(), CliError> {
    let (report, t) = trim_report(a)?;
    if a.json {
        return print_json(&report);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "Trim at {:.0} ft, Mach {:.4}, TAS {:.1} kt, γ {:+.2}°, bank {:+.1}° ({} iterations)",
        a.alt_ft,
        t.mach,
        m_s_to_kt(t.tas_m_s),
        rad_to_deg(t.flight_path_rad),
        rad_to_deg(t.roll_rad),
        t.iterations
    ))?;
    let r = &report;
    for (name, value, unit) in [
        ("angle of attack", r.alpha_deg, "deg"),
        ("pitch attitude", r.theta_deg, "deg"),
        ("elevator", r.elevator_deg, "deg (TE down +)"),
        ("throttle", r.throttle, "(0 idle … 1 max)"),
        ("spoilers", r.spoiler_deg, "deg"),
        ("thrust", r.thrust_lbf, "lbf (4 engines)"),
        ("drag", r.drag_lbf, "lbf"),
        ("residual", r.residual_g, "g (largest axis)"),
    ] {
        out.line(&format!("  {name:<16} {value:>12.6} {unit}"))?;
    }
    out.finish()
}

/// `b707 vmax --json`: the level-flight maximum speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct VmaxReport {
    mach: f64,
    tas_kt: f64,
    cas_kt: f64,
}

fn vmax(a: &VmaxArgs) -> Result<(), CliError> {
    B707_ALT_FT.check(a.alt_ft)?;
    let (model, env, settings) = setup(&a.model, None)?;
    let v = level_max_speed(&model, &env, &settings, ft_to_m(a.alt_ft)).map_err(|e| match e {
        // Name the user's flag and units (issue 9 item 12): the weight, not the altitude.
        SimError::MaxSpeedTrim { mach, source, .. } => CliError::from(RunError::MaxSpeedWeight {
            alt_ft: a.alt_ft,
            weight_lb: a.model.weight_lb.unwrap_or_else(|| kg_to_lb(model.mass_kg)),
            mach,
            source,
        }),
        other => other.into(),
    })?;
    let air = env.atmosphere.at(v.altitude_m).map_err(RunError::from)?;
    let cas_m_s = settings.airspeed_law.cas_from_mach_m_s(v.mach, &air);
    let report = VmaxReport {
        mach: v.mach,
        tas_kt: m_s_to_kt(v.tas_m_s),
        cas_kt: m_s_to_kt(cas_m_s),
    };
    if a.json {
        return print_json(&report);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "Level-flight maximum speed at {:.0} ft: Mach {:.4}, TAS {:.1} kt, CAS {:.1} kt (spec nav4d-707 §7.2 expects about Mach 0.86)",
        a.alt_ft, report.mach, report.tas_kt, report.cas_kt
    ))?;
    out.finish()
}

/// CSV columns of `b707 fly --csv`: name and value together, unit-suffixed; the heading in
/// 0…360°.
pub const FLY_COLUMNS: Columns<Sample> = &[
    ("time_s", |s| s.t_s),
    ("north_m", |s| s.north_m),
    ("east_m", |s| s.east_m),
    ("altitude_ft", |s| m_to_ft(s.altitude_m)),
    ("tas_kt", |s| m_s_to_kt(s.tas_m_s)),
    ("cas_kt", |s| m_s_to_kt(s.cas_m_s)),
    ("mach", |s| s.mach),
    ("climb_rate_ft_min", |s| m_s_to_ft_min(s.climb_rate_m_s)),
    ("alpha_deg", |s| rad_to_deg(s.alpha_rad)),
    ("beta_deg", |s| rad_to_deg(s.beta_rad)),
    ("roll_deg", |s| rad_to_deg(s.roll_rad)),
    ("pitch_deg", |s| rad_to_deg(s.pitch_rad)),
    ("heading_deg", |s| {
        rad_to_deg(s.heading_rad).rem_euclid(360.0)
    }),
    ("throttle_norm", |s| s.throttle_norm),
    ("elevator_deg", |s| rad_to_deg(s.elevator_rad)),
    ("aileron_deg", |s| rad_to_deg(s.aileron_rad)),
    ("rudder_deg", |s| rad_to_deg(s.rudder_rad)),
    ("spoiler_deg", |s| rad_to_deg(s.spoiler_rad)),
];

/// `b707 fly --json`: the run's end state. Time s, altitude ft, CAS kt, climb rate ft/min.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlyReport {
    pub samples: usize,
    pub final_time_s: Option<f64>,
    pub final_altitude_ft: Option<f64>,
    pub final_cas_kt: Option<f64>,
    pub final_mach: Option<f64>,
    pub final_climb_rate_ft_min: Option<f64>,
    pub completed: bool,
    pub error: Option<String>,
}

impl FlyReport {
    /// The report of a `fly` run.
    pub fn new(run: &FlightRun) -> Self {
        let last = run.last.as_ref();
        let stopped_at = match run.outcome {
            Ok(RunEnd::Stopped { t_s }) => Some(t_s),
            _ => None,
        };
        FlyReport {
            samples: run.samples,
            final_time_s: last.map(|s| s.t_s),
            final_altitude_ft: last.map(|s| m_to_ft(s.altitude_m)),
            final_cas_kt: last.map(|s| m_s_to_kt(s.cas_m_s)),
            final_mach: last.map(|s| s.mach),
            final_climb_rate_ft_min: last.map(|s| m_s_to_ft_min(s.climb_rate_m_s)),
            completed: run.completed(),
            error: match (&run.outcome, stopped_at) {
                (Err(e), _) => Some(e.to_string()),
                (_, Some(t_s)) => Some(format!("interrupted at t = {t_s:.1} s")),
                _ => None,
            },
        }
    }
}

fn fly_cmd(a: &FlyArgs) -> Result<(), CliError> {
    let scenario = Scenario::load(&a.scenario)?;
    let dir = a.scenario.parent().unwrap_or(Path::new("."));
    let model = scenario.load_aircraft(dir)?;
    // Rows stream to the file as they are computed (a bad path is exit 2, found first).
    let mut stream = CsvStream::new(a.csv.as_deref(), FLY_COLUMNS, Interrupt::install()?)?;
    let run = fly(&model, &scenario, &mut stream)?;
    let interrupted = stream.interrupted();
    let (rows, _) = stream.finish()?;
    let stopped_at = match run.outcome {
        Ok(RunEnd::Stopped { t_s }) => Some(t_s),
        _ => None,
    };
    let report = FlyReport::new(&run);
    if a.json {
        print_json(&report)?;
    } else {
        let nan = f64::NAN;
        let mut out = Stdout::new();
        out.line(&format!(
            "{}: {} samples to t = {} s; final altitude {} ft, CAS {} kt, Mach {}, vertical speed {} ft/min",
            a.scenario.display(),
            report.samples,
            fixed(report.final_time_s.unwrap_or(nan), 1),
            fixed(report.final_altitude_ft.unwrap_or(nan), 0),
            fixed(report.final_cas_kt.unwrap_or(nan), 1),
            fixed(report.final_mach.unwrap_or(nan), 3),
            fixed(report.final_climb_rate_ft_min.unwrap_or(nan), 0),
        ))?;
        if let Some(p) = &a.csv {
            out.line(&format!("time history written to {}", p.display()))?;
        }
        out.finish()?;
    }
    match (run.outcome, stopped_at) {
        (Err(e), _) => Err(CliError::run_failed_keeping(e, run.samples, "samples")),
        (_, Some(t_s)) if interrupted => Err(CliError::Interrupted(format!(
            "at t = {t_s:.1} s of {} s ({})",
            scenario.duration_s,
            match &a.csv {
                Some(p) => format!("{rows} rows kept in {}", p.display()),
                None => format!("{} samples", run.samples),
            }
        ))),
        _ => Ok(()),
    }
}
