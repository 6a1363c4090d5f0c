"""The code emitter: turns the staged derivation into Numba kernels in ``generated/``.

Every kernel

- loops over a batch of samples laid out as structure of arrays (inputs ``(3, N)``, outputs
  ``(k, N)``), with ``prange`` so the batch is split over threads,
- takes the parameter vector ``theta`` (order: ``PARAMETERS`` in the emitted module) and, where
  needed, the actuator activity weights ``w`` (5,), and uses no global state,
- keeps the paper's staged quantities as named temporaries (one line each, tagged with its
  equation) and shares the remaining repeated subexpressions through ``sympy.cse``,
- has no branch in its loop: invalid samples come out as NaN and are diagnosed by the runtime.

Run ``python -m derive.emit OUTDIR`` (``make generate``); output is byte-identical run to run
(``PYTHONHASHSEED=0``, ordered symbol lists, SymPy pinned).
"""
from __future__ import annotations

import hashlib
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from .symbols import ACCEL, ACTIVE, PARAMETER_NAMES, PARAMETERS, POSE, RATE, TAU, WRENCH

HEADER = '''"""{title}

Emitted by ``derive/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. {eqs}
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = {params!r}
'''

# sin and cos as branch-free polynomials the compiler can vectorize across samples (math.sin
# and math.cos are scalar library calls, which keep the loop scalar): Cody-Waite reduction by
# pi/2 in three parts (exact quadrant for |x| < 2**20 pi/2), Cephes minimax polynomials on
# [-pi/4, pi/4]; within 2.3e-16 of the C library (tests/test_kernels.py).
SINCOS = '''

@njit(inline="always", error_model="numpy")
def _reduce_quadrant(x):
    """(quadrant mod 4, sin r, cos r) with x = quadrant * pi/2 + r, |r| <= pi/4."""
    q = math.floor(x * 0.6366197723675814 + 0.5)
    r = ((x - q * 1.5707963267341256) - q * 6.077100506303966e-11) - q * 2.0222662487111665e-21
    z = r * r
    s = r + r * z * (((((1.5896230157654656e-10 * z - 2.5050747762857807e-08) * z
                        + 2.7557313621385722e-06) * z - 1.9841269829589539e-04) * z
                      + 8.3333333333221186e-03) * z - 1.6666666666666630e-01)
    c = 1.0 - 0.5 * z + z * z * (((((-1.1358536521387682e-11 * z + 2.0875700841974731e-09) * z
                                    - 2.7557314179296739e-07) * z + 2.4801587288851704e-05) * z
                                  - 1.3888888888873056e-03) * z + 4.1666666666666593e-02)
    return np.int64(q) & 3, s, c


@njit(inline="always", error_model="numpy")
def _sin(x):
    n, s, c = _reduce_quadrant(x)
    v = c if n & 1 else s
    return -v if n & 2 else v


@njit(inline="always", error_model="numpy")
def _cos(x):
    n, s, c = _reduce_quadrant(x)
    v = s if n & 1 else c
    return -v if (n + 1) & 2 else v
'''

INIT = '''"""Kernels emitted by ``derive/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/*.py) these files were emitted from.
DERIVATION_SHA256 = "{digest}"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
'''

INPUT_ARRAYS = {
    "p": POSE, "pd": RATE, "pdd": ACCEL, "fext": WRENCH, "tau": TAU,
}


class KernelPrinter(PythonCodePrinter):
    """Scalar Python for Numba: integer powers as products, sqrt as math.sqrt, floats literal."""

    def _print_Pow(self, expr, rational=False):
        b, e = expr.base, expr.exp
        if e.is_Integer:
            n = int(e)
            base = self.parenthesize(b, 100)
            if n == 0:
                return "1.0"
            prod = "*".join([base] * abs(n))
            if abs(n) > 1:
                prod = f"({prod})"
            return prod if n > 0 else f"1.0/{prod}"
        if e.is_Rational and e.q in (2, 4):
            # x**(n/2) and x**(n/4) through sqrt: no pow call in the loop
            root = f"math.sqrt({self._print(b)})"
            if e.q == 4:
                root = f"math.sqrt({root})"
            n = abs(int(e.p))
            prod = "*".join([root] * n)
            if n > 1:
                prod = f"({prod})"
            return prod if e > 0 else f"1.0/{prod}"
        return super()._print_Pow(expr, rational)

    def _print_sin(self, expr):
        return f"_sin({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"_cos({self._print(expr.args[0])})"

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return repr(float(expr))

    def _print_Float(self, expr):
        return repr(float(expr))


_PRINTER = KernelPrinter({"fully_qualified_modules": True, "standard": "python3"})


