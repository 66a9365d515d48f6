//! The seed-001 *simple* fighter model (spec perf-tvc §4.3): linear lift
//! C_L = C_L0 + C_Lα·α, parabolic polar C_D = C_D0 + K·C_L², constant thrust per power setting,
//! affine fuel flow ẇ_f = t_ff·T + t_0 (eq 18).
//!
//! The canard and trim terms of eqs 15, 16 and 26 have a switch (`[canard] trim`), off exactly
//! as spec §13.3 uses the model. The moment arms that the trim needs are not in the seed (spec
//! §5.4, §15), so this form accepts only `trim = false`; the canard coefficients are kept in the
//! file with their provenance for the trimmed form to come.

use serde::{Deserialize, Serialize};

use skyward_core::units::{deg_to_rad, KG_PER_LB, M2_PER_FT2, N_PER_LBF, PA_PER_PSF};
use skyward_data::check;
use skyward_data::report::{Validate, ValidationReport};

use crate::performance::{PerformanceLimits, PointPerformance, PowerSetting, Thrust};
use crate::schema::AircraftId;

/// The `aircraft.model` string of this form.
pub const MODEL_FORM: &str = "fighter_tvc_simple";
/// Where the bundled simple F-15 STOL/MTD model lives (shown in messages).
pub const F15_STOL_SIMPLE_FILE: &str = "data/aircraft/f15-stol-simple.toml";
/// The bundled simple F-15 STOL/MTD model (`data/aircraft/f15-stol-simple.toml`).
pub const F15_STOL_SIMPLE_TOML: &str =
    include_str!("../../../../data/aircraft/f15-stol-simple.toml");

/// Seconds per hour (fuel flows are written per hour).
const S_PER_HR: f64 = 3600.0;

/// The simple fighter model as written in its TOML file (units in the field names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FighterTvcSimpleFile {
    /// Identification (`model = "fighter_tvc_simple"`).
    pub aircraft: AircraftId,
    /// Reference area and weight.
    pub reference: Reference,
    /// Wing–body aerodynamics.
    pub aero: SimpleAero,
    /// Canard coefficients and the trim switch.
    pub canard: SimpleCanard,
    /// Constant thrust and fuel flow.
    pub engine: SimpleEngine,
    /// Structural and envelope limits.
    pub limits: Limits,
}

/// Reference area and weight.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// Wing reference area S, ft².
    pub wing_area_ft2: f64,
    /// Weight W, lb.
    pub weight_lb: f64,
}

/// Wing–body aerodynamics: linear lift, parabolic polar (eqs 15–16 without the canard).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimpleAero {
    /// C_L0,WB, lift coefficient at α = 0.
    pub cl0: f64,
    /// C_Lα,WB, per degree.
    pub cl_alpha_per_deg: f64,
    /// C_D0,WB.
    pub cd0: f64,
    /// K_WB, induced-drag factor.
    pub k: f64,
    /// Maximum aerodynamic lift coefficient C_Lmax (all Mach numbers).
    pub cl_max: f64,
}

/// Canard coefficients (on the wing area) and the trim switch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimpleCanard {
    /// Whether the canard trim (eq 26) and the canard lift and drag are modelled. Only `false`
    /// is accepted: the moment arms are not recoverable from the seed (spec §5.4).
    pub trim: bool,
    /// C_L0,c.
    pub cl0: f64,
    /// C_Lδc, per degree.
    pub cl_delta_per_deg: f64,
    /// C_D0,c.
    pub cd0: f64,
    /// K_c.
    pub k: f64,
}

/// Constant thrust and the affine fuel flow (eqs 17–18).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimpleEngine {
    /// Maximum military thrust (both engines), lbf.
    pub thrust_mil_lbf: f64,
    /// Maximum afterburner thrust (both engines), lbf.
    pub thrust_max_ab_lbf: f64,
    /// Fuel-flow slope t_ff at military power and below, lbm/(lbf·hr).
    pub fuel_flow_slope_mil_lbm_lbf_hr: f64,
    /// Fuel-flow slope t_ff at maximum afterburner, lbm/(lbf·hr).
    pub fuel_flow_slope_max_ab_lbm_lbf_hr: f64,
    /// Fuel flow at zero thrust t_0, lbm/hr.
    pub fuel_flow_zero_thrust_lbm_hr: f64,
    /// Thrust-line angle τ, deg (eq 19).
    pub thrust_angle_deg: f64,
}

