//! The point-performance interface (issue 10, "Where it goes"): what the performance code of
//! `skyward-perf` needs from an aircraft, so that any model form implementing
//! [`PointPerformance`] gets every performance quantity (specific excess power, turns, the
//! thrust-vector optimum).
//!
//! Units are SI throughout (N, m², Pa, rad). Altitude is **pressure altitude** in metres
//! (geopotential height in the standard atmosphere, the convention of performance charts and of
//! seed 001 / spec perf-tvc §13.3, see its Errata).

/// Engine power setting of a performance point (seed 001 spec §8: the military throttle
/// π ∈ [0, 1]; the afterburner is never throttled, π = 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PowerSetting {
    /// Military (maximum dry) power.
    Military,
    /// Maximum afterburner.
    MaxAfterburner,
}

impl PowerSetting {
    /// The name used in files, flags and JSON: `"mil"` or `"max-ab"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Military => "mil",
            Self::MaxAfterburner => "max-ab",
        }
    }
}

/// The thrust of the engines at a point, N (seed 001 eqs 17, 81–87: the gross thrust F_g leaves
/// the nozzle and is what the nozzle deflects; the net thrust F_N = F_g − ram drag).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thrust {
    /// Gross thrust F_g, N.
    pub gross_n: f64,
    /// Net thrust F_N, N.
    pub net_n: f64,
}

/// The structural and envelope limits of a point-performance model (seed 001 spec §8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerformanceLimits {
    /// Structural load-factor limit n_max (dimensionless; 9 for the F-15).
    pub load_factor_max: f64,
    /// Dynamic-pressure limit q_max, Pa (2131 lb/ft² for the F-15).
    pub qbar_max_pa: f64,
    /// Mach limit (2.5 for the F-15).
    pub mach_max: f64,
    /// Hardware nozzle-deflection limit |δN| ≤ this, rad (20° for the F-15/STOL), used when the
    /// optimisation is constrained.
    pub nozzle_max_rad: f64,
}

/// What point-performance code needs from an aircraft (issue 10): thrust at Mach, pressure
/// altitude and power setting; drag at C_L and Mach; the lift curve and C_Lmax(M); the
/// structural, q and Mach limits.
///
/// The aerodynamic coefficients are on [`PointPerformance::wing_area_m2`]; the lift coefficient
/// is the *aerodynamic* one (no thrust lift), as spec §14 item 11 recommends for the C_Lmax
/// limit.
pub trait PointPerformance: core::fmt::Debug {
    /// Display name.
    fn name(&self) -> &str;
    /// Reference wing area S, m².
    fn wing_area_m2(&self) -> f64;
    /// The reference (default) weight W, N.
    fn weight_n(&self) -> f64;
    /// Maximum thrust (π = 1) at `mach`, `pressure_altitude_m` and `power`.
    fn thrust(&self, mach: f64, pressure_altitude_m: f64, power: PowerSetting) -> Thrust;
    /// Fuel flow, kg/s, at net thrust `thrust_n` (N) and `power` (seed 001 eq 18).
    fn fuel_flow_kg_s(&self, thrust_n: f64, power: PowerSetting) -> f64;
    /// Thrust-line angle τ from the body reference (α datum) to the engine centreline, rad,
    /// positive in the sense of α (seed 001 eq 19, spec §14 item 13).
    fn thrust_angle_rad(&self) -> f64;
    /// Aerodynamic lift coefficient at angle of attack `alpha_rad` and `mach` (eq 15).
    fn lift_coefficient(&self, alpha_rad: f64, mach: f64) -> f64;
    /// Angle of attack, rad, at which the aerodynamic lift coefficient is `cl` at `mach` (the
    /// inverse of [`PointPerformance::lift_coefficient`]).
    fn alpha_rad(&self, cl: f64, mach: f64) -> f64;
    /// Lift-curve slope dC_L/dα at `alpha_rad`, `mach`, per rad (for the inner solve).
    fn lift_slope_per_rad(&self, alpha_rad: f64, mach: f64) -> f64;
    /// Drag coefficient at aerodynamic lift coefficient `cl` and `mach` (eq 16).
    fn drag_coefficient(&self, cl: f64, mach: f64) -> f64;
    /// Maximum aerodynamic lift coefficient C_Lmax at `mach`.
    fn cl_max(&self, mach: f64) -> f64;
    /// The structural, q, Mach and nozzle limits.
    fn limits(&self) -> PerformanceLimits;

