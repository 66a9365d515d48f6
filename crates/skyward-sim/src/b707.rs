//! [`AircraftModel`] for the seed-000 jet transport ([`JetTransport`], the 707-320B).

use nalgebra::Vector3;
use skyward_aircraft::jet_transport::{AeroFlow, ControlDeflections, HeldControls, JetTransport};
use skyward_aircraft::DataError;
use skyward_atmos::AirData;
use skyward_core::units::lb_to_kg;

use crate::model::{AircraftModel, Airflow, BodyLoads, ControlLimits, Controls, Inertia};

/// Margin beyond the stall angle (fuselage α) after which a run stops, rad (2°): the mirror
/// stall law (spec §4.3) is only meant for a brief excursion past the stall.
pub const POST_STALL_MARGIN_RAD: f64 = 2.0 * core::f64::consts::PI / 180.0;

/// The seed-000 jet transport with a chosen gross mass (the tests fly 225,000 and 230,000 lb).
#[derive(Debug, Clone, PartialEq)]
pub struct JetTransportSim {
    /// The SI aircraft model (skyward-aircraft).
    pub aircraft: JetTransport,
    /// Gross mass used by the simulation, kg (inertias are not rescaled).
    pub mass_kg: f64,
}

impl JetTransportSim {
    /// Wraps a built model at its own file mass.
    pub fn new(aircraft: JetTransport) -> Self {
        let mass_kg = aircraft.mass.mass_kg;
        Self { aircraft, mass_kg }
    }

    /// The bundled 707-320B (`data/aircraft/b707-320b.toml`, 225,000 lb).
    ///
    /// # Errors
    /// Only if the bundled file were broken (a skyward-aircraft test guarantees it is not).
    pub fn b707_320b() -> Result<Self, DataError> {
        Ok(Self::new(skyward_aircraft::jet_transport::b707_320b()?))
    }

    /// The same aircraft at gross weight `weight_lb` (lb, converted as pound-mass).
    pub fn with_weight_lb(mut self, weight_lb: f64) -> Self {
        self.mass_kg = lb_to_kg(weight_lb);
        self
    }
}

impl AircraftModel for JetTransportSim {
    fn autopilot_gains(&self) -> crate::autopilot::AutopilotGains {
        self.aircraft.autopilot
    }

    fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    fn inertia(&self) -> Inertia {
        let i = &self.aircraft.mass.inertia_kg_m2;
        Inertia {
            ixx_kg_m2: i[0][0],
            iyy_kg_m2: i[1][1],
            izz_kg_m2: i[2][2],
            ixz_kg_m2: -i[0][2],
        }
    }

    /// The aircraft's control terms and throttle factor ([`HeldControls`]), once per step.
    type HeldControls = HeldControls;

    #[inline(always)]
    fn hold_controls(&self, controls: &Controls) -> HeldControls {
        self.aircraft.hold_controls(
            &ControlDeflections {
                elevator_rad: controls.elevator_rad,
                aileron_rad: controls.aileron_rad,
                rudder_rad: controls.rudder_rad,
                spoiler_rad: controls.spoiler_rad,
                flap_rad: controls.flap_rad,
            },
            controls.gear_down,
            controls.throttle_norm,
        )
    }

    /// Seed eqs 2-15…2-22 (aero), 2-24…2-26 (thrust along body x), eq 2-14 (wind → body).
    /// Reads only the density of `air`. Always inlined into the derivative, so the fields it
    /// does not read need not be computed there.
    #[inline(always)]
    fn loads_held(&self, flow: &Airflow, air: &AirData, held: &HeldControls) -> BodyLoads {
        let aero = self.aircraft.aero.loads_with(
            &AeroFlow {
                mach: flow.mach,
                alpha_rad: flow.alpha_rad,
                beta_rad: flow.beta_rad,
                p_rad_s: flow.p_rad_s,
                q_rad_s: flow.q_rad_s,
                r_rad_s: flow.r_rad_s,
                tas_m_s: flow.tas_m_s,
                density_kg_m3: air.density_kg_m3,
            },
            &held.aero,
        );
        let thrust_n = self.aircraft.engines.thrust_with_factor_n(
            held.throttle_factor,
            flow.altitude_m,
            flow.mach,
        );
        BodyLoads::from_wind_forces(
            flow,
            aero.lift_n,
            aero.drag_n,
            aero.side_n,
            Vector3::new(
                aero.roll_moment_n_m,
                aero.pitch_moment_n_m,
                aero.yaw_moment_n_m,
            ),
            thrust_n,
        )
    }

    fn control_limits(&self) -> ControlLimits {
        let c = &self.aircraft.controls;
        ControlLimits {
            elevator_min_rad: c.elevator_min_rad,
            elevator_max_rad: c.elevator_max_rad,
            aileron_max_rad: c.aileron_max_rad,
            rudder_max_rad: c.rudder_max_rad,
            flap_max_rad: c.flap_max_rad,
            flap_rate_rad_s: c.flap_rate_rad_s,
        }
    }

    fn spoiler_limit_rad(&self, cas_m_s: f64) -> f64 {
        self.aircraft.spoiler_limit_rad(cas_m_s)
    }

    /// −10° … (stall α0 − incidence) + 2°, fuselage α.
    fn alpha_range_rad(&self) -> (f64, f64) {
        let l = &self.aircraft.aero.lift;
        (
            -10f64.to_radians(),
            l.stall_alpha0_rad - l.incidence_rad + POST_STALL_MARGIN_RAD,
        )
    }

    fn thrust_range_n(&self, altitude_m: f64, mach: f64) -> (f64, f64) {
        (
            self.aircraft.idle_thrust_n(altitude_m, mach),
            self.aircraft.max_thrust_n(altitude_m, mach),
        )
    }
}
