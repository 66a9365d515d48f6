//! What the tactics need of an aircraft: its limits at a flight condition, thrust and drag at
//! a trial load factor, and its weapon envelopes. Implemented for the AML fighter form; any
//! other model (another simulator, a learning agent's surrogate) can implement it too.

use super::energy::lift_coefficient;
use super::fircon::{Weapon, WEAPON_COUNT};
use super::thrtl::Throttle;
use crate::error::AmlError;
use skyward_aircraft::aml_fighter::AmlFighter;

/// A flight condition, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightCondition {
    /// Mach number.
    pub mach: f64,
    /// Altitude H = −z_e, m.
    pub altitude_m: f64,
    /// True airspeed (= |v_e|, no wind), m/s.
    pub tas_m_s: f64,
    /// Dynamic pressure q̄ = ½ρV², Pa.
    pub qbar_pa: f64,
    /// Weight W = m g, N.
    pub weight_n: f64,
}

/// Limits at a flight condition (AERF4 with |IFLG| = 3, spec §4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AircraftLimits {
    /// Maximum permissible load factor F4VG(M, H), g.
    pub n_max: f64,
    /// Sustained load factor F4SG(M, H), g.
    pub n_sustained: f64,
    /// Dive-recovery angle RECANG(M, H), rad; `None` where the table has no limit (above its
    /// ceiling).
    pub dive_recovery_rad: Option<f64>,
    /// Minimum permissible Mach F4MMI(H).
    pub mach_min: f64,
}

/// The aircraft data the tactical logic reads.
pub trait TacticalAircraft {
    /// Error of the table look-ups (e.g. a condition outside the data).
    type Error;
    /// Limits at `condition`.
    fn limits(&self, condition: &FlightCondition) -> Result<AircraftLimits, Self::Error>;
    /// Total thrust at `throttle`, N (spec §5.2 step 1: the current throttle).
    fn thrust_n(&self, condition: &FlightCondition, throttle: Throttle)
        -> Result<f64, Self::Error>;
    /// Drag at load factor `load_factor` (C_L = n W/(q̄S) clamped to C_Lmax; negative for
    /// inverted flight: drag at |C_L|), speed-brake drag at idle included, N.
    fn drag_n(
        &self,
        condition: &FlightCondition,
        load_factor: f64,
        throttle: Throttle,
    ) -> Result<f64, Self::Error>;
    /// The three FIRCON envelopes.
    fn weapons(&self) -> &[Weapon; WEAPON_COUNT];
}

/// The AML fighter form: AERF4(3) for the limits, the thrust tables and AERF4(4) for the drag
/// at the trial's C_L = n W/(q̄ S) (clamped to C_Lmax; |C_L| for inverted flight; speed brakes
/// at SBDEF's fraction at idle, spec §4.1 step 3).
impl TacticalAircraft for AmlFighter {
    type Error = AmlError;

    fn limits(&self, c: &FlightCondition) -> Result<AircraftLimits, AmlError> {
        Ok(AircraftLimits {
            n_max: self.load_factor_max(c.mach, c.altitude_m)?,
            n_sustained: self.load_factor_sustained(c.mach, c.altitude_m)?,
            dive_recovery_rad: self.dive_recovery_angle_rad(c.mach, c.altitude_m)?,
            mach_min: self.mach_limits(c.altitude_m)?.0,
        })
    }

    fn thrust_n(&self, c: &FlightCondition, throttle: Throttle) -> Result<f64, AmlError> {
        Ok(AmlFighter::thrust_n(self, throttle, c.mach, c.altitude_m)?)
    }

    fn drag_n(
        &self,
        c: &FlightCondition,
        load_factor: f64,
        throttle: Throttle,
    ) -> Result<f64, AmlError> {
        let qs = c.qbar_pa * self.wing_area_m2;
        let brake = if throttle == Throttle::Idle {
            self.speed_brake_fraction(c.mach, c.altitude_m)
        } else {
            0.0
        };
        let cl = lift_coefficient(load_factor, c.weight_n, c.qbar_pa, self.wing_area_m2);
        Ok(self.aero(cl, c.mach, c.altitude_m, brake)?.cd * qs)
    }

    fn weapons(&self) -> &[Weapon; WEAPON_COUNT] {
        &self.weapons
    }
}
