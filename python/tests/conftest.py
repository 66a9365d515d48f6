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

    def run(*args):
        out = subprocess.run([cli_binary(), *map(str, args), "--json"], capture_output=True, text=True)
        return out.returncode, (json.loads(out.stdout) if out.stdout.strip() else None), out.stderr

    return run
