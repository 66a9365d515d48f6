//! Monte Carlo over a scenario's `[random]` inputs (the thesis' recommendation to test with
//! wind and with position/airspeed errors, seed 000 §6; spec §10.8 "errors … would increase it").
//!
//! Run `i` draws its inputs from skyward-batch's stream `rng_for_run(seed, i)` in a fixed order
//! (wind error, airspeed error, position error, pilot delay, weight, then a `u64` seeding the
//! run's measurement-noise generator), so a batch is bit-identical on any thread count, and
//! [`replay_run`] flies run `i` alone with the same draws.
//!
//! **Draws outside the physical range.** Before the batch, [`check_random`] refuses an input
//! whose likely draws (mean ± 4 sd of a normal, the bounds of a uniform) leave the input's
//! physical range (weight 50,000…400,000 lb, pilot delay 0…5 s, wind error ±300 kt): bad
//! input, exit 2. A rarer draw outside the range in a batch that passed (beyond 4 sd:
//! p ≈ 6e-5 a draw) is neither clipped nor redrawn: that run fails with the value drawn as its
//! reason, and is counted and listed with the failures.

use rand::RngCore;
use serde::{Deserialize, Serialize};
use skyward_batch::{
    group_failures, rng_for_run, run_batch_range, BatchError, ChaCha8Rng, FailureGroup,
    RandomInput, Run, Summary,
};
use skyward_core::units::{ft_to_m, kt_to_m_s};
use skyward_sim::PilotImperfections;

use crate::seed000::closed_loop::error::ClosedLoopError;
use crate::seed000::closed_loop::run::{run_closed_loop, ClosedLoopRun, HistorySample};
use crate::seed000::closed_loop::scenario::RandomSection;
use crate::seed000::closed_loop::setup::{ChannelError, ClosedLoopSetup};
use crate::sink::Sink;
use skyward_nav4d::wind::{WindForecast, WindLayer, WindProfile};

/// Physical range of a drawn along-track wind error, kt (the scenario's wind range).
pub const WIND_ERROR_RANGE_KT: (f64, f64) = (-300.0, 300.0);
/// Physical range of a drawn pilot reaction delay, s (`[pilot] reaction_delay_s`).
pub const PILOT_DELAY_RANGE_S: (f64, f64) = (0.0, 5.0);
/// Physical range of a drawn gross weight, lb (`[aircraft] weight_lb` of a nav scenario).
/// The same range as every scenario's fixed weight ([`crate::scenario::ranges::WEIGHT_LB`]).
pub const WEIGHT_RANGE_LB: (f64, f64) = (
    crate::scenario::ranges::WEIGHT_LB.min,
    crate::scenario::ranges::WEIGHT_LB.max,
);

/// What a batch did: requested, completed and failed runs, the arrival-error statistics of
/// the completed runs, and the failures grouped by reason with their run indices.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// Runs asked for.
    pub requested_runs: usize,
    /// Runs that reached the waypoint (= `completed_runs`; the statistics are over these).
    pub runs: usize,
    /// Runs that reached the waypoint.
    pub completed_runs: usize,
    /// Runs that failed (diverged, timed out, drew an input outside its range).
    pub failed_runs: usize,
    /// Runs never started because the caller asked the batch to stop (an interrupt); neither
    /// completed nor failed. 0 for a batch that ran to the end.
    pub skipped_runs: usize,
    /// Mean arrival error of the completed runs, s (+ late); `None` if none completed.
    pub mean_error_s: Option<f64>,
    /// Sample standard deviation of the arrival error, s.
    pub sd_error_s: Option<f64>,
    /// Largest |arrival error|, s.
    pub worst_error_s: Option<f64>,
    /// Fraction of completed runs with |arrival error| ≤ 10 s.
    pub within_10s_fraction: Option<f64>,
    /// Arrival error of every run in index order, s (`None` = failed or skipped run).
    pub errors_s: Vec<Option<f64>>,
    /// Mean over the completed runs of each run's largest cycle-to-cycle change of the speed
    /// bug, m/s CAS ([`ClosedLoopRun::smoothness`], issue 14); `None` if none completed.
    pub mean_max_command_step_m_s: Option<f64>,
    /// The largest of those, m/s CAS.
    pub worst_max_command_step_m_s: Option<f64>,
    /// Each run's largest bug step in index order, m/s CAS (`None` = failed or skipped run).
    pub max_command_steps_m_s: Vec<Option<f64>>,
    /// The failures, grouped by reason, each with its run indices (replay one with
    /// [`replay_run`]).
    pub failures: Vec<FailureGroup>,
}

