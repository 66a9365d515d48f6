//! One closed-loop run: the 6-DOF 707 with the bug-following autopilot flying the 4-D
//! controller's bugs (seed 000 Chapter V, spec nav4d-707 §9, §10.9 item 8).
//!
//! ```text
//!  trim (level, ψ0) ─► Simulation + Autopilot (or PilotModel)
//!  every step (dt):   measurements ─► waypoint passed? (along-course distance ≤ 0) ─► stop
//!  every 1/3 s:       Measurement (+ bias/noise, ChaCha8) ─► NavController::update ─► Guidance
//!  every step:        bugs ─► AutopilotTargets ─► controls ─► Simulation::step
//!                     speed:    commanded TAS as Mach above 25,000 ft, CAS below (sim's law)
//!                     vertical: Altitude(h_sel) in SEG1; VerticalSpeed(−ḣ_C) on the ramp and in
//!                               SEG3; Altitude(h_wp) once within the capture height of h_wp
//!                     heading:  bearing to the waypoint corrected for the measured drift
//! ```
//! The arrival time is interpolated linearly between the two steps that straddle the fix.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::Serialize;
use skyward_atmos::seed000::seed000_cas_from_mach_linear;
use skyward_sim::{
    trim, AirspeedLaw, Autopilot, AutopilotTargets, JetTransportSim, Measurements, Pilot,
    PilotModel, SimError, Simulation, SixDof, SpeedTarget, TransportModel, TrimRequest,
    VerticalTarget,
};

use std::ops::ControlFlow;

use crate::seed000::closed_loop::error::ClosedLoopError;
use crate::seed000::closed_loop::feasibility::FeasibilityWatch;
use crate::seed000::closed_loop::setup::ClosedLoopSetup;
use crate::seed000::closed_loop::smoothness::CommandSmoothness;
use crate::sink::{output_samples, RunEnd, Sink, MAX_OUTPUT_SAMPLES};
use skyward_nav4d::arrival_window::WindowStage;
use skyward_nav4d::controller::{Guidance, HorizontalFix, Measurement, NavController, NavState};
use skyward_nav4d::profile::{Route, Segment};
use skyward_nav4d::speed_command::CockpitSpeed;

/// Inside this distance the heading command is frozen (the bearing to a fix being passed
/// abeam swings fast; a pilot holds the heading), m.
const HEADING_FREEZE_M: f64 = 2.0 * 1852.0;

/// One history sample (SI; the CLI writes unit-suffixed columns from these names).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HistorySample {
    /// Time, s.
    pub t_s: f64,
    /// True along-course distance to go, m.
    pub distance_to_go_m: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// TAS, m/s.
    pub tas_m_s: f64,
    /// Cockpit CAS (the run's airspeed law), m/s.
    pub cas_m_s: f64,
    /// Mach.
    pub mach: f64,
    /// Ground speed, m/s.
    pub ground_speed_m_s: f64,
    /// The speed bug as the controller shows it (Mach or CAS).
    pub commanded_cockpit: CockpitSpeed,
    /// Commanded TAS, m/s.
    pub commanded_tas_m_s: f64,
    /// Commanded descent rate, m/s (positive down).
    pub commanded_descent_rate_m_s: f64,
    /// Actual descent rate, m/s (positive down).
    pub descent_rate_m_s: f64,
    /// EPTA, s.
    pub epta_s: f64,
    /// LPTA, s.
    pub lpta_s: f64,
    /// EPTA stage.
    pub epta_stage: WindowStage,
    /// LPTA stage.
    pub lpta_stage: WindowStage,
    /// Profile segment.
    pub segment: Segment,
    /// Planned profile altitude at this distance, m.
    pub profile_altitude_m: f64,
    /// EPTA ≤ ATA ≤ LPTA at the last cycle.
    pub feasible: bool,
    /// Predicted arrival error at the last cycle when infeasible (+ late), s; 0 when feasible.
    pub predicted_miss_s: f64,
    /// Throttle τ applied.
    pub throttle_norm: f64,
    /// Spoiler applied, rad.
    pub spoiler_rad: f64,
}

/// The controller's view at the start (first navigation cycle, t = 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StartWindow {
    /// EPTA, s.
    pub epta_s: f64,
    /// LPTA, s.
    pub lpta_s: f64,
    /// EPTA ≤ ATA ≤ LPTA.
    pub feasible: bool,
    /// Predicted arrival error when infeasible (+ late), s; 0 when feasible.
    pub predicted_miss_s: f64,
    /// First commanded TAS, m/s.
    pub commanded_tas_m_s: f64,
}

