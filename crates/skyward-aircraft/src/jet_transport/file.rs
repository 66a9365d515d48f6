//! TOML schema of a "jet transport, seed-000 model form" aircraft (imperial, unit-suffixed
//! field names as in the seed), and its physical validation.
//!
//! The file is converted once into the SI model [`super::JetTransport`] by
//! [`JetTransportFile::build`]. Field meanings and seed citations are given per field; the
//! bundled `data/aircraft/b707-320b.toml` cites the seed equation, table or listing word for
//! every number.

use serde::Deserialize;

pub use crate::schema::AircraftId;
use crate::schema::{Geometry, MassProperties};
use skyward_data::report::{Validate, ValidationReport};

/// Whole aircraft file (seed 000 Chapter II; spec nav4d-707 §2, §4, §5, §7.2).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JetTransportFile {
    /// Identification.
    pub aircraft: AircraftId,
    /// Reference geometry (seed §2.5.1).
    pub geometry: Geometry,
    /// Weight and inertias (spec §4.1).
    pub mass: MassProperties,
    /// Aerodynamic coefficients (seed eqs 2-15…2-22, spec §4.7).
    pub aero: AeroFile,
    /// Control deflection limits (seed Table 2-3).
    pub controls: ControlsFile,
    /// Engines (seed eqs 2-23…2-26, spec §5).
    pub engines: EnginesFile,
    /// Minimum/maximum TAS lines of the navigation logic (listing MIMAS, spec §7.2).
    pub envelope: EnvelopeFile,
    /// Autopilot/pilot-model gains (spec §9 design proposal); every field defaults.
    #[serde(default)]
    pub autopilot: crate::autopilot_gains::AutopilotGains,
}

/// All aerodynamic coefficient groups.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroFile {
    /// Lift (eqs 2-15, 2-16).
    pub lift: LiftFile,
    /// Drag (eqs 2-17, 2-18).
    pub drag: DragFile,
    /// Side force (eq 2-19).
    pub side: SideFile,
    /// Rolling moment (eq 2-20).
    pub roll: RollFile,
    /// Pitching moment (eq 2-21).
    pub pitch: PitchFile,
    /// Yawing moment (eq 2-22).
    pub yaw: YawFile,
}

/// Stall law above the critical wing angle α0,s (spec §4.3, §11 item 9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StallLaw {
    /// α0,eff = 2·α0,s − α0: lift falls linearly past the stall (listing, recommended).
    Mirror,
    /// α0,eff = min(α0, α0,s): lift holds at C_Lmax (alternative of §11 item 9).
    Clamp,
}

/// Lift coefficients (eq 2-15, eq 2-16).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftFile {
    /// C_Lα(M) = c0 + c1·M + c2·M², constant term, per rad.
    pub cl_alpha_c0_per_rad: f64,
    /// C_Lα(M) linear term, per rad per Mach.
    pub cl_alpha_c1_per_rad: f64,
    /// C_Lα(M) quadratic term, per rad per Mach².
    pub cl_alpha_c2_per_rad: f64,
    /// Wing incidence: α0 = α + incidence, deg.
    pub incidence_deg: f64,
    /// Flap angle above which the flap increments act (lift and drag), deg.
    pub flap_threshold_deg: f64,
    /// ΔC_Lα,F added to the lift slope with flaps above the threshold, per rad.
    pub cl_alpha_flap_increment_per_rad: f64,
    /// C_LδF per degree of flap above the threshold.
    pub cl_flap_per_deg: f64,
    /// C_LδE per degree of elevator (TE down positive).
    pub cl_elevator_per_deg: f64,
    /// Critical wing angle α0,s, deg.
    pub stall_alpha0_deg: f64,
    /// Stall law above α0,s.
    pub stall_law: StallLaw,
}

/// One band of a Mach-banded law: `offset + slope_per_mach·(M − ref_mach)` for
/// `from_mach ≤ M < next from_mach`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MachBandFile {
    /// Lower Mach edge of the band.
    pub from_mach: f64,
    /// Value at `ref_mach` (dimensionless).
    pub offset: f64,
    /// Slope, per Mach.
    pub slope_per_mach: f64,
    /// Mach about which the slope applies.
    pub ref_mach: f64,
}

