//! Fixed-step ODE integrators behind one trait ([`FixedStep`]), over any [`OdeState`].
//!
//! * [`Euler`] — explicit Euler, 1st order.
//! * [`AdamsBashforth2`] — classical 2nd-order Adams–Bashforth on the whole state (the seed's
//!   "trapezoidal" rule, seed 000 eq A-1-1, spec nav4d-707 §3.9, applied to every component).
//! * [`RungeKutta4`] — classical 4th-order Runge–Kutta (the default).
//!
//! The state need not be a vector: a struct with named fields (a 6-DOF state with a quaternion)
//! implements [`OdeState`] with its own derivative type, and the integrators run on it directly
//! (no packing into an array and out again). The derivative closure is called at every stage
//! with `(t_s, &x)` and may fail; the error is passed through unchanged and the integrator's
//! history is left as before the failed step. No method allocates (states are moved or cloned;
//! `Clone` of `f64`/`SVector`/a struct of them is a copy).

use nalgebra::{Quaternion, SVector};

/// A state that fixed-step integrators can advance: `self + h·dx` for a time derivative `dx`.
///
/// `dx` is in state units per second and `h` a time step in seconds. For vectors the
/// derivative has the state's own type; for a struct state it is a struct of rates (a
/// velocity for a position, a quaternion rate for a quaternion).
pub trait OdeState: Clone {
    /// The time derivative of the state (state units per second).
    type Derivative: Clone;
    /// Returns `self + h·dx`, component by component as `x + dx·h` (one rounding per product
    /// and per sum, so integrators written on it do the same operations on every form).
    fn add_scaled(&self, dx: &Self::Derivative, h: f64) -> Self;
}

impl OdeState for f64 {
    type Derivative = f64;
    #[inline]
    fn add_scaled(&self, dx: &Self, h: f64) -> Self {
        self + h * dx
    }
}

impl<const N: usize> OdeState for SVector<f64, N> {
    type Derivative = Self;
    #[inline]
    fn add_scaled(&self, dx: &Self, h: f64) -> Self {
        self + dx * h
    }
}

/// Component-wise; the result is not renormalised (see [`crate::quaternion::renormalize`]).
impl OdeState for Quaternion<f64> {
    type Derivative = Self;
    #[inline]
    fn add_scaled(&self, dx: &Self, h: f64) -> Self {
        self + dx * h
    }
}

/// A fixed-step integrator for states of type `S`.
pub trait FixedStep<S: OdeState> {
    /// Advance x (at time t_s) by dt_s using derivative f(t, x) -> Result<dx, E>.
    ///
    /// `t_s`, `dt_s` in seconds; `f` returns the time derivative of the state at `(t, x)`.
    /// Returns the state at `t_s + dt_s`, or the first error `f` returned.
    fn step<E, F: FnMut(f64, &S) -> Result<S::Derivative, E>>(
        &mut self,
        f: F,
        t_s: f64,
        x: &S,
        dt_s: f64,
    ) -> Result<S, E>;

    /// Forget any history (multistep methods), e.g. after a discontinuity.
    fn reset(&mut self);
}

/// Explicit Euler: `x_{n+1} = x_n + Δt·f(t_n, x_n)`. First order; one evaluation per step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Euler;

impl<S: OdeState> FixedStep<S> for Euler {
    #[inline]
    fn step<E, F: FnMut(f64, &S) -> Result<S::Derivative, E>>(
        &mut self,
        mut f: F,
        t_s: f64,
        x: &S,
        dt_s: f64,
    ) -> Result<S, E> {
        let dx = f(t_s, x)?;
        Ok(x.add_scaled(&dx, dt_s))
    }

    fn reset(&mut self) {}
}

/// Second-order Adams–Bashforth, the seed's "trapezoidal rule" (seed 000 eq A-1-1,
/// spec nav4d-707 §3.9):
///
/// ```text
/// x_{n+1} = x_n + Δt·(3/2·ẋ_n − 1/2·ẋ_{n−1})
/// ```
///
/// One derivative evaluation per step; it stores ẋ_n for the next step, so it assumes a
/// constant `dt_s` (call [`FixedStep::reset`] after changing the step or after a
/// discontinuity).
///
/// **Start-up (design choice, spec §3.9 and errata):** the first step after construction or
/// `reset` uses ẋ_{−1} = ẋ_0, i.e. it is an Euler step. The seed's listing instead starts the
/// stored derivative at 0 (first step `x_1 = x_0 + 1.5·Δt·ẋ_0`); that is not reproduced.
#[doc(alias = "trapezoidal")]
#[derive(Clone)]
pub struct AdamsBashforth2<S: OdeState> {
    previous_derivative: Option<S::Derivative>,
}

