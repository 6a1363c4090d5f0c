"""The report: console lines and the Markdown of ``benchmarks/RESULTS.md``."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Targets of the performance issue, for context in the report.
TARGETS = {
    "ns_1t_1e6": 60.0,  # ns per sample, one thread, N = 1e6
    "speedup_2t": 1.8,  # two threads over one, N = 1e6
    "warm_start_s": 1.5,  # import + first call, warm Numba cache
    "cold_start_s": 60.0,  # import + first call, cold Numba cache
    "generate_s": 120.0,  # make generate
    "accuracy": 1e-12,  # relative to the unoptimized derivation
    "api_ratio": 1.25,  # actuator_forces over the bare kernel, N = 1e6
    "dist_ratio": 3.0,  # min-deformation, min-max-force over the min-norm kernel, N = 1e6
    "payload_ms": 50.0,  # max_payload(distribution="optimal"), paper path
}

#: Keys of the timed variants (``Case.key``).
KERNEL, API, SINGLE_PASS, SINGLE_PASS_LIBM, LAMBDIFY = (
    "kernel",
    "api",
    "single_pass",
    "single_pass_libm",
    "lambdify",
)


@dataclass
class Report:
    """Everything one run measured; see :func:`markdown`."""

    info: dict
    cases: list
    rounds: int
    total_s: float = 0.0
    ops: tuple = (None, None)  # (pkmflex chain ops after CSE, seconds to count)
    baseline: dict = field(default_factory=dict)
    emitter_module: str = ""
    start: dict = field(default_factory=dict)
    gen: dict = field(default_factory=dict)
    gen_emit: dict = field(default_factory=dict)
    mem: dict = field(default_factory=dict)
    acc: dict = field(default_factory=dict)
    vec: dict = field(default_factory=dict)
    more: list = field(default_factory=list)  # bandwidth, API and distribution cases
    traffic: dict = field(default_factory=dict)  # bytes per sample, see :func:`_memory`

    def reference(self):
        """pkmflex's kernel on one thread, by N: what the ratios divide by."""
        return {c.n: c for c in self.cases if c.key == KERNEL and c.threads == 1}

    def find(self, key, n, threads=1):
        for c in self.cases:
            if c.key == key and c.n == n and c.threads == threads and c.ok:
                return c
        return None


def fmt_ns(c):
    """(median, range over rounds) of a case in ns per sample, as text."""
    if c.error:
        return "error", ""
    return f"{c.median:,.1f}", f"{c.best:,.1f} - {max(c.samples):,.1f}"


def _ratio(c, ref):
    r = ref.get(c.n)
    return c.median / r.median if (r is not None and c.ok and r.ok) else None


def case_lines(report):
    """One console line per timed case."""
    ref = report.reference()
    for c in report.cases:
        med, _ = fmt_ns(c)
        ratio = _ratio(c, ref)
        tail = f"  ({ratio:.2f}x pkmflex 1 thread)" if ratio is not None else ""
        yield f"  {c.variant:44s} {c.threads} thr  N={c.n:.0e}: {med:>10s} ns/sample{tail}"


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


def _seconds(v, digits):
    return f"{v:.{digits}f} s" if isinstance(v, float) else str(v)


#: The heading of the dated diary at the end of ``RESULTS.md``: written by hand, not by a run,
#: and carried over by :func:`keep_earlier_runs` when ``make bench`` rewrites the file.
EARLIER_RUNS = "## Earlier runs"


def earlier_runs(text):
    """The section ``## Earlier runs`` of a ``RESULTS.md`` text, from its heading to the next
    ``## `` heading or the end (its sub-headings are ``###``); "" if it has none."""
    lines, inside = [], False
    for line in text.splitlines(keepends=True):
        if line.rstrip() == EARLIER_RUNS:
            inside = True
        elif inside and line.startswith("## "):
            break
        if inside:
            lines.append(line)
    return "".join(lines).rstrip() + "\n" if lines else ""


