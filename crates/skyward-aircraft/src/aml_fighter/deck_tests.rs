//! Tests of the legacy card-deck reader: a deck written from the bundled generic fighter in the
//! report's formats reads back to the same tables; FORTRAN number rules; errors with line.

use super::deck::{fortran_number, import, DeckErrorKind, DeckRole};
use super::*;
use skyward_data::load::parse_toml;

/// A value in a `width`-column field, with a punched decimal point (right-justified), as
/// many decimals as fit (trailing zeros dropped).
fn field(v: f64, width: usize, _decimals: usize) -> String {
    let mut d = 7;
    loop {
        let s = format!("{v:.d$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').to_string()
        } else {
            format!("{s}.")
        };
        let s = format!("{s:>width$}");
        if s.len() <= width {
            return s;
        }
        d -= 1;
    }
}

fn cards(values: &[f64], per_card: usize, width: usize, decimals: usize) -> Vec<String> {
    values
        .chunks(per_card)
        .map(|c| c.iter().map(|v| field(*v, width, decimals)).collect())
        .collect()
}

fn table(rows: &[Vec<f64>], per_card: usize, width: usize, decimals: usize) -> Vec<String> {
    rows.iter()
        .flat_map(|r| cards(r, per_card, width, decimals))
        .collect()
}

/// The deck of `f` in the layout of spec §7.1 under identification `label`.
fn aircraft_cards(f: &AmlFighterFile, label: &str) -> Vec<String> {
    let mut d = vec![format!("{label:<4}{:<4}", f.reference.id)];
    d.extend(cards(&[f.reference.wing_area_ft2], 10, 8, 7));
    d.push("LDFT".into());
    d.extend(table(&f.load_factor.max_g, 15, 5, 2));
    d.extend(table(&f.load_factor.sustained_g, 15, 5, 2));
    d.push("ENGN".into());
    for t in [&f.thrust.idle_lbf, &f.thrust.mil_lbf, &f.thrust.ab_lbf] {
        d.extend(table(t, 7, 10, 0));
    }
    d.push("ARDT".into());
    for t in [
        &f.aero.alpha_retracted_deg,
        &f.aero.alpha_extended_deg,
        &f.aero.cd_retracted,
        &f.aero.cd_extended,
    ] {
        d.extend(table(t, 10, 8, 7));
    }
    d.push("LMTS".into());
    d.extend(cards(&f.limits.cl_max, 15, 5, 2));
    d.extend(cards(&f.limits.mach_min, 15, 5, 2));
    d.extend(cards(&f.limits.mach_max, 15, 5, 2));
    d.extend(table(&f.limits.dive_recovery_deg, 15, 5, 2));
    d.push("SPBR".into());
    d.extend(cards(&f.speed_brake.cd_increment, 15, 5, 2));
    d
}

fn atmo_cards() -> Vec<String> {
    // Speed of sound with decimal points; density with implied decimals (F8.7: "0023769").
    let mut d = vec!["ATMO".to_string()];
    let cso: Vec<f64> = (0..121)
        .map(|i| 1116.45 - 0.0021 * 500.0 * i as f64)
        .collect();
    d.extend(cards(&cso, 10, 8, 7));
    let rho: Vec<String> = (0..121)
        .map(|i| format!("{:>8}", 23769 - 15 * i))
        .collect::<Vec<_>>()
        .chunks(10)
        .map(|c| c.concat())
        .collect();
    d.extend(rho);
    d
}

#[test]
fn fortran_fields_follow_the_implied_decimal_and_blank_rules() {
    assert_eq!(fortran_number("  733", 2), Some(7.33));
    assert_eq!(fortran_number(" 7.33", 2), Some(7.33));
    assert_eq!(fortran_number("     ", 2), Some(0.0));
    assert_eq!(fortran_number(" 0023769", 7), Some(0.0023769));
    // Blanks after the first digit read as zeros: "  12 " in F5.2 is 00120 → 1.20.
    assert_eq!(fortran_number("  12 ", 2), Some(1.2));
    assert_eq!(fortran_number("   -1301", 0), Some(-1301.0));
    assert_eq!(fortran_number(" 1.5E+03", 2), Some(1500.0));
    assert_eq!(fortran_number("  15E1", 2), Some(1.5));
    assert_eq!(fortran_number(" 1.2.3", 2), None);
    assert_eq!(fortran_number("  abc", 2), None);
}

