//! The crate's single error type, [`SimError`], and the pipeline [`Stage`] names it reports.

use nalgebra::Vector3;
use skyward_atmos::AtmosError;
use skyward_core::{ReferenceError, SolveError};

use crate::airflow::Airflow;
use crate::loads::BodyLoads;
use crate::trim::TrimFailure;

/// A stage of the simulation step that can produce a non-finite value (spec nav4d-707 §3.10;
/// the numbering of [`crate::step`], ARCHITECTURE.md and the crate docs). Stage 7, the checks,
/// reports through its own variants ([`SimError::GroundContact`],
/// [`SimError::AlphaOutOfRange`]) and, for a non-finite state, as [`Stage::Integrate`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// 1 — controls: processing (limits, spoiler blow-down, flap travel) and hold.
    Controls,
    /// 2 — atmosphere lookup.
    Atmosphere,
    /// 3 — airflow: TAS, α, β, Mach, q̄.
    Airflow,
    /// 4 — aerodynamic and thrust loads, body axes.
    Loads,
    /// 5 — rigid body: the equations of motion.
    Eom,
    /// 6 — integration (the state after the step, as stage 7 checks it).
    Integrate,
}

impl core::fmt::Display for Stage {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let name = match self {
            Self::Controls => "controls",
            Self::Atmosphere => "atmosphere",
            Self::Airflow => "airflow",
            Self::Loads => "loads",
            Self::Eom => "equations of motion",
            Self::Integrate => "integration",
        };
        f.write_str(name)
    }
}

/// Everything that can stop a simulation, a trim or a run.
///
/// Variants carry the offending value with its unit, and the simulation time where relevant.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A quantity became NaN or infinite at a stage boundary.
    #[error("{stage} produced a non-finite {field} ({value}) at t = {t_s} s")]
    NonFinite {
        /// Stage whose output was checked.
        stage: Stage,
        /// Field name (SI, unit-suffixed).
        field: &'static str,
        /// The offending value.
        value: f64,
        /// Simulation time, s.
        t_s: f64,
    },
    /// The atmosphere model rejected the altitude.
    #[error("atmosphere failed at t = {t_s} s: {source}")]
    Atmosphere {
        /// Simulation time, s.
        t_s: f64,
        /// The atmosphere error.
        source: AtmosError,
    },
    /// Angle of attack left the model's valid (pre-/post-stall) range.
    #[error("angle of attack {alpha_deg:.2}° at t = {t_s} s is outside the model range {min_deg:.1}°…{max_deg:.1}° (stall)", alpha_deg = alpha_rad.to_degrees(), min_deg = min_rad.to_degrees(), max_deg = max_rad.to_degrees())]
    AlphaOutOfRange {
        /// Simulation time, s.
        t_s: f64,
        /// Angle of attack, rad.
        alpha_rad: f64,
        /// Lowest valid α, rad.
        min_rad: f64,
        /// Highest valid α, rad.
        max_rad: f64,
    },
    /// The aircraft reached the ground (altitude ≤ 0).
    #[error("ground contact at t = {t_s} s (altitude {altitude_m:.1} m)")]
    GroundContact {
        /// Simulation time, s.
        t_s: f64,
        /// Altitude, m.
        altitude_m: f64,
    },
    /// A setting or run parameter is outside its allowed range.
    #[error("invalid setting {field} = {value}: expected {expected}")]
    InvalidSetting {
        /// Setting name (unit-suffixed).
        field: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, in words.
        expected: &'static str,
    },
    /// Trim could not zero the residuals.
    #[error(transparent)]
    Trim(#[from] Box<TrimFailure>),
    /// The level-flight maximum-speed search met a max-thrust trim that failed for another
    /// reason than a lack of thrust: the weight (or the altitude) is outside what the model can
    /// trim.
    #[error("no level-flight maximum speed at {altitude_m} m for a mass of {mass_kg} kg: the max-thrust trim at Mach {mach:.2} fails ({source}); check the weight")]
    MaxSpeedTrim {
        /// Altitude, m.
        altitude_m: f64,
        /// Aircraft mass, kg.
        mass_kg: f64,
        /// Mach of the failing trim.
        mach: f64,
        /// The trim failure.
        source: Box<TrimFailure>,
    },
    /// A solver was given an unusable problem (bounds not finite or reversed, a bracket
    /// without a sign change, a non-finite function value).
    #[error("solver: {0}")]
    Solve(Box<SolveError>),
    /// A run did not reach its end condition within its time budget.
    #[error("{run} did not finish within {limit_s} s of simulated time ({what})")]
    RunTimeout {
        /// Run name.
        run: &'static str,
        /// Time limit, s.
        limit_s: f64,
        /// What was awaited.
        what: &'static str,
    },
    /// A bundled reference table (`data/validation/*.csv`) could not be read.
    #[error(transparent)]
    Reference(Box<ReferenceError>),
    /// An aircraft or scenario file could not be loaded or failed validation.
    #[error(transparent)]
    Data(#[from] skyward_aircraft::DataError),
}

impl From<SolveError> for SimError {
    fn from(e: SolveError) -> Self {
        Self::Solve(Box::new(e))
    }
}

impl From<ReferenceError> for SimError {
    fn from(e: ReferenceError) -> Self {
        Self::Reference(Box::new(e))
    }
}

/// Returns `Ok(value)` if finite, else a [`SimError::NonFinite`] naming stage, field and time.
#[inline]
pub(crate) fn finite(
    stage: Stage,
    field: &'static str,
    value: f64,
    t_s: f64,
) -> Result<f64, SimError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SimError::NonFinite {
            stage,
            field,
            value,
            t_s,
        })
    }
}

/// The error of the first non-finite field of stages 3–5, in stage order (cold path of the
/// flat and the rotating-earth 6-DOF's derivatives); `accel` is the translational
/// acceleration with its field name (body or ECI axes). `None` if every field is finite
/// (only their sum overflowed).
#[cold]
#[inline(never)]
pub(crate) fn first_non_finite(
    flow: &Airflow,
    loads: &BodyLoads,
    accel: (&'static str, &Vector3<f64>),
    omega_dot_body_rad_s2: &Vector3<f64>,
    t_s: f64,
) -> Option<SimError> {
    let checks = [
        (Stage::Airflow, "alpha_rad", flow.alpha_rad),
        (Stage::Airflow, "tas_m_s", flow.tas_m_s),
        (Stage::Loads, "force_body_n", loads.force_body_n.sum()),
        (Stage::Loads, "moment_body_n_m", loads.moment_body_n_m.sum()),
        (Stage::Eom, accel.0, accel.1.sum()),
        (
            Stage::Eom,
            "omega_dot_body_rad_s2",
            omega_dot_body_rad_s2.sum(),
        ),
    ];
    for (stage, field, value) in checks {
        if let Err(e) = finite(stage, field, value, t_s) {
            return Some(e);
        }
    }
    None
}
