//! The time-controlled navigation controller: immutable configuration + plain state + `update`.
//!
//! One navigation cycle (listing FORD1, spec §8.7, run atomically at 3 Hz, §11 item 21):
//! ```text
//! Measurement ─► distance to go, track ─► PROFL (segment, descent command)   vertical.rs
//!                                      └► MXASP / MNASP (EPTA, LPTA)          arrival_window.rs
//!                                      └► CMSPC (eq 4-8) ─► cockpit bug        speed_command.rs
//! ```
//! Between cycles `update` returns the last guidance unchanged, as the bugs hold their value.

use crate::arrival_window::{
    time_to_go, Bound, DescentAverage, Peaks, WindowInputs, WindowParams, WindowStage,
};
use crate::config::{
    BugSlew, ControllerConfig, ControllerProfile, DistanceMode, FinalChange, LookaheadSpeed,
};
use crate::error::NavError;
use crate::limits::SpeedLimits;
use crate::profile::{along_route, bearing_rad, straight_line_m, DescentProfile, Route, Segment};
use crate::slew::{slew_toward, DESCENT_BUG_SLEW_M_S, SPEED_BUG_SLEW_M_S};
use crate::speed_command::{cockpit_speed, commanded_tas, final_change_ramp_tas, CockpitSpeed};
use crate::vertical::descent_command;
use crate::wind::WindForecast;
use serde::{Deserialize, Serialize};

/// Horizontal position information of a measurement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum HorizontalFix {
    /// Aircraft position, flat-earth east/north, m.
    Position {
        /// East, m.
        east_m: f64,
        /// North, m.
        north_m: f64,
    },
    /// Distance to go supplied directly (e.g. DME), m; the distance mode is then not used.
    DistanceToGo {
        /// Distance to go, m.
        distance_m: f64,
    },
}

/// Sensor inputs of one navigation cycle (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// Simulation-clock time, s.
    pub t_s: f64,
    /// Horizontal fix.
    pub fix: HorizontalFix,
    /// Altitude, m.
    pub altitude_m: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Ground speed, m/s, if measured (used by the `ground-speed` look-ahead option).
    pub ground_speed_m_s: Option<f64>,
    /// Track, rad clockwise from north; `None` = bearing to the next route point.
    pub track_rad: Option<f64>,
}

/// Outputs of the controller for the cockpit (SI; speeds TAS unless named otherwise).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Guidance {
    /// Time of the cycle that produced this guidance, s.
    pub computed_at_s: f64,
    /// Commanded TAS (eq 4-8), m/s.
    pub commanded_tas_m_s: f64,
    /// Commanded CAS (≡ IAS) with the eq 3-7 linearisation, m/s.
    pub commanded_cas_m_s: f64,
    /// Commanded Mach (eq 3-4 speed of sound).
    pub commanded_mach: f64,
    /// The quantity on the airspeed bug: Mach above 25,000 ft, CAS below.
    pub cockpit: CockpitSpeed,
    /// Commanded descent rate, m/s, ≥ 0 (never a climb).
    pub commanded_descent_rate_m_s: f64,
    /// Profile altitude for the current distance to go, m.
    pub target_altitude_m: f64,
    /// Distance to go, m.
    pub distance_to_go_m: f64,
    /// Profile segment.
    pub segment: Segment,
    /// Earliest possible time of arrival, simulation clock, s.
    pub epta_s: f64,
    /// Latest possible time of arrival, simulation clock, s.
    pub lpta_s: f64,
    /// Stage of the EPTA computation.
    pub epta_stage: WindowStage,
    /// Stage of the LPTA computation.
    pub lpta_stage: WindowStage,
    /// V'max of eq 4-8, m/s.
    pub vmax_prime_m_s: f64,
    /// V'min of eq 4-8, m/s.
    pub vmin_prime_m_s: f64,
    /// T1 = ATA − EPTA, s (eq 4-3).
    pub t1_s: f64,
    /// T2 = LPTA − ATA, s (eq 4-4).
    pub t2_s: f64,
    /// EPTA ≤ ATA ≤ LPTA.
    pub feasible: bool,
    /// Predicted arrival error when infeasible, s (+ late, − early; 0 when feasible).
    pub predicted_miss_s: f64,
    /// CMSPC flag: the final change is under way (latched once raised: see
    /// [`crate::FinalChange`]); the command is V_f, or ramps to it with `final_change = "ramp"`.
    pub final_flag: bool,
}

/// Controller state between cycles (plain data; start from `NavState::default()`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NavState {
    /// Data derived at waypoint selection (first update).
    pub profile: Option<DescentProfile>,
    /// Time the next cycle is due, s.
    pub next_cycle_s: f64,
    /// Last guidance.
    pub last: Option<Guidance>,
    /// Index of the next route point not yet passed (along-route distance).
    pub next_route_point: usize,
    /// The final change has begun (the latch of [`crate::FinalChange`]: never undone).
    pub final_change_begun: bool,
    /// The furthest profile segment reached (PROFL's segment is latched: never goes back).
    pub segment: Segment,
}

