//! The `fighter_tvc` file schema: every table with its axes, its provenance and its confidence
//! (as the seed-001 data README grades them), validated all at once.
//!
//! A 2-D table is written as rows, one per breakpoint of its first axis (Mach), each holding
//! one value per breakpoint of its second axis; a row count or row length that does not match
//! the axes is reported with the table's field path and line.

use serde::{Deserialize, Serialize};

use skyward_data::check;
use skyward_data::report::{Validate, ValidationReport};

use crate::fighter_tvc::simple::Limits;
use crate::schema::AircraftId;

/// The `aircraft.model` string of this form.
pub const MODEL_FORM: &str = "fighter_tvc";

/// A tabular fighter with thrust-vector control and canard trim, as written in its TOML file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FighterTvcFile {
    /// Identification (`model = "fighter_tvc"`).
    pub aircraft: AircraftId,
    /// Reference area, weight, engine count.
    pub reference: TabularReference,
    /// Thrust line and the moment arms of eq 26.
    pub geometry: Geometry,
    /// Structural and envelope limits.
    pub limits: Limits,
    /// Wing–body aerodynamics.
    pub aero: TabularAero,
    /// Canard polar and lift curve.
    pub canard: TabularCanard,
    /// Engine tables per power setting.
    pub engine: Engines,
}

/// Reference quantities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabularReference {
    /// Wing reference area S, ft².
    pub wing_area_ft2: f64,
    /// Weight W, lb.
    pub weight_lb: f64,
    /// Number of engines the per-engine thrust tables are multiplied by.
    pub engines: u32,
    /// Where these values come from.
    pub provenance: String,
}

/// The thrust-line angle and the signed moment arms of eq 26 (body axes from the centre of
/// gravity, x forward, z down).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// τ, the angle from the body reference (α datum) to the engine centreline, deg (eq 19).
    pub thrust_angle_deg: f64,
    /// l_cx, canard aerodynamic centre ahead of the centre of gravity, ft.
    pub canard_x_ft: f64,
    /// l_cz, canard aerodynamic centre below the centre of gravity, ft (negative: above).
    pub canard_z_ft: f64,
    /// l_Nx, nozzle exit ahead of the centre of gravity, ft (negative: behind).
    pub nozzle_x_ft: f64,
    /// l_Nz, nozzle exit below the centre of gravity, ft.
    pub nozzle_z_ft: f64,
    /// Where these values come from (they are not in the seed).
    pub provenance: String,
}

/// The values of one table with their provenance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableValues {
    /// Where the values come from (seed section, data file, seed lines).
    pub provenance: String,
    /// The data README's confidence (high, medium, low) or `estimate`.
    pub confidence: String,
    /// How cells missing from the recovered data were filled.
    pub fill: String,
    /// One row per first-axis breakpoint, one value per second-axis breakpoint.
    pub values: Vec<Vec<f64>>,
}

/// Wing–body aerodynamics: C_D(C_L, M) from the flight-test polar shape with a calibrated
/// zero-lift drag and lift-dependent scale per Mach, ΔC_D(h, M) for the Reynolds number, and
/// the lift curve α(C_L, M).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabularAero {
    /// C_Lmax of the aerodynamic lift coefficient (spec §8).
    pub cl_max: f64,
    /// The drag-polar shape table.
    pub polar: Polar,
    /// The Case-1 calibration of the polar.
    pub calibration: DragCalibration,
    /// Reynolds-number drag correction.
    pub reynolds: Reynolds,
    /// Lift curve α(C_L, M).
    pub lift: LiftCurve,
}

/// C_D,polar(C_L, M): rows per Mach, one value per C_L.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Polar {
    /// Mach axis.
    pub mach: Vec<f64>,
    /// Where the Mach axis comes from (lost in the seed: an estimate).
    pub mach_provenance: String,
    /// Lift-coefficient axis.
    pub cl: Vec<f64>,
    /// C_D values.
    pub cd: TableValues,
    /// The parabola that replaces the piecewise-linear rows at small C_L (absent: the rows
    /// are linear in C_L everywhere).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub low_lift: Option<LowLiftFit>,
}

