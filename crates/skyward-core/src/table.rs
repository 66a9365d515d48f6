//! Linear-interpolation lookup tables in one, two and three dimensions.
//!
//! Breakpoint axes must be finite, strictly increasing and have **at least two points**
//! (a one-point axis is rejected rather than silently treated as constant: give two equal
//! values on a two-point axis to make a table constant along an axis). Table values must be
//! finite. Queries outside an axis follow the table's explicit [`OutOfRange`] policy — a table
//! never extrapolates. Lookup is a binary search per axis; `eval` never allocates.
//!
//! Units are whatever the caller's axes and values use; Skyward tables are SI (e.g. α in rad,
//! Mach dimensionless, altitude m).

use crate::error::TableError;

/// What a table does with a query argument outside its axis range.
#[derive(serde::Deserialize, serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum OutOfRange {
    /// Clamp the argument to the nearest end of the axis (hold the edge value).
    Clamp,
    /// Return [`TableError::OutOfRange`].
    Error,
}

/// Minimum number of breakpoints per axis.
pub const MIN_AXIS_POINTS: usize = 2;

fn validate_axis(axis: usize, points: &[f64]) -> Result<(), TableError> {
    if points.len() < MIN_AXIS_POINTS {
        return Err(TableError::AxisTooShort {
            axis,
            found: points.len(),
            min: MIN_AXIS_POINTS,
        });
    }
    for (index, &value) in points.iter().enumerate() {
        if !value.is_finite() {
            return Err(TableError::NonFinite {
                axis: Some(axis),
                index,
                value,
            });
        }
        if index > 0 && value <= points[index - 1] {
            return Err(TableError::AxisNotIncreasing {
                axis,
                index,
                previous: points[index - 1],
                value,
            });
        }
    }
    Ok(())
}

fn validate_values(values: &[f64], expected: usize) -> Result<(), TableError> {
    if values.len() != expected {
        return Err(TableError::SizeMismatch {
            expected,
            found: values.len(),
        });
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(TableError::NonFinite {
            axis: None,
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}

/// Segment index `i` (so the query lies in `[points[i], points[i+1]]`) and weight `t ∈ [0, 1]`.
#[inline]
fn locate(
    axis: usize,
    points: &[f64],
    value: f64,
    policy: OutOfRange,
) -> Result<(usize, f64), TableError> {
    if !value.is_finite() {
        return Err(TableError::NonFiniteQuery { axis, value });
    }
    let n = points.len();
    let (min, max) = (points[0], points[n - 1]);
    if value < min || value > max {
        return match policy {
            OutOfRange::Clamp if value < min => Ok((0, 0.0)),
            OutOfRange::Clamp => Ok((n - 2, 1.0)),
            OutOfRange::Error => Err(TableError::OutOfRange {
                axis,
                value,
                min,
                max,
            }),
        };
    }
    let i = points
        .partition_point(|&p| p <= value)
        .saturating_sub(1)
        .min(n - 2);
    let t = (value - points[i]) / (points[i + 1] - points[i]);
    Ok((i, t))
}

/// `(1 − t)·a + t·b`: exact at t = 0 and t = 1, so tables reproduce their nodes exactly.
#[inline]
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    (1.0 - t) * a + t * b
}

/// A 1-D table `y(x)` with linear interpolation.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1D {
    x: Vec<f64>,
    y: Vec<f64>,
    policy: OutOfRange,
}

impl Table1D {
    /// Builds a table from breakpoints `x` (axis 0) and values `y` (`y.len() == x.len()`).
    pub fn new(x: Vec<f64>, y: Vec<f64>, policy: OutOfRange) -> Result<Self, TableError> {
        validate_axis(0, &x)?;
        validate_values(&y, x.len())?;
        Ok(Self { x, y, policy })
    }

    /// Interpolated value at `x`.
    pub fn eval(&self, x: f64) -> Result<f64, TableError> {
        let (i, t) = locate(0, &self.x, x, self.policy)?;
        Ok(lerp(self.y[i], self.y[i + 1], t))
    }

    /// Breakpoints of the axis.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Table values, one per breakpoint.
    pub fn values(&self) -> &[f64] {
        &self.y
    }
    /// Out-of-range policy.
    pub fn policy(&self) -> OutOfRange {
        self.policy
    }
}

/// A located query point of a [`Table2D`]: segment indices and weights on both axes
/// ([`Table2D::locate`]), reusable by every table on the same axes ([`Table2D::eval_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell2D {
    /// Segment index on axis 0.
    pub i: usize,
    /// Segment index on axis 1.
    pub j: usize,
    /// Weight on axis 0, in [0, 1].
    pub tx: f64,
    /// Weight on axis 1, in [0, 1].
    pub ty: f64,
}

