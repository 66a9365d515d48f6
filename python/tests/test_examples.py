"""The examples in examples/python run and say what they claim."""

import importlib.util

import pytest


def load(root, name):
    spec = importlib.util.spec_from_file_location(name, root / "examples" / "python" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_monte_carlo_example_plots(root, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "mc.png"
    summary = load(root, "monte_carlo").main(runs=8, out=str(out))
    assert summary["completed_runs"] == 8
    assert out.stat().st_size > 10_000


def test_ray_example_matches_local(root):
    pytest.importorskip("ray")
    local, on_ray = load(root, "ray_batch").main(runs=8)
    assert local == on_ray


def test_perf_sweep_example_plots(root, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "sweep.png"
    mach, ps = load(root, "perf_sweep").main(out=str(out))
    assert out.stat().st_size > 10_000
    light, mid, heavy = ps.values()
    # At every Mach the lighter aircraft has the more excess power, and P_s·W = (T − D)·V
    # falls with weight too (the induced drag grows with the lift, i.e. with W).
    assert (light > mid).all() and (mid > heavy).all()
    assert (30_000 * light > 35_000 * mid).all() and (35_000 * mid > 45_000 * heavy).all()


def test_aml_env_example_flies_an_episode(root):
    pytest.importorskip("gymnasium")
    total, s = load(root, "aml_env").main(seed=1)
    # The return with weights +1/-1 is the summary's offensive-time difference.
    assert total == s["attacker"]["offensive_time_s"] - s["target"]["offensive_time_s"]
    assert s["steps"] > 0
