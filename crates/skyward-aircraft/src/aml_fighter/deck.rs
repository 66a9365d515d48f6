//! Reader of the report's legacy card deck (spec aml-combat §7.1, §3.2): converts the ATMO
//! block and one or two 156-card aircraft blocks into [`AmlFighterFile`]s (and TOML text).
//!
//! Card layout (80 columns; a code word in columns 1–4 starts each group):
//!
//! ```text
//! ATMO   c_s [ft/s] 121 values (13 × 10F8.7), density [slug/ft³] 121 values (13 × 10F8.7)
//! ATKR|TRGT|blank + 4-char identifier (2A4); blank = one data set for both aircraft
//!        wing area SURF (1 × 10F8.7)
//! LDFT   F4VG, F4SG: 5 altitudes × 12 Mach, one card per altitude (15F5.2)
//! ENGN   TIDLE, TMIL, TAB: 7 altitudes × 14 Mach, two cards per altitude (7F10.0)
//! ARDT   F4ALP, F5ALP, F4CDR, F5CDR: 21 C_L × 10 Mach, one card per C_L (10F8.7)
//! LMTS   CLMAX (14, 15F5.2), F4MMI (13), F4MMA (13), RECANG 10 altitudes × 12 Mach (15F5.2)
//! SPBR   SBCDR (14, 15F5.2)
//! ```
//!
//! FORTRAN input rules (`[GENERAL KNOWLEDGE]`, spec §7.1): `nFw.d` is n fields of w columns; a
//! field without a punched decimal point has d implied decimals; blanks read as zero (after the
//! leading blanks: `"  12    "` in F8.7 is 0.1200000); an all-blank field is 0.
//!
//! The deck does not hold what the 1975 code kept in DATA statements or routines: rate limits,
//! weapon envelopes, SBDEF lines, the slat schedule, a reference weight. The importer fills
//! them with the spec's values (rates 90/25/15 °/s, the §4.6 placeholder weapons, the seed's
//! SBDEF lines, no slats, 40,870 lb) and says so in the TOML header. Cards after the aircraft
//! blocks (PRNT, the engagements) are not read.

use super::file::{
    AeroTables, AmlFighterFile, AmlReference, BoundaryLine, Grids, LimitTables, LoadFactorTables,
    RateFilter, RatesSection, SlatSection, SpeedBrakeSection, ThrustTables, WeaponSection,
    MODEL_FORM,
};
use crate::schema::AircraftId;
use skyward_core::table::OutOfRange;

/// Which aircraft a deck data set describes (the identification card's label).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeckRole {
    /// `ATKR`: the attacker's data.
    Attacker,
    /// `TRGT`: the target's data.
    Target,
    /// Four blanks: one set for both aircraft (LRD = 1).
    Both,
}

/// One aircraft data set of a deck.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedAircraft {
    /// Label of its identification card.
    pub role: DeckRole,
    /// The 4-character identifier (e.g. `F-4E`).
    pub identifier: String,
    /// The data in the TOML form (validated).
    pub file: AmlFighterFile,
    /// 1-based line of its identification card in the deck.
    pub line: usize,
}

impl ImportedAircraft {
    /// The data as TOML text, with a header naming the deck and the values it lacked.
    pub fn to_toml(&self, deck_file: &str) -> String {
        let header = format!(
            "AML fighter imported from the legacy card deck {deck_file} (line {}, label {:?}, id \"{}\")\n\
             by `skyward combat import-deck` (spec aml-combat §7.1). The deck holds the tables only:\n\
             rate limits (spec §4.5 sample values), weapon envelopes (spec §4.6 placeholders), the SBDEF\n\
             lines (the seed's, §4.18), the slat schedule (none) and the reference weight (the sample's\n\
             40,870 lb) are Skyward defaults: edit them for the aircraft.",
            self.line, self.role, self.identifier
        );
        self.file.to_toml(&header)
    }
}