/// A 2-D table `v(x, y)` with bilinear interpolation.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2D {
    x: Vec<f64>,
    y: Vec<f64>,
    values: Vec<f64>,
    policy: OutOfRange,
}

impl Table2D {
    /// Builds a table from axes `x` (axis 0), `y` (axis 1) and row-major `values`,
    /// `v(x[ix], y[iy]) = values[ix * y.len() + iy]`.
    pub fn new(
        x: Vec<f64>,
        y: Vec<f64>,
        values: Vec<f64>,
        policy: OutOfRange,
    ) -> Result<Self, TableError> {
        validate_axis(0, &x)?;
        validate_axis(1, &y)?;
        validate_values(&values, x.len() * y.len())?;
        Ok(Self {
            x,
            y,
            values,
            policy,
        })
    }

    /// Bilinearly interpolated value at `(x, y)`.
    pub fn eval(&self, x: f64, y: f64) -> Result<f64, TableError> {
        let (i, tx) = locate(0, &self.x, x, self.policy)?;
        let (j, ty) = locate(1, &self.y, y, self.policy)?;
        let ny = self.y.len();
        let v = &self.values;
        let r0 = i * ny + j;
        let r1 = r0 + ny;
        Ok(lerp(
            lerp(v[r0], v[r0 + 1], ty),
            lerp(v[r1], v[r1 + 1], ty),
            tx,
        ))
    }

    /// The cell of `(x, y)` on this table's axes (segment indices and weights, after the
    /// out-of-range policy), so several tables on the same axes share one search:
    /// `t.eval_at(&t.locate(x, y)?)` equals `t.eval(x, y)` bit for bit.
    ///
    /// # Errors
    /// As [`Table2D::eval`].
    #[inline]
    pub fn locate(&self, x: f64, y: f64) -> Result<Cell2D, TableError> {
        let (i, tx) = locate(0, &self.x, x, self.policy)?;
        let (j, ty) = locate(1, &self.y, y, self.policy)?;
        Ok(Cell2D { i, j, tx, ty })
    }

    /// The interpolated value in `cell`, located on a table with the same axes
    /// ([`Table2D::same_axes`]).
    ///
    /// # Errors
    /// [`TableError::SizeMismatch`] if the cell lies outside this table (other axes).
    #[inline]
    pub fn eval_at(&self, cell: &Cell2D) -> Result<f64, TableError> {
        let ny = self.y.len();
        if cell.i + 1 >= self.x.len() || cell.j + 1 >= ny {
            return Err(TableError::SizeMismatch {
                expected: self.values.len(),
                found: (cell.i + 2) * ny.max(cell.j + 2),
            });
        }
        let v = &self.values;
        let r0 = cell.i * ny + cell.j;
        let r1 = r0 + ny;
        Ok(lerp(
            lerp(v[r0], v[r0 + 1], cell.ty),
            lerp(v[r1], v[r1 + 1], cell.ty),
            cell.tx,
        ))
    }

    /// `true` when `other` has the same breakpoints and out-of-range policy, so a
    /// [`Cell2D`] located on one is valid on the other.
    pub fn same_axes(&self, other: &Table2D) -> bool {
        self.x == other.x && self.y == other.y && self.policy == other.policy
    }

