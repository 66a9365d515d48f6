#!/usr/bin/env python3
"""CPU time of `skyward b707 fly SCENARIO` for two builds, run in interleaved pairs.

`/usr/bin/time` prints user and system time to 10 ms, a tenth of the one-hour command; this
reads the finished child's rusage (`os.wait4`, microseconds) instead. Each round runs build A
then build B once (after one warm-up run of each), so load from other jobs hits both alike;
the paired ratio B/A is the figure to compare.

Usage: cpu_pairs.py ROUNDS SKYWARD_A SKYWARD_B [SCENARIO]
       (SCENARIO defaults to examples/b707/cruise-1h.toml of this checkout)
"""
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.join(HERE, "..", "..", "..", "examples", "b707", "cruise-1h.toml")


def cpu_s(binary, scenario):
    """User + system CPU seconds of one whole `b707 fly` process."""
    p = subprocess.Popen([binary, "b707", "fly", scenario], stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{binary} exited with status {status}")
    return usage.ru_utime + usage.ru_stime


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    rounds, a, b = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    scenario = sys.argv[4] if len(sys.argv) > 4 else DEFAULT
    for binary in (a, b):
        cpu_s(binary, scenario)
    times = {a: [], b: []}
    ratios = []
    for _ in range(rounds):
        ta, tb = cpu_s(a, scenario), cpu_s(b, scenario)
        times[a].append(ta)
        times[b].append(tb)
        ratios.append(tb / ta)
    for label, binary in (("A", a), ("B", b)):
        v = sorted(times[binary])
        print(f"{label} {binary}: CPU s min {v[0]:.4f} median {statistics.median(v):.4f} "
              f"max {v[-1]:.4f}")
    print(f"paired B/A: min {min(ratios):.3f} median {statistics.median(ratios):.3f} "
          f"max {max(ratios):.3f} ({rounds} pairs)")


if __name__ == "__main__":
    main()
