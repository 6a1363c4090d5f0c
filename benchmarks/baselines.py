"""The two baselines of the benchmark, built from the derivation for the same full chain.

The full chain is the one ``pkmflex.kernels.full_chain`` computes: inverse kinematics, Jacobian,
generalized force ``Q``, minimum-norm actuator forces ``tau`` and the angular deformation
``d_alpha``, plus the condition estimate ``cond`` of the active Jacobian; here for the paper's
case "two" (every actuator active, ``w = (1, 1, 1, 1, 1)``).

Both baselines start from the outputs fully expanded into closed form in the inputs and the
parameters (:meth:`derive.program.Program.expand`), with ``w`` substituted, and from one
``sympy.cse`` pass over all seven outputs together:

- ``single_pass``: the CSE result printed as a Numba ``@njit`` loop over the samples (one
  thread, the same ``error_model="numpy"`` as the emitted kernels), the "straightforward
  emission" of the performance issue;
- ``lambdify``: ``sympy.lambdify(..., modules="numpy", cse=...)`` of the same expressions,
  evaluated on whole rows of samples at once (vectorized NumPy).

Building takes a while (the closed form is large), so the generated sources and their operation
counts are cached in ``benchmarks/.results/`` (not tracked), keyed by a hash of the derivation:
any change to the staged definitions, the outputs, SymPy's version or this builder builds them
again. :func:`load` returns the cached baselines, building them if needed.
"""
from __future__ import annotations

import hashlib
import importlib.util
import inspect
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CACHE_DIR = Path(__file__).resolve().parent / ".results"

#: Bump when the way the baselines are built or printed changes (invalidates the cache).
BUILDER_VERSION = 1

#: Output rows, in the order of the kernels' ``out_tau``, ``out_d_alpha``, ``out_cond``.
OUTPUT_NAMES = ("tau1", "tau2", "tau3", "tau4", "tau5", "d_alpha", "cond")

#: Activity weights of the benchmarked case ("two": every actuator active).
CASE_WEIGHTS = (1, 1, 1, 1, 1)


@dataclass
class Baselines:
    """The built baselines: two callables, their operation counts and how they were built."""
    key: str
    single_pass: object          # Numba kernel (p, pd, pdd, fext, theta, out_tau, out_d_alpha, out_cond)
    lambdify: object             # NumPy function (x, y, alpha, xd, ..., Mz, *theta) -> 7 arrays
    meta: dict = field(default_factory=dict)
    built_now: bool = False      # False when loaded from the cache


def _ensure_importable():
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))


def chain_outputs(chain) -> list:
    """The seven chain outputs of ``derive.model.build_chain()`` (staged symbols)."""
    return list(chain.tau) + [chain.deform["d_alpha"], chain.cond]


def derivation_key(chain) -> str:
    """Hash of everything the baselines depend on: definitions, outputs, SymPy, this builder."""
    import sympy as sp
    h = hashlib.sha256()
    h.update(f"builder {BUILDER_VERSION} sympy {sp.__version__} w {CASE_WEIGHTS}\n".encode())
    h.update(("inputs " + " ".join(map(sp.srepr, chain.prog.inputs)) + "\n").encode())
    for d in chain.prog.defs:
        h.update(f"{sp.srepr(d.symbol)} = {sp.srepr(d.expr)}\n".encode())
    h.update(("outputs " + " ".join(sp.srepr(o) for o in chain_outputs(chain))).encode())
    return h.hexdigest()[:16]


