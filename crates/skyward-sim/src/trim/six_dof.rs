//! The 6-DOF trim as a bounded root-finding problem: which unknowns are solved, their bounds,
//! the state and controls built from them, and the residuals.
//!
//! Slots (always in this order): unknowns `[α, δe, effort, δa, δr, turn]`, residuals
//! `[u̇/g, ẇ/g, q̇, v̇/g, ṗ, ṙ]` (linear accelerations in g, angular in rad/s²). The effort is
//! the throttle, the spoiler or γ; "turn" is the turn rate (bank given) or the bank (turn
//! rate given). Wings level solves the first three; a turn all six; a fixed throttle with a
//! free u̇ drops the effort and u̇. The solver sees only the active slots, packed
//! ([`skyward_core::solve::newton_bounded`]).

use nalgebra::{Const, DimMin, SVector, Vector3};
use skyward_core::rotation::EulerAngles;
use skyward_core::solve::newton_bounded::{self, NewtonSettings};
use skyward_core::solve::Unknown;

use super::failure::{LimitedControl, TrimControl};
use super::request::{TrimRequest, TrimTurn};
use crate::error::SimError;
use crate::model::FlightEnvelope;
use crate::models::jet_transport::{Controls, TransportModel};
use crate::six_dof::{evaluate, DerivativeContext};
use crate::state::AircraftState;

/// Residual tolerance: 1e-9 g on forces, 1e-9 rad/s² on moments.
pub(super) const TOLERANCE: f64 = 1e-9;
const SETTINGS: NewtonSettings = NewtonSettings::new(TOLERANCE, 60);
/// An unknown within this of a bound (in its unit) counts as "at its limit".
const AT_BOUND_EPS: f64 = 1e-9;

/// The longitudinal effort variable (slot 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Effort {
    /// Throttle τ, 0…1.
    Throttle,
    /// Spoiler, rad (idle thrust still too much).
    Spoiler,
    /// γ, rad (throttle fixed).
    FlightPath,
    /// None: throttle fixed, γ given, u̇ free.
    None,
}

/// Every unknown, in slot order `[α, δe, effort, δa, δr, turn]`.
pub(super) type Slots = SVector<f64, 6>;

/// State and controls built from the unknowns, with the attitude that goes with them.
pub(super) struct Built {
    pub state: AircraftState,
    pub controls: Controls,
    /// Pitch θ, rad.
    pub theta_rad: f64,
    /// Bank φ, rad.
    pub roll_rad: f64,
    /// Turn rate ψ̇, rad/s.
    pub turn_rate_rad_s: f64,
}

/// The outcome of one solve.
pub(super) struct Solved {
    /// Unknowns, every slot (inactive ones as started).
    pub x: Slots,
    /// Scaled residuals, every slot (0 where not enforced).
    pub residual: Slots,
    /// Newton iterations.
    pub iterations: usize,
    /// The first active unknown at a bound.
    pub limited: Option<LimitedControl>,
}

pub(super) struct Problem<'a, M: TransportModel> {
    pub ctx: DerivativeContext<'a, M>,
    pub req: &'a TrimRequest,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
    pub effort: Effort,
    /// Throttle τ when it is not solved.
    pub fixed_throttle: f64,
    /// Spoiler blow-down limit at the trim CAS, rad.
    pub spoiler_max_rad: f64,
    /// Whether the lateral slots are solved (a turn).
    pub lateral: bool,
    /// Gravity, m/s² (the residual scale).
    pub g: f64,
}