/// Arrival at the waypoint (the along-course distance crossing zero).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Arrival {
    /// Arrival time, s.
    pub arrival_time_s: f64,
    /// Arrival − ATA, s (+ late).
    pub arrival_error_s: f64,
    /// Cockpit CAS at arrival, m/s.
    pub arrival_cas_m_s: f64,
    /// Arrival CAS − the waypoint CAS, m/s.
    pub airspeed_error_m_s: f64,
    /// Altitude at arrival, m.
    pub arrival_altitude_m: f64,
    /// TAS at arrival, m/s.
    pub arrival_tas_m_s: f64,
    /// Lateral miss at the fix (cross-course distance, + right of course), m.
    pub cross_track_m: f64,
}

/// A closed-loop run: start window, arrival (if reached), and how it ended. The history went
/// to the run's [`Sink`] as it was computed.
#[derive(Debug)]
pub struct ClosedLoopRun {
    /// The controller's window at the start.
    pub start: StartWindow,
    /// Arrival at the waypoint; `None` if the run stopped before.
    pub arrival: Option<Arrival>,
    /// History samples given to the sink (one per output interval from t = 0, plus the
    /// arrival instant).
    pub samples: usize,
    /// The last history sample given to the sink.
    pub last: Option<HistorySample>,
    /// What a late arrival or a lost time looked like from the cockpit (see
    /// [`FeasibilityWatch`]).
    pub feasibility: FeasibilityWatch,
    /// The speed bug's cycle-to-cycle steps and the controller's decision points (every
    /// navigation cycle, issue 14).
    pub smoothness: CommandSmoothness,
    /// The simulated-time limit this run had, s ([`ClosedLoopSetup::time_limit_s`] or the
    /// limit derived from the start window).
    pub time_limit_s: f64,
    /// [`RunEnd::Completed`] if the waypoint was passed, [`RunEnd::Stopped`] if the sink
    /// stopped the run, else the error that stopped it (the samples before it delivered).
    pub outcome: Result<RunEnd, ClosedLoopError>,
}

impl ClosedLoopRun {
    /// Arrival error, s, if the waypoint was reached.
    pub fn arrival_error_s(&self) -> Option<f64> {
        self.arrival.map(|a| a.arrival_error_s)
    }

    /// The arrival, or why there is none (the run's error, or [`ClosedLoopError::Stopped`]).
    ///
    /// # Errors
    /// The error that ended the run, or [`ClosedLoopError::Stopped`] if the sink stopped it.
    pub fn arrived(self) -> Result<Arrival, ClosedLoopError> {
        match (self.outcome, self.arrival) {
            (Err(e), _) => Err(e),
            (Ok(_), Some(a)) => Ok(a),
            (Ok(_), None) => Err(ClosedLoopError::Stopped {
                t_s: self.last.map_or(0.0, |h| h.t_s),
            }),
        }
    }
}

/// Kinematics of the true state needed by the loop.
#[derive(Debug, Clone, Copy)]
struct Snap {
    t_s: f64,
    along_m: f64,
    cross_m: f64,
    cas_m_s: f64,
    tas_m_s: f64,
    altitude_m: f64,
}