/// The inputs one run drew (each `None` when the `[random]` table does not declare it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DrawnInputs {
    /// Along-track wind error, kt (+ tailwind).
    pub wind_error_kt: Option<f64>,
    /// Pilot reaction delay, s.
    pub pilot_delay_s: Option<f64>,
    /// Gross weight, lb.
    pub weight_lb: Option<f64>,
    /// Seed of the run's measurement-noise generator.
    pub noise_seed: u64,
}

/// Checks the `[random]` inputs before a batch: valid parameters, and draws that are likely
/// (mean ± 4 sd, or the uniform bounds) inside each input's physical range
/// ([`WIND_ERROR_RANGE_KT`], [`PILOT_DELAY_RANGE_S`], [`WEIGHT_RANGE_LB`]).
///
/// # Errors
/// [`ClosedLoopError::RandomInput`] naming the field.
pub fn check_random(random: &RandomSection) -> Result<(), ClosedLoopError> {
    let wrap = |field: &'static str| move |source| ClosedLoopError::RandomInput { field, source };
    for (field, input) in [
        ("random.wind_error_kt", random.wind_error_kt),
        ("random.airspeed_noise_kt", random.airspeed_noise_kt),
        ("random.position_noise_ft", random.position_noise_ft),
        ("random.pilot_delay_s", random.pilot_delay_s),
        ("random.weight_lb", random.weight_lb),
    ] {
        if let Some(r) = input {
            r.sampler().map_err(wrap(field))?;
        }
    }
    for (field, input, (min, max)) in [
        (
            "random.wind_error_kt",
            random.wind_error_kt,
            WIND_ERROR_RANGE_KT,
        ),
        (
            "random.pilot_delay_s",
            random.pilot_delay_s,
            PILOT_DELAY_RANGE_S,
        ),
        ("random.weight_lb", random.weight_lb, WEIGHT_RANGE_LB),
    ] {
        if let Some(r) = input {
            r.check_range(min, max).map_err(wrap(field))?;
        }
    }
    Ok(())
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

/// The setup of run `index` with inputs drawn from `rng` (see the module docs for the order),
/// and the inputs drawn.
///
/// # Errors
/// Bad distribution parameters or wind layers; a draw outside its physical range
/// ([`ClosedLoopError::RandomInput`] with [`skyward_batch::BatchError::DrawOutOfRange`]).
pub fn sample_setup(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    rng: &mut ChaCha8Rng,
) -> Result<(ClosedLoopSetup, DrawnInputs), ClosedLoopError> {
    let draw = |field: &'static str, input: RandomInput, (min, max): (f64, f64), rng: &mut _| {
        input
            .sampler()
            .and_then(|s| s.sample_within(rng, min, max))
            .map_err(|source| ClosedLoopError::RandomInput { field, source })
    };
    let mut s = base.clone();
    let mut drawn = DrawnInputs {
        wind_error_kt: None,
        pilot_delay_s: None,
        weight_lb: None,
        noise_seed: 0,
    };
    if let Some(w) = random.wind_error_kt {
        let kt = draw("random.wind_error_kt", w, WIND_ERROR_RANGE_KT, rng)?;
        drawn.wind_error_kt = Some(kt);
        s.actual_wind = add_along_track(&s.actual_wind, kt_to_m_s(kt), s.course_rad())?;
    }
    s.errors.airspeed_m_s = combine(
        s.errors.airspeed_m_s,
        random.airspeed_noise_kt,
        kt_to_m_s(1.0),
    );
    s.errors.position_m = combine(s.errors.position_m, random.position_noise_ft, ft_to_m(1.0));
    if let Some(d) = random.pilot_delay_s {
        let delay = draw("random.pilot_delay_s", d, PILOT_DELAY_RANGE_S, rng)?;
        drawn.pilot_delay_s = Some(delay);
        let mut p = s.pilot.unwrap_or_default();
        p.reaction_delay_s = delay;
        s.pilot = Some(PilotImperfections { ..p });
    }
    if let Some(w) = random.weight_lb {
        let lb = draw("random.weight_lb", w, WEIGHT_RANGE_LB, rng)?;
        drawn.weight_lb = Some(lb);
        s.aircraft = s.aircraft.with_weight_lb(lb);
    }
    s.noise_seed = rng.next_u64();
    drawn.noise_seed = s.noise_seed;
    Ok((s, drawn))
}