impl<M: TransportModel> Problem<'_, M> {
    /// Every unknown with its name and bounds (unchecked here: the solver checks them).
    fn unknowns(&self) -> [Unknown; 6] {
        let l = self.ctx.model.control_limits();
        let (amin, amax) = self.ctx.model.envelope().alpha_range_rad();
        let effort = match self.effort {
            Effort::Throttle => Unknown::new("throttle_norm", 0.0, 1.0),
            Effort::Spoiler => Unknown::new("spoiler_rad", 0.0, self.spoiler_max_rad),
            Effort::FlightPath => Unknown::new("flight_path_rad", -0.5, 0.5),
            Effort::None => Unknown::new("none", 0.0, 0.0),
        };
        let turn = match self.req.turn {
            TrimTurn::Bank(_) => Unknown::new("turn_rate_rad_s", -1.0, 1.0),
            TrimTurn::TurnRate(_) => Unknown::new("roll_rad", -1.4, 1.4),
            TrimTurn::WingsLevel => Unknown::new("turn", -1.4, 1.4),
        };
        [
            Unknown::new("alpha_rad", amin, amax),
            Unknown::new("elevator_rad", l.elevator_min_rad, l.elevator_max_rad),
            effort,
            Unknown::new("aileron_rad", -l.aileron_max_rad, l.aileron_max_rad),
            Unknown::new("rudder_rad", -l.rudder_max_rad, l.rudder_max_rad),
            turn,
        ]
    }

    /// The control in `slot`, for the diagnosis.
    fn control(&self, slot: usize) -> TrimControl {
        match slot {
            0 => TrimControl::AngleOfAttack,
            1 => TrimControl::Elevator,
            2 => match self.effort {
                Effort::Spoiler => TrimControl::Spoiler,
                Effort::FlightPath => TrimControl::FlightPath,
                // Effort::None never solves slot 2.
                Effort::Throttle | Effort::None => TrimControl::Throttle,
            },
            3 => TrimControl::Aileron,
            4 => TrimControl::Rudder,
            _ => TrimControl::Turn,
        }
    }

    /// Flight-path angle γ of the unknowns, rad.
    pub fn flight_path_rad(&self, x: &Slots) -> f64 {
        if self.effort == Effort::FlightPath {
            x[2]
        } else {
            self.req.flight_path_rad
        }
    }

    /// Builds state and controls from the unknowns.
    pub fn build(&self, x: &Slots) -> Built {
        let alpha = x[0];
        let gamma = self.flight_path_rad(x);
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
        Built {
            state,
            controls,
            theta_rad: theta,
            roll_rad: phi,
            turn_rate_rad_s: psi_dot,
        }
    }

    /// Scaled residuals in slot order; 0 where not enforced.
    fn residual(&self, x: &Slots) -> Result<Slots, SimError> {
        let b = self.build(x);
        let e = evaluate(&self.ctx, &b.state, &b.controls, 0.0)?;
        let a = e.derivative.accel_body_m_s2 / self.g;
        let w = e.derivative.omega_dot_body_rad_s2;
        let udot = if self.effort == Effort::None {
            0.0
        } else {
            a.x
        };
        Ok(if self.lateral {
            Slots::new(udot, a.z, w.y, a.y, w.x, w.z)
        } else {
            Slots::new(udot, a.z, w.y, 0.0, 0.0, 0.0)
        })
    }

    /// Solves the active slots from `x0` (inactive slots keep their `x0` values).
    ///
    /// # Errors
    /// [`SimError::Solve`] for bounds that are not finite or reversed (e.g. an α range with
    /// min > max from an aircraft file); any error of the derivative at the start point.
    pub fn solve(&self, x0: Slots) -> Result<Solved, SimError> {
        match (self.lateral, self.effort == Effort::None) {
            (false, false) => self.solve_packed([0, 1, 2], [0, 1, 2], x0),
            (true, false) => self.solve_packed([0, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5], x0),
            (false, true) => self.solve_packed([0, 1], [1, 2], x0),
            (true, true) => self.solve_packed([0, 1, 3, 4, 5], [1, 2, 3, 4, 5], x0),
        }
    }

    fn solve_packed<const N: usize>(
        &self,
        unknown_slots: [usize; N],
        residual_slots: [usize; N],
        x0: Slots,
    ) -> Result<Solved, SimError>
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        let all = self.unknowns();
        let unknowns: [Unknown; N] = core::array::from_fn(|k| all[unknown_slots[k]]);
        let unpack = |x: &SVector<f64, N>| {
            let mut full = x0;
            for (k, &slot) in unknown_slots.iter().enumerate() {
                full[slot] = x[k];
            }
            full
        };
        let start = SVector::<f64, N>::from_fn(|k, _| x0[unknown_slots[k]]);
        let s = newton_bounded::solve(&unknowns, start, &SETTINGS, |x| {
            let r = self.residual(&unpack(x))?;
            Ok::<_, SimError>(SVector::<f64, N>::from_fn(|k, _| r[residual_slots[k]]))
        })?;
        let mut residual = Slots::zeros();
        for (k, &slot) in residual_slots.iter().enumerate() {
            residual[slot] = s.residual[k];
        }
        let limited = s.at_bound(&unknowns, AT_BOUND_EPS).map(|b| LimitedControl {
            control: self.control(unknown_slots[b.index]),
            side: b.side,
            value: b.value,
        });
        Ok(Solved {
            x: unpack(&s.x),
            residual,
            iterations: s.iterations,
            limited,
        })
    }
}
