"""Aircraft and scenario objects: TOML documents held as dicts, edited in place, validated on
use by the engine's own loaders (the CLI's messages), and accepted by every run function in
place of a path, so a parameter sweep needs no file writing."""

import copy
import os
import pathlib

import tomli_w

from . import _skyward
from ._source import load_toml

__all__ = ["Aircraft", "Scenario"]


class _Document(dict):
    """A TOML document as a dict (nested dicts and lists), with where its relative paths
    resolve (``base_dir``) and what it is (``kind``)."""

    kind = None

    def __init__(self, data=None, base_dir=None, kind=None):
        super().__init__(copy.deepcopy(dict(data or {})))
        self.base_dir = None if base_dir is None else str(base_dir)
        if kind is not None:
            self.kind = kind

    @classmethod
    def from_path(cls, path, **kw):
        """Load a TOML file; paths inside it resolve against the file's folder."""
        path = pathlib.Path(path)
        if not path.exists():
            raise FileNotFoundError(f"{path}: no such file")
        return cls(load_toml(path), base_dir=path.resolve().parent, **kw)

    @classmethod
    def from_toml(cls, text, base_dir=None, **kw):
        """Parse TOML text; relative paths inside it resolve against ``base_dir`` (default: the
        current directory)."""
        return cls(load_toml(str(text)), base_dir=base_dir, **kw)

    @classmethod
    def from_dict(cls, data, base_dir=None, **kw):
        """A copy of ``data`` (nested dicts) as a document."""
        return cls(data, base_dir=base_dir, **kw)

    def to_dict(self):
        """A deep copy as plain dicts and lists."""
        return copy.deepcopy(dict(self))

    def to_toml(self):
        """The document as TOML text."""
        return tomli_w.dumps(dict(self))

    def copy(self):
        return type(self)(self, base_dir=self.base_dir, kind=self.kind)

    def validate(self):
        """Check the document as the command that runs it does (unknown fields, ranges, its
        aircraft); raise :class:`skyward.DataError` with the CLI's message (``<toml>:line:col``
        and field) if it is bad. Returns ``self``."""
        _skyward.validate(self.kind, self.to_toml(), "<toml>", self.base_dir or os.getcwd())
        return self

    def __repr__(self):
        return f"{type(self).__name__}(kind={self.kind!r}, base_dir={self.base_dir!r}, {dict.__repr__(self)})"


class Aircraft(_Document):
    """An aircraft data file (``data/aircraft/*.toml``) as an editable dict:
    ``a = skyward.Aircraft.from_path("f15-stol-simple")`` (a bundled name or a path),
    ``a["mass"]["weight_lb"] = 40000.0``, then ``skyward.perf.point(aircraft=a, ...)``."""

    kind = "aircraft"

    @classmethod
    def from_path(cls, name_or_path, **kw):
        """A bundled aircraft by name (``b707-320b``, ``f15-stol``, ``f15-stol-simple``,
        ``f4e``, ``generic-fighter``, …) or a TOML file."""
        file, text = _skyward.aircraft_text(str(name_or_path))
        base = pathlib.Path(file).resolve().parent if os.path.exists(file) else None
        return cls(load_toml(text), base_dir=base, **kw)

    bundled = from_path


class Scenario(_Document):
    """A scenario file as an editable dict. ``kind`` says which command runs it: ``"nav"``
    (``nav run``/``nav batch``), ``"fly"`` (``b707 fly``), ``"engagement"`` (``combat
    run``/``combat batch``) or ``"nesc"`` (``nesc run``). ``Scenario.from_path(path,
    kind="nav")``; the kind defaults from the file's tables when it is not given."""

    def __init__(self, data=None, base_dir=None, kind=None):
        super().__init__(data, base_dir=base_dir, kind=kind or _guess_kind(data or {}))

    def with_aircraft(self, aircraft, side=None):
        """A copy flying ``aircraft`` (a :class:`Aircraft`, edited in memory) instead of the
        file it names: the aircraft goes inline as ``[aircraft.data]`` (nav and fly
        scenarios) or ``[<side>.aircraft_data]`` (engagements; ``side`` ``"attacker"``,
        ``"target"`` or ``None`` for both), so a sweep over aircraft data writes no file.
        The scenario's own ``weight_lb`` still applies."""
        s = self.copy()
        data = copy.deepcopy(dict(aircraft))
        if s.kind == "engagement":
            sides = ("attacker", "target") if side is None else (side,)
            for name in sides:
                if name not in ("attacker", "target"):
                    raise ValueError(f"side: expected 'attacker', 'target' or None, got {name!r}")
                s[name].pop("aircraft", None)
                s[name]["aircraft_data"] = copy.deepcopy(data)
        elif s.kind in ("nav", "fly"):
            if side is not None:
                raise ValueError("side: only engagements have sides")
            s.setdefault("aircraft", {}).pop("file", None)
            s["aircraft"]["data"] = data
        else:
            raise ValueError(f"a {s.kind!r} scenario names its vehicle files, not an aircraft")
        return s


def _guess_kind(d):
    if "attacker" in d and "target" in d:
        return "engagement"
    if "waypoint" in d:
        return "nav"
    if "vehicle" in d or "case" in d:
        return "nesc"
    return "fly"
