"""Ray: the batch on a local 2-worker Ray equals the local batch and the CLI bit for bit."""

import os

import pytest

import skyward

ray = pytest.importorskip("ray")


def test_ray_batch_equals_the_cli_batch(root, cli_json):
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    path = root / "examples" / "nav" / "monte-carlo.toml"
    code, j, _ = cli_json("nav", "batch", path, "--runs", 30, "--seed", 9)
    assert code == 0
    for chunk in (4, 11):
        r = skyward.distributed.nav_batch(path, runs=30, seed=9, num_cpus=2, chunk=chunk)
        assert r == j


def test_chunks_cover_every_index():
    assert skyward.distributed.chunks(10, 4) == [(0, 4), (4, 8), (8, 10)]
    with pytest.raises(ValueError):
        skyward.distributed.chunks(10, 0)


def test_ray_combat_batch_equals_the_cli_batch(root, cli_json):
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    path = root / "examples" / "combat" / "offensive.toml"
    code, j, _ = cli_json("combat", "batch", path, "--runs", 10, "--seed", 4)
    assert code == 0 and j["requested_runs"] == 10
    for chunk in (3, 10):
        r = skyward.distributed.combat_batch(path, runs=10, seed=4, num_cpus=2, chunk=chunk)
        assert r == j