/// Drag coefficients (eq 2-17) and the spoiler blow-down law (eq 2-18).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragFile {
    /// C_Dmin(M) bands.
    pub cd_min_bands: Vec<MachBandFile>,
    /// Induced-drag factor k(M) bands (drag = … + k·C_L²).
    pub k_bands: Vec<MachBandFile>,
    /// ΔC_D with the gear down.
    pub cd_gear: f64,
    /// C_DδF per degree of flap above the lift threshold (spec §11 item 8).
    pub cd_flap_per_deg: f64,
    /// C_DδB per degree of spoiler.
    pub cd_spoiler_per_deg: f64,
    /// Spoiler blow-down onset, KIAS (eq 2-18).
    pub spoiler_blowdown_onset_kias_kt: f64,
    /// Spoiler blow-down slope, degrees of spoiler lost per knot above the onset (eq 2-18).
    pub spoiler_blowdown_slope_deg_per_kt: f64,
}

/// Side-force coefficients (eq 2-19).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideFile {
    /// C_yβ, per rad.
    pub cy_beta_per_rad: f64,
    /// C_yδR, per degree of rudder (TE left positive).
    pub cy_rudder_per_deg: f64,
}

/// Rolling-moment coefficients (eq 2-20).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollFile {
    /// C_lβ, per rad.
    pub cl_beta_per_rad: f64,
    /// C_lδA, per degree of aileron (right TE up positive).
    pub cl_aileron_per_deg: f64,
    /// C_lδR, per degree of rudder.
    pub cl_rudder_per_deg: f64,
    /// C_lp, per rad (multiplies ¼ρVSb²·p).
    pub cl_p_per_rad: f64,
}

/// Pitching-moment coefficients (eq 2-21).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PitchFile {
    /// C_m0.
    pub cm_0: f64,
    /// C_mα, per rad of fuselage α.
    pub cm_alpha_per_rad: f64,
    /// C_mδE, per degree of elevator (spec §11 item 8).
    pub cm_elevator_per_deg: f64,
    /// Flap angle above which the flap pitching moment acts, deg.
    pub cm_flap_threshold_deg: f64,
    /// C_mδF, per degree of flap above `cm_flap_threshold_deg` (spec §11 item 8).
    pub cm_flap_per_deg: f64,
    /// C_mq + C_mα̇, per rad (multiplies ¼ρVSc̄²·q).
    pub cm_q_plus_alpha_dot_per_rad: f64,
}

/// Yawing-moment coefficients (eq 2-22).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct YawFile {
    /// C_nβ, per rad.
    pub cn_beta_per_rad: f64,
    /// C_nδR, per degree of rudder.
    pub cn_rudder_per_deg: f64,
    /// C_nr, per rad (multiplies ¼ρVSb²·r).
    pub cn_r_per_rad: f64,
}

/// Control deflection limits (seed Table 2-3; spec §2.5, §11 item 14).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlsFile {
    /// Elevator trailing-edge-down limit, deg (positive number).
    pub elevator_te_down_max_deg: f64,
    /// Elevator trailing-edge-up limit, deg (positive number; the deflection is −this).
    pub elevator_te_up_max_deg: f64,
    /// Aileron limit (symmetric), deg.
    pub aileron_max_deg: f64,
    /// Rudder limit (symmetric), deg.
    pub rudder_max_deg: f64,
    /// Spoiler (speed-brake) full extension, deg.
    pub spoiler_max_deg: f64,
    /// Flap full extension, deg.
    pub flap_max_deg: f64,
    /// Flap travel time from 0 to full, s.
    pub flap_full_travel_s: f64,
}

/// Engine set (seed §2.7; spec §5).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnginesFile {
    /// Engine designation, e.g. "P&W JT3D-1".
    pub designation: String,
    /// Number of identical engines; thrust per engine is multiplied by this.
    pub count: u32,
    /// Throttle law exponent n in T = T_idle + (T_max − T_idle)·τⁿ (eq 2-26: n = 2).
    pub throttle_exponent: f64,
    /// Maximum-thrust fit (eqs 2-23, 2-24).
    pub max_thrust: ThrustFitFile,
    /// Idle-thrust fit (eqs 2-23, 2-25).
    pub idle_thrust: ThrustFitFile,
}