/// Run `index` of a batch with `seed`, alone: the same draws and the same flight as inside
/// the batch, with its history to `sink`.
///
/// # Errors
/// As [`run_closed_loop`]; a draw outside its range.
pub fn replay_run<K: Sink<HistorySample>>(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    seed: u64,
    index: usize,
    sink: K,
) -> Result<(DrawnInputs, ClosedLoopRun), ClosedLoopError> {
    check_random(random)?;
    base.check()?;
    let (s, drawn) = sample_setup(base, random, &mut rng_for_run(seed, index))?;
    Ok((drawn, run_closed_loop(&s, sink)?))
}

pub use crate::sink::BatchHooks;

fn one_run(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    index: usize,
    rng: &mut ChaCha8Rng,
    stop: Option<&(dyn Fn() -> bool + Sync)>,
) -> Option<Run<DrawnInputs, RunFigures>> {
    if stop.is_some_and(|stop| stop()) {
        return None;
    }
    Some(one_started_run(base, random, index, rng))
}

/// What a batch keeps of one completed run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunFigures {
    /// Arrival − ATA, s (+ late).
    pub arrival_error_s: f64,
    /// The run's largest cycle-to-cycle change of the speed bug, m/s CAS
    /// ([`ClosedLoopRun::smoothness`]).
    pub max_command_step_m_s: f64,
}

fn one_started_run(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    index: usize,
    rng: &mut ChaCha8Rng,
) -> Run<DrawnInputs, RunFigures> {
    let (s, drawn) = match sample_setup(base, random, rng) {
        Ok(x) => x,
        Err(e) => {
            return Run {
                index,
                inputs: None,
                outcome: Err(e.to_string()),
            }
        }
    };
    let outcome = run_closed_loop(&s, ())
        .and_then(|run| {
            let max_command_step_m_s = run.smoothness.max_step_m_s();
            run.arrived().map(|a| RunFigures {
                arrival_error_s: a.arrival_error_s,
                max_command_step_m_s,
            })
        })
        .map_err(|e| e.to_string());
    Run {
        index,
        inputs: Some(drawn),
        outcome,
    }
}

/// Monte Carlo of `runs` closed-loop runs around `base` with the `[random]` inputs.
///
/// `hooks.progress` (from the caller, e.g. the CLI's bar) is called once per finished run with
/// the count so far; once `hooks.stop` returns `true` no further run starts (those are
/// `skipped_runs`; the result is then the batch so far, each run as it would be in the whole
/// batch). Same `seed` ⇒ bit-identical result on any rayon thread count. Every run is
/// accounted for: a failed run is counted, grouped by reason with its index, and left out of
/// the statistics (which say so: they are over `completed_runs`).
///
/// # Errors
/// Bad random inputs or setup (checked before any run, [`check_random`]).
pub fn run_monte_carlo(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    runs: usize,
    seed: u64,
    hooks: BatchHooks<'_>,
) -> Result<MonteCarloSummary, ClosedLoopError> {
    let maybe = monte_carlo_runs(base, random, seed, 0..runs, hooks)?;
    summarise_monte_carlo(runs, maybe)
}

