//! Jet transport, seed-000 model form: the Boeing 707-320B of seed 000 (Corley, MIT 1974,
//! Chapter II) as the first aircraft of a general data model (spec nav4d-707 §2, §4, §5, §7.2).
//!
//! ```text
//! b707-320b.toml ──parse_toml──▶ JetTransportFile (imperial, per-degree, as in the seed)
//!                ──build()────▶ JetTransport      (SI, per-radian; immutable)
//!   ├─ aero_coefficients / aero_loads   eqs 2-15…2-22  (wind-axis forces, body-axis moments)
//!   ├─ engines: max/idle/thrust_n        eqs 2-23…2-26 (total of all engines, body +x)
//!   ├─ controls: ControlLimits, clamp    Table 2-3, spoiler blow-down eq 2-18 (KIAS by eq 3-7)
//!   └─ envelope: min/max_tas_m_s          listing MIMAS (§7.2, decoded words)
//! ```
//!
//! Spec §11 choices are fields of the file, with the recommended defaults in the bundled
//! file: item 8 (`aero.pitch.cm_elevator_per_deg`, `aero.drag.cd_flap_per_deg`,
//! `aero.pitch.cm_flap_per_deg`), item 9 (`aero.lift.stall_law`), item 14
//! (`controls.elevator_te_up_max_deg`, `controls.aileron_max_deg`).
//!
//! ```
//! use skyward_aircraft::jet_transport::{b707_320b, AeroFlow, AeroInput};
//! let ac = b707_320b().unwrap();
//! let flow = AeroFlow { mach: 0.8, tas_m_s: 240.0, ..Default::default() };
//! let c = ac.aero_coefficients(&AeroInput { flow, ..Default::default() });
//! assert!(c.cl > 0.0 && c.cd > 0.0);
//! ```

mod aero;
mod bands;
mod controls;
mod engines;
mod file;

pub use aero::{
    AeroCoefficients, AeroControlTerms, AeroFlow, AeroInput, AeroLoads, AeroModel, DragModel,
    LiftModel, MomentModel, StaticMomentCoefficients,
};
pub use bands::{Band, BandCountError, LinearBands, MAX_BANDS};
pub use controls::{ControlDeflections, ControlLimits, SpoilerBlowdown};
pub use engines::{Engines, ThrustFit};
pub use file::{
    AeroFile, AircraftId, AltitudeBandFile, ControlsFile, DragFile, EnginesFile, EnvelopeFile,
    JetTransportFile, LiftFile, MachBandFile, PitchFile, RollFile, SideFile, StallLaw,
    ThrustFitFile, YawFile,
};

use skyward_atmos::SpeedLimits;
use skyward_core::units::{ft_to_m, kt_per_ft_to_per_s, kt_to_m_s, lbf_to_n, M_PER_FT, M_S_PER_KT};

use crate::schema::{GeometrySi, MassPropertiesSi};
use skyward_data::error::DataError;
use skyward_data::report::{Validate, ValidationReport};

/// The `aircraft.model` string of this model form.
pub const MODEL_FORM: &str = "jet_transport_seed000";

/// The bundled Boeing 707-320B data file (seed 000; every number cites its source).
pub const B707_320B_TOML: &str = include_str!("../../../../data/aircraft/b707-320b.toml");

/// File name used in messages for [`B707_320B_TOML`].
pub const B707_320B_FILE: &str = "data/aircraft/b707-320b.toml";

/// The bundled Boeing 707-320B, parsed, validated and built.
///
/// # Errors
/// [`DataError`] if the bundled file fails to parse or validate (a test guarantees it does not).
pub fn b707_320b() -> Result<JetTransport, DataError> {
    JetTransport::from_toml(B707_320B_TOML, B707_320B_FILE)
}

/// A jet transport in the seed-000 model form, SI throughout. Immutable once built.
#[derive(Debug, Clone, PartialEq)]
pub struct JetTransport {
    /// Display name.
    pub name: String,
    /// Reference geometry (m, m²).
    pub geometry: GeometrySi,
    /// Mass and inertia tensor (kg, kg·m², body axes).
    pub mass: MassPropertiesSi,
    /// Aerodynamic model.
    pub aero: AeroModel,
    /// Control limits and the spoiler blow-down law.
    pub controls: ControlLimits,
    /// Engines.
    pub engines: Engines,
    /// MIMAS TAS lines.
    pub envelope: SpeedLimits,
    /// Autopilot gains from the file's `[autopilot]` table (defaults where absent).
    pub autopilot: crate::autopilot_gains::AutopilotGains,
}

