"""Parameter sweeps on Dask (``dask.distributed``): one run per point of a
grid, gathered into one pandas table with a row per run.

The table has the columns of ``awd sweep``'s ``table.csv``: the parameters
(in grid order), ``run`` (the point's number, also the index), ``status``,
``failure_time_s``, ``failure_message``, then every metric of the runs by
dotted name (``slip_energy.total_j``), sorted. A run that fails (capsized,
diverged) keeps its status; a point whose inputs are refused is a row with
status ``invalid_input`` and the message; a `run` that raises anything else
is a row with status ``error``. No row is dropped.
"""

from __future__ import annotations

import functools
import itertools
import math
import os
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np

from ._awd import InputError, Manoeuvre, Vehicle
from ._results import Run, simulate

#: Status of a point whose vehicle or manoeuvre changes were refused.
STATUS_INVALID_INPUT = "invalid_input"
#: Status of a point whose `run` raised an exception other than `InputError`.
STATUS_ERROR = "error"
#: Columns after the parameters, before the metrics (as ``awd sweep``).
FIXED_COLUMNS = ("run", "status", "failure_time_s", "failure_message")
#: Key prefixes of `Simulation` parameters (as in an ``awd sweep`` plan).
VEHICLE_PREFIX = "vehicle."
MANOEUVRE_PREFIX = "manoeuvre."

Grid = Union[Mapping[str, Iterable[Any]], Sequence[Mapping[str, Any]]]


def grid_points(grid: Grid) -> List[Dict[str, Any]]:
    """The points of a grid: a mapping of name -> values gives their
    Cartesian product, the first name varying slowest (as the axes of an
    ``awd sweep`` plan); a sequence of dicts is taken as the points."""
    if isinstance(grid, Mapping):
        names = list(grid)
        values = [_plain_list(grid[n]) for n in names]
        return [dict(zip(names, combo)) for combo in itertools.product(*values)]
    return [dict(p) for p in grid]


def _plain(x: Any) -> Any:
    """numpy scalars as Python numbers (for tables and TOML)."""
    return x.item() if isinstance(x, np.generic) else x


def _plain_list(values: Iterable[Any]) -> List[Any]:
    return [_plain(v) for v in (values.tolist() if isinstance(values, np.ndarray) else values)]


class Simulation:
    """A picklable `run` for `sweep`: each point's ``vehicle.<key>`` and
    ``manoeuvre.<key>`` parameters replace those fields (validated as
    files), then the manoeuvre runs on `model`.

    >>> run = awd.Simulation(vehicle, manoeuvre)
    >>> run({"vehicle.drive.front_split": 0.3, "manoeuvre.initial.speed_mps": 12.0})
    """

    def __init__(self, vehicle: Vehicle, manoeuvre: Manoeuvre, model: str = "symbolic"):
        self.vehicle = vehicle
        self.manoeuvre = manoeuvre
        self.model = model

    def __call__(self, params: Mapping[str, Any]) -> Run:
        vehicle_changes: Dict[str, Any] = {}
        manoeuvre_changes: Dict[str, Any] = {}
        for key, value in params.items():
            if key.startswith(VEHICLE_PREFIX):
                vehicle_changes[key[len(VEHICLE_PREFIX):]] = value
            elif key.startswith(MANOEUVRE_PREFIX):
                manoeuvre_changes[key[len(MANOEUVRE_PREFIX):]] = value
            else:
                raise InputError(
                    f"parameter `{key}` must start with `{VEHICLE_PREFIX}` or `{MANOEUVRE_PREFIX}`"
                )
        v = self.vehicle.replace(vehicle_changes) if vehicle_changes else self.vehicle
        m = self.manoeuvre.replace(manoeuvre_changes) if manoeuvre_changes else self.manoeuvre
        return simulate(v, m, self.model)

    def __repr__(self) -> str:
        return f"Simulation({self.vehicle!r}, {self.manoeuvre!r}, model={self.model!r})"


def _flatten(prefix: str, value: Any, out: Dict[str, float]) -> None:
    """The numeric leaves of nested dicts by dotted name; None is skipped."""
    if isinstance(value, Mapping):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, out)
    elif isinstance(value, (bool, np.bool_)):
        out[prefix] = float(value)
    elif isinstance(value, (int, float, np.integer, np.floating)):
        out[prefix] = float(value)


