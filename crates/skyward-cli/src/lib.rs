//! The `skyward` command line as a library: the argument types, the commands, their typed
//! reports and the writers. The binary (`src/main.rs`) only parses the arguments, runs one
//! command and maps the outcome to an exit code; the Python binding (`skyward-python`) calls
//! the same commands' report builders, so both speak the same JSON keys and CSV columns.

pub mod args;
pub mod commands;
pub mod error;
pub mod interrupt;
pub mod output;
pub mod ranges;
pub mod writers;
