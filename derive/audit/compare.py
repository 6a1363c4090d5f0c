"""The paper audit: every printed equation (Eqs. 1-50) compared with the project's derivation.

For each equation of :mod:`derive.audit.printed` the audit evaluates the literal reading, the
candidate readings under a stated convention and the corrected form at ``N_STATES`` random
valid states (fixed seed; Table 1 parameters unless others are given) and compares each with an
independent counterpart where :mod:`derive.audit.independent` has one (the closed-form placement
and its time derivatives, Newton-Euler from the centres of mass, Lagrange's equations), and
with the derived quantity of :func:`derive.model.build` otherwise. The verdict is computed, in
this order:

- ``match``: the literal reading agrees with the counterpart;
- ``convention``: a candidate reading under a stated change of sign or reference agrees;
- ``erratum``: the literal reading disagrees (or cannot be evaluated) and the corrected form
  agrees; the error size is the largest difference of the literal reading;
- ``not-checkable``: no reading can be evaluated and agree (the note says why).

Beside the verdict, ``by_construction`` says whether it holds by construction (no independent
check exists: the equation defines the quantity, or the derivation's own formula is the
corrected form), with a one-line reason (:data:`derive.audit.independent.BY_CONSTRUCTION`).

Two values agree when, entry by entry, ``max |printed - derived| <= RTOL * scale`` over all
states (``scale``: the entry's largest magnitude). Where cheap, agreement is also shown
symbolically (the difference expands to zero through the program's definitions), and every
reading gets a dimension check (kg, m, s). Differences within the tolerance are written as 0 so
the output is byte-identical on every machine.

``python -m derive OUTDIR`` runs it after the emitter: ``main([OUTDIR])`` writes
``OUTDIR/paper_audit.json`` and ``OUTDIR/AUDIT.md``.
"""

from __future__ import annotations

import json
import re
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp

from pkmflex_states import draw_states

from ..model import build, dynamics
from ..model.symbols import ACCEL, ACTIVE, POSE, RATE, TAU, WRENCH, P
from . import independent, printed

#: Random states compared at, and the seed that draws them.
N_STATES = 256
SEED = 20140101
#: Relative tolerance of agreement.
RTOL = 1e-9
#: Significant digits of the floats written.
DIGITS = 4

STATUSES = ("match", "erratum", "convention", "not-checkable")


# -- the derived counterparts -------------------------------------------------------------------
class _Inline:
    """Stand-in program for :func:`derive.model.dynamics.inertial_wrenches`: returns the names."""

    def __init__(self, prog):
        self.prog = prog

    def define(self, name, expr, eq, doc):
        sym = sp.Symbol(name, real=True)
        assert sym in self.prog, name
        return sym


def given(m) -> printed.Given:
    """The quantities the printed equations take from elsewhere, as derived."""
    wr = dynamics.inertial_wrenches(_Inline(m.prog), m.bodies)
    return printed.Given(
        J=m.J,
        H={k: v[0] for k, v in m.HG.items()},
        G={k: v[1] for k, v in m.HG.items()},
        F={k: v[0] for k, v in wr.items()},
        M={k: v[1] for k, v in wr.items()},
        v={b.name: b.v_pivot for b in m.bodies},
        omega={b.name: b.omega for b in m.bodies},
        U=list(m.deform["U"]),
        u=list(m.deform["u"]),
        uJ=list(m.deform["u_joint"]),
        d_alpha=m.deform["d_alpha"],
    )


