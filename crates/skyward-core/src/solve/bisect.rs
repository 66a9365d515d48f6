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
    let f_lower = finite_at(lower, f(lower)?)?;
    let f_upper = finite_at(upper, f(upper)?)?;
    let lower_positive = f_lower > 0.0;
    if lower_positive == (f_upper > 0.0) {
        return Err(SolveError::NotBracketed {
            lower,
            upper,
            f_lower,
            f_upper,
        }
        .into());
    }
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
}
