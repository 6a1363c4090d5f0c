"""The independent counterparts of the audited quantities, and the verdicts that hold by
construction.

A printed equation is compared with a quantity of the derivation; where that quantity is defined
by the equation itself (or the comparison reduces to an identity through the derivation's own
definitions, e.g. J pdot = qdot with J defined as d qdot / d pdot), agreement would show
nothing. So every quantity the independent reference of :mod:`derive.reference` can compute is
compared with that instead:

- positions, rates, the Jacobian, link Jacobians and accelerations: the closed-form placement of
  :mod:`derive.reference.placement` and its time derivatives along p(t);
- the inertial wrenches about the pivots: Newton-Euler from the reference's centres of mass,
  ``F = -m (a_G - g)``, ``M_P = -I_G omegadot - r_PG x m (a_G - g)``;
- the generalized force (Eqs. 43, 50) and the actuator forces of the virtual-work check
  (Eq. 42): Lagrange's equations of :mod:`derive.reference.lagrange`.

What the reference cannot check holds by construction: :data:`BY_CONSTRUCTION` says why, in one
line per equation; the audit reports it beside the (unchanged) verdict.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from ..reference import lagrange, placement
from ..reference.placement import POSE, STRUTS, ddt, par

#: Equation number -> why its verdict holds by construction (no independent check exists).
BY_CONSTRUCTION = {
    1: "B = A + R(alpha) r'_B is how MODEL.md defines the platform's pose (alpha, l0): the "
    "derivation and the reference both place B by this formula.",
    17: "A slider only translates (MODEL.md): its angular velocity is 0 by definition, so G_1i "
    "= 0 in every model.",
    24: "A = (x, y) defines the pose: the velocity of A is (xdot, ydot) by definition, so H_N "
    "= [e1, e2]^T in every model.",
    25: "alpha is a coordinate of the pose: the platform's angular velocity is alphadot by "
    "definition, so G_N = e3^T in every model.",
    33: "A slider is a point mass at its pivot that only translates (MODEL.md): its moment "
    "about the pivot is 0 by definition.",
    45: "MODEL.md's reading of this equation defines u_i, so the corrected form is the "
    "derivation's own formula (there is no independent model of the strut deformation); "
    "the erratum (the printed form is dimensionally inconsistent) is a real finding.",
    48: "MODEL.md's reading of this equation defines u^J_i, so the corrected form is the "
    "derivation's own formula; the erratum (dimensionally inconsistent) is a real finding.",
    49: "d alpha is defined as the least-squares solution of the compatibility equations "
    "(MODEL.md), and the convention reading is their normal equation.",
}

#: What each independent counterpart is (for the audit's "checked_against" field).
SOURCES = {
    "placement": "the closed-form placement of derive/reference/placement.py",
    "rates": "time derivatives of the closed-form placement (derive/reference/placement.py)",
    "wrenches": "Newton-Euler from the centres of mass of derive/reference/placement.py",
    "lagrange": "Lagrange's equations (derive/reference/lagrange.py)",
}


def _by(idx, fn):
    return {f"i={i}": fn(i) for i in idx}


def _bodies():
    return {b.name: b for b in placement.bodies(STRUTS)}


def _wrench(b):
    """Inertial force (2x1) and moment about the pivot (1x1) of a reference body, gravity
    included, from the acceleration of its centre."""
    g = sp.Matrix([0, -par("g")])
    a_G = ddt(ddt(b.centre))
    F = -b.mass * (a_G - g)
    r = b.centre - b.pivot
    rel = b.mass * (a_G - g)
    M = -(r[0] * rel[1] - r[1] * rel[0])
    if b.angle is not None:
        M = M - b.central_inertia * ddt(ddt(b.angle))
    return F, sp.Matrix([[M]])


@cache
def targets() -> dict:
    """{equation: (source, {label: Matrix})} of the counterparts in closed form, and the names
    of the Lagrange generalized force (evaluated numerically, see :func:`lagrange_Q`)."""
    pt = placement.points()
    bodies = _bodies()
    M1 = lambda e: sp.Matrix([[e]])  # noqa: E731
    jac = lambda v: sp.Matrix(v).jacobian(sp.Matrix(POSE))  # noqa: E731
    vB, aB = ddt(pt.B), ddt(ddt(pt.B))
    t = {
        1: ("placement", {"": pt.B}),
        2: ("placement", _by((1, 2), lambda i: pt.D[i])),
        3: ("placement", _by((1, 2, 3), lambda i: pt.E[i])),
        4: ("placement", {"": M1(pt.q[1])}),
        5: ("placement", {"": M1(pt.q[2])}),
        6: ("placement", {"": M1(pt.l[1])}),
        7: ("placement", {"": M1(pt.l[2])}),
        8: ("placement", {"": M1(pt.l[3])}),
        9: ("rates", {"": vB}),
        10: ("rates", _by((1, 2), lambda i: M1(ddt(pt.q[i])))),
        11: ("rates", _by((1, 2), lambda i: M1(ddt(pt.beta[i])))),
        12: ("rates", _by((1, 2, 3), lambda i: M1(ddt(pt.l[i])))),
        13: ("rates", _by((1, 2, 3), lambda i: M1(ddt(pt.phi[i])))),
        14: ("rates", {"": ddt(placement.joints())}),
        15: ("rates", {"": jac(placement.joints())}),
        26: ("rates", {"": aB}),
        27: ("rates", _by((1, 2), lambda i: M1(ddt(ddt(pt.q[i]))))),
        28: ("rates", _by((1, 2, 3), lambda i: M1(ddt(ddt(pt.l[i]))))),
        29: ("rates", _by((1, 2), lambda i: M1(ddt(ddt(pt.beta[i]))))),
        30: ("rates", _by((1, 2, 3), lambda i: M1(ddt(ddt(pt.phi[i]))))),
        31: ("rates", _by((1, 2), lambda i: ddt(ddt(pt.D[i])))),
        44: ("rates", {"": sp.Matrix([sp.diff(pt.l[i], POSE[2]) for i in STRUTS])}),
        46: ("rates", _by(STRUTS, lambda i: ddt(ddt(bodies[f"upper{i}"].centre)))),
        47: ("rates", _by(STRUTS, lambda i: ddt(ddt(bodies[f"lower{i}"].centre)))),
    }
    kinds = [
        (16, "slider", "H", (1, 2)),
        (17, "slider", "G", (1, 2)),
        (18, "link", "H", (1, 2)),
        (19, "link", "G", (1, 2)),
        (20, "upper", "H", STRUTS),
        (21, "upper", "G", STRUTS),
        (22, "lower", "H", STRUTS),
        (23, "lower", "G", STRUTS),
        (24, "platform", "H", None),
        (25, "platform", "G", None),
    ]
    for k, kind, which, idx in kinds:

        def link_jacobian(name, which=which):
            b = bodies[name]
            if which == "H":
                return jac(b.pivot)
            return sp.zeros(1, 3) if b.angle is None else jac([b.angle])

        t[k] = (
            "rates",
            {"": link_jacobian(kind)}
            if idx is None
            else _by(idx, lambda i, kind=kind, f=link_jacobian: f(f"{kind}{i}")),
        )
    for k, kind, idx in (
        (32, "slider", (1, 2)),
        (34, "link", (1, 2)),
        (36, "upper", STRUTS),
        (38, "lower", STRUTS),
        (40, "platform", None),
    ):
        name = lambda i, kind=kind: kind if i is None else f"{kind}{i}"
        pick = lambda j, name=name: lambda i: _wrench(bodies[name(i)])[j]
        t[k] = ("wrenches", {"": pick(0)(None)} if idx is None else _by(idx, pick(0)))
        t[k + 1] = ("wrenches", {"": pick(1)(None)} if idx is None else _by(idx, pick(1)))
    return t


#: Symbols standing for the Lagrange generalized force in the comparisons (Eqs. 43, 50).
Q_LAGRANGE = sp.Matrix([sp.Symbol(f"Q_lagrange_{c}", real=True) for c in ("x", "y", "alpha")])


@cache
def _compiled():
    """One lambdified function over every closed-form counterpart (parameters by name)."""
    entries = []
    for k, (_, mats) in sorted(targets().items()):
        for label, mat in mats.items():
            for r in range(mat.shape[0]):
                for c in range(mat.shape[1]):
                    entries.append(((k, label, r, c), mat[r, c]))
    return [key for key, _ in entries], placement.Compiled([e for _, e in entries])


def _symbol(k, label, r, c):
    return sp.Symbol(f"ref{k}_{label.replace('=', '')}_{r + 1}{c + 1}", real=True)


@cache
def reference_targets() -> dict:
    """{equation: (source, {label: Matrix})}: every independent counterpart, as symbols whose
    values :func:`evaluate` gives (Eqs. 43 and 50: the Lagrange generalized force)."""
    out = {}
    for k, (src, mats) in targets().items():
        out[k] = (
            src,
            {
                label: sp.Matrix(*m.shape, lambda r, c, k=k, label=label: _symbol(k, label, r, c))
                for label, m in mats.items()
            },
        )
    out[43] = ("lagrange", {"": Q_LAGRANGE})
    return out


def evaluate(params, p, pd, pdd) -> dict:
    """{symbol: (n,) values} of every counterpart of :func:`reference_targets` at the states
    (n, 3) for the parameter set (a mapping by name)."""
    keys, f = _compiled()
    with np.errstate(all="ignore"):
        vals = f(params, p, pd, pdd)
    env = {_symbol(*key): vals[:, j] for j, key in enumerate(keys)}
    Q = lagrange_Q(params, p, pd, pdd)
    for j, s in enumerate(Q_LAGRANGE):
        env[s] = Q[:, j]
    return env


def lagrange_Q(params, p, pd, pdd) -> np.ndarray:
    """Q (n, 3) of Lagrange's equations with every strut present (all five actuators)."""
    return lagrange.numeric().Q(params, p, pd, pdd)


def jacobian(params, p) -> np.ndarray:
    """The reference Jacobian d q / d p (n, 5, 3) at poses p (n, 3)."""
    keys, f = _compiled()
    vals = f(params, p)
    J = np.empty((p.shape[0], 5, 3))
    for j, (k, _, r, c) in enumerate(keys):
        if k == 15:
            J[:, r, c] = vals[:, j]
    return J
