//! Numbers in messages: short, exact enough to recognise what the user typed, never `-0`
//! and never hundreds of digits.
//!
//! One formatter for every message of the project that quotes a value or a range end: data-file
//! validation reports and the CLI's flag errors alike use [`num`], so `--weight-lb 1e300` or
//! `weight_lb = 1e300` is reported as `1e300`, not as 301 digits, and `-0` as `0`. Report lines
//! with fixed decimals use [`fixed`] and [`signed`].

/// `value` for a message: up to 6 decimals with trailing zeros trimmed (`0.78`, `45000`,
/// `-51.444444`); scientific with up to 6 significant digits for magnitudes from 1e9 up or
/// below 1e-4 (`1e300`, `2.5e-7`); `0` for ±0; `NaN`, `inf`, `-inf` as such.
pub fn num(value: f64) -> String {
    if value == 0.0 {
        return "0".into();
    }
    if !value.is_finite() {
        return format!("{value}");
    }
    let a = value.abs();
    if !(1e-4..1e9).contains(&a) {
        let text = format!("{value:.5e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    let text = trim_zeros(&format!("{value:.6}")).to_string();
    // A value that rounds to zero at 6 decimals (|v| < 5e-7 cannot reach here), never "-0".
    if text == "-0" {
        "0".into()
    } else {
        text
    }
}

/// `value` with `decimals` fixed decimals for a report line, never `-0` (a negative value that
/// rounds to zero prints as `0`, `0.0`, …); `NaN`, `inf` as such.
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => text,
    }
}

/// [`fixed`] with an explicit sign (`+0.000`, `-1.250`): an error or a miss, where the sign
/// says late or early; a negative value that rounds to zero prints as `+0…`, never `-0…`.
pub fn signed(value: f64, decimals: usize) -> String {
    let text = fixed(value, decimals);
    if text.starts_with('-') || value.is_nan() {
        text
    } else {
        format!("+{text}")
    }
}

/// `1.500000` → `1.5`, `2.000` → `2`, `300` → `300`.
fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::{fixed, num, signed};

    #[test]
    fn short_forms() {
        for (v, s) in [
            (0.0, "0"),
            (-0.0, "0"),
            (0.78, "0.78"),
            (45_000.0, "45000"),
            (-100.0, "-100"),
            (-51.444_444_444, "-51.444444"),
            (1e300, "1e300"),
            (-1e50, "-1e50"),
            (1.234_567_89e12, "1.23457e12"),
            (2.5e-7, "2.5e-7"),
            (0.0001, "0.0001"),
            (999_999_999.0, "999999999"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(num(v), s, "{v:e}");
        }
    }

    #[test]
    fn signed_has_its_sign_and_never_minus_zero() {
        assert_eq!(signed(-0.0004, 3), "+0.000");
        assert_eq!(signed(0.0, 3), "+0.000");
        assert_eq!(signed(-1.25, 2), "-1.25");
        assert_eq!(signed(5.0, 1), "+5.0");
        assert_eq!(signed(f64::NAN, 1), "NaN");
    }

    #[test]
    fn fixed_never_prints_minus_zero() {
        assert_eq!(fixed(-0.0, 0), "0");
        assert_eq!(fixed(-1.7e-13, 0), "0");
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.06, 1), "-0.1");
        assert_eq!(fixed(263.25, 1), "263.2");
        assert_eq!(fixed(-2000.4, 0), "-2000");
        assert_eq!(fixed(f64::NAN, 1), "NaN");
    }
}
