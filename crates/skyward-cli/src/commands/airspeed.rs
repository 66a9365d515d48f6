//! `skyward airspeed`: one given speed → TAS, EAS, CAS, Mach, q̄ at an altitude.
//!
//! The given speed is checked against its range before converting (Mach 0…5, CAS/EAS/TAS
//! 0…5,000 kt; [`crate::ranges`]), and the converted Mach number against Mach 5, the limit of
//! the perfect-gas pitot formulas; values are reported in the unit given.

use serde::Serialize;
use skyward_atmos::{AirData, Airspeeds, AtmosphereModel};
use skyward_core::units::{kt_to_m_s, m_s_to_kt, m_to_ft};

use crate::args::{AirspeedArgs, SpeedArg};
use crate::commands::common::atmosphere::{air_at, altitude_m_from_args};
use crate::error::{CliError, RunError};
use crate::output::{print_json, Stdout};
use crate::ranges::{with_unit, FlagRange, CAS_KT, EAS_KT, ISA_DEV_K, MACH, TAS_KT};
use skyward_data::format::num;

/// Convert the one given speed flag into all airspeeds; exit 2 outside the flag's range or
/// when the result is faster than Mach 5.
pub fn airspeeds_from_args(speed: &SpeedArg, air: &AirData) -> Result<Airspeeds, CliError> {
    type Convert = fn(f64, &AirData) -> Result<Airspeeds, skyward_atmos::AtmosError>;
    let (value, range, convert): (f64, FlagRange, Convert) =
        match (speed.cas_kt, speed.eas_kt, speed.tas_kt, speed.mach) {
            (Some(v), None, None, None) => (v, CAS_KT, |v, a| Airspeeds::from_cas(kt_to_m_s(v), a)),
            (None, Some(v), None, None) => (v, EAS_KT, |v, a| Airspeeds::from_eas(kt_to_m_s(v), a)),
            (None, None, Some(v), None) => (v, TAS_KT, |v, a| Airspeeds::from_tas(kt_to_m_s(v), a)),
            (None, None, None, Some(v)) => (v, MACH, Airspeeds::from_mach),
            _ => {
                return Err(CliError::bad_argument(
                    "--cas-kt/--eas-kt/--tas-kt/--mach",
                    "give exactly one speed",
                ))
            }
        };
    range.check(value)?;
    // In range, on air the model produced: the library cannot refuse these inputs.
    let v = convert(value, air).map_err(RunError::from)?;
    if v.mach > MACH.max {
        return Err(CliError::bad_argument(
            range.flag,
            format!(
                "{} is Mach {} at {} ft, above Mach {} (the perfect-gas pitot formulas' limit)",
                with_unit(value, range.unit),
                num(v.mach),
                num(m_to_ft(air.altitude_m).round()),
                num(MACH.max)
            ),
        ));
    }
    Ok(v)
}

/// `airspeed --json`: the four speeds, kt (Mach unitless), and the dynamic pressure, Pa.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct AirspeedReport {
    tas_kt: f64,
    eas_kt: f64,
    cas_kt: f64,
    mach: f64,
    qbar_pa: f64,
}

/// Run `skyward airspeed`.
pub fn run(args: &AirspeedArgs) -> Result<(), CliError> {
    let model = AtmosphereModel::Us1976 {
        isa_dev_k: ISA_DEV_K.check(args.isa_dev_k)?,
    };
    let altitude_m = altitude_m_from_args(&model, &args.altitude)?;
    let air = air_at(&model, altitude_m)?;
    let v = airspeeds_from_args(&args.speed, &air)?;
    if args.json {
        return print_json(&AirspeedReport {
            tas_kt: m_s_to_kt(v.tas_m_s),
            eas_kt: m_s_to_kt(v.eas_m_s),
            cas_kt: m_s_to_kt(v.cas_m_s),
            mach: v.mach,
            qbar_pa: v.qbar_pa,
        });
    }
    let mut out = Stdout::new();
    for line in airspeed_report(&air, &v, args.isa_dev_k) {
        out.line(&line)?;
    }
    out.finish()
}

/// The human-readable lines for one set of airspeeds.
fn airspeed_report(air: &AirData, v: &Airspeeds, isa_dev_k: f64) -> Vec<String> {
    vec![
        format!(
            "altitude {:.0} ft ({:.1} m), ISA{:+} K, US 1976",
            m_to_ft(air.altitude_m),
            air.altitude_m,
            isa_dev_k
        ),
        format!(
            "  TAS   {:>10.3} kt  {:>10.3} m/s",
            m_s_to_kt(v.tas_m_s),
            v.tas_m_s
        ),
        format!(
            "  EAS   {:>10.3} kt  {:>10.3} m/s",
            m_s_to_kt(v.eas_m_s),
            v.eas_m_s
        ),
        format!(
            "  CAS   {:>10.3} kt  {:>10.3} m/s",
            m_s_to_kt(v.cas_m_s),
            v.cas_m_s
        ),
        format!("  Mach  {:>10.5}", v.mach),
        format!("  q̄     {:>10.2} Pa (dynamic pressure)", v.qbar_pa),
        format!(
            "  qc    {:>10.2} Pa (impact pressure)",
            v.impact_pressure_pa
        ),
    ]
}
