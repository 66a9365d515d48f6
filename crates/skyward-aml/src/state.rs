//! Per-aircraft dynamic state of an engagement (spec aml-combat §3.1), SI.
//!
//! Frames (spec §2.1): the flat, non-rotating earth frame x north, y east, z down (altitude
//! H = −z); body axes x nose, y right wing, z down. The attitude quaternion is
//! `skyward_core::quaternion`'s (body relative to earth, Hamilton, scalar first); in the
//! seed's notation q0 = b1, q1 = b4, q2 = b3, q3 = b2 (spec §2.7).
//!
//! Derived readouts (Mach, CAS, q̄, energy height, Euler angles, body velocities) are methods,
//! so nothing derived can go stale; what EQMOTT computed during the last step (α, L, D, T, the
//! commanded load factor, the required attitude…, Figure 11) is in [`StepReadout`].

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use skyward_atmos::{airspeed, AtmosError, AtmosphereModel};
use skyward_core::quaternion::{dcm_from_quat, euler_from_quat, quat_from_euler};
use skyward_core::rotation::EulerAngles;

use crate::command::{ManeuverCommand, Throttle};

/// Lift, α, drag and thrust held constant during a transition roll (spec §4.3 B.5, C).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeldForces {
    /// Lift L, N.
    pub lift_n: f64,
    /// Angle of attack α, rad.
    pub alpha_rad: f64,
    /// Drag D, N.
    pub drag_n: f64,
    /// Thrust T (all engines), N.
    pub thrust_n: f64,
}

/// Which part of EQMOTT flies the aircraft (spec §4.3 C, D).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum EomMode {
    /// Rolling to the new command's bank at the roll-rate limit with L, α, D, T held.
    Transition {
        /// Roll cycles still to fly (the current step included).
        cycles_left: u32,
        /// Constant wind-roll increment per cycle, rad.
        roll_increment_rad: f64,
        /// The held forces.
        held: HeldForces,
    },
    /// Normal flight in the commanded plane with the required bank.
    #[default]
    Maneuver,
}

impl EomMode {
    /// `true` during a transition roll.
    pub fn is_transition(&self) -> bool {
        matches!(self, Self::Transition { .. })
    }
}

/// HUBLO pilot-blackout state (spec §4.8).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Blackout {
    /// Whether the blackout model limits this pilot (`blackout_model` of the engagement).
    pub enabled: bool,
    /// Blackout function K_BO ≥ 0 (blackout limiting above 80; 100 ≈ blackout).
    pub k: f64,
    /// `true` when the last step limited the load factor to 4.99 g.
    pub limiting: bool,
}

/// What EQMOTT computed in the last step (the Figure 11 quantities that are not functions of
/// the integrated state), SI.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReadout {
    /// Mach number at the start of the step.
    pub mach: f64,
    /// Dynamic pressure q̄, Pa.
    pub qbar_pa: f64,
    /// Commanded load factor n (after HUBLO), g (printed LOAD FACTOR).
    pub load_factor: f64,
    /// Maximum permissible load factor n_max(M, H), g.
    pub load_factor_max: f64,
    /// Lift coefficient of the command, n·W/(q̄S) clamped to C_Lmax (printed C SUB L).
    pub cl: f64,
    /// Lift used by the equations of motion (held value in a transition), N.
    pub lift_n: f64,
    /// Drag used, N.
    pub drag_n: f64,
    /// Thrust used (all engines), N.
    pub thrust_n: f64,
    /// Angle of attack used, rad.
    pub alpha_rad: f64,
    /// Slat/flap fraction SLAPDF.
    pub flap_fraction: f64,
    /// Speed-brake fraction (SBDEF at idle, else 0).
    pub speed_brake_fraction: f64,
    /// Wind-axes roll φ_w, rad.
    pub wind_roll_rad: f64,
    /// Maneuver-plane Euler angles (ψ_m, θ_m, φ_m) as roll/pitch/yaw, rad.
    pub plane_angles: EulerAngles,
    /// Body attitude EQMOTT requires (Ry(α)·D_w), rad (what the sample prints as THETA/PHI/PSI).
    pub required_attitude: EulerAngles,
    /// Inertial acceleration a_e, earth axes, m/s².
    pub accel_m_s2: Vector3<f64>,
    /// Required body rates (p, q, r) before FILTRT, rad/s.
    pub rates_required_rad_s: Vector3<f64>,
    /// Specific energy rate V(T − D)/W, m/s (printed SPEC. ENERGY RATE; along-path thrust,
    /// spec §8.1 note).
    pub energy_rate_m_s: f64,
}

