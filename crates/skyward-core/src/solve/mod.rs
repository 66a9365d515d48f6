//! Solvers on bounded unknowns: a bounded Newton for square nonlinear systems
//! ([`newton_bounded`]), a bisection for scalar roots ([`bisect`]) and Brent's bounded scalar
//! minimiser ([`brent`]).
//!
//! Every solver checks its bounds before using them (finite, lower ≤ upper) and reports
//! [`SolveError`] instead of panicking, so an interval built from data (an aircraft file's α
//! range, a control limit) can never reach `f64::clamp` unchecked. The function being solved
//! returns `Result<_, E>` with the caller's error type; `E: From<SolveError>` carries the
//! solver's own errors, so `?` works on both.
//!
//! ```
//! use skyward_core::solve::{bisect::bisect, brent::minimise};
//! use skyward_core::SolveError;
//!
//! // √2 as the root of x² − 2 on [1, 2].
//! let r = bisect(1.0, 2.0, 1e-12, |x| Ok::<_, SolveError>(x * x - 2.0)).unwrap();
//! assert!((r.x - 2f64.sqrt()).abs() < 1e-12);
//! // The minimum of (x − 2)² + 1 on [0, 5].
//! let m = minimise(0.0, 5.0, 1e-10, 100, |x| Ok::<_, SolveError>((x - 2.0).powi(2) + 1.0)).unwrap();
//! assert!((m.x - 2.0).abs() < 1e-8 && (m.f_x - 1.0).abs() < 1e-15);
//! ```

pub mod bisect;
pub mod brent;
pub mod newton_bounded;

pub use crate::error::{AtBound, BoundSide, SolveError};

/// A named unknown with its closed interval `lower ≤ x ≤ upper` (units: the name's suffix).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unknown {
    /// Name, unit-suffixed (`"alpha_rad"`, `"throttle_norm"`).
    pub name: &'static str,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

impl Unknown {
    /// A named unknown on `lower…upper` (checked when a solver uses it, see [`Unknown::check`]).
    pub const fn new(name: &'static str, lower: f64, upper: f64) -> Self {
        Self { name, lower, upper }
    }

    /// `Ok` if both bounds are finite and `lower ≤ upper`.
    ///
    /// # Errors
    /// [`SolveError::InvalidBounds`] naming the unknown and both bounds.
    pub fn check(&self) -> Result<(), SolveError> {
        if self.lower.is_finite() && self.upper.is_finite() && self.lower <= self.upper {
            Ok(())
        } else {
            Err(SolveError::InvalidBounds {
                unknown: self.name,
                lower: self.lower,
                upper: self.upper,
            })
        }
    }

    /// `x` limited to the interval. Call only after [`Unknown::check`] (then it cannot panic).
    #[inline]
    pub fn clamp(&self, x: f64) -> f64 {
        x.clamp(self.lower, self.upper)
    }

    /// Which bound `x` sits at, within `eps` (absolute, in the unknown's unit); the upper one
    /// when both are that close (a closed interval such as a blown-down spoiler's 0…0).
    pub fn side_at(&self, x: f64, eps: f64) -> Option<BoundSide> {
        if (x - self.upper).abs() < eps {
            Some(BoundSide::Upper)
        } else if (x - self.lower).abs() < eps {
            Some(BoundSide::Lower)
        } else {
            None
        }
    }
}

/// `Ok` if `value` is finite and > 0 (tolerances).
pub(crate) fn positive(setting: &'static str, value: f64) -> Result<(), SolveError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SolveError::InvalidSetting {
            setting,
            value,
            expected: "a finite value > 0",
        })
    }
}

/// `Ok(value)` if finite, else [`SolveError::NonFiniteValue`] at `at`.
pub(crate) fn finite_at(at: f64, value: f64) -> Result<f64, SolveError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SolveError::NonFiniteValue { at, value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_checked_before_any_clamp() {
        assert!(Unknown::new("x", -1.0, 1.0).check().is_ok());
        assert!(Unknown::new("x", 2.0, 2.0).check().is_ok());
        for (lo, hi) in [(1.0, -1.0), (f64::NAN, 1.0), (0.0, f64::INFINITY)] {
            let e = Unknown::new("alpha_rad", lo, hi).check().unwrap_err();
            assert!(
                matches!(
                    e,
                    SolveError::InvalidBounds {
                        unknown: "alpha_rad",
                        ..
                    }
                ),
                "{e}"
            );
        }
    }

    #[test]
    fn side_at_names_the_bound() {
        let u = Unknown::new("t", 0.0, 1.0);
        assert_eq!(u.side_at(0.0, 1e-9), Some(BoundSide::Lower));
        assert_eq!(u.side_at(1.0 - 1e-12, 1e-9), Some(BoundSide::Upper));
        assert_eq!(u.side_at(0.5, 1e-9), None);
        assert_eq!(
            Unknown::new("s", 0.0, 0.0).side_at(0.0, 1e-9),
            Some(BoundSide::Upper)
        );
    }
}
