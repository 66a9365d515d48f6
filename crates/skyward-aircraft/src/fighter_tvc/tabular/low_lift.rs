//! The low-lift part of the tabular drag polar as one least-squares parabola per row
//! ([`LowLiftFit`]).
//!
//! The seed says its tabulated polars "exhibit the same trends as the ... parabolic drag
//! polar" (seed 001 §III, eq 16). The recovered rows are printed to four decimals (0.0001) at
//! C_L steps of 0.05, so the chord between two cells at small C_L, where the rows change by
//! 0.0002–0.002 per step, is a poor estimate of the local slope dC_D/dC_L: it jumps at every
//! cell and can be several times the slope of the smooth curve through the neighbouring
//! cells. That slope is what the nozzle optimum at 1 g turns on (tan ε* ≈ dC_D/dC_L, spec
//! §13.3), so below `fit_cl_max` each row is read as its least-squares parabola
//! C_D = a + b·C_L + c·C_L² through the cells with C_L ≤ `fit_cl_max`, blended into the
//! table by a smoothstep between `blend_from_cl` and `fit_cl_max`. The coefficients are
//! linear in Mach between the rows (as the table's values are) and held outside.

use nalgebra::{DMatrix, DVector};
use skyward_core::table::{OutOfRange, Table1D};
use skyward_core::TableError;

use super::file::LowLiftFit;

/// The fitted parabolas of every polar row and the blend range.
#[derive(Debug, Clone, PartialEq)]
pub struct LowLiftPolar {
    /// a(M), b(M), c(M) of C_D = a + b·C_L + c·C_L².
    coefficients: [Table1D; 3],
    /// C_L below which the parabola alone is used.
    blend_from_cl: f64,
    /// C_L from which the table alone is used.
    fit_cl_max: f64,
}

/// Least-squares a, b, c of C_D = a + b·C_L + c·C_L² through the (C_L, C_D) cells (nalgebra's
/// SVD; a validated file has at least [`LowLiftFit::MIN_CELLS`] distinct C_L).
fn parabola(cells: &[(f64, f64)]) -> [f64; 3] {
    let a = DMatrix::from_fn(cells.len(), 3, |i, j| cells[i].0.powi(j as i32));
    let b = DVector::from_iterator(cells.len(), cells.iter().map(|c| c.1));
    match a.svd(true, true).solve(&b, 1e-14) {
        Ok(x) => [x[0], x[1], x[2]],
        Err(_) => [f64::NAN; 3],
    }
}

impl LowLiftPolar {
    /// Fit every row of the polar (`rows[i]` at `mach[i]`, one value per `cl`).
    ///
    /// # Errors
    /// [`TableError`] only for a file that was not validated.
    pub fn fit(
        mach: &[f64],
        cl: &[f64],
        rows: &[Vec<f64>],
        fit: &LowLiftFit,
    ) -> Result<Self, TableError> {
        let mut columns: [Vec<f64>; 3] = Default::default();
        for row in rows {
            let cells: Vec<(f64, f64)> = cl
                .iter()
                .zip(row)
                .filter(|(c, _)| **c <= fit.fit_cl_max)
                .map(|(c, v)| (*c, *v))
                .collect();
            for (column, k) in columns.iter_mut().zip(parabola(&cells)) {
                column.push(k);
            }
        }
        let table = |v: Vec<f64>| Table1D::new(mach.to_vec(), v, OutOfRange::Clamp);
        let [a, b, c] = columns;
        Ok(Self {
            coefficients: [table(a)?, table(b)?, table(c)?],
            blend_from_cl: fit.blend_from_cl,
            fit_cl_max: fit.fit_cl_max,
        })
    }

    /// The parabola's C_D at (C_L, M).
    pub fn parabola_cd(&self, cl: f64, mach: f64) -> f64 {
        let [a, b, c] = self
            .coefficients
            .each_ref()
            .map(|t| t.eval(mach).unwrap_or(f64::NAN));
        a + cl * (b + cl * c)
    }

