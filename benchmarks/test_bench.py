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

    from pkmflex import kernels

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
    from pkmflex import kernels

    robot, soa, base = setup
    a, b = _outs(N), _outs(N)
    kernels.full_chain(*soa, robot.theta, robot.active, *a)
    getattr(base, variant)(*soa, robot.theta, *b)
    a, b = np.vstack(a), np.vstack(b)
    normwise = (np.abs(a - b).max(axis=1) / np.abs(b).max(axis=1)).max()
    assert normwise <= 1e-12
