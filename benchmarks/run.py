"""The benchmark suite (``make bench``): pkmflex's full chain against two baselines.

In one run and on the same random valid states it measures, in nanoseconds per sample (median of
repeated timings after a warm-up, the variants interleaved round by round so that machine noise
hits them alike):

- ``pkmflex.kernels.full_chain`` called directly on structure-of-arrays batches, on 1 and 2
  threads, N = 1e3, 1e5, 1e6;
- the high-level API ``Manipulator.actuator_forces`` (validation and layout conversion
  included), N = 1e5, 1e6;
- the single-pass-CSE Numba baseline (1 thread, N = 1e5, 1e6) and the vectorized
  ``sympy.lambdify`` baseline (N = 1e5), both built from the derivation by
  :mod:`baselines` for the same chain;

and, in fresh subprocesses, the cold start (``import pkmflex`` and a first full-chain call, with
a warm and with a cold Numba cache), the time of ``python -m derive`` (``make generate``) and
the peak memory of a 1e7-sample ``actuator_forces`` call beyond its outputs. It checks that
pkmflex agrees with the single-pass baseline, reports the operation counts after CSE and what
the compiler made of the hot loop, prints the tables and writes them to
``benchmarks/RESULTS.md``.

Usage: ``python benchmarks/run.py [--quick] [--rounds R] [--no-write]``.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for _p in (str(HERE), str(ROOT)):
    if _p not in sys.path:
        sys.path.insert(0, _p)

import baselines  # noqa: E402  (benchmarks/baselines.py)

RESULTS = HERE / "RESULTS.md"
PYTHON = sys.executable

#: Targets of the performance issue, for context in the report.
TARGETS = {
    "ns_1t_1e6": 60.0,          # ns per sample, one thread, N = 1e6
    "speedup_2t": 1.8,          # two threads over one, N = 1e6
    "warm_start_s": 1.5,        # import + first call, warm Numba cache
    "cold_start_s": 60.0,       # import + first call, cold Numba cache
    "generate_s": 120.0,        # make generate
    "accuracy": 1e-12,          # relative to the unoptimized derivation
}


# ---------------------------------------------------------------------------------------------
# inputs
def random_states(n: int, seed: int = 2024):
    """Random valid states, structure of arrays (3, n) each: p, pdot, pddot, f_ext.

    x in [-0.4, 0.4] m, y in [0.2, 0.8] m, alpha in [-0.5, 0.5] rad; rates ~ N(0, 1) (m/s,
    rad/s), accelerations ~ N(0, 8) (m/s^2, rad/s^2); external forces uniform in +-2000 N and
    moment in +-200 N m.
    """
    rng = np.random.default_rng(seed)
    p = np.empty((3, n))
    p[0] = rng.uniform(-0.4, 0.4, n)
    p[1] = rng.uniform(0.2, 0.8, n)
    p[2] = rng.uniform(-0.5, 0.5, n)
    pd = rng.normal(0.0, 1.0, (3, n))
    pdd = rng.normal(0.0, 8.0, (3, n))
    f = np.empty((3, n))
    f[0] = rng.uniform(-2000.0, 2000.0, n)
    f[1] = rng.uniform(-2000.0, 2000.0, n)
    f[2] = rng.uniform(-200.0, 200.0, n)
    return p, pd, pdd, f


# ---------------------------------------------------------------------------------------------
# timing
class Case:
    """One timed variant: ``fn()`` processes ``n`` samples with ``threads`` Numba threads."""

    def __init__(self, variant, threads, n, fn, note=""):
        self.variant, self.threads, self.n, self.fn, self.note = variant, threads, n, fn, note
        self.loops = 1
        self.samples = []           # ns per sample, one per round
        self.first_call_s = None
        self.error = None

    def _set_threads(self):
        import numba
        numba.set_num_threads(self.threads)

    def warm_up(self, min_time):
        """First call (compilation or cache load), then size the inner loop to ``min_time``."""
        try:
            self._set_threads()
            t0 = time.perf_counter()
            self.fn()
            self.first_call_s = time.perf_counter() - t0
            t0 = time.perf_counter()
            self.fn()
            once = time.perf_counter() - t0
            self.loops = max(1, int(min_time / max(once, 1e-9)))
        except Exception as exc:            # the API is being reworked concurrently: report it
            self.error = f"{type(exc).__name__}: {exc}"

    def run_once(self):
        if self.error:
            return
        self._set_threads()
        t0 = time.perf_counter()
        for _ in range(self.loops):
            self.fn()
        dt = time.perf_counter() - t0
        self.samples.append(dt / self.loops / self.n * 1e9)

    @property
    def median(self):
        return statistics.median(self.samples) if self.samples else float("nan")


def time_cases(cases, rounds, min_time, log):
    for c in cases:
        c.warm_up(min_time)
        state = f"error: {c.error}" if c.error else f"first call {c.first_call_s:.2f} s, {c.loops} call(s) per round"
        log(f"  warm-up {c.variant} [{c.threads} thr, N={c.n:.0e}]: {state}")
    for r in range(rounds):
        order = cases if r % 2 == 0 else cases[::-1]
        for c in order:
            c.run_once()
    import numba
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)


# ---------------------------------------------------------------------------------------------
# subprocess measurements
COLD_START = r"""
import json, time
t0 = time.perf_counter()
import numpy as np
import pkmflex
from pkmflex import kernels
t1 = time.perf_counter()
robot = pkmflex.Manipulator.paper_case("two")
n = 1000
p = np.empty((3, n)); p[0] = 0.1; p[1] = 0.5; p[2] = 0.1
z = np.zeros((3, n))
out = (np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))
kernels.full_chain(p, z, z, z, robot.theta, robot.active, *out)
t2 = time.perf_counter()
try:
    robot.actuator_forces(p.T.copy(), z.T.copy(), z.T.copy())
    api = time.perf_counter() - t2
