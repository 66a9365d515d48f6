//! Gridded function tables: multilinear interpolation in any number of dimensions, with the
//! DAVE-ML `function`'s per-argument limits and extrapolation rules.
//!
//! DAVE-ML 2.0 `independentVarRef`: the argument is first limited to `[min, max]` (when given);
//! then, outside the breakpoints, `extrapolate="neither"` (the default) holds the edge value,
//! `"min"` extrapolates linearly below the first breakpoint, `"max"` above the last, `"both"`
//! both ways (from the end segment). `interpolate="floor"` / `"ceiling"` make an argument a
//! step (the value at the breakpoint at or below / at or above it; never extrapolated).
//! Inside, the table is multilinear over the 2ᴺ corners of
//! the cell; a one-point axis is constant along that axis. The data are stored with the last
//! breakpoint set varying fastest (DAVE-ML's order).
//!
//! Why not `skyward_core::table`: core's tables are 1-, 2- and 3-D and never extrapolate (their
//! `OutOfRange` is clamp or error); a DAVE-ML file needs any dimension count and per-argument,
//! per-side linear extrapolation, so the lookup is written here once for every dimension.

/// How a table varies between two breakpoints of one argument (`interpolate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Interpolation {
    /// Linearly (the default).
    Linear,
    /// Steps: the value at the breakpoint at or below the argument.
    Floor,
    /// Steps: the value at the breakpoint at or above the argument.
    Ceiling,
}

/// One argument of a table look-up.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axis {
    /// Index of the argument variable.
    pub var: usize,
    /// Breakpoints, strictly increasing, at least one.
    pub points: Vec<f64>,
    /// Lower limit applied to the argument first (−∞ when absent).
    pub min: f64,
    /// Upper limit applied to the argument first (+∞ when absent).
    pub max: f64,
    /// Extrapolate linearly below the first breakpoint (else hold).
    pub extrapolate_low: bool,
    /// Extrapolate linearly above the last breakpoint (else hold).
    pub extrapolate_high: bool,
    /// Between breakpoints.
    pub interpolation: Interpolation,
}

impl Axis {
    /// Segment start `i` and weight `t` (the query is `points[i] + t·(points[i+1] − points[i])`;
    /// `t` outside `[0, 1]` only when extrapolating; 0 or 1 for the step interpolations, which
    /// never extrapolate). A one-point axis gives `(0, 0)`.
    #[inline]
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let p = &self.points;
        let n = p.len();
        if n < 2 {
            return (0, 0.0);
        }
        let x = if x < self.min {
            self.min
        } else if x > self.max {
            self.max
        } else {
            x
        };
        let i = if x <= p[0] {
            if !self.extrapolate_low {
                return (0, 0.0);
            }
            0
        } else if x >= p[n - 1] {
            if !self.extrapolate_high {
                return (n - 2, 1.0);
            }
            n - 2
        } else {
            // Last breakpoint ≤ x, inside (0, n − 1); a NaN argument falls through the
            // comparisons above and gets segment 0 with a NaN weight: the result is NaN.
            p.partition_point(|&b| b <= x).saturating_sub(1)
        };
        let t = (x - p[i]) / (p[i + 1] - p[i]);
        let t = match self.interpolation {
            Interpolation::Linear => t,
            Interpolation::Floor if t < 1.0 => 0.0,
            Interpolation::Ceiling if t <= 0.0 => 0.0,
            Interpolation::Floor | Interpolation::Ceiling => 1.0,
        };
        (i, t)
    }
}

/// A compiled `function`: its arguments and its table's data.
///
/// The arguments are located (segment and weight, [`Axis::locate`]) by the model's
/// `Locate` steps into shared slots, so an argument used by many tables with the same
/// breakpoints and rules (the F-16's α in 17 tables) is searched once per evaluation.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Lookup {
    /// The arguments, in the table's dimension order.
    pub axes: Vec<Axis>,
    /// The located-argument slot of each axis (identity until [`Lookup::share_axes`]).
    pub slots: Vec<usize>,
    /// Values, last axis fastest; length = product of the axis lengths.
    values: Vec<f64>,
    /// Offset of one step along each axis (0 for a one-point axis, so its "upper" corner is
    /// the same value).
    steps: Vec<usize>,
    /// Offset of index `i` along each axis.
    strides: Vec<usize>,
}

