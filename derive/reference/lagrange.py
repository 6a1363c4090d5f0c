"""Second, independent derivation of the dynamics with ``sympy.physics.mechanics``.

Every body is placed in the base frame through the closed-form inverse kinematics (no staged
quantity of :mod:`derive.model` is used), given its mass and its central inertia
``I_G = I_pivot - m |r_PG|^2`` (parallel-axis theorem), and Lagrange's method on the
generalized coordinates p = (x, y, alpha) gives

    M(p) pddot - f(p, pdot) = Q,

the generalized force that inertia and gravity demand (with no applied force). Used by the tests
to check the virtual-work kernels; slow to build (tens of seconds), so cached.
"""
from functools import lru_cache

import sympy as sp
from sympy.physics.mechanics import (LagrangesMethod, Lagrangian, Particle, Point,
                                     ReferenceFrame, RigidBody, dynamicsymbols, inertia)

from ..model.symbols import ACCEL, P, PARAMETERS, POSE, RATE, column_x


@lru_cache(maxsize=None)
def lagrange_model():
    """Return (Q, M, f, energies) as expressions in POSE, RATE, ACCEL and the parameters.

    ``energies`` = (T, V): kinetic and potential energy in POSE and RATE.
    """
    x, y, al = dynamicsymbols("x y alpha")
    t = dynamicsymbols._t
    g = P["g"]
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)

    def point_at(name, px, py):
        pt = O.locatenew(name, px * N.x + py * N.y)
        pt.set_vel(N, pt.pos_from(O).dt(N))
        return pt

    def rigid(name, angle, cx, cy, m, I_pivot, r):
        frame = N.orientnew(name + "_frame", "Axis", (angle, N.z))
        G = point_at(name + "_G", cx, cy)
        body = RigidBody(name, G, frame, m, (inertia(frame, 0, 0, I_pivot - m * r ** 2), G))
        body.potential_energy = m * g * cy
        return body

    l0, h, H = P["l0"], P["h"], P["H"]
    Bx, By = x - l0 * sp.sin(al), y + l0 * sp.cos(al)
    parts = []
    # platform: centre midway A-B, inertia IN about A
    parts.append(rigid("platform", al, x - l0 * sp.sin(al) / 2, y + l0 * sp.cos(al) / 2,
                       P["mN"], P["IN"], l0 / 2))
    qs = {}
    for i in (1, 2):
        L, c = P[f"L{i}"], column_x(i)
        beta = sp.asin((x - c) / L)
        q = y + sp.sqrt(L ** 2 - (x - c) ** 2)
        qs[i] = q
        slider = Particle(f"slider{i}", point_at(f"S{i}", c, q), P[f"m1{i}"])
        slider.potential_energy = P[f"m1{i}"] * g * q
        parts.append(slider)
        parts.append(rigid(f"link{i}", beta, (x + c) / 2, (y + q) / 2, P[f"m2{i}"], P[f"I2{i}"],
                           L / 2))
    tops = {1: (column_x(1), qs[1] + h), 2: (column_x(2), qs[2] + h), 3: (sp.S.Zero, H)}
    for i in (1, 2, 3):
        ex, ey = tops[i]
        dx, dy = ex - Bx, ey - By
        length = sp.sqrt(dx ** 2 + dy ** 2)
        phi = sp.atan2(-dx, dy)
        li1, li2 = P[f"l{i}1"], P[f"l{i}2"]
        parts.append(rigid(f"upper{i}", phi, ex - li1 / 2 * dx / length, ey - li1 / 2 * dy / length,
                           P[f"m3{i}"], P[f"I3{i}"], li1 / 2))
        parts.append(rigid(f"lower{i}", phi, Bx + li2 / 2 * dx / length, By + li2 / 2 * dy / length,
                           P[f"m4{i}"], P[f"I4{i}"], li2 / 2))

    Lag = Lagrangian(N, *parts)
    lm = LagrangesMethod(Lag, [x, y, al])
    lm.form_lagranges_equations()
    Mq, fq = lm.mass_matrix, lm.forcing
    T = sum(b.kinetic_energy(N) for b in parts)
    V = sum(b.potential_energy for b in parts)
    qdd = [sp.diff(v, t, 2) for v in (x, y, al)]
    qd = [sp.diff(v, t) for v in (x, y, al)]
    rep = dict(zip(qdd, ACCEL))
    rep.update(dict(zip(qd, RATE)))
    rep.update(dict(zip((x, y, al), POSE)))

    def plain(e):
        return e.subs(rep)   # subs replaces the higher derivatives first (larger expressions)

    Mq, fq, T, V = plain(Mq), plain(fq), plain(T), plain(V)
    Q = Mq * sp.Matrix(ACCEL) - fq
    return Q, Mq, fq, (T, V)


@lru_cache(maxsize=None)
def numeric():
    """Vectorized NumPy functions (Q, M, T, V) of (p, pd, pdd, theta) from the Lagrange model."""
    Q, Mq, fq, (T, V) = lagrange_model()
    args = list(POSE) + list(RATE) + list(ACCEL) + list(PARAMETERS)
    fQ = sp.lambdify(args, list(Q), modules="numpy", cse=True)
    fM = sp.lambdify(args, list(Mq), modules="numpy", cse=True)
    fT = sp.lambdify(args, T, modules="numpy", cse=True)
    fV = sp.lambdify(args, V, modules="numpy", cse=True)
    return fQ, fM, fT, fV
