//! The rotating-earth rigid-body 6-DOF ([`EarthSixDof`]): the second [`Dynamics`], for any
//! vehicle anywhere on the planet (spec nesc-checkcases §5; NASA NESC check-cases 1–10).
//!
//! State: CM position and velocity in ECI, attitude and body rates relative to ECI
//! ([`EarthState`]). Per derivative evaluation (stages 2–5, [`derivative`]):
//!
//! ```text
//! earth      r_ECEF = C_ECEF←ECI(t)·r; geodetic h and the local level (skyward-earth)
//! 2 atmosphere  env.atmosphere at the geodetic altitude        → AirData
//! 3 airflow     v_rel = v − ω_E × r; v_air = v_rel − C_ECI←NED·W(h); body axes;
//!               rates relative to the earth ω_B/E = ω − C_B←ECI·(0, 0, ω_E)   → Airflow
//! 4 loads       model.loads_held (about the CM)               → BodyLoads
//! 5 rigid body  v̇ = g(r) + C_ECI←B·F/m;  ω̇ = I⁻¹(M − ω × Iω) (full tensor);  q̇ = ½ q ⊗ ω
//! ```
//!
//! It shares with the flat-earth [`crate::SixDof`] the vehicle interface
//! ([`AircraftModel`]: controls, loads), the airflow ([`crate::Airflow::from_body_velocity`]), the
//! air-data memo ([`AirMemo`]), the integrators (core's RK4/Euler on the state struct) and
//! the step engine; the seed's own scheme is flat-earth only. With a flat, non-rotating earth
//! and uniform gravity it is the flat-earth 6-DOF written in inertial velocity instead of
//! body-axis air-relative velocity (tested to agree to 1e-9).

pub mod derivative;
pub mod outputs;
pub mod state;

use nalgebra::Vector3;
use skyward_atmos::AtmosphereModel;
use skyward_core::frames::{Body, Ecef, Ned, Rotation};
use skyward_core::quaternion::quat_from_dcm;
use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};
use skyward_earth::{EarthModel, Geodetic};

use crate::dynamics::Dynamics;
use crate::environment::Wind;
use crate::error::SimError;
use crate::model::AircraftModel;
use crate::model_scratch::ModelScratch;
use crate::rigid_body::MassProperties;
use crate::six_dof::AirMemo;
use crate::step::checks::renormalized_and_finite;

pub use derivative::EarthEvaluation;
pub use outputs::EarthOutputs;
pub use state::{EarthState, EarthStateDerivative};

/// Atmosphere and wind of a rotating-earth run, with the earth itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthEnvironment {
    /// The earth: shape, rotation, gravitation.
    pub earth: EarthModel,
    /// Atmosphere model, evaluated at the geodetic altitude.
    pub atmosphere: AtmosphereModel,
    /// Wind relative to the earth, NED, by geodetic altitude.
    pub wind: Wind,
}

/// The working memory of a rotating-earth run ([`Dynamics::Scratch`]): the air-data memo and
/// the vehicle's own scratch (a DAVE-ML workspace), kept by the running simulation so that
/// the dynamics, vehicle included, is immutable configuration (`Sync`).
#[derive(Debug, Clone, Default)]
pub struct EarthScratch {
    /// Stage 2's one-entry memo.
    pub air: AirMemo,
    /// Stage 4's vehicle scratch ([`AircraftModel::loads_held_scratch`]).
    pub model: ModelScratch,
}

/// How the initial body rates are given (spec §5.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InitialRates {
    /// p, q, r relative to ECI, body axes, rad/s (cases 1–8).
    WrtEci(Vector3<f64>),
    /// p, q, r relative to the earth, body axes, rad/s (cases 9, 10: zero).
    WrtEarth(Vector3<f64>),
}

/// An initial condition in the terms of the check-case tables (spec §5.1, §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthInitial {
    /// Geodetic position.
    pub geodetic: Geodetic,
    /// Earth-relative velocity, NED, m/s.
    pub velocity_ned_m_s: Vector3<f64>,
    /// Attitude relative to NED.
    pub euler: EulerAngles,
    /// Body rates.
    pub rates: InitialRates,
}

/// The rotating-earth 6-DOF of an [`AircraftModel`] (immutable once built).
#[derive(Debug, Clone)]
pub struct EarthSixDof<M: AircraftModel> {
    model: M,
    env: EarthEnvironment,
    mass: MassProperties,
}

