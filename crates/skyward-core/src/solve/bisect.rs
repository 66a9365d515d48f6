//! Bisection for a scalar root on a bracket.

use super::{finite_at, positive, SolveError, Unknown};

/// Result of [`bisect`]: the final bracket and its midpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bisection {
    /// Midpoint of the final bracket (the root estimate).
    pub x: f64,
    /// Final bracket end on the side of the original `lower` (same sign of `f > 0`).
    pub lower: f64,
    /// Final bracket end on the side of the original `upper`.
    pub upper: f64,
    /// Function evaluations used (both ends included).
    pub evaluations: usize,
}

/// Whether `f(lower) > 0`, after checking that both end values are finite and differ in sign
/// (`f > 0` against "not positive").
fn bracket_sign(
    (lower, f_lower): (f64, f64),
    (upper, f_upper): (f64, f64),
) -> Result<bool, SolveError> {
    let f_lower = finite_at(lower, f_lower)?;
    let f_upper = finite_at(upper, f_upper)?;
    let lower_positive = f_lower > 0.0;
    if lower_positive == (f_upper > 0.0) {
        return Err(SolveError::NotBracketed {
            lower,
            upper,
            f_lower,
            f_upper,
        });
    }
    Ok(lower_positive)
}

/// Root of `f` on `lower…upper` by bisection, to a final bracket width ≤ `tolerance`.
///
/// The sides are told apart by `f(x) > 0` (an exact zero counts as "not positive"), so the
/// bracket needs `(f(lower) > 0) != (f(upper) > 0)`. Each step halves the bracket at
/// `mid = ½(lower + upper)` and keeps the half whose ends differ in sign; the result is the
/// midpoint of the final bracket. Units: those of `x` and `f`.
///
/// # Errors
/// [`SolveError::InvalidBounds`] (not finite or `lower > upper`), [`SolveError::InvalidSetting`]
/// (tolerance), [`SolveError::NonFiniteValue`], [`SolveError::NotBracketed`], or `f`'s own error.
pub fn bisect<E, F>(lower: f64, upper: f64, tolerance: f64, mut f: F) -> Result<Bisection, E>
where
    E: From<SolveError>,
    F: FnMut(f64) -> Result<f64, E>,
{
    Unknown::new("x", lower, upper).check()?;
    positive("tolerance", tolerance)?;
    let f_lower = f(lower)?;
    let f_upper = f(upper)?;
    let lower_positive = bracket_sign((lower, f_lower), (upper, f_upper))?;
    let (mut lo, mut hi) = (lower, upper);
    let mut evaluations = 2;
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        let f_mid = finite_at(mid, f(mid)?)?;
        evaluations += 1;
        if (f_mid > 0.0) == lower_positive {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Bisection {
        x: 0.5 * (lo + hi),
        lower: lo,
        upper: hi,
        evaluations,
    })
}

/// Root of `f` on `lower…upper` as [`bisect`], accelerated by Newton steps from `guess`: the
/// safeguarded Newton of Numerical Recipes' `rtsafe`. `f` returns the value and an estimate
/// of its slope (it may be approximate: a wrong slope costs iterations, never the bracket).
///
/// Both ends are evaluated first, so a bracket without a sign change is
/// [`SolveError::NotBracketed`] exactly as in [`bisect`]. The iteration then keeps a bracket
/// whose ends differ in sign (`f(x) > 0` against "not positive") and, from `guess` (clamped
/// into the bracket), takes the Newton step `x − f/f'`; where that step leaves the bracket,
/// is not finite, or does not at least halve |f|, it takes the bracket's midpoint instead.
/// It stops when a step is ≤ `tolerance` (the result is then the last point evaluated, `x` of
/// the last call of `f`) or the bracket is ≤ `tolerance` wide (its midpoint), so the root is
/// that of [`bisect`] to within `tolerance` wherever the bracket holds one root. `lower`/
/// `upper` of the result are the final bracket (for a Newton stop, clipped to ±`tolerance`
/// around the root). Units: those of `x` and `f`.
///
/// # Errors
/// As [`bisect`].
pub fn newton_bisect<E, F>(
    lower: f64,
    upper: f64,
    guess: f64,
    tolerance: f64,
    mut f: F,
) -> Result<Bisection, E>
where
    E: From<SolveError>,
    F: FnMut(f64) -> Result<(f64, f64), E>,
{
    Unknown::new("x", lower, upper).check()?;
    positive("tolerance", tolerance)?;
    let f_lower = f(lower)?.0;
    let f_upper = f(upper)?.0;
    let mut r = newton_refine((lower, f_lower), (upper, f_upper), guess, tolerance, f)?;
    r.evaluations += 2;
    Ok(r)
}

