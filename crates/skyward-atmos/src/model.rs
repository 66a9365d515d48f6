//! Choice of atmosphere model, fixed when a simulation is built.

use crate::{seed000::seed000_fast, us1976, AirData, AtmosError};

/// The atmosphere model used by a simulation (chosen at build time, immutable afterwards).
///
/// Serialised with an internal tag: `{"model": "us1976", "isa_dev_k": 10.0}` or
/// `{"model": "seed000-fast"}` (`isa_dev_k` defaults to 0 K). Reading refuses unknown fields
/// (`isa_dev = 15`) and `isa_dev_k` with `seed000-fast` (its fits are standard-day only); the
/// deviation's physical range is checked by the file that holds the table.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(tag = "model", rename_all = "kebab-case", try_from = "AtmosphereTable")]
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

/// The `model` names of [`AtmosphereModel`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
enum ModelName {
    Us1976,
    Seed000Fast,
}

/// The table as written (`{ model = "…", isa_dev_k = … }`), before the combination check.
#[derive(Debug, Clone, Copy, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct AtmosphereTable {
    model: ModelName,
    #[serde(default)]
    isa_dev_k: Option<f64>,
}

/// `isa_dev_k` given with `model = "seed000-fast"`.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "isa_dev_k = {isa_dev_k} K needs model = \"us1976\" (the seed000-fast fits are standard-day only)"
)]
pub struct SeedModelIsStandardDay {
    /// The deviation given, K.
    pub isa_dev_k: f64,
}

impl TryFrom<AtmosphereTable> for AtmosphereModel {
    type Error = SeedModelIsStandardDay;
    fn try_from(t: AtmosphereTable) -> Result<Self, Self::Error> {
        match (t.model, t.isa_dev_k) {
            (ModelName::Us1976, dev) => Ok(Self::Us1976 {
                isa_dev_k: dev.unwrap_or(0.0),
            }),
            (ModelName::Seed000Fast, None) => Ok(Self::Seed000Fast),
            (ModelName::Seed000Fast, Some(isa_dev_k)) => Err(SeedModelIsStandardDay { isa_dev_k }),
        }
    }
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

    /// Speed of sound at geometric altitude `altitude_m`, m/s: `self.at(altitude_m)`'s
    /// `speed_of_sound_m_s` (same value and errors). For the seed model only the fit is
    /// evaluated (no pressure `powf`, no viscosity).
    ///
    /// # Errors
    /// As [`AtmosphereModel::at`].
    #[inline]
    pub fn speed_of_sound_m_s(&self, altitude_m: f64) -> Result<f64, AtmosError> {
        match *self {
            Self::Us1976 { isa_dev_k } => {
                us1976(altitude_m, isa_dev_k).map(|a| a.speed_of_sound_m_s)
            }
            Self::Seed000Fast => seed000_fast(altitude_m).map(|a| a.speed_of_sound_m_s),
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
    fn speed_of_sound_matches_at() {
        for m in [
            AtmosphereModel::Us1976 { isa_dev_k: 0.0 },
            AtmosphereModel::Us1976 { isa_dev_k: -7.5 },
            AtmosphereModel::Seed000Fast,
        ] {
            for i in 0..=300 {
                let h = -2_000.0 + 60.0 * i as f64;
                match (m.at(h), m.speed_of_sound_m_s(h)) {
                    (Ok(a), Ok(c)) => assert_eq!(a.speed_of_sound_m_s.to_bits(), c.to_bits()),
                    (Err(a), Err(c)) => assert_eq!(a, c),
                    (a, c) => panic!("{m:?} at {h}: {a:?} vs {c:?}"),
                }
            }
        }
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
    fn regress_issue_9_unknown_fields_and_seed_deviation_are_refused() {
        let e = serde_json::from_str::<AtmosphereModel>(r#"{"model":"us1976","isa_dev":15}"#)
            .unwrap_err();
        assert!(e.to_string().contains("unknown field `isa_dev`"), "{e}");
        let e =
            serde_json::from_str::<AtmosphereModel>(r#"{"model":"seed000-fast","isa_dev_k":15}"#)
                .unwrap_err();
        assert!(e.to_string().contains("needs model = \"us1976\""), "{e}");
        let m: AtmosphereModel =
            serde_json::from_str(r#"{"model":"us1976","isa_dev_k":-7.5}"#).unwrap();
        assert_eq!(m, AtmosphereModel::Us1976 { isa_dev_k: -7.5 });
    }

    #[test]
    fn seed_model_dispatches() {
        let a = AtmosphereModel::Seed000Fast.at(3_000.0).unwrap();
        assert_eq!(a, seed000_fast(3_000.0).unwrap());
    }
}
