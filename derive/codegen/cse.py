"""A kernel's body as a straight-line schedule, with the repeated subexpressions shared by
``sympy.cse``, and its operation count: the part of writing a kernel that no backend changes.

:func:`schedule` orders the named quantities of a kernel (its
:class:`~derive.codegen.program.Definition`, each under the equation it belongs to), the CSE
temporaries each needs just before its first use, and the outputs; a backend
(``derive/codegen/backends/<name>/``) prints the steps in its language. The order depends only
on the definitions and SymPy's (pinned) CSE: symbol sets are sorted by name or by program order
before anything is scheduled, so it is the same for every ``PYTHONHASHSEED``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass
class Schedule:
    """The steps of a kernel body, in order.

    ``body``: ``("eq", tag)`` (a new equation starts: a comment) or ``("let", symbol, expr,
    doc)`` (a named quantity with what it is and its unit, or a CSE temporary with ``doc``
    ``""``); ``stores``: ``(array, row, width, expr)``, each output row after the whole body;
    ``outputs``: {array: [expr, ...]} of the stored arrays; ``quantities``: {name: [expr, ...]}
    of the values computed but not stored (the arguments of a finishing program). Every
    expression refers only to inputs, parameters and earlier ``let`` symbols.
    """

    body: list
    stores: list
    outputs: dict
    quantities: dict


def parts(output):
    """``(array name, [expr, ...], doc)`` of a kernel output (a 3-tuple or a
    :class:`~derive.codegen.catalog.Output`)."""
    return output[0], output[1], output[2]


def schedule(defs, outputs, quantities=()) -> Schedule:
    """The schedule computing ``outputs`` from the definitions ``defs`` with CSE.

    ``defs``: :class:`~derive.codegen.program.Definition` in program order; ``outputs``:
    ``[(array name, [expr, ...], doc)]``; ``quantities``: ``[(name, [expr, ...])]``, the
    arguments of a finishing program, computed but not stored.
    """
    items = [(*parts(o), True) for o in outputs]
    items += [(name, outs, None, False) for name, outs in quantities]
    exprs = [d.expr for d in defs] + [sp.sympify(o) for _, outs, _, _ in items for o in outs]
    # CSE temporaries t0, t1, ... must not shadow a named quantity, an input or a parameter
    taken = {str(d.symbol) for d in defs} | {str(s) for e in exprs for s in e.free_symbols}
    temps = sp.numbered_symbols(
        "t", real=True, exclude=[sp.Symbol(n, real=True) for n in sorted(taken)]
    )
    repl, reduced = sp.cse(exprs, symbols=temps, order="none")
    repl_expr = dict(repl)
    repl_order = {s: k for k, (s, _) in enumerate(repl)}
    emitted = set()
    body = []

    def emit_repl(sym):
        if sym in emitted:
            return
        for dep in sorted(repl_expr[sym].free_symbols & set(repl_expr), key=repl_order.get):
            emit_repl(dep)
        emitted.add(sym)
        body.append(("let", sym, repl_expr[sym], ""))

    def emit_deps(expr):
        for dep in sorted(expr.free_symbols & set(repl_expr), key=repl_order.get):
            emit_repl(dep)

    last_eq = None
    for d, red in zip(defs, reduced[: len(defs)]):
        if d.eq != last_eq:
            body.append(("eq", d.eq))
            last_eq = d.eq
        emit_deps(red)
        body.append(("let", d.symbol, red, d.doc or ""))
    stores, stored, values = [], {}, {}
    k = len(defs)
    for arr, outs, _, store in items:
        reds = []
        for row, _ in enumerate(outs):
            red = reduced[k]
            k += 1
            emit_deps(red)
            reds.append(red)
            if store:
                stores.append((arr, row, len(outs), red))
        (stored if store else values)[arr] = reds
    return Schedule(body, stores, stored, values)


def count_ops(kernel) -> int:
    """Arithmetic operations of the kernel body after CSE (SymPy's count_ops)."""
    exprs = [d.expr for d in kernel.defs] + [e for o in kernel.outputs for e in parts(o)[1]]
    if kernel.finish is not None:
        exprs += [o for _, outs in kernel.finish.quantities for o in outs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    return int(sum(sp.count_ops(e) for _, e in repl) + sum(sp.count_ops(e) for e in reduced))


#: The kinds of :func:`operation_counts`, in the order the kernels' docstrings state them.
OPERATION_KINDS = ("additions", "multiplications", "divisions", "square roots", "sines and cosines")


def operation_counts(kernel) -> dict:
    """Operations per sample of the kernel's emitted expressions (the CSE schedule's named
    quantities, temporaries and stores), by kind, as the printer writes them
    (:mod:`derive.codegen.backends.numba.printer`): an n-term sum is n - 1 additions or
    subtractions; a product of n factors n - 1 multiplications (a coefficient other than +-1
    one more), its denominator one division; ``x**n`` n - 1 multiplications, a half power one
    square root more, a quarter power two; ``sin``, ``cos`` one each; a rational coefficient is
    a float literal, a factor like any other. Negations and the
    hand-written code the kernel calls (the pose checks, a finishing program) are not counted."""
    finish = kernel.finish
    quantities = finish.quantities if finish is not None else []
    s = schedule(kernel.defs, kernel.outputs, quantities)
    exprs = [step[2] for step in s.body if step[0] == "let"] + [st[3] for st in s.stores]
    exprs += [e for es in s.quantities.values() for e in es]
    count = dict.fromkeys(OPERATION_KINDS, 0)

    def power(e):
        """The multiplications and roots of ``b**|e|``."""
        whole, rest = divmod(abs(int(e.p)), int(e.q))
        count["multiplications"] += max(whole - 1, 0) + (1 if whole and rest else 0)
        if rest:
            count["square roots"] += 1 if e.q == 2 else 2
            if e.q == 4 and rest == 3:
                count["multiplications"] += 1

    def walk(x):
        if x.is_Atom:
            return
        if x.is_Add:
            count["additions"] += len(x.args) - 1
        elif x.is_Mul:
            coeff, factors = x.as_coeff_mul()
            num = [f for f in factors if not (f.is_Pow and f.exp.is_negative)]
            den = [f for f in factors if f.is_Pow and f.exp.is_negative]
            count["multiplications"] += max(len(num) - 1, 0) + max(len(den) - 1, 0)
            if abs(coeff) != 1 and num:  # a coefficient is a float literal: one factor more
                count["multiplications"] += 1
            if den:
                count["divisions"] += 1
            for f in num:
                walk(f)
            for f in den:
                walk(f.base) if f.exp == -1 else power_of(f.base, -f.exp)
            return
        elif x.is_Pow and x.exp.is_Rational and x.exp.q in (1, 2, 4):
            power(x.exp)
            if x.exp.is_negative:
                count["divisions"] += 1
            walk(x.base)
            return
        elif x.func in (sp.sin, sp.cos):
            count["sines and cosines"] += 1
        for a in x.args:
            walk(a)

    def power_of(base, e):
        power(e)
        walk(base)

    for e in exprs:
        walk(sp.sympify(e))
    return count


def operations_text(kernel) -> str:
    """The docstring's sentence of :func:`operation_counts`."""
    c = operation_counts(kernel)
    return (
        "Operations per sample of the emitted expressions: "
        + ", ".join(f"{c[k]} {k}" for k in OPERATION_KINDS)
        + "."
    )
