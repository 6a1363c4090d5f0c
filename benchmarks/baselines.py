"""The baselines of the benchmark, built from the derivation for the same full chain.

The full chain is the one ``pkmflex.engine.kernels.full_chain`` computes: inverse kinematics,
Jacobian,
generalized force ``Q``, minimum-norm actuator forces ``tau`` and the angular deformation
``d_alpha``, plus the condition estimate ``cond`` of the active Jacobian; here for the paper's
case "two" (every actuator active, ``w = (1, 1, 1, 1, 1)`` folded in as constants).

Every baseline starts from the outputs fully expanded into closed form in the inputs and the
parameters (``Program.expand``) and from one ``sympy.cse`` pass over all seven outputs
together:

- ``single_pass``: the CSE result printed by the project's ``KernelPrinter`` (integer powers as
  products, ``math.sqrt``, the branch-free polynomial sin and cos) into the same loop as the
  emitted kernels (``prange``, ``parallel=True``, ``error_model="numpy"``): against pkmflex's
  kernel it measures what the staged derivation buys;
- ``single_pass_libm``: the same code with ``math.sin`` and ``math.cos`` (libm calls): against
  ``single_pass`` it measures what the polynomials buy;
- ``lambdify``: ``sympy.lambdify(..., modules="numpy", cse=...)`` of the same expressions,
  evaluated on whole rows of samples at once (vectorized NumPy).

Expanding takes about a minute, so the CSE result is cached in ``benchmarks/.results/`` (not
tracked), keyed by a hash of the derivation (staged definitions, outputs, SymPy's version and
:data:`BUILDER_VERSION`). The sources are printed from it on every :func:`load`, with the
printer of the day, and rewritten only when they change (which keeps Numba's cache valid).
"""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import json
import pickle
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from derive.codegen.backends.numba.printer import KernelPrinter, code

ROOT = Path(__file__).resolve().parent.parent
CACHE_DIR = Path(__file__).resolve().parent / ".results"

#: Bump when the expansion or the CSE pass changes (invalidates the cached CSE result).
BUILDER_VERSION = 2

#: Output rows, in the order of the kernels' ``out_tau``, ``out_d_alpha``, ``out_cond``.
OUTPUT_NAMES = ("tau1", "tau2", "tau3", "tau4", "tau5", "d_alpha", "cond")

#: Activity weights of the benchmarked case ("two": every actuator active).
CASE_WEIGHTS = (1, 1, 1, 1, 1)

#: The emitted kernels' decorator, which the single-pass baselines share.
DECORATOR = '@njit(parallel=True, cache=True, error_model="numpy")'


@dataclass
class Baselines:
    """The built baselines: three callables, their operation counts and how they were built."""

    key: str
    single_pass: object  # (p, pd, pdd, fext, theta, out_tau, out_d_alpha, out_cond)
    single_pass_libm: object  # the same, with libm sin and cos
    lambdify: object  # (x, y, alpha, xd, ..., Mz, *theta) -> 7 arrays
    meta: dict = field(default_factory=dict)
    built_now: bool = False  # False when the CSE result came from the cache


class LibmPrinter(KernelPrinter):
    """``KernelPrinter`` with sin and cos as the C library's ``math.sin`` and ``math.cos``."""

    def _print_sin(self, expr):
        return f"math.sin({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"math.cos({self._print(expr.args[0])})"


_LIBM = LibmPrinter({"fully_qualified_modules": True, "standard": "python3"})


def chain_outputs(chain) -> list:
    """The seven chain outputs of ``build_chain()`` (staged symbols)."""
    return list(chain.tau) + [chain.deform["d_alpha"], chain.cond]


def derivation_key(chain) -> str:
    """Hash of everything the CSE result depends on: definitions, outputs, SymPy, the builder."""
    import sympy as sp

    h = hashlib.sha256()
    h.update(f"builder {BUILDER_VERSION} sympy {sp.__version__} w {CASE_WEIGHTS}\n".encode())
    h.update(("inputs " + " ".join(map(sp.srepr, chain.prog.inputs)) + "\n").encode())
    for d in chain.prog.defs:
        h.update(f"{sp.srepr(d.symbol)} = {sp.srepr(d.expr)}\n".encode())
    h.update(("outputs " + " ".join(sp.srepr(o) for o in chain_outputs(chain))).encode())
    return h.hexdigest()[:16]


