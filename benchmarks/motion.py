"""Benchmark of the motion: the forward-dynamics kernel, its API, the batched RK4, one
trajectory through solve_ivp, and the animation.

Rows print nanoseconds per sample (per forward-dynamics evaluation for the integrators), the
median of interleaved rounds after a warm-up (:func:`benchmarks.harness.time_cases`), on the
same random valid states as the rest of the suite. ``python -m benchmarks.motion [--quick]``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

from . import harness
from .harness import Case


def kernel_cases(robot, sizes, threads):
    """The forward-dynamics kernel (and the full chain beside it) on SoA batches."""
    import pkmflex as pf
    from pkmflex.engine import kernels

    cases = []
    for n in sizes:
        p, pd, pdd, f = harness.random_inputs(n, robot)
        tau = robot.actuator_forces(p, pd, pdd, f)
        P, PD, PDD, F, T = harness.structure_of_arrays((p, pd, pdd, f, tau))
        th, w = robot.theta, robot.active
        out, cond = np.empty((3, n)), np.empty((1, n))
        tau_o, da, cc = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))

        def fd(P=P, PD=PD, T=T, F=F, out=out, cond=cond):
            kernels.forward_dynamics(P, PD, T, F, th, w, out, cond)

        def chain(P=P, PD=PD, PDD=PDD, F=F, tau_o=tau_o, da=da, cc=cc):
            kernels.full_chain(P, PD, PDD, F, th, w, tau_o, da, cc)

        for k in threads:
            cases.append(Case("fd", "forward_dynamics kernel", k, n, fd))
            cases.append(Case("chain", "full_chain kernel (inverse, for scale)", k, n, chain))
        if n >= 10**5:
            cases.append(
                Case(
                    "fd_api",
                    "robot.forward_dynamics (checks, layout)",
                    1,
                    n,
                    lambda p=p, pd=pd, tau=tau, f=f: robot.forward_dynamics(p, pd, tau, f),
                )
            )
    del pf
    return cases


def path_cases(robot, n, threads):
    """The paths around the kernels: ``paper_trajectory(n)`` and ``Trajectory.at`` over n
    times, beside the full chain kernel on n samples in the same run."""
    import pkmflex as pf
    from pkmflex.engine import kernels

    traj = pf.paper_trajectory(n=n)
    times = np.linspace(0.0, traj.duration, n)
    P, PD, PDD, F = harness.structure_of_arrays(harness.random_inputs(n, robot))
    th, w = robot.theta, robot.active
    tau_o, da, cc = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    t = threads[-1]
    return [
        Case(
            "path_traj",
            "paper_trajectory(n) (profile sampled, compiled)",
            t,
            n,
            lambda: pf.paper_trajectory(n=n),
        ),
        Case("path_at", "Trajectory.at(t) over n times", t, n, lambda: traj.at(times)),
        Case(
            "path_chain",
            "full_chain kernel (for scale)",
            t,
            n,
            lambda: kernels.full_chain(P, PD, PDD, F, th, w, tau_o, da, cc),
        ),
    ]


def rk4_cases(robot, batches, steps):
    """integrate(method="RK4") over a batch: ns per forward-dynamics evaluation."""
    import pkmflex as pf

    cases = []
    for m in batches:
        p0, v0, _ = pf.random_states(
            m, seed=5, robot=robot, x=(-0.2, 0.2), y=(0.4, 0.6), alpha=(-0.2, 0.2), pdot_scale=0.1
        )
        hold = robot.actuator_forces(p0, np.zeros_like(p0), np.zeros_like(p0)).mean(axis=0)
        t = np.linspace(0.0, 0.01 * steps, steps + 1)
        evaluations = 4 * steps * m

        def run(p0=p0, v0=v0, t=t):
            pf.integrate(robot, t, p0, v0, hold, method="RK4")

        cases.append(
            Case(
                "rk4",
                f"integrate RK4, {m} trajectories x {steps} steps (per evaluation)",
                None,
                evaluations,
                run,
            )
        )
    return cases


def single_trajectory(robot, rounds):
    """The paper's round trip through solve_ivp: seconds per run and us per evaluation."""
    import pkmflex as pf

    traj = pf.paper_trajectory()
    out = {}
    for label, tau in (
        ("tau(t) from traj.at (callable)", lambda t, p, pdot: robot.actuator_forces(*traj.at(t))),
        ("sampled tau (1001 samples)", robot.actuator_forces(traj.p, traj.pdot, traj.pddot)),
        ("tau = 0 free fall, 1 s", None),
    ):
        times, nfev = [], 0
        for _ in range(rounds):
            t0 = time.perf_counter()
            if tau is None:
                res = pf.integrate(
                    robot,
                    np.linspace(0.0, 1.0, 201),
                    [-0.2, 0.5, 0.1],
                    [0.3, 0.2, -0.5],
                    np.zeros(5),
                )
            else:
                res = pf.integrate(robot, traj.t, traj.p[0], traj.pdot[0], tau)
            times.append(time.perf_counter() - t0)
            nfev = res.nfev
        best = min(times)
        out[label] = (best, nfev, best / nfev * 1e6)
    return out


def animation_time(robot, frames):
    """Wall and CPU seconds of animate() for the 1001-sample paper path."""
    import pkmflex as pf
    from pkmflex.plots import animation

    traj = pf.paper_trajectory()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "two.gif")
        w0, c0 = time.perf_counter(), time.process_time()
        info = animation.animate(robot, traj, path, f_ext=[2000.0, 0.0, 0.0], frames=frames)
        return time.perf_counter() - w0, time.process_time() - c0, info


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m benchmarks.motion")
    ap.add_argument("--quick", action="store_true", help="smaller sizes, fewer rounds")
    ap.add_argument("--rounds", type=int, default=None)
    args = ap.parse_args(argv)
    import pkmflex as pf

    robot = pf.Manipulator.paper_case("two")
    quick = args.quick
    rounds = args.rounds or (3 if quick else 7)
    sizes = (10**4, 10**5) if quick else (10**3, 10**5, 10**6)
    cases = kernel_cases(robot, sizes, harness.thread_counts())
    cases += rk4_cases(robot, (100, 10000) if not quick else (100, 1000), 100 if not quick else 20)
    cases += path_cases(robot, 10**5 if quick else 10**6, harness.thread_counts())
    print(f"load average at start: {harness.load_average()}")
    harness.time_cases(cases, rounds, 0.05 if quick else 0.2, print)
    print("\n| variant | threads | N | ns/sample (median) | best |")
    print("|---|---:|---:|---:|---:|")
    for c in cases:
        if c.ok:
            thr = c.threads if c.threads is not None else "pool / 1 below 4096"
            print(f"| {c.variant} | {thr} | {c.n:.0e} | {c.median:.1f} | {c.best:.1f} |")
        else:
            print(f"| {c.variant} | {c.threads} | {c.n:.0e} | failed: {c.error} | |")
    print(
        "\n| one trajectory (solve_ivp, DOP853, rtol 1e-10) | best s | evaluations | "
        "us/evaluation |"
    )
    print("|---|---:|---:|---:|")
    for label, (best, nfev, per) in single_trajectory(robot, 2 if quick else 3).items():
        print(f"| {label} | {best:.3f} | {nfev} | {per:.1f} |")
    frames = 24 if quick else 120
    wall, cpu, info = animation_time(robot, frames)
    print(
        f"\nanimate, 1001-sample path, {info['frames']} frames {info['size']}: "
        f"{wall:.1f} s wall, {cpu:.1f} s CPU (load average now {harness.load_average()})"
    )


if __name__ == "__main__":
    main()