/// Flies `setup` until the waypoint is passed, handing every history sample to `sink` as it
/// is computed (`&mut Vec::new()` keeps them, `()` discards them). The sink's
/// [`Sink::stop_requested`] is read between steps.
///
/// The run is limited to [`ClosedLoopSetup::time_limit_s`] of simulated time, or when that is
/// `None` to [`derived_time_limit_s`] of the first navigation cycle's window (the slowest
/// schedule's arrival, or the ATA if later, plus a margin).
///
/// # Errors
/// Setup errors (settings, wind, controller, trim, the first navigation cycle) are returned
/// directly; errors during the flight end up in [`ClosedLoopRun::outcome`] after the samples
/// before them were delivered.
pub fn run_closed_loop<K: Sink<HistorySample>>(
    setup: &ClosedLoopSetup,
    sink: K,
) -> Result<ClosedLoopRun, ClosedLoopError> {
    setup.check()?;
    let env = setup.environment()?;
    // The controller's MIMAS lines are the aircraft file's `[envelope]` unless the scenario's
    // `[controller]` overrides them.
    let mut config = setup.controller.clone();
    config
        .base_limits
        .get_or_insert(setup.aircraft.aircraft.envelope);
    let nav = NavController::new(
        config,
        Route::direct(setup.timed_waypoint()),
        setup.controller_forecast(),
    )?;
    let mut req = TrimRequest::wings_level(setup.initial.altitude_m, setup.initial.speed, 0.0);
    req.heading_rad = setup.initial.heading_rad;
    let t = trim(&setup.aircraft, &env, &setup.settings, &req)?;
    let sim = Simulation::new(
        setup.aircraft.clone(),
        env,
        setup.settings,
        t.state,
        t.controls,
    )?;
    let m0 = sim.measurements()?;
    let ap = Autopilot::engage(setup.gains, &m0, &t.controls);
    let flyer: Box<dyn Pilot> = match setup.pilot {
        Some(p) => Box::new(PilotModel::new(ap, p)),
        None => Box::new(ap),
    };
    let mut flight = Flight {
        setup,
        nav,
        nav_state: NavState::default(),
        sim,
        flyer,
        rng: ChaCha8Rng::seed_from_u64(setup.noise_seed),
        wp_en: setup.waypoint_en_m(),
        course: setup.course_rad().sin_cos(),
        heading_cmd_rad: setup.initial.heading_rad,
        captured: false,
        sink,
        samples: 0,
        last: None,
        feasibility: FeasibilityWatch::default(),
        smoothness: CommandSmoothness::default(),
        throttle_norm: t.controls.throttle_norm,
        time_limit_s: 0.0,
    };
    let first = flight.navigate(&m0)?;
    let start = StartWindow {
        epta_s: first.epta_s,
        lpta_s: first.lpta_s,
        feasible: first.feasible,
        predicted_miss_s: first.predicted_miss_s,
        commanded_tas_m_s: first.commanded_tas_m_s,
    };
    flight.time_limit_s = setup
        .time_limit_s
        .unwrap_or_else(|| derived_time_limit_s(setup.waypoint.ata_s, &start));
    let samples = output_samples(flight.time_limit_s, setup.output_interval_s).unwrap_or(0.0);
    if samples > MAX_OUTPUT_SAMPLES as f64 {
        return Err(ClosedLoopError::TooManySamples {
            output_interval_s: setup.output_interval_s,
            time_limit_s: flight.time_limit_s,
            samples,
            max: MAX_OUTPUT_SAMPLES,
        });
    }
    let (arrival, outcome) = match flight.fly(first) {
        Ok(Some(a)) => (Some(a), Ok(RunEnd::Completed)),
        Ok(None) => (
            None,
            Ok(RunEnd::Stopped {
                t_s: flight.sim.t_s,
            }),
        ),
        Err(e) => (None, Err(e)),
    };
    Ok(ClosedLoopRun {
        start,
        arrival,
        samples: flight.samples,
        last: flight.last,
        feasibility: flight.feasibility,
        smoothness: flight.smoothness,
        time_limit_s: flight.time_limit_s,
        outcome,
    })
}

/// Margin of the derived time limit beyond the slowest schedule, s: room for an unforecast
/// headwind (20 min, the limit the runner used to add to the ATA).
pub const TIME_LIMIT_MARGIN_S: f64 = 1200.0;

/// The simulated-time limit of a run whose [`ClosedLoopSetup::time_limit_s`] is `None`:
/// the later of the ATA and the start window's LPTA (the arrival time of the slowest allowed
/// schedule, seed 000 §4.2.2), plus [`TIME_LIMIT_MARGIN_S`]. A run whose ATA is unachievable
/// early or late still has time to arrive saturated.
pub fn derived_time_limit_s(ata_s: f64, start: &StartWindow) -> f64 {
    ata_s.max(start.lpta_s).max(start.epta_s).max(0.0) + TIME_LIMIT_MARGIN_S
}

struct Flight<'a, K> {
    setup: &'a ClosedLoopSetup,
    nav: NavController,
    nav_state: NavState,
    sim: Simulation<SixDof<JetTransportSim>>,
    /// The autopilot, bare or inside the pilot model.
    flyer: Box<dyn Pilot>,
    rng: ChaCha8Rng,
    wp_en: (f64, f64),
    /// (sin, cos) of the inbound course.
    course: (f64, f64),
    heading_cmd_rad: f64,
    captured: bool,
    sink: K,
    samples: usize,
    last: Option<HistorySample>,
    feasibility: FeasibilityWatch,
    smoothness: CommandSmoothness,
    throttle_norm: f64,
    time_limit_s: f64,
}