def derived_targets(m, gv) -> dict:
    """{equation number: {label: Matrix}} of the derived quantities (None for a relation)."""
    pos, vel, acc = m.pos, m.vel, m.acc
    M1 = lambda e: sp.Matrix([[e]])
    by = lambda idx, fn: {f"i={i}": fn(i) for i in idx}
    t = {
        1: {"": sp.Matrix(pos.B)},
        2: by((1, 2), lambda i: pos.D[i]),
        3: by((1, 2, 3), lambda i: pos.Ecol[i]),
        4: {"": M1(pos.q[1])},
        5: {"": M1(pos.q[2])},
        6: {"": M1(pos.l[1])},
        7: {"": M1(pos.l[2])},
        8: {"": M1(pos.l[3])},
        9: {"": sp.Matrix(vel.vB)},
        10: by((1, 2), lambda i: M1(vel.qd[i])),
        11: by((1, 2), lambda i: M1(vel.bd[i])),
        12: by((1, 2, 3), lambda i: M1(vel.ld[i])),
        13: by((1, 2, 3), lambda i: M1(vel.phid[i])),
        14: {"": sp.Matrix(vel.qdot)},
        15: {"": m.J},
        26: {"": sp.Matrix(acc.aB)},
        27: by((1, 2), lambda i: M1(acc.qdd[i])),
        28: by((1, 2, 3), lambda i: M1(acc.ldd[i])),
        29: by((1, 2), lambda i: M1(acc.bdd[i])),
        30: by((1, 2, 3), lambda i: M1(acc.phidd[i])),
        31: by((1, 2), lambda i: next(b.a_pivot for b in m.bodies if b.name == f"link{i}")),
        42: {"": None},
        43: {"": m.Q},
        44: {"": sp.Matrix(gv.U)},
        45: by((1, 2, 3), lambda i: M1(gv.u[i - 1])),
        46: by(
            (1, 2, 3), lambda i: sp.Matrix([sp.Symbol(f"a_upper{i}_{c}", real=True) for c in "xy"])
        ),
        47: by(
            (1, 2, 3), lambda i: sp.Matrix([sp.Symbol(f"a_lower{i}_{c}", real=True) for c in "xy"])
        ),
        48: by((1, 2, 3), lambda i: M1(gv.uJ[i - 1])),
        49: {"": None},
        50: {"": m.Q - sp.Matrix(WRENCH)},
    }
    kinds = [
        (16, "slider", "H", (1, 2)),
        (17, "slider", "G", (1, 2)),
        (18, "link", "H", (1, 2)),
        (19, "link", "G", (1, 2)),
        (20, "upper", "H", (1, 2, 3)),
        (21, "upper", "G", (1, 2, 3)),
        (22, "lower", "H", (1, 2, 3)),
        (23, "lower", "G", (1, 2, 3)),
    ]
    for k, body, which, idx in kinds:
        src = gv.H if which == "H" else gv.G
        t[k] = by(idx, lambda i: src[f"{body}{i}"])
    t[24], t[25] = {"": gv.H["platform"]}, {"": gv.G["platform"]}
    for k, body, idx in (
        (32, "slider", (1, 2)),
        (34, "link", (1, 2)),
        (36, "upper", (1, 2, 3)),
        (38, "lower", (1, 2, 3)),
    ):
        t[k] = by(idx, lambda i: gv.F[f"{body}{i}"])
        t[k + 1] = by(idx, lambda i: M1(gv.M[f"{body}{i}"]))
    t[40], t[41] = {"": gv.F["platform"]}, {"": M1(gv.M["platform"])}
    return t


# -- random valid states and numerical evaluation -----------------------------------------------
def random_states(m, n=N_STATES, seed=SEED, parameters=None) -> dict:
    """{symbol: (n,) complex array} for every input, parameter, program quantity and
    independent counterpart (:func:`derive.audit.independent.evaluate`).

    Poses, rates and accelerations from :func:`pkmflex_states.draw_states`, the runtime's
    ``pkmflex.random_states(..., validate=False)`` without importing it (poses uniform in the
    reachable box x in [-0.4, 0.4] m, y in [0.2, 0.8] m, alpha in [-0.5, 0.5] rad; normal rates
    of 1 m/s, 1 rad/s and accelerations of 10 m/s^2, 10 rad/s^2), then from the same generator
    an external wrench (2 kN, 2 kN, 0.5 kN m); all five actuators active, tau the minimum-norm
    solution of J^T tau = Q with J and Q of the independent reference (closed-form Jacobian,
    Lagrange's equations). ``parameters``: {name: value} (default Table 1 and MODEL.md's k, g).
    """
    parameters = dict(printed.TABLE_1 if parameters is None else parameters)
    rng = np.random.default_rng(seed)
    p, pd, pdd = draw_states(
        n, rng, x=(-0.4, 0.4), y=(0.2, 0.8), alpha=(-0.5, 0.5), pdot_scale=1.0, pddot_scale=10.0
    )
    wrench = [rng.normal(0.0, 2000.0, n), rng.normal(0.0, 2000.0, n), rng.normal(0.0, 500.0, n)]
    # the stiffness model's k_slider, k_link enter no printed equation
    env = {
        s: np.full(n, v, dtype=complex)
        for s, v in (
            (P[k], parameters[k]) for k in P if k in parameters and k not in ("k_slider", "k_link")
        )
    }
    for s, v in zip(POSE + RATE + ACCEL + WRENCH, [*p.T, *pd.T, *pdd.T, *wrench]):
        env[s] = v.astype(complex)
    for s in ACTIVE:
        env[s] = np.ones(n, dtype=complex)
    ref = independent.evaluate(parameters, p, pd, pdd)
    env.update({s: v.astype(complex) for s, v in ref.items()})
    J = independent.jacobian(parameters, p)
    Q = independent.lagrange_Q(parameters, p, pd, pdd)
    lam = np.linalg.solve(np.einsum("nji,njk->nik", J, J), Q[..., None])
    tau = np.einsum("njk,nk->nj", J, lam[..., 0])
    for j, s in enumerate(TAU):
        env[s] = tau[:, j].astype(complex)
    _run_program(m.prog, env)
    bad = ~np.all(np.isfinite(np.array([v for v in env.values()])), axis=0)
    if bad.any():
        raise RuntimeError(f"{bad.sum()} of the random states are not valid")
    return env