/// [`newton_bisect`] on a bracket whose end values are already known: `(lower, f(lower))` and
/// `(upper, f(upper))` (not evaluated again; [`Bisection::evaluations`] counts only the new
/// ones).
///
/// # Errors
/// As [`bisect`].
pub fn newton_refine<E, F>(
    (lower, f_lower): (f64, f64),
    (upper, f_upper): (f64, f64),
    guess: f64,
    tolerance: f64,
    mut f: F,
) -> Result<Bisection, E>
where
    E: From<SolveError>,
    F: FnMut(f64) -> Result<(f64, f64), E>,
{
    Unknown::new("x", lower, upper).check()?;
    positive("tolerance", tolerance)?;
    let lower_positive = bracket_sign((lower, f_lower), (upper, f_upper))?;
    let (mut lo, mut hi) = (lower, upper);
    let mut evaluations = 0;
    let mut x = if guess.is_finite() {
        guess.clamp(lower, upper)
    } else {
        0.5 * (lower + upper)
    };
    let mut f_previous = f64::INFINITY;
    while hi - lo > tolerance {
        let (fx, slope) = f(x)?;
        let fx = finite_at(x, fx)?;
        evaluations += 1;
        if fx == 0.0 {
            // An exact root (Newton lands on one often): no step can improve it.
            return Ok(Bisection {
                x,
                lower: lo.max(x - tolerance),
                upper: hi.min(x + tolerance),
                evaluations,
            });
        }
        if (fx > 0.0) == lower_positive {
            lo = x;
        } else {
            hi = x;
        }
        let newton = x - fx / slope;
        let next =
            if newton.is_finite() && newton > lo && newton < hi && fx.abs() <= 0.5 * f_previous {
                newton
            } else {
                0.5 * (lo + hi)
            };
        if (next - x).abs() <= tolerance && next > lo && next < hi {
            // The last evaluated point (within `tolerance` of the next Newton iterate), so a
            // caller can keep what it computed there.
            return Ok(Bisection {
                x,
                lower: lo.max(x - tolerance),
                upper: hi.min(x + tolerance),
                evaluations,
            });
        }
        f_previous = fx.abs();
        x = next;
    }
    Ok(Bisection {
        x: 0.5 * (lo + hi),
        lower: lo,
        upper: hi,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(v: f64) -> Result<f64, SolveError> {
        Ok(v)
    }

    #[test]
    fn cube_root_of_two() {
        // x³ − 2 = 0 → x = 2^(1/3) = 1.259921049894873…
        let r = bisect(0.0, 2.0, 1e-12, |x| ok(x * x * x - 2.0)).unwrap();
        assert!((r.x - 1.259_921_049_894_873).abs() < 1e-12, "{r:?}");
        assert!(r.upper - r.lower <= 1e-12);
        // 2 / 2^k ≤ 1e-12 → k = 41 halvings, plus the two ends.
        assert_eq!(r.evaluations, 43);
    }

    #[test]
    fn decreasing_function_and_exact_halving() {
        // cos x on [0, 3]: root π/2; and 1 − x on [0, 2] hits its root at the first midpoint,
        // which counts as "not positive": the bracket becomes [0, 1] … and closes on 1.
        let r = bisect(0.0, 3.0, 1e-10, |x| ok(x.cos())).unwrap();
        assert!((r.x - std::f64::consts::FRAC_PI_2).abs() < 1e-10);
        let r = bisect(0.0, 2.0, 1e-9, |x| ok(1.0 - x)).unwrap();
        assert!((r.x - 1.0).abs() < 1e-9 && r.upper == 1.0);
    }

    #[test]
    fn same_sign_is_not_bracketed() {
        let e = bisect(0.0, 1.0, 1e-6, |x| ok(x * x + 1.0)).unwrap_err();
        assert_eq!(
            e,
            SolveError::NotBracketed {
                lower: 0.0,
                upper: 1.0,
                f_lower: 1.0,
                f_upper: 2.0
            }
        );
    }

    #[test]
    fn bad_bounds_tolerance_and_nan_are_errors() {
        assert!(matches!(
            bisect(1.0, 0.0, 1e-6, ok),
            Err(SolveError::InvalidBounds { .. })
        ));
        assert!(matches!(
            bisect(0.0, 1.0, 0.0, ok),
            Err(SolveError::InvalidSetting { .. })
        ));
        assert!(matches!(
            bisect(-1.0, 1.0, 1e-6, |x| ok(if x == 0.0 { f64::NAN } else { x })),
            Err(SolveError::NonFiniteValue { at: 0.0, .. })
        ));
    }

    #[test]
    fn the_callers_error_passes_through() {
        #[derive(Debug, PartialEq)]
        enum MyError {
            Solve(SolveError),
            Mine(f64),
        }
        impl From<SolveError> for MyError {
            fn from(e: SolveError) -> Self {
                Self::Solve(e)
            }
        }
        let e = bisect(0.0, 1.0, 1e-6, |x| {
            if x > 0.4 && x < 0.6 {
                Err(MyError::Mine(x))
            } else {
                Ok(x - 0.3)
            }
        })
        .unwrap_err();
        assert_eq!(e, MyError::Mine(0.5));
    }

    #[test]
    fn newton_bisect_finds_bisections_root_in_few_steps() {
        // x³ − 2 on [0, 2] from 1.5 with the exact slope: the root of bisect to 1e-12, and
        // quadratic convergence (far fewer than bisect's 43 evaluations).
        let r = newton_bisect(0.0, 2.0, 1.5, 1e-12, |x| ok2(x * x * x - 2.0, 3.0 * x * x)).unwrap();
        assert!((r.x - 1.259_921_049_894_873).abs() < 1e-12, "{r:?}");
        assert!(r.evaluations <= 10, "{r:?}");
        // A slope 30 % wrong still converges (linearly), and a slope of the wrong sign falls
        // back to bisection steps.
        let r = newton_bisect(0.0, 2.0, 1.5, 1e-12, |x| ok2(x * x * x - 2.0, 3.9 * x * x)).unwrap();
        assert!((r.x - 1.259_921_049_894_873).abs() < 1e-12, "{r:?}");
        let r = newton_bisect(0.0, 3.0, 0.2, 1e-10, |x| ok2(x.cos(), x.sin())).unwrap();
        assert!((r.x - std::f64::consts::FRAC_PI_2).abs() < 1e-10, "{r:?}");
        // A step function (no useful slope) is solved by the bisection steps.
        let r = newton_bisect(0.0, 1.0, 0.9, 1e-9, |x| {
            ok2(if x > 0.3 { 1.0 } else { -1.0 }, 0.0)
        })
        .unwrap();
        assert!((r.x - 0.3).abs() < 1e-9, "{r:?}");
    }

    #[test]
    fn newton_bisect_stops_on_an_exact_root() {
        // 1 − x from 0.5 with the exact slope lands on 1 exactly in one step; the root is
        // kept (not bisected away), 3 evaluations (both ends and 0.5) plus the root.
        let r = newton_bisect(0.0, 2.0, 0.5, 1e-13, |x| ok2(1.0 - x, -1.0)).unwrap();
        assert_eq!(r.x, 1.0);
        assert_eq!(r.evaluations, 4);
    }

    #[test]
    fn newton_bisect_reports_a_missing_sign_change_as_bisect_does() {
        let e = newton_bisect(0.0, 1.0, 0.5, 1e-6, |x| ok2(x * x + 1.0, 2.0 * x)).unwrap_err();
        assert_eq!(
            e,
            SolveError::NotBracketed {
                lower: 0.0,
                upper: 1.0,
                f_lower: 1.0,
                f_upper: 2.0
            }
        );
    }

    fn ok2(v: f64, s: f64) -> Result<(f64, f64), SolveError> {
        Ok((v, s))
    }
}