/// Per-engine bilinear thrust fit, as coded in the listing:
/// `T(h, M) = thrust_static_sl_lbf + static_lapse_lbf_per_ft·h + G(h)·M`, G from the bands.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustFitFile {
    /// Static (M = 0) sea-level thrust, lbf.
    pub thrust_static_sl_lbf: f64,
    /// ∂T/∂h at M = 0, lbf/ft.
    pub static_lapse_lbf_per_ft: f64,
    /// Mach gradient G(h) = ∂T/∂M, as altitude bands.
    pub mach_gradient_bands: Vec<AltitudeBandFile>,
}

/// One altitude band of a thrust Mach gradient:
/// `G = offset_lbf_per_mach + slope_lbf_per_mach_ft·(h − ref_altitude_ft)`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AltitudeBandFile {
    /// Lower altitude edge of the band, ft.
    pub from_altitude_ft: f64,
    /// ∂T/∂M at `ref_altitude_ft`, lbf per Mach.
    pub offset_lbf_per_mach: f64,
    /// ∂²T/∂h∂M, lbf per Mach per ft.
    pub slope_lbf_per_mach_ft: f64,
    /// Altitude about which the slope applies, ft.
    pub ref_altitude_ft: f64,
}

/// MIMAS minimum/maximum TAS lines (spec §7.2, Errata: decoded listing words).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeFile {
    /// V_min at sea level, KTAS.
    pub vmin_sl_kt: f64,
    /// V_min slope, KTAS per ft (all altitudes).
    pub vmin_slope_kt_per_ft: f64,
    /// Altitude of the V_max break, ft.
    pub vmax_break_alt_ft: f64,
    /// V_max at the break, KTAS.
    pub vmax_break_kt: f64,
    /// V_max slope below the break, KTAS per ft.
    pub vmax_slope_below_kt_per_ft: f64,
    /// V_max slope above the break, KTAS per ft (spec §11 item 1: listing −0.0024).
    pub vmax_slope_above_kt_per_ft: f64,
}

// ------------------------------------------------------------------ validation

/// Physical ranges of every number of a jet-transport file (units as in the field names;
/// `docs/aircraft-file-format.md`, "Ranges"). Generous enough for any transport aircraft, tight
/// enough that no value the model can be given overflows or flips a bound.
pub mod ranges {
    use skyward_data::Range;

