//! `skyward perf envelope`: specific excess power on a Mach × pressure-altitude grid for
//! several load factors and Cases 1–3, the sustained envelope (P_s = 0) per load factor, and
//! turn-rate-vs-Mach doghouse charts (issue 10 item 5).
//!
//! Every flag is checked before anything is computed (exit 2 naming it and its range): the
//! grid's Mach and altitude ends against the aircraft's data span or limits
//! ([`super::aircraft::point_ranges`]), the step counts on [`STEPS`], each load factor on
//! 0 < n ≤ n_max, the doghouse altitudes on the altitude range, the output paths. Outputs: a
//! text summary on stdout; `--csv` the P_s grid, `--envelope-csv` the envelope's ends,
//! `--doghouse-csv` the doghouse lines; `--svg DIR` one P_s map per load factor and Case, the
//! envelope chart and one doghouse per altitude. A progress bar appears on stderr when the
//! computation runs longer than a second.

use std::path::{Path, PathBuf};
use std::time::Duration;

use clap::Args;
use skyward_aircraft::{PerfAircraft, PerformanceLimits, PointPerformance, PowerSetting};
use skyward_core::units::{ft_to_m, m_s_to_kt, M_PER_FT, N_PER_LBF};
use skyward_perf::doghouse::{doghouse, Doghouse, DoghousePoint, DoghouseSpec};
use skyward_perf::envelope::{sustained_envelopes, Boundary, SustainedEnvelope};
use skyward_perf::grid::{ps_grid, Axis, PointSettings, PsGrid, PsGridSpec};
use skyward_perf::{Case, Constraint, Method, NozzleBounds, OptimiserSettings};

use super::aircraft::{check_power, point_ranges, resolve_aircraft};
use super::{MethodArg, NozzleArg, PowerArg};
use crate::commands::common::paths::prepare_output_dir;
use crate::commands::common::perf_charts::{
    case_label, doghouse_chart, envelope_chart, ps_map_chart,
};
use crate::error::{CliError, RunError};
use crate::output::Stdout;
use crate::ranges::{self, FlagRange};
use crate::writers::stream::probe_output_file;
use crate::writers::{write_svg, Columns, Progress, RecordCsv};

/// Accepted `--mach-steps`, `--alt-steps`, `--doghouse-steps` (values per axis).
pub const STEPS: FlagRange = FlagRange::closed("--mach-steps", 2.0, 1000.0, "");
/// Default top of the altitude axis, ft (inside the aircraft's range).
const DEFAULT_ALT_MAX_FT: f64 = 70_000.0;
/// Default low end of the Mach axis where the aircraft's range starts at 0.
const DEFAULT_MACH_MIN: f64 = 0.1;
/// Turn-rate values of each doghouse P_s field.
const DOGHOUSE_TURN_RATES: usize = 60;

