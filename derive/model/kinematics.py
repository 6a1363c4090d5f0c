"""Velocity analysis, Jacobian, link Jacobians and accelerations (Eqs. 9-31).

Rates are derived by differentiating the loop-closure constraints (Eqs. 2-3) in time and
solving for the unknown rates; accelerations by differentiating the rates once more. The
Jacobian and the link Jacobians are the partial derivatives of the joint and pivot velocities
with respect to pdot.
"""

from types import SimpleNamespace

import sympy as sp

from .symbols import ACCEL, RATE, P, alphad, x, xd, y, yd


def _unit_simplify(expr, pairs):
    """Simplify ``expr`` using sin^2 + cos^2 = 1 for each (sin, cos) symbol pair."""
    num, den = sp.fraction(sp.together(expr))
    for sn, cs in pairs:
        den = sp.expand(den.subs(sn**2, 1 - cs**2))
        num = sp.expand(num.subs(sn**2, 1 - cs**2))
    return sp.factor_terms(num / den)


def _solve_rates(prog, constraint, angle_pair, known_rates, unknown_names, eqs, docs):
    """Differentiate a vector constraint in time and solve for two unknown rates.

    ``angle_pair`` = (sin, cos) symbols of the angle whose rate is unknown; ``known_rates``
    maps the other position symbols with unknown rates to a placeholder.
    """
    u = sp.symbols("u_rate0 u_rate1")
    sn, cs = angle_pair
    saved = {k: prog.rates.get(k) for k in (sn, cs, *known_rates)}
    prog.set_rate(sn, cs * u[1])
    prog.set_rate(cs, -sn * u[1])
    for sym in known_rates:
        prog.set_rate(sym, u[0])
    dc = prog.ddt(constraint)
    sol = sp.solve(list(dc), list(u), dict=True)[0]
    for k, v in saved.items():
        if v is None:
            prog.rates.pop(k, None)
        else:
            prog.rates[k] = v
    out = []
    for name, ui, eq, doc in zip(unknown_names, u, eqs, docs):
        out.append(prog.define(name, _unit_simplify(sol[ui], [angle_pair]), eq, doc))
    return out


def velocity_analysis(prog, pos):
    """Eqs. 9-13: rates of B, of the sliders, links and struts."""
    v = SimpleNamespace()
    # Eq. 9, for each platform joint (the paper's B, or B_j of each strut)
    v.vBp = {}
    for j, name in pos.point.items():
        if name in v.vBp:
            continue
        B = pos.Bp[j]
        v.vBp[name] = prog.define_vector(
            f"v{name}", prog.ddt(B), "Eq. 9", f"velocity of {name} (m/s)"
        )
        prog.set_rate(B[0], v.vBp[name][0])
        prog.set_rate(B[1], v.vBp[name][1])
    v.vB = v.vBp.get("B")
    v.qd, v.bd, v.ld, v.phid = {}, {}, {}, {}
    for i in (1, 2):
        constraint = pos.D[i] - sp.Matrix([x, y]) - P[f"L{i}"] * pos.n[i]  # Eq. 2
        v.qd[i], v.bd[i] = _solve_rates(
            prog,
            constraint,
            (pos.sb[i], pos.cb[i]),
            [pos.q[i]],
            [f"qd{i}", f"bd{i}"],
            ["Eq. 10", "Eq. 11"],
            [f"slider {i} rate (m/s)", f"d beta_{i}/dt (rad/s)"],
        )
        prog.set_rate(pos.q[i], v.qd[i])
        prog.set_rate(pos.sb[i], pos.cb[i] * v.bd[i])
        prog.set_rate(pos.cb[i], -pos.sb[i] * v.bd[i])
    if pos.layout.generic:
        # E_j rides on the slider its anchor selects: its rate, one symbol per strut
        for j in pos.layout.struts:
            E = pos.Ecol[j]
            prog.set_rate(E[0], 0)
            vE = prog.define(
                f"vE{j}_y", prog.ddt(prog.definition(E[1]).expr), "Eq. 9", f"rate of E_{j} (m/s)"
            )
            prog.set_rate(E[1], vE)
    for i in pos.layout.struts:
        be = pos.BE[i]
        constraint = be - pos.l[i] * pos.s[i]  # Eq. 3
        # BE_i rates follow from its definition (E_i and B rates are known)
        for c in be:
            prog.set_rate(c, prog.ddt(prog.definition(c).expr))
        v.ld[i], v.phid[i] = _solve_rates(
            prog,
            constraint,
            (pos.sphi[i], pos.cphi[i]),
            [pos.l[i]],
            [f"ld{i}", f"phid{i}"],
            ["Eq. 12", "Eq. 13"],
            [f"strut {i} stretch rate (m/s)", f"d phi_{i}/dt (rad/s)"],
        )
        prog.set_rate(pos.l[i], v.ld[i])
        prog.set_rate(pos.sphi[i], pos.cphi[i] * v.phid[i])
        prog.set_rate(pos.cphi[i], -pos.sphi[i] * v.phid[i])
    v.qdot = [v.qd[1], v.qd[2]] + [v.ld[j] for j in pos.layout.struts]
    v.layout = pos.layout
    return v