/// Per-degree coefficient → per-radian.
fn per_deg_to_per_rad(per_deg: f64) -> f64 {
    per_deg * (180.0 / std::f64::consts::PI)
}

/// A band law from the file's bands (their count is checked by the validation; should it
/// not be, the error names `field`).
fn band_law(field: &str, bands: &[Band]) -> Result<LinearBands, ValidationReport> {
    LinearBands::new(bands).map_err(|e| {
        let mut report = ValidationReport::new();
        report.push(
            field,
            format!("1 to {MAX_BANDS} bands"),
            format!("{} bands", e.found),
        );
        report
    })
}

fn mach_bands(field: &str, bands: &[MachBandFile]) -> Result<LinearBands, ValidationReport> {
    let v: Vec<Band> = bands
        .iter()
        .map(|b| Band {
            from: b.from_mach,
            offset: b.offset,
            slope: b.slope_per_mach,
            reference: b.ref_mach,
        })
        .collect();
    band_law(field, &v)
}

fn thrust_fit(field: &str, f: &ThrustFitFile) -> Result<ThrustFit, ValidationReport> {
    let v: Vec<Band> = f
        .mach_gradient_bands
        .iter()
        .map(|b| Band {
            from: ft_to_m(b.from_altitude_ft),
            offset: lbf_to_n(b.offset_lbf_per_mach),
            slope: lbf_to_n(b.slope_lbf_per_mach_ft) / M_PER_FT,
            reference: ft_to_m(b.ref_altitude_ft),
        })
        .collect();
    Ok(ThrustFit {
        static_sl_n: lbf_to_n(f.thrust_static_sl_lbf),
        static_lapse_n_per_m: lbf_to_n(f.static_lapse_lbf_per_ft) / M_PER_FT,
        mach_gradient: band_law(&format!("{field}.mach_gradient_bands"), &v)?,
    })
}

/// What the loads need of the controls, formed once while they are held (one simulation
/// step): the coefficients' control terms and the throttle law's factor τⁿ (eq 2-26).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct HeldControls {
    /// Control-dependent terms of the coefficients.
    pub aero: AeroControlTerms,
    /// Throttle factor τⁿ ∈ [0, 1] ([`Engines::throttle_factor`]).
    pub throttle_factor: f64,
}

