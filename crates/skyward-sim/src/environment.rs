//! The environment: atmosphere model, wind and gravity, fixed when a simulation is built.

use nalgebra::Vector3;
use skyward_atmos::AtmosphereModel;
use skyward_core::units::{G0_M_S2, M_PER_FT};

use crate::error::SimError;

/// Gravity used by the seed: 32.2 ft/s² (spec §2.1; listing constant 32.199).
pub const G_SEED000_M_S2: f64 = 32.2 * M_PER_FT;

/// Wind field (velocity of the air mass relative to the earth), NED, m/s.
///
/// An enum so that later issues can add profiles by altitude or time without changing the
/// step; [`Wind::velocity_and_rate_ned`] is what the step uses.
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
    /// Horizontal wind by altitude: up to [`MAX_WIND_LAYERS`] layers, linearly interpolated
    /// in altitude and held constant beyond the end layers (spec nav4d-707 §8.9, the thesis'
    /// first recommendation). Build with [`Wind::from_layers`]; a fixed array keeps `Wind`
    /// `Copy` and the step allocation-free.
    Layers {
        /// Layers, lowest first; only the first `count` are used.
        layers: [WindLayerNed; MAX_WIND_LAYERS],
        /// Number of layers in use, 1…[`MAX_WIND_LAYERS`].
        count: usize,
    },
}

/// Largest number of layers of a [`Wind::Layers`] profile.
pub const MAX_WIND_LAYERS: usize = 8;

/// One layer of a [`Wind::Layers`] profile: horizontal wind at an altitude.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct WindLayerNed {
    /// Layer altitude, m.
    pub altitude_m: f64,
    /// Wind velocity toward which the air moves, (north, east), m/s.
    pub velocity_ne_m_s: [f64; 2],
}

impl Wind {
    /// A layered profile from layers lowest first (1…[`MAX_WIND_LAYERS`], altitudes strictly
    /// increasing, everything finite).
    ///
    /// # Errors
    /// [`SimError::InvalidSetting`] naming the first offending field.
    pub fn from_layers(layers: &[WindLayerNed]) -> Result<Self, SimError> {
        let bad = |field, value, expected| SimError::InvalidSetting {
            field,
            value,
            expected,
        };
        if layers.is_empty() || layers.len() > MAX_WIND_LAYERS {
            return Err(bad(
                "wind.layers",
                layers.len() as f64,
                "1 to 8 wind layers",
            ));
        }
        let mut out = [WindLayerNed::default(); MAX_WIND_LAYERS];
        for (i, l) in layers.iter().enumerate() {
            if !l.altitude_m.is_finite() {
                return Err(bad("wind.layers.altitude_m", l.altitude_m, "finite"));
            }
            for v in l.velocity_ne_m_s {
                if !v.is_finite() {
                    return Err(bad("wind.layers.velocity_ne_m_s", v, "finite"));
                }
            }
            if i > 0 && l.altitude_m <= layers[i - 1].altitude_m {
                return Err(bad(
                    "wind.layers.altitude_m",
                    l.altitude_m,
                    "strictly above the previous layer",
                ));
            }
            out[i] = *l;
        }
        Ok(Self::Layers {
            layers: out,
            count: layers.len(),
        })
    }

    /// Interpolated (north, east) velocity and its altitude gradient for a layer profile.
    #[inline]
    fn layer_velocity(layers: &[WindLayerNed], altitude_m: f64) -> ([f64; 2], [f64; 2]) {
        let (first, last) = (&layers[0], &layers[layers.len() - 1]);
        if layers.len() == 1 || altitude_m <= first.altitude_m {
            return (first.velocity_ne_m_s, [0.0; 2]);
        }
        if altitude_m >= last.altitude_m {
            return (last.velocity_ne_m_s, [0.0; 2]);
        }
        let i = layers.partition_point(|l| l.altitude_m <= altitude_m);
        let (lo, hi) = (&layers[i - 1], &layers[i]);
        let dh = hi.altitude_m - lo.altitude_m;
        let f = (altitude_m - lo.altitude_m) / dh;
        let mut v = [0.0; 2];
        let mut g = [0.0; 2];
        for k in 0..2 {
            let d = hi.velocity_ne_m_s[k] - lo.velocity_ne_m_s[k];
            v[k] = lo.velocity_ne_m_s[k] + f * d;
            g[k] = d / dh;
        }
        (v, g)
    }

