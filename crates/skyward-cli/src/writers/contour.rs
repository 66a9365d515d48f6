//! Isolines of a field sampled on a uniform grid, for SVG charts: marching squares from the
//! `contour` crate (linear interpolation along cell edges), mapped to data coordinates and cut
//! where the field is masked out.
//!
//! The crate follows d3-contour: the value of grid index `k` sits at contour coordinate
//! `k + 0.5`, and rings close around the grid's border half a cell outside the data. Here a
//! vertex is kept only inside the sampled rectangle and on an unmasked, finite cell, so a line
//! stops at the border and at the edge of the attainable region instead of running along it;
//! each isoline comes back as polyline pieces.

use contour::ContourBuilder;

/// A field on a uniform grid, row-major: `values[row · columns + column]`, column `i` at
/// `x_min + i·x_step`, row `j` at `y_min + j·y_step`.
#[derive(Debug, Clone, Copy)]
pub struct GridField<'a> {
    /// Values (NaN: undefined there).
    pub values: &'a [f64],
    /// Number of columns (x values).
    pub columns: usize,
    /// Number of rows (y values).
    pub rows: usize,
    /// x of column 0.
    pub x_min: f64,
    /// x spacing.
    pub x_step: f64,
    /// y of row 0.
    pub y_min: f64,
    /// y spacing.
    pub y_step: f64,
    /// Cells to keep (same layout as `values`); `None` keeps every finite cell.
    pub keep: Option<&'a [bool]>,
}

/// One isoline: its level and its pieces, each a polyline in data coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Isoline {
    /// The field value along the line.
    pub level: f64,
    /// Polyline pieces.
    pub pieces: Vec<Vec<(f64, f64)>>,
}

impl Isoline {
    /// All pieces as one point list with a NaN point between pieces (the SVG writer breaks a
    /// line at non-finite points).
    pub fn points_with_breaks(&self) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        for piece in &self.pieces {
            if !out.is_empty() {
                out.push((f64::NAN, f64::NAN));
            }
            out.extend_from_slice(piece);
        }
        out
    }

    /// A point near the middle of the longest piece (where to put the level's label).
    pub fn label_point(&self) -> Option<(f64, f64)> {
        let piece = self.pieces.iter().max_by_key(|p| p.len())?;
        piece.get(piece.len() / 2).copied()
    }

    /// The middle point of every piece of at least `min_points` points (labels for each).
    pub fn label_points(&self, min_points: usize) -> Vec<(f64, f64)> {
        self.pieces
            .iter()
            .filter(|p| p.len() >= min_points.max(1))
            .map(|p| p[p.len() / 2])
            .collect()
    }
}

/// The isolines of `field` at `levels` (pieces of fewer than two points dropped).
///
/// # Errors
/// A message when the field's size does not match `columns × rows` (or either is below 2).
pub fn isolines(field: &GridField<'_>, levels: &[f64]) -> Result<Vec<Isoline>, String> {
    let (nx, ny) = (field.columns, field.rows);
    if nx < 2 || ny < 2 || field.values.len() != nx * ny {
        return Err(format!(
            "field of {} values is not a {nx} × {ny} grid of at least 2 × 2",
            field.values.len()
        ));
    }
    if field.keep.is_some_and(|k| k.len() != nx * ny) {
        return Err("mask size differs from the field's".to_string());
    }
    let lines = ContourBuilder::new(nx, ny, true)
        .lines(field.values, levels)
        .map_err(|e| format!("contouring failed: {e:?}"))?;
    let keep_vertex = |cx: f64, cy: f64| -> bool {
        // Data index of the vertex; the sampled rectangle is 0…n−1.
        let (i, j) = (cx - 0.5, cy - 0.5);
        if !(i.is_finite() && j.is_finite())
            || i < -1e-9
            || j < -1e-9
            || i > (nx - 1) as f64 + 1e-9
            || j > (ny - 1) as f64 + 1e-9
        {
            return false;
        }
        let k = (j.round() as usize).min(ny - 1) * nx + (i.round() as usize).min(nx - 1);
        field.keep.map_or(true, |keep| keep[k]) && field.values[k].is_finite()
    };
    Ok(lines
        .into_iter()
        .map(|line| {
            let level = line.threshold();
            let mut pieces = Vec::new();
            for ring in line.geometry().0.iter() {
                let mut piece: Vec<(f64, f64)> = Vec::new();
                for c in ring.0.iter() {
                    if keep_vertex(c.x, c.y) {
                        piece.push((
                            field.x_min + (c.x - 0.5) * field.x_step,
                            field.y_min + (c.y - 0.5) * field.y_step,
                        ));
                    } else if !piece.is_empty() {
                        pieces.push(std::mem::take(&mut piece));
                    }
                }
                pieces.push(piece);
            }
            pieces.retain(|p| p.len() >= 2);
            Isoline { level, pieces }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f(x, y) = x + y on a 5 × 4 grid: the isoline f = 3 is the straight line x + y = 3
    /// (exact under linear interpolation), inside the sampled rectangle only.
    #[test]
    fn plane_isoline_is_exact_and_stays_inside_the_grid() {
        let (nx, ny) = (5, 4);
        let values: Vec<f64> = (0..nx * ny)
            .map(|k| (k % nx) as f64 * 0.5 + 10.0 * (k / nx) as f64 * 0.1)
            .collect();
        // x = 0.5·i, y = 1·j (y_min 0, y_step 1): f = x + y.
        let field = GridField {
            values: &values,
            columns: nx,
            rows: ny,
            x_min: 0.0,
            x_step: 0.5,
            y_min: 0.0,
            y_step: 1.0,
            keep: None,
        };
        let lines = isolines(&field, &[1.75]).unwrap();
        assert_eq!(lines.len(), 1);
        let pts: Vec<_> = lines[0].pieces.iter().flatten().collect();
        assert!(pts.len() >= 3, "{pts:?}");
        for &&(x, y) in &pts {
            assert!((x + y - 1.75).abs() < 1e-12, "({x}, {y})");
            assert!(
                (0.0..=2.0).contains(&x) && (0.0..=3.0).contains(&y),
                "({x}, {y})"
            );
        }
        assert!(lines[0].label_point().is_some());
    }

    #[test]
    fn masked_cells_cut_the_line_and_bad_sizes_are_errors() {
        let (nx, ny) = (6, 3);
        let values: Vec<f64> = (0..nx * ny).map(|k| (k / nx) as f64).collect();
        let keep: Vec<bool> = (0..nx * ny).map(|k| k % nx != 3).collect();
        let field = GridField {
            values: &values,
            columns: nx,
            rows: ny,
            x_min: 0.0,
            x_step: 1.0,
            y_min: 0.0,
            y_step: 1.0,
            keep: Some(&keep),
        };
        let lines = isolines(&field, &[0.5]).unwrap();
        // The horizontal line y = 0.5 is cut at column 3 into two pieces.
        assert_eq!(lines[0].pieces.len(), 2, "{:?}", lines[0].pieces);
        for p in lines[0].pieces.iter().flatten() {
            assert!(
                (p.1 - 0.5).abs() < 1e-12 && (p.0 - 3.0).abs() > 0.4,
                "{p:?}"
            );
        }
        let broken = lines[0].points_with_breaks();
        assert_eq!(broken.iter().filter(|p| p.0.is_nan()).count(), 1);
        let bad = GridField {
            columns: 5,
            ..field
        };
        assert!(isolines(&bad, &[0.5]).is_err());
    }
}
