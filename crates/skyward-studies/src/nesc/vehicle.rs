//! A check-case vehicle from two DAVE-ML files ([`DamlVehicle`]): aerodynamic coefficients
//! from the aero model, mass, inertia tensor and CM position from the inertia model
//! (spec nesc-checkcases §4), as an [`AircraftModel`] both 6-DOF dynamics can fly.
//!
//! **Inputs** the aero model may declare, by AIAA S-119 standard name, and what feeds them
//! (converted from SI to the file's `units`): `trueAirspeed` (TAS), `bodyAngularRate_Roll`,
//! `_Pitch`, `_Yaw` (p, q, r relative to the air mass), `angleOfAttack`, `angleOfSideslip`,
//! `mach`, `dynamicPressure`, `altitudeMsl`/`altitude` (geodetic). Any other input is an error
//! naming it (the F-16's control inputs are beyond the check-cases 1–10).
//!
//! **Outputs** read (absent = 0): `totalCoefficientOfLift` C_L and `totalCoefficientOfDrag`
//! C_D (wind axes), `aeroBodyForceCoefficient_Y` C_Y (body y), `aeroBodyMomentCoefficient_Roll`,
//! `_Pitch`, `_Yaw` (C_l, C_m, C_n, body axes), and the reference geometry
//! `referenceWingArea` S, `referenceWingSpan` b, `referenceWingChord` c̄. Forces
//! L = q̄ S C_L, D = q̄ S C_D, Y = q̄ S C_Y; moments about the moment reference centre
//! (L, M, N) = q̄ S (b C_l, c̄ C_m, b C_n) [spec §4.2, INFERRED convention], transferred to the
//! CM: M_CM = M_MRC − d × F with d = `bodyPositionOfCmWrtMrc`.
//!
//! **Overrides** fix an output at a value (the check-cases' "no drag" and "no damping"
//! variants of one file: spec §4.1 C_D = 0 in case 1, §4.2 C_D = C_L = C_Y = 0 in cases 2–3
//! and C_l = C_m = C_n = 0 in case 2).
//!
//! The aero model's [`Workspace`] (where the evaluation puts intermediate values without
//! allocating per call) is scratch of the running simulation, not of the vehicle: it is kept
//! in the simulation's [`ModelScratch`] ([`AircraftModel::loads_held_scratch`]), so the vehicle
//! is immutable and `Sync` (one vehicle flies in simulations on many threads at once). It
//! never changes a result: every input is set before each evaluation. Without a scratch
//! ([`AircraftModel::loads_held`]) a fresh workspace is made per call (allocates).

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use skyward_atmos::AirData;
use skyward_core::units::{KG_M2_PER_SLUG_FT2, KG_PER_SLUG, M2_PER_FT2, M_PER_FT, PA_PER_PSF};
use skyward_daveml::{Model, Workspace};
use skyward_sim::{
    AircraftModel, Airflow, BodyLoads, FlightEnvelope, Inertia, ModelScratch, Thrust,
};

use crate::nesc::error::NescError;

/// What feeds an aero-model input.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Feed {
    Tas,
    P,
    Q,
    R,
    Alpha,
    Beta,
    Mach,
    Qbar,
    Altitude,
}

/// Output slots of the aero model.
const COEFFICIENTS: [(&str, &str); 9] = [
    ("CL", "totalCoefficientOfLift"),
    ("CD", "totalCoefficientOfDrag"),
    ("CY", "aeroBodyForceCoefficient_Y"),
    ("Cl", "aeroBodyMomentCoefficient_Roll"),
    ("Cm", "aeroBodyMomentCoefficient_Pitch"),
    ("Cn", "aeroBodyMomentCoefficient_Yaw"),
    ("S", "referenceWingArea"),
    ("b", "referenceWingSpan"),
    ("cbar", "referenceWingChord"),
];

/// One output of the aero model in SI: index into the model's outputs and scale to SI, or
/// (absent or overridden: no index) a constant.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Output {
    index: Option<usize>,
    to_si: f64,
    constant: f64,
}

