//! Published reference tables: the CSV files of `data/validation/`, read by header name.
//!
//! Every file starts with a header of column names (unit-suffixed, plus the provenance
//! columns `source,page,table`), one row per line, cells separated by commas, no quoting.
//! A reader asks for columns by name, so reordering or adding columns never shifts a value,
//! and a bad cell is a [`ReferenceError`] naming file, line, column and field — never a NaN.
//!
//! ```
//! use skyward_core::reference::ReferenceTable;
//!
//! let csv = "source,page,altitude_ft,time_s\nseed000,90,35000,54\nseed000,90,25000,59\n";
//! let table = ReferenceTable::parse("demo.csv", csv).unwrap();
//! let times: Vec<f64> = table.rows().map(|r| r.f64("time_s")).collect::<Result<_, _>>().unwrap();
//! assert_eq!(times, [54.0, 59.0]);
//!
//! let bad = ReferenceTable::parse("demo.csv", "altitude_ft,time_s\n35000,fifty\n").unwrap();
//! let e = bad.rows().next().unwrap().f64("time_s").unwrap_err();
//! assert_eq!(e.to_string(), "demo.csv:2:2: time_s: expected a finite number, found \"fifty\"");
//! ```

use crate::error::ReferenceError;

/// A parsed reference table: the header and the non-empty rows, with their line numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceTable<'a> {
    file: &'static str,
    header: Vec<&'a str>,
    rows: Vec<(usize, Vec<&'a str>)>,
}

/// One row of a [`ReferenceTable`]; cells are read by column name.
#[derive(Debug, Clone, Copy)]
pub struct ReferenceRow<'t, 'a> {
    table: &'t ReferenceTable<'a>,
    line: usize,
    cells: &'t [&'a str],
}

impl<'a> ReferenceTable<'a> {
    /// Splits `text` (the contents of `file`) into header and rows; blank lines are skipped.
    ///
    /// # Errors
    /// [`ReferenceError::Empty`] without a header; [`ReferenceError::RowLength`] for a row
    /// whose cell count differs from the header's; [`ReferenceError::BadCell`] for a quoted
    /// cell (the format has no quoting).
    pub fn parse(file: &'static str, text: &'a str) -> Result<Self, ReferenceError> {
        let mut lines = text.lines().enumerate();
        let header: Vec<&str> = match lines.next() {
            Some((_, l)) if !l.trim().is_empty() => l.split(',').map(str::trim).collect(),
            _ => return Err(ReferenceError::Empty { file }),
        };
        let mut rows = Vec::new();
        for (i, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != header.len() {
                return Err(ReferenceError::RowLength {
                    file,
                    line: i + 1,
                    expected: header.len(),
                    found: cells.len(),
                });
            }
            if let Some(k) = cells.iter().position(|c| c.contains('"')) {
                return Err(ReferenceError::BadCell {
                    file,
                    line: i + 1,
                    column: k + 1,
                    field: "(any)",
                    expected: "an unquoted cell",
                    found: cells[k].to_string(),
                });
            }
            rows.push((i + 1, cells));
        }
        Ok(Self { file, header, rows })
    }

    /// The file name given to [`ReferenceTable::parse`].
    pub fn file(&self) -> &'static str {
        self.file
    }

    /// Number of rows (header and blank lines excluded).
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// `true` if there are no rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// 0-based position of column `name`.
    ///
    /// # Errors
    /// [`ReferenceError::MissingColumn`].
    pub fn column(&self, name: &'static str) -> Result<usize, ReferenceError> {
        self.header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| ReferenceError::MissingColumn {
                file: self.file,
                column: name,
                header: self.header.join(","),
            })
    }

    /// The rows in file order.
    pub fn rows(&self) -> impl Iterator<Item = ReferenceRow<'_, 'a>> + '_ {
        self.rows.iter().map(move |(line, cells)| ReferenceRow {
            table: self,
            line: *line,
            cells,
        })
    }
}