    /// Mach range over which the Mach laws (C_Lα(M), C_Dmin(M), k(M)) must stay physical.
    pub const MACH_DOMAIN: Range = Range::new(0.0, 1.0, "");
    /// Altitude range over which the thrust fits and the MIMAS lines must stay physical, ft.
    pub const ALTITUDE_DOMAIN_FT: Range = Range::new(0.0, 45_000.0, "ft");
    /// C_Lα(M) coefficients c0, c1, c2.
    pub const CL_ALPHA_COEFF_PER_RAD: Range = Range::new(-20.0, 20.0, "per rad");
    /// C_Lα(M) itself over [`MACH_DOMAIN`].
    pub const CL_ALPHA_PER_RAD: Range = Range::new(0.5, 20.0, "per rad");
    /// Wing incidence.
    pub const INCIDENCE_DEG: Range = Range::new(-10.0, 10.0, "deg");
    /// Flap thresholds.
    pub const FLAP_THRESHOLD_DEG: Range = Range::new(0.0, 90.0, "deg");
    /// Critical wing angle α0,s.
    pub const STALL_ALPHA0_DEG: Range = Range::new(1.0, 45.0, "deg");
    /// Fuselage stall angle α0,s − incidence (the trim and the α check bound α with it).
    pub const STALL_ALPHA_FUSELAGE_DEG: Range = Range::new(2.0, 40.0, "deg");
    /// Static and damping derivatives per rad of α, β or rate (C_Lα,F, C_yβ, C_lβ, C_mα, C_nβ).
    pub const DERIVATIVE_PER_RAD: Range = Range::new(-50.0, 50.0, "per rad");
    /// Damping derivatives (C_lp, C_nr, C_mq + C_mα̇): they must damp.
    pub const DAMPING_PER_RAD: Range = Range::new(-200.0, 0.0, "per rad");
    /// Control and flap derivatives per degree of deflection.
    pub const CONTROL_PER_DEG: Range = Range::new(-0.1, 0.1, "per deg");
    /// Drag increments per degree of flap or spoiler (drag, never thrust).
    pub const DRAG_PER_DEG: Range = Range::new(0.0, 0.01, "per deg");
    /// C_m0.
    pub const CM_0: Range = Range::new(-1.0, 1.0, "");
    /// ΔC_D of the gear.
    pub const CD_GEAR: Range = Range::new(0.0, 0.1, "");
    /// Spoiler blow-down onset, KIAS.
    pub const BLOWDOWN_ONSET_KT: Range = Range::new(0.0, 500.0, "kt");
    /// Spoiler blow-down slope.
    pub const BLOWDOWN_SLOPE_DEG_PER_KT: Range = Range::new(0.0, 10.0, "deg/kt");
    /// Mach band edges and reference Machs.
    pub const BAND_MACH: Range = Range::new(0.0, 5.0, "");
    /// Mach band offsets (C_Dmin, k).
    pub const BAND_OFFSET: Range = Range::new(-1.0, 1.0, "");
    /// Mach band slopes.
    pub const BAND_SLOPE_PER_MACH: Range = Range::new(-100.0, 100.0, "per Mach");
    /// C_Dmin(M) and k(M) over [`MACH_DOMAIN`] (a negative drag or induced-drag factor is not
    /// physical).
    pub const BAND_VALUE: Range = Range::new(0.0, 2.0, "");
    /// Elevator, aileron and rudder limits (each side must allow some travel).
    pub const SURFACE_LIMIT_DEG: Range = Range::new(0.1, 60.0, "deg");
    /// Spoiler and flap full extension.
    pub const EXTENSION_DEG: Range = Range::new(0.0, 90.0, "deg");
    /// Flap full-travel time.
    pub const FLAP_TRAVEL_S: Range = Range::new(0.1, 600.0, "s");
    /// Engine count.
    pub const ENGINE_COUNT: Range = Range::new(1.0, 16.0, "engines");
    /// Throttle law exponent n.
    pub const THROTTLE_EXPONENT: Range = Range::new(0.5, 4.0, "");
    /// Static sea-level thrust per engine.
    pub const STATIC_THRUST_LBF: Range = Range::new(0.0, 200_000.0, "lbf");
    /// Static thrust lapse with altitude.
    pub const THRUST_LAPSE_LBF_PER_FT: Range = Range::new(-100.0, 100.0, "lbf/ft");
    /// Thrust-gradient band edges and reference altitudes.
    pub const BAND_ALTITUDE_FT: Range = Range::new(-2_000.0, 100_000.0, "ft");
    /// Thrust Mach gradient ∂T/∂M.
    pub const THRUST_GRADIENT_LBF_PER_MACH: Range = Range::new(-200_000.0, 200_000.0, "lbf/Mach");
    /// ∂²T/∂h∂M.
    pub const THRUST_GRADIENT_SLOPE_LBF_PER_MACH_FT: Range =
        Range::new(-100.0, 100.0, "lbf/(Mach·ft)");
    /// MIMAS speeds (V_min at sea level, V_max at the break).
    pub const ENVELOPE_SPEED_KT: Range = Range::new(10.0, 1_500.0, "kt");
    /// MIMAS slopes.
    pub const ENVELOPE_SLOPE_KT_PER_FT: Range = Range::new(-0.1, 0.1, "kt/ft");
    /// Altitude of the V_max break.
    pub const ENVELOPE_BREAK_FT: Range = Range::new(0.0, 100_000.0, "ft");
}

use ranges::*;
use skyward_data::check;
use skyward_data::format::num;

impl Validate for JetTransportFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.nested("aircraft", |r| {
            self.aircraft.check_model(r, super::MODEL_FORM)
        });
        report.check("geometry", &self.geometry);
        report.check("mass", &self.mass);
        report.check("aero", &self.aero);
        report.check("controls", &self.controls);
        report.check("engines", &self.engines);
        report.check("envelope", &self.envelope);
        report.check("autopilot", &self.autopilot);
    }
}

impl Validate for AeroFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.check("lift", &self.lift);
        report.check("drag", &self.drag);
        report.check("side", &self.side);
        report.check("roll", &self.roll);
        report.check("pitch", &self.pitch);
        report.check("yaw", &self.yaw);
    }
}

