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

/// Damping derivatives must be finite and ≤ 0 (they must damp).
fn non_positive(report: &mut ValidationReport, field: &str, value: f64) {
    if !(value.is_finite() && value <= 0.0) {
        report.push(field, "a finite number ≤ 0 (damping)", value.to_string());
    }
}

fn check_finite_all(report: &mut ValidationReport, fields: &[(&str, f64)]) {
    for (name, value) in fields {
        report.finite(name, *value);
    }
}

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
    fn validate(&self, report: &mut ValidationReport) {
        check_finite_all(
            report,
            &[
                ("cl_alpha_c0_per_rad", self.cl_alpha_c0_per_rad),
                ("cl_alpha_c1_per_rad", self.cl_alpha_c1_per_rad),
                ("cl_alpha_c2_per_rad", self.cl_alpha_c2_per_rad),
                ("incidence_deg", self.incidence_deg),
                (
                    "cl_alpha_flap_increment_per_rad",
                    self.cl_alpha_flap_increment_per_rad,
                ),
                ("cl_flap_per_deg", self.cl_flap_per_deg),
                ("cl_elevator_per_deg", self.cl_elevator_per_deg),
            ],
        );
        report.positive("cl_alpha_c0_per_rad", self.cl_alpha_c0_per_rad);
        report.in_range("flap_threshold_deg", self.flap_threshold_deg, 0.0, 90.0);
        report.in_range("stall_alpha0_deg", self.stall_alpha0_deg, 1.0, 45.0);
    }
}

fn validate_mach_bands(report: &mut ValidationReport, field: &str, bands: &[MachBandFile]) {
    report.min_len(field, bands.len(), 1);
    report.max_len(field, bands.len(), super::MAX_BANDS);
    let edges: Vec<f64> = bands.iter().map(|b| b.from_mach).collect();
    report.strictly_increasing(&format!("{field}.from_mach"), &edges);
    for (i, b) in bands.iter().enumerate() {
        let name = format!("{field}[{i}]");
        report.nested(&name, |r| {
            r.non_negative("from_mach", b.from_mach);
            r.finite("offset", b.offset);
            r.finite("slope_per_mach", b.slope_per_mach);
            r.finite("ref_mach", b.ref_mach);
        });
    }
}

impl Validate for DragFile {
    fn validate(&self, report: &mut ValidationReport) {
        validate_mach_bands(report, "cd_min_bands", &self.cd_min_bands);
        validate_mach_bands(report, "k_bands", &self.k_bands);
        report.non_negative("cd_gear", self.cd_gear);
        report.finite("cd_flap_per_deg", self.cd_flap_per_deg);
        report.non_negative("cd_spoiler_per_deg", self.cd_spoiler_per_deg);
        report.non_negative(
            "spoiler_blowdown_onset_kias_kt",
            self.spoiler_blowdown_onset_kias_kt,
        );
        report.non_negative(
            "spoiler_blowdown_slope_deg_per_kt",
            self.spoiler_blowdown_slope_deg_per_kt,
        );
    }
}

impl Validate for SideFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("cy_beta_per_rad", self.cy_beta_per_rad);
        report.finite("cy_rudder_per_deg", self.cy_rudder_per_deg);
    }
}

impl Validate for RollFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("cl_beta_per_rad", self.cl_beta_per_rad);
        report.finite("cl_aileron_per_deg", self.cl_aileron_per_deg);
        report.finite("cl_rudder_per_deg", self.cl_rudder_per_deg);
        // Damping must damp.
        non_positive(report, "cl_p_per_rad", self.cl_p_per_rad);
    }
}

impl Validate for PitchFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("cm_0", self.cm_0);
        report.finite("cm_alpha_per_rad", self.cm_alpha_per_rad);
        report.finite("cm_elevator_per_deg", self.cm_elevator_per_deg);
        report.in_range(
            "cm_flap_threshold_deg",
            self.cm_flap_threshold_deg,
            0.0,
            90.0,
        );
        report.finite("cm_flap_per_deg", self.cm_flap_per_deg);
        non_positive(
            report,
            "cm_q_plus_alpha_dot_per_rad",
            self.cm_q_plus_alpha_dot_per_rad,
        );
    }
}

