//! One simulation step as explicit stages (style §2; order from spec nav4d-707 §3.10).
//!
//! ```text
//! per step (once):   1 controls  ── process_controls: limits, spoiler blow-down (eq 2-18), flap travel
//! per RK stage:      2 atmosphere ── env.atmosphere.at(h)                → AirData
//!                    3 airflow    ── Airflow::from_state (exact α, β)   → Airflow
//!                    4 loads      ── model.loads (eq 2-14 + thrust)     → BodyLoads
//!                    5 EOM        ── rigid_body (eqs 2-3, 2-4), q̇, ṗos → StateDerivative
//! per step (once):   6 integrate  ── RK4 / Euler on the packed state, or the seed scheme
//!                    7 checks     ── finite, α in range, altitude > 0, quaternion renormalised
//! ```
//!
//! Ordering constraints: controls are sampled before the derivative and held over the step
//! (zero-order hold, as the listing samples once per frame); the atmosphere needs altitude
//! only; the airflow needs the atmosphere (Mach, q̄); the loads need airflow and controls; the
//! EOM need the loads. The seed scheme integrates rates and velocities first and positions last
//! with the just-updated velocity (listing EQMM → FORCE → EULER/SICOS → DIRCS/INTGV).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use skyward_atmos::{AirData, AtmosphereModel};
use skyward_core::integrator::{FixedStep, Integrator, IntegratorKind};
use skyward_core::quaternion::{quat_derivative, quat_step_exact};

use crate::environment::Environment;
use crate::error::{finite, SimError, Stage};
use crate::model::{AircraftModel, Airflow, BodyLoads, Controls};
use crate::rigid_body::{
    angular_accel_rad_s2, translational_accel_inv_mass_m_s2, MassProperties, MomentEquations,
};
use crate::state::{AircraftState, StateDerivative, StateVector};

/// Which CAS ↔ Mach relation the cockpit (autopilot, spoiler blow-down, reports) uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AirspeedLaw {
    /// Exact compressible relation (eq 3-6) in the run's atmosphere.
    #[default]
    Exact,
    /// The seed's linear `V_C [kt] = (656 − 0.0091·h [ft])·M` (eq 3-7, listing KIAS).
    Seed000Linear,
}

impl AirspeedLaw {
    /// CAS, m/s, from Mach at `air`.
    pub fn cas_from_mach_m_s(&self, mach: f64, air: &AirData) -> f64 {
        match self {
            Self::Exact => skyward_atmos::airspeed::cas_from_mach(mach, air).unwrap_or(f64::NAN),
            Self::Seed000Linear => {
                skyward_atmos::seed000::seed000_cas_from_mach_linear(mach, air.altitude_m)
            }
        }
    }

    /// Mach from CAS (m/s) at `air`.
    pub fn mach_from_cas(&self, cas_m_s: f64, air: &AirData) -> f64 {
        match self {
            Self::Exact => skyward_atmos::airspeed::mach_from_cas(cas_m_s, air).unwrap_or(f64::NAN),
            Self::Seed000Linear => {
                cas_m_s / skyward_atmos::seed000::seed000_cas_from_mach_linear(1.0, air.altitude_m)
            }
        }
    }
}

/// Numerical settings of a run (immutable once built).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimSettings {
    /// Step size, s (default 1/50 s; the seed used 1/15 s).
    pub dt_s: f64,
    /// Integrator: `Rk4` (default) and `Euler` act on the whole packed state; `Ab2` selects
    /// the seed scheme (AB2 on velocities and rates, eq A-1-1; exact quaternion step with the
    /// averaged rate, like SICOS; rectangular position with the just-updated velocity, eq A-1-2).
    pub integrator: IntegratorKind,
    /// Moment equations (coupled by default; seed's decoupled EQMM as an option).
    pub moment_equations: MomentEquations,
    /// CAS ↔ Mach relation of the cockpit.
    pub airspeed_law: AirspeedLaw,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            dt_s: 1.0 / 50.0,
            integrator: IntegratorKind::Rk4,
            moment_equations: MomentEquations::Coupled,
            airspeed_law: AirspeedLaw::Exact,
        }
    }
}

