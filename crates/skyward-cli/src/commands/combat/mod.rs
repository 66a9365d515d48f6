//! `skyward combat …`: one-on-one air combat with the Adaptive Maneuvering Logic of seed 002
//! (NASA CR-2583): one engagement with the report's printouts, a time history and a Tacview
//! replay; Monte Carlo batches; the matrix of standard geometries; the legacy deck importer.

pub mod batch;
mod import_deck;
mod matrix;
pub mod output;
pub mod run;

use clap::Subcommand;
use skyward_studies::seed002::EngagementError;

use crate::error::{CliError, RunError};

/// `skyward combat …` subcommands.
#[derive(Debug, Subcommand)]
pub enum CombatCommand {
    /// Fly one engagement file (see examples/combat/): summary, optionally the report's
    /// Figure 11–13 printouts, a CSV time history and a Tacview ACMI replay.
    Run(run::RunArgs),
    /// Monte Carlo over an engagement with randomisation on, on all cores, with a progress
    /// bar: mean, sd, min and max of every summary field.
    Batch(batch::BatchArgs),
    /// The standard initial geometries (offensive, defensive, neutral, head-on, at two
    /// energies) for a pair of aircraft: offensive-time share and first weapon times.
    Matrix(matrix::MatrixArgs),
    /// Convert a legacy AML card deck (spec §7.1) to aircraft TOML files.
    #[command(name = "import-deck")]
    ImportDeck(import_deck::ImportDeckArgs),
}

/// Run `skyward combat …`.
pub fn run(cmd: &CombatCommand) -> Result<(), CliError> {
    match cmd {
        CombatCommand::Run(a) => run::run(a),
        CombatCommand::Batch(a) => batch::run(a),
        CombatCommand::Matrix(a) => matrix::run(a),
        CombatCommand::ImportDeck(a) => import_deck::run(a),
    }
}

/// Bad files and settings are bad input (exit 2); a failed run exit 1.
impl From<EngagementError> for CliError {
    fn from(e: EngagementError) -> Self {
        match e {
            EngagementError::Data(d) => CliError::Data(d),
            EngagementError::InvalidSetting { field, reason } => CliError::BadArgument {
                argument: format!("engagement field {field}"),
                reason,
            },
            other => RunError::Combat(Box::new(other)).into(),
        }
    }
}