impl<'a> ReferenceRow<'_, 'a> {
    /// Line number in the file (1-based; the header is line 1).
    pub fn line(&self) -> usize {
        self.line
    }

    fn bad(&self, k: usize, field: &'static str, expected: &'static str) -> ReferenceError {
        ReferenceError::BadCell {
            file: self.table.file,
            line: self.line,
            column: k + 1,
            field,
            expected,
            found: self.cells[k].to_string(),
        }
    }

    /// The cell of column `name`, trimmed.
    ///
    /// # Errors
    /// [`ReferenceError::MissingColumn`].
    pub fn str(&self, name: &'static str) -> Result<&'a str, ReferenceError> {
        Ok(self.cells[self.table.column(name)?])
    }

    /// The cell of column `name` as a finite number.
    ///
    /// # Errors
    /// [`ReferenceError::MissingColumn`]; [`ReferenceError::BadCell`] if it is not a number or
    /// is NaN/infinite.
    pub fn f64(&self, name: &'static str) -> Result<f64, ReferenceError> {
        let k = self.table.column(name)?;
        match self.cells[k].parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.bad(k, name, "a finite number")),
        }
    }

    /// The cell of column `name` as an unsigned integer.
    ///
    /// # Errors
    /// [`ReferenceError::MissingColumn`]; [`ReferenceError::BadCell`].
    pub fn u32(&self, name: &'static str) -> Result<u32, ReferenceError> {
        let k = self.table.column(name)?;
        self.cells[k]
            .parse::<u32>()
            .map_err(|_| self.bad(k, name, "an unsigned integer"))
    }

    /// The cell of column `name` as `true` or `false`.
    ///
    /// # Errors
    /// [`ReferenceError::MissingColumn`]; [`ReferenceError::BadCell`].
    pub fn bool(&self, name: &'static str) -> Result<bool, ReferenceError> {
        let k = self.table.column(name)?;
        match self.cells[k] {
            "true" => Ok(true),
            "false" => Ok(false),
            _ => Err(self.bad(k, name, "true or false")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "source,page,altitude_ft,tas_kt,valid\n\
                       seed000,90,35000,509,true\n\
                       \n\
                       seed000,90,35000,447,false\n";

    #[test]
    fn reads_by_header_name_in_any_column_order() {
        let t = ReferenceTable::parse("t.csv", CSV).unwrap();
        assert_eq!(t.len(), 2);
        let rows: Vec<_> = t.rows().collect();
        assert_eq!(rows[0].f64("tas_kt").unwrap(), 509.0);
        assert_eq!(rows[1].f64("altitude_ft").unwrap(), 35_000.0);
        assert_eq!(rows[1].line(), 4, "blank line 3 skipped, numbering kept");
        assert!(rows[0].bool("valid").unwrap() && !rows[1].bool("valid").unwrap());
        assert_eq!(rows[0].str("source").unwrap(), "seed000");
        assert_eq!(rows[0].u32("page").unwrap(), 90);
    }

    #[test]
    fn bad_cell_names_file_line_column_and_field() {
        let t = ReferenceTable::parse("t.csv", "a_m,b_s\n1,2\n3,x4\n").unwrap();
        let e = t.rows().nth(1).unwrap().f64("b_s").unwrap_err();
        assert_eq!(
            e,
            ReferenceError::BadCell {
                file: "t.csv",
                line: 3,
                column: 2,
                field: "b_s",
                expected: "a finite number",
                found: "x4".into()
            }
        );
        // "NaN" parses as an f64 but is not a published value.
        let t = ReferenceTable::parse("t.csv", "a_m\nNaN\n").unwrap();
        assert!(matches!(
            t.rows().next().unwrap().f64("a_m"),
            Err(ReferenceError::BadCell {
                line: 2,
                column: 1,
                ..
            })
        ));
        let t = ReferenceTable::parse("t.csv", "ok\nyes\n").unwrap();
        assert!(t.rows().next().unwrap().bool("ok").is_err());
    }

    #[test]
    fn missing_column_short_row_quotes_and_empty_file() {
        let t = ReferenceTable::parse("t.csv", CSV).unwrap();
        assert!(matches!(
            t.rows().next().unwrap().f64("time_s"),
            Err(ReferenceError::MissingColumn {
                column: "time_s",
                ..
            })
        ));
        assert_eq!(
            ReferenceTable::parse("t.csv", "a,b\n1\n").unwrap_err(),
            ReferenceError::RowLength {
                file: "t.csv",
                line: 2,
                expected: 2,
                found: 1
            }
        );
        assert!(matches!(
            ReferenceTable::parse("t.csv", "a\n\"1\"\n"),
            Err(ReferenceError::BadCell {
                line: 2,
                column: 1,
                ..
            })
        ));
        assert_eq!(
            ReferenceTable::parse("t.csv", "").unwrap_err(),
            ReferenceError::Empty { file: "t.csv" }
        );
    }
}
