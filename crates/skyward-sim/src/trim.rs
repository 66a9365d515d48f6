//! Steady-state trim (wings level or steady level/climbing turn): simultaneous Newton with a
//! finite-difference Jacobian and a backtracking line search.
//!
//! Unknowns: α, elevator, and one "longitudinal effort" variable — throttle (or, when idle
//! thrust is still too much for the requested path, spoilers), or the flight-path angle γ when
//! the throttle is fixed. For turns also aileron, rudder and the turn rate (given bank) or the
//! bank (given turn rate), with zero sideslip. Residuals: u̇, ẇ, q̇ (and v̇, ṗ, ṙ).

use nalgebra::{SMatrix, SVector, Vector3};
use skyward_core::rotation::EulerAngles;
use skyward_core::units::{m_s_to_kt, m_to_ft};

use crate::environment::Environment;
use crate::error::SimError;
use crate::model::FlightEnvelope;
use crate::models::jet_transport::{Controls, TransportModel};
use crate::rigid_body::MassProperties;
use crate::six_dof::{evaluate, DerivativeContext};
use crate::state::AircraftState;
use crate::step::{air_at, SimSettings};

/// Airspeed of a trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimSpeed {
    /// True airspeed, m/s.
    Tas(f64),
    /// Calibrated airspeed, m/s (per the settings' [`AirspeedLaw`](crate::AirspeedLaw)).
    Cas(f64),
    /// Mach number.
    Mach(f64),
}

/// Lateral condition of a trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimTurn {
    /// Wings level, no rates.
    WingsLevel,
    /// Steady turn at bank φ, rad (positive right); turn rate solved.
    Bank(f64),
    /// Steady turn at turn rate ψ̇, rad/s (positive right); bank solved.
    TurnRate(f64),
}

/// How thrust is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimThrust {
    /// Throttle solved (spoilers if idle is too much); γ given.
    Solve,
    /// Throttle fixed; γ solved so that u̇ = 0 (e.g. a max-thrust climb).
    FixedFindPath {
        /// Throttle τ, 0…1.
        throttle_norm: f64,
    },
    /// Throttle fixed, γ given; u̇ is left free (an accelerating/decelerating start).
    FixedAccelerating {
        /// Throttle τ, 0…1.
        throttle_norm: f64,
    },
}

/// A requested trim point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimRequest {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Airspeed.
    pub speed: TrimSpeed,
    /// Air-relative flight-path angle γ, rad (ignored with [`TrimThrust::FixedFindPath`]).
    pub flight_path_rad: f64,
    /// Heading ψ, rad.
    pub heading_rad: f64,
    /// Lateral condition.
    pub turn: TrimTurn,
    /// Thrust handling.
    pub thrust: TrimThrust,
    /// Flap, rad.
    pub flap_rad: f64,
    /// Gear down.
    pub gear_down: bool,
}

impl TrimRequest {
    /// Wings-level trim at `altitude_m`, `speed`, flight path `flight_path_rad`, heading north.
    pub fn wings_level(altitude_m: f64, speed: TrimSpeed, flight_path_rad: f64) -> Self {
        Self {
            altitude_m,
            speed,
            flight_path_rad,
            heading_rad: 0.0,
            turn: TrimTurn::WingsLevel,
            thrust: TrimThrust::Solve,
            flap_rad: 0.0,
            gear_down: false,
        }
    }
}

/// A trimmed flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimResult {
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Pitch attitude θ, rad.
    pub theta_rad: f64,
    /// Bank φ, rad.
    pub roll_rad: f64,
    /// Flight-path angle γ, rad.
    pub flight_path_rad: f64,
    /// Turn rate ψ̇, rad/s.
    pub turn_rate_rad_s: f64,
    /// Elevator, rad.
    pub elevator_rad: f64,
    /// Throttle τ.
    pub throttle_norm: f64,
    /// Spoiler, rad.
    pub spoiler_rad: f64,
    /// Thrust, N.
    pub thrust_n: f64,
    /// Drag, N.
    pub drag_n: f64,
    /// Lift, N.
    pub lift_n: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    /// Mach.
    pub mach: f64,
    /// Residual body accelerations (u̇, v̇, ẇ) in g (u̇ is the free acceleration for
    /// [`TrimThrust::FixedAccelerating`]).
    pub residual_g: [f64; 3],
    /// Residual angular accelerations (ṗ, q̇, ṙ), rad/s².
    pub residual_rad_s2: [f64; 3],
    /// Whether every enforced residual is below the tolerance.
    pub converged: bool,
    /// Newton iterations used.
    pub iterations: usize,
    /// The trimmed state (position at the origin, altitude as requested).
    pub state: AircraftState,
    /// The trimmed controls.
    pub controls: Controls,
}

