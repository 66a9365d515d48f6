//! Choice of atmosphere model, fixed when a simulation is built.

use crate::{seed000::seed000_fast, us1976, AirData, AtmosError};

/// The atmosphere model used by a simulation (chosen at build time, immutable afterwards).
///
/// Serialised with an internal tag: `{"model": "us1976", "isa_dev_k": 10.0}` or
/// `{"model": "seed000-fast"}` (`isa_dev_k` defaults to 0 K).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(tag = "model", rename_all = "kebab-case")]
pub enum AtmosphereModel {
    /// U.S. Standard Atmosphere 1976, exact equations, on an ISA + ΔT day ([`us1976()`]).
    Us1976 {
        /// Temperature deviation from standard ΔT, K (altitude read as pressure altitude).
        #[serde(default)]
        isa_dev_k: f64,
    },
    /// The seed 000 density and speed-of-sound fits, eqs 3-2 and 3-4
    /// ([`crate::seed000::seed000_fast`]); standard day only.
    Seed000Fast,
}

impl Default for AtmosphereModel {
    fn default() -> Self {
        Self::Us1976 { isa_dev_k: 0.0 }
    }
}

impl AtmosphereModel {
    /// Air data at geometric altitude `altitude_m`, m.
    ///
    /// # Errors
    /// Altitude outside the model range, or an invalid ISA deviation.
    #[inline]
    pub fn at(&self, altitude_m: f64) -> Result<AirData, AtmosError> {
        match *self {
            Self::Us1976 { isa_dev_k } => us1976(altitude_m, isa_dev_k),
            Self::Seed000Fast => seed000_fast(altitude_m),
        }
    }

    /// The model's serialised name: `"us1976"` or `"seed000-fast"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Us1976 { .. } => "us1976",
            Self::Seed000Fast => "seed000-fast",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_standard_day_us1976() {
        let m = AtmosphereModel::default();
        assert_eq!(m, AtmosphereModel::Us1976 { isa_dev_k: 0.0 });
        assert_eq!(m.at(1_000.0).unwrap(), us1976(1_000.0, 0.0).unwrap());
    }

    #[test]
    fn serde_names_match_name() {
        for m in [
            AtmosphereModel::Us1976 { isa_dev_k: 5.0 },
            AtmosphereModel::Seed000Fast,
        ] {
            let json = serde_json::to_string(&m).unwrap();
            assert!(
                json.contains(&format!("\"model\":\"{}\"", m.name())),
                "{json}"
            );
            let back: AtmosphereModel = serde_json::from_str(&json).unwrap();
            assert_eq!(back, m);
        }
        let m: AtmosphereModel = serde_json::from_str(r#"{"model":"us1976"}"#).unwrap();
        assert_eq!(m, AtmosphereModel::default());
        assert!(serde_json::from_str::<AtmosphereModel>(r#"{"model":"icao"}"#).is_err());
    }

    #[test]
    fn seed_model_dispatches() {
        let a = AtmosphereModel::Seed000Fast.at(3_000.0).unwrap();
        assert_eq!(a, seed000_fast(3_000.0).unwrap());
    }
}
