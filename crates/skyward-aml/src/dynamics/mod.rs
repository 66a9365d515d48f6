//! The AML aircraft dynamics: one integration step of one aircraft (spec aml-combat §3.3
//! items 5–7).
//!
//! ```text
//! step(aircraft, state, cmd, settings, dt)
//!   5  EQMOTT (eqmott.rs): new command? → transition roll / maneuver mode; HUBLO on the
//!      commanded n (blackout.rs); AERF4; a_e; required (p, q, r)
//!   6  FILTRT (rate_filter.rs): clamp (or clamp + lag) the body rates
//!   7  integrate: v += a·dt; p += v_old·dt + ½a·dt² (or AB3 for v); b = QUAT(b, p, q, r, dt)
//!      (attitude.rs: exact or Euler)
//!      checks: finite state, altitude ≥ 0
//! ```
//!
//! The step allocates nothing and looks nothing up by name: the aircraft's tables are
//! evaluated directly and every setting is a `Copy` enum fixed for the run.
//!
//! **Physical sanity** (issue 11 item 6), checked every step: C_L ≤ C_Lmax(M) (AERF4 clamps
//! the request); in a turn flown in maneuver mode L/W ≤ n_max(M, H) (the load-factor ratio is
//! at most 1). Deliberate exceptions, documented: during a transition roll the pre-roll lift is
//! held while n_max(M, H) changes with speed and altitude, so L/W may exceed the current n_max
//! by the change over the roll (the sample's rolling attacker: L/W = 5.44 vs n_max 5.46);
//! straight flight commands n = |cos θ_m| ≤ 1 whatever n_max. The printed energy rate is
//! V(T − D)/W exactly (spec §8.1); the equations of motion use T cos α − D along the path.
//! A lookup outside the data's envelope stops the step with an error naming the table.

pub mod attitude;
pub mod blackout;
pub mod eqmott;
pub mod rate_filter;

use skyward_aircraft::aml_fighter::{AmlFighter, RateFilter};
use skyward_atmos::AtmosphereModel;
use skyward_core::units::M_PER_FT;

pub use attitude::QuaternionStep;
pub use eqmott::{eqmott, EomOutput};

use crate::command::ManeuverCommand;
use crate::error::AmlError;
use crate::state::FighterState;

/// The seed's gravitational acceleration, 32.17 ft/s² (spec §0 "Units"; the sample specific
/// energies are consistent with it), m/s².
pub const G_SEED002_M_S2: f64 = 32.17 * M_PER_FT;

/// Smallest integration step accepted, s.
pub const DT_MIN_S: f64 = 1e-4;
/// Largest integration step accepted, s (the spec supports 0.02–0.1 s).
pub const DT_MAX_S: f64 = 0.5;

/// How the translational state is integrated (spec §3.3 item 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TranslationStep {
    /// v += a·dt; p += v·dt + ½a·dt² (exact for constant acceleration; spec default).
    #[default]
    Taylor2,
    /// Third-order Adams–Bashforth for the velocity (the DMS), Taylor for the position with
    /// the same increment; lower orders until two past accelerations exist.
    AdamsBashforth3,
}

/// Run-wide settings of the dynamics (fixed for an engagement; all `Copy`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsSettings {
    /// Atmosphere model (spec §4.2: the 1962 standard = US 1976 below 51 km).
    pub atmosphere: AtmosphereModel,
    /// Gravitational acceleration, m/s² (default [`G_SEED002_M_S2`]).
    pub gravity_m_s2: f64,
    /// Quaternion step (default exact).
    pub quaternion_step: QuaternionStep,
    /// Translational integration (default Taylor 2).
    pub translation: TranslationStep,
    /// HUBLO releases only below 70 once limiting (spec §4.8 option; default off).
    pub blackout_hysteresis: bool,
}

impl Default for DynamicsSettings {
    fn default() -> Self {
        Self {
            atmosphere: AtmosphereModel::default(),
            gravity_m_s2: G_SEED002_M_S2,
            quaternion_step: QuaternionStep::Exact,
            translation: TranslationStep::Taylor2,
            blackout_hysteresis: false,
        }
    }
}

