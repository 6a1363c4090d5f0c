"""Benchmark of the family's machines (MODEL.md, "A family of machines") beside the paper's.

On the same random valid states of the paper's workspace, in nanoseconds per sample (median
of interleaved rounds, :mod:`benchmarks.harness`), the ratio to the paper's ``full_chain``
kernel (case "two") timed in the same rounds:

- the kernel ``full_chain`` of the paper's machine, of the family's three-strut kernels on the
  paper's layout (the same machine, anchors and platform points in ``theta``), and of a four-
  and a six-strut machine, on 1 and 2 threads;
- ``Manipulator.actuator_forces`` (min-norm and min-deformation) and
  ``Manipulator.compliance`` of the paper's machine and of the six-strut one (r = 5; the
  family's stiffness model is solved per sample by LU).

Beside the table, the six-strut ``full_chain`` against the paper's in pairs: the two kernels
called back to back on one thread, ``--pairs`` times, and the median (and quartiles) of each
pair's ratio. The machine's load drifts over seconds, and a ratio of two medians taken rounds
apart carries that drift; a pair shares it.

With ``--compile`` it also times, in a fresh process with an empty Numba cache, the first call
of the six-strut ``full_chain`` (its compilation).

Usage, from the repository root::

    python -m benchmarks.family               # N = 1e6, 7 rounds
    python -m benchmarks.family --n 100000 --rounds 3 --compile
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

from . import harness
from .harness import Case

_COMPILE = """
import time, numpy as np, pkmflex as pf
from pkmflex.engine import kernels
ks = kernels.family(6)
p = np.zeros((3, 8)); p[1] = 0.4
out = ks.empty_outputs("full_chain", 8)
theta = np.ones(len(ks.description.PARAMETERS))
t = time.perf_counter()
ks.full_chain(p, p, p, p, theta, np.ones(8), *out)
print(time.perf_counter() - t)
"""


def machines():
    import pkmflex as pf

    four = pf.Machine.build(
        [
            pf.Strut("slider1"),
            pf.Strut("slider2"),
            pf.Strut("base", at=(0.0, 3.0)),
            pf.Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2)),
        ],
        name="four",
    )
    six = pf.Machine.build(
        [
            pf.Strut("slider1"),
            pf.Strut("slider1", at=(0.1, 0.5), platform=(-0.1, 0.1)),
            pf.Strut("slider2"),
            pf.Strut("slider2", at=(-0.1, 0.4), platform=(0.15, 0.2)),
            pf.Strut("base", at=(0.0, 3.0)),
            pf.Strut("base", at=(-0.4, 2.5), platform=(0.05, 0.3)),
        ],
        name="six",
    )
    return four, six


def build_cases(inputs, n, threads):
    import pkmflex as pf
    from pkmflex.engine import kernels

    p, pd, pdd, f = inputs
    P, Pd, Pdd, F = harness.structure_of_arrays(inputs)
    paper = pf.Manipulator.paper_case("two")
    four, six = (pf.Manipulator(machine=m) for m in machines())
    same = kernels.family(3)
    same_theta = pf.paper_machine().vector(same.description.PARAMETERS)

    def chain(ks, theta, w):
        out = ks.empty_outputs("full_chain", n)
        return lambda: ks.full_chain(P, Pd, Pdd, F, theta, w, *out)

    chains = {
        "paper": ("kernel full_chain, the paper's machine", kernels, paper.theta, paper.active),
        "same": ("kernel full_chain, 3 struts (the paper's layout)", same, same_theta, np.ones(5)),
        "four": ("kernel full_chain, 4 struts", four._kernels, four.theta, four.active),
        "six": ("kernel full_chain, 6 struts", six._kernels, six.theta, six.active),
    }
    cases = [
        Case(key, what, t, n, chain(ks, theta, w))
        for t in threads
        for key, (what, ks, theta, w) in chains.items()
    ]
    t = threads[-1]
    lim = 2e4  # the states' accelerations need more than 10 kN at a few samples
    md = dict(distribution="min-deformation", tau_max=lim, on_invalid="mask")
    calls = {
        "api_paper": ("paper: actuator_forces", lambda: paper.actuator_forces(p, pd, pdd, f)),
        "api_six": ("six: actuator_forces", lambda: six.actuator_forces(p, pd, pdd, f)),
        "md_paper": (
            "paper: actuator_forces, min-deformation (r = 2)",
            lambda: paper.actuator_forces(p, pd, pdd, f, **md),
        ),
        "md_six": (
            "six: actuator_forces, min-deformation (r = 5)",
            lambda: six.actuator_forces(p, pd, pdd, f, **md),
        ),
        "c_paper": ("paper: compliance (closed form)", lambda: paper.compliance(p)),
        "c_six": ("six: compliance (equilibrium, compiled)", lambda: six.compliance(p)),
    }
    cases += [Case(key, what, t, n, fn) for key, (what, fn) in calls.items()]
    return cases


def paired_ratios(inputs, n, pairs):
    """Per-pair time ratios, six-strut ``full_chain`` / the paper's, on one thread: ``(pairs,)``.

    Each pair calls the two kernels back to back (the order alternating), each call timed
    alone, so that both see the same load."""
    import time

    import pkmflex as pf

    P, Pd, Pdd, F = harness.structure_of_arrays(inputs)
    paper = pf.Manipulator.paper_case("two")
    six = pf.Manipulator(machine=machines()[1])

    def call(robot):
        out = robot._kernels.empty_outputs("full_chain", n)
        args = (P, Pd, Pdd, F, robot.theta, robot.active, *out)
        robot._kernels.full_chain(*args)

        def timed():
            t = time.perf_counter()
            robot._kernels.full_chain(*args)
            return time.perf_counter() - t

        return timed

    a, b = call(paper), call(six)
    harness.set_threads(1)
    ratios = []
    for k in range(pairs):
        if k % 2 == 0:
            ta, tb = a(), b()
        else:
            tb, ta = b(), a()
        ratios.append(tb / ta)
    harness.set_threads(None)
    return np.array(ratios)


def compile_seconds() -> float:
    """Seconds of the first call of the six-strut ``full_chain`` in a fresh process with an
    empty Numba cache."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run(
            [sys.executable, "-c", _COMPILE], env=env, capture_output=True, text=True, check=True
        )
    return float(out.stdout.split()[-1])


