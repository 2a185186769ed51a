"""Return objects of the workbench: dicts for trims, modes and comparisons,
`Run` for a simulated manoeuvre (numpy arrays for the time series)."""

from __future__ import annotations

import json
from typing import Any, Dict, Iterable, List, Optional, Union

import numpy as np

from . import _awd
from ._awd import Manoeuvre, Vehicle

#: Model names `simulate` accepts.
SIMULATE_MODELS = tuple(_awd.MODELS)


def trim(
    vehicle: Vehicle,
    speed: float,
    yaw_rate: float,
    split: Optional[float] = None,
    tire_shape: str = "thin",
) -> Dict[str, Any]:
    """Solve a steady turn of the symbolic model.

    Parameters are the horizontal speed [m/s], the yaw rate [rad/s]
    (positive turning right), the front share of the drive torque [-]
    (default: the vehicle's) and the tire shape (``"thin"``, the paper's,
    or ``"toroidal"``). Returns the dict that ``awd trim --json`` prints:
    roll, steer, torques, power, wheel forces and slips and the balances,
    SI units (plus ``_deg`` copies of the angles), the same numbers.

    Raises `InputError` for a bad argument and `SolverError` when the trim
    does not converge. The GIL is released while it solves.
    """
    return json.loads(_awd.trim_json(vehicle, speed, yaw_rate, split, tire_shape))


def linearize(
    vehicle: Vehicle,
    speeds: Union[float, Iterable[float]],
    model: str = "symbolic",
    tire_shape: str = "thin",
) -> Dict[str, Any]:
    """Eigenvalues about straight running at each of `speeds` [m/s].

    `model` is ``"symbolic"`` (the Lagrangian model, exactly linearized)
    or ``"multibody"``, ``"multibody_equivalent"``,
    ``"multibody_torus_equivalent"`` (numerically, from the step map).
    Returns a dict with ``model``, ``speed_mps`` (array), and per speed, in
    lists: ``eigenvalues`` (complex arrays, one per conjugate pair with
    im >= 0, real part descending [1/s]), ``modes`` (names such as
    ``"weave"``, ``"wobble"``, ``"capsize"``), ``damping`` [-],
    ``frequency_hz`` [Hz] and ``errors`` (None, or why that speed failed:
    its lists are then empty), as ``awd linearize --json``.
    """
    if np.ndim(speeds) == 0:
        speeds = [float(speeds)]  # type: ignore[arg-type]
    speed_list = [float(s) for s in np.asarray(speeds, dtype=float).ravel()]
    report = json.loads(_awd.linearize_json(vehicle, speed_list, model, tire_shape))
    rows = report["speeds"]
    return {
        "model": report["model"],
        "speed_mps": np.array([r["speed_mps"] for r in rows], dtype=float),
        "eigenvalues": [
            np.array([complex(e["re"], e["im"]) for e in r["eigenvalues"]], dtype=complex)
            for r in rows
        ],
        "modes": [[e["mode"] for e in r["eigenvalues"]] for r in rows],
        "damping": [np.array([e["damping"] for e in r["eigenvalues"]], dtype=float) for r in rows],
        "frequency_hz": [
            np.array([e["frequency_hz"] for e in r["eigenvalues"]], dtype=float) for r in rows
        ],
        "errors": [r.get("error") for r in rows],
    }


