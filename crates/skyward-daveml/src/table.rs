//! Gridded function tables: multilinear interpolation in any number of dimensions, with the
//! DAVE-ML `function`'s per-argument limits and extrapolation rules.
//!
//! DAVE-ML 2.0 `independentVarRef`: the argument is first limited to `[min, max]` (when given);
//! then, outside the breakpoints, `extrapolate="neither"` (the default) holds the edge value,
//! `"min"` extrapolates linearly below the first breakpoint, `"max"` above the last, `"both"`
//! both ways (from the end segment). Inside, the table is multilinear over the 2ᴺ corners of
//! the cell; a one-point axis is constant along that axis. The data are stored with the last
//! breakpoint set varying fastest (DAVE-ML's order).
//!
//! Why not `skyward_core::table`: core's tables are 1-, 2- and 3-D and never extrapolate (their
//! `OutOfRange` is clamp or error); a DAVE-ML file needs any dimension count and per-argument,
//! per-side linear extrapolation, so the lookup is written here once for every dimension.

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
}

impl Axis {
    /// Segment start `i` and weight `t` (the query is `points[i] + t·(points[i+1] − points[i])`;
    /// `t` outside `[0, 1]` only when extrapolating). A one-point axis gives `(0, 0)`.
    #[inline]
    fn locate(&self, x: f64) -> (usize, f64) {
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
            // Last breakpoint ≤ x, inside (0, n − 1).
            p.partition_point(|&b| b <= x) - 1
        };
        (i, (x - p[i]) / (p[i + 1] - p[i]))
    }
}

/// A compiled `function`: its arguments and its table's data.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Lookup {
    /// The arguments, in the table's dimension order.
    pub axes: Vec<Axis>,
    /// Values, last axis fastest; length = product of the axis lengths.
    pub values: Vec<f64>,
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
            axes,
            values,
            steps,
            strides,
        }
    }

    /// Number of dimensions.
    pub fn dims(&self) -> usize {
        self.axes.len()
    }

    /// The table's value at the arguments `vars[axis.var]`; `weights` is scratch of at least
    /// [`Lookup::dims`] entries. Allocates nothing.
    #[inline]
    pub fn eval(&self, vars: &[f64], weights: &mut [f64]) -> f64 {
        let dims = self.axes.len();
        let mut base = 0;
        for (d, axis) in self.axes.iter().enumerate() {
            let (i, t) = axis.locate(vars[axis.var]);
            base += i * self.strides[d];
            weights[d] = t;
        }
        if dims == 1 {
            let t = weights[0];
            let a = self.values[base];
            let b = self.values[base + self.steps[0]];
            return a + t * (b - a);
        }
        let mut sum = 0.0;
        for corner in 0..(1usize << dims) {
            let mut w = 1.0;
            let mut offset = base;
            for (d, &t) in weights[..dims].iter().enumerate() {
                if corner >> d & 1 == 1 {
                    w *= t;
                    offset += self.steps[d];
                } else {
                    w *= 1.0 - t;
                }
            }
            sum += w * self.values[offset];
        }
        sum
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
        }
    }

    #[test]
    fn one_d_interpolates_holds_and_extrapolates_per_side() {
        let hold = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], false, false)],
            vec![0.0, 2.0, 3.0],
        );
        let mut w = [0.0];
        assert_eq!(hold.eval(&[0.5], &mut w), 1.0);
        assert_eq!(hold.eval(&[2.0], &mut w), 2.5);
        assert_eq!(hold.eval(&[-1.0], &mut w), 0.0);
        assert_eq!(hold.eval(&[9.0], &mut w), 3.0);
        let both = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], true, true)],
            vec![0.0, 2.0, 3.0],
        );
        assert_eq!(both.eval(&[-1.0], &mut w), -2.0);
        assert_eq!(both.eval(&[5.0], &mut w), 4.0);
        let low_only = Lookup::new(
            vec![axis(0, &[0.0, 1.0, 3.0], true, false)],
            vec![0.0, 2.0, 3.0],
        );
        assert_eq!(low_only.eval(&[-1.0], &mut w), -2.0);
        assert_eq!(low_only.eval(&[5.0], &mut w), 3.0);
    }

    #[test]
    fn limits_apply_before_extrapolation() {
        let mut a = axis(0, &[0.0, 1.0], true, true);
        a.min = -0.5;
        a.max = 2.0;
        let t = Lookup::new(vec![a], vec![0.0, 10.0]);
        let mut w = [0.0];
        assert_eq!(t.eval(&[-3.0], &mut w), -5.0);
        assert_eq!(t.eval(&[7.0], &mut w), 20.0);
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
        let mut w = [0.0; 3];
        for (x, y, z) in [
            (0.3, 0.1, 0.7),
            (2.5, -0.5, 2.0),
            (4.0, 2.0, 3.0),
            (0.0, -1.0, 0.0),
        ] {
            let got = t.eval(&[y, z, x], &mut w);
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
        let mut w = [0.0; 2];
        assert_eq!(t.eval(&[-100.0, 0.25], &mut w), 2.5);
    }
}