impl JetTransportFile {
    /// Validate, then convert once into the SI model (ft → m, lb → kg, lbf → N, deg → rad,
    /// per-degree → per-radian, kt → m/s).
    ///
    /// # Errors
    /// Every physical problem of the file, in one [`ValidationReport`].
    pub fn build(&self) -> Result<JetTransport, ValidationReport> {
        let mut report = ValidationReport::new();
        self.validate(&mut report);
        if !report.is_empty() {
            return Err(report);
        }
        let geometry = self.geometry.to_si();
        let (lift, drag, side) = (&self.aero.lift, &self.aero.drag, &self.aero.side);
        let (roll, pitch, yaw) = (&self.aero.roll, &self.aero.pitch, &self.aero.yaw);
        let c = &self.controls;
        let e = &self.engines;
        let env = &self.envelope;
        Ok(JetTransport {
            name: self.aircraft.name.clone(),
            geometry,
            mass: self.mass.to_si(),
            aero: AeroModel {
                wing_area_m2: geometry.wing_area_m2,
                span_m: geometry.span_m,
                mean_chord_m: geometry.mean_chord_m,
                lift: LiftModel {
                    cl_alpha_poly_per_rad: [
                        lift.cl_alpha_c0_per_rad,
                        lift.cl_alpha_c1_per_rad,
                        lift.cl_alpha_c2_per_rad,
                    ],
                    incidence_rad: lift.incidence_deg.to_radians(),
                    flap_threshold_rad: lift.flap_threshold_deg.to_radians(),
                    cl_alpha_flap_increment_per_rad: lift.cl_alpha_flap_increment_per_rad,
                    cl_flap_per_rad: per_deg_to_per_rad(lift.cl_flap_per_deg),
                    cl_elevator_per_rad: per_deg_to_per_rad(lift.cl_elevator_per_deg),
                    stall_alpha0_rad: lift.stall_alpha0_deg.to_radians(),
                    stall_law: lift.stall_law,
                },
                drag: DragModel {
                    cd_min: mach_bands("aero.drag.cd_min_bands", &drag.cd_min_bands)?,
                    k: mach_bands("aero.drag.k_bands", &drag.k_bands)?,
                    cd_gear: drag.cd_gear,
                    cd_flap_per_rad: per_deg_to_per_rad(drag.cd_flap_per_deg),
                    cd_spoiler_per_rad: per_deg_to_per_rad(drag.cd_spoiler_per_deg),
                },
                moments: MomentModel {
                    cy_beta_per_rad: side.cy_beta_per_rad,
                    cy_rudder_per_rad: per_deg_to_per_rad(side.cy_rudder_per_deg),
                    cl_beta_per_rad: roll.cl_beta_per_rad,
                    cl_aileron_per_rad: per_deg_to_per_rad(roll.cl_aileron_per_deg),
                    cl_rudder_per_rad: per_deg_to_per_rad(roll.cl_rudder_per_deg),
                    cl_p_per_rad: roll.cl_p_per_rad,
                    cm_0: pitch.cm_0,
                    cm_alpha_per_rad: pitch.cm_alpha_per_rad,
                    cm_elevator_per_rad: per_deg_to_per_rad(pitch.cm_elevator_per_deg),
                    cm_flap_threshold_rad: pitch.cm_flap_threshold_deg.to_radians(),
                    cm_flap_per_rad: per_deg_to_per_rad(pitch.cm_flap_per_deg),
                    cm_q_plus_alpha_dot_per_rad: pitch.cm_q_plus_alpha_dot_per_rad,
                    cn_beta_per_rad: yaw.cn_beta_per_rad,
                    cn_rudder_per_rad: per_deg_to_per_rad(yaw.cn_rudder_per_deg),
                    cn_r_per_rad: yaw.cn_r_per_rad,
                },
            },
            controls: ControlLimits {
                elevator_min_rad: -c.elevator_te_up_max_deg.to_radians(),
                elevator_max_rad: c.elevator_te_down_max_deg.to_radians(),
                aileron_max_rad: c.aileron_max_deg.to_radians(),
                rudder_max_rad: c.rudder_max_deg.to_radians(),
                flap_max_rad: c.flap_max_deg.to_radians(),
                flap_rate_rad_s: c.flap_max_deg.to_radians() / c.flap_full_travel_s,
                spoiler: SpoilerBlowdown {
                    full_rad: c.spoiler_max_deg.to_radians(),
                    onset_cas_m_s: kt_to_m_s(drag.spoiler_blowdown_onset_kias_kt),
                    slope_rad_per_m_s: drag.spoiler_blowdown_slope_deg_per_kt.to_radians()
                        / M_S_PER_KT,
                },
            },
            engines: Engines {
                designation: e.designation.clone(),
                count: e.count,
                throttle_exponent: e.throttle_exponent,
                max_fit: thrust_fit("engines.max_thrust", &e.max_thrust)?,
                idle_fit: thrust_fit("engines.idle_thrust", &e.idle_thrust)?,
            },
            envelope: SpeedLimits {
                vmin_sl_m_s: kt_to_m_s(env.vmin_sl_kt),
                vmin_slope_per_s: kt_per_ft_to_per_s(env.vmin_slope_kt_per_ft),
                vmax_break_altitude_m: ft_to_m(env.vmax_break_alt_ft),
                vmax_break_m_s: kt_to_m_s(env.vmax_break_kt),
                vmax_slope_below_per_s: kt_per_ft_to_per_s(env.vmax_slope_below_kt_per_ft),
                vmax_slope_above_per_s: kt_per_ft_to_per_s(env.vmax_slope_above_kt_per_ft),
            },
            autopilot: self.autopilot,
        })
    }
}

impl TryFrom<&JetTransportFile> for JetTransport {
    type Error = ValidationReport;
    fn try_from(file: &JetTransportFile) -> Result<Self, Self::Error> {
        file.build()
    }
}

