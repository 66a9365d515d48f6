//! Performance quantities at a flight point, for each Case (seed 001 §6.2, §6.7–6.10, §10):
//! specific excess power at a load factor, sustained load factor and turn rate, instantaneous
//! turn rate, the 1 g cruise throttle. Each Case-3 quantity carries its optimum nozzle angle and
//! each result the constraint that limits it, by name.

use skyward_aircraft::{PointPerformance, PowerSetting, Thrust};
use skyward_core::solve::bisect::{bisect, newton_refine};
use skyward_core::SolveError;

use crate::case::{Case, Constraint};
use crate::equations::{balance, Balance};
use crate::error::PerfError;
use crate::optimise::{maximise, NozzleBounds, OptimiserSettings, UNCONSTRAINED_NOZZLE_DEG};
use crate::point::FlightPoint;
use crate::G_M_S2;

/// Score of a nozzle angle at which no α balances 1 g (below every 1 + axial/W of a point
/// that flies).
const NO_BALANCE_SCORE: f64 = -1e3;
/// Load-factor root tolerance of the sustained-turn solve.
const LOAD_FACTOR_TOLERANCE: f64 = 1e-12;

/// What every quantity is computed for: the aircraft at a point, power setting and weight.
#[derive(Debug, Clone, Copy)]
pub struct PerfPoint<'a, A: PointPerformance + ?Sized> {
    /// The aircraft.
    pub aircraft: &'a A,
    /// The flight point.
    pub point: FlightPoint,
    /// Power setting (π = 1).
    pub power: PowerSetting,
    /// Weight W, N.
    pub weight_n: f64,
    /// How Case 3 optimises.
    pub optimiser: OptimiserSettings,
}

/// Specific excess power at one load factor (§6.8: P_s = V·V̇/g = V·axial/W).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpecificExcessPower {
    /// P_s, m/s.
    pub ps_m_s: f64,
    /// Nozzle deflection δN used, rad (0 in Cases 1–2; δN* in Case 3).
    pub nozzle_rad: f64,
    /// The force balance there.
    pub balance: Balance,
    /// [`Constraint::ClMax`] when the load factor needs more than C_Lmax,
    /// [`Constraint::LoadFactor`] when it exceeds n_max (P_s is then computed but not
    /// attainable), [`Constraint::Nozzle`] when δN* sits on a bound of the search.
    pub limited_by: Option<Constraint>,
}

/// The maximum sustained load factor and turn rate (§6.9, §6.10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SustainedTurn {
    /// Sustained load factor n; `None` when even level flight (n = 1) cannot be sustained.
    pub load_factor: Option<f64>,
    /// Turn rate χ̇ = g·√(n² − 1)/V, rad/s (0 for n ≤ 1).
    pub turn_rate_rad_s: f64,
    /// Nozzle deflection δN, rad (δN* in Case 3).
    pub nozzle_rad: f64,
    /// What limits n: thrust = drag, C_Lmax, the structural n_max, or the nozzle bound.
    pub limited_by: Constraint,
}

/// The maximum instantaneous turn (§6.8): lift- or structure-limited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstantaneousTurn {
    /// Load factor n.
    pub load_factor: f64,
    /// Turn rate, rad/s.
    pub turn_rate_rad_s: f64,
    /// Nozzle deflection δN, rad (δN* in Case 3).
    pub nozzle_rad: f64,
    /// [`Constraint::ClMax`] or [`Constraint::LoadFactor`].
    pub limited_by: Constraint,
}

/// Level-turn rate χ̇ = g·√(n² − 1)/V, rad/s, at load factor `n` and TAS `tas_m_s` (§6.7; 0 for
/// n ≤ 1).
pub fn turn_rate_rad_s(load_factor: f64, tas_m_s: f64) -> f64 {
    G_M_S2 * (load_factor * load_factor - 1.0).max(0.0).sqrt() / tas_m_s
}