impl SimSettings {
    /// Settings for reproducing the seed: RK4 at 50 Hz with the seed's cockpit KIAS (eq 3-7).
    pub fn seed000() -> Self {
        Self {
            airspeed_law: AirspeedLaw::Seed000Linear,
            ..Self::default()
        }
    }
}

impl Airflow {
    /// Stage 3: airflow from the state and air data (exact α = atan2(w, u), β = asin(v/V)).
    ///
    /// α comes from [`skyward_core::fastmath::atan2`] (no libm call; within 1 ulp of
    /// `f64::atan2` over the flight range, 2 ulp anywhere). The sines and cosines of α and β
    /// come straight from the velocity components (cos α = u/√(u²+w²), sin α = w/√(u²+w²),
    /// sin β = v/V, cos β = √(u²+w²)/V, one reciprocal each), equal to `sin_cos` of the angles
    /// within rounding; in symmetric flight (v = 0) V = √(u²+w²) and β = 0, cos β = 1 exactly.
    #[inline(always)]
    pub fn from_state(x: &AircraftState, air: &AirData) -> Self {
        let v = &x.velocity_body_m_s;
        let xz2 = v.x * v.x + v.z * v.z;
        let v_xz_m_s = xz2.sqrt();
        let alpha_rad = skyward_core::fastmath::atan2(v.z, v.x);
        let (sin_alpha, cos_alpha) = if v_xz_m_s > 0.0 {
            let inv = 1.0 / v_xz_m_s;
            (v.z * inv, v.x * inv)
        } else {
            alpha_rad.sin_cos()
        };
        let (tas_m_s, beta_rad, sin_beta, cos_beta) = if v.y == 0.0 {
            (v_xz_m_s, v.y, v.y, 1.0)
        } else {
            Self::sideslip(v.y, xz2, v_xz_m_s)
        };
        Self {
            altitude_m: x.altitude_m(),
            tas_m_s,
            alpha_rad,
            beta_rad,
            mach: tas_m_s * (1.0 / air.speed_of_sound_m_s),
            qbar_pa: 0.5 * air.density_kg_m3 * tas_m_s * tas_m_s,
            p_rad_s: x.omega_body_rad_s.x,
            q_rad_s: x.omega_body_rad_s.y,
            r_rad_s: x.omega_body_rad_s.z,
            sin_alpha,
            cos_alpha,
            sin_beta,
            cos_beta,
        }
    }

    /// (V, β, sin β, cos β) for v ≠ 0 (or NaN), from v, u² + w² and √(u² + w²).
    #[inline]
    fn sideslip(vy: f64, xz2: f64, v_xz_m_s: f64) -> (f64, f64, f64, f64) {
        let tas_m_s = (xz2 + vy * vy).sqrt();
        if tas_m_s > 0.0 {
            let inv = 1.0 / tas_m_s;
            let sin_beta = (vy * inv).clamp(-1.0, 1.0);
            (
                tas_m_s,
                skyward_core::fastmath::asin(sin_beta),
                sin_beta,
                (v_xz_m_s * inv).min(1.0),
            )
        } else {
            (tas_m_s, 0.0, 0.0, 1.0)
        }
    }
}

/// Everything the derivative needs besides state and controls.
#[derive(Debug, Clone, Copy)]
pub struct DerivativeContext<'a, M: AircraftModel> {
    /// The aircraft.
    pub model: &'a M,
    /// Mass properties (precomputed inverse inertia).
    pub mass: &'a MassProperties,
    /// Environment.
    pub env: &'a Environment,
    /// Moment equations.
    pub moment_equations: MomentEquations,
}

/// Output of one derivative evaluation: the derivative and the stage results behind it.
#[derive(Debug, Clone, Copy)]
pub struct Evaluation {
    /// Air data (stage 2).
    pub air: AirData,
    /// Airflow (stage 3).
    pub flow: Airflow,
    /// Loads (stage 4).
    pub loads: BodyLoads,
    /// Derivative (stage 5).
    pub derivative: StateDerivative,
}

/// Stages 2–5: time derivative of the 6-DOF state (seed eqs 2-1…2-9, 2-14; spec §3.10 order).
pub fn evaluate<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    x: &AircraftState,
    u: &Controls,
    t_s: f64,
) -> Result<Evaluation, SimError> {
    evaluate_inlined(ctx, x, &ctx.model.hold_controls(u), t_s)
}

