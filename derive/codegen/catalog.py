"""What is emitted: every kernel of ``generated/``, its inputs, outputs and definitions.

Each module of ``generated/`` is a :class:`Module`: a title, the equations it implements, a list
of :class:`Kernel` and the names of the hand-written helpers its kernels call (which each
backend provides, ``derive/codegen/backends/<name>/``). A kernel's definitions are those of the
derivation its outputs need (:func:`plain`), or those left after substituting values for some
inputs (:func:`specialize`: the mass matrix, the bias and the gravity forces are the generalized
force at special states). Each output carries its shape per sample and the name of each row
(:class:`Output`), from which ``generated/machine.py`` describes it. Nothing here is the text of
a backend.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product
from typing import NamedTuple

import sympy as sp

from ..model import build, build_chain, build_design, build_stiffness, elements, forward, vibration
from ..model.assemble import build_family_chain, build_redundancy
from ..model.layout import MAX_STRUTS, PAPER, Layout, family
from ..model.symbols import (
    ACCEL,
    JOINT_NAMES,
    POSE,
    RATE,
    TAU,
    WRENCH,
    P,
)
from .program import Definition, Program


def input_arrays(layout: Layout) -> dict:
    """The rows of each input array a kernel of ``layout``'s machine can take."""
    return {"p": POSE, "pd": RATE, "pdd": ACCEL, "fext": WRENCH, "tau": layout.tau}


#: The rows of each input array a kernel of the paper's machine can take.
INPUT_ARRAYS = input_arrays(PAPER)
assert INPUT_ARRAYS["tau"] == TAU

_POSE = tuple(str(s) for s in POSE)  # x, y, alpha
_STRUTS = JOINT_NAMES[2:]  # l1, l2, l3
_LINKS = ("link1", "link2")  # link i joins A to D_i (MODEL.md)


class Output(NamedTuple):
    """An array a kernel writes: ``exprs`` one per row, ``doc`` what it holds; ``shape`` per
    sample in the runtime's result and ``rows`` the name of each row (None: a scalar, ``()``
    and the array's own name)."""

    name: str
    exprs: list
    doc: str
    shape: tuple | None = None
    rows: tuple | None = None


def scalar(name, expr, doc) -> Output:
    """One row, shape ``()``."""
    return Output(name, [expr], doc, (), (name,))


def vector(name, exprs, doc, over) -> Output:
    """One row per label of ``over``, named ``name[label]``, shape ``(len(over),)``."""
    assert len(exprs) == len(over), name
    return Output(name, list(exprs), doc, (len(over),), tuple(f"{name}[{o}]" for o in over))


def named(name, exprs, doc, rows) -> Output:
    """One row per name of ``rows`` (each a quantity of its own), shape ``(len(rows),)``."""
    assert len(exprs) == len(rows), name
    return Output(name, list(exprs), doc, (len(rows),), tuple(rows))


def matrix(name, exprs, doc, rows, cols) -> Output:
    """A matrix row-major flat, rows named ``name[row,col]``, shape ``(len(rows), len(cols))``."""
    assert len(exprs) == len(rows) * len(cols), name
    labels = tuple(f"{name}[{r},{c}]" for r, c in product(rows, cols))
    return Output(name, list(exprs), doc, (len(rows), len(cols)), labels)


def _exprs(outputs):
    return [e for o in outputs for e in o[1]]


@dataclass
class Finish:
    """The tail of a one-pass chain: derived quantities kept as locals and handed, per sample,
    to a program of the module's hand-written helpers, whose results the kernel stores.

    ``program`` names the program and its option (``("sample2", "WEIGHTED")``: the backend's
    text calls it, the Numba one ``derive/codegen/backends/numba/helpers.py``); without it,
    ``setup`` and ``call`` are that text already (a backend's own, for its tests)."""

    quantities: list  # [(name, [expr, ...])]: the program's arguments, not stored
    setup: list  # lines before the loop: the program's loop-invariant arguments
    call: str  # "<results> = <program>(...)", {name} standing for "expr, expr, ..."
    stores: list  # [Output or (array name, [result name, ...], doc)], out_<array>[row, i]
    program: tuple = ()  # (program name, option) of the backend's helpers, or ()