/// The ATMO block: speed of sound and density every 500 ft from 0 to 60,000 ft.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckAtmosphere {
    /// Speed of sound, ft/s, 121 values.
    pub speed_of_sound_ft_s: Vec<f64>,
    /// Density, slug/ft³, 121 values.
    pub density_slug_ft3: Vec<f64>,
}

/// Everything read from a deck.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckImport {
    /// The atmosphere table.
    pub atmosphere: DeckAtmosphere,
    /// One (label blank) or two (ATKR and TRGT) aircraft.
    pub aircraft: Vec<ImportedAircraft>,
}

/// What is wrong with a deck, with the legacy error exit where the report defines one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeckErrorKind {
    /// A group's code word is missing (legacy exits 5–10).
    #[error("expected the code word {expected} in columns 1-4, found \"{found}\" (legacy error exit {exit})")]
    MissingCode {
        /// The code word expected.
        expected: &'static str,
        /// Columns 1–4 as found.
        found: String,
        /// Legacy error exit number.
        exit: u8,
    },
    /// The second data set repeats the first one's label (legacy exit 11).
    #[error("the second aircraft data set must be labelled {expected}, found \"{found}\" (legacy error exit 11)")]
    SameLabel {
        /// The label expected.
        expected: &'static str,
        /// The label found.
        found: String,
    },
    /// The identification card's label is not ATKR, TRGT or blank.
    #[error("expected an identification card labelled ATKR, TRGT or blank, found \"{found}\"")]
    BadLabel {
        /// Columns 1–4 as found.
        found: String,
    },
    /// A numeric field that is not a FORTRAN number.
    #[error(
        "column {column}: field \"{text}\" of {table} is not a number (format F{width}.{decimals})"
    )]
    BadNumber {
        /// 1-based first column of the field.
        column: usize,
        /// The field's text.
        text: String,
        /// The table being read (FORTRAN name).
        table: &'static str,
        /// Field width.
        width: usize,
        /// Implied decimals.
        decimals: usize,
    },
    /// The deck ends inside a group.
    #[error("the deck ends while reading {table} (more cards expected)")]
    UnexpectedEnd {
        /// The table being read.
        table: &'static str,
    },
    /// A card with characters outside ASCII.
    #[error("a card holds a non-ASCII character (cards are 80 ASCII columns)")]
    NotAscii,
    /// The imported data fail the TOML form's validation.
    #[error("the imported data are not valid: {report}")]
    Invalid {
        /// Every problem found.
        report: String,
    },
}

/// A deck error at a line of the deck file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {kind}")]
pub struct DeckError {
    /// The deck's file name as given.
    pub file: String,
    /// 1-based line (card) number; the last line + 1 at an unexpected end.
    pub line: usize,
    /// What is wrong.
    pub kind: DeckErrorKind,
}

/// The legacy grids (spec §7.1).
const LF_ALT_FT: [f64; 5] = [0.0, 15_000.0, 30_000.0, 45_000.0, 55_000.0];
const LF_MACH: [f64; 12] = [0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 1.8, 2.0, 2.2, 2.4];
const THRUST_ALT_FT: [f64; 7] = [0.0, 10e3, 20e3, 30e3, 40e3, 50e3, 60e3];
const THRUST_MACH: [f64; 14] = [
    0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4,
];
const AERO_MACH: [f64; 10] = [0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 1.8, 2.0];

