"""Timing harness: the inputs, timed cases in interleaved rounds, threads, the machine.

Every timed variant is a :class:`Case`; :func:`time_cases` warms them all up, then times them
round by round, alternating the order, so that noise from other processes hits them alike.
"""

from __future__ import annotations

import datetime
import os
import platform
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PYTHON = sys.executable

#: The box and spread of the random states (``pkmflex.random_states`` keywords).
STATE_BOX = {"x": (-0.4, 0.4), "y": (0.2, 0.8), "alpha": (-0.5, 0.5), "pddot_scale": 8.0}
#: Half-widths of the uniform external wrench (Fx, Fy in N; Mz in N m).
WRENCH_HALF_WIDTH = (2000.0, 2000.0, 200.0)


def random_inputs(n: int, robot, seed: int = 2024):
    """``(p, pdot, pddot, f_ext)``, each ``(n, 3)``: states valid for ``robot`` and a wrench.

    The states come from :func:`pkmflex.random_states` in :data:`STATE_BOX`; the external
    wrench is uniform within :data:`WRENCH_HALF_WIDTH`, from the same generator.
    """
    import pkmflex

    rng = np.random.default_rng(seed)
    p, pd, pdd = pkmflex.random_states(n, rng, robot=robot, **STATE_BOX)
    f = rng.uniform(-1.0, 1.0, (n, 3)) * np.array(WRENCH_HALF_WIDTH)
    return p, pd, pdd, f


def structure_of_arrays(arrays):
    """The kernels' layout: each ``(n, 3)`` array as a C-contiguous ``(3, n)`` one."""
    return tuple(np.ascontiguousarray(a.T) for a in arrays)


def set_threads(n=None):
    """Numba's thread count for the following calls; ``None``: the whole pool."""
    import numba

    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS if n is None else n)


def thread_counts():
    """The thread counts to time: 1 and, if the pool has them, 2."""
    import numba

    return [1, 2] if numba.config.NUMBA_NUM_THREADS >= 2 else [1]


def load_average() -> str:
    """The 1, 5 and 15 minute load averages."""
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


class Case:
    """One timed variant: ``fn()`` processes ``n`` samples with ``threads`` Numba threads.

    ``key`` names the variant for the report's arithmetic, ``variant`` and ``note`` for people.
    """

    def __init__(self, key, variant, threads, n, fn, note=""):
        self.key, self.variant, self.note = key, variant, note
        self.threads, self.n, self.fn = threads, n, fn
        self.loops = 1
        self.samples = []  # ns per sample, one per round
        self.first_call_s = None
        self.error = None

    def warm_up(self, min_time):
        """First call (compilation or cache load), then size the inner loop to ``min_time``.

        An exception is kept in ``error`` and the case is reported as failed, not timed.
        """
        try:
            set_threads(self.threads)
            t0 = time.perf_counter()
            self.fn()
            self.first_call_s = time.perf_counter() - t0
            t0 = time.perf_counter()
            self.fn()
            once = time.perf_counter() - t0
            self.loops = max(1, int(min_time / max(once, 1e-9)))
        except Exception as exc:
            self.error = f"{type(exc).__name__}: {exc}"

    def run_once(self):
        if self.error:
            return
        set_threads(self.threads)
        t0 = time.perf_counter()
        for _ in range(self.loops):
            self.fn()
        dt = time.perf_counter() - t0
        self.samples.append(dt / self.loops / self.n * 1e9)

    @property
    def ok(self):
        return self.error is None and bool(self.samples)

    @property
    def median(self):
        return statistics.median(self.samples) if self.samples else float("nan")

    @property
    def best(self):
        return min(self.samples) if self.samples else float("nan")


def time_cases(cases, rounds, min_time, log):
    """Warm up every case, then time ``rounds`` rounds of all of them, alternating the order."""
    for c in cases:
        c.warm_up(min_time)
        state = (
            f"error: {c.error}"
            if c.error
            else f"first call {c.first_call_s:.2f} s, {c.loops} call(s) per round"
        )
        log(f"  warm-up {c.variant} [{c.threads} thr, N={c.n:.0e}]: {state}")
    for r in range(rounds):
        for c in cases if r % 2 == 0 else cases[::-1]:
            c.run_once()
    set_threads(None)


def machine_info():
    """CPU, SIMD flags, versions, Numba's pool, the commit and the load average now."""
    import numba
    import sympy

    cpu = platform.processor() or "unknown"
    flags = []
    try:
        text = Path("/proc/cpuinfo").read_text()
        m = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
        cpu = m.group(1).strip() if m else cpu
        m = re.search(r"^flags\s*:\s*(.+)$", text, re.M)
        flags = m.group(1).split() if m else []
    except OSError:
        pass
    simd = [f for f in ("avx2", "fma", "avx512f", "avx512dq", "avx512vl") if f in flags]
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, text=True, capture_output=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--", "derive", "generated", "src"],
            cwd=ROOT,
            text=True,
            capture_output=True,
        ).stdout.strip()
        if dirty:
            commit += " (with uncommitted changes in derive/, generated/ or src/)"
    except OSError:
        commit = "unknown"
    return {
        "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
        "cpu": cpu,
        "cores": os.cpu_count(),
        "simd": " ".join(simd) or "none reported",
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "sympy": sympy.__version__,
        "svml": bool(getattr(numba.config, "USING_SVML", False)),
        "numba_threads": numba.config.NUMBA_NUM_THREADS,
        "commit": commit,
        "load_start": load_average(),
    }


def threading_layer():
    """Numba's threading layer once a parallel kernel has run, else ``"unknown"``."""
    import numba

    try:
        return numba.threading_layer()
    except ValueError:
        return "unknown"