def _run_program(prog, env):
    for d in prog.defs:
        env[d.symbol] = _numeric([d.expr], env)[0]


def _numeric(exprs, env) -> np.ndarray:
    """Values (len(exprs), n) of ``exprs``; raises KeyError for a symbol without a value."""
    n = len(next(iter(env.values())))
    exprs = [sp.sympify(e) for e in exprs]
    syms = sorted(set().union(*(e.free_symbols for e in exprs)), key=str) if exprs else []
    missing = [s for s in syms if s not in env]
    if missing:
        raise KeyError(", ".join(map(str, missing)))
    f = sp.lambdify(syms, exprs, modules="numpy")
    with np.errstate(all="ignore"):
        vals = f(*[env[s] for s in syms])
    return np.array([np.broadcast_to(np.asarray(v, dtype=complex), (n,)) for v in vals])


# -- dimensions ----------------------------------------------------------------------------------
_DIM_RULES = [
    (r"(ca|sa|sb\d|cb\d|sphi\d|cphi\d|w\d|d_alpha|J_\w+_[xy])", (0, 0, 0)),
    (r"(x|y|B_[xy]|BE\d_[xy]|q\d|l\d|u\d|uJ\d|Delta_q\d|J_\w+_a|l0|L\d|h|H|d|l\d\d)", (0, 1, 0)),
    (r"(xd|yd|vB_[xy]|qd\d|ld\d)", (0, 1, -1)),
    (r"(alphad|bd\d|phid\d)", (0, 0, -1)),
    (r"(xdd|ydd|aB_[xy]|qdd\d|ldd\d|a_(upper|lower)\d_[xy]|g)", (0, 1, -2)),
    (r"(alphadd|bdd\d|phidd\d)", (0, 0, -2)),
    (r"(tau\d|Fx|Fy|F_\w+|fs_\w+|Q_[xy])", (1, 1, -2)),
    (r"(Mz|M_\w+|Q_alpha)", (1, 2, -2)),
    (r"(I\d\d|IN)", (1, 2, 0)),
    (r"(m\d\d|mN)", (1, 0, 0)),
    (r"E0", (1, -1, -2)),
    (r"SA", (0, 2, 0)),
    (r"k", (1, 0, -2)),
]


class DimensionError(Exception):
    pass


def _fmt_dim(d):
    parts = [f"{u}^{e}" if e != 1 else u for u, e in zip(("kg", "m", "s"), d) if e]
    return " ".join(parts) or "1"


