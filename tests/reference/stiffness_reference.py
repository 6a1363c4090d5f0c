"""A kernel-free NumPy model of the stiffness model, written from MODEL.md's geometry only.

Shares no code with derive/ or generated/: the element rows come from the unit vectors of the
elements and the small-displacement kinematics of a rigid platform, the energy is assembled over
``z = (dx, dy, d_alpha, s1, s2)`` (platform displacement and slider deviations), rigid elements
are constraints (their rows span what ``z`` may not do) and the sliders are condensed out, by the
Schur complement where nothing is rigid. Used by tests/test_stiffness.py.
"""

import math

import numpy as np

#: Joint order of the actuators (MODEL.md).
JOINTS = ("q1", "q2", "l1", "l2", "l3")


def geometry(par, p):
    """Points and unit vectors of one pose p (3,): a dict of (2,) arrays and lengths."""
    x, y, a = p
    A = np.array([x, y])
    B = A + par.l0 * np.array([-math.sin(a), math.cos(a)])
    g = {"A": A, "B": B, "dB_dalpha": par.l0 * np.array([-math.cos(a), -math.sin(a)])}
    for i, (c, L) in enumerate(((-par.d / 2, par.L1), (par.d / 2, par.L2)), 1):
        q = y + math.sqrt(L**2 - (x - c) ** 2)
        g[f"q{i}"] = q
        g[f"D{i}"] = np.array([c, q])
        g[f"E{i}"] = np.array([c, q + par.h])
    g["E3"] = np.array([0.0, par.H])
    for i in (1, 2, 3):
        v = g[f"E{i}"] - B
        g[f"l{i}"] = float(np.hypot(*v))
        g[f"s{i}"] = v / g[f"l{i}"]  # unit vector from B to E_i
    for i in (1, 2):
        v = g[f"D{i}"] - A
        g[f"n{i}"] = v / np.hypot(*v)  # unit vector from A to D_i
    return g


def elements(par, actuators, p):
    """The elastic elements at pose p: a list of (name, row (5,), compliance m/N).

    A row maps ``z = (dx, dy, d_alpha, s1, s2)`` to the element's elongation; compliance 0 is a
    rigid element. Passive sliders have no drive, unactuated struts are absent.
    """
    g = geometry(par, p)
    out = []
    for i in (1, 2):
        if f"q{i}" in actuators:
            row = np.zeros(5)
            row[2 + i] = 1.0  # the drive stretches by the deviation
            out.append((f"drive{i}", row, 1.0 / par.k_slider))
        n = g[f"n{i}"]
        row = np.zeros(5)
        row[0:2] = -n  # A moves by (dx, dy)
        row[2 + i] = n[1]  # D_i moves up by s_i
        out.append((f"link{i}", row, 1.0 / par.k_link))
    for i in (1, 2, 3):
        if f"l{i}" not in actuators:
            continue
        s = g[f"s{i}"]
        row = np.zeros(5)
        row[0:2] = -s  # B moves by (dx, dy) ...
        row[2] = -s @ g["dB_dalpha"]  # ... and by d_alpha dB/dalpha
        if i < 3:
            row[2 + i] = s[1]  # E_i moves with slider i
        out.append((f"strut{i}", row, g[f"l{i}"] / (par.E0 * par.SA) + 1.0 / par.k))
    return out


def compliance(par, actuators, p):
    """Cartesian compliance (3, 3) at pose p from the condensed energy, rigid rows as constraints.

    With no rigid element the sliders are condensed by the Schur complement
    ``K = H_pp - H_ps H_ss^-1 H_sp`` and ``C = K^-1``; otherwise z is restricted to the null space
    N of the rigid rows and ``C = E N (N^T H N)^-1 N^T E^T`` (E picks dp out of z).
    """
    els = elements(par, actuators, p)
    H = np.zeros((5, 5))
    rigid = []
    for _, row, c in els:
        if c == 0.0:
            rigid.append(row)
        else:
            H += np.outer(row, row) / c
    if not rigid:
        Hpp, Hps, Hss = H[:3, :3], H[:3, 3:], H[3:, 3:]
        K = Hpp - Hps @ np.linalg.solve(Hss, Hps.T)
        return np.linalg.inv(K)
    R = np.array(rigid)
    _, sv, Vt = np.linalg.svd(R)
    rank = int(np.sum(sv > 1e-12 * sv[0]))
    N = Vt[rank:].T  # (5, m) orthonormal, R N = 0
    Hr = N.T @ H @ N
    return (N @ np.linalg.inv(Hr) @ N.T)[:3, :3]