def _input_rows():
    from derive.model.symbols import ACCEL, POSE, RATE, WRENCH

    return {"p": POSE, "pd": RATE, "pdd": ACCEL, "fext": WRENCH}


def _kernel(name, doc, repl, reduced, printer) -> list:
    from derive.model.symbols import PARAMETER_NAMES, PARAMETERS

    used = set()
    for _, e in repl:
        used |= e.free_symbols
    for e in reduced:
        used |= e.free_symbols
    lines = [
        "",
        "",
        DECORATOR,
        f"def {name}(p, pd, pdd, fext, theta, out_tau, out_d_alpha, out_cond):",
        f'    """{doc}"""',
    ]
    for j, (pname, sym) in enumerate(zip(PARAMETER_NAMES, PARAMETERS)):
        if sym in used:
            lines.append(f"    {pname} = theta[{j}]")
    lines.append("    for i in prange(p.shape[1]):")
    for arr, syms in _input_rows().items():
        for r, s in enumerate(syms):
            if s in used:
                lines.append(f"        {s} = {arr}[{r}, i]")
    for s, e in repl:
        lines.append(f"        {s} = {printer(e)}")
    targets = [f"out_tau[{r}, i]" for r in range(5)] + ["out_d_alpha[0, i]", "out_cond[0, i]"]
    for t, e in zip(targets, reduced):
        lines.append(f"        {t} = {printer(e)}")
    return lines


def render_single_pass(repl, reduced) -> str:
    """Source of both single-pass kernels from one CSE result (replacements, reduced outputs)."""
    from derive.codegen.backends.numba.kernel_module import SINCOS

    poly = _kernel(
        "single_pass_chain",
        "The full chain from the closed form after one sympy.cse pass, printed by KernelPrinter.",
        repl,
        reduced,
        code,
    )
    libm = _kernel(
        "single_pass_chain_libm",
        "single_pass_chain with libm sin and cos.",
        repl,
        reduced,
        _LIBM.doprint,
    )
    for a, b in zip(poly[5:], libm[5:]):
        if a != b.replace("math.sin(", "_sin(").replace("math.cos(", "_cos("):
            raise AssertionError(f"the libm variant differs beyond sin and cos:\n{a}\n{b}")
    head = [
        '"""Single-pass CSE baselines of the full chain (case "two"): printed by '
        'benchmarks/baselines.py."""',
        "import math",
        "",
        "import numpy as np",
        "from numba import njit, prange",
    ]
    return "\n".join(head) + "\n" + SINCOS + "\n".join(poly + libm) + "\n"


def lambdify_args():
    """Argument order of the NumPy baseline: the 12 input rows, then the 36 parameters."""
    from derive.model.symbols import PARAMETERS

    return [s for syms in _input_rows().values() for s in syms] + list(PARAMETERS)


def render_lambdify(repl, reduced) -> str:
    """Source of ``sympy.lambdify(..., "numpy")`` of the outputs, given their CSE result."""
    import sympy as sp

    exprs_cse = (list(repl), list(reduced))
    f = sp.lambdify(
        lambdify_args(),
        list(reduced),
        modules="numpy",
        cse=lambda exprs: exprs_cse,
        docstring_limit=0,
    )
    body = inspect.getsource(f)
    return (
        '"""sympy.lambdify (NumPy) baseline of the full chain (case "two"): printed by '
        'benchmarks/baselines.py."""\n'
        "import numpy\n"
        "from numpy import *  # the namespace sympy.lambdify evaluates its code in\n\n\n"
        + body.replace("def _lambdifygenerated(", "def lambdify_chain(", 1)
    )


def count_ops_cse(repl, reduced) -> int:
    """SymPy's count_ops over the CSE replacements and the reduced expressions."""
    import sympy as sp

    return int(sum(sp.count_ops(e) for _, e in repl) + sum(sp.count_ops(e) for e in reduced))


