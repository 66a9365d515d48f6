//! The AML fighter file as written (spec aml-combat §7.2): tables on shared grids, limits,
//! schedules, rate limits and the three weapon envelopes, in the seed's units (ft, lbf, deg),
//! each unit in the field name.
//!
//! Row index = first axis listed (spec §7.2): the load-factor and thrust tables have one row per
//! altitude, the aerodynamic tables one row per C_L, the dive-recovery table one row per
//! altitude. Every problem of a file is reported at once ([`Validate`]).

use serde::{Deserialize, Serialize};
use skyward_core::table::OutOfRange;
use skyward_data::check;
use skyward_data::format::num;
use skyward_data::report::{Validate, ValidationReport};

use crate::schema::AircraftId;

/// The `aircraft.model` string of the AML fighter form.
pub const MODEL_FORM: &str = "aml_fighter";

/// An AML fighter data file (spec §7.2), `model = "aml_fighter"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AmlFighterFile {
    /// Identification (`model = "aml_fighter"`).
    pub aircraft: AircraftId,
    /// Wing area, engine count, printed identifier, reference weight.
    pub reference: AmlReference,
    /// The breakpoint grids every table is defined on.
    pub grids: Grids,
    /// Maximum permissible and sustained load factor (F4VG, F4SG), `[lf_alt][lf_mach]`.
    pub load_factor: LoadFactorTables,
    /// Idle, military and afterburner thrust of ONE engine (TIDLE, TMIL, TAB),
    /// `[thrust_alt][thrust_mach]`.
    pub thrust: ThrustTables,
    /// α and C_D with slats/flaps retracted and extended (F4ALP, F5ALP, F4CDR, F5CDR),
    /// `[aero_cl][aero_mach]`.
    pub aero: AeroTables,
    /// C_Lmax(M), min/max Mach(H), dive-recovery angle (CLMAX, F4MMI, F4MMA, RECANG).
    pub limits: LimitTables,
    /// Speed-brake ΔC_D(M) (SBCDR) and the SBDEF boundary lines (spec §4.18).
    pub speed_brake: SpeedBrakeSection,
    /// Slat/flap schedule boundaries (SLAPDF, spec §4.19).
    pub slats: SlatSection,
    /// Body-rate limits and the FILTRT rate filter (spec §4.5).
    pub rates: RatesSection,
    /// Exactly three weapon envelopes W1..W3 (FIRCON, spec §4.6).
    pub weapon: Vec<WeaponSection>,
}

/// `[reference]`: wing area, engines, printed identifier, reference weight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AmlReference {
    /// Identifier printed in the column headers of the printouts (4 characters in the
    /// legacy deck, e.g. `F-4E`).
    pub id: String,
    /// Wing reference area SURF, ft².
    pub wing_area_ft2: f64,
    /// Number of engines; the thrust tables are per engine (the 1975 code hard-wires 2).
    pub engine_count: u32,
    /// Reference (air-combat) weight, lb: used by point-performance queries; an engagement
    /// gives each aircraft its own weight.
    pub weight_lb: f64,
}

/// `[grids]`: the breakpoints of every table (spec §7.2), and what a lookup outside them does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grids {
    /// Altitudes of the load-factor tables, ft (legacy: 0, 15k, 30k, 45k, 55k).
    pub lf_alt_ft: Vec<f64>,
    /// Mach numbers of the load-factor and dive-recovery tables (legacy: 12 values 0.2–2.4).
    pub lf_mach: Vec<f64>,
    /// Altitudes of the thrust tables, ft (legacy: 0–60k every 10k).
    pub thrust_alt_ft: Vec<f64>,
    /// Mach numbers of the thrust, C_Lmax and speed-brake tables (legacy: 14 values 0.2–2.4).
    pub thrust_mach: Vec<f64>,
    /// Lift coefficients of the aerodynamic tables (legacy: 0.0–2.0 step 0.1).
    pub aero_cl: Vec<f64>,
    /// Mach numbers of the aerodynamic tables (legacy: 10 values 0.2–2.0).
    pub aero_mach: Vec<f64>,
    /// Altitudes of the min/max Mach tables, ft (legacy: 0–60k every 5k).
    pub limit_alt_ft: Vec<f64>,
    /// Altitudes of the dive-recovery table, ft (legacy: 0–45k every 5k; no limit above).
    pub recovery_alt_ft: Vec<f64>,
    /// A lookup outside a grid: `"error"` (default; the run stops naming the table and the
    /// value, issue 11 item 6) or `"clamp"` (hold the edge value, spec §4.1 proposal).
    #[serde(default = "default_policy")]
    pub out_of_range: OutOfRange,
}