/// Structural and envelope limits (spec §8).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Structural load factor n_max.
    pub load_factor_max: f64,
    /// Dynamic-pressure limit, lb/ft².
    pub qbar_max_psf: f64,
    /// Mach limit.
    pub mach_max: f64,
    /// Hardware nozzle limit |δN|, deg.
    pub nozzle_max_deg: f64,
}

/// Physical ranges of the simple fighter form (dimensionless unless stated).
pub mod ranges {
    use skyward_data::Range;

    /// Wing area.
    pub const WING_AREA_FT2: Range = Range::new(10.0, 10_000.0, "ft²");
    /// Weight.
    pub const WEIGHT_LB: Range = Range::new(1_000.0, 500_000.0, "lb");
    /// Zero-α lift coefficient.
    pub const CL0: Range = Range::new(-1.0, 1.0, "");
    /// Lift-curve slope.
    pub const CL_ALPHA_PER_DEG: Range = Range::new(0.005, 0.2, "per deg");
    /// Zero-lift drag coefficient.
    pub const CD0: Range = Range::new(1e-4, 1.0, "");
    /// Induced-drag factor.
    pub const K: Range = Range::new(1e-3, 2.0, "");
    /// C_Lmax.
    pub const CL_MAX: Range = Range::new(0.1, 5.0, "");
    /// Canard lift slope.
    pub const CL_DELTA_PER_DEG: Range = Range::new(0.0, 0.2, "per deg");
    /// Thrust per power setting.
    pub const THRUST_LBF: Range = Range::new(1.0, 500_000.0, "lbf");
    /// Fuel-flow slope.
    pub const FUEL_FLOW_SLOPE: Range = Range::new(0.1, 5.0, "lbm/(lbf·hr)");
    /// Fuel flow at zero thrust.
    pub const FUEL_FLOW_ZERO_LBM_HR: Range = Range::new(0.0, 100_000.0, "lbm/hr");
    /// Thrust-line angle.
    pub const THRUST_ANGLE_DEG: Range = Range::new(-30.0, 30.0, "deg");
    /// Structural load factor.
    pub const LOAD_FACTOR_MAX: Range = Range::new(1.0, 20.0, "");
    /// Dynamic-pressure limit.
    pub const QBAR_MAX_PSF: Range = Range::new(10.0, 20_000.0, "lb/ft²");
    /// Mach limit.
    pub const MACH_MAX: Range = Range::new(0.1, 10.0, "");
    /// Nozzle limit.
    pub const NOZZLE_MAX_DEG: Range = Range::new(0.0, 90.0, "deg");
}

impl Validate for FighterTvcSimpleFile {
    fn validate(&self, r: &mut ValidationReport) {
        r.nested("aircraft", |r| self.aircraft.check_model(r, MODEL_FORM));
        r.check("reference", &self.reference);
        r.check("aero", &self.aero);
        r.check("canard", &self.canard);
        r.check("engine", &self.engine);
        r.check("limits", &self.limits);
    }
}

impl Validate for Reference {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.wing_area_ft2, &ranges::WING_AREA_FT2);
        check!(r, within, self.weight_lb, &ranges::WEIGHT_LB);
    }
}

impl Validate for SimpleAero {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cl0, &ranges::CL0);
        check!(r, within, self.cl_alpha_per_deg, &ranges::CL_ALPHA_PER_DEG);
        check!(r, within, self.cd0, &ranges::CD0);
        check!(r, within, self.k, &ranges::K);
        check!(r, within, self.cl_max, &ranges::CL_MAX);
    }
}

impl Validate for SimpleCanard {
    fn validate(&self, r: &mut ValidationReport) {
        if self.trim {
            r.push(
                "trim",
                "false (the canard trim needs moment arms the seed does not give, spec §5.4)",
                "true",
            );
        }
        check!(r, within, self.cl0, &ranges::CL0);
        check!(r, within, self.cl_delta_per_deg, &ranges::CL_DELTA_PER_DEG);
        check!(r, within, self.cd0, &ranges::CD0);
        check!(r, within, self.k, &ranges::K);
    }
}

impl Validate for SimpleEngine {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.thrust_mil_lbf, &ranges::THRUST_LBF);
        check!(r, within, self.thrust_max_ab_lbf, &ranges::THRUST_LBF);
        if self.thrust_mil_lbf.is_finite()
            && self.thrust_max_ab_lbf.is_finite()
            && self.thrust_max_ab_lbf < self.thrust_mil_lbf
        {
            r.push(
                "thrust_max_ab_lbf",
                format!(
                    "at least thrust_mil_lbf ({})",
                    skyward_data::format::num(self.thrust_mil_lbf)
                ),
                skyward_data::format::num(self.thrust_max_ab_lbf),
            );
        }
        let slope = &ranges::FUEL_FLOW_SLOPE;
        check!(r, within, self.fuel_flow_slope_mil_lbm_lbf_hr, slope);
        check!(r, within, self.fuel_flow_slope_max_ab_lbm_lbf_hr, slope);
        let zero = &ranges::FUEL_FLOW_ZERO_LBM_HR;
        check!(r, within, self.fuel_flow_zero_thrust_lbm_hr, zero);
        check!(r, within, self.thrust_angle_deg, &ranges::THRUST_ANGLE_DEG);
    }
}