def dimension(expr):
    """Dimension (kg, m, s exponents) of ``expr``, None if unknown; DimensionError if mixed."""
    if expr.is_Number:
        return None if expr == 0 else (0, 0, 0)  # 0 has every dimension
    if expr.is_Symbol:
        for pat, d in _DIM_RULES:
            if re.fullmatch(pat, expr.name):
                return d
        return None
    if expr.is_Add:
        dims = [dimension(a) for a in expr.args]
        known = sorted({d for d in dims if d is not None})
        if len(known) > 1:
            raise DimensionError("terms of dimension " + " and ".join(_fmt_dim(d) for d in known))
        return known[0] if known and None not in dims else (known[0] if known else None)
    if expr.is_Mul:
        total = (0, 0, 0)
        for a in expr.args:
            d = dimension(a)
            if d is None:
                return None
            total = tuple(p + q for p, q in zip(total, d))
        return total
    if expr.is_Pow:
        d = dimension(expr.base)
        if d is None or not expr.exp.is_Rational:
            return None if d != (0, 0, 0) else d
        return tuple(sp.Rational(e) * expr.exp for e in d)
    if isinstance(expr, sp.Function):
        for a in expr.args:
            if dimension(a) not in ((0, 0, 0), None):
                raise DimensionError(f"argument of {expr.func} is not dimensionless")
        return (0, 0, 0)
    return None


def dimension_problem(value, target) -> str | None:
    """The first dimensional inconsistency of a reading, or None."""
    pairs = _entry_pairs(value, target)
    for (label, rc), (a, b) in pairs.items():
        try:
            da = dimension(sp.sympify(a))
            db = dimension(sp.sympify(b)) if b is not None else None
        except DimensionError as err:
            return f"{label} entry ({rc[0] + 1},{rc[1] + 1}): {err}".lstrip()
        if da is not None and db is not None and da != db:
            return (
                f"{label} entry ({rc[0] + 1},{rc[1] + 1}): {_fmt_dim(da)} where the derived "
                "quantity is "
                f"{_fmt_dim(db)}"
            ).lstrip()
    return None


def _entry_pairs(value, target):
    """{(label, (r, c)): (printed entry, derived entry)} of a reading against its targets."""
    out = {}
    for label, v in value.items():
        if isinstance(v, tuple):
            a, b = v
        else:
            a, b = v, target[label]
        if b is not None and a.shape != b.shape:
            raise sp.ShapeError(f"{label}: shape {a.shape}, derived {b.shape}")
        for r in range(a.shape[0]):
            for c in range(a.shape[1]):
                out[label, (r, c)] = (a[r, c], None if b is None else b[r, c])
    return out


# -- comparison ----------------------------------------------------------------------------------
def compare(reading, gv, target, env, prog, derived=None):
    """Evaluate one reading and compare it with ``target`` (numerically); return a result dict.

    ``derived``: the derivation's counterpart, for the symbolic check where ``target`` is an
    independent one (default: ``target`` itself).
    """
    try:
        value = reading(gv)
        pairs = _entry_pairs(value, target)
    except (printed.Unreadable, sp.ShapeError) as err:
        return {"ok": False, "why": _why(err)}
    lhs = [a for a, _ in pairs.values()]
    rhs = [b for _, b in pairs.values()]
    try:
        va, vb = _numeric(lhs, env), _numeric(rhs, env)
    except KeyError as err:
        return {"ok": False, "why": f"symbols {err.args[0]} are not quantities of the model"}
    diff = np.abs(va - vb).max(axis=1)
    scale = np.maximum(np.abs(va).max(axis=1), np.abs(vb).max(axis=1))
    floor = 1e-6 * scale.max() if scale.size else 0.0
    agree = diff <= RTOL * np.maximum(scale, floor)
    bad = [key for key, ok in zip(pairs, agree) if not ok]
    labels = list(dict.fromkeys(lab for lab, _ in bad))
    if len(value) == 1 and len(pairs) > 1:
        labels = [f"entries {', '.join(f'({r + 1},{c + 1})' for _, (r, c) in bad)}"] if bad else []
    nonreal = int(
        np.sum(np.any(np.abs(va.imag) > 1e-12 * np.maximum(np.abs(va.real), 1e-300), axis=0))
    )
    res = {
        "ok": True,
        "match": bool(agree.all()),
        "max_abs_diff": 0.0 if agree.all() else _round(float(diff.max())),
        "max_rel_diff": 0.0
        if agree.all()
        else _round(float((diff / np.maximum(scale, floor)).max())),
        "labels": [lab for lab in labels if lab],
        "nonreal": nonreal,
        "dimension": dimension_problem(value, target),
    }
    if res["match"]:
        res["symbolic"] = _symbolic(
            pairs if derived is None else _entry_pairs(value, derived), prog
        )
    return res


