"""Point performance of thrust-vectoring fighters (issue 10), as ``skyward perf …``."""

import json

from . import _skyward
from ._flags import to_flags
from ._objects import _Document

__all__ = ["envelope", "point"]


def _aircraft(aircraft):
    """(``--aircraft`` flag value or None, TOML text or None) of a name, path, dict or
    :class:`skyward.Aircraft`."""
    if isinstance(aircraft, dict):
        text = aircraft.to_toml() if isinstance(aircraft, _Document) else _Document(aircraft).to_toml()
        return None, text
    return (None if aircraft is None else str(aircraft)), None


def point(mach, alt_ft, power, aircraft=None, case=None, weight_lb=None, load_factor=None,
          method=None, nozzle=None):
    """Every point-performance quantity at one point (``skyward perf point --json``): a dict
    with the CLI's keys ``mach, altitude_ft, power, case, ps_fps`` (keyed ``"1", "3", "5",
    "9"`` g), ``sustained_load_factor, sustained_turn_rate_dps, instantaneous_turn_rate_dps,
    corner_speed_kt, thrust_required_pct_3g, nozzle_deg, limited_by, …``.

    ``power`` is ``"mil"`` or ``"max-ab"``; ``aircraft`` a bundled name (default
    ``f15-stol-simple``), a file, or a :class:`skyward.Aircraft` / dict (edited in memory).
    The other keywords are the CLI's flags. Bad input raises DataError with the CLI's message.
    """
    name, text = _aircraft(aircraft)
    flags = to_flags(dict(aircraft=name, mach=mach, alt_ft=alt_ft, power=power, case=case,
                          weight_lb=weight_lb, load_factor=load_factor, method=method,
                          nozzle=nozzle))
    return json.loads(_skyward.perf_point(flags, text))


def envelope(power, aircraft=None, weight_lb=None, mach_min=None, mach_max=None, mach_steps=None,
             alt_min_ft=None, alt_max_ft=None, alt_steps=None, load_factors=None,
             doghouse_alt_ft=None, doghouse_steps=None, method=None, nozzle=None):
    """P_s grids, sustained envelopes and doghouses (``skyward perf envelope``), on all cores:
    a dict of three tables, each a dict of numpy arrays keyed by its CSV's column names, rows
    in the CSV's order:

    * ``grid`` (``--csv``): ``mach, altitude_ft, load_factor, case, ps_fps, nozzle_deg,
      lift_limit_load_factor, attainable``;
    * ``envelope`` (``--envelope-csv``): ``load_factor, case, altitude_ft, mach_low,
      mach_high, low_limit_code, high_limit_code``;
    * ``doghouse`` (``--doghouse-csv``): ``altitude_ft, case, mach, tas_kt,
      sustained_load_factor, sustained_turn_rate_dps, …``.

    Lists (``load_factors=[1, 5]``, ``doghouse_alt_ft=[10000]``) are given as the CLI's
    comma lists.
    """
    name, text = _aircraft(aircraft)
    join = lambda v: None if v is None else ",".join(str(x) for x in v)
    flags = to_flags(dict(aircraft=name, power=power, weight_lb=weight_lb, mach_min=mach_min,
                          mach_max=mach_max, mach_steps=mach_steps, alt_min_ft=alt_min_ft,
                          alt_max_ft=alt_max_ft, alt_steps=alt_steps,
                          load_factors=join(load_factors), doghouse_alt_ft=join(doghouse_alt_ft),
                          doghouse_steps=doghouse_steps, method=method, nozzle=nozzle,
                          quiet=True))
    return _skyward.perf_envelope(flags, text)
