"""The package's exceptions (defined in the extension so Rust can raise them)."""

from ._skyward import DataError, RunError

__all__ = ["DataError", "RunError"]


def raise_run_error(message, summary, rows):
    """Raise RunError(message) with the run's summary and the rows computed so far attached."""
    err = RunError(message)
    err.summary = summary
    err.rows = rows
    raise err
