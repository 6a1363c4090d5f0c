"""pytest-benchmark version of the main timings (no timing assertions).

Run from the repository root with ``python -m pytest benchmarks/test_bench.py`` (not part of
``make test``). The first run builds the baselines' CSE result (see :mod:`benchmarks.baselines`;
about a minute), later runs load it from ``benchmarks/.results/``. ``python -m benchmarks.run``
(``make bench``) is the full suite and writes ``RESULTS.md``.
"""

import numpy as np
import pytest

from benchmarks import baselines, harness

N = 100_000


@pytest.fixture(scope="module")
def setup():
    import pkmflex

    robot = pkmflex.Manipulator.paper_case("two")
    soa = harness.structure_of_arrays(harness.random_inputs(N, robot))
    return robot, soa, baselines.load(log=lambda m: None)


def _outs(n):
    return np.empty((5, n)), np.empty((1, n)), np.empty((1, n))


@pytest.mark.parametrize("threads", [1, 2])
def test_pkmflex_kernel(benchmark, setup, threads):
    import numba

    from pkmflex.engine import kernels

    robot, soa, _ = setup
    if threads > numba.config.NUMBA_NUM_THREADS:
        pytest.skip("not enough threads")
    harness.set_threads(threads)
    try:
        benchmark(kernels.full_chain, *soa, robot.theta, robot.active, *_outs(N))
    finally:
        harness.set_threads(None)


@pytest.mark.parametrize("threads", [1, 2])
def test_actuator_forces_api(benchmark, setup, threads):
    import numba

    robot, soa, _ = setup
    if threads > numba.config.NUMBA_NUM_THREADS:
        pytest.skip("not enough threads")
    harness.set_threads(threads)
    try:
        benchmark(robot.actuator_forces, *(np.ascontiguousarray(a.T) for a in soa))
    finally:
        harness.set_threads(None)


@pytest.mark.parametrize("variant", ["single_pass", "single_pass_libm"])
def test_single_pass_baseline(benchmark, setup, variant):
    robot, soa, base = setup
    harness.set_threads(1)
    try:
        benchmark(getattr(base, variant), *soa, robot.theta, *_outs(N))
    finally:
        harness.set_threads(None)


def test_lambdify_baseline(benchmark, setup):
    robot, soa, base = setup
    p, pd, pdd, f = soa
    benchmark.pedantic(
        base.lambdify, args=(*p, *pd, *pdd, *f, *robot.theta), rounds=5, warmup_rounds=1
    )


@pytest.mark.parametrize("variant", ["single_pass", "single_pass_libm"])
def test_pkmflex_agrees_with_single_pass(setup, variant):
    """The accuracy check of the suite, as a test: pkmflex equals the unoptimized chain."""
    from pkmflex.engine import kernels

    robot, soa, base = setup
    a, b = _outs(N), _outs(N)
    kernels.full_chain(*soa, robot.theta, robot.active, *a)
    getattr(base, variant)(*soa, robot.theta, *b)
    a, b = np.vstack(a), np.vstack(b)
    normwise = (np.abs(a - b).max(axis=1) / np.abs(b).max(axis=1)).max()
    assert normwise <= 1e-12


# -- pure logic of the bandwidth and traffic report (no timing) -------------------------------
def test_traffic_counts_the_full_chain_signature():
    from benchmarks import bandwidth
    from pkmflex.engine import kernels

    # p, pd, pdd, fext read (4 x 3 rows); tau 5, d_alpha 1, cond 1 written
    assert bandwidth.traffic(kernels.full_chain.py_func.__doc__) == (96, 56)
    # the row twin reads the same rows and writes the same outputs and one reason code (int8)
    assert bandwidth.traffic(kernels.full_chain_checked.py_func.__doc__) == (96, 57)


def test_traffic_ignores_per_call_vectors():
    from benchmarks import bandwidth

    doc = """
    Parameters
    ----------
    x : (2, N) float64, rows (a, b)
    theta : (38,) float64, parameters
    w : (5,) float64, weights
    out : (4, N) float64, written: something
    """
    assert bandwidth.traffic(doc) == (16, 32)


