"""Shared fixtures: the repository, the CLI binary (built by the test command before pytest)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli_binary():
    path = os.environ.get("SKYWARD_BIN", str(ROOT / "target" / "release" / "skyward"))
    if not os.path.exists(path):
        pytest.skip(f"the CLI binary {path} is not built (cargo build --release)")
    return path


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli_json():
    """Run ``skyward ARGS --json`` and return the parsed JSON (the contract Python matches)."""

    def run(*args, json_flag=True):
        argv = [cli_binary(), *map(str, args)] + (["--json"] if json_flag else [])
        out = subprocess.run(argv, capture_output=True, text=True)
        parsed = json.loads(out.stdout) if json_flag and out.stdout.strip() else None
        return out.returncode, parsed, out.stderr

    return run
