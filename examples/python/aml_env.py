"""A random agent flying the attacker against the AML tactician (Gymnasium).

    python examples/python/aml_env.py [SEED]

Needs the gym extra (pip install './python[gym]'). One episode of examples/combat/offensive.toml
with uniformly random actions [rho_rad, load_factor_ratio, throttle], one per second.
"""

import pathlib
import sys

from skyward.combat import AmlEnv

ENGAGEMENT = pathlib.Path(__file__).resolve().parent.parent / "combat" / "offensive.toml"


def main(seed=0):
    env = AmlEnv(ENGAGEMENT, controlled="attacker", reward={"offensive_s": 1.0, "opponent_offensive_s": -1.0})
    env.action_space.seed(seed)
    obs, info = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        done = terminated or truncated
    s = env.summary()
    print(
        f"{s['duration_s']:.0f} s, return {total:+.2f} s: attacker offensive {s['attacker']['offensive_time_s']:.2f} s, "
        f"AML target offensive {s['target']['offensive_time_s']:.2f} s, closest {s['min_range_ft']:.0f} ft"
        + (f" ({info['message']})" if terminated else "")
    )
    return total, s


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 0)