/// Why a trim failed: the residual that could not be zeroed and the control at its limit.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimFailure {
    /// Name of the largest remaining residual ("u̇", "ẇ", "q̇", …).
    pub residual: &'static str,
    /// Its value (m/s² or rad/s²).
    pub residual_value: f64,
    /// Its unit.
    pub residual_unit: &'static str,
    /// The control that sits at a limit, if any: (name, value, limit description).
    pub limited_control: Option<(&'static str, f64, &'static str)>,
    /// Requested condition, for the message: altitude ft, Mach, flight path deg.
    pub altitude_ft: f64,
    /// Mach of the request.
    pub mach: f64,
    /// TAS of the request, kt.
    pub tas_kt: f64,
    /// Flight path of the request, deg.
    pub flight_path_deg: f64,
}

impl core::fmt::Display for TrimFailure {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "cannot trim: ")?;
        if let Some((name, value, what)) = self.limited_control {
            write!(f, "{name} at its limit {value:.3} ({what}) and ")?;
        }
        write!(
            f,
            "{} residual {:.3} {} remains; the aircraft cannot hold {:.1}° flight path at Mach {:.2} ({:.0} KTAS) and {:.0} ft",
            self.residual, self.residual_value, self.residual_unit, self.flight_path_deg, self.mach, self.tas_kt, self.altitude_ft
        )
    }
}

impl std::error::Error for TrimFailure {}

/// Residual tolerance: 1e-9 g on forces, 1e-9 rad/s² on moments.
const TOLERANCE: f64 = 1e-9;
const MAX_ITERATIONS: usize = 60;

#[derive(Clone, Copy, PartialEq)]
enum Effort {
    Throttle,
    Spoiler,
    FlightPath,
    None,
}

struct Problem<'a, M: TransportModel> {
    ctx: DerivativeContext<'a, M>,
    req: &'a TrimRequest,
    tas_m_s: f64,
    effort: Effort,
    fixed_throttle: f64,
    spoiler_max_rad: f64,
    lateral: bool,
    g: f64,
}

/// Unknown vector: [α, δe, effort, δa, δr, turn].
type X = SVector<f64, 6>;

