//! File writers for command output: CSV tables, SVG line and bar charts, an HTML index of figures,
//! Tacview ACMI replays, and a progress bar for long batches. They live in the CLI, not in the physics crates
//! (style §1); every error is a [`crate::error::CliError::Output`] naming the file.

pub mod acmi;
pub mod bars;
pub mod contour;
pub mod csv;
pub mod html;
pub mod progress;
pub mod stream;
pub mod svg;

pub use self::bars::{write_bar_svg, BarChart};
pub use self::csv::{Columns, RecordCsv};
pub use self::html::{write_index, Figure};
pub use self::progress::Progress;
pub use self::stream::CsvStream;
pub use self::svg::{write_svg, LegendCorner, LineChart, SeriesStyle, TextLabel};

use crate::error::CliError;

/// `CliError::Output` for `path` with an I/O error.
pub(crate) fn output_error(path: &std::path::Path, source: std::io::Error) -> CliError {
    CliError::Output {
        path: path.display().to_string(),
        source,
    }
}

/// `CliError::Output` for `path` with a message (bad data for this writer, not the disk).
pub(crate) fn invalid_output(path: &std::path::Path, message: impl Into<String>) -> CliError {
    output_error(
        path,
        std::io::Error::new(std::io::ErrorKind::InvalidInput, message.into()),
    )
}

/// A fresh, empty directory under the system temp dir for a unit test.
#[cfg(test)]
pub(crate) fn test_dir(name: &str) -> std::path::PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "skyward-writers-{}-{}-{name}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create test dir");
    dir
}