class Module(NamedTuple):
    """A module of ``generated/``: ``helpers`` names the hand-written code its kernels call
    (``"pose_checks"``, ``"pose_column_pass"``, ``"vector_programs"``), from the backend;
    ``machine`` the layout of struts its kernels were derived for."""

    title: str
    eqs: str
    kernels: list
    helpers: tuple = ()
    machine: Layout = PAPER


@dataclass
class Kernel:
    """One emitted function."""

    name: str
    doc: str
    inputs: tuple  # names of input arrays, e.g. ("p", "pd")
    outputs: list  # [(array name, [expr, ...], doc)]
    defs: list  # [Definition] the needed definitions, in program order
    uses_active: bool = False
    constants: tuple = ()  # [(name, doc, rows)]: per-call vectors after w
    finish: Finish | None = None
    layout: str = "columns"  # or "rows": the users' (N, k) rows, see render.render_kernel
    pose_checks: list | None = None  # rows only: q1, q2, l1, l2, l3, cb1, cb2 for _pose_reason
    validity: bool = False  # with pose_checks: flag its outputs d_alpha, u, u_joint's validity
    machine: Layout = PAPER  # the layout of struts the kernel was derived for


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


def checked(kernel, prog, pos):
    """The same kernel, named ``<name>_checked``, for the public API: it reads and writes the
    users' rows (``layout="rows"``, so no copy between layouts is needed) and writes each
    sample's reason code of the pose checks as it goes (the backend's pose checks, e.g.
    ``derive/codegen/backends/numba/pose_checks.py``), from q1, q2, l1, l2, l3, cos(beta_1),
    cos(beta_2) and the finiteness of its inputs, so neither an inverse kinematics pass before
    it nor a pass over the inputs or the checks is needed. A
    kernel with the deformation outputs (d_alpha, u, u_joint) also flags the samples outside
    the small-deformation model's validity, so that a batch with none needs no check of it."""
    checks = [pos.q[1], pos.q[2], pos.l[1], pos.l[2], pos.l[3], pos.cb[1], pos.cb[2]]
    exprs = _exprs(kernel.outputs) + checks
    return Kernel(
        kernel.name + "_checked",
        kernel.doc + " Also writes each sample's reason code of the pose checks.",
        kernel.inputs,
        kernel.outputs,
        plain(prog, exprs),
        kernel.uses_active,
        layout="rows",
        pose_checks=checks,
        validity={"d_alpha", "u", "u_joint"} <= {o[0] for o in kernel.outputs},
    )


def _sin_cos(angle, n):
    """sin_<angle>1, cos_<angle>1, sin_<angle>2, ...: the rows of a sin/cos output."""
    return tuple(f"{f}_{angle}{i}" for i in range(1, n + 1) for f in ("sin", "cos"))


_CHECK_ROWS = JOINT_NAMES + ("cos_beta1", "cos_beta2")


def _joints(m):
    """The joint coordinates q1, q2, l1, ..., ln of ``m``'s layout (expressions)."""
    return [m.pos.q[1], m.pos.q[2]] + [m.pos.l[j] for j in m.layout.struts]


def _names(layout):
    """(joint names, strut names, "q1, q2, l1, ..."): the rows of the joint-space outputs."""
    joints = layout.joint_names
    return joints, joints[2:], ", ".join(joints)


