"""Monte Carlo of the 4-D controller from Python, plotted with matplotlib.

    python examples/python/monte_carlo.py [RUNS] [OUT.png]

Flies examples/nav/monte-carlo.toml RUNS times (default 200) on all cores and plots the
arrival-error histogram beside the nominal run's airspeed against distance to go.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import skyward  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = HERE.parent / "nav" / "monte-carlo.toml"


def main(runs=200, out="monte-carlo.png"):
    summary = skyward.nav.batch(SCENARIO, runs=runs, seed=1)
    print(
        f"{summary['completed_runs']} of {summary['requested_runs']} runs: "
        f"mean error {summary['mean_error_s']:+.2f} s, sd {summary['sd_error_s']:.2f} s, "
        f"worst {summary['worst_error_s']:.2f} s"
    )
    errors = skyward.nav.batch_errors(SCENARIO, runs=runs, seed=1)
    _, history = skyward.nav.run(SCENARIO)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.hist(errors, bins=15)
    a.set_xlabel("arrival error, s (+ late)")
    a.set_ylabel("runs")
    a.set_title(f"arrival error, {len(errors)} runs (seed 1)")
    b.plot(history["distance_to_go_nmi"], history["cas_kt"], label="CAS")
    b.invert_xaxis()
    b.set_xlabel("distance to go, nmi")
    b.set_ylabel("CAS, kt")
    b.set_title("nominal run: airspeed")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"plot: {out}")
    return summary


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200, sys.argv[2] if len(sys.argv) > 2 else "monte-carlo.png")
