//! `skyward combat import-deck`: the legacy card deck (spec §7.1) to aircraft TOML files,
//! through skyward-aircraft's deck reader.

use std::path::PathBuf;

use clap::Args;
use skyward_aircraft::aml_fighter::deck::{import, DeckRole};

use crate::commands::common::paths::prepare_output_dir;
use crate::error::CliError;
use crate::output::Stdout;
use crate::writers::output_error;

/// `skyward combat import-deck`.
#[derive(Debug, Args)]
pub struct ImportDeckArgs {
    /// The legacy deck (80-column cards as text lines).
    deck: PathBuf,
    /// Directory for the TOML files (one per aircraft data set: `<id>.toml`, or
    /// `attacker-<id>.toml` and `target-<id>.toml`).
    #[arg(long, value_name = "DIR", default_value = ".")]
    out: PathBuf,
}

pub fn run(a: &ImportDeckArgs) -> Result<(), CliError> {
    let text = skyward_data::load::read_data_file(&a.deck).map_err(CliError::Data)?;
    let name = a.deck.display().to_string();
    let deck = import(&text, &name).map_err(|e| CliError::bad_argument("deck", e))?;
    prepare_output_dir("--out", &a.out)?;
    let mut out = Stdout::new();
    for ac in &deck.aircraft {
        let stem = ac.identifier.trim().to_lowercase().replace([' ', '/'], "-");
        let file = match ac.role {
            DeckRole::Both => format!("{stem}.toml"),
            DeckRole::Attacker => format!("attacker-{stem}.toml"),
            DeckRole::Target => format!("target-{stem}.toml"),
        };
        let path = a.out.join(file);
        std::fs::write(&path, ac.to_toml(&name)).map_err(|e| output_error(&path, e))?;
        out.line(&format!("{}: {}", ac.identifier, path.display()))?;
    }
    out.finish()
}
