//! What a trim is asked for ([`TrimRequest`]) and what it returns ([`TrimResult`]).

use crate::models::jet_transport::Controls;
use crate::state::AircraftState;

/// Airspeed of a trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimSpeed {
    /// True airspeed, m/s.
    Tas(f64),
    /// Calibrated airspeed, m/s (per the settings' [`AirspeedLaw`](crate::AirspeedLaw)).
    Cas(f64),
    /// Mach number.
    Mach(f64),
}

/// Lateral condition of a trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimTurn {
    /// Wings level, no rates.
    WingsLevel,
    /// Steady turn at bank φ, rad (positive right); turn rate solved.
    Bank(f64),
    /// Steady turn at turn rate ψ̇, rad/s (positive right); bank solved.
    TurnRate(f64),
}

/// How thrust is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimThrust {
    /// Throttle solved (spoilers if idle is too much); γ given.
    Solve,
    /// Throttle fixed; γ solved so that u̇ = 0 (e.g. a max-thrust climb).
    FixedFindPath {
        /// Throttle τ, 0…1.
        throttle_norm: f64,
    },
    /// Throttle fixed, γ given; u̇ is left free (an accelerating/decelerating start).
    FixedAccelerating {
        /// Throttle τ, 0…1.
        throttle_norm: f64,
    },
}

/// A requested trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimRequest {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Airspeed.
    pub speed: TrimSpeed,
    /// Air-relative flight-path angle γ, rad (ignored with [`TrimThrust::FixedFindPath`]).
    pub flight_path_rad: f64,
    /// Heading ψ, rad.
    pub heading_rad: f64,
    /// Lateral condition.
    pub turn: TrimTurn,
    /// Thrust handling.
    pub thrust: TrimThrust,
    /// Flap, rad.
    pub flap_rad: f64,
    /// Gear down.
    pub gear_down: bool,
}

impl TrimRequest {
    /// Wings-level trim at `altitude_m`, `speed`, flight path `flight_path_rad`, heading north.
    pub fn wings_level(altitude_m: f64, speed: TrimSpeed, flight_path_rad: f64) -> Self {
        Self {
            altitude_m,
            speed,
            flight_path_rad,
            heading_rad: 0.0,
            turn: TrimTurn::WingsLevel,
            thrust: TrimThrust::Solve,
            flap_rad: 0.0,
            gear_down: false,
        }
    }
}

/// A trimmed flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimResult {
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Pitch attitude θ, rad.
    pub theta_rad: f64,
    /// Bank φ, rad.
    pub roll_rad: f64,
    /// Flight-path angle γ, rad.
    pub flight_path_rad: f64,
    /// Turn rate ψ̇, rad/s.
    pub turn_rate_rad_s: f64,
    /// Elevator, rad.
    pub elevator_rad: f64,
    /// Throttle τ.
    pub throttle_norm: f64,
    /// Spoiler, rad.
    pub spoiler_rad: f64,
    /// Thrust, N.
    pub thrust_n: f64,
    /// Drag, N.
    pub drag_n: f64,
    /// Lift, N.
    pub lift_n: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Mach.
    pub mach: f64,
    /// Residual body accelerations (u̇, v̇, ẇ) in g (u̇ is the free acceleration for
    /// [`TrimThrust::FixedAccelerating`]).
    pub residual_g: [f64; 3],
    /// Residual angular accelerations (ṗ, q̇, ṙ), rad/s².
    pub residual_rad_s2: [f64; 3],
    /// Whether every enforced residual is below the tolerance.
    pub converged: bool,
    /// Newton iterations used.
    pub iterations: usize,
    /// The trimmed state (position at the origin, altitude as requested).
    pub state: AircraftState,
    /// The trimmed controls.
    pub controls: Controls,
}
