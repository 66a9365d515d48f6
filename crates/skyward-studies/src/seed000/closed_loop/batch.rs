//! Monte Carlo over a scenario's `[random]` inputs (the thesis' recommendation to test with
//! wind and with position/airspeed errors, seed 000 §6; spec §10.8 "errors … would increase it").
//!
//! Run `i` draws its inputs from skyward-batch's stream `rng_for_run(seed, i)` in a fixed order
//! (wind error, airspeed error, position error, pilot delay, weight, then a `u64` seeding the
//! run's measurement-noise generator), so a batch is bit-identical on any thread count.

use rand::RngCore;
use serde::Serialize;
use skyward_batch::{run_batch, ChaCha8Rng, RandomInput, Summary};
use skyward_core::units::{ft_to_m, kt_to_m_s};
use skyward_sim::PilotImperfections;

use crate::seed000::closed_loop::error::ClosedLoopError;
use crate::seed000::closed_loop::run::run_closed_loop;
use crate::seed000::closed_loop::scenario::RandomSection;
use crate::seed000::closed_loop::setup::{ChannelError, ClosedLoopSetup};
use skyward_nav4d::wind::{WindForecast, WindLayer, WindProfile};

/// Arrival-error statistics of a batch (successful runs only; failures counted).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// Runs that reached the waypoint.
    pub runs: usize,
    /// Runs that failed (diverged, timed out).
    pub failed_runs: usize,
    /// Mean arrival error, s (+ late).
    pub mean_error_s: f64,
    /// Sample standard deviation of the arrival error, s.
    pub sd_error_s: f64,
    /// Largest |arrival error|, s.
    pub worst_error_s: f64,
    /// Fraction of successful runs with |arrival error| ≤ 10 s.
    pub within_10s_fraction: f64,
    /// Arrival error of every run in index order, s (`None` = failed run).
    pub errors_s: Vec<Option<f64>>,
}

fn combine(c: ChannelError, extra: Option<RandomInput>, unit: f64) -> ChannelError {
    match extra {
        Some(RandomInput::Normal(n)) => ChannelError {
            bias: c.bias + n.mean * unit,
            sd: c.sd.hypot(n.sd * unit),
        },
        _ => c,
    }
}

/// Adds `dv_m_s` along the inbound course to a wind description.
fn add_along_track(
    w: &WindForecast,
    dv_m_s: f64,
    course_rad: f64,
) -> Result<WindForecast, ClosedLoopError> {
    Ok(match w {
        WindForecast::None => WindForecast::AlongTrack { speed_m_s: dv_m_s },
        WindForecast::AlongTrack { speed_m_s } => WindForecast::AlongTrack {
            speed_m_s: speed_m_s + dv_m_s,
        },
        WindForecast::Layers(p) => {
            let (s, c) = course_rad.sin_cos();
            let layers = p
                .layers()
                .iter()
                .map(|l| {
                    let (e, n) = p.velocity_en_m_s(l.altitude_m);
                    let (e, n) = (e + dv_m_s * s, n + dv_m_s * c);
                    // Back to speed and direction *from*.
                    WindLayer {
                        altitude_m: l.altitude_m,
                        speed_m_s: e.hypot(n),
                        from_rad: (-e).atan2(-n),
                    }
                })
                .collect();
            WindForecast::Layers(WindProfile::new(layers)?)
        }
    })
}

/// The setup of run `index` with inputs drawn from `rng` (see the module docs for the order).
///
/// # Errors
/// Bad distribution parameters or wind layers.
pub fn sample_setup(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    rng: &mut ChaCha8Rng,
) -> Result<ClosedLoopSetup, ClosedLoopError> {
    let mut s = base.clone();
    if let Some(w) = random.wind_error_kt {
        let dv = kt_to_m_s(w.sample(rng)?);
        s.actual_wind = add_along_track(&s.actual_wind, dv, s.course_rad())?;
    }
    s.errors.airspeed_m_s = combine(
        s.errors.airspeed_m_s,
        random.airspeed_noise_kt,
        kt_to_m_s(1.0),
    );
    s.errors.position_m = combine(s.errors.position_m, random.position_noise_ft, ft_to_m(1.0));
    if let Some(d) = random.pilot_delay_s {
        let delay = d.sample(rng)?.max(0.0);
        let mut p = s.pilot.unwrap_or_default();
        p.reaction_delay_s = delay;
        s.pilot = Some(PilotImperfections { ..p });
    }
    if let Some(w) = random.weight_lb {
        s.aircraft = s.aircraft.with_weight_lb(w.sample(rng)?);
    }
    s.noise_seed = rng.next_u64();
    Ok(s)
}

/// Monte Carlo of `runs` closed-loop runs around `base` with the `[random]` inputs.
///
/// `progress` (from the caller, e.g. the CLI's bar) is called once per finished run with the
/// count so far. Same `seed` ⇒ bit-identical result on any rayon thread count.
///
/// # Errors
/// Bad random inputs (checked before any run), or no run reaching the waypoint.
pub fn run_monte_carlo(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    runs: usize,
    seed: u64,
    progress: Option<&(dyn Fn(usize) + Sync)>,
) -> Result<MonteCarloSummary, ClosedLoopError> {
    for r in [
        random.wind_error_kt,
        random.airspeed_noise_kt,
        random.position_noise_ft,
        random.pilot_delay_s,
        random.weight_lb,
    ]
    .into_iter()
    .flatten()
    {
        r.sampler()?;
    }
    base.check()?;
    let results: Vec<Result<f64, ClosedLoopError>> = run_batch(runs, seed, progress, |_, rng| {
        let s = sample_setup(base, random, rng)?;
        let run = run_closed_loop(&s)?;
        let error_s = run.arrival_error_s();
        run.outcome?;
        error_s.ok_or(ClosedLoopError::Timeout {
            limit_s: s.time_limit_s,
            distance_to_go_m: f64::NAN,
        })
    });
    let errors_s: Vec<Option<f64>> = results.iter().map(|r| r.as_ref().ok().copied()).collect();
    let (summary, failed_runs) = Summary::from_results(&results)?;
    Ok(MonteCarloSummary {
        runs: summary.runs,
        failed_runs,
        mean_error_s: summary.mean,
        sd_error_s: summary.sd,
        worst_error_s: summary.worst_abs,
        within_10s_fraction: summary.within_fraction(10.0),
        errors_s,
    })
}