def code(expr) -> str:
    return _PRINTER.doprint(expr)


@dataclass
class Kernel:
    """One emitted function."""
    name: str
    doc: str
    inputs: tuple          # names of input arrays, e.g. ("p", "pd")
    outputs: list          # [(array name, [expr, ...], doc)]
    defs: list             # [(symbol, expr, eq)] the needed definitions, in order
    uses_active: bool = False


def specialize(prog, outputs, subs, suffix):
    """Definitions of ``prog`` needed for ``outputs`` after substituting ``subs``.

    Definitions whose value changes are renamed with ``suffix``; those that become a number are
    folded away. Returns (defs, outputs).
    """
    subs = dict(subs)
    deps = prog.dependencies(outputs)
    defs = []
    for d in deps:
        e = d.expr.xreplace(subs)
        if e.is_Number:
            subs[d.symbol] = e
        elif e != d.expr:
            new = sp.Symbol(str(d.symbol) + suffix, real=True)
            subs[d.symbol] = new
            defs.append((new, e, d.eq))
        else:
            defs.append((d.symbol, e, d.eq))
    outs = [sp.sympify(o).xreplace(subs) for o in outputs]
    # drop definitions no longer needed after folding
    needed = set()
    for o in outs:
        needed |= o.free_symbols
    kept = []
    for sym, e, eq in reversed(defs):
        if sym in needed:
            kept.append((sym, e, eq))
            needed |= e.free_symbols
    return list(reversed(kept)), outs


def plain(prog, outputs):
    return [(d.symbol, d.expr, d.eq) for d in prog.dependencies(outputs)], list(outputs)


def _emit_body(defs, outputs, indent):
    """Lines computing ``outputs`` from ``defs`` with CSE; returns (lines, output names)."""
    exprs = [e for _, e, _ in defs] + [sp.sympify(o) for _, outs, _ in outputs for o in outs]
    # CSE temporaries t0, t1, ... must not shadow a named quantity, an input or a parameter
    taken = {str(s) for s, _, _ in defs} | {str(s) for e in exprs for s in e.free_symbols}
    temps = sp.numbered_symbols("t", real=True,
                                exclude=[sp.Symbol(n, real=True) for n in sorted(taken)])
    repl, reduced = sp.cse(exprs, symbols=temps, order="none")
    repl_expr = dict(repl)
    repl_order = {s: k for k, (s, _) in enumerate(repl)}
    emitted = set()
    lines = []
    pad = " " * indent

    def emit_repl(sym):
        if sym in emitted:
            return
        for dep in sorted(repl_expr[sym].free_symbols & set(repl_expr), key=repl_order.get):
            emit_repl(dep)
        emitted.add(sym)
        lines.append(f"{pad}{sym} = {code(repl_expr[sym])}")

    def emit_deps(expr):
        for dep in sorted(expr.free_symbols & set(repl_expr), key=repl_order.get):
            emit_repl(dep)

    last_eq = None
    for (sym, _, eq), red in zip(defs, reduced[:len(defs)]):
        if eq != last_eq:
            lines.append(f"{pad}# {eq}")
            last_eq = eq
        emit_deps(red)
        lines.append(f"{pad}{sym} = {code(red)}")
    out_lines = []
    k = len(defs)
    for arr, outs, _ in outputs:
        for row, _ in enumerate(outs):
            red = reduced[k]
            k += 1
            emit_deps(red)
            out_lines.append(f"{pad}out_{arr}[{row}, i] = {code(red)}")
    if out_lines:
        lines.append(f"{pad}# outputs")
    return lines + out_lines


