//! A flight point: Mach number and pressure altitude, with the air data the equations need.

use skyward_aircraft::PerformanceLimits;
use skyward_atmos::us1976::{self, EARTH_RADIUS_M};

use crate::case::Constraint;
use crate::error::PerfError;

/// A flight point in the standard atmosphere (spec perf-tvc §3, Errata).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightPoint {
    /// Mach number.
    pub mach: f64,
    /// Pressure altitude, m (the geopotential height of the standard atmosphere).
    pub pressure_altitude_m: f64,
    /// True airspeed V = M·a, m/s.
    pub tas_m_s: f64,
    /// Dynamic pressure q̄ = ½ρV² = 0.7·p·M², Pa.
    pub qbar_pa: f64,
}

impl FlightPoint {
    /// The point at `mach` and `pressure_altitude_m` (m), standard day.
    ///
    /// Pressure altitude is geopotential height H; the US 1976 model takes geometric altitude
    /// z, so z = R·H/(R − H) (the inverse of NOAA-S/T 76-1562 eq 18) is passed to it.
    ///
    /// # Errors
    /// [`PerfError::InvalidMach`], [`PerfError::Atmos`] outside −5…86 km.
    pub fn new(mach: f64, pressure_altitude_m: f64) -> Result<Self, PerfError> {
        if !(mach.is_finite() && mach > 0.0) {
            return Err(PerfError::InvalidMach { mach });
        }
        let geometric_m =
            EARTH_RADIUS_M * pressure_altitude_m / (EARTH_RADIUS_M - pressure_altitude_m);
        let air = us1976::us1976(geometric_m, 0.0)?;
        let tas_m_s = mach * air.speed_of_sound_m_s;
        Ok(Self {
            mach,
            pressure_altitude_m,
            tas_m_s,
            qbar_pa: 0.5 * air.density_kg_m3 * tas_m_s * tas_m_s,
        })
    }

    /// Check the point against the aircraft's Mach and dynamic-pressure limits (spec §8),
    /// naming the one it breaks.
    ///
    /// # Errors
    /// [`PerfError::OutsideEnvelope`] with [`Constraint::Mach`] or
    /// [`Constraint::DynamicPressure`].
    pub fn check_envelope(&self, limits: &PerformanceLimits) -> Result<(), PerfError> {
        if self.mach > limits.mach_max {
            return Err(PerfError::OutsideEnvelope {
                limit: Constraint::Mach,
                value: self.mach,
                max: limits.mach_max,
                unit: "Mach",
            });
        }
        if self.qbar_pa > limits.qbar_max_pa {
            return Err(PerfError::OutsideEnvelope {
                limit: Constraint::DynamicPressure,
                value: self.qbar_pa,
                max: limits.qbar_max_pa,
                unit: "Pa",
            });
        }
        Ok(())
    }
}