    /// Breakpoints of axis 0.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Breakpoints of axis 1.
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// Row-major values, index `ix * ny + iy`.
    pub fn values(&self) -> &[f64] {
        &self.values
    }
    /// Out-of-range policy.
    pub fn policy(&self) -> OutOfRange {
        self.policy
    }
}

/// A 3-D table `v(x, y, z)` with trilinear interpolation.
#[derive(Debug, Clone, PartialEq)]
pub struct Table3D {
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    values: Vec<f64>,
    policy: OutOfRange,
}

impl Table3D {
    /// Builds a table from axes `x`, `y`, `z` (axes 0, 1, 2) and row-major `values`,
    /// `v(x[ix], y[iy], z[iz]) = values[(ix * ny + iy) * nz + iz]`.
    pub fn new(
        x: Vec<f64>,
        y: Vec<f64>,
        z: Vec<f64>,
        values: Vec<f64>,
        policy: OutOfRange,
    ) -> Result<Self, TableError> {
        validate_axis(0, &x)?;
        validate_axis(1, &y)?;
        validate_axis(2, &z)?;
        validate_values(&values, x.len() * y.len() * z.len())?;
        Ok(Self {
            x,
            y,
            z,
            values,
            policy,
        })
    }

    /// Trilinearly interpolated value at `(x, y, z)`.
    pub fn eval(&self, x: f64, y: f64, z: f64) -> Result<f64, TableError> {
        let (i, tx) = locate(0, &self.x, x, self.policy)?;
        let (j, ty) = locate(1, &self.y, y, self.policy)?;
        let (k, tz) = locate(2, &self.z, z, self.policy)?;
        let (ny, nz) = (self.y.len(), self.z.len());
        let v = &self.values;
        let at = |i: usize, j: usize| {
            let b = (i * ny + j) * nz + k;
            lerp(v[b], v[b + 1], tz)
        };
        let plane = |i: usize| lerp(at(i, j), at(i, j + 1), ty);
        Ok(lerp(plane(i), plane(i + 1), tx))
    }

