"""Shared fixtures: random valid states and the independent Lagrange model (built once)."""
import os

import numpy as np
import pytest

import pkmflex as pf

try:
    from hypothesis import settings

    settings.register_profile("ci", max_examples=60, derandomize=True, deadline=None)
    settings.register_profile("long", max_examples=1000, deadline=None)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
except ImportError:  # pragma: no cover
    pass


def random_states(n, seed=0):
    """Random poses in the reachable workspace of the paper's machine, rates and accelerations."""
    rng = np.random.default_rng(seed)
    p = np.column_stack([rng.uniform(-0.45, 0.45, n), rng.uniform(0.1, 0.9, n),
                         rng.uniform(-0.6, 0.6, n)])
    pd = rng.normal(0.0, 1.0, (n, 3))
    pdd = rng.normal(0.0, 8.0, (n, 3))
    return p, pd, pdd


@pytest.fixture(scope="session")
def lagrange():
    """NumPy functions (Q, M, T, V)(x, y, alpha, xd, ..., alphadd, *theta) of derive.lagrange."""
    from derive import lagrange as lg
    return lg.numeric()


@pytest.fixture(scope="session")
def params():
    return pf.Parameters.paper()