/// [`evaluate`], always inlined: the integrators call it at every stage and keep only the
/// derivative, so inlining lets the optimiser drop what the derivative does not use (for the
/// seed atmosphere: the pressure, temperature and viscosity of [`AirData`]).
#[inline(always)]
fn evaluate_inlined<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    x: &AircraftState,
    u: &M::HeldControls,
    t_s: f64,
) -> Result<Evaluation, SimError> {
    let altitude_m = x.altitude_m();
    // 2 atmosphere. One copy of stages 3–5 per model: with the seed's fits the air data stays
    // in registers and the optimiser drops the fields the derivative does not read (the
    // pressure's `powf`); a shared copy would take the air data through memory.
    match ctx.env.atmosphere {
        AtmosphereModel::Seed000Fast => {
            let air = skyward_atmos::seed000::seed000_fast(altitude_m)
                .map_err(|source| SimError::Atmosphere { t_s, source })?;
            evaluate_with_air(ctx, x, u, t_s, air)
        }
        ref other => {
            let air = other
                .at(altitude_m)
                .map_err(|source| SimError::Atmosphere { t_s, source })?;
            evaluate_with_air(ctx, x, u, t_s, air)
        }
    }
}

/// Stages 3–5 of [`evaluate_inlined`] with the air data of stage 2.
#[inline(always)]
fn evaluate_with_air<M: AircraftModel>(
    ctx: &DerivativeContext<'_, M>,
    x: &AircraftState,
    u: &M::HeldControls,
    t_s: f64,
    air: AirData,
) -> Result<Evaluation, SimError> {
    let altitude_m = x.altitude_m();
    let flow = Airflow::from_state(x, &air); // 3
    let loads = ctx.model.loads_held(&flow, &air, u); // 4
                                                      // 5 EOM
    let q = x.attitude.quaternion();
    let gravity_body = gravity_body_m_s2(q, ctx.env.gravity_m_s2);
    let air_velocity_ned = rotate(q, &x.velocity_body_m_s);
    // Calm air and steady uniform wind have no rate: no rotation of a zero vector then. The
    // climb rate for the layer gradient is the air-relative one (the wind is horizontal).
    let (wind_ned, wind_rate_ned) =
        ctx.env
            .wind
            .velocity_and_rate_ned(altitude_m, -air_velocity_ned.z, t_s);
    let velocity_ned_m_s = air_velocity_ned + wind_ned;
    let wind_rate_body = match wind_rate_ned {
        None => Vector3::zeros(),
        Some(rate) => x.attitude.inverse() * rate,
    };
    let accel_body_m_s2 = translational_accel_inv_mass_m_s2(
        &loads.force_body_n,
        ctx.mass.mass_inverse_per_kg,
        &gravity_body,
        &x.omega_body_rad_s,
        &x.velocity_body_m_s,
        &wind_rate_body,
    );
    let omega_dot_body_rad_s2 = angular_accel_rad_s2(
        &loads.moment_body_n_m,
        &x.omega_body_rad_s,
        ctx.mass,
        ctx.moment_equations,
    );
    let attitude_dot: Quaternion<f64> = quat_derivative(q, &x.omega_body_rad_s);
    // Finiteness checks (stages 3–5) folded into one test on the accelerations: the forces
    // and moments enter them linearly (F/m, I⁻¹·M), so a non-finite force, moment, α or V̄
    // that reaches the loads makes them non-finite too. Only on failure are the fields
    // examined one by one, in stage order, to name the first non-finite one.
    let all = accel_body_m_s2.sum() + omega_dot_body_rad_s2.sum();
    if !all.is_finite() {
        if let Some(e) =
            first_non_finite(&flow, &loads, &accel_body_m_s2, &omega_dot_body_rad_s2, t_s)
        {
            return Err(e);
        }
    }
    Ok(Evaluation {
        air,
        flow,
        loads,
        derivative: StateDerivative {
            velocity_ned_m_s,
            accel_body_m_s2,
            omega_dot_body_rad_s2,
            attitude_dot,
        },
    })
}