fn default_policy() -> OutOfRange {
    OutOfRange::Error
}

/// `[load_factor]`, `[lf_alt][lf_mach]`, g.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadFactorTables {
    /// Maximum permissible load factor F4VG, g.
    pub max_g: Vec<Vec<f64>>,
    /// Sustained load factor F4SG, g.
    pub sustained_g: Vec<Vec<f64>>,
}

/// `[thrust]`, ONE engine, `[thrust_alt][thrust_mach]`, lbf.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustTables {
    /// Idle thrust TIDLE, lbf (may be negative; may include speed-brake drag).
    pub idle_lbf: Vec<Vec<f64>>,
    /// Military thrust TMIL, lbf.
    pub mil_lbf: Vec<Vec<f64>>,
    /// Afterburner thrust TAB, lbf.
    pub ab_lbf: Vec<Vec<f64>>,
}

/// `[aero]`, `[aero_cl][aero_mach]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroTables {
    /// Angle of attack, slats/flaps retracted (F4ALP), deg.
    pub alpha_retracted_deg: Vec<Vec<f64>>,
    /// Angle of attack, slats/flaps extended (F5ALP), deg.
    pub alpha_extended_deg: Vec<Vec<f64>>,
    /// Drag coefficient, retracted (F4CDR).
    pub cd_retracted: Vec<Vec<f64>>,
    /// Drag coefficient, extended (F5CDR).
    pub cd_extended: Vec<Vec<f64>>,
}

/// `[limits]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitTables {
    /// C_Lmax(M) on `thrust_mach` (CLMAX).
    pub cl_max: Vec<f64>,
    /// Minimum permissible Mach on `limit_alt_ft` (F4MMI; unused by the 1975 program).
    pub mach_min: Vec<f64>,
    /// Maximum permissible Mach on `limit_alt_ft` (F4MMA; unused by the 1975 program).
    pub mach_max: Vec<f64>,
    /// Dive-recovery angle RECANG, deg, `[recovery_alt][lf_mach]`; no limit above the last
    /// altitude.
    pub dive_recovery_deg: Vec<Vec<f64>>,
}

/// One SBDEF boundary line in the Mach–altitude plane (spec §4.18):
/// `M = m30 + slope_hi_per_ft·(H − 30,000 ft)` above 30,000 ft, `slope_lo_per_ft` below.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundaryLine {
    /// Mach number on the line at 30,000 ft.
    pub m30: f64,
    /// Slope above 30,000 ft, per ft.
    pub slope_hi_per_ft: f64,
    /// Slope below 30,000 ft, per ft.
    pub slope_lo_per_ft: f64,
}

/// `[speed_brake]`: ΔC_D at full deflection and the permissible-deflection lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedBrakeSection {
    /// ΔC_D at full deflection on `thrust_mach` (SBCDR); zeros if the idle-thrust table
    /// already holds the speed-brake drag.
    pub cd_increment: Vec<f64>,
    /// No deflection at or above this line (M_0).
    pub m0: BoundaryLine,
    /// Full deflection at or below this line (M_m).
    pub mm: BoundaryLine,
    /// Slope change of the fraction (M_c).
    pub mc: BoundaryLine,
    /// Permissible fraction on the M_c line (Figure 5 missing; proposal 0.5).
    pub fraction_at_mc: f64,
}

/// `[slats]`: SLAPDF boundaries as `[altitude_ft, mach]` points, altitudes increasing
/// (spec §4.19 proposal). Fully extended at or below `full_boundary`, retracted at or above
/// `zero_boundary`, linear in Mach between. Without slats both are `[[0, 0], [60000, 0]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlatSection {
    /// `[altitude_ft, mach]` points of the full-deflection boundary.
    pub full_boundary: Vec<[f64; 2]>,
    /// `[altitude_ft, mach]` points of the zero-deflection boundary.
    pub zero_boundary: Vec<[f64; 2]>,
}

