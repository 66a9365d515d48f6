//! The AML fighter model form (seed 002, spec aml-combat §4.1, §7.2, §10): the tabulated
//! aircraft data of the Adaptive Maneuvering Logic program.
//!
//! | file | content | spec |
//! |---|---|---|
//! | [`file`] | the TOML schema (`model = "aml_fighter"`) and its all-at-once validation | §7.2 |
//! | [`model`] | [`AmlFighter`] in SI and the AERF4 lookups | §4.1 |
//! | [`schedules`] | SBDEF (speed-brake fraction), SLAPDF (slat/flap fraction) | §4.18, §4.19 |
//! | [`error`] | [`AmlTableError`]: a lookup outside the data's envelope, naming the table | issue 11 item 6 |
//! | [`deck`] | the legacy card-deck reader ([`deck::import`]) → the TOML form | §7.1, §3.2 |
//! | `write` | [`AmlFighterFile::to_toml`]: the TOML form as text | — |
//!
//! ```text
//! TOML ─parse_toml─▶ AmlFighterFile ─validate─▶ to_si() ─▶ AmlFighter
//!                                                            ├ load_factor_max(M, H)    F4VG
//!                                                            ├ thrust_n(throttle, M, H) TIDLE/TMIL/TAB × engines
//!                                                            ├ aero(C_L, M, H, f_sb)    F4ALP/F5ALP, F4CDR/F5CDR, CLMAX, SBCDR
//!                                                            └ speed_brake_fraction / flap_fraction   SBDEF / SLAPDF
//! ```

pub mod deck;
pub mod error;
pub mod file;
pub mod model;
mod performance;
pub mod schedules;
mod write;

pub use error::{AmlTableError, TableArgument};
pub use file::{AmlFighterFile, RateFilter, MODEL_FORM};
pub use model::{AeroPoint, AmlFighter, RateLimits, Throttle, Weapon};
pub use schedules::{SlatSchedule, SpeedBrakeSchedule};

use skyward_data::DataError;

/// Where the bundled synthetic generic twin-jet fighter lives (shown in messages).
pub const GENERIC_FIGHTER_FILE: &str = "data/aircraft/generic-fighter.toml";
/// The bundled synthetic generic twin-jet fighter (spec §10 parabolic-polar proposal).
pub const GENERIC_FIGHTER_TOML: &str =
    include_str!("../../../../data/aircraft/generic-fighter.toml");
/// Where the bundled F-4E-class fighter lives (shown in messages).
pub const F4E_FILE: &str = "data/aircraft/f4e.toml";
/// The bundled F-4E-class fighter (commonly published figures, provenance in the file).
pub const F4E_TOML: &str = include_str!("../../../../data/aircraft/f4e.toml");

impl AmlFighter {
    /// Parse, validate and convert an AML fighter file.
    ///
    /// # Errors
    /// [`DataError::Parse`] (TOML, schema, unknown field; file:line:column:field) or
    /// [`DataError::Invalid`] with every physical problem of the file.
    pub fn from_toml(text: &str, file: &str) -> Result<Self, DataError> {
        let parsed: AmlFighterFile = skyward_data::load::parse_toml(text, file)?;
        parsed.to_si().map_err(|e| {
            let mut report = skyward_data::ValidationReport::new();
            report.push("", "tables that build", e.to_string());
            DataError::Invalid {
                file: file.to_owned(),
                report,
            }
        })
    }
}

#[cfg(test)]
mod deck_tests;
#[cfg(test)]
mod tests;
