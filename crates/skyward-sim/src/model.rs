//! The simulation's view of an aircraft: the [`AircraftModel`] trait and the small SI structs
//! that cross it ([`Controls`], [`Airflow`], [`BodyLoads`], [`Inertia`], [`ControlLimits`]).

use nalgebra::{Matrix3, Vector3};
use skyward_atmos::AirData;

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

/// Air-relative flow at the aircraft, SI (spec §3.2, eqs 2-1, 2-2, 2-10…2-13, exact forms).
///
/// Besides the angles it carries their sines and cosines (`sin_alpha` … `cos_beta`), taken
/// from the velocity components by [`Airflow::from_state`] (cos α cos β = u/V, sin β = v/V,
/// …) so that the wind→body rotation of [`BodyLoads::from_wind_forces`] needs no trigonometry.
/// They must agree with `alpha_rad`/`beta_rad`: build an `Airflow` with
/// [`Airflow::from_state`], or set the angles through [`Airflow::set_angles`]. They are not
/// serialised.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Airflow {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    /// True airspeed V = |(u, v, w)|, m/s (air-relative).
    pub tas_m_s: f64,
    /// Fuselage angle of attack α = atan2(w, u), rad.
    pub alpha_rad: f64,
    /// Sideslip β = asin(v / V), rad.
    pub beta_rad: f64,
    /// Mach number V / a.
    pub mach: f64,
    /// Dynamic pressure q̄ = ½ρV², Pa.
    pub qbar_pa: f64,
    /// Body roll rate p, rad/s.
    pub p_rad_s: f64,
    /// Body pitch rate q, rad/s.
    pub q_rad_s: f64,
    /// Body yaw rate r, rad/s.
    pub r_rad_s: f64,
    /// sin α (dimensionless), consistent with `alpha_rad`.
    #[serde(skip)]
    pub sin_alpha: f64,
    /// cos α (dimensionless), consistent with `alpha_rad`.
    #[serde(skip)]
    pub cos_alpha: f64,
    /// sin β (dimensionless), consistent with `beta_rad`.
    #[serde(skip)]
    pub sin_beta: f64,
    /// cos β (dimensionless), consistent with `beta_rad`.
    #[serde(skip)]
    pub cos_beta: f64,
}

impl Default for Airflow {
    /// All zero (α = β = 0, so cos α = cos β = 1).
    fn default() -> Self {
        Self {
            altitude_m: 0.0,
            tas_m_s: 0.0,
            alpha_rad: 0.0,
            beta_rad: 0.0,
            mach: 0.0,
            qbar_pa: 0.0,
            p_rad_s: 0.0,
            q_rad_s: 0.0,
            r_rad_s: 0.0,
            sin_alpha: 0.0,
            cos_alpha: 1.0,
            sin_beta: 0.0,
            cos_beta: 1.0,
        }
    }
}

impl Airflow {
    /// Sets α and β (rad) together with their sines and cosines (by `sin_cos`).
    pub fn set_angles(&mut self, alpha_rad: f64, beta_rad: f64) {
        self.alpha_rad = alpha_rad;
        self.beta_rad = beta_rad;
        (self.sin_alpha, self.cos_alpha) = alpha_rad.sin_cos();
        (self.sin_beta, self.cos_beta) = beta_rad.sin_cos();
    }
}

/// Forces and moments on the aircraft, body axes, at the CG (spec §3.3, eq 2-14).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyLoads {
    /// Total force (aero rotated wind→body plus thrust), body axes, N. Gravity excluded.
    pub force_body_n: Vector3<f64>,
    /// Total moment about the CG (roll, pitch, yaw), body axes, N·m.
    pub moment_body_n_m: Vector3<f64>,
    /// Total thrust along body +x, N.
    pub thrust_n: f64,
    /// Lift, wind axes (⟂ velocity, up in the symmetry plane), N.
    pub lift_n: f64,
    /// Drag, wind axes (along −x_wind), N.
    pub drag_n: f64,
    /// Side force, wind axes (+y_wind), N.
    pub side_n: f64,
}