def _kinematics(m):
    prog = m.prog
    joints, _, listed = _names(m.layout)
    n = m.layout.n_struts
    q = _joints(m)
    beta_sc = [m.pos.sb[1], m.pos.cb[1], m.pos.sb[2], m.pos.cb[2]]
    phi_sc = [v for i in m.layout.struts for v in (m.pos.sphi[i], m.pos.cphi[i])]
    J = list(m.J)
    return (
        "Position and velocity analysis: inverse kinematics and Jacobian.",
        "Implements Eqs. 1-15.",
        [
            Kernel(
                "inverse_kinematics",
                f"Joint coordinates q = ({listed}) (m) and the sines and cosines of the "
                "link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).",
                ("p",),
                [
                    named("q", q, "joint coordinates (m)", joints),
                    named("beta_sc", beta_sc, "sin, cos of beta_1, beta_2", _sin_cos("beta", 2)),
                    named("phi_sc", phi_sc, f"sin, cos of phi_1..phi_{n}", _sin_cos("phi", n)),
                ],
                plain(prog, q + beta_sc + phi_sc),
            ),
            Kernel(
                "jacobian",
                f"Jacobian J ({len(joints)}x3, row-major flat) with qdot = J pdot (Eqs. 9-15).",
                ("p",),
                [
                    matrix(
                        "J",
                        J,
                        f"J row-major, rows {listed}; columns x, y, alpha",
                        joints,
                        _POSE,
                    )
                ],
                plain(prog, J),
            ),
        ],
    )


def _mass_matrix(prog, Q):
    """(definitions, M row-major flat): column c of M is Q at pdot = 0, pddot = e_c, g = 0."""
    no_rate = dict.fromkeys(RATE, 0)
    mass_defs, columns = [], []
    for c in range(3):
        unit = {a: int(r == c) for r, a in enumerate(ACCEL)}
        at = "pdot = 0, pddot = ({}), g = 0".format(", ".join(str(v) for v in unit.values()))
        d, o = specialize(prog, Q, {**no_rate, **unit, P["g"]: 0}, f"_m{c}", at)
        mass_defs = _merge(mass_defs, d)
        columns.append(o)
    return mass_defs, [columns[c][r] for r in range(3) for c in range(3)]


def _merge(defs, more):
    """``defs`` followed by the definitions of ``more`` it does not hold yet (order kept)."""
    known = {x.symbol for x in defs}
    return defs + [x for x in more if x.symbol not in known]


def _dynamics(m):
    prog = m.prog
    Q = list(m.Q)
    no_rate = dict.fromkeys(RATE, 0)
    no_accel = dict.fromkeys(ACCEL, 0)
    no_gravity = {P["g"]: 0}
    mass_defs, M = _mass_matrix(prog, Q)
    C_defs, C = specialize(prog, Q, {**no_accel, **no_gravity}, "_c", "pddot = 0, g = 0")
    G_defs, G = specialize(prog, Q, {**no_rate, **no_accel}, "_g", "pdot = 0, pddot = 0")
    generalized = Kernel(
        "generalized_forces",
        "Generalized force Q (N, N, N m) on p = (x, y, alpha) that inertia and gravity "
        "demand, J_a^T tau_a = Q - Q_ext (Eqs. 1-43).",
        ("p", "pd", "pdd"),
        [vector("Q", Q, "Q = (Qx, Qy, Qalpha)", _POSE)],
        plain(prog, Q),
    )
    return (
        "Inverse dynamics by the principle of virtual work.",
        "Implements Eqs. 1-43 (generalized force Q = M pddot + C + G).",
        [
            generalized,
            *_twins([generalized], prog, m),
            Kernel(
                "mass_matrix",
                "Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part "
                "of Q (Eqs. 1-43 with pdot = 0, g = 0).",
                ("p",),
                [matrix("M", M, "M row-major", _POSE, _POSE)],
                mass_defs,
            ),
            Kernel(
                "bias_forces",
                "Velocity-product forces C(p, pdot) (N, N, N m): Q with pddot = 0, g = 0 "
                "(Eqs. 1-43).",
                ("p", "pd"),
                [vector("C", C, "C", _POSE)],
                C_defs,
            ),
            Kernel(
                "gravity_forces",
                "Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).",
                ("p",),
                [vector("G", G, "G", _POSE)],
                G_defs,
            ),
        ],
        ("pose_checks",),
    )