/// The runs `indices` of the Monte Carlo [`run_monte_carlo`] would fly with `seed`, in index
/// order (`None` for a run not started because `hooks.stop` asked to stop). Run `i` draws from
/// the same stream as in the whole batch, so chunks flown apart (other processes, a cluster's
/// tasks) and concatenated in index order give [`summarise_monte_carlo`] exactly the whole
/// batch's runs.
///
/// # Errors
/// Bad random inputs or setup (checked before any run, [`check_random`]).
pub fn monte_carlo_runs(
    base: &ClosedLoopSetup,
    random: &RandomSection,
    seed: u64,
    indices: std::ops::Range<usize>,
    hooks: BatchHooks<'_>,
) -> Result<Vec<Option<Run<DrawnInputs, RunFigures>>>, ClosedLoopError> {
    check_random(random)?;
    base.check()?;
    Ok(run_batch_range(indices, seed, hooks.progress, |i, rng| {
        one_run(base, random, i, rng, hooks.stop)
    }))
}

/// The summary of a Monte Carlo of `runs` runs from its runs `maybe` (all of `0..runs`, in
/// index order; `None` for a run not started).
///
/// # Errors
/// A statistic that cannot be formed (non-finite arrival errors).
pub fn summarise_monte_carlo(
    runs: usize,
    maybe: Vec<Option<Run<DrawnInputs, RunFigures>>>,
) -> Result<MonteCarloSummary, ClosedLoopError> {
    let skipped_runs =
        maybe.iter().filter(|r| r.is_none()).count() + runs.saturating_sub(maybe.len());
    let mut errors_s = vec![None; runs];
    let mut max_command_steps_m_s = vec![None; runs];
    let all: Vec<Run<DrawnInputs, RunFigures>> = maybe.into_iter().flatten().collect();
    for r in &all {
        if let (Ok(f), Some(slot)) = (&r.outcome, errors_s.get_mut(r.index)) {
            *slot = Some(f.arrival_error_s);
            max_command_steps_m_s[r.index] = Some(f.max_command_step_m_s);
        }
    }
    let summary = |pick: fn(&RunFigures) -> f64| {
        let results: Vec<Result<f64, &String>> =
            all.iter().map(|r| r.outcome.as_ref().map(pick)).collect();
        match Summary::from_results(&results) {
            Ok((s, _)) => Ok(Some(s)),
            Err(BatchError::NoValues) => Ok(None),
            Err(e) => Err(ClosedLoopError::from(e)),
        }
    };
    let stats = summary(|f| f.arrival_error_s)?;
    let steps = summary(|f| f.max_command_step_m_s)?;
    let completed_runs = errors_s.iter().flatten().count();
    Ok(MonteCarloSummary {
        requested_runs: runs,
        runs: completed_runs,
        completed_runs,
        failed_runs: runs - completed_runs - skipped_runs,
        skipped_runs,
        mean_error_s: stats.as_ref().map(|s| s.mean),
        sd_error_s: stats.as_ref().map(|s| s.sd),
        worst_error_s: stats.as_ref().map(|s| s.worst_abs),
        within_10s_fraction: stats.as_ref().map(|s| s.within_fraction(10.0)),
        errors_s,
        mean_max_command_step_m_s: steps.as_ref().map(|s| s.mean),
        worst_max_command_step_m_s: steps.as_ref().map(|s| s.max),
        max_command_steps_m_s,
        failures: group_failures(&all),
    })
}
