//! Tables I–IX of seed 001 as published (thesis §V; spec perf-tvc §11): nine points of the air
//! battle arena, both power settings, every quantity, Cases 1–3 and the optimum nozzle angle.
//!
//! The CSV `data/validation/seed001_tables_i_ix.csv` is embedded. Its `page` column is the line
//! of the table in the seed's text file (the OCR carries no page numbers); an empty case cell
//! is the thesis' "—" (not sustainable); `note` keeps the spec's reading of garbled cells.

use skyward_aircraft::PowerSetting;
use skyward_core::reference::{ReferenceRow, ReferenceTable};

use super::Seed001Error;

const FILE: &str = "seed001_tables_i_ix.csv";
const CSV: &str = include_str!("../../../../data/validation/seed001_tables_i_ix.csv");

/// A quantity of Tables I–IX.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// P_s at a load factor (1, 3, 5 or 9 g), ft/s.
    SpecificExcessPower(u8),
    /// Maximum sustained load factor.
    SustainedLoadFactor,
    /// Maximum sustained turn rate, deg/s.
    SustainedTurnRate,
    /// Military throttle, % of military thrust, for a 3 g sustained turn.
    ThrustRequired3g,
}

impl Quantity {
    /// Every quantity in table order.
    pub const ALL: [Quantity; 7] = [
        Quantity::SpecificExcessPower(1),
        Quantity::SpecificExcessPower(3),
        Quantity::SpecificExcessPower(5),
        Quantity::SpecificExcessPower(9),
        Quantity::SustainedLoadFactor,
        Quantity::SustainedTurnRate,
        Quantity::ThrustRequired3g,
    ];

    /// The key used in the CSV and in JSON (`ps_3g_fps`, `sustained_load_factor`, …).
    pub fn key(self) -> &'static str {
        match self {
            Quantity::SpecificExcessPower(1) => "ps_1g_fps",
            Quantity::SpecificExcessPower(3) => "ps_3g_fps",
            Quantity::SpecificExcessPower(5) => "ps_5g_fps",
            Quantity::SpecificExcessPower(_) => "ps_9g_fps",
            Quantity::SustainedLoadFactor => "sustained_load_factor",
            Quantity::SustainedTurnRate => "sustained_turn_rate_dps",
            Quantity::ThrustRequired3g => "thrust_required_pct_3g",
        }
    }

    /// The quantity of a key.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|q| q.key() == key)
    }

    /// Whether larger is better (all but the thrust required).
    pub fn larger_is_better(self) -> bool {
        self != Quantity::ThrustRequired3g
    }
}

/// One row of Tables I–IX: a quantity at a point and power, its three Cases.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedEntry {
    /// Table number in Roman numerals.
    pub table: String,
    /// Mach number.
    pub mach: f64,
    /// Pressure altitude, ft.
    pub altitude_ft: f64,
    /// Power setting.
    pub power: PowerSetting,
    /// The quantity.
    pub quantity: Quantity,
    /// Cases 1, 2, 3 (`None`: "—", not sustainable).
    pub cases: [Option<f64>; 3],
    /// Case 3's optimum nozzle angle, deg (`None`: not printed or illegible).
    pub nozzle_deg: Option<f64>,
    /// The spec's reading of a garbled cell.
    pub note: String,
}

fn optional(r: &ReferenceRow<'_, '_>, name: &'static str) -> Result<Option<f64>, Seed001Error> {
    if r.str(name)?.is_empty() {
        Ok(None)
    } else {
        Ok(Some(r.f64(name)?))
    }
}

/// Tables I–IX, every row (99 entries).
///
/// # Errors
/// [`Seed001Error::Reference`] for a malformed cell, [`Seed001Error::UnknownValue`] for an
/// unknown power or quantity name.
pub fn seed_tables() -> Result<Vec<SeedEntry>, Seed001Error> {
    let table = ReferenceTable::parse(FILE, CSV)?;
    table
        .rows()
        .map(|r| {
            let power = match r.str("power")? {
                "mil" => PowerSetting::Military,
                "max-ab" => PowerSetting::MaxAfterburner,
                other => {
                    return Err(Seed001Error::UnknownValue {
                        file: FILE,
                        line: r.line(),
                        field: "power",
                        found: other.to_string(),
                        expected: "mil or max-ab",
                    })
                }
            };
            let key = r.str("quantity")?;
            let quantity = Quantity::from_key(key).ok_or_else(|| Seed001Error::UnknownValue {
                file: FILE,
                line: r.line(),
                field: "quantity",
                found: key.to_string(),
                expected: "a quantity key (ps_1g_fps … thrust_required_pct_3g)",
            })?;
            Ok(SeedEntry {
                table: r.str("table")?.to_string(),
                mach: r.f64("mach")?,
                altitude_ft: r.f64("altitude_ft")?,
                power,
                quantity,
                cases: [
                    optional(&r, "case1")?,
                    optional(&r, "case2")?,
                    optional(&r, "case3")?,
                ],
                nozzle_deg: optional(&r, "nozzle_deg")?,
                note: r.str("note")?.to_string(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_of_tables_i_ix_is_read() {
        let t = seed_tables().unwrap();
        assert_eq!(t.len(), 99);
        // Table III, max A/B: the sustained load factor stops at 9.00 in Cases 2 and 3.
        let e = t
            .iter()
            .find(|e| {
                e.table == "III"
                    && e.power == PowerSetting::MaxAfterburner
                    && e.quantity == Quantity::SustainedLoadFactor
            })
            .unwrap();
        assert_eq!(e.cases, [Some(8.86), Some(9.0), Some(9.0)]);
        // Table IX military cannot sustain a turn: "—" in every Case.
        let e = t
            .iter()
            .find(|e| {
                e.table == "IX"
                    && e.power == PowerSetting::Military
                    && e.quantity == Quantity::SustainedLoadFactor
            })
            .unwrap();
        assert_eq!(e.cases, [None, None, None]);
    }
}
