//! What the cockpit shows ([`Measurements`]): the quantities the autopilot, the pilot model
//! and the writers read, derived from a 6-DOF state in the run's atmosphere and airspeed law.

use skyward_atmos::{AirData, AirspeedLaw};

use crate::airflow::Airflow;
use crate::environment::Environment;
use crate::error::SimError;
use crate::six_dof::derivative::with_air;
use crate::six_dof::AirMemo;
use crate::state::AircraftState;

/// What the cockpit shows (and the autopilot and the writers use), SI, derived from a state.
///
/// Vehicle-neutral: only the state, the atmosphere and the airspeed law. A model's own limits
/// reach its pilot by the pilot's own path (the transport's spoiler blow-down:
/// [`Pilot::update`](crate::Pilot::update)'s `spoiler_max_rad`, from
/// [`TransportModel::spoiler_limit_rad`](crate::TransportModel::spoiler_limit_rad)).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Measurements {
    /// Simulation time, s.
    pub t_s: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// Climb rate ḣ (inertial), m/s.
    pub climb_rate_m_s: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Calibrated airspeed (per the run's [`AirspeedLaw`]), m/s.
    pub cas_m_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Ground speed, m/s.
    pub ground_speed_m_s: f64,
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Sideslip, rad.
    pub beta_rad: f64,
    /// Air-relative flight-path angle γ = asin(−V_down,air / V), rad.
    pub flight_path_rad: f64,
    /// Bank φ, rad.
    pub roll_rad: f64,
    /// Pitch θ, rad.
    pub pitch_rad: f64,
    /// Heading ψ, rad (0 north, clockwise).
    pub heading_rad: f64,
    /// Body roll rate, rad/s.
    pub p_rad_s: f64,
    /// Body pitch rate, rad/s.
    pub q_rad_s: f64,
    /// Body yaw rate, rad/s.
    pub r_rad_s: f64,
    /// North position, m.
    pub north_m: f64,
    /// East position, m.
    pub east_m: f64,
}

impl Measurements {
    /// Cockpit quantities of state `x` at time `t_s`.
    pub fn from_state(
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        // One copy per airspeed law and atmosphere model (as in the derivative), the law
        // matched first: with the seed's fits and the seed's linear law only the density and
        // the speed of sound are read, so the optimiser drops the pressure's `powf` and the
        // viscosity's square root.
        Self::from_state_for::<true>(env, law, &mut AirMemo::default(), x, t_s)
    }

    /// The quantities an autopilot flies by: [`Measurements::from_state`] without the ones
    /// only reports read, which are left NaN: `ground_speed_m_s`, `beta_rad` and
    /// `flight_path_rad` (two `asin`s and a `hypot` less). Every other field is the same value.
    ///
    /// # Errors
    /// As [`Measurements::from_state`].
    pub fn for_control_from_state(
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        Self::from_state_for::<false>(env, law, &mut AirMemo::default(), x, t_s)
    }

    /// [`Measurements::from_state`] (`FULL`) or [`Measurements::for_control_from_state`],
    /// the air data through `memo` (a simulation's scratch; the same values).
    #[inline(always)]
    pub(crate) fn from_state_for<const FULL: bool>(
        env: &Environment,
        law: AirspeedLaw,
        memo: &mut AirMemo,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        match law {
            AirspeedLaw::Seed000Linear => {
                Self::from_state_in::<FULL>(env, AirspeedLaw::Seed000Linear, memo, x, t_s)
            }
            AirspeedLaw::Exact => {
                Self::from_state_in::<FULL>(env, AirspeedLaw::Exact, memo, x, t_s)
            }
        }
    }

    /// [`Measurements::from_state`] for one airspeed law (a constant after inlining).
    #[inline(always)]
    fn from_state_in<const FULL: bool>(
        env: &Environment,
        law: AirspeedLaw,
        memo: &mut AirMemo,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        with_air!(env.atmosphere, memo, x.altitude_m(), t_s, |air| {
            Self::from_state_with_air::<FULL>(env, law, memo, x, t_s, air)
        })
    }

    /// [`Measurements::from_state`] with the air data at the state's altitude.
    #[inline(always)]
    fn from_state_with_air<const FULL: bool>(
        env: &Environment,
        law: AirspeedLaw,
        memo: &mut AirMemo,
        x: &AircraftState,
        t_s: f64,
        air: AirData,
    ) -> Result<Self, SimError> {
        // The lean copy (`FULL = false`) skips the sideslip's `asin`; TAS, α and Mach are the
        // same expressions as in `Airflow::from_state`, so the same values.
        let (tas_m_s, alpha_rad, beta_rad, mach) = if FULL {
            let flow = Airflow::from_state(x, &air);
            (flow.tas_m_s, flow.alpha_rad, flow.beta_rad, flow.mach)
        } else {
            let v = &x.velocity_body_m_s;
            let xz2 = v.x * v.x + v.z * v.z;
            let tas_m_s = if v.y == 0.0 {
                xz2.sqrt()
            } else {
                (xz2 + v.y * v.y).sqrt()
            };
            (
                tas_m_s,
                skyward_core::fastmath::atan2(v.z, v.x),
                f64::NAN,
                tas_m_s * (1.0 / air.speed_of_sound_m_s),
            )
        };
        let v_air_ned = x.air_velocity_ned_m_s();
        let e = x.euler();
        let cas_m_s = match law {
            AirspeedLaw::Seed000Linear => {
                skyward_atmos::seed000::seed000_cas_from_mach_linear(mach, air.altitude_m)
            }
            AirspeedLaw::Exact => memo.cas_exact_m_s(mach, &air),
        };
        let wind_ned = env.wind.velocity_ned_m_s(x.altitude_m(), t_s);
        let v_ned = v_air_ned + wind_ned;
        let (ground_speed_m_s, flight_path_rad) = if !FULL {
            (f64::NAN, f64::NAN)
        } else if tas_m_s > 0.0 {
            (
                v_ned.x.hypot(v_ned.y),
                skyward_core::fastmath::asin((-v_air_ned.z / tas_m_s).clamp(-1.0, 1.0)),
            )
        } else {
            (v_ned.x.hypot(v_ned.y), 0.0)
        };
        Ok(Self {
            t_s,
            altitude_m: x.altitude_m(),
            climb_rate_m_s: -v_ned.z,
            tas_m_s,
            cas_m_s,
            mach,
            ground_speed_m_s,
            alpha_rad,
            beta_rad,
            flight_path_rad,
            roll_rad: e.roll_rad,
            pitch_rad: e.pitch_rad,
            heading_rad: e.yaw_rad,
            p_rad_s: x.omega_body_rad_s.x,
            q_rad_s: x.omega_body_rad_s.y,
            r_rad_s: x.omega_body_rad_s.z,
            north_m: x.position_ned_m.x,
            east_m: x.position_ned_m.y,
        })
    }
}
