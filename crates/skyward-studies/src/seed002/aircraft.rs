//! The AML fighter as the tactics read it: skyward-aml's [`TacticalAircraft`] over the
//! aircraft form of skyward-aircraft (AERF4 look-ups, spec §4.1), and the conversions between
//! the two crates' throttle enums and weapon envelopes.

use skyward_aircraft::aml_fighter::{AmlFighter, AmlTableError, Throttle as FormThrottle};
use skyward_aml::tactics::fircon::{WeaponEnvelope, WEAPON_COUNT};
use skyward_aml::tactics::thrtl::Throttle;
use skyward_aml::tactics::{AircraftLimits, FlightCondition, TacticalAircraft, ThrustDrag};

/// An AML fighter with its weapon envelopes in the tactics' form.
#[derive(Debug, Clone, PartialEq)]
pub struct TacticalFighter {
    /// The aircraft data.
    pub aircraft: AmlFighter,
    /// Its FIRCON envelopes W1..W3 (from the aircraft file's `[[weapon]]`s).
    pub weapons: [WeaponEnvelope; WEAPON_COUNT],
}

impl TacticalFighter {
    /// Wraps `aircraft`, converting its weapons.
    pub fn new(aircraft: AmlFighter) -> Self {
        let weapons = std::array::from_fn(|k| {
            let w = &aircraft.weapons[k];
            WeaponEnvelope {
                range_min_m: w.range_min_m,
                range_max_m: w.range_max_m,
                deviation_max_rad: w.dev_max_rad,
                angle_off_max_rad: w.ao_max_rad,
            }
        });
        Self { aircraft, weapons }
    }
}

/// The aircraft form's throttle for the tactics' one (same positions 0, 1, 2).
pub fn form_throttle(t: Throttle) -> FormThrottle {
    match t {
        Throttle::Idle => FormThrottle::Idle,
        Throttle::Military => FormThrottle::Military,
        Throttle::Afterburner => FormThrottle::Afterburner,
    }
}

impl TacticalAircraft for TacticalFighter {
    type Error = AmlTableError;

    fn limits(&self, c: &FlightCondition) -> Result<AircraftLimits, AmlTableError> {
        let a = &self.aircraft;
        Ok(AircraftLimits {
            n_max: a.load_factor_max(c.mach, c.altitude_m)?,
            n_sustained: a.load_factor_sustained(c.mach, c.altitude_m)?,
            dive_recovery_rad: a.dive_recovery_angle_rad(c.mach, c.altitude_m)?,
            mach_min: a.mach_limits(c.altitude_m)?.0,
        })
    }

    /// Thrust at `throttle` (all engines) and drag at `C_L = n·W/(q̄S)` (AERF4 clamps it to
    /// C_Lmax and uses |C_L| for inverted flight), speed brakes out to SBDEF at idle.
    fn thrust_and_drag(
        &self,
        c: &FlightCondition,
        load_factor: f64,
        throttle: Throttle,
    ) -> Result<ThrustDrag, AmlTableError> {
        let a = &self.aircraft;
        let thrust_n = a.thrust_n(form_throttle(throttle), c.mach, c.altitude_m)?;
        let qs = c.qbar_pa * a.wing_area_m2;
        let brake = match throttle {
            Throttle::Idle => a.speed_brake_fraction(c.mach, c.altitude_m),
            _ => 0.0,
        };
        let aero = a.aero(load_factor * c.weight_n / qs, c.mach, c.altitude_m, brake)?;
        Ok(ThrustDrag {
            thrust_n,
            drag_n: aero.cd * qs,
        })
    }

    fn weapons(&self) -> &[WeaponEnvelope; WEAPON_COUNT] {
        &self.weapons
    }
}