def _why(err):
    msg = str(err) or type(err).__name__
    if isinstance(err, sp.ShapeError):
        return f"the product has incompatible shapes ({msg})"
    return msg


def _round(v):
    return float(f"{v:.{DIGITS}g}")


#: Definitions kept as symbols in the symbolic check (square roots: expanding them is costly).
_KEEP = re.compile(r"cb\d|l\d")


def _symbolic(pairs, prog, levels=6, max_ops=200):
    """'equal' if every difference expands to zero through the program's definitions.

    The square roots cos(beta_i) and l_i are kept as symbols, so an identity that needs
    sin^2 + cos^2 = 1 is reported as 'not shown' (the numerical check still decides). Large
    numerators are not expanded (reported as 'not attempted'), which keeps the audit fast.
    """
    for a, b in pairs.values():
        d = sp.sympify(a) - sp.sympify(b if b is not None else 0)
        for _ in range(levels + 1):
            num = sp.numer(sp.together(d))
            if sp.count_ops(num) > max_ops:
                return "not attempted (expression too large)"
            if sp.expand(num) == 0:
                break
            defined = {
                s: prog.definition(s).expr
                for s in d.free_symbols
                if s in prog and not _KEEP.fullmatch(s.name)
            }
            if not defined:
                return "not shown"
            d = d.xreplace(defined)
        else:
            return "not shown"
    return "equal"


# -- the audit -----------------------------------------------------------------------------------
def independent_targets() -> dict:
    """{equation: (what it is, {label: Matrix})}: the counterpart each equation is compared with
    where it is not the derivation's own quantity."""
    out = {
        k: (independent.SOURCES[src], mats)
        for k, (src, mats) in independent.reference_targets().items()
    }
    q_ext = independent.Q_LAGRANGE - sp.Matrix(WRENCH)
    out[50] = (independent.SOURCES["lagrange"], {"": q_ext})
    return out


#: What an equation without an independent counterpart is compared with.
_DERIVATION = "the derivation (derive/model)"
_TAU_SOURCE = (
    "the derivation's inertial wrenches, with tau solving J^T tau = Q of Lagrange's "
    "equations (derive/reference/lagrange.py) and the closed-form J"
)


def audit(n=N_STATES, seed=SEED, parameters=None) -> dict:
    """Run the comparison for Eqs. 1-50; return {"equations": {...}, "meta": {...}}.

    ``parameters``: {name: value} the states are evaluated with (default Table 1 and MODEL.md's
    k and g, the audit written to generated/).
    """
    m = build()
    gv = given(m)
    targets = derived_targets(m, gv)
    indep = independent_targets()
    env = random_states(m, n, seed, parameters)
    out = {}
    for num, eq in sorted(printed.EQUATIONS.items()):
        tgt = targets.get(num, {})
        source, ref = indep.get(num, (_TAU_SOURCE if num == 42 else _DERIVATION, None))

        def compare_with(reading):
            if ref is None:
                return compare(reading, gv, tgt, env, m.prog)
            return compare(reading, gv, ref, env, m.prog, derived=tgt)

        lit = compare_with(eq.printed)
        what = "the derivation" if ref is None else "the independent reference"
        why = independent.BY_CONSTRUCTION.get(num)
        entry = {
            "quantity": eq.quantity,
            "printed": eq.latex,
            "reading": eq.reading,
            "derived": _derived_text(num, tgt, m.prog, gv),
            "corrected": None,
            "remark": eq.remark or None,
            "max_abs_diff": None,
            "max_rel_diff": None,
            "symbolic": None,
            "dimension": None,
            "checked_against": source,
            "by_construction": why is not None,
            "by_construction_reason": why,
        }
        notes = []
        if lit["ok"]:
            entry["max_abs_diff"], entry["max_rel_diff"] = lit["max_abs_diff"], lit["max_rel_diff"]
            entry["dimension"] = lit["dimension"] or "consistent"
        else:
            notes.append(f"The printed form cannot be evaluated: {lit['why']}.")
        if lit["ok"] and lit["match"]:
            entry["status"], entry["symbolic"] = "match", lit["symbolic"]
        else:
            if lit["ok"]:
                where = f" (for {', '.join(lit['labels'])})" if lit["labels"] else ""
                notes.append(
                    f"The printed form disagrees with {what}{where}; largest "
                    f"difference {lit['max_abs_diff']:g} (relative {lit['max_rel_diff']:g})."
                )
                if lit["nonreal"]:
                    notes.append(f"It has no real value at {lit['nonreal']} of {n} states.")
                if lit["dimension"]:
                    notes.append(f"It is dimensionally inconsistent: {lit['dimension']}.")
            entry["status"] = None
            for desc, rd in eq.conventions:
                r = compare_with(rd)
                if r["ok"] and r["match"]:
                    entry["status"], entry["symbolic"] = "convention", r["symbolic"]
                    notes.append(f"Agrees with {what} under the convention: {desc}.")
                    break
                notes.append(f"Candidate convention '{desc}' does not agree.")
            if entry["status"] is None and eq.corrected is not None:
                text, rd = eq.corrected
                r = compare_with(rd)
                if r["ok"] and r["match"]:
                    entry["status"], entry["symbolic"] = "erratum", r["symbolic"]
                    entry["corrected"] = text
                    notes.append(f"The corrected form agrees with {what}.")
                else:
                    notes.append(f"The corrected form does not agree with {what} either.")
            if entry["status"] is None:
                entry["status"] = "not-checkable"
                notes.append(f"No reading of the printed form agrees with {what}.")
        if eq.remark and entry["status"] in ("erratum", "convention"):
            notes.append(eq.remark)  # commentary on a discrepancy the comparison found
        entry["note"] = " ".join(notes)
        out[str(num)] = entry
    counts = {s: sum(e["status"] == s for e in out.values()) for s in STATUSES}
    built = {
        s: sum(e["status"] == s and e["by_construction"] for e in out.values()) for s in STATUSES
    }
    meta = {
        "states": n,
        "seed": seed,
        "rtol": RTOL,
        "counts": counts,
        "by_construction": built,
        "parameters": (
            "Table 1 of the paper; k = 1e8 N/m, g = 9.8 m/s^2 (MODEL.md)"
            if parameters is None
            else "given"
        ),
    }
    return {"equations": out, "meta": meta}