impl<M: TransportModel> Problem<'_, M> {
    fn bounds(&self) -> ([f64; 6], [f64; 6]) {
        let l = self.ctx.model.control_limits();
        let (amin, amax) = self.ctx.model.envelope().alpha_range_rad();
        let (elo, ehi) = match self.effort {
            Effort::Throttle => (0.0, 1.0),
            Effort::Spoiler => (0.0, self.spoiler_max_rad),
            Effort::FlightPath => (-0.5, 0.5),
            Effort::None => (0.0, 0.0),
        };
        let (tlo, thi) = match self.req.turn {
            TrimTurn::Bank(_) => (-1.0, 1.0),
            _ => (-1.4, 1.4),
        };
        (
            [
                amin,
                l.elevator_min_rad,
                elo,
                -l.aileron_max_rad,
                -l.rudder_max_rad,
                tlo,
            ],
            [
                amax,
                l.elevator_max_rad,
                ehi,
                l.aileron_max_rad,
                l.rudder_max_rad,
                thi,
            ],
        )
    }

    /// Builds state and controls from the unknowns.
    fn build(&self, x: &X) -> (AircraftState, Controls, f64, f64, f64) {
        let alpha = x[0];
        let gamma = if self.effort == Effort::FlightPath {
            x[2]
        } else {
            self.req.flight_path_rad
        };
        let (phi, psi_dot) = match self.req.turn {
            TrimTurn::WingsLevel => (0.0, 0.0),
            TrimTurn::Bank(phi) => (phi, x[5]),
            TrimTurn::TurnRate(rate) => (x[5], rate),
        };
        // sin γ = cos α sin θ − sin α cos φ cos θ (β = 0) → θ.
        let (a, b) = (alpha.cos(), alpha.sin() * phi.cos());
        let r = a.hypot(b);
        let theta = b.atan2(a) + (gamma.sin() / r).clamp(-1.0, 1.0).asin();
        let omega = Vector3::new(
            -theta.sin(),
            phi.sin() * theta.cos(),
            phi.cos() * theta.cos(),
        ) * psi_dot;
        let v = self.tas_m_s;
        let state = AircraftState::from_euler(
            Vector3::new(0.0, 0.0, -self.req.altitude_m),
            Vector3::new(v * alpha.cos(), 0.0, v * alpha.sin()),
            omega,
            &EulerAngles::new(phi, theta, self.req.heading_rad),
        );
        let controls = Controls {
            elevator_rad: x[1],
            aileron_rad: x[3],
            rudder_rad: x[4],
            throttle_norm: match self.effort {
                Effort::Throttle => x[2],
                Effort::Spoiler => 0.0,
                _ => self.fixed_throttle,
            },
            spoiler_rad: if self.effort == Effort::Spoiler {
                x[2]
            } else {
                0.0
            },
            flap_rad: self.req.flap_rad,
            gear_down: self.req.gear_down,
        };
        (state, controls, theta, phi, psi_dot)
    }

    /// Scaled residuals [u̇/g, ẇ/g, q̇, v̇/g, ṗ, ṙ]; u̇ dropped (0) for FixedAccelerating.
    fn residual(&self, x: &X) -> Result<X, SimError> {
        let (state, controls, ..) = self.build(x);
        let e = evaluate(&self.ctx, &state, &controls, 0.0)?;
        let a = e.derivative.accel_body_m_s2 / self.g;
        let w = e.derivative.omega_dot_body_rad_s2;
        let udot = if self.effort == Effort::None {
            0.0
        } else {
            a.x
        };
        Ok(if self.lateral {
            X::new(udot, a.z, w.y, a.y, w.x, w.z)
        } else {
            X::new(udot, a.z, w.y, 0.0, 0.0, 0.0)
        })
    }

    fn n(&self) -> usize {
        if self.lateral {
            6
        } else {
            3
        }
    }

    fn solve(&self, mut x: X) -> Result<(X, X, usize), SimError> {
        let (lo, hi) = self.bounds();
        let n = self.n();
        let clamp = |x: &mut X| {
            for i in 0..6 {
                x[i] = x[i].clamp(lo[i], hi[i]);
            }
        };
        clamp(&mut x);
        let mut r = self.residual(&x)?;
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS && r.amax() > TOLERANCE {
            iterations += 1;
            let mut jac = SMatrix::<f64, 6, 6>::identity();
            for j in 0..n {
                let h = 1e-7 * (1.0 + x[j].abs());
                let mut xp = x;
                xp[j] += h;
                let mut xm = x;
                xm[j] -= h;
                let col = (self.residual(&xp)? - self.residual(&xm)?) / (2.0 * h);
                for i in 0..n {
                    jac[(i, j)] = col[i];
                }
            }
            if self.effort == Effort::None {
                // u̇ is not enforced and the effort is absent: keep the system square.
                jac[(0, 2)] = 1.0;
            }
            let Some(dx) = jac.lu().solve(&(-r)) else {
                break;
            };
            let mut lambda = 1.0;
            let mut improved = false;
            for _ in 0..30 {
                let mut xn = x + dx * lambda;
                clamp(&mut xn);
                if let Ok(rn) = self.residual(&xn) {
                    if rn.norm() < r.norm() {
                        x = xn;
                        r = rn;
                        improved = true;
                        break;
                    }
                }
                lambda *= 0.5;
            }
            if !improved {
                break;
            }
        }
        Ok((x, r, iterations))
    }
}

