"""The Boeing 707-320B (seed 000): trim and scenario flights, as ``skyward b707 …``."""

import json

import tomli_w

from . import _skyward
from ._errors import run_result
from ._flags import to_flags
from ._source import source_args

__all__ = ["fly", "trim"]


def trim(alt_ft, mach=None, cas_kt=None, tas_kt=None, gamma_deg=None, bank_deg=None, **model):
    """Steady-state trim (``skyward b707 trim --json``): a dict with the CLI's keys
    ``alpha_deg, theta_deg, elevator_deg, throttle, spoiler_deg, thrust_lbf, drag_lbf,
    residual_g, converged``.

    ``model`` takes the CLI's model options by their flag names (``aircraft=`` a bundled
    name, a path or a :class:`skyward.Aircraft` edited in memory, ``atmosphere="us1976"``,
    ``weight_lb=``, …). Out-of-range values raise DataError with
    the CLI's message.
    """
    aircraft_toml = None
    if isinstance(model.get("aircraft"), dict):  # an Aircraft (or dict) edited in memory
        aircraft_toml = tomli_w.dumps(dict(model.pop("aircraft")))
    flags = to_flags(dict(alt_ft=alt_ft, mach=mach, cas_kt=cas_kt, tas_kt=tas_kt,
                          gamma_deg=gamma_deg, bank_deg=bank_deg, **model))
    return json.loads(_skyward.b707_trim(flags, aircraft_toml))


def fly(scenario, base_dir=None):
    """Fly a scenario (``skyward b707 fly``): ``(summary, history)``.

    ``summary`` has the keys of ``b707 fly --json``; ``history`` is a dict of numpy arrays
    keyed by the ``--csv`` column names. A failed run raises RunError with ``rows`` and
    ``summary`` attached.
    """
    return run_result(*_skyward.b707_fly(*source_args(scenario, base_dir)))