    /// Drag coefficient of the wing–body at aerodynamic lift coefficient `cl`, `mach` and
    /// `pressure_altitude_m` (m), including any altitude-dependent correction (the seed's
    /// Reynolds-number ΔC_D, Appendix A table A01). Default: [`Self::drag_coefficient`].
    fn drag_coefficient_at(&self, cl: f64, mach: f64, pressure_altitude_m: f64) -> f64 {
        let _ = pressure_altitude_m;
        self.drag_coefficient(cl, mach)
    }

    /// Fuel flow, kg/s, at net thrust `thrust_n` (N), throttle `throttle` (π, 0…1 of the
    /// setting's maximum), `power`, `mach` and `pressure_altitude_m` (m), for a model whose
    /// specific fuel consumption varies over the envelope. Default:
    /// [`Self::fuel_flow_kg_s`].
    fn fuel_flow_at_kg_s(
        &self,
        thrust_n: f64,
        throttle: f64,
        power: PowerSetting,
        mach: f64,
        pressure_altitude_m: f64,
    ) -> f64 {
        let _ = (throttle, mach, pressure_altitude_m);
        self.fuel_flow_kg_s(thrust_n, power)
    }

    /// The canard trim of seed 001 eq 26 at a point: the canard lift and drag (N, on the wind
    /// axes) whose pitching moment about the centre of gravity cancels the nozzle's, at angle
    /// of attack `alpha_rad`, dynamic pressure `qbar_pa`, gross thrust `gross_thrust_n` and
    /// thrust deflection from the body reference `thrust_deflection_rad` (δN + τ). `Ok(None)`
    /// (the default) for a model without canard trim (the simple form, spec §13.3).
    ///
    /// # Errors
    /// [`TrimError`] when no canard lift balances the moment.
    fn canard_trim(
        &self,
        mach: f64,
        qbar_pa: f64,
        alpha_rad: f64,
        gross_thrust_n: f64,
        thrust_deflection_rad: f64,
    ) -> Result<Option<CanardTrim>, TrimError> {
        let _ = (
            mach,
            qbar_pa,
            alpha_rad,
            gross_thrust_n,
            thrust_deflection_rad,
        );
        Ok(None)
    }

    /// Whether the model has data for `power` (a tabular model may lack a power setting).
    /// Default: every setting.
    fn has_power(&self, power: PowerSetting) -> bool {
        let _ = power;
        true
    }

    /// The Mach × pressure-altitude span of the model's data at `power`, outside which its
    /// quantities would be extrapolated; `None` (the default) for a model defined everywhere
    /// (an analytic model such as the simple form).
    fn data_range(&self, power: PowerSetting) -> Option<DataRange> {
        let _ = power;
        None
    }
}

/// The span of a tabular model's data (its table axes), in which every quantity is defined
/// without extrapolation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DataRange {
    /// Lowest Mach number.
    pub mach_min: f64,
    /// Highest Mach number.
    pub mach_max: f64,
    /// Lowest pressure altitude, m.
    pub pressure_altitude_min_m: f64,
    /// Highest pressure altitude, m.
    pub pressure_altitude_max_m: f64,
}

/// The canard forces that trim a point (seed 001 eq 26), on the wind axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CanardTrim {
    /// Canard lift L_c, N (positive up, normal to the velocity).
    pub lift_n: f64,
    /// Canard drag D_c, N.
    pub drag_n: f64,
    /// Canard deflection δc that gives this lift, rad (the canard lift curve).
    pub deflection_rad: f64,
}

/// No canard lift balances the pitching moment of the nozzle (eq 26 has no real root).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the canard cannot trim the nozzle moment {moment_n_m} N·m at Mach {mach}")]
pub struct TrimError {
    /// The nozzle's pitching moment about the centre of gravity, N·m (nose-up positive).
    pub moment_n_m: f64,
    /// Mach number of the point.
    pub mach: f64,
}

/// A loaded aircraft seen through its point-performance interface (what
/// [`crate::catalog::load_point_performance`] returns), shareable across threads.
pub type PerfAircraft = Box<dyn PointPerformance + Send + Sync>;
