"""The consistent mass of the elastic model of any machine of the family (MODEL.md, "Vibration").

The elastic model's coordinates are those of the stiffness model, ``z = (dx, dy, d_alpha, s_1,
s_2)``: the platform's small displacement and the sliders' deviations. Each moving body moves
with the pivot MODEL.md gives it, its position a function of ``z`` at the commanded pose:

- slider i translates with ``D_i + (0, s_i)``;
- link i turns about ``D_i + (0, s_i)`` toward ``A + (dx, dy)``, its centre of mass ``L_i / 2``
  from ``D_i`` (its stretch is at the ``A`` end);
- strut j's upper part turns about ``E_j`` (riding on its slider's deviation), its lower part
  about ``B_j = A + R(alpha + d_alpha) b_j``, both with the direction ``E_j - B_j``;
- the platform turns about ``A`` with ``d_alpha``.

A body with pivot velocity ``v_P = G z'``, angular velocity ``omega = W z'``, centre of mass
``r_PG`` from the pivot, mass ``m`` and inertia ``I_P`` about the pivot has the kinetic energy
``T = m |v_P|^2 / 2 + m v_P . (omega E r_PG) + I_P omega^2 / 2`` (``E``: the rotation by +90
degrees), so its part of the mass matrix of ``z`` is

    M_z += m G^T G + m (G^T E r_PG W + W^T (E r_PG)^T G) + I_P W^T W.

``G`` is the derivative of the pivot's position in ``z``; ``W_k = (w x dw/dz_k) / |w|^2`` for
the body's direction vector ``w`` (``D_i - A`` for a link, ``E_j - B_j`` for a strut). With
rigid links every elastic motion is a motion of the rigid mechanism, ``s_i = J_qi dp``, and
``T^T M_z T`` with ``T = [I; J_q1; J_q2]`` is the rigid machine's ``M(p)`` (tested).
"""

import sympy as sp

from .elements import DELTA
from .layout import symbol
from .planar import cross, rotate90
from .symbols import P, alpha, x, y

TAG = "vibration"


def elastic_mass(prog, pos):
    """The 5 x 5 mass matrix of ``z`` (kg, kg m, kg m^2) of ``pos``'s machine as defined
    symbols, row-major."""
    layout = pos.layout
    dx, dy, da, ds1, ds2 = DELTA
    at0 = dict.fromkeys(DELTA, 0)
    trig = {sp.sin(alpha): pos.sa, sp.cos(alpha): pos.ca}

    def jac(vec):
        """The 2 x 5 derivative of a moved point in z at z = 0."""
        return sp.Matrix(
            [[sp.expand(sp.diff(c, v).subs(at0).xreplace(trig)) for v in DELTA] for c in vec]
        )

    def turn(w, w0, norm2):
        """The 1 x 5 row of the angular velocity of the direction ``w`` (moved), ``w0`` its
        value at z = 0 (the derivation's symbols), ``|w0|^2 = norm2``."""
        dw = jac(w)
        return sp.Matrix([[cross(w0, dw[:, k]) / norm2 for k in range(5)]])

    A_moved = sp.Matrix([x + dx, y + dy])
    q_moved = {1: pos.q[1] + ds1, 2: pos.q[2] + ds2}
    D_moved = {i: pos.D[i] + sp.Matrix([0, (ds1, ds2)[i - 1]]) for i in (1, 2)}
    zero_row = sp.zeros(1, 5)
    bodies = []  # (mass, inertia about the pivot, G, W, r_PG)
    # the platform: pivot A, turning with d_alpha
    bodies.append((P["mN"], P["IN"], jac(A_moved), sp.Matrix([[0, 0, 1, 0, 0]]), pos.RrB / 2))
    for i in (1, 2):
        bodies.append((P[f"m1{i}"], 0, jac(D_moved[i]), zero_row, sp.zeros(2, 1)))
        L = P[f"L{i}"]
        W = turn(D_moved[i] - A_moved, L * pos.n[i], L**2)
        bodies.append((P[f"m2{i}"], P[f"I2{i}"], jac(D_moved[i]), W, -P[f"L{i}"] / 2 * pos.n[i]))
    for j in layout.struts:
        b = layout.platform_point(j)
        Rb = sp.Matrix(
            [
                sp.cos(alpha + da) * b[0] - sp.sin(alpha + da) * b[1],
                sp.sin(alpha + da) * b[0] + sp.cos(alpha + da) * b[1],
            ]
        )
        B_moved = A_moved + Rb
        E_moved = layout.upper_joint(j, q_moved)
        W = turn(E_moved - B_moved, pos.BE[j], pos.l[j] ** 2)
        bodies.append(
            (symbol(f"m3{j}"), symbol(f"I3{j}"), jac(E_moved), W, -symbol(f"l{j}1") / 2 * pos.s[j])
        )
        bodies.append(
            (symbol(f"m4{j}"), symbol(f"I4{j}"), jac(B_moved), W, symbol(f"l{j}2") / 2 * pos.s[j])
        )
    M = sp.zeros(5, 5)
    for m, inertia, G, W, r in bodies:
        Er = rotate90(r)
        coupling = G.T * Er * W
        M += m * (G.T * G) + m * (coupling + coupling.T) + inertia * (W.T * W)
    names = ("dx", "dy", "d_alpha", "s1", "s2")
    out = []
    for r in range(5):
        for c in range(5):
            if c < r:
                out.append(out[5 * c + r])  # symmetric: the entry above
                continue
            e = M[r, c]
            out.append(
                e
                if e.is_Number
                else prog.define(
                    f"Mz_{names[r]}_{names[c]}",
                    e,
                    TAG,
                    f"consistent mass of z, ({names[r]}, {names[c]})",
                )
            )
    return out
