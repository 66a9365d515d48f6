//! The general point-mass aircraft data model: geometry, mass, a lift curve CL(α) and a
//! parabolic drag polar. Performance models extend it; the bundled example glider uses it.

use serde::{Deserialize, Serialize};

use skyward_core::table::{OutOfRange, Table1D};
use skyward_core::units::deg_to_rad;
use skyward_core::TableError;
use skyward_data::report::{Validate, ValidationReport};

use crate::schema::{
    check_table_1d, default_out_of_range, AircraftId, Geometry, MassProperties, Table1DSpec,
};

/// The `aircraft.model` string of the point-mass model form.
pub const MODEL_FORM: &str = "point_mass";

/// The bundled example aircraft file (`data/aircraft/example-glider.toml`), a
/// [`PointMassAircraft`].
pub const EXAMPLE_GLIDER_TOML: &str = include_str!("../../../data/aircraft/example-glider.toml");

/// A point-mass aircraft as written in its TOML file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassAircraft {
    /// Identification (`[aircraft] name, model = "point_mass", description`).
    pub aircraft: AircraftId,
    /// Reference geometry.
    pub geometry: Geometry,
    /// Mass and inertia.
    pub mass: MassProperties,
    /// Aerodynamic coefficients.
    pub aero: PointMassAero,
}

/// Aerodynamics of a point-mass aircraft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassAero {
    /// Maximum lift coefficient CL_max (dimensionless), at least the largest `lift.cl`.
    pub cl_max: f64,
    /// Lift curve CL(α).
    pub lift: LiftCurve,
    /// Drag polar CD(CL).
    pub drag: DragPolar,
}

/// Lift coefficient versus angle of attack, a 1-D table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftCurve {
    /// Angle-of-attack breakpoints α, degrees, strictly increasing.
    pub alpha_deg: Vec<f64>,
    /// Lift coefficient CL at each breakpoint (dimensionless).
    pub cl: Vec<f64>,
    /// Behaviour outside `alpha_deg`: `"clamp"` (default) or `"error"`.
    #[serde(default = "default_out_of_range")]
    pub out_of_range: OutOfRange,
}

impl LiftCurve {
    /// The curve as a generic table spec (x = α in degrees, y = CL).
    pub fn to_table_spec(&self) -> Table1DSpec {
        Table1DSpec {
            x: self.alpha_deg.clone(),
            y: self.cl.clone(),
            out_of_range: self.out_of_range,
        }
    }

    /// The SI lookup table CL(α) with α in **radians** (converted from `alpha_deg`).
    /// A curve that passed validation always builds.
    pub fn cl_of_alpha_rad(&self) -> Result<Table1D, TableError> {
        let alpha_rad = self.alpha_deg.iter().copied().map(deg_to_rad).collect();
        Table1D::new(alpha_rad, self.cl.clone(), self.out_of_range)
    }
}

/// Parabolic drag polar CD = CD0 + k·CL².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragPolar {
    /// Zero-lift drag coefficient CD0 (dimensionless).
    pub cd0: f64,
    /// Induced-drag factor k = 1/(π·e·AR) (dimensionless).
    pub k: f64,
}

impl DragPolar {
    /// Drag coefficient at lift coefficient `cl`: CD0 + k·CL².
    pub fn cd(&self, cl: f64) -> f64 {
        self.cd0 + self.k * cl * cl
    }

    /// Best lift-to-drag ratio, 1 / (2·sqrt(CD0·k)), reached at CL = sqrt(CD0/k).
    pub fn max_lift_to_drag(&self) -> f64 {
        0.5 / (self.cd0 * self.k).sqrt()
    }
}

/// Physical ranges of the point-mass aerodynamics (dimensionless unless stated).
pub mod ranges {
    use skyward_data::Range;

    /// CL_max.
    pub const CL_MAX: Range = Range::new(0.1, 5.0, "");
    /// Lift-curve breakpoints.
    pub const ALPHA_DEG: Range = Range::new(-90.0, 90.0, "deg");
    /// Lift coefficients of the curve.
    pub const CL: Range = Range::new(-5.0, 5.0, "");
    /// Zero-lift drag coefficient.
    pub const CD0: Range = Range::new(1e-4, 1.0, "");
    /// Induced-drag factor k = 1/(π·e·AR).
    pub const K: Range = Range::new(1e-4, 1.0, "");
}