except Exception as exc:
    api = repr(exc)
print(json.dumps({"import_s": t1 - t0, "first_kernel_call_s": t2 - t1,
                  "import_and_first_call_s": t2 - t0, "first_api_call_s": api}))
"""

PEAK_MEMORY = r"""
import json, resource, sys, time
import numpy as np
import pkmflex
n = int(sys.argv[1])
robot = pkmflex.Manipulator.paper_case("two")
small = np.array([[0.1, 0.5, 0.1]] * 8)
robot.actuator_forces(small, small * 0, small * 0)       # compile / load before measuring
rng = np.random.default_rng(1)
def fill(lo, hi):
    a = np.empty((n, 3))
    rng.random(out=a)                                     # in place: no temporaries
    a *= np.subtract(hi, lo)
    a += lo
    return a
p = fill([-0.4, 0.2, -0.5], [0.4, 0.8, 0.5])
pd = fill([-1.0] * 3, [1.0] * 3)
pdd = fill([-8.0] * 3, [8.0] * 3)
f = fill([-2000.0, -2000.0, -200.0], [2000.0, 2000.0, 200.0])
def rss():
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * resource.getpagesize()
def peak_rss():
    try:                                                  # VmHWM, resettable on Linux
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
try:                                                      # reset the peak to the current RSS
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")
    reset = True
except OSError:
    reset = False
before = rss()
peak_before = peak_rss()
t0 = time.perf_counter()
tau = robot.actuator_forces(p, pd, pdd, f)
dt = time.perf_counter() - t0
peak = peak_rss()
print(json.dumps({"n": n, "rss_before": before, "peak_before": peak_before, "peak": peak,
                  "peak_reset": reset, "inputs_bytes": p.nbytes * 4, "output_bytes": tau.nbytes,
                  "call_s": dt}))