impl Validate for LiftFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cl_alpha_c0_per_rad, &CL_ALPHA_COEFF_PER_RAD);
        check!(r, within, self.cl_alpha_c1_per_rad, &CL_ALPHA_COEFF_PER_RAD);
        check!(r, within, self.cl_alpha_c2_per_rad, &CL_ALPHA_COEFF_PER_RAD);
        check!(r, within, self.incidence_deg, &INCIDENCE_DEG);
        check!(r, within, self.flap_threshold_deg, &FLAP_THRESHOLD_DEG);
        check!(
            r,
            within,
            self.cl_alpha_flap_increment_per_rad,
            &DERIVATIVE_PER_RAD
        );
        check!(r, within, self.cl_flap_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.cl_elevator_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.stall_alpha0_deg, &STALL_ALPHA0_DEG);
        // C_Lα(M) = c0 + c1·M + c2·M² must stay a lift slope over the Mach domain: its
        // extremes are at the ends and at the vertex −c1/(2·c2).
        let c = [
            self.cl_alpha_c0_per_rad,
            self.cl_alpha_c1_per_rad,
            self.cl_alpha_c2_per_rad,
        ];
        if c.iter().all(|v| CL_ALPHA_COEFF_PER_RAD.contains(*v)) {
            let at = |m: f64| c[0] + c[1] * m + c[2] * m * m;
            let mut machs = vec![MACH_DOMAIN.min, MACH_DOMAIN.max];
            if c[2] != 0.0 {
                let vertex = -c[1] / (2.0 * c[2]);
                if MACH_DOMAIN.contains(vertex) {
                    machs.push(vertex);
                }
            }
            if let Some(m) = machs
                .into_iter()
                .find(|m| !CL_ALPHA_PER_RAD.contains(at(*m)))
            {
                r.push(
                    "cl_alpha_c0_per_rad",
                    format!(
                        "C_Lα(M) = c0 + c1·M + c2·M² in {CL_ALPHA_PER_RAD} for M in {MACH_DOMAIN}"
                    ),
                    format!("C_Lα({}) = {}", num(m), num(at(m))),
                );
            }
        }
        // The α range of the trim and of the run is −10° … (α0,s − incidence) + 2°.
        let stall_fuselage_deg = self.stall_alpha0_deg - self.incidence_deg;
        if INCIDENCE_DEG.contains(self.incidence_deg)
            && STALL_ALPHA0_DEG.contains(self.stall_alpha0_deg)
            && !STALL_ALPHA_FUSELAGE_DEG.contains(stall_fuselage_deg)
        {
            r.push(
                "incidence_deg",
                format!(
                    "stall_alpha0_deg − incidence_deg (the fuselage stall angle) in \
                     {STALL_ALPHA_FUSELAGE_DEG}"
                ),
                format!(
                    "{} − {} = {}",
                    num(self.stall_alpha0_deg),
                    num(self.incidence_deg),
                    num(stall_fuselage_deg)
                ),
            );
        }
    }
}

/// A band table: 1 to [`super::MAX_BANDS`] bands, lower edges strictly increasing (reported
/// at the offending band, so the message carries its line), each field in its range, and the
/// law's value in `value_range` over `domain` (checked at both ends of every band).
fn validate_bands<B>(
    r: &mut ValidationReport,
    field: &str,
    bands: &[B],
    edge: (&str, fn(&B) -> f64),
    eval: fn(&B, f64) -> f64,
    domain: &skyward_data::Range,
    value_range: &skyward_data::Range,
) {
    let before = r.len();
    r.min_len(field, bands.len(), 1);
    r.max_len(field, bands.len(), super::MAX_BANDS);
    let (edge_name, edge_of) = edge;
    for i in 1..bands.len() {
        let (prev, this) = (edge_of(&bands[i - 1]), edge_of(&bands[i]));
        if prev.is_finite() && this.is_finite() && this <= prev {
            r.push(
                &format!("{field}[{i}].{edge_name}"),
                "band edges increasing",
                format!("{} after {}", num(this), num(prev)),
            );
        }
    }
    if r.len() > before {
        return; // the law is not well formed; its values would only repeat the problem
    }
    for (i, band) in bands.iter().enumerate() {
        let lo = if i == 0 {
            domain.min
        } else {
            edge_of(band).max(domain.min)
        };
        let hi = bands
            .get(i + 1)
            .map_or(domain.max, |next| edge_of(next).min(domain.max));
        if lo > hi {
            continue; // the band lies outside the domain
        }
        for x in [lo, hi] {
            let v = eval(band, x);
            if !value_range.contains(v) {
                r.push(
                    &format!("{field}[{i}].offset"),
                    format!("the band's value in {value_range} over its part of {domain}"),
                    format!("{} at {}", num(v), num(x)),
                );
                break;
            }
        }
    }
}