/// One aircraft's dynamic state (spec §3.1), SI, earth frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FighterState {
    /// Simulated time, s.
    pub time_s: f64,
    /// Position p_e, earth axes (x north, y east, z down), m.
    pub position_m: Vector3<f64>,
    /// Inertial velocity v_e, earth axes, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Attitude, body relative to earth (the integrated attitude).
    pub attitude: UnitQuaternion<f64>,
    /// Body rates (p, q, r) after FILTRT, used for the last attitude step, rad/s.
    pub body_rates_rad_s: Vector3<f64>,
    /// Mass m, kg.
    pub mass_kg: f64,
    /// Weight W = m·g, N (g of the run's [`crate::dynamics::DynamicsSettings`]).
    pub weight_n: f64,
    /// Throttle in effect.
    pub throttle: Throttle,
    /// The installed command (its plane normal as installed).
    pub command: ManeuverCommand,
    /// Transition roll or maneuver mode.
    pub eom_mode: EomMode,
    /// Wind-axes roll φ_w kept between steps, rad.
    pub wind_roll_rad: f64,
    /// Pilot-blackout state.
    pub blackout: Blackout,
    /// Inertial accelerations of the previous two steps (newest first), m/s², for the
    /// Adams–Bashforth option; `history_len` of them are valid.
    pub accel_history_m_s2: [Vector3<f64>; 2],
    /// Number of valid entries in `accel_history_m_s2` (0–2).
    pub history_len: u8,
    /// What EQMOTT computed in the last step.
    pub readout: StepReadout,
}

/// Initial conditions of one aircraft (spec §7.3 `[*.initial]`), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialConditions {
    /// Position, earth axes, m (z = −altitude).
    pub position_m: Vector3<f64>,
    /// True airspeed = inertial speed (no wind), m/s.
    pub speed_m_s: f64,
    /// Heading ψ, rad (velocity and body).
    pub heading_rad: f64,
    /// Pitch θ, rad: the flight-path angle of the velocity and the body pitch at start.
    pub pitch_rad: f64,
    /// Bank φ, rad (body and wind roll at start).
    pub bank_rad: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Gravity used for the weight, m/s².
    pub gravity_m_s2: f64,
    /// Whether the HUBLO blackout model is on.
    pub blackout_model: bool,
    /// The initial command (straight or a turn with its normal).
    pub command: ManeuverCommand,
}

impl FighterState {
    /// The state at `t = 0`: velocity along (heading, pitch), attitude QUATIN(ψ, θ, φ)
    /// (spec §4.9; the first steps rotate it to EQMOTT's required attitude at the rate
    /// limits), maneuver mode, the initial command installed, throttle from the command.
    pub fn new(ic: &InitialConditions) -> Self {
        let (sh, ch) = ic.heading_rad.sin_cos();
        let (sp, cp) = ic.pitch_rad.sin_cos();
        let velocity = Vector3::new(cp * ch, cp * sh, -sp) * ic.speed_m_s;
        let euler = EulerAngles::new(ic.bank_rad, ic.pitch_rad, ic.heading_rad);
        Self {
            time_s: 0.0,
            position_m: ic.position_m,
            velocity_m_s: velocity,
            attitude: quat_from_euler(&euler),
            body_rates_rad_s: Vector3::zeros(),
            mass_kg: ic.mass_kg,
            weight_n: ic.mass_kg * ic.gravity_m_s2,
            throttle: ic.command.throttle,
            command: ic.command,
            eom_mode: EomMode::Maneuver,
            wind_roll_rad: ic.bank_rad,
            blackout: Blackout {
                enabled: ic.blackout_model,
                ..Blackout::default()
            },
            accel_history_m_s2: [Vector3::zeros(); 2],
            history_len: 0,
            readout: StepReadout::default(),
        }
    }