/// The low-lift part of each polar row as its least-squares parabola
/// C_D = a + b·C_L + c·C_L² through the row's cells with C_L ≤ `fit_cl_max`: the parabola
/// below `blend_from_cl`, the table from `fit_cl_max` on, a smoothstep blend between. Its
/// slope dC_D/dC_L at small C_L is the one the thrust-vectoring optimum at 1 g depends on
/// (tan ε* ≈ dC_D/dC_L), which the chord of two 4-digit cells does not give.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LowLiftFit {
    /// Largest C_L of the cells the parabola is fitted to (and where the table takes over).
    pub fit_cl_max: f64,
    /// C_L below which the parabola alone is used.
    pub blend_from_cl: f64,
    /// Why the polar is read this way.
    pub provenance: String,
}

/// C_D,WB = cd0(M) + lift_drag_scale(M)·[C_D,polar(C_L, M) − C_D,polar(0, M)]
/// + cl4(M)·C_L⁴ + ΔC_D,Re, linear in Mach between the breakpoints, held outside.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragCalibration {
    /// Mach breakpoints.
    pub mach: Vec<f64>,
    /// Zero-lift drag coefficient per breakpoint.
    pub cd0: Vec<f64>,
    /// Scale of the lift-dependent drag of the polar shape per breakpoint.
    pub lift_drag_scale: Vec<f64>,
    /// Coefficient of a C_L⁴ drag term per breakpoint (the shape's high-C_L correction).
    pub cl4: Vec<f64>,
    /// How these values were obtained (`skyward perf calibrate`).
    pub provenance: String,
}

/// ΔC_D,Re(M, h): rows per Mach, one value per altitude.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reynolds {
    /// Mach axis.
    pub mach: Vec<f64>,
    /// Pressure-altitude axis, ft.
    pub altitude_ft: Vec<f64>,
    /// ΔC_D values.
    pub delta_cd: TableValues,
}

/// α(C_L, M), deg: rows per Mach, one value per C_L (extended linearly beyond the C_L axis).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftCurve {
    /// Mach axis.
    pub mach: Vec<f64>,
    /// Lift-coefficient axis (strictly increasing).
    pub cl: Vec<f64>,
    /// α values, deg (strictly increasing along each row).
    pub alpha_deg: TableValues,
}

/// The canard: its polar C_Dc(C_Lc, M) and lift curve δc = slope(M)·C_Lc, coefficients on the
/// wing area (spec §14 item 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabularCanard {
    /// Mach axis of the polar.
    pub mach: Vec<f64>,
    /// Canard lift-coefficient axis of the polar.
    pub cl: Vec<f64>,
    /// C_Dc values.
    pub cd: TableValues,
    /// Mach axis of the lift curve.
    pub deflection_mach: Vec<f64>,
    /// dδc/dC_Lc per Mach, deg per unit C_Lc.
    pub deflection_deg_per_cl: Vec<f64>,
    /// Where the lift curve comes from.
    pub deflection_provenance: String,
}

/// The engine tables per power setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engines {
    /// 100 % military power.
    pub military: EngineTable,
    /// Maximum afterburner.
    pub max_afterburner: EngineTable,
}

/// Per-engine thrust and SFC on Mach × pressure altitude (rows per Mach).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineTable {
    /// Mach axis.
    pub mach: Vec<f64>,
    /// Pressure-altitude axis, ft.
    pub altitude_ft: Vec<f64>,
    /// Gross thrust F_g per engine, lbf.
    pub gross_thrust_lbf: TableValues,
    /// Net thrust F_N per engine, lbf.
    pub net_thrust_lbf: TableValues,
    /// Specific fuel consumption on net thrust, lbm/(lbf·hr).
    pub sfc_lbm_lbf_hr: TableValues,
    /// Specific fuel consumption at part power (optional; without it the 100 % SFC is used
    /// at every throttle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub part_power_sfc: Option<PartPowerSfc>,
}