fn validate_mach_bands(report: &mut ValidationReport, field: &str, bands: &[MachBandFile]) {
    let before = report.len();
    for (i, b) in bands.iter().enumerate() {
        report.nested(&format!("{field}[{i}]"), |r| {
            check!(r, within, b.from_mach, &BAND_MACH);
            check!(r, within, b.offset, &BAND_OFFSET);
            check!(r, within, b.slope_per_mach, &BAND_SLOPE_PER_MACH);
            check!(r, within, b.ref_mach, &BAND_MACH);
        });
    }
    if report.len() > before {
        return;
    }
    validate_bands(
        report,
        field,
        bands,
        ("from_mach", |b| b.from_mach),
        |b, m| b.offset + b.slope_per_mach * (m - b.ref_mach),
        &MACH_DOMAIN,
        &BAND_VALUE,
    );
}

impl Validate for DragFile {
    fn validate(&self, r: &mut ValidationReport) {
        validate_mach_bands(r, "cd_min_bands", &self.cd_min_bands);
        validate_mach_bands(r, "k_bands", &self.k_bands);
        check!(r, within, self.cd_gear, &CD_GEAR);
        check!(r, within, self.cd_flap_per_deg, &DRAG_PER_DEG);
        check!(r, within, self.cd_spoiler_per_deg, &DRAG_PER_DEG);
        check!(
            r,
            within,
            self.spoiler_blowdown_onset_kias_kt,
            &BLOWDOWN_ONSET_KT
        );
        check!(
            r,
            within,
            self.spoiler_blowdown_slope_deg_per_kt,
            &BLOWDOWN_SLOPE_DEG_PER_KT
        );
    }
}

impl Validate for SideFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cy_beta_per_rad, &DERIVATIVE_PER_RAD);
        check!(r, within, self.cy_rudder_per_deg, &CONTROL_PER_DEG);
    }
}

impl Validate for RollFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cl_beta_per_rad, &DERIVATIVE_PER_RAD);
        check!(r, within, self.cl_aileron_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.cl_rudder_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.cl_p_per_rad, &DAMPING_PER_RAD);
    }
}

impl Validate for PitchFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cm_0, &CM_0);
        check!(r, within, self.cm_alpha_per_rad, &DERIVATIVE_PER_RAD);
        check!(r, within, self.cm_elevator_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.cm_flap_threshold_deg, &FLAP_THRESHOLD_DEG);
        check!(r, within, self.cm_flap_per_deg, &CONTROL_PER_DEG);
        check!(
            r,
            within,
            self.cm_q_plus_alpha_dot_per_rad,
            &DAMPING_PER_RAD
        );
    }
}

impl Validate for YawFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.cn_beta_per_rad, &DERIVATIVE_PER_RAD);
        check!(r, within, self.cn_rudder_per_deg, &CONTROL_PER_DEG);
        check!(r, within, self.cn_r_per_rad, &DAMPING_PER_RAD);
    }
}

impl Validate for ControlsFile {
    /// Every limit in range: the elevator, aileron and rudder limits are at least 0.1° so
    /// that each clamp and trim bound has min < max.
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.elevator_te_down_max_deg, &SURFACE_LIMIT_DEG);
        check!(r, within, self.elevator_te_up_max_deg, &SURFACE_LIMIT_DEG);
        check!(r, within, self.aileron_max_deg, &SURFACE_LIMIT_DEG);
        check!(r, within, self.rudder_max_deg, &SURFACE_LIMIT_DEG);
        check!(r, within, self.spoiler_max_deg, &EXTENSION_DEG);
        check!(r, within, self.flap_max_deg, &EXTENSION_DEG);
        check!(r, within, self.flap_full_travel_s, &FLAP_TRAVEL_S);
    }
}

