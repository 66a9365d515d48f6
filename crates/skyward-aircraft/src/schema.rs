//! Shared TOML building blocks every aircraft file uses: geometry, mass properties and
//! lookup-table specs.
//!
//! Field names carry the file's units (`wing_area_ft2`, `weight_lb`, `ixx_slug_ft2`,
//! style §3); `to_si()` converts once, at this boundary, into SI structs (`wing_area_m2`,
//! `mass_kg`, `ixx_kg_m2`). Every type rejects unknown fields and implements [`Validate`].

use serde::{Deserialize, Serialize};
use skyward_core::table::{OutOfRange, Table1D, Table2D};
use skyward_core::units::{G0_M_S2, KG_M2_PER_SLUG_FT2, KG_PER_LB, M2_PER_FT2, M_PER_FT};
use skyward_core::TableError;

use skyward_data::report::{Validate, ValidationReport};

/// Reference geometry, as written in the file (feet).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Reference wing area S, ft².
    pub wing_area_ft2: f64,
    /// Wing span b, ft.
    pub span_ft: f64,
    /// Mean aerodynamic chord c̄, ft.
    pub mean_chord_ft: f64,
}

/// Reference geometry in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometrySi {
    /// Reference wing area S, m².
    pub wing_area_m2: f64,
    /// Wing span b, m.
    pub span_m: f64,
    /// Mean aerodynamic chord c̄, m.
    pub mean_chord_m: f64,
}

impl GeometrySi {
    /// Aspect ratio b²/S (dimensionless).
    pub fn aspect_ratio(&self) -> f64 {
        self.span_m * self.span_m / self.wing_area_m2
    }
}

impl Geometry {
    /// Convert to SI (ft → m, ft² → m²).
    pub fn to_si(&self) -> GeometrySi {
        GeometrySi {
            wing_area_m2: self.wing_area_ft2 * M2_PER_FT2,
            span_m: self.span_ft * M_PER_FT,
            mean_chord_m: self.mean_chord_ft * M_PER_FT,
        }
    }
}

/// Physical ranges of the shared geometry and mass fields (units as in the field names).
pub mod ranges {
    use skyward_data::Range;

    /// Reference wing area (a model glider to the largest transport).
    pub const WING_AREA_FT2: Range = Range::new(1.0, 100_000.0, "ft²");
    /// Span.
    pub const SPAN_FT: Range = Range::new(1.0, 1_000.0, "ft");
    /// Mean aerodynamic chord.
    pub const MEAN_CHORD_FT: Range = Range::new(0.1, 200.0, "ft");
    /// Gross weight.
    pub const WEIGHT_LB: Range = Range::new(10.0, 2_000_000.0, "lb");
    /// Principal moments of inertia.
    pub const INERTIA_SLUG_FT2: Range = Range::new(1e-3, 1e10, "slug·ft²");
    /// Product of inertia Ixz.
    pub const PRODUCT_OF_INERTIA_SLUG_FT2: Range = Range::new(-1e10, 1e10, "slug·ft²");
}

use ranges::*;
use skyward_data::check;
use skyward_data::format::num;

impl Validate for Geometry {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.wing_area_ft2, &WING_AREA_FT2);
        check!(r, within, self.span_ft, &SPAN_FT);
        check!(r, within, self.mean_chord_ft, &MEAN_CHORD_FT);
    }
}

/// Mass and body-axis inertia, as written in the file (lb, slug·ft²).
///
/// Only the x–z product of inertia is kept (aircraft symmetric about the x–z plane).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProperties {
    /// Gross weight at standard gravity, lb (pound-mass, converted with 0.453 592 37 kg/lb).
    pub weight_lb: f64,
    /// Roll moment of inertia Ixx, slug·ft².
    pub ixx_slug_ft2: f64,
    /// Pitch moment of inertia Iyy, slug·ft².
    pub iyy_slug_ft2: f64,
    /// Yaw moment of inertia Izz, slug·ft².
    pub izz_slug_ft2: f64,
    /// Product of inertia Ixz, slug·ft² (default 0).
    #[serde(default)]
    pub ixz_slug_ft2: f64,
}

/// Mass properties in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassPropertiesSi {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Weight at standard gravity g0 = 9.806 65 m/s², N.
    pub weight_n: f64,
    /// Body-axis inertia tensor, kg·m² (row-major; `[0][2] = [2][0] = -Ixz`).
    pub inertia_kg_m2: [[f64; 3]; 3],
}

