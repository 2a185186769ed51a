"""Vehicles and manoeuvres: load, replace, validate, with the loader's messages."""

from __future__ import annotations

import pickle
import re

import pytest

import awd
from conftest import MANOEUVRES, VEHICLE_FILE, run_cli

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None


def test_load_reads_the_file(vehicle):
    assert vehicle.name
    assert vehicle.origin == str(VEHICLE_FILE)
    if tomllib is not None:
        data = tomllib.loads(VEHICLE_FILE.read_text())
        assert vehicle["geometry.trail"] == data["geometry"]["trail"]
        assert vehicle.get("drive.front_split") == data["drive"]["front_split"]
        assert vehicle["tires.rear"] == data["tires"]["rear"]


def test_to_toml_round_trips(vehicle):
    again = awd.Vehicle.from_toml(vehicle.to_toml(), name=vehicle.origin)
    assert again == vehicle
    assert again.to_toml() == vehicle.to_toml()


def test_replace_sets_fields_and_leaves_the_original(vehicle):
    v = vehicle.replace({"steering.damper": 7.5, "drive.front_split": 0.3})
    assert v["steering.damper"] == 7.5
    assert v["drive.front_split"] == 0.3
    assert vehicle["steering.damper"] != 7.5
    assert v != vehicle
    # An integer where a float is expected is read as a file would read it.
    assert vehicle.replace({"drive.front_split": 0})["drive.front_split"] == 0.0


def bad_trail_text(value: str) -> str:
    """The vehicle file with the trail line set to `value`."""
    text = VEHICLE_FILE.read_text()
    out, n = re.subn(r"(?m)^trail = [^#\n]*", f"trail = {value} ", text)
    assert n == 1
    return out


def test_replace_is_validated_like_a_file(vehicle, tmp_path):
    with pytest.raises(awd.InputError) as replaced:
        vehicle.replace({"geometry.trail": -0.1})
    with pytest.raises(awd.InputError) as from_text:
        awd.Vehicle.from_toml(bad_trail_text("-0.1"), name=str(VEHICLE_FILE))
    assert str(replaced.value) == str(from_text.value)
    assert "field `geometry.trail` = -0.1" in str(replaced.value)
    # ... and the CLI prints the same message for that file.
    bad = tmp_path / "paper_awd.toml"
    bad.write_text(bad_trail_text("-0.1"))
    p = run_cli("trim", "--vehicle", str(bad), "--speed", "15", "--yaw-rate", "0.075", check=False)
    assert p.returncode == 1
    assert p.stderr.strip() == f"error: {str(from_text.value).replace(str(VEHICLE_FILE), str(bad))}"


def test_unknown_key_and_wrong_type_are_input_errors(vehicle):
    with pytest.raises(awd.InputError, match="unknown field `trial`"):
        vehicle.replace({"geometry.trial": 0.1})
    with pytest.raises(awd.InputError, match="geometry.trail"):
        vehicle.replace({"geometry.trail": "long"})
    with pytest.raises(awd.InputError, match="holds a string, not a table"):
        vehicle.replace({"name.first": 1})
    with pytest.raises(awd.InputError, match="non-empty"):
        vehicle.replace({"geometry..trail": 0.1})
    with pytest.raises(awd.InputError, match="no TOML form"):
        vehicle.replace({"geometry.trail": object()})
    with pytest.raises(KeyError):
        vehicle["geometry.nothing"]


def test_bad_files_are_input_errors(tmp_path):
    with pytest.raises(awd.InputError, match="cannot read the vehicle file"):
        awd.Vehicle.load(tmp_path / "missing.toml")
    with pytest.raises(awd.InputError, match="line 1"):
        awd.Vehicle.from_toml("name = ")
    with pytest.raises(awd.InputError, match="cannot read the manoeuvre file"):
        awd.Manoeuvre.load(tmp_path / "missing.toml")
    # A split sweep file is not a manoeuvre.
    with pytest.raises(awd.InputError, match="sweep"):
        awd.Manoeuvre.load(MANOEUVRES / "torque_split_sweep.toml")
    assert issubclass(awd.InputError, ValueError)
    assert issubclass(awd.SolverError, RuntimeError)


def test_manoeuvre_replace_validates(short_steer):
    assert short_steer.duration_s == 2.0
    m = short_steer.replace({"initial.speed_mps": 12.0, "rider.speed.target.value": 12.0})
    assert m["initial.speed_mps"] == 12.0
    assert m["rider.speed.target"] == {"kind": "constant", "value": 12.0}
    with pytest.raises(awd.InputError, match="duration_s"):
        short_steer.replace({"duration_s": -1.0})
    assert awd.Manoeuvre.from_toml(short_steer.to_toml(), name=short_steer.origin) == short_steer


def test_descriptions_pickle(vehicle, short_steer):
    assert pickle.loads(pickle.dumps(vehicle)) == vehicle
    assert pickle.loads(pickle.dumps(short_steer)) == short_steer