/// A FORTRAN `Fw.d` field: blank → 0; a punched decimal point (or exponent) wins; otherwise
/// d implied decimals; blanks after the first non-blank read as zeros. `None` if not a number.
pub fn fortran_number(field: &str, decimals: usize) -> Option<f64> {
    let trimmed = field.trim_start();
    if trimmed.trim().is_empty() {
        return Some(0.0);
    }
    let digits: String = trimmed
        .chars()
        .map(|c| if c == ' ' { '0' } else { c })
        .collect();
    let has_point = digits.contains('.');
    let has_exp = digits.contains(['E', 'e', 'D', 'd']);
    if has_point || has_exp {
        let mut text = digits.replace(['D', 'd'], "E");
        if !has_point {
            // Implied decimals apply to the mantissa: 12E2 in F5.2 is 0.12E2.
            let at = text.find('E').unwrap_or(text.len());
            let (mantissa, exponent) = text.split_at(at);
            let v: f64 = mantissa.parse().ok()?;
            let e: i32 = exponent.get(1..).unwrap_or("0").parse().ok()?;
            return Some(v / 10f64.powi(decimals as i32) * 10f64.powi(e));
        }
        // Trailing zeros from blanks after an exponent would change it: drop them.
        if let Some(at) = text.find('E') {
            let exp = text[at + 1..].trim_end_matches('0');
            let exp = if exp.is_empty() || exp == "+" || exp == "-" {
                "0".to_string()
            } else {
                exp.to_string()
            };
            text = format!("{}E{}", &text[..at], exp);
        }
        return text.parse().ok();
    }
    let v: i64 = digits.parse().ok()?;
    Some(v as f64 / 10f64.powi(decimals as i32))
}

/// Reading position in the deck: the cards as 80-column strings and the next card index.
struct Cards<'a> {
    lines: Vec<&'a str>,
    next: usize,
    file: &'a str,
}

impl<'a> Cards<'a> {
    fn error(&self, line: usize, kind: DeckErrorKind) -> DeckError {
        DeckError {
            file: self.file.to_owned(),
            line,
            kind,
        }
    }

    fn card(&mut self, table: &'static str) -> Result<(usize, String), DeckError> {
        let Some(text) = self.lines.get(self.next) else {
            return Err(self.error(self.lines.len() + 1, DeckErrorKind::UnexpectedEnd { table }));
        };
        self.next += 1;
        if !text.is_ascii() {
            return Err(self.error(self.next, DeckErrorKind::NotAscii));
        }
        Ok((self.next, format!("{text:<80}")))
    }

    fn peek_code(&self) -> Option<String> {
        self.lines
            .get(self.next)
            .map(|l| format!("{l:<4}")[..4].to_string())
    }

    fn code(&mut self, expected: &'static str, exit: u8) -> Result<(), DeckError> {
        let (line, card) = self.card(expected)?;
        let found = &card[..4];
        if found != expected {
            return Err(self.error(
                line,
                DeckErrorKind::MissingCode {
                    expected,
                    found: found.trim_end().to_string(),
                    exit,
                },
            ));
        }
        Ok(())
    }

    /// Read `count` values with `per_card` fields of `width` columns and `decimals` implied
    /// decimals per card, continuing on the next card as a FORTRAN READ does.
    fn values(
        &mut self,
        table: &'static str,
        count: usize,
        per_card: usize,
        width: usize,
        decimals: usize,
    ) -> Result<Vec<f64>, DeckError> {
        let mut out = Vec::with_capacity(count);
        while out.len() < count {
            let (line, card) = self.card(table)?;
            for k in 0..per_card.min(count - out.len()) {
                let field = &card[k * width..(k + 1) * width];
                let v = fortran_number(field, decimals).ok_or_else(|| {
                    self.error(
                        line,
                        DeckErrorKind::BadNumber {
                            column: k * width + 1,
                            text: field.trim().to_string(),
                            table,
                            width,
                            decimals,
                        },
                    )
                })?;
                out.push(v);
            }
        }
        Ok(out)
    }

    /// `rows` rows of `cols` values, each row starting on a new card.
    #[allow(clippy::too_many_arguments)]
    fn table(
        &mut self,
        table: &'static str,
        rows: usize,
        cols: usize,
        per_card: usize,
        width: usize,
        decimals: usize,
    ) -> Result<Vec<Vec<f64>>, DeckError> {
        (0..rows)
            .map(|_| self.values(table, cols, per_card, width, decimals))
            .collect()
    }
}