/// The 4-D navigation controller (immutable once built).
#[derive(Debug, Clone, PartialEq)]
pub struct NavController {
    config: ControllerConfig,
    limits: SpeedLimits,
    route: Route,
    wind: WindForecast,
    epta_params: WindowParams,
    lpta_params: WindowParams,
}

impl NavController {
    /// Builds a controller; validates the configuration, route and forecast.
    pub fn new(
        config: ControllerConfig,
        route: Route,
        wind: WindForecast,
    ) -> Result<Self, NavError> {
        config.validate()?;
        route.validate()?;
        wind.validate()?;
        let base = WindowParams {
            accel_m_s2: config.accel_m_s2(),
            decel_m_s2: config.decel_m_s2(),
            tan_gamma: config.tan_gamma(),
            tolerance_m: config.tolerance_m(),
            reaction_distance_m: config.reaction_distance_m(),
            breakpoint_m: config.speed_limits().vmax_break_altitude_m,
            average: DescentAverage::BreakpointWeighted,
            search_resolution_m_s: config.search_resolution_m_s(),
            search_max_passes: config.search_max_passes,
            stage3: config.stage3_extremes,
        };
        let epta_average = match config.profile {
            ControllerProfile::Listing => DescentAverage::BreakpointWeighted,
            ControllerProfile::TableCalibrated => DescentAverage::SimpleMean,
        };
        Ok(Self {
            limits: config.speed_limits(),
            epta_params: WindowParams {
                average: epta_average,
                ..base
            },
            lpta_params: WindowParams {
                average: DescentAverage::SimpleMean,
                ..base
            },
            config,
            route,
            wind,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The MIMAS lines in use.
    pub fn limits(&self) -> &SpeedLimits {
        &self.limits
    }

    /// The route.
    pub fn route(&self) -> &Route {
        &self.route
    }

    /// Runs a navigation cycle if one is due at `meas.t_s` (3 Hz schedule), else returns the
    /// last guidance. The first call selects the waypoint (spec §8.3).
    pub fn update(&self, state: &mut NavState, meas: &Measurement) -> Result<Guidance, NavError> {
        if let Some(last) = state.last {
            if meas.t_s < state.next_cycle_s - 1e-6 {
                return Ok(last);
            }
        }
        let g = self.cycle(state, meas)?;
        let period = self.config.update_period_s();
        if state.last.is_none() {
            state.next_cycle_s = meas.t_s;
        }
        while state.next_cycle_s <= meas.t_s + 1e-6 {
            state.next_cycle_s += period;
        }
        state.last = Some(g);
        Ok(g)
    }

    /// One full navigation cycle now (PROFL, MXASP, MNASP, CMSPC), regardless of the schedule.
    #[doc(alias = "FORD1")]
    pub fn cycle(&self, state: &mut NavState, meas: &Measurement) -> Result<Guidance, NavError> {
        check_measurement(meas)?;
        let profile = *state.profile.get_or_insert_with(|| {
            DescentProfile::select(
                &self.config,
                &self.limits,
                &self.route.waypoint,
                meas.altitude_m,
                meas.tas_m_s,
            )
        });
        let wp_en = (self.route.waypoint.east_m, self.route.waypoint.north_m);
        let (d_m, bearing) = match meas.fix {
            HorizontalFix::DistanceToGo { distance_m } => (distance_m, 0.0),
            HorizontalFix::Position { east_m, north_m } => match self.config.distance_mode {
                DistanceMode::StraightLine => (
                    straight_line_m((east_m, north_m), wp_en),
                    bearing_rad((east_m, north_m), wp_en),
                ),
                DistanceMode::AlongRoute => {
                    along_route(&self.route, (east_m, north_m), &mut state.next_route_point)
                }
            },
        };
        let track_rad = meas.track_rad.unwrap_or(bearing);
        let (h, v) = (meas.altitude_m, meas.tas_m_s);

        // PROFL's segment, latched (issue 14): segments only advance, so a noisy fix near a
        // boundary (300 ft of position noise is 1/20 nmi) cannot switch the plans back and
        // forth between SEG2 and SEG3 (the listing re-decides the segment every cycle, and each
        // return to the ramp brought back its phantom ramp: steps up to 61 kt in monte-carlo.toml).
        // A fix flown toward the waypoint never goes back, so noise-free runs are unchanged.
        let segment = profile.segment(d_m).max(state.segment);
        state.segment = segment;

        // PROFL: vertical command.
        let look_v = match self.config.lookahead_speed {
            LookaheadSpeed::Tas => v,
            LookaheadSpeed::GroundSpeed => meas
                .ground_speed_m_s
                .unwrap_or(v + self.wind.along_track_m_s(h, track_rad)),
        };
        let vert = descent_command(
            &profile,
            segment,
            d_m,
            h,
            look_v,
            self.config.lookahead_s,
            self.config.max_descent_rate_m_s(),
        );

        // MXASP / MNASP.
        let inputs = WindowInputs::from_profile(
            &profile,
            segment,
            self.config.ramp_entry,
            d_m,
            h,
            v,
            track_rad,
        );
        let (v25max, v25min) = self.config.breakpoint_speeds_m_s();
        let max_peaks = Peaks {
            current_m_s: self.limits.max_tas_m_s(h),
            breakpoint_m_s: v25max,
            waypoint_m_s: profile.vmax_waypoint_m_s,
        };
        let min_peaks = Peaks {
            current_m_s: self.limits.min_tas_m_s(h),
            breakpoint_m_s: v25min,
            waypoint_m_s: profile.vmin_waypoint_m_s,
        };
        let early = time_to_go(
            Bound::Earliest,
            &inputs,
            &self.epta_params,
            &self.wind,
            &max_peaks,
        );
        let late = time_to_go(
            Bound::Latest,
            &inputs,
            &self.lpta_params,
            &self.wind,
            &min_peaks,
        );
        let epta_s = meas.t_s + early.time_to_go_s;
        let lpta_s = meas.t_s + late.time_to_go_s;

        // CMSPC, with the final change latched (issue 14: a begun final change is never
        // undone; the listing re-decided it every cycle and flip-flopped).
        let ata = self.route.waypoint.ata_s;
        let (t1_s, t2_s) = (ata - epta_s, lpta_s - ata);
        let mode = self.config.final_change_mode();
        let window_closed =
            t1_s.abs() <= self.config.window_closed_s && t2_s.abs() <= self.config.window_closed_s;
        let final_flag = state.final_change_begun
            || early.final_flag
            || late.final_flag
            || (mode == FinalChange::Ramp && window_closed);
        state.final_change_begun = final_flag;
        let cmd = commanded_tas(
            t1_s,
            t2_s,
            late.extreme_tas_m_s,
            early.extreme_tas_m_s,
            profile.fix_tas_m_s,
            final_flag && mode == FinalChange::Step,
            self.config.command_exponent,
        );
        let tas_m_s = match (mode, state.last) {
            (FinalChange::Ramp, Some(last)) if final_flag => final_change_ramp_tas(
                last.commanded_tas_m_s,
                profile.fix_tas_m_s,
                self.config.accel_m_s2(),
                self.config.decel_m_s2(),
                d_m,
                meas.t_s - last.computed_at_s,
            ),
            _ => cmd.tas_m_s,
        };
        // The optional slew limits act on the bugs as shown, after every other rule.
        let (tas_m_s, descent_rate_m_s) = match (self.config.bug_slew, state.last) {
            (BugSlew::Listing, Some(last)) => (
                slew_toward(last.commanded_tas_m_s, tas_m_s, SPEED_BUG_SLEW_M_S),
                slew_toward(
                    last.commanded_descent_rate_m_s,
                    vert.descent_rate_m_s,
                    DESCENT_BUG_SLEW_M_S,
                ),
            ),
            _ => (tas_m_s, vert.descent_rate_m_s),
        };
        let (mach, cas, cockpit) = cockpit_speed(tas_m_s, h, self.config.cockpit_mach_above_m());
        Ok(Guidance {
            computed_at_s: meas.t_s,
            commanded_tas_m_s: tas_m_s,
            commanded_cas_m_s: cas,
            commanded_mach: mach,
            cockpit,
            commanded_descent_rate_m_s: descent_rate_m_s,
            target_altitude_m: vert.target_altitude_m,
            distance_to_go_m: d_m,
            segment: vert.segment,
            epta_s,
            lpta_s,
            epta_stage: early.stage,
            lpta_stage: late.stage,
            vmax_prime_m_s: early.extreme_tas_m_s,
            vmin_prime_m_s: late.extreme_tas_m_s,
            t1_s,
            t2_s,
            feasible: cmd.feasible,
            predicted_miss_s: cmd.predicted_miss_s,
            final_flag,
        })
    }
}

fn check_measurement(m: &Measurement) -> Result<(), NavError> {
    let bad = |field, value, expected| {
        Err(NavError::InvalidMeasurement {
            field,
            value,
            t_s: m.t_s,
            expected,
        })
    };
    if !m.t_s.is_finite() {
        return bad("t_s", m.t_s, "finite");
    }
    if !m.altitude_m.is_finite() {
        return bad("altitude_m", m.altitude_m, "finite");
    }
    if !(m.tas_m_s.is_finite() && m.tas_m_s > 0.0) {
        return bad("tas_m_s", m.tas_m_s, "finite, > 0");
    }
    match m.fix {
        HorizontalFix::Position { east_m, north_m } => {
            if !east_m.is_finite() {
                return bad("east_m", east_m, "finite");
            }
            if !north_m.is_finite() {
                return bad("north_m", north_m, "finite");
            }
        }
        HorizontalFix::DistanceToGo { distance_m } => {
            if !(distance_m.is_finite() && distance_m >= 0.0) {
                return bad("distance_m", distance_m, "finite, >= 0");
            }
        }
    }
    if let Some(g) = m.ground_speed_m_s.filter(|g| !g.is_finite()) {
        return bad("ground_speed_m_s", g, "finite");
    }
    if let Some(t) = m.track_rad.filter(|t| !t.is_finite()) {
        return bad("track_rad", t, "finite");
    }
    Ok(())
}
