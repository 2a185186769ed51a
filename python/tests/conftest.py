"""Shared fixtures of the pytest suite: the repository, the `awd` CLI to
check the package against, and short manoeuvres (so the suite stays quick)."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

import awd

#: The repository root (python/tests/ -> ..).
REPO = Path(__file__).resolve().parents[2]
VEHICLE_FILE = REPO / "fixtures" / "vehicles" / "paper_awd.toml"
MANOEUVRES = REPO / "fixtures" / "manoeuvres"
#: Length of the shortened test manoeuvres [s]: past the lean-in pulse's start.
SHORT_DURATION_S = 2.0
#: A 2 s straight run at 15 m/s as a manoeuvre file: every model completes
#: it, quickly (the CLI tests of regress, compare and report.html).
SHORT_STRAIGHT = """name = "short"
description = "2 s straight"
duration_s = 2.0
output_rate_hz = 10.0
control_rate_hz = 100.0
[initial]
speed_mps = 15.0
[rider.speed]
target = { kind = "constant", value = 15.0 }
"""


def awd_binary() -> Path:
    """The CLI under comparison: $AWD_BIN, else target/release/awd, else target/debug/awd."""
    env = os.environ.get("AWD_BIN")
    candidates = [Path(env)] if env else []
    candidates += [REPO / "target" / "release" / "awd", REPO / "target" / "debug" / "awd"]
    for c in candidates:
        if c.is_file():
            return c
    pytest.skip("no awd binary: build it with `cargo build --release -p awd-cli` or set AWD_BIN")


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run the CLI from the repository root; output as text."""
    p = subprocess.run(
        [str(awd_binary()), *args], cwd=REPO, capture_output=True, text=True, timeout=600
    )
    if check and p.returncode != 0:
        raise AssertionError(f"awd {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def cli_json(*args: str):
    return json.loads(run_cli(*args).stdout)


@pytest.fixture(scope="session")
def vehicle() -> awd.Vehicle:
    return awd.Vehicle.load(VEHICLE_FILE)


@pytest.fixture(scope="session")
def short_steer(vehicle) -> awd.Manoeuvre:
    """The paper's minor steering-torque manoeuvre, cut to SHORT_DURATION_S."""
    m = awd.Manoeuvre.load(MANOEUVRES / "minor_steer_torque.toml")
    return m.replace({"duration_s": SHORT_DURATION_S})


@pytest.fixture()
def short_steer_file(short_steer, tmp_path) -> Path:
    """`short_steer` as a file, for the CLI."""
    f = tmp_path / "short_steer.toml"
    f.write_text(short_steer.to_toml())
    return f