_Q_TEXT = (
    r"\mathbf{Q} = -\sum_b (\mathbf{H}_b^T\mathbf{F}_b + \mathbf{G}_b^T M_b)"
    r"\text{ over the 11 moving bodies}"
)
_FS_TEXT = (
    r",\ f^{\mathrm{upper}}_i = m_{3i}\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^u_i),\ "
    r"f^{\mathrm{lower}}_i = m_{4i}\mathbf{s}_i^T(\mathbf{g} - \mathbf{a}^l_i)"
)
_DERIVED_SUFFIX = {45: _FS_TEXT, 48: _FS_TEXT}
_RELATION_TEXT = {
    43: r"\mathbf{J}^T\boldsymbol\tau = " + _Q_TEXT,
    50: r"\mathbf{J}^T\boldsymbol\tau = \mathbf{Q} - \mathbf{Q}_{ext},\ " + _Q_TEXT,
    42: r"\dot{\mathbf{q}}^T\boldsymbol\tau + \sum_b (\mathbf{F}_b^T\mathbf{v}_b"
    r" + M_b\omega_b) = 0 "
    r"\text{ for } \mathbf{J}^T\boldsymbol\tau = \mathbf{Q} = -\sum_b(\mathbf{H}_b^T\mathbf{F}_b + "
    r"\mathbf{G}_b^T M_b)",
    49: r"d\alpha = \frac{\sum_i w_i U_i (u_i + u^J_i)}{\sum_i w_i U_i^2}"
    r" \text{ (least squares over "
    r"the active struts)}",
}