/// `x + h·d` field by field, as `OdeState::add_scaled` on the packed vector (`x + d·h` per
/// element; the quaternion is not renormalised).
#[inline(always)]
fn add_scaled(x: &AircraftState, d: &StateDerivative, h: f64) -> AircraftState {
    AircraftState {
        position_ned_m: x.position_ned_m + d.velocity_ned_m_s * h,
        velocity_body_m_s: x.velocity_body_m_s + d.accel_body_m_s2 * h,
        omega_body_rad_s: x.omega_body_rad_s + d.omega_dot_body_rad_s2 * h,
        attitude: UnitQuaternion::new_unchecked(x.attitude.quaternion() + d.attitude_dot * h),
    }
}

/// `UnitQuaternion * Vector3` (NED from body for the attitude `q`) with nalgebra's operations
/// in nalgebra's order (t = 2·u × v; v' = w·t + u × t + v, so the same values), always inlined.
#[inline(always)]
fn rotate(q: &Quaternion<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let u = q.vector();
    let t = u.cross(v) * 2.0;
    let c = u.cross(&t);
    t * q.w + c + v
}

/// Gravity (0, 0, g) NED in body axes, C_body←NED·(0, 0, g), for the unit quaternion `q`:
/// nalgebra's inverse rotation written out for a vector along z (same operations without the
/// products with the zero components: the same values for finite input, up to signs of zero).
#[inline(always)]
fn gravity_body_m_s2(q: &Quaternion<f64>, g: f64) -> Vector3<f64> {
    // Inverse rotation: vector part u = −(q1, q2, q3); t = 2·u × (0, 0, g);
    // result = (0, 0, g) + w·t + u × t.
    let (w, ux, uy, uz) = (q.w, -q.i, -q.j, -q.k);
    let tx = (uy * g) * 2.0;
    let ty = -(ux * g) * 2.0;
    let cx = -(uz * ty);
    let cy = uz * tx;
    let cz = ux * ty - uy * tx;
    Vector3::new(w * tx + cx, w * ty + cy, g + cz)
}

/// The error of the first non-finite field of stages 3–5 (cold path of the derivative);
/// `None` if every field is finite (only their sum overflowed).
#[cold]
#[inline(never)]
fn first_non_finite(
    flow: &Airflow,
    loads: &BodyLoads,
    accel_body_m_s2: &Vector3<f64>,
    omega_dot_body_rad_s2: &Vector3<f64>,
    t_s: f64,
) -> Option<SimError> {
    let checks = [
        (Stage::Airflow, "alpha_rad", flow.alpha_rad),
        (Stage::Airflow, "tas_m_s", flow.tas_m_s),
        (Stage::Loads, "force_body_n", loads.force_body_n.sum()),
        (Stage::Loads, "moment_body_n_m", loads.moment_body_n_m.sum()),
        (Stage::Eom, "accel_body_m_s2", accel_body_m_s2.sum()),
        (
            Stage::Eom,
            "omega_dot_body_rad_s2",
            omega_dot_body_rad_s2.sum(),
        ),
    ];
    for (stage, field, value) in checks {
        if let Err(e) = finite(stage, field, value, t_s) {
            return Some(e);
        }
    }
    None
}

/// Stage 1: control processing (spec §3.11, listing VCD1). Clamps every surface to its limit,
/// the throttle to [0, 1], the spoiler to the blow-down limit at `cas_m_s` (eq 2-18), and moves
/// the flap from `flap_now_rad` toward the command at the flap rate over `dt_s`.
pub fn process_controls<M: AircraftModel>(
    model: &M,
    command: &Controls,
    cas_m_s: f64,
    flap_now_rad: f64,
    dt_s: f64,
) -> Controls {
    let l = model.control_limits();
    let flap_target = command.flap_rad.clamp(0.0, l.flap_max_rad);
    let max_move = l.flap_rate_rad_s * dt_s;
    Controls {
        elevator_rad: command
            .elevator_rad
            .clamp(l.elevator_min_rad, l.elevator_max_rad),
        aileron_rad: command
            .aileron_rad
            .clamp(-l.aileron_max_rad, l.aileron_max_rad),
        rudder_rad: command
            .rudder_rad
            .clamp(-l.rudder_max_rad, l.rudder_max_rad),
        throttle_norm: command.throttle_norm.clamp(0.0, 1.0),
        spoiler_rad: command
            .spoiler_rad
            .clamp(0.0, model.spoiler_limit_rad(cas_m_s)),
        flap_rad: flap_now_rad + (flap_target - flap_now_rad).clamp(-max_move, max_move),
        gear_down: command.gear_down,
    }
}

