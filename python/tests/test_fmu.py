"""The FMI 3.0 co-simulation FMU (`awd fmu`, docs/fmu.md) through fmpy, an
independent importer: the model description validates, the FMU fed the
torques `awd simulate` applied reproduces `awd simulate`'s time series,
and bad input through the FMI interface is an FMI error status with a
logged message, never a crash of the importer.

Self-contained (no conftest fixtures), so it also runs as
`pytest --noconftest python/tests/test_fmu.py` in a venv without the
`awd` package."""

from __future__ import annotations

import csv
import math
import os
import re
import subprocess
from pathlib import Path

import pytest

fmpy = pytest.importorskip("fmpy")
np = pytest.importorskip("numpy")
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi3 import FMU3Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
VEHICLE_FILE = REPO / "fixtures" / "vehicles" / "paper_awd.toml"
MS_FILE = REPO / "fixtures" / "manoeuvres" / "minor_steer_torque.toml"
#: The agreement asked of the FMU against `awd simulate`, relative [-].
AGREEMENT_REL = 1e-9
#: The input torques, as `timeseries.csv` and the FMU name them.
INPUTS = ("tau_rear_nm", "tau_front_nm", "tau_steer_nm")
#: A steering torque that capsizes the paper's machine within seconds [N m].
CAPSIZE_STEER_NM = -100.0
#: Budget of steps to reach the capsize (20 s at 100 Hz) [-].
CAPSIZE_STEP_BUDGET = 2000

#: fmi3Status values (FMI 3.0 §2.2.3).
FMI3_DISCARD = 2
FMI3_ERROR = 3


def awd_binary() -> Path:
    """$AWD_BIN, else target/debug/awd (the FMU's cdylib lies beside it)."""
    env = os.environ.get("AWD_BIN")
    path = Path(env) if env else REPO / "target" / "debug" / "awd"
    if not path.is_file():
        pytest.skip("no awd binary: `cargo build -p awd-cli -p awd-fmu` or set AWD_BIN")
    return path


def awd(*args: str) -> str:
    p = subprocess.run(
        [str(awd_binary()), *args], cwd=REPO, capture_output=True, text=True, timeout=600
    )
    assert p.returncode == 0, f"awd {' '.join(args)} exited {p.returncode}: {p.stderr}"
    return p.stdout


def short_manoeuvre(tmp: Path, duration_s: float) -> Path:
    """mS cut to `duration_s` (the file's own text, one line changed)."""
    text = MS_FILE.read_text()
    line = "duration_s = 30.0"
    assert line in text
    out = tmp / f"ms_{duration_s:g}s.toml"
    out.write_text(text.replace(line, f"duration_s = {duration_s!r}"))
    return out


def make_fmu(tmp: Path, model: str, manoeuvre: Path) -> Path:
    tmp.mkdir(parents=True, exist_ok=True)
    out = tmp / f"{model}.fmu"
    awd("fmu", "--vehicle", str(VEHICLE_FILE), "--model", model,
        "--manoeuvre", str(manoeuvre), "--out", str(out))
    return out


def simulate_csv(tmp: Path, model: str, manoeuvre: Path) -> dict[str, np.ndarray]:
    out = tmp / f"sim_{model}"
    awd("simulate", "--vehicle", str(VEHICLE_FILE), "--model", model,
        "--manoeuvre", str(manoeuvre), "--out", str(out), "--json")
    with open(out / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) for r in body]) for i, name in enumerate(header)}


def applied_inputs(series: dict[str, np.ndarray]) -> np.ndarray:
    """The torques `awd simulate` applied over each control interval, as an
    fmpy input table: row k of timeseries.csv holds the inputs of the
    interval that ended at t_k, so the interval [t_k, t_k+1) gets row k+1's
    (the last row's repeated for the end). Every row is a control tick
    (mS records at its control rate)."""
    t = series["t_s"]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in INPUTS]
    table = np.zeros(len(t), dtype=dtype)
    table["time"] = t
    for n in INPUTS:
        table[n] = np.append(series[n][1:], series[n][-1])
    return table


