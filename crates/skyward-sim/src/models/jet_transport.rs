//! [`AircraftModel`] for the seed-000 jet transport ([`JetTransport`], the 707-320B): its
//! controls type ([`Controls`]), its control processing (the aircraft's own
//! [`ControlLimits`]: clamps, spoiler blow-down, flap travel), its loads (thrust along body x)
//! and its envelope ([`FlightEnvelope`] for [`JetTransport`]).

use nalgebra::Vector3;
use skyward_aircraft::jet_transport::{
    AeroFlow, ControlDeflections, ControlLimits, HeldControls, JetTransport,
};
use skyward_aircraft::DataError;
use skyward_atmos::AirData;
use skyward_core::units::lb_to_kg;

use crate::airflow::Airflow;
use crate::control::autopilot::AutopilotGains;
use crate::loads::{BodyLoads, Thrust};
use crate::model::{AircraftModel, FlightEnvelope, Inertia};

/// Control positions, SI (spec nav4d-707 §2.5 sign conventions, Table 2-3).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Controls {
    /// Elevator δE, rad; trailing edge down positive (nose down).
    pub elevator_rad: f64,
    /// Aileron δA, rad; right trailing edge up positive (rolls right).
    pub aileron_rad: f64,
    /// Rudder δR, rad; trailing edge left positive (nose left).
    pub rudder_rad: f64,
    /// Normalised throttle τ, 0 (idle) … 1 (max continuous), spec §5 eq 2-26.
    pub throttle_norm: f64,
    /// Spoiler (speed brake) δB, rad; extension positive.
    pub spoiler_rad: f64,
    /// Flap δF, rad; extension positive.
    pub flap_rad: f64,
    /// Landing gear down.
    pub gear_down: bool,
}

/// A model whose controls are the transport's [`Controls`] and whose surfaces have the
/// transport's [`ControlLimits`]: what the 6-DOF trim and the bug-following autopilot fly.
/// The autopilot's configuration lives here, not in the generic [`AircraftModel`].
pub trait TransportModel: AircraftModel<Controls = Controls> {
    /// Control deflection limits (seed Table 2-3 and the spoiler blow-down of eq 2-18).
    fn control_limits(&self) -> &ControlLimits;
    /// Largest spoiler deflection allowed at calibrated airspeed `cas_m_s` (m/s, as the cockpit
    /// shows it without errors), rad: the blow-down of [`TransportModel::control_limits`]
    /// (eq 2-18), which control processing applies and the autopilot's command respects.
    #[inline]
    fn spoiler_limit_rad(&self, cas_m_s: f64) -> f64 {
        self.control_limits().spoiler.max_spoiler_rad(cas_m_s)
    }
    /// The autopilot gains this aircraft is flown with (its data file's `[autopilot]` table).
    fn autopilot_gains(&self) -> AutopilotGains;
}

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
    type Controls = Controls;
    type Envelope = JetTransport;

    fn envelope(&self) -> &JetTransport {
        &self.aircraft
    }

    /// Stage 1 (spec §3.11, listing VCD1): every surface clamped to its limit, the throttle to
    /// [0, 1], the spoiler to the blow-down limit at `cas_m_s` (eq 2-18), and the flap moved from
    /// its applied position toward the command at the flap rate over `dt_s`.
    #[inline]
    fn process_controls(
        &self,
        command: &Controls,
        applied: &Controls,
        cas_m_s: f64,
        dt_s: f64,
    ) -> Controls {
        let l = &self.aircraft.controls;
        let d = l.clamp(
            &ControlDeflections {
                elevator_rad: command.elevator_rad,
                aileron_rad: command.aileron_rad,
                rudder_rad: command.rudder_rad,
                spoiler_rad: command.spoiler_rad,
                flap_rad: command.flap_rad,
            },
            cas_m_s,
        );
        Controls {
            elevator_rad: d.elevator_rad,
            aileron_rad: d.aileron_rad,
            rudder_rad: d.rudder_rad,
            throttle_norm: command.throttle_norm.clamp(0.0, 1.0),
            spoiler_rad: d.spoiler_rad,
            flap_rad: l.flap_step_rad(applied.flap_rad, command.flap_rad, dt_s),
            gear_down: command.gear_down,
        }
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

    /// Seed eqs 2-15…2-22 (aero), 2-24…2-26 (thrust along body x through the CG), eq 2-14
    /// (wind → body).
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
            &Thrust::along_body_x(thrust_n),
        )
    }
}