/// What the cockpit shows (and the autopilot and the writers use), SI, derived from a state.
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
    /// Body rates, rad/s.
    pub p_rad_s: f64,
    /// Body pitch rate, rad/s.
    pub q_rad_s: f64,
    /// Body yaw rate, rad/s.
    pub r_rad_s: f64,
    /// Largest spoiler deflection allowed now (blow-down), rad.
    pub spoiler_limit_rad: f64,
    /// North position, m.
    pub north_m: f64,
    /// East position, m.
    pub east_m: f64,
}

impl Measurements {
    /// Cockpit quantities of state `x` at time `t_s`.
    pub fn from_state<M: AircraftModel>(
        model: &M,
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        // One copy per airspeed law and atmosphere model (as in the derivative), the law
        // matched first: with the seed's fits and the seed's linear law only the density and
        // the speed of sound are read, so the optimiser drops the pressure's `powf` and the
        // viscosity's square root.
        Self::from_state_for::<M, true>(model, env, law, x, t_s)
    }

    /// The quantities an autopilot flies by: [`Measurements::from_state`] without the ones
    /// only reports read, which are left NaN: `ground_speed_m_s`, `beta_rad` and
    /// `flight_path_rad` (two `asin`s and a `hypot` less). Every other field is the same value.
    ///
    /// # Errors
    /// As [`Measurements::from_state`].
    pub fn for_control_from_state<M: AircraftModel>(
        model: &M,
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        Self::from_state_for::<M, false>(model, env, law, x, t_s)
    }

    /// [`Measurements::from_state`] (`FULL`) or [`Measurements::for_control_from_state`].
    #[inline(always)]
    fn from_state_for<M: AircraftModel, const FULL: bool>(
        model: &M,
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        match law {
            AirspeedLaw::Seed000Linear => {
                Self::from_state_in::<M, FULL>(model, env, AirspeedLaw::Seed000Linear, x, t_s)
            }
            AirspeedLaw::Exact => {
                Self::from_state_in::<M, FULL>(model, env, AirspeedLaw::Exact, x, t_s)
            }
        }
    }

    /// [`Measurements::from_state`] for one airspeed law (a constant after inlining).
    #[inline(always)]
    fn from_state_in<M: AircraftModel, const FULL: bool>(
        model: &M,
        env: &Environment,
        law: AirspeedLaw,
        x: &AircraftState,
        t_s: f64,
    ) -> Result<Self, SimError> {
        match env.atmosphere {
            AtmosphereModel::Seed000Fast => {
                let air = skyward_atmos::seed000::seed000_fast(x.altitude_m())
                    .map_err(|source| SimError::Atmosphere { t_s, source })?;
                Self::from_state_with_air::<M, FULL>(model, env, law, x, t_s, air)
            }
            ref other => {
                let air = other
                    .at(x.altitude_m())
                    .map_err(|source| SimError::Atmosphere { t_s, source })?;
                Self::from_state_with_air::<M, FULL>(model, env, law, x, t_s, air)
            }
        }
    }

    /// [`Measurements::from_state`] with the air data at the state's altitude.
    #[inline(always)]
    fn from_state_with_air<M: AircraftModel, const FULL: bool>(
        model: &M,
        env: &Environment,
        law: AirspeedLaw,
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
            AirspeedLaw::Exact => law.cas_from_mach_m_s(mach, &air),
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
            spoiler_limit_rad: model.spoiler_limit_rad(cas_m_s),
            north_m: x.position_ned_m.x,
            east_m: x.position_ned_m.y,
        })
    }
}

