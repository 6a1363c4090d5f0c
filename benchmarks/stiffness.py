"""Benchmark of the stiffness model: ``compliance`` and ``deflection`` beside the deformation chain.

On the same random valid states (case "two", the realistic finite drive and link stiffnesses of
:func:`pkmflex.stiffness.realistic_parameters`; the kernels do the same arithmetic for rigid
elements), in nanoseconds per sample (median of interleaved rounds, :mod:`benchmarks.harness`):

- the kernels ``compliance``, ``deflection`` and, for reference, ``deformation_chain`` (today's
  ``Manipulator.deformation``), on 1 thread and on every thread;
- the methods ``Manipulator.compliance``, ``Manipulator.deflection`` and
  ``Manipulator.deformation`` (every check included).

Usage, from the repository root::

    python -m benchmarks.stiffness               # N = 1e6, 7 rounds
    python -m benchmarks.stiffness --n 100000 --rounds 3
"""

from __future__ import annotations

import argparse

import numpy as np

from . import harness
from .harness import Case


def build_cases(robot, inputs, n, threads):
    """The timed variants (kernels and methods) for ``n`` samples."""
    from pkmflex.engine import kernels

    p, pd, pdd, f = inputs
    P, Pd, Pdd, F = harness.structure_of_arrays(inputs)
    theta, active = robot.theta, robot.active
    C, cond = np.empty((9, n)), np.empty((1, n))
    dp, tau, link, slide = np.empty((3, n)), np.empty((5, n)), np.empty((2, n)), np.empty((2, n))
    u, uj, U, da = np.empty((3, n)), np.empty((3, n)), np.empty((3, n)), np.empty((1, n))
    cases = []
    for t in threads:
        cases += [
            Case(
                "compliance",
                "kernel compliance",
                t,
                n,
                lambda: kernels.compliance(P, theta, active, C, cond),
            ),
            Case(
                "deflection",
                "kernel deflection",
                t,
                n,
                lambda: kernels.deflection(
                    P, Pd, Pdd, F, theta, active, dp, tau, link, slide, cond
                ),
            ),
            Case(
                "deformation",
                "kernel deformation_chain (reference)",
                t,
                n,
                lambda: kernels.deformation_chain(
                    P, Pd, Pdd, F, theta, active, tau, u, uj, U, da, cond
                ),
            ),
        ]
    t = threads[-1]
    cases += [
        Case("api_compliance", "robot.compliance", t, n, lambda: robot.compliance(p)),
        Case("api_deflection", "robot.deflection", t, n, lambda: robot.deflection(p, pd, pdd, f)),
        Case(
            "api_deformation",
            "robot.deformation (reference)",
            t,
            n,
            lambda: robot.deformation(p, pd, pdd, f),
        ),
    ]
    return cases


def main(argv=None) -> list:
    """Time the cases and print one ns/sample row each; return the cases."""
    import pkmflex as pf

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="samples (default 1e6)")
    ap.add_argument("--rounds", type=int, default=7, help="timed rounds (default 7)")
    ap.add_argument("--min-time", type=float, default=0.2, help="seconds per timing (0.2)")
    args = ap.parse_args(argv)
    robot = pf.Manipulator.paper_case(
        "two", pf.stiffness.realistic_parameters(pf.Parameters.paper())
    )
    inputs = harness.random_inputs(args.n, robot)
    threads = harness.thread_counts()
    cases = build_cases(robot, inputs, args.n, threads)
    harness.time_cases(cases, args.rounds, args.min_time, log=lambda *_: None)
    ref = {c.threads: c.median for c in cases if c.key == "deformation"}
    api_ref = next(c.median for c in cases if c.key == "api_deformation")
    print(f"stiffness model, case two, N = {args.n:.0e}, load {harness.load_average()}")
    print("| variant | threads | ns/sample (median) | best | vs deformation chain |")
    print("|---|---:|---:|---:|---:|")
    for c in cases:
        base = api_ref if c.key.startswith("api_") else ref[c.threads]
        ratio = c.median / base if c.ok else float("nan")
        value = f"{c.median:.1f} | {c.best:.1f}" if c.ok else f"error: {c.error} | -"
        print(f"| {c.variant} | {c.threads} | {value} | {ratio:.2f}x |")
    return cases


if __name__ == "__main__":
    main()