/// How FILTRT treats the required body rates (spec §4.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RateFilter {
    /// Clamp to the limits (off-line program, default; the sample shows clamped rates).
    #[default]
    Clamp,
    /// Clamp, then a first-order lag with time constant `tau_s` (DMS display smoothing).
    Lag,
}

/// `[rates]`: body-rate limits and the rate filter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RatesSection {
    /// Roll-rate limit, deg/s (sample: 90); also the transition roll rate.
    pub p_max_deg_s: f64,
    /// Pitch-rate limit, deg/s (sample: 25).
    pub q_max_deg_s: f64,
    /// Yaw-rate limit, deg/s (sample: 15).
    pub r_max_deg_s: f64,
    /// `"clamp"` (default) or `"lag"`.
    #[serde(default)]
    pub rate_filter: RateFilter,
    /// Lag time constant, s (used with `"lag"`; must be at least the integration step).
    #[serde(default = "default_tau_s")]
    pub tau_s: f64,
}

fn default_tau_s() -> f64 {
    0.1
}

/// `[[weapon]]`: one FIRCON envelope (spec §4.6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeaponSection {
    /// Name (W1, W2, W3 or a descriptive name).
    pub name: String,
    /// Minimum range, ft.
    pub range_min_ft: f64,
    /// Maximum range, ft.
    pub range_max_ft: f64,
    /// Largest |deviation angle|, deg.
    pub dev_max_deg: f64,
    /// Largest |angle off|, deg.
    pub ao_max_deg: f64,
}

/// Physical ranges of the AML fighter form (units in the names).
pub mod ranges {
    use skyward_data::Range;

    /// Wing area.
    pub const WING_AREA_FT2: Range = Range::new(10.0, 10_000.0, "ft²");
    /// Reference weight.
    pub const WEIGHT_LB: Range = Range::new(1_000.0, 500_000.0, "lb");
    /// Engine count.
    pub const ENGINE_COUNT: Range = Range::new(1.0, 8.0, "");
    /// Grid altitudes.
    pub const ALTITUDE_FT: Range = Range::new(-2_000.0, 100_000.0, "ft");
    /// Grid Mach numbers.
    pub const MACH: Range = Range::new(0.0, 5.0, "");
    /// Grid lift coefficients.
    pub const CL: Range = Range::new(0.0, 5.0, "");
    /// Load factors (max and sustained).
    pub const LOAD_FACTOR_G: Range = Range::new(0.0, 15.0, "g");
    /// Thrust of one engine.
    pub const THRUST_LBF: Range = Range::new(-20_000.0, 200_000.0, "lbf");
    /// Angle of attack.
    pub const ALPHA_DEG: Range = Range::new(-10.0, 60.0, "deg");
    /// Drag coefficient.
    pub const CD: Range = Range::new(0.0, 5.0, "");
    /// C_Lmax.
    pub const CL_MAX: Range = Range::new(0.1, 5.0, "");
    /// Dive-recovery angle.
    pub const DIVE_RECOVERY_DEG: Range = Range::new(0.0, 90.0, "deg");
    /// Speed-brake ΔC_D.
    pub const CD_INCREMENT: Range = Range::new(0.0, 1.0, "");
    /// SBDEF line Mach at 30,000 ft.
    pub const LINE_M30: Range = Range::new(0.0, 5.0, "");
    /// SBDEF line slope.
    pub const LINE_SLOPE_PER_FT: Range = Range::new(-1e-3, 1e-3, "per ft");
    /// Fraction on the M_c line.
    pub const FRACTION: Range = Range::new(0.0, 1.0, "");
    /// Body-rate limits.
    pub const RATE_DEG_S: Range = Range::new(1.0, 720.0, "deg/s");
    /// Rate-filter time constant.
    pub const TAU_S: Range = Range::new(1e-3, 10.0, "s");
    /// Weapon ranges.
    pub const WEAPON_RANGE_FT: Range = Range::new(0.0, 1_000_000.0, "ft");
    /// Weapon cone half-angles.
    pub const CONE_DEG: Range = Range::new(0.0, 180.0, "deg");
}