def jacobian(prog, vel):
    """Eqs. 14-15: J[j, k] = d qdot_j / d pdot_k, rows (q1, q2, l1, ..., ln)."""
    names = vel.layout.joint_names
    J = sp.zeros(len(names), 3)
    for j, qd in enumerate(vel.qdot):
        for k, (rate, c) in enumerate(zip(RATE, "xya")):
            e = sp.factor_terms(prog.grad(qd, rate))
            if not e.is_Atom:
                coord, unit = ("alpha", "m/rad") if c == "a" else (c, "m/m")
                e = prog.define(f"J_{names[j]}_{c}", e, "Eq. 15", f"d{names[j]}/d{coord} ({unit})")
            J[j, k] = e
    return J


def acceleration_analysis(prog, pos, vel):
    """Eqs. 26-31: accelerations of B, of the sliders, links and struts."""
    a = SimpleNamespace()
    prog.set_rate(xd, ACCEL[0])
    prog.set_rate(yd, ACCEL[1])
    prog.set_rate(alphad, ACCEL[2])
    a.aBp = {}
    for name, vB in vel.vBp.items():
        expr = sp.Matrix([prog.definition(c).expr for c in vB])
        a.aBp[name] = prog.define_vector(
            f"a{name}", prog.ddt(expr), "Eq. 26", f"acceleration of {name} (m/s^2)"
        )
        prog.set_rate(vB[0], a.aBp[name][0])
        prog.set_rate(vB[1], a.aBp[name][1])
    a.aB = a.aBp.get("B")
    a.qdd, a.bdd, a.ldd, a.phidd = {}, {}, {}, {}
    for i in (1, 2):
        a.bdd[i] = prog.define(
            f"bdd{i}",
            prog.ddt(prog.definition(vel.bd[i]).expr),
            "Eq. 29",
            f"d2 beta_{i}/dt2 (rad/s^2)",
        )
        prog.set_rate(vel.bd[i], a.bdd[i])
        a.qdd[i] = prog.define(
            f"qdd{i}",
            prog.ddt(prog.definition(vel.qd[i]).expr),
            "Eq. 27",
            f"slider {i} acceleration (m/s^2)",
        )
        prog.set_rate(vel.qd[i], a.qdd[i])
    aE = {}
    if pos.layout.generic:
        for j in pos.layout.struts:
            vE = prog.rate_of(pos.Ecol[j][1])
            aE[j] = prog.define(
                f"aE{j}_y",
                prog.ddt(prog.definition(vE).expr),
                "Eq. 31",
                f"acceleration of E_{j} (m/s^2)",
            )
            prog.set_rate(vE, aE[j])
    for i in pos.layout.struts:
        a.ldd[i] = prog.define(
            f"ldd{i}",
            prog.ddt(prog.definition(vel.ld[i]).expr),
            "Eq. 28",
            f"strut {i} stretch acceleration (m/s^2)",
        )
        a.phidd[i] = prog.define(
            f"phidd{i}",
            _phidd(prog, pos, vel, a.aBp, aE, i),
            "Eq. 30",
            f"d2 phi_{i}/dt2 (rad/s^2)",
        )
        prog.set_rate(vel.ld[i], a.ldd[i])
        prog.set_rate(vel.phid[i], a.phidd[i])
    # Eq. 31: the pivots' accelerations, by differentiating their positions twice
    # (D_i and E_i move with slider i; E_3 is fixed)
    a.aE = {i: prog.ddt(prog.ddt(pos.Ecol[i])) for i in pos.layout.struts}
    a.aA = prog.ddt(prog.ddt(pos.A))
    return a


def _phidd(prog, pos, vel, aBp, aE, i):
    """d2 phi_i/dt2: the rate of Eq. 13, or for the family's machines the same in fewer
    operations. Eq. 3 differentiated twice, projected on n = ds/dphi = -(cos phi, sin phi):
    n . (a_E - a_B) = 2 ldot phidot + l phiddot (n . s = 0, dn/dphi = -s; E_i's x is fixed)."""
    if not pos.layout.generic:
        return prog.ddt(prog.definition(vel.phid[i]).expr)
    aB = aBp[pos.point[i]]
    n_rel = pos.cphi[i] * aB[0] + pos.sphi[i] * (aB[1] - aE[i])
    return (n_rel - 2 * vel.ld[i] * vel.phid[i]) / pos.l[i]


def link_jacobians(prog, bodies):
    """Eqs. 16-25: H = d v_pivot / d pdot (2x3) and G = d omega / d pdot (1x3) of each body."""
    out = {}
    for b in bodies:
        H = sp.Matrix(2, 3, lambda r, k: sp.factor_terms(prog.grad(b.v_pivot[r], RATE[k])))
        G = sp.Matrix(1, 3, lambda r, k: sp.factor_terms(prog.grad(b.omega, RATE[k])))
        out[b.name] = (H, G)
    return out
