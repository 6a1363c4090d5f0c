"""What is emitted: every kernel of ``generated/``, its inputs, outputs and definitions.

Each module of ``generated/`` is a title, the equations it implements and a list of
:class:`Kernel`. A kernel's definitions are those of the derivation its outputs need
(:func:`plain`), or those left after substituting values for some inputs (:func:`specialize`:
the mass matrix, the bias and the gravity forces are the generalized force at special states).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..model import build, build_chain
from ..model.assemble import build_redundancy
from ..model.symbols import ACCEL, P, RATE
from .program import Definition


@dataclass
class Kernel:
    """One emitted function."""

    name: str
    doc: str
    inputs: tuple          # names of input arrays, e.g. ("p", "pd")
    outputs: list          # [(array name, [expr, ...], doc)]
    defs: list             # [Definition] the needed definitions, in program order
    uses_active: bool = False


def specialize(prog, outputs, subs, suffix, where):
    """Definitions of ``prog`` needed for ``outputs`` after substituting ``subs``.

    A definition whose value changes is renamed with ``suffix`` and its description says
    ``at <where>``; one that becomes a number is folded into the expressions that use it; one
    no output needs any more is dropped. Returns (definitions, outputs).
    """
    subs = {k: sp.sympify(v) for k, v in subs.items()}
    defs = []
    for d in prog.dependencies(outputs):
        e = d.expr.xreplace(subs)
        if e.is_Number:
            subs[d.symbol] = e
        elif e != d.expr:
            new = sp.Symbol(str(d.symbol) + suffix, real=True)
            subs[d.symbol] = new
            defs.append(Definition(new, e, d.eq, f"{d.doc}, at {where}"))
        else:
            defs.append(d)
    outs = [sp.sympify(o).xreplace(subs) for o in outputs]
    needed = set().union(*(o.free_symbols for o in outs))
    kept = []
    for d in reversed(defs):
        if d.symbol in needed:
            kept.append(d)
            needed |= d.expr.free_symbols
    return kept[::-1], outs


def plain(prog, outputs):
    """Definitions of ``prog`` needed for ``outputs``, unchanged."""
    return prog.dependencies(outputs)


def _kinematics(m):
    prog = m.prog
    q = [m.pos.q[1], m.pos.q[2], m.pos.l[1], m.pos.l[2], m.pos.l[3]]
    beta_sc = [m.pos.sb[1], m.pos.cb[1], m.pos.sb[2], m.pos.cb[2]]
    phi_sc = [v for i in (1, 2, 3) for v in (m.pos.sphi[i], m.pos.cphi[i])]
    J = list(m.J)
    return ("Position and velocity analysis: inverse kinematics and Jacobian.",
            "Implements Eqs. 1-15.", [
        Kernel("inverse_kinematics",
               "Joint coordinates q = (q1, q2, l1, l2, l3) (m) and the sines and cosines of the "
               "link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).",
               ("p",), [("q", q, "joint coordinates (m)"),
                        ("beta_sc", beta_sc, "sin, cos of beta_1, beta_2"),
                        ("phi_sc", phi_sc, "sin, cos of phi_1..phi_3")],
               plain(prog, q + beta_sc + phi_sc)),
        Kernel("jacobian",
               "Jacobian J (5x3, row-major flat) with qdot = J pdot (Eqs. 9-15).",
               ("p",), [("J", J, "J row-major, rows q1, q2, l1, l2, l3; columns x, y, alpha")],
               plain(prog, J)),
    ])


def _dynamics(m):
    prog = m.prog
    Q = list(m.Q)
    no_rate = dict.fromkeys(RATE, 0)
    no_accel = dict.fromkeys(ACCEL, 0)
    no_gravity = {P["g"]: 0}
    mass_defs, columns = [], []
    for c in range(3):
        unit = {a: int(r == c) for r, a in enumerate(ACCEL)}
        at = "pdot = 0, pddot = ({}), g = 0".format(", ".join(str(v) for v in unit.values()))
        d, o = specialize(prog, Q, {**no_rate, **unit, **no_gravity}, f"_m{c}", at)
        known = {x.symbol for x in mass_defs}
        mass_defs += [x for x in d if x.symbol not in known]
        columns.append(o)
    M = [columns[c][r] for r in range(3) for c in range(3)]
    C_defs, C = specialize(prog, Q, {**no_accel, **no_gravity}, "_c", "pddot = 0, g = 0")
    G_defs, G = specialize(prog, Q, {**no_rate, **no_accel}, "_g", "pdot = 0, pddot = 0")
    return ("Inverse dynamics by the principle of virtual work.",
            "Implements Eqs. 1-43 (generalized force Q = M pddot + C + G).", [
        Kernel("generalized_forces",
               "Generalized force Q (N, N, N m) on p = (x, y, alpha) that inertia and gravity "
               "demand, J_a^T tau_a = Q - Q_ext (Eqs. 1-43).",
               ("p", "pd", "pdd"), [("Q", Q, "Q = (Qx, Qy, Qalpha)")], plain(prog, Q)),
        Kernel("mass_matrix",
               "Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part "
               "of Q (Eqs. 1-43 with pdot = 0, g = 0).",
               ("p",), [("M", M, "M row-major")], mass_defs),
        Kernel("bias_forces",
               "Velocity-product forces C(p, pdot) (N, N, N m): Q with pddot = 0, g = 0 "
               "(Eqs. 1-43).",
               ("p", "pd"), [("C", C, "C")], C_defs),
        Kernel("gravity_forces",
               "Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).",
               ("p",), [("G", G, "G")], G_defs),
    ])


def _deformation(m):
    dfm = m.deform
    outs = list(dfm["u"]) + list(dfm["u_joint"]) + list(dfm["U"]) + [dfm["d_alpha"]]
    return ("Flexible deformation of the struts and joints.",
            "Implements Eqs. 44-49 (with Eqs. 1-31).", [
        Kernel("deformation",
               "Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), "
               "compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation "
               "d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.",
               ("p", "pd", "pdd", "tau"),
               [("u", dfm["u"], "u1..u3 (m)"), ("u_joint", dfm["u_joint"], "uJ1..uJ3 (m)"),
                ("U", dfm["U"], "U1..U3 (m/rad)"),
                ("d_alpha", [dfm["d_alpha"]], "d_alpha (rad)")],
               plain(m.prog, outs), uses_active=True),
    ])


def _chain(c):
    dfm = c.deform
    chain_out = list(c.tau) + [dfm["d_alpha"], c.cond]
    tau = ("tau", list(c.tau), "tau1..tau5 (N), 0 for inactive actuators")
    d_alpha = ("d_alpha", [dfm["d_alpha"]], "d_alpha (rad)")
    cond = ("cond", [c.cond], "condF(J_a^T J_a)")
    return ("The full per-sample chain in one pass.",
            "Implements Eqs. 1-49 and the minimum-norm force distribution.", [
        Kernel("full_chain",
               "Inverse kinematics, Jacobian, generalized force Q, minimum-norm actuator forces "
               "tau (N) and angular deformation d_alpha (rad) in one pass, plus the Frobenius "
               "condition number of J_a^T J_a (>= cond2(J_a)^2).",
               ("p", "pd", "pdd", "fext"), [tau, d_alpha, cond],
               plain(c.prog, chain_out), uses_active=True),
        Kernel("deformation_chain",
               "As ``full_chain``, with the strut deformations u_i (m, Eq. 45), the joint "
               "deformations u^J_i (m, Eq. 48) and the compatibility U_i (m/rad, Eq. 44) "
               "under the minimum-norm forces, in one pass.",
               ("p", "pd", "pdd", "fext"),
               [tau, ("u", dfm["u"], "u1..u3 (m)"), ("u_joint", dfm["u_joint"], "uJ1..uJ3 (m)"),
                ("U", dfm["U"], "U1..U3 (m/rad)"), d_alpha, cond],
               plain(c.prog, chain_out + dfm["u"] + dfm["u_joint"] + dfm["U"]),
               uses_active=True),
    ])


def _redundancy(c):
    P = [c.P[j, k] for j in range(5) for k in range(j, 5)]
    b = list(c.b[2:])
    outs = list(c.tau) + P + [c.a0] + b + [c.cond]
    return ("What every balancing force distribution needs, in one pass.",
            "Implements Eqs. 1-49, the minimum-norm force distribution, the projector onto "
            "null(J_a^T) and d_alpha affine in tau.", [
        Kernel("redundancy_chain",
               "Minimum-norm actuator forces tau (N), the orthogonal projector P onto the null "
               "space of J_a^T (joint order; every balancing tau is tau + P mu), the "
               "coefficients of d_alpha = a0 + b . tau (Eq. 49; b of q1, q2 is 0) and the "
               "Frobenius condition number of J_a^T J_a, in one pass.",
               ("p", "pd", "pdd", "fext"),
               [("tau", list(c.tau), "tau1..tau5 (N), 0 for inactive actuators"),
                ("P", P, "P upper triangle row by row: (q1,q1), (q1,q2), ..., (l3,l3)"),
                ("a0", [c.a0], "d_alpha at tau = 0 (rad)"),
                ("b", b, "d d_alpha / d tau of l1, l2, l3 (rad/N)"),
                ("cond", [c.cond], "condF(J_a^T J_a)")],
               plain(c.prog, outs), uses_active=True),
    ])


def kernels():
    """All emitted modules: {file name: (title, equations, [Kernel])}."""
    m = build()
    return {"kinematics.py": _kinematics(m), "dynamics.py": _dynamics(m),
            "deformation.py": _deformation(m), "chain.py": _chain(build_chain()),
            "redundancy.py": _redundancy(build_redundancy())}
