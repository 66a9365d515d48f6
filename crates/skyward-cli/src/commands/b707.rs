//! `skyward b707 …`: the Boeing 707-320B 6-DOF model of seed 000 — trim, level maximum speed,
//! the Table 5-1 idle decelerations and the Table 5-2 climb beside the thesis' numbers, and
//! free runs of a scenario file.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand, ValueEnum};
use serde_json::{json, Value};
use skyward_atmos::AtmosphereModel;
use skyward_core::integrator::IntegratorKind;
use skyward_core::units::{
    deg_to_rad, ft_to_m, kt_to_m_s, m_s_to_ft_min, m_s_to_kt, m_to_ft, m_to_nmi, n_to_lbf,
    rad_to_deg,
};
use skyward_sim::{
    trim, AircraftModel, Environment, JetTransportSim, SimError, SimSettings, TrimRequest,
    TrimSpeed, TrimTurn,
};
use skyward_studies::seed000::climb::{max_thrust_climb, table_5_2_rows, ClimbSchedule};
use skyward_studies::seed000::decel::{level_idle_deceleration, table_5_1_cases, DecelCase};
use skyward_studies::seed000::fly::{fly, Sample, Scenario};
use skyward_studies::seed000::vmax::level_max_speed;
use skyward_studies::sink::RunEnd;

use crate::args::finite_f64;
use crate::error::CliError;
use crate::interrupt::Interrupt;
use crate::output::{print_json, Stdout};
use crate::writers::CsvStream;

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
    /// Gross weight, lb (default: the command's thesis weight, else the file's).
    #[arg(long = "weight-lb", value_name = "LB", value_parser = finite_f64, allow_hyphen_values = true)]
    pub weight_lb: Option<f64>,
    /// Atmosphere: the thesis' fast fits (default, as in the validation) or US 1976.
    #[arg(long, value_enum, default_value_t = AtmosArg::Seed000Fast)]
    pub atmosphere: AtmosArg,
    /// Integrator: RK4 (default) or the seed's AB2/rectangular scheme.
    #[arg(long, value_enum, default_value_t = IntegratorArg::Rk4)]
    pub integrator: IntegratorArg,
    /// Step size, s.
    #[arg(long = "dt-s", value_name = "S", default_value_t = 0.02, value_parser = finite_f64, allow_hyphen_values = true)]
    pub dt_s: f64,
}

/// Atmosphere choice for the 707 commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AtmosArg {
    /// Seed 000 fits (eqs 3-2, 3-4), g = 32.2 ft/s², cockpit KIAS by eq 3-7.
    Seed000Fast,
    /// US Standard Atmosphere 1976, standard gravity, exact CAS.
    Us1976,
}

/// Integrator choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Classical Runge–Kutta, 4th order.
    Rk4,
    /// Seed 000: AB2 on accelerations, rectangular on positions.
    Ab2,
    /// Forward Euler.
    Euler,
}

/// `skyward b707 decel`.
#[derive(Debug, Args)]
pub struct DecelArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitude, ft (a Table 5-1 altitude adds the thesis' times).
    #[arg(long = "alt-ft", value_parser = finite_f64, allow_hyphen_values = true, required_unless_present = "table_5_1")]
    alt_ft: Option<f64>,
    /// Starting TAS, kt.
    #[arg(long = "from-kt", value_parser = finite_f64, allow_hyphen_values = true, required_unless_present = "table_5_1")]
    from_kt: Option<f64>,
    /// Final TAS, kt.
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
    /// Mach number.
    #[arg(long, value_parser = finite_f64, allow_hyphen_values = true)]
    mach: Option<f64>,
    /// Calibrated airspeed, kt.
    #[arg(long = "cas-kt", value_parser = finite_f64, allow_hyphen_values = true)]
    cas_kt: Option<f64>,
    /// True airspeed, kt.
    #[arg(long = "tas-kt", value_parser = finite_f64, allow_hyphen_values = true)]
    tas_kt: Option<f64>,
}

