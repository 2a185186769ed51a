#!/usr/bin/env python3
"""Reference table for the tire laws, computed independently of the Rust code.

Written from the printed formulas, not from `vehicle/src`:

- the paper's law, eqs. (18)-(25) of the seed paper
  (/work/shared/seed/000_6f8a62f352826825.txt) with the project's documented
  decisions where the print is ill-posed (docs/equations.md):
  T1  Y = (Z/Zo) Dy sin((sy/s) Theta_y(s*) + Theta_phi(phi))  (sy/s weights
      the slip's share of the angle, not the whole force);
  T2  the trail (24)-(25) acts on the slip part Y_alpha = Y - Y(sy = 0) only,
      without a second sy/s factor;
  Mres = Z R qdz8 phi cos(atan(Bt s*))  (docs/sources.md, paper notes, ours);
  s = sqrt(sx^2 + sy^2 + eps^2) with the documented regularization eps = 1e-12;
  lock: the theoretical slips divide by the rolling share |1 + lambda| held at
      LOCK = 1e-3 (docs/slip-regime.md);
  friction ellipse: when (X/Xp)^2 + (Y/Yp)^2 > 1, with Xp = (Z/Zo) Dx and
      Yp = (Z/Zo) Dy, X and Y (and the slip part of Y) are divided by the
      ellipse norm, the moments formed from the limited forces.
- the PAC-MC-style law as the module documentation of vehicle/src/pacmc.rs
  states it (MF 5.2 combined-slip weights Gx_alpha, Gy_kappa; similarity
  load scaling; trail on the equivalent slip alpha_eq).

Plain Python, `math` only. Run from anywhere:
    python3 vehicle/tests/reference/tire_table.py
It rewrites tire_table.toml next to this file (TOML, so the Rust test needs no
new dependency; floats are written with repr(), which round-trips exactly).
"""

import math
import os

EPS_SLIP = 1e-12  # SLIP_REGULARIZATION, documented in docs/equations.md / tire.rs
LOCK = 1e-3       # LOCK_ROLLING_SHARE, docs/slip-regime.md
U_MIN = 1.0       # MIN_SLIP_SPEED_MPS, docs/slip-regime.md

# Two parameter sets: the representative 120/70 R17 set (docs/sources.md,
# vehicle data) and a "stress" set in which every coefficient is non-zero and
# distinct, so that no term of (20)-(25) or of the weights hides behind a zero.
PARAMS = {
    "representative": dict(
        nominal_load=1200.0, bx=12.0, cx=1.6, dx=1560.0, ex=0.0,
        by=9.0, cy=1.2, dy=1500.0, ey=-0.5, b_phi=0.75, c_phi=1.0, e_phi=0.0,
        qsx2=0.2, qsx3=0.05, ssz2=0.0, ssz3=0.2, dt=0.03, bt=10.0, ct=1.2,
        et=-0.5, qdz8=0.05, slip_limit=0.5,
    ),
    "stress": dict(
        nominal_load=1100.0, bx=11.0, cx=1.5, dx=1450.0, ex=0.3,
        by=8.5, cy=1.3, dy=1400.0, ey=-0.7, b_phi=0.9, c_phi=0.8, e_phi=0.4,
        qsx2=0.35, qsx3=0.08, ssz2=0.12, ssz3=0.25, dt=0.04, bt=9.0, ct=1.1,
        et=-0.3, qdz8=0.07, slip_limit=0.5,
    ),
}
COMBINED = {
    "representative": dict(rbx1=13.0, rbx2=11.0, rcx1=1.0, rex1=0.0,
                           rby1=7.8, rby2=8.2, rcy1=1.0, rey1=0.0),
    "stress": dict(rbx1=12.0, rbx2=9.0, rcx1=0.9, rex1=-0.4,
                   rby1=7.0, rby2=6.5, rcy1=0.95, rey1=0.3),
}
RADIUS = {"representative": 0.3048, "stress": 0.32}

KAPPAS = [0.0, 0.02, -0.05, 0.1]
ALPHAS = [0.0, 0.01, -0.04, 0.12]
CAMBERS = [0.0, 0.3, -0.6]
LOADS = [600.0, 1200.0, 1750.0]

# Large slip: through lock (lambda = -1, and past it, the wheel turning
# backwards) to wheel spin (lambda = 2).
LARGE_KAPPAS = [-1.5, -1.0, -0.9995, -0.99, -0.5, 0.3, 1.0, 2.0]
LARGE_ALPHAS = [0.0, 0.3, -0.9]
LARGE_CAMBERS = [0.0, 0.3]
LARGE_LOADS = [600.0, 1750.0]

