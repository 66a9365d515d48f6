//! The environment: atmosphere model, wind and gravity, fixed when a simulation is built.

use nalgebra::Vector3;
use skyward_atmos::AtmosphereModel;
use skyward_core::units::{G0_M_S2, M_PER_FT};

/// Gravity used by the seed: 32.2 ft/s² (spec §2.1; listing constant 32.199).
pub const G_SEED000_M_S2: f64 = 32.2 * M_PER_FT;

/// Wind field (velocity of the air mass relative to the earth), NED, m/s.
///
/// An enum so that later issues can add profiles by altitude or time without changing the
/// step; [`Wind::velocity_ned_m_s`] and [`Wind::rate_ned_m_s2`] are what the step uses.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Deserialize, serde::Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Wind {
    /// No wind (all seed tests).
    #[default]
    Calm,
    /// Constant, uniform wind.
    Constant {
        /// Wind velocity toward which the air moves, NED, m/s.
        velocity_ned_m_s: [f64; 3],
    },
}

impl Wind {
    /// Wind velocity at `altitude_m` (m) and time `t_s` (s), NED, m/s.
    #[inline]
    pub fn velocity_ned_m_s(&self, _altitude_m: f64, _t_s: f64) -> Vector3<f64> {
        match self {
            Self::Calm => Vector3::zeros(),
            Self::Constant { velocity_ned_m_s } => Vector3::from(*velocity_ned_m_s),
        }
    }

    /// Rate of change of the wind seen by the aircraft, dW/dt = ∂W/∂t + ∂W/∂h·ḣ, NED, m/s².
    /// Enters the air-relative force equation as −C_body←NED·dW/dt; zero for uniform steady wind.
    #[inline]
    pub fn rate_ned_m_s2(&self, _altitude_m: f64, _climb_rate_m_s: f64, _t_s: f64) -> Vector3<f64> {
        Vector3::zeros()
    }
}

/// Atmosphere, wind and gravity (immutable during a run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// Atmosphere model (US 1976 or the seed's fast fits).
    pub atmosphere: AtmosphereModel,
    /// Wind field.
    pub wind: Wind,
    /// Gravitational acceleration, m/s² (uniform, NED +z).
    pub gravity_m_s2: f64,
}

impl Default for Environment {
    /// US 1976 standard day, calm, standard gravity 9.80665 m/s².
    fn default() -> Self {
        Self {
            atmosphere: AtmosphereModel::default(),
            wind: Wind::Calm,
            gravity_m_s2: G0_M_S2,
        }
    }
}

impl Environment {
    /// The seed 000 environment: fast atmosphere (eqs 3-2, 3-4), calm, g = 32.2 ft/s².
    pub fn seed000() -> Self {
        Self {
            atmosphere: AtmosphereModel::Seed000Fast,
            wind: Wind::Calm,
            gravity_m_s2: G_SEED000_M_S2,
        }
    }
}