impl<S: OdeState> AdamsBashforth2<S> {
    /// A new integrator with no history.
    pub const fn new() -> Self {
        Self {
            previous_derivative: None,
        }
    }

    /// The stored derivative ẋ_{n−1} of the previous step, if any.
    pub fn previous_derivative(&self) -> Option<&S::Derivative> {
        self.previous_derivative.as_ref()
    }
}

// By hand: a derive would bound `S`, not the stored `S::Derivative`.
impl<S: OdeState> core::fmt::Debug for AdamsBashforth2<S>
where
    S::Derivative: core::fmt::Debug,
{
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("AdamsBashforth2")
            .field("previous_derivative", &self.previous_derivative)
            .finish()
    }
}

impl<S: OdeState> PartialEq for AdamsBashforth2<S>
where
    S::Derivative: PartialEq,
{
    fn eq(&self, other: &Self) -> bool {
        self.previous_derivative == other.previous_derivative
    }
}

impl<S: OdeState> Default for AdamsBashforth2<S> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: OdeState> FixedStep<S> for AdamsBashforth2<S> {
    fn step<E, F: FnMut(f64, &S) -> Result<S::Derivative, E>>(
        &mut self,
        mut f: F,
        t_s: f64,
        x: &S,
        dt_s: f64,
    ) -> Result<S, E> {
        let dx = f(t_s, x)?;
        let next = match &self.previous_derivative {
            Some(prev) => x.add_scaled(&dx, 1.5 * dt_s).add_scaled(prev, -0.5 * dt_s),
            None => x.add_scaled(&dx, dt_s),
        };
        self.previous_derivative = Some(dx);
        Ok(next)
    }

    fn reset(&mut self) {
        self.previous_derivative = None;
    }
}

/// Classical fourth-order Runge–Kutta; four derivative evaluations per step, no history.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RungeKutta4;

impl<S: OdeState> FixedStep<S> for RungeKutta4 {
    #[inline]
    fn step<E, F: FnMut(f64, &S) -> Result<S::Derivative, E>>(
        &mut self,
        mut f: F,
        t_s: f64,
        x: &S,
        dt_s: f64,
    ) -> Result<S, E> {
        // Stage s evaluates at x + a_s·k_(s−1), t + a_s, and adds w_s·k_s to the running sum,
        // which forms x + h/6·k1 + h/3·k2 + h/3·k3 + h/6·k4 left to right (the textbook
        // `x.add_scaled(k1, h6).add_scaled(k2, 2·h6)…`, so the same values). One loop, not four
        // written-out stages: with the derivative inlined, one copy of its code serves all four
        // stages, and each k_s is dropped as soon as it is added.
        let h2 = 0.5 * dt_s;
        let h6 = dt_s / 6.0;
        let a = [0.0, h2, h2, dt_s];
        let w = [h6, 2.0 * h6, 2.0 * h6, h6];
        let mut stage_x = x.clone();
        let mut sum = x.clone();
        for s in 0..4 {
            let k = f(t_s + a[s], &stage_x)?;
            sum = sum.add_scaled(&k, w[s]);
            if s < 3 {
                stage_x = x.add_scaled(&k, a[s + 1]);
            }
        }
        Ok(sum)
    }

    fn reset(&mut self) {}
}

/// Choice of integrator, e.g. from a scenario file (`"euler"`, `"ab2"`, `"rk4"`).
#[derive(serde::Deserialize, serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum IntegratorKind {
    /// Explicit Euler ([`Euler`]).
    Euler,
    /// Second-order Adams–Bashforth on the whole state ([`AdamsBashforth2`]; the form of the
    /// seed's eq A-1-1, which skyward-sim's seed scheme applies to rates and velocities only).
    Ab2,
    /// Classical Runge–Kutta 4 ([`RungeKutta4`]).
    #[default]
    Rk4,
}