impl MassProperties {
    /// Convert to SI (lb → kg, slug·ft² → kg·m²). The tensor uses the standard sign
    /// convention: off-diagonal terms are −Ixz.
    pub fn to_si(&self) -> MassPropertiesSi {
        let mass_kg = self.weight_lb * KG_PER_LB;
        let ixx = self.ixx_slug_ft2 * KG_M2_PER_SLUG_FT2;
        let iyy = self.iyy_slug_ft2 * KG_M2_PER_SLUG_FT2;
        let izz = self.izz_slug_ft2 * KG_M2_PER_SLUG_FT2;
        let ixz = self.ixz_slug_ft2 * KG_M2_PER_SLUG_FT2;
        MassPropertiesSi {
            mass_kg,
            weight_n: mass_kg * G0_M_S2,
            inertia_kg_m2: [[ixx, 0.0, -ixz], [0.0, iyy, 0.0], [-ixz, 0.0, izz]],
        }
    }
}

impl Validate for MassProperties {
    /// Positive weight and principal moments, finite Ixz, and a physically possible
    /// tensor: positive definite (Ixx·Izz > Ixz²) and each moment at most the sum of the
    /// other two (triangle inequality of rigid bodies).
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.weight_lb, &WEIGHT_LB);
        check!(r, within, self.ixx_slug_ft2, &INERTIA_SLUG_FT2);
        check!(r, within, self.iyy_slug_ft2, &INERTIA_SLUG_FT2);
        check!(r, within, self.izz_slug_ft2, &INERTIA_SLUG_FT2);
        check!(r, within, self.ixz_slug_ft2, &PRODUCT_OF_INERTIA_SLUG_FT2);
        let (ixx, iyy, izz, ixz) = (
            self.ixx_slug_ft2,
            self.iyy_slug_ft2,
            self.izz_slug_ft2,
            self.ixz_slug_ft2,
        );
        let all_ok = [ixx, iyy, izz]
            .iter()
            .all(|v| INERTIA_SLUG_FT2.contains(*v))
            && PRODUCT_OF_INERTIA_SLUG_FT2.contains(ixz);
        if !all_ok {
            return; // the checks below would only repeat the problems above
        }
        if ixx * izz <= ixz * ixz {
            r.push(
                "ixz_slug_ft2",
                format!("|Ixz| < sqrt(Ixx·Izz) = {}", num((ixx * izz).sqrt())),
                num(ixz),
            );
        }
        for (field, this, a, b) in [
            ("ixx_slug_ft2", ixx, iyy, izz),
            ("iyy_slug_ft2", iyy, ixx, izz),
            ("izz_slug_ft2", izz, ixx, iyy),
        ] {
            if this > a + b {
                r.push(
                    field,
                    format!("at most the sum of the other two moments ({})", num(a + b)),
                    num(this),
                );
            }
        }
    }
}

/// Default `out_of_range` of table specs: [`OutOfRange::Clamp`] (hold the edge value).
pub fn default_out_of_range() -> OutOfRange {
    OutOfRange::Clamp
}

/// Check a 1-D table given as two named columns: `x` finite and strictly increasing with at
/// least 2 points, `y` finite with one value per `x`. Field names are relative to the
/// report prefix, so a lift curve can say `alpha_deg`/`cl` instead of `x`/`y`.
pub fn check_table_1d(
    r: &mut ValidationReport,
    (x_field, x): (&str, &[f64]),
    (y_field, y): (&str, &[f64]),
) {
    r.min_len(x_field, x.len(), 2);
    r.strictly_increasing(x_field, x);
    r.len_matches(y_field, y.len(), x.len(), &format!("{x_field} point"));
    r.all_finite(y_field, y);
}

/// Check a 2-D table: both axes as in [`check_table_1d`], `values` one row per `x`
/// breakpoint with one finite value per `y` breakpoint.
pub fn check_table_2d(
    r: &mut ValidationReport,
    (x_field, x): (&str, &[f64]),
    (y_field, y): (&str, &[f64]),
    (v_field, values): (&str, &[Vec<f64>]),
) {
    r.min_len(x_field, x.len(), 2);
    r.strictly_increasing(x_field, x);
    r.min_len(y_field, y.len(), 2);
    r.strictly_increasing(y_field, y);
    r.table_shape_2d(v_field, x.len(), y.len(), values);
    for (i, row) in values.iter().enumerate() {
        r.all_finite(&format!("{v_field}[{i}]"), row);
    }
}