/// `skyward b707 trim`.
#[derive(Debug, Args)]
pub struct TrimArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Altitude, ft.
    #[arg(long = "alt-ft", value_parser = finite_f64, allow_hyphen_values = true)]
    alt_ft: f64,
    #[command(flatten)]
    speed: TrimSpeedArg,
    /// Flight-path angle, deg (positive climbing).
    #[arg(long = "gamma-deg", default_value_t = 0.0, value_parser = finite_f64, allow_hyphen_values = true)]
    gamma_deg: f64,
    /// Steady level turn at this bank angle, deg (positive right).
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
    /// Altitude, ft.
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
    /// Write the time history here (CSV, unit-suffixed columns, one row per output interval).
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

/// Map a simulation error: data-file problems are bad input (2), the rest failed runs (1).
pub fn sim_error(e: SimError) -> CliError {
    match e {
        SimError::Data(d) => CliError::Data(d),
        other => CliError::RunFailed(other.to_string()),
    }
}

/// The model, environment and settings from the shared flags, at `default_weight_lb` unless
/// `--weight-lb` is given.
fn setup(
    m: &ModelArgs,
    default_weight_lb: Option<f64>,
) -> Result<(JetTransportSim, Environment, SimSettings), CliError> {
    let aircraft = skyward_aircraft::load_jet_transport(&m.aircraft)?;
    let mut model = JetTransportSim::new(aircraft);
    if let Some(w) = m.weight_lb.or(default_weight_lb) {
        if !(1_000.0..=2_000_000.0).contains(&w) {
            return Err(CliError::bad_argument(
                "--weight-lb",
                format!("expected 1,000…2,000,000 lb, found {w}"),
            ));
        }
        model = model.with_weight_lb(w);
    }
    if !(1e-4..=0.2).contains(&m.dt_s) {
        return Err(CliError::bad_argument(
            "--dt-s",
            format!("expected 0.0001…0.2 s, found {}", m.dt_s),
        ));
    }
    let (env, mut settings) = match m.atmosphere {
        AtmosArg::Seed000Fast => (Environment::seed000(), SimSettings::seed000()),
        AtmosArg::Us1976 => (
            Environment {
                atmosphere: AtmosphereModel::default(),
                ..Environment::default()
            },
            SimSettings::default(),
        ),
    };
    settings.dt_s = m.dt_s;
    settings.integrator = match m.integrator {
        IntegratorArg::Rk4 => IntegratorKind::Rk4,
        IntegratorArg::Ab2 => IntegratorKind::Ab2,
        IntegratorArg::Euler => IntegratorKind::Euler,
    };
    Ok((model, env, settings))
}