#[test]
fn a_deck_written_from_the_generic_fighter_reads_back() {
    let f: AmlFighterFile = parse_toml(GENERIC_FIGHTER_TOML, GENERIC_FIGHTER_FILE).unwrap();
    let mut deck = atmo_cards();
    deck.extend(aircraft_cards(&f, "    "));
    deck.push("PRNT".into());
    let text = deck.join("\n");
    let imported = import(&text, "old.deck").unwrap();
    assert_eq!(imported.aircraft.len(), 1);
    assert_eq!(imported.atmosphere.speed_of_sound_ft_s.len(), 121);
    assert_eq!(imported.atmosphere.density_slug_ft3[0], 0.0023769);
    assert!((imported.atmosphere.speed_of_sound_ft_s[1] - 1115.4).abs() < 1e-9);
    let a = &imported.aircraft[0];
    assert_eq!(a.role, DeckRole::Both);
    assert_eq!(a.identifier, "GENF");
    assert_eq!(a.line, 28); // after ATMO + 13 + 13 cards
    let g = &a.file;
    // The tables come back as written (the bundled values fit the card formats exactly).
    assert_eq!(g.reference.wing_area_ft2, 500.0);
    assert_eq!(g.load_factor.max_g, f.load_factor.max_g);
    assert_eq!(g.load_factor.sustained_g, f.load_factor.sustained_g);
    assert_eq!(g.thrust.ab_lbf, f.thrust.ab_lbf);
    assert_eq!(g.thrust.idle_lbf, f.thrust.idle_lbf);
    assert_eq!(g.limits.cl_max, f.limits.cl_max);
    assert_eq!(g.limits.dive_recovery_deg, f.limits.dive_recovery_deg);
    assert_eq!(g.speed_brake.cd_increment, f.speed_brake.cd_increment);
    for (got, want) in g.aero.cd_retracted.iter().zip(&f.aero.cd_retracted) {
        for (x, y) in got.iter().zip(want) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
    }
    assert_eq!(g.grids, f.grids);
    // The TOML text parses back to the same file and builds.
    let toml = a.to_toml("old.deck");
    assert!(toml.starts_with("# AML fighter imported from the legacy card deck old.deck"));
    let back: AmlFighterFile = parse_toml(&toml, "imported.toml").unwrap();
    assert_eq!(&back, g);
    assert!(back.to_si().is_ok());
}

#[test]
fn two_data_sets_and_label_errors() {
    let f: AmlFighterFile = parse_toml(F4E_TOML, F4E_FILE).unwrap();
    let mut deck = atmo_cards();
    deck.extend(aircraft_cards(&f, "ATKR"));
    deck.extend(aircraft_cards(&f, "TRGT"));
    let imported = import(&deck.join("\n"), "two.deck").unwrap();
    let roles: Vec<_> = imported.aircraft.iter().map(|a| a.role).collect();
    assert_eq!(roles, [DeckRole::Attacker, DeckRole::Target]);
    // ATKR twice: legacy error exit 11, at the second label's line.
    let mut twice = atmo_cards();
    twice.extend(aircraft_cards(&f, "ATKR"));
    let second_line = twice.len() + 1;
    twice.extend(aircraft_cards(&f, "ATKR"));
    let e = import(&twice.join("\n"), "twice.deck").unwrap_err();
    assert_eq!(e.line, second_line);
    assert!(
        matches!(
            e.kind,
            DeckErrorKind::SameLabel {
                expected: "TRGT",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn errors_name_the_line_the_code_word_and_the_column() {
    let f: AmlFighterFile = parse_toml(GENERIC_FIGHTER_TOML, GENERIC_FIGHTER_FILE).unwrap();
    let mut deck = atmo_cards();
    deck.extend(aircraft_cards(&f, "    "));
    // No ATMO: exit 5 at line 1.
    let e = import(&deck[1..].join("\n"), "d").unwrap_err();
    assert_eq!(e.line, 1);
    assert!(matches!(
        e.kind,
        DeckErrorKind::MissingCode {
            expected: "ATMO",
            exit: 5,
            ..
        }
    ));
    // LDFT misspelt: exit 6 at its line.
    let at = deck.iter().position(|c| c == "LDFT").unwrap();
    let mut bad = deck.clone();
    bad[at] = "LDFX".into();
    let e = import(&bad.join("\n"), "d").unwrap_err();
    assert_eq!(e.line, at + 1);
    assert!(matches!(
        e.kind,
        DeckErrorKind::MissingCode {
            expected: "LDFT",
            exit: 6,
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        format!("d:{}: expected the code word LDFT in columns 1-4, found \"LDFX\" (legacy error exit 6)", at + 1)
    );
    // A letter in the third F5.2 field of the first F4VG card: column 11.
    let mut bad = deck.clone();
    let card = &mut bad[at + 1];
    card.replace_range(10..15, "  x.1");
    let e = import(&bad.join("\n"), "d").unwrap_err();
    assert_eq!(e.line, at + 2);
    assert!(
        matches!(
            e.kind,
            DeckErrorKind::BadNumber {
                column: 11,
                table: "F4VG",
                ..
            }
        ),
        "{e}"
    );
    // Truncated deck.
    let e = import(&deck[..at + 3].join("\n"), "d").unwrap_err();
    assert!(
        matches!(e.kind, DeckErrorKind::UnexpectedEnd { table: "F4VG" }),
        "{e}"
    );
    assert_eq!(e.line, at + 4);
    // Data that fail validation (negative wing area) are refused with the problem named.
    let wing = deck.iter().position(|c| c.starts_with("    GENF")).unwrap() + 1;
    let mut bad = deck.clone();
    bad[wing] = "  -500.0".into();
    let e = import(&bad.join("\n"), "d").unwrap_err();
    assert!(e.to_string().contains("reference.wing_area_ft2"), "{e}");
}
