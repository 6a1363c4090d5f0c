"""The template of the Numba kernel modules of ``generated/``: the module text around the
kernels, each kernel's loop and its body.

Every kernel

- loops over a batch of samples laid out as structure of arrays (inputs ``(3, N)``, outputs
  ``(k, N)``), or, for the public API's kernels (``layout="rows"``), as the users' rows
  (``(N, k)`` arrays viewed as records), with ``prange`` so the batch is split over threads,
- takes the parameter vector ``theta`` (order: ``PARAMETERS`` in the emitted module) and, where
  needed, the actuator activity weights ``w`` (5,), and uses no global state,
- keeps the paper's staged quantities as named temporaries, one line each, under a comment naming
  the equation (``# Eq. 26``) and followed by what the quantity is and its unit
  (``aB_x = ...  # acceleration of B (m/s^2)``), and shares the remaining repeated
  subexpressions through ``sympy.cse`` (:func:`derive.codegen.cse.schedule`),
- has no branch in its loop: invalid samples come out as NaN and are diagnosed by the runtime.

The argument order (the calling convention ``generated/machine.py`` describes): the input
arrays, ``theta``, ``w`` (if used), the per-call constants, ``lim`` (with the pose checks), one
``out_<name>`` per output (a finishing program's results first), ``out_code`` (with the pose
checks).
"""

from __future__ import annotations

import sympy as sp

from ...catalog import input_arrays
from ...cse import operations_text, parts, schedule
from ...description import POSE_LIMITS
from . import helpers
from .printer import code

#: This file, as the emitted modules name it.
TEMPLATE = helpers.template_name(__file__)