/// A 1-D lookup table y(x) as written in the file.
///
/// ```toml
/// x = [0.0, 1.0, 2.0]
/// y = [0.0, 0.5, 0.7]
/// out_of_range = "clamp"   # optional: clamp (default) | error
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table1DSpec {
    /// Breakpoints, strictly increasing, at least 2.
    pub x: Vec<f64>,
    /// One value per breakpoint.
    pub y: Vec<f64>,
    /// Behaviour outside `x`: `"clamp"` (default) or `"error"`.
    #[serde(default = "default_out_of_range")]
    pub out_of_range: OutOfRange,
}

impl Table1DSpec {
    /// Build the lookup table (same units as the file). A spec that passed validation
    /// always builds; otherwise the first problem is returned as a [`TableError`].
    pub fn to_table(&self) -> Result<Table1D, TableError> {
        Table1D::new(self.x.clone(), self.y.clone(), self.out_of_range)
    }
}

impl Validate for Table1DSpec {
    fn validate(&self, r: &mut ValidationReport) {
        check_table_1d(r, ("x", &self.x), ("y", &self.y));
    }
}

/// A 2-D lookup table v(x, y) as written in the file: `values[i][j]` = v(`x[i]`, `y[j]`).
///
/// ```toml
/// x = [0.0, 1.0]
/// y = [0.0, 10.0, 20.0]
/// values = [[1.0, 2.0, 3.0],   # x = 0
///           [4.0, 5.0, 6.0]]   # x = 1
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table2DSpec {
    /// First-axis breakpoints (rows), strictly increasing, at least 2.
    pub x: Vec<f64>,
    /// Second-axis breakpoints (columns), strictly increasing, at least 2.
    pub y: Vec<f64>,
    /// One row per `x` breakpoint, each with one value per `y` breakpoint.
    pub values: Vec<Vec<f64>>,
    /// Behaviour outside the axes: `"clamp"` (default) or `"error"`.
    #[serde(default = "default_out_of_range")]
    pub out_of_range: OutOfRange,
}

impl Table2DSpec {
    /// Build the lookup table (same units as the file; rows flattened row-major). A spec
    /// that passed validation always builds; otherwise the first problem is returned as a
    /// [`TableError`] (ragged rows give [`TableError::SizeMismatch`]).
    pub fn to_table(&self) -> Result<Table2D, TableError> {
        let ny = self.y.len();
        if let Some(row) = self.values.iter().find(|row| row.len() != ny) {
            return Err(TableError::SizeMismatch {
                expected: self.x.len() * ny,
                found: self
                    .values
                    .iter()
                    .map(Vec::len)
                    .sum::<usize>()
                    .max(row.len()),
            });
        }
        let flat = self.values.concat();
        Table2D::new(self.x.clone(), self.y.clone(), flat, self.out_of_range)
    }
}

