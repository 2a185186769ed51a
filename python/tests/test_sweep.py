"""Sweeps: Dask against serial, failures kept as rows, and the CLI's
`awd sweep` (whole, sharded and merged) against the package's table."""

from __future__ import annotations

import json
import time

import numpy as np
import pandas as pd
import pytest

import awd
from conftest import VEHICLE_FILE, run_cli

#: The 16-point grid: 4 drive splits x 4 speeds (the speed loop's target follows).
SPLITS = [0.0, 0.2, 0.4, 0.6]
SPEEDS = [10.0, 12.0, 14.0, 16.0]
GRID = {"front_split": SPLITS, "speed_mps": SPEEDS}


class SplitSpeedRun:
    """A picklable run: the split on the vehicle, the speed as the start and the target."""

    def __init__(self, vehicle, manoeuvre):
        self.vehicle, self.manoeuvre = vehicle, manoeuvre

    def __call__(self, p):
        v = self.vehicle.replace({"drive.front_split": p["front_split"]})
        m = self.manoeuvre.replace({
            "initial.speed_mps": p["speed_mps"],
            "rider.speed.target.value": p["speed_mps"],
        })
        return awd.simulate(v, m)


def test_grid_points_order():
    pts = awd.grid_points({"a": [1, 2], "b": np.array([0.5, 0.25, 0.125])})
    assert pts[0] == {"a": 1, "b": 0.5} and pts[1] == {"a": 1, "b": 0.25} and pts[3]["a"] == 2
    assert type(pts[1]["b"]) is float
    assert awd.grid_points([{"x": 1}]) == [{"x": 1}]


def test_sixteen_runs_on_two_dask_workers_equal_sixteen_serial_runs(vehicle, short_steer):
    run = SplitSpeedRun(vehicle, short_steer)
    t0 = time.perf_counter()
    serial = awd.sweep(GRID, run, scheduler="serial")
    t1 = time.perf_counter()
    dask = awd.sweep(GRID, run, n_workers=2)
    t2 = time.perf_counter()
    print(f"\n16 runs: serial {t1 - t0:.2f} s, 2-worker LocalCluster {t2 - t1:.2f} s")
    assert len(serial) == 16 and (serial["status"] == "ok").all()
    pd.testing.assert_frame_equal(serial, dask)
    # The rows are the runs themselves, in grid order.
    one = run({"front_split": SPLITS[1], "speed_mps": SPEEDS[2]})
    row = serial.loc[1 * 4 + 2]
    assert row["front_split"] == SPLITS[1] and row["speed_mps"] == SPEEDS[2]
    assert row["slip_energy.total_j"] == one.metrics["slip_energy"]["total_j"]
    assert row["final_roll_rad"] == one.metrics["final_roll_rad"]
    assert list(serial.columns[:6]) == ["front_split", "speed_mps", "run", "status",
                                       "failure_time_s", "failure_message"]


def test_failures_are_kept_as_rows(vehicle, short_steer):
    def run(p):
        if p["x"] == 2:
            raise ZeroDivisionError("by design")
        return awd.Simulation(vehicle, short_steer)({"vehicle.drive.front_split": p["x"]})

    t = awd.sweep({"x": [0.5, 1.5, 2]}, run, scheduler="serial")
    assert list(t["status"]) == ["ok", "invalid_input", "error"]
    assert "field `drive.front_split` = 1.5" in t.loc[1, "failure_message"]
    assert t.loc[2, "failure_message"] == "ZeroDivisionError: by design"
    assert np.isnan(t.loc[1, "final_roll_rad"]) and not np.isnan(t.loc[0, "final_roll_rad"])


def plan_text(manoeuvre_file):
    return f"""\
vehicle = "{VEHICLE_FILE}"
manoeuvre = "{manoeuvre_file}"
model = "symbolic"

[[axis]]
key = "vehicle.drive.front_split"
values = [0.0, 0.5, 1.5]

[[axis]]
key = "manoeuvre.initial.speed_mps"
values = [12.0, 15.0]
"""


def test_cli_sweep_shards_merge_and_match_the_package(vehicle, short_steer, short_steer_file, tmp_path):
    plan = tmp_path / "plan.toml"
    plan.write_text(plan_text(short_steer_file))
    whole, s0, s1, merged = (tmp_path / d for d in ["whole", "s0", "s1", "merged"])
    p = run_cli("sweep", "--plan", str(plan), "--out", str(whole), check=False)
    assert p.returncode == 3, p.stderr  # the split of 1.5 is refused: a failed row
    run_cli("sweep", "--plan", str(plan), "--out", str(s0), "--shard", "0/2", check=False)
    run_cli("sweep", "--plan", str(plan), "--out", str(s1), "--shard", "1/2", check=False)
    assert len(json.loads((s0 / "sweep.json").read_text())["rows"]) == 3
    run_cli("sweep", "--merge", f"{s0},{s1}", "--out", str(merged), check=False)
    assert (merged / "table.csv").read_text() == (whole / "table.csv").read_text()
    bad = run_cli("sweep", "--merge", str(s0), "--out", str(tmp_path / "half"), check=False)
    assert bad.returncode == 1 and "is in no shard" in bad.stderr

    # Read as text and parse with float(): exact for shortest round-trip numbers.
    cli = pd.read_csv(whole / "table.csv", dtype=str, keep_default_na=False)
    grid = {"vehicle.drive.front_split": [0.0, 0.5, 1.5], "manoeuvre.initial.speed_mps": [12.0, 15.0]}
    py = awd.sweep(grid, awd.Simulation(vehicle, short_steer), scheduler="serial")
    assert list(cli.columns) == list(py.columns)
    assert list(cli["status"]) == list(py["status"]) == ["ok", "ok", "ok", "ok", "invalid_input", "invalid_input"]
    assert list(cli["failure_message"]) == list(py["failure_message"].fillna(""))
    numeric = [c for c in py.columns if c not in ("status", "failure_message")]
    for c in numeric:
        values = np.array([float(x) if x else np.nan for x in cli[c]])
        np.testing.assert_array_equal(values, py[c].to_numpy(float), err_msg=c)
