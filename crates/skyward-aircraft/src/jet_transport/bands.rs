//! Piecewise-linear "band" laws: the seed-000 model form for C_Dmin(M), k(M) (eq 2-17) and the
//! thrust Mach gradients G(h), Gi(h) (eqs 2-24, 2-25).
//!
//! Each band `i` covers `from[i] ≤ x < from[i+1]` (the last band is open above) and evaluates
//! `offset[i] + slope[i]·(x − reference[i])`, exactly the way the listing codes them (for
//! example C_Dmin = 0.014 + 0.0371·(M − 0.845) for 0.80 ≤ M < 0.845). Below the first
//! breakpoint the first band applies. Bands need not be continuous; the seed's are continuous
//! to their printed rounding (spec nav4d-707 §4.4), which the tests check.

/// A piecewise-linear law in one variable, SI internally (the variable and the result carry
/// whatever unit the owner documents: Mach → dimensionless for drag, m → N per Mach for thrust).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearBands {
    /// Lower edge of each band, strictly increasing.
    pub from: Vec<f64>,
    /// Value at `reference[i]` of each band.
    pub offset: Vec<f64>,
    /// Slope of each band (result unit per variable unit).
    pub slope: Vec<f64>,
    /// Point about which each band's slope is applied.
    pub reference: Vec<f64>,
}

impl LinearBands {
    /// Index of the band containing `x` (first band below the first edge; NaN → first band).
    #[inline]
    pub fn band_index(&self, x: f64) -> usize {
        // Bands are few (≤ 4 in the seed); a linear scan is clearest and allocation-free.
        let mut index = 0;
        for (i, &edge) in self.from.iter().enumerate() {
            if x >= edge {
                index = i;
            }
        }
        index
    }

    /// Evaluate the law at `x`: `offset + slope·(x − reference)` of the band containing `x`.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        // `band_index` unrolled for the usual one to four bands (straight-line selects, no
        // loop; the first edge never changes the answer), then the band's line: the same band
        // and the same arithmetic as `eval_band(band_index(x), x)`, so bit-identical to it.
        let index = match *self.from.as_slice() {
            [_] => 0,
            [_, e1] => usize::from(x >= e1),
            [_, e1, e2] => {
                let i = usize::from(x >= e1);
                if x >= e2 {
                    2
                } else {
                    i
                }
            }
            [_, e1, e2, e3] => {
                let mut i = usize::from(x >= e1);
                if x >= e2 {
                    i = 2;
                }
                if x >= e3 {
                    i = 3;
                }
                i
            }
            _ => self.band_index(x),
        };
        self.eval_band(index, x)
    }

    /// Evaluate band `i`'s line at `x` (used by the tests to take one-sided limits at an edge).
    #[inline(always)]
    pub fn eval_band(&self, i: usize, x: f64) -> f64 {
        self.offset[i] + self.slope[i] * (x - self.reference[i])
    }

    /// Number of bands.
    #[inline]
    pub fn len(&self) -> usize {
        self.from.len()
    }

    /// `true` when there are no bands (never for a built model).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.from.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_band_by_lower_edge() {
        let b = LinearBands {
            from: vec![0.0, 1.0],
            offset: vec![1.0, 2.0],
            slope: vec![0.0, 10.0],
            reference: vec![0.0, 1.5],
        };
        assert_eq!(b.eval(-1.0), 1.0);
        assert_eq!(b.eval(0.99), 1.0);
        assert_eq!(b.eval(1.0), 2.0 + 10.0 * (1.0 - 1.5));
        assert_eq!(b.eval(3.0), 2.0 + 10.0 * 1.5);
        assert_eq!(
            b.eval(f64::NAN).to_bits(),
            b.eval_band(0, f64::NAN).to_bits()
        );
    }

    #[test]
    fn eval_is_eval_band_of_band_index_bit_for_bit() {
        let b = LinearBands {
            from: vec![0.0, 0.4, 0.8, 0.845],
            offset: vec![0.0135, 0.0135, 0.014, 0.0157],
            slope: vec![0.0, 0.00125, 0.0371, 0.0896],
            reference: vec![0.0, 0.4, 0.845, 0.845],
        };
        // Every length of the unrolled forms and the general loop, sorted or not.
        for n in 1..=b.len() + 2 {
            let cycle = |v: &[f64]| -> Vec<f64> { (0..n).map(|i| v[i % v.len()]).collect() };
            let c = LinearBands {
                from: cycle(&b.from),
                offset: cycle(&b.offset),
                slope: cycle(&b.slope),
                reference: cycle(&b.reference),
            };
            for i in 0..=20_000 {
                let x = -0.5 + 2.0 * i as f64 / 20_000.0;
                let want = c.eval_band(c.band_index(x), x);
                assert_eq!(c.eval(x).to_bits(), want.to_bits(), "{n} {x}");
            }
            let want = c.eval_band(c.band_index(f64::NAN), f64::NAN);
            assert_eq!(c.eval(f64::NAN).to_bits(), want.to_bits());
        }
    }
}