impl Lookup {
    /// A look-up over `axes` of `values` (last axis fastest). The caller has checked that
    /// `values.len()` is the product of the axis lengths.
    pub fn new(axes: Vec<Axis>, values: Vec<f64>) -> Lookup {
        let mut strides = vec![0; axes.len()];
        let mut stride = 1;
        for (d, axis) in axes.iter().enumerate().rev() {
            strides[d] = stride;
            stride *= axis.points.len();
        }
        let steps = axes
            .iter()
            .zip(&strides)
            .map(|(a, &s)| if a.points.len() < 2 { 0 } else { s })
            .collect();
        Lookup {
            slots: (0..axes.len()).collect(),
            axes,
            values,
            steps,
            strides,
        }
    }

    /// Point each axis at a slot of `shared`, adding the axes not yet there (equal axes —
    /// same variable, breakpoints, limits and rules — share a slot).
    pub fn share_axes(&mut self, shared: &mut Vec<Axis>) {
        for (axis, slot) in self.axes.iter().zip(self.slots.iter_mut()) {
            *slot = match shared.iter().position(|a| a == axis) {
                Some(i) => i,
                None => {
                    shared.push(axis.clone());
                    shared.len() - 1
                }
            };
        }
    }

    /// The table's value from the located arguments (`located[slot]` = segment, weight).
    /// Allocates nothing.
    #[inline]
    pub fn eval(&self, located: &[(usize, f64)]) -> f64 {
        let v = &self.values;
        match self.slots.as_slice() {
            [a] => {
                let (i, t) = located[*a];
                let lo = v[i];
                lo + t * (v[i + self.steps[0]] - lo)
            }
            [a, b] => {
                let ((i, t), (j, u)) = (located[*a], located[*b]);
                let base = i * self.strides[0] + j;
                let (di, dj) = (self.steps[0], self.steps[1]);
                let lo = v[base] + u * (v[base + dj] - v[base]);
                let hi = v[base + di] + u * (v[base + di + dj] - v[base + di]);
                lo + t * (hi - lo)
            }
            slots => {
                let base: usize = slots
                    .iter()
                    .zip(&self.strides)
                    .map(|(&s, &stride)| located[s].0 * stride)
                    .sum();
                let mut sum = 0.0;
                for corner in 0..(1usize << slots.len()) {
                    let mut w = 1.0;
                    let mut offset = base;
                    for (d, &s) in slots.iter().enumerate() {
                        let t = located[s].1;
                        if corner >> d & 1 == 1 {
                            w *= t;
                            offset += self.steps[d];
                        } else {
                            w *= 1.0 - t;
                        }
                    }
                    sum += w * v[offset];
                }
                sum
            }
        }
    }

