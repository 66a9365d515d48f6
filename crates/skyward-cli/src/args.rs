//! Raw command-line flags (clap). Values are parsed here; physical validation (ranges) happens
//! in each command, which reports the offending flag.

use clap::{Args, Parser, Subcommand, ValueEnum};
use skyward_sim::StepScheme;

/// Skyward: aircraft flight simulation and analysis.
///
/// Every quantity on the command line carries its unit in the flag name (`--alt-ft`,
/// `--cas-kt`). Exit codes: 0 success, 2 bad input, 1 failed run, 130 interrupted.
#[derive(Debug, Parser)]
#[command(name = "skyward", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// Top-level commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Standard atmosphere at one altitude, or a CSV table over a range of altitudes.
    ///
    /// US Standard Atmosphere 1976 (= ICAO 1993) from -5,000 m to 86,000 m geometric
    /// altitude, exact equations; optionally an ISA+ΔT day (pressure altitude convention,
    /// -100…+100 K), or the 707 thesis' fast approximations (`--model seed000-fast`,
    /// -1,000 m…45,000 ft). Altitudes outside the model's range exit 2 (a --table is checked
    /// whole before its first row).
    Atmos(AtmosArgs),
    /// Convert one airspeed (CAS, EAS, TAS or Mach) into all four at an altitude.
    ///
    /// Subsonic and supersonic (Rayleigh pitot formula above Mach 1), any altitude in the US
    /// 1976 range and ISA+ΔT day (-100…+100 K). Also prints dynamic pressure and impact
    /// pressure. Ranges: Mach 0…5 (the perfect-gas pitot formulas' limit), CAS/EAS/TAS
    /// 0…5,000 kt and at most Mach 5 at the given altitude; outside them, exit 2.
    Airspeed(AirspeedArgs),
    /// The Boeing 707-320B 6-DOF model (seed 000): trim, vmax, Table 5-1/5-2 runs, free flight.
    #[command(subcommand)]
    B707(crate::commands::b707::B707Command),
    /// Time-controlled 4-D navigation (seed 000): EPTA/LPTA, speed and descent bugs, closed
    /// loop with the 707; one scenario, Table 5-3, Monte Carlo batches.
    #[command(subcommand)]
    Nav(crate::commands::nav::NavCommand),
    /// Aircraft data files: list the bundled ones, check (load and validate) any file.
    #[command(subcommand)]
    Aircraft(AircraftCommand),
    /// Point performance with thrust-vector control (seed 001): specific excess power,
    /// sustained and instantaneous turns, the optimum nozzle angle.
    #[command(subcommand)]
    Perf(crate::commands::perf::PerfCommand),
    /// One-on-one air combat with the Adaptive Maneuvering Logic (seed 002): engagements with
    /// the report's printouts, CSV and Tacview replays, Monte Carlo, standard geometries.
    #[command(subcommand)]
    Combat(crate::commands::combat::CombatCommand),
    /// NASA NESC 6-DOF check-cases 1–10 on a rotating WGS-84 earth with J2: run one case or
    /// scenario file (CSV in NASA's column names), or check them all against NASA's tools.
    #[command(subcommand)]
    Nesc(crate::commands::nesc::NescCommand),
    /// The main job on the bundled defaults: atmosphere and airspeeds, the 707 against the
    /// thesis' Table 5-1, thesis test 1A in closed loop; writes plots and index.html to --out.
    Demo(DemoArgs),
}

/// `skyward aircraft …`.
#[derive(Debug, Subcommand)]
pub enum AircraftCommand {
    /// List the bundled aircraft (usable by name wherever an aircraft file is expected).
    List,
    /// Load and validate an aircraft file (or bundled name); report every problem at once.
    Check {
        /// Path to an aircraft TOML file, or a bundled name such as `b707-320b`.
        file: String,
    },
}

/// Which atmosphere model a command uses (`atmos --model`, `b707 … --atmosphere`; each flag
/// has its own default).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AtmosphereArg {
    /// US Standard Atmosphere 1976, exact equations (the 707 commands add standard gravity
    /// and exact CAS).
    Us1976,
    /// Seed 000 (707 thesis) fast approximations: density eq 3-2, speed of sound eq 3-4 (the
    /// 707 commands add g = 32.2 ft/s² and cockpit KIAS by eq 3-7).
    Seed000Fast,
}

/// Which integrator a 707 run uses (`b707 … --integrator`), mapped onto
/// [`StepScheme`] (a foreign type cannot derive clap's `ValueEnum` here). `seed000` is the seed
/// scheme ([`StepScheme::Seed000`]), as in scenario files; the old name `ab2` is accepted too.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Classical Runge–Kutta, 4th order.
    Rk4,
    /// Seed 000: AB2 on accelerations, rectangular on positions.
    #[value(name = "seed000", alias = "ab2")]
    Seed000,
    /// Forward Euler.
    Euler,
}