impl TransportModel for JetTransportSim {
    fn control_limits(&self) -> &ControlLimits {
        &self.aircraft.controls
    }

    fn autopilot_gains(&self) -> AutopilotGains {
        self.aircraft.autopilot
    }
}

/// The 707's envelope: α range of the lift model, idle and maximum thrust, spoiler blow-down.
impl FlightEnvelope for JetTransport {
    /// −10° … (stall α0 − incidence) + 2°, fuselage α.
    fn alpha_range_rad(&self) -> (f64, f64) {
        let l = &self.aero.lift;
        (
            -10f64.to_radians(),
            l.stall_alpha0_rad - l.incidence_rad + POST_STALL_MARGIN_RAD,
        )
    }

    fn thrust_range_n(&self, altitude_m: f64, mach: f64) -> (f64, f64) {
        (
            self.idle_thrust_n(altitude_m, mach),
            self.max_thrust_n(altitude_m, mach),
        )
    }

    /// Eq 2-18 blow-down at the cockpit CAS.
    #[inline]
    fn speed_brake_max_rad(&self, cas_m_s: f64) -> f64 {
        self.spoiler_limit_rad(cas_m_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::M_S_PER_KT;

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    /// Stage 1 with the bundled data (seed Table 2-3, eq 2-18, flap 50° in 30 s).
    #[test]
    fn process_controls_clamps_to_table_2_3_blows_down_spoilers_and_rate_limits_the_flap() {
        let ac = JetTransportSim::b707_320b().unwrap();
        let wild = Controls {
            elevator_rad: deg(40.0),
            aileron_rad: deg(-30.0),
            rudder_rad: deg(30.0),
            throttle_norm: 1.7,
            spoiler_rad: deg(90.0),
            flap_rad: deg(50.0),
            gear_down: true,
        };
        let applied = Controls::default();
        // 250 KCAS: 62 kt above the 188-kt onset, 0.283°/kt lost → 60 − 17.546 = 42.454°.
        let u = ac.process_controls(&wild, &applied, 250.0 * M_S_PER_KT, 0.02);
        let l = &ac.aircraft.controls;
        assert_eq!(u.elevator_rad, l.elevator_max_rad);
        assert!((u.elevator_rad - deg(25.0)).abs() < 1e-12);
        assert!((u.aileron_rad - deg(-20.0)).abs() < 1e-12);
        assert!((u.rudder_rad - deg(26.5)).abs() < 1e-12);
        assert_eq!(u.throttle_norm, 1.0);
        assert!((u.spoiler_rad - deg(60.0 - 0.283 * 62.0)).abs() < 1e-9);
        // 50° in 30 s → 1.6667°/s; one 0.02-s step moves 0.03333°.
        assert!((u.flap_rad - deg(50.0 / 30.0 * 0.02)).abs() < 1e-12);
        assert!(u.gear_down);
        // Below the onset the full 60° is allowed; an in-range command passes unchanged.
        let slow = ac.process_controls(&wild, &applied, 150.0 * M_S_PER_KT, 0.02);
        assert!((slow.spoiler_rad - deg(60.0)).abs() < 1e-12);
        let mild = Controls {
            elevator_rad: deg(-2.0),
            throttle_norm: 0.6,
            ..Controls::default()
        };
        assert_eq!(ac.process_controls(&mild, &applied, 130.0, 0.02), mild);
    }
}