def keep_earlier_runs(new, old):
    """``new`` (a run's :func:`markdown`) followed by the section ``## Earlier runs`` of ``old``
    (the file it replaces), so that a bench run does not erase the diary."""
    section = earlier_runs(old)
    if not section or earlier_runs(new):
        return new
    return new.rstrip("\n") + "\n\n" + section


def markdown(r: Report) -> str:
    """``RESULTS.md`` but its section ``## Earlier runs`` (see :func:`keep_earlier_runs`)."""
    info = r.info
    L = ["# Benchmark results", ""]
    add = L.append
    add(
        f"Written by `make bench` (`python -m benchmarks.run`) on {info['date']}; the whole run "
        f"took {r.total_s / 60:.1f} min."
    )
    add("")
    add(
        f"- Machine: {info['cpu']}, {info['cores']} cores ({info['simd']}); "
        f"Numba thread pool {info['numba_threads']}"
    )
    add(
        f"- Python {info['python']}, NumPy {info['numpy']}, Numba {info['numba']} "
        f"(SVML {'available' if info['svml'] else 'not available'}), SymPy {info['sympy']}"
    )
    add(f"- Numba threading layer: {info.get('threading_layer', 'unknown')}")
    add(f"- pkmflex at commit {info['commit']}")
    add(
        f"- Load average (1, 5, 15 min) at the start: {info['load_start']}, at the end: "
        f"{info.get('load_end', '?')}; on 2 cores, anything above ~0.1 besides this run means "
        f"other processes competed for the CPU and the timings (two threads most of all) are "
        f"pessimistic."
    )
    add(
        "- Inputs: the same random valid states for every variant (`pkmflex.random_states` with "
        "x in [-0.4, 0.4] m, y in [0.2, 0.8] m, alpha in [-0.5, 0.5] rad, rates ~ N(0, 1), "
        "accelerations ~ N(0, 8); external wrench uniform in +-2000 N, +-200 N m), Table 1 "
        'parameters, the paper\'s case "two" (all five actuators).'
    )
    add("")
    L += _timings(r)
    L += _memory(r)
    L += _api(r)
    L += _ops(r)
    L += _checks(r)
    L += _hot_loop(r)
    return "\n".join(L) + "\n"


def _timings(r):
    ref = r.reference()
    L = ["## Full chain: ns per sample", ""]
    L.append(
        f"Inverse kinematics, Jacobian, Q, minimum-norm tau and d_alpha (and the condition "
        f"estimate) per sample. Median of {r.rounds} timed rounds after a warm-up, variants "
        f"interleaved; the last column divides by pkmflex's kernel on one thread at the "
        f"same N (> 1: slower than pkmflex)."
    )
    L.append("")
    L.append(
        "| variant | threads | N | ns/sample (median) | range over rounds "
        "| ratio to pkmflex kernel, 1 thread |"
    )
    L.append("|---|---:|---:|---:|---:|---:|")
    for c in r.cases:
        med, rng = fmt_ns(c)
        ratio = _ratio(c, ref)
        label = c.variant + (f" ({c.note})" if c.note else "")
        L.append(
            f"| {label} | {c.threads} | {c.n:.0e} | {med} | {rng} | "
            f"{f'{ratio:.2f}x' if ratio is not None else ''} |"
        )
    L.append("")
    parts = []
    for c in r.cases:
        if c.key == KERNEL and c.threads == 2 and c.ok and c.n in ref and ref[c.n].ok:
            parts.append(f"N = {c.n:.0e}: {ref[c.n].median / c.median:.2f}x")
    if parts:
        L += ["Speed-up of pkmflex's kernel on two threads over one: " + ", ".join(parts) + ".", ""]
    n = max(ref) if ref else None
    k, sp1, lib = (r.find(key, n) for key in (KERNEL, SINGLE_PASS, SINGLE_PASS_LIBM))
    if k and sp1 and lib:
        L.append(
            f"What each step buys, at N = {n:.0e} on one thread. The single-pass baseline is "
            f"printed by the project's `KernelPrinter` (integer powers as products, `math.sqrt`, "
            f"the branch-free polynomial sin and cos) into the same `prange` loop as pkmflex's "
            f"kernel, so pkmflex against it isolates the staging (named intermediate quantities "
            f"instead of one CSE pass over the closed form): {sp1.median:.1f} / "
            f"{k.median:.1f} = {sp1.median / k.median:.2f}x. The same single-pass code with "
            f"libm `math.sin`/`math.cos` isolates the polynomials: {lib.median:.1f} / "
            f"{sp1.median:.1f} = {lib.median / sp1.median:.2f}x. Both baselines have the "
            f"activity weights w = 1 folded in as constants; pkmflex reads w at run time."
        )
        L.append("")
    return L


