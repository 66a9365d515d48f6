//! The point-mass force balance at a flight point, load factor and nozzle angle (seed 001
//! eqs 19–25 with ν = 0, reduced to the horizontal plane of §6.7 / level flight of §6.2; eqs
//! 44–46 and 76–80 for Case 1).
//!
//! Body axes x forward, z down; angles positive nose-up. The thrust is the **gross** thrust
//! F_g along the deflected nozzle, at the thrust angle of attack ε = δN + τ + α (eq 19), and the
//! difference F_g − F_N (ram drag) acts along the flight path (eqs 81–87, spec §14 item 8).

use skyward_aircraft::{CanardTrim, PointPerformance, Thrust};
use skyward_core::solve::bisect::newton_bisect;

use crate::case::Case;
use crate::error::PerfError;
use crate::point::FlightPoint;

/// Bracket of the inner angle-of-attack solve, rad (±80°: far beyond any C_Lmax).
const ALPHA_BRACKET_RAD: f64 = 80.0 * core::f64::consts::PI / 180.0;
/// Largest α step, rad, over which the canard lift's secant slope is used in the solve.
const SECANT_SPAN_RAD: f64 = 0.05;
/// Width of the final α bracket, rad.
const ALPHA_TOLERANCE_RAD: f64 = 1e-13;

/// The forces at one (point, thrust, weight, n, δN) for one Case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Balance {
    /// Angle of attack α, rad (Case 1: α of C_L = nW/(q̄S), for information only).
    pub alpha_rad: f64,
    /// Thrust angle of attack ε = δN + τ + α, rad (Case 1: 0, the thrust along the path).
    pub thrust_aoa_rad: f64,
    /// Aerodynamic lift coefficient C_L = C_L,WB + C_L,c (no thrust lift; eq 15).
    pub cl_aero: f64,
    /// Wing–body lift coefficient C_L,WB.
    pub cl_wing_body: f64,
    /// Aerodynamic drag D = q̄·S·C_D,WB(C_L,WB) + D_c, N (eq 16).
    pub drag_n: f64,
    /// The canard trim of eq 26 (`None`: no canard trim, Case 1 or a model without one).
    pub canard: Option<CanardTrim>,
    /// Force along the flight path: Case 1 F_N − D (eq 45); Cases 2–3
    /// F_g cos ε − D − (F_g − F_N) (eqs 41/66/72 with eqs 81–87), N.
    pub axial_n: f64,
}

