"""What the arithmetic of an emitted kernel costs on this CPU: each kind of operation timed
alone, then the kernels' stated operation counts (their docstrings, ``derive/codegen/cse.py``)
priced with those costs against their measured times.

Each kind runs as :data:`CHAIN` operations per sample in four independent chains (as a kernel's
expressions overlap) in a ``prange`` loop over N samples (so that, like the kernels, the loop
vectorizes across samples and the cost is the throughput of the operation), less the loop's
own cost: additions ``x = x + c``, multiplications ``x = x * c``, divisions ``x = c / x``,
square roots ``x = sqrt(x)``, sines and cosines (the emitted branch-free polynomials)
``x = _sin(x)``.
The kernels' time is the median ns per sample (:mod:`benchmarks.harness`), on the same
threads; the ratio measured / priced says how far the kernel is from its arithmetic (above 1:
loads, stores, register spills; below 1: operations the compiler shares or overlaps).

Usage, from the repository root::

    python -m benchmarks.opcost               # N = 1e6, 5 rounds
    python -m benchmarks.opcost --n 200000 --rounds 3
"""

from __future__ import annotations

import argparse
import math
import re

import numpy as np
from numba import njit, prange

from . import harness
from .harness import Case

#: Dependent operations per sample of each chain.
CHAIN = 32
KINDS = ("additions", "multiplications", "divisions", "square roots", "sines and cosines")


def _chains():
    from pkmflex.generated.kinematics import _sin

    @njit(parallel=True, cache=False)
    def loop(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            out[i] = a + b + d + e + c

    @njit(parallel=True, cache=False)
    def add(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            for _ in range(CHAIN // 4):
                a, b, d, e = a + c, b + c, d + c, e + c
            out[i] = a + b + d + e

    @njit(parallel=True, cache=False)
    def mul(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            for _ in range(CHAIN // 4):
                a, b, d, e = a * c, b * c, d * c, e * c
            out[i] = a + b + d + e

    @njit(parallel=True, cache=False)
    def div(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            for _ in range(CHAIN // 4):
                a, b, d, e = c / a, c / b, c / d, c / e
            out[i] = a + b + d + e

    @njit(parallel=True, cache=False)
    def root(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            for _ in range(CHAIN // 4):
                a, b, d, e = math.sqrt(a), math.sqrt(b), math.sqrt(d), math.sqrt(e)
            out[i] = a + b + d + e + c

    @njit(parallel=True, cache=False)
    def sine(x, c, out):
        for i in prange(x.size):
            a, b, d, e = x[i], x[i] + 0.25, x[i] + 0.5, x[i] + 0.75
            for _ in range(CHAIN // 4):
                a, b, d, e = _sin(a), _sin(b), _sin(d), _sin(e)
            out[i] = a + b + d + e + c

    return loop, dict(zip(KINDS, (add, mul, div, root, sine)))


def stated(kernel) -> dict:
    """The operation counts a kernel's docstring states."""
    m = re.search(
        r"Operations per sample of the emitted expressions: (.*)\.", kernel.py_func.__doc__
    )
    out = {}
    for part in m[1].split(", "):
        n, kind = part.split(" ", 1)
        out[kind] = int(n)
    return out


def main(argv=None) -> dict:
    import pkmflex as pf
    from pkmflex.engine import kernels

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="samples (default 1e6)")
    ap.add_argument("--rounds", type=int, default=5, help="timed rounds (default 5)")
    ap.add_argument("--min-time", type=float, default=0.2, help="seconds per timing (0.2)")
    args = ap.parse_args(argv)
    n = args.n
    x = np.random.default_rng(0).uniform(1.0, 2.0, n)
    out = np.empty(n)
    loop, chains = _chains()
    t = harness.thread_counts()[-1]
    cases = [Case("loop", "loop alone", t, n, lambda: loop(x, 1.0, out))]
    for kind, f in chains.items():
        c = 1.0000001 if kind != "divisions" else 1.5
        cases.append(Case(kind, kind, t, n, lambda f=f, c=c: f(x, c, out)))
    robot = pf.Manipulator.paper_case("two")
    P, PD, PDD, F = harness.structure_of_arrays(harness.random_inputs(n, robot))
    th, w = robot.theta, robot.active
    bufs = {
        "full_chain": tuple(np.empty((k, n)) for k in (5, 1, 1)),
        "deformation_chain": tuple(np.empty((k, n)) for k in (5, 3, 3, 3, 1, 1)),
        "inverse_kinematics": tuple(np.empty((k, n)) for k in (5, 4, 6)),
    }
    calls = {
        "full_chain": lambda: kernels.full_chain(P, PD, PDD, F, th, w, *bufs["full_chain"]),
        "deformation_chain": lambda: kernels.deformation_chain(
            P, PD, PDD, F, th, w, *bufs["deformation_chain"]
        ),
        "inverse_kinematics": lambda: kernels.inverse_kinematics(
            P, th, *bufs["inverse_kinematics"]
        ),
    }
    for name, call in calls.items():
        cases.append(Case(f"k_{name}", f"kernel {name}", t, n, call))
    harness.time_cases(cases, args.rounds, args.min_time, log=lambda *_: None)
    by = {c.key: c for c in cases}
    base = by["loop"].median
    cost = {k: max(by[k].median - base, 0.0) / CHAIN for k in KINDS}
    print(f"operation costs on this CPU, {t} threads, N = {n:.0e}, load {harness.load_average()}")
    print("| operation | ns each (median, vectorized over samples) |")
    print("|---|---:|")
    for k in KINDS:
        print(f"| {k} | {cost[k]:.4f} |")
    print("\n| kernel | stated operations | priced (ns/sample) | measured (ns/sample) | ratio |")
    print("|---|---|---:|---:|---:|")
    for name in calls:
        ops = stated(getattr(kernels, name))
        priced = sum(ops[k] * cost[k] for k in KINDS)
        measured = by[f"k_{name}"].median
        text = ", ".join(f"{v} {k}" for k, v in ops.items())
        print(f"| {name} | {text} | {priced:.2f} | {measured:.2f} | {measured / priced:.2f}x |")
    return {"cost": cost, "cases": cases}


if __name__ == "__main__":
    main()
