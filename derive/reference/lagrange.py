"""Second, independent derivation of the dynamics: Lagrange's equations.

Shares nothing with :mod:`derive.model`: the bodies come from :mod:`derive.reference.placement`
(its own column positions, its closed-form inverse kinematics, its own list of bodies from the
struts present), each given its mass and its central inertia ``I_G = I_pivot - m |r_PG|^2``
(parallel-axis theorem). ``sympy.physics.mechanics`` computes their kinetic and potential
energies T and V (points, frames, angular velocities), and Lagrange's equations on the
generalized coordinates p = (x, y, alpha),

    Q_k = d/dt (dT/d pdot_k) - dT/d p_k + dV/d p_k,    M = d^2 T / d pdot^2,

give the generalized force that inertia and gravity demand (with no applied force). The time
derivative is taken along p(t) (:func:`derive.reference.placement.ddt`); the same equations
formed by the library's ``LagrangesMethod`` (:func:`lagranges_method`, slower) agree, which a
test checks. The Lagrangian is a sum over the bodies, so Lagrange's equations are too: they are
formed once for the bodies every machine has and once for each strut's two parts, and a
machine's Q is the sum over the groups it has. A strut that is not actuated is left out here,
from the actuators alone; the runtime's parameter vector (with its zeroed inertias) is never
used.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.physics.mechanics import (
    LagrangesMethod,
    Lagrangian,
    Particle,
    Point,
    ReferenceFrame,
    RigidBody,
    dynamicsymbols,
    inertia,
)

from .placement import (
    ACCEL,
    POSE,
    RATE,
    STRUTS,
    Compiled,
    base_bodies,
    ddt,
    par,
    present_struts,
    strut_bodies,
)

GROUPS = ("base",) + tuple(f"strut{i}" for i in STRUTS)


def _group_bodies(group):
    return base_bodies() if group == "base" else strut_bodies(int(group[-1]))


def _mechanics(group):
    """(parts, frame N, coordinates (x, y, alpha)(t)) of one group of bodies."""
    x, y, al = dynamicsymbols("x y alpha")
    to_t = dict(zip(POSE, (x, y, al)))
    g = par("g")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    parts = []
    for b in _group_bodies(group):
        cx, cy = (c.xreplace(to_t) for c in b.centre)
        G = O.locatenew(b.name + "_G", cx * N.x + cy * N.y)
        G.set_vel(N, G.pos_from(O).dt(N))
        if b.angle is None:
            part = Particle(b.name, G, b.mass)
        else:
            frame = N.orientnew(b.name + "_frame", "Axis", (b.angle.xreplace(to_t), N.z))
            part = RigidBody(b.name, G, frame, b.mass, (inertia(frame, 0, 0, b.central_inertia), G))
        part.potential_energy = b.mass * g * cy
        parts.append(part)
    return parts, N, (x, y, al)


def _plain(coords):
    """Replace p(t) and its derivatives by POSE, RATE, ACCEL (xreplace matches whole subtrees
    from the top, so a second derivative goes before the first and the coordinate in it)."""
    t = dynamicsymbols._t
    rep = {sp.diff(v, t, 2): a for v, a in zip(coords, ACCEL)}
    rep.update({sp.diff(v, t): r for v, r in zip(coords, RATE)})
    rep.update(dict(zip(coords, POSE)))
    return lambda e: e.xreplace(rep)


@cache
def group_energies(group: str):
    """(T, V) of one group of bodies ("base", "strut1", "strut2", "strut3") in POSE, RATE."""
    parts, N, coords = _mechanics(group)
    plain = _plain(coords)
    T = plain(sum((b.kinetic_energy(N) for b in parts), sp.S.Zero))
    V = plain(sum((b.potential_energy for b in parts), sp.S.Zero))
    return T, V


@cache
def group_model(group: str):
    """(Q, M, (T, V)) of one group of bodies from Lagrange's equations."""
    T, V = group_energies(group)
    dT = [sp.diff(T, r) for r in RATE]
    M = sp.Matrix(3, 3, lambda i, j: sp.diff(dT[i], RATE[j]))
    Q = sp.Matrix([ddt(dT[k]) - sp.diff(T, POSE[k]) + sp.diff(V, POSE[k]) for k in range(3)])
    return Q, M, (T, V)


@cache
def lagranges_method(group: str) -> sp.Matrix:
    """Q of one group of bodies formed by ``sympy.physics.mechanics.LagrangesMethod`` (slow:
    seconds for the base group, tens of seconds for a strut)."""
    parts, N, coords = _mechanics(group)
    lm = LagrangesMethod(Lagrangian(N, *parts), list(coords))
    lm.form_lagranges_equations()
    plain = _plain(coords)
    return plain(lm.mass_matrix) * sp.Matrix(ACCEL) - plain(lm.forcing)


def lagrange_model(struts=STRUTS):
    """(Q, M, (T, V)) in POSE, RATE, ACCEL and the parameters for the struts present.

    ``struts``: the struts present (a subset of 1, 2, 3); the sliders, links and platform are
    always there.
    """
    groups = ["base"] + [f"strut{i}" for i in STRUTS if i in tuple(struts)]
    models = [group_model(gr) for gr in groups]
    Q = sum((m[0] for m in models[1:]), models[0][0])
    M = sum((m[1] for m in models[1:]), models[0][1])
    T = sp.Add(*[m[2][0] for m in models])
    V = sp.Add(*[m[2][1] for m in models])
    return Q, M, (T, V)


@cache
def _compiled(group: str):
    Q, M, (T, V) = group_model(group)
    return Compiled(list(Q)), Compiled(list(M)), Compiled([T]), Compiled([V])


class Numeric:
    """Q, M, T and V of the Lagrange derivation as NumPy functions, for one set of struts.

    Every method takes the parameter set ``params`` (a mapping or a ``Parameters``; values by
    name) and states of shape (3,) or (N, 3).
    """

    def __init__(self, struts):
        self.struts = tuple(struts)
        self._groups = ["base"] + [f"strut{i}" for i in STRUTS if i in self.struts]
        for gr in self._groups:
            _compiled(gr)

    def _sum(self, k, *args):
        return sum(_compiled(gr)[k](*args) for gr in self._groups)

    def Q(self, params, p, pd, pdd):
        """Generalized force (..., 3) (N, N, N m)."""
        return self._sum(0, params, p, pd, pdd)

    def M(self, params, p):
        """Mass matrix (..., 3, 3)."""
        m = self._sum(1, params, p)
        return m.reshape(m.shape[:-1] + (3, 3))

    def T(self, params, p, pd):
        """Kinetic energy (...,) (J)."""
        return self._sum(2, params, p, pd)[..., 0]

    def V(self, params, p):
        """Potential energy (...,) (J), zero at Y = 0."""
        return self._sum(3, params, p)[..., 0]


@cache
def numeric(actuators=("q1", "q2", "l1", "l2", "l3")) -> Numeric:
    """The Lagrange derivation for a machine with these actuators (MODEL.md: a strut that is
    not actuated is absent)."""
    return Numeric(present_struts(actuators))