/// An integrator chosen at run time from an [`IntegratorKind`].
#[derive(Clone)]
pub enum Integrator<S: OdeState> {
    /// Explicit Euler.
    Euler(Euler),
    /// Second-order Adams–Bashforth (seed 000 eq A-1-1).
    Ab2(AdamsBashforth2<S>),
    /// Classical Runge–Kutta 4.
    Rk4(RungeKutta4),
}

impl<S: OdeState> Integrator<S> {
    /// A fresh integrator (no history) of the given kind.
    pub const fn new(kind: IntegratorKind) -> Self {
        match kind {
            IntegratorKind::Euler => Self::Euler(Euler),
            IntegratorKind::Ab2 => Self::Ab2(AdamsBashforth2::new()),
            IntegratorKind::Rk4 => Self::Rk4(RungeKutta4),
        }
    }

    /// The kind of this integrator.
    pub const fn kind(&self) -> IntegratorKind {
        match self {
            Self::Euler(_) => IntegratorKind::Euler,
            Self::Ab2(_) => IntegratorKind::Ab2,
            Self::Rk4(_) => IntegratorKind::Rk4,
        }
    }
}

impl<S: OdeState> core::fmt::Debug for Integrator<S>
where
    S::Derivative: core::fmt::Debug,
{
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Euler(i) => f.debug_tuple("Euler").field(i).finish(),
            Self::Ab2(i) => f.debug_tuple("Ab2").field(i).finish(),
            Self::Rk4(i) => f.debug_tuple("Rk4").field(i).finish(),
        }
    }
}

impl<S: OdeState> PartialEq for Integrator<S>
where
    S::Derivative: PartialEq,
{
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Self::Euler(_), Self::Euler(_)) | (Self::Rk4(_), Self::Rk4(_)) => true,
            (Self::Ab2(a), Self::Ab2(b)) => a == b,
            _ => false,
        }
    }
}

impl<S: OdeState> Default for Integrator<S> {
    fn default() -> Self {
        Self::new(IntegratorKind::default())
    }
}

impl<S: OdeState> FixedStep<S> for Integrator<S> {
    #[inline]
    fn step<E, F: FnMut(f64, &S) -> Result<S::Derivative, E>>(
        &mut self,
        f: F,
        t_s: f64,
        x: &S,
        dt_s: f64,
    ) -> Result<S, E> {
        match self {
            Self::Euler(i) => i.step(f, t_s, x, dt_s),
            Self::Ab2(i) => i.step(f, t_s, x, dt_s),
            Self::Rk4(i) => i.step(f, t_s, x, dt_s),
        }
    }