def latex_names() -> dict:
    """LaTeX for the program's symbol names (sphi1 -> \\sin\\varphi_{1}, ...)."""
    m = build()
    names = {}
    rules = [
        (r"sb(\d)", r"\\sin\\beta_{\1}"),
        (r"cb(\d)", r"\\cos\\beta_{\1}"),
        (r"sphi(\d)", r"\\sin\\varphi_{\1}"),
        (r"cphi(\d)", r"\\cos\\varphi_{\1}"),
        (r"ca", r"\\cos\\alpha"),
        (r"sa", r"\\sin\\alpha"),
        (r"bd(\d)", r"\\dot\\beta_{\1}"),
        (r"bdd(\d)", r"\\ddot\\beta_{\1}"),
        (r"phid(\d)", r"\\dot\\varphi_{\1}"),
        (r"phidd(\d)", r"\\ddot\\varphi_{\1}"),
        (r"qd(\d)", r"\\dot q_{\1}"),
        (r"qdd(\d)", r"\\ddot q_{\1}"),
        (r"ld(\d)", r"\\dot l_{\1}"),
        (r"ldd(\d)", r"\\ddot l_{\1}"),
        (r"vB_([xy])", r"\\dot \1_B"),
        (r"aB_([xy])", r"\\ddot \1_B"),
        (r"B_([xy])", r"\1_B"),
        (r"xd", r"\\dot x"),
        (r"yd", r"\\dot y"),
        (r"alphad", r"\\dot\\alpha"),
        (r"xdd", r"\\ddot x"),
        (r"ydd", r"\\ddot y"),
        (r"alphadd", r"\\ddot\\alpha"),
        (r"J_(\w+)_(\w)", r"J_{\1,\2}"),
        (r"F_(\w+)_([xy])", r"F_{\\mathrm{\1},\2}"),
        (r"M_(\w+)", r"M_{\\mathrm{\1}}"),
        (r"Q_(\w+)", r"Q_{\1}"),
        (r"a_(upper|lower)(\d)_([xy])", r"a^{\\mathrm{\1}}_{\2\3}"),
        (r"tau(\d)", r"\\tau_{\1}"),
        (r"([mI])(\d\d)", r"\1_{\2}"),
        (r"l(\d\d)", r"l_{\1}"),
        (r"IN", r"I_N"),
        (r"mN", r"m_N"),
        (r"E0", r"E_0"),
        (r"SA", r"S_A"),
        (r"uJ(\d)", r"u^J_{\1}"),
        (r"d_alpha", r"d\\alpha"),
        (r"fs_(upper|lower)(\d)", r"f^{\\mathrm{\1}}_{\2}"),
    ]
    syms = (
        set(P.values()) | set(POSE + RATE + ACCEL + WRENCH + TAU) | {d.symbol for d in m.prog.defs}
    )
    for s in syms:
        for pat, rep in rules:
            if re.fullmatch(pat, s.name):
                names[s] = re.sub(pat, rep, s.name)
                break
    return names


_ANGLE = re.compile(r"[sc](b|phi)\d")


def derived_latex(target, prog, gv) -> str:
    """LaTeX of the derived counterpart, staged names replaced by their definitions once."""
    names = latex_names()
    parts = []
    for label, mat in target.items():
        mat = mat.applyfunc(
            lambda e: (
                prog.definition(e).expr
                if (e.is_Symbol and e in prog and not _ANGLE.fullmatch(e.name))
                else e
            )
        )
        tex = sp.latex(mat if mat.shape != (1, 1) else mat[0, 0], symbol_names=names, mat_delim="[")
        parts.append(f"{label}: {tex}" if label else tex)
    return "; ".join(parts)


def _derived_text(num, target, prog, gv):
    if num in _RELATION_TEXT:
        return _RELATION_TEXT[num]
    return derived_latex(target, prog, gv) + _DERIVED_SUFFIX.get(num, "")