impl<M: AircraftModel> EarthSixDof<M> {
    /// The dynamics of `model` in `env`, with the model's full inertia tensor.
    ///
    /// # Errors
    /// A singular inertia tensor or a non-positive mass.
    pub fn new(model: M, env: EarthEnvironment) -> Result<Self, SimError> {
        let tensor = model.inertia_tensor_kg_m2();
        let mass_kg = model.mass_kg();
        if !(mass_kg > 0.0 && mass_kg.is_finite()) {
            return Err(SimError::InvalidSetting {
                field: "mass_kg",
                value: mass_kg,
                expected: "a positive mass",
            });
        }
        let mass =
            MassProperties::from_tensor(mass_kg, tensor).ok_or(SimError::InvalidSetting {
                field: "inertia_kg_m2",
                value: tensor[(0, 0)],
                expected: "a positive-definite inertia tensor",
            })?;
        Ok(Self { model, env, mass })
    }

    /// The vehicle.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Earth, atmosphere and wind.
    pub fn env(&self) -> &EarthEnvironment {
        &self.env
    }

    /// Mass properties (full tensor and its inverse).
    pub fn mass(&self) -> &MassProperties {
        &self.mass
    }

    /// The state at t = 0 of an initial condition (spec §5.1): ECI = ECEF at t = 0;
    /// v₀ = C_ECEF←NED·v_NED + ω_E × r₀; C_B←ECI = C_B←NED(ψ, θ, φ)·C_NED←ECEF.
    pub fn initial_state(&self, init: &EarthInitial) -> EarthState {
        let earth = &self.env.earth;
        let r0 = earth.shape.to_ecef(&init.geodetic);
        let level = earth.shape.local_point(&r0).level;
        let ned_from_ecef: Rotation<Ecef, Ned> = level.ned_from_ecef();
        let v_earth_ecef = ned_from_ecef.inverse().transform(&init.velocity_ned_m_s);
        let w = earth.omega_rad_s;
        let v0 = v_earth_ecef + Vector3::new(-w * r0.y, w * r0.x, 0.0);
        let body_from_ned =
            Rotation::<Ned, Body>::from_dcm_unchecked(dcm_body_from_ned(&init.euler));
        // ECI = ECEF at t = 0.
        let body_from_eci = body_from_ned * ned_from_ecef;
        let omega = match init.rates {
            InitialRates::WrtEci(w_b) => w_b,
            InitialRates::WrtEarth(w_b) => w_b + body_from_eci.transform(&earth.omega_eci_rad_s()),
        };
        EarthState {
            position_eci_m: r0,
            velocity_eci_m_s: v0,
            omega_body_rad_s: omega,
            attitude: quat_from_dcm(body_from_eci.dcm()),
        }
    }
}

impl<M: AircraftModel> Dynamics for EarthSixDof<M> {
    type State = EarthState;
    type Controls = M::Controls;
    type Held = M::HeldControls;
    type SeedHistory = ();
    type Scratch = EarthScratch;

    #[inline]
    fn process_controls(
        &self,
        command: &M::Controls,
        applied: &M::Controls,
        cas_m_s: f64,
        dt_s: f64,
    ) -> M::Controls {
        self.model.process_controls(command, applied, cas_m_s, dt_s)
    }

    #[inline(always)]
    fn hold(&self, controls: &M::Controls) -> M::HeldControls {
        self.model.hold_controls(controls)
    }

    #[inline(always)]
    fn derivative(
        &self,
        scratch: &mut EarthScratch,
        t_s: f64,
        x: &EarthState,
        held: &M::HeldControls,
    ) -> Result<EarthStateDerivative, SimError> {
        Ok(derivative::evaluate(self, scratch, t_s, x, held)?.derivative)
    }

    /// The seed's scheme is defined for the flat-earth 6-DOF only.
    fn seed000_step(
        &self,
        _history: &mut (),
        _scratch: &mut EarthScratch,
        _t_s: f64,
        _x: &EarthState,
        _held: &M::HeldControls,
        dt_s: f64,
    ) -> Result<EarthState, SimError> {
        Err(SimError::InvalidSetting {
            field: "integrator",
            value: dt_s,
            expected:
                "rk4 or euler for the rotating-earth 6-DOF (the seed scheme is flat-earth only)",
        })
    }

    /// Stage 7: quaternion renormalised, every component finite, geodetic altitude above 0.
    #[inline(always)]
    fn check(&self, t_s: f64, x: EarthState) -> Result<EarthState, SimError> {
        let next = renormalized_and_finite(t_s, x.renormalized(), |x| {
            [
                ("position_eci_m", &x.position_eci_m),
                ("velocity_eci_m_s", &x.velocity_eci_m_s),
                ("omega_body_rad_s", &x.omega_body_rad_s),
            ]
        })?;
        // Outside the sphere through the equator the altitude is positive: no conversion
        // (the distance from the centre is the same in ECI and ECEF).
        if self
            .env
            .earth
            .shape
            .surely_above_surface(&next.position_eci_m)
        {
            return Ok(next);
        }
        let h = self.env.earth.point(&next.position_eci_m, t_s).altitude_m;
        if h <= 0.0 {
            return Err(SimError::GroundContact { t_s, altitude_m: h });
        }
        Ok(next)
    }
}