def agreement(tmp: Path, model: str, manoeuvre: Path, built_as: str | None = None):
    """(worst relative difference, worst signal, samples, bit-equal fraction)
    of the FMU's outputs against `awd simulate --model MODEL`'s columns; the
    FMU built with `--model BUILT_AS` (default MODEL) and its `model`
    parameter set to MODEL."""
    fmu = make_fmu(tmp, built_as or model, manoeuvre)
    assert validate_fmu(str(fmu)) == []
    series = simulate_csv(tmp, model, manoeuvre)
    md = fmpy.read_model_description(str(fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    step = float(md.defaultExperiment.stepSize)
    result = fmpy.simulate_fmu(
        str(fmu),
        stop_time=series["t_s"][-1],
        output_interval=step,
        input=applied_inputs(series),
        output=outputs,
        start_values={"model": model},
    )
    assert len(result) == len(series["t_s"])
    worst, worst_name, equal, total = 0.0, "", 0, 0
    for name in outputs:
        a, b = result[name], series[name]
        diff = np.abs(a - b)
        scale = np.maximum(np.abs(b), np.finfo(float).tiny)
        rel = float(np.max(diff / scale))
        if rel > worst:
            worst, worst_name = rel, name
        equal += int(np.sum(a == b))
        total += len(a)
    return worst, worst_name, total, equal / total


def catalogue_models() -> list[str]:
    """The catalogue's models, as `awd fmu --help` lists them."""
    text = awd("fmu", "--help")
    names = re.findall(r"^\s+- (\w+):", text.split("--vehicle")[0], flags=re.M)
    assert "symbolic" in names and "multibody" in names, text
    return names


def test_validates_and_lists_every_signal_with_its_unit(tmp_path):
    """Reference: fmpy.validate_fmu (schema, names, start values, units,
    model structure) and the signal table's columns in timeseries.csv.
    Bug caught: an invalid model description, an output missing or
    without unit/description, a unit not in UnitDefinitions."""
    fmu = make_fmu(tmp_path, "symbolic", short_manoeuvre(tmp_path, 0.1))
    assert validate_fmu(str(fmu)) == []
    md = fmpy.read_model_description(str(fmu))
    series = simulate_csv(tmp_path, "symbolic", short_manoeuvre(tmp_path, 0.1))
    outputs = {v.name: v for v in md.modelVariables if v.causality == "output"}
    expected = [c for c in series if c != "t_s" and c not in INPUTS]
    # The CSV may carry the model's own extra columns after the observation.
    assert list(outputs) == expected[: len(outputs)]
    units = {u.name for u in md.unitDefinitions}
    for v in outputs.values():
        assert v.unit in units and v.description, v.name
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs == list(INPUTS)
    assert md.coSimulation.modelIdentifier == "awd_fmu"
    assert float(md.defaultExperiment.stepSize) == 0.01


def test_symbolic_fmu_reproduces_awd_simulate_of_ms(tmp_path):
    """Reference: `awd simulate` of the paper's mS manoeuvre (30 s), whose
    applied torques the FMU is fed at the control period. Bug caught: the
    FMU building its model apart from the catalogue, stepping by the
    importer's rounded step instead of the fixed one, holding an input one
    interval late, or an output mapped to the wrong signal."""
    worst, name, samples, equal = agreement(tmp_path, "symbolic", MS_FILE)
    print(f"symbolic mS: {samples} samples, worst relative {worst:.3g} ({name}), "
          f"bit-equal {equal:.4%}")
    assert worst <= AGREEMENT_REL, name


def test_every_model_reproduces_awd_simulate_of_ms(tmp_path):
    """Reference: `awd simulate --model M` of mS (30 s) for every model of
    the catalogue. Bug caught: a model (the multibody machine, a toroidal
    one) built differently in the FMU than in a run."""
    bad = []
    for model in catalogue_models():
        worst, name, samples, equal = agreement(tmp_path / model, model, MS_FILE)
        print(f"{model} mS: {samples} samples, worst relative {worst:.3g} {name}, "
              f"bit-equal {equal:.4%}")
        if worst > AGREEMENT_REL:
            bad.append((model, name, worst))
    assert not bad


def test_the_model_parameter_switches_the_model(tmp_path):
    """Reference: `awd simulate --model multibody` of mS. Bug caught: the
    String parameter `model` ignored (the FMU built for the symbolic model
    stepping it all the same) or set after the model was built."""
    worst, name, _, _ = agreement(tmp_path, "multibody", MS_FILE, built_as="symbolic")
    assert worst <= AGREEMENT_REL, name


class Slave:
    """An instance of the FMU driven call by call, its log captured."""

    def __init__(self, fmu: Path, tmp: Path):
        self.dir = fmpy.extract(str(fmu), unzipdir=str(tmp / "unzipped"))
        self.md = fmpy.read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.step = float(self.md.defaultExperiment.stepSize)
        self.log: list[tuple[int, str]] = []
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="test")
        self.fmu.instantiate(logMessage=self._log)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def _log(self, env, status, category, message):
        self.log.append((status, message.decode()))

    def refused(self, call, status=FMI3_ERROR) -> str:
        """Run `call`, expect it refused with `status`; the message logged."""
        before = len(self.log)
        with pytest.raises(FMICallException) as e:
            call()
        assert e.value.status == status
        new = self.log[before:]
        assert new and new[-1][0] == status, new
        return new[-1][1]

    def step_once(self):
        self.fmu.doStep(self.t, self.step)
        self.t += self.step


@pytest.fixture()
def slave(tmp_path):
    fmu = make_fmu(tmp_path, "symbolic", short_manoeuvre(tmp_path, 1.0))
    s = Slave(fmu, tmp_path)
    yield s
    s.fmu.freeInstance()


def test_bad_value_references_and_values_are_errors_with_a_message(slave):
    """Reference: FMI 3.0 §2.2.3 (fmi3Error: the call was refused).
    Bug caught: an unknown value reference read out of bounds, a NaN or an
    out-of-range torque reaching the integrator, an output or the time
    written, a step of another size accepted, a panic unwinding into fmpy."""
    s = slave
    last = max(s.vr.values())
    assert "value reference" in s.refused(lambda: s.fmu.getFloat64([last + 1]))
    assert "value reference" in s.refused(lambda: s.fmu.setFloat64([last + 7], [1.0]))
    assert "cannot be set" in s.refused(lambda: s.fmu.setFloat64([s.vr["roll_rad"]], [0.1]))
    assert "not finite" in s.refused(
        lambda: s.fmu.setFloat64([s.vr["tau_steer_nm"]], [math.nan]))
    assert s.fmu.getFloat64([s.vr["tau_steer_nm"]]) == [0.0]
    s.fmu.setFloat64([s.vr["tau_steer_nm"]], [1e6])
    assert "tau_steer" in s.refused(s.step_once)
    s.fmu.setFloat64([s.vr["tau_steer_nm"]], [0.0])
    assert "fixed step" in s.refused(lambda: s.fmu.doStep(0.0, 2 * s.step))
    assert "not allowed in state Step" in s.refused(
        lambda: s.fmu.setFloat64([s.vr["initial_speed_mps"]], [10.0]))
    # Still usable: a good step after the refusals.
    s.step_once()
    assert s.fmu.getFloat64([s.vr["time"]])[0] == pytest.approx(s.step)


def test_a_failed_model_discards_the_step_then_refuses_until_reset(slave):
    """Reference: FMI 3.0 §4.2.1 (fmi3Discard with terminateSimulation: the
    step could not be completed) and the plant's own failure status.
    Bug caught: a capsize reported as fmi3OK, a step after the failure
    integrating on, fmi3Reset not giving a fresh start."""
    s = slave
    s.fmu.setFloat64([s.vr["tau_steer_nm"]], [CAPSIZE_STEER_NM])
    for _ in range(CAPSIZE_STEP_BUDGET):
        try:
            s.step_once()
        except FMICallException as e:
            assert e.status == FMI3_DISCARD
            break
    else:
        pytest.fail(f"no failure within {CAPSIZE_STEP_BUDGET} steps")
    assert s.log[-1][0] == FMI3_DISCARD and "capsized" in s.log[-1][1], s.log[-1]
    assert "after the model failed" in s.refused(s.step_once)
    s.fmu.reset()
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.t = 0.0
    s.step_once()
    assert abs(s.fmu.getFloat64([s.vr["roll_rad"]])[0]) < 1e-6