/// The α-range check of stage 7 without `atan2` in the common case: for u > 0,
/// α = atan2(w, u) lies in [min, max] when w/u lies in [tan min, tan max]; the tangents are
/// taken once and shrunk by a relative 1e-9 (far above their rounding), so a state that passes
/// [`AlphaCheck::clearly_inside`] is inside the range for certain. Anything else falls back to
/// the exact `atan2` comparison, so the outcome is that of the exact check.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AlphaCheck {
    /// The range the tangents belong to, rad.
    range_rad: (f64, f64),
    /// Shrunk tan(min), tan(max); NaN (never inside) when the range is not within ±90°.
    tan_lo: f64,
    tan_hi: f64,
}

impl AlphaCheck {
    const MARGIN: f64 = 1e-9;

    fn new(min_rad: f64, max_rad: f64) -> Self {
        let half_pi = core::f64::consts::FRAC_PI_2;
        let usable = min_rad > -half_pi + 1e-6 && max_rad < half_pi - 1e-6 && min_rad <= max_rad;
        let (tan_lo, tan_hi) = if usable {
            let (lo, hi) = (min_rad.tan(), max_rad.tan());
            (
                lo + Self::MARGIN * (1.0 + lo.abs()),
                hi - Self::MARGIN * (1.0 + hi.abs()),
            )
        } else {
            (f64::NAN, f64::NAN)
        };
        Self {
            range_rad: (min_rad, max_rad),
            tan_lo,
            tan_hi,
        }
    }

    /// `true` only if atan2(w, u) is certainly within the range (NaN velocity → `false`).
    #[inline]
    fn clearly_inside(&self, velocity_body_m_s: &Vector3<f64>) -> bool {
        let (u, w) = (velocity_body_m_s.x, velocity_body_m_s.z);
        u > 0.0 && w >= u * self.tan_lo && w <= u * self.tan_hi
    }
}

/// History of the seed scheme (previous accelerations), kept by [`Simulation`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct SeedHistory {
    previous: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// The convenience bundle: model, environment, settings, current state and time, and the
/// integrator history. [`Simulation::step`] allocates nothing.
#[derive(Debug, Clone)]
pub struct Simulation<M: AircraftModel> {
    /// The aircraft (immutable during the run).
    pub model: M,
    /// Environment.
    pub env: Environment,
    /// Settings.
    pub settings: SimSettings,
    /// Mass properties derived from the model.
    pub mass: MassProperties,
    /// Current state.
    pub state: AircraftState,
    /// Current time, s.
    pub t_s: f64,
    /// Actual flap position (moves at the flap rate), rad.
    pub flap_rad: f64,
    /// Controls applied during the last step (after processing).
    pub applied_controls: Controls,
    integrator: Integrator<StateVector>,
    seed: SeedHistory,
    alpha_check: AlphaCheck,
}

impl<M: AircraftModel> Simulation<M> {
    /// A simulation starting at `state` at t = 0.
    ///
    /// # Errors
    /// `dt_s` not in (0, 1] s, or a singular inertia tensor.
    pub fn new(
        model: M,
        env: Environment,
        settings: SimSettings,
        state: AircraftState,
        flap_rad: f64,
    ) -> Result<Self, SimError> {
        if !(settings.dt_s > 0.0 && settings.dt_s <= 1.0) {
            return Err(SimError::InvalidSetting {
                field: "dt_s",
                value: settings.dt_s,
                expected: "0 < dt_s ≤ 1 s",
            });
        }
        let mass = MassProperties::new(model.mass_kg(), model.inertia()).ok_or(
            SimError::InvalidSetting {
                field: "inertia_kg_m2",
                value: model.inertia().ixx_kg_m2,
                expected: "a positive-definite inertia tensor",
            },
        )?;
        let (min_rad, max_rad) = model.alpha_range_rad();
        Ok(Self {
            alpha_check: AlphaCheck::new(min_rad, max_rad),
            model,
            env,
            settings,
            mass,
            state,
            t_s: 0.0,
            flap_rad,
            applied_controls: Controls {
                flap_rad,
                ..Controls::default()
            },
            integrator: Integrator::new(settings.integrator),
            seed: SeedHistory::default(),
        })
    }

    /// Cockpit quantities of the current state.
    pub fn measurements(&self) -> Result<Measurements, SimError> {
        Measurements::from_state(
            &self.model,
            &self.env,
            self.settings.airspeed_law,
            &self.state,
            self.t_s,
        )
    }

