//! Brent's bounded scalar minimiser (golden section with parabolic interpolation).
//!
//! R. P. Brent, *Algorithms for Minimization without Derivatives* (1973), ch. 5, procedure
//! `localmin`: on `a…b`, each step tries a parabola through the three best points and falls
//! back to a golden-section step when the parabola is unsafe; the bracket `[a, b]` always
//! holds the minimum of a unimodal function. Written for the point-performance optimiser
//! (seed 001's nozzle angle search) and any bounded one-dimensional minimum.

use super::{finite_at, positive, BoundSide, SolveError, Unknown};

/// A minimum found by [`minimise`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Minimum {
    /// Argument of the minimum.
    pub x: f64,
    /// Function value there.
    pub f_x: f64,
    /// Which bound `x` is, when the minimum lies on the boundary of the interval.
    pub at_bound: Option<BoundSide>,
    /// Function evaluations used.
    pub evaluations: usize,
}

/// √ε of f64: the relative part of the tolerance (Brent's `eps`).
const SQRT_EPS: f64 = 1.490_116_119_384_765_6e-8;
/// (3 − √5) / 2: the golden-section fraction.
const GOLDEN: f64 = 0.381_966_011_250_105_1;

/// Minimum of `f` on `lower…upper` to within `tolerance + √ε·|x|` in `x`.
///
/// For a unimodal `f` the result is the minimum; otherwise it is a local one. After the
/// interior search the two ends are evaluated too, and an end at least as low as the interior
/// point is returned exactly, with [`Minimum::at_bound`] set (a constrained optimum).
///
/// # Errors
/// [`SolveError::InvalidBounds`], [`SolveError::InvalidSetting`] (tolerance),
/// [`SolveError::NonFiniteValue`], [`SolveError::NotConverged`] (more than `max_iterations`
/// steps; the residual reported is the bracket width), or `f`'s own error.
pub fn minimise<E, F>(
    lower: f64,
    upper: f64,
    tolerance: f64,
    max_iterations: usize,
    mut f: F,
) -> Result<Minimum, E>
where
    E: From<SolveError>,
    F: FnMut(f64) -> Result<f64, E>,
{
    Unknown::new("x", lower, upper).check()?;
    positive("tolerance", tolerance)?;
    let mut eval = |x: f64| -> Result<f64, E> { Ok(finite_at(x, f(x)?)?) };
    let (mut a, mut b) = (lower, upper);
    let mut x = a + GOLDEN * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = eval(x)?;
    let (mut fw, mut fv) = (fx, fx);
    let mut evaluations = 1;
    let (mut d, mut e) = (0.0f64, 0.0f64);
    let mut iterations = 0;
    loop {
        let m = 0.5 * (a + b);
        let tol = SQRT_EPS * x.abs() + tolerance;
        let t2 = 2.0 * tol;
        if (x - m).abs() <= t2 - 0.5 * (b - a) {
            break;
        }
        if iterations == max_iterations {
            return Err(SolveError::NotConverged {
                iterations,
                residual: "bracket_width",
                residual_value: b - a,
                tolerance: t2,
                at_bound: None,
            }
            .into());
        }
        iterations += 1;
        let (mut p, mut q, mut r) = (0.0, 0.0, 0.0);
        if e.abs() > tol {
            // Parabola through (v, fv), (w, fw), (x, fx).
            r = (x - w) * (fx - fv);
            q = (x - v) * (fx - fw);
            p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            r = e;
            e = d;
        }
        if p.abs() < (0.5 * q * r).abs() && p > q * (a - x) && p < q * (b - x) {
            // Parabolic step, not too close to the ends.
            d = p / q;
            let u = x + d;
            if u - a < t2 || b - u < t2 {
                d = if x < m { tol } else { -tol };
            }
        } else {
            // Golden-section step into the larger part.
            e = if x < m { b - x } else { a - x };
            d = GOLDEN * e;
        }
        let u = x + if d.abs() >= tol {
            d
        } else if d > 0.0 {
            tol
        } else {
            -tol
        };
        let fu = eval(u)?;
        evaluations += 1;
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    let mut best = Minimum {
        x,
        f_x: fx,
        at_bound: None,
        evaluations,
    };
    for (end, side) in [(lower, BoundSide::Lower), (upper, BoundSide::Upper)] {
        let f_end = eval(end)?;
        best.evaluations += 1;
        if f_end <= best.f_x {
            best.x = end;
            best.f_x = f_end;
            best.at_bound = Some(side);
        }
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(v: f64) -> Result<f64, SolveError> {
        Ok(v)
    }

    #[test]
    fn parabola_minimum_at_two() {
        let m = minimise(0.0, 5.0, 1e-10, 100, |x| ok((x - 2.0).powi(2) + 1.0)).unwrap();
        assert!((m.x - 2.0).abs() < 1e-8, "{m:?}");
        assert_eq!(m.at_bound, None);
        // A parabola is found by interpolation in a few steps, far fewer than golden section's
        // log(5 / 1e-10) / log(1.618) ≈ 51.
        assert!(m.evaluations < 15, "{m:?}");
    }

    #[test]
    fn cosine_minimum_at_pi() {
        // cos on [0, 2π]: minimum −1 at π (hand: d/dx cos = −sin = 0, cos π = −1).
        let m = minimise(0.0, 6.0, 1e-9, 100, |x| ok(x.cos())).unwrap();
        assert!((m.x - std::f64::consts::PI).abs() < 1e-7, "{m:?}");
        assert!((m.f_x + 1.0).abs() < 1e-14);
    }

    #[test]
    fn non_smooth_minimum() {
        // |x − 0.3| + 0.1 x on [−1, 1]: the kink at 0.3 (slopes −0.9 and +1.1).
        let m = minimise(-1.0, 1.0, 1e-9, 200, |x| ok((x - 0.3).abs() + 0.1 * x)).unwrap();
        assert!((m.x - 0.3).abs() < 1e-7, "{m:?}");
    }

    #[test]
    fn minimum_on_the_bound_is_named() {
        // f = x on [1, 3]: the constrained minimum is the lower bound, returned exactly.
        let m = minimise(1.0, 3.0, 1e-9, 100, ok).unwrap();
        assert_eq!((m.x, m.f_x, m.at_bound), (1.0, 1.0, Some(BoundSide::Lower)));
        let m = minimise(1.0, 3.0, 1e-9, 100, |x| ok(-x * x)).unwrap();
        assert_eq!((m.x, m.at_bound), (3.0, Some(BoundSide::Upper)));
    }

    #[test]
    fn errors_instead_of_panics() {
        assert!(matches!(
            minimise(3.0, 1.0, 1e-9, 100, ok),
            Err(SolveError::InvalidBounds { .. })
        ));
        assert!(matches!(
            minimise(0.0, 1.0, f64::NAN, 100, ok),
            Err(SolveError::InvalidSetting { .. })
        ));
        assert!(matches!(
            minimise(0.0, 1.0, 1e-9, 100, |x| ok(if x > 0.3 {
                f64::NAN
            } else {
                x
            })),
            Err(SolveError::NonFiniteValue { .. })
        ));
        assert!(matches!(
            minimise(0.0, 1.0, 1e-12, 2, |x| ok((x - 0.7).powi(2))),
            Err(SolveError::NotConverged { iterations: 2, .. })
        ));
    }
}