impl Validate for Table2DSpec {
    fn validate(&self, r: &mut ValidationReport) {
        check_table_2d(r, ("x", &self.x), ("y", &self.y), ("values", &self.values));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::load::parse_toml;

    fn problems<V: Validate>(v: &V) -> Vec<String> {
        let mut r = ValidationReport::new();
        v.validate(&mut r);
        r.problems().iter().map(|p| p.field.clone()).collect()
    }

    #[test]
    fn geometry_to_si() {
        let g = Geometry {
            wing_area_ft2: 100.0,
            span_ft: 40.0,
            mean_chord_ft: 2.5,
        };
        let si = g.to_si();
        assert!((si.wing_area_m2 - 9.290_304).abs() < 1e-9);
        assert!((si.span_m - 12.192).abs() < 1e-12);
        assert!((si.aspect_ratio() - 16.0).abs() < 1e-12);
    }

    #[test]
    fn mass_to_si() {
        let m = MassProperties {
            weight_lb: 1000.0,
            ixx_slug_ft2: 1.0,
            iyy_slug_ft2: 1.0,
            izz_slug_ft2: 1.5,
            ixz_slug_ft2: 0.1,
        };
        let si = m.to_si();
        assert!((si.mass_kg - 453.592_37).abs() < 1e-9);
        // 1 slug·ft² = 1.355 817 948 kg·m²
        assert!((si.inertia_kg_m2[0][0] - 1.355_817_948).abs() < 1e-8);
        assert_eq!(si.inertia_kg_m2[0][2], -0.1 * KG_M2_PER_SLUG_FT2);
        assert!(problems(&m).is_empty());
    }

    #[test]
    fn impossible_inertia_is_reported() {
        let m = MassProperties {
            weight_lb: 1_000.0,
            ixx_slug_ft2: 1.0,
            iyy_slug_ft2: 1.0,
            izz_slug_ft2: 3.0,
            ixz_slug_ft2: 2.0,
        };
        assert_eq!(problems(&m), ["ixz_slug_ft2", "izz_slug_ft2"]);
    }

    #[test]
    fn table_1d_checks() {
        let t = Table1DSpec {
            x: vec![0.0],
            y: vec![1.0, f64::NAN],
            out_of_range: OutOfRange::Clamp,
        };
        assert_eq!(problems(&t), ["x", "y", "y[1]"]);
    }

    #[test]
    fn table_2d_from_toml() {
        let text = "x = [0.0, 1.0]\ny = [0.0, 10.0, 5.0]\nvalues = [[1.0, 2.0, 3.0], [4.0, 5.0]]\nout_of_range = \"error\"\n";
        let err = parse_toml::<Table2DSpec>(text, "t.toml").unwrap_err();
        let skyward_data::DataError::Invalid { report, .. } = err else {
            panic!("expected Invalid");
        };
        let fields: Vec<_> = report.problems().iter().map(|p| p.field.as_str()).collect();
        assert_eq!(fields, ["y[2]", "values[1]"]);
        // `y = [0.0, 10.0, ` is 16 characters: y[2] starts in column 17.
        assert_eq!(report.problems()[0].location, Some((2, 17)));
    }

    #[test]
    fn specs_build_tables() {
        let t1: Table1DSpec = parse_toml("x = [0.0, 2.0]\ny = [1.0, 3.0]\n", "t.toml").unwrap();
        assert_eq!(t1.to_table().unwrap().eval(1.0).unwrap(), 2.0);
        let t2: Table2DSpec = parse_toml(
            "x = [0.0, 1.0]\ny = [0.0, 10.0]\nvalues = [[0.0, 10.0], [1.0, 11.0]]\nout_of_range = \"error\"\n",
            "t.toml",
        )
        .unwrap();
        let table = t2.to_table().unwrap();
        assert!((table.eval(0.5, 5.0).unwrap() - 5.5).abs() < 1e-12);
        assert!(table.eval(2.0, 5.0).is_err());
        let ragged = Table2DSpec {
            values: vec![vec![0.0, 1.0], vec![1.0]],
            ..t2
        };
        assert!(matches!(
            ragged.to_table(),
            Err(TableError::SizeMismatch { .. })
        ));
    }

    #[test]
    fn out_of_range_defaults_to_clamp() {
        let t: Table1DSpec = parse_toml("x = [0.0, 1.0]\ny = [1.0, 2.0]\n", "t.toml").unwrap();
        assert_eq!(t.out_of_range, OutOfRange::Clamp);
        let err = parse_toml::<Table1DSpec>(
            "x = [0.0, 1.0]\ny = [1.0, 2.0]\nout_of_range = \"wrap\"\n",
            "t.toml",
        )
        .unwrap_err();
        assert!(err.to_string().contains("out_of_range"), "{err}");
    }
}

/// The `[aircraft]` table every aircraft file starts with: who it is and which model form the
/// rest of the file follows (`point_mass`, `jet_transport_seed000`, …).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftId {
    /// Display name, e.g. "Boeing 707-320B".
    pub name: String,
    /// Model form; selects the schema of the rest of the file.
    pub model: String,
    /// Free text: what the data is and where it comes from.
    #[serde(default)]
    pub description: Option<String>,
}

impl AircraftId {
    /// Check a non-empty name and that `model` is `expected` (field paths relative to the
    /// `[aircraft]` table).
    pub fn check_model(&self, report: &mut ValidationReport, expected: &str) {
        if self.name.trim().is_empty() {
            report.push("name", "a non-empty name", "\"\"");
        }
        if self.model != expected {
            report.push(
                "model",
                format!("\"{expected}\""),
                format!("\"{}\"", self.model),
            );
        }
    }
}
