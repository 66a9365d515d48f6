//! Declared random inputs of scenario files: a field that is drawn once per Monte Carlo run.
//!
//! In a scenario TOML a random input is an inline table; the unit is the unit of the field
//! that holds it (style §3), and samples come back in that same unit. The `distribution` tag
//! may be left out: `{ sd }` or `{ mean, sd }` is a normal distribution, `{ min, max }` a
//! uniform one (the short forms of the nav issue: a wind error and a weight are normal, a
//! pilot delay uniform).
//!
//! ```toml
//! wind_error_kt    = { sd = 5.0 }                                     # normal, mean 0
//! weight_lb        = { mean = 225000.0, sd = 10000.0 }                # normal
//! pilot_delay_s    = { min = 0.5, max = 1.5 }                         # uniform
//! weight_error_lb  = { distribution = "normal", mean = 200.0, sd = 50.0 }
//! start_offset_nmi = { distribution = "uniform", min = -2.0, max = 2.0 }
//! ```
//!
//! Unknown keys (a misspelt `stdev`), keys of the other distribution (`min` in a normal) and
//! tables that name no distribution's keys are parse errors. Physical checks (sd ≥ 0, min ≤ max,
//! everything finite) are [`Validate`] so they join the file's all-at-once report.
//! Sampling is deterministic for a given generator state: [`rand_distr::Normal`] (ziggurat)
//! and [`rand_distr::Uniform`] (closed interval `[min, max]`).

use rand::Rng;
use rand_distr::Distribution;
use serde::{Deserialize, Serialize};
use skyward_data::{Validate, ValidationReport};

use crate::error::BatchError;

/// Normal (Gaussian) distribution, in the unit of the field that declares it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Normal {
    /// Mean; 0 when left out (the usual case for an error term).
    #[serde(default)]
    pub mean: f64,
    /// Standard deviation, ≥ 0 (0 gives the mean every time).
    pub sd: f64,
}

/// Uniform distribution on the closed interval `[min, max]`, in the field's unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uniform {
    /// Lower bound.
    pub min: f64,
    /// Upper bound, ≥ `min` (equal bounds give `min` every time).
    pub max: f64,
}

/// One declared random input: `{ distribution = "normal" | "uniform", … }` or a short form
/// (see the module docs). Serialises with the tag.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    tag = "distribution",
    rename_all = "snake_case",
    try_from = "RandomInputTable"
)]
pub enum RandomInput {
    /// `{ distribution = "normal", mean = …, sd = … }`.
    Normal(Normal),
    /// `{ distribution = "uniform", min = …, max = … }`.
    Uniform(Uniform),
}

/// The `distribution` tag of a random input table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum DistributionKind {
    Normal,
    Uniform,
}

/// A random input table as written: every key optional, unknown keys refused.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct RandomInputTable {
    distribution: Option<DistributionKind>,
    mean: Option<f64>,
    sd: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
}

impl TryFrom<RandomInputTable> for RandomInput {
    type Error = String;

    fn try_from(t: RandomInputTable) -> Result<Self, String> {
        let normal_keys = t.mean.is_some() || t.sd.is_some();
        let uniform_keys = t.min.is_some() || t.max.is_some();
        let kind = match t.distribution {
            Some(k) => k,
            None if normal_keys && !uniform_keys => DistributionKind::Normal,
            None if uniform_keys && !normal_keys => DistributionKind::Uniform,
            None => {
                return Err(
                    "a random input is { sd } or { mean, sd } (normal), { min, max } \
                     (uniform), or names its `distribution`"
                        .into(),
                )
            }
        };
        match kind {
            DistributionKind::Normal => {
                if let Some(k) = [("min", t.min), ("max", t.max)]
                    .iter()
                    .find_map(|(k, v)| v.map(|_| k))
                {
                    return Err(format!(
                        "field `{k}` does not belong to a normal distribution (mean, sd)"
                    ));
                }
                let sd = t.sd.ok_or("missing field `sd` of a normal distribution")?;
                Ok(RandomInput::normal(t.mean.unwrap_or(0.0), sd))
            }
            DistributionKind::Uniform => {
                if let Some(k) = [("mean", t.mean), ("sd", t.sd)]
                    .iter()
                    .find_map(|(k, v)| v.map(|_| k))
                {
                    return Err(format!(
                        "field `{k}` does not belong to a uniform distribution (min, max)"
                    ));
                }
                match (t.min, t.max) {
                    (Some(min), Some(max)) => Ok(RandomInput::uniform(min, max)),
                    (None, _) => Err("missing field `min` of a uniform distribution".into()),
                    (_, None) => Err("missing field `max` of a uniform distribution".into()),
                }
            }
        }
    }
}