impl JetTransport {
    /// Parse, validate and build from TOML `text`; `file` names the source in errors.
    ///
    /// # Errors
    /// [`DataError::Parse`] (syntax, types, unknown/missing fields) or [`DataError::Invalid`].
    pub fn from_toml(text: &str, file: &str) -> Result<Self, DataError> {
        let parsed: JetTransportFile = skyward_data::load::parse_toml(text, file)?;
        parsed.build().map_err(|report| DataError::Invalid {
            file: file.to_owned(),
            report,
        })
    }

    /// Aerodynamic coefficients (seed eqs 2-15…2-22): forces wind axes, moments body axes.
    /// See [`AeroModel::coefficients`].
    #[inline]
    pub fn aero_coefficients(&self, input: &AeroInput) -> AeroCoefficients {
        self.aero.coefficients(input)
    }

    /// Aerodynamic loads, N (wind axes) and N·m (body axes), with the seed's q̄S, q̄Sb, q̄Sc̄
    /// and ¼ρVSb², ¼ρVSc̄² groups (spec §4.2). See [`AeroModel::loads`].
    #[inline(always)]
    pub fn aero_loads(&self, input: &AeroInput) -> AeroLoads {
        self.aero.loads(input)
    }

    /// The control-dependent terms of the aerodynamic coefficients and the throttle factor
    /// ([`HeldControls`]) for these controls: formed once per simulation step, since the
    /// controls are held over it.
    #[inline(always)]
    pub fn hold_controls(
        &self,
        deflections: &ControlDeflections,
        gear_down: bool,
        throttle_norm: f64,
    ) -> HeldControls {
        HeldControls {
            aero: self.aero.control_terms(deflections, gear_down),
            throttle_factor: self.engines.throttle_factor(throttle_norm),
        }
    }

    /// Total maximum thrust of all engines, N, body +x (eq 2-24, guard T_max ≥ T_idle ≥ 0).
    #[inline]
    pub fn max_thrust_n(&self, altitude_m: f64, mach: f64) -> f64 {
        self.engines.max_thrust_n(altitude_m, mach)
    }

    /// Total idle thrust of all engines, N, body +x (eq 2-25, ≥ 0).
    #[inline]
    pub fn idle_thrust_n(&self, altitude_m: f64, mach: f64) -> f64 {
        self.engines.idle_thrust_n(altitude_m, mach)
    }

    /// Total thrust of all engines, N, body +x, at normalised throttle `throttle_norm` ∈ [0, 1]
    /// (eq 2-26, square law). See [`Engines::thrust_n`].
    #[inline(always)]
    pub fn thrust_n(&self, throttle_norm: f64, altitude_m: f64, mach: f64) -> f64 {
        self.engines.thrust_n(throttle_norm, altitude_m, mach)
    }

    /// MIMAS minimum TAS, m/s, at `altitude_m` (spec §7.2).
    #[doc(alias = "MIMAS")]
    pub fn min_tas_m_s(&self, altitude_m: f64) -> f64 {
        self.envelope.min_tas_m_s(altitude_m)
    }

    /// MIMAS maximum TAS, m/s, at `altitude_m` (spec §7.2).
    #[doc(alias = "MIMAS")]
    pub fn max_tas_m_s(&self, altitude_m: f64) -> f64 {
        self.envelope.max_tas_m_s(altitude_m)
    }

    /// Maximum spoiler deflection, rad, at calibrated (≡ indicated) airspeed `cas_m_s`
    /// (seed eq 2-18).
    #[inline]
    pub fn spoiler_limit_rad(&self, cas_m_s: f64) -> f64 {
        self.controls.spoiler.max_spoiler_rad(cas_m_s)
    }

    /// Maximum spoiler deflection, rad, at `altitude_m` (m) and `mach`, with the KIAS computed
    /// as the seed does: the linear eq 3-7 `V_C = (656 − 0.0091·h)·M`
    /// ([`skyward_atmos::seed000::seed000_cas_from_mach_linear`]), then eq 2-18.
    pub fn spoiler_limit_at_rad(&self, altitude_m: f64, mach: f64) -> f64 {
        let cas_m_s = skyward_atmos::seed000::seed000_cas_from_mach_linear(mach, altitude_m);
        self.spoiler_limit_rad(cas_m_s)
    }
}