def pkmflex_chain_ops():
    """(operations after CSE of pkmflex's emitted ``full_chain``, seconds), or (None, None)."""
    try:
        from derive.codegen import catalog
        from derive.codegen.cse import count_ops

        t0 = time.perf_counter()
        kernel = next(k for k in catalog.kernels()["chain.py"][2] if k.name == "full_chain")
        return count_ops(kernel), time.perf_counter() - t0
    except Exception as exc:
        print(f"warning: could not count pkmflex's chain operations: {exc!r}", file=sys.stderr)
        return None, None


def build(chain, key: str, folder: Path, log=print) -> dict:
    """Expand and CSE the chain; store the result and its metadata in ``folder``."""
    import sympy as sp

    from derive.model.symbols import ACTIVE

    times = {}
    t0 = time.perf_counter()
    weights = {w: sp.Integer(v) for w, v in zip(ACTIVE, CASE_WEIGHTS)}
    expanded = [chain.prog.expand(o).xreplace(weights) for o in chain_outputs(chain)]
    times["expand_s"] = time.perf_counter() - t0
    closed_form_ops = [int(sp.count_ops(e)) for e in expanded]
    log(
        f"  expanded the {len(expanded)} outputs into closed form in {times['expand_s']:.1f} s "
        f"(expression trees of {closed_form_ops} ops before CSE)"
    )
    t0 = time.perf_counter()
    repl, reduced = sp.cse(expanded, symbols=sp.numbered_symbols("t", real=True))
    times["cse_s"] = time.perf_counter() - t0
    ops = count_ops_cse(repl, reduced)
    log(f"  one sympy.cse pass in {times['cse_s']:.1f} s: {len(repl)} replacements, {ops} ops")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "cse.pickle").write_bytes(pickle.dumps((repl, reduced)))
    return {
        "key": key,
        "sympy": sp.__version__,
        "builder_version": BUILDER_VERSION,
        "case_weights": list(CASE_WEIGHTS),
        "outputs": list(OUTPUT_NAMES),
        "ops_after_cse": ops,
        "cse_replacements": len(repl),
        "closed_form_ops": closed_form_ops,
        **times,
        "built": time.strftime("%Y-%m-%d %H:%M:%S"),
    }


def _write_if_changed(path: Path, text: str):
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def _import_file(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def load(log=print) -> Baselines:
    """The baselines for the current derivation, from the cached CSE result or built now."""
    from derive.model.assemble import build_chain

    t0 = time.perf_counter()
    chain = build_chain()
    key = derivation_key(chain)
    folder = CACHE_DIR / f"baselines-{key}"
    built_now = not (folder / "meta.json").exists() or not (folder / "cse.pickle").exists()
    if built_now:
        log(f"building the baselines for derivation {key} (cached in {folder.relative_to(ROOT)})")
        meta = build(chain, key, folder, log=log)
        meta["build_total_s"] = time.perf_counter() - t0
        (folder / "meta.json").write_text(json.dumps(meta, indent=2) + "\n")
    else:
        meta = json.loads((folder / "meta.json").read_text())
    repl, reduced = pickle.loads((folder / "cse.pickle").read_bytes())
    _write_if_changed(folder / "single_pass_chain.py", render_single_pass(repl, reduced))
    _write_if_changed(folder / "lambdify_chain.py", render_lambdify(repl, reduced))
    meta["load_s"] = time.perf_counter() - t0
    sp_mod = _import_file(folder / "single_pass_chain.py", f"_bench_single_pass_{key}")
    np_mod = _import_file(folder / "lambdify_chain.py", f"_bench_lambdify_{key}")
    return Baselines(
        key,
        sp_mod.single_pass_chain,
        sp_mod.single_pass_chain_libm,
        np_mod.lambdify_chain,
        meta,
        built_now,
    )


def run_lambdify(fn, p, pd, pdd, fext, theta):
    """Evaluate the NumPy baseline on structure-of-arrays inputs; returns a (7, N) array."""
    import numpy as np

    rows = fn(*p, *pd, *pdd, *fext, *theta)
    n = p.shape[1]
    return np.vstack([np.broadcast_to(np.asarray(r, dtype=np.float64), (n,)) for r in rows])


if __name__ == "__main__":
    print(json.dumps(load().meta, indent=2))