    /// Locate every axis from the variables and evaluate (tests; slots must be the identity).
    #[cfg(test)]
    fn at(&self, vars: &[f64]) -> f64 {
        let located: Vec<_> = self.axes.iter().map(|a| a.locate(vars[a.var])).collect();
        self.eval(&located)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(var: usize, points: &[f64], low: bool, high: bool) -> Axis {
        Axis {
            var,
            points: points.to_vec(),
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            extrapolate_low: low,
            extrapolate_high: high,
            interpolation: Interpolation::Linear,
        }
    }

    #[test]
    fn floor_and_ceiling_are_steps_that_never_extrapolate() {
        let mut a = axis(0, &[0.0, 1.0, 3.0], true, true);
        a.interpolation = Interpolation::Floor;
        let floor = Lookup::new(vec![a.clone()], vec![0.0, 2.0, 3.0]);
        a.interpolation = Interpolation::Ceiling;
        let ceiling = Lookup::new(vec![a], vec![0.0, 2.0, 3.0]);
        let at = |t: &Lookup, xs: [f64; 6]| xs.map(|x| t.at(&[x]));
        let xs = [-1.0, 0.0, 0.5, 1.0, 2.9, 7.0];
        assert_eq!(at(&floor, xs), [0.0, 0.0, 0.0, 2.0, 2.0, 3.0]);
        assert_eq!(at(&ceiling, xs), [0.0, 0.0, 2.0, 2.0, 3.0, 3.0]);
    }

    #[test]
    fn one_d_interpolates_holds_and_extrapolates_per_side() {
        let hold = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], false, false)],
            vec![0.0, 2.0, 3.0],
        );
        assert_eq!(hold.at(&[0.5]), 1.0);
        assert_eq!(hold.at(&[2.0]), 2.5);
        assert_eq!(hold.at(&[-1.0]), 0.0);
        assert_eq!(hold.at(&[9.0]), 3.0);
        let both = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], true, true)],
            vec![0.0, 2.0, 3.0],
        );
        assert_eq!(both.at(&[-1.0]), -2.0);
        assert_eq!(both.at(&[5.0]), 4.0);
        let low_only = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], true, false)],
            vec![0.0, 2.0, 3.0],
        );
        assert_eq!(low_only.at(&[-1.0]), -2.0);
        assert_eq!(low_only.at(&[5.0]), 3.0);
    }

    #[test]
    fn nan_argument_gives_nan_not_a_panic() {
        let t = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], true, true)],
            vec![0.0, 2.0, 3.0],
        );
        assert!(t.at(&[f64::NAN]).is_nan());
        let t2 = Lookup::new(
            vec![
                axis(0, &[0.0, 1.0], false, false),
                axis(1, &[0.0, 1.0, 2.0], false, false),
            ],
            vec![0.0; 6],
        );
        assert!(t2.at(&[0.5, f64::NAN]).is_nan());
    }

    #[test]
    fn limits_apply_before_extrapolation() {
        let mut a = axis(0, &[0.0, 1.0], true, true);
        a.min = -0.5;
        a.max = 2.0;
        let t = Lookup::new(vec![a], vec![0.0, 10.0]);
        assert_eq!(t.at(&[-3.0]), -5.0);
        assert_eq!(t.at(&[7.0]), 20.0);
    }

    #[test]
    fn three_d_is_exact_on_a_trilinear_function() {
        // f = 1 + 2x − y + 0.5·z + x·y·z is multilinear, so interpolation reproduces it.
        let f = |x: f64, y: f64, z: f64| 1.0 + 2.0 * x - y + 0.5 * z + x * y * z;
        let (xs, ys, zs) = ([0.0, 1.0, 4.0], [-1.0, 2.0], [0.0, 0.5, 1.0, 3.0]);
        let mut values = Vec::new();
        for &x in &xs {
            for &y in &ys {
                for &z in &zs {
                    values.push(f(x, y, z));
                }
            }
        }
        let t = Lookup::new(
            vec![
                axis(2, &xs, false, false),
                axis(0, &ys, false, false),
                axis(1, &zs, false, false),
            ],
            values,
        );
        for (x, y, z) in [
            (0.3, 0.1, 0.7),
            (2.5, -0.5, 2.0),
            (4.0, 2.0, 3.0),
            (0.0, -1.0, 0.0),
        ] {
            let got = t.at(&[y, z, x]);
            assert!((got - f(x, y, z)).abs() < 1e-12, "{got} vs {}", f(x, y, z));
        }
    }

    #[test]
    fn one_point_axis_is_constant_along_it() {
        let t = Lookup::new(
            vec![
                axis(0, &[5.0], false, false),
                axis(1, &[0.0, 1.0], false, false),
            ],
            vec![2.0, 4.0],
        );
        assert_eq!(t.at(&[-100.0, 0.25]), 2.5);
    }
}
