"""Skyward from Python: the Rust engine behind the ``skyward`` command, with the CLI's checks,
messages, JSON keys and CSV column names.

* ``skyward.atmosphere(altitude_m, model="us1976", isa_dev_k=0.0)`` and
  ``skyward.airspeed(altitude_m, cas_kt=…|mach=…|tas_kt=…|eas_kt=…)``: vectorised over numpy
  arrays, returning a dict of arrays.
* ``skyward.b707.trim(...)``, ``skyward.b707.fly(scenario)``: the Boeing 707-320B (seed 000).
* ``skyward.nav.run(scenario)``, ``skyward.nav.batch(scenario, runs, seed)``: the 4-D
  controller; ``skyward.distributed.nav_batch(...)`` runs the batch on a Ray cluster with the
  local batch's result bit for bit.
* ``skyward.perf.point(...)``, ``skyward.perf.envelope(...)``: thrust-vectoring point
  performance (``skyward perf point/envelope``).
* ``skyward.combat.run(engagement)``, ``skyward.combat.batch(engagement, runs, seed)``: AML air
  combat; ``skyward.distributed.combat_batch(...)`` on Ray, bit for bit.
* ``skyward.nesc.run(case)``: a NASA NESC check-case (number 1–10 or a file).
* ``skyward.combat.AmlEnv(engagement, controlled="attacker")``: a Gymnasium environment, the
  agent flying one fighter against the AML tactician (``pip install 'skyward[gym]'``).

A scenario is a path, TOML text, a dict, or a :class:`Scenario` (``Scenario.from_path(p)``,
edited as a dict); an aircraft for ``perf`` is a name, a path or an :class:`Aircraft`
(``Aircraft.from_path("f15-stol-simple")``). Documents are validated on use (``.validate()``
checks one without running it). Summaries are dicts with the CLI's JSON keys; time histories are
dicts of numpy arrays keyed by the CLI's CSV column names (``pandas.DataFrame(h)``).

Errors: bad input raises :class:`DataError` (a ``ValueError``) with the CLI's message
(file:line:col and field); a failed run raises :class:`RunError` with ``rows`` (the history
computed so far) and ``summary`` attached.
"""

from . import _skyward
from ._errors import DataError, RunError
from ._objects import Aircraft, Scenario
from ._source import load_toml
from ._vector import airspeed, atmosphere
from . import b707, combat, nav, nesc, perf, distributed

__all__ = [
    "Aircraft",
    "DataError",
    "RunError",
    "airspeed",
    "atmosphere",
    "Scenario",
    "b707",
    "combat",
    "distributed",
    "load_toml",
    "nav",
    "nesc",
    "perf",
]