def main(argv=None) -> list:
    """Time the cases and print one ns/sample row each; return the cases."""
    import pkmflex as pf

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="samples (default 1e6)")
    ap.add_argument("--rounds", type=int, default=7, help="timed rounds (default 7)")
    ap.add_argument("--min-time", type=float, default=0.2, help="seconds per timing (0.2)")
    ap.add_argument("--pairs", type=int, default=41, help="paired calls (default 41)")
    ap.add_argument("--compile", action="store_true", help="also time a cold compilation")
    args = ap.parse_args(argv)
    robot = pf.Manipulator.paper_case("two")
    inputs = harness.random_inputs(args.n, robot)
    cases = build_cases(inputs, args.n, harness.thread_counts())
    harness.time_cases(cases, args.rounds, args.min_time, log=lambda *_: None)
    ref = {c.threads: c.median for c in cases if c.key == "paper"}
    pairs = {"api_six": "api_paper", "md_six": "md_paper", "c_six": "c_paper"}
    by_key = {c.key: c for c in cases}
    print(f"the family's machines, N = {args.n:.0e}, load {harness.load_average()}")
    print("| variant | threads | ns/sample (median) | best | ratio |")
    print("|---|---:|---:|---:|---:|")
    for c in cases:
        if c.key in ref or c.key in ("paper", "same", "four", "six"):
            base, against = ref[c.threads], "paper full_chain"
        else:
            other = pairs.get(c.key, c.key)
            base, against = by_key[other].median, f"paper's {other.split('_')[0]}"
        ratio = c.median / base if c.ok else float("nan")
        value = f"{c.median:.1f} | {c.best:.1f}" if c.ok else f"error: {c.error} | -"
        print(f"| {c.variant} | {c.threads} | {value} | {ratio:.2f}x vs {against} |")
    r = paired_ratios(inputs, args.n, args.pairs)
    q1, q2, q3 = np.percentile(r, [25, 50, 75])
    print(
        f"six-strut full_chain / the paper's, {args.pairs} pairs on one thread: median "
        f"{q2:.2f}x (quartiles {q1:.2f}-{q3:.2f}x)"
    )
    if args.compile:
        print(f"first call of the six-strut full_chain, empty cache: {compile_seconds():.1f} s")
    return cases


if __name__ == "__main__":
    main()
