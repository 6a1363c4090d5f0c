"""Shared fixtures: hypothesis profiles and the independent Lagrange model (built once).

Random valid states come from :func:`pkmflex.random_states`, the one definition.
"""
import os

import pytest

import pkmflex as pf

try:
    from hypothesis import settings

    settings.register_profile("ci", max_examples=60, derandomize=True, deadline=None)
    settings.register_profile("long", max_examples=1000, deadline=None)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
except ImportError:  # pragma: no cover
    pass


@pytest.fixture(scope="session")
def lagrange():
    """NumPy functions (Q, M, T, V)(x, y, alpha, xd, ..., alphadd, *theta) of derive.reference.lagrange."""
    from derive.reference import lagrange as lg
    return lg.numeric()


@pytest.fixture(scope="session")
def params():
    return pf.Parameters.paper()