impl Validate for PointMassAircraft {
    fn validate(&self, r: &mut ValidationReport) {
        r.nested("aircraft", |r| self.aircraft.check_model(r, MODEL_FORM));
        r.check("geometry", &self.geometry);
        r.check("mass", &self.mass);
        r.check("aero", &self.aero);
    }
}

impl Validate for PointMassAero {
    fn validate(&self, r: &mut ValidationReport) {
        r.within("cl_max", self.cl_max, &ranges::CL_MAX);
        r.check("lift", &self.lift);
        r.check("drag", &self.drag);
        let table_max = self
            .lift
            .cl
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        if self.cl_max.is_finite() && table_max.is_finite() && self.cl_max < table_max {
            r.push(
                "cl_max",
                format!(
                    "at least the largest lift.cl ({})",
                    skyward_data::format::num(table_max)
                ),
                skyward_data::format::num(self.cl_max),
            );
        }
    }
}

impl Validate for LiftCurve {
    fn validate(&self, r: &mut ValidationReport) {
        check_table_1d(r, ("alpha_deg", &self.alpha_deg), ("cl", &self.cl));
        for (name, values, range) in [
            ("alpha_deg", &self.alpha_deg, &ranges::ALPHA_DEG),
            ("cl", &self.cl, &ranges::CL),
        ] {
            if let Some(i) = values
                .iter()
                .position(|v| v.is_finite() && !range.contains(*v))
            {
                r.within(&format!("{name}[{i}]"), values[i], range);
            }
        }
    }
}

impl Validate for DragPolar {
    fn validate(&self, r: &mut ValidationReport) {
        r.within("cd0", self.cd0, &ranges::CD0);
        r.within("k", self.k, &ranges::K);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::load::parse_toml;

    #[test]
    fn example_glider_is_valid_and_plausible() {
        let g: PointMassAircraft = parse_toml(EXAMPLE_GLIDER_TOML, "example-glider.toml").unwrap();
        assert_eq!(g.aircraft.name, "Example 15 m glider");
        let geo = g.geometry.to_si();
        // 15 m class: span ≈ 15 m, aspect ratio ≈ 21.
        assert!((geo.span_m - 15.0).abs() < 0.01, "{}", geo.span_m);
        assert!((geo.aspect_ratio() - 21.4).abs() < 0.2);
        // k = 1/(π·e·AR) with e ≈ 0.9.
        let e = 1.0 / (std::f64::consts::PI * g.aero.drag.k * geo.aspect_ratio());
        assert!((e - 0.9).abs() < 0.02, "{e}");
        // Best glide ratio 1/(2·sqrt(0.010·0.0165)) ≈ 38.9.
        assert!((g.aero.drag.max_lift_to_drag() - 38.92).abs() < 0.01);
        assert!((g.aero.drag.cd(1.0) - 0.0265).abs() < 1e-12);
        assert_eq!(g.mass.ixz_slug_ft2, 0.0);
        assert_eq!(g.aero.lift.to_table_spec().x.len(), 8);
        let lift = g.aero.lift.cl_of_alpha_rad().unwrap();
        assert!((lift.eval(deg_to_rad(2.0)).unwrap() - 0.5).abs() < 1e-12);
        // Clamped beyond the last breakpoint.
        assert!((lift.eval(deg_to_rad(30.0)).unwrap() - 1.30).abs() < 1e-12);
    }

    #[test]
    fn cl_max_below_table_is_reported() {
        let text = EXAMPLE_GLIDER_TOML.replace("cl_max = 1.42", "cl_max = 1.2");
        let err = parse_toml::<PointMassAircraft>(&text, "g.toml").unwrap_err();
        let skyward_data::DataError::Invalid { report, .. } = err else {
            panic!("expected Invalid");
        };
        assert_eq!(report.len(), 1);
        assert_eq!(report.problems()[0].field, "aero.cl_max");
    }
}