impl Validate for EnginesFile {
    fn validate(&self, r: &mut ValidationReport) {
        r.within("count", f64::from(self.count), &ENGINE_COUNT);
        check!(r, within, self.throttle_exponent, &THROTTLE_EXPONENT);
        r.check("max_thrust", &self.max_thrust);
        r.check("idle_thrust", &self.idle_thrust);
        // Static sea-level ordering T_max ≥ T_idle ≥ 0 (Errata §5; the guard handles altitude).
        if self.max_thrust.thrust_static_sl_lbf < self.idle_thrust.thrust_static_sl_lbf {
            r.push(
                "max_thrust.thrust_static_sl_lbf",
                format!(
                    "at least idle_thrust.thrust_static_sl_lbf ({} lbf)",
                    num(self.idle_thrust.thrust_static_sl_lbf)
                ),
                num(self.max_thrust.thrust_static_sl_lbf),
            );
        }
    }
}

impl Validate for ThrustFitFile {
    fn validate(&self, r: &mut ValidationReport) {
        check!(r, within, self.thrust_static_sl_lbf, &STATIC_THRUST_LBF);
        check!(
            r,
            within,
            self.static_lapse_lbf_per_ft,
            &THRUST_LAPSE_LBF_PER_FT
        );
        let field = "mach_gradient_bands";
        for (i, b) in self.mach_gradient_bands.iter().enumerate() {
            r.nested(&format!("{field}[{i}]"), |r| {
                check!(r, within, b.from_altitude_ft, &BAND_ALTITUDE_FT);
                check!(
                    r,
                    within,
                    b.offset_lbf_per_mach,
                    &THRUST_GRADIENT_LBF_PER_MACH
                );
                check!(
                    r,
                    within,
                    b.slope_lbf_per_mach_ft,
                    &THRUST_GRADIENT_SLOPE_LBF_PER_MACH_FT
                );
                check!(r, within, b.ref_altitude_ft, &BAND_ALTITUDE_FT);
            });
        }
        // G(h) may take any sign; only its form (count, edge order) is checked here.
        const ANY: skyward_data::Range = skyward_data::Range::new(f64::MIN, f64::MAX, "");
        validate_bands(
            r,
            field,
            &self.mach_gradient_bands,
            ("from_altitude_ft", |b| b.from_altitude_ft),
            |_, _| 0.0,
            &ALTITUDE_DOMAIN_FT,
            &ANY,
        );
    }
}

impl Validate for EnvelopeFile {
    fn validate(&self, r: &mut ValidationReport) {
        let before = r.len();
        check!(r, within, self.vmin_sl_kt, &ENVELOPE_SPEED_KT);
        check!(
            r,
            within,
            self.vmin_slope_kt_per_ft,
            &ENVELOPE_SLOPE_KT_PER_FT
        );
        check!(r, within, self.vmax_break_alt_ft, &ENVELOPE_BREAK_FT);
        check!(r, within, self.vmax_break_kt, &ENVELOPE_SPEED_KT);
        check!(
            r,
            within,
            self.vmax_slope_below_kt_per_ft,
            &ENVELOPE_SLOPE_KT_PER_FT
        );
        check!(
            r,
            within,
            self.vmax_slope_above_kt_per_ft,
            &ENVELOPE_SLOPE_KT_PER_FT
        );
        if r.len() > before {
            return;
        }
        // Ordered lines: 0 < V_min(h) < V_max(h) at the ends of the altitude domain and at the
        // break (both lines are linear between those points).
        let vmin = |h: f64| self.vmin_sl_kt + self.vmin_slope_kt_per_ft * h;
        let vmax = |h: f64| {
            let slope = if h < self.vmax_break_alt_ft {
                self.vmax_slope_below_kt_per_ft
            } else {
                self.vmax_slope_above_kt_per_ft
            };
            self.vmax_break_kt + slope * (h - self.vmax_break_alt_ft)
        };
        let mut heights = vec![ALTITUDE_DOMAIN_FT.min, ALTITUDE_DOMAIN_FT.max];
        if ALTITUDE_DOMAIN_FT.contains(self.vmax_break_alt_ft) {
            heights.push(self.vmax_break_alt_ft);
        }
        if let Some(h) = heights
            .into_iter()
            .find(|h| !(vmin(*h) > 0.0 && vmin(*h) < vmax(*h)))
        {
            r.push(
                "vmax_break_kt",
                format!("0 < V_min(h) < V_max(h) for h in {ALTITUDE_DOMAIN_FT}"),
                format!(
                    "V_min = {} kt, V_max = {} kt at {} ft",
                    num(vmin(h)),
                    num(vmax(h)),
                    num(h)
                ),
            );
        }
    }
}
