//! A run's rows streamed to a CSV file as they are computed (issue 9 item 3).
//!
//! [`CsvStream`] is the [`Sink`] a command hands to a study's runner: every sample becomes a
//! row at once, the file is flushed at least once a second, an [`Interrupt`] stops the run
//! between steps, and a write error stops it too (kept and returned by
//! [`CsvStream::finish`]). Memory does not grow with the run unless the command asks to keep
//! the samples for plots ([`CsvStream::keep_samples`]).
//!
//! **The file at `--csv PATH`.** The path is checked before the run (a directory that does not
//! exist, a file that cannot be written: exit 2) without touching an existing file; the file
//! is replaced when the run produces its first row. A run that fails before that (a scenario
//! that does not load, a trim that fails) leaves whatever the path held; from the first row
//! on the file holds every row computed so far, and keeps them when the run fails or is
//! interrupted.

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use skyward_studies::sink::Sink;

use super::{output_error, Columns, RecordCsv};
use crate::error::CliError;
use crate::interrupt::Interrupt;

/// Rows reach the file at least this often.
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(1);

/// Checks that `path` can be written without truncating it (a file that did not exist is
/// created and removed again).
///
/// # Errors
/// [`CliError::Output`] naming the path.
pub fn probe_output_file(path: &Path) -> Result<(), CliError> {
    let existed = path.exists();
    std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map_err(|e| output_error(path, e))?;
    if !existed {
        let _ = std::fs::remove_file(path);
    }
    Ok(())
}

/// Streams records of type `S` as CSV rows of `columns`; see the module docs.
pub struct CsvStream<S: 'static> {
    path: Option<PathBuf>,
    columns: Columns<S>,
    writer: Option<RecordCsv<S>>,
    interrupt: Interrupt,
    error: Option<CliError>,
    last_flush: Instant,
    kept: Option<Vec<S>>,
}

impl<S: Clone + 'static> CsvStream<S> {
    /// A stream to `path` (`None`: no file; the interrupt still stops the run) of `columns`.
    /// `path` is probed now ([`probe_output_file`]); a bad path is a bad `--csv` argument
    /// (exit 2).
    ///
    /// # Errors
    /// [`CliError::BadArgument`] for `--csv`.
    pub fn new(
        path: Option<&Path>,
        columns: Columns<S>,
        interrupt: Interrupt,
    ) -> Result<Self, CliError> {
        if let Some(p) = path {
            probe_output_file(p).map_err(|e| CliError::bad_argument("--csv", e))?;
        }
        Ok(CsvStream {
            path: path.map(Path::to_path_buf),
            columns,
            writer: None,
            interrupt,
            error: None,
            last_flush: Instant::now(),
            kept: None,
        })
    }

    /// Also keep every record in memory (for plots).
    pub fn keep_samples(mut self) -> Self {
        self.kept = Some(Vec::new());
        self
    }

    /// Whether the interrupt stopped the run.
    pub fn interrupted(&self) -> bool {
        self.interrupt.is_set()
    }

    fn write(&mut self, sample: &S) -> Result<(), CliError> {
        let Some(path) = &self.path else {
            return Ok(());
        };
        if self.writer.is_none() {
            self.writer = Some(RecordCsv::create(path, self.columns)?);
        }
        if let Some(w) = self.writer.as_mut() {
            w.record(sample)?;
            if self.last_flush.elapsed() >= FLUSH_INTERVAL {
                w.flush()?;
                self.last_flush = Instant::now();
            }
        }
        Ok(())
    }

    /// Flushes and closes the file: the rows written and the records kept, or the first
    /// write error.
    ///
    /// # Errors
    /// The write error that stopped the run, or one from the final flush.
    pub fn finish(self) -> Result<(usize, Vec<S>), CliError> {
        if let Some(e) = self.error {
            return Err(e);
        }
        let rows = match self.writer {
            Some(w) => {
                let rows = w.rows_written();
                w.finish()?;
                rows
            }
            None => 0,
        };
        Ok((rows, self.kept.unwrap_or_default()))
    }
}

impl<S: Clone + 'static> Sink<S> for CsvStream<S> {
    fn sample(&mut self, sample: &S) -> ControlFlow<()> {
        if let Some(k) = self.kept.as_mut() {
            k.push(sample.clone());
        }
        match self.write(sample) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }

    fn stop_requested(&self) -> bool {
        self.interrupt.is_set()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::test_dir;

    const COLUMNS: Columns<f64> = &[("a_m", |x| *x), ("b_m", |x| 2.0 * x)];

    #[test]
    fn an_existing_file_survives_until_the_first_row() {
        let dir = test_dir("stream");
        let path = dir.join("out.csv");
        std::fs::write(&path, "old contents\n").unwrap();
        let s = CsvStream::new(Some(&path), COLUMNS, Interrupt::never()).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old contents\n");
        drop(s);
        let mut s = CsvStream::new(Some(&path), COLUMNS, Interrupt::never())
            .unwrap()
            .keep_samples();
        assert!(s.sample(&1.5).is_continue());
        let (rows, kept) = s.finish().unwrap();
        assert_eq!((rows, kept), (1, vec![1.5]));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "a_m,b_m\n1.5,3\n");
        // A path that did not exist is not left behind by the probe.
        let fresh = dir.join("fresh.csv");
        drop(CsvStream::new(Some(&fresh), COLUMNS, Interrupt::never()).unwrap());
        assert!(!fresh.exists());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn a_bad_path_is_a_bad_csv_argument_and_a_write_error_stops_the_run() {
        let dir = test_dir("stream-bad");
        let e = CsvStream::new(
            Some(&dir.join("no/such/dir.csv")),
            COLUMNS,
            Interrupt::never(),
        )
        .err()
        .unwrap();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("--csv"), "{e}");
        // A non-finite value cannot be written: the sink stops the run and keeps the error.
        let path = dir.join("nan.csv");
        let mut s = CsvStream::new(Some(&path), COLUMNS, Interrupt::never()).unwrap();
        assert!(s.sample(&1.0).is_continue());
        assert!(s.sample(&f64::NAN).is_break());
        assert!(s.finish().is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "a_m,b_m\n1,2\n");
        std::fs::remove_dir_all(dir).unwrap();
    }
}