/// Specific fuel consumption at part power (seed 001 Appendix A T02, the "SFC hook"): one
/// Mach × altitude table (the engine table's axes, rows per Mach) per power setting. The
/// power is the throttle π of spec §8 in percent (thrust ∝ π); the 100 % slice must equal
/// [`EngineTable::sfc_lbm_lbf_hr`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartPowerSfc {
    /// Where the values come from (seed section, data file, seed lines).
    pub provenance: String,
    /// The data README's confidence (high, medium, low) or `estimate`.
    pub confidence: String,
    /// How cells missing from the recovered data were filled.
    pub fill: String,
    /// Power axis, % (strictly increasing, ending at 100).
    pub power_pct: Vec<f64>,
    /// SFC on net thrust, lbm/(lbf·hr): `values[power][mach][altitude]`.
    pub values: Vec<Vec<Vec<f64>>>,
}

/// Physical ranges of the tabular form.
pub mod ranges {
    use skyward_data::Range;

    /// Engine count.
    pub const ENGINES: Range = Range::new(1.0, 8.0, "");
    /// Moment arm.
    pub const ARM_FT: Range = Range::new(-100.0, 100.0, "ft");
    /// Mach axis values.
    pub const MACH: Range = Range::new(0.0, 10.0, "");
    /// Altitude axis values.
    pub const ALTITUDE_FT: Range = Range::new(-2_000.0, 150_000.0, "ft");
    /// Lift coefficient axis values.
    pub const CL: Range = Range::new(-5.0, 5.0, "");
    /// Drag coefficients.
    pub const CD: Range = Range::new(-0.1, 10.0, "");
    /// ΔC_D.
    pub const DELTA_CD: Range = Range::new(-0.1, 0.1, "");
    /// α, deg.
    pub const ALPHA_DEG: Range = Range::new(-30.0, 90.0, "deg");
    /// Thrust per engine.
    pub const THRUST_LBF: Range = Range::new(0.0, 200_000.0, "lbf");
    /// SFC.
    pub const SFC: Range = Range::new(0.1, 5.0, "lbm/(lbf·hr)");
    /// SFC at part power (near idle, where the net thrust is small, it grows steeply).
    pub const SFC_PART_POWER: Range = Range::new(0.1, 20.0, "lbm/(lbf·hr)");
    /// Part-power axis values, %.
    pub const POWER_PCT: Range = Range::new(1.0, 100.0, "%");
    /// Lift-dependent drag scale.
    pub const SCALE: Range = Range::new(0.05, 20.0, "");
    /// Canard deflection per unit canard C_L.
    pub const DEFLECTION_DEG_PER_CL: Range = Range::new(1.0, 1_000.0, "deg");
}

/// Check an axis: at least two breakpoints, strictly increasing, each inside `range`.
fn axis(r: &mut ValidationReport, field: &str, values: &[f64], range: &skyward_data::Range) {
    r.min_len(field, values.len(), 2);
    r.strictly_increasing(field, values);
    for (i, v) in values.iter().enumerate() {
        r.within(&format!("{field}[{i}]"), *v, range);
    }
}

/// Check a table's shape against its axes and every value against `range`.
fn table(
    r: &mut ValidationReport,
    field: &str,
    t: &TableValues,
    rows: usize,
    columns: usize,
    range: &skyward_data::Range,
) {
    let values = format!("{field}.values");
    let before = r.len();
    r.table_shape_2d(&values, rows, columns, &t.values);
    if r.len() > before {
        return;
    }
    for (i, row) in t.values.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            r.within(&format!("{values}[{i}][{j}]"), *v, range);
        }
    }
}

impl Validate for FighterTvcFile {
    fn validate(&self, r: &mut ValidationReport) {
        r.nested("aircraft", |r| self.aircraft.check_model(r, MODEL_FORM));
        r.check("reference", &self.reference);
        r.check("geometry", &self.geometry);
        r.check("limits", &self.limits);
        r.check("aero", &self.aero);
        r.check("canard", &self.canard);
        r.nested("engine", |r| {
            r.check("military", &self.engine.military);
            r.check("max_afterburner", &self.engine.max_afterburner);
        });
    }
}