# Through standstill: contact kinematics (forward speed vx, tread slip
# velocities vsx, vsy [m/s]); the slips are lambda = -vsx / max(|vx|, U_MIN),
# tan(alpha) = -vsy / max(|vx|, U_MIN).
STILL_VX = [0.0, 1e-9, -0.5, 0.999, 1.0, 1.001, 4.0, 12.0]
STILL_VS = [(0.0, 0.0), (-2.0, 0.0), (3.0, -0.5), (0.4, 1.2)]
STILL_CAMBER = 0.2
STILL_LOAD = 1100.0


def ellipse(lr, p, x, y):
    """Factor that puts (x, y) back on the friction ellipse, 1 inside."""
    e = math.sqrt((x / (lr * p["dx"])) ** 2 + (y / (lr * p["dy"])) ** 2)
    return 1.0 / e if e > 1.0 else 1.0


def rolling(lam):
    """The theoretical slips' denominator |1 + lambda|, at least LOCK."""
    return max(abs(1.0 + lam), LOCK)


def theta(b, c, e, x):
    """Magic Formula angle C atan(B x - E (B x - atan(B x)))."""
    bx = b * x
    return c * math.atan(bx - e * (bx - math.atan(bx)))


def paper(p, r, z, lam, alpha, phi):
    """Eqs. (18)-(25) with decisions T1, T2 and the Mres of docs/sources.md, paper notes."""
    zo = p["nominal_load"]
    sx = lam / rolling(lam)                                  # (18), lock
    sy = math.tan(alpha) / rolling(lam)                      # (18), lock
    s = math.sqrt(sx * sx + sy * sy + EPS_SLIP * EPS_SLIP)   # (18)
    s_star = s * zo / z                                      # (19)
    lr = z / zo
    xo = p["dx"] * math.sin(theta(p["bx"], p["cx"], p["ex"], s_star))   # (20)
    x = (sx / s) * lr * xo                                   # (19)
    th_y = theta(p["by"], p["cy"], p["ey"], s_star)          # (21)
    th_phi = theta(p["b_phi"], p["c_phi"], p["e_phi"], phi)  # (21)
    y = lr * p["dy"] * math.sin((sy / s) * th_y + th_phi)    # (19), T1
    y_cam = lr * p["dy"] * math.sin(th_phi)
    k = ellipse(lr, p, x, y)
    x, y, y_slip = k * x, k * y, k * (y - y_cam)
    mx = r * z * (p["qsx3"] * y / zo - p["qsx2"] * phi)      # (22)
    tr = lr * p["dt"] * math.cos(theta(p["bt"], p["ct"], p["et"], s_star)) * math.cos(sy)  # (24)-(25), T2
    mres = z * r * p["qdz8"] * phi * math.cos(math.atan(p["bt"] * s_star))
    mz = -tr * y_slip + x * r * (p["ssz2"] * y / zo + p["ssz3"] * phi) + mres  # (23)
    return dict(x=x, y=y, mx=mx, mz=mz, trail=tr, sigma=s,
                weight_x=sx / s, weight_y=sy / s)


def pacmc(p, cs, r, z, kappa, alpha, phi):
    """PAC-MC-style law as documented in vehicle/src/pacmc.rs."""
    zo = p["nominal_load"]
    lr = z / zo
    ta = math.tan(alpha)
    b_xa = cs["rbx1"] * math.cos(math.atan(cs["rbx2"] * kappa))
    gx = math.cos(theta(b_xa, cs["rcx1"], cs["rex1"], ta))
    b_yk = cs["rby1"] * math.cos(math.atan(cs["rby2"] * ta))
    gy = math.cos(theta(b_yk, cs["rcy1"], cs["rey1"], kappa))
    x0 = lr * p["dx"] * math.sin(theta(p["bx"], p["cx"], p["ex"], kappa / lr))
    th_phi = theta(p["b_phi"], p["c_phi"], p["e_phi"], phi)
    y0 = lr * p["dy"] * math.sin(theta(p["by"], p["cy"], p["ey"], ta / lr) + th_phi)
    y0_cam = lr * p["dy"] * math.sin(th_phi)
    x = gx * x0
    y = gy * y0
    y_slip = gy * (y0 - y0_cam)
    k = ellipse(lr, p, x, y)
    x, y, y_slip = k * x, k * y, k * y_slip
    mx = r * z * (p["qsx3"] * y / zo - p["qsx2"] * phi)
    kx_over_ky = (p["bx"] * p["cx"] * p["dx"]) / (p["by"] * p["cy"] * p["dy"])
    mag = math.sqrt(ta * ta + (kx_over_ky * kappa) ** 2)
    alpha_eq = -mag if alpha < 0.0 else mag
    a_star = alpha_eq / lr
    tr = lr * p["dt"] * math.cos(theta(p["bt"], p["ct"], p["et"], a_star)) * math.cos(alpha)
    mres = z * r * p["qdz8"] * phi * math.cos(math.atan(p["bt"] * a_star))
    mz = -tr * y_slip + x * r * (p["ssz2"] * y / zo + p["ssz3"] * phi) + mres
    sx = kappa / rolling(kappa)
    sy = ta / rolling(kappa)
    s = math.sqrt(sx * sx + sy * sy + EPS_SLIP * EPS_SLIP)
    return dict(x=x, y=y, mx=mx, mz=mz, trail=tr, sigma=s, weight_x=gx, weight_y=gy)


