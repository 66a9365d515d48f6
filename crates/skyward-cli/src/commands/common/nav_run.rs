//! One closed-loop navigation run (seed 000, the 4-D controller flying the 707): the run, its
//! typed report, its history CSV and its three plots. `nav run` and `demo` share these.

use std::path::Path;

use serde::Serialize;
use skyward_core::units::{m_s_to_ft_min, m_s_to_kt, m_to_ft, m_to_nmi, nmi_to_m, rad_to_deg};
use skyward_nav4d::{CockpitSpeed, DecisionPoint, Segment, WindowStage};
use skyward_studies::seed000::closed_loop::feasibility::is_lost;
use skyward_studies::seed000::closed_loop::{
    run_closed_loop, ClosedLoopRun, HistorySample, NavScenario,
};
use skyward_studies::sink::{RunEnd, Sink};

use crate::interrupt::Interrupt;

use crate::error::CliError;
use crate::writers::{write_svg, Columns, CsvStream, Figure, LineChart, SeriesStyle};

/// Fly an already parsed scenario (aircraft paths relative to `dir`), streaming its history
/// into `sink` as it is computed.
pub fn fly_scenario<K: Sink<HistorySample>>(
    scenario: &NavScenario,
    dir: &Path,
    sink: K,
) -> Result<ClosedLoopRun, CliError> {
    let setup = scenario.setup(dir)?;
    Ok(run_closed_loop(&setup, sink)?)
}

/// The report of one run: the JSON contract of `nav run --json` (keys of the contract
/// first), and what the text summary prints. Times s, speeds kt, altitudes and distances ft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NavRunReport {
    /// Earliest possible time of arrival at the start, s.
    pub epta_s: f64,
    /// Latest possible time of arrival at the start, s.
    pub lpta_s: f64,
    /// Assigned time of arrival, s.
    pub ata_s: f64,
    /// Time the waypoint was passed, s (none when it was not reached).
    pub arrival_time_s: Option<f64>,
    /// Arrival time minus ATA, s (+ late).
    pub arrival_error_s: Option<f64>,
    /// CAS at the waypoint, kt.
    pub arrival_cas_kt: Option<f64>,
    /// CAS at the waypoint minus the waypoint's, kt.
    pub airspeed_error_kt: Option<f64>,
    /// Altitude at the waypoint, ft.
    pub arrival_altitude_ft: Option<f64>,
    /// Whether the ATA lay inside [EPTA, LPTA] at the start.
    pub feasible: bool,
    /// Predicted miss at the start, s (0 when feasible; + late).
    pub predicted_miss_s: f64,
    /// Cross-track distance at the waypoint, ft.
    pub cross_track_ft: Option<f64>,
    /// Whether the run ended at the waypoint without error.
    pub completed: bool,
    /// The error that ended the run early.
    pub error: Option<String>,
    /// Time at which a run that started feasible became infeasible, s.
    pub became_infeasible_at_s: Option<f64>,
    /// Predicted miss at that moment, s.
    pub became_infeasible_miss_s: Option<f64>,
    /// Whether the arrival was within `PREDICTED_MISS_TOLERANCE_S` (1 s) of the ATA (none when
    /// the waypoint was not reached).
    pub arrival_on_time: Option<bool>,
    /// Predicted miss at the last recorded cycle, s.
    pub last_predicted_miss_s: Option<f64>,
    /// Largest change of the speed bug from one navigation cycle to the next over the run,
    /// kt CAS (a Mach bug converted at the current altitude with eq 3-7); 0 before a second
    /// cycle (issue 14).
    pub max_command_step_kt: f64,
    /// Time of the cycle that made it, s.
    pub max_command_step_time_s: Option<f64>,
    /// True along-course distance to go then, nmi.
    pub max_command_step_distance_to_go_nmi: Option<f64>,
    /// The controller's decision point at that cycle (`top-of-descent`,
    /// `deceleration-segment`, `final-change`), or none.
    pub max_command_step_decision: Option<&'static str>,
    /// Largest step at a cycle that crossed no decision point, kt CAS.
    pub max_command_step_outside_decisions_kt: f64,
}

