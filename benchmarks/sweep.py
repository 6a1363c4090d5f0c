"""Design sweep throughput: the bare kernel, the local engine and a Dask LocalCluster, side by
side on the same machine, and a projection to a 100-worker cluster.

    python -m benchmarks.sweep [--designs 10000] [--workers 2] [--repeat 3]

The sweep is ``designs`` designs (a grid over L1, L2, d and l31 around Table 1) x the cases
none, one and two on the paper's 1001-sample path: 3e7 kernel samples for 10,000 designs. The
bare kernel is ``pkmflex.engine.kernels.design_chain`` on one thread, over the same path (1001
samples
a call, the sweep's access pattern) and over one batch of 1e6 samples; ``full_chain`` (the
kernel of ``make bench``) is timed beside it. Every figure is the best of ``repeat`` runs.
Prints one row per variant (ns/sample, samples/s and the ratios the issue asks for) and the
projection, which is an extrapolation of the measured per-worker rate, not a measurement.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


def _best(f, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def grid(designs: int) -> dict:
    """A grid of about ``designs`` designs around Table 1 (four axes of equal length)."""
    k = max(1, round(designs**0.25))
    return {
        "L1": np.linspace(1.05, 1.30, k),
        "L2": np.linspace(1.05, 1.30, k),
        "d": np.linspace(1.0, 1.3, k),
        "l31": np.linspace(1.0, 2.2, k),
    }


def bare_kernels(traj, repeat):
    """ns/sample of design_chain and full_chain, one thread, per 1001-sample call and 1e6."""
    import numba

    import pkmflex as pf
    from pkmflex.engine import kernels

    numba.set_num_threads(1)
    robot = pf.Manipulator.paper_case("two")
    P, Pd, Pdd = (np.ascontiguousarray(a.T) for a in (traj.p, traj.pdot, traj.pddot))
    F = np.zeros_like(P)
    n = P.shape[1]
    out = {}
    for name, kernel, rows in (
        ("design_chain", kernels.design_chain, (5, 2, 5, 5, 1, 1, 1)),
        ("full_chain", kernels.full_chain, (5, 1, 1)),
    ):
        bufs = [np.empty((r, n)) for r in rows]
        calls = 2000

        def path_calls():
            for _ in range(calls):
                kernel(P, Pd, Pdd, F, robot.theta, robot.active, *bufs)

        path_calls()
        out[(name, "path")] = _best(path_calls, repeat) / (calls * n) * 1e9
        m = 1_000_000
        reps = -(-m // n)
        big = [np.ascontiguousarray(np.tile(a, reps)[:, :m]) for a in (P, Pd, Pdd, F)]
        bufs = [np.empty((r, m)) for r in rows]
        kernel(*big, robot.theta, robot.active, *bufs)
        out[(name, "1e6")] = (
            _best(lambda: kernel(*big, robot.theta, robot.active, *bufs), repeat) / m * 1e9
        )
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    return out


def workspace_map_time(repeat):
    """Seconds for a 401x401 static map of case two (kernels loaded), and its ns/point."""
    import pkmflex as pf
    from pkmflex.design import workspace

    robot = pf.Manipulator.paper_case("two")
    x, y = workspace.default_axes(robot.params, "xy", (401, 401))
    pf.workspace_map(robot, x, y, alpha=0.1)
    t = _best(lambda: pf.workspace_map(robot, x, y, alpha=0.1), repeat)
    return t, t / x.size / y.size * 1e9


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=10_000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)

    import pkmflex as pf

    traj = pf.paper_trajectory()
    g = grid(args.designs)
    n_designs = int(np.prod([len(v) for v in g.values()]))
    samples = n_designs * 3 * len(traj)
    print(
        f"# design sweep: {n_designs} designs x 3 cases x {len(traj)} samples = "
        f"{samples:.3g} kernel samples; {os.cpu_count()} cores, load average "
        f"{os.getloadavg()[0]:.2f}"
    )
    bare = bare_kernels(traj, args.repeat)
    rows = []
    for (name, how), ns in bare.items():
        rows.append(
            (
                f"bare {name}, {'1001-sample calls' if how == 'path' else 'one 1e6 batch'}",
                "1 thread",
                ns,
            )
        )
    ref = bare[("design_chain", "path")]

    pf.sweep(g, trajectory=traj)  # warm: compile and cache
    t_local = _best(lambda: pf.sweep(g, trajectory=traj), args.repeat)
    local_ns = t_local / samples * 1e9
    rows.append(("sweep, local engine", "1 process, 1 thread", local_ns))
    df = pf.sweep(g, trajectory=traj)
    statuses = df.status.where(~df.status.str.startswith("invalid"), "invalid design")

    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    cluster = LocalCluster(
        n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None
    )
    client = Client(cluster)
    t_start = time.perf_counter() - t0
    try:
        t0 = time.perf_counter()
        pf.sweep(
            {"L1": [1.1, 1.2] * args.workers},
            trajectory=traj,
            engine="dask",
            scheduler=client,
            partition_size=1,
        )  # every worker loads the kernels
        t_warm = time.perf_counter() - t0
        t_dask = _best(
            lambda: pf.sweep(g, trajectory=traj, engine="dask", scheduler=client), args.repeat
        )
    finally:
        client.close()
        cluster.close()
    dask_ns = t_dask / samples * 1e9
    rows.append(("sweep, Dask LocalCluster", f"{args.workers} workers x 1 thread", dask_ns))

    t_map, ns_map = workspace_map_time(args.repeat)
    rows.append(
        (
            "workspace map 401x401 (every check, exact cond, payload +X and -X)",
            "default threads",
            ns_map,
        )
    )
    print("| variant | parallelism | ns/sample | samples/s |")
    print("|---|---|---:|---:|")
    for name, par, ns in rows:
        print(f"| {name} | {par} | {ns:.1f} | {1e9 / ns:.3g} |")
    print()
    print(
        f"local engine / bare design_chain (1001-sample calls): {ref / local_ns:.2f} "
        f"(goal >= 0.5); / bare full_chain: {bare[('full_chain', 'path')] / local_ns:.2f}"
    )
    print(f"Dask ({args.workers} workers) / local engine: {local_ns / dask_ns:.2f} (goal >= 0.7)")
    print(
        f"sweep wall times: local {t_local:.2f} s, Dask {t_dask:.2f} s (cluster start "
        f"{t_start:.1f} s and first tasks {t_warm:.1f} s not included)"
    )
    print(f"workspace map 401x401: {t_map:.3f} s")
    print("statuses: " + ", ".join(f"{k} {v}" for k, v in statuses.value_counts().items()))
    per_worker = 1e9 / dask_ns / args.workers
    hour = per_worker * 100 * 3600
    print(
        f"projection (not measured): at the measured {per_worker:.3g} samples/s per worker, "
        f"100 workers would evaluate {hour:.3g} kernel samples per hour, "
        f"{hour / len(traj):.3g} design-cases on the 1001-sample path, assuming linear "
        "scaling (no scheduler or network limit)"
    )


if __name__ == "__main__":
    main()
