//! Everything a closed-loop run needs, in SI, with the seed-000 defaults.
//!
//! Geometry (flat earth, east/north, m): the aircraft starts at the origin, level and trimmed,
//! on heading ψ0; the timed waypoint lies `distance_m` ahead on that heading, so the inbound
//! course is ψ0 (spec Appendix B.3: the listing ICs point at their fix, 53° and 107°).

use serde::{Deserialize, Serialize};
use skyward_atmos::AtmosphereModel;
use skyward_core::units::{deg_to_rad, ft_to_m, kt_to_m_s};
use skyward_sim::{
    AutopilotGains, Environment, JetTransportSim, PilotImperfections, SimSettings, TrimSpeed, Wind,
    WindLayerNed, G_SEED000_M_S2,
};

use crate::seed000::closed_loop::error::ClosedLoopError;
use skyward_nav4d::config::ControllerConfig;
use skyward_nav4d::profile::TimedWaypoint;
use skyward_nav4d::wind::WindForecast;

/// Initial condition: level, wings-level trim (spec Appendix B.3, trimmed at start-up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialCondition {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Airspeed of the trim point.
    pub speed: TrimSpeed,
    /// Straight-line distance to the waypoint, m.
    pub distance_m: f64,
    /// Heading (= inbound course to the waypoint), rad clockwise from north.
    pub heading_rad: f64,
}

/// Constraints of the timed waypoint (spec §8.1: 10,000 ft, 250 KIAS in every test).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaypointConstraint {
    /// Assigned altitude, m.
    pub altitude_m: f64,
    /// Assigned CAS (≡ IAS), m/s.
    pub cas_m_s: f64,
    /// Assigned time of arrival on the simulation clock (0 at the start), s.
    pub ata_s: f64,
}

/// Error of one measured channel: a constant bias plus white Gaussian noise drawn at every
/// navigation cycle, in the channel's SI unit.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ChannelError {
    /// Constant bias (added to the true value).
    pub bias: f64,
    /// Standard deviation of the per-cycle noise, ≥ 0.
    pub sd: f64,
}

/// Measurement errors of the navigation inputs (thesis recommendation: position and airspeed).
///
/// * position: the bias shifts the measured position *along the inbound course toward the fix*
///   (positive = the aircraft believes it is closer); the noise is independent on east and north;
/// * altitude: added to the altitude given to the controller;
/// * airspeed: added to the TAS given to the controller; the bias (not the noise) is also on the
///   airspeed indicator the autopilot/pilot flies by (one pitot system), the noise only in the
///   3-Hz navigation samples.
///
/// Ground speed and track (wind-aware mode) are taken without error.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MeasurementErrors {
    /// Position error, m.
    pub position_m: ChannelError,
    /// Altitude error, m.
    pub altitude_m: ChannelError,
    /// Airspeed (TAS) error, m/s.
    pub airspeed_m_s: ChannelError,
}

impl MeasurementErrors {
    /// Whether any channel has a non-zero noise (then the noise generator is used).
    pub fn has_noise(&self) -> bool {
        self.position_m.sd > 0.0 || self.altitude_m.sd > 0.0 || self.airspeed_m_s.sd > 0.0
    }
}

