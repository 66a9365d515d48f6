//! CSV tables with unit-suffixed column names (`time_s,altitude_ft,tas_kt`).
//!
//! Rows are written as they come, through a [`BufWriter`]: a run that fails midway keeps
//! every row written so far, because the buffer is flushed when the writer is dropped
//! (including on an early `?` return or an unwinding panic). Drop cannot report an error,
//! so call [`CsvWriter::finish`] on success to flush and see write errors; only a killed
//! process loses the last (≤ 8 KiB) buffered rows.
//!
//! Numbers use Rust's shortest round-trip formatting (`{}` on `f64`): reading the text back
//! gives the identical `f64` and no precision is chosen per column (`0.0001`, `1500`, `-3.25`);
//! magnitudes below 1e-4 or from 1e15 up use exponent form (`9.94e-17`). Non-finite values are refused (style §2: no NaN reaches
//! output), as are rows whose length differs from the header.
//!
//! An output of typed records is described by one [`Columns`] list: each column's name and
//! the conversion that produces its value, side by side, so a name and its value cannot drift
//! apart; [`RecordCsv`] writes records through such a list.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use super::{invalid_output, output_error};
use crate::error::CliError;

/// The columns of a CSV output of records `T`: `(unit-suffixed name, value of a record)`, in
/// header order. Names and conversions are written together, one line per column.
pub type Columns<T> = &'static [(&'static str, fn(&T) -> f64)];

/// A CSV file of records `T`, one row per record, its header and values from one [`Columns`].
pub struct RecordCsv<T: 'static> {
    csv: CsvWriter,
    columns: Columns<T>,
    values: Vec<f64>,
}

impl<T: 'static> RecordCsv<T> {
    /// Create (truncate) `path` and write the header of `columns`.
    pub fn create(path: &Path, columns: Columns<T>) -> Result<Self, CliError> {
        let names: Vec<&str> = columns.iter().map(|(name, _)| *name).collect();
        Ok(RecordCsv {
            csv: CsvWriter::new(path, &names)?,
            columns,
            values: Vec::with_capacity(columns.len()),
        })
    }

    /// Write one record as a row.
    pub fn record(&mut self, record: &T) -> Result<(), CliError> {
        self.values.clear();
        self.values
            .extend(self.columns.iter().map(|(_, value)| value(record)));
        self.csv.row(&self.values)
    }

    /// Rows written so far (the header not counted).
    pub fn rows_written(&self) -> usize {
        self.csv.rows
    }

    /// Flush buffered rows to the file, reporting any error.
    pub fn flush(&mut self) -> Result<(), CliError> {
        self.csv.flush()
    }

    /// Flush and close, reporting any error; call once at the end.
    pub fn finish(self) -> Result<(), CliError> {
        self.csv.finish().map(drop)
    }
}

/// A CSV file being written row by row. See the module docs for flushing and formatting.
pub struct CsvWriter<W: Write = BufWriter<File>> {
    out: W,
    path: PathBuf,
    columns: Vec<String>,
    rows: usize,
    line: String,
}

impl CsvWriter<BufWriter<File>> {
    /// Create (truncate) `path` and write the header line. `columns` are unit-suffixed
    /// names chosen by the caller; each must be non-empty and free of `,`, `"` and line
    /// breaks (so no quoting is ever needed).
    pub fn new(path: &Path, columns: &[&str]) -> Result<Self, CliError> {
        check_columns(path, columns)?;
        let file = File::create(path).map_err(|e| output_error(path, e))?;
        Self::from_writer(BufWriter::new(file), path, columns)
    }
}

impl<W: Write> CsvWriter<W> {
    /// Write to any `Write` (stdout, a `Vec<u8>` in tests); `path` names it in errors.
    pub fn from_writer(out: W, path: &Path, columns: &[&str]) -> Result<Self, CliError> {
        check_columns(path, columns)?;
        let mut writer = CsvWriter {
            out,
            path: path.to_path_buf(),
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: 0,
            line: String::new(),
        };
        let header = columns.join(",");
        writeln!(writer.out, "{header}").map_err(|e| output_error(path, e))?;
        Ok(writer)
    }

    /// Write one row; `values` must have one finite value per column, in header order.
    pub fn row(&mut self, values: &[f64]) -> Result<(), CliError> {
        use std::fmt::Write as _;
        if values.len() != self.columns.len() {
            return Err(invalid_output(
                &self.path,
                format!(
                    "row {} has {} values but the header has {} columns",
                    self.rows + 1,
                    values.len(),
                    self.columns.len()
                ),
            ));
        }
        if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(invalid_output(
                &self.path,
                format!(
                    "row {}: column {} is {v}, expected a finite number",
                    self.rows + 1,
                    self.columns[i]
                ),
            ));
        }
        self.line.clear();
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(',');
            }
            // `+ 0.0` turns -0 into 0 so the column never shows "-0". Shortest round-trip
            // digits; exponent form for tiny or huge magnitudes so a 1e-17 rounding residue
            // stays short (`9.94e-17`, not 33 characters of zeros).
            let v = v + 0.0;
            let a = v.abs();
            if a != 0.0 && !(1e-4..1e15).contains(&a) {
                let _ = write!(self.line, "{v:e}");
            } else {
                let _ = write!(self.line, "{v}");
            }
        }
        self.line.push('\n');
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| output_error(&self.path, e))?;
        self.rows += 1;
        Ok(())
    }

    /// Number of data rows written so far (the header not counted).
    #[cfg(test)]
    fn rows_written(&self) -> usize {
        self.rows
    }

    /// Flush buffered rows to the file, reporting any error.
    pub fn flush(&mut self) -> Result<(), CliError> {
        self.out.flush().map_err(|e| output_error(&self.path, e))
    }

    /// Flush and return the inner writer; call once on success.
    pub fn finish(mut self) -> Result<W, CliError> {
        self.flush()?;
        Ok(self.out)
    }
}