def _twins(kernels, prog, m):
    """The row twins (:func:`checked`) of ``kernels``: the paper's machine only (their pose
    checks are written for its three struts); the family's kernels run on columns."""
    return [] if m.layout.generic else [checked(k, prog, m.pos) for k in kernels]


def _strut_outputs(dfm, layout):
    """u, u_joint and U of the struts."""
    n, struts = layout.n_struts, layout.joint_names[2:]
    return [
        vector("u", dfm["u"], f"u1..u{n} (m)", struts),
        vector("u_joint", dfm["u_joint"], f"uJ1..uJ{n} (m)", struts),
        vector("U", dfm["U"], f"U1..U{n} (m/rad)", struts),
    ]


def _deformation(m):
    dfm = m.deform
    outs = list(dfm["u"]) + list(dfm["u_joint"]) + list(dfm["U"]) + [dfm["d_alpha"]]
    return (
        "Flexible deformation of the struts and joints.",
        "Implements Eqs. 44-49 (with Eqs. 1-31).",
        [
            Kernel(
                "deformation",
                "Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), "
                "compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation "
                "d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.",
                ("p", "pd", "pdd", "tau"),
                _strut_outputs(dfm, m.layout)
                + [scalar("d_alpha", dfm["d_alpha"], "d_alpha (rad)")],
                plain(m.prog, outs),
                uses_active=True,
            ),
        ],
    )


def _chain(c):
    dfm = c.deform
    chain_out = list(c.tau) + [dfm["d_alpha"], c.cond]
    joints = c.layout.joint_names
    tau = vector("tau", c.tau, _tau_doc(c.layout, "0 for inactive actuators"), joints)
    d_alpha = scalar("d_alpha", dfm["d_alpha"], "d_alpha (rad)")
    cond = scalar("cond", c.cond, "condF(J_a^T J_a)")
    full = Kernel(
        "full_chain",
        "Inverse kinematics, Jacobian, generalized force Q, minimum-norm actuator forces "
        "tau (N) and angular deformation d_alpha (rad) in one pass, plus the Frobenius "
        "condition number of J_a^T J_a (>= cond2(J_a)^2).",
        ("p", "pd", "pdd", "fext"),
        [tau, d_alpha, cond],
        plain(c.prog, chain_out),
        uses_active=True,
    )
    deformation = Kernel(
        "deformation_chain",
        "As ``full_chain``, with the strut deformations u_i (m, Eq. 45), the joint "
        "deformations u^J_i (m, Eq. 48) and the compatibility U_i (m/rad, Eq. 44) "
        "under the minimum-norm forces, in one pass.",
        ("p", "pd", "pdd", "fext"),
        [tau, *_strut_outputs(dfm, c.layout), d_alpha, cond],
        plain(c.prog, chain_out + dfm["u"] + dfm["u_joint"] + dfm["U"]),
        uses_active=True,
    )
    helpers = ("pose_checks", "pose_column_pass")
    return (
        "The full per-sample chain in one pass.",
        "Implements Eqs. 1-49 and the minimum-norm force distribution.",
        [full, deformation, *_twins([full, deformation], c.prog, c)],
        ("family_pose_column_pass",) if c.layout.generic else helpers,
    )


