"""The 4-D controller's Monte Carlo on Ray, equal bit for bit to the local batch.

    python examples/python/ray_batch.py [RUNS] [ADDRESS]

Without ADDRESS a local Ray starts with this machine's cores; with one (e.g. "auto" or
"ray://head:10001") the runs go to that cluster.
"""

import os
import pathlib
import sys
import time

import skyward

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
SCENARIO = pathlib.Path(__file__).resolve().parent.parent / "nav" / "monte-carlo.toml"


def main(runs=200, address=None):
    t = time.perf_counter()
    local = skyward.nav.batch(SCENARIO, runs=runs, seed=1)
    t_local = time.perf_counter() - t
    t = time.perf_counter()
    on_ray = skyward.distributed.nav_batch(SCENARIO, runs=runs, seed=1, address=address)
    t_ray = time.perf_counter() - t
    print(f"local batch {t_local:.1f} s, Ray batch {t_ray:.1f} s (incl. Ray start-up)")
    print("identical summaries:", on_ray == local)
    return local, on_ray


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200, sys.argv[2] if len(sys.argv) > 2 else None)