fn check_columns(path: &Path, columns: &[&str]) -> Result<(), CliError> {
    if columns.is_empty() {
        return Err(invalid_output(path, "a CSV file needs at least one column"));
    }
    if let Some(bad) = columns
        .iter()
        .find(|c| c.is_empty() || c.contains([',', '"', '\n', '\r']))
    {
        return Err(invalid_output(
            path,
            format!("column name {bad:?} must be non-empty without ',', '\"' or line breaks"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::test_dir;

    #[test]
    fn header_and_rows_round_trip() {
        let dir = test_dir("csv");
        let path = dir.join("out.csv");
        let mut w = CsvWriter::new(&path, &["time_s", "altitude_ft", "tas_kt"]).unwrap();
        w.row(&[0.0, 35000.0, 450.5]).unwrap();
        w.row(&[0.1, -0.0, 1e-4]).unwrap();
        w.row(&[0.30000000000000004, 1.0 / 3.0, 1e21]).unwrap();
        assert_eq!(w.rows_written(), 3);
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<_> = text.lines().collect();
        assert_eq!(lines[0], "time_s,altitude_ft,tas_kt");
        assert_eq!(lines[1], "0,35000,450.5");
        assert_eq!(lines[2], "0.1,0,0.0001");
        // Shortest round-trip: parsing back gives the same bits.
        let back: Vec<f64> = lines[3].split(',').map(|s| s.parse().unwrap()).collect();
        assert_eq!(back, [0.30000000000000004, 1.0 / 3.0, 1e21]);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn count_mismatch_and_nan_are_output_errors() {
        let mut w =
            CsvWriter::from_writer(Vec::new(), Path::new("mem.csv"), &["a_m", "b_m"]).unwrap();
        let err = w.row(&[1.0]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "cannot write mem.csv: row 1 has 1 values but the header has 2 columns"
        );
        assert!(matches!(err, CliError::Output { .. }));
        let err = w.row(&[1.0, f64::NAN]).unwrap_err();
        assert!(err.to_string().contains("column b_m is NaN"), "{err}");
        w.row(&[1.0, 2.0]).unwrap();
        let bytes = w.finish().unwrap();
        assert_eq!(String::from_utf8(bytes).unwrap(), "a_m,b_m\n1,2\n");
    }

    #[test]
    fn bad_column_names_and_unwritable_path() {
        let p = Path::new("x.csv");
        assert!(CsvWriter::from_writer(Vec::new(), p, &[]).is_err());
        assert!(CsvWriter::from_writer(Vec::new(), p, &["a,b"]).is_err());
        assert!(CsvWriter::from_writer(Vec::new(), p, &[""]).is_err());
        let missing = test_dir("csv-missing").join("no/such/dir/out.csv");
        match CsvWriter::new(&missing, &["t_s"]) {
            Err(CliError::Output { path, source }) => {
                assert!(path.ends_with("out.csv"));
                assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
            }
            _ => panic!("expected Output error"),
        }
    }

    struct Point {
        t_s: f64,
        h_m: f64,
    }

    const POINT_COLUMNS: Columns<Point> =
        &[("time_s", |p| p.t_s), ("altitude_ft", |p| p.h_m / 0.3048)];

    #[test]
    fn records_are_written_through_their_column_list() {
        let dir = test_dir("csv-records");
        let path = dir.join("points.csv");
        let mut w = RecordCsv::create(&path, POINT_COLUMNS).unwrap();
        for p in [
            Point {
                t_s: 0.0,
                h_m: 3048.0,
            },
            Point { t_s: 0.5, h_m: 0.0 },
        ] {
            w.record(&p).unwrap();
        }
        assert_eq!(w.rows_written(), 2);
        w.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "time_s,altitude_ft\n0,10000\n0.5,0\n"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn rows_survive_an_early_return() {
        let dir = test_dir("csv-drop");
        let path = dir.join("partial.csv");
        let run = || -> Result<(), CliError> {
            let mut w = CsvWriter::new(&path, &["t_s"])?;
            w.row(&[1.0])?;
            w.row(&[2.0])?;
            w.row(&[f64::NAN])?; // the run "fails" here; no finish()
            w.finish().map(drop)
        };
        assert!(run().is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "t_s\n1\n2\n");
        std::fs::remove_dir_all(dir).unwrap();
    }
}