impl Validate for YawFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("cn_beta_per_rad", self.cn_beta_per_rad);
        report.finite("cn_rudder_per_deg", self.cn_rudder_per_deg);
        non_positive(report, "cn_r_per_rad", self.cn_r_per_rad);
    }
}

impl Validate for ControlsFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.in_range(
            "elevator_te_down_max_deg",
            self.elevator_te_down_max_deg,
            0.0,
            90.0,
        );
        report.in_range(
            "elevator_te_up_max_deg",
            self.elevator_te_up_max_deg,
            0.0,
            90.0,
        );
        report.in_range("aileron_max_deg", self.aileron_max_deg, 0.0, 90.0);
        report.in_range("rudder_max_deg", self.rudder_max_deg, 0.0, 90.0);
        report.in_range("spoiler_max_deg", self.spoiler_max_deg, 0.0, 90.0);
        report.in_range("flap_max_deg", self.flap_max_deg, 0.0, 90.0);
        report.positive("flap_full_travel_s", self.flap_full_travel_s);
    }
}

impl Validate for EnginesFile {
    fn validate(&self, report: &mut ValidationReport) {
        if self.count == 0 {
            report.push("count", "at least 1 engine", "0");
        }
        report.positive("throttle_exponent", self.throttle_exponent);
        report.check("max_thrust", &self.max_thrust);
        report.check("idle_thrust", &self.idle_thrust);
        // Static sea-level ordering T_max ≥ T_idle ≥ 0 (Errata §5; the guard handles altitude).
        if self.max_thrust.thrust_static_sl_lbf < self.idle_thrust.thrust_static_sl_lbf {
            report.push(
                "max_thrust.thrust_static_sl_lbf",
                format!(
                    "at least idle_thrust.thrust_static_sl_lbf ({})",
                    self.idle_thrust.thrust_static_sl_lbf
                ),
                self.max_thrust.thrust_static_sl_lbf.to_string(),
            );
        }
    }
}

impl Validate for ThrustFitFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.non_negative("thrust_static_sl_lbf", self.thrust_static_sl_lbf);
        report.finite("static_lapse_lbf_per_ft", self.static_lapse_lbf_per_ft);
        report.min_len("mach_gradient_bands", self.mach_gradient_bands.len(), 1);
        report.max_len(
            "mach_gradient_bands",
            self.mach_gradient_bands.len(),
            super::MAX_BANDS,
        );
        let edges: Vec<f64> = self
            .mach_gradient_bands
            .iter()
            .map(|b| b.from_altitude_ft)
            .collect();
        report.strictly_increasing("mach_gradient_bands.from_altitude_ft", &edges);
        for (i, b) in self.mach_gradient_bands.iter().enumerate() {
            report.nested(&format!("mach_gradient_bands[{i}]"), |r| {
                r.finite("offset_lbf_per_mach", b.offset_lbf_per_mach);
                r.finite("slope_lbf_per_mach_ft", b.slope_lbf_per_mach_ft);
                r.finite("ref_altitude_ft", b.ref_altitude_ft);
            });
        }
    }
}

impl Validate for EnvelopeFile {
    fn validate(&self, report: &mut ValidationReport) {
        report.positive("vmin_sl_kt", self.vmin_sl_kt);
        report.finite("vmin_slope_kt_per_ft", self.vmin_slope_kt_per_ft);
        report.finite("vmax_break_alt_ft", self.vmax_break_alt_ft);
        report.positive("vmax_break_kt", self.vmax_break_kt);
        report.finite(
            "vmax_slope_below_kt_per_ft",
            self.vmax_slope_below_kt_per_ft,
        );
        report.finite(
            "vmax_slope_above_kt_per_ft",
            self.vmax_slope_above_kt_per_ft,
        );
        // Ordered lines at the break: V_min(h_break) < V_max(h_break).
        let vmin_at_break = self.vmin_sl_kt + self.vmin_slope_kt_per_ft * self.vmax_break_alt_ft;
        if vmin_at_break >= self.vmax_break_kt {
            report.push(
                "vmax_break_kt",
                format!("greater than V_min at the break ({vmin_at_break} kt)"),
                self.vmax_break_kt.to_string(),
            );
        }
    }
}