fn check_altitude_ft(flag: &str, alt_ft: f64) -> Result<(), CliError> {
    if (0.0..=45_000.0).contains(&alt_ft) {
        Ok(())
    } else {
        Err(CliError::bad_argument(
            flag,
            format!("expected 0…45,000 ft (the 707 model's range), found {alt_ft}"),
        ))
    }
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

fn decel_row(
    model: &JetTransportSim,
    env: &Environment,
    settings: &SimSettings,
    alt_ft: f64,
    tas_kt: &[f64],
    case: Option<&DecelCase>,
) -> Result<Value, CliError> {
    let tas: Vec<f64> = tas_kt.iter().map(|&k| kt_to_m_s(k)).collect();
    let r = level_idle_deceleration(
        model,
        env,
        settings,
        &model.autopilot_gains(),
        ft_to_m(alt_ft),
        &tas,
    )
    .map_err(sim_error)?;
    let thesis = thesis_times(case, tas_kt);
    let breakpoints: Vec<Value> = tas_kt
        .iter()
        .zip(&r.times_s)
        .zip(&thesis)
        .map(|((kt, t), (mit, aa))| {
            json!({"tas_kt": kt, "time_s": t, "thesis_mit_s": mit, "thesis_airline_s": aa})
        })
        .collect();
    Ok(json!({
        "altitude_ft": alt_ft,
        "max_altitude_error_ft": m_to_ft(r.max_altitude_error_m),
        "breakpoints": breakpoints,
    }))
}

fn print_decel(out: &mut Stdout, row: &Value) -> Result<(), CliError> {
    out.line(&format!(
        "{:.0} ft (altitude held within {:.1} ft)",
        row["altitude_ft"].as_f64().unwrap_or(f64::NAN),
        row["max_altitude_error_ft"].as_f64().unwrap_or(f64::NAN)
    ))?;
    out.line("  tas_kt   ours_s   thesis_mit_s   error_%   thesis_airline_s")?;
    for b in row["breakpoints"].as_array().into_iter().flatten() {
        let ours = b["time_s"].as_f64().unwrap_or(f64::NAN);
        let mit = b["thesis_mit_s"].as_f64();
        let aa = b["thesis_airline_s"].as_f64();
        let err = match mit {
            Some(m) if m > 0.0 => format!("{:+7.1}", 100.0 * (ours - m) / m),
            _ => "      -".into(),
        };
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.0}"));
        out.line(&format!(
            "  {:>6.0}   {:>6.1}   {:>12}   {}   {:>16}",
            b["tas_kt"].as_f64().unwrap_or(f64::NAN),
            ours,
            show(mit),
            err,
            show(aa)
        ))?;
    }
    Ok(())
}

fn decel(a: &DecelArgs) -> Result<(), CliError> {
    // The MIT simulator flew every Table 5-1 row at 225,000 lb (spec §10.5).
    let (model, env, settings) = setup(&a.model, None)?;
    let cases = table_5_1_cases();
    let rows: Vec<Value> = if a.table_5_1 {
        cases
            .iter()
            .map(|c| decel_row(&model, &env, &settings, c.altitude_ft, &c.tas_kt, Some(c)))
            .collect::<Result<_, _>>()?
    } else {
        let (Some(alt_ft), Some(from), Some(to)) = (a.alt_ft, a.from_kt, a.to_kt) else {
            return Err(CliError::bad_argument(
                "--alt-ft/--from-kt/--to-kt",
                "give all three, or --table-5-1",
            ));
        };
        check_altitude_ft("--alt-ft", alt_ft)?;
        if !(to > 0.0 && from > to && from <= 700.0) {
            return Err(CliError::bad_argument(
                "--from-kt/--to-kt",
                format!("expected 700 ≥ from > to > 0 kt, found from {from}, to {to}"),
            ));
        }
        let case = cases.iter().find(|c| (c.altitude_ft - alt_ft).abs() < 1e-6);
        let mut tas_kt = vec![from];
        if let Some(c) = case {
            tas_kt.extend(c.tas_kt.iter().filter(|&&k| k < from && k > to));
        }
        tas_kt.push(to);
        vec![decel_row(&model, &env, &settings, alt_ft, &tas_kt, case)?]
    };
    if a.json {
        return print_json(&if a.table_5_1 {
            json!({ "rows": rows })
        } else {
            rows.into_iter().next().unwrap_or(Value::Null)
        });
    }
    let mut out = Stdout::new();
    out.line("Level idle deceleration, 707-320B at 225,000 lb, cumulative time from the first breakpoint")?;
    out.line("(thesis Table 5-1: MIT simulator = column B, airline simulator = column A; spec nav4d-707 §10.5)")?;
    for row in &rows {
        print_decel(&mut out, row)?;
    }
    out.finish()
}