# -- writing --------------------------------------------------------------------------------------
def render_markdown(result) -> str:
    eqs, meta = result["equations"], result["meta"]
    c, b = meta["counts"], meta["by_construction"]
    lines = [
        "# Audit of the paper's printed equations",
        "",
        "Generated by `derive/audit/compare.py` (`make generate`): do not edit. Every numbered "
        "equation of the paper, transcribed as printed in `derive/audit/printed.py`, is compared "
        f"at {meta['states']} random valid states (seed {meta['seed']}; "
        f"{meta['parameters']}) with relative tolerance {meta['rtol']:g} with an independent "
        "counterpart that shares no code with the derivation (`derive/audit/independent.py`: "
        "the closed-form placement of `derive/reference/placement.py` and its time derivatives, "
        "Newton-Euler from its centres of mass, Lagrange's equations of "
        "`derive/reference/lagrange.py`), and where there is none (Eqs. 45, 48, 49, the "
        "deformation model) with the project's derivation; where cheap, also symbolically "
        "with the derivation. Each equation is checked locally: the quantities it takes from "
        "other equations have their derived values, so an error is reported where it is "
        "printed. The tests run the same audit on a second, asymmetric parameter set "
        "(`tests/parameter_sets.py`) and require the same verdicts.",
        "",
        "Verdicts: **match** (the printed form agrees), **convention** (agrees after the stated "
        "change of sign or reference), **erratum** (the printed form is wrong; the corrected "
        "form agrees), **not-checkable** (no reading can be evaluated and agree). A verdict "
        "that **holds by construction** (the equation defines the quantity, or the corrected "
        "form is the derivation's own formula) shows nothing about the derivation; it is marked "
        "so, with the reason, and counted apart.",
        "",
        f"**Summary:** {c['match']} match, {c['erratum']} erratum, {c['convention']} convention, "
        f"{c['not-checkable']} not-checkable (of {len(eqs)}); of these, "
        f"{sum(b.values())} hold by construction ({b['match']} match, {b['erratum']} erratum, "
        f"{b['convention']} convention) and {len(eqs) - sum(b.values())} are checked.",
        "",
        "| Eq. | quantity | verdict | max abs diff | symbolic | note |",
        "|---:|---|---|---:|---|---|",
    ]
    for k in sorted(eqs, key=int):
        e = eqs[k]
        diff = "" if e["max_abs_diff"] is None else f"{e['max_abs_diff']:g}"
        sym = e["symbolic"] or ""
        note = e["note"].replace("|", "\\|")
        verdict = e["status"] + (" (holds by construction)" if e["by_construction"] else "")
        lines.append(f"| {k} | {e['quantity']} | {verdict} | {diff} | {sym} | {note} |")
    lines += [
        "",
        "## Errata",
        "",
        "Printed form, corrected form (verified as the table says) and the size of the "
        "error of the printed form at the audit's states (largest absolute difference, in "
        "the units of the quantity; relative to the quantity's largest magnitude).",
        "",
    ]
    for k in sorted(eqs, key=int):
        e = eqs[k]
        if e["status"] != "erratum":
            continue
        size = (
            "not defined (the printed form cannot be evaluated)"
            if e["max_abs_diff"] is None
            else f"{e['max_abs_diff']:g} (relative {e['max_rel_diff']:g})"
        )
        lines += [
            f"### Eq. {k}: {e['quantity']}",
            "",
            f"- printed: $`{e['printed']}`$",
            f"- corrected: $`{e['corrected']}`$",
            f"- error size: {size}",
            f"- {e['note']}",
            "",
        ]
    lines += [
        "## Holding by construction",
        "",
        "These verdicts are not evidence for the derivation: no independent counterpart exists.",
        "",
    ]
    for k in sorted(eqs, key=int):
        e = eqs[k]
        if e["by_construction"]:
            lines.append(
                f"- Eq. {k} ({e['quantity']}, {e['status']}): {e['by_construction_reason']}"
            )
    lines += ["", "## Checked against", ""]
    for k in sorted(eqs, key=int):
        lines.append(f"- Eq. {k}: {eqs[k]['checked_against']}")
    lines += ["", "## Conventions", ""]
    for k in sorted(eqs, key=int):
        e = eqs[k]
        if e["status"] == "convention":
            lines.append(f"- Eq. {k} ({e['quantity']}): {e['note']}")
    lines += [
        "",
        "## Readings",
        "",
        "How the printed symbols are read (see also the docstring of `derive/audit/printed.py`).",
        "",
    ]
    for k in sorted(eqs, key=int):
        if eqs[k]["reading"]:
            lines.append(f"- Eq. {k}: {eqs[k]['reading']}")
    return "\n".join(lines) + "\n"


def main(argv=None, log=print):
    """``main([OUTDIR])``: write OUTDIR/paper_audit.json and OUTDIR/AUDIT.md; return the result."""
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "generated")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    result = audit()
    (out / "paper_audit.json").write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    (out / "AUDIT.md").write_text(render_markdown(result))
    c = result["meta"]["counts"]
    log(
        f"wrote {out / 'paper_audit.json'}, {out / 'AUDIT.md'}: "
        + ", ".join(f"{v} {k}" for k, v in c.items())
        + f", {sum(result['meta']['by_construction'].values())} of them by construction"
        + f" ({time.perf_counter() - t0:.1f} s)"
    )
    return result


if __name__ == "__main__":
    main()