/// Number of `[[weapon]]` entries (FIRCON's three weapons per aircraft).
pub const WEAPON_COUNT: usize = 3;

impl Validate for AmlFighterFile {
    fn validate(&self, r: &mut ValidationReport) {
        r.nested("aircraft", |r| self.aircraft.check_model(r, MODEL_FORM));
        r.check("reference", &self.reference);
        r.check("grids", &self.grids);
        let g = &self.grids;
        let (nlf_h, nlf_m) = (g.lf_alt_ft.len(), g.lf_mach.len());
        let (nt_h, nt_m) = (g.thrust_alt_ft.len(), g.thrust_mach.len());
        let (na_cl, na_m) = (g.aero_cl.len(), g.aero_mach.len());
        r.nested("load_factor", |r| {
            table(
                r,
                "max_g",
                &self.load_factor.max_g,
                nlf_h,
                nlf_m,
                &ranges::LOAD_FACTOR_G,
            );
            let sus = &self.load_factor.sustained_g;
            table(r, "sustained_g", sus, nlf_h, nlf_m, &ranges::LOAD_FACTOR_G);
            sustained_at_most_max(r, &self.load_factor);
        });
        r.nested("thrust", |r| {
            let t = &self.thrust;
            table(r, "idle_lbf", &t.idle_lbf, nt_h, nt_m, &ranges::THRUST_LBF);
            table(r, "mil_lbf", &t.mil_lbf, nt_h, nt_m, &ranges::THRUST_LBF);
            table(r, "ab_lbf", &t.ab_lbf, nt_h, nt_m, &ranges::THRUST_LBF);
        });
        r.nested("aero", |r| {
            let a = &self.aero;
            let alpha = &ranges::ALPHA_DEG;
            table(
                r,
                "alpha_retracted_deg",
                &a.alpha_retracted_deg,
                na_cl,
                na_m,
                alpha,
            );
            table(
                r,
                "alpha_extended_deg",
                &a.alpha_extended_deg,
                na_cl,
                na_m,
                alpha,
            );
            table(r, "cd_retracted", &a.cd_retracted, na_cl, na_m, &ranges::CD);
            table(r, "cd_extended", &a.cd_extended, na_cl, na_m, &ranges::CD);
            lift_slope_defined(r, g, "alpha_retracted_deg", &a.alpha_retracted_deg);
            lift_slope_defined(r, g, "alpha_extended_deg", &a.alpha_extended_deg);
        });
        r.nested("limits", |r| {
            let l = &self.limits;
            column(
                r,
                "cl_max",
                &l.cl_max,
                nt_m,
                "thrust_mach point",
                &ranges::CL_MAX,
            );
            let nl = g.limit_alt_ft.len();
            column(
                r,
                "mach_min",
                &l.mach_min,
                nl,
                "limit_alt_ft point",
                &ranges::MACH,
            );
            column(
                r,
                "mach_max",
                &l.mach_max,
                nl,
                "limit_alt_ft point",
                &ranges::MACH,
            );
            let nrec = g.recovery_alt_ft.len();
            let rec = &ranges::DIVE_RECOVERY_DEG;
            table(
                r,
                "dive_recovery_deg",
                &l.dive_recovery_deg,
                nrec,
                nlf_m,
                rec,
            );
        });
        r.nested("speed_brake", |r| {
            let s = &self.speed_brake;
            let inc = &ranges::CD_INCREMENT;
            column(
                r,
                "cd_increment",
                &s.cd_increment,
                nt_m,
                "thrust_mach point",
                inc,
            );
            s.validate(r);
        });
        r.check("slats", &self.slats);
        r.check("rates", &self.rates);
        if self.weapon.len() != WEAPON_COUNT {
            r.push(
                "weapon",
                format!("{WEAPON_COUNT} [[weapon]] entries (W1, W2, W3)"),
                format!("{} entries", self.weapon.len()),
            );
        }
        r.check("weapon", &self.weapon);
    }
}