impl Validate for TabularReference {
    fn validate(&self, r: &mut ValidationReport) {
        use crate::fighter_tvc::simple::ranges as simple;
        check!(r, within, self.wing_area_ft2, &simple::WING_AREA_FT2);
        check!(r, within, self.weight_lb, &simple::WEIGHT_LB);
        r.within("engines", f64::from(self.engines), &ranges::ENGINES);
    }
}

impl Validate for Geometry {
    fn validate(&self, r: &mut ValidationReport) {
        use crate::fighter_tvc::simple::ranges as simple;
        check!(r, within, self.thrust_angle_deg, &simple::THRUST_ANGLE_DEG);
        check!(r, within, self.canard_x_ft, &ranges::ARM_FT);
        check!(r, within, self.canard_z_ft, &ranges::ARM_FT);
        check!(r, within, self.nozzle_x_ft, &ranges::ARM_FT);
        check!(r, within, self.nozzle_z_ft, &ranges::ARM_FT);
        if self.canard_x_ft.abs() < 0.1 {
            r.push("canard_x_ft", "a canard arm of at least 0.1 ft", "0");
        }
    }
}

impl Validate for TabularAero {
    fn validate(&self, r: &mut ValidationReport) {
        use crate::fighter_tvc::simple::ranges as simple;
        check!(r, within, self.cl_max, &simple::CL_MAX);
        r.nested("polar", |r| {
            let p = &self.polar;
            axis(r, "mach", &p.mach, &ranges::MACH);
            axis(r, "cl", &p.cl, &ranges::CL);
            table(r, "cd", &p.cd, p.mach.len(), p.cl.len(), &ranges::CD);
            if let Some(fit) = &p.low_lift {
                r.nested("low_lift", |r| fit.validate_against(r, &p.cl));
            }
        });
        r.nested("calibration", |r| {
            let c = &self.calibration;
            axis(r, "mach", &c.mach, &ranges::MACH);
            r.len_matches("cd0", c.cd0.len(), c.mach.len(), "mach breakpoint");
            r.len_matches(
                "lift_drag_scale",
                c.lift_drag_scale.len(),
                c.mach.len(),
                "mach breakpoint",
            );
            r.len_matches("cl4", c.cl4.len(), c.mach.len(), "mach breakpoint");
            for (i, v) in c.cl4.iter().enumerate() {
                r.within(&format!("cl4[{i}]"), *v, &ranges::CD);
            }
            for (i, v) in c.cd0.iter().enumerate() {
                r.within(&format!("cd0[{i}]"), *v, &ranges::CD);
            }
            for (i, v) in c.lift_drag_scale.iter().enumerate() {
                r.within(&format!("lift_drag_scale[{i}]"), *v, &ranges::SCALE);
            }
        });
        r.nested("reynolds", |r| {
            let t = &self.reynolds;
            axis(r, "mach", &t.mach, &ranges::MACH);
            axis(r, "altitude_ft", &t.altitude_ft, &ranges::ALTITUDE_FT);
            let (nx, ny) = (t.mach.len(), t.altitude_ft.len());
            table(r, "delta_cd", &t.delta_cd, nx, ny, &ranges::DELTA_CD);
        });
        r.nested("lift", |r| {
            let t = &self.lift;
            axis(r, "mach", &t.mach, &ranges::MACH);
            axis(r, "cl", &t.cl, &ranges::CL);
            let before = r.len();
            table(
                r,
                "alpha_deg",
                &t.alpha_deg,
                t.mach.len(),
                t.cl.len(),
                &ranges::ALPHA_DEG,
            );
            if r.len() == before {
                for (i, row) in t.alpha_deg.values.iter().enumerate() {
                    r.strictly_increasing(&format!("alpha_deg.values[{i}]"), row);
                }
            }
        });
    }
}

