"""Shared fixtures: hypothesis profiles and the independent Lagrange derivation (built once).

Random valid states come from :func:`pkmflex.random_states`, the one definition. Every test
dependency is imported here or in the test module that needs it, never skipped: a missing one
fails the run (``pip install pkmflex[test]``).
"""

import os

import pytest
from hypothesis import settings

import pkmflex as pf

settings.register_profile("ci", max_examples=60, derandomize=True, deadline=None)
settings.register_profile("long", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def lagrange():
    """``lagrange(actuators)``: the Lagrange derivation of :mod:`derive.reference.lagrange` for a
    machine with these actuators (it leaves the absent struts out itself), with methods
    ``Q(params, p, pd, pdd)``, ``M(params, p)``, ``T(params, p, pd)``, ``V(params, p)`` that take
    the parameter set itself (by field name), never the runtime's parameter vector."""
    from derive.reference import lagrange as lg

    return lambda actuators: lg.numeric(tuple(actuators))


@pytest.fixture(scope="session")
def params():
    return pf.Parameters.paper()