fn climb(a: &ClimbArgs) -> Result<(), CliError> {
    let (model, env, settings) = setup(&a.model, Some(230_000.0))?;
    let schedule = ClimbSchedule::table_5_2();
    let marks = max_thrust_climb(&model, &env, &settings, &model.autopilot_gains(), &schedule)
        .map_err(sim_error)?;
    let table = table_5_2_rows();
    let base = table.first().copied();
    let rows: Vec<Value> = marks
        .iter()
        .map(|m| {
            let kft = m_to_ft(m.altitude_m) / 1000.0;
            let t = table.iter().find(|r| (r.altitude_kft - kft).abs() < 0.01);
            let inc =
                |f: fn(&skyward_studies::seed000::climb::ClimbTableRow) -> f64| match (t, base) {
                    (Some(t), Some(b)) if a.table_5_2 => Some(f(t) - f(&b)),
                    _ => None,
                };
            json!({
                "altitude_ft": m_to_ft(m.altitude_m).round(),
                "time_min": m.time_s / 60.0,
                "distance_nmi": m_to_nmi(m.distance_m),
                "mach": m.mach,
                "thesis_sim_min": inc(|r| r.simulator_time_min),
                "thesis_sim_nmi": inc(|r| r.simulator_distance_nmi),
                "manual_min": inc(|r| r.aircraft_time_min),
                "manual_nmi": inc(|r| r.aircraft_distance_nmi),
            })
        })
        .collect();
    if a.json {
        return print_json(&json!({ "rows": rows }));
    }
    let mut out = Stdout::new();
    out.line("Maximum-thrust climb, 320 KIAS then Mach 0.78, from 11,000 ft (thesis Table 5-2, increments from 11,000 ft)")?;
    out.line("  altitude_ft   mach   time_min  thesis_sim_min  manual_min   distance_nmi  thesis_sim_nmi  manual_nmi")?;
    let show = |v: &Value| v.as_f64().map_or("-".to_string(), |v| format!("{v:.0}"));
    for r in &rows {
        out.line(&format!(
            "  {:>11.0}  {:>5.3}  {:>9.2}  {:>14}  {:>10}   {:>12.1}  {:>14}  {:>10}",
            r["altitude_ft"].as_f64().unwrap_or(f64::NAN),
            r["mach"].as_f64().unwrap_or(f64::NAN),
            r["time_min"].as_f64().unwrap_or(f64::NAN),
            show(&r["thesis_sim_min"]),
            show(&r["manual_min"]),
            r["distance_nmi"].as_f64().unwrap_or(f64::NAN),
            show(&r["thesis_sim_nmi"]),
            show(&r["manual_nmi"]),
        ))?;
    }
    out.finish()
}