/// A closed-loop run: aircraft, environment, controller, wind, errors and output settings (SI).
#[derive(Debug, Clone)]
pub struct ClosedLoopSetup {
    /// The aircraft at its gross weight.
    pub aircraft: JetTransportSim,
    /// Atmosphere of the simulation.
    pub atmosphere: AtmosphereModel,
    /// Gravity, m/s².
    pub gravity_m_s2: f64,
    /// Numerical settings (step, integrator, cockpit airspeed law).
    pub settings: SimSettings,
    /// Autopilot gains.
    pub gains: AutopilotGains,
    /// Pilot imperfections around the autopilot; `None` = the perfect autopilot.
    pub pilot: Option<PilotImperfections>,
    /// Initial condition.
    pub initial: InitialCondition,
    /// Waypoint constraints.
    pub waypoint: WaypointConstraint,
    /// Controller configuration.
    pub controller: ControllerConfig,
    /// The wind the aircraft actually flies in (same description type as a forecast:
    /// `None` = calm, along-track component on the inbound course, or layers).
    pub actual_wind: WindForecast,
    /// The wind forecast given to the controller (used only when `wind_aware`).
    pub forecast_wind: WindForecast,
    /// Wind-aware controller: the forecast is used for EPTA/LPTA and the measurement carries
    /// ground speed and track. `false` = the thesis controller (zero wind assumed).
    pub wind_aware: bool,
    /// Measurement errors.
    pub errors: MeasurementErrors,
    /// Seed of the measurement-noise generator (ChaCha8).
    pub noise_seed: u64,
    /// Interval of the history samples, s.
    pub output_interval_s: f64,
    /// Height above the waypoint altitude at which the autopilot captures and holds it, m.
    pub altitude_capture_m: f64,
    /// Simulated-time limit, s (the run stops with [`ClosedLoopError::Timeout`]); `None`
    /// (the default) derives it from the start window
    /// ([`crate::seed000::closed_loop::run::derived_time_limit_s`]: the later of the ATA and
    /// the LPTA, plus 20 min).
    pub time_limit_s: Option<f64>,
}

impl ClosedLoopSetup {
    /// The seed-000 setup: seed atmosphere (eqs 3-2, 3-4) and gravity, RK4 at 50 Hz with the
    /// eq 3-7 cockpit KIAS, default autopilot, no pilot imperfections, listing controller,
    /// calm air, no measurement errors, 10-s history, 50-ft altitude capture, time limit derived
    /// from the start window.
    pub fn seed000(
        aircraft: JetTransportSim,
        initial: InitialCondition,
        waypoint: WaypointConstraint,
    ) -> Self {
        Self {
            atmosphere: AtmosphereModel::Seed000Fast,
            gravity_m_s2: G_SEED000_M_S2,
            settings: SimSettings::seed000(),
            gains: skyward_sim::TransportModel::autopilot_gains(&aircraft),
            pilot: None,
            initial,
            waypoint,
            controller: ControllerConfig::default(),
            actual_wind: WindForecast::None,
            forecast_wind: WindForecast::None,
            wind_aware: false,
            errors: MeasurementErrors::default(),
            noise_seed: 0,
            output_interval_s: 10.0,
            altitude_capture_m: ft_to_m(50.0),
            time_limit_s: None,
            aircraft,
        }
    }

    /// Thesis waypoint: 10,000 ft, 250 KIAS, at `ata_s`.
    pub fn thesis_waypoint(ata_s: f64) -> WaypointConstraint {
        WaypointConstraint {
            altitude_m: ft_to_m(10_000.0),
            cas_m_s: kt_to_m_s(250.0),
            ata_s,
        }
    }

    /// Inbound course, rad (= initial heading).
    pub fn course_rad(&self) -> f64 {
        self.initial.heading_rad
    }

    /// Waypoint position (east, north), m.
    pub fn waypoint_en_m(&self) -> (f64, f64) {
        let (s, c) = self.course_rad().sin_cos();
        (self.initial.distance_m * s, self.initial.distance_m * c)
    }

    /// The controller's timed waypoint.
    pub fn timed_waypoint(&self) -> TimedWaypoint {
        let (east_m, north_m) = self.waypoint_en_m();
        TimedWaypoint {
            east_m,
            north_m,
            altitude_m: Some(self.waypoint.altitude_m),
            cas_m_s: Some(self.waypoint.cas_m_s),
            ata_s: self.waypoint.ata_s,
        }
    }

    /// The forecast the controller is built with (`None` unless wind-aware).
    pub fn controller_forecast(&self) -> WindForecast {
        if self.wind_aware {
            self.forecast_wind.clone()
        } else {
            WindForecast::None
        }
    }