def _ops(r):
    b = r.baseline
    pk_ops, _ = r.ops
    L = [
        "## Operation counts after CSE",
        "",
        "`sympy.count_ops` over the CSE replacements and the reduced expressions.",
        "",
        "| chain | operations | how it is built | build time |",
        "|---|---:|---|---|",
    ]
    L.append(
        f"| pkmflex emitted chain | {pk_ops if pk_ops is not None else 'n/a'} | staged "
        f"definitions + CSE | emitter {_gen_value(r.gen_emit)[0]} for all kernels |"
    )
    if b:
        build = (
            f"{b.get('build_total_s', float('nan')):.1f} s (expand {b['expand_s']:.1f} s, "
            f"CSE {b['cse_s']:.1f} s); cached, loaded in {b['load_s']:.1f} s this run"
        )
        L.append(
            f"| single-pass CSE baselines (Numba; polynomial and libm sin/cos) | "
            f"{b['ops_after_cse']} | closed form (`Program.expand`, "
            f"{sum(b['closed_form_ops']):,} ops as trees), one `sympy.cse`, "
            f"{b['cse_replacements']} temporaries | {build} |"
        )
        L.append(
            f"| lambdify baseline (NumPy) | {b['ops_after_cse']} | the same CSE result "
            f'through `sympy.lambdify(modules="numpy")` | (same build) |'
        )
    L.append("")
    return L


def _checks(r):
    ref = r.reference()
    T = TARGETS
    L = [
        "## Start-up, generation, memory, accuracy",
        "",
        "| measurement | value | target | met |",
        "|---|---|---|---|",
    ]
    nbig = max(ref) if ref else 0
    k1 = ref.get(nbig)
    v = k1.median if k1 is not None and k1.ok else None
    if v is not None:
        L.append(
            f"| pkmflex kernel, 1 thread, N = {nbig:.0e} | {v:.1f} ns/sample (best round "
            f"{k1.best:.1f}) | <= {T['ns_1t_1e6']:.0f} ns at N = 1e6 | "
            f"{_met(v, T['ns_1t_1e6'])} |"
        )
    else:
        L.append("| pkmflex kernel, 1 thread | error | | |")
    k2 = r.find(KERNEL, nbig, threads=2)
    if k2 and v is not None:
        s = v / k2.median
        L.append(
            f"| speed-up on 2 threads, N = {nbig:.0e}: median 1-thread round over median "
            f"2-thread round | {s:.2f}x ({k2.median:.1f} ns/sample; median of the per-round "
            f"ratios {paired_speedup(k1, k2):.2f}x, best rounds {k1.best / k2.best:.2f}x"
            f"{_cores_note(r)}) | >= {T['speedup_2t']}x | {_met(s, T['speedup_2t'], below=False)} |"
        )
    L += _start_rows(r.start)
    text, val = _gen_value(r.gen)
    L.append(
        f"| `make generate` (`python -m derive <tmpdir>`: emitter and paper audit) | "
        f"{text} | <= {T['generate_s']:.0f} s | {_met(val, T['generate_s'])} |"
    )
    text, _ = _gen_value(r.gen_emit)
    L.append(
        f"| of which the kernel emitter alone (`python -m {r.emitter_module} <tmpdir>`) | "
        f"{text} | | |"
    )
    L.append(_memory_row(r.mem))
    acc = r.acc
    if acc:
        nw, el, where, name = acc["pkmflex_vs_single_pass"]
        L.append(
            f"| accuracy: pkmflex vs single-pass baseline, N = {acc['n']:.0e}, max over "
            f"outputs of max abs difference / max abs value | {nw:.1e} (elementwise max "
            f"{el:.1e}, on {name} where abs value = {where:.1e} of its largest) | "
            f"<= {T['accuracy']:.0e} | {_met(nw, T['accuracy'])} |"
        )
        for key, what in (
            ("libm_vs_single_pass", "single-pass with libm sin/cos"),
            ("lambdify_vs_single_pass", "lambdify"),
        ):
            if key in acc:
                L.append(
                    f"| accuracy: {what} vs single-pass baseline (same CSE, sanity check) "
                    f"| {acc[key][0]:.1e} | | |"
                )
    L.append("")
    return L


