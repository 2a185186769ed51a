"""The paper's 7-DOF AWD motorcycle, derived in sympy from the printed
energies: T = Tr + Tf + Tw (eqs. 32-43) and the potential V, tires and aero
off. Derived independently of the Rust code: positions are differentiated in
time (not the rigid-body rule), angular velocities come from R^T dR/dt.

Frames (docs/sources.md, paper notes): R1 = Rz(psi), R2 = R1 Rx(phi), R3 = R2 Ry(eps),
R4 = R3 Rz(delta); x forward, y right, z down; A = (X, Y, 0) on the road.
q = (X, Y, psi, phi, delta, theta_r, theta_f).
"""

import tomllib

import sympy as sp


def rot_x(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def vee(w):
    """The vector of a skew-symmetric matrix."""
    return sp.Matrix([w[2, 1], w[0, 2], w[1, 0]])


def inertia(d):
    g = lambda k: float(d.get(k, 0.0))
    return sp.Matrix(
        [
            [g("xx"), g("xy"), g("xz")],
            [g("xy"), g("yy"), g("yz")],
            [g("xz"), g("yz"), g("zz")],
        ]
    )


def derive(vehicle_file):
    """q, qd symbols, tau symbols, mass matrix M and the right-hand side
    f = Q + dT/dq - dV/dq - (dp/dq) qd of M qdd = f."""
    with open(vehicle_file, "rb") as fh:
        v = tomllib.load(fh)
    geo = v["geometry"]
    t = sp.Symbol("t")
    names = ["X", "Y", "psi", "phi", "delta", "theta_r", "theta_f"]
    qf = [sp.Function(n)(t) for n in names]
    X, Y, psi, phi, delta, th_r, th_f = qf
    eps = float(geo["caster"])
    a, e, f, h = (float(geo[k]) for k in ("a", "e", "f", "h"))
    r2 = rot_z(psi) * rot_x(phi)
    r3 = r2 * rot_y(eps)
    r4 = r3 * rot_z(delta)
    origin = sp.Matrix([X, Y, 0])
    gr = origin + r2 * sp.Matrix([0, 0, -h])
    gf = origin + r3 * sp.Matrix([a, 0, -f]) + r4 * sp.Matrix([e, 0, 0])
    v_gr = gr.diff(t)
    v_gf = gf.diff(t)
    w_r = vee(r2.T * r2.diff(t))  # body components (Sigma2), eq. 35
    w_f = vee(r4.T * r4.diff(t))  # body components (Sigma4), eq. 39
    rf, ff = v["rear_frame"], v["front_frame"]
    i_r, i_f = inertia(rf["inertia"]), inertia(ff["inertia"])
    T = sp.Rational(1, 2) * (
        float(rf["mass"]) * v_gr.dot(v_gr)
        + (w_r.T * i_r * w_r)[0]
        + float(ff["mass"]) * v_gf.dot(v_gf)
        + (w_f.T * i_f * w_f)[0]
    )
    # Eqs. 42-43: wheels (and geared flywheels) spinning relative to their
    # frames, whose inertias already hold them as rigid parts.
    whl, fly = v["wheels"], v.get("flywheels", {})
    for side, w_axle, th in (("rear", w_r[1], th_r), ("front", w_f[1], th_f)):
        i_w = float(whl[side]["spin_inertia"])
        T += sp.Rational(1, 2) * i_w * ((w_axle + th.diff(t)) ** 2 - w_axle**2)
        fw = fly.get(side, {})
        i_fly, n = float(fw.get("inertia", 0.0)), float(fw.get("ratio", 0.0))
        T += sp.Rational(1, 2) * i_fly * ((w_axle + n * th.diff(t)) ** 2 - w_axle**2)
    g = float(v["gravity"])
    V = -g * (float(rf["mass"]) * gr[2] + float(ff["mass"]) * gf[2])
    # Plain symbols for q and qd.
    q = sp.symbols("q0:7")
    qd = sp.symbols("qd0:7")
    sub = {}
    for i, fn in enumerate(qf):
        sub[fn.diff(t)] = qd[i]
    T = T.subs(sub)
    V = V.subs(sub)
    sub_q = {fn: q[i] for i, fn in enumerate(qf)}
    T = T.subs(sub_q)
    V = V.subs(sub_q)
    qdv = sp.Matrix(qd)
    p = sp.Matrix([T.diff(s) for s in qd])
    M = p.jacobian(qdv)
    dpdq_qd = p.jacobian(sp.Matrix(q)) * qdv
    tau_r, tau_f, tau_s = sp.symbols("tau_r tau_f tau_s")
    k = float(v["steering"]["damper"])
    Q = sp.Matrix([0, 0, 0, 0, tau_s - k * qd[4], -tau_r, -tau_f])
    rhs = Q + sp.Matrix([T.diff(s) - V.diff(s) for s in q]) - dpdq_qd
    return q, qd, (tau_r, tau_f, tau_s), M, rhs
