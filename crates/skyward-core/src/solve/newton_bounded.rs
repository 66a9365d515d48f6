//! Newton's method for a square system `r(x) = 0` on a box of bounded, named unknowns.
//!
//! Lifted from the 6-DOF trim (`skyward-sim` `trim`), which it still serves bit for bit:
//! central finite-difference Jacobian with step `h_j = fd_step_rel·(1 + |x_j|)`, LU solve of
//! `J·dx = −r`, then a backtracking line search (λ = 1, ½, ¼, … at most `max_halvings` times)
//! that keeps the first clamped point `clamp(x + λ·dx)` whose residual 2-norm is smaller.
//! A residual evaluation that fails inside the line search counts as "not smaller"; one that
//! fails at the start or in the Jacobian is returned. The iteration stops when every
//! residual is within `tolerance` (max norm), after `max_iterations`, at a singular Jacobian or
//! when no step reduces the residual. Bounds are checked before anything is clamped.
//!
//! The caller decides what a non-converged result means ([`NewtonSolution::require`] turns
//! it into [`SolveError::NotConverged`] naming the worst residual and the unknown at a bound;
//! the trim diagnoses it in its own words).

use nalgebra::{Const, DimMin, SMatrix, SVector};

use super::{positive, AtBound, SolveError, Unknown};

/// Settings of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSettings {
    /// Stop when every |rᵢ| ≤ tolerance (units of the residuals as returned).
    pub tolerance: f64,
    /// Newton iterations at most.
    pub max_iterations: usize,
    /// Relative finite-difference step: `h_j = fd_step_rel·(1 + |x_j|)`.
    pub fd_step_rel: f64,
    /// Line-search halvings at most per iteration.
    pub max_halvings: usize,
}

impl NewtonSettings {
    /// `tolerance` and `max_iterations` with the trim's step 1e-7 and 30 halvings.
    pub const fn new(tolerance: f64, max_iterations: usize) -> Self {
        Self {
            tolerance,
            max_iterations,
            fd_step_rel: 1e-7,
            max_halvings: 30,
        }
    }
}

/// Why the iteration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NewtonStop {
    /// Every residual within the tolerance.
    Converged,
    /// `max_iterations` reached.
    IterationLimit,
    /// The Jacobian could not be factorised.
    SingularJacobian,
    /// No line-search step reduced the residual norm (typically an unknown held at a bound).
    NoDescent,
}

/// The last iterate of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSolution<const N: usize> {
    /// Unknowns (within their bounds).
    pub x: SVector<f64, N>,
    /// Residuals at `x`.
    pub residual: SVector<f64, N>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Why it stopped.
    pub stop: NewtonStop,
}

impl<const N: usize> NewtonSolution<N> {
    /// Index and value of the largest |residual|.
    pub fn worst_residual(&self) -> (usize, f64) {
        let i = self.residual.iamax();
        (i, self.residual[i])
    }

    /// The first unknown (in order) within `eps` of one of its bounds.
    pub fn at_bound(&self, unknowns: &[Unknown; N], eps: f64) -> Option<AtBound> {
        unknowns.iter().enumerate().find_map(|(index, u)| {
            u.side_at(self.x[index], eps).map(|side| AtBound {
                index,
                unknown: u.name,
                side,
                value: self.x[index],
            })
        })
    }