/// Import a legacy AML card deck (spec §7.1): the ATMO block and one or two aircraft data sets,
/// each converted to the TOML form and validated. `file_name` names the deck in errors.
///
/// # Errors
/// [`DeckError`] with the deck's line: a missing code word (legacy exits 5–10), a repeated
/// label (exit 11), a field that is not a number (with its column), a deck that ends early,
/// or imported data that fail validation.
pub fn import(text: &str, file_name: &str) -> Result<DeckImport, DeckError> {
    let mut cards = Cards {
        lines: text.lines().collect(),
        next: 0,
        file: file_name,
    };
    cards.code("ATMO", 5)?;
    let atmosphere = DeckAtmosphere {
        speed_of_sound_ft_s: cards.values("CSO", 121, 10, 8, 7)?,
        density_slug_ft3: cards.values("RHO", 121, 10, 8, 7)?,
    };
    let mut aircraft = Vec::new();
    let first = read_aircraft(&mut cards, file_name)?;
    let first_role = first.role;
    aircraft.push(first);
    if first_role != DeckRole::Both {
        let expected = if first_role == DeckRole::Attacker {
            "TRGT"
        } else {
            "ATKR"
        };
        if let Some(code) = cards.peek_code() {
            if code == "ATKR" || code == "TRGT" {
                if code != expected {
                    return Err(cards.error(
                        cards.next + 1,
                        DeckErrorKind::SameLabel {
                            expected,
                            found: code,
                        },
                    ));
                }
                aircraft.push(read_aircraft(&mut cards, file_name)?);
            }
        }
    }
    Ok(DeckImport {
        atmosphere,
        aircraft,
    })
}

