//! SIGINT/SIGTERM (and SIGHUP) for the long runs: the handler only sets a flag that the run's
//! sink reads between simulation steps; the run then ends after the current step, its files
//! are flushed and closed, and the command exits 130 saying how far it got.
//!
//! Installed by the commands that stream a run (`b707 fly`, `nav run`) and by `nav batch`
//! (which then starts no further run and reports the runs so far), once per process; the
//! libraries never install a handler. Other commands keep the default action (the process
//! ends at once).

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use crate::error::{CliError, RunError};

/// The interrupt flag of this process, set by the signal handler.
#[derive(Debug, Clone)]
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// Installs the handler for SIGINT, SIGTERM and SIGHUP (the `ctrlc` crate's
    /// `termination` feature) and returns its flag.
    ///
    /// # Errors
    /// [`RunError::SignalHandler`] (exit 1) if a handler cannot be installed.
    pub fn install() -> Result<Self, CliError> {
        let flag = Arc::new(AtomicBool::new(false));
        let set = Arc::clone(&flag);
        ctrlc::set_handler(move || set.store(true, Ordering::Relaxed))
            .map_err(|e| CliError::from(RunError::SignalHandler(e)))?;
        Ok(Interrupt(flag))
    }

    /// A flag no signal sets (a run inside `demo`).
    pub fn never() -> Self {
        Interrupt(Arc::new(AtomicBool::new(false)))
    }

    /// Whether a signal arrived.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}