def solve(par, actuators, p, load):
    """Displacement z (5,) and element tensions {name: N} under a load (3,) on the platform.

    The saddle-point system of the energy with the rigid rows' tensions as multipliers:
    ``H z + R^T t_r = (load, 0, 0)``, ``R z = 0``; the compliant elements' tensions are their
    stiffness times their elongation.
    """
    els = elements(par, actuators, p)
    H = np.zeros((5, 5))
    rigid = [(name, row) for name, row, c in els if c == 0.0]
    for _, row, c in els:
        if c != 0.0:
            H += np.outer(row, row) / c
    m = len(rigid)
    S = np.zeros((5 + m, 5 + m))
    S[:5, :5] = H
    scale = np.abs(H).max()  # rigid rows scaled like H: a balanced system
    for k, (_, row) in enumerate(rigid):
        S[:5, 5 + k] = scale * row
        S[5 + k, :5] = scale * row
    rhs = np.zeros(5 + m)
    rhs[:3] = load
    sol = np.linalg.solve(S, rhs)
    z = sol[:5]
    tension = {name: row @ z / c for name, row, c in els if c != 0.0}
    tension.update({name: scale * sol[5 + k] for k, (name, _) in enumerate(rigid)})
    return z, tension


def _length(par, name, z):
    """Length (m) of element ``name`` and its gradient (5,) in z = (x, y, alpha, q1, q2) at the
    configuration z itself (positions only)."""
    x, y, a = z[:3]
    grad = np.zeros(5)
    i = int(name[-1])
    if name.startswith("drive"):
        grad[2 + i] = 1.0
        return z[2 + i], grad
    c = (-par.d / 2, par.d / 2, 0.0)[i - 1]
    if name.startswith("link"):
        v = np.array([c - x, z[2 + i] - y])  # D_i - A
        length = float(np.hypot(*v))
        e = v / length
        grad[0:2] = -e
        grad[2 + i] = e[1]
        return length, grad
    B = np.array([x - par.l0 * math.sin(a), y + par.l0 * math.cos(a)])
    E = np.array([c, z[2 + i] + par.h]) if i < 3 else np.array([0.0, par.H])
    v = E - B
    length = float(np.hypot(*v))
    e = v / length
    grad[0:2] = -e
    grad[2] = -e @ (par.l0 * np.array([-math.cos(a), -math.sin(a)]))
    if i < 3:
        grad[2 + i] = e[1]
    return length, grad


def equilibrium(par, actuators, p, wrench, tol=1e-14):
    """Platform displacement (3,) in static equilibrium under ``wrench`` (Fx, Fy, Mz), nonlinear.

    The real geometry with finite springs: every element is a linear spring of its compliance
    between its commanded length (at pose p, no load) and its actual length, computed from the
    positions of the displaced platform and sliders; a rigid element keeps its length exactly
    (a constraint with its tension as unknown). Solved with scipy.optimize.root.
    """
    from scipy.optimize import root

    z0 = np.array([*p, geometry(par, p)["q1"], geometry(par, p)["q2"]])
    els = [(name, c) for name, _, c in elements(par, actuators, p)]
    rest = {name: _length(par, name, z0)[0] for name, _ in els}
    rigid = [name for name, c in els if c == 0.0]
    fscale = max(float(np.abs(wrench).max()), 1.0)
    zscale = 1e-6  # unknowns of order one

    def residual(u):
        z = z0 + zscale * u[:5]
        res = np.zeros(5 + len(rigid))
        res[:3] = -np.asarray(wrench)
        k = 0
        for name, c in els:
            length, grad = _length(par, name, z)
            if c == 0.0:
                t = fscale * u[5 + k]
                res[5 + k] = (length - rest[name]) / zscale
                k += 1
            else:
                t = (length - rest[name]) / c
            res[:5] += t * grad
        res[:5] /= fscale
        return res

    # forward-difference steps of 1e-9 m: well above the rounding of lengths near 1 m
    sol = root(
        residual, np.zeros(5 + len(rigid)), method="hybr", options={"xtol": tol, "eps": 1e-6}
    )
    worst = float(np.abs(residual(sol.x)).max())
    if worst > 1e-8:  # ~1e-13 m at 1e8 N/m: far below the second-order terms
        raise RuntimeError(f"equilibrium not found (residual {worst:.3g}): {sol.message}")
    return zscale * sol.x[:3]