impl NavRunReport {
    /// The report of `run`, flown against the assigned time `ata_s`, s.
    pub fn new(run: &ClosedLoopRun, ata_s: f64) -> Self {
        let a = run.arrival;
        // A predicted miss within the tolerance is on time (issue 9 item 7).
        let lost = run.feasibility.became_lost();
        let step = run.smoothness.max;
        NavRunReport {
            epta_s: run.start.epta_s,
            lpta_s: run.start.lpta_s,
            ata_s,
            arrival_time_s: a.map(|a| a.arrival_time_s),
            arrival_error_s: a.map(|a| a.arrival_error_s),
            arrival_cas_kt: a.map(|a| m_s_to_kt(a.arrival_cas_m_s)),
            airspeed_error_kt: a.map(|a| m_s_to_kt(a.airspeed_error_m_s)),
            arrival_altitude_ft: a.map(|a| m_to_ft(a.arrival_altitude_m)),
            feasible: run.start.feasible,
            predicted_miss_s: run.start.predicted_miss_s,
            cross_track_ft: a.map(|a| m_to_ft(a.cross_track_m)),
            completed: matches!(run.outcome, Ok(RunEnd::Completed)),
            error: match &run.outcome {
                Err(e) => Some(e.to_string()),
                Ok(RunEnd::Stopped { t_s }) => Some(format!("interrupted at t = {t_s:.1} s")),
                Ok(RunEnd::Completed) => None,
            },
            became_infeasible_at_s: lost.map(|h| h.t_s),
            became_infeasible_miss_s: lost.map(|h| h.predicted_miss_s),
            last_predicted_miss_s: run.feasibility.last_predicted_miss_s(),
            arrival_on_time: a.map(|a| !is_lost(a.arrival_error_s)),
            max_command_step_kt: m_s_to_kt(run.smoothness.max_step_m_s()),
            max_command_step_time_s: step.map(|s| s.t_s),
            max_command_step_distance_to_go_nmi: step.map(|s| m_to_nmi(s.distance_to_go_m)),
            max_command_step_decision: step.and_then(|s| s.decision).map(DecisionPoint::name),
            max_command_step_outside_decisions_kt: m_s_to_kt(
                run.smoothness.max_step_outside_decisions_m_s(),
            ),
        }
    }
}

fn stage_number(s: WindowStage) -> f64 {
    match s {
        WindowStage::Full => 1.0,
        WindowStage::PartialPeak => 2.0,
        WindowStage::FinalChange => 3.0,
    }
}