def fmt(v):
    return repr(float(v))


OUTPUTS = ["x", "y", "mx", "mz", "trail", "sigma", "weight_x", "weight_y"]


def row(name, law, kappa, alpha, phi, z, extra=()):
    out = law(kappa, alpha, phi, z)
    lines = [f"[[{name}]]"]
    for k, v in list(extra) + [("kappa", kappa), ("alpha", alpha), ("camber", phi), ("load", z)]:
        lines.append(f"{k} = {fmt(v)}")
    for k in OUTPUTS:
        lines.append(f"{k} = {fmt(out[k])}")
    lines.append("")
    return lines


def table(name, law, kappas=KAPPAS, alphas=ALPHAS, cambers=CAMBERS, loads=LOADS):
    lines = []
    for kappa in kappas:
        for alpha in alphas:
            for phi in cambers:
                for z in loads:
                    lines += row(name, law, kappa, alpha, phi, z)
    return lines


def standstill(name, law):
    lines = []
    for vx in STILL_VX:
        for vsx, vsy in STILL_VS:
            u = max(abs(vx), U_MIN)
            kappa, alpha = -vsx / u, math.atan(-vsy / u)
            extra = [("vx", vx), ("vsx", vsx), ("vsy", vsy)]
            lines += row(name, law, kappa, alpha, STILL_CAMBER, STILL_LOAD, extra)
    return lines


def main():
    out = ["# Generated by tire_table.py (plain Python, math only). Do not edit by hand.",
           "# Rows: slip kappa (= lambda) [-], alpha [rad], camber [rad], load [N];",
           "# x, y [N], mx, mz [N m], trail [m], sigma [-], weight_x, weight_y [-]",
           "# (paper: sigma_x/sigma, sigma_y/sigma; pacmc: G_x_alpha, G_y_kappa);",
           "# standstill rows also give the kinematics vx, vsx, vsy [m/s] the slips come from.", ""]
    for set_name in ["representative", "stress"]:
        p, cs, r = PARAMS[set_name], COMBINED[set_name], RADIUS[set_name]
        out.append(f"[sets.{set_name}]")
        out.append(f"radius = {fmt(r)}")
        out.append(f"[sets.{set_name}.tire]")
        out += [f"{k} = {fmt(v)}" for k, v in p.items()]
        out.append(f"[sets.{set_name}.combined]")
        out += [f"{k} = {fmt(v)}" for k, v in cs.items()]
        out.append("")
    for set_name in ["representative", "stress"]:
        p, cs, r = PARAMS[set_name], COMBINED[set_name], RADIUS[set_name]
        out += table(f"paper_{set_name}",
                     lambda k, a, g, z: paper(p, r, z, k, a, g))
        out += table(f"pacmc_{set_name}",
                     lambda k, a, g, z: pacmc(p, cs, r, z, k, a, g))
    for set_name in ["representative", "stress"]:
        p, cs, r = PARAMS[set_name], COMBINED[set_name], RADIUS[set_name]
        paper_law = lambda k, a, g, z: paper(p, r, z, k, a, g)
        pacmc_law = lambda k, a, g, z: pacmc(p, cs, r, z, k, a, g)
        large = (LARGE_KAPPAS, LARGE_ALPHAS, LARGE_CAMBERS, LARGE_LOADS)
        out += table(f"large_paper_{set_name}", paper_law, *large)
        out += table(f"large_pacmc_{set_name}", pacmc_law, *large)
        out += standstill(f"standstill_paper_{set_name}", paper_law)
        out += standstill(f"standstill_pacmc_{set_name}", pacmc_law)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tire_table.toml")
    with open(path, "w") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()