/// A vehicle of the check-cases: DAVE-ML aero and inertia (immutable after loading).
#[derive(Debug, Clone)]
pub struct DamlVehicle {
    aero: Model,
    feeds: Vec<(usize, Feed, f64)>,
    outputs: [Output; 9],
    mass_kg: f64,
    tensor_kg_m2: Matrix3<f64>,
    cm_wrt_mrc_m: Vector3<f64>,
}

/// SI value per unit of `units` (DAVE-ML unit strings) for quantity `what`.
fn si_factor(units: &str, kind: &str) -> Option<f64> {
    let f = match (kind, units) {
        ("speed", "ft_s") => M_PER_FT,
        ("speed", "m_s") => 1.0,
        ("speed", "kt" | "nmi_h") => skyward_core::units::M_S_PER_KT,
        ("rate", "rad_s") => 1.0,
        ("rate", "deg_s") => core::f64::consts::PI / 180.0,
        ("angle", "rad") => 1.0,
        ("angle", "deg") => core::f64::consts::PI / 180.0,
        ("nd", "nd" | "" | "_rad" | "_deg") => 1.0,
        ("pressure", "lbf_ft2" | "psf") => PA_PER_PSF,
        ("pressure", "Pa" | "N_m2") => 1.0,
        ("length", "ft") => M_PER_FT,
        ("length", "m") => 1.0,
        ("area", "ft2") => M2_PER_FT2,
        ("area", "m2") => 1.0,
        ("mass", "slug") => KG_PER_SLUG,
        ("mass", "kg") => 1.0,
        ("mass", "lbm") => skyward_core::units::KG_PER_LB,
        ("inertia", "slugft2" | "slug_ft2") => KG_M2_PER_SLUG_FT2,
        ("inertia", "kgm2" | "kg_m2") => 1.0,
        _ => return None,
    };
    Some(f)
}