fn segment_number(s: Segment) -> f64 {
    match s {
        Segment::Cruise => 0.0,
        Segment::Descent => 1.0,
        Segment::Deceleration => 2.0,
    }
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// CSV columns of `nav run --csv` (and the demo's `test-1a.csv`): name and value together.
/// `commanded_cockpit` is the speed bug as shown (Mach, or CAS in kt); `cockpit_is_mach` 1
/// for Mach; stages 1 full, 2 partial peak, 3 final change; segment 0 cruise, 1 descent,
/// 2 deceleration.
pub const HISTORY_COLUMNS: Columns<HistorySample> = &[
    ("time_s", |h| h.t_s),
    ("distance_to_go_nmi", |h| m_to_nmi(h.distance_to_go_m)),
    ("altitude_ft", |h| m_to_ft(h.altitude_m)),
    ("profile_altitude_ft", |h| m_to_ft(h.profile_altitude_m)),
    ("tas_kt", |h| m_s_to_kt(h.tas_m_s)),
    ("cas_kt", |h| m_s_to_kt(h.cas_m_s)),
    ("mach", |h| h.mach),
    ("ground_speed_kt", |h| m_s_to_kt(h.ground_speed_m_s)),
    ("commanded_tas_kt", |h| m_s_to_kt(h.commanded_tas_m_s)),
    ("commanded_cockpit", |h| match h.commanded_cockpit {
        CockpitSpeed::Mach(m) => m,
        CockpitSpeed::CasMS(c) => m_s_to_kt(c),
    }),
    ("cockpit_is_mach", |h| {
        flag(matches!(h.commanded_cockpit, CockpitSpeed::Mach(_)))
    }),
    ("commanded_descent_rate_ft_min", |h| {
        m_s_to_ft_min(h.commanded_descent_rate_m_s)
    }),
    ("descent_rate_ft_min", |h| m_s_to_ft_min(h.descent_rate_m_s)),
    ("epta_s", |h| h.epta_s),
    ("lpta_s", |h| h.lpta_s),
    ("epta_stage", |h| stage_number(h.epta_stage)),
    ("lpta_stage", |h| stage_number(h.lpta_stage)),
    ("segment", |h| segment_number(h.segment)),
    ("throttle_norm", |h| h.throttle_norm),
    ("spoiler_deg", |h| rad_to_deg(h.spoiler_rad)),
    ("feasible", |h| flag(h.feasible)),
    ("predicted_miss_s", |h| h.predicted_miss_s),
];

/// The history stream of `nav run --csv` (and the demo's `test-1a.csv`): rows written as
/// they are computed; `path` is checked now, without touching an existing file.
pub fn history_stream(
    path: Option<&Path>,
    interrupt: Interrupt,
) -> Result<CsvStream<HistorySample>, CliError> {
    CsvStream::new(path, HISTORY_COLUMNS, interrupt)
}

/// The three plots of a run, written into `dir` (which must exist: see
/// [`super::paths::prepare_output_dir`]); returns their figures for an index page. The speed
/// chart marks the controller's decision points (`run.smoothness.decisions`).
pub fn write_plots(
    dir: &Path,
    h: &[HistorySample],
    run: &ClosedLoopRun,
    ata_s: f64,
) -> Result<Vec<Figure>, CliError> {
    let arrival = run.arrival;
    let d = |s: &HistorySample| m_to_nmi(s.distance_to_go_m);
    let mut arrival_pts = Vec::new();
    if let Some(a) = arrival {
        arrival_pts.push((0.0, a.arrival_time_s / 60.0));
    }
    let d0 = h.first().map(d).unwrap_or(m_to_nmi(nmi_to_m(100.0)));
    let window = LineChart::new(
        "Arrival window: EPTA and LPTA against distance to go (thesis Figs 1-3, 1-4)",
        "distance to go, nmi",
        "time of arrival on the simulation clock, min",
    )
    .with_series(
        "EPTA (earliest possible)",
        h.iter().map(|s| (d(s), s.epta_s / 60.0)).collect(),
        SeriesStyle::Solid { color: 0 },
    )
    .with_series(
        "LPTA (latest possible)",
        h.iter().map(|s| (d(s), s.lpta_s / 60.0)).collect(),
        SeriesStyle::Solid { color: 1 },
    )
    .with_series(
        "ATA (assigned)",
        vec![(d0, ata_s / 60.0), (0.0, ata_s / 60.0)],
        SeriesStyle::Dashed { color: 2 },
    )
    .with_series(
        "actual arrival",
        arrival_pts,
        SeriesStyle::Points { color: 3 },
    );
    let mut window = window;
    window.x_reversed = true;
    let mut vertical = LineChart::new(
        "Vertical profile: altitude against distance to go",
        "distance to go, nmi",
        "altitude, ft",
    )
    .with_series(
        "planned profile (3° descent, level deceleration)",
        h.iter()
            .map(|s| (d(s), m_to_ft(s.profile_altitude_m)))
            .collect(),
        SeriesStyle::Dashed { color: 2 },
    )
    .with_series(
        "flown",
        h.iter().map(|s| (d(s), m_to_ft(s.altitude_m))).collect(),
        SeriesStyle::Solid { color: 0 },
    );
    vertical.x_reversed = true;
    let speed = LineChart::new("Speed against command", "time, min", "airspeed, kt")
        .with_series(
            "commanded TAS (speed bug)",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.commanded_tas_m_s)))
                .collect(),
            SeriesStyle::Dashed { color: 1 },
        )
        .with_series(
            "flown TAS",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.tas_m_s)))
                .collect(),
            SeriesStyle::Solid { color: 0 },
        )
        .with_series(
            "flown CAS",
            h.iter()
                .map(|s| (s.t_s / 60.0, m_s_to_kt(s.cas_m_s)))
                .collect(),
            SeriesStyle::Solid { color: 4 },
        )
        .with_series(
            "decision points (top of descent, deceleration segment, final change)",
            run.smoothness
                .decisions
                .iter()
                .map(|d| (d.t_s / 60.0, m_s_to_kt(d.commanded_tas_m_s)))
                .collect(),
            SeriesStyle::Points { color: 3 },
        );
    let files = [
        ("window.svg", &window, "The arrival window. At every navigation cycle the controller computes the earliest (EPTA) and latest (LPTA) times it could still reach the waypoint at, flying the fastest and slowest allowed speed schedules; the assigned time (ATA, dashed) must stay between them. As the distance shrinks the window closes onto the ATA, and the dot marks the actual arrival."),
        ("vertical.svg", &vertical, "The vertical profile. The dashed line is the planned descent: cruise, the 3° linear descent that ends at the waypoint altitude one deceleration segment early, then level flight while slowing to 250 KIAS. The solid line is the altitude the 6-DOF 707 flew on the descent-rate bug."),
        ("speed.svg", &speed, "Speed against command. The dashed line is the commanded true airspeed (the speed bug is shown to the pilot as Mach above 25,000 ft and as CAS below); the solid lines are the flown TAS and CAS. The command rises or falls as the controller trades the remaining time against the remaining distance. The dots mark the controller's decision points, where its logic switches on purpose: the top of descent, the entry into the level deceleration segment (where the thesis' listing makes the command jump: its plans lose a phantom stretch of descent ramp; `[controller] ramp_entry = \"continuous\"` removes the jump) and the start of the final change to 250 KIAS."),
    ];
    let mut figures = Vec::new();
    for (file, chart, explanation) in files {
        write_svg(chart, &dir.join(file))?;
        figures.push(Figure {
            file: file.to_string(),
            caption: chart.title.clone(),
            explanation: explanation.to_string(),
        });
    }
    Ok(figures)
}
