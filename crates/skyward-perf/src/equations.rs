//! The point-mass force balance at a flight point, load factor and nozzle angle (seed 001
//! eqs 19–25 with ν = 0, reduced to the horizontal plane of §6.7 / level flight of §6.2; eqs
//! 44–46 and 76–80 for Case 1).
//!
//! Body axes x forward, z down; angles positive nose-up. The thrust is the **gross** thrust
//! F_g along the deflected nozzle, at the thrust angle of attack ε = δN + τ + α (eq 19), and the
//! difference F_g − F_N (ram drag) acts along the flight path (eqs 81–87, spec §14 item 8).

use skyward_aircraft::{PointPerformance, Thrust};
use skyward_core::solve::bisect::bisect;

use crate::case::Case;
use crate::error::PerfError;
use crate::point::FlightPoint;

/// Bracket of the inner angle-of-attack solve, rad (±80°: far beyond any C_Lmax).
const ALPHA_BRACKET_RAD: f64 = 80.0 * core::f64::consts::PI / 180.0;
/// Width of the final α bracket, rad.
const ALPHA_TOLERANCE_RAD: f64 = 1e-13;

/// The forces at one (point, thrust, weight, n, δN) for one Case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Balance {
    /// Angle of attack α, rad (Case 1: α of C_L = nW/(q̄S), for information only).
    pub alpha_rad: f64,
    /// Thrust angle of attack ε = δN + τ + α, rad (Case 1: 0, the thrust along the path).
    pub thrust_aoa_rad: f64,
    /// Aerodynamic lift coefficient C_L (no thrust lift).
    pub cl_aero: f64,
    /// Aerodynamic drag D = q̄·S·C_D(C_L), N.
    pub drag_n: f64,
    /// Force along the flight path: Case 1 F_N − D (eq 45); Cases 2–3
    /// F_g cos ε − D − (F_g − F_N) (eqs 41/66/72 with eqs 81–87), N.
    pub axial_n: f64,
}

/// The force balance of a level or horizontally turning flight at load factor `load_factor`
/// (n = (L_aero + F_g sin ε)/W, spec §14 item 10), nozzle deflection `nozzle_rad` (ignored in
/// Case 1) and `thrust` (already scaled by the throttle π).
///
/// Cases 2–3 solve the lift balance (eqs 42/68/74 with n = 1/cos μ)
/// `q̄·S·C_L(α) + F_g·sin(δN + τ + α) = n·W` for α by bisection on ±80°.
///
/// # Errors
/// [`PerfError::InvalidLoadFactor`] for n ≤ 0 or not finite; [`PerfError::Solve`] if the lift
/// balance has no root in the bracket.
pub fn balance<A: PointPerformance + ?Sized>(
    aircraft: &A,
    point: &FlightPoint,
    thrust: Thrust,
    weight_n: f64,
    load_factor: f64,
    nozzle_rad: f64,
    case: Case,
) -> Result<Balance, PerfError> {
    if !(load_factor.is_finite() && load_factor > 0.0) {
        return Err(PerfError::InvalidLoadFactor { load_factor });
    }
    let qs = point.qbar_pa * aircraft.wing_area_m2();
    let lift_n = load_factor * weight_n;
    let mach = point.mach;
    match case {
        Case::Traditional => {
            let cl_aero = lift_n / qs;
            let drag_n = qs * aircraft.drag_coefficient(cl_aero, mach);
            Ok(Balance {
                alpha_rad: aircraft.alpha_rad(cl_aero, mach),
                thrust_aoa_rad: 0.0,
                cl_aero,
                drag_n,
                axial_n: thrust.net_n - drag_n,
            })
        }
        Case::Complete | Case::Vectored => {
            let tau_rad = aircraft.thrust_angle_rad();
            let residual = |alpha_rad: f64| -> Result<f64, PerfError> {
                Ok(qs * aircraft.lift_coefficient(alpha_rad, mach)
                    + thrust.gross_n * (nozzle_rad + tau_rad + alpha_rad).sin()
                    - lift_n)
            };
            let root = bisect(
                -ALPHA_BRACKET_RAD,
                ALPHA_BRACKET_RAD,
                ALPHA_TOLERANCE_RAD,
                residual,
            )?;
            let alpha_rad = root.x;
            let thrust_aoa_rad = nozzle_rad + tau_rad + alpha_rad;
            let cl_aero = aircraft.lift_coefficient(alpha_rad, mach);
            let drag_n = qs * aircraft.drag_coefficient(cl_aero, mach);
            let axial_n =
                thrust.gross_n * thrust_aoa_rad.cos() - drag_n - (thrust.gross_n - thrust.net_n);
            Ok(Balance {
                alpha_rad,
                thrust_aoa_rad,
                cl_aero,
                drag_n,
                axial_n,
            })
        }
    }
}
