//! Summary statistics of one output over a batch (e.g. arrival-time error per run).
//!
//! NaN and ±infinity are never skipped silently: [`Summary::from_values`] refuses them with
//! [`BatchError::NonFiniteValue`] naming the first offending index. A caller whose runs can
//! fail keeps the failures as `Err` from [`crate::run_batch`], counts them itself, and
//! summarises the finite successes; [`Summary::from_results`] does exactly that and reports
//! the failure count beside the summary.

use crate::error::BatchError;

/// Statistics of a batch output, in the unit of the values given.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Number of values summarised.
    pub runs: usize,
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (divisor n − 1); 0 for a single run, where it is
    /// undefined (we keep NaN out of output).
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Largest magnitude, `max(|min|, |max|)` — the worst error when values are errors.
    pub worst_abs: f64,
    /// `|x|` of every value, sorted ascending, for [`Summary::within_fraction`] and
    /// [`Summary::abs_quantile`].
    sorted_abs: Vec<f64>,
}

impl Summary {
    /// Summarise `values`. Errors on an empty slice or on any non-finite value.
    ///
    /// Mean and sd are two-pass (mean first, then squared deviations) for accuracy.
    pub fn from_values(values: &[f64]) -> Result<Self, BatchError> {
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(BatchError::NonFiniteValue { index, value });
        }
        if values.is_empty() {
            return Err(BatchError::NoValues);
        }
        let n = values.len();
        let mean = values.iter().sum::<f64>() / n as f64;
        let sd = if n > 1 {
            let ss: f64 = values.iter().map(|x| (x - mean) * (x - mean)).sum();
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut sorted_abs: Vec<f64> = values.iter().map(|x| x.abs()).collect();
        sorted_abs.sort_by(f64::total_cmp);
        Ok(Summary {
            runs: n,
            mean,
            sd,
            min,
            max,
            worst_abs: min.abs().max(max.abs()),
            sorted_abs,
        })
    }

    /// Summarise the successful runs of a [`crate::run_batch`] result and count the
    /// failed ones: `(summary of the Ok values, number of Err)`. The summary is an error when
    /// no run succeeded or a successful run produced a non-finite value (`index` is then the
    /// run index in `results`).
    pub fn from_results<E>(results: &[Result<f64, E>]) -> Result<(Self, usize), BatchError> {
        if let Some((index, &value)) = results
            .iter()
            .enumerate()
            .find_map(|(i, r)| r.as_ref().ok().filter(|v| !v.is_finite()).map(|v| (i, v)))
        {
            return Err(BatchError::NonFiniteValue { index, value });
        }
        let ok: Vec<f64> = results
            .iter()
            .filter_map(|r| r.as_ref().ok().copied())
            .collect();
        let failed = results.len() - ok.len();
        Ok((Self::from_values(&ok)?, failed))
    }

    /// Fraction (0…1) of runs with `|x| ≤ threshold`, e.g. arrivals within ±5 s.
    pub fn within_fraction(&self, threshold: f64) -> f64 {
        let inside = self.sorted_abs.partition_point(|&a| a <= threshold);
        inside as f64 / self.runs as f64
    }

    /// Quantile `p` (0…1) of `|x|` by the nearest-rank method: the smallest `|x|` such that
    /// at least a fraction `p` of runs are no larger (q99, q100 = `worst_abs`). `p` is
    /// clamped to [0, 1]; NaN `p` gives the median.
    pub fn abs_quantile(&self, p: f64) -> f64 {
        let p = if p.is_nan() { 0.5 } else { p.clamp(0.0, 1.0) };
        let rank = (p * self.runs as f64).ceil() as usize; // 1-based
        self.sorted_abs[rank.clamp(1, self.runs) - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_checked_statistics() {
        // values 2, 4, 4, 4, 5, 5, 7, 9: mean 5, Σ(x−5)² = 32, sample sd = √(32/7).
        let s = Summary::from_values(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(s.runs, 8);
        assert_eq!(s.mean, 5.0);
        assert!((s.sd - (32.0f64 / 7.0).sqrt()).abs() < 1e-15);
        assert_eq!((s.min, s.max, s.worst_abs), (2.0, 9.0, 9.0));
        assert_eq!(s.within_fraction(4.0), 0.5); // 2, 4, 4, 4
        assert_eq!(s.within_fraction(1.0), 0.0);
        assert_eq!(s.within_fraction(9.0), 1.0);
        assert_eq!(s.abs_quantile(0.5), 4.0);
        assert_eq!(s.abs_quantile(0.99), 9.0);
        assert_eq!(s.abs_quantile(0.0), 2.0);
    }

    #[test]
    fn worst_abs_uses_negative_side() {
        let s = Summary::from_values(&[-12.0, 3.0, 1.0]).unwrap();
        assert_eq!(s.worst_abs, 12.0);
        assert_eq!(s.min, -12.0);
        assert_eq!(s.within_fraction(3.0), 2.0 / 3.0);
    }

    #[test]
    fn single_run_has_zero_sd() {
        let s = Summary::from_values(&[-1.5]).unwrap();
        assert_eq!((s.runs, s.mean, s.sd, s.worst_abs), (1, -1.5, 0.0, 1.5));
    }

    #[test]
    fn nan_and_empty_are_errors() {
        // NaN != NaN, so match on the variant rather than comparing errors.
        match Summary::from_values(&[1.0, f64::NAN]) {
            Err(BatchError::NonFiniteValue { index, value }) => {
                assert_eq!(index, 1);
                assert!(value.is_nan());
            }
            other => panic!("expected NonFiniteValue, got {other:?}"),
        }
        match Summary::from_values(&[0.0, 1.0, f64::INFINITY]) {
            Err(BatchError::NonFiniteValue { index, value }) => {
                assert_eq!(index, 2);
                assert_eq!(value, f64::INFINITY);
            }
            other => panic!("expected NonFiniteValue, got {other:?}"),
        }
        assert_eq!(Summary::from_values(&[]), Err(BatchError::NoValues));
    }

    #[test]
    fn from_results_counts_failures() {
        let results: Vec<Result<f64, &str>> = vec![Ok(1.0), Err("diverged"), Ok(3.0)];
        let (s, failed) = Summary::from_results(&results).unwrap();
        assert_eq!((s.runs, s.mean, failed), (2, 2.0, 1));
        let bad: Vec<Result<f64, &str>> = vec![Err("x"), Ok(f64::NAN)];
        assert!(matches!(
            Summary::from_results(&bad),
            Err(BatchError::NonFiniteValue { index: 1, .. })
        ));
        let none: Vec<Result<f64, &str>> = vec![Err("x")];
        assert_eq!(Summary::from_results(&none), Err(BatchError::NoValues));
    }
}
