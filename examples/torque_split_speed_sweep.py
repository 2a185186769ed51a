"""Torque split x speed sweep on Dask: handling ratio and slip energy.

The paper's minor steering-torque manoeuvre (open-loop steering torque,
the rider's speed loop holding the start speed; 30 s) run at every front
share xi of the drive torque and every speed of the grid, on a local Dask
cluster (or the scheduler given with --scheduler). Plots, per speed:

* the handling ratio: the mean path curvature over the last 10 s of the
  run with split xi over the same with xi = 0 (> 1: the AWD machine turns
  tighter), from the runs' `final_curvature_1pm` metric;
* the energy dissipated by tire slip over the run (`slip_energy.total_j`).

Every number comes from the Rust workbench; this script only arranges
them. Run from the repository root, after `pip install ./python` and
`pip install matplotlib`:

    python examples/torque_split_speed_sweep.py --workers 2 --out out/examples

With --serial the same grid also runs serially in this process, the two
tables are checked equal and both wall times printed.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import awd

REPO = Path(__file__).resolve().parents[1]


class SplitSpeedRun:
    """One run: the split on the vehicle, the speed as start and target."""

    def __init__(self, vehicle: awd.Vehicle, manoeuvre: awd.Manoeuvre, model: str):
        self.vehicle, self.manoeuvre, self.model = vehicle, manoeuvre, model

    def __call__(self, p):
        v = self.vehicle.replace({"drive.front_split": p["front_split"]})
        m = self.manoeuvre.replace(
            {"initial.speed_mps": p["speed_mps"], "rider.speed.target.value": p["speed_mps"]}
        )
        return awd.simulate(v, m, self.model)


def floats(text: str):
    return [float(x) for x in text.split(",")]


def handling_ratios(table):
    """Curvature with xi over curvature with xi = 0 at the same speed."""
    ref = table[table["front_split"] == 0.0].set_index("speed_mps")["final_curvature_1pm"]
    return table["final_curvature_1pm"] / table["speed_mps"].map(ref)


def plot(table, path: Path) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no figure (pip install matplotlib)")
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for speed, g in table.groupby("speed_mps"):
        a.plot(g["front_split"], g["handling_ratio"], "o-", label=f"{speed:g} m/s")
        b.plot(g["front_split"], g["slip_energy.total_j"] / 1e3, "o-", label=f"{speed:g} m/s")
    a.axhline(1.0, color="0.6", lw=0.8)
    a.set(xlabel="front share of the drive torque xi [-]", ylabel="handling ratio [-]",
          title="mean curvature, last 10 s, vs xi = 0")
    b.set(xlabel="front share of the drive torque xi [-]", ylabel="slip energy [kJ]",
          title="energy dissipated by tire slip, 30 s")
    a.legend()
    fig.suptitle("minor steering-torque manoeuvre, symbolic model")
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicle", default=REPO / "fixtures/vehicles/paper_awd.toml")
    ap.add_argument("--manoeuvre", default=REPO / "fixtures/manoeuvres/minor_steer_torque.toml")
    ap.add_argument("--model", default="symbolic", choices=awd.MODELS)
    ap.add_argument("--splits", type=floats, default=[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7])
    ap.add_argument("--speeds", type=floats, default=[10.0, 15.0, 20.0])
    ap.add_argument("--workers", type=int, default=None, help="local cluster size (default: cores)")
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--serial", action="store_true", help="also run serially and compare")
    ap.add_argument("--out", type=Path, default=REPO / "out/examples")
    a = ap.parse_args()

    run = SplitSpeedRun(awd.Vehicle.load(a.vehicle), awd.Manoeuvre.load(a.manoeuvre), a.model)
    grid = {"front_split": a.splits, "speed_mps": a.speeds}
    n = len(a.splits) * len(a.speeds)
    t0 = time.perf_counter()
    table = awd.sweep(grid, run, scheduler=a.scheduler, n_workers=a.workers)
    dask_s = time.perf_counter() - t0
    where = a.scheduler or f"a local cluster of {a.workers or 'all'} workers"
    print(f"{n} runs on {where}: {dask_s:.1f} s (cluster start included)")
    if a.serial:
        t0 = time.perf_counter()
        serial = awd.sweep(grid, run, scheduler="serial")
        serial_s = time.perf_counter() - t0
        same = serial.equals(table)
        print(f"{n} runs serially: {serial_s:.1f} s; tables equal: {same}")

    table["handling_ratio"] = handling_ratios(table)
    cols = ["front_split", "speed_mps", "status", "handling_ratio",
            "slip_energy.total_j", "slip_energy.rear_j", "slip_energy.front_j", "max_abs_roll_rad"]
    a.out.mkdir(parents=True, exist_ok=True)
    table.to_csv(a.out / "torque_split_speed_sweep.csv")
    with_pd = table[cols].to_string(index=False, float_format=lambda x: f"{x:.6g}")
    print(with_pd)
    plot(table, a.out / "torque_split_speed_sweep.png")


if __name__ == "__main__":
    main()