impl DamlVehicle {
    /// Loads the vehicle from its aero and inertia files; `overrides` fixes aero outputs
    /// (by varID or name, as in [`COEFFICIENTS`]: `CD`, `totalCoefficientOfDrag`, …) at values.
    ///
    /// # Errors
    /// [`NescError::Model`] for a file the reader rejects (file, line, element);
    /// [`NescError::Vehicle`] for an input nothing feeds, a unit not understood, a missing
    /// mass or moment of inertia, or an override naming no coefficient.
    pub fn load(
        aero_path: &Path,
        inertia_path: &Path,
        overrides: &BTreeMap<String, f64>,
    ) -> Result<Self, NescError> {
        let aero = Model::from_file(aero_path)?;
        let inertia = Model::from_file(inertia_path)?;
        let bad = |file: &Model, what: String| NescError::Vehicle {
            file: file.file().to_owned(),
            problem: what,
        };
        let mut feeds = Vec::new();
        for (i, port) in aero.inputs().iter().enumerate() {
            let (feed, kind) = match port.name.as_str() {
                "trueAirspeed" => (Feed::Tas, "speed"),
                "bodyAngularRate_Roll" => (Feed::P, "rate"),
                "bodyAngularRate_Pitch" => (Feed::Q, "rate"),
                "bodyAngularRate_Yaw" => (Feed::R, "rate"),
                "angleOfAttack" => (Feed::Alpha, "angle"),
                "angleOfSideslip" => (Feed::Beta, "angle"),
                "mach" => (Feed::Mach, "nd"),
                "dynamicPressure" => (Feed::Qbar, "pressure"),
                "altitudeMsl" | "altitude" => (Feed::Altitude, "length"),
                other => {
                    return Err(bad(
                        &aero,
                        format!(
                            "input `{}` ({other}) is not one the check-case vehicle supplies \
                             (trueAirspeed, bodyAngularRate_Roll/_Pitch/_Yaw, angleOfAttack, \
                             angleOfSideslip, mach, dynamicPressure, altitudeMsl)",
                            port.var_id
                        ),
                    ))
                }
            };
            let f = si_factor(&port.units, kind).ok_or_else(|| {
                bad(
                    &aero,
                    format!(
                        "input `{}`: unit `{}` is not a {kind} unit",
                        port.var_id, port.units
                    ),
                )
            })?;
            feeds.push((i, feed, f));
        }
        let kinds = [
            "nd", "nd", "nd", "nd", "nd", "nd", "area", "length", "length",
        ];
        let mut outputs = [Output {
            index: None,
            to_si: 1.0,
            constant: 0.0,
        }; 9];
        for (k, ((id, name), kind)) in COEFFICIENTS.iter().zip(kinds).enumerate() {
            let index = aero.output_index(name).or_else(|| aero.output_index(id));
            let to_si = match index {
                Some(j) => {
                    let units = &aero.outputs()[j].units;
                    si_factor(units, kind).ok_or_else(|| {
                        bad(
                            &aero,
                            format!("output `{name}`: unit `{units}` is not a {kind} unit"),
                        )
                    })?
                }
                None => 1.0,
            };
            outputs[k] = Output {
                index,
                to_si,
                constant: 0.0,
            };
        }
        for (key, value) in overrides {
            let k = COEFFICIENTS
                .iter()
                .position(|(id, name)| key == id || key == name)
                .ok_or_else(|| {
                    bad(
                        &aero,
                        format!(
                            "override `{key}` names no aero output (CL, CD, CY, Cl, Cm, Cn, S, b, cbar \
                             or their AIAA names)"
                        ),
                    )
                })?;
            outputs[k].constant = value * outputs[k].to_si;
            outputs[k].index = None;
        }
        // Inertia: a model with no inputs, evaluated once.
        let mut ws = inertia.workspace();
        let values = inertia.evaluate(&[], &mut ws).to_vec();
        let get = |name: &str, kind: &str, required: bool| -> Result<f64, NescError> {
            match inertia.output_index(name) {
                Some(j) => {
                    let units = &inertia.outputs()[j].units;
                    let f = si_factor(units, kind).ok_or_else(|| {
                        bad(
                            &inertia,
                            format!("`{name}`: unit `{units}` is not a {kind} unit"),
                        )
                    })?;
                    let v = values[j] * f;
                    if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(bad(&inertia, format!("`{name}` has no value")))
                    }
                }
                None if required => Err(bad(&inertia, format!("no output `{name}`"))),
                None => Ok(0.0),
            }
        };
        let mass_kg = get("totalMass", "mass", true)?;
        let ixx = get("bodyMomentOfInertia_Roll", "inertia", true)?;
        let iyy = get("bodyMomentOfInertia_Pitch", "inertia", true)?;
        let izz = get("bodyMomentOfInertia_Yaw", "inertia", true)?;
        let ixy = get("bodyProductOfInertia_XY", "inertia", false)?;
        let iyz = get("bodyProductOfInertia_YZ", "inertia", false)?;
        let izx = get("bodyProductOfInertia_ZX", "inertia", false)?;
        let cm_wrt_mrc_m = Vector3::new(
            get("bodyPositionOfCmWrtMrc_X", "length", false)?,
            get("bodyPositionOfCmWrtMrc_Y", "length", false)?,
            get("bodyPositionOfCmWrtMrc_Z", "length", false)?,
        );
        if mass_kg.is_nan() || mass_kg <= 0.0 {
            return Err(bad(
                &inertia,
                format!("totalMass = {mass_kg} kg: expected a positive mass"),
            ));
        }
        let tensor_kg_m2 = Matrix3::new(ixx, -ixy, -izx, -ixy, iyy, -iyz, -izx, -iyz, izz);
        Ok(Self {
            aero,
            feeds,
            outputs,
            mass_kg,
            tensor_kg_m2,
            cm_wrt_mrc_m,
        })
    }

    /// The aero model's file name.
    pub fn aero_file(&self) -> &str {
        self.aero.file()
    }

    /// CM position relative to the moment reference centre, body axes, m.
    pub fn cm_wrt_mrc_m(&self) -> Vector3<f64> {
        self.cm_wrt_mrc_m
    }

    #[inline]
    fn output(&self, k: usize, values: &[f64]) -> f64 {
        let o = &self.outputs[k];
        match o.index {
            Some(j) => values[j] * o.to_si,
            None => o.constant,
        }
    }
}

