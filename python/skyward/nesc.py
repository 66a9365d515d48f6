"""The NASA NESC atmospheric check-cases on the rotating-earth 6-DOF, as ``skyward nesc run``."""

import numbers

from . import _skyward
from ._errors import run_result
from ._source import source_args

__all__ = ["run"]


def run(case, base_dir=None):
    """One check-case (``skyward nesc run CASE --json --csv``): ``(report, history)``.

    ``case`` is a bundled case number 1–10, a scenario path, TOML text, a dict or a
    :class:`skyward.Scenario`. ``report`` has the CLI's keys (``scenario, title, case,
    completed, samples, run_time_s, final_state``), ``final_state`` and ``history`` NASA's
    column names (``time, altitudeMsl_ft, latitude_deg, …``). A failed run raises RunError
    with ``rows``.
    """
    if isinstance(case, numbers.Integral) and not isinstance(case, bool):
        source, is_text, base = str(case), False, None
    else:
        source, is_text, base = source_args(case, base_dir)
    return run_result(*_skyward.nesc_run(source, is_text, base))
