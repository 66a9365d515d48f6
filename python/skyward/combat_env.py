"""``skyward.combat.AmlEnv``: a Gymnasium environment where an agent flies one fighter of an
AML engagement and the AML tactician (NASA CR-2583) flies the other.

The engagement is a ``combat run`` file (``examples/combat/*.toml``), a path, TOML text or a
dict. Underneath is the engagement loop of ``combat run`` itself, stepped from outside: the
same dynamics, the same per-run ChaCha8 stream (episode ``i`` after ``reset(seed=s)`` draws
from ``combat batch --seed s``'s run ``i``; the first episode without a seed is ``combat
run``'s). The controlled side's own tactician keeps deciding in the background (drawing from
the shared stream in ``combat run``'s order); its latest choice is in
``info["tactician_action"]``, and :meth:`AmlEnv.step_tactician` flies a step its way
(``combat run``'s engagement, bit for bit).

Spaces (SI, float64; the table with every component is in the README's Python section):

* action ``Box([-pi, 0, 0], [pi, 1, 2])``: ``[rho_rad, load_factor_ratio, throttle]`` — the
  maneuver plane's rotation about the velocity (0 pull-up plane, +pi/2 level right turn),
  the load factor as a fraction of the aircraft's maximum permissible load factor
  n_max(Mach, altitude) (0: straight flight, upright for ``|rho| <= pi/2``, else inverted),
  and the throttle (rounded: 0 idle, 1 military, 2 afterburner). Out-of-range values are
  clamped. A ``(rho, ratio)`` equal to the previous step's keeps the installed maneuver; a
  new one (and the first of an episode) starts the transition roll to its plane.
* observation ``Box(-inf, inf, (34,))``: :data:`OBSERVATION_NAMES` (m, m/s, rad, g, s).

Each step flies ``decision_interval_s`` (default the side's nominal decision interval DTPR,
1 s for the bundled engagements) in whole integration steps. Reward: the weighted sum of the
step's terms ``offensive_s`` (own offensive time gained, s), ``opponent_offensive_s``,
``weapon_s`` (own time inside the three weapon envelopes, summed, s) and ``min_range_ft``
(decrease of the closest approach so far, ft), with ``reward={term: weight}`` (default
offensive 1, opponent offensive -1, others 0); the terms are in ``info["reward_terms"]``.
Over an episode the terms sum to the engagement summary's times (``env.summary()``).
Reaching t_end truncates (Gymnasium's time-limit convention); a failed run (ground impact,
an aircraft outside its data, a sanity check) terminates, with the message in
``info["message"]``. ``render_mode``: ``None`` or ``"ansi"`` (one text line per call).
"""

import json

import numpy as np

try:
    import gymnasium as gym
    from gymnasium import spaces
except ImportError as e:  # pragma: no cover - without the extra
    raise ImportError("skyward.combat.AmlEnv needs gymnasium: pip install 'skyward[gym]'") from e

from . import _skyward
from ._source import source_args

__all__ = ["AmlEnv", "OBSERVATION_NAMES", "REWARD_TERMS"]

#: The reward terms, in ``info["reward_terms"]`` order.
REWARD_TERMS = ("offensive_s", "opponent_offensive_s", "weapon_s", "min_range_ft")

_DEFAULT_WEIGHTS = {"offensive_s": 1.0, "opponent_offensive_s": -1.0, "weapon_s": 0.0, "min_range_ft": 0.0}


