"""A parameter sweep without writing files: the F-15 STOL/MTD's 1-g specific excess power
against Mach at 30,000 ft for three weights, the aircraft edited in memory.

    python examples/python/perf_sweep.py [OUT.png]
"""

import sys

import numpy as np

import skyward


def main(out="perf_sweep.png", weights_lb=(30_000.0, 35_000.0, 45_000.0)):
    jet = skyward.Aircraft.from_path("f15-stol-simple")
    mach = np.round(np.arange(0.7, 1.55, 0.1), 2)
    ps = {}
    for w in weights_lb:
        jet["reference"]["weight_lb"] = w
        ps[w] = np.array([skyward.perf.point(aircraft=jet, mach=m, alt_ft=30_000, power="max-ab")
                          ["ps_fps"]["1"] for m in mach])
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for w, p in ps.items():
        ax.plot(mach, p, marker="o", label=f"W = {w:,.0f} lb")
    ax.set_xlabel("Mach")
    ax.set_ylabel("P_s at 1 g, ft/s")
    ax.set_title("f15-stol-simple, 30,000 ft, max afterburner, Case 3")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return mach, ps


if __name__ == "__main__":
    mach, ps = main(*sys.argv[1:2])
    for w, p in ps.items():
        print(f"{w:>8,.0f} lb: P_s(1 g) {p.min():.0f}…{p.max():.0f} ft/s")