def run_row(run: Callable[[Dict[str, Any]], Any], index: int, params: Dict[str, Any]) -> Dict[str, Any]:
    """Call `run` on one point and reduce the result to its table row.

    `run` returns a `Run`, or a dict with an optional ``status`` (default
    ``"ok"``), ``failure_time_s``, ``failure_message`` and numeric entries
    (nested dicts flattened) taken as metrics."""
    row: Dict[str, Any] = dict(params)
    row.update(run=index, status="ok", failure_time_s=None, failure_message=None)
    metrics: Dict[str, float] = {}
    try:
        out = run(dict(params))
    except InputError as e:
        row.update(status=STATUS_INVALID_INPUT, failure_message=str(e))
        return row
    except Exception as e:  # a failed point is a row, never a lost run
        row.update(status=STATUS_ERROR, failure_message=f"{type(e).__name__}: {e}")
        return row
    if isinstance(out, Run):
        row.update(
            status=out.status,
            failure_time_s=out.failure_time_s,
            failure_message=out.failure_message,
        )
        _flatten("", out.metrics or {}, metrics)
    elif isinstance(out, Mapping):
        rest = dict(out)
        row.update(
            status=rest.pop("status", "ok"),
            failure_time_s=rest.pop("failure_time_s", None),
            failure_message=rest.pop("failure_message", None),
        )
        _flatten("", rest, metrics)
    else:
        raise TypeError(f"run returned {type(out).__name__}: return an awd.Run or a dict")
    for k, v in metrics.items():
        row.setdefault(k, v)
    return row


def table(rows: List[Dict[str, Any]], parameters: Sequence[str]):  # -> pandas.DataFrame
    """Rows as a DataFrame in run order: parameters, `FIXED_COLUMNS`, then
    the metrics by name; the index is the run number."""
    import pandas as pd

    rows = sorted(rows, key=lambda r: r["run"])
    fixed = set(parameters) | set(FIXED_COLUMNS)
    metrics = sorted({k for r in rows for k in r if k not in fixed})
    columns = list(parameters) + list(FIXED_COLUMNS) + metrics
    df = pd.DataFrame.from_records(
        [{c: r.get(c, math.nan if c in metrics else None) for c in columns} for r in rows],
        columns=columns,
    )
    df.index = pd.Index(df["run"].to_numpy(), name="run")
    return df


def sweep(
    grid: Grid,
    run: Callable[[Dict[str, Any]], Any],
    scheduler: Any = None,
    *,
    n_workers: Optional[int] = None,
):  # -> pandas.DataFrame
    """Map `run` over the points of `grid` on Dask and gather one table.

    Parameters
    ----------
    grid
        ``{name: values}`` (Cartesian product, first name slowest) or a
        list of parameter dicts. With a `Simulation` as `run`, the names
        are ``vehicle.<dotted key>`` and ``manoeuvre.<dotted key>``.
    run
        Called with each point's dict, on a Dask worker; returns a `Run` or
        a dict (see `run_row`). Must be picklable (cloudpickle): a
        `Simulation`, a module-level function, or a closure.
    scheduler
        None: a ``dask.distributed.LocalCluster`` of `n_workers` processes
        (default: the machine's cores), one thread each, closed at the end.
        A string: the address of a running Dask scheduler
        (``"tcp://host:8786"``). A ``dask.distributed.Client``: used as is.
        ``"serial"``: no Dask, the points in order in this process.

    Returns
    -------
    pandas.DataFrame
        One row per point, in point order (see the module's doc).
    """
    points = grid_points(grid)
    parameters: List[str] = []
    for p in points:
        parameters.extend(k for k in p if k not in parameters)
    task = functools.partial(run_row, run)
    indices = list(range(len(points)))
    if isinstance(scheduler, str) and scheduler == "serial":
        rows = [task(i, p) for i, p in zip(indices, points)]
        return table(rows, parameters)
    from dask.distributed import Client, LocalCluster

    if scheduler is None:
        workers = n_workers or os.cpu_count() or 1
        with LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster, Client(cluster) as client:
            rows = client.gather(client.map(task, indices, points, pure=False))
    elif isinstance(scheduler, str):
        with Client(scheduler) as client:
            rows = client.gather(client.map(task, indices, points, pure=False))
    else:
        client = scheduler
        rows = client.gather(client.map(task, indices, points, pure=False))
    return table(rows, parameters)