class Run:
    """A finished run of a manoeuvre on one model, as ``awd simulate`` reports it.

    Attributes
    ----------
    model, manoeuvre : str
        Model and manoeuvre names.
    status : str
        ``"ok"`` or the failure's status word (``"capsized"``, ``"diverged"``,
        ``"step_failure"``, ``"tire_lost"``, ...). A failed run is a result,
        not an exception; its samples stop at the failure.
    failure_time_s : float or None
        When it failed [s].
    failure_message : str or None
        Why it failed.
    sim_time_s, wall_time_s : float
        Simulated and wall-clock time [s].
    front_split : float
        The drive split used [-].
    warnings : list of str
        Adjustments the model made to the data, with the amounts.
    metrics : dict or None
        The run's metrics as in ``awd compare``'s ``summary.json`` (peak
        roll and steer, final state, path curvature, loads, slip energy,
        peak slips, balance residuals); None when the run has no sample.
    columns : dict of str to numpy.ndarray
        The time series, the columns and names of ``timeseries.csv``.
    summary : dict
        Everything above except the columns, as JSON-ready data.
    """

    __slots__ = (
        "model",
        "manoeuvre",
        "status",
        "failure_time_s",
        "failure_message",
        "sim_time_s",
        "wall_time_s",
        "real_time_factor",
        "front_split",
        "warnings",
        "metrics",
        "columns",
        "summary",
    )

    def __init__(self, summary: Dict[str, Any], case: Dict[str, Any], columns: Dict[str, np.ndarray]):
        self.summary = dict(summary, metrics=case.get("metrics"))
        self.model: str = summary["model"]
        self.manoeuvre: str = summary["manoeuvre"]
        self.status: str = summary["status"]
        self.failure_time_s: Optional[float] = summary["failure_time_s"]
        self.failure_message: Optional[str] = summary["failure_message"]
        self.sim_time_s: float = summary["sim_time_s"]
        self.wall_time_s: float = summary["wall_time_s"]
        self.real_time_factor: Optional[float] = summary["real_time_factor"]
        self.front_split: float = summary["front_split"]
        self.warnings: List[str] = list(summary.get("warnings", []))
        self.metrics: Optional[Dict[str, Any]] = case.get("metrics")
        self.columns: Dict[str, np.ndarray] = columns

    @property
    def ok(self) -> bool:
        """Whether the run reached the end of the manoeuvre."""
        return self.status == "ok"

    def to_pandas(self):  # -> pandas.DataFrame
        """The time series as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.columns)

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()), ()))

    def __repr__(self) -> str:
        fail = "" if self.ok else f", failure_time_s={self.failure_time_s}"
        return (
            f"Run(model={self.model!r}, manoeuvre={self.manoeuvre!r}, "
            f"status={self.status!r}{fail}, samples={len(self)})"
        )


def simulate(vehicle: Vehicle, manoeuvre: Manoeuvre, model: str = "symbolic") -> Run:
    """Run `manoeuvre` on `model` and return the `Run`.

    `model` is one of `awd.MODELS`: ``"symbolic"`` (the paper's model;
    toroidal tires when the manoeuvre says ``tire_shape = "toroidal"``),
    ``"symbolic_toroidal"``, ``"multibody_equivalent"``, ``"multibody"``.
    The samples, status and metrics are those of ``awd simulate`` and
    ``awd compare`` for the same files. Raises `InputError` for an unknown
    model, a manoeuvre the model refuses, or one over the run budget. The
    GIL is released during the run, so threads run in parallel.
    """
    summary, case, cols = _awd.simulate_raw(vehicle, manoeuvre, model)
    return Run(json.loads(summary), json.loads(case), dict(cols))


def compare(vehicle: Vehicle, manoeuvre: Manoeuvre) -> Dict[str, Any]:
    """Run `manoeuvre` on every model and compare them (``awd compare``).

    Returns a dict keyed ``"<candidate> vs <reference>"`` (e.g.
    ``"symbolic vs multibody_equivalent"``): the errors of the candidate
    model against the reference on their common time base (``roll``,
    ``steer``, ``yaw_rate``, ``fz_rear``, ``fz_front``: rms, max and
    normalized; ``trajectory``: distances [m] and heading [rad]), or
    ``{"error": message}`` when the two could not be compared (a run that
    failed too early). ``"runs"`` holds each model's status and metrics.
    """
    out = json.loads(_awd.compare_json(vehicle, manoeuvre))
    result: Dict[str, Any] = {}
    for c in out["comparisons"]:
        r = c["result"]
        key = f"{c['candidate']} vs {c['reference']}"
        result[key] = r["Ok"] if "Ok" in r else {"error": r.get("Err")}
    result["runs"] = {c["model"]: c for c in out["cases"]}
    return result
