"""Benchmark of the elastic model: ``natural_frequencies`` against ``compliance`` (the cost the
issue bounds), and the elastic response along a motion per sample.

For case two with rigid drives and links (one mode), elastic drives (three) and elastic drives
and links (five, :func:`pkmflex.stiffness.realistic_parameters`), on the same random valid poses,
in nanoseconds per sample (median of interleaved rounds, :mod:`benchmarks.harness`), each
``natural_frequencies`` row beside ``compliance`` of the same machine measured in the same run;
then ``pf.elastic_response`` along the paper's path (its samples for 20 steps a period).

Usage, from the repository root::

    python -m benchmarks.vibration               # N = 2e5, 7 rounds
    python -m benchmarks.vibration --n 50000 --rounds 3
"""

from __future__ import annotations

import argparse

from . import harness
from .harness import Case


def main(argv=None) -> list:
    """Time the cases and print one ns/sample row each; return the cases."""
    import pkmflex as pf

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200_000, help="samples (default 2e5)")
    ap.add_argument("--rounds", type=int, default=7, help="timed rounds (default 7)")
    ap.add_argument("--min-time", type=float, default=0.2, help="seconds per timing (0.2)")
    args = ap.parse_args(argv)
    paper = pf.Parameters.paper()
    sets = {
        "rigid": paper,
        "drives": paper.replace(k_slider=pf.stiffness.ball_screw_stiffness()),
        "realistic": pf.stiffness.realistic_parameters(paper),
    }
    t = harness.thread_counts()[-1]
    cases, pairs = [], []
    for name, par in sets.items():
        robot = pf.Manipulator.paper_case("two", par)
        p = harness.random_inputs(args.n, robot)[0]
        k = robot.natural_frequencies(p[:1]).hz.size
        modes = Case(
            f"modes_{name}",
            f"natural_frequencies, {name} ({k} modes)",
            t,
            args.n,
            lambda robot=robot, p=p: robot.natural_frequencies(p),
        )
        comp = Case(
            f"comp_{name}",
            f"compliance, {name}",
            t,
            args.n,
            lambda robot=robot, p=p: robot.compliance(p),
        )
        cases += [modes, comp]
        pairs.append((modes, comp))
    robot = pf.Manipulator.paper_case("two", sets["realistic"])
    probe = pf.paper_trajectory()
    n = pf.motion.elastic_response.samples_needed(robot, float(probe.t[-1]))
    path = pf.paper_trajectory(n=n)
    response = Case(
        "response",
        f"elastic_response, realistic, paper path ({n} samples)",
        t,
        n,
        lambda: pf.elastic_response(robot, path),
    )
    cases.append(response)
    harness.time_cases(cases, args.rounds, args.min_time, log=lambda *_: None)
    print(f"elastic model, case two, N = {args.n:.0e}, load {harness.load_average()}")
    print("| variant | threads | ns/sample (median) | best | vs compliance |")
    print("|---|---:|---:|---:|---:|")
    for modes, comp in pairs:
        for c in (modes, comp):
            ratio = c.median / comp.median if c.ok else float("nan")
            value = f"{c.median:.1f} | {c.best:.1f}" if c.ok else f"error: {c.error} | -"
            print(f"| {c.variant} | {c.threads} | {value} | {ratio:.2f}x |")
    value = f"{response.median:.1f} | {response.best:.1f}" if response.ok else "error | -"
    print(f"| {response.variant} | {response.threads} | {value} | - |")
    return cases


if __name__ == "__main__":
    main()
