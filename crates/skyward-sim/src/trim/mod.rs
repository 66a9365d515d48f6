//! Steady-state trim (wings level or steady level/climbing turn): simultaneous Newton with a
//! finite-difference Jacobian and a backtracking line search
//! ([`skyward_core::solve::newton_bounded`]).
//!
//! Unknowns: α, elevator, and one "longitudinal effort" variable — throttle (or, when idle
//! thrust is still too much for the requested path, spoilers), or the flight-path angle γ when
//! the throttle is fixed. For turns also aileron, rudder and the turn rate (given bank) or the
//! bank (given turn rate), with zero sideslip. Residuals: u̇, ẇ, q̇ (and v̇, ṗ, ṙ).
//!
//! | file | concept |
//! |---|---|
//! | [`request`] | [`TrimRequest`] and its parts, [`TrimResult`] |
//! | `six_dof` | the unknowns packed for the solver, state and controls built from them, residuals |
//! | [`failure`] | [`TrimFailure`]: the residual left and the control at its limit, typed |

pub mod failure;
pub mod request;
mod six_dof;

use skyward_core::units::{m_s_to_kt, m_to_ft};

pub use failure::{LimitedControl, TrimControl, TrimFailure, TrimResidual};
pub use request::{TrimRequest, TrimResult, TrimSpeed, TrimThrust, TrimTurn};

use crate::environment::Environment;
use crate::error::SimError;
use crate::model::FlightEnvelope;
use crate::models::jet_transport::TransportModel;
use crate::rigid_body::MassProperties;
use crate::six_dof::{evaluate, DerivativeContext};
use crate::step::{air_at, SimSettings};
use six_dof::{Effort, Problem, Slots, TOLERANCE};

