"""The package's exceptions (defined in the extension so Rust can raise them)."""

from ._skyward import DataError, RunError

import json

__all__ = ["DataError", "RunError"]


def run_result(report, rows, error):
    """``(summary, rows)`` of an extension run's ``(report JSON, rows, error)``; a failed run
    (``error`` set) raises RunError with both attached."""
    summary = json.loads(report)
    if error is not None:
        raise_run_error(error, summary, rows)
    return summary, rows


def raise_run_error(message, summary, rows):
    """Raise RunError(message) with the run's summary and the rows computed so far attached."""
    err = RunError(message)
    err.summary = summary
    err.rows = rows
    raise err
