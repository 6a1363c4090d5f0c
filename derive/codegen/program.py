"""Straight-line programs: the derivation as an ordered list of named intermediate quantities.

The paper computes in stages (unit vectors, rates, accelerations, pivot wrenches). A
:class:`Program` records each stage quantity as a named symbol with its defining expression, the
equation it belongs to, and, where known, its time derivative. Expressions refer only to inputs
and to earlier names, so the program can be

- differentiated in time (:meth:`Program.ddt`, chain rule through the recorded rates),
- differentiated with respect to an input (:meth:`Program.grad`, chain rule through definitions),
- expanded into closed form (:meth:`Program.expand`) for audits and cross-checks,
- emitted as code with the names kept as temporaries (:mod:`derive.codegen.cse`, a backend).

Symbols that are neither inputs nor defined are the program's parameters: constant in time and
given to it explicitly (``Program(inputs=..., parameters=...)``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


@dataclass
class Definition:
    """``symbol = expr``, from equation ``eq``; ``doc`` says what it is, with its unit."""

    symbol: sp.Symbol
    expr: sp.Expr
    eq: str  # equation tag, e.g. "Eq. 12"
    doc: str


@dataclass
class Program:
    """An ordered set of definitions over fixed input and parameter symbols."""

    inputs: tuple
    parameters: tuple
    rates: dict = field(default_factory=dict)  # symbol -> its time derivative (expr)
    defs: list = field(default_factory=list)
    _by_symbol: dict = field(default_factory=dict)

    def __post_init__(self):
        self._parameters = frozenset(self.parameters)

    # -- building ---------------------------------------------------------------------------
    def define(self, name: str, expr, eq: str, doc: str) -> sp.Symbol:
        """Record ``name = expr`` and return the new symbol."""
        if name in {str(s) for s in self._by_symbol} or name in {str(s) for s in self.inputs}:
            raise ValueError(f"name {name!r} defined twice")
        sym = sp.Symbol(name, real=True)
        expr = sp.sympify(expr)
        unknown = expr.free_symbols - set(self._by_symbol) - set(self.inputs) - self._parameters
        if unknown:
            raise ValueError(f"{name} uses undefined symbols {sorted(map(str, unknown))}")
        d = Definition(sym, expr, eq, doc)
        self.defs.append(d)
        self._by_symbol[sym] = d
        return sym

    def define_vector(self, name: str, components, eq: str, doc: str) -> sp.Matrix:
        """Define the components ``name_x``, ``name_y`` (or ``name_0..``) of a vector."""
        comps = list(components)
        suffixes = ("x", "y") if len(comps) == 2 else tuple(str(i) for i in range(len(comps)))
        return sp.Matrix([self.define(f"{name}_{s}", c, eq, doc) for s, c in zip(suffixes, comps)])

    def set_rate(self, sym, rate) -> None:
        self.rates[sym] = sp.sympify(rate)

    def definition(self, sym) -> Definition:
        return self._by_symbol[sym]

    def __contains__(self, sym) -> bool:
        return sym in self._by_symbol

    # -- calculus ---------------------------------------------------------------------------
    def rate_of(self, sym):
        """Time derivative of an input or a defined symbol."""
        if sym in self.rates:
            return self.rates[sym]
        if sym in self._parameters:
            return sp.S.Zero
        if sym in self._by_symbol:
            return self.ddt(self._by_symbol[sym].expr)
        raise KeyError(f"no time derivative known for {sym}")

    def ddt(self, expr):
        """Total time derivative of ``expr`` by the chain rule over its free symbols."""
        expr = sp.sympify(expr)
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.ddt)
        syms = sorted(expr.free_symbols - self._parameters, key=str)
        return sp.Add(*[sp.diff(expr, s) * self.rate_of(s) for s in syms])

    def grad(self, expr, var, _memo=None):
        """Total derivative of ``expr`` with respect to the input ``var`` through definitions."""
        memo = {} if _memo is None else _memo
        expr = sp.sympify(expr)
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(lambda e: self.grad(e, var, memo))
        total = sp.diff(expr, var)
        for s in sorted(expr.free_symbols & set(self._by_symbol), key=str):
            if s not in memo:
                memo[s] = self.grad(self._by_symbol[s].expr, var, memo)
            if memo[s] != 0:
                total += sp.diff(expr, s) * memo[s]
        return total

    # -- closed form ------------------------------------------------------------------------
    def expand(self, expr):
        """Substitute every definition, giving ``expr`` in inputs and parameters only."""
        expr = sp.sympify(expr)
        for d in reversed(self.defs):
            if d.symbol in expr.free_symbols:
                expr = expr.xreplace({d.symbol: d.expr})
        return expr

    def evaluate(self, outputs, values: dict, modules="numpy"):
        """Evaluate ``outputs`` definition by definition, without CSE or code generation.

        ``values`` maps input and parameter symbols to numbers or arrays. The reference the
        emitted kernels are tested against: each definition is lambdified on its own.
        """
        env = dict(values)
        for d in self.dependencies(outputs):
            args = sorted(d.expr.free_symbols, key=str)
            env[d.symbol] = sp.lambdify(args, d.expr, modules=modules)(*[env[a] for a in args])
        res = []
        for o in outputs:
            o = sp.sympify(o)
            args = sorted(o.free_symbols, key=str)
            res.append(sp.lambdify(args, o, modules=modules)(*[env[a] for a in args]))
        return res

    def dependencies(self, outputs) -> list:
        """Definitions needed for ``outputs``, in program order."""
        needed = set()
        stack = [s for e in outputs for s in sp.sympify(e).free_symbols if s in self._by_symbol]
        while stack:
            s = stack.pop()
            if s in needed:
                continue
            needed.add(s)
            stack.extend(
                t
                for t in self._by_symbol[s].expr.free_symbols
                if t in self._by_symbol and t not in needed
            )
        return [d for d in self.defs if d.symbol in needed]