    /// Breakpoints of axis 0.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Breakpoints of axis 1.
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// Breakpoints of axis 2.
    pub fn z(&self) -> &[f64] {
        &self.z
    }
    /// Row-major values, index `(ix * ny + iy) * nz + iz`.
    pub fn values(&self) -> &[f64] {
        &self.values
    }
    /// Out-of-range policy.
    pub fn policy(&self) -> OutOfRange {
        self.policy
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_d_hand_values() {
        let t = Table1D::new(
            vec![0.0, 1.0, 3.0],
            vec![10.0, 20.0, 0.0],
            OutOfRange::Error,
        )
        .unwrap();
        assert_eq!(t.eval(0.0).unwrap(), 10.0);
        assert_eq!(t.eval(0.5).unwrap(), 15.0);
        assert_eq!(t.eval(1.0).unwrap(), 20.0);
        assert_eq!(t.eval(2.0).unwrap(), 10.0);
        assert_eq!(t.eval(3.0).unwrap(), 0.0);
        assert_eq!(
            t.eval(3.5),
            Err(TableError::OutOfRange {
                axis: 0,
                value: 3.5,
                min: 0.0,
                max: 3.0
            })
        );
        assert!(matches!(
            t.eval(f64::NAN),
            Err(TableError::NonFiniteQuery { axis: 0, .. })
        ));
    }

    #[test]
    fn clamp_holds_edge_values() {
        let t = Table1D::new(vec![0.0, 1.0], vec![10.0, 20.0], OutOfRange::Clamp).unwrap();
        assert_eq!(t.eval(-5.0).unwrap(), 10.0);
        assert_eq!(t.eval(5.0).unwrap(), 20.0);
    }

    #[test]
    fn two_d_bilinear_hand_value() {
        // v = x + 10 y on a 2×3 grid is reproduced exactly (bilinear).
        let x = vec![0.0, 2.0];
        let y = vec![0.0, 1.0, 4.0];
        let values: Vec<f64> = x
            .iter()
            .flat_map(|&a| y.iter().map(move |&b| a + 10.0 * b))
            .collect();
        let t = Table2D::new(x, y, values, OutOfRange::Error).unwrap();
        assert!((t.eval(1.0, 2.5).unwrap() - 26.0).abs() < 1e-12);
        assert_eq!(t.eval(2.0, 4.0).unwrap(), 42.0);
        assert!(matches!(
            t.eval(1.0, 5.0),
            Err(TableError::OutOfRange { axis: 1, .. })
        ));
    }

    #[test]
    fn three_d_trilinear_hand_value() {
        let ax = vec![0.0, 1.0];
        let mut values = Vec::new();
        for &a in &ax {
            for &b in &ax {
                for &c in &ax {
                    values.push(a + 2.0 * b + 4.0 * c);
                }
            }
        }
        let t = Table3D::new(ax.clone(), ax.clone(), ax, values, OutOfRange::Error).unwrap();
        assert!((t.eval(0.5, 0.25, 0.75).unwrap() - (0.5 + 0.5 + 3.0)).abs() < 1e-12);
        assert!(matches!(
            t.eval(0.5, 0.5, -1.0),
            Err(TableError::OutOfRange { axis: 2, .. })
        ));
    }

    #[test]
    fn validation_errors_carry_context() {
        assert_eq!(
            Table1D::new(vec![0.0, 2.0, 1.0], vec![0.0; 3], OutOfRange::Clamp),
            Err(TableError::AxisNotIncreasing {
                axis: 0,
                index: 2,
                previous: 2.0,
                value: 1.0
            })
        );
        assert_eq!(
            Table2D::new(
                vec![0.0, 1.0],
                vec![0.0, 1.0, 2.0],
                vec![0.0; 5],
                OutOfRange::Clamp
            ),
            Err(TableError::SizeMismatch {
                expected: 6,
                found: 5
            })
        );
        assert_eq!(
            Table1D::new(vec![0.0], vec![0.0], OutOfRange::Clamp),
            Err(TableError::AxisTooShort {
                axis: 0,
                found: 1,
                min: 2
            })
        );
        assert!(matches!(
            Table2D::new(
                vec![0.0, 1.0],
                vec![0.0, f64::INFINITY],
                vec![0.0; 4],
                OutOfRange::Clamp
            ),
            Err(TableError::NonFinite {
                axis: Some(1),
                index: 1,
                ..
            })
        ));
        assert!(matches!(
            Table1D::new(vec![0.0, 1.0], vec![0.0, f64::NAN], OutOfRange::Clamp),
            Err(TableError::NonFinite {
                axis: None,
                index: 1,
                ..
            })
        ));
    }

    #[test]
    fn located_cell_is_shared_by_tables_on_the_same_axes() {
        let x = vec![0.0, 1.0, 2.0];
        let y = vec![0.0, 10.0];
        let a = Table2D::new(
            x.clone(),
            y.clone(),
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            OutOfRange::Clamp,
        )
        .unwrap();
        let b = Table2D::new(x, y, vec![0.5, 0.1, 0.7, 0.3, 0.2, 0.9], OutOfRange::Clamp).unwrap();
        assert!(a.same_axes(&b));
        for (qx, qy) in [(0.3, 4.0), (1.0, 10.0), (2.5, -1.0), (0.0, 0.0)] {
            let cell = a.locate(qx, qy).unwrap();
            assert_eq!(a.eval_at(&cell).unwrap(), a.eval(qx, qy).unwrap());
            assert_eq!(b.eval_at(&cell).unwrap(), b.eval(qx, qy).unwrap());
        }
        // A cell from larger axes is refused, not a panic.
        let big = Table2D::new(
            vec![0.0, 1.0, 2.0, 3.0],
            vec![0.0, 1.0],
            vec![0.0; 8],
            OutOfRange::Clamp,
        )
        .unwrap();
        let far = big.locate(2.5, 0.5).unwrap();
        assert!(matches!(
            a.eval_at(&far),
            Err(TableError::SizeMismatch { .. })
        ));
        assert!(!a.same_axes(&big));
    }
}
