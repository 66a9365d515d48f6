"""707 trim and flights, 4-D navigation runs and batches: the CLI's JSON keys and values."""

import pathlib
import threading
import time

import numpy as np
import pytest

import skyward


def test_trim_equals_the_cli(cli_json):
    t = skyward.b707.trim(alt_ft=30000, mach=0.8)
    code, j, _ = cli_json("b707", "trim", "--alt-ft", 30000, "--mach", 0.8)
    assert code == 0 and t == j
    # Trimmed: thrust balances drag in level flight (independent of the report's layout).
    assert t["converged"] and abs(t["thrust_lbf"] - t["drag_lbf"]) / t["drag_lbf"] < 1e-3


def test_trim_bad_flag_is_the_cli_message(cli_json):
    with pytest.raises(skyward.DataError) as e:
        skyward.b707.trim(alt_ft=90000, mach=0.8)
    code, _, err = cli_json("b707", "trim", "--alt-ft", 90000, "--mach", 0.8)
    assert code == 2 and str(e.value) in err and "--alt-ft" in str(e.value)


def test_nav_run_equals_the_cli(root, cli_json):
    path = root / "examples" / "nav" / "test-1a.toml"
    summary, history = skyward.nav.run(path)
    code, j, _ = cli_json("nav", "run", path)
    assert code == 0 and summary == j
    assert abs(summary["arrival_error_s"]) < 0.01
    # Columns named as the CSV's, monotonic time, distance to go shrinking to the fix.
    assert list(history)[:3] == ["time_s", "distance_to_go_nmi", "altitude_ft"]
    assert np.all(np.diff(history["time_s"]) > 0)
    assert history["distance_to_go_nmi"][0] > history["distance_to_go_nmi"][-1]


def test_scenario_as_an_edited_dict(root, cli_json, tmp_path):
    path = root / "examples" / "nav" / "test-1a.toml"
    d = skyward.load_toml(path)
    d["waypoint"]["assigned_time_s"] = d["waypoint"]["assigned_time_s"] + 30.0
    summary, _ = skyward.nav.run(d, base_dir=path.parent)
    assert summary["ata_s"] == d["waypoint"]["assigned_time_s"]
    assert abs(summary["arrival_error_s"]) < 1.0
    d["waypoint"]["no_such_field"] = 1
    with pytest.raises(skyward.DataError) as e:
        skyward.nav.run(d, base_dir=path.parent)
    assert "no_such_field" in str(e.value) and "<toml>:" in str(e.value)


def test_bad_file_names_file_line_and_field(tmp_path, cli_json, root):
    text = (root / "examples" / "nav" / "test-1a.toml").read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("assigned_time_s", "assigned_time_sec", 1))
    with pytest.raises(skyward.DataError) as e:
        skyward.nav.run(bad)
    code, _, err = cli_json("nav", "run", bad)
    assert code == 2 and str(e.value) in err
    assert f"{bad}:" in str(e.value)


def test_fly_equals_the_cli(root, cli_json):
    path = root / "examples" / "b707" / "cruise-1h.toml"
    if not path.exists():
        pytest.skip("no cruise-1h example")
    summary, history = skyward.b707.fly(path)
    code, j, _ = cli_json("b707", "fly", path)
    assert code == 0 and summary == j
    assert history["time_s"][-1] == pytest.approx(summary["final_time_s"])


def test_nav_batch_equals_the_cli_bit_for_bit(root, cli_json):
    path = root / "examples" / "nav" / "monte-carlo.toml"
    b = skyward.nav.batch(path, runs=24, seed=5)
    code, j, _ = cli_json("nav", "batch", path, "--runs", 24, "--seed", 5)
    assert code == 0 and b == j
    chunks = [skyward.nav.batch_chunk(path, a, c, 5) for a, c in skyward.distributed.chunks(24, 5)]
    assert skyward.nav.batch_merge(24, 5, chunks[::-1]) == b
    with pytest.raises(skyward.DataError):
        skyward.nav.batch_merge(24, 5, chunks[1:])
    errors = skyward.nav.batch_errors(path, runs=24, seed=5)
    assert errors.mean() == pytest.approx(b["mean_error_s"], rel=1e-12)
    assert abs(errors).max() == b["worst_error_s"]


def test_long_calls_release_the_gil(root):
    """While one thread is inside a flight, the main thread keeps running Python: with the
    GIL held it could not run at all until the flight returned. (The wall-clock figure, two
    flights on two threads against one, is printed for the closing note, not asserted: the
    test machine's cores are shared.)"""
    path = root / "examples" / "nav" / "test-1a.toml"
    skyward.nav.run(path)
    t = time.perf_counter()
    skyward.nav.run(path)
    one = time.perf_counter() - t
    progress = 0
    th = threading.Thread(target=skyward.nav.run, args=(path,))
    th.start()
    while th.is_alive():
        progress += 1
    th.join()
    assert progress > 10_000, progress
    threads = [threading.Thread(target=skyward.nav.run, args=(path,)) for _ in range(2)]
    t = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    two = time.perf_counter() - t
    print(f"one flight {one * 1e3:.0f} ms, two flights on two threads {two * 1e3:.0f} ms")