/// A normal input is checked against a physical range over mean ± this many standard
/// deviations: a draw beyond it has a probability of 6.3e-5 (two-sided), so a distribution
/// that passes makes an out-of-range draw unlikely in any batch of a few hundred runs.
pub const NORMAL_RANGE_SIGMAS: f64 = 4.0;

impl Normal {
    /// A validated sampler, or [`BatchError::BadNormal`].
    pub fn sampler(&self) -> Result<Sampler, BatchError> {
        let bad = || BatchError::BadNormal {
            mean: self.mean,
            sd: self.sd,
        };
        if !(self.mean.is_finite() && self.sd.is_finite() && self.sd >= 0.0) {
            return Err(bad());
        }
        rand_distr::Normal::new(self.mean, self.sd)
            .map(|d| Sampler(SamplerKind::Normal(d)))
            .map_err(|_| bad())
    }
}

impl Uniform {
    /// A validated sampler, or [`BatchError::BadUniform`].
    pub fn sampler(&self) -> Result<Sampler, BatchError> {
        let bad = || BatchError::BadUniform {
            min: self.min,
            max: self.max,
        };
        if !(self.min.is_finite() && self.max.is_finite() && self.min <= self.max) {
            return Err(bad());
        }
        rand_distr::Uniform::new_inclusive(self.min, self.max)
            .map(|d| Sampler(SamplerKind::Uniform(d)))
            .map_err(|_| bad())
    }
}

impl RandomInput {
    /// Shorthand for a normal input.
    pub fn normal(mean: f64, sd: f64) -> Self {
        RandomInput::Normal(Normal { mean, sd })
    }

    /// Shorthand for a uniform input.
    pub fn uniform(min: f64, max: f64) -> Self {
        RandomInput::Uniform(Uniform { min, max })
    }

    /// A validated sampler: check once, then draw many times with [`Sampler::sample`].
    pub fn sampler(&self) -> Result<Sampler, BatchError> {
        match self {
            RandomInput::Normal(n) => n.sampler(),
            RandomInput::Uniform(u) => u.sampler(),
        }
    }

    /// Draw one value (in the field's unit). Errors only on parameters that
    /// [`Validate`] would also have reported.
    pub fn sample<G: Rng + ?Sized>(&self, rng: &mut G) -> Result<f64, BatchError> {
        Ok(self.sampler()?.sample(rng))
    }

    /// The values this input draws in practice: `[min, max]` of a uniform, mean ±
    /// [`NORMAL_RANGE_SIGMAS`] sd of a normal.
    pub fn likely_range(&self) -> (f64, f64) {
        match self {
            RandomInput::Normal(n) => (
                n.mean - NORMAL_RANGE_SIGMAS * n.sd,
                n.mean + NORMAL_RANGE_SIGMAS * n.sd,
            ),
            RandomInput::Uniform(u) => (u.min, u.max),
        }
    }

    /// Checks that [`RandomInput::likely_range`] lies inside the physical range
    /// `[min, max]` of the field (before a batch: a distribution that would often draw
    /// impossible values is bad input).
    ///
    /// # Errors
    /// [`BatchError::LikelyOutOfRange`].
    pub fn check_range(&self, min: f64, max: f64) -> Result<(), BatchError> {
        let (low, high) = self.likely_range();
        if low >= min && high <= max {
            Ok(())
        } else {
            Err(BatchError::LikelyOutOfRange {
                low,
                high,
                min,
                max,
            })
        }
    }

    /// Expected value of the distribution, in the field's unit (for nominal runs).
    pub fn mean(&self) -> f64 {
        match self {
            RandomInput::Normal(n) => n.mean,
            RandomInput::Uniform(u) => 0.5 * (u.min + u.max),
        }
    }
}

/// A distribution whose parameters have been checked; drawing cannot fail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampler(SamplerKind);

#[derive(Debug, Clone, Copy, PartialEq)]
enum SamplerKind {
    Normal(rand_distr::Normal<f64>),
    Uniform(rand_distr::Uniform<f64>),
}

impl Sampler {
    /// Draw one value; consumes generator output deterministically.
    pub fn sample<G: Rng + ?Sized>(&self, rng: &mut G) -> f64 {
        match &self.0 {
            SamplerKind::Normal(d) => d.sample(rng),
            SamplerKind::Uniform(d) => d.sample(rng),
        }
    }