def _printer():
    from sympy.printing.pycode import PythonCodePrinter

    class ScalarPrinter(PythonCodePrinter):
        """Scalar Python for Numba: integer powers as products, sqrt as math.sqrt, float literals."""

        def _print_Pow(self, expr, rational=False):
            import sympy as sp
            b, e = expr.base, expr.exp
            if e.is_Integer:
                n = int(e)
                if n == 0:
                    return "1.0"
                base = self.parenthesize(b, 100)
                prod = "*".join([base] * abs(n))
                if abs(n) > 1:
                    prod = f"({prod})"
                return prod if n > 0 else f"1.0/{prod}"
            if e == sp.S.Half:
                return f"math.sqrt({self._print(b)})"
            if e == -sp.S.Half:
                return f"1.0/math.sqrt({self._print(b)})"
            return super()._print_Pow(expr, rational)

        def _print_Rational(self, expr):
            return repr(float(expr))

        def _print_Integer(self, expr):
            return repr(float(expr))

        def _print_Float(self, expr):
            return repr(float(expr))

    return ScalarPrinter({"fully_qualified_modules": True, "standard": "python3"})


def _input_rows():
    from derive.symbols import ACCEL, POSE, RATE, WRENCH
    return {"p": POSE, "pd": RATE, "pdd": ACCEL, "fext": WRENCH}


def render_single_pass(repl, reduced) -> str:
    """Source of the Numba baseline from one CSE result (replacements, reduced outputs)."""
    from derive.symbols import PARAMETER_NAMES, PARAMETERS
    pr = _printer()
    used = set()
    for _, e in repl:
        used |= e.free_symbols
    for e in reduced:
        used |= e.free_symbols
    lines = [
        '"""Single-pass CSE baseline of the full chain (case "two"): built by benchmarks/baselines.py."""',
        "import math",
        "",
        "from numba import njit",
        "",
        "",
        '@njit(cache=True, error_model="numpy")',
        "def single_pass_chain(p, pd, pdd, fext, theta, out_tau, out_d_alpha, out_cond):",
        '    """The full chain from the expanded closed form after one sympy.cse pass (one thread)."""',
    ]
    for j, (name, sym) in enumerate(zip(PARAMETER_NAMES, PARAMETERS)):
        if sym in used:
            lines.append(f"    {name} = theta[{j}]")
    lines.append("    for i in range(p.shape[1]):")
    for arr, syms in _input_rows().items():
        for r, s in enumerate(syms):
            if s in used:
                lines.append(f"        {s} = {arr}[{r}, i]")
    for s, e in repl:
        lines.append(f"        {s} = {pr.doprint(e)}")
    targets = [f"out_tau[{r}, i]" for r in range(5)] + ["out_d_alpha[0, i]", "out_cond[0, i]"]
    for t, e in zip(targets, reduced):
        lines.append(f"        {t} = {pr.doprint(e)}")
    return "\n".join(lines) + "\n"


def lambdify_args():
    """Argument order of the NumPy baseline: the 12 input rows, then the 36 parameters."""
    from derive.symbols import PARAMETERS
    rows = _input_rows()
    return [s for syms in rows.values() for s in syms] + list(PARAMETERS)


def render_lambdify(repl, reduced) -> str:
    """Source of ``sympy.lambdify(..., "numpy")`` of the outputs, given their CSE result."""
    import sympy as sp
    exprs_cse = (list(repl), list(reduced))
    f = sp.lambdify(lambdify_args(), list(reduced), modules="numpy",
                    cse=lambda exprs: exprs_cse, docstring_limit=0)
    body = inspect.getsource(f)
    return ('"""sympy.lambdify (NumPy) baseline of the full chain (case "two"): built by '
            'benchmarks/baselines.py."""\n'
            "import numpy\n"
            "from numpy import *  # the namespace sympy.lambdify evaluates its code in\n\n\n"
            + body.replace("def _lambdifygenerated(", "def lambdify_chain(", 1))


def count_ops_cse(repl, reduced) -> int:
    """SymPy's count_ops over the CSE replacements and the reduced expressions."""
    import sympy as sp
    return int(sum(sp.count_ops(e) for _, e in repl) + sum(sp.count_ops(e) for e in reduced))