def _start_rows(start):
    T = TARGETS
    L = []
    w = start.get("warm")
    if w:
        L.append(
            f"| cold start, warm Numba cache: `import pkmflex` + first `full_chain` call | "
            f"{w['import_and_first_call_s']:.2f} s (import {w['import_s']:.2f} s, call "
            f"{w['first_kernel_call_s']:.2f} s; whole interpreter {w['wall_s']:.2f} s; "
            f"median of {w['runs']}) | <= {T['warm_start_s']} s | "
            f"{_met(w['import_and_first_call_s'], T['warm_start_s'])} |"
        )
        L.append(
            f"| then a first `actuator_forces` call, warm cache | "
            f"{_seconds(w['first_api_call_s'], 2)} | | |"
        )
    elif "warm_error" in start:
        L.append(f"| cold start, warm cache | error: {start['warm_error']} | | |")
    c = start.get("cold")
    if c:
        L.append(
            f"| cold start, empty Numba cache (`NUMBA_CACHE_DIR` = new temp dir) | "
            f"{c['import_and_first_call_s']:.1f} s (first call "
            f"{c['first_kernel_call_s']:.1f} s; median of {c['runs']}) | "
            f"< {T['cold_start_s']:.0f} s | "
            f"{_met(c['import_and_first_call_s'], T['cold_start_s'])} |"
        )
        L.append(
            f"| then a first `actuator_forces` call, empty cache | "
            f"{_seconds(c['first_api_call_s'], 1)} | | |"
        )
    elif "cold_error" in start:
        L.append(f"| cold start, empty cache | error: {start['cold_error']} | | |")
    elif start:
        L.append("| cold start, empty cache | not measured (--quick) | | |")
    return L


def _memory_row(mem):
    what = "peak RSS of one `actuator_forces` call beyond inputs and outputs"
    if not mem:
        return f"| {what} | not measured (--quick) | | |"
    ok = {n: m for n, m in mem.items() if "error" not in m}
    if not ok:
        return f"| {what} | error: {next(iter(mem.values()))['error']} | bounded | n/a |"
    big, small = max(ok), min(ok)
    r = ok[big]
    extra = r["extra_bytes"]
    parts = [f"N = {n:.0e}: {ok[n]['extra_bytes'] / 2**20:,.0f} MiB" for n in sorted(ok)]
    bounded = None
    if small != big:
        bounded = extra <= 3 * max(ok[small]["extra_bytes"], 16 * 2**20)
    verdict = {None: "n/a", True: "yes", False: "**no**"}[bounded]
    how = {
        None: "",
        True: "bounded (chunked)",
        False: f"grows with N, {extra / big:.0f} bytes/sample",
    }[bounded]
    if not all(m["peak_reset"] for m in ok.values()):
        how += "; peak not resettable, so an upper bound"
    return (
        f"| {what} (outputs {r['output_bytes'] / 2**20:,.0f} MiB at N = {big:.0e}) | "
        f"{'; '.join(parts)}; {how}; call took {r['call_s']:.1f} s at N = {big:.0e} | "
        f"bounded memory | {verdict} |"
    )


