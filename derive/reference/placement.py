"""Closed-form placement of every point and body, written from MODEL.md alone.

The independent side of the cross-checks: this module imports nothing from :mod:`derive.model`
(it makes its own symbols, which equal the model's by name and assumptions, so the two can be
compared), places the columns itself (``c_1 = -d/2``, ``c_2 = +d/2``), solves the inverse
kinematics in closed form (square roots, no staged quantity), and builds its own list of bodies
from the struts present: a strut that is not actuated is absent (MODEL.md), so its two parts are
not in the list. Rates and accelerations are time derivatives of these closed forms along
``p(t)`` (:func:`ddt`), never the model's constraint differentiation.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

JOINTS = ("q1", "q2", "l1", "l2", "l3")
STRUTS = (1, 2, 3)

#: Pose, rates and accelerations (the same names and assumptions as derive.model.symbols).
POSE = sp.symbols("x y alpha", real=True)
RATE = sp.symbols("xd yd alphad", real=True)
ACCEL = sp.symbols("xdd ydd alphadd", real=True)


def par(name: str) -> sp.Symbol:
    """The parameter ``name`` of MODEL.md (SI units) as a positive symbol."""
    return sp.Symbol(name, positive=True)


def columns() -> dict:
    """X positions of the two columns: midway between them is the origin, d apart."""
    d = par("d")
    return {1: -d / 2, 2: d / 2}


def present_struts(actuators) -> tuple:
    """The struts present in a machine with these actuators: strut i iff ``l_i`` is actuated.

    Raises ``ValueError`` for a name that is not one of ``q1, q2, l1, l2, l3``.
    """
    acts = tuple(actuators)
    unknown = [a for a in acts if a not in JOINTS]
    if unknown:
        raise ValueError(f"unknown actuator(s) {unknown}; choose among {JOINTS}")
    return tuple(i for i in STRUTS if f"l{i}" in acts)


def ddt(expr):
    """Time derivative of an expression (or matrix) in POSE and RATE along p(t)."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(ddt)
    return sp.Add(*[sp.diff(expr, a) * b for a, b in zip(POSE + RATE, RATE + ACCEL)])


@dataclass(frozen=True)
class Points:
    """Points (2x1 matrices), joint coordinates and angles as closed forms in POSE.

    ``D``, ``E``, ``q``, ``beta`` by link / slider i = 1, 2; ``E`` also has the fixed pivot 3;
    ``l``, ``s`` (unit vector from B to E_i), ``phi`` by strut i = 1, 2, 3.
    """

    A: sp.Matrix
    B: sp.Matrix
    D: dict
    E: dict
    q: dict
    beta: dict
    l: dict
    s: dict
    phi: dict


@cache
def points() -> Points:
    """The geometry of MODEL.md in closed form (assembly mode: D_i above A)."""
    x, y, a = POSE
    l0, h, H = par("l0"), par("h"), par("H")
    c = columns()
    A = sp.Matrix([x, y])
    B = sp.Matrix([x - l0 * sp.sin(a), y + l0 * sp.cos(a)])
    D, E, q, beta = {}, {}, {}, {}
    for i in (1, 2):
        L = par(f"L{i}")
        q[i] = y + sp.sqrt(L**2 - (x - c[i]) ** 2)
        beta[i] = sp.asin((x - c[i]) / L)
        D[i] = sp.Matrix([c[i], q[i]])
        E[i] = sp.Matrix([c[i], q[i] + h])
    E[3] = sp.Matrix([0, H])
    l, s, phi = {}, {}, {}
    for i in STRUTS:
        dx, dy = E[i][0] - B[0], E[i][1] - B[1]
        l[i] = sp.sqrt(dx**2 + dy**2)
        s[i] = sp.Matrix([dx, dy]) / l[i]
        phi[i] = sp.atan2(-dx, dy)  # s_i = (-sin phi_i, cos phi_i)
    return Points(A, B, D, E, q, beta, l, s, phi)


def joints() -> sp.Matrix:
    """Joint coordinates (q1, q2, l1, l2, l3) as closed forms in POSE (5x1)."""
    pt = points()
    return sp.Matrix([pt.q[1], pt.q[2], pt.l[1], pt.l[2], pt.l[3]])