def count_ops(kernel) -> int:
    """Arithmetic operations of the kernel body after CSE (SymPy's count_ops)."""
    exprs = [e for _, e, _ in kernel.defs] + [o for _, outs, _ in kernel.outputs for o in outs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    return int(sum(sp.count_ops(e) for _, e in repl) + sum(sp.count_ops(e) for e in reduced))


def render_kernel(k: Kernel) -> str:
    """One kernel: a ``prange`` loop over the samples.

    Numba marks the iterations of a ``prange`` loop independent, which lets LLVM vectorize the
    body across samples without run-time alias checks (a plain ``range`` loop over a dozen
    arrays stays scalar); the thread pool hands each thread a contiguous block of samples.
    """
    used = set()
    for _, e, _ in k.defs:
        used |= e.free_symbols
    for _, outs, _ in k.outputs:
        for o in outs:
            used |= sp.sympify(o).free_symbols
    args = (list(k.inputs) + ["theta"] + (["w"] if k.uses_active else [])
            + [f"out_{a}" for a, _, _ in k.outputs])
    first = k.inputs[0]
    lines = [
        "",
        "",
        '@njit(parallel=True, cache=True, error_model="numpy")',
        f"def {k.name}({', '.join(args)}):",
        f'    """{k.doc}',
        "",
        "    Parameters",
        "    ----------",
    ]
    for a in k.inputs:
        names = ", ".join(str(s) for s in INPUT_ARRAYS[a])
        lines.append(f"    {a} : ({len(INPUT_ARRAYS[a])}, N) float64, rows ({names})")
    lines.append("    theta : (%d,) float64, parameters in the order of ``PARAMETERS``; for a strut "
                 "that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0" % len(PARAMETERS))
    if k.uses_active:
        lines.append("    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order")
    for a, outs, d in k.outputs:
        lines.append(f"    out_{a} : ({len(outs)}, N) float64, written: {d}")
    lines.append('    """')
    for j, (n, s) in enumerate(zip(PARAMETER_NAMES, PARAMETERS)):
        if s in used:
            lines.append(f"    {n} = theta[{j}]")
    if k.uses_active:
        for j, s in enumerate(ACTIVE):
            if s in used:
                lines.append(f"    {s} = w[{j}]")
    lines.append(f"    for i in prange({first}.shape[1]):")
    for a in k.inputs:
        for r, s in enumerate(INPUT_ARRAYS[a]):
            if s in used:
                lines.append(f"        {s} = {a}[{r}, i]")
    lines += _emit_body(k.defs, k.outputs, 8)
    return "\n".join(lines) + "\n"


def render_module(title, eqs, kernels) -> str:
    text = HEADER.format(title=title, eqs=eqs, params=PARAMETER_NAMES) + SINCOS
    for k in kernels:
        text += render_kernel(k)
    return text


# --------------------------------------------------------------------------------------------
def kernels():
    """All emitted modules: {file name: (title, equations, [Kernel])}."""
    from . import model
    m = model.build()
    prog = m.prog
    q = [m.pos.q[1], m.pos.q[2], m.pos.l[1], m.pos.l[2], m.pos.l[3]]
    beta_sc = [m.pos.sb[1], m.pos.cb[1], m.pos.sb[2], m.pos.cb[2]]
    phi_sc = [v for i in (1, 2, 3) for v in (m.pos.sphi[i], m.pos.cphi[i])]
    Jflat = list(m.J)
    Q = list(m.Q)
    mods = {}

    mods["kinematics.py"] = ("Position and velocity analysis: inverse kinematics and Jacobian.",
                             "Implements Eqs. 1-15.", [
        Kernel("inverse_kinematics",
               "Joint coordinates q = (q1, q2, l1, l2, l3) (m) and the sines and cosines of the "
               "link angles beta_i and strut angles phi_i from the pose (Eqs. 1-8).",
               ("p",), [("q", *plain(prog, q)[1:], "joint coordinates (m)"),
                        ("beta_sc", beta_sc, "sin, cos of beta_1, beta_2"),
                        ("phi_sc", phi_sc, "sin, cos of phi_1..phi_3")],
               plain(prog, q + beta_sc + phi_sc)[0]),
        Kernel("jacobian",
               "Jacobian J (5x3, row-major flat) with qdot = J pdot (Eqs. 9-15).",
               ("p",), [("J", Jflat, "J row-major, rows q1, q2, l1, l2, l3; columns x, y, alpha")],
               plain(prog, Jflat)[0]),
    ])
    z3 = dict(zip(RATE, (0, 0, 0)))
    zacc = dict(zip(ACCEL, (0, 0, 0)))
    g0 = {sp.Symbol("g", positive=True): 0}
    mass_defs, mass_outs = [], []
    for c in range(3):
        unit = dict(zip(ACCEL, [1 if r == c else 0 for r in range(3)]))
        d, o = specialize(prog, Q, {**z3, **unit, **g0}, f"_m{c}")
        known = {s for s, _, _ in mass_defs}
        mass_defs += [x for x in d if x[0] not in known]
        mass_outs.append(o)
    Mflat = [mass_outs[c][r] for r in range(3) for c in range(3)]
    mods["dynamics.py"] = ("Inverse dynamics by the principle of virtual work.",
                           "Implements Eqs. 1-43 (generalized force Q = M pddot + C + G).", [
        Kernel("generalized_forces",
               "Generalized force Q (N, N, N m) on p = (x, y, alpha) that inertia and gravity "
               "demand, J_a^T tau_a = Q - Q_ext (Eqs. 1-43).",
               ("p", "pd", "pdd"), [("Q", Q, "Q = (Qx, Qy, Qalpha)")], plain(prog, Q)[0]),
        Kernel("mass_matrix",
               "Mass matrix M(p) (3x3, row-major flat; kg, kg m, kg m^2): the pddot-linear part "
               "of Q (Eqs. 1-43 with pdot = 0, g = 0).",
               ("p",), [("M", Mflat, "M row-major")], mass_defs),
        Kernel("bias_forces",
               "Velocity-product forces C(p, pdot) (N, N, N m): Q with pddot = 0, g = 0 "
               "(Eqs. 1-43).",
               ("p", "pd"), [("C", *specialize(prog, Q, {**zacc, **g0}, "_c")[1:], "C")],
               specialize(prog, Q, {**zacc, **g0}, "_c")[0]),
        Kernel("gravity_forces",
               "Gravity forces G(p) (N, N, N m): Q with pdot = pddot = 0 (Eqs. 1-43).",
               ("p",), [("G", *specialize(prog, Q, {**z3, **zacc}, "_g")[1:], "G")],
               specialize(prog, Q, {**z3, **zacc}, "_g")[0]),
    ])
    dfm = m.deform
    dout = list(dfm["u"]) + list(dfm["u_joint"]) + list(dfm["U"])
    mods["deformation.py"] = ("Flexible deformation of the struts and joints.",
                              "Implements Eqs. 44-49 (with Eqs. 1-31).", [
        Kernel("deformation",
               "Strut deformations u_i (m, Eq. 45), joint deformations u^J_i (m, Eq. 48), "
               "compatibility U_i (m/rad, Eq. 44) and the least-squares angular deformation "
               "d_alpha (rad, Eq. 49) over the active struts, for given actuator forces tau.",
               ("p", "pd", "pdd", "tau"),
               [("u", dfm["u"], "u1..u3 (m)"), ("u_joint", dfm["u_joint"], "uJ1..uJ3 (m)"),
                ("U", dfm["U"], "U1..U3 (m/rad)"), ("d_alpha", [dfm["d_alpha"]], "d_alpha (rad)")],
               plain(prog, dout + [dfm["d_alpha"]])[0], uses_active=True),
    ])
    c = model.build_chain()
    chain_out = list(c.tau) + [c.deform["d_alpha"], c.cond]
    mods["chain.py"] = ("The full per-sample chain in one pass.",
                        "Implements Eqs. 1-49 and the minimum-norm force distribution.", [
        Kernel("full_chain",
               "Inverse kinematics, Jacobian, generalized force Q, minimum-norm actuator forces "
               "tau (N) and angular deformation d_alpha (rad) in one pass, plus the Frobenius "
               "condition number of J_a^T J_a (>= cond2(J_a)^2).",
               ("p", "pd", "pdd", "fext"),
               [("tau", list(c.tau), "tau1..tau5 (N), 0 for inactive actuators"),
                ("d_alpha", [c.deform["d_alpha"]], "d_alpha (rad)"),
                ("cond", [c.cond], "condF(J_a^T J_a)")],
               plain(c.prog, chain_out)[0], uses_active=True),
        Kernel("deformation_chain",
               "As ``full_chain``, with the strut deformations u_i (m, Eq. 45), the joint "
               "deformations u^J_i (m, Eq. 48) and the compatibility U_i (m/rad, Eq. 44) "
               "under the minimum-norm forces, in one pass.",
               ("p", "pd", "pdd", "fext"),
               [("tau", list(c.tau), "tau1..tau5 (N), 0 for inactive actuators"),
                ("u", c.deform["u"], "u1..u3 (m)"), ("u_joint", c.deform["u_joint"], "uJ1..uJ3 (m)"),
                ("U", c.deform["U"], "U1..U3 (m/rad)"),
                ("d_alpha", [c.deform["d_alpha"]], "d_alpha (rad)"),
                ("cond", [c.cond], "condF(J_a^T J_a)")],
               plain(c.prog, chain_out + c.deform["u"] + c.deform["u_joint"] + c.deform["U"])[0],
               uses_active=True),
    ])
    return mods


def derivation_digest() -> str:
    """SHA-256 over the derivation's sources, so generated/ changes whenever derive/ does."""
    h = hashlib.sha256()
    for path in sorted(Path(__file__).parent.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "generated")
    out.mkdir(parents=True, exist_ok=True)
    (out / "__init__.py").write_text(INIT.replace("{digest}", derivation_digest()))
    for fname, (title, eqs, ks) in kernels().items():
        (out / fname).write_text(render_module(title, eqs, ks))
        print(f"wrote {out / fname}: " + ", ".join(f"{k.name} ({count_ops(k)} ops)" for k in ks))


if __name__ == "__main__":
    main()