def _hot_loop(r):
    if not r.vec:
        return []
    L = [
        "## What the compiler makes of the hot loop",
        "",
        "Double-precision arithmetic instructions in the machine code of a fresh (uncached) "
        "compile of each kernel with its own options; packed instructions on zmm/ymm registers "
        "mean the loop is vectorized across samples.",
        "",
        "| kernel | vector width (doubles) | packed zmm | packed ymm | packed xmm | scalar | "
        "of which div/sqrt, packed / scalar | shuffles / gathers | sin, cos, pow calls in the IR |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for name, m in r.vec.items():
        if "error" in m:
            L.append(f"| {name} | error: {m['error']} | | | | | | | |")
        else:
            L.append(
                f"| {name} | {m['vector width']} | {m['zmm (8 lanes)']} | "
                f"{m['ymm (4 lanes)']} | {m['xmm (2 lanes)']} | {m['scalar']} | "
                f"{m['div/sqrt packed']} / {m['div/sqrt scalar']} | "
                f"{m.get('shuffles', '')} / {m.get('gathers', '')} | {m['libm']} |"
            )
    L += [
        "",
        "Scalar instructions are mostly the loop's scalar remainder, a second copy of the "
        "body. Shuffles (`vpermt2pd`, `vpermi2pd`, ...) are how the row twin's interleaved "
        "record loads and stores were vectorized; gathers would mean they were not done "
        "as shuffles. Without SVML, a vector `llvm.sin`/`llvm.cos`/`llvm.pow` is split into "
        "one libm call per lane.",
        "",
    ]
    return L


def _pool_limit():
    from pkmflex.engine import resultpool

    return f"{resultpool.limit() / 2**20:.0f} MiB"


def paired_speedup(one, two):
    """Median over rounds of one round's time on one thread over the same round's on two
    (the rounds are interleaved, so a round's pair saw the same machine load)."""
    pairs = [a / b for a, b in zip(one.samples, two.samples) if b > 0]
    return float(np.median(pairs)) if pairs else float("nan")


def _find(cases, key, threads, n=None):
    for c in cases:
        if c.key == key and c.threads == threads and c.ok and (n is None or c.n == n):
            return c
    return None


def _memory(r):
    from .bandwidth import (
        BYTES_PER_ELEMENT,
        COPY,
        COPY_NUMPY,
        PAGE,
        TOUCH_FRESH,
        TOUCH_REUSED,
        gb_per_s,
        memory_bound_ns,
    )

    if not r.more or not r.traffic:
        return []
    cs = [c for c in r.more if c.key in BYTES_PER_ELEMENT]
    if not cs:
        return []
    n = cs[0].n
    L = [
        "## Memory bandwidth, first touch, bytes per sample",
        "",
        f"Copy of {n:.1e} float64 ({n * 8 / 1e6:.0f} MB per array"
        f"{', far beyond the caches' if n * 8 > 2**26 else ', within the caches (--quick)'}), "
        f"timed in the same rounds as the kernels. Bandwidth in GB/s (1e9 bytes) counts read + "
        f"write bytes, the STREAM convention: 2 x 8 bytes per element for copy, 8 for a write "
        f"(the write-allocate read of the destination is not counted).",
        "",
        "| variant | threads | ns per element (median) | GB/s (median) | GB/s (best round) |",
        "|---|---:|---:|---:|---:|",
    ]
    for c in cs:
        if not c.ok:
            L.append(f"| {c.variant} | {c.threads} | error: {c.error} | | |")
            continue
        b = BYTES_PER_ELEMENT[c.key]
        L.append(
            f"| {c.variant} | {c.threads} | {c.median:.3f} | {gb_per_s(c.median, b):.1f} | "
            f"{gb_per_s(c.best, b):.1f} |"
        )
    L.append("")
    parts = []
    for t in sorted({c.threads for c in cs}):
        f, u = _find(cs, TOUCH_FRESH, t), _find(cs, TOUCH_REUSED, t)
        if f and u:
            d = f.median - u.median
            parts.append(
                f"{t} thread(s): {f.median:.3f} against {u.median:.3f} ns per 8 bytes, "
                f"first touch {d:.3f} ns per 8 bytes = {d * PAGE / 8 / 1e3:.2f} us per "
                f"4 KiB page ({f.median / u.median:.1f}x the reused array)"
            )
    if parts:
        L += [
            "First touch, writing a fresh `np.empty` array against a reused one: "
            + "; ".join(parts)
            + f". NumPy asks for transparent huge pages on arrays of 4 MiB and more (here THP "
            f"{r.traffic.get('thp', 'unknown')}), so the faults are of 2 MiB pages where the "
            f"kernel finds them (with defrag madvise a fault may compact memory first); the "
            f"per-4-KiB figure is the cost per 4 KiB of memory.",
            "",
        ]
    tr = r.traffic
    L += [
        "Bytes each sample moves, counted from the kernels' signatures (`generated/chain.py`: "
        "every `(k, N) float64` argument, written or read), against the copy bandwidth on the "
        "same number of threads: memory-bound time = bytes / bandwidth, and the measured time "
        "over it (1: the loop runs at memory speed; the bench passes a full `(N, 3)` f_ext, "
        "not a broadcast one).",
        "",
        "| chain | threads | bytes read / written per sample | memory-bound ns/sample | "
        "measured ns/sample (median) | measured / memory-bound |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    threads = sorted({c.threads for c in cs if c.key == COPY})
    for label, key, rw in tr["rows"]:
        for t in threads:
            cp = _find(cs, COPY, t) or _find(cs, COPY_NUMPY, t)
            m = _find(r.cases + r.more, key, t, tr["n"])
            if cp is None:
                continue
            gbs = gb_per_s(cp.median, BYTES_PER_ELEMENT[cp.key])
            bound = memory_bound_ns(sum(rw), gbs)
            meas = f"{m.median:.1f}" if m else "n/a"
            ratio = f"{m.median / bound:.2f}x" if m else ""
            L.append(f"| {label} | {t} | {rw[0]} / {rw[1]} | {bound:.2f} | {meas} | {ratio} |")
    L += ["", tr["note"], ""]
    L += _speedup_bound(r, cs, tr)
    return L


def _cores_speedup(r):
    """(median 1-thread over median 2-thread, median of per-round ratios) of arithmetic alone."""
    from .cores import ARITHMETIC

    a1, a2 = _find(r.more or [], ARITHMETIC, 1), _find(r.more or [], ARITHMETIC, 2)
    if a1 is None or a2 is None:
        return None
    return a1.median / a2.median, paired_speedup(a1, a2)


def _cores_note(r):
    s = _cores_speedup(r)
    return f"; arithmetic alone on these cores {s[0]:.2f}x" if s else ""


def _speedup_bound(r, cs, tr):
    """What the copy bandwidth on two threads allows the bare kernel's two-thread speed-up:
    T1 / max(T1 / 2, bytes / bandwidth), counting the write-allocate read of every written
    byte (the memory traffic a store that misses the caches makes)."""
    from .bandwidth import BYTES_PER_ELEMENT, COPY, gb_per_s, memory_bound_ns

    k1, cp = _find(r.cases, KERNEL, 1, tr["n"]), _find(cs, COPY, 2)
    rw = next((rw for _, key, rw in tr["rows"] if key == KERNEL), None)
    if k1 is None or cp is None or rw is None:
        return []
    gbs = gb_per_s(cp.median, BYTES_PER_ELEMENT[cp.key])
    t2 = memory_bound_ns(rw[0] + 2 * rw[1], gbs)
    bound = k1.median / max(k1.median / 2, t2)
    return [
        f"What memory allows the bare kernel on two threads: {rw[0]} + 2 x {rw[1]} bytes per "
        f"sample (the write-allocate read counted) at the two-thread copy bandwidth of "
        f"{gbs:.1f} GB/s take {t2:.2f} ns, against half the one-thread time, "
        f"{k1.median / 2:.2f} ns: the two-thread speed-up can reach at most "
        f"{bound:.2f}x in this run (2.00x where the arithmetic bounds both).",
        "",
    ] + _cores_lines(r, k1, _find(r.cases, KERNEL, 2, tr["n"]))


def _cores_lines(r, k1, k2):
    """What the cores give to arithmetic alone, against the bare kernel's two-thread speed-up."""
    from .cores import LANES, SWEEPS, WIDTH

    s = _cores_speedup(r)
    if s is None or k2 is None:
        return []
    kernel = k1.median / k2.median
    return [
        f"What the cores give: arithmetic alone ({LANES} lanes, each sweeping its own "
        f"{WIDTH}-double row in L1 {SWEEPS} times with a multiply-add; no memory traffic), timed "
        f"in the same rounds, ran {s[0]:.2f}x faster on two threads than on one (median of the "
        f"per-round ratios {s[1]:.2f}x); the bare kernel's {kernel:.2f}x is "
        f"{kernel / s[0]:.2f} of it. Arithmetic alone below 2x means that the second core "
        f"was not all this process's in these rounds.",
        "",
    ]


def _api(r):
    from . import api

    if not r.more:
        return []
    T = TARGETS
    n = next((c.n for c in r.more if c.key == api.KERNEL_FRESH), None)
    if n is None:
        return []
    pool = r.cases + r.more

    def pick(key, t):
        for c in pool:
            if c.key == key and c.threads == t and c.n == n and c.ok:
                return c
        return None

    L = [
        f"## The API and the force distributions against the bare kernel, N = {n:.0e}",
        "",
        f'Case "two", the same random valid states (the distributions with tau_max = '
        f"{api.TAU_MAX:.0e} N, every sample feasible), timed in the same rounds as the bare "
        f"kernel; the first ratio divides by the bare `full_chain` kernel (minimum-norm forces) on "
        f"the same number of threads, the second by the bare kernel the call itself runs (outputs "
        f"reused), on which the API targets are judged; the one-pass chains' target is on the "
        f"first. The calls with `out=` write into the result of an earlier call, as the bare "
        f"kernels write into reused outputs. The calls without it return new arrays: by "
        f"default in the memory of the result the previous call dropped "
        f"(`pkmflex.resultpool`, limit {_pool_limit()}), and with the pool off in new memory, "
        f"which pays for its first touch (the section above), as a call does whose previous "
        f"result is still held. `simulate` runs along the paper's path "
        f"sampled {n:.0e} "
        f"times. The one-pass chains are the distributions' kernels (outputs reused, as the bare "
        f"kernel's): the redundancy chain and the per-sample program in one loop, what "
        f"`actuator_forces(distribution=...)` runs for five actuators; the components are "
        f"the two passes they replace.",
        "",
        "| variant | threads | ns/sample (median) | range over rounds | ratio to bare kernel "
        "| ratio to its own bare kernel | target | met |",
        "|---|---:|---:|---:|---:|---:|---|---|",
    ]
    # (key, label, target, key of its own kernel: the target is on the ratio to it, if any)
    rows = [
        (KERNEL, "bare kernel `kernels.full_chain`, outputs reused", None, None),
        (api.KERNEL_FRESH, "bare kernel, outputs `np.empty` each call", None, None),
        (api.ROWS, "row twin `full_chain_checked` on the users' rows, outputs reused", None, None),
        (api.ROWS_FRESH, "row twin, outputs `np.empty` each call", None, None),
        (api.BARE_DEFORMATION, "bare `kernels.deformation_chain`, outputs reused", None, None),
        (api.BARE_GENERALIZED, "bare `kernels.generalized_forces`, outputs reused", None, None),
        (API, "`robot.actuator_forces` (min-norm)", T["api_ratio"], KERNEL),
        (api.DEFORMATION, "`robot.deformation`", T["api_ratio"], api.BARE_DEFORMATION),
        (api.GENERALIZED, "`robot.generalized_forces`", T["api_ratio"], api.BARE_GENERALIZED),
        (api.ACTUATOR_OUT, "`robot.actuator_forces(..., out=)`", T["api_ratio"], KERNEL),
        (
            api.DEFORMATION_OUT,
            "`robot.deformation(..., out=)`",
            T["api_ratio"],
            api.BARE_DEFORMATION,
        ),
        (
            api.GENERALIZED_OUT,
            "`robot.generalized_forces(..., out=)`",
            T["api_ratio"],
            api.BARE_GENERALIZED,
        ),
        (
            api.SIMULATE_OUT,
            "`pf.simulate(robot, traj, out=)`",
            T["api_ratio"],
            api.BARE_DEFORMATION,
        ),
        (
            api.SIMULATE,
            "`pf.simulate(robot, traj)` (deformation chain + result)",
            T["api_ratio"],
            api.BARE_DEFORMATION,
        ),
        (api.ACTUATOR_NEW, "`robot.actuator_forces`, pool off (new memory)", None, KERNEL),
        (api.DEFORMATION_NEW, "`robot.deformation`, pool off", None, api.BARE_DEFORMATION),
        (api.SIMULATE_NEW, "`pf.simulate(robot, traj)`, pool off", None, api.BARE_DEFORMATION),
    ]
    for d in api.STRATEGIES:
        own = api.one_pass_key(d)
        rows.append((api.dist_key(d), f"`actuator_forces(distribution={d!r})`", None, own))
    for d in api.STRATEGIES:
        target = T["dist_ratio"] if d != "weighted" else None
        name = d.replace("-", "_")
        label = f"one-pass chain `distribution.{name}_chain`"
        rows.append((api.one_pass_key(d), label, target, None))
    rows.append((api.REDUNDANCY, "component: `kernels.redundancy_chain` alone", None, None))
    for d in api.STRATEGIES:
        label = f"component: `lpsolve.distribute` alone, {d}"
        rows.append((api.distribute_key(d), label, None, None))
    threads = sorted({c.threads for c in r.more if c.key == api.KERNEL_FRESH})
    for t in threads:
        ref = pick(KERNEL, t)
        for key, label, target, own_key in rows:
            c = pick(key, t)
            if c is None:
                err = next((x.error for x in pool if x.key == key and x.threads == t), None)
                L.append(f"| {label} | {t} | {'error: ' + err if err else 'n/a'} | | | | | |")
                continue
            med, rng = fmt_ns(c)
            ratio = c.median / ref.median if ref else None
            own = pick(own_key, t) if own_key else None
            own_ratio = c.median / own.median if own else None
            judged = own_ratio if own_key else ratio
            tgt = f"<= {target}x" if target else ""
            met = _met(judged, target) if target else ""
            L.append(
                f"| {label} | {t} | {med} | {rng} | "
                f"{f'{ratio:.2f}x' if ratio is not None else ''} | "
                f"{f'{own_ratio:.2f}x' if own_ratio is not None else ''} | {tgt} | {met} |"
            )
    L.append("")
    for t in threads:
        c = next((x for x in r.more if x.key == api.PAYLOAD and x.threads == t), None)
        if c is None:
            continue
        if not c.ok:
            L.append(f"- `max_payload`, {t} thread(s): error: {c.error}")
            continue
        ms, best = c.median * c.n / 1e6, c.best * c.n / 1e6
        L.append(
            f'- `SimulationResult.max_payload(distribution="optimal")` on the paper path '
            f"({c.n} samples), {t} thread(s): {ms:.1f} ms (best round {best:.1f} ms; "
            f"{c.median:,.0f} ns/sample); target < {T['payload_ms']:.0f} ms: "
            f"{_met(ms, T['payload_ms'])}"
        )
    L.append("")
    return L


def more_lines(report):
    """One console line per bandwidth, API and distribution case."""
    for c in report.more:
        med, _ = fmt_ns(c)
        yield f"  {c.variant:56s} {c.threads} thr  N={c.n:.0e}: {med:>10s} ns/sample"
