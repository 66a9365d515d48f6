//! Level idle deceleration with altitude hold (seed 000 §5.1.1, Table 5-1; spec §10.5).

use skyward_core::reference::ReferenceTable;
use skyward_core::units::{ft_to_m, kt_to_m_s};

use crate::seed000::crossing_time;
use skyward_sim::auto_flight::AutoFlight;
use skyward_sim::control::autopilot::{
    AutopilotGains, AutopilotTargets, SpeedTarget, VerticalTarget,
};
use skyward_sim::environment::Environment;
use skyward_sim::error::SimError;
use skyward_sim::models::jet_transport::TransportModel;
use skyward_sim::step::SimSettings;
use skyward_sim::trim::{TrimRequest, TrimSpeed, TrimThrust};

/// One Table 5-1 row: altitude and TAS breakpoints, with the thesis' times.
#[derive(Debug, Clone, PartialEq)]
pub struct DecelCase {
    /// Altitude, ft (as the table).
    pub altitude_ft: f64,
    /// TAS breakpoints, kt, decreasing (first is the start).
    pub tas_kt: Vec<f64>,
    /// Thesis MIT simulator cumulative times, s (column B, spec §10.5 / §11 item 12).
    pub mit_s: Vec<f64>,
    /// American Airlines simulator cumulative times, s (column A).
    pub american_airlines_s: Vec<f64>,
}

/// Result of one deceleration.
#[derive(Debug, Clone, PartialEq)]
pub struct DecelResult {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Breakpoints, m/s TAS.
    pub tas_m_s: Vec<f64>,
    /// Cumulative time from the first breakpoint to each breakpoint, s.
    pub times_s: Vec<f64>,
    /// Largest altitude deviation during the run, m.
    pub max_altitude_error_m: f64,
}

/// Table 5-1 of the seed (page 90), as bundled in `data/validation/seed000_table_5_1.csv`.
pub const TABLE_5_1_CSV: &str = include_str!("../../../../data/validation/seed000_table_5_1.csv");

/// Parses [`TABLE_5_1_CSV`] by column name (`altitude_ft`, `tas_kt`, `time_aa_s`,
/// `time_mit_s`; one row per breakpoint, rows of one altitude together).
///
/// # Errors
/// [`SimError::Reference`] naming file, line and column of a missing column or bad cell.
pub fn table_5_1_cases() -> Result<Vec<DecelCase>, SimError> {
    parse_table_5_1(TABLE_5_1_CSV)
}

fn parse_table_5_1(text: &str) -> Result<Vec<DecelCase>, SimError> {
    let table = ReferenceTable::parse("seed000_table_5_1.csv", text)?;
    let mut cases: Vec<DecelCase> = Vec::new();
    for row in table.rows() {
        let alt = row.f64("altitude_ft")?;
        let tas = row.f64("tas_kt")?;
        let aa = row.f64("time_aa_s")?;
        let mit = row.f64("time_mit_s")?;
        match cases.last_mut() {
            Some(c) if c.altitude_ft == alt => {
                c.tas_kt.push(tas);
                c.american_airlines_s.push(aa);
                c.mit_s.push(mit);
            }
            _ => cases.push(DecelCase {
                altitude_ft: alt,
                tas_kt: vec![tas],
                mit_s: vec![mit],
                american_airlines_s: vec![aa],
            }),
        }
    }
    Ok(cases)
}

/// Idle-thrust level deceleration at `altitude_m` through the TAS breakpoints `tas_m_s`
/// (decreasing): starts 3 kt above the first from a pitch-and-lift trim at idle, holds the
/// altitude with the autopilot (elevator), and returns the cumulative crossing times.
///
/// # Errors
/// Trim or simulation errors; [`SimError::RunTimeout`] if the last breakpoint is not reached
/// within 900 s.
pub fn level_idle_deceleration<M: TransportModel + Clone>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    gains: &AutopilotGains,
    altitude_m: f64,
    tas_m_s: &[f64],
) -> Result<DecelResult, SimError> {
    let start = tas_m_s[0] + kt_to_m_s(3.0);
    let mut req = TrimRequest::wings_level(altitude_m, TrimSpeed::Tas(start), 0.0);
    req.thrust = TrimThrust::FixedAccelerating { throttle_norm: 0.0 };
    let mut flight = AutoFlight::from_request(model.clone(), *env, *settings, *gains, &req)?;
    let targets = AutopilotTargets {
        speed: SpeedTarget::Throttle(0.0),
        vertical: VerticalTarget::Altitude(altitude_m),
        heading_rad: 0.0,
    };
    let mut times = vec![f64::NAN; tas_m_s.len()];
    let mut t0_s = f64::NAN;
    let mut max_err = 0.0f64;
    let (mut prev_t, mut prev_v) = (0.0, start);
    let mut next = 0;
    while next < tas_m_s.len() {
        if flight.sim.t_s > 900.0 {
            return Err(SimError::RunTimeout {
                run: "level idle deceleration",
                limit_s: 900.0,
                what: "the last TAS breakpoint",
            });
        }
        let m = flight.step(&targets)?;
        max_err = max_err.max((m.altitude_m - altitude_m).abs());
        while next < tas_m_s.len() && m.tas_m_s <= tas_m_s[next] {
            let tc = crossing_time(prev_t, prev_v, m.t_s, m.tas_m_s, tas_m_s[next]);
            if next == 0 {
                t0_s = tc;
            }
            times[next] = tc - t0_s;
            next += 1;
        }
        prev_t = m.t_s;
        prev_v = m.tas_m_s;
    }
    Ok(DecelResult {
        altitude_m,
        tas_m_s: tas_m_s.to_vec(),
        times_s: times,
        max_altitude_error_m: max_err,
    })
}

/// All six rows of Table 5-1 at the model's weight (the MIT simulator flew 225,000 lb).
///
/// # Errors
/// The first failing row's error.
pub fn table_5_1<M: TransportModel + Clone>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    gains: &AutopilotGains,
) -> Result<Vec<(DecelCase, DecelResult)>, SimError> {
    table_5_1_cases()?
        .into_iter()
        .map(|c| {
            let v: Vec<f64> = c.tas_kt.iter().map(|&k| kt_to_m_s(k)).collect();
            let r =
                level_idle_deceleration(model, env, settings, gains, ft_to_m(c.altitude_ft), &v)?;
            Ok((c, r))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::ReferenceError;

    #[test]
    fn table_5_1_by_column_name() {
        let cases = table_5_1_cases().unwrap();
        assert_eq!(cases.len(), 6);
        // Page 90, first row: 35,000 ft, 509 → 447 kt in 54 s (MIT) / 60 s (AA).
        assert_eq!(cases[0].altitude_ft, 35_000.0);
        assert_eq!(&cases[0].tas_kt[..2], &[509.0, 447.0]);
        assert_eq!(
            (cases[0].mit_s[1], cases[0].american_airlines_s[1]),
            (54.0, 60.0)
        );
    }

    #[test]
    fn bad_cell_is_an_error_not_a_nan() {
        // Used to become NaN silently (positional parse, `unwrap_or(f64::NAN)`).
        let bad = TABLE_5_1_CSV.replacen(",447,60,54", ",447,60,5 4", 1);
        let e = parse_table_5_1(&bad).unwrap_err();
        assert!(
            matches!(
                e,
                SimError::Reference(ref r) if matches!(**r, ReferenceError::BadCell {
                    file: "seed000_table_5_1.csv",
                    line: 3,
                    column: 8,
                    field: "time_mit_s",
                    ..
                })
            ),
            "{e}"
        );
    }
}
