//! `skyward airspeed`: one given speed → TAS, EAS, CAS, Mach, q̄ at an altitude.

use skyward_atmos::{AirData, Airspeeds, AtmosphereModel};
use skyward_core::units::{kt_to_m_s, m_s_to_kt, m_to_ft};

use crate::args::{AirspeedArgs, SpeedArg};
use crate::commands::atmos::{air_at, altitude_m_from_args};
use crate::error::CliError;
use crate::output::{print_json, Stdout};

/// Convert the one given speed flag into all airspeeds.
pub fn airspeeds_from_args(speed: &SpeedArg, air: &AirData) -> Result<Airspeeds, CliError> {
    let (result, flag) = match (speed.cas_kt, speed.eas_kt, speed.tas_kt, speed.mach) {
        (Some(v), None, None, None) => (Airspeeds::from_cas(kt_to_m_s(v), air), "--cas-kt"),
        (None, Some(v), None, None) => (Airspeeds::from_eas(kt_to_m_s(v), air), "--eas-kt"),
        (None, None, Some(v), None) => (Airspeeds::from_tas(kt_to_m_s(v), air), "--tas-kt"),
        (None, None, None, Some(v)) => (Airspeeds::from_mach(v, air), "--mach"),
        _ => {
            return Err(CliError::bad_argument(
                "--cas-kt/--eas-kt/--tas-kt/--mach",
                "give exactly one speed",
            ))
        }
    };
    result.map_err(|e| CliError::bad_argument(flag, e))
}

/// Run `skyward airspeed`.
pub fn run(args: &AirspeedArgs) -> Result<(), CliError> {
    let model = AtmosphereModel::Us1976 {
        isa_dev_k: args.isa_dev_k,
    };
    let (altitude_m, flag) = altitude_m_from_args(&args.altitude)?;
    let air = air_at(&model, altitude_m, flag)?;
    let v = airspeeds_from_args(&args.speed, &air)?;
    if args.json {
        return print_json(&serde_json::json!({
            "tas_kt": m_s_to_kt(v.tas_m_s),
            "eas_kt": m_s_to_kt(v.eas_m_s),
            "cas_kt": m_s_to_kt(v.cas_m_s),
            "mach": v.mach,
            "qbar_pa": v.qbar_pa,
        }));
    }
    let mut out = Stdout::new();
    for line in airspeed_report(&air, &v, args.isa_dev_k) {
        out.line(&line)?;
    }
    out.finish()
}

/// The human-readable lines for one set of airspeeds.
pub fn airspeed_report(air: &AirData, v: &Airspeeds, isa_dev_k: f64) -> Vec<String> {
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