    /// Wind velocity at `altitude_m` (m) and time `t_s` (s), NED, m/s.
    #[inline(always)]
    pub fn velocity_ned_m_s(&self, altitude_m: f64, t_s: f64) -> Vector3<f64> {
        self.velocity_and_rate_ned(altitude_m, 0.0, t_s).0
    }

    /// Wind velocity (NED, m/s) and the rate of change of the wind seen by the aircraft,
    /// dW/dt = ∂W/∂t + ∂W/∂h·ḣ (NED, m/s²; it enters the air-relative force equation as
    /// −C_body←NED·dW/dt), at `altitude_m` (m), climb rate `climb_rate_m_s` (m/s) and time
    /// `t_s` (s). The rate is `None` where it is zero by construction (calm air, a steady
    /// uniform wind), so the derivative skips rotating it; a layer profile is interpolated once.
    #[inline(always)]
    pub fn velocity_and_rate_ned(
        &self,
        altitude_m: f64,
        climb_rate_m_s: f64,
        _t_s: f64,
    ) -> (Vector3<f64>, Option<Vector3<f64>>) {
        match self {
            Self::Calm => (Vector3::zeros(), None),
            Self::Constant { velocity_ned_m_s } => (Vector3::from(*velocity_ned_m_s), None),
            Self::Layers { layers, count } => {
                let (v, g) =
                    Self::layer_velocity(&layers[..(*count).clamp(1, MAX_WIND_LAYERS)], altitude_m);
                (
                    Vector3::new(v[0], v[1], 0.0),
                    Some(Vector3::new(
                        g[0] * climb_rate_m_s,
                        g[1] * climb_rate_m_s,
                        0.0,
                    )),
                )
            }
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_interpolate_hold_and_give_shear_rate() {
        let w = Wind::from_layers(&[
            WindLayerNed {
                altitude_m: 1000.0,
                velocity_ne_m_s: [0.0, 10.0],
            },
            WindLayerNed {
                altitude_m: 3000.0,
                velocity_ne_m_s: [-20.0, 30.0],
            },
        ])
        .unwrap();
        let v = w.velocity_ned_m_s(2000.0, 0.0);
        assert!((v.x + 10.0).abs() < 1e-12 && (v.y - 20.0).abs() < 1e-12 && v.z == 0.0);
        assert_eq!(w.velocity_ned_m_s(0.0, 0.0), Vector3::new(0.0, 10.0, 0.0));
        assert_eq!(w.velocity_ned_m_s(9e3, 0.0), Vector3::new(-20.0, 30.0, 0.0));
        // Descending at 10 m/s through a shear of (−0.01, +0.01) 1/s; none above the profile.
        let r = w.velocity_and_rate_ned(2000.0, -10.0, 0.0).1.unwrap();
        assert!((r.x - 0.1).abs() < 1e-12 && (r.y + 0.1).abs() < 1e-12);
        let (v, r) = w.velocity_and_rate_ned(9e3, -10.0, 0.0);
        assert_eq!(
            (v, r),
            (Vector3::new(-20.0, 30.0, 0.0), Some(Vector3::zeros()))
        );
        assert_eq!(
            Wind::Calm.velocity_and_rate_ned(1e3, 5.0, 0.0),
            (Vector3::zeros(), None)
        );
        assert!(Wind::from_layers(&[]).is_err());
        let l = WindLayerNed::default();
        assert!(Wind::from_layers(&[l, l]).is_err());
    }
}
