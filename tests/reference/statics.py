"""An independent static model of the machine, written from MODEL.md only (NumPy and SciPy).

Shares no code with derive/, generated/ or pkmflex: joint coordinates from the geometry, the
Jacobian by central differences of them, the gravity forces by central differences of the
potential energy of the bodies present (tests/reference/bodies.py), the minimum-norm forces by a
pseudo-inverse, the deformation of Eqs. 45-49 at rest, the maximum payload as a linear program
solved by ``scipy.optimize.linprog``, and the reason codes of the pose checks.
"""

import numpy as np
from scipy.optimize import linprog

from . import bodies

JOINTS = ("q1", "q2", "l1", "l2", "l3")


def geometry(par, p):
    """Joint coordinates (N, 5), strut unit vectors s_i (N, 3, 2) (from B to E_i) and
    cos(beta_i) (N, 2)."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    x, y, a = p[:, 0], p[:, 1], p[:, 2]
    c = {1: -par.d / 2, 2: par.d / 2}
    L = {1: par.L1, 2: par.L2}
    Bx, By = x - par.l0 * np.sin(a), y + par.l0 * np.cos(a)
    with np.errstate(invalid="ignore"):
        cb = {i: np.sqrt(1.0 - ((x - c[i]) / L[i]) ** 2) for i in (1, 2)}
    q = {i: y + L[i] * cb[i] for i in (1, 2)}
    E = {1: (c[1], q[1] + par.h), 2: (c[2], q[2] + par.h), 3: (0.0, par.H)}
    lengths, units = [], []
    for i in (1, 2, 3):
        dx, dy = E[i][0] - Bx, E[i][1] - By
        length = np.hypot(dx, dy)
        lengths.append(length)
        units.append(np.column_stack([dx / length, dy / length]))
    return (
        np.column_stack([q[1], q[2]] + lengths),
        np.stack(units, axis=1),
        np.column_stack([cb[1], cb[2]]),
    )


def jacobian(par, p, h=1e-6):
    """J (N, 5, 3) = dq/dp by central differences of :func:`geometry`."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    J = np.empty((p.shape[0], 5, 3))
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        J[:, :, k] = (geometry(par, p + e)[0] - geometry(par, p - e)[0]) / (2 * h)
    return J


def potential(par, actuators, p):
    """Potential energy (J) of the bodies present at poses p (N, 3)."""
    frames = bodies.body_frames(par, p)
    return sum(frames[b][3] * par.g * frames[b][1] for b in bodies.present_bodies(actuators))


