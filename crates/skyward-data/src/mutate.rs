//! Deterministic mutations of a data file's text, for the fuzz tests of every loader
//! (feature `mutate`): deleted, duplicated and swapped lines, extreme numbers, wrong types and
//! junk bytes, drawn from a seeded ChaCha8 stream so a failing case replays from its seed.
//!
//! ```
//! use skyward_data::mutate::{mutate, Mutation};
//! let text = "a = 1.0\nb = 2.0\n";
//! let (out, what) = mutate(text, 7);
//! assert_eq!(mutate(text, 7), (out.clone(), what.clone())); // same seed, same case
//! assert!(matches!(what, Mutation::DeleteLine(_) | Mutation::DuplicateLine(_)
//!     | Mutation::SwapLines(..) | Mutation::ExtremeNumber(..) | Mutation::WrongType(..)
//!     | Mutation::JunkBytes(_) | Mutation::DropKey(_)));
//! ```

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What one mutation did (line numbers 1-based, as in messages).
#[derive(Debug, Clone, PartialEq)]
pub enum Mutation {
    /// Removed this line.
    DeleteLine(usize),
    /// Repeated this line right after itself.
    DuplicateLine(usize),
    /// Exchanged these two lines.
    SwapLines(usize, usize),
    /// Replaced a number on this line with this text (`1e308`, `-0.0`, `nan`, …).
    ExtremeNumber(usize, String),
    /// Replaced a value on this line with a value of another type.
    WrongType(usize, String),
    /// Inserted bytes that are not TOML at this byte offset.
    JunkBytes(usize),
    /// Removed the key of this line, leaving its value dangling.
    DropKey(usize),
}

/// Numbers a mutation writes in place of a number: the edges of f64, signed zero, special
/// values TOML allows, and typos by a factor of ten.
const EXTREMES: &[&str] = &[
    "1e308",
    "-1e308",
    "1e-308",
    "0.0",
    "-0.0",
    "nan",
    "inf",
    "-inf",
    "1e15",
    "-1",
    "30",
    "-300",
    "2",
    "1e5",
    "0.0001",
    "99999999999",
];

/// Values of other types than the one expected.
const WRONG_TYPES: &[&str] = &[
    "\"text\"",
    "true",
    "[1.0, 2.0]",
    "{ x = 1 }",
    "[]",
    "1979-05-27",
    "\"\"",
];

/// Junk that is not TOML (control bytes, an unclosed string, a lone bracket, invalid escapes).
const JUNK: &[&str] = &[
    "\u{0}",
    "\"unclosed",
    "[",
    "]]",
    "= =",
    "\\u{ffff}",
    "\u{feff}",
    "\r",
];

/// One mutation of `text`, chosen by `seed`; returns the new text and what changed.
pub fn mutate(text: &str, seed: u64) -> (String, Mutation) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut lines: Vec<&str> = text.lines().collect();
    if lines.is_empty() {
        lines.push("");
    }
    let n = lines.len();
    // Lines with a `key = value` pair (most mutations aim at values).
    let valued: Vec<usize> = (0..n)
        .filter(|&i| {
            let l = lines[i].trim_start();
            !l.starts_with('#') && !l.starts_with('[') && l.contains('=')
        })
        .collect();
    let pick_valued = |rng: &mut ChaCha8Rng| {
        if valued.is_empty() {
            rng.random_range(0..n)
        } else {
            valued[rng.random_range(0..valued.len())]
        }
    };
    let join = |v: &[String]| {
        let mut s = v.join("\n");
        s.push('\n');
        s
    };
    let owned = |v: &[&str]| v.iter().map(|s| (*s).to_owned()).collect::<Vec<String>>();
    match rng.random_range(0..7) {
        0 => {
            let i = rng.random_range(0..n);
            let mut v = owned(&lines);
            v.remove(i);
            (join(&v), Mutation::DeleteLine(i + 1))
        }
        1 => {
            let i = rng.random_range(0..n);
            let mut v = owned(&lines);
            v.insert(i, lines[i].to_owned());
            (join(&v), Mutation::DuplicateLine(i + 1))
        }
        2 => {
            let (i, j) = (rng.random_range(0..n), rng.random_range(0..n));
            let mut v = owned(&lines);
            v.swap(i, j);
            (join(&v), Mutation::SwapLines(i + 1, j + 1))
        }
        3 | 4 => {
            let i = pick_valued(&mut rng);
            let table = if rng.random_range(0..2) == 0 {
                EXTREMES
            } else {
                WRONG_TYPES
            };
            let with = table[rng.random_range(0..table.len())].to_owned();
            let mut v = owned(&lines);
            v[i] = replace_value(lines[i], &with);
            let m = if std::ptr::eq(table, EXTREMES) {
                Mutation::ExtremeNumber(i + 1, with)
            } else {
                Mutation::WrongType(i + 1, with)
            };
            (join(&v), m)
        }
        5 => {
            let mut at = rng.random_range(0..=text.len());
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            let junk = JUNK[rng.random_range(0..JUNK.len())];
            let out = format!("{}{junk}{}", &text[..at], &text[at..]);
            (out, Mutation::JunkBytes(at))
        }
        _ => {
            let i = pick_valued(&mut rng);
            let mut v = owned(&lines);
            if let Some((_, value)) = lines[i].split_once('=') {
                v[i] = format!("={value}");
            }
            (join(&v), Mutation::DropKey(i + 1))
        }
    }
}

/// `line` with the value after its first `=` replaced by `with` (the comment dropped); a line
/// without `=` is returned as `with`.
fn replace_value(line: &str, with: &str) -> String {
    match line.split_once('=') {
        Some((key, _)) => format!("{key}= {with}"),
        None => with.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_of_mutation_appears_and_replays() {
        let text = "# c\n[t]\na = 1.0\nb = \"x\"\n";
        let mut kinds = std::collections::HashSet::new();
        for seed in 0..200 {
            let (out, m) = mutate(text, seed);
            assert_eq!(mutate(text, seed), (out, m.clone()));
            kinds.insert(std::mem::discriminant(&m));
        }
        assert_eq!(kinds.len(), 7);
        assert_eq!(replace_value("a = 1.0  # c", "1e308"), "a = 1e308");
    }
}
