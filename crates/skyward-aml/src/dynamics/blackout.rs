//! HUBLO, the optional pilot-blackout model (spec aml-combat §4.8, seed routine HUBLO).
//!
//! K_BO(t) = ∫ K̇_BO dt, never below 0, with (corrected middle range, `[TYPO IN SOURCE]`)
//!
//! ```text
//! K̇_BO = (1/3)·(0.2 n)^5.7234   n ≥ 5
//!       = −100/n                 1 < n < 5
//!       = −100                   n ≤ 1
//! ```
//!
//! At 5 g K_BO reaches 100 in 300 s, at 9 g in 10.4 s (seed: "10 seconds"). While K_BO > 80
//! the routine returns 4.99 g instead of a larger requested load factor.

/// Blackout-function level above which the load factor is limited.
pub const LIMIT_LEVEL: f64 = 80.0;
/// Load factor returned while limiting, g.
pub const LIMITED_LOAD_FACTOR: f64 = 4.99;
/// Release level with the optional hysteresis (spec §4.8 proposal, off by default).
pub const HYSTERESIS_RELEASE_LEVEL: f64 = 70.0;
/// Exponent of the onset law.
const ONSET_EXPONENT: f64 = 5.7234;

/// Rate of the blackout function K̇_BO at load factor `n` (g), per second.
#[inline]
pub fn blackout_rate_per_s(n: f64) -> f64 {
    if n >= 5.0 {
        (0.2 * n).powf(ONSET_EXPONENT) / 3.0
    } else if n > 1.0 {
        -100.0 / n
    } else {
        -100.0
    }
}

/// One HUBLO call: the load factor to fly and the new state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlackoutStep {
    /// Load factor to fly, g: `min(requested, 4.99)` while limiting, else the request.
    pub load_factor: f64,
    /// K_BO after the step (≥ 0).
    pub k: f64,
    /// Whether the request was limited.
    pub limiting: bool,
}

/// HUBLO over one step of `dt_s` seconds: decide from the blackout level `k` whether the
/// requested load factor `n_requested` (g) is limited, then integrate K̇ at the load factor
/// actually flown (so 4.99 g gives −20/s and the chatter the spec describes near 80).
///
/// `was_limiting` and `hysteresis` implement the optional release below 70. Applying the
/// limit as `min(request, 4.99)` is Skyward's reading: a lower request is never raised.
#[doc(alias = "HUBLO")]
#[inline]
pub fn hublo(
    n_requested: f64,
    k: f64,
    was_limiting: bool,
    hysteresis: bool,
    dt_s: f64,
) -> BlackoutStep {
    let limiting = k > LIMIT_LEVEL || (hysteresis && was_limiting && k > HYSTERESIS_RELEASE_LEVEL);
    let n = if limiting {
        n_requested.min(LIMITED_LOAD_FACTOR)
    } else {
        n_requested
    };
    BlackoutStep {
        load_factor: n,
        k: (k + blackout_rate_per_s(n) * dt_s).max(0.0),
        limiting,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Time for K to go from 0 to 100 at a constant load factor, s (closed form).
    fn time_to_100(n: f64) -> f64 {
        100.0 / blackout_rate_per_s(n)
    }

    #[test]
    fn seed_timings_300_s_at_5_g_and_10_4_s_at_9_g() {
        // (1/3)·1^5.7234 = 1/3 per s → 300 s.
        assert!((time_to_100(5.0) - 300.0).abs() < 1e-12);
        // (1/3)·1.8^5.7234 = 9.636 per s → 10.378 s (spec §9.3: 10.38; seed: "10 seconds").
        let t9 = time_to_100(9.0);
        assert!((t9 - 10.378).abs() < 0.005, "{t9}");
        // Integrated with the 1/16-s step (no limiting): K crosses 100 within one step of it.
        let (mut k, mut t) = (0.0, 0.0);
        while k < 100.0 {
            k += blackout_rate_per_s(9.0) * 0.0625;
            t += 0.0625;
        }
        assert!((t - t9).abs() <= 0.0625, "{t} vs {t9}");
    }

    #[test]
    fn limiting_above_80_and_never_negative() {
        let s = hublo(9.0, 80.5, false, false, 0.0625);
        assert!(s.limiting);
        assert_eq!(s.load_factor, 4.99);
        // 4.99 g: −100/4.99 = −20.04 per s.
        assert!((s.k - (80.5 - 100.0 / 4.99 * 0.0625)).abs() < 1e-12);
        // A lower request is not raised.
        assert_eq!(hublo(3.0, 90.0, false, false, 0.0625).load_factor, 3.0);
        // At 80 exactly: not limiting (K > 80 limits).
        assert!(!hublo(9.0, 80.0, false, false, 0.0625).limiting);
        // K never below 0: 1 g for a long step from 10.
        assert_eq!(hublo(1.0, 10.0, false, false, 1.0).k, 0.0);
        // Boundaries of the rate law.
        assert_eq!(blackout_rate_per_s(1.0), -100.0);
        assert_eq!(blackout_rate_per_s(0.5), -100.0);
        assert!((blackout_rate_per_s(2.0) + 50.0).abs() < 1e-12);
        assert!((blackout_rate_per_s(5.0) - 1.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn chatter_without_and_release_with_hysteresis() {
        // Literal rule: from just above 80, one limited step drops K below 80 and the full
        // load factor returns at the next step.
        let s1 = hublo(9.0, 80.5, false, false, 0.0625);
        let s2 = hublo(9.0, s1.k, s1.limiting, false, 0.0625);
        assert!(!s2.limiting && s2.load_factor == 9.0);
        // Hysteresis keeps limiting until K < 70.
        let h2 = hublo(9.0, s1.k, s1.limiting, true, 0.0625);
        assert!(h2.limiting && h2.load_factor == 4.99);
        assert!(!hublo(9.0, 69.9, true, true, 0.0625).limiting);
    }
}
