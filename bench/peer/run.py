"""Side by side: the sympy peer (lambdify numpy+cse, and numba where it
installs) against our symbolic crate, tires and aero off, in one invocation.

    /tmp/peer-venv/bin/python bench/peer/run.py [--vehicle FILE]

Checks the peer's right-hand side equals ours at a random state to 1e-9
relative, then prints a Markdown table: us per RHS and ms per 30 s run
(solve_ivp RK45 vs our Dormand-Prince 5(4), both rtol 1e-8, atol 1e-9, inputs
held), and the ratios. Not part of CI.
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model import derive  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RUN_S = 30.0
RTOL, ATOL = 1e-8, 1e-9
REL_TOL = 1e-9
SEED = 20201


def ours(vehicle, x, u):
    cmd = [
        "cargo", "run", "--quiet", "--release", "-p", "symbolic",
        "--example", "peer_rhs", "--", vehicle,
    ] + [repr(float(v)) for v in list(x) + list(u)]
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def numba_source(q, qd, tau, M, rhs):
    """Straight-line Python (cse) filling M and f, for numba to compile."""
    syms = list(q) + list(qd) + list(tau)
    exprs = list(M) + list(rhs)
    repl, red = sp.cse(exprs)
    lines = ["def mf(x, u, m, f):"]
    for i, s in enumerate(q):
        lines.append(f"    {s} = x[{i}]")
    for i, s in enumerate(qd):
        lines.append(f"    {s} = x[{7 + i}]")
    for i, s in enumerate(tau):
        lines.append(f"    {s} = u[{i}]")
    for s, e in repl:
        lines.append(f"    {s} = {sp.pycode(e, fully_qualified_modules=True)}")
    for i in range(49):
        lines.append(f"    m[{i // 7}, {i % 7}] = {sp.pycode(red[i], fully_qualified_modules=True)}")
    for i in range(7):
        lines.append(f"    f[{i}] = {sp.pycode(red[49 + i], fully_qualified_modules=True)}")
    del syms
    return "\n".join(lines)


def min_time(fn, calls, repeats=5):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vehicle", default=os.path.join(ROOT, "fixtures/vehicles/paper_awd.toml"))
    args = ap.parse_args()
    t0 = time.perf_counter()
    q, qd, tau, M, rhs = derive(args.vehicle)
    derive_s = time.perf_counter() - t0
    syms = list(q) + list(qd) + list(tau)
    f_np = sp.lambdify(syms, [M, rhs], modules="numpy", cse=True)

    def deriv_np(x, u):
        m, f = f_np(*x, *u)
        qdd = np.linalg.solve(np.array(m, dtype=float), np.array(f, dtype=float).ravel())
        return np.concatenate([x[7:], qdd])

    rng = np.random.default_rng(SEED)
    x = np.concatenate([
        rng.uniform(-50, 50, 2), rng.uniform(-3, 3, 1), rng.uniform(-0.8, 0.8, 1),
        rng.uniform(-0.5, 0.5, 1), rng.uniform(-3, 3, 2),
        rng.uniform(5, 30, 1), rng.uniform(-2, 2, 1), rng.uniform(-1, 1, 1),
        rng.uniform(-1, 1, 1), rng.uniform(-2, 2, 1), rng.uniform(-100, -20, 2),
    ])
    u = rng.uniform(-20, 20, 3)
    ref = ours(args.vehicle, x, u)
    d_ours = np.array(ref["derivative"])
    d_peer = deriv_np(x, u)
    rel = np.max(np.abs(d_peer - d_ours) / (1.0 + np.abs(d_ours)))
    print(f"peer vs ours at a random state: max relative difference {rel:.3e}")
    if not rel < REL_TOL:
        print("the peer is not the same model", d_peer, d_ours)
        sys.exit(1)

    rows = []
    np_us = min_time(lambda: deriv_np(x, u), 2000) * 1e6
    rows.append(("sympy lambdify (numpy, cse)", np_us, "numpy"))
    deriv_fast = deriv_np
    try:
        import numba

        ns = {"math": __import__("math")}
        exec(numba_source(q, qd, tau, M, rhs), ns)
        mf = numba.njit(cache=False, fastmath=False)(ns["mf"])

        @numba.njit
        def deriv_nb(x, u):
            m = np.empty((7, 7))
            f = np.empty(7)
            mf(x, u, m, f)
            out = np.empty(14)
            out[:7] = x[7:]
            out[7:] = np.linalg.solve(m, f)
            return out

        @numba.njit
        def loop_nb(x, u, n):
            s = 0.0
            for _ in range(n):
                s += deriv_nb(x, u)[7]
            return s

        d_nb = deriv_nb(x, u)
        rel_nb = np.max(np.abs(d_nb - d_ours) / (1.0 + np.abs(d_ours)))
        print(f"numba peer vs ours: max relative difference {rel_nb:.3e}")
        loop_nb(x, u, 10)
        n = 100_000
        best = float("inf")
        for _ in range(5):
            t1 = time.perf_counter()
            loop_nb(x, u, n)
            best = min(best, (time.perf_counter() - t1) / n)
        rows.append(("numba, compiled loop", best * 1e6, "numba-loop"))
        rows.append(("numba, called from Python", min_time(lambda: deriv_nb(x, u), 20000) * 1e6, "numba"))
        deriv_fast = deriv_nb
    except ImportError:
        print("numba not installed: numba rows skipped")

    # The 30 s run from the same start as ours (see peer_rhs.rs), inputs held.
    start = np.zeros(14)
    start[7], start[3], start[11] = 15.0, 0.05, 0.3
    import tomllib

    with open(args.vehicle, "rb") as fh:
        geo = tomllib.load(fh)["geometry"]
    start[12] = -start[7] / float(geo["rear_radius"])
    start[13] = -start[7] / float(geo["front_radius"])
    run = ours(args.vehicle, start, np.zeros(3))
    best_run, sol = float("inf"), None
    for _ in range(3):
        t1 = time.perf_counter()
        sol = solve_ivp(lambda t, y: deriv_fast(y, np.zeros(3)), (0.0, RUN_S), start,
                        method="RK45", rtol=RTOL, atol=ATOL)
        best_run = min(best_run, time.perf_counter() - t1)
    print(f"sympy derivation + M, f: {derive_s:.1f} s; solve_ivp: {sol.nfev} RHS, "
          f"ours: {run['rhs_evaluations']} RHS, {run['steps']} steps")
    print()
    print("| | µs per RHS | ratio to ours | ms per 30 s run | ratio to ours |")
    print("|---|---:|---:|---:|---:|")
    print(f"| ours (generated evaluation, forces and solve in Rust; tires off) | {ref['rhs_us']:.2f} | 1.00 | {run['run_ms']:.1f} | 1.00 |")
    for name, us, key in rows:
        run_cell = ""
        if key == ("numba" if deriv_fast is not deriv_np else "numpy"):
            run_cell = f"{best_run * 1e3:.1f} | {best_run * 1e3 / run['run_ms']:.2f}"
        else:
            run_cell = " | "
        print(f"| {name} | {us:.2f} | {us / ref['rhs_us']:.2f} | {run_cell} |")


if __name__ == "__main__":
    main()
