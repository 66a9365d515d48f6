//! What the tactics see of the two aircraft at a decision (plain SI values), and how to build
//! it from the engagement state [`FighterState`] with the AML fighter data.

use super::aircraft::{AircraftLimits, FlightCondition, TacticalAircraft};
use super::fircon::{Weapon, WEAPON_COUNT};
use super::thrtl::Throttle;
use super::trynxt::PresentManeuver;
use crate::command::{ManeuverCommand, ManeuverKind};
use crate::error::AmlError;
use crate::geometry::Kinematics;
use crate::state::FighterState;
use skyward_atmos::{airspeed, AtmosphereModel};
use skyward_core::rotation::EulerAngles;

/// The own aircraft as the tactics see it at a decision.
#[derive(Debug, Clone, Copy)]
pub struct OwnState {
    /// Position, velocity, body attitude.
    pub kinematics: Kinematics,
    /// Body Euler angles (roll chooses upright/inverted straight flight; yaw is the heading
    /// fallback in vertical flight).
    pub euler: EulerAngles,
    /// Mach, altitude, TAS, q̄, weight.
    pub condition: FlightCondition,
    /// Throttle in use (trial thrust, spec §12 item 23: current throttle).
    pub throttle: Throttle,
    /// The maneuver being flown.
    pub present: PresentManeuver,
    /// Blackout level K_BO when the blackout model is on (TRYNXT's blackout check).
    pub blackout_level: Option<f64>,
}

/// The opponent as observed (the same snapshot for both aircraft).
#[derive(Debug, Clone, Copy)]
pub struct OpponentState<'a> {
    /// Observed position, velocity, attitude now.
    pub kinematics: Kinematics,
    /// Observed roll angle, rad (kept by EXTRT for straight samples).
    pub roll_rad: f64,
    /// Its flight condition (TAS and altitude give its specific energy).
    pub condition: FlightCondition,
    /// Its limits (n_max, n_sust for questions 10–12).
    pub limits: AircraftLimits,
    /// Its weapon envelopes (questions 6, 11, 12).
    pub weapons: &'a [Weapon; WEAPON_COUNT],
}

impl PresentManeuver {
    /// The present maneuver of an installed command.
    pub fn of(command: &ManeuverCommand) -> Self {
        match command.kind {
            ManeuverKind::StraightUpright => Self::StraightUpright,
            ManeuverKind::StraightInverted => Self::StraightInverted,
            ManeuverKind::Turn => Self::Turn {
                normal_ned: command.plane_normal,
            },
        }
    }
}

impl FlightCondition {
    /// The flight condition of an engagement state in `atmosphere` (no wind: TAS = |v_e|).
    ///
    /// # Errors
    /// The altitude outside the atmosphere model.
    pub fn of(state: &FighterState, atmosphere: &AtmosphereModel) -> Result<Self, AmlError> {
        let air = atmosphere.at(state.altitude_m())?;
        let v = state.speed_m_s();
        Ok(Self {
            mach: v / air.speed_of_sound_m_s,
            altitude_m: state.altitude_m(),
            tas_m_s: v,
            qbar_pa: airspeed::dynamic_pressure_pa(air.density_kg_m3, v),
            weight_n: state.weight_n,
        })
    }
}

impl Kinematics {
    /// Position, velocity and the integrated attitude of an engagement state.
    pub fn of(state: &FighterState) -> Self {
        Self {
            position_ned_m: state.position_m,
            velocity_ned_m_s: state.velocity_m_s,
            dcm_body_from_ned: state.dcm_body_from_earth(),
        }
    }
}

impl OwnState {
    /// The own view of an engagement state: the integrated attitude, the installed command,
    /// the throttle in effect and, with the blackout model on, K_BO.
    ///
    /// # Errors
    /// The altitude outside the atmosphere model.
    pub fn of(state: &FighterState, atmosphere: &AtmosphereModel) -> Result<Self, AmlError> {
        Ok(Self {
            kinematics: Kinematics::of(state),
            euler: state.euler(),
            condition: FlightCondition::of(state, atmosphere)?,
            throttle: state.throttle,
            present: PresentManeuver::of(&state.command),
            blackout_level: state.blackout.enabled.then_some(state.blackout.k),
        })
    }
}

impl<'a> OpponentState<'a> {
    /// The observed opponent: its state and, from its aircraft data, its limits and weapons.
    ///
    /// # Errors
    /// The altitude outside the atmosphere model, or a table lookup outside the data.
    pub fn of<A: TacticalAircraft<Error = AmlError>>(
        state: &FighterState,
        aircraft: &'a A,
        atmosphere: &AtmosphereModel,
    ) -> Result<Self, AmlError> {
        let condition = FlightCondition::of(state, atmosphere)?;
        Ok(Self {
            kinematics: Kinematics::of(state),
            roll_rad: state.euler().roll_rad,
            condition,
            limits: aircraft.limits(&condition)?,
            weapons: aircraft.weapons(),
        })
    }
}