impl LowLiftFit {
    /// Fewest C_L cells a parabola (three coefficients) is fitted to.
    pub const MIN_CELLS: usize = 4;

    /// 0 < `blend_from_cl` < `fit_cl_max` ≤ the last C_L breakpoint, with at least
    /// [`LowLiftFit::MIN_CELLS`] breakpoints up to `fit_cl_max`.
    fn validate_against(&self, r: &mut ValidationReport, cl: &[f64]) {
        let last = cl.last().copied().unwrap_or(0.0);
        r.in_range("fit_cl_max", self.fit_cl_max, 0.0, last);
        if !(self.blend_from_cl >= 0.0 && self.blend_from_cl < self.fit_cl_max) {
            r.push(
                "blend_from_cl",
                format!(
                    "a value in [0, fit_cl_max {})",
                    skyward_data::format::num(self.fit_cl_max)
                ),
                skyward_data::format::num(self.blend_from_cl),
            );
        }
        let cells = cl.iter().filter(|&&c| c <= self.fit_cl_max).count();
        if cells < Self::MIN_CELLS {
            r.push(
                "fit_cl_max",
                format!(
                    "at least {} polar C_L breakpoints up to it",
                    Self::MIN_CELLS
                ),
                format!("{cells}"),
            );
        }
    }
}

impl Validate for TabularCanard {
    fn validate(&self, r: &mut ValidationReport) {
        axis(r, "mach", &self.mach, &ranges::MACH);
        axis(r, "cl", &self.cl, &ranges::CL);
        table(
            r,
            "cd",
            &self.cd,
            self.mach.len(),
            self.cl.len(),
            &ranges::CD,
        );
        axis(r, "deflection_mach", &self.deflection_mach, &ranges::MACH);
        r.len_matches(
            "deflection_deg_per_cl",
            self.deflection_deg_per_cl.len(),
            self.deflection_mach.len(),
            "deflection_mach breakpoint",
        );
        for (i, v) in self.deflection_deg_per_cl.iter().enumerate() {
            r.within(
                &format!("deflection_deg_per_cl[{i}]"),
                *v,
                &ranges::DEFLECTION_DEG_PER_CL,
            );
        }
    }
}

impl Validate for EngineTable {
    fn validate(&self, r: &mut ValidationReport) {
        axis(r, "mach", &self.mach, &ranges::MACH);
        axis(r, "altitude_ft", &self.altitude_ft, &ranges::ALTITUDE_FT);
        let (nx, ny) = (self.mach.len(), self.altitude_ft.len());
        let before = r.len();
        table(
            r,
            "gross_thrust_lbf",
            &self.gross_thrust_lbf,
            nx,
            ny,
            &ranges::THRUST_LBF,
        );
        table(
            r,
            "net_thrust_lbf",
            &self.net_thrust_lbf,
            nx,
            ny,
            &ranges::THRUST_LBF,
        );
        table(
            r,
            "sfc_lbm_lbf_hr",
            &self.sfc_lbm_lbf_hr,
            nx,
            ny,
            &ranges::SFC,
        );
        if let Some(part) = &self.part_power_sfc {
            part.check(r, &self.sfc_lbm_lbf_hr, nx, ny);
        }
        if r.len() > before {
            return;
        }
        // Spec §13.1 item 6: F_N ≤ F_g everywhere (the ram drag is not negative).
        let gross = &self.gross_thrust_lbf.values;
        for (i, row) in self.net_thrust_lbf.values.iter().enumerate() {
            if let Some(j) = (0..row.len()).find(|&j| row[j] > gross[i][j] + 0.5) {
                r.push(
                    &format!("net_thrust_lbf.values[{i}][{j}]"),
                    format!(
                        "at most the gross thrust {} lbf",
                        skyward_data::format::num(gross[i][j])
                    ),
                    skyward_data::format::num(row[j]),
                );
            }
        }
    }
}

