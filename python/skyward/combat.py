"""AML air combat (seed 002), as ``skyward combat …``.

* ``skyward.combat.AmlEnv(engagement, controlled="attacker", reward=…)``: a Gymnasium
  environment, the agent flying one fighter against the AML tactician (needs the ``gym``
  extra: ``pip install 'skyward[gym]'``; see :mod:`skyward.combat_env`).
"""

__all__ = ["AmlEnv"]


def __getattr__(name):
    # Imported on first use, so that ``skyward.combat`` works without gymnasium installed.
    if name == "AmlEnv":
        from .combat_env import AmlEnv

        return AmlEnv
    raise AttributeError(f"module 'skyward.combat' has no attribute {name!r}")
