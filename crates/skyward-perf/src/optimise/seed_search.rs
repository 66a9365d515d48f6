//! The seed's optimiser (seed 001 §9, eqs 88–97; spec perf-tvc §9.2): an equal-interval
//! search from the lower bound until the objective stops improving, then one step to the vertex
//! of the three-point Lagrange quadratic through the last three samples, re-evaluated on the
//! model (spec §14 item 12).

use crate::error::PerfError;

/// Coefficients (a, b, c) of the quadratic F(x) = a x² + b x + c through three points with
/// distinct abscissae (eqs 92–94, Δ = (x3 − x1)(x3 − x2)(x2 − x1)).
pub fn lagrange_coefficients(
    (x1, f1): (f64, f64),
    (x2, f2): (f64, f64),
    (x3, f3): (f64, f64),
) -> (f64, f64, f64) {
    let delta = (x3 - x1) * (x3 - x2) * (x2 - x1);
    let a = ((x3 - x2) * f1 + (x1 - x3) * f2 + (x2 - x1) * f3) / delta;
    let b = ((x2 + x3) * (x2 - x3) * f1 + (x1 + x3) * (x3 - x1) * f2 + (x1 + x2) * (x1 - x2) * f3)
        / delta;
    let c =
        (x2 * x3 * (x3 - x2) * f1 + x1 * x3 * (x1 - x3) * f2 + x1 * x2 * (x2 - x1) * f3) / delta;
    (a, b, c)
}

/// The seed's search for the maximum of `f` on `lower…upper` with `step` (units of x), as spec
/// §9.2's pseudo-code with sense = maximise. Returns (x, f(x)) of the point it ends on; the
/// caller ([`super::maximise`]) keeps the best of every evaluation.
///
/// # Errors
/// `f`'s error.
pub fn search_max<F>(lower: f64, upper: f64, step: f64, f: &mut F) -> Result<(f64, f64), PerfError>
where
    F: FnMut(f64) -> Result<f64, PerfError>,
{
    let mut prev = (lower, f(lower)?);
    let mut prev2: Option<(f64, f64)> = None;
    let mut i = 1u32;
    loop {
        let x = lower + f64::from(i) * step;
        if x > upper + 1e-9 * step {
            return Ok(prev); // optimum at the upper bound
        }
        let x = x.min(upper);
        let fx = f(x)?;
        if fx <= prev.1 {
            // Performance stopped improving: bracket (prev2, prev, x).
            let Some(p2) = prev2 else {
                return Ok(prev); // optimum at (or below) the lower bound
            };
            let (a, b, _) = lagrange_coefficients(p2, prev, (x, fx));
            if a >= 0.0 {
                return Ok(prev); // degenerate (not concave) fit: the best sample
            }
            let x_opt = (-b / (2.0 * a)).clamp(p2.0, x); // eq 97
            return Ok((x_opt, f(x_opt)?));
        }
        prev2 = Some(prev);
        prev = (x, fx);
        i += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eqs_92_94_recover_any_quadratic_with_unequal_spacing() {
        let q = |x: f64| -1.5 * x * x + 4.0 * x - 7.0;
        let (a, b, c) = lagrange_coefficients((-1.0, q(-1.0)), (0.3, q(0.3)), (2.5, q(2.5)));
        assert!((a + 1.5).abs() < 1e-12 && (b - 4.0).abs() < 1e-12 && (c + 7.0).abs() < 1e-12);
        // Eq 97: vertex at −b/2a = 4/3.
        assert!((-b / (2.0 * a) - 4.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn monotone_objective_returns_the_bound_and_concave_one_the_vertex() {
        let mut up = |x: f64| Ok::<_, PerfError>(x);
        assert_eq!(search_max(-1.0, 1.0, 0.1, &mut up).unwrap().0, 1.0);
        let mut down = |x: f64| Ok::<_, PerfError>(-x);
        assert_eq!(search_max(-1.0, 1.0, 0.1, &mut down).unwrap().0, -1.0);
        // A parabola is recovered exactly by one quadratic step.
        let mut hill = |x: f64| Ok::<_, PerfError>(-(x - 0.237).powi(2));
        let (x, _) = search_max(-1.0, 1.0, 0.1, &mut hill).unwrap();
        assert!((x - 0.237).abs() < 1e-12, "{x}");
    }
}