/// Trims `model` at the requested condition (see the module docs).
///
/// # Errors
/// [`SimError::Trim`] naming the residual that remains and the control at its limit (its
/// Display is a sentence such as "cannot trim: throttle at its limit 1.000 (max thrust) and u̇
/// residual −0.31 m/s² remains; …"); atmosphere errors for altitudes out of range;
/// [`SimError::Solve`] when the model's limits give an unusable interval (e.g. an α range with
/// min > max).
pub fn trim<M: TransportModel>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    req: &TrimRequest,
) -> Result<TrimResult, SimError> {
    let mass =
        MassProperties::new(model.mass_kg(), model.inertia()).ok_or(SimError::InvalidSetting {
            field: "inertia_kg_m2",
            value: model.inertia().ixx_kg_m2,
            expected: "a positive-definite inertia tensor",
        })?;
    let air = air_at(&env.atmosphere, req.altitude_m)?;
    let tas_m_s = match req.speed {
        TrimSpeed::Tas(v) => v,
        TrimSpeed::Mach(m) => m * air.speed_of_sound_m_s,
        TrimSpeed::Cas(c) => settings.airspeed_law.mach_from_cas(c, &air) * air.speed_of_sound_m_s,
    };
    if !(tas_m_s.is_finite() && tas_m_s > 1.0) {
        return Err(SimError::InvalidSetting {
            field: "tas_m_s",
            value: tas_m_s,
            expected: "a finite airspeed > 1 m/s",
        });
    }
    let mach = tas_m_s / air.speed_of_sound_m_s;
    let cas_m_s = settings.airspeed_law.cas_from_mach_m_s(mach, &air);
    let ctx = DerivativeContext {
        model,
        mass: &mass,
        env,
        moment_equations: settings.moment_equations,
    };
    let (effort, fixed_throttle) = match req.thrust {
        TrimThrust::Solve => (Effort::Throttle, 0.0),
        TrimThrust::FixedFindPath { throttle_norm } => (Effort::FlightPath, throttle_norm),
        TrimThrust::FixedAccelerating { throttle_norm } => (Effort::None, throttle_norm),
    };
    let mut problem = Problem {
        ctx,
        req,
        tas_m_s,
        effort,
        fixed_throttle,
        spoiler_max_rad: model.envelope().speed_brake_max_rad(cas_m_s),
        lateral: req.turn != TrimTurn::WingsLevel,
        g: env.gravity_m_s2,
    };
    let x0 = Slots::new(
        0.04,
        0.0,
        match effort {
            Effort::Throttle => 0.6,
            _ => 0.0,
        },
        0.0,
        0.0,
        match req.turn {
            TrimTurn::Bank(phi) => env.gravity_m_s2 * phi.tan() / tas_m_s,
            TrimTurn::TurnRate(rate) => (rate * tas_m_s / env.gravity_m_s2).atan(),
            TrimTurn::WingsLevel => 0.0,
        },
    );
    let mut solved = problem.solve(x0)?;
    // Idle still too much thrust (u̇ > 0 at τ = 0): switch to spoilers.
    if effort == Effort::Throttle
        && solved.residual.amax() > TOLERANCE
        && solved.x[2] <= 1e-6
        && solved.residual[0] > 0.0
    {
        problem.effort = Effort::Spoiler;
        let mut xs = solved.x;
        xs[2] = 0.5 * problem.spoiler_max_rad;
        let iterations = solved.iterations;
        solved = problem.solve(xs)?;
        solved.iterations += iterations;
    }
    let (x, r) = (solved.x, solved.residual);
    let converged = r.amax() <= TOLERANCE * 10.0;
    let g = env.gravity_m_s2;
    if !converged {
        let imax = r.iamax();
        let residual = TrimResidual::SLOTS[imax];
        let scale = if residual.is_linear() { g } else { 1.0 };
        return Err(SimError::Trim(Box::new(TrimFailure {
            residual,
            residual_value: r[imax] * scale,
            limited_control: solved.limited,
            altitude_ft: m_to_ft(req.altitude_m),
            mach,
            tas_kt: m_s_to_kt(tas_m_s),
            flight_path_deg: req.flight_path_rad.to_degrees(),
        })));
    }
    let b = problem.build(&x);
    let e = evaluate(&problem.ctx, &b.state, &b.controls, 0.0)?;
    let a = e.derivative.accel_body_m_s2 / g;
    let w = e.derivative.omega_dot_body_rad_s2;
    Ok(TrimResult {
        alpha_rad: x[0],
        theta_rad: b.theta_rad,
        roll_rad: b.roll_rad,
        flight_path_rad: problem.flight_path_rad(&x),
        turn_rate_rad_s: b.turn_rate_rad_s,
        elevator_rad: b.controls.elevator_rad,
        throttle_norm: b.controls.throttle_norm,
        spoiler_rad: b.controls.spoiler_rad,
        thrust_n: e.loads.thrust_force_body_n.x,
        drag_n: e.loads.drag_n,
        lift_n: e.loads.lift_n,
        tas_m_s,
        mach,
        residual_g: [a.x, a.y, a.z],
        residual_rad_s2: [w.x, w.y, w.z],
        converged,
        iterations: solved.iterations,
        state: b.state,
        controls: b.controls,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::G_SEED000_M_S2;
    use crate::models::jet_transport::JetTransportSim;
    use skyward_core::units::{ft_to_m, kt_to_m_s};

    fn check(req: TrimRequest) -> TrimResult {
        let ac = JetTransportSim::b707_320b().unwrap();
        let env = Environment::seed000();
        let t = trim(&ac, &env, &SimSettings::seed000(), &req).unwrap_or_else(|e| panic!("{e}"));
        let worst_g = t.residual_g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst_w = t.residual_rad_s2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst_g < 1e-6 && worst_w < 1e-6, "{t:?}");
        t
    }

    #[test]
    fn cruise_m078_fl350() {
        let t = check(crate::models::cruise_request());
        assert!(t.alpha_rad.to_degrees() > 0.0 && t.alpha_rad.to_degrees() < 8.0);
        assert!(t.throttle_norm > 0.3 && t.throttle_norm < 1.0);
    }

    /// Free-body balance of a wings-level, unaccelerated trim with thrust along body x and
    /// β = 0 (independent of the solver): across the path `L + T·sin α = W·cos γ`, along it
    /// `T·cos α = D + W·sin γ`; printed ours vs the balance, relative to W.
    fn assert_path_balance(t: &TrimResult, label: &str) {
        let ac = JetTransportSim::b707_320b().unwrap();
        let w_n = ac.mass_kg * G_SEED000_M_S2;
        let (a, gamma) = (t.alpha_rad, t.flight_path_rad);
        let normal = t.lift_n + t.thrust_n * a.sin();
        let along = t.thrust_n * a.cos() - t.drag_n;
        println!(
            "{label}: L + T sin α = {normal:.3} N vs W cos γ = {:.3} N; T cos α − D = {along:.3} N vs W sin γ = {:.3} N",
            w_n * gamma.cos(),
            w_n * gamma.sin()
        );
        // Residuals are ≤ 1e-9 g, so the balance holds to ~1e-9 W (tolerance 1e-7 W).
        assert!((normal - w_n * gamma.cos()).abs() < 1e-7 * w_n, "{t:?}");
        assert!((along - w_n * gamma.sin()).abs() < 1e-7 * w_n, "{t:?}");
    }

    #[test]
    fn reference_level_cruise_lift_is_weight_and_thrust_is_drag() {
        let t = check(crate::models::cruise_request());
        assert_path_balance(&t, "FL350 M0.78 level");
        // Level: θ = α; and C_L·q̄·S with q̄ = ½ρV² from the atmosphere (seed 000 fit, eq 3-2)
        // and the file's wing area carries the weight but for the thrust's share T·sin α.
        assert!((t.theta_rad - t.alpha_rad).abs() < 1e-12);
        let ac = JetTransportSim::b707_320b().unwrap();
        let w_n = ac.mass_kg * G_SEED000_M_S2;
        let air = air_at(&Environment::seed000().atmosphere, ft_to_m(35_000.0)).unwrap();
        let qbar_pa = 0.5 * air.density_kg_m3 * t.tas_m_s * t.tas_m_s;
        let s_m2 = ac.aircraft.geometry.wing_area_m2;
        let cl = t.lift_n / (qbar_pa * s_m2);
        let thrust_share_n = t.thrust_n * t.alpha_rad.sin();
        println!(
            "C_L = {cl:.4}, W/(q̄S) = {:.4}, thrust share T sin α = {thrust_share_n:.0} N",
            w_n / (qbar_pa * s_m2)
        );
        assert!((cl * qbar_pa * s_m2 + thrust_share_n - w_n).abs() < 1e-7 * w_n);
        assert!(thrust_share_n > 0.0 && thrust_share_n < 0.01 * w_n);
    }

    #[test]
    fn reference_descent_balance_with_gamma() {
        let t = check(TrimRequest::wings_level(
            ft_to_m(20_000.0),
            TrimSpeed::Cas(kt_to_m_s(280.0)),
            -3f64.to_radians(),
        ));
        assert_path_balance(&t, "20,000 ft 280 KCAS −3°");
    }

    /// Issue 9 item 1: an aircraft whose α range is reversed (30° wing incidence puts the stall
    /// α below −10°) made `f64::clamp` panic inside the trim; now the solver refuses the bounds.
    #[test]
    fn regress_issue_9_reversed_alpha_range_is_an_error_not_a_panic() {
        let mut ac = JetTransportSim::b707_320b().unwrap();
        ac.aircraft.aero.lift.incidence_rad = 30f64.to_radians();
        let (lo, hi) = crate::AircraftModel::envelope(&ac).alpha_range_rad();
        assert!(lo > hi, "{lo} {hi}");
        let req = crate::models::cruise_request();
        let err = trim(&ac, &Environment::seed000(), &SimSettings::seed000(), &req).unwrap_err();
        assert!(
            matches!(
                err,
                SimError::Solve(ref e) if matches!(**e, skyward_core::SolveError::InvalidBounds {
                    unknown: "alpha_rad",
                    ..
                })
            ),
            "{err}"
        );
        assert!(err.to_string().contains("bounds of alpha_rad"), "{err}");
    }

    #[test]
    fn kias250_10000ft() {
        check(TrimRequest::wings_level(
            ft_to_m(10_000.0),
            TrimSpeed::Cas(kt_to_m_s(250.0)),
            0.0,
        ));
    }

    #[test]
    fn idle_3deg_descent() {
        let t = check(TrimRequest::wings_level(
            ft_to_m(20_000.0),
            TrimSpeed::Cas(kt_to_m_s(280.0)),
            -3f64.to_radians(),
        ));
        assert!(t.throttle_norm < 0.5);
    }

    #[test]
    fn steep_descent_needs_spoilers() {
        let t = check(TrimRequest::wings_level(
            ft_to_m(20_000.0),
            TrimSpeed::Cas(kt_to_m_s(250.0)),
            -5f64.to_radians(),
        ));
        assert_eq!(t.throttle_norm, 0.0);
        assert!(t.spoiler_rad > 0.0, "{t:?}");
    }

    #[test]
    fn level_turn_30deg_bank() {
        let mut req =
            TrimRequest::wings_level(ft_to_m(10_000.0), TrimSpeed::Cas(kt_to_m_s(250.0)), 0.0);
        req.turn = TrimTurn::Bank(30f64.to_radians());
        let t = check(req);
        let v = t.tas_m_s;
        let coordinated = G_SEED000_M_S2 * 30f64.to_radians().tan() / v;
        assert!(
            (t.turn_rate_rad_s - coordinated).abs() < 0.05 * coordinated,
            "{t:?}"
        );
    }

    #[test]
    fn too_fast_reports_throttle_limit() {
        let ac = JetTransportSim::b707_320b().unwrap();
        let req = TrimRequest::wings_level(ft_to_m(35_000.0), TrimSpeed::Mach(0.95), 0.0);
        let err = trim(&ac, &Environment::seed000(), &SimSettings::seed000(), &req).unwrap_err();
        let text = err.to_string();
        assert!(
            text.contains("throttle at its limit") && text.contains("u̇"),
            "{text}"
        );
        let SimError::Trim(f) = err else {
            panic!("{text}")
        };
        assert_eq!(f.residual, TrimResidual::UDot);
        assert!(f.residual_value < 0.0, "{f:?}");
        assert_eq!(
            f.limited_control.map(|l| (l.control, l.side, l.value)),
            Some((
                TrimControl::Throttle,
                skyward_core::solve::BoundSide::Upper,
                1.0
            ))
        );
    }
}