def gravity(par, actuators, p, h=1e-5):
    """G (N, 3) = dV/dp by fourth-order central differences of :func:`potential`."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    G = np.empty((p.shape[0], 3))
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        G[:, k] = (
            8 * (potential(par, actuators, p + e) - potential(par, actuators, p - e))
            - (potential(par, actuators, p + 2 * e) - potential(par, actuators, p - 2 * e))
        ) / (12 * h)
    return G


def active_rows(actuators):
    return [JOINTS.index(a) for a in actuators]


def forces(par, actuators, p, wrench=(0.0, 0.0, 0.0)):
    """Minimum-norm tau (N, 5) at rest: J_a^T tau_a = G - Q_ext, by the pseudo-inverse."""
    rows = active_rows(actuators)
    J = jacobian(par, p)
    r = gravity(par, actuators, p) - np.asarray(wrench, dtype=float)
    tau = np.zeros((J.shape[0], 5))
    for n in range(J.shape[0]):
        tau[n, rows] = np.linalg.pinv(J[n, rows, :].T) @ r[n]
    return tau


def deformation(par, actuators, p, tau):
    """d_alpha (N,) at rest under forces tau (N, 5), Eqs. 45-49 read as in MODEL.md."""
    q, s, _ = geometry(par, p)
    J = jacobian(par, p)
    EA = par.E0 * par.SA
    num = np.zeros(q.shape[0])
    den = np.zeros(q.shape[0])
    for i in (1, 2, 3):
        if f"l{i}" not in actuators:
            continue
        m3, m4 = getattr(par, f"m3{i}"), getattr(par, f"m4{i}")
        l1, l2 = getattr(par, f"l{i}1"), getattr(par, f"l{i}2")
        sg = -par.g * s[:, i - 1, 1]  # s_i . (0, -g)
        u = -tau[:, 1 + i] * q[:, 1 + i] / EA - m3 * sg * l1 / (2 * EA) + m4 * sg * l2 / (2 * EA)
        uj = -(m3 * sg + m4 * sg) / par.k
        U = J[:, 1 + i, 2]  # d l_i / d alpha at fixed A
        num += U * (u + uj)
        den += U * U
    return num / den


def cond(par, actuators, p):
    """cond2(J_a) (N,) of the finite-difference Jacobian."""
    return np.linalg.cond(jacobian(par, p)[:, active_rows(actuators), :])


def payload(par, actuators, p, d_alpha_allow=1e-4, tau_max=1e4, direction=1.0):
    """The largest force F >= 0 along ``direction`` X at A within the limits, by linprog.

    Returns (F (N,), binding (N,) str, exceeded (N,) bool): ``exceeded`` where a limit is already
    violated at F = 0 (F is then reported as 0, the linear program is not solved); ``inf``
    where the program is unbounded; the binding limit is the one with the least slack at F.
    """
    rows = active_rows(actuators)
    names = ["d_alpha"] + [JOINTS[r] for r in rows]
    unit = 1000.0  # N; the slopes are exact differences
    t0 = forces(par, actuators, p)
    t1 = forces(par, actuators, p, (direction * unit, 0.0, 0.0))
    a = np.column_stack([deformation(par, actuators, p, t0), t0[:, rows]])
    b = (np.column_stack([deformation(par, actuators, p, t1), t1[:, rows]]) - a) / unit
    c = np.array([d_alpha_allow] + [tau_max] * len(rows))
    F = np.zeros(a.shape[0])
    binding = np.empty(a.shape[0], dtype=object)
    exceeded = (np.abs(a) > c).any(axis=1)
    scale = 1.0 / c  # rows of similar size for the solver
    for n in range(a.shape[0]):
        if exceeded[n]:
            binding[n] = names[int(np.argmax(np.abs(a[n]) > c))]
            continue
        A_ub = np.concatenate([b[n] * scale, -b[n] * scale])[:, None]
        b_ub = np.concatenate([(c - a[n]) * scale, (c + a[n]) * scale])
        res = linprog([-1.0], A_ub=A_ub, b_ub=b_ub, bounds=[(0, None)], method="highs")
        if res.status == 3:
            F[n], binding[n] = np.inf, "none"
            continue
        assert res.status == 0, res.message
        F[n] = res.x[0]
        slack = c - np.abs(a[n] + b[n] * F[n])
        binding[n] = names[int(np.argmin(slack / c))]
    return F, binding.astype(str), exceeded


def reasons(par, actuators, p, columns=True, struts=True):
    """Reason names (N,) of the pose checks, in MODEL.md's order, at regular poses."""
    p = np.atleast_2d(np.asarray(p, dtype=float))
    x = p[:, 0]
    out = np.full(p.shape[0], "valid", dtype=object)
    reach = (np.abs(x + par.d / 2) < par.L1) & (np.abs(x - par.d / 2) < par.L2)
    out[~reach] = "unreachable"
    q, _, _ = geometry(par, p)
    free = out == "valid"
    if columns:
        off = ~((q[:, 0:2] >= 0) & (q[:, 0:2] <= par.H - par.h)).all(axis=1)
        out[free & off] = "slider off column"
    free = out == "valid"
    if struts:
        bad = np.zeros(p.shape[0], dtype=bool)
        for i in (1, 2, 3):
            if f"l{i}" in actuators:
                l1, l2 = getattr(par, f"l{i}1"), getattr(par, f"l{i}2")
                bad |= ~((q[:, 1 + i] >= max(l1, l2)) & (q[:, 1 + i] <= l1 + l2))
        out[free & bad] = "strut out of telescopic range"
    return out.astype(str)
