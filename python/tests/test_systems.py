"""perf point/envelope, combat run/batch, nesc run: the CLI's JSON keys and CSV columns, the
same values bit for bit, and bad input raising with the CLI's message."""

import csv
import json
import math

import numpy as np
import pytest

import skyward


def read_csv(path):
    """A CSV file as a dict of float arrays keyed by its header."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def test_perf_point_equals_the_cli(cli_json):
    p = skyward.perf.point(mach=0.9, alt_ft=30000, power="mil")
    code, j, _ = cli_json("perf", "point", "--mach", 0.9, "--alt-ft", 30000, "--power", "mil")
    assert code == 0 and p == j
    # Independent physics: the climb rate is P_s(1 g) in ft/min, the level acceleration
    # g·P_s/V with V = M·a at 30,000 ft pressure altitude (ISA: T = 288.15 − 6.5·9.144 K,
    # a = √(γ·R·T)).
    assert p["climb_rate_ft_min"] == pytest.approx(60.0 * p["ps_fps"]["1"], rel=1e-12)
    v_fps = 0.9 * math.sqrt(1.4 * 287.05287 * (288.15 - 6.5 * 9.144)) / 0.3048
    assert p["level_acceleration_fps2"] == pytest.approx(32.174 * p["ps_fps"]["1"] / v_fps, rel=1e-4)
    # Case 3 (optimum nozzle) is at least Case 1 at the same point.
    p1 = skyward.perf.point(mach=0.9, alt_ft=30000, power="mil", case=1, load_factor=2.5)
    code, j1, _ = cli_json("perf", "point", "--mach", 0.9, "--alt-ft", 30000, "--power", "mil",
                           "--case", 1, "--load-factor", 2.5)
    assert code == 0 and p1 == j1 and "ps_at_load_factor_fps" in p1
    assert p["ps_fps"]["1"] >= p1["ps_fps"]["1"]


def test_perf_point_bad_input_is_the_cli_message(cli_json):
    with pytest.raises(skyward.DataError) as e:
        skyward.perf.point(mach=3.5, alt_ft=30000, power="mil")
    code, _, err = cli_json("perf", "point", "--mach", 3.5, "--alt-ft", 30000, "--power", "mil")
    assert code == 2 and str(e.value) in err and "--mach" in str(e.value)
    with pytest.raises(skyward.DataError) as e:
        skyward.perf.point(mach=0.9, alt_ft=30000, power="full")
    assert "--power" in str(e.value)
    with pytest.raises(skyward.DataError) as e:
        skyward.perf.point(mach=0.9, alt_ft=30000, power="mil", aircraft="b707-320b")
    code, _, err = cli_json("perf", "point", "--mach", 0.9, "--alt-ft", 30000, "--power", "mil",
                            "--aircraft", "b707-320b")
    assert code == 2 and str(e.value) in err


def test_perf_envelope_tables_equal_the_cli_csvs(cli_json, tmp_path):
    args = dict(power="mil", mach_steps=5, alt_steps=4, load_factors=[1, 5],
                doghouse_alt_ft=[10000], doghouse_steps=5)
    env = skyward.perf.envelope(**args)
    files = {k: tmp_path / f"{k}.csv" for k in ("grid", "envelope", "doghouse")}
    code, _, err = cli_json("perf", "envelope", "--power", "mil", "--mach-steps", 5,
                            "--alt-steps", 4, "--load-factors", "1,5", "--doghouse-alt-ft", 10000,
                            "--doghouse-steps", 5, "--csv", files["grid"], "--envelope-csv",
                            files["envelope"], "--doghouse-csv", files["doghouse"], "--quiet",
                            json_flag=False)
    assert code == 0, err
    for table, path in files.items():
        want = read_csv(path)
        assert list(env[table]) == list(want), table
        for column, values in want.items():
            np.testing.assert_array_equal(env[table][column], values, err_msg=f"{table}.{column}")
    g = env["grid"]
    # 5 Mach × 4 altitudes × 2 load factors × 3 Cases, minus the cells without a balance.
    assert 0 < len(g["mach"]) <= 5 * 4 * 2 * 3
    assert set(np.unique(g["case"])) <= {1.0, 2.0, 3.0}
    # P_s falls with load factor at a fixed cell (more induced drag).
    one = (g["load_factor"] == 1) & (g["case"] == 3)
    five = (g["load_factor"] == 5) & (g["case"] == 3)
    ps1 = {(m, h): p for m, h, p in zip(g["mach"][one], g["altitude_ft"][one], g["ps_fps"][one])}
    for m, h, p5 in zip(g["mach"][five], g["altitude_ft"][five], g["ps_fps"][five]):
        assert ps1[(m, h)] > p5


def test_combat_run_equals_the_cli(root, cli_json, tmp_path):
    path = root / "examples" / "combat" / "offensive.toml"
    summary, history = skyward.combat.run(path)
    code, j, _ = cli_json("combat", "run", path)
    assert code == 0 and summary == j
    csv_path = tmp_path / "h.csv"
    code, _, _ = cli_json("combat", "run", path, "--csv", csv_path)
    want = read_csv(csv_path)
    assert list(history) == list(want)
    for column, values in want.items():
        np.testing.assert_array_equal(history[column], values, err_msg=column)
    # The run flies to t_end = 120 s; the offensive time accumulates to the summary's.
    assert summary["completed"] and summary["duration_s"] == 120.0
    assert history["a_offensive_time_s"][-1] == pytest.approx(summary["attacker"]["offensive_time_s"], abs=0.07)
    # Range from the positions (independent of the range column).
    r = np.hypot(np.hypot(history["t_x_ft"] - history["a_x_ft"], history["t_y_ft"] - history["a_y_ft"]),
                 history["t_altitude_ft"] - history["a_altitude_ft"])
    np.testing.assert_allclose(r, history["range_ft"], rtol=1e-9)


def test_combat_batch_equals_the_cli_and_chunks_merge(root, cli_json):
    path = root / "examples" / "combat" / "offensive.toml"
    b = skyward.combat.batch(path, runs=12, seed=3)
    code, j, _ = cli_json("combat", "batch", path, "--runs", 12, "--seed", 3)
    assert code == 0 and b == j
    assert b["requested_runs"] == 12 and b["seed"] == 3
    parts = [skyward.combat.batch_chunk(path, a, c, 3) for a, c in skyward.distributed.chunks(12, 5)]
    assert skyward.combat.batch_merge(12, 3, parts[::-1]) == b
    with pytest.raises(skyward.DataError):
        skyward.combat.batch_merge(12, 3, parts[:-1])
    assert skyward.combat.batch_plan(path) == (1000, 7)  # the CLI's default runs, the file's seed
    with pytest.raises(skyward.DataError) as e:
        skyward.combat.batch(path, runs=0)
    code, _, err = cli_json("combat", "batch", path, "--runs", 0)
    assert code == 2 and str(e.value) in err


def test_combat_bad_engagement_is_the_cli_message(root, cli_json, tmp_path):
    text = (root / "examples" / "combat" / "offensive.toml").read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("t_end_s", "t_end_sec", 1))
    with pytest.raises(skyward.DataError) as e:
        skyward.combat.run(bad)
    code, _, err = cli_json("combat", "run", bad)
    assert code == 2 and str(e.value) in err and f"{bad}:" in str(e.value)


def test_nesc_run_equals_the_cli(cli_json, tmp_path):
    report, history = skyward.nesc.run(1)
    csv_path = tmp_path / "case1.csv"
    code, j, _ = cli_json("nesc", "run", 1, "--csv", csv_path)
    assert code == 0
    for key in ("scenario", "title", "case", "completed", "samples", "final_state"):
        assert report[key] == j[key], key
    want = read_csv(csv_path)
    assert list(history) == list(want)
    for column, values in want.items():
        np.testing.assert_array_equal(history[column], values, err_msg=column)
    # Case 1 is a dragless sphere at rest: it falls; at the first 0.1 s sample it has fallen
    # ½·g·t² = 0.161 ft (g ≈ 32.17 ft/s², NASA's tools within ±0.01 ft).
    h = history["altitudeMsl_ft"]
    assert history["time"][1] == pytest.approx(0.1)
    assert h[0] - h[1] == pytest.approx(0.5 * 32.17 * 0.1 ** 2, abs=0.01)
    assert report["final_state"]["altitudeMsl_ft"] == h[-1]
    with pytest.raises(skyward.DataError) as e:
        skyward.nesc.run(11)
    code, _, err = cli_json("nesc", "run", 11)
    assert code == 2 and str(e.value) in err