/// The force balance of a level or horizontally turning flight at load factor `load_factor`
/// (n = (L_aero + F_g sin ε)/W, spec §14 item 10), nozzle deflection `nozzle_rad` (ignored in
/// Case 1) and `thrust` (already scaled by the throttle π).
///
/// Cases 2–3 solve the lift balance (eqs 42/68/74 with n = 1/cos μ)
/// `q̄·S·C_L,WB(α) + L_c(α) + F_g·sin(δN + τ + α) = n·W` for α on ±80° (safeguarded Newton,
/// [`newton_bisect`], from the α of the wing–body and thrust lift alone), where
/// L_c is the canard lift that trims the nozzle moment at that α (eq 26,
/// [`PointPerformance::canard_trim`]; 0 for a model without canard trim), and add the canard's
/// trim drag to the wing–body drag (eq 16).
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
    let altitude_m = point.pressure_altitude_m;
    match case {
        Case::Traditional => {
            let cl_aero = lift_n / qs;
            let drag_n = qs * aircraft.drag_coefficient_at(cl_aero, mach, altitude_m);
            Ok(Balance {
                alpha_rad: aircraft.alpha_rad(cl_aero, mach),
                thrust_aoa_rad: 0.0,
                cl_aero,
                cl_wing_body: cl_aero,
                drag_n,
                canard: None,
                axial_n: thrust.net_n - drag_n,
            })
        }
        Case::Complete | Case::Vectored => {
            let tau_rad = aircraft.thrust_angle_rad();
            let deflection_rad = nozzle_rad + tau_rad;
            // Eq 26 at α: the canard lift and drag that trim the nozzle moment.
            let trim = |alpha_rad: f64| -> Result<Option<CanardTrim>, PerfError> {
                Ok(aircraft.canard_trim(
                    mach,
                    point.qbar_pa,
                    alpha_rad,
                    thrust.gross_n,
                    deflection_rad,
                )?)
            };
            // Where the canard cannot trim (large α with a large nozzle moment, where its drag
            // moment outgrows its lift moment) the residual takes the sign of α: the lift
            // balance grows with α, so the bracketed solve still closes on a trimmed root.
            // The slope is that of the wing–body lift and the thrust lift, plus the canard
            // lift's secant slope between the last two trimmed iterates closer than
            // SECANT_SPAN_RAD (0 otherwise).
            let mut last: Option<(f64, Option<CanardTrim>)> = None;
            let mut previous_trimmed: Option<(f64, f64)> = None;
            let mut residual = |alpha_rad: f64| -> Result<(f64, f64), PerfError> {
                let canard = match trim(alpha_rad) {
                    Ok(c) => c,
                    Err(PerfError::Trim(_)) => return Ok((alpha_rad.signum() * f64::MAX, 0.0)),
                    Err(e) => return Err(e),
                };
                last = Some((alpha_rad, canard));
                let canard_lift_n = canard.map_or(0.0, |c| c.lift_n);
                let epsilon = deflection_rad + alpha_rad;
                let value = qs * aircraft.lift_coefficient(alpha_rad, mach)
                    + canard_lift_n
                    + thrust.gross_n * epsilon.sin()
                    - lift_n;
                let canard_slope = match previous_trimmed {
                    // Near iterates only (not the bracket's ends at ±80°).
                    Some((a, l)) if a != alpha_rad && (alpha_rad - a).abs() < SECANT_SPAN_RAD => {
                        (canard_lift_n - l) / (alpha_rad - a)
                    }
                    _ => 0.0,
                };
                previous_trimmed = Some((alpha_rad, canard_lift_n));
                let slope = qs * aircraft.lift_slope_per_rad(alpha_rad, mach)
                    + thrust.gross_n * epsilon.cos()
                    + canard_slope;
                Ok((value, slope))
            };
            // First guess: the wing–body α that carries n·W less the thrust lift at the α of
            // n·W alone (no canard); Newton from there, bisection as its safeguard.
            let alpha_wing = aircraft.alpha_rad(lift_n / qs, mach);
            let guess = aircraft.alpha_rad(
                (lift_n - thrust.gross_n * (deflection_rad + alpha_wing).sin()) / qs,
                mach,
            );
            let root = newton_bisect(
                -ALPHA_BRACKET_RAD,
                ALPHA_BRACKET_RAD,
                guess,
                ALPHA_TOLERANCE_RAD,
                &mut residual,
            )?;
            let alpha_rad = root.x;
            let thrust_aoa_rad = deflection_rad + alpha_rad;
            // The trim at the root: the solver's last evaluation when it stopped there.
            let canard = match last {
                Some((a, c)) if a == alpha_rad => c,
                _ => trim(alpha_rad)?,
            };
            let cl_wing_body = aircraft.lift_coefficient(alpha_rad, mach);
            let (canard_lift_n, canard_drag_n) =
                canard.map_or((0.0, 0.0), |c| (c.lift_n, c.drag_n));
            let drag_n =
                qs * aircraft.drag_coefficient_at(cl_wing_body, mach, altitude_m) + canard_drag_n;
            let axial_n =
                thrust.gross_n * thrust_aoa_rad.cos() - drag_n - (thrust.gross_n - thrust.net_n);
            Ok(Balance {
                alpha_rad,
                thrust_aoa_rad,
                cl_aero: cl_wing_body + canard_lift_n / qs,
                cl_wing_body,
                drag_n,
                canard,
                axial_n,
            })
        }
    }
}