def _stiffness(s):
    st = s.stiff
    C = [st.C[r, c] for r in range(3) for c in range(3)]
    K = [st.K[r, c] for r in range(3) for c in range(3)]
    cond = scalar("cond", s.cond, "condF(J_a^T J_a)")
    dfm = s.deform
    forces = [
        vector(
            "tau", st.tau, "tau1..tau5 (N), stiffness model, 0 for inactive actuators", JOINT_NAMES
        ),
        vector("link_force", st.link_force, "tensions of links 1, 2 (N)", _LINKS),
        vector(
            "slider_deviation",
            st.slider_deviation,
            "slider deviations from the commanded positions (m)",
            JOINT_NAMES[:2],
        ),
    ]
    return (
        "The position-controlled stiffness model: Cartesian compliance, deflection and forces.",
        "Implements MODEL.md, Stiffness (with Eqs. 1-49).",
        [
            Kernel(
                "compliance",
                "Cartesian compliance C (3x3, row-major flat) at A in (x, y, alpha): dp = C w for "
                "a wrench w = (Fx, Fy, Mz) the springs take up (m/N, 1/N, rad/(N m)); 0 along "
                "rigid directions. Plus the Frobenius condition number of J_a^T J_a.",
                ("p",),
                [matrix("C", C, "C row-major", _POSE, _POSE), cond],
                plain(s.prog, C + [s.cond]),
                uses_active=True,
            ),
            Kernel(
                "stiffness_matrix",
                "Cartesian stiffness K = C^-1 (3x3, row-major flat; N/m, N, N m/rad), valid only "
                "without a rigid chain (an actuated slider with rigid drive and link).",
                ("p",),
                [matrix("K", K, "K row-major", _POSE, _POSE)],
                plain(s.prog, K),
                uses_active=True,
            ),
            Kernel(
                "deflection",
                "Platform displacement dp = C (Q_ext - Q) (m, m, rad) under the load the springs "
                "take up, the actuator forces, link tensions and slider deviations it needs, "
                "and the Frobenius condition number of J_a^T J_a.",
                ("p", "pd", "pdd", "fext"),
                [vector("dp", st.dp, "dx, dy, d_alpha (m, m, rad)", _POSE)] + forces + [cond],
                plain(s.prog, st.dp + st.tau + st.link_force + st.slider_deviation + [s.cond]),
                uses_active=True,
            ),
            Kernel(
                "weighted_deformation_chain",
                "As ``deformation_chain`` (minimum-norm forces, Eqs. 44-48), with the least "
                "squares of Eq. 49 weighted by the strut chain stiffnesses 1/(l_i/(E0 SA) + 1/k) "
                "(the force-controlled counterpart of the stiffness model).",
                ("p", "pd", "pdd", "fext"),
                [
                    vector("tau", s.tau, "tau1..tau5 (N), minimum norm", JOINT_NAMES),
                    *_strut_outputs(dfm, s.layout),
                    scalar("d_alpha", st.d_alpha_weighted, "weighted d_alpha (rad)"),
                    cond,
                ],
                plain(
                    s.prog,
                    list(s.tau)
                    + dfm["u"]
                    + dfm["u_joint"]
                    + dfm["U"]
                    + [st.d_alpha_weighted, s.cond],
                ),
                uses_active=True,
            ),
        ],
    )


def _tau_doc(layout, what):
    """``tau1..tau<n> (N), <what>``."""
    return f"tau1..tau{layout.n_joints} (N), {what}"


def _design(c):
    joints, _, listed = _names(c.layout)
    outs = [
        named("q", _joints(c), f"joint coordinates {listed} (m)", joints),
        named("cb", [c.pos.cb[1], c.pos.cb[2]], "cos(beta_1), cos(beta_2)", _CHECK_ROWS[5:]),
        vector("tau", c.tau, _tau_doc(c.layout, "0 for inactive actuators"), joints),
        vector("tau_fx", c.tau_fx, "d tau_j / d Fx for a force Fx at A (N/N)", joints),
        scalar("d_alpha", c.deform["d_alpha"], "d_alpha (rad)"),
        scalar("d_alpha_fx", c.d_alpha_fx, "d d_alpha / d Fx for a force Fx at A (rad/N)"),
        scalar("cond", c.cond, "condF(J_a^T J_a)"),
    ]
    exprs = _exprs(outs)
    return (
        "Workspace maps and design sweeps: the full chain with the payload sensitivities.",
        "Implements Eqs. 1-49, the minimum-norm force distribution and its exact slopes "
        "with respect to a horizontal force at A.",
        [
            Kernel(
                "design_chain",
                "As ``full_chain``, with the joint coordinates q (m), cos(beta_i) and the exact "
                "slopes of tau (N/N) and d_alpha (rad/N) per unit horizontal force Fx at A "
                "(tau and d_alpha are affine in Fx), in one pass: everything a workspace map "
                "point or a sample of a design sweep needs.",
                ("p", "pd", "pdd", "fext"),
                outs,
                plain(c.prog, exprs),
                uses_active=True,
            ),
        ],
    )


