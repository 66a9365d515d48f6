//! Max-thrust climb on the Table 5-2 schedule (seed 000 §5.1.2; spec §10.6).
//!
//! **Climb mode (design):** at maximum thrust the throttle cannot hold speed, so the
//! autopilot holds the speed on *pitch* ([`VerticalTarget::SpeedOnPitch`]): speed error → γ
//! command (PI) → pitch-attitude loop → elevator. The speed target is the schedule's CAS until
//! the Mach number reaches the schedule Mach (with the run's [`skyward_atmos::AirspeedLaw`]; the seed
//! reproduction uses eq 3-7, so M 0.78 is reached near 27,000 ft), then that Mach.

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

/// Table 5-2 of the seed (page 93), as bundled in `data/validation/seed000_table_5_2.csv`.
pub const TABLE_5_2_CSV: &str = include_str!("../../../../data/validation/seed000_table_5_2.csv");

/// One Table 5-2 row (thesis values; minutes rounded in the manual).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClimbTableRow {
    /// Altitude, kft.
    pub altitude_kft: f64,
    /// 707-300 operating manual time from brake release, min.
    pub aircraft_time_min: f64,
    /// Thesis simulator time, min.
    pub simulator_time_min: f64,
    /// Manual distance, nmi.
    pub aircraft_distance_nmi: f64,
    /// Thesis simulator distance, nmi.
    pub simulator_distance_nmi: f64,
}

/// Parses [`TABLE_5_2_CSV`] by column name.
///
/// # Errors
/// [`SimError::Reference`] naming file, line and column of a missing column or bad cell.
pub fn table_5_2_rows() -> Result<Vec<ClimbTableRow>, SimError> {
    let table = ReferenceTable::parse("seed000_table_5_2.csv", TABLE_5_2_CSV)?;
    table
        .rows()
        .map(|row| {
            Ok(ClimbTableRow {
                altitude_kft: row.f64("altitude_kft")?,
                aircraft_time_min: row.f64("aircraft_time_min")?,
                simulator_time_min: row.f64("simulator_time_min")?,
                aircraft_distance_nmi: row.f64("aircraft_distance_nmi")?,
                simulator_distance_nmi: row.f64("simulator_distance_nmi")?,
            })
        })
        .collect()
}

/// Climb schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct ClimbSchedule {
    /// CAS of the first segment, m/s (Table 5-2: 320 KIAS).
    pub cas_m_s: f64,
    /// Mach of the second segment (0.78).
    pub mach: f64,
    /// Start altitude, m (11,000 ft).
    pub start_altitude_m: f64,
    /// Altitudes at which time and distance are recorded, m, increasing; the run ends at the last.
    pub marks_m: Vec<f64>,
}

impl ClimbSchedule {
    /// The Table 5-2 schedule: 320 KIAS / M 0.78 from 11,000 ft, marks every 2,000 ft to 35,000 ft.
    pub fn table_5_2() -> Self {
        Self {
            cas_m_s: kt_to_m_s(320.0),
            mach: 0.78,
            start_altitude_m: ft_to_m(11_000.0),
            marks_m: (0..13)
                .map(|i| ft_to_m(11_000.0 + 2_000.0 * f64::from(i)))
                .collect(),
        }
    }
}

/// Time and horizontal distance from the start at one altitude mark.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClimbMark {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Time from the start, s.
    pub time_s: f64,
    /// Horizontal distance from the start, m (calm air: ground = air distance).
    pub distance_m: f64,
    /// Mach at the mark.
    pub mach: f64,
}

/// Flies the schedule at maximum thrust and records each mark.
///
/// # Errors
/// Trim or simulation errors; [`SimError::RunTimeout`] after 3,600 s.
pub fn max_thrust_climb<M: TransportModel + Clone>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    gains: &AutopilotGains,
    schedule: &ClimbSchedule,
) -> Result<Vec<ClimbMark>, SimError> {
    let mut req = TrimRequest::wings_level(
        schedule.start_altitude_m,
        TrimSpeed::Cas(schedule.cas_m_s),
        0.0,
    );
    req.thrust = TrimThrust::FixedFindPath { throttle_norm: 1.0 };
    let mut flight = AutoFlight::from_request(model.clone(), *env, *settings, *gains, &req)?;
    let vertical = VerticalTarget::SpeedOnPitch { throttle_norm: 1.0 };
    let mut marks = Vec::with_capacity(schedule.marks_m.len());
    let mut mach_phase = false;
    let (mut prev_t, mut prev_h, mut prev_d) = (0.0, schedule.start_altitude_m, 0.0);
    let mut distance_m = 0.0;
    let mut next = 0;
    while next < schedule.marks_m.len() {
        if flight.sim.t_s > 3_600.0 {
            return Err(SimError::RunTimeout {
                run: "max-thrust climb",
                limit_s: 3_600.0,
                what: "the last altitude mark",
            });
        }
        let m0 = flight.sim.measurements()?;
        mach_phase |= m0.mach >= schedule.mach;
        let speed = if mach_phase {
            SpeedTarget::Mach(schedule.mach)
        } else {
            SpeedTarget::Cas(schedule.cas_m_s)
        };
        let m = flight.step(&AutopilotTargets {
            speed,
            vertical,
            heading_rad: 0.0,
        })?;
        distance_m += m.ground_speed_m_s * flight.sim.settings().dt_s;
        let h = flight.sim.state.altitude_m();
        let t1 = flight.sim.t_s;
        if next == 0 && schedule.marks_m[0] <= schedule.start_altitude_m {
            marks.push(ClimbMark {
                altitude_m: schedule.start_altitude_m,
                time_s: 0.0,
                distance_m: 0.0,
                mach: m0.mach,
            });
            next = 1;
        }
        while next < schedule.marks_m.len() && h >= schedule.marks_m[next] {
            let level = schedule.marks_m[next];
            let tc = crossing_time(prev_t, prev_h, t1, h, level);
            let dc = prev_d + (distance_m - prev_d) * (tc - prev_t) / (t1 - prev_t);
            marks.push(ClimbMark {
                altitude_m: level,
                time_s: tc,
                distance_m: dc,
                mach: m.mach,
            });
            next += 1;
        }
        prev_t = t1;
        prev_h = h;
        prev_d = distance_m;
    }
    Ok(marks)
}
