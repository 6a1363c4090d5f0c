"""Inertial forces and moments about the pivots and the virtual-work equation (Eqs. 32-43).

Every moving body is described by its pivot (the point the paper chooses), the pivot's velocity
and acceleration, the body's angular velocity and acceleration, the vector r_PG from the pivot to
the centre of mass, and the rotational inertia I_P about the pivot. Its inertial wrench about the
pivot (gravity included) is

    F   = -m (a_P + omegadot E r_PG - omega^2 r_PG - g)
    M_P = -I_P omegadot - m r_PG x (a_P - g)

and the virtual-work equation (Eq. 42) with the link Jacobians H = d v_P / d pdot,
G = d omega / d pdot gives the generalized force the actuators must supply,

    Q = -sum_b (H_b^T F_b + G_b^T M_b),       J_a^T tau_a = Q - Q_ext  (Eqs. 43, 50).
"""

from dataclasses import dataclass

import sympy as sp

from .kinematics import link_jacobians
from .layout import symbol
from .planar import cross, rotate90
from .symbols import GRAVITY, RATE, P


@dataclass
class Body:
    """A moving body as the virtual-work equation sees it (see module docstring)."""

    name: str
    mass: sp.Expr
    inertia: sp.Expr  # about the pivot
    v_pivot: sp.Matrix
    a_pivot: sp.Matrix
    omega: sp.Expr
    omegadot: sp.Expr
    r_pg: sp.Matrix
    eqs_wrench: str


def bodies(prog, pos, vel, acc):
    """The eleven moving bodies of MODEL.md's table (its text says 10), in a fixed order.

    Pivot velocities and accelerations are the time derivatives of the pivot positions
    (E_i for a slider and an upper strut part, D_i for a link, B for a lower part, A for the
    platform); angular accelerations are the time derivatives of the angular rates.
    """

    def body(name, m, inertia, pivot, omega, r_pg, eqs):
        v = prog.ddt(pivot)
        return Body(name, m, inertia, v, prog.ddt(v), omega, prog.ddt(omega), r_pg, eqs)

    zero = sp.S.Zero
    out = [
        body(
            f"slider{i}", P[f"m1{i}"], zero, pos.slider_point[i], zero, sp.zeros(2, 1), "Eqs. 32-33"
        )
        for i in (1, 2)
    ]
    out += [
        body(
            f"link{i}",
            P[f"m2{i}"],
            P[f"I2{i}"],
            pos.D[i],
            vel.bd[i],
            -P[f"L{i}"] / 2 * pos.n[i],
            "Eqs. 34-35",
        )
        for i in (1, 2)
    ]
    out += [
        body(
            f"upper{i}",
            symbol(f"m3{i}"),
            symbol(f"I3{i}"),
            pos.Ecol[i],
            vel.phid[i],
            -symbol(f"l{i}1") / 2 * pos.s[i],
            "Eqs. 36-37",
        )
        for i in pos.layout.struts
    ]
    out += [
        body(
            f"lower{i}",
            symbol(f"m4{i}"),
            symbol(f"I4{i}"),
            pos.Bp[i],
            vel.phid[i],
            symbol(f"l{i}2") / 2 * pos.s[i],
            "Eqs. 38-39",
        )
        for i in pos.layout.struts
    ]
    out.append(body("platform", P["mN"], P["IN"], pos.A, RATE[2], pos.RrB / 2, "Eqs. 40-41"))
    return out


def inertial_wrenches(prog, body_list):
    """Eqs. 32-41: inertial force (N) and moment about the pivot (N m) of each body."""
    out = {}
    g = GRAVITY
    for b in body_list:
        a_rel = b.a_pivot - g
        F = -b.mass * (a_rel + b.omegadot * rotate90(b.r_pg) - b.omega**2 * b.r_pg)
        M = -b.inertia * b.omegadot - b.mass * cross(b.r_pg, a_rel)
        Fs = sp.Matrix(
            [
                e
                if sp.sympify(e).is_Atom
                else prog.define(
                    f"F_{b.name}_{c}", e, b.eqs_wrench, f"inertial force on {b.name} (N)"
                )
                for e, c in zip(F, "xy")
            ]
        )
        Ms = sp.sympify(M)
        if not Ms.is_Atom:
            Ms = prog.define(
                f"M_{b.name}",
                Ms,
                b.eqs_wrench,
                f"inertial moment on {b.name} about its pivot (N m)",
            )
        out[b.name] = (Fs, Ms)
    return out


def generalized_force(prog, pos, vel, acc):
    """Eqs. 42-43: Q = -sum_b (H_b^T F_b + G_b^T M_b), on p = (x, y, alpha)."""
    body_list = bodies(prog, pos, vel, acc)
    HG = link_jacobians(prog, body_list)
    wrenches = inertial_wrenches(prog, body_list)
    # the family's kernels take the moments of the bodies that turn together (a strut's two
    # parts) as one sum, G^T (M_upper + M_lower): the same Q in fewer operations
    turning = {}
    for b in body_list:
        key = b.omega if pos.layout.generic else b.name
        turning.setdefault(key, []).append(b)
    Q = []
    for k, c in enumerate(("x", "y", "alpha")):
        terms = []
        for b in body_list:
            H, _ = HG[b.name]
            F, _ = wrenches[b.name]
            terms.append(H[0, k] * F[0] + H[1, k] * F[1])
        for group in turning.values():
            G = HG[group[0].name][1]
            terms.append(G[0, k] * sp.Add(*[wrenches[b.name][1] for b in group]))
        Q.append(
            prog.define(
                f"Q_{c}",
                -sp.Add(*terms),
                "Eq. 43",
                f"generalized force on {c} ({'N m' if c == 'alpha' else 'N'})",
            )
        )
    return sp.Matrix(Q), body_list, HG