fn trim_cmd(a: &TrimArgs) -> Result<(), CliError> {
    check_altitude_ft("--alt-ft", a.alt_ft)?;
    let (model, env, settings) = setup(&a.model, None)?;
    let speed = match (a.speed.mach, a.speed.cas_kt, a.speed.tas_kt) {
        (Some(m), None, None) if m > 0.05 && m < 0.98 => TrimSpeed::Mach(m),
        (None, Some(c), None) if c > 30.0 && c < 600.0 => TrimSpeed::Cas(kt_to_m_s(c)),
        (None, None, Some(t)) if t > 30.0 && t < 700.0 => TrimSpeed::Tas(kt_to_m_s(t)),
        (Some(m), ..) => {
            return Err(CliError::bad_argument(
                "--mach",
                format!("expected 0.05…0.98, found {m}"),
            ))
        }
        (_, Some(c), _) => {
            return Err(CliError::bad_argument(
                "--cas-kt",
                format!("expected 30…600 kt, found {c}"),
            ))
        }
        (.., Some(t)) => {
            return Err(CliError::bad_argument(
                "--tas-kt",
                format!("expected 30…700 kt, found {t}"),
            ))
        }
        _ => {
            return Err(CliError::bad_argument(
                "--mach/--cas-kt/--tas-kt",
                "give exactly one",
            ))
        }
    };
    if a.gamma_deg.abs() > 15.0 {
        return Err(CliError::bad_argument(
            "--gamma-deg",
            format!("expected −15…15°, found {}", a.gamma_deg),
        ));
    }
    let mut req = TrimRequest::wings_level(ft_to_m(a.alt_ft), speed, deg_to_rad(a.gamma_deg));
    if let Some(bank) = a.bank_deg {
        if bank.abs() > 60.0 {
            return Err(CliError::bad_argument(
                "--bank-deg",
                format!("expected −60…60°, found {bank}"),
            ));
        }
        req.turn = TrimTurn::Bank(deg_to_rad(bank));
    }
    let t = trim(&model, &env, &settings, &req).map_err(sim_error)?;
    let residual_g = t.residual_g.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    let v = json!({
        "alpha_deg": rad_to_deg(t.alpha_rad),
        "theta_deg": rad_to_deg(t.theta_rad),
        "elevator_deg": rad_to_deg(t.elevator_rad),
        "throttle": t.throttle_norm,
        "spoiler_deg": rad_to_deg(t.spoiler_rad),
        "thrust_lbf": n_to_lbf(t.thrust_n),
        "drag_lbf": n_to_lbf(t.drag_n),
        "residual_g": residual_g,
        "converged": t.converged,
    });
    if a.json {
        return print_json(&v);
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
    for (name, key, unit) in [
        ("angle of attack", "alpha_deg", "deg"),
        ("pitch attitude", "theta_deg", "deg"),
        ("elevator", "elevator_deg", "deg (TE down +)"),
        ("throttle", "throttle", "(0 idle … 1 max)"),
        ("spoilers", "spoiler_deg", "deg"),
        ("thrust", "thrust_lbf", "lbf (4 engines)"),
        ("drag", "drag_lbf", "lbf"),
        ("residual", "residual_g", "g (largest axis)"),
    ] {
        out.line(&format!(
            "  {name:<16} {:>12.6} {unit}",
            v[key].as_f64().unwrap_or(f64::NAN)
        ))?;
    }
    out.finish()
}

fn vmax(a: &VmaxArgs) -> Result<(), CliError> {
    check_altitude_ft("--alt-ft", a.alt_ft)?;
    let (model, env, settings) = setup(&a.model, None)?;
    let v = level_max_speed(&model, &env, &settings, ft_to_m(a.alt_ft)).map_err(sim_error)?;
    let air = env
        .atmosphere
        .at(v.altitude_m)
        .map_err(|e| CliError::RunFailed(e.to_string()))?;
    let cas_m_s = settings.airspeed_law.cas_from_mach_m_s(v.mach, &air);
    let j = json!({"mach": v.mach, "tas_kt": m_s_to_kt(v.tas_m_s), "cas_kt": m_s_to_kt(cas_m_s)});
    if a.json {
        return print_json(&j);
    }
    let mut out = Stdout::new();
    out.line(&format!(
        "Level-flight maximum speed at {:.0} ft: Mach {:.4}, TAS {:.1} kt, CAS {:.1} kt (spec nav4d-707 §7.2 expects about Mach 0.86)",
        a.alt_ft,
        v.mach,
        m_s_to_kt(v.tas_m_s),
        m_s_to_kt(cas_m_s)
    ))?;
    out.finish()
}

/// CSV columns of `b707 fly`, unit-suffixed.
const FLY_COLUMNS: [&str; 18] = [
    "time_s",
    "north_m",
    "east_m",
    "altitude_ft",
    "tas_kt",
    "cas_kt",
    "mach",
    "climb_rate_ft_min",
    "alpha_deg",
    "beta_deg",
    "roll_deg",
    "pitch_deg",
    "heading_deg",
    "throttle_norm",
    "elevator_deg",
    "aileron_deg",
    "rudder_deg",
    "spoiler_deg",
];

/// One `b707 fly` CSV row, in [`FLY_COLUMNS`] order.
fn fly_row(s: &Sample) -> [f64; 18] {
    [
        s.t_s,
        s.north_m,
        s.east_m,
        m_to_ft(s.altitude_m),
        m_s_to_kt(s.tas_m_s),
        m_s_to_kt(s.cas_m_s),
        s.mach,
        m_s_to_ft_min(s.climb_rate_m_s),
        rad_to_deg(s.alpha_rad),
        rad_to_deg(s.beta_rad),
        rad_to_deg(s.roll_rad),
        rad_to_deg(s.pitch_rad),
        rad_to_deg(s.heading_rad).rem_euclid(360.0),
        s.throttle_norm,
        rad_to_deg(s.elevator_rad),
        rad_to_deg(s.aileron_rad),
        rad_to_deg(s.rudder_rad),
        rad_to_deg(s.spoiler_rad),
    ]
}

fn fly_cmd(a: &FlyArgs) -> Result<(), CliError> {
    let scenario = Scenario::load(&a.scenario).map_err(sim_error)?;
    let dir = a.scenario.parent().unwrap_or(Path::new("."));
    let model = scenario.load_aircraft(dir).map_err(sim_error)?;
    // Rows stream to the file as they are computed (a bad path is exit 2, found first).
    let mut stream = CsvStream::new(
        a.csv.as_deref(),
        &FLY_COLUMNS,
        fly_row,
        Interrupt::install()?,
    )?;
    let run = fly(&model, &scenario, &mut stream).map_err(sim_error)?;
    let interrupted = stream.interrupted();
    let (rows, _) = stream.finish()?;
    let last = run.last.as_ref();
    let stopped_at = match run.outcome {
        Ok(RunEnd::Stopped { t_s }) => Some(t_s),
        _ => None,
    };
    let summary = json!({
        "samples": run.samples,
        "final_time_s": last.map(|s| s.t_s),
        "final_altitude_ft": last.map(|s| m_to_ft(s.altitude_m)),
        "final_cas_kt": last.map(|s| m_s_to_kt(s.cas_m_s)),
        "final_mach": last.map(|s| s.mach),
        "final_climb_rate_ft_min": last.map(|s| m_s_to_ft_min(s.climb_rate_m_s)),
        "completed": run.completed(),
        "error": match (&run.outcome, stopped_at) {
            (Err(e), _) => Some(e.to_string()),
            (_, Some(t_s)) => Some(format!("interrupted at t = {t_s:.1} s")),
            _ => None,
        },
    });
    if a.json {
        print_json(&summary)?;
    } else {
        let mut out = Stdout::new();
        out.line(&format!(
            "{}: {} samples to t = {:.1} s; final altitude {:.0} ft, CAS {:.1} kt, Mach {:.3}, vertical speed {:.0} ft/min",
            a.scenario.display(),
            run.samples,
            summary["final_time_s"].as_f64().unwrap_or(f64::NAN),
            summary["final_altitude_ft"].as_f64().unwrap_or(f64::NAN),
            summary["final_cas_kt"].as_f64().unwrap_or(f64::NAN),
            summary["final_mach"].as_f64().unwrap_or(f64::NAN),
            summary["final_climb_rate_ft_min"].as_f64().unwrap_or(f64::NAN),
        ))?;
        if let Some(p) = &a.csv {
            out.line(&format!("time history written to {}", p.display()))?;
        }
        out.finish()?;
    }
    let kept = match &a.csv {
        Some(p) => format!("{rows} rows kept in {}", p.display()),
        None => format!("{} samples", run.samples),
    };
    match (run.outcome, stopped_at) {
        (Err(e), _) => Err(CliError::RunFailed(format!(
            "{e} (the {} samples before it were kept)",
            run.samples
        ))),
        (_, Some(t_s)) if interrupted => Err(CliError::Interrupted(format!(
            "at t = {t_s:.1} s of {} s ({kept})",
            scenario.duration_s
        ))),
        _ => Ok(()),
    }
}
