"""The 4-D navigation controller flying the 707 (seed 000), as ``skyward nav …``."""

import json

import numpy as np

from . import _skyward
from ._errors import run_result
from ._source import source_args

__all__ = ["batch", "batch_chunk", "batch_errors", "batch_merge", "batch_plan", "run"]


def run(scenario, base_dir=None):
    """One closed-loop run (``skyward nav run``): ``(summary, history)``.

    ``summary`` has the keys of ``nav run --json`` (``epta_s, lpta_s, ata_s,
    arrival_error_s, …``); ``history`` the ``--csv`` columns as numpy arrays. A failed run
    raises RunError with ``rows`` (history so far) and ``summary``.
    """
    return run_result(*_skyward.nav_run(*source_args(scenario, base_dir)))


def batch(scenario, runs=None, seed=None, base_dir=None):
    """Monte Carlo on all cores (``skyward nav batch --json``): the summary dict, bit for bit
    the CLI's for the same scenario, runs and seed (failed runs are counted and grouped in
    ``failures``, not raised)."""
    source, is_text, base = source_args(scenario, base_dir)
    return json.loads(_skyward.batch("nav", source, is_text, base, runs, seed))


def batch_plan(scenario, runs=None, seed=None, base_dir=None):
    """``(runs, seed)`` a batch of this scenario uses: the arguments', else the scenario's
    ``[random]`` table's, else 100 and 0 (checked as the CLI checks them)."""
    source, is_text, base = source_args(scenario, base_dir)
    return _skyward.batch_plan("nav", source, is_text, base, runs, seed)


def batch_chunk(scenario, start, stop, seed, base_dir=None):
    """Runs ``start..stop`` of the batch with ``seed`` (each from its own stream of the
    whole batch), as an opaque string for :func:`batch_merge`. Engine-neutral: call it from
    Ray, Dask or a job array."""
    source, is_text, base = source_args(scenario, base_dir)
    return _skyward.batch_chunk("nav", source, int(start), int(stop), int(seed), is_text, base)


def batch_merge(runs, seed, chunks):
    """The batch summary from chunks covering ``0..runs`` (in any order): identical to
    :func:`batch` with the same runs and seed."""
    return json.loads(_skyward.batch_merge("nav", int(runs), int(seed), list(chunks)))


def batch_errors(scenario, runs=None, seed=None, base_dir=None):
    """The arrival error of every run of the batch, s (+ late), as a numpy array in run
    order; NaN for a run that failed. The same runs as :func:`batch` summarises."""
    runs, seed = batch_plan(scenario, runs, seed, base_dir)
    out = np.full(runs, np.nan)
    for r in json.loads(batch_chunk(scenario, 0, runs, seed, base_dir)):
        if r["figures"] is not None:
            out[r["index"]] = r["figures"]["arrival_error_s"]
    return out