impl Validate for Limits {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.load_factor_max, &ranges::LOAD_FACTOR_MAX);
        check!(r, within, self.qbar_max_psf, &ranges::QBAR_MAX_PSF);
        check!(r, within, self.mach_max, &ranges::MACH_MAX);
        check!(r, within, self.nozzle_max_deg, &ranges::NOZZLE_MAX_DEG);
    }
}

/// The simple fighter model in SI, built by [`FighterTvcSimpleFile::to_si`].
#[derive(Debug, Clone, PartialEq)]
pub struct FighterTvcSimple {
    /// Display name.
    pub name: String,
    /// Wing area S, m².
    pub wing_area_m2: f64,
    /// Weight W, N.
    pub weight_n: f64,
    /// C_L0.
    pub cl0: f64,
    /// C_Lα, per rad.
    pub cl_alpha_per_rad: f64,
    /// C_D0.
    pub cd0: f64,
    /// K.
    pub k: f64,
    /// C_Lmax.
    pub cl_max: f64,
    /// Military thrust, N.
    pub thrust_mil_n: f64,
    /// Maximum-afterburner thrust, N.
    pub thrust_max_ab_n: f64,
    /// t_ff at military, kg/s per N.
    pub fuel_flow_slope_mil_kg_s_n: f64,
    /// t_ff at maximum afterburner, kg/s per N.
    pub fuel_flow_slope_max_ab_kg_s_n: f64,
    /// t_0, kg/s.
    pub fuel_flow_zero_thrust_kg_s: f64,
    /// τ, rad.
    pub thrust_angle_rad: f64,
    /// Limits in SI.
    pub limits: PerformanceLimits,
}

impl FighterTvcSimpleFile {
    /// Convert to the SI model (lb → N, ft² → m², deg → rad, per hour → per second).
    pub fn to_si(&self) -> FighterTvcSimple {
        let per_lbf_hr = KG_PER_LB / N_PER_LBF / S_PER_HR;
        FighterTvcSimple {
            name: self.aircraft.name.clone(),
            wing_area_m2: self.reference.wing_area_ft2 * M2_PER_FT2,
            weight_n: self.reference.weight_lb * N_PER_LBF,
            cl0: self.aero.cl0,
            cl_alpha_per_rad: self.aero.cl_alpha_per_deg / deg_to_rad(1.0),
            cd0: self.aero.cd0,
            k: self.aero.k,
            cl_max: self.aero.cl_max,
            thrust_mil_n: self.engine.thrust_mil_lbf * N_PER_LBF,
            thrust_max_ab_n: self.engine.thrust_max_ab_lbf * N_PER_LBF,
            fuel_flow_slope_mil_kg_s_n: self.engine.fuel_flow_slope_mil_lbm_lbf_hr * per_lbf_hr,
            fuel_flow_slope_max_ab_kg_s_n: self.engine.fuel_flow_slope_max_ab_lbm_lbf_hr
                * per_lbf_hr,
            fuel_flow_zero_thrust_kg_s: self.engine.fuel_flow_zero_thrust_lbm_hr * KG_PER_LB
                / S_PER_HR,
            thrust_angle_rad: deg_to_rad(self.engine.thrust_angle_deg),
            limits: PerformanceLimits {
                load_factor_max: self.limits.load_factor_max,
                qbar_max_pa: self.limits.qbar_max_psf * PA_PER_PSF,
                mach_max: self.limits.mach_max,
                nozzle_max_rad: deg_to_rad(self.limits.nozzle_max_deg),
            },
        }
    }
}

