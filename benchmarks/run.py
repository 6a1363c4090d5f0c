"""The benchmark suite: pkmflex's full chain against baselines built from the same derivation.

In one run and on the same random valid states it measures, in nanoseconds per sample (median
of repeated timings after a warm-up, the variants interleaved round by round so that machine
noise hits them alike):

- ``pkmflex.engine.kernels.full_chain`` called directly on structure-of-arrays batches, on 1 and 2
  threads, N = 1e3, 1e5, 1e6;
- the high-level API ``Manipulator.actuator_forces`` (every check, the users' rows read in place
  included), N = 1e5, 1e6;
- the single-pass-CSE Numba baselines (printed like pkmflex's kernels, with polynomial and with
  libm sin/cos; 1 thread, N = 1e5, 1e6) and the vectorized ``sympy.lambdify`` baseline
  (N = 1e5), built by :mod:`benchmarks.baselines`;
- the machine's copy bandwidth and first-touch cost (:mod:`benchmarks.bandwidth`) and, from the
  bytes each sample moves, the kernel's and the API's time against the memory-bound time;
  what the two cores give to arithmetic alone (:mod:`benchmarks.cores`), against the kernel's
  two-thread speed-up;
- at N = 1e6 on 1 and 2 threads, the API (``actuator_forces``, ``deformation``,
  ``generalized_forces``, ``simulate``), the kernel writing into fresh outputs, the force
  distributions and their components, and ``max_payload(distribution="optimal")`` on the
  paper path, each against the bare kernel (:mod:`benchmarks.api`);

and, in fresh interpreters, the start-up (``import pkmflex`` and a first full-chain call, with
a warm and with an empty Numba cache), the time of ``python -m derive`` (``make generate``)
and the peak memory of a 1e7-sample ``actuator_forces`` call beyond its outputs. It checks
that pkmflex agrees with the single-pass baseline, reports the operation counts after CSE and
what the compiler made of the hot loops, prints the tables and writes them to
``benchmarks/RESULTS.md``, keeping that file's section "## Earlier runs" (the dated diary of
earlier runs) after them.

Usage, from the repository root::

    python -m benchmarks.run                      # the full suite, about 2-3 min (make bench)
    python -m benchmarks.run --quick --no-write   # a smoke test, about 1 min
    python -m benchmarks.run --rounds 15          # more timed rounds per variant

The first run builds the baselines' CSE result (about a minute) into ``benchmarks/.results/``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from . import analysis, api, bandwidth, baselines, cores, harness, processes, render
from .harness import Case
from .render import API, KERNEL, LAMBDIFY, SINGLE_PASS, SINGLE_PASS_LIBM, Report

RESULTS = harness.ROOT / "benchmarks" / "RESULTS.md"

#: ``make generate``, and the kernel emitter alone.
GENERATE_MODULE = "derive"
EMITTER_MODULE = "derive.codegen.emit"


def _outputs(n):
    return np.empty((5, n)), np.empty((1, n)), np.empty((1, n))


def build_cases(robot, base, soa, api_in, sizes, threads):
    """The timed variants, each with its own output arrays."""
    from pkmflex.engine import kernels

    theta, active = robot.theta, robot.active

    def kernel(n, o):
        return lambda: kernels.full_chain(*soa[n], theta, active, *o)

    def single(fn, n, o):
        return lambda: fn(*soa[n], theta, *o)

    def api(n):
        return lambda: robot.actuator_forces(*api_in[n])

    def lam(n):
        p, pd, pdd, f = soa[n]
        return lambda: base.lambdify(*p, *pd, *pdd, *f, *theta)

    cases = [
        Case(KERNEL, "pkmflex kernel", t, n, kernel(n, _outputs(n))) for t in threads for n in sizes
    ]
    cases += [
        Case(API, "pkmflex `actuator_forces` API", t, n, api(n), "every check, rows in place")
        for t in threads
        for n in api_in
    ]
    cases += [
        Case(
            SINGLE_PASS,
            "single-pass CSE baseline (Numba)",
            1,
            n,
            single(base.single_pass, n, _outputs(n)),
        )
        for n in sizes[1:]
    ]
    cases += [
        Case(
            SINGLE_PASS_LIBM,
            "single-pass CSE baseline, libm sin/cos (Numba)",
            1,
            n,
            single(base.single_pass_libm, n, _outputs(n)),
        )
        for n in sizes[1:]
    ]
    cases.append(Case(LAMBDIFY, "lambdify baseline (NumPy)", 1, sizes[1], lam(sizes[1])))
    return cases


def traffic(n):
    """Bytes per sample of the bare kernel and of ``actuator_forces``, for the report."""
    from pkmflex.engine import kernels
    from pkmflex.engine.batches import CHUNK, ROW_CHUNK_FACTOR

    k = bandwidth.traffic(kernels.full_chain.py_func.__doc__)
    kc = bandwidth.traffic(kernels.full_chain_checked.py_func.__doc__)
    in_cache, in_memory = bandwidth.api_traffic(*kc, kept_written=5 * 8)
    f = bandwidth.write_allocate_factor(*k)
    note = (
        f"`actuator_forces` runs the row twin `full_chain_checked`, which reads the users' rows "
        f"in place and writes tau into the result; a chunk of the row kernels "
        "(`pkmflex.engine.batches.CHUNK` x `ROW_CHUNK_FACTOR` = "
        f"{CHUNK * ROW_CHUNK_FACTOR} samples) "
        f"of what it reads and writes comes to "
        f"{sum(kc) * CHUNK * ROW_CHUNK_FACTOR / 2**20:.1f} MiB, "
        f"well inside the 32 MiB L3 shared with the other core, so the API's bound is its "
        f"first row. Counting the write-allocate read of every written byte (for the kernel "
        f"and the copy alike) multiplies the kernel's measured / memory-bound ratio by {f:.2f}."
    )
    return {
        "n": n,
        "thp": bandwidth.huge_pages(),
        "note": note,
        "rows": [
            ("bare kernel `full_chain`, outputs reused", render.KERNEL, k),
            ("bare kernel, outputs `np.empty` each call", api.KERNEL_FRESH, k),
            ("`actuator_forces`, a chunk's data in cache", render.API, in_cache),
            ("`actuator_forces`, a chunk's data in memory", render.API, in_memory),
        ],
    }


def check_accuracy(robot, base, soa, n, n_lambdify, log):
    """pkmflex, the libm variant and lambdify against the single-pass baseline."""
    from pkmflex.engine import kernels

    try:
        harness.set_threads(None)
        outs = {k: _outputs(n) for k in ("pkmflex", "single", "libm")}
        kernels.full_chain(*soa[n], robot.theta, robot.active, *outs["pkmflex"])
        base.single_pass(*soa[n], robot.theta, *outs["single"])
        base.single_pass_libm(*soa[n], robot.theta, *outs["libm"])
        a, b, c = (np.vstack(outs[k]) for k in ("pkmflex", "single", "libm"))
        acc = {
            "n": n,
            "pkmflex_vs_single_pass": analysis.compare(a, b),
            "libm_vs_single_pass": analysis.compare(c, b),
        }
        lam = baselines.run_lambdify(base.lambdify, *soa[n_lambdify], robot.theta)
        acc["lambdify_vs_single_pass"] = analysis.compare(lam, b[:, :n_lambdify])
        log(
            f"  pkmflex vs single pass: normwise {acc['pkmflex_vs_single_pass'][0]:.2e}, "
            f"elementwise {acc['pkmflex_vs_single_pass'][1]:.2e}"
        )
        return acc
    except Exception as exc:
        log(f"  error: {exc!r}")
        return {}


def inspect_loops(robot, base, soa, log):
    """The instruction mix of pkmflex's kernel and of the single-pass baselines."""
    from pkmflex.engine import kernels, layout, poses

    n = 64
    small = tuple(np.ascontiguousarray(a[:, :n]) for a in soa)
    theta = (robot.theta,)
    R = layout.records
    lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None)
    rows = tuple(R(np.ascontiguousarray(a.T)) for a in small)
    rows_out = (R(np.empty((n, 5))), np.empty(n), np.empty(n), np.empty(n, np.int8))
    vec = {}
    for name, disp, args in (
        ("pkmflex full_chain", kernels.full_chain, small + theta + (robot.active,) + _outputs(n)),
        (
            "pkmflex full_chain_checked (row twin: records, pose codes)",
            kernels.full_chain_checked,
            rows + theta + (robot.active, lim) + rows_out,
        ),
        ("single-pass CSE baseline", base.single_pass, small + theta + _outputs(n)),
        (
            "single-pass CSE baseline, libm sin/cos",
            base.single_pass_libm,
            small + theta + _outputs(n),
        ),
    ):
        try:
            vec[name] = analysis.instruction_mix(disp, args)
            log(f"  {name}: {vec[name]}")
        except Exception as exc:
            vec[name] = {"error": f"{type(exc).__name__}: {exc}"}
            log(f"  {name}: error {exc!r}")
    return vec


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="python -m benchmarks.run", description=__doc__.splitlines()[0]
    )
    ap.add_argument(
        "--quick",
        action="store_true",
        help="small sizes, few rounds, no empty-cache or memory run (a smoke test)",
    )
    ap.add_argument("--rounds", type=int, default=None, help="timed rounds per variant")
    ap.add_argument("--no-write", action="store_true", help="do not write benchmarks/RESULTS.md")
    args = ap.parse_args(argv)
    t_start = time.perf_counter()

    def log(msg):
        print(msg, flush=True)

    import pkmflex

    quick = args.quick
    rounds = args.rounds or (3 if quick else 9)
    min_time = 0.02 if quick else 0.1
    sizes = (10**3, 10**4) if quick else (10**3, 10**5, 10**6)
    big = sizes[-1]
    info = harness.machine_info()
    log(f"{info['cpu']}, {info['cores']} cores, Numba {info['numba']}, NumPy {info['numpy']}")

    log("baselines:")
    base = baselines.load(log=lambda m: log("  " + m))
    meta = base.meta
    log(
        f"  {'built' if base.built_now else 'loaded from cache'} "
        f"({meta['ops_after_cse']} ops after CSE) in {meta['load_s']:.1f} s"
    )
    ops = baselines.pkmflex_chain_ops()
    log(f"  pkmflex emitted chain: {ops[0]} ops after CSE")

    robot = pkmflex.Manipulator.paper_case("two")
    full = harness.structure_of_arrays(harness.random_inputs(big, robot))
    soa = {n: tuple(np.ascontiguousarray(a[:, :n]) for a in full) for n in sizes}
    api_in = {n: tuple(np.ascontiguousarray(a.T) for a in soa[n]) for n in sizes if n >= 10**4}
    threads = harness.thread_counts()
    cases = build_cases(robot, base, soa, api_in, sizes, threads)
    more = bandwidth.cases(threads, 10**6 if quick else bandwidth.COPY_N)
    more += cores.cases(threads)
    more += api.cases(robot, soa[big], api_in[big], threads)

    log(f"timing ({rounds} rounds):")
    harness.time_cases(cases + more, rounds, min_time, log)
    info["threading_layer"] = harness.threading_layer()
    report = Report(
        info=info, cases=cases, rounds=rounds, ops=ops, baseline=meta, emitter_module=EMITTER_MODULE
    )
    report.more, report.traffic = more, traffic(big)
    for line in render.case_lines(report):
        log(line)
    for line in render.more_lines(report):
        log(line)

    log("accuracy:")
    report.acc = check_accuracy(robot, base, soa, big, sizes[1], log)
    log("hot-loop instructions:")
    report.vec = inspect_loops(robot, base, soa[big], log)
    log("start-up (fresh interpreters):")
    report.start = processes.measure_cold_start(quick, log)
    report.gen = processes.measure_generate(GENERATE_MODULE, log)
    report.gen_emit = processes.measure_generate(EMITTER_MODULE, log)
    log("memory (fresh interpreters):")
    report.mem = {} if quick else processes.measure_memory((10**6, 10**7), log)

    report.total_s = time.perf_counter() - t_start
    info["load_end"] = harness.load_average()
    text = render.markdown(report)
    print()
    print(text)
    if not args.no_write:
        old = RESULTS.read_text() if RESULTS.exists() else ""
        RESULTS.write_text(render.keep_earlier_runs(text, old))  # the diary stays
        print(f"wrote {RESULTS.relative_to(harness.ROOT)}")


if __name__ == "__main__":
    main()