def _forward(m):
    """pddot from the actuator forces, with the mass matrix and C + G of the inverse dynamics."""
    prog = m.prog
    Q = list(m.Q)
    mass_defs, M = _mass_matrix(prog, Q)
    h_defs, h = specialize(prog, Q, dict.fromkeys(ACCEL, 0), "_h", "pddot = 0")
    J_defs = plain(prog, list(m.J))
    defs = _merge(_merge(mass_defs, h_defs), J_defs)
    layout = m.layout
    solve = Program(
        inputs=POSE + RATE + layout.tau + WRENCH + layout.active + tuple(d.symbol for d in defs),
        parameters=layout.parameters,
    )
    pddot, cond = forward.forward_dynamics(
        solve, sp.Matrix(3, 3, M), h, m.J, layout.tau, WRENCH, layout.active
    )
    return (
        "Forward dynamics: the platform accelerations that given actuator forces produce.",
        "Implements Eqs. 1-43 and 50, solved for pddot.",
        [
            Kernel(
                "forward_dynamics",
                "Platform acceleration pddot (m/s^2, m/s^2, rad/s^2) from the actuator forces "
                "tau (N; inactive ones do not act) and the external wrench at A: "
                "pddot = M^-1 (J^T W tau + Q_ext - C - G), with M, C + G the inverse dynamics' "
                "own (Eqs. 1-43, 50); plus the Frobenius condition number of M.",
                ("p", "pd", "tau", "fext"),
                [
                    vector("pdd", pddot, "pddot = (xdd, ydd, alphadd)", _POSE),
                    scalar("cond_M", cond, "condF(M) >= cond2(M)"),
                ],
                defs + solve.dependencies(pddot + [cond]),
                uses_active=True,
            ),
        ],
    )


#: The upper triangle of a joint-space matrix, row by row: q1,q1  q1,q2  ...  l3,l3.
_UPPER = tuple(
    f"{a},{b}" for j, a in enumerate(JOINT_NAMES) for k, b in enumerate(JOINT_NAMES) if k >= j
)


def _upper(joints):
    """The upper triangle of a joint-space matrix, row by row: q1,q1  q1,q2  ...  ln,ln."""
    return tuple(f"{a},{b}" for j, a in enumerate(joints) for k, b in enumerate(joints) if k >= j)


def _redundancy(c):
    joints, struts, _ = _names(c.layout)
    n = len(joints)
    P = [c.P[j, k] for j in range(n) for k in range(j, n)]
    b = list(c.b[2:])
    outs = list(c.tau) + P + [c.a0] + b + [c.cond]
    return (
        "What every balancing force distribution needs, in one pass.",
        "Implements Eqs. 1-49, the minimum-norm force distribution, the projector onto "
        "null(J_a^T) and d_alpha affine in tau.",
        [
            Kernel(
                "redundancy_chain",
                "Minimum-norm actuator forces tau (N), the orthogonal projector P onto the null "
                "space of J_a^T (joint order; every balancing tau is tau + P mu), the "
                "coefficients of d_alpha = a0 + b . tau (Eq. 49; b of q1, q2 is 0) and the "
                "Frobenius condition number of J_a^T J_a, in one pass.",
                ("p", "pd", "pdd", "fext"),
                [
                    vector("tau", c.tau, _tau_doc(c.layout, "0 for inactive actuators"), joints),
                    vector(
                        "P",
                        P,
                        f"P upper triangle row by row: (q1,q1), (q1,q2), ..., ({joints[-1]},"
                        f"{joints[-1]})",
                        _upper(joints),
                    ),
                    scalar("a0", c.a0, "d_alpha at tau = 0 (rad)"),
                    vector("b", b, f"d d_alpha / d tau of {', '.join(struts)} (rad/N)", struts),
                    scalar("cond", c.cond, "condF(J_a^T J_a)"),
                ],
                plain(c.prog, outs),
                uses_active=True,
            ),
        ],
    )