@dataclass(frozen=True)
class Body:
    """A moving body: its mass, centre of mass, angle and inertia about its pivot.

    ``angle`` is None for a body that only translates (a slider); ``r`` is the distance from
    the pivot to the centre, so the central inertia is ``inertia - mass r^2``.
    """

    name: str
    mass: sp.Expr
    centre: sp.Matrix
    pivot: sp.Matrix
    angle: sp.Expr | None = None
    inertia: sp.Expr = sp.S.Zero
    r: sp.Expr = sp.S.Zero

    @property
    def central_inertia(self):
        return self.inertia - self.mass * self.r**2


def base_bodies() -> list:
    """The bodies every machine has: the platform, both sliders and both links."""
    pt = points()
    l0 = par("l0")
    out = [Body("platform", par("mN"), (pt.A + pt.B) / 2, pt.A, POSE[2], par("IN"), l0 / 2)]
    for i in (1, 2):
        out.append(Body(f"slider{i}", par(f"m1{i}"), pt.E[i], pt.E[i]))
        out.append(
            Body(
                f"link{i}",
                par(f"m2{i}"),
                (pt.A + pt.D[i]) / 2,
                pt.D[i],
                pt.beta[i],
                par(f"I2{i}"),
                par(f"L{i}") / 2,
            )
        )
    return out


def strut_bodies(i: int) -> list:
    """The two parts of strut i: the upper one pivots at E_i, the lower one at B."""
    pt = points()
    li1, li2 = par(f"l{i}1"), par(f"l{i}2")
    upper = Body(
        f"upper{i}",
        par(f"m3{i}"),
        pt.E[i] - li1 / 2 * pt.s[i],
        pt.E[i],
        pt.phi[i],
        par(f"I3{i}"),
        li1 / 2,
    )
    lower = Body(
        f"lower{i}",
        par(f"m4{i}"),
        pt.B + li2 / 2 * pt.s[i],
        pt.B,
        pt.phi[i],
        par(f"I4{i}"),
        li2 / 2,
    )
    return [upper, lower]


def bodies(struts) -> list:
    """Every body of a machine whose struts ``struts`` (a subset of 1, 2, 3) are present."""
    out = base_bodies()
    for i in STRUTS:
        if i in tuple(struts):
            out += strut_bodies(i)
    return out


def parameter_values(params) -> dict:
    """{name: float} from a mapping or from an object with ``as_dict()`` (a Parameters)."""
    items = params.as_dict() if hasattr(params, "as_dict") else dict(params)
    return {k: float(v) for k, v in items.items()}


class Compiled:
    """Expressions in POSE, RATE, ACCEL and parameters, compiled with :func:`sympy.lambdify`.

    Called as ``f(params, p, pd=None, pdd=None)`` with ``p``, ``pd``, ``pdd`` of shape (3,) or
    (N, 3) (omitted rates and accelerations are zero); the parameters are looked up by name
    in ``params``, so no parameter order is assumed. Returns (k,) or (N, k) for k expressions.
    """

    def __init__(self, exprs, modules="numpy"):
        exprs = [sp.sympify(e) for e in exprs]
        free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
        self.names = sorted(s.name for s in free if s not in POSE + RATE + ACCEL)
        args = list(POSE + RATE + ACCEL) + [par(n) for n in self.names]
        self._f = sp.lambdify(args, exprs, modules=modules, cse=True)
        self._n = len(exprs)

    def __call__(self, params, p, pd=None, pdd=None):
        vals = parameter_values(params)
        missing = [n for n in self.names if n not in vals]
        if missing:
            raise KeyError(f"parameter(s) {', '.join(missing)} not given")
        p = np.asarray(p, dtype=float)
        pd = np.zeros_like(p) if pd is None else np.asarray(pd, dtype=float)
        pdd = np.zeros_like(p) if pdd is None else np.asarray(pdd, dtype=float)
        cols = [*np.moveaxis(p, -1, 0), *np.moveaxis(pd, -1, 0), *np.moveaxis(pdd, -1, 0)]
        out = self._f(*cols, *[vals[n] for n in self.names])
        shape = p.shape[:-1]
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), shape) for v in out], -1)