    /// [`Simulation::measurements`] for an autopilot: see
    /// [`Measurements::for_control_from_state`] (reports-only fields left NaN).
    pub fn control_measurements(&self) -> Result<Measurements, SimError> {
        Measurements::for_control_from_state(
            &self.model,
            &self.env,
            self.settings.airspeed_law,
            &self.state,
            self.t_s,
        )
    }

    /// Derivative (and stage outputs) at the current state with controls `u`.
    pub fn evaluate(&self, u: &Controls) -> Result<Evaluation, SimError> {
        let ctx = DerivativeContext {
            model: &self.model,
            mass: &self.mass,
            env: &self.env,
            moment_equations: self.settings.moment_equations,
        };
        evaluate(&ctx, &self.state, u, self.t_s)
    }

    /// Advances one step of `settings.dt_s` with the commanded controls (stages 1–7).
    /// `cas_m_s` is the cockpit CAS used for the spoiler blow-down limit.
    ///
    /// On error the state and time are left as before the step.
    pub fn step(&mut self, command: &Controls, cas_m_s: f64) -> Result<(), SimError> {
        let dt_s = self.settings.dt_s;
        let t_s = self.t_s;
        let u = process_controls(&self.model, command, cas_m_s, self.flap_rad, dt_s); // 1
                                                                                      // Held over the step: their share of the loads is formed once, not per RK stage.
        let held = self.model.hold_controls(&u);
        let ctx = DerivativeContext {
            model: &self.model,
            mass: &self.mass,
            env: &self.env,
            moment_equations: self.settings.moment_equations,
        };
        let next = match self.settings.integrator {
            IntegratorKind::Ab2 => {
                // Seed scheme (eq A-1-1 on rates and velocities, eq A-1-2 on positions).
                let d = evaluate_inlined(&ctx, &self.state, &held, t_s)?.derivative;
                let (v_prev, w_prev) = self
                    .seed
                    .previous
                    .unwrap_or((d.accel_body_m_s2, d.omega_dot_body_rad_s2));
                let x = &self.state;
                let omega_new =
                    x.omega_body_rad_s + (d.omega_dot_body_rad_s2 * 1.5 - w_prev * 0.5) * dt_s;
                let vel_new = x.velocity_body_m_s + (d.accel_body_m_s2 * 1.5 - v_prev * 0.5) * dt_s;
                let attitude =
                    quat_step_exact(&x.attitude, &((x.omega_body_rad_s + omega_new) * 0.5), dt_s);
                let wind = self.env.wind.velocity_ned_m_s(x.altitude_m(), t_s + dt_s);
                let position = x.position_ned_m + (attitude * vel_new + wind) * dt_s;
                self.seed.previous = Some((d.accel_body_m_s2, d.omega_dot_body_rad_s2));
                AircraftState {
                    position_ned_m: position,
                    velocity_body_m_s: vel_new,
                    omega_body_rad_s: omega_new,
                    attitude,
                }
            }
            IntegratorKind::Rk4 => {
                // Classical RK4: the same operations in the same order as
                // `skyward_core::integrator::RungeKutta4` on the packed vector (so the same
                // values), on the state struct and with the derivative inlined, so the stage
                // states are not packed into the 13-vector and unpacked again (its 16-byte
                // halves straddle the fields, and every unpacking waited for the packing to be
                // stored: failed store forwarding). Stage s evaluates at x0 + a_s·k_(s−1),
                // t + a_s, and adds w_s·k_s to x0 + h6·k1 + 2h6·k2 + 2h6·k3 + h6·k4 (in that
                // order); a loop keeps one copy of the derivative's code for the four stages.
                let x0 = &self.state;
                let h2 = 0.5 * dt_s;
                let h6 = dt_s / 6.0;
                let a = [0.0, h2, h2, dt_s];
                let w = [h6, 2.0 * h6, 2.0 * h6, h6];
                let mut xs = *x0;
                let mut x1 = *x0;
                for s in 0..4 {
                    let k = evaluate_inlined(&ctx, &xs, &held, t_s + a[s])?.derivative;
                    x1 = add_scaled(&x1, &k, w[s]);
                    if s < 3 {
                        xs = add_scaled(x0, &k, a[s + 1]);
                    }
                }
                x1
            }
            IntegratorKind::Euler => {
                let x0 = self.state.to_vector();
                let x1 = self.integrator.step(
                    |t, xv: &StateVector| {
                        Ok::<_, SimError>(
                            evaluate_inlined(&ctx, &AircraftState::from_vector(xv), &held, t)?
                                .derivative
                                .to_vector(),
                        )
                    },
                    t_s,
                    &x0,
                    dt_s,
                )?;
                AircraftState::from_vector(&x1)
            }
        };
        let t1 = t_s + dt_s;
        // 7 checks
        // (A `match`, not `ok_or`: the error value is built, and dropped, only on failure.)
        let Some(next) = next.renormalized() else {
            return Err(SimError::NonFinite {
                stage: Stage::Integrate,
                field: "attitude",
                value: f64::NAN,
                t_s: t1,
            });
        };
        finite(
            Stage::Integrate,
            "position_ned_m",
            next.position_ned_m.sum(),
            t1,
        )?;
        finite(
            Stage::Integrate,
            "velocity_body_m_s",
            next.velocity_body_m_s.sum(),
            t1,
        )?;
        finite(
            Stage::Integrate,
            "omega_body_rad_s",
            next.omega_body_rad_s.sum(),
            t1,
        )?;
        if next.altitude_m() <= 0.0 {
            return Err(SimError::GroundContact {
                t_s: t1,
                altitude_m: next.altitude_m(),
            });
        }
        let (min_rad, max_rad) = self.model.alpha_range_rad();
        if self.alpha_check.range_rad != (min_rad, max_rad) {
            self.alpha_check = AlphaCheck::new(min_rad, max_rad);
        }
        if !self.alpha_check.clearly_inside(&next.velocity_body_m_s) {
            let alpha = next.velocity_body_m_s.z.atan2(next.velocity_body_m_s.x);
            if !(min_rad..=max_rad).contains(&alpha) {
                return Err(SimError::AlphaOutOfRange {
                    t_s: t1,
                    alpha_rad: alpha,
                    min_rad,
                    max_rad,
                });
            }
        }
        self.state = next;
        self.t_s = t1;
        self.flap_rad = u.flap_rad;
        self.applied_controls = u;
        Ok(())
    }