    /// `self` if every |residual| ≤ `tolerance`.
    ///
    /// # Errors
    /// [`SolveError::NotConverged`] naming the worst residual (from `residual_names`) and the
    /// first unknown at a bound (within 1e-9).
    pub fn require(
        self,
        unknowns: &[Unknown; N],
        residual_names: &[&'static str; N],
        tolerance: f64,
    ) -> Result<Self, SolveError> {
        if self.residual.amax() <= tolerance {
            return Ok(self);
        }
        let (i, value) = self.worst_residual();
        Err(SolveError::NotConverged {
            iterations: self.iterations,
            residual: residual_names[i],
            residual_value: value,
            tolerance,
            at_bound: self.at_bound(unknowns, 1e-9),
        })
    }
}

/// Solves `residual(x) = 0` for `x` within `unknowns`' bounds, from `x0` (clamped first).
///
/// # Errors
/// [`SolveError::InvalidBounds`] for any unknown whose bounds are not finite or reversed,
/// [`SolveError::NonFiniteStart`], [`SolveError::InvalidSetting`], or the residual function's
/// own error at the start point or in a Jacobian column. Not converging is *not* an error
/// here: see [`NewtonSolution::stop`] and [`NewtonSolution::require`].
pub fn solve<const N: usize, E, F>(
    unknowns: &[Unknown; N],
    x0: SVector<f64, N>,
    settings: &NewtonSettings,
    mut residual: F,
) -> Result<NewtonSolution<N>, E>
where
    E: From<SolveError>,
    F: FnMut(&SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    for (u, &x) in unknowns.iter().zip(x0.iter()) {
        u.check()?;
        if !x.is_finite() {
            return Err(SolveError::NonFiniteStart {
                unknown: u.name,
                value: x,
            }
            .into());
        }
    }
    positive("tolerance", settings.tolerance)?;
    positive("fd_step_rel", settings.fd_step_rel)?;
    let clamp = |x: &mut SVector<f64, N>| {
        for (xi, u) in x.iter_mut().zip(unknowns) {
            *xi = u.clamp(*xi);
        }
    };
    let mut x = x0;
    clamp(&mut x);
    let mut r = residual(&x)?;
    let mut iterations = 0;
    let mut stop = NewtonStop::IterationLimit;
    loop {
        if r.amax() <= settings.tolerance {
            stop = NewtonStop::Converged;
            break;
        }
        if iterations >= settings.max_iterations {
            break;
        }
        iterations += 1;
        let mut jac = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            let h = settings.fd_step_rel * (1.0 + x[j].abs());
            let mut xp = x;
            xp[j] += h;
            let mut xm = x;
            xm[j] -= h;
            let col = (residual(&xp)? - residual(&xm)?) / (2.0 * h);
            jac.set_column(j, &col);
        }
        let Some(dx) = jac.lu().solve(&(-r)) else {
            stop = NewtonStop::SingularJacobian;
            break;
        };
        let mut lambda = 1.0;
        let mut improved = false;
        for _ in 0..settings.max_halvings {
            let mut xn = x + dx * lambda;
            clamp(&mut xn);
            if let Ok(rn) = residual(&xn) {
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
            stop = NewtonStop::NoDescent;
            break;
        }
    }
    Ok(NewtonSolution {
        x,
        residual: r,
        iterations,
        stop,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::BoundSide;
    use nalgebra::{Vector1, Vector2, Vector3};

    const SETTINGS: NewtonSettings = NewtonSettings::new(1e-12, 50);

    #[test]
    fn circle_meets_diagonal_at_root_two() {
        // x² + y² = 4 and x = y → x = y = √2 (by hand: 2x² = 4).
        let u = [Unknown::new("x", 0.0, 3.0), Unknown::new("y", 0.0, 3.0)];
        let s = solve(&u, Vector2::new(1.0, 0.5), &SETTINGS, |v: &Vector2<f64>| {
            Ok::<_, SolveError>(Vector2::new(v.x * v.x + v.y * v.y - 4.0, v.x - v.y))
        })
        .unwrap();
        assert_eq!(s.stop, NewtonStop::Converged);
        assert!((s.x - Vector2::repeat(2f64.sqrt())).amax() < 1e-12, "{s:?}");
        assert!(s.iterations <= 8, "{s:?}");
        assert!(s.at_bound(&u, 1e-9).is_none());
    }

    #[test]
    fn linear_system_in_one_step() {
        // [2 1 0; 1 3 1; 0 1 4]·x = [3, 5, 5] → x = (1, 1, 1).
        let u = [Unknown::new("a", -10.0, 10.0); 3];
        let s = solve(&u, Vector3::zeros(), &SETTINGS, |x: &Vector3<f64>| {
            Ok::<_, SolveError>(Vector3::new(
                2.0 * x[0] + x[1] - 3.0,
                x[0] + 3.0 * x[1] + x[2] - 5.0,
                x[1] + 4.0 * x[2] - 5.0,
            ))
        })
        .unwrap();
        assert!((s.x - Vector3::repeat(1.0)).amax() < 1e-12, "{s:?}");
        assert!(s.iterations <= 2, "{s:?}");
    }

    #[test]
    fn root_outside_the_box_stops_at_the_bound() {
        // x − 5 = 0 with x ≤ 2: x sits at its upper bound with residual −3.
        let u = [Unknown::new("throttle_norm", 0.0, 2.0)];
        let s = solve(&u, Vector1::new(0.5), &SETTINGS, |x: &Vector1<f64>| {
            Ok::<_, SolveError>(Vector1::new(x[0] - 5.0))
        })
        .unwrap();
        assert_eq!(s.stop, NewtonStop::NoDescent);
        assert_eq!((s.x[0], s.residual[0]), (2.0, -3.0));
        let e = s.require(&u, &["udot_g"], 1e-12).unwrap_err();
        assert_eq!(
            e,
            SolveError::NotConverged {
                // 1: 0.5 → 2 (clamped, residual −4.5 → −3); 2: no step reduces it.
                iterations: 2,
                residual: "udot_g",
                residual_value: -3.0,
                tolerance: 1e-12,
                at_bound: Some(AtBound {
                    index: 0,
                    unknown: "throttle_norm",
                    side: BoundSide::Upper,
                    value: 2.0
                }),
            }
        );
        assert!(
            e.to_string().contains("throttle_norm at its upper bound 2"),
            "{e}"
        );
    }

    #[test]
    fn reversed_or_non_finite_bounds_are_errors_not_panics() {
        // An α range with min > max (an aircraft file with a 30° wing incidence) used to reach
        // `f64::clamp` and panic.
        let u = [
            Unknown::new("alpha_rad", 0.2, -0.17),
            Unknown::new("b", 0.0, 1.0),
        ];
        let e = solve(&u, Vector2::zeros(), &SETTINGS, |x: &Vector2<f64>| {
            Ok::<_, SolveError>(*x)
        })
        .unwrap_err();
        assert_eq!(
            e,
            SolveError::InvalidBounds {
                unknown: "alpha_rad",
                lower: 0.2,
                upper: -0.17
            }
        );
        let u = [Unknown::new("x", f64::NEG_INFINITY, 0.0)];
        assert!(matches!(
            solve(&u, Vector1::zeros(), &SETTINGS, |x: &Vector1<f64>| Ok::<
                _,
                SolveError,
            >(
                *x
            )),
            Err(SolveError::InvalidBounds { .. })
        ));
        let u = [Unknown::new("x", 0.0, 1.0)];
        assert!(matches!(
            solve(
                &u,
                Vector1::new(f64::NAN),
                &SETTINGS,
                |x: &Vector1<f64>| Ok::<_, SolveError>(*x)
            ),
            Err(SolveError::NonFiniteStart { unknown: "x", .. })
        ));
    }

    #[test]
    fn singular_jacobian_is_reported() {
        // r = (x + y − 1, 2x + 2y − 2): rank 1.
        let u = [Unknown::new("x", -5.0, 5.0), Unknown::new("y", -5.0, 5.0)];
        let s = solve(&u, Vector2::new(3.0, 3.0), &SETTINGS, |v: &Vector2<f64>| {
            Ok::<_, SolveError>(Vector2::new(v.x + v.y - 1.0, 2.0 * (v.x + v.y) - 2.0))
        })
        .unwrap();
        assert_eq!(s.stop, NewtonStop::SingularJacobian);
        assert_eq!(s.iterations, 1);
    }
}