class AmlEnv(gym.Env):
    """One fighter of an AML engagement under the agent's control (module docs).

    ``AmlEnv(engagement, controlled="attacker", reward=None, decision_interval_s=None,
    render_mode=None, base_dir=None)``; ``controlled`` is ``"attacker"`` or ``"target"``.
    Bad input raises :class:`skyward.DataError` with the CLI's message.
    """

    metadata = {"render_modes": ["ansi"]}

    def __init__(
        self,
        engagement,
        controlled="attacker",
        reward=None,
        decision_interval_s=None,
        render_mode=None,
        base_dir=None,
    ):
        source, is_text, base = source_args(engagement, base_dir)
        self._engine = _skyward.CombatStepper(source, controlled, decision_interval_s, is_text, base)
        weights = dict(_DEFAULT_WEIGHTS)
        for k, w in (reward or {}).items():
            if k not in weights:
                raise ValueError(f"reward: unknown term {k!r}; the terms are {', '.join(REWARD_TERMS)}")
            weights[k] = float(w)
        self.reward_weights = weights
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode: {render_mode!r}: expected None or 'ansi'")
        self.render_mode = render_mode
        self.controlled = controlled
        facts = self._engine.info()
        self.dt_s = facts["dt_s"]
        self.steps_per_action = facts["steps_per_action"]
        self.decision_interval_s = self.steps_per_action * self.dt_s
        self.observation_names = tuple(facts["observation_names"])
        self.action_space = spaces.Box(
            low=np.array([-np.pi, 0.0, 0.0]), high=np.array([np.pi, 1.0, 2.0]), dtype=np.float64
        )
        n = len(self.observation_names)
        self.observation_space = spaces.Box(low=-np.inf, high=np.inf, shape=(n,), dtype=np.float64)
        self._base_seed = None
        self._episode = 0
        self._started = False
        self._obs = None

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is not None:
            self._base_seed, self._episode = int(seed), 0
        elif self._started:
            self._episode += 1
        self._started = True
        obs = self._engine.reset(self._base_seed, self._episode)
        self._obs = np.asarray(obs, dtype=np.float64)
        return self._obs.copy(), self._info(None, None)

    def step(self, action):
        a = np.asarray(action, dtype=np.float64).reshape(3)
        return self._finish(*self._engine.step([float(x) for x in a]))

    def step_tactician(self):
        """One step with the controlled side flown by its own AML tactician (its choices
        installed as ``combat run`` installs them): ``combat run``'s engagement bit for bit, as
        a baseline or to record the tactician's choices (``info["tactician_action"]``).
        Returns as :meth:`step`; the reward uses the same weights."""
        return self._finish(*self._engine.step_tactician())

    def _finish(self, obs, terms, terminated, truncated, message):
        self._obs = np.asarray(obs, dtype=np.float64)
        reward = float(sum(self.reward_weights[k] * t for k, t in zip(REWARD_TERMS, terms)))
        return self._obs.copy(), reward, bool(terminated), bool(truncated), self._info(terms, message)

    def _info(self, terms, message):
        action, fresh = self._engine.tactician_action()
        info = {
            "t_s": float(self._obs[self.observation_names.index("time_s")]),
            "tactician_action": np.asarray(action, dtype=np.float64),
            "tactician_fresh": bool(fresh),
        }
        if terms is not None:
            info["reward_terms"] = dict(zip(REWARD_TERMS, terms))
        if message is not None:
            info["message"] = message
        return info

    def summary(self):
        """The engagement summary so far, with ``combat run --json``'s keys (times s, ranges
        and altitudes ft)."""
        return json.loads(self._engine.summary_json())

    def observation_dict(self, obs=None):
        """The observation (default: the last) as ``{name: value}``."""
        obs = self._obs if obs is None else obs
        return dict(zip(self.observation_names, map(float, obs)))

    def render(self):
        if self.render_mode != "ansi" or self._obs is None:
            return None
        o = self.observation_dict()
        return (
            f"t={o['time_s']:7.2f} s  range={o['range_m']:8.0f} m  "
            f"M={o['own_mach']:.2f}/{o['opponent_mach']:.2f}  "
            f"h={o['own_altitude_m']:6.0f}/{o['opponent_altitude_m']:6.0f} m  "
            f"n={o['own_load_factor_g']:.2f} g  "
            f"offensive={int(o['own_offensive'])}/{int(o['opponent_offensive'])}"
        )