/// A `[rows][cols]` table: shape, then each value in `range` (first offender per row).
fn table(
    r: &mut ValidationReport,
    field: &str,
    rows: &[Vec<f64>],
    nrows: usize,
    ncols: usize,
    range: &skyward_data::Range,
) {
    let before = r.len();
    r.table_shape_2d(field, nrows, ncols, rows);
    if r.len() > before {
        return;
    }
    for (i, row) in rows.iter().enumerate() {
        if let Some((j, v)) = row.iter().enumerate().find(|(_, v)| !range.contains(**v)) {
            r.push(
                &format!("{field}[{i}][{j}]"),
                format!("a value in {range}"),
                num(*v),
            );
        }
    }
}

/// A 1-D column on a grid of `n` points, each value in `range`.
fn column(
    r: &mut ValidationReport,
    field: &str,
    values: &[f64],
    n: usize,
    what: &str,
    range: &skyward_data::Range,
) {
    let before = r.len();
    r.len_matches(field, values.len(), n, what);
    if r.len() > before {
        return;
    }
    if let Some((i, v)) = values
        .iter()
        .enumerate()
        .find(|(_, v)| !range.contains(**v))
    {
        r.push(
            &format!("{field}[{i}]"),
            format!("a value in {range}"),
            num(*v),
        );
    }
}

fn sustained_at_most_max(r: &mut ValidationReport, t: &LoadFactorTables) {
    for (i, (smax, ssus)) in t.max_g.iter().zip(&t.sustained_g).enumerate() {
        if let Some(j) = (0..smax.len().min(ssus.len())).find(|&j| ssus[j] > smax[j]) {
            r.push(
                &format!("sustained_g[{i}][{j}]"),
                format!("at most max_g[{i}][{j}] ({})", num(smax[j])),
                num(ssus[j]),
            );
        }
    }
}

/// The lift-curve slope for negative C_L needs α(0.1) < α(0.3) in every Mach column (spec
/// §4.1; the grid must hold C_L = 0.1 and 0.3).
fn lift_slope_defined(r: &mut ValidationReport, g: &Grids, field: &str, alpha: &[Vec<f64>]) {
    let find = |cl: f64| g.aero_cl.iter().position(|c| (c - cl).abs() < 1e-9);
    let (Some(i1), Some(i3)) = (find(0.1), find(0.3)) else {
        r.push(
            "grids.aero_cl",
            "breakpoints at C_L = 0.1 and 0.3 (the lift-curve slope for negative C_L, spec §4.1)",
            "a grid without them",
        );
        return;
    };
    let (Some(row1), Some(row3)) = (alpha.get(i1), alpha.get(i3)) else {
        return;
    };
    if let Some(j) = (0..row1.len().min(row3.len())).find(|&j| row3[j] <= row1[j]) {
        r.push(
            &format!("{field}[{i3}][{j}]"),
            format!(
                "more than {field}[{i1}][{j}] ({}): α must grow with C_L",
                num(row1[j])
            ),
            num(row3[j]),
        );
    }
}

impl Validate for AmlReference {
    fn validate(&self, r: &mut ValidationReport) {
        if self.id.trim().is_empty() {
            r.push("id", "a non-empty identifier", "\"\"");
        }
        check!(r, within, self.wing_area_ft2, &ranges::WING_AREA_FT2);
        r.within(
            "engine_count",
            f64::from(self.engine_count),
            &ranges::ENGINE_COUNT,
        );
        check!(r, within, self.weight_lb, &ranges::WEIGHT_LB);
    }
}

impl Validate for Grids {
    fn validate(&self, r: &mut ValidationReport) {
        let axes: [(&str, &Vec<f64>, &skyward_data::Range); 8] = [
            ("lf_alt_ft", &self.lf_alt_ft, &ranges::ALTITUDE_FT),
            ("lf_mach", &self.lf_mach, &ranges::MACH),
            ("thrust_alt_ft", &self.thrust_alt_ft, &ranges::ALTITUDE_FT),
            ("thrust_mach", &self.thrust_mach, &ranges::MACH),
            ("aero_cl", &self.aero_cl, &ranges::CL),
            ("aero_mach", &self.aero_mach, &ranges::MACH),
            ("limit_alt_ft", &self.limit_alt_ft, &ranges::ALTITUDE_FT),
            (
                "recovery_alt_ft",
                &self.recovery_alt_ft,
                &ranges::ALTITUDE_FT,
            ),
        ];
        for (field, axis, range) in axes {
            r.min_len(field, axis.len(), 2);
            r.strictly_increasing(field, axis);
            if let Some((i, v)) = axis.iter().enumerate().find(|(_, v)| !range.contains(**v)) {
                r.push(
                    &format!("{field}[{i}]"),
                    format!("a value in {range}"),
                    num(*v),
                );
            }
        }
    }
}