HEADER = '''"""{title}

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. {eqs}

{templates}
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


def column_store(arr, row, width, value):
    """``out_<arr>[row, i] = value``: row ``row`` of a ``(width, N)`` output."""
    return f"out_{arr}[{row}, i] = {value}"


def row_store(arr, row, width, value):
    """Field ``row`` of record ``i`` (a plain element where ``width`` is 1), -0.0 written as
    0.0 (``+ 0.0``), as every result of the public API."""
    value = value if value.isidentifier() else f"({value})"
    return f"out_{arr}[i] = {value} + 0.0" if width == 1 else f"out_{arr}[i].f{row} = {value} + 0.0"


def _emit_body(defs, outputs, indent, quantities=(), store=column_store):
    """Lines computing ``outputs`` from the definitions ``defs`` with CSE
    (:func:`derive.codegen.cse.schedule`), each output row written by
    ``store(name, row, width, code)``. Returns the lines, ``{name: "code, code, ..."}`` of the
    ``quantities`` and ``{array name: [code, ...]}`` of the stored outputs.
    """
    s = schedule(defs, outputs, quantities)
    pad = " " * indent
    lines = []
    for step in s.body:
        if step[0] == "eq":
            lines.append(f"{pad}# {step[1]}")
        else:
            _, sym, expr, doc = step
            comment = f"  # {doc}" if doc else ""
            lines.append(f"{pad}{sym} = {code(expr)}{comment}")
    if s.stores:
        lines.append(f"{pad}# outputs")
    lines += [pad + store(arr, row, width, code(e)) for arr, row, width, e in s.stores]
    args = {name: ", ".join(code(e) for e in es) for name, es in s.quantities.items()}
    stored = {arr: [code(e) for e in es] for arr, es in s.outputs.items()}
    return lines, args, stored


def render_kernel(k) -> str:
    """One kernel (a :class:`~derive.codegen.catalog.Kernel`): a ``prange`` loop over the samples.

    Numba marks the iterations of a ``prange`` loop independent, which lets LLVM vectorize the
    body across samples without run-time alias checks (a plain ``range`` loop over a dozen
    arrays stays scalar); the thread pool hands each thread a contiguous block of samples.

    ``layout="rows"`` reads and writes the users' ``(N, k)`` rows through record views (one
    record of k float64 per sample, ``pkmflex.layout.records``): a record's size is a
    compile-time constant, so LLVM sees every field at a constant stride and vectorizes the
    interleaved loads and stores with shuffles. Indexing the rows as 2-D arrays (their stride
    known only at run time) or flat with computed indices (which need more run-time checks than
    LLVM makes) keeps the loop scalar, and so does one column-layout output among the rows.
    """
    finish = helpers.finish_text(k.finish)
    stored = [parts(o) for o in (finish.stores if finish else []) + list(k.outputs)]
    used = set()
    for d in k.defs:
        used |= d.expr.free_symbols
    for _, outs in (finish.quantities if finish else []) + [parts(o)[:2] for o in k.outputs]:
        for o in outs:
            used |= sp.sympify(o).free_symbols
    args = (
        list(k.inputs)
        + ["theta"]
        + (["w"] if k.uses_active else [])
        + [c[0] for c in k.constants]
        + (["lim"] if k.pose_checks else [])
        + [f"out_{a}" for a, _, _ in stored]
        + (["out_code"] if k.pose_checks else [])
    )
    machine = k.machine
    arrays = input_arrays(machine)
    first = k.inputs[0]
    lines = [
        "",
        "",
        '@njit(parallel=True, cache=True, error_model="numpy")',
        f"def {k.name}({', '.join(args)}):",
        f'    """{k.doc}',
        "",
        f"    {operations_text(k)}",
        "",
        "    Parameters",
        "    ----------",
    ]
    rows = k.layout == "rows"
    for a in k.inputs:
        names = ", ".join(str(s) for s in arrays[a])
        width = len(arrays[a])
        if rows:
            lines.append(f"    {a} : (N,) records of {width} float64, fields ({names})")
        else:
            lines.append(f"    {a} : ({width}, N) float64, rows ({names})")
    lines.append(
        f"    theta : ({len(machine.parameter_names)},) float64, parameters in the order of "
        "``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, "
        "I4i set to 0"
    )
    if k.uses_active:
        lines.append(
            f"    w : ({machine.n_joints},) float64, actuator activity weights (1 active, "
            "0 inactive), joint order"
        )
    for c in k.constants:
        lines.append(f"    {c[0]} : {c[1]}")
    if k.pose_checks:
        lines.append(
            f"    lim : ({len(POSE_LIMITS)},) float64, the limits of the pose checks "
            "(``_pose_reason``), cond_max and the small-deformation limits (``_result_reason``, "
            "``_validity_reason``)"
        )
    for a, outs, d in stored:
        width = len(outs)
        if not rows:
            lines.append(f"    out_{a} : ({len(outs)}, N) float64, written: {d}")
        elif width == 1:
            lines.append(f"    out_{a} : (N,) float64, written: {d}")
        else:
            lines.append(f"    out_{a} : (N,) records of {width} float64, written: {d}")
    if k.pose_checks:
        lines.append(
            "    out_code : (N,) int8, written: the reason code of the first pose check the "
            "sample fails (``pkmflex.validation.REASONS``), -1 where the outputs are to be "
            "confirmed (``_result_reason``), 0 if neither"
        )
    lines.append('    """')
    for j, (n, s) in enumerate(zip(machine.parameter_names, machine.parameters)):
        if s in used:
            lines.append(f"    {n} = theta[{j}]")
    if k.uses_active:
        for j, s in enumerate(machine.active):
            if s in used:
                lines.append(f"    {s} = w[{j}]")
    if finish:
        lines += finish.setup
    if rows and finish:
        raise ValueError(f"{k.name}: a finishing program is emitted for the column layout only")
    lines.append(f"    for i in prange({first}.shape[{0 if rows else 1}]):")
    checks = k.pose_checks
    if checks and not rows:
        raise ValueError(f"{k.name}: the pose checks are emitted for the row layout only")
    loaded = []
    for a in k.inputs:
        for r, s in enumerate(arrays[a]):
            if s in used or checks:
                loaded.append(s)
                lines.append(f"        {s} = {a}[i].f{r}" if rows else f"        {s} = {a}[{r}, i]")
    quantities = finish.quantities if finish else [("checks", checks)] if checks else []
    body, args, values = _emit_body(
        k.defs, k.outputs, 8, quantities, row_store if rows else column_store
    )
    lines += body
    if checks:
        flag = " + ".join(f"({s} - {s})" for s in loaded)
        outs = [v if v.isidentifier() else f"({v})" for o in k.outputs for v in values[o[0]]]
        result = " + ".join(f"({v} - {v})" for v in outs)
        cond = values["cond"][0] if "cond" in values else "0.0"
        lines += [
            "        # the pose checks (v - v is 0.0 for a finite v, NaN for NaN, +-inf)",
            f"        nonfinite = {flag}  # 0.0 where every input is finite",
            f"        result = {result}  # 0.0 where every output is finite",
            f"        code = _pose_reason(x, alpha, {args['checks']}, nonfinite, lim)"
            "  # the first pose check failed, 0 for none",
            f"        code = _result_reason(code, result, {cond}, lim)"
            "  # -1 where the outputs are to be confirmed",
        ]
        if k.validity:
            small = ", ".join(values["d_alpha"] + values["u"] + values["u_joint"])
            lines.append(
                f"        code = _validity_reason(code, {small}, lim)"
                "  # -1 also outside the small-deformation model"
            )
        lines.append("        out_code[i] = code")
    if finish:
        lines.append("        # the per-sample program")
        lines.append(f"        {finish.call.format(**args)}")
        for a, names, _ in (parts(s) for s in finish.stores):
            lines += [f"        out_{a}[{row}, i] = {v}" for row, v in enumerate(names)]
    return "\n".join(lines) + "\n"


def render_module(title, eqs, kernels, helper_code="", templates=(), parameter_names=None) -> str:
    """A module of ``generated/``: header, the sin/cos helpers, hand-written ``helper_code``
    (the code a kernel's :class:`~derive.codegen.catalog.Finish` or pose checks call, from the
    ``templates`` named in the header beside this one) and the kernels; ``parameter_names``
    the order of ``theta`` (default: the first kernel's machine's)."""
    named = "\n".join(f"Template: {t}" for t in (TEMPLATE, *templates))
    if parameter_names is None:
        parameter_names = kernels[0].machine.parameter_names
    text = HEADER.format(title=title, eqs=eqs, templates=named, params=parameter_names) + SINCOS
    if helper_code:
        text += "\n\n" + helper_code.rstrip() + "\n"
    for k in kernels:
        text += render_kernel(k)
    return text


def render_catalog_module(module) -> str:
    """A :class:`~derive.codegen.catalog.Module` as the text of its file in ``generated/``."""
    helper_code, templates = helpers.helpers(module.helpers)
    return render_module(
        module.title,
        module.eqs,
        module.kernels,
        helper_code,
        templates,
        module.machine.parameter_names,
    )
