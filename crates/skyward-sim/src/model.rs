//! The simulation's view of an aircraft: the [`AircraftModel`] trait, its
//! [`FlightEnvelope`], and the mass data that cross it ([`Inertia`]).
//!
//! The trait is vehicle-neutral: each model form brings its own controls type (the 707's
//! surfaces, throttle, spoiler, flap and gear; a fighter's nozzle and canard; an AML fighter's
//! load-factor and bank commands) and processes its own commands (limits, rates), and its loads
//! carry a thrust vector and moment ([`crate::Thrust`]).

use nalgebra::Matrix3;
use skyward_atmos::AirData;

use crate::airflow::Airflow;
use crate::loads::BodyLoads;

/// Moments and product of inertia about body axes, kg·m² (spec §4.1; x–z symmetry plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    /// Ixx, kg·m².
    pub ixx_kg_m2: f64,
    /// Iyy, kg·m².
    pub iyy_kg_m2: f64,
    /// Izz, kg·m².
    pub izz_kg_m2: f64,
    /// Ixz (product of inertia, sign convention I = [Ixx 0 −Ixz; 0 Iyy 0; −Ixz 0 Izz]), kg·m².
    pub ixz_kg_m2: f64,
}

impl Inertia {
    /// The inertia tensor `[Ixx 0 −Ixz; 0 Iyy 0; −Ixz 0 Izz]`, kg·m², body axes.
    pub fn tensor(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.ixx_kg_m2,
            0.0,
            -self.ixz_kg_m2,
            0.0,
            self.iyy_kg_m2,
            0.0,
            -self.ixz_kg_m2,
            0.0,
            self.izz_kg_m2,
        )
    }
}

/// Where a model is valid and what its effectors can reach: the one place for every limit
/// the engine, trim and the autopilot read.
pub trait FlightEnvelope {
    /// Range of fuselage α over which the model is valid, rad (beyond it a run stops). Must
    /// not change during a run (the simulation reads it once, when it is built).
    fn alpha_range_rad(&self) -> (f64, f64);
    /// Idle (or minimum) and maximum total thrust at `altitude_m` (m) and `mach`, N (for
    /// reports and trim messages).
    fn thrust_range_n(&self, altitude_m: f64, mach: f64) -> (f64, f64);
    /// Largest speed-brake (spoiler) deflection allowed at calibrated airspeed `cas_m_s` (m/s,
    /// as the cockpit shows it), rad; 0 for a model without one.
    fn speed_brake_max_rad(&self, cas_m_s: f64) -> f64 {
        let _ = cas_m_s;
        0.0
    }
}

/// An aircraft as the 6-DOF engine sees it. Implementations must be pure (no interior state)
/// and must not allocate in [`AircraftModel::loads_held`]: it is called at every RK stage.
pub trait AircraftModel {
    /// The model form's controls (positions after processing, SI).
    type Controls: Copy + core::fmt::Debug;
    /// What [`AircraftModel::loads_held`] needs of the controls, formed once per step by
    /// [`AircraftModel::hold_controls`]: the controls are held over a step (zero-order hold),
    /// so their share of the loads need not be redone at every RK stage. A simple model uses
    /// its controls type itself.
    type HeldControls: Copy;
    /// The model's envelope (often the model itself or its data).
    type Envelope: FlightEnvelope;
    /// Mass, kg (constant during a run).
    fn mass_kg(&self) -> f64;
    /// Inertias about body axes at the CG, kg·m².
    fn inertia(&self) -> Inertia;
    /// The full inertia tensor about the CG, body axes, kg·m² (products of inertia with the
    /// sign convention `[Ixx −Ixy −Ixz; −Ixy Iyy −Iyz; −Ixz −Iyz Izz]`), for dynamics that take
    /// every product of inertia (the rotating-earth 6-DOF). Default: [`Inertia::tensor`].
    fn inertia_tensor_kg_m2(&self) -> Matrix3<f64> {
        self.inertia().tensor()
    }
    /// The model's limits.
    fn envelope(&self) -> &Self::Envelope;
    /// Stage 1, control processing: the controls applied over the next step of `dt_s` (s),
    /// from the `command`, the controls `applied` over the last step (for rate limits) and
    /// the cockpit calibrated airspeed `cas_m_s` (m/s, for airspeed-dependent limits).
    fn process_controls(
        &self,
        command: &Self::Controls,
        applied: &Self::Controls,
        cas_m_s: f64,
        dt_s: f64,
    ) -> Self::Controls;
    /// The held form of `controls` (processed controls: limits applied).
    fn hold_controls(&self, controls: &Self::Controls) -> Self::HeldControls;
    /// Stage 4: aerodynamic plus thrust loads, body axes (eq 2-14 plus the thrust vector),
    /// for held controls. Called at every RK stage: must not allocate.
    fn loads_held(&self, flow: &Airflow, air: &AirData, held: &Self::HeldControls) -> BodyLoads;
    /// [`AircraftModel::loads_held`] with working storage kept by the running simulation
    /// (see [`crate::ModelScratch`]): a model that needs scratch (a DAVE-ML workspace) keeps it
    /// there instead of in itself. Same result as `loads_held`. Default: `loads_held`.
    #[inline(always)]
    fn loads_held_scratch(
        &self,
        _scratch: &mut crate::ModelScratch,
        flow: &Airflow,
        air: &AirData,
        held: &Self::HeldControls,
    ) -> BodyLoads {
        self.loads_held(flow, air, held)
    }
    /// [`AircraftModel::loads_held`] for unheld controls.
    #[inline(always)]
    fn loads(&self, flow: &Airflow, air: &AirData, controls: &Self::Controls) -> BodyLoads {
        self.loads_held(flow, air, &self.hold_controls(controls))
    }
}
