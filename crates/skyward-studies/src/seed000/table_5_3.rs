//! Table 5-3 of seed 000 (experimental results) with the initial conditions of each test.
//!
//! Seed 000 Chapter V, Table 5-3 (thesis p. 97); spec nav4d-707 §10.7, Appendix B.3. The CSV
//! `data/validation/seed000_table_5_3.csv` is embedded; times are on the simulation clock in s
//! (the "min+s" text is kept beside them). Initial speeds are the listing IC words (IC 1: 804 ft/s
//! at 35,000 ft; IC 2: 835 ft/s at 25,000 ft); the distance is the table's initial distance.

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

/// Parses the embedded Table 5-3 CSV.
pub fn table_5_3() -> Result<Vec<Table53Row>, NavError> {
    let mut lines = CSV.lines().enumerate();
    let header: Vec<&str> = lines
        .next()
        .map(|(_, l)| l.split(',').collect())
        .unwrap_or_default();
    let col = |name: &'static str| -> Result<usize, NavError> {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or(NavError::TableParse {
                file: FILE,
                line: 1,
                column: 0,
                field: name,
                expected: "column present in header",
                found: header.join(","),
            })
    };
    let c = [
        col("test")?,
        col("initial_condition")?,
        col("initial_altitude_ft")?,
        col("initial_tas_ft_s")?,
        col("distance_nmi")?,
        col("thesis_epta_s")?,
        col("thesis_lpta_s")?,
        col("ata_s")?,
        col("thesis_arrival_error_s")?,
        col("thesis_airspeed_error_kt")?,
        col("valid")?,
    ];
    let names = [
        "test",
        "initial_condition",
        "initial_altitude_ft",
        "initial_tas_ft_s",
        "distance_nmi",
        "thesis_epta_s",
        "thesis_lpta_s",
        "ata_s",
        "thesis_arrival_error_s",
        "thesis_airspeed_error_kt",
        "valid",
    ];
    let mut rows = Vec::new();
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        let cell = |k: usize| -> Result<&str, NavError> {
            cells
                .get(c[k])
                .copied()
                .ok_or_else(|| NavError::TableParse {
                    file: FILE,
                    line: i + 1,
                    column: c[k] + 1,
                    field: names[k],
                    expected: "a value",
                    found: String::new(),
                })
        };
        let num = |k: usize| -> Result<f64, NavError> {
            let s = cell(k)?;
            s.trim().parse::<f64>().map_err(|_| NavError::TableParse {
                file: FILE,
                line: i + 1,
                column: c[k] + 1,
                field: names[k],
                expected: "a number",
                found: s.to_string(),
            })
        };
        let valid = match cell(10)?.trim() {
            "true" => true,
            "false" => false,
            other => {
                return Err(NavError::TableParse {
                    file: FILE,
                    line: i + 1,
                    column: c[10] + 1,
                    field: "valid",
                    expected: "true or false",
                    found: other.to_string(),
                })
            }
        };
        rows.push(Table53Row {
            test: cell(0)?.trim().to_string(),
            initial_condition: num(1)? as u32,
            initial_altitude_ft: num(2)?,
            initial_tas_ft_s: num(3)?,
            distance_nmi: num(4)?,
            thesis_epta_s: num(5)?,
            thesis_lpta_s: num(6)?,
            ata_s: num(7)?,
            thesis_arrival_error_s: num(8)?,
            thesis_airspeed_error_kt: num(9)?,
            valid,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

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