    /// Altitude H = −z_e, m.
    #[inline]
    pub fn altitude_m(&self) -> f64 {
        -self.position_m.z
    }

    /// Inertial speed |v_e| = true airspeed (no wind), m/s.
    #[inline]
    pub fn speed_m_s(&self) -> f64 {
        self.velocity_m_s.norm()
    }

    /// Mach number V/c_s(H).
    ///
    /// # Errors
    /// Altitude outside the atmosphere model.
    pub fn mach(&self, atmosphere: &AtmosphereModel) -> Result<f64, AtmosError> {
        Ok(self.speed_m_s() / atmosphere.speed_of_sound_m_s(self.altitude_m())?)
    }

    /// Dynamic pressure q̄ = ½ρV², Pa.
    ///
    /// # Errors
    /// Altitude outside the atmosphere model.
    pub fn qbar_pa(&self, atmosphere: &AtmosphereModel) -> Result<f64, AtmosError> {
        let air = atmosphere.at(self.altitude_m())?;
        Ok(airspeed::dynamic_pressure_pa(
            air.density_kg_m3,
            self.speed_m_s(),
        ))
    }

    /// Calibrated airspeed, m/s (exact compressible relation of `skyward-atmos`).
    ///
    /// # Errors
    /// Altitude outside the atmosphere model.
    pub fn cas_m_s(&self, atmosphere: &AtmosphereModel) -> Result<f64, AtmosError> {
        let air = atmosphere.at(self.altitude_m())?;
        airspeed::cas_from_mach(self.speed_m_s() / air.speed_of_sound_m_s, &air)
    }

    /// Equivalent airspeed V·√(ρ/ρ₀), m/s (the sample's "INDICATED AIR SPEED", spec §8.1).
    ///
    /// # Errors
    /// Altitude outside the atmosphere model.
    pub fn eas_m_s(&self, atmosphere: &AtmosphereModel) -> Result<f64, AtmosError> {
        let air = atmosphere.at(self.altitude_m())?;
        airspeed::eas_from_tas(self.speed_m_s(), &air)
    }

    /// Specific energy (energy height) E = H + V²/(2g), m.
    #[inline]
    pub fn energy_height_m(&self, gravity_m_s2: f64) -> f64 {
        self.altitude_m() + self.velocity_m_s.norm_squared() / (2.0 * gravity_m_s2)
    }

    /// Body-from-earth DCM of the integrated attitude (QUATEX), `v_body = D·v_earth`.
    #[inline]
    pub fn dcm_body_from_earth(&self) -> Matrix3<f64> {
        dcm_from_quat(&self.attitude)
    }

    /// Euler angles (ψ, θ, φ) of the integrated attitude (OILER of QUATEX), rad; defined
    /// (never NaN) in vertical flight.
    #[inline]
    pub fn euler(&self) -> EulerAngles {
        euler_from_quat(&self.attitude)
    }

    /// Body-axis velocity (u, v, w) = D·v_e, m/s.
    #[inline]
    pub fn body_velocity_m_s(&self) -> Vector3<f64> {
        self.attitude.inverse_transform_vector(&self.velocity_m_s)
    }

    /// `true` during a transition roll.
    #[inline]
    pub fn in_transition(&self) -> bool {
        self.eom_mode.is_transition()
    }
}
