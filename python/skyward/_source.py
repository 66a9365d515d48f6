"""Scenarios as paths, TOML text or dicts."""

import os
import pathlib
import sys

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.9/3.10
    import tomli as tomllib

import tomli_w

__all__ = ["load_toml", "source_args"]


def load_toml(path_or_text):
    """A scenario or aircraft file as a dict, to edit and pass back (validated on use)."""
    if isinstance(path_or_text, (str, os.PathLike)) and os.path.exists(path_or_text):
        with open(path_or_text, "rb") as f:
            return tomllib.load(f)
    return tomllib.loads(str(path_or_text))


def source_args(scenario, base_dir=None):
    """(source, is_text, base_dir) for the extension.

    A ``pathlib.Path`` or an existing path is a file; a dict is written as TOML text; another
    string is TOML text. Aircraft paths inside text resolve against ``base_dir`` (default: the
    current directory); bundled aircraft names always resolve.
    """
    if isinstance(scenario, dict):
        if base_dir is None:
            base_dir = getattr(scenario, "base_dir", None)  # a skyward.Scenario knows its folder
        return tomli_w.dumps(dict(scenario)), True, None if base_dir is None else str(base_dir)
    if isinstance(scenario, pathlib.PurePath):
        return str(scenario), False, None
    if isinstance(scenario, str):
        if "\n" not in scenario and os.path.exists(scenario):
            return scenario, False, None
        if "=" in scenario or "[" in scenario:
            return scenario, True, None if base_dir is None else str(base_dir)
        # Neither a file nor TOML: let the loader name the missing file.
        return scenario, False, None
    raise TypeError(f"scenario: expected a path, TOML text or a dict, got {type(scenario).__name__}")