impl PointPerformance for FighterTvcSimple {
    fn name(&self) -> &str {
        &self.name
    }
    fn wing_area_m2(&self) -> f64 {
        self.wing_area_m2
    }
    fn weight_n(&self) -> f64 {
        self.weight_n
    }
    /// Constant thrust; gross = net (the simple model has one thrust, spec §13.3).
    fn thrust(&self, _mach: f64, _pressure_altitude_m: f64, power: PowerSetting) -> Thrust {
        let t = match power {
            PowerSetting::Military => self.thrust_mil_n,
            PowerSetting::MaxAfterburner => self.thrust_max_ab_n,
        };
        Thrust {
            gross_n: t,
            net_n: t,
        }
    }
    fn fuel_flow_kg_s(&self, thrust_n: f64, power: PowerSetting) -> f64 {
        let slope = match power {
            PowerSetting::Military => self.fuel_flow_slope_mil_kg_s_n,
            PowerSetting::MaxAfterburner => self.fuel_flow_slope_max_ab_kg_s_n,
        };
        slope * thrust_n + self.fuel_flow_zero_thrust_kg_s
    }
    fn thrust_angle_rad(&self) -> f64 {
        self.thrust_angle_rad
    }
    fn lift_coefficient(&self, alpha_rad: f64, _mach: f64) -> f64 {
        self.cl0 + self.cl_alpha_per_rad * alpha_rad
    }
    fn alpha_rad(&self, cl: f64, _mach: f64) -> f64 {
        (cl - self.cl0) / self.cl_alpha_per_rad
    }
    fn lift_slope_per_rad(&self, _alpha_rad: f64, _mach: f64) -> f64 {
        self.cl_alpha_per_rad
    }
    fn drag_coefficient(&self, cl: f64, _mach: f64) -> f64 {
        self.cd0 + self.k * cl * cl
    }
    fn cl_max(&self, _mach: f64) -> f64 {
        self.cl_max
    }
    fn limits(&self) -> PerformanceLimits {
        self.limits
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_data::load::parse_toml;
    use skyward_data::DataError;

    fn bundled() -> FighterTvcSimpleFile {
        parse_toml(F15_STOL_SIMPLE_TOML, F15_STOL_SIMPLE_FILE).unwrap()
    }

    #[test]
    fn bundled_file_holds_the_spec_4_3_values() {
        let f = bundled();
        assert_eq!(f.reference.wing_area_ft2, 608.0);
        assert_eq!(f.reference.weight_lb, 35_000.0);
        assert_eq!((f.aero.cl0, f.aero.cl_alpha_per_deg), (0.1, 0.05));
        assert_eq!((f.aero.cd0, f.aero.k), (0.02, 0.25));
        assert_eq!(f.engine.thrust_mil_lbf, 10_900.0);
        assert_eq!(f.engine.thrust_max_ab_lbf, 22_968.0);
        assert!(!f.canard.trim);
        let m = f.to_si();
        // 608 ft² = 56.485 m²; 35,000 lb = 155,687 N.
        assert!(
            (m.wing_area_m2 - 56.4851).abs() < 1e-4,
            "{}",
            m.wing_area_m2
        );
        assert!((m.weight_n / N_PER_LBF - 35_000.0).abs() < 1e-9);
        // α at C_L = 0.6 is (0.6 − 0.1)/0.05 = 10°.
        assert!((m.alpha_rad(0.6, 0.8) - deg_to_rad(10.0)).abs() < 1e-15);
        assert!((m.lift_coefficient(deg_to_rad(10.0), 0.8) - 0.6).abs() < 1e-15);
        assert!((m.drag_coefficient(0.2, 0.8) - 0.03).abs() < 1e-15);
        // Eq 18 at 10,900 lbf military: 0.833·10,900 + 1000 = 10,079.7 lbm/hr (spec §13.3).
        let t = m.thrust(0.8, 9144.0, PowerSetting::Military).net_n;
        let lbm_hr = m.fuel_flow_kg_s(t, PowerSetting::Military) * S_PER_HR / KG_PER_LB;
        assert!((lbm_hr - 10_079.7).abs() < 1e-6, "{lbm_hr}");
    }

    #[test]
    fn problems_are_reported_all_at_once_with_their_fields() {
        let bad = F15_STOL_SIMPLE_TOML
            .replace("trim = false", "trim = true")
            .replace("weight_lb = 35000.0", "weight_lb = -1.0")
            .replace("thrust_max_ab_lbf = 22968.0", "thrust_max_ab_lbf = 5000.0");
        match parse_toml::<FighterTvcSimpleFile>(&bad, "bad.toml") {
            Err(DataError::Invalid { report, .. }) => {
                let fields: Vec<_> = report.problems().iter().map(|p| p.field.as_str()).collect();
                assert_eq!(
                    fields,
                    [
                        "reference.weight_lb",
                        "canard.trim",
                        "engine.thrust_max_ab_lbf"
                    ]
                );
            }
            other => panic!("expected Invalid, got {other:?}"),
        }
    }
}
