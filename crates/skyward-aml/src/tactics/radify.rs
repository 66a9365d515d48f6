//! Random perturbation of the decision variables (RADIFY, spec aml-combat §4.15, Table I).
//!
//! The source lists 12 code words, six per aircraft (`DTPRA`/`DTPRT`, …); here the settings
//! are per aircraft, so there are six code families. The RNG is passed in (a `ChaCha8Rng`
//! seeded per engagement, per-run streams from skyward-batch); the draws come in a fixed
//! order (spec §4.15 `[DESIGN PROPOSAL]`): per decision DTPR, TIMEP, GLEVL; then per trial in
//! index order RANG (range), RANG (rate), LOS (angle), LOS (rate), ENOP. A disabled code
//! draws nothing, so switching one off does not shift the others' streams within a decision
//! (it does shift later decisions').

use rand::Rng;
use serde::{Deserialize, Serialize};

/// One RADIFY code family (Table I).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum RadifyCode {
    /// Decision interval, 0.8…1.2 × nominal.
    Dtpr,
    /// Prediction time, 0.8…1.2 × nominal.
    Timep,
    /// Load factor of the first trial maneuver (range from the settings).
    Glevl,
    /// Range and range rate of each trial, 0.9…1.1 × value.
    Rang,
    /// Own deviation angle and its rate of each trial, 0.9…1.1 × value.
    Los,
    /// Specific-energy difference (opponent − own) of each trial, 0.9…1.1 × value.
    Enop,
}

impl RadifyCode {
    /// All six families, in Table I order.
    pub const ALL: [RadifyCode; 6] = [
        RadifyCode::Dtpr,
        RadifyCode::Timep,
        RadifyCode::Glevl,
        RadifyCode::Rang,
        RadifyCode::Los,
        RadifyCode::Enop,
    ];

    const fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// A set of enabled codes (a bit set: no allocation on the decision path).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RadifySet(u8);

impl RadifySet {
    /// No randomisation (the engagement's `randomize = false`).
    pub const NONE: RadifySet = RadifySet(0);
    /// All six families.
    pub const ALL: RadifySet = RadifySet(0b11_1111);

    /// The set of the listed codes.
    pub fn from_codes(codes: &[RadifyCode]) -> Self {
        Self(codes.iter().fold(0, |m, c| m | c.bit()))
    }

    /// `true` when `code` is enabled.
    pub fn contains(self, code: RadifyCode) -> bool {
        self.0 & code.bit() != 0
    }

    /// RADIFY(code, nominal, upper, lower): a uniform value between `lower` and `upper` when
    /// `code` is enabled (one draw), else `nominal` (no draw). The bounds may come in either
    /// order (a negative range rate gives 0.9x > 1.1x).
    #[doc(alias = "RADIFY")]
    pub fn radify<R: Rng + ?Sized>(
        self,
        code: RadifyCode,
        nominal: f64,
        lower: f64,
        upper: f64,
        rng: &mut R,
    ) -> f64 {
        if self.contains(code) {
            let u: f64 = rng.random();
            lower + (upper - lower) * u
        } else {
            nominal
        }
    }

    /// RADIFY with the Table I factor band `[lo·x, hi·x]` around `x`.
    pub fn scale<R: Rng + ?Sized>(
        self,
        code: RadifyCode,
        x: f64,
        lo: f64,
        hi: f64,
        rng: &mut R,
    ) -> f64 {
        self.radify(code, x, lo * x, hi * x, rng)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn disabled_code_returns_the_nominal_and_draws_nothing() {
        let set = RadifySet::from_codes(&[RadifyCode::Rang]);
        let mut a = ChaCha8Rng::seed_from_u64(7);
        let mut b = ChaCha8Rng::seed_from_u64(7);
        assert_eq!(set.scale(RadifyCode::Los, 12.5, 0.9, 1.1, &mut a), 12.5);
        let x = set.scale(RadifyCode::Rang, -500.0, 0.9, 1.1, &mut a);
        let y = set.scale(RadifyCode::Rang, -500.0, 0.9, 1.1, &mut b);
        assert_eq!(x, y);
        assert!((-550.0..=-450.0).contains(&x));
    }

    #[test]
    fn draws_cover_the_band_uniformly() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let n = 20_000;
        let mut sum = 0.0;
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for _ in 0..n {
            let x = RadifySet::ALL.scale(RadifyCode::Dtpr, 1.0, 0.8, 1.2, &mut rng);
            sum += x;
            lo = lo.min(x);
            hi = hi.max(x);
        }
        assert!((sum / f64::from(n) - 1.0).abs() < 0.003);
        assert!((0.8..0.801).contains(&lo) && hi <= 1.2 && hi > 1.199);
    }
}