#: The strategies with a one-pass chain: (kernel name, code of the template, what it minimizes).
ONE_PASS_STRATEGIES = (
    ("weighted_chain", "WEIGHTED", "the least tau^T W tau, W = diag(wts)"),
    (
        "min_deformation_chain",
        "MIN_DEFORMATION",
        "the least |d_alpha| with |tau_j| <= lim_j (ties by the least 2-norm)",
    ),
    (
        "min_max_force_chain",
        "MIN_MAX_FORCE",
        "the least max_j |tau_j| / lim_j (ties by the least 2-norm)",
    ),
)


def _distribution(c):
    """The redundancy chain and a force distribution in one pass, for five active actuators
    (r = 2): the chain's quantities go to the template's per-sample program ``_sample2``
    instead of memory."""
    P = [c.P[j, k] for j in range(5) for k in range(j, 5)]
    b = list(c.b[2:])
    quantities = [("tau_mn", list(c.tau)), ("P", P), ("a0", [c.a0]), ("b", b)]
    checks = [c.pos.q[1], c.pos.q[2], c.pos.l[1], c.pos.l[2], c.pos.l[3], c.pos.cb[1]]
    checks.append(c.pos.cb[2])
    outputs = [
        scalar("cond", c.cond, "condF(J_a^T J_a)"),
        named(
            "checks",
            checks,
            "q1, q2, l1, l2, l3 (m), cos(beta_1), cos(beta_2), for the checks",
            _CHECK_ROWS,
        ),
    ]
    exprs = [e for _, es in quantities for e in es] + _exprs(outputs)

    # the results of the program (names of its text), stored as they come
    stores = [
        vector(
            "tau", [f"v{j}" for j in range(5)], "tau1..tau5 (N) of the distribution", JOINT_NAMES
        ),
        scalar("d_alpha", "da", "d_alpha = a0 + b . tau at those forces (rad, Eq. 49)"),
        scalar(
            "s",
            "s",
            "above 1 where no balancing force is within the limits (then s* = min over "
            "balancing tau of max_j |tau_j| / lim_j); otherwise s* for min-max-force, the "
            "largest ratio of the forces found for min-deformation, 0 for weighted",
        ),
        scalar("margin", "mg", "<= 0 where the sample is left to the general path of lpsolve"),
    ]
    kernels = []
    for name, strategy, what in ONE_PASS_STRATEGIES:
        finish = Finish(quantities, [], "", stores, program=("sample2", strategy))
        kernels.append(
            Kernel(
                name,
                f"Actuator forces tau (N) of {what}, in one pass for five active actuators: the "
                "redundancy chain (minimum-norm forces, the projector onto null(J_a^T) and "
                "d_alpha = a0 + b . tau) handed per sample to the template's program "
                "``_sample2``; plus d_alpha at those forces, the force ratio s, a margin, the "
                "Frobenius condition number of J_a^T J_a and the quantities of the runtime's "
                "pose checks.",
                ("p", "pd", "pdd", "fext"),
                outputs,
                plain(c.prog, exprs),
                uses_active=True,
                constants=(
                    ("lim", "(5,) float64, force limits (N), > 0, joint order", 5),
                    ("wts", "(5,) float64, weights W of weighted (1/N^2), > 0, joint order", 5),
                ),
                finish=finish,
            )
        )
    return (
        "The force distributions over the redundant actuators in one pass.",
        "Implements Eqs. 1-49, the projector onto null(J_a^T), d_alpha affine in tau and the "
        "distributions of pkmflex.distributions.",
        kernels,
        ("vector_programs",),
    )