"""


def run_python(code, args=(), env=None, timeout=900):
    """Run ``code`` in a fresh interpreter from the repository root; (wall s, parsed JSON)."""
    full_env = dict(os.environ, **(env or {}))
    t0 = time.perf_counter()
    res = subprocess.run([PYTHON, "-c", code, *map(str, args)], cwd=ROOT, env=full_env,
                         capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise RuntimeError(res.stderr.strip().splitlines()[-1] if res.stderr.strip() else
                           f"exit status {res.returncode}")
    return wall, json.loads(res.stdout.strip().splitlines()[-1])


def measure_cold_start(quick, log):
    """Warm-cache and cold-cache start-up, medians over fresh subprocesses."""
    out = {}
    try:
        run_python(COLD_START)                       # make sure the default cache is warm
        warm = [run_python(COLD_START) for _ in range(3 if quick else 5)]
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
                cold.append(run_python(COLD_START, env={"NUMBA_CACHE_DIR": cache}))
            if cold[-1][1]["import_and_first_call_s"] > 40.0:
                break                                # one is enough when it is that slow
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
    s["first_api_call_s"] = statistics.median(api) if all(isinstance(a, float) for a in api) else api[0]
    s["runs"] = len(runs)
    return s


#: A ``make generate`` slower than this is stopped and reported as such (target: 120 s).
GENERATE_TIMEOUT_S = 180.0


def measure_generate(module, log):
    """Wall time of ``python -m <module> <tmpdir>``: ``derive`` is what ``make generate`` runs,
    ``derive.emit`` the kernel emitter alone."""
    times = []
    try:
        for _ in range(3):
            with tempfile.TemporaryDirectory(prefix="pkmflex-gen-") as out:
                t0 = time.perf_counter()
                try:
                    res = subprocess.run([PYTHON, "-m", module, out], cwd=ROOT, capture_output=True,
                                         text=True, env=dict(os.environ, PYTHONHASHSEED="0"),
                                         timeout=GENERATE_TIMEOUT_S)
                except subprocess.TimeoutExpired:
                    log(f"  python -m {module}: stopped after {GENERATE_TIMEOUT_S:.0f} s")
                    return {"timeout_s": GENERATE_TIMEOUT_S}
                times.append(time.perf_counter() - t0)
                if res.returncode != 0:
                    raise RuntimeError(res.stderr.strip().splitlines()[-1])
            if times[-1] > 15.0:
                break                                # one run is enough when it is slow
    except Exception as exc:
        log(f"  python -m {module}: error {exc}")
        return {"error": str(exc)}
    log(f"  python -m {module}: {statistics.median(times):.1f} s")
    return {"s": statistics.median(times), "runs": len(times)}


def measure_memory(sizes, log):
    """Peak RSS of ``actuator_forces`` beyond its inputs and outputs, per batch size."""
    out = {}
    for n in sizes:
        try:
            _, r = run_python(PEAK_MEMORY, [n])
            r["extra_bytes"] = max(0, r["peak"] - r["rss_before"] - r["output_bytes"])
            out[n] = r
            log(f"  memory N={n:.0e}: {r['extra_bytes'] / 2**20:.0f} MiB beyond inputs and outputs")
        except Exception as exc:
            out[n] = {"error": str(exc)}
            log(f"  memory N={n:.0e}: error {exc}")
    return out


# ---------------------------------------------------------------------------------------------
# accuracy and code inspection
def compare(a, b):
    """(normwise max_i |a-b| / max_i |b| over rows, elementwise max |a-b|/|b|, |b| there / row max)."""
    diff = np.abs(a - b)
    scale = np.abs(b).max(axis=1)
    normwise = float((diff.max(axis=1) / scale).max())
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(b != 0, diff / np.abs(b), np.where(diff == 0, 0.0, np.inf))
    r, i = np.unravel_index(np.argmax(rel), rel.shape)
    return normwise, float(rel[r, i]), float(abs(b[r, i]) / scale[r]), baselines.OUTPUT_NAMES[r]


_ARITH = r"(?:add|sub|mul|div|sqrt|max|min|v?fn?m(?:add|sub)\d*)"


def instruction_mix(dispatcher, args):
    """What the compiler made of ``dispatcher``'s loop: arithmetic instructions by register
    width (machine code), vector width and transcendental/power calls (LLVM IR).

    Cached code cannot be inspected, so the Python function is compiled again with the same
    options, without the cache.
    """
    import numba
    opts = {k: v for k, v in dispatcher.targetoptions.items() if k not in ("cache", "nopython")}
    fresh = numba.njit(**opts)(dispatcher.py_func)
    fresh(*args)
    asm = fresh.inspect_asm(fresh.signatures[0])
    ir = fresh.inspect_llvm(fresh.signatures[0])
    count = lambda pat: len(re.findall(pat, asm, flags=re.M))
    lanes = [int(k) for k in re.findall(r"<(\d+) x double>", ir)]
    libm = re.findall(r"call[^@\n]*@(?:llvm\.)?((?:sin|cos|tan|pow|exp|log|atan2?|asin|acos)"
                      r"(?:\.v\d+f64|\.f64)?)\(", ir)
    return {
        "vector width": max(lanes) if lanes else 1,
        "libm": ", ".join(f"{libm.count(f)} {f}" for f in sorted(set(libm))) or "none",
        "div/sqrt packed": count(r"^\s+v(?:div|sqrt)pd\s"),
        "div/sqrt scalar": count(r"^\s+v(?:div|sqrt)sd\s"),
        "zmm (8 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%zmm"),
        "ymm (4 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%ymm"),
        "xmm (2 lanes)": count(rf"^\s+v{_ARITH}pd\s+.*%xmm"),
        "scalar": count(rf"^\s+v{_ARITH}sd\s"),
        "calls": count(r"^\s+call"),
        "parallel": bool(opts.get("parallel")),
    }


# ---------------------------------------------------------------------------------------------
# report
def machine_info():
    cpu = platform.processor() or "unknown"
    flags = ""
    try:
        text = Path("/proc/cpuinfo").read_text()
        m = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
        cpu = m.group(1).strip() if m else cpu
        m = re.search(r"^flags\s*:\s*(.+)$", text, re.M)
        flags = m.group(1).split() if m else []
    except OSError:
        pass
    import numba
    import sympy
    simd = [f for f in ("avx2", "fma", "avx512f", "avx512dq", "avx512vl") if f in flags]
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, text=True,
                                capture_output=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "derive", "generated", "src"],
                               cwd=ROOT, text=True, capture_output=True).stdout.strip()
        commit += " (with uncommitted changes in derive/, generated/ or src/)" if dirty else ""
    except OSError:
        commit = "unknown"
    return {
        "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
        "cpu": cpu, "cores": os.cpu_count(), "simd": " ".join(simd) or "none reported",
        "python": platform.python_version(), "numpy": np.__version__, "numba": numba.__version__,
        "sympy": sympy.__version__, "svml": bool(getattr(numba.config, "USING_SVML", False)),
        "numba_threads": numba.config.NUMBA_NUM_THREADS, "commit": commit,
        "load_start": " ".join(f"{v:.2f}" for v in os.getloadavg()),
    }


def _fmt_ns(c):
    if c.error:
        return "error", "", ""
    lo, hi = min(c.samples), max(c.samples)
    return f"{c.median:,.1f}", f"{lo:,.1f} - {hi:,.1f}", len(c.samples)


def _met(value, target, below=True):
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "n/a"
    return "yes" if (value <= target if below else value >= target) else "**no**"


def _gen_value(g):
    if "s" in g:
        return f"{g['s']:.1f} s (median of {g['runs']})", g["s"]
    if "timeout_s" in g:
        return f"> {g['timeout_s']:.0f} s (stopped)", float("inf")
    return f"error: {g.get('error')}", None


def render(info, cases, ref, ops, base_meta, start, gen, gen_emit, mem, acc, vec, rounds, total_s):
    L = []
    add = L.append
    add("# Benchmark results")
    add("")
    add(f"Written by `make bench` (`benchmarks/run.py`) on {info['date']}; the whole run took "
        f"{total_s / 60:.1f} min. Rerun with `make bench`.")
    add("")
    add(f"- Machine: {info['cpu']}, {info['cores']} cores ({info['simd']}); "
        f"Numba thread pool {info['numba_threads']}")
    add(f"- Python {info['python']}, NumPy {info['numpy']}, Numba {info['numba']} "
        f"(SVML {'available' if info['svml'] else 'not available'}), SymPy {info['sympy']}")
    add(f"- Numba threading layer: {info['threading_layer']}")
    add(f"- pkmflex at commit {info['commit']}")
    add(f"- Load average (1, 5, 15 min) at the start: {info['load_start']}, at the end: "
        f"{info['load_end']}; on 2 cores, anything above ~0.1 besides this run means other "
        f"processes competed for the CPU and the timings (two threads most of all) are pessimistic.")
    add("- Inputs: the same random valid states for every variant (x in [-0.4, 0.4] m, "
        "y in [0.2, 0.8] m, alpha in [-0.5, 0.5] rad, random rates, accelerations and external "
        "wrench), Table 1 parameters, the paper's case \"two\" (all five actuators).")
    add("")
    add("## Full chain: ns per sample")
    add("")
    add(f"Inverse kinematics, Jacobian, Q, minimum-norm tau and d_alpha (and the condition "
        f"estimate) per sample. Median of {rounds} timed rounds after a warm-up, variants "
        f"interleaved; the last column divides by pkmflex's kernel on one thread at the same N "
        f"(> 1: slower than pkmflex).")
    add("")
    add("| variant | threads | N | ns/sample (median) | range over rounds | ratio to pkmflex kernel, 1 thread |")
    add("|---|---:|---:|---:|---:|---:|")
    for c in cases:
        med, rng, _ = _fmt_ns(c)
        r = ref.get(c.n)
        ratio = f"{c.median / r.median:.2f}x" if (r is not None and not c.error and not r.error) else ""
        label = c.variant + (f" ({c.note})" if c.note else "")
        add(f"| {label} | {c.threads} | {c.n:.0e} | {med} | {rng} | {ratio} |")
    add("")
    two = [c for c in cases if c.variant == "pkmflex kernel" and c.threads == 2]
    if two:
        parts = []
        for c in two:
            r = ref.get(c.n)
            if r and not c.error and not r.error:
                parts.append(f"N = {c.n:.0e}: {r.median / c.median:.2f}x")
        add("Speed-up of pkmflex's kernel on two threads over one: " + ", ".join(parts) + ".")
        add("")
    add("## Operation counts after CSE")
    add("")
    add("`sympy.count_ops` over the CSE replacements and the reduced expressions.")
    add("")
    add("| chain | operations | how it is built | build time |")
    add("|---|---:|---|---|")
    pk_ops, pk_s = ops
    add(f"| pkmflex emitted chain (`derive.emit.count_ops`) | {pk_ops if pk_ops is not None else 'n/a'} | "
        f"staged definitions + CSE | emitter {_gen_value(gen_emit)[0]} for all kernels |")
    b = base_meta
    build = (f"{b.get('build_total_s', float('nan')):.1f} s (expand {b['expand_s']:.1f} s, "
             f"CSE {b['cse_s']:.1f} s); cached, loaded in {b['load_s']:.1f} s this run")
    add(f"| single-pass CSE baseline (Numba) | {b['ops_after_cse']} | closed form "
        f"(`prog.expand`, {sum(b['closed_form_ops']):,} ops as trees), one `sympy.cse`, "
        f"{b['cse_replacements']} temporaries | {build} |")
    add(f"| lambdify baseline (NumPy) | {b['ops_after_cse']} | the same CSE result through "
        f"`sympy.lambdify(modules=\"numpy\")` | (same build) |")
    add("")
    add("## Start-up, generation, memory, accuracy")
    add("")
    add("| measurement | value | target | met |")
    add("|---|---|---|---|")
    nbig = max(ref) if ref else 0
    k1 = ref.get(nbig)
    v = k1.median if k1 is not None and not k1.error else None
    add(f"| pkmflex kernel, 1 thread, N = {nbig:.0e} | {v:.1f} ns/sample (best round {min(k1.samples):.1f}) | <= {TARGETS['ns_1t_1e6']:.0f} ns at N = 1e6 | "
        f"{_met(v, TARGETS['ns_1t_1e6'])} |" if v is not None else "| pkmflex kernel, 1 thread | error | | |")
    k2 = [c for c in two if c.n == nbig]
    if k2 and v is not None and not k2[0].error:
        s = v / k2[0].median
        best = min(k1.samples) / min(k2[0].samples)
        add(f"| speed-up on 2 threads, N = {nbig:.0e} | {s:.2f}x ({k2[0].median:.1f} ns/sample; "
            f"best rounds {best:.2f}x) | "
            f">= {TARGETS['speedup_2t']}x | {_met(s, TARGETS['speedup_2t'], below=False)} |")
    w = start.get("warm")
    if w:
        add(f"| cold start, warm Numba cache: `import pkmflex` + first `full_chain` call | "
            f"{w['import_and_first_call_s']:.2f} s (import {w['import_s']:.2f} s, call "
            f"{w['first_kernel_call_s']:.2f} s; whole interpreter {w['wall_s']:.2f} s; median of "
            f"{w['runs']}) | <= {TARGETS['warm_start_s']} s | {_met(w['import_and_first_call_s'], TARGETS['warm_start_s'])} |")
        api = w["first_api_call_s"]
        add(f"| then a first `actuator_forces` call, warm cache | "
            f"{f'{api:.2f} s' if isinstance(api, float) else api} | | |")
    elif "warm_error" in start:
        add(f"| cold start, warm cache | error: {start['warm_error']} | | |")
    c = start.get("cold")
    if c:
        add(f"| cold start, empty Numba cache (`NUMBA_CACHE_DIR` = new temp dir) | "
            f"{c['import_and_first_call_s']:.1f} s (first call {c['first_kernel_call_s']:.1f} s; "
            f"median of {c['runs']}) | < {TARGETS['cold_start_s']:.0f} s | "
            f"{_met(c['import_and_first_call_s'], TARGETS['cold_start_s'])} |")
        api = c["first_api_call_s"]
        add(f"| then a first `actuator_forces` call, empty cache | "
            f"{f'{api:.1f} s' if isinstance(api, float) else api} | | |")
    elif "cold_error" in start:
        add(f"| cold start, empty cache | error: {start['cold_error']} | | |")
    elif start:
        add("| cold start, empty cache | not measured (--quick) | | |")
    text, val = _gen_value(gen)
    add(f"| `make generate` (`python -m derive <tmpdir>`: emitter and paper audit) | {text} | "
        f"<= {TARGETS['generate_s']:.0f} s | {_met(val, TARGETS['generate_s'])} |")
    text, _ = _gen_value(gen_emit)
    add(f"| of which the kernel emitter alone (`python -m derive.emit <tmpdir>`) | {text} | | |")
    add(_memory_row(mem))
    if acc:
        nw, el, where, name = acc["pkmflex_vs_single_pass"]
        add(f"| accuracy: pkmflex vs single-pass baseline, N = {acc['n']:.0e}, max over outputs of "
            f"max abs difference / max abs value | {nw:.1e} (elementwise max {el:.1e}, on {name} "
            f"where |value| = {where:.1e} of its largest) | <= {TARGETS['accuracy']:.0e} | "
            f"{_met(nw, TARGETS['accuracy'])} |")
        if "lambdify_vs_single_pass" in acc:
            nw2 = acc["lambdify_vs_single_pass"][0]
            add(f"| accuracy: lambdify vs single-pass baseline (same CSE, sanity check) | {nw2:.1e} | | |")
    add("")
    if vec:
        add("## What the compiler makes of the hot loop")
        add("")
        add("Double-precision arithmetic instructions in the machine code of a fresh (uncached) "
            "compile of each kernel with its own options; packed instructions on zmm/ymm "
            "registers mean the loop is vectorized across samples.")
        add("")
        add("| kernel | vector width (doubles) | packed zmm | packed ymm | packed xmm | scalar | "
            "of which div/sqrt, packed / scalar | sin, cos, pow calls in the IR |")
        add("|---|---:|---:|---:|---:|---:|---:|---|")
        for name, m in vec.items():
            if "error" in m:
                add(f"| {name} | error: {m['error']} | | | | | | |")
            else:
                add(f"| {name} | {m['vector width']} | {m['zmm (8 lanes)']} | {m['ymm (4 lanes)']} | "
                    f"{m['xmm (2 lanes)']} | {m['scalar']} | {m['div/sqrt packed']} / "
                    f"{m['div/sqrt scalar']} | {m['libm']} |")
        add("")
        add("Scalar instructions are mostly the loop's scalar remainder, a second copy of the body. "
            "Without SVML, a vector `llvm.sin`/`llvm.cos`/`llvm.pow` is split into one libm call "
            "per lane.")
        add("")
    return "\n".join(L) + "\n"


def _memory_row(mem):
    if not mem:
        return "| peak memory of `actuator_forces` | not measured (--quick) | | |"
    ok = {n: r for n, r in mem.items() if "error" not in r}
    if not ok:
        err = next(iter(mem.values()))["error"]
        return f"| peak memory of `actuator_forces` | error: {err} | bounded | n/a |"
    big = max(ok)
    r = ok[big]
    extra = r["extra_bytes"]
    per = extra / big
    parts = [f"N = {n:.0e}: {ok[n]['extra_bytes'] / 2**20:,.0f} MiB" for n in sorted(ok)]
    small = min(ok)
    bounded = None
    if small != big:
        bounded = extra <= 3 * max(ok[small]["extra_bytes"], 16 * 2**20)
    verdict = {None: "n/a", True: "yes", False: "**no**"}[bounded]
    what = ("bounded (chunked)" if bounded else
            f"grows with N, {per:.0f} bytes/sample: the API is not chunked" if bounded is False else "")
    return (f"| peak RSS of one `actuator_forces` call beyond inputs and outputs (outputs "
            f"{r['output_bytes'] / 2**20:,.0f} MiB at N = {big:.0e}) | {'; '.join(parts)}; {what}; "
            f"call took {r['call_s']:.1f} s at N = {big:.0e} | bounded memory | {verdict} |")


# ---------------------------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="small sizes, few rounds, no cold-cache or 1e7-memory run (a smoke test)")
    ap.add_argument("--rounds", type=int, default=None, help="timed rounds per variant (>= 5)")
    ap.add_argument("--no-write", action="store_true", help="do not write benchmarks/RESULTS.md")
    args = ap.parse_args(argv)
    t_start = time.perf_counter()
    log = lambda msg: print(msg, flush=True)

    import numba
    import pkmflex
    from pkmflex import kernels

    quick = args.quick
    rounds = args.rounds or (3 if quick else 9)
    min_time = 0.02 if quick else 0.1
    sizes = (10**3, 10**4) if quick else (10**3, 10**5, 10**6)
    big = sizes[-1]
    info = machine_info()
    log(f"{info['cpu']}, {info['cores']} cores, Numba {info['numba']}, NumPy {info['numpy']}")

    log("baselines:")
    base = baselines.load(log=lambda m: log("  " + m))
    meta = base.meta
    log(f"  {'built' if base.built_now else 'loaded from cache'} ({meta['ops_after_cse']} ops after CSE) "
        f"in {meta['load_s']:.1f} s")
    ops = baselines.pkmflex_chain_ops()
    log(f"  pkmflex emitted chain: {ops[0]} ops after CSE")

    robot = pkmflex.Manipulator.paper_case("two")
    theta, active = robot.theta, robot.active
    P, PD, PDD, F = random_states(big)
    soa = {n: tuple(np.ascontiguousarray(a[:, :n]) for a in (P, PD, PDD, F)) for n in sizes}
    api_in = {n: tuple(np.ascontiguousarray(a.T) for a in soa[n]) for n in sizes if n >= 10**4}
    outs = {}

    def out_arrays(key, n):
        if key not in outs:
            outs[key] = (np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))
        return outs[key]

    def kernel_call(n, threads):
        o = out_arrays(("pkmflex", n, threads), n)
        return lambda: kernels.full_chain(*soa[n], theta, active, *o)

    def single_pass_call(n):
        o = out_arrays(("single", n), n)
        return lambda: base.single_pass(*soa[n], theta, *o)

    def lambdify_call(n):
        p, pd, pdd, f = soa[n]
        return lambda: base.lambdify(*p, *pd, *pdd, *f, *theta)

    def api_call(n):
        return lambda: robot.actuator_forces(*api_in[n])

    threads = [1, 2] if numba.config.NUMBA_NUM_THREADS >= 2 else [1]
    cases = []
    for t in threads:
        for n in sizes:
            cases.append(Case("pkmflex kernel", t, n, kernel_call(n, t)))
    api_sizes = [n for n in sizes if n >= 10**4]
    for t in threads:
        for n in api_sizes:
            cases.append(Case("pkmflex `actuator_forces` API", t, n, api_call(n),
                              "validation, layout conversion"))
    for n in sizes[1:]:
        cases.append(Case("single-pass CSE baseline (Numba)", 1, n, single_pass_call(n)))
    lam_n = sizes[1]
    cases.append(Case("lambdify baseline (NumPy)", 1, lam_n, lambdify_call(lam_n)))

    log(f"timing ({rounds} rounds):")
    time_cases(cases, rounds, min_time, log)
    try:
        info["threading_layer"] = numba.threading_layer()
    except ValueError:
        info["threading_layer"] = "unknown"
    ref = {c.n: c for c in cases if c.variant == "pkmflex kernel" and c.threads == 1}
    for c in cases:
        med, rng, _ = _fmt_ns(c)
        r = ref.get(c.n)
        ratio = f"  ({c.median / r.median:.2f}x pkmflex 1 thread)" if r and not c.error and not r.error else ""
        log(f"  {c.variant:34s} {c.threads} thr  N={c.n:.0e}: {med:>10s} ns/sample{ratio}")

    log("accuracy:")
    acc = {}
    try:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
        kernel_call(big, 2)()
        base.single_pass(*soa[big], theta, *out_arrays(("single", big), big))
        a = np.vstack(out_arrays(("pkmflex", big, 2), big))
        b = np.vstack(out_arrays(("single", big), big))
        acc = {"n": big, "pkmflex_vs_single_pass": compare(a, b)}
        lam = baselines.run_lambdify(base.lambdify, *soa[lam_n], theta)
        acc["lambdify_vs_single_pass"] = compare(lam, b[:, :lam_n])
        log(f"  pkmflex vs single pass: normwise {acc['pkmflex_vs_single_pass'][0]:.2e}, "
            f"elementwise {acc['pkmflex_vs_single_pass'][1]:.2e}")
    except Exception as exc:
        log(f"  error: {exc!r}")

    log("hot-loop instructions:")
    vec = {}
    n = 64
    small = tuple(np.ascontiguousarray(a[:, :n]) for a in (P, PD, PDD, F))
    so = (np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))
    for name, disp, extra in (("pkmflex full_chain", kernels.full_chain, (theta, active)),
                              ("single-pass CSE baseline", base.single_pass, (theta,))):
        try:
            vec[name] = instruction_mix(disp, small + extra + so)
            log(f"  {name}: {vec[name]}")
        except Exception as exc:
            vec[name] = {"error": f"{type(exc).__name__}: {exc}"}
            log(f"  {name}: error {exc!r}")

    log("start-up (fresh interpreters):")
    start = measure_cold_start(quick, log)
    gen = measure_generate("derive", log)
    gen_emit = measure_generate("derive.emit", log)
    log("memory (fresh interpreters):")
    mem = {} if quick else measure_memory((10**6, 10**7), log)

    total = time.perf_counter() - t_start
    info["load_end"] = " ".join(f"{v:.2f}" for v in os.getloadavg())
    text = render(info, cases, ref, ops, meta, start, gen, gen_emit, mem, acc, vec, rounds, total)
    print()
    print(text)
    if not args.no_write:
        RESULTS.write_text(text)
        print(f"wrote {RESULTS.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