fn read_aircraft(cards: &mut Cards<'_>, file_name: &str) -> Result<ImportedAircraft, DeckError> {
    let (line, id_card) = cards.card("identification card")?;
    let role = match &id_card[..4] {
        "ATKR" => DeckRole::Attacker,
        "TRGT" => DeckRole::Target,
        "    " => DeckRole::Both,
        other => {
            return Err(cards.error(
                line,
                DeckErrorKind::BadLabel {
                    found: other.trim_end().to_string(),
                },
            ))
        }
    };
    let identifier = id_card[4..8].trim().to_string();
    let surf = cards.values("SURF", 1, 10, 8, 7)?[0];
    cards.code("LDFT", 6)?;
    let max_g = cards.table("F4VG", 5, 12, 15, 5, 2)?;
    let sustained_g = cards.table("F4SG", 5, 12, 15, 5, 2)?;
    cards.code("ENGN", 7)?;
    let idle = cards.table("TIDLE", 7, 14, 7, 10, 0)?;
    let mil = cards.table("TMIL", 7, 14, 7, 10, 0)?;
    let ab = cards.table("TAB", 7, 14, 7, 10, 0)?;
    cards.code("ARDT", 8)?;
    let f4alp = cards.table("F4ALP", 21, 10, 10, 8, 7)?;
    let f5alp = cards.table("F5ALP", 21, 10, 10, 8, 7)?;
    let f4cdr = cards.table("F4CDR", 21, 10, 10, 8, 7)?;
    let f5cdr = cards.table("F5CDR", 21, 10, 10, 8, 7)?;
    cards.code("LMTS", 9)?;
    let cl_max = cards.values("CLMAX", 14, 15, 5, 2)?;
    let mach_min = cards.values("F4MMI", 13, 15, 5, 2)?;
    let mach_max = cards.values("F4MMA", 13, 15, 5, 2)?;
    let recang = cards.table("RECANG", 10, 12, 15, 5, 2)?;
    cards.code("SPBR", 10)?;
    let sbcdr = cards.values("SBCDR", 14, 15, 5, 2)?;
    let end_line = cards.next;

    let name = if identifier.is_empty() {
        "AML fighter (imported deck)".to_string()
    } else {
        format!("{identifier} (imported deck)")
    };
    let file = AmlFighterFile {
        aircraft: AircraftId {
            name,
            model: MODEL_FORM.to_string(),
            description: Some(format!(
                "Imported from the legacy AML card deck {file_name}, lines {line}-{end_line}"
            )),
        },
        reference: AmlReference {
            id: if identifier.is_empty() {
                "AML".to_string()
            } else {
                identifier.clone()
            },
            wing_area_ft2: surf,
            engine_count: 2,
            weight_lb: 40_870.0,
        },
        grids: Grids {
            lf_alt_ft: LF_ALT_FT.to_vec(),
            lf_mach: LF_MACH.to_vec(),
            thrust_alt_ft: THRUST_ALT_FT.to_vec(),
            thrust_mach: THRUST_MACH.to_vec(),
            aero_cl: (0..21).map(|i| f64::from(i) / 10.0).collect(),
            aero_mach: AERO_MACH.to_vec(),
            limit_alt_ft: (0..13).map(|i| f64::from(i) * 5000.0).collect(),
            recovery_alt_ft: (0..10).map(|i| f64::from(i) * 5000.0).collect(),
            out_of_range: OutOfRange::Error,
        },
        load_factor: LoadFactorTables { max_g, sustained_g },
        thrust: ThrustTables {
            idle_lbf: idle,
            mil_lbf: mil,
            ab_lbf: ab,
        },
        aero: AeroTables {
            alpha_retracted_deg: f4alp,
            alpha_extended_deg: f5alp,
            cd_retracted: f4cdr,
            cd_extended: f5cdr,
        },
        limits: LimitTables {
            cl_max,
            mach_min,
            mach_max,
            dive_recovery_deg: recang,
        },
        speed_brake: SpeedBrakeSection {
            cd_increment: sbcdr,
            m0: BoundaryLine {
                m30: 1.95,
                slope_hi_per_ft: 4.00e-5,
                slope_lo_per_ft: 1.70e-5,
            },
            mm: BoundaryLine {
                m30: 1.18,
                slope_hi_per_ft: 4.35e-5,
                slope_lo_per_ft: 1.60e-5,
            },
            mc: BoundaryLine {
                m30: 1.27,
                slope_hi_per_ft: 4.25e-5,
                slope_lo_per_ft: 1.30e-5,
            },
            fraction_at_mc: 0.5,
        },
        slats: SlatSection {
            full_boundary: vec![[0.0, 0.0], [60_000.0, 0.0]],
            zero_boundary: vec![[0.0, 0.0], [60_000.0, 0.0]],
        },
        rates: RatesSection {
            p_max_deg_s: 90.0,
            q_max_deg_s: 25.0,
            r_max_deg_s: 15.0,
            rate_filter: RateFilter::Clamp,
            tau_s: 0.1,
        },
        weapon: vec![
            weapon("W1", 500.0, 3000.0, 20.0, 180.0),
            weapon("W2", 3000.0, 9000.0, 15.0, 30.0),
            weapon("W3", 6000.0, 12000.0, 10.0, 45.0),
        ],
    };
    let mut report = skyward_data::ValidationReport::new();
    skyward_data::Validate::validate(&file, &mut report);
    if !report.is_empty() {
        return Err(cards.error(
            line,
            DeckErrorKind::Invalid {
                report: report.to_string().replace('\n', "; "),
            },
        ));
    }
    Ok(ImportedAircraft {
        role,
        identifier,
        file,
        line,
    })
}

fn weapon(name: &str, rmin: f64, rmax: f64, dev: f64, ao: f64) -> WeaponSection {
    WeaponSection {
        name: name.to_string(),
        range_min_ft: rmin,
        range_max_ft: rmax,
        dev_max_deg: dev,
        ao_max_deg: ao,
    }
}
