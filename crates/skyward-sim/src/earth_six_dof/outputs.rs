//! What a rotating-earth run reports at a sample ([`EarthOutputs`], SI): the twelve
//! quantities of the NESC comparison and the recommended extras (spec nesc-checkcases §2).
//! The CLI converts them to NASA's names and units.

use nalgebra::Vector3;
use skyward_atmos::AirData;
use skyward_core::frames::{Body, Ned, Rotation};
use skyward_core::rotation::{euler_from_dcm_body_from_ned, EulerAngles};
use skyward_earth::Geodetic;

use crate::airflow::Airflow;
use crate::earth_six_dof::{derivative, EarthScratch, EarthSixDof, EarthState};
use crate::error::SimError;
use crate::model::AircraftModel;

/// One output sample of a rotating-earth run, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthOutputs {
    /// Time, s.
    pub t_s: f64,
    /// Geodetic latitude, longitude (in (−π, π]) and altitude above the reference surface.
    pub geodetic: Geodetic,
    /// Earth-relative CM velocity, NED (north, east, down), m/s.
    pub velocity_ned_m_s: Vector3<f64>,
    /// Attitude relative to the local NED (3-2-1 Euler angles).
    pub euler: EulerAngles,
    /// Body rates relative to ECI (p, q, r), body axes, rad/s.
    pub omega_body_eci_rad_s: Vector3<f64>,
    /// CM position, ECI, m.
    pub position_eci_m: Vector3<f64>,
    /// CM position, ECEF, m.
    pub position_ecef_m: Vector3<f64>,
    /// Inertial velocity, ECI, m/s.
    pub velocity_eci_m_s: Vector3<f64>,
    /// Magnitude of the gravitational acceleration (no centrifugal part), m/s².
    pub gravity_m_s2: f64,
    /// Rate of change of the altitude (−V_down), m/s.
    pub altitude_rate_m_s: f64,
    /// Air data at the geodetic altitude.
    pub air: AirData,
    /// Airflow (TAS, Mach, q̄, α, β, rates relative to the earth).
    pub flow: Airflow,
    /// Aerodynamic force (total force less thrust), body axes, N.
    pub aero_force_body_n: Vector3<f64>,
    /// Moment about the CM, body axes, N·m.
    pub moment_body_n_m: Vector3<f64>,
}

impl<M: AircraftModel> EarthSixDof<M> {
    /// The outputs at `(t_s, x)` with controls `u` applied.
    ///
    /// # Errors
    /// As the derivative (atmosphere, non-finite values).
    pub fn outputs(
        &self,
        t_s: f64,
        x: &EarthState,
        u: &M::Controls,
    ) -> Result<EarthOutputs, SimError> {
        let mut scratch = EarthScratch::default();
        let held = self.model().hold_controls(u);
        let e = derivative::evaluate(self, &mut scratch, t_s, x, &held)?;
        let p = &self.env().earth.point(&x.position_eci_m, t_s);
        let ned_from_eci = p.ned_from_eci();
        let velocity_ned_m_s = ned_from_eci.transform(&e.velocity_rel_eci_m_s);
        let body_from_ned: Rotation<Ned, Body> = x.body_from_eci() * ned_from_eci.inverse();
        let l = &p.level;
        let geodetic = match self.env().earth.shape {
            skyward_earth::EarthShape::Flat { .. } => {
                self.env().earth.shape.geodetic(&p.position_ecef_m)
            }
            _ => Geodetic {
                latitude_rad: l.sin_lat.atan2(l.cos_lat),
                longitude_rad: l.sin_lon.atan2(l.cos_lon),
                altitude_m: p.altitude_m,
            },
        };
        Ok(EarthOutputs {
            t_s,
            geodetic,
            velocity_ned_m_s,
            euler: euler_from_dcm_body_from_ned(body_from_ned.dcm()),
            omega_body_eci_rad_s: x.omega_body_rad_s,
            position_eci_m: x.position_eci_m,
            position_ecef_m: p.position_ecef_m,
            velocity_eci_m_s: x.velocity_eci_m_s,
            gravity_m_s2: e.gravity_eci_m_s2.norm(),
            altitude_rate_m_s: -velocity_ned_m_s.z,
            air: e.air,
            flow: e.flow,
            aero_force_body_n: e.loads.force_body_n - e.loads.thrust_force_body_n,
            moment_body_n_m: e.loads.moment_body_n_m,
        })
    }
}