impl<A: PointPerformance + ?Sized> PerfPoint<'_, A> {
    fn thrust(&self) -> Thrust {
        self.aircraft
            .thrust(self.point.mach, self.point.pressure_altitude_m, self.power)
    }

    /// The nozzle search range, rad.
    pub fn nozzle_bounds_rad(&self) -> (f64, f64) {
        let max = match self.optimiser.nozzle {
            NozzleBounds::Unconstrained => UNCONSTRAINED_NOZZLE_DEG.to_radians(),
            NozzleBounds::Hardware => self.aircraft.limits().nozzle_max_rad,
        };
        (-max, max)
    }

    /// The force balance at `load_factor`, `nozzle_rad` in `case`.
    ///
    /// # Errors
    /// As [`balance`].
    pub fn balance(
        &self,
        load_factor: f64,
        nozzle_rad: f64,
        case: Case,
    ) -> Result<Balance, PerfError> {
        balance(
            self.aircraft,
            &self.point,
            self.thrust(),
            self.weight_n,
            load_factor,
            nozzle_rad,
            case,
        )
    }

    /// P_s = V·axial/W at `load_factor` (§6.8), with δN* maximising it in Case 3.
    ///
    /// # Errors
    /// [`PerfError::InvalidLoadFactor`], or a solver's error.
    pub fn specific_excess_power(
        &self,
        load_factor: f64,
        case: Case,
    ) -> Result<SpecificExcessPower, PerfError> {
        let ps = |nozzle_rad: f64| -> Result<f64, PerfError> {
            let b = self.balance(load_factor, nozzle_rad, case)?;
            Ok(self.point.tas_m_s * b.axial_n / self.weight_n)
        };
        let (nozzle_rad, limited_by) = match case {
            Case::Traditional | Case::Complete => (0.0, None),
            Case::Vectored => {
                let (lo, hi) = self.nozzle_bounds_rad();
                let best = maximise(self.optimiser.method, lo, hi, ps)?;
                (best.x_rad, best.at_bound.then_some(Constraint::Nozzle))
            }
        };
        let balance = self.balance(load_factor, nozzle_rad, case)?;
        let limited_by = if balance.cl_aero > self.aircraft.cl_max(self.point.mach) {
            Some(Constraint::ClMax)
        } else if load_factor > self.aircraft.limits().load_factor_max {
            Some(Constraint::LoadFactor)
        } else {
            limited_by
        };
        Ok(SpecificExcessPower {
            ps_m_s: self.point.tas_m_s * balance.axial_n / self.weight_n,
            nozzle_rad,
            balance,
            limited_by,
        })
    }

    /// The sustained load factor at a fixed nozzle angle: the n of axial(n) = 0 on
    /// [1, n_cap], where n_cap is the smaller of n_max and the n at C_Lmax.
    fn sustained_at(
        &self,
        nozzle_rad: f64,
        case: Case,
    ) -> Result<(Option<f64>, Constraint), PerfError> {
        let n_max = self.aircraft.limits().load_factor_max;
        // The n at C_Lmax in closed form (not a solve at n_max, which has no α root where
        // even α = 80° cannot lift n_max, at low q).
        let n_cl = self.load_factor_at_cl_max(nozzle_rad, case)?;
        let (n_cap, cap) = if n_cl < n_max {
            (n_cl, Constraint::ClMax)
        } else {
            (n_max, Constraint::LoadFactor)
        };
        if n_cap <= 0.0 {
            // The nozzle pushes down harder than C_Lmax lifts: no level flight at all.
            return Ok((None, Constraint::ClMax));
        }
        let axial_cap = self.balance(n_cap, nozzle_rad, case)?.axial_n;
        if axial_cap >= 0.0 {
            return Ok((Some(n_cap), cap));
        }
        let axial_1g = if n_cap <= 1.0 {
            -1.0
        } else {
            self.balance(1.0, nozzle_rad, case)?.axial_n
        };
        if axial_1g < 0.0 {
            return Ok((None, Constraint::Thrust));
        }
        // axial(n) = 0 from the secant guess between 1 g and n_cap; the slope is the drag's,
        // −W·dC_D/dC_L (the wing–body C_L grows by W/(q̄S) per g; thrust-angle and canard
        // changes left out).
        let guess = 1.0 + (n_cap - 1.0) * axial_1g / (axial_1g - axial_cap);
        let mach = self.point.mach;
        let h = self.point.pressure_altitude_m;
        let (lower, upper) = ((1.0, axial_1g), (n_cap, axial_cap));
        let root = newton_refine(lower, upper, guess, LOAD_FACTOR_TOLERANCE, |n| {
            let b = self.balance(n, nozzle_rad, case)?;
            let dcl = 1e-6;
            let cd = |cl: f64| self.aircraft.drag_coefficient_at(cl, mach, h);
            let slope = -self.weight_n * (cd(b.cl_wing_body + dcl) - cd(b.cl_wing_body - dcl))
                / (2.0 * dcl);
            Ok::<_, PerfError>((b.axial_n, slope))
        })?;
        Ok((Some(root.x), Constraint::Thrust))
    }

    /// The maximum sustained load factor and turn rate (§6.9; §6.10 in Case 1), with δN*
    /// maximising n in Case 3.
    ///
    /// # Errors
    /// A solver's error.
    pub fn sustained_turn(&self, case: Case) -> Result<SustainedTurn, PerfError> {
        let (nozzle_rad, at_bound) = match case {
            Case::Traditional | Case::Complete => (0.0, false),
            Case::Vectored => {
                let (lo, hi) = self.nozzle_bounds_rad();
                // Where not even 1 g is sustained the score is 1 + axial(1 g)/W < 1, so the
                // search still climbs towards the angles that sustain (a flat 0 would not).
                let best = maximise(self.optimiser.method, lo, hi, |d| {
                    Ok(match self.sustained_at(d, case)?.0 {
                        Some(n) => n,
                        None => match self.balance(1.0, d, case) {
                            Ok(b) => 1.0 + b.axial_n / self.weight_n,
                            // No α lifts 1 g at this angle: the worst candidate.
                            Err(PerfError::Solve(SolveError::NotBracketed { .. })) => {
                                NO_BALANCE_SCORE
                            }
                            Err(e) => return Err(e),
                        },
                    })
                })?;
                (best.x_rad, best.at_bound)
            }
        };
        let (load_factor, mut limited_by) = self.sustained_at(nozzle_rad, case)?;
        if at_bound && limited_by == Constraint::Thrust {
            limited_by = Constraint::Nozzle;
        }
        Ok(SustainedTurn {
            load_factor,
            turn_rate_rad_s: load_factor.map_or(0.0, |n| turn_rate_rad_s(n, self.point.tas_m_s)),
            nozzle_rad,
            limited_by,
        })
    }

    /// The load factor at the aerodynamic C_Lmax with nozzle deflection `nozzle_rad`:
    /// (q̄·S·C_Lmax + F_g·sin(δN + τ + α_max))/W in Cases 2–3, q̄·S·C_Lmax/W in Case 1.
    /// C_Lmax bounds the aerodynamic C_L = C_L,WB + C_L,c (spec §14 item 11): with canard
    /// trim the wing–body carries C_Lmax − L_c/(q̄S); three passes settle α and L_c.
    ///
    /// # Errors
    /// The canard trim's error.
    pub fn load_factor_at_cl_max(&self, nozzle_rad: f64, case: Case) -> Result<f64, PerfError> {
        let mach = self.point.mach;
        let qs = self.point.qbar_pa * self.aircraft.wing_area_m2();
        let cl_max = self.aircraft.cl_max(mach);
        if case == Case::Traditional {
            return Ok(qs * cl_max / self.weight_n);
        }
        let thrust = self.thrust();
        let tau = self.aircraft.thrust_angle_rad();
        let mut alpha = self.aircraft.alpha_rad(cl_max, mach);
        for _ in 0..3 {
            let canard = self.aircraft.canard_trim(
                mach,
                self.point.qbar_pa,
                alpha,
                thrust.gross_n,
                nozzle_rad + tau,
            )?;
            let Some(c) = canard else { break };
            alpha = self.aircraft.alpha_rad(cl_max - c.lift_n / qs, mach);
        }
        let thrust_lift = thrust.gross_n * (nozzle_rad + tau + alpha).sin();
        Ok((qs * cl_max + thrust_lift) / self.weight_n)
    }

    /// The lift-limited load factor (C_Lmax; Cases 2–3 plus the thrust lift F_g sin ε at the
    /// α of C_Lmax), uncapped, and the nozzle angle (Case 3 maximises n over δN).
    ///
    /// # Errors
    /// A solver's error.
    pub fn lift_limited_load_factor(&self, case: Case) -> Result<(f64, f64), PerfError> {
        let n_of = |nozzle_rad: f64| self.load_factor_at_cl_max(nozzle_rad, case);
        let nozzle_rad = match case {
            Case::Traditional | Case::Complete => 0.0,
            Case::Vectored => {
                let (lo, hi) = self.nozzle_bounds_rad();
                maximise(self.optimiser.method, lo, hi, n_of)?.x_rad
            }
        };
        Ok((n_of(nozzle_rad)?, nozzle_rad))
    }

    /// The maximum instantaneous turn (§6.8): the lift-limited load factor
    /// ([`Self::lift_limited_load_factor`]) capped at n_max.
    ///
    /// # Errors
    /// A solver's error.
    pub fn instantaneous_turn(&self, case: Case) -> Result<InstantaneousTurn, PerfError> {
        let (n_lift, nozzle_rad) = self.lift_limited_load_factor(case)?;
        let n_max = self.aircraft.limits().load_factor_max;
        let (load_factor, limited_by) = if n_lift >= n_max {
            (n_max, Constraint::LoadFactor)
        } else {
            (n_lift, Constraint::ClMax)
        };
        Ok(InstantaneousTurn {
            load_factor,
            turn_rate_rad_s: turn_rate_rad_s(load_factor, self.point.tas_m_s),
            nozzle_rad,
            limited_by,
        })
    }

    /// The corner speed at this pressure altitude (§8): the TAS, m/s, where the lift-limited
    /// load factor reaches n_max, found by bisection on Mach over (0, M_max]; `None` when the
    /// lift limit stays below n_max up to M_max.
    ///
    /// # Errors
    /// A solver's or the atmosphere's error.
    pub fn corner_speed_m_s(&self, case: Case) -> Result<Option<f64>, PerfError> {
        let limits = self.aircraft.limits();
        let at_mach = |mach: f64| -> Result<f64, PerfError> {
            let p = PerfPoint {
                point: FlightPoint::new(mach, self.point.pressure_altitude_m)?,
                ..*self
            };
            Ok(p.lift_limited_load_factor(case)?.0 - limits.load_factor_max)
        };
        if at_mach(limits.mach_max)? < 0.0 {
            return Ok(None);
        }
        let root = bisect(1e-3, limits.mach_max, 1e-10, at_mach)?;
        Ok(Some(
            FlightPoint::new(root.x, self.point.pressure_altitude_m)?.tas_m_s,
        ))
    }

    /// The throttle π needed for a sustained level turn at `load_factor` (§6.9, "minimum
    /// throttle"), at military power (π ∈ [0, 1]; spec §8: the afterburner is never throttled).
    /// Case 3 minimises π over δN. `None` when the turn cannot be sustained at π = 1.
    ///
    /// # Errors
    /// A solver's error.
    pub fn throttle_required(
        &self,
        load_factor: f64,
        case: Case,
    ) -> Result<Option<f64>, PerfError> {
        Ok(self
            .throttle_required_with_nozzle(load_factor, case)?
            .map(|(throttle, _)| throttle))
    }

    /// [`Self::throttle_required`] with the nozzle angle, rad, that needs it (0 in Cases 1–2).
    ///
    /// # Errors
    /// A solver's error.
    pub fn throttle_required_with_nozzle(
        &self,
        load_factor: f64,
        case: Case,
    ) -> Result<Option<(f64, f64)>, PerfError> {
        let at_nozzle = |nozzle_rad: f64| -> Result<Option<f64>, PerfError> {
            let full = self.thrust();
            let axial = |throttle: f64| -> Result<(f64, f64), PerfError> {
                let thrust = Thrust {
                    gross_n: throttle * full.gross_n,
                    net_n: throttle * full.net_n,
                };
                let b = balance(
                    self.aircraft,
                    &self.point,
                    thrust,
                    self.weight_n,
                    load_factor,
                    nozzle_rad,
                    case,
                )?;
                // d(axial)/dπ at fixed α and drag (Cases 2–3: F_g cos ε − F_g + F_N).
                let slope = full.gross_n * b.thrust_aoa_rad.cos() - full.gross_n + full.net_n;
                Ok((b.axial_n, slope))
            };
            let axial_full = axial(1.0)?.0;
            if axial_full < 0.0 {
                return Ok(None);
            }
            let axial_idle = axial(0.0)?.0;
            if axial_idle >= 0.0 {
                return Ok(Some(0.0));
            }
            // The axial force is nearly linear in π: its secant root first, then Newton.
            let guess = -axial_idle / (axial_full - axial_idle);
            let root = newton_refine((0.0, axial_idle), (1.0, axial_full), guess, 1e-12, axial)?;
            Ok(Some(root.x))
        };
        match case {
            Case::Traditional | Case::Complete => Ok(at_nozzle(0.0)?.map(|t| (t, 0.0))),
            Case::Vectored => {
                let (lo, hi) = self.nozzle_bounds_rad();
                // Infeasible angles score below every feasible throttle (−π ≥ −1).
                let best = maximise(self.optimiser.method, lo, hi, |d| {
                    Ok(at_nozzle(d)?.map_or(-2.0, |t| -t))
                })?;
                Ok((best.value >= -1.0).then_some((-best.value, best.x_rad)))
            }
        }
    }

    /// The 1 g level-cruise throttle of Case 1 (§6.3): π = D(C_L = W/(q̄S)) / F_N (military
    /// power; the afterburner is never throttled, spec §8). May exceed 1 where the thrust does
    /// not suffice.
    ///
    /// # Errors
    /// A solver's error.
    pub fn cruise_throttle_traditional(&self) -> Result<f64, PerfError> {
        let b = self.balance(1.0, 0.0, Case::Traditional)?;
        Ok(b.drag_n / self.thrust().net_n)
    }
}