    /// The polar at (C_L, M) given the table's value there: the parabola below
    /// `blend_from_cl`, `table_cd` from `fit_cl_max` on, and w·parabola + (1 − w)·table
    /// between, with w = 1 − (3u² − 2u³), u the position in the blend range.
    pub fn blend(&self, cl: f64, mach: f64, table_cd: f64) -> f64 {
        if cl >= self.fit_cl_max {
            return table_cd;
        }
        let p = self.parabola_cd(cl, mach);
        if cl <= self.blend_from_cl {
            return p;
        }
        let u = (cl - self.blend_from_cl) / (self.fit_cl_max - self.blend_from_cl);
        let w = 1.0 - u * u * (3.0 - 2.0 * u);
        w * p + (1.0 - w) * table_cd
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fit(cl_max: f64, from: f64) -> LowLiftFit {
        LowLiftFit {
            fit_cl_max: cl_max,
            blend_from_cl: from,
            provenance: String::new(),
        }
    }

    /// Rows that are parabolas are returned exactly, at and between the Mach rows, and the
    /// blend is continuous at both ends.
    #[test]
    fn a_parabolic_row_is_fitted_exactly_and_blends_continuously() {
        let cl: Vec<f64> = (0..12).map(|i| 0.05 * f64::from(i)).collect();
        let row = |a: f64, b: f64, c: f64| -> Vec<f64> {
            cl.iter().map(|x| a + b * x + c * x * x).collect()
        };
        let rows = vec![row(0.02, -0.01, 0.15), row(0.04, 0.0, 0.35)];
        let p = LowLiftPolar::fit(&[0.8, 1.2], &cl, &rows, &fit(0.4, 0.3)).unwrap();
        for x in [0.0, 0.07, 0.2, 0.3] {
            let at_08 = 0.02 - 0.01 * x + 0.15 * x * x;
            let at_12 = 0.04 + 0.35 * x * x;
            assert!((p.blend(x, 0.8, 9.0) - at_08).abs() < 1e-14);
            assert!((p.blend(x, 1.0, 9.0) - 0.5 * (at_08 + at_12)).abs() < 1e-14);
            assert!((p.blend(x, 1.5, 9.0) - at_12).abs() < 1e-14);
        }
        // Continuity at the blend ends (table value 1.0 stands in for the table).
        assert!((p.blend(0.4 - 1e-9, 0.8, 1.0) - 1.0).abs() < 1e-6);
        assert_eq!(p.blend(0.4, 0.8, 1.0), 1.0);
        let at_from = p.parabola_cd(0.3, 0.8);
        assert!((p.blend(0.3 + 1e-9, 0.8, 1.0) - at_from).abs() < 1e-6);
    }

    /// The least-squares parabola of noisy cells: the normal equations hold (residuals
    /// orthogonal to 1, C_L, C_L²), computed here independently of the SVD.
    #[test]
    fn the_fit_is_the_least_squares_parabola() {
        let cells = [
            (0.0, 0.0394),
            (0.05, 0.0369),
            (0.1, 0.0389),
            (0.15, 0.0407),
            (0.2, 0.0438),
            (0.25, 0.0500333),
            (0.3, 0.0562667),
            (0.35, 0.0625),
            (0.4, 0.0728),
        ];
        let [a, b, c] = parabola(&cells);
        for k in 0..3 {
            let dot: f64 = cells
                .iter()
                .map(|(x, y)| (a + b * x + c * x * x - y) * x.powi(k))
                .sum();
            assert!(dot.abs() < 1e-14, "{k}: {dot}");
        }
        // Row 8 of table A02: C_D,min 0.0380 at C_L 0.051, K = 0.285 (VALIDATION.md).
        assert!((c - 0.285).abs() < 5e-4, "{c}");
        assert!((-b / (2.0 * c) - 0.051).abs() < 5e-4);
    }

    /// The bundled file's `[aero.polar.low_lift]` is validated with the field path: a blend
    /// start at or above `fit_cl_max`, a fit limit beyond the polar's C_L axis or with fewer
    /// than four cells; without the section the file still loads (linear in C_L).
    #[test]
    fn the_low_lift_section_is_validated_and_optional() {
        use crate::fighter_tvc::{FighterTvcFile, F15_STOL_FILE, F15_STOL_TOML};
        let with = |from: &str, to: &str| {
            assert!(F15_STOL_TOML.contains(from), "{from}");
            skyward_data::parse_toml::<FighterTvcFile>(
                &F15_STOL_TOML.replace(from, to),
                F15_STOL_FILE,
            )
        };
        let err = with("blend_from_cl = 0.3", "blend_from_cl = 0.4")
            .unwrap_err()
            .to_string();
        assert!(err.contains("aero.polar.low_lift.blend_from_cl"), "{err}");
        assert!(err.contains("fit_cl_max 0.4"), "{err}");
        let err = with("fit_cl_max = 0.4", "fit_cl_max = 3.0")
            .unwrap_err()
            .to_string();
        assert!(err.contains("aero.polar.low_lift.fit_cl_max"), "{err}");
        let err = with(
            "fit_cl_max = 0.4\nblend_from_cl = 0.3",
            "fit_cl_max = 0.12\nblend_from_cl = 0.1",
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("at least 4 polar C_L breakpoints"), "{err}");
        let start = F15_STOL_TOML.find("[aero.polar.low_lift]").unwrap();
        let end = start + F15_STOL_TOML[start..].find("\n\n").unwrap();
        let without = format!("{}{}", &F15_STOL_TOML[..start], &F15_STOL_TOML[end + 2..]);
        let file: FighterTvcFile = skyward_data::parse_toml(&without, F15_STOL_FILE).unwrap();
        assert!(file.aero.polar.low_lift.is_none());
        assert!(file.to_si().unwrap().low_lift.is_none());
    }
}