/// `skyward perf envelope`.
#[derive(Debug, Args)]
pub struct EnvelopeArgs {
    /// Aircraft: a bundled point-performance name or a fighter_tvc TOML file.
    #[arg(long, default_value = "f15-stol-simple")]
    pub aircraft: String,
    /// Power setting.
    #[arg(long, value_enum)]
    pub power: PowerArg,
    /// Weight, lb (default: the aircraft file's), 1,000…500,000.
    #[arg(long = "weight-lb", value_name = "LB", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub weight_lb: Option<f64>,
    /// Lowest Mach of the grid (default 0.1, or the data's lowest Mach).
    #[arg(long = "mach-min", value_name = "M", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub mach_min: Option<f64>,
    /// Highest Mach of the grid (default the aircraft's Mach limit or data span).
    #[arg(long = "mach-max", value_name = "M", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub mach_max: Option<f64>,
    /// Mach values of the grid, 2…1000.
    #[arg(long = "mach-steps", default_value_t = 100, value_name = "N")]
    pub mach_steps: usize,
    /// Lowest pressure altitude, ft (default 0, or the data's lowest).
    #[arg(long = "alt-min-ft", value_name = "FT", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub alt_min_ft: Option<f64>,
    /// Highest pressure altitude, ft (default 70,000, or the data's highest if lower).
    #[arg(long = "alt-max-ft", value_name = "FT", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub alt_max_ft: Option<f64>,
    /// Altitude values of the grid, 2…1000.
    #[arg(long = "alt-steps", default_value_t = 100, value_name = "N")]
    pub alt_steps: usize,
    /// Load factors of the P_s maps and envelopes, comma-separated, each 0 < n ≤ n_max.
    #[arg(long = "load-factors", value_delimiter = ',', default_value = "1,3,5,9", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub load_factors: Vec<f64>,
    /// Pressure altitudes of the doghouse charts, ft, comma-separated.
    #[arg(long = "doghouse-alt-ft", value_delimiter = ',', default_value = "10000,30000", allow_hyphen_values = true, value_parser = crate::args::finite_f64)]
    pub doghouse_alt_ft: Vec<f64>,
    /// Mach values of each doghouse, 2…1000 (over the grid's Mach range).
    #[arg(long = "doghouse-steps", default_value_t = 100, value_name = "N")]
    pub doghouse_steps: usize,
    /// Case-3 optimiser of the nozzle angle.
    #[arg(long, value_enum, default_value_t = MethodArg::Brent)]
    pub method: MethodArg,
    /// Nozzle-angle range of the Case-3 optimisation.
    #[arg(long, value_enum, default_value_t = NozzleArg::Unconstrained)]
    pub nozzle: NozzleArg,
    /// Write the P_s grid (one row per Mach, altitude, load factor and Case) to this CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the sustained envelope's ends (one row per load factor, Case, altitude, interval).
    #[arg(long = "envelope-csv", value_name = "FILE")]
    pub envelope_csv: Option<PathBuf>,
    /// Write the doghouse lines (one row per altitude, Case and Mach).
    #[arg(long = "doghouse-csv", value_name = "FILE")]
    pub doghouse_csv: Option<PathBuf>,
    /// Write the charts (P_s maps, envelope, doghouses) as SVG into this directory.
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// What the command computes, validated, in SI.
#[derive(Debug, Clone)]
pub struct EnvelopeRequest {
    /// The grid.
    pub grid: PsGridSpec,
    /// Doghouse altitudes, m.
    pub doghouse_altitudes_m: Vec<f64>,
    /// Mach values per doghouse.
    pub doghouse_steps: usize,
}

/// Everything computed.
#[derive(Debug, Clone)]
pub struct EnvelopeResults {
    /// P_s on the grid.
    pub grid: PsGrid,
    /// Sustained envelopes, load factors outer, Cases inner.
    pub envelopes: Vec<SustainedEnvelope>,
    /// One doghouse per altitude.
    pub doghouses: Vec<Doghouse>,
}

fn power_of(arg: PowerArg) -> PowerSetting {
    match arg {
        PowerArg::Mil => PowerSetting::Military,
        PowerArg::MaxAb => PowerSetting::MaxAfterburner,
    }
}

fn steps(flag: &'static str, value: usize) -> Result<usize, CliError> {
    FlagRange { flag, ..STEPS }.check(value as f64)?;
    Ok(value)
}

/// Check the flags against `aircraft` and build the request.
///
/// # Errors
/// Exit 2 naming the flag and its range.
pub fn request(
    args: &EnvelopeArgs,
    aircraft: &dyn PointPerformance,
    power: PowerSetting,
    mach_range: FlagRange,
    alt_range: FlagRange,
) -> Result<EnvelopeRequest, CliError> {
    let limits = aircraft.limits();
    let mach_min_flag = FlagRange {
        flag: "--mach-min",
        ..mach_range
    };
    let mach_max_flag = FlagRange {
        flag: "--mach-max",
        ..mach_range
    };
    let default_mach_min = if mach_range.min_open {
        DEFAULT_MACH_MIN.max(mach_range.min)
    } else {
        mach_range.min
    };
    let mach_min = mach_min_flag.check(args.mach_min.unwrap_or(default_mach_min))?;
    let mach_max = mach_max_flag.check(args.mach_max.unwrap_or(mach_range.max))?;
    let alt_min_flag = FlagRange {
        flag: "--alt-min-ft",
        ..alt_range
    };
    let alt_max_flag = FlagRange {
        flag: "--alt-max-ft",
        ..alt_range
    };
    let alt_min = alt_min_flag.check(args.alt_min_ft.unwrap_or(alt_range.min.max(0.0)))?;
    let alt_max = alt_max_flag.check(
        args.alt_max_ft
            .unwrap_or(alt_range.max.min(DEFAULT_ALT_MAX_FT)),
    )?;
    if mach_min >= mach_max {
        return Err(CliError::bad_argument(
            "--mach-min/--mach-max",
            format!("expected --mach-min < --mach-max, found {mach_min} ≥ {mach_max}"),
        ));
    }
    if alt_min >= alt_max {
        return Err(CliError::bad_argument(
            "--alt-min-ft/--alt-max-ft",
            format!("expected --alt-min-ft < --alt-max-ft, found {alt_min} ≥ {alt_max}"),
        ));
    }
    let mach_steps = steps("--mach-steps", args.mach_steps)?;
    let alt_steps = steps("--alt-steps", args.alt_steps)?;
    let doghouse_steps = steps("--doghouse-steps", args.doghouse_steps)?;
    let n_range = FlagRange {
        min_open: true,
        ..FlagRange::closed("--load-factors", 0.0, limits.load_factor_max, "g")
    };
    let mut load_factors = Vec::with_capacity(args.load_factors.len());
    for &n in &args.load_factors {
        let n = n_range.check(n)?;
        if !load_factors.contains(&n) {
            load_factors.push(n);
        }
    }
    let dog_range = FlagRange {
        flag: "--doghouse-alt-ft",
        ..alt_range
    };
    let doghouse_altitudes_m = args
        .doghouse_alt_ft
        .iter()
        .map(|&h| dog_range.check(h).map(ft_to_m))
        .collect::<Result<Vec<_>, _>>()?;
    let weight_n = match args.weight_lb {
        Some(w) => ranges::PERF_WEIGHT_LB.check(w)? * N_PER_LBF,
        None => aircraft.weight_n(),
    };
    let axis = |name, lo, hi, n| Axis::new(name, lo, hi, n).map_err(RunError::Perf);
    Ok(EnvelopeRequest {
        grid: PsGridSpec {
            mach: axis("mach", mach_min, mach_max, mach_steps)?,
            pressure_altitude_m: axis(
                "pressure_altitude_m",
                ft_to_m(alt_min),
                ft_to_m(alt_max),
                alt_steps,
            )?,
            load_factors,
            cases: vec![Case::Traditional, Case::Complete, Case::Vectored],
            settings: PointSettings {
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
            },
        },
        doghouse_altitudes_m,
        doghouse_steps,
    })
}

/// Units of work of `request` for the progress bar: grid cells, envelope rows, doghouse
/// points and field cells.
fn work_units(r: &EnvelopeRequest) -> usize {
    let g = &r.grid;
    let cells = g.mach.count * g.pressure_altitude_m.count;
    let rows = g.load_factors.len() * g.cases.len() * g.pressure_altitude_m.count;
    let dog =
        r.doghouse_altitudes_m.len() * g.cases.len() * r.doghouse_steps * (1 + DOGHOUSE_TURN_RATES);
    cells + rows + dog
}

/// Compute the grid, the envelopes and the doghouses of `request`, reporting progress.
///
/// # Errors
/// A failed point (run failure, exit 1).
pub fn compute(
    aircraft: &(dyn PointPerformance + Sync),
    request: &EnvelopeRequest,
    progress: &Progress,
) -> Result<EnvelopeResults, CliError> {
    let g = &request.grid;
    let cells = g.mach.count * g.pressure_altitude_m.count;
    let report = |offset: usize| move |done: usize| progress.set_done((offset + done) as u64);
    let grid = ps_grid(aircraft, g.clone(), Some(&report(0))).map_err(RunError::Perf)?;
    let rows = g.load_factors.len() * g.cases.len() * g.pressure_altitude_m.count;
    let envelopes =
        sustained_envelopes(aircraft, &grid, Some(&report(cells))).map_err(RunError::Perf)?;
    let mut offset = cells + rows;
    let mut doghouses = Vec::with_capacity(request.doghouse_altitudes_m.len());
    for &h_m in &request.doghouse_altitudes_m {
        let spec = DoghouseSpec {
            pressure_altitude_m: h_m,
            mach: Axis::new("mach", g.mach.min, g.mach.max, request.doghouse_steps)
                .map_err(RunError::Perf)?,
            turn_rate_count: DOGHOUSE_TURN_RATES,
            cases: g.cases.clone(),
            settings: g.settings,
        };
        doghouses.push(doghouse(aircraft, spec, Some(&report(offset))).map_err(RunError::Perf)?);
        offset += g.cases.len() * request.doghouse_steps * (1 + DOGHOUSE_TURN_RATES);
    }
    Ok(EnvelopeResults {
        grid,
        envelopes,
        doghouses,
    })
}

/// Numeric code of a boundary's limit in the envelope CSV (README: `perf envelope`).
pub fn limit_code(limit: Option<Constraint>) -> f64 {
    match limit {
        Some(Constraint::Thrust) => 0.0,
        Some(Constraint::ClMax) => 1.0,
        Some(Constraint::LoadFactor) => 2.0,
        Some(Constraint::DynamicPressure) => 3.0,
        Some(Constraint::Mach) => 4.0,
        Some(Constraint::Nozzle) => 5.0,
        None => -1.0,
    }
}

/// One row of the P_s grid CSV.
pub struct GridRow {
    mach: f64,
    altitude_m: f64,
    load_factor: f64,
    case: u8,
    ps_m_s: f64,
    nozzle_rad: f64,
    lift_limit_load_factor: f64,
    attainable: bool,
}

/// Columns of `--csv` (rows only where a force balance exists: not where n g needs more lift
/// than C_Lmax gives).
pub const GRID_COLUMNS: Columns<GridRow> = &[
    ("mach", |r| r.mach),
    ("altitude_ft", |r| r.altitude_m / M_PER_FT),
    ("load_factor", |r| r.load_factor),
    ("case", |r| f64::from(r.case)),
    ("ps_fps", |r| r.ps_m_s / M_PER_FT),
    ("nozzle_deg", |r| r.nozzle_rad.to_degrees()),
    ("lift_limit_load_factor", |r| r.lift_limit_load_factor),
    ("attainable", |r| f64::from(u8::from(r.attainable))),
];

/// One end pair of the envelope CSV.
pub struct EnvelopeCsvRow {
    load_factor: f64,
    case: u8,
    altitude_m: f64,
    low: Boundary,
    high: Boundary,
}

/// Columns of `--envelope-csv`; limit codes: 0 thrust (P_s = 0), 1 C_Lmax, 2 n_max, 3 q limit,
/// 4 Mach limit, −1 the end of the grid's Mach axis.
pub const ENVELOPE_COLUMNS: Columns<EnvelopeCsvRow> = &[
    ("load_factor", |r| r.load_factor),
    ("case", |r| f64::from(r.case)),
    ("altitude_ft", |r| r.altitude_m / M_PER_FT),
    ("mach_low", |r| r.low.mach),
    ("mach_high", |r| r.high.mach),
    ("low_limit_code", |r| limit_code(r.low.limited_by)),
    ("high_limit_code", |r| limit_code(r.high.limited_by)),
];

/// One doghouse line row.
pub struct DoghouseRow {
    altitude_m: f64,
    case: u8,
    point: DoghousePoint,
}

/// Columns of `--doghouse-csv`; `sustained_load_factor` 0 where not even 1 g is sustained,
/// `within_limits` 0 beyond the q or Mach limit.
pub const DOGHOUSE_COLUMNS: Columns<DoghouseRow> = &[
    ("altitude_ft", |r| r.altitude_m / M_PER_FT),
    ("case", |r| f64::from(r.case)),
    ("mach", |r| r.point.mach),
    ("tas_kt", |r| m_s_to_kt(r.point.tas_m_s)),
    ("sustained_load_factor", |r| {
        r.point.sustained.load_factor.unwrap_or(0.0)
    }),
    ("sustained_turn_rate_dps", |r| {
        r.point.sustained.turn_rate_rad_s.to_degrees()
    }),
    ("sustained_limit_code", |r| {
        limit_code(Some(r.point.sustained.limited_by))
    }),
    ("nozzle_deg", |r| r.point.sustained.nozzle_rad.to_degrees()),
    ("lift_limit_load_factor", |r| r.point.lift_limit_load_factor),
    ("lift_limit_turn_rate_dps", |r| {
        r.point.lift_limit_turn_rate_rad_s.to_degrees()
    }),
    ("structure_limit_turn_rate_dps", |r| {
        r.point.structure_limit_turn_rate_rad_s.to_degrees()
    }),
    ("instantaneous_turn_rate_dps", |r| {
        r.point.instantaneous_turn_rate_rad_s().to_degrees()
    }),
    ("within_limits", |r| {
        f64::from(u8::from(r.point.outside.is_none()))
    }),
];

/// The rows of `--csv`, in the file's order (altitude, Mach, load factor, Case), skipping the
/// cells without a force balance.
pub fn grid_rows(grid: &PsGrid) -> Vec<GridRow> {
    let s = &grid.spec;
    let mut rows = Vec::new();
    for alt in 0..s.pressure_altitude_m.count {
        for m in 0..s.mach.count {
            for (l, &n) in s.load_factors.iter().enumerate() {
                for (c, case) in s.cases.iter().enumerate() {
                    let x = grid.sample(alt, m, l, c);
                    if x.ps_m_s.is_nan() {
                        continue;
                    }
                    rows.push(GridRow {
                        mach: s.mach.value(m),
                        altitude_m: s.pressure_altitude_m.value(alt),
                        load_factor: n,
                        case: case.number(),
                        ps_m_s: x.ps_m_s,
                        nozzle_rad: x.nozzle_rad,
                        lift_limit_load_factor: x.lift_limit_load_factor,
                        attainable: x.attainable(),
                    });
                }
            }
        }
    }
    rows
}

/// The rows of `--envelope-csv`: every interval of every envelope row.
pub fn envelope_rows(envelopes: &[SustainedEnvelope]) -> Vec<EnvelopeCsvRow> {
    let mut rows = Vec::new();
    for env in envelopes {
        for row in &env.rows {
            for iv in &row.intervals {
                rows.push(EnvelopeCsvRow {
                    load_factor: env.load_factor,
                    case: env.case.number(),
                    altitude_m: row.pressure_altitude_m,
                    low: iv.low,
                    high: iv.high,
                });
            }
        }
    }
    rows
}

/// The rows of `--doghouse-csv`: every point of every doghouse and Case.
pub fn doghouse_rows(doghouses: &[Doghouse]) -> Vec<DoghouseRow> {
    let mut rows = Vec::new();
    for d in doghouses {
        for cd in &d.cases {
            for p in &cd.points {
                rows.push(DoghouseRow {
                    altitude_m: d.spec.pressure_altitude_m,
                    case: cd.case.number(),
                    point: *p,
                });
            }
        }
    }
    rows
}

fn write_csv<T>(path: &Path, columns: Columns<T>, rows: &[T]) -> Result<(), CliError> {
    let mut csv = RecordCsv::create(path, columns)?;
    for row in rows {
        csv.record(row)?;
    }
    csv.finish()
}

/// File name of the P_s map of load factor `n` and `case`.
pub fn ps_map_file(n: f64, case: Case) -> String {
    format!("ps_map_n{n}_case{}.svg", case.number())
}

/// File name of the doghouse at `altitude_m`.
pub fn doghouse_file(altitude_m: f64) -> String {
    format!("doghouse_{:.0}ft.svg", altitude_m / M_PER_FT)
}

/// The chart titles' common part: aircraft, power, weight.
pub fn title_tail(aircraft: &str, settings: &PointSettings) -> String {
    format!(
        "{aircraft}, {}, {:.0} lb",
        settings.power.as_str(),
        settings.weight_n / N_PER_LBF
    )
}

/// Write every chart of `results` into `dir`; returns the file names written.
///
/// # Errors
/// An output error naming the file.
pub fn write_charts(
    dir: &Path,
    aircraft: &str,
    limits: &PerformanceLimits,
    results: &EnvelopeResults,
) -> Result<Vec<String>, CliError> {
    let spec = &results.grid.spec;
    let tail = title_tail(aircraft, &spec.settings);
    let mut files = Vec::new();
    for (l, &n) in spec.load_factors.iter().enumerate() {
        for (c, &case) in spec.cases.iter().enumerate() {
            let file = ps_map_file(n, case);
            let path = dir.join(&file);
            let title = format!("P_s at {n} g, {}: {tail}", case_label(case));
            write_svg(
                &ps_map_chart(&path, &title, &results.grid, l, c, limits)?,
                &path,
            )?;
            files.push(file);
        }
    }
    let file = "envelope.svg".to_string();
    let title = format!("Sustained envelope (P_s = 0) per load factor: {tail}");
    write_svg(
        &envelope_chart(&title, &results.grid, &results.envelopes, limits)?,
        &dir.join(&file),
    )?;
    files.push(file);
    for d in &results.doghouses {
        let file = doghouse_file(d.spec.pressure_altitude_m);
        let path = dir.join(&file);
        let title = format!(
            "Turn rate vs Mach at {:.0} ft: {tail}",
            d.spec.pressure_altitude_m / M_PER_FT
        );
        write_svg(&doghouse_chart(&path, &title, d)?, &path)?;
        files.push(file);
    }
    Ok(files)
}

fn describe(b: &Boundary) -> String {
    format!(
        "M {:.3} ({})",
        b.mach,
        b.limited_by.map_or("grid end", |c| c.as_str())
    )
}

fn print_summary(out: &mut Stdout, aircraft: &str, r: &EnvelopeResults) -> Result<(), CliError> {
    let s = &r.grid.spec;
    out.line(&format!(
        "{aircraft}: {} × {} grid, Mach {}…{}, {:.0}…{:.0} ft, power {}, load factors {:?}",
        s.mach.count,
        s.pressure_altitude_m.count,
        s.mach.min,
        s.mach.max,
        s.pressure_altitude_m.min / M_PER_FT,
        s.pressure_altitude_m.max / M_PER_FT,
        s.settings.power.as_str(),
        s.load_factors
    ))?;
    out.line("sustained envelope (P_s ≥ 0): highest grid altitude; Mach span at the lowest")?;
    for env in &r.envelopes {
        let ceiling = env
            .ceiling_row_m()
            .map_or("none".to_string(), |h| format!("{:.0} ft", h / M_PER_FT));
        let span = env
            .rows
            .first()
            .and_then(|row| Some((row.intervals.first()?, row.intervals.last()?)))
            .map_or("none".to_string(), |(lo, hi)| {
                format!("{} – {}", describe(&lo.low), describe(&hi.high))
            });
        out.line(&format!(
            "  {:>4} g  {:<26} ceiling {:>9}   {span}",
            env.load_factor,
            case_label(env.case),
            ceiling
        ))?;
    }
    for d in &r.doghouses {
        out.line(&format!(
            "doghouse at {:.0} ft (q limit at M {}):",
            d.spec.pressure_altitude_m / M_PER_FT,
            d.qbar_limit_mach
                .map_or("beyond the axis".to_string(), |m| format!("{m:.3}"))
        ))?;
        for cd in &d.cases {
            let within = cd.points.iter().filter(|p| p.outside.is_none());
            let best_sustained = within.clone().max_by(|a, b| {
                a.sustained
                    .turn_rate_rad_s
                    .total_cmp(&b.sustained.turn_rate_rad_s)
            });
            let best_inst = within.max_by(|a, b| {
                a.instantaneous_turn_rate_rad_s()
                    .total_cmp(&b.instantaneous_turn_rate_rad_s())
            });
            let corner = cd.corner.map_or("none".to_string(), |k| {
                format!(
                    "M {:.3} ({:.0} kt TAS, {:.2} deg/s)",
                    k.mach,
                    m_s_to_kt(k.tas_m_s),
                    k.turn_rate_rad_s.to_degrees()
                )
            });
            out.line(&format!(
                "  {:<26} max sustained {:>6.2} deg/s at M {:.3}; max instantaneous {:>6.2} deg/s at M {:.3}; corner {corner}",
                case_label(cd.case),
                best_sustained.map_or(0.0, |p| p.sustained.turn_rate_rad_s.to_degrees()),
                best_sustained.map_or(f64::NAN, |p| p.mach),
                best_inst.map_or(0.0, |p| p.instantaneous_turn_rate_rad_s().to_degrees()),
                best_inst.map_or(f64::NAN, |p| p.mach),
            ))?;
        }
    }
    Ok(())
}

/// [`request`] of `args` for `aircraft` (resolved from `args.aircraft` or given otherwise),
/// the power setting checked first.
///
/// # Errors
/// Exit 2 naming the flag and its range.
pub fn checked_request(
    args: &EnvelopeArgs,
    aircraft: &PerfAircraft,
) -> Result<EnvelopeRequest, CliError> {
    let power = power_of(args.power);
    check_power(aircraft, power)?;
    let (mach_range, alt_range) = point_ranges(aircraft, power);
    request(args, &**aircraft, power, mach_range, alt_range)
}

/// Run `skyward perf envelope`.
///
/// # Errors
/// Exit 2 for bad flags (before any computation), 1 for a failed point or output.
pub fn run(args: &EnvelopeArgs) -> Result<(), CliError> {
    let aircraft = resolve_aircraft(&args.aircraft)?;
    let request = checked_request(args, &aircraft)?;
    for path in [&args.csv, &args.envelope_csv, &args.doghouse_csv]
        .into_iter()
        .flatten()
    {
        probe_output_file(path)?;
    }
    if let Some(dir) = &args.svg {
        prepare_output_dir("--svg", dir)?;
    }
    let progress = Progress::delayed(
        work_units(&request) as u64,
        args.quiet,
        Duration::from_secs(1),
        "points",
    );
    let results = compute(&*aircraft, &request, &progress)?;
    progress.finish();
    if let Some(path) = &args.csv {
        write_csv(path, GRID_COLUMNS, &grid_rows(&results.grid))?;
    }
    if let Some(path) = &args.envelope_csv {
        write_csv(path, ENVELOPE_COLUMNS, &envelope_rows(&results.envelopes))?;
    }
    if let Some(path) = &args.doghouse_csv {
        write_csv(path, DOGHOUSE_COLUMNS, &doghouse_rows(&results.doghouses))?;
    }
    let mut out = Stdout::new();
    print_summary(&mut out, aircraft.name(), &results)?;
    if let Some(dir) = &args.svg {
        let files = write_charts(dir, aircraft.name(), &aircraft.limits(), &results)?;
        out.line(&format!(
            "{} charts written to {}",
            files.len(),
            dir.display()
        ))?;
    }
    out.finish()
}