    /// The simulation environment with the actual wind.
    ///
    /// # Errors
    /// [`ClosedLoopError::Sim`] if the wind layers are invalid for the simulation.
    pub fn environment(&self) -> Result<Environment, ClosedLoopError> {
        Ok(Environment {
            atmosphere: self.atmosphere,
            wind: sim_wind(&self.actual_wind, self.course_rad())?,
            gravity_m_s2: self.gravity_m_s2,
        })
    }

    /// Checks the run-level numbers (the controller, forecast and wind are checked when built).
    ///
    /// # Errors
    /// [`ClosedLoopError::InvalidSetting`] naming the first offending field.
    pub fn check(&self) -> Result<(), ClosedLoopError> {
        let bad = |field, value, expected| {
            Err(ClosedLoopError::InvalidSetting {
                field,
                value,
                expected,
            })
        };
        let i = &self.initial;
        if !(i.distance_m.is_finite() && i.distance_m > 0.0) {
            return bad("initial.distance_m", i.distance_m, "> 0");
        }
        if !(i.altitude_m.is_finite() && i.altitude_m > self.waypoint.altitude_m) {
            return bad(
                "initial.altitude_m",
                i.altitude_m,
                "above the waypoint altitude",
            );
        }
        if !i.heading_rad.is_finite() {
            return bad("initial.heading_rad", i.heading_rad, "finite");
        }
        if !(self.output_interval_s.is_finite() && self.output_interval_s > 0.0) {
            return bad("output_interval_s", self.output_interval_s, "> 0");
        }
        if !(self.altitude_capture_m.is_finite() && self.altitude_capture_m >= 0.0) {
            return bad("altitude_capture_m", self.altitude_capture_m, ">= 0");
        }
        if let Some(limit_s) = self.time_limit_s {
            if !(limit_s.is_finite() && limit_s > 0.0) {
                return bad("time_limit_s", limit_s, "> 0");
            }
        }
        for (field, c) in [
            ("errors.position_m", self.errors.position_m),
            ("errors.altitude_m", self.errors.altitude_m),
            ("errors.airspeed_m_s", self.errors.airspeed_m_s),
        ] {
            if !(c.bias.is_finite() && c.sd.is_finite() && c.sd >= 0.0) {
                return bad(field, c.sd, "finite bias, sd >= 0");
            }
        }
        Ok(())
    }
}

/// The simulation wind for a wind description and the inbound course.
///
/// Along-track `+` = tailwind: the air moves along the course. Layers: speed and direction
/// *from* (meteorological), converted to NED velocity toward which the air moves; the
/// simulation interpolates them linearly in altitude ([`Wind::Layers`]).
///
/// # Errors
/// [`ClosedLoopError::Sim`] for more than [`skyward_sim::MAX_WIND_LAYERS`] layers.
pub fn sim_wind(wind: &WindForecast, course_rad: f64) -> Result<Wind, ClosedLoopError> {
    Ok(match wind {
        WindForecast::None => Wind::Calm,
        WindForecast::AlongTrack { speed_m_s } => Wind::Constant {
            velocity_ned_m_s: [
                speed_m_s * course_rad.cos(),
                speed_m_s * course_rad.sin(),
                0.0,
            ],
        },
        WindForecast::Layers(p) => {
            let layers: Vec<WindLayerNed> = p
                .layers()
                .iter()
                .map(|l| {
                    let (e, n) = p.velocity_en_m_s(l.altitude_m);
                    WindLayerNed {
                        altitude_m: l.altitude_m,
                        velocity_ne_m_s: [n, e],
                    }
                })
                .collect();
            Wind::from_layers(&layers)?
        }
    })
}

/// Heading of a Table 5-3 initial condition, rad (Appendix B.3: IC 1 ≈ 53°, IC 2 ≈ 107°).
pub fn listing_ic_heading_rad(initial_condition: u32) -> f64 {
    match initial_condition {
        1 => deg_to_rad(53.1),
        2 => deg_to_rad(107.0),
        3 => deg_to_rad(107.0),
        _ => deg_to_rad(58.0),
    }
}