impl<K: Sink<HistorySample>> Flight<'_, K> {
    fn gauss(&mut self, sd: f64) -> f64 {
        if sd > 0.0 {
            let z: f64 = StandardNormal.sample(&mut self.rng);
            sd * z
        } else {
            0.0
        }
    }

    /// True ground velocity (north, east), m/s.
    fn ground_velocity_ne(&self) -> (f64, f64) {
        let x = &self.sim.state;
        let v = x.air_velocity_ned_m_s()
            + self
                .sim
                .env()
                .wind
                .velocity_ned_m_s(x.altitude_m(), self.sim.t_s);
        (v.x, v.y)
    }

    fn snap(&self, m: &Measurements) -> Snap {
        let (s, c) = self.course;
        let (de, dn) = (self.wp_en.0 - m.east_m, self.wp_en.1 - m.north_m);
        Snap {
            t_s: m.t_s,
            along_m: de * s + dn * c,
            // Right of course = positive: position relative to the fix, across the course.
            cross_m: -(de * c - dn * s),
            cas_m_s: m.cas_m_s,
            tas_m_s: m.tas_m_s,
            altitude_m: m.altitude_m,
        }
    }

    /// A navigation cycle with measurement errors; also updates the heading command.
    fn navigate(&mut self, m: &Measurements) -> Result<Guidance, ClosedLoopError> {
        let e = self.setup.errors;
        let (s, c) = self.course;
        let pos_bias = e.position_m.bias;
        let east_m = m.east_m + pos_bias * s + self.gauss(e.position_m.sd);
        let north_m = m.north_m + pos_bias * c + self.gauss(e.position_m.sd);
        let altitude_m = m.altitude_m + e.altitude_m.bias + self.gauss(e.altitude_m.sd);
        let tas_m_s = m.tas_m_s + e.airspeed_m_s.bias + self.gauss(e.airspeed_m_s.sd);
        let (vn, ve) = self.ground_velocity_ne();
        let track_rad = ve.atan2(vn);
        let meas = Measurement {
            t_s: m.t_s,
            fix: HorizontalFix::Position { east_m, north_m },
            altitude_m,
            tas_m_s,
            ground_speed_m_s: self.setup.wind_aware.then_some(vn.hypot(ve)),
            track_rad: self.setup.wind_aware.then_some(track_rad),
        };
        let g = self.nav.update(&mut self.nav_state, &meas)?;
        let along_m = self.snap(m).along_m;
        self.smoothness.observe(&g, altitude_m, along_m);
        let (de, dn) = (self.wp_en.0 - east_m, self.wp_en.1 - north_m);
        if de.hypot(dn) > HEADING_FREEZE_M {
            let crab = skyward_core::rotation::wrap_pi(track_rad - m.heading_rad);
            self.heading_cmd_rad = skyward_core::rotation::wrap_pi(de.atan2(dn) - crab);
        }
        Ok(g)
    }

    fn due(&self, t_s: f64) -> bool {
        self.nav_state.last.is_none() || t_s >= self.nav_state.next_cycle_s - 1e-6
    }

    /// Autopilot targets from the bugs.
    fn targets(&mut self, g: &Guidance, m: &Measurements) -> Result<AutopilotTargets, SimError> {
        let atmosphere = &self.sim.env().atmosphere;
        let atmos_err = |source| SimError::Atmosphere { t_s: m.t_s, source };
        let sound_m_s = atmosphere
            .speed_of_sound_m_s(m.altitude_m)
            .map_err(atmos_err)?;
        // The commanded TAS in the simulation's cockpit law (for the seed settings this is the
        // controller's own bug value to < 0.1 %), in the bug's mode.
        let mach = g.commanded_tas_m_s / sound_m_s;
        let speed = match g.cockpit {
            CockpitSpeed::Mach(_) => SpeedTarget::Mach(mach),
            CockpitSpeed::CasMS(_) => SpeedTarget::Cas(match self.sim.settings().airspeed_law {
                // The linear law reads only the altitude (no full air data needed).
                AirspeedLaw::Seed000Linear => seed000_cas_from_mach_linear(mach, m.altitude_m),
                law @ AirspeedLaw::Exact => {
                    let air = atmosphere.at(m.altitude_m).map_err(atmos_err)?;
                    law.cas_from_mach_m_s(mach, &air)
                }
            }),
        };
        let h_wp = self.setup.waypoint.altitude_m;
        let vertical = match g.segment {
            Segment::Cruise if !self.captured => VerticalTarget::Altitude(g.target_altitude_m),
            _ => {
                if m.altitude_m - h_wp < self.setup.altitude_capture_m {
                    self.captured = true;
                }
                if self.captured {
                    VerticalTarget::Altitude(h_wp)
                } else {
                    VerticalTarget::VerticalSpeed(-g.commanded_descent_rate_m_s)
                }
            }
        };
        Ok(AutopilotTargets {
            speed,
            vertical,
            heading_rad: self.heading_cmd_rad,
        })
    }

    /// Hands one history sample to the sink; `Break` when the sink wants the run stopped.
    fn record(&mut self, m: &Measurements, s: &Snap, g: &Guidance) -> ControlFlow<()> {
        let (vn, ve) = self.ground_velocity_ne();
        let c = self.sim.applied_controls;
        let h = HistorySample {
            t_s: m.t_s,
            distance_to_go_m: s.along_m,
            altitude_m: m.altitude_m,
            tas_m_s: m.tas_m_s,
            cas_m_s: m.cas_m_s,
            mach: m.mach,
            ground_speed_m_s: vn.hypot(ve),
            commanded_cockpit: g.cockpit,
            commanded_tas_m_s: g.commanded_tas_m_s,
            commanded_descent_rate_m_s: g.commanded_descent_rate_m_s,
            descent_rate_m_s: -m.climb_rate_m_s,
            epta_s: g.epta_s,
            lpta_s: g.lpta_s,
            epta_stage: g.epta_stage,
            lpta_stage: g.lpta_stage,
            segment: g.segment,
            profile_altitude_m: g.target_altitude_m,
            feasible: g.feasible,
            predicted_miss_s: g.predicted_miss_s,
            throttle_norm: if m.t_s == 0.0 {
                self.throttle_norm
            } else {
                c.throttle_norm
            },
            spoiler_rad: c.spoiler_rad,
        };
        self.samples += 1;
        self.last = Some(h);
        self.feasibility.observe(&h);
        self.sink.sample(&h)
    }

    /// Flies to the fix: `Some(arrival)`, or `None` when the sink stopped the run.
    fn fly(&mut self, first: Guidance) -> Result<Option<Arrival>, ClosedLoopError> {
        let setup = self.setup;
        let dt_s = self.sim.settings().dt_s;
        let bias = setup.errors.airspeed_m_s.bias;
        let mut g = first;
        let mut next_output_s = 0.0;
        let mut prev: Option<Snap> = None;
        loop {
            // Ground speed, sideslip and flight-path angle are not read here (left NaN).
            let m = self.sim.control_measurements()?;
            let s = self.snap(&m);
            if let (Some(p), true) = (prev, s.along_m <= 0.0) {
                let f = if p.along_m - s.along_m > 0.0 {
                    p.along_m / (p.along_m - s.along_m)
                } else {
                    1.0
                };
                let lerp = |a: f64, b: f64| a + f * (b - a);
                let arrival_time_s = lerp(p.t_s, s.t_s);
                let cas = lerp(p.cas_m_s, s.cas_m_s);
                // The arrival sample is the last: a `Break` from it changes nothing.
                let _ = self.record(&m, &s, &g);
                return Ok(Some(Arrival {
                    arrival_time_s,
                    arrival_error_s: arrival_time_s - setup.waypoint.ata_s,
                    arrival_cas_m_s: cas,
                    airspeed_error_m_s: cas - setup.waypoint.cas_m_s,
                    arrival_altitude_m: lerp(p.altitude_m, s.altitude_m),
                    arrival_tas_m_s: lerp(p.tas_m_s, s.tas_m_s),
                    cross_track_m: lerp(p.cross_m, s.cross_m),
                }));
            }
            if m.t_s > self.time_limit_s {
                return Err(ClosedLoopError::Timeout {
                    limit_s: self.time_limit_s,
                    distance_to_go_m: s.along_m,
                });
            }
            if prev.is_some() && self.due(m.t_s) {
                g = self.navigate(&m)?;
            }
            let targets = self.targets(&g, &m)?;
            if m.t_s >= next_output_s - 1e-9 {
                next_output_s += setup.output_interval_s;
                if self.record(&m, &s, &g).is_break() {
                    return Ok(None);
                }
            }
            if self.sink.stop_requested() {
                return Ok(None);
            }
            // The indicator the autopilot/pilot flies by carries the airspeed bias (a biased
            // copy only when there is a bias).
            let biased;
            let shown = if bias != 0.0 && m.tas_m_s > 1.0 {
                let r = (m.tas_m_s + bias) / m.tas_m_s;
                biased = Measurements {
                    tas_m_s: m.tas_m_s * r,
                    cas_m_s: m.cas_m_s * r,
                    mach: m.mach * r,
                    ..m
                };
                &biased
            } else {
                &m
            };
            let u = self.flyer.update(
                shown,
                &targets,
                dt_s,
                &self.sim.applied_controls,
                self.sim.model().spoiler_limit_rad(m.cas_m_s),
            );
            self.sim.step(&u, m.cas_m_s)?;
            prev = Some(s);
        }
    }
}
