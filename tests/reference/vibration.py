"""An independent elastic model of a machine of the family: its bodies on their springs as
nonlinear functions of ``z = (dx, dy, d_alpha, s1, s2)``, in NumPy, written apart from the
derivation.

Every body's centre of mass and angle is computed from the moved points (slider i at
``(c_i, q_i + s_i)``, A at ``(x + dx, y + dy)``, the platform turned by ``alpha + d_alpha``,
each strut from its moved anchor to its moved platform point); the consistent mass is
``sum m G^T G + I_c W^T W`` with ``G``, ``W`` the central differences of the centre and the
angle in ``z``, ``I_c = I_pivot - m r^2``; the stiffness is the Hessian, by central
differences, of the springs' energy ``sum k_e (len_e(z) - len_e(0))^2 / 2``; a rigid element
is a constraint on ``z`` (the null space of its length's gradient). The modes solve the
generalized eigenproblem with SciPy.
"""

import math

import numpy as np


def _rot(a):
    return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])


def _geometry(machine, active, p, z):
    """Every moved point, body centre and angle at ``z``."""
    c = machine.common
    x, y, alpha = p
    dx, dy, da, s1, s2 = z
    cols = (-c["d"] / 2, c["d"] / 2)
    Ls = (c["L1"], c["L2"])
    q = [y + math.sqrt(L**2 - (x - ci) ** 2) for ci, L in zip(cols, Ls)]
    D = [np.array([cols[0], q[0] + s1]), np.array([cols[1], q[1] + s2])]
    A = np.array([x + dx, y + dy])
    R = _rot(alpha + da)
    bodies = []  # (mass, inertia about the centre, centre, angle)
    bodies.append(
        (c["mN"], c["IN"] - c["mN"] * (c["l0"] / 2) ** 2, A + R @ [0.0, c["l0"] / 2], alpha + da)
    )
    for i in range(2):
        bodies.append((c[f"m1{i + 1}"], 0.0, D[i].copy(), 0.0))
        w = A - D[i]
        u = w / np.linalg.norm(w)
        m, I = c[f"m2{i + 1}"], c[f"I2{i + 1}"]
        bodies.append((m, I - m * (Ls[i] / 2) ** 2, D[i] + Ls[i] / 2 * u, math.atan2(u[1], u[0])))
    lengths = {"drive1": s1, "drive2": s2}
    lengths["link1"] = np.linalg.norm(A - D[0])
    lengths["link2"] = np.linalg.norm(A - D[1])
    for j, s in enumerate(machine.struts, 1):
        if not active[1 + j]:
            continue
        if s.anchor == "base":
            E = np.array(s.at)
        else:
            i = int(s.anchor[-1]) - 1
            E = D[i] + np.array(s.at)
        B = A + R @ np.array(s.platform)
        w = E - B
        lengths[f"strut{j}"] = np.linalg.norm(w)
        u = w / np.linalg.norm(w)
        ang = math.atan2(u[1], u[0])
        bodies.append(
            (s.m_upper, s.I_upper - s.m_upper * (s.l_upper / 2) ** 2, E - s.l_upper / 2 * u, ang)
        )
        bodies.append(
            (s.m_lower, s.I_lower - s.m_lower * (s.l_lower / 2) ** 2, B + s.l_lower / 2 * u, ang)
        )
    return bodies, lengths


def _elements(machine, active, p):
    """{element: (compliance, present)} at the pose."""
    c = machine.common
    _, lengths = _geometry(machine, active, p, np.zeros(5))
    out = {}
    for i in (1, 2):
        out[f"drive{i}"] = (1.0 / c["k_slider"], bool(active[i - 1]))
        out[f"link{i}"] = (1.0 / c["k_link"], True)
    for j in range(1, machine.n_struts + 1):
        if active[1 + j]:
            out[f"strut{j}"] = (lengths[f"strut{j}"] / (c["E0"] * c["SA"]) + 1.0 / c["k"], True)
    return out


def mass_matrix(machine, active, p, h=1e-6):
    """(5, 5) consistent mass of z by central differences of the bodies' centres and angles."""
    M = np.zeros((5, 5))
    n = len(_geometry(machine, active, p, np.zeros(5))[0])
    G = np.zeros((n, 2, 5))
    W = np.zeros((n, 5))
    for k in range(5):
        e = np.zeros(5)
        e[k] = h
        plus, _ = _geometry(machine, active, p, e)
        minus, _ = _geometry(machine, active, p, -e)
        for b, (bp, bm) in enumerate(zip(plus, minus)):
            G[b, :, k] = (bp[2] - bm[2]) / (2 * h)
            W[b, k] = (bp[3] - bm[3]) / (2 * h)
    for b, (m, Ic, _, _) in enumerate(_geometry(machine, active, p, np.zeros(5))[0]):
        M += m * G[b].T @ G[b] + Ic * np.outer(W[b], W[b])
    return M


def stiffness_and_constraints(machine, active, p, h=1e-5):
    """(5, 5) Hessian of the compliant springs' energy and the (r, 5) gradients of the rigid
    elements' lengths, both by central differences."""
    elems = _elements(machine, active, p)
    _, base = _geometry(machine, active, p, np.zeros(5))

    def energy(z):
        _, lengths = _geometry(machine, active, p, z)
        return sum(
            0.5 * (lengths[e] - base[e]) ** 2 / c for e, (c, on) in elems.items() if on and c > 0
        )

    K = np.zeros((5, 5))
    for a in range(5):
        for b in range(5):
            ea, eb = np.eye(5)[a] * h, np.eye(5)[b] * h
            K[a, b] = (energy(ea + eb) - energy(ea - eb) - energy(-ea + eb) + energy(-ea - eb)) / (
                4 * h * h
            )
    rows = []
    for e, (c, on) in elems.items():
        if on and c == 0:
            g = np.zeros(5)
            for k in range(5):
                dz = np.eye(5)[k] * 1e-7
                g[k] = (
                    _geometry(machine, active, p, dz)[1][e]
                    - _geometry(machine, active, p, -dz)[1][e]
                ) / 2e-7
            rows.append(g)
    return K, np.array(rows).reshape(-1, 5)


def modes(machine, active, p):
    """(hz ascending, modes (5, k) mass-normalized in z) of the reference model."""
    from scipy.linalg import eigh, null_space

    M = mass_matrix(machine, active, p)
    K, G = stiffness_and_constraints(machine, active, p)
    T = np.eye(5) if G.size == 0 else null_space(G)
    w2, X = eigh(T.T @ K @ T, T.T @ M @ T)
    return np.sqrt(w2) / (2 * math.pi), T @ X, M