def test_bandwidth_arithmetic():
    from benchmarks import bandwidth

    assert bandwidth.gb_per_s(2.0, 16) == 8.0  # 16 bytes in 2 ns: 8 GB/s
    assert bandwidth.memory_bound_ns(152, 8.0) == 19.0
    in_cache, in_memory = bandwidth.api_traffic(96, 57, kept_written=40)
    assert in_cache == (96, 40)
    assert in_memory == (96 + 1, 57)  # the codes scanned back, 1 byte per sample
    # write-allocate: the copy 16 -> 24 bytes, a chain writing nothing is unaffected by it
    assert bandwidth.write_allocate_factor(96, 0) == pytest.approx(16 / 24)
    assert bandwidth.write_allocate_factor(8, 8) == pytest.approx(1.0)


def test_paired_speedup_is_the_median_of_per_round_ratios():
    from benchmarks.harness import Case
    from benchmarks.render import paired_speedup

    one, two = Case("k", "k", 1, 10, None), Case("k", "k", 2, 10, None)
    one.samples, two.samples = [10.0, 20.0, 12.0], [5.0, 5.0, 10.0]
    assert paired_speedup(one, two) == 2.0  # ratios 2, 4, 1.2
    two.samples = []
    assert np.isnan(paired_speedup(one, two))


def test_the_cores_line_compares_the_kernel_with_arithmetic_alone():
    from types import SimpleNamespace

    from benchmarks.cores import ARITHMETIC
    from benchmarks.harness import Case
    from benchmarks.render import _cores_lines, _cores_speedup

    a1, a2 = Case(ARITHMETIC, "a", 1, 10, None), Case(ARITHMETIC, "a", 2, 10, None)
    a1.samples, a2.samples = [10.0, 10.0, 10.0], [5.0, 6.0, 8.0]  # ratios 2, 1.67, 1.25
    k1, k2 = Case("k", "k", 1, 10, None), Case("k", "k", 2, 10, None)
    k1.samples, k2.samples = [20.0], [16.0]
    r = SimpleNamespace(more=[a1, a2])
    assert _cores_speedup(r) == (10.0 / 6.0, 10.0 / 6.0)
    (line, _) = _cores_lines(r, k1, k2)
    assert "ran 1.67x faster on two threads" in line
    assert "the bare kernel's 1.25x is 0.75 of it" in line
    assert _cores_speedup(SimpleNamespace(more=[a1])) is None


# -- the diary of earlier runs survives a new run's RESULTS.md --------------------------------
def test_a_new_run_keeps_the_earlier_runs_of_the_file_it_replaces():
    from benchmarks.render import earlier_runs, keep_earlier_runs

    diary = "## Earlier runs\n\nKept.\n\n### 2026-12-15 06:32\n\n| a | b |\n|---|---|\n"
    old = "# Benchmark results\n\nold run\n\n## Full chain\n\nold table\n\n" + diary
    new = "# Benchmark results\n\nnew run\n\n## Full chain\n\nnew table\n"
    assert earlier_runs(old) == diary
    written = keep_earlier_runs(new, old)
    assert written == new + "\n" + diary
    assert keep_earlier_runs(new, written) == written  # run after run, the same diary once
    assert keep_earlier_runs(written, old) == written  # a text that has one keeps its own
    assert keep_earlier_runs(new, "") == new  # no file yet
    assert keep_earlier_runs(new, "# Benchmark results\n\nold run\n") == new
    # the section ends at the next level-2 heading, which is not carried over
    assert earlier_runs(diary + "\n## Later\n\nx\n") == diary


def test_the_committed_results_have_the_diary_last():
    from benchmarks.harness import ROOT
    from benchmarks.render import EARLIER_RUNS, earlier_runs

    text = (ROOT / "benchmarks" / "RESULTS.md").read_text()
    section = earlier_runs(text)
    assert section.startswith(EARLIER_RUNS + "\n")
    assert text.endswith(section)  # nothing after it, so nothing a run would drop
    assert "06:32" in section and "7f9fc30" in section