/// Trims `model` at the requested condition (see the module docs).
///
/// # Errors
/// [`SimError::Trim`] naming the residual that remains and the control at its limit (its
/// Display is a sentence such as "cannot trim: throttle at its limit 1.000 (max thrust) and u̇
/// residual −0.31 m/s² remains; …"); atmosphere errors for altitudes out of range.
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
    let x0 = X::new(
        0.04,
        0.0,
        match effort {
            Effort::Throttle => 0.6,
            Effort::FlightPath => 0.0,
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
    let (mut x, mut r, mut iterations) = problem.solve(x0)?;
    // Idle still too much thrust (u̇ > 0 at τ = 0): switch to spoilers.
    if effort == Effort::Throttle && r.amax() > TOLERANCE && x[2] <= 1e-6 && r[0] > 0.0 {
        problem.effort = Effort::Spoiler;
        let mut xs = x;
        xs[2] = 0.5 * problem.spoiler_max_rad;
        let (x2, r2, it2) = problem.solve(xs)?;
        x = x2;
        r = r2;
        iterations += it2;
    }
    let converged = r.amax() <= TOLERANCE * 10.0;
    let (state, controls, theta, phi, psi_dot) = problem.build(&x);
    let e = evaluate(&problem.ctx, &state, &controls, 0.0)?;
    let g = env.gravity_m_s2;
    if !converged {
        let names = ["u̇", "ẇ", "q̇", "v̇", "ṗ", "ṙ"];
        let units = ["m/s²", "m/s²", "rad/s²", "m/s²", "rad/s²", "rad/s²"];
        let imax = r.iamax();
        let scale = if matches!(imax, 0 | 1 | 3) { g } else { 1.0 };
        let (lo, hi) = problem.bounds();
        let ctrl_names = [
            "angle of attack",
            "elevator",
            "",
            "aileron",
            "rudder",
            "turn",
        ];
        let mut limited = None;
        for i in 0..problem.n() {
            let at_lo = (x[i] - lo[i]).abs() < 1e-9;
            let at_hi = (x[i] - hi[i]).abs() < 1e-9;
            if at_lo || at_hi {
                let (name, what) = match (i, problem.effort) {
                    (2, Effort::Throttle) => {
                        ("throttle", if at_hi { "max thrust" } else { "idle" })
                    }
                    (2, Effort::Spoiler) => (
                        "spoiler",
                        if at_hi {
                            "blow-down limit, rad"
                        } else {
                            "retracted"
                        },
                    ),
                    (2, Effort::FlightPath) => ("flight path", "rad"),
                    _ => (
                        ctrl_names[i],
                        if at_hi {
                            "upper limit, rad"
                        } else {
                            "lower limit, rad"
                        },
                    ),
                };
                limited = Some((name, x[i], what));
                break;
            }
        }
        return Err(SimError::Trim(Box::new(TrimFailure {
            residual: names[imax],
            residual_value: r[imax] * scale,
            residual_unit: units[imax],
            limited_control: limited,
            altitude_ft: m_to_ft(req.altitude_m),
            mach,
            tas_kt: m_s_to_kt(tas_m_s),
            flight_path_deg: req.flight_path_rad.to_degrees(),
        })));
    }
    let a = e.derivative.accel_body_m_s2 / g;
    let w = e.derivative.omega_dot_body_rad_s2;
    let gamma = if problem.effort == Effort::FlightPath {
        x[2]
    } else {
        req.flight_path_rad
    };
    Ok(TrimResult {
        alpha_rad: x[0],
        theta_rad: theta,
        roll_rad: phi,
        flight_path_rad: gamma,
        turn_rate_rad_s: psi_dot,
        elevator_rad: controls.elevator_rad,
        throttle_norm: controls.throttle_norm,
        spoiler_rad: controls.spoiler_rad,
        thrust_n: e.loads.thrust_force_body_n.x,
        drag_n: e.loads.drag_n,
        lift_n: e.loads.lift_n,
        tas_m_s,
        mach,
        residual_g: [a.x, a.y, a.z],
        residual_rad_s2: [w.x, w.y, w.z],
        converged,
        iterations,
        state,
        controls,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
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
        let t = check(TrimRequest::wings_level(
            ft_to_m(35_000.0),
            TrimSpeed::Mach(0.78),
            0.0,
        ));
        assert!(t.alpha_rad.to_degrees() > 0.0 && t.alpha_rad.to_degrees() < 8.0);
        assert!(t.throttle_norm > 0.3 && t.throttle_norm < 1.0);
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
        let coordinated = 9.81456 * 30f64.to_radians().tan() / v;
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
    }
}
