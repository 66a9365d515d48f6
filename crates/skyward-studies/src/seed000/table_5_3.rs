//! Table 5-3 of seed 000 (experimental results) with the initial conditions of each test.
//!
//! Seed 000 Chapter V, Table 5-3 (thesis p. 97); spec nav4d-707 §10.7, Appendix B.3. The CSV
//! `data/validation/seed000_table_5_3.csv` is embedded; times are on the simulation clock in s
//! (the "min+s" text is kept beside them). Initial speeds are the listing IC words (IC 1: 804 ft/s
//! at 35,000 ft; IC 2: 835 ft/s at 25,000 ft); the distance is the table's initial distance.

use skyward_core::reference::ReferenceTable;
use skyward_nav4d::error::NavError;

const FILE: &str = "seed000_table_5_3.csv";
const CSV: &str = include_str!("../../../../data/validation/seed000_table_5_3.csv");

/// One row of Table 5-3 (imperial, as published).
#[derive(Debug, Clone, PartialEq)]
pub struct Table53Row {
    /// Test name (pilot digit + letter), e.g. `1B`.
    pub test: String,
    /// Listing initial condition number (1 or 2).
    pub initial_condition: u32,
    /// Initial (cruise) altitude, ft.
    pub initial_altitude_ft: f64,
    /// Initial TAS, ft/s.
    pub initial_tas_ft_s: f64,
    /// Initial distance to the fix, nmi.
    pub distance_nmi: f64,
    /// Thesis EPTA, s.
    pub thesis_epta_s: f64,
    /// Thesis LPTA, s.
    pub thesis_lpta_s: f64,
    /// Assigned time of arrival, s.
    pub ata_s: f64,
    /// Thesis arrival-time error, s (+ late).
    pub thesis_arrival_error_s: f64,
    /// Thesis airspeed error, kt.
    pub thesis_airspeed_error_kt: f64,
    /// `false` for test 1C (invalid in the thesis).
    pub valid: bool,
}

/// Parses the embedded Table 5-3 CSV by column name ([`skyward_core::reference`]).
///
/// # Errors
/// [`NavError::Reference`] naming file, line and column of a missing column or bad cell.
pub fn table_5_3() -> Result<Vec<Table53Row>, NavError> {
    parse(CSV)
}

/// Parses `text` as the Table 5-3 file.
fn parse(text: &str) -> Result<Vec<Table53Row>, NavError> {
    let table = ReferenceTable::parse(FILE, text)?;
    table
        .rows()
        .map(|r| {
            Ok(Table53Row {
                test: r.str("test")?.to_string(),
                initial_condition: r.u32("initial_condition")?,
                initial_altitude_ft: r.f64("initial_altitude_ft")?,
                initial_tas_ft_s: r.f64("initial_tas_ft_s")?,
                distance_nmi: r.f64("distance_nmi")?,
                thesis_epta_s: r.f64("thesis_epta_s")?,
                thesis_lpta_s: r.f64("thesis_lpta_s")?,
                ata_s: r.f64("ata_s")?,
                thesis_arrival_error_s: r.f64("thesis_arrival_error_s")?,
                thesis_airspeed_error_kt: r.f64("thesis_airspeed_error_kt")?,
                valid: r.bool("valid")?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_cell_is_an_error_naming_file_line_and_column() {
        // Test 1B (line 3) with its EPTA typed as "76l".
        let bad = CSV.replacen(",761,", ",76l,", 1);
        let e = parse(&bad).unwrap_err();
        let NavError::Reference(ref r) = e else {
            panic!("{e}")
        };
        let skyward_core::ReferenceError::BadCell {
            file,
            line,
            column,
            field,
            ..
        } = **r
        else {
            panic!("{e}")
        };
        assert_eq!((file, line, column, field), (FILE, 3, 12, "thesis_epta_s"));
        assert!(
            e.to_string()
                .starts_with("seed000_table_5_3.csv:3:12: thesis_epta_s"),
            "{e}"
        );
    }

    #[test]
    fn fifteen_tests_and_headline_mean() {
        let rows = table_5_3().unwrap();
        assert_eq!(rows.len(), 15);
        let valid: Vec<_> = rows.iter().filter(|r| r.valid).collect();
        assert_eq!(valid.len(), 14);
        // Spec §10.8: sum 266 s, mean +19 s over the 14 valid tests.
        let sum: f64 = valid.iter().map(|r| r.thesis_arrival_error_s).sum();
        assert_eq!(sum, 266.0);
        let b = rows.iter().find(|r| r.test == "1B").unwrap();
        assert_eq!(
            (b.thesis_epta_s, b.thesis_lpta_s, b.ata_s),
            (761.0, 1264.0, 1080.0)
        );
    }
}