impl BodyLoads {
    /// Body-axis loads from wind-axis aero forces (eq 2-14), body moments and thrust along +x.
    ///
    /// Wind force vector (−D, Y, −L) rotated to body by `dcm_body_from_wind(α, β)`
    /// (skyward-core); thrust added to the x component (spec §3.3, listing WTOB). The sines
    /// and cosines are the flow's own (`flow.sin_alpha` …), not recomputed from the angles.
    #[inline]
    pub fn from_wind_forces(
        flow: &Airflow,
        lift_n: f64,
        drag_n: f64,
        side_n: f64,
        moment_body_n_m: Vector3<f64>,
        thrust_n: f64,
    ) -> Self {
        let (sa, ca) = (flow.sin_alpha, flow.cos_alpha);
        let (sb, cb) = (flow.sin_beta, flow.cos_beta);
        // Columns of dcm_body_from_wind applied to (−D, Y, −L), written out (eq 2-14), plus
        // the thrust on x. Grouped so that the drag, the last force known in a simulation
        // step, enters last: `(L·sin α + T − Y·cos α·sin β) − D·(cos α·cos β)`, ….
        let fx = (lift_n * sa + thrust_n - side_n * (ca * sb)) - drag_n * (ca * cb);
        let fy = side_n * cb - drag_n * sb;
        let fz = (-(lift_n * ca) - side_n * (sa * sb)) - drag_n * (sa * cb);
        Self {
            force_body_n: Vector3::new(fx, fy, fz),
            moment_body_n_m,
            thrust_n,
            lift_n,
            drag_n,
            side_n,
        }
    }
}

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

/// Control authority, rad (spec §2.5, Table 2-3; §11 item 14).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlLimits {
    /// Most negative elevator (trailing edge up), rad.
    pub elevator_min_rad: f64,
    /// Most positive elevator (trailing edge down), rad.
    pub elevator_max_rad: f64,
    /// Aileron ±, rad.
    pub aileron_max_rad: f64,
    /// Rudder ±, rad.
    pub rudder_max_rad: f64,
    /// Flap full extension, rad.
    pub flap_max_rad: f64,
    /// Flap travel rate, rad/s.
    pub flap_rate_rad_s: f64,
}

/// An aircraft as the 6-DOF engine sees it. Implementations must be pure (no interior state)
/// and must not allocate in [`AircraftModel::loads_held`]: it is called at every RK stage.
pub trait AircraftModel {
    /// Mass, kg (constant during a run).
    fn mass_kg(&self) -> f64;
    /// Inertias about body axes at the CG, kg·m².
    fn inertia(&self) -> Inertia;
    /// What [`AircraftModel::loads_held`] needs of the controls, formed once per step by
    /// [`AircraftModel::hold_controls`]: the controls are held over a step (zero-order hold),
    /// so their share of the loads need not be redone at every RK stage. A simple model uses
    /// [`Controls`] itself.
    type HeldControls: Copy;
    /// The held form of `controls` (processed controls: limits and blow-down applied).
    fn hold_controls(&self, controls: &Controls) -> Self::HeldControls;
    /// Aerodynamic plus thrust loads, body axes (eq 2-14; thrust along body x), for held
    /// controls. Called at every RK stage: must not allocate.
    fn loads_held(&self, flow: &Airflow, air: &AirData, held: &Self::HeldControls) -> BodyLoads;
    /// Aerodynamic plus thrust loads, body axes (eq 2-14; thrust along body x).
    #[inline(always)]
    fn loads(&self, flow: &Airflow, air: &AirData, controls: &Controls) -> BodyLoads {
        self.loads_held(flow, air, &self.hold_controls(controls))
    }
    /// Control deflection limits.
    fn control_limits(&self) -> ControlLimits;
    /// Largest spoiler deflection allowed at this flight condition (blow-down, eq 2-18), rad.
    /// `cas_m_s` is the calibrated airspeed as the cockpit shows it.
    fn spoiler_limit_rad(&self, cas_m_s: f64) -> f64;
    /// Range of fuselage α over which the model is valid, rad (beyond it the run stops).
    fn alpha_range_rad(&self) -> (f64, f64);
    /// Idle and maximum total thrust at this condition, N (for reports and trim messages).
    fn thrust_range_n(&self, altitude_m: f64, mach: f64) -> (f64, f64);
    /// The autopilot gains this aircraft is flown with (its data file's `[autopilot]` table);
    /// the generic defaults unless the model overrides it.
    fn autopilot_gains(&self) -> crate::autopilot::AutopilotGains {
        crate::autopilot::AutopilotGains::default()
    }
}
