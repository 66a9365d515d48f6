//! Piecewise-linear "band" laws: the seed-000 model form for C_Dmin(M), k(M) (eq 2-17) and the
//! thrust Mach gradients G(h), Gi(h) (eqs 2-24, 2-25).
//!
//! Each band `i` covers `from[i] ≤ x < from[i+1]` (the last band is open above) and evaluates
//! `offset[i] + slope[i]·(x − reference[i])`, exactly the way the listing codes them (for
//! example C_Dmin = 0.014 + 0.0371·(M − 0.845) for 0.80 ≤ M < 0.845). Below the first
//! breakpoint the first band applies. Bands need not be continuous; the seed's are continuous
//! to their printed rounding (spec nav4d-707 §4.4), which the tests check.

/// Most bands a [`LinearBands`] law holds (the seed uses at most four). The bands are stored
/// inline, so evaluating a law reads one contiguous block with no pointer to follow and no
/// bounds check; the aircraft file's validation rejects a longer list.
pub const MAX_BANDS: usize = 8;

/// One band of a [`LinearBands`] law: `offset + slope·(x − reference)` for `x ≥ from`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Band {
    /// Lower edge of the band.
    pub from: f64,
    /// Value at `reference`.
    pub offset: f64,
    /// Slope (result unit per variable unit).
    pub slope: f64,
    /// Point about which the slope is applied.
    pub reference: f64,
}

impl Band {
    /// This band's line at `x`: `offset + slope·(x − reference)`.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        self.offset + self.slope * (x - self.reference)
    }
}

/// A piecewise-linear law in one variable, SI internally (the variable and the result carry
/// whatever unit the owner documents: Mach → dimensionless for drag, m → N per Mach for thrust).
/// One to [`MAX_BANDS`] bands with strictly increasing lower edges (checked by the file
/// validation; [`LinearBands::new`] only checks the count).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearBands {
    /// The bands, the first `len` used (the rest are copies of the last, never selected).
    bands: [Band; MAX_BANDS],
    /// Number of bands in use, 1 ..= MAX_BANDS.
    len: usize,
}

/// A [`LinearBands`] law was given no band or more than [`MAX_BANDS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("a band law needs 1 to {MAX_BANDS} bands, found {found}")]
pub struct BandCountError {
    /// Number of bands given.
    pub found: usize,
}

impl LinearBands {
    /// The law of `bands` (lower edges strictly increasing).
    ///
    /// # Errors
    /// No band, or more than [`MAX_BANDS`].
    pub fn new(bands: &[Band]) -> Result<Self, BandCountError> {
        let found = bands.len();
        let last = *bands
            .last()
            .filter(|_| found <= MAX_BANDS)
            .ok_or(BandCountError { found })?;
        let mut all = [last; MAX_BANDS];
        all[..found].copy_from_slice(bands);
        Ok(Self {
            bands: all,
            len: found,
        })
    }

    /// The bands in use.
    #[inline]
    pub fn bands(&self) -> &[Band] {
        &self.bands[..self.len]
    }

    /// Lower edges of the bands.
    pub fn edges(&self) -> Vec<f64> {
        self.bands().iter().map(|b| b.from).collect()
    }

    /// Index of the band containing `x` (first band below the first edge; NaN → first band).
    #[inline]
    pub fn band_index(&self, x: f64) -> usize {
        // Bands are few (≤ MAX_BANDS); a linear scan is clearest and allocation-free.
        let mut index = 0;
        for (i, b) in self.bands().iter().enumerate() {
            if x >= b.from {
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
        let e = |i: usize| self.bands[i].from;
        let index = match self.len {
            1 => 0,
            2 => usize::from(x >= e(1)),
            3 => {
                let i = usize::from(x >= e(1));
                if x >= e(2) {
                    2
                } else {
                    i
                }
            }
            4 => {
                let mut i = usize::from(x >= e(1));
                if x >= e(2) {
                    i = 2;
                }
                if x >= e(3) {
                    i = 3;
                }
                i
            }
            _ => self.band_index(x),
        };
        // `index < len ≤ MAX_BANDS` (a power of two): the mask only drops the bounds check.
        self.bands[index & (MAX_BANDS - 1)].eval(x)
    }

    /// Evaluate band `i`'s line at `x` (used by the tests to take one-sided limits at an edge).
    ///
    /// # Panics
    /// `i` not below [`LinearBands::len`].
    #[inline(always)]
    pub fn eval_band(&self, i: usize, x: f64) -> f64 {
        self.bands()[i].eval(x)
    }

    /// Number of bands.
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// `true` when there are no bands (never: a law has at least one).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bands(from: &[f64], offset: &[f64], slope: &[f64], reference: &[f64]) -> LinearBands {
        let v: Vec<Band> = (0..from.len())
            .map(|i| Band {
                from: from[i],
                offset: offset[i],
                slope: slope[i],
                reference: reference[i],
            })
            .collect();
        LinearBands::new(&v).unwrap()
    }

    #[test]
    fn band_count_is_checked() {
        assert_eq!(LinearBands::new(&[]), Err(BandCountError { found: 0 }));
        let nine = [Band::default(); MAX_BANDS + 1];
        assert_eq!(
            LinearBands::new(&nine),
            Err(BandCountError {
                found: MAX_BANDS + 1
            })
        );
        assert_eq!(
            LinearBands::new(&nine[..MAX_BANDS]).unwrap().len(),
            MAX_BANDS
        );
    }

    #[test]
    fn picks_band_by_lower_edge() {
        let b = bands(&[0.0, 1.0], &[1.0, 2.0], &[0.0, 10.0], &[0.0, 1.5]);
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
        let b = bands(
            &[0.0, 0.4, 0.8, 0.845],
            &[0.0135, 0.0135, 0.014, 0.0157],
            &[0.0, 0.00125, 0.0371, 0.0896],
            &[0.0, 0.4, 0.845, 0.845],
        );
        // Every length of the unrolled forms and the general loop, sorted or not.
        for n in 1..=MAX_BANDS {
            let cycle: Vec<Band> = (0..n).map(|i| b.bands()[i % b.len()]).collect();
            let c = LinearBands::new(&cycle).unwrap();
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