#: The modules emitted for a machine of the family (the closed-form stiffness model, written
#: for one strut per slider, and the one-pass distributions, written for five actuators, are
#: the paper's machine's only; the family's stiffness module holds its elements).
FAMILY_MODULES = (
    "kinematics.py",
    "dynamics.py",
    "deformation.py",
    "chain.py",
    "design.py",
    "forward.py",
    "redundancy.py",
    "stiffness.py",
)


def _elements(m):
    """The family's stiffness elements: rows of their elongations in z = (dx, dy, d_alpha,
    s_1, s_2) and their compliances."""
    names, rows, comp = elements.elements(m.prog, m.pos)
    z = ("dx", "dy", "d_alpha", "s1", "s2")
    flat = [e for r in rows for e in r]
    mass = vibration.elastic_mass(m.prog, m.pos)
    return (
        "The compliant elements of the stiffness model: their elongation rows and compliances; "
        "the consistent mass of its coordinates.",
        "Implements MODEL.md, Stiffness, Vibration and A family of machines (with Eqs. 1-8).",
        [
            Kernel(
                "stiffness_elements",
                "Per element (the drives of sliders 1, 2, links 1, 2, then the struts), the "
                "row of its first-order elongation in z = (dx, dy, d_alpha, s1, s2) (m/m, "
                "m/rad) and its compliance (m/N; 0 if rigid): the equilibrium of the stiffness "
                "model is solved from them per sample.",
                ("p",),
                [
                    matrix("rows", flat, "element rows, row-major (element, z)", tuple(names), z),
                    named("compliance", comp, "element compliances (m/N)", tuple(names)),
                ],
                plain(m.prog, flat + comp),
            ),
            Kernel(
                "elastic_mass",
                "The consistent mass matrix of the elastic model in z = (dx, dy, d_alpha, s1, "
                "s2) (kg, kg m, kg m^2): every moving body's kinetic energy for the motion of "
                "z, each body on its pivot (MODEL.md, Vibration).",
                ("p",),
                [matrix("M", mass, "mass matrix of z, row-major", z, z)],
                plain(m.prog, mass),
            ),
        ],
    )


def kernels(layout: Layout = PAPER):
    """All emitted modules for ``layout``'s machine: {file name: :class:`Module`}, ``helpers``
    the names of the hand-written code the module's kernels call (empty for most)."""
    if layout.generic:
        return _family_kernels(layout)
    m = build()
    red = build_redundancy()
    modules = {
        "kinematics.py": _kinematics(m),
        "dynamics.py": _dynamics(m),
        "deformation.py": _deformation(m),
        "chain.py": _chain(build_chain()),
        "stiffness.py": _stiffness(build_stiffness()),
        "design.py": _design(build_design()),
        "forward.py": _forward(m),
        "redundancy.py": _redundancy(red),
        "distribution.py": _distribution(red),
    }
    return {name: Module(*parts) for name, parts in modules.items()}


def _family_kernels(layout):
    m = build(layout)
    chain = build_family_chain(layout)
    parts = {
        "kinematics.py": lambda: _kinematics(m),
        "dynamics.py": lambda: _dynamics(m),
        "deformation.py": lambda: _deformation(m),
        "chain.py": lambda: _chain(chain),
        "design.py": lambda: _design(chain),
        "forward.py": lambda: _forward(m),
        "redundancy.py": lambda: _redundancy(chain),
        "stiffness.py": lambda: _elements(m),
    }
    modules = {}
    for name in FAMILY_MODULES:
        module = Module(*parts[name](), machine=layout)
        for k in module.kernels:
            k.machine = layout
        modules[name] = module
    return modules


def family_layouts() -> tuple:
    """The layouts of the family shipped in ``generated/family/``: 1 to 6 struts."""
    return tuple(family(n) for n in range(1, MAX_STRUTS + 1))