    /// Draw one value and refuse it outside the physical range `[min, max]` (the run that
    /// drew it fails with this reason; nothing is clipped or redrawn).
    ///
    /// # Errors
    /// [`BatchError::DrawOutOfRange`] with the value drawn.
    pub fn sample_within<G: Rng + ?Sized>(
        &self,
        rng: &mut G,
        min: f64,
        max: f64,
    ) -> Result<f64, BatchError> {
        let value = self.sample(rng);
        if (min..=max).contains(&value) {
            Ok(value)
        } else {
            Err(BatchError::DrawOutOfRange { value, min, max })
        }
    }
}

impl Validate for Normal {
    /// `mean` finite; `sd` finite and ≥ 0.
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("mean", self.mean);
        report.non_negative("sd", self.sd);
    }
}

impl Validate for Uniform {
    /// Both bounds finite, `min ≤ max`.
    fn validate(&self, report: &mut ValidationReport) {
        report.finite("min", self.min);
        report.finite("max", self.max);
        if self.min.is_finite() && self.max.is_finite() && self.min > self.max {
            report.push(
                "max",
                format!("a value >= min ({})", self.min),
                self.max.to_string(),
            );
        }
    }
}

impl Validate for RandomInput {
    fn validate(&self, report: &mut ValidationReport) {
        match self {
            RandomInput::Normal(n) => n.validate(report),
            RandomInput::Uniform(u) => u.validate(report),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::rng_for_run;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Scenario {
        wind_error_kt: RandomInput,
        offset_nmi: RandomInput,
    }

    #[test]
    fn parses_both_kinds_with_default_mean() {
        let s: Scenario = toml::from_str(
            r#"
            wind_error_kt = { distribution = "normal", sd = 5.0 }
            offset_nmi = { distribution = "uniform", min = -2.0, max = 2.0 }
            "#,
        )
        .unwrap();
        assert_eq!(s.wind_error_kt, RandomInput::normal(0.0, 5.0));
        assert_eq!(s.offset_nmi, RandomInput::uniform(-2.0, 2.0));
    }

    #[test]
    fn short_forms_name_their_natural_distribution() {
        let s: Scenario = toml::from_str(
            r#"
            wind_error_kt = { sd = 10.0 }
            offset_nmi = { min = 0.5, max = 1.5 }
            "#,
        )
        .unwrap();
        assert_eq!(s.wind_error_kt, RandomInput::normal(0.0, 10.0));
        assert_eq!(s.offset_nmi, RandomInput::uniform(0.5, 1.5));
        let w: RandomInput = toml::from_str("mean = 225000.0\nsd = 10000.0").unwrap();
        assert_eq!(w, RandomInput::normal(225_000.0, 10_000.0));
        // The explicit form still parses and serialises with its tag.
        let e: RandomInput =
            toml::from_str("distribution = \"uniform\"\nmin = 1.0\nmax = 2.0").unwrap();
        assert_eq!(e, RandomInput::uniform(1.0, 2.0));
        assert_eq!(
            toml::to_string(&e).unwrap(),
            "distribution = \"uniform\"\nmin = 1.0\nmax = 2.0\n"
        );
    }

    #[test]
    fn mixed_incomplete_and_misspelt_tables_are_refused() {
        for (text, needle) in [
            ("mean = 1.0\nmin = 0.0\nmax = 2.0", "a random input is"),
            ("mean = 1.0", "missing field `sd`"),
            ("min = 1.0", "missing field `max`"),
            (
                "distribution = \"normal\"\nsd = 1.0\nmax = 2.0",
                "field `max`",
            ),
            (
                "distribution = \"uniform\"\nmin = 1.0\nmax = 2.0\nsd = 1.0",
                "field `sd`",
            ),
            ("sd = 1.0\nstdev = 2.0", "stdev"),
            ("", "a random input is"),
        ] {
            let err = toml::from_str::<RandomInput>(text).unwrap_err().to_string();
            assert!(err.contains(needle), "{text:?}: {err}");
        }
    }

    #[test]
    fn likely_range_is_four_sd_or_the_bounds() {
        let w = RandomInput::normal(225_000.0, 10_000.0);
        assert_eq!(w.likely_range(), (185_000.0, 265_000.0));
        assert!(w.check_range(50_000.0, 400_000.0).is_ok());
        // The issue's case: a weight sd so wide that 30,000 lb draws are likely.
        assert_eq!(
            RandomInput::normal(225_000.0, 60_000.0).check_range(50_000.0, 400_000.0),
            Err(BatchError::LikelyOutOfRange {
                low: -15_000.0,
                high: 465_000.0,
                min: 50_000.0,
                max: 400_000.0
            })
        );
        assert!(RandomInput::uniform(-1.0, 1.0)
            .check_range(0.0, 5.0)
            .is_err());
        assert!(RandomInput::uniform(0.0, 5.0).check_range(0.0, 5.0).is_ok());
    }

    #[test]
    fn a_draw_outside_the_range_is_an_error_with_its_value() {
        let s = RandomInput::uniform(-3.0, -3.0).sampler().unwrap();
        let mut rng = rng_for_run(0, 0);
        assert_eq!(
            s.sample_within(&mut rng, 0.0, 5.0),
            Err(BatchError::DrawOutOfRange {
                value: -3.0,
                min: 0.0,
                max: 5.0
            })
        );
        assert_eq!(s.sample_within(&mut rng, -5.0, 0.0), Ok(-3.0));
    }

    #[test]
    fn unknown_field_and_unknown_distribution_are_rejected() {
        let typo = toml::from_str::<Scenario>(
            r#"
            wind_error_kt = { distribution = "normal", stdev = 5.0 }
            offset_nmi = { distribution = "uniform", min = -2.0, max = 2.0 }
            "#,
        );
        let msg = typo.unwrap_err().to_string();
        assert!(msg.contains("stdev"), "{msg}");
        let kind = toml::from_str::<RandomInput>(r#"distribution = "cauchy""#);
        assert!(kind.unwrap_err().to_string().contains("cauchy"));
    }

    #[test]
    fn validation_reports_every_problem_with_field_path() {
        let mut r = ValidationReport::new();
        r.check("wind_error_kt", &RandomInput::normal(f64::NAN, -1.0));
        r.check("offset_nmi", &RandomInput::uniform(3.0, 2.0));
        r.check("ok", &RandomInput::uniform(2.0, 2.0));
        let fields: Vec<_> = r.problems().iter().map(|p| p.field.as_str()).collect();
        assert_eq!(
            fields,
            ["wind_error_kt.mean", "wind_error_kt.sd", "offset_nmi.max"]
        );
        assert_eq!(r.problems()[2].expected, "a value >= min (3)");
    }

    #[test]
    fn bad_parameters_are_errors_not_panics() {
        let mut rng = rng_for_run(0, 0);
        assert!(matches!(
            RandomInput::normal(0.0, -1.0).sample(&mut rng),
            Err(BatchError::BadNormal { .. })
        ));
        assert!(matches!(
            RandomInput::uniform(1.0, 0.0).sample(&mut rng),
            Err(BatchError::BadUniform { .. })
        ));
        assert!(RandomInput::uniform(0.0, f64::INFINITY).sampler().is_err());
    }

    #[test]
    fn degenerate_distributions_return_their_point() {
        let mut rng = rng_for_run(1, 2);
        assert_eq!(RandomInput::normal(4.5, 0.0).sample(&mut rng), Ok(4.5));
        assert_eq!(RandomInput::uniform(-3.0, -3.0).sample(&mut rng), Ok(-3.0));
    }

    #[test]
    fn normal_moments_over_100k_draws() {
        // Standard error of the mean: sd/√n = 2/316 ≈ 0.0063; of the sd: sd/√(2n) ≈ 0.0045.
        // Tolerances are ~5 standard errors.
        let sampler = RandomInput::normal(10.0, 2.0).sampler().unwrap();
        let mut rng = rng_for_run(42, 0);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| sampler.sample(&mut rng)).collect();
        let s = crate::Summary::from_values(&xs).unwrap();
        assert!((s.mean - 10.0).abs() < 0.03, "mean {}", s.mean);
        assert!((s.sd - 2.0).abs() < 0.025, "sd {}", s.sd);
        // About 68.27 % within one sd of the mean.
        let within = xs.iter().filter(|x| (*x - 10.0).abs() <= 2.0).count() as f64 / n as f64;
        assert!((within - 0.6827).abs() < 0.01, "within 1 sd: {within}");
    }

    #[test]
    fn uniform_stays_in_bounds_with_right_mean() {
        let sampler = RandomInput::uniform(-2.0, 6.0).sampler().unwrap();
        let mut rng = rng_for_run(5, 3);
        let xs: Vec<f64> = (0..100_000).map(|_| sampler.sample(&mut rng)).collect();
        let s = crate::Summary::from_values(&xs).unwrap();
        assert!(s.min >= -2.0 && s.max <= 6.0);
        // mean 2, sd = 8/√12 ≈ 2.309.
        assert!((s.mean - 2.0).abs() < 0.04, "mean {}", s.mean);
        assert!((s.sd - 8.0 / 12f64.sqrt()).abs() < 0.03, "sd {}", s.sd);
    }
}