impl From<IntegratorArg> for StepScheme {
    fn from(arg: IntegratorArg) -> Self {
        match arg {
            IntegratorArg::Rk4 => StepScheme::Rk4,
            IntegratorArg::Seed000 => StepScheme::Seed000,
            IntegratorArg::Euler => StepScheme::Euler,
        }
    }
}

/// An altitude given in feet or metres (exactly one).
#[derive(Debug, Clone, Args)]
#[group(required = false, multiple = false)]
pub struct AltitudeArg {
    /// Geometric altitude, feet (within the atmosphere model's range).
    #[arg(long = "alt-ft", value_name = "FT", value_parser = finite_f64, allow_hyphen_values = true)]
    pub alt_ft: Option<f64>,
    /// Geometric altitude, metres (within the atmosphere model's range).
    #[arg(long = "alt-m", value_name = "M", value_parser = finite_f64, allow_hyphen_values = true)]
    pub alt_m: Option<f64>,
}

/// `skyward atmos`.
#[derive(Debug, Args)]
pub struct AtmosArgs {
    /// The altitude (one of --alt-ft / --alt-m) unless --table is given.
    #[command(flatten)]
    pub altitude: AltitudeArg,
    /// Temperature deviation from the standard day, kelvin (ISA+ΔT), -100…+100 K.
    #[arg(long = "isa-dev-k", value_name = "K", default_value_t = 0.0, value_parser = finite_f64, allow_hyphen_values = true)]
    pub isa_dev_k: f64,
    /// Atmosphere model.
    #[arg(long, value_enum, default_value_t = AtmosphereArg::Us1976)]
    pub model: AtmosphereArg,
    /// Print one JSON object: altitude_m, temperature_k, pressure_pa, density_kg_m3,
    /// speed_of_sound_m_s, dynamic_viscosity_pa_s, model.
    #[arg(long)]
    pub json: bool,
    /// Print a CSV table over START:END:STEP feet (e.g. 0:65000:1000), unit-suffixed columns;
    /// at most 100,000 rows, every altitude inside the model's range (checked before the first
    /// row is printed).
    #[arg(long, value_name = "START:END:STEP", conflicts_with_all = ["alt_ft", "alt_m", "json"], allow_hyphen_values = true)]
    pub table: Option<String>,
    /// With --table, the range is in metres instead of feet.
    #[arg(long = "table-in-m", requires = "table")]
    pub table_in_m: bool,
}

/// `skyward airspeed`.
#[derive(Debug, Args)]
pub struct AirspeedArgs {
    /// The altitude (exactly one of --alt-ft / --alt-m).
    #[command(flatten)]
    pub altitude: AltitudeArg,
    /// The given speed (exactly one).
    #[command(flatten)]
    pub speed: SpeedArg,
    /// Temperature deviation from the standard day, kelvin (ISA+ΔT), -100…+100 K.
    #[arg(long = "isa-dev-k", value_name = "K", default_value_t = 0.0, value_parser = finite_f64, allow_hyphen_values = true)]
    pub isa_dev_k: f64,
    /// Print one JSON object: tas_kt, eas_kt, cas_kt, mach, qbar_pa.
    #[arg(long)]
    pub json: bool,
}

/// Exactly one airspeed.
#[derive(Debug, Clone, Args)]
#[group(required = true, multiple = false)]
pub struct SpeedArg {
    /// Calibrated airspeed, knots (0…5,000 kt, at most Mach 5).
    #[arg(long = "cas-kt", value_name = "KT", value_parser = finite_f64, allow_hyphen_values = true)]
    pub cas_kt: Option<f64>,
    /// Equivalent airspeed, knots (0…5,000 kt, at most Mach 5).
    #[arg(long = "eas-kt", value_name = "KT", value_parser = finite_f64, allow_hyphen_values = true)]
    pub eas_kt: Option<f64>,
    /// True airspeed, knots (0…5,000 kt, at most Mach 5).
    #[arg(long = "tas-kt", value_name = "KT", value_parser = finite_f64, allow_hyphen_values = true)]
    pub tas_kt: Option<f64>,
    /// Mach number, 0…5.
    #[arg(long, value_name = "M", value_parser = finite_f64, allow_hyphen_values = true)]
    pub mach: Option<f64>,
}

/// `skyward demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Directory for the demo's plots, CSV and index.html (created, and checked before the
    /// runs: a file in its place is a bad argument, exit 2).
    #[arg(long, value_name = "DIR", default_value = "skyward-demo")]
    pub out: std::path::PathBuf,
}

/// A float that must be finite (rejects `NaN`, `inf` and overflowing text such as `1e400`),
/// for every numeric flag; `-0` becomes `0` so no message or figure shows `-0`. Ranges are
/// checked later, per flag ([`crate::ranges`]).
pub fn finite_f64(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a number, found '{s}'"))?;
    if v.is_finite() {
        Ok(v + 0.0)
    } else {
        Err(format!("expected a finite number, found '{s}'"))
    }
}
