"""Trim and linearization against the CLI's JSON (to 1e-12) and their errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

import awd
from conftest import VEHICLE_FILE, cli_json

#: Agreement asked of the package with the CLI [relative, and absolute near 0].
TOL = 1e-12


def assert_same(py, cli, path="trim"):
    """Every number of `cli` equals the package's within TOL; same keys."""
    if isinstance(cli, dict):
        assert set(py) == set(cli), path
        for k in cli:
            assert_same(py[k], cli[k], f"{path}.{k}")
    elif isinstance(cli, list):
        assert len(py) == len(cli), path
        for i, (a, b) in enumerate(zip(py, cli)):
            assert_same(a, b, f"{path}[{i}]")
    elif isinstance(cli, float):
        assert math.isclose(py, cli, rel_tol=TOL, abs_tol=TOL), (path, py, cli)
    else:
        assert py == cli, path


@pytest.mark.parametrize(
    "speed,yaw_rate,split,shape",
    [(15.0, 0.075, None, "thin"), (20.0, -0.1, 0.4, "thin"), (15.0, 0.075, 0.2, "toroidal")],
)
def test_trim_equals_the_cli(vehicle, speed, yaw_rate, split, shape):
    args = ["trim", "--vehicle", str(VEHICLE_FILE), "--speed", repr(speed),
            "--yaw-rate", repr(yaw_rate), "--tire-shape", shape, "--json"]
    if split is not None:
        args += ["--split", repr(split)]
    assert_same(awd.trim(vehicle, speed, yaw_rate, split=split, tire_shape=shape), cli_json(*args))


def test_trim_follows_the_vehicle(vehicle):
    a = awd.trim(vehicle, 15.0, 0.075)
    b = awd.trim(vehicle.replace({"drive.front_split": 0.5}), 15.0, 0.075)
    assert a["front_split"] == vehicle["drive.front_split"]
    assert b["front_split"] == 0.5


def test_trim_bad_arguments(vehicle):
    with pytest.raises(awd.InputError, match=r"argument `speed` = -1(\.0)?: must be a positive number"):
        awd.trim(vehicle, -1.0, 0.075)
    with pytest.raises(awd.InputError, match="argument `split`"):
        awd.trim(vehicle, 15.0, 0.075, split=1.5)
    with pytest.raises(awd.InputError, match="tire_shape"):
        awd.trim(vehicle, 15.0, 0.075, tire_shape="square")
    with pytest.raises(TypeError):
        awd.trim(vehicle, "fast", 0.075)


def test_trim_that_cannot_converge_is_a_solver_error(vehicle):
    # A turn far beyond the tires' grip at this speed.
    with pytest.raises(awd.SolverError, match="trim at 30"):
        awd.trim(vehicle, 30.0, 3.0)


def test_linearize_equals_the_cli(vehicle):
    speeds = [4.0, 10.0, 25.0]
    cli = cli_json("linearize", "--vehicle", str(VEHICLE_FILE), "--speeds",
                   ",".join(map(repr, speeds)), "--json")
    py = awd.linearize(vehicle, np.array(speeds))
    assert py["model"] == cli["model"]
    np.testing.assert_array_equal(py["speed_mps"], speeds)
    for i, row in enumerate(cli["speeds"]):
        ev = py["eigenvalues"][i]
        assert ev.dtype == np.complex128
        assert len(ev) == len(row["eigenvalues"])
        for e, c in zip(ev, row["eigenvalues"]):
            assert math.isclose(e.real, c["re"], rel_tol=TOL, abs_tol=TOL)
            assert math.isclose(e.imag, c["im"], rel_tol=TOL, abs_tol=TOL)
        assert py["modes"][i] == [c["mode"] for c in row["eigenvalues"]]
        assert py["errors"][i] is None
    assert {"weave", "capsize"} <= set(py["modes"][1])


def test_linearize_bad_arguments(vehicle):
    with pytest.raises(awd.InputError, match="every speed must be a positive number"):
        awd.linearize(vehicle, [10.0, 0.0])
    with pytest.raises(awd.InputError, match="argument `model`"):
        awd.linearize(vehicle, [10.0], model="bicycle")
    assert awd.linearize(vehicle, 10.0)["speed_mps"].shape == (1,)


def test_linearize_refuses_the_light_wheel_that_simulate_refuses(vehicle):
    """Reference: the work budget's rule on a running start, which
    `simulate` applies before the first step. Bug caught: the multibody
    linearization settling a wheel too light for the 1 ms step and
    reporting a failed speed instead of the named refusal."""
    light = vehicle.replace({"wheels.rear.spin_inertia": 1e-4})
    with pytest.raises(awd.InputError, match=r"`wheels.rear.spin_inertia` = 0.0001.*spin_inertia ≥"):
        awd.linearize(light, [15.0], model="multibody_equivalent")