impl FlightEnvelope for DamlVehicle {
    /// Any α: a tumbling body has no stall.
    fn alpha_range_rad(&self) -> (f64, f64) {
        (-4.0, 4.0)
    }
    fn thrust_range_n(&self, _altitude_m: f64, _mach: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
}

impl AircraftModel for DamlVehicle {
    type Controls = ();
    type HeldControls = ();
    type Envelope = Self;

    fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    fn inertia(&self) -> Inertia {
        Inertia {
            ixx_kg_m2: self.tensor_kg_m2[(0, 0)],
            iyy_kg_m2: self.tensor_kg_m2[(1, 1)],
            izz_kg_m2: self.tensor_kg_m2[(2, 2)],
            ixz_kg_m2: -self.tensor_kg_m2[(0, 2)],
        }
    }
    fn inertia_tensor_kg_m2(&self) -> Matrix3<f64> {
        self.tensor_kg_m2
    }
    fn envelope(&self) -> &Self {
        self
    }
    fn process_controls(&self, _c: &(), _a: &(), _cas_m_s: f64, _dt_s: f64) {}
    fn hold_controls(&self, _c: &()) {}

    /// Allocates a workspace per call: the simulations use [`Self::loads_held_scratch`].
    fn loads_held(&self, flow: &Airflow, _air: &AirData, _held: &()) -> BodyLoads {
        self.loads_in(&mut self.aero.workspace(), flow)
    }

    #[inline]
    fn loads_held_scratch(
        &self,
        scratch: &mut ModelScratch,
        flow: &Airflow,
        _air: &AirData,
        _held: &(),
    ) -> BodyLoads {
        let ws = scratch.get_or_insert_with(|| self.aero.workspace());
        self.loads_in(ws, flow)
    }
}

impl DamlVehicle {
    /// The loads of `flow`, evaluating the aero model in `ws`.
    #[inline]
    fn loads_in(&self, ws: &mut Workspace, flow: &Airflow) -> BodyLoads {
        {
            let inputs = ws.inputs_mut();
            for &(i, feed, to_si) in &self.feeds {
                let si = match feed {
                    Feed::Tas => flow.tas_m_s,
                    Feed::P => flow.p_rad_s,
                    Feed::Q => flow.q_rad_s,
                    Feed::R => flow.r_rad_s,
                    Feed::Alpha => flow.alpha_rad,
                    Feed::Beta => flow.beta_rad,
                    Feed::Mach => flow.mach,
                    Feed::Qbar => flow.qbar_pa,
                    Feed::Altitude => flow.altitude_m,
                };
                inputs[i] = si / to_si;
            }
        }
        self.aero.evaluate_workspace(ws);
        let v = ws.outputs();
        let c = |k| self.output(k, v);
        let qs = flow.qbar_pa * c(6);
        let (lift_n, drag_n, side_body_n) = (qs * c(0), qs * c(1), qs * c(2));
        let moment_mrc = Vector3::new(qs * c(7) * c(3), qs * c(8) * c(4), qs * c(7) * c(5));
        let mut loads =
            BodyLoads::from_wind_forces(flow, lift_n, drag_n, 0.0, Vector3::zeros(), &Thrust::NONE);
        loads.force_body_n.y += side_body_n;
        // Moment about the CM: M_CM = M_MRC − d × F, d = r_CM − r_MRC.
        loads.moment_body_n_m = moment_mrc - self.cm_wrt_mrc_m.cross(&loads.force_body_n);
        loads
    }
}