impl Validate for SpeedBrakeSection {
    fn validate(&self, r: &mut ValidationReport) {
        for (name, line) in [("m0", &self.m0), ("mm", &self.mm), ("mc", &self.mc)] {
            r.nested(name, |r| {
                check!(r, within, line.m30, &ranges::LINE_M30);
                check!(r, within, line.slope_hi_per_ft, &ranges::LINE_SLOPE_PER_FT);
                check!(r, within, line.slope_lo_per_ft, &ranges::LINE_SLOPE_PER_FT);
            });
        }
        check!(r, within, self.fraction_at_mc, &ranges::FRACTION);
        // The lines must be ordered M_m < M_c < M_0 over the altitudes flown; checked at the
        // ends of the spec's altitude band (the lines are straight on either side of 30 kft).
        for h in [0.0, 30_000.0, 60_000.0] {
            let (m, c, z) = (self.mm.mach_at(h), self.mc.mach_at(h), self.m0.mach_at(h));
            if !(m < c && c < z) {
                r.push(
                    "mc",
                    format!("boundary lines ordered M_m < M_c < M_0 at {} ft", num(h)),
                    format!("{} / {} / {}", num(m), num(c), num(z)),
                );
                break;
            }
        }
    }
}

impl BoundaryLine {
    /// Mach number on the line at altitude `altitude_ft`, ft.
    pub fn mach_at(&self, altitude_ft: f64) -> f64 {
        let dh = altitude_ft - 30_000.0;
        let slope = if altitude_ft > 30_000.0 {
            self.slope_hi_per_ft
        } else {
            self.slope_lo_per_ft
        };
        self.m30 + slope * dh
    }
}

impl Validate for SlatSection {
    fn validate(&self, r: &mut ValidationReport) {
        for (field, points) in [
            ("full_boundary", &self.full_boundary),
            ("zero_boundary", &self.zero_boundary),
        ] {
            r.min_len(field, points.len(), 2);
            let h: Vec<f64> = points.iter().map(|p| p[0]).collect();
            let m: Vec<f64> = points.iter().map(|p| p[1]).collect();
            r.strictly_increasing(field, &h);
            if let Some((i, v)) = m
                .iter()
                .enumerate()
                .find(|(_, v)| !ranges::MACH.contains(**v))
            {
                r.push(
                    &format!("{field}[{i}][1]"),
                    format!("a Mach number in {}", ranges::MACH),
                    num(*v),
                );
            }
        }
    }
}

impl Validate for RatesSection {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.p_max_deg_s, &ranges::RATE_DEG_S);
        check!(r, within, self.q_max_deg_s, &ranges::RATE_DEG_S);
        check!(r, within, self.r_max_deg_s, &ranges::RATE_DEG_S);
        check!(r, within, self.tau_s, &ranges::TAU_S);
    }
}

impl Validate for WeaponSection {
    fn validate(&self, r: &mut ValidationReport) {
        if self.name.trim().is_empty() {
            r.push("name", "a non-empty name", "\"\"");
        }
        check!(r, within, self.range_min_ft, &ranges::WEAPON_RANGE_FT);
        check!(r, within, self.range_max_ft, &ranges::WEAPON_RANGE_FT);
        if self.range_max_ft <= self.range_min_ft {
            r.push(
                "range_max_ft",
                format!("more than range_min_ft ({})", num(self.range_min_ft)),
                num(self.range_max_ft),
            );
        }
        check!(r, within, self.dev_max_deg, &ranges::CONE_DEG);
        check!(r, within, self.ao_max_deg, &ranges::CONE_DEG);
    }
}