    /// Forgets integrator history (after a discontinuity or a reset of the state).
    pub fn reset_history(&mut self) {
        self.integrator = Integrator::new(self.settings.integrator);
        self.seed = SeedHistory::default();
    }
}

/// Atmosphere at `altitude_m` as a [`SimError`] (time 0), for setup code.
pub fn air_at(atmosphere: &AtmosphereModel, altitude_m: f64) -> Result<AirData, SimError> {
    atmosphere
        .at(altitude_m)
        .map_err(|source| SimError::Atmosphere { t_s: 0.0, source })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alpha_check_fast_path_never_accepts_outside_and_accepts_inside() {
        let (min, max) = (-10f64.to_radians(), 18f64.to_radians());
        let c = AlphaCheck::new(min, max);
        let mut inside_fast = 0;
        for i in 0..=20_000 {
            let alpha = -1.2 + 2.4 * i as f64 / 20_000.0;
            for (u_scale, v) in [(1.0, 0.0), (250.0, 3.0), (1e-3, 0.0)] {
                let vel = Vector3::new(u_scale * alpha.cos(), v, u_scale * alpha.sin());
                let exact = (min..=max).contains(&vel.z.atan2(vel.x));
                if c.clearly_inside(&vel) {
                    assert!(exact, "fast path accepted α = {alpha}");
                    inside_fast += 1;
                }
            }
        }
        assert!(inside_fast > 3 * 4_000);
        // Exactly at the edges the fast path declines and the exact check decides.
        assert!(!c.clearly_inside(&Vector3::new(max.cos(), 0.0, max.sin())));
        assert!(!c.clearly_inside(&Vector3::new(f64::NAN, 0.0, 0.0)));
        assert!(!AlphaCheck::new(-2.0, 2.0).clearly_inside(&Vector3::new(1.0, 0.0, 0.0)));
    }
}