def pkmflex_chain_ops():
    """Operations after CSE of pkmflex's emitted chain (``derive.emit.count_ops``), or None."""
    _ensure_importable()
    try:
        from derive import emit
        t0 = time.perf_counter()
        kernel = emit.kernels()["chain.py"][2][0]
        return emit.count_ops(kernel), time.perf_counter() - t0
    except Exception as exc:                      # the emitter is being reworked concurrently
        print(f"warning: could not count pkmflex's chain operations: {exc!r}", file=sys.stderr)
        return None, None


def build(chain, key: str, folder: Path, log=print) -> dict:
    """Expand, CSE and print both baselines into ``folder``; return their metadata."""
    import sympy as sp
    from derive.symbols import ACTIVE
    times = {}
    t0 = time.perf_counter()
    weights = {w: sp.Integer(v) for w, v in zip(ACTIVE, CASE_WEIGHTS)}
    expanded = [chain.prog.expand(o).xreplace(weights) for o in chain_outputs(chain)]
    times["expand_s"] = time.perf_counter() - t0
    closed_form_ops = [int(sp.count_ops(e)) for e in expanded]
    log(f"  expanded the {len(expanded)} outputs into closed form in {times['expand_s']:.1f} s "
        f"(expression trees of {closed_form_ops} ops before CSE)")
    t0 = time.perf_counter()
    repl, reduced = sp.cse(expanded, symbols=sp.numbered_symbols("t", real=True))
    times["cse_s"] = time.perf_counter() - t0
    ops = count_ops_cse(repl, reduced)
    log(f"  one sympy.cse pass in {times['cse_s']:.1f} s: {len(repl)} replacements, {ops} ops")
    t0 = time.perf_counter()
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "single_pass_chain.py").write_text(render_single_pass(repl, reduced))
    (folder / "lambdify_chain.py").write_text(render_lambdify(repl, reduced))
    times["print_s"] = time.perf_counter() - t0
    meta = {
        "key": key, "sympy": sp.__version__, "builder_version": BUILDER_VERSION,
        "case_weights": list(CASE_WEIGHTS), "outputs": list(OUTPUT_NAMES),
        "ops_after_cse": ops, "cse_replacements": len(repl),
        "closed_form_ops": closed_form_ops,
        **times, "built": time.strftime("%Y-%m-%d %H:%M:%S"),
    }
    (folder / "meta.json").write_text(json.dumps(meta, indent=2) + "\n")
    return meta


def _import_file(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def load(log=print) -> Baselines:
    """The baselines for the current derivation: from the cache, or built (and cached) now."""
    _ensure_importable()
    from derive import model
    t0 = time.perf_counter()
    chain = model.build_chain()
    key = derivation_key(chain)
    folder = CACHE_DIR / f"baselines-{key}"
    built_now = not (folder / "meta.json").exists()
    if built_now:
        log(f"building the baselines for derivation {key} (cached in {folder.relative_to(ROOT)})")
        meta = build(chain, key, folder, log=log)
        meta["build_total_s"] = time.perf_counter() - t0
        (folder / "meta.json").write_text(json.dumps(meta, indent=2) + "\n")
    else:
        meta = json.loads((folder / "meta.json").read_text())
    meta["load_s"] = time.perf_counter() - t0
    sp_mod = _import_file(folder / "single_pass_chain.py", f"_bench_single_pass_{key}")
    np_mod = _import_file(folder / "lambdify_chain.py", f"_bench_lambdify_{key}")
    return Baselines(key, sp_mod.single_pass_chain, np_mod.lambdify_chain, meta, built_now)


def run_lambdify(fn, p, pd, pdd, fext, theta):
    """Evaluate the NumPy baseline on SoA inputs; returns a (7, N) array."""
    import numpy as np
    rows = fn(*p, *pd, *pdd, *fext, *theta)
    n = p.shape[1]
    return np.vstack([np.broadcast_to(np.asarray(r, dtype=np.float64), (n,)) for r in rows])


if __name__ == "__main__":
    b = load()
    print(json.dumps(b.meta, indent=2))