    fn reset(&mut self) {
        match self {
            Self::Euler(i) => FixedStep::<S>::reset(i),
            Self::Ab2(i) => i.reset(),
            Self::Rk4(i) => FixedStep::<S>::reset(i),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::convert::Infallible;

    fn decay(_t: f64, x: &f64) -> Result<f64, Infallible> {
        Ok(-x)
    }

    #[test]
    fn one_step_hand_values_for_x_dot_minus_x() {
        // x0 = 1, h = 0.1: Euler 0.9; RK4 = 1 − h + h²/2 − h³/6 + h⁴/24.
        let h = 0.1;
        assert_eq!(Euler.step(decay, 0.0, &1.0, h).unwrap(), 0.9);
        let rk = RungeKutta4.step(decay, 0.0, &1.0, h).unwrap();
        let series: f64 = 1.0 - h + h * h / 2.0 - h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!((rk - series).abs() < 1e-15);
    }

    #[test]
    fn ab2_first_step_is_euler_then_uses_history() {
        let mut ab2 = AdamsBashforth2::<f64>::new();
        let x1 = ab2.step(decay, 0.0, &1.0, 0.1).unwrap();
        assert_eq!(x1, 0.9);
        assert_eq!(ab2.previous_derivative(), Some(&-1.0));
        // x2 = 0.9 + 0.1·(1.5·(−0.9) − 0.5·(−1)) = 0.9 − 0.085 = 0.815
        let x2 = ab2.step(decay, 0.1, &x1, 0.1).unwrap();
        assert!((x2 - 0.815).abs() < 1e-15);
        ab2.reset();
        assert_eq!(ab2.previous_derivative(), None);
    }

    #[test]
    fn errors_pass_through_and_keep_history() {
        let mut ab2 = Integrator::<f64>::new(IntegratorKind::Ab2);
        ab2.step(decay, 0.0, &1.0, 0.1).unwrap();
        let failed = ab2.step(|_, _| Err("stage failed"), 0.1, &0.9, 0.1);
        assert_eq!(failed, Err("stage failed"));
        let Integrator::Ab2(inner) = &ab2 else {
            unreachable!()
        };
        assert_eq!(inner.previous_derivative(), Some(&-1.0));
    }

    #[test]
    fn kind_round_trip_and_default() {
        for kind in [
            IntegratorKind::Euler,
            IntegratorKind::Ab2,
            IntegratorKind::Rk4,
        ] {
            assert_eq!(Integrator::<f64>::new(kind).kind(), kind);
        }
        assert_eq!(IntegratorKind::default(), IntegratorKind::Rk4);
    }

    /// A struct state (position and velocity) with its own derivative type.
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Body {
        x_m: f64,
        v_m_s: f64,
    }

    #[derive(Debug, Clone, Copy, PartialEq)]
    struct BodyRate {
        v_m_s: f64,
        a_m_s2: f64,
    }

    impl OdeState for Body {
        type Derivative = BodyRate;
        fn add_scaled(&self, d: &BodyRate, h: f64) -> Self {
            Self {
                x_m: self.x_m + d.v_m_s * h,
                v_m_s: self.v_m_s + d.a_m_s2 * h,
            }
        }
    }

    #[test]
    fn struct_state_matches_packed_vector_bit_for_bit() {
        // Harmonic oscillator with damping, t-dependent forcing: every integrator gives the
        // struct state exactly the values of the packed 2-vector.
        let fv = |t: f64, x: &SVector<f64, 2>| {
            Ok::<_, Infallible>(SVector::<f64, 2>::new(x[1], -x[0] - 0.1 * x[1] + t.sin()))
        };
        let fs = |t: f64, x: &Body| {
            Ok::<_, Infallible>(BodyRate {
                v_m_s: x.v_m_s,
                a_m_s2: -x.x_m - 0.1 * x.v_m_s + t.sin(),
            })
        };
        for kind in [
            IntegratorKind::Euler,
            IntegratorKind::Ab2,
            IntegratorKind::Rk4,
        ] {
            let mut iv = Integrator::<SVector<f64, 2>>::new(kind);
            let mut is = Integrator::<Body>::new(kind);
            let mut xv = SVector::<f64, 2>::new(1.0, 0.25);
            let mut xs = Body {
                x_m: 1.0,
                v_m_s: 0.25,
            };
            for n in 0..100 {
                let t = n as f64 * 0.05;
                xv = iv.step(fv, t, &xv, 0.05).unwrap();
                xs = is.step(fs, t, &xs, 0.05).unwrap();
                assert_eq!((xs.x_m, xs.v_m_s), (xv[0], xv[1]), "{kind:?} step {n}");
            }
        }
    }

    #[test]
    fn rk4_is_the_textbook_combination() {
        // k1…k4 by hand for ẋ = t·x, x(0) = 1, h = 0.2, combined as
        // x + h/6·k1 + h/3·k2 + h/3·k3 + h/6·k4 (left to right).
        let f = |t: f64, x: &f64| Ok::<_, Infallible>(t * x);
        let h = 0.2;
        let k1 = 0.0 * 1.0;
        let k2 = 0.1 * (1.0 + 0.1 * k1);
        let k3 = 0.1 * (1.0 + 0.1 * k2);
        let k4 = 0.2 * (1.0 + h * k3);
        let h6 = h / 6.0;
        let expected = 1.0f64
            .add_scaled(&k1, h6)
            .add_scaled(&k2, 2.0 * h6)
            .add_scaled(&k3, 2.0 * h6)
            .add_scaled(&k4, h6);
        assert_eq!(RungeKutta4.step(f, 0.0, &1.0, h).unwrap(), expected);
        // And close to the exact e^{h²/2}.
        assert!((expected - (h * h / 2.0f64).exp()).abs() < 1e-7);
    }

    #[test]
    fn vector_state() {
        // Harmonic oscillator, one RK4 step, energy nearly conserved.
        let f =
            |_t: f64, x: &SVector<f64, 2>| Ok::<_, Infallible>(SVector::<f64, 2>::new(x[1], -x[0]));
        let x = RungeKutta4
            .step(f, 0.0, &SVector::<f64, 2>::new(1.0, 0.0), 0.01)
            .unwrap();
        assert!((x.norm() - 1.0).abs() < 1e-11);
    }
}
