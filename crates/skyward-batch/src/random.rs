//! Declared random inputs of scenario files: a field that is drawn once per Monte Carlo run.
//!
//! In a scenario TOML a random input is a table with a `distribution` tag; the unit is the
//! unit of the field that holds it (style §3), and samples come back in that same unit:
//!
//! ```toml
//! wind_error_kt    = { distribution = "normal", sd = 5.0 }            # mean defaults to 0
//! weight_error_lb  = { distribution = "normal", mean = 200.0, sd = 50.0 }
//! start_offset_nmi = { distribution = "uniform", min = -2.0, max = 2.0 }
//! ```
//!
//! Unknown keys (a misspelt `stdev`) are parse errors. Physical checks (sd ≥ 0, min ≤ max,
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

/// One declared random input: `{ distribution = "normal" | "uniform", … }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "distribution", rename_all = "snake_case")]
pub enum RandomInput {
    /// `{ distribution = "normal", mean = …, sd = … }`.
    Normal(Normal),
    /// `{ distribution = "uniform", min = …, max = … }`.
    Uniform(Uniform),
}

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
