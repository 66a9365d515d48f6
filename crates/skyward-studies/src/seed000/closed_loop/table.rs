//! Table 5-3 in closed loop: the 15 piloted tests re-flown by the 6-DOF 707 and the autopilot.
//!
//! Seed 000 Table 5-3 (thesis p. 97), spec nav4d-707 §10.7 (1C invalid), §10.9 item 8, Appendix
//! B.3. Each test starts level and trimmed at its listing IC (IC 1: 35,000 ft, 804 ft/s, heading
//! 53°; IC 2: 25,000 ft, 835 ft/s, heading 107°) at the table's initial distance, with the
//! table's ATA on a clock that starts at 0, waypoint 10,000 ft / 250 KIAS, zero wind. Controller
//! profile per altitude as the open-loop tests use it: `table-calibrated` for the 35,000-ft
//! tests, `listing` for the 25,000-ft tests (spec §11 item 1, §10.9 item 6). Absolute thesis
//! EPTA/LPTA carry per-test clock offsets (2A is 71 s off), so our window is shown beside theirs.

use serde::Serialize;
use skyward_core::units::{ft_to_m, m_s_to_kt, nmi_to_m};
use skyward_sim::{AutopilotGains, JetTransportSim, PilotImperfections, SimSettings, TrimSpeed};

use crate::seed000::closed_loop::error::ClosedLoopError;
use crate::seed000::closed_loop::run::run_closed_loop;
use crate::seed000::closed_loop::setup::{
    listing_ic_heading_rad, ClosedLoopSetup, InitialCondition,
};
use crate::seed000::table_5_3::{table_5_3, Table53Row};
use skyward_nav4d::config::{ControllerConfig, ControllerProfile};

/// Options of the Table 5-3 closed-loop runner.
#[derive(Debug, Clone)]
pub struct Table53Options {
    /// Numerical settings (default: [`SimSettings::seed000`]).
    pub settings: SimSettings,
    /// Autopilot gains (`None`: the bundled 707's `[autopilot]` table).
    pub gains: Option<AutopilotGains>,
    /// Pilot imperfections; `None` = perfect autopilot.
    pub pilot: Option<PilotImperfections>,
    /// History interval, s.
    pub output_interval_s: f64,
}

impl Default for Table53Options {
    fn default() -> Self {
        Self {
            settings: SimSettings::seed000(),
            gains: None,
            pilot: None,
            output_interval_s: 30.0,
        }
    }
}

/// One test, ours beside the thesis (times s on the run's clock, speeds kt as published).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table53ClosedLoopRow {
    /// Test name, e.g. `1B`.
    pub test: String,
    /// Valid in the thesis (1C is not).
    pub valid: bool,
    /// Initial distance, nmi.
    pub distance_nmi: f64,
    /// Initial altitude, ft.
    pub initial_altitude_ft: f64,
    /// Our EPTA at the start, s.
    pub epta_s: f64,
    /// Our LPTA at the start, s.
    pub lpta_s: f64,
    /// Thesis EPTA, s.
    pub thesis_epta_s: f64,
    /// Thesis LPTA, s.
    pub thesis_lpta_s: f64,
    /// Assigned time of arrival, s.
    pub ata_s: f64,
    /// Feasible at the start.
    pub feasible_at_start: bool,
    /// Our arrival error, s (+ late).
    pub arrival_error_s: f64,
    /// Thesis arrival error, s.
    pub thesis_arrival_error_s: f64,
    /// Our arrival CAS − 250 kt, kt.
    pub airspeed_error_kt: f64,
    /// Thesis airspeed error, kt.
    pub thesis_airspeed_error_kt: f64,
    /// Our arrival altitude, ft.
    pub arrival_altitude_ft: f64,
}

/// The closed-loop setup of one Table 5-3 test.
///
/// # Errors
/// Only if the bundled aircraft were broken.
pub fn table_5_3_setup(
    row: &Table53Row,
    options: &Table53Options,
) -> Result<ClosedLoopSetup, ClosedLoopError> {
    let aircraft = JetTransportSim::b707_320b()?;
    let initial = InitialCondition {
        altitude_m: ft_to_m(row.initial_altitude_ft),
        speed: TrimSpeed::Tas(ft_to_m(row.initial_tas_ft_s)),
        distance_m: nmi_to_m(row.distance_nmi),
        heading_rad: listing_ic_heading_rad(row.initial_condition),
    };
    let mut s = ClosedLoopSetup::seed000(
        aircraft,
        initial,
        ClosedLoopSetup::thesis_waypoint(row.ata_s),
    );
    s.controller = ControllerConfig::with_profile(if row.initial_altitude_ft > 30_000.0 {
        ControllerProfile::TableCalibrated
    } else {
        ControllerProfile::Listing
    });
    s.settings = options.settings;
    if let Some(g) = options.gains {
        s.gains = g;
    }
    s.pilot = options.pilot;
    s.output_interval_s = options.output_interval_s;
    Ok(s)
}

/// Flies all 15 tests (in parallel on rayon's current pool; results in table order).
///
/// # Errors
/// [`ClosedLoopError::TableTest`] naming the first test whose run failed or did not arrive.
pub fn table_5_3_closed_loop(
    options: &Table53Options,
) -> Result<Vec<Table53ClosedLoopRow>, ClosedLoopError> {
    let rows = table_5_3()?;
    let results = skyward_batch::run_batch(rows.len(), 0, None, |i, _rng| {
        let row = &rows[i];
        let wrap = |e: ClosedLoopError| ClosedLoopError::TableTest {
            test: row.test.clone(),
            source: Box::new(e),
        };
        let setup = table_5_3_setup(row, options).map_err(wrap)?;
        let run = run_closed_loop(&setup, ()).map_err(wrap)?;
        let start = run.start;
        let a = run.arrived().map_err(wrap)?;
        Ok(Table53ClosedLoopRow {
            test: row.test.clone(),
            valid: row.valid,
            distance_nmi: row.distance_nmi,
            initial_altitude_ft: row.initial_altitude_ft,
            epta_s: start.epta_s,
            lpta_s: start.lpta_s,
            thesis_epta_s: row.thesis_epta_s,
            thesis_lpta_s: row.thesis_lpta_s,
            ata_s: row.ata_s,
            feasible_at_start: start.feasible,
            arrival_error_s: a.arrival_error_s,
            thesis_arrival_error_s: row.thesis_arrival_error_s,
            airspeed_error_kt: m_s_to_kt(a.airspeed_error_m_s),
            thesis_airspeed_error_kt: row.thesis_airspeed_error_kt,
            arrival_altitude_ft: a.arrival_altitude_m / skyward_core::units::M_PER_FT,
        })
    });
    results.into_iter().collect()
}
