"""pytest-benchmark version of the main timings (no timing assertions).

Run with ``.venv/bin/python -m pytest benchmarks/test_bench.py`` (not part of ``make test``).
The first run builds the baselines (see ``baselines.py``; about a minute), later runs load them
from ``benchmarks/.results/``. ``make bench`` (``run.py``) is the full suite and writes
``RESULTS.md``.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import baselines  # noqa: E402
from run import random_states  # noqa: E402

N = 100_000


@pytest.fixture(scope="module")
def setup():
    import pkmflex
    robot = pkmflex.Manipulator.paper_case("two")
    soa = random_states(N)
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
    numba.set_num_threads(threads)
    out = _outs(N)
    try:
        benchmark(kernels.full_chain, *soa, robot.theta, robot.active, *out)
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)


def test_actuator_forces_api(benchmark, setup):
    robot, soa, _ = setup
    args = [np.ascontiguousarray(a.T) for a in soa]
    benchmark(robot.actuator_forces, *args)


def test_single_pass_baseline(benchmark, setup):
    robot, soa, base = setup
    benchmark(base.single_pass, *soa, robot.theta, *_outs(N))


def test_lambdify_baseline(benchmark, setup):
    robot, soa, base = setup
    p, pd, pdd, f = soa
    benchmark.pedantic(base.lambdify, args=(*p, *pd, *pdd, *f, *robot.theta), rounds=5,
                       warmup_rounds=1)


def test_pkmflex_agrees_with_single_pass(setup):
    """The accuracy check of run.py, as a test: pkmflex equals the unoptimized chain."""
    from pkmflex import kernels
    robot, soa, base = setup
    a, b = _outs(N), _outs(N)
    kernels.full_chain(*soa, robot.theta, robot.active, *a)
    base.single_pass(*soa, robot.theta, *b)
    a, b = np.vstack(a), np.vstack(b)
    normwise = (np.abs(a - b).max(axis=1) / np.abs(b).max(axis=1)).max()
    assert normwise <= 1e-12
