//! The `skyward` binary: parse arguments, run one command, map the outcome to an exit code.
//!
//! Exit codes: 0 success, 2 bad input (arguments, files), 1 a run that failed, 130
//! interrupted by SIGINT/SIGTERM (the shell's code for SIGINT; see `interrupt`). A closed stdout (`skyward atmos --table … |
//! head -1`) ends the command quietly with 0, as ripgrep does: the reader has what it wanted.
//! `main` only calls [`run`]; every command returns `Result<(), CliError>`.

use std::process::ExitCode;

use clap::Parser;

use skyward_cli::args::{Cli, Command};
use skyward_cli::commands;
use skyward_cli::error::CliError;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) => {
            // clap renders help/version as "errors" with exit code 0.
            let code = err.exit_code();
            let _ = err.print();
            return ExitCode::from(if code == 0 { 0 } else { 2 });
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) if err.is_broken_pipe() => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            ExitCode::from(err.exit_code())
        }
    }
}

/// Dispatch one parsed command line.
fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Atmos(a) => commands::atmos::run(&a),
        Command::Airspeed(a) => commands::airspeed::run(&a),
        Command::Aircraft(a) => commands::aircraft::run(&a),
        Command::B707(a) => commands::b707::run(&a),
        Command::Nav(a) => commands::nav::run(&a),
        Command::Perf(a) => commands::perf::run(&a),
        Command::Demo(a) => commands::demo::run(&a),
    }
}