/// One integration step of `dt_s` seconds of one aircraft flying `cmd` (installed if its
/// serial differs from `state.command.serial`), spec §3.3 items 5–7.
///
/// Returns the state at `t + dt` with `readout` holding what EQMOTT computed at `t`.
///
/// # Errors
/// [`AmlError::InvalidStep`] for `dt_s` outside [`DT_MIN_S`]…[`DT_MAX_S`] (or below τ with the
/// lag filter); a table or atmosphere lookup outside its envelope; a speed too low; an
/// invalid command; a non-finite state; the altitude below 0 (ground impact).
pub fn step(
    aircraft: &AmlFighter,
    state: &FighterState,
    cmd: &ManeuverCommand,
    settings: &DynamicsSettings,
    dt_s: f64,
) -> Result<FighterState, AmlError> {
    // FILTRT's lag needs τ ≥ dt (spec §4.5).
    let max_dt = match aircraft.rates.filter {
        RateFilter::Lag => DT_MAX_S.min(aircraft.rates.tau_s),
        RateFilter::Clamp => DT_MAX_S,
    };
    if !(dt_s >= DT_MIN_S && dt_s <= max_dt) {
        return Err(AmlError::InvalidStep {
            dt_s,
            min_s: DT_MIN_S,
            max_s: max_dt,
        });
    }
    let out = eqmott(aircraft, state, cmd, settings, dt_s)?;
    let rates = rate_filter::filter_rates(
        &out.rates_required_rad_s,
        &state.body_rates_rad_s,
        &aircraft.rates,
        dt_s,
    );
    let a = out.accel_m_s2;
    let dv = match (settings.translation, state.history_len) {
        (TranslationStep::AdamsBashforth3, 2) => {
            let [a1, a2] = state.accel_history_m_s2;
            (a * 23.0 - a1 * 16.0 + a2 * 5.0) * (dt_s / 12.0)
        }
        (TranslationStep::AdamsBashforth3, 1) => {
            (a * 3.0 - state.accel_history_m_s2[0]) * (0.5 * dt_s)
        }
        _ => a * dt_s,
    };
    let velocity = state.velocity_m_s + dv;
    let position = state.position_m + state.velocity_m_s * dt_s + dv * (0.5 * dt_s);
    let attitude = attitude::attitude_step(&state.attitude, &rates, dt_s, settings.quaternion_step)
        .ok_or(AmlError::NonFinite {
            quantity: "attitude quaternion",
            value: f64::NAN,
            time_s: state.time_s,
        })?;
    let time_s = state.time_s + dt_s;
    if !(velocity.iter().all(|v| v.is_finite()) && position.iter().all(|p| p.is_finite())) {
        return Err(AmlError::NonFinite {
            quantity: "position or velocity",
            value: velocity.norm() + position.norm(),
            time_s,
        });
    }
    if position.z > 0.0 {
        return Err(AmlError::GroundImpact {
            altitude_m: -position.z,
            time_s,
        });
    }
    let history = match settings.translation {
        TranslationStep::Taylor2 => state.accel_history_m_s2,
        TranslationStep::AdamsBashforth3 => [a, state.accel_history_m_s2[0]],
    };
    Ok(FighterState {
        time_s,
        position_m: position,
        velocity_m_s: velocity,
        attitude,
        body_rates_rad_s: rates,
        throttle: cmd.throttle,
        command: out.command,
        eom_mode: out.eom_mode,
        wind_roll_rad: out.wind_roll_rad,
        blackout: out.blackout,
        accel_history_m_s2: history,
        history_len: match settings.translation {
            TranslationStep::Taylor2 => 0,
            TranslationStep::AdamsBashforth3 => (state.history_len + 1).min(2),
        },
        readout: out.readout,
        ..*state
    })
}

#[cfg(test)]
mod tests;
