"""Measurements in fresh interpreters: start-up, ``make generate`` and peak memory.

The programs are the modules of :mod:`benchmarks.programs`, run with ``python -m`` from the
repository root.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import tempfile
import time

from .harness import PYTHON, ROOT

#: A generation slower than this is stopped and reported as such (target: 120 s).
GENERATE_TIMEOUT_S = 180.0


def run_program(name, args=(), env=None, timeout=900):
    """Run ``benchmarks.programs.<name>`` in a fresh interpreter; (wall s, its JSON line)."""
    full_env = dict(os.environ, **(env or {}))
    t0 = time.perf_counter()
    res = subprocess.run(
        [PYTHON, "-m", f"benchmarks.programs.{name}", *map(str, args)],
        cwd=ROOT,
        env=full_env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        err = res.stderr.strip()
        raise RuntimeError(err.splitlines()[-1] if err else f"exit status {res.returncode}")
    return wall, json.loads(res.stdout.strip().splitlines()[-1])


def measure_cold_start(quick, log):
    """Start-up with a warm and (unless ``quick``) an empty Numba cache, medians over runs."""
    out = {}
    try:
        run_program("cold_start")  # the default cache is warm from here on
        warm = [run_program("cold_start") for _ in range(3 if quick else 5)]
        out["warm"] = _summarize_start(warm)
        log(f"  warm cache: import + first call {out['warm']['import_and_first_call_s']:.2f} s")
    except Exception as exc:
        out["warm_error"] = str(exc)
        log(f"  warm cache: error {exc}")
    if quick:
        return out
    cold = []
    try:
        for _ in range(2):
            with tempfile.TemporaryDirectory(prefix="pkmflex-numba-cache-") as cache:
                cold.append(run_program("cold_start", env={"NUMBA_CACHE_DIR": cache}))
            if cold[-1][1]["import_and_first_call_s"] > 40.0:
                break  # one is enough when it is that slow
        out["cold"] = _summarize_start(cold)
        log(f"  cold cache: import + first call {out['cold']['import_and_first_call_s']:.1f} s")
    except Exception as exc:
        out["cold_error"] = str(exc)
        log(f"  cold cache: error {exc}")
    return out


def _summarize_start(runs):
    keys = ("import_s", "first_kernel_call_s", "import_and_first_call_s")
    s = {k: statistics.median(r[k] for _, r in runs) for k in keys}
    s["wall_s"] = statistics.median(w for w, _ in runs)
    api = [r["first_api_call_s"] for _, r in runs]
    s["first_api_call_s"] = (
        statistics.median(api)
        if all(isinstance(a, float) for a in api)
        else next(a for a in api if not isinstance(a, float))
    )
    s["runs"] = len(runs)
    return s


def measure_generate(module, log):
    """Wall time of ``python -m <module> <tmpdir>`` (``PYTHONHASHSEED=0``), median of up to 3."""
    times = []
    try:
        for _ in range(3):
            with tempfile.TemporaryDirectory(prefix="pkmflex-gen-") as out:
                t0 = time.perf_counter()
                try:
                    res = subprocess.run(
                        [PYTHON, "-m", module, out],
                        cwd=ROOT,
                        capture_output=True,
                        text=True,
                        env=dict(os.environ, PYTHONHASHSEED="0"),
                        timeout=GENERATE_TIMEOUT_S,
                    )
                except subprocess.TimeoutExpired:
                    log(f"  python -m {module}: stopped after {GENERATE_TIMEOUT_S:.0f} s")
                    return {"timeout_s": GENERATE_TIMEOUT_S}
                times.append(time.perf_counter() - t0)
                if res.returncode != 0:
                    raise RuntimeError(res.stderr.strip().splitlines()[-1])
            if times[-1] > 15.0:
                break  # one run is enough when it is slow
    except Exception as exc:
        log(f"  python -m {module}: error {exc}")
        return {"error": str(exc)}
    log(f"  python -m {module}: {statistics.median(times):.1f} s")
    return {"s": statistics.median(times), "runs": len(times)}


def measure_memory(sizes, log):
    """Peak RSS of one ``actuator_forces`` call beyond its inputs and outputs, per batch size."""
    out = {}
    for n in sizes:
        try:
            _, r = run_program("peak_memory", [n])
            r["extra_bytes"] = max(0, r["peak"] - r["rss_before"] - r["output_bytes"])
            out[n] = r
            log(
                f"  memory N={n:.0e}: {r['extra_bytes'] / 2**20:.0f} MiB beyond inputs and "
                f"outputs{'' if r['peak_reset'] else ' (peak not resettable: upper bound)'}"
            )
        except Exception as exc:
            out[n] = {"error": str(exc)}
            log(f"  memory N={n:.0e}: error {exc}")
    return out
