"""One-on-one air combat with the Adaptive Maneuvering Logic (seed 002), as
``skyward combat …``.

``skyward.combat.AmlEnv(engagement, controlled="attacker", reward=…)`` is a Gymnasium
environment, the agent flying one fighter against the AML tactician (needs the ``gym`` extra:
``pip install 'skyward[gym]'``; see :mod:`skyward.combat_env`).
"""

import json

from . import _skyward
from ._errors import run_result
from ._source import source_args

__all__ = ["AmlEnv", "batch", "batch_chunk", "batch_merge", "batch_plan", "run"]


def run(engagement, base_dir=None):
    """One engagement (``skyward combat run --json --csv``): ``(summary, history)``.

    ``summary`` has the keys of ``combat run --json`` (``title, seed, completed, error,
    duration_s, min_range_ft, attacker, target, …``); ``history`` the ``--csv`` columns
    (``time_s, range_ft, a_x_ft, …, t_offensive_time_s``) as numpy arrays. ``engagement`` is
    a path, TOML text, a dict or a :class:`skyward.Scenario`. A failed run raises RunError
    with ``rows`` and ``summary``.
    """
    return run_result(*_skyward.combat_run(*source_args(engagement, base_dir)))


def batch(engagement, runs=None, seed=None, base_dir=None):
    """Monte Carlo on all cores (``skyward combat batch --json``; randomisation on): the
    statistics dict, bit for bit the CLI's for the same file, runs (default 1000) and seed
    (default the file's)."""
    source, is_text, base = source_args(engagement, base_dir)
    return json.loads(_skyward.batch("combat", source, is_text, base, runs, seed))


def batch_plan(engagement, runs=None, seed=None, base_dir=None):
    """``(runs, seed)`` a batch of this engagement uses (checked as the CLI checks them)."""
    source, is_text, base = source_args(engagement, base_dir)
    return _skyward.batch_plan("combat", source, is_text, base, runs, seed)


def batch_chunk(engagement, start, stop, seed, base_dir=None):
    """Engagements ``start..stop`` of the batch with ``seed`` (each from its own stream of the
    whole batch), as an opaque string for :func:`batch_merge`. Engine-neutral."""
    source, is_text, base = source_args(engagement, base_dir)
    return _skyward.batch_chunk("combat", source, int(start), int(stop), int(seed), is_text, base)


def batch_merge(runs, seed, chunks):
    """The batch statistics from chunks covering ``0..runs`` (any order): identical to
    :func:`batch` with the same runs and seed."""
    return json.loads(_skyward.batch_merge("combat", int(runs), int(seed), list(chunks)))


def __getattr__(name):
    # Imported on first use, so that ``skyward.combat`` works without gymnasium installed.
    if name == "AmlEnv":
        from .combat_env import AmlEnv

        return AmlEnv
    raise AttributeError(f"module 'skyward.combat' has no attribute {name!r}")