impl PartPowerSfc {
    /// Check the power axis (ending at 100 %), the shape (one `nx` × `ny` table per power),
    /// every value on [`ranges::SFC_PART_POWER`], and the 100 % slice against `full`.
    fn check(&self, r: &mut ValidationReport, full: &TableValues, nx: usize, ny: usize) {
        let field = "part_power_sfc";
        axis(
            r,
            &format!("{field}.power_pct"),
            &self.power_pct,
            &ranges::POWER_PCT,
        );
        if let Some(&last) = self.power_pct.last() {
            if last != 100.0 {
                r.push(
                    &format!("{field}.power_pct[{}]", self.power_pct.len() - 1),
                    "100 (the last power is the full setting)".to_string(),
                    skyward_data::format::num(last),
                );
            }
        }
        let values = format!("{field}.values");
        if self.values.len() != self.power_pct.len() {
            r.push(
                &values,
                format!("{} tables (one per power_pct)", self.power_pct.len()),
                format!("{} tables", self.values.len()),
            );
            return;
        }
        let before = r.len();
        for (k, slice) in self.values.iter().enumerate() {
            let t = TableValues {
                provenance: String::new(),
                confidence: String::new(),
                fill: String::new(),
                values: slice.clone(),
            };
            table(
                r,
                &format!("{values}[{k}]"),
                &t,
                nx,
                ny,
                &ranges::SFC_PART_POWER,
            );
        }
        if r.len() > before {
            return;
        }
        let top = &self.values[self.values.len() - 1];
        for (i, row) in top.iter().enumerate() {
            if let Some(j) = (0..row.len()).find(|&j| (row[j] - full.values[i][j]).abs() > 1e-9) {
                r.push(
                    &format!("{values}[{}][{i}][{j}]", self.values.len() - 1),
                    format!(
                        "the 100 % SFC sfc_lbm_lbf_hr.values[{i}][{j}] = {}",
                        skyward_data::format::num(full.values[i][j])
                    ),
                    skyward_data::format::num(row[j]),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::load::parse_toml;

    fn problems_of(file: &FighterTvcFile) -> Vec<String> {
        let mut r = ValidationReport::new();
        r.check("f", file);
        r.problems().iter().map(|p| p.field.clone()).collect()
    }

    #[test]
    fn part_power_sfc_is_loaded_and_its_100_percent_slice_is_the_sfc_table() {
        let file: FighterTvcFile =
            parse_toml(super::super::F15_STOL_TOML, "f15-stol.toml").unwrap();
        let mil = &file.engine.military;
        let part = mil.part_power_sfc.as_ref().expect("f15-stol has T02");
        // T02's power list (spec: 5 … 100 %), one Mach × altitude table per power.
        assert_eq!(
            part.power_pct,
            [5.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 95.0, 100.0]
        );
        assert_eq!(part.values[11], mil.sfc_lbm_lbf_hr.values);
        // mil_sfc.csv: 10,000 ft, M 0.8, 60 % reads 1.062 (glyph); 95 % 1.009 (read).
        let (i, k) = (4, 1);
        assert_eq!((mil.mach[i], mil.altitude_ft[k]), (0.8, 10_000.0));
        assert_eq!(part.values[6][i][k], 1.062);
        assert_eq!(part.values[10][i][k], 1.009);
        // Validation names a 100 % cell that disagrees, a short power axis and a bad end.
        let mut bad = file.clone();
        let p = bad.engine.military.part_power_sfc.as_mut().unwrap();
        p.values[11][2][3] += 0.1;
        let fields = problems_of(&bad);
        assert!(
            fields
                .iter()
                .any(|f| f.contains("part_power_sfc.values[11][2][3]")),
            "{fields:?}"
        );
        let mut bad = file.clone();
        let p = bad.engine.military.part_power_sfc.as_mut().unwrap();
        p.power_pct[11] = 99.0;
        p.values.pop();
        let fields = problems_of(&bad);
        assert!(
            fields.iter().any(|f| f.contains("part_power_sfc.values")),
            "{fields:?}"
        );
        assert!(
            fields
                .iter()
                .any(|f| f.contains("part_power_sfc.power_pct[11]")),
            "{fields:?}"
        );
    }
}
