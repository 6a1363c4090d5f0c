"""The virtual-work kernels against the independent Lagrange derivation
(derive/reference/lagrange.py), on Table 1 and on the asymmetric parameter set.

The reference is given the parameter set and the actuators, never ``robot.theta``: it places
the columns and leaves the absent struts out itself.
"""

import numpy as np
import pytest
from reference.bodies import body_frames, present_bodies
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import random_states

CASES = ("none", "one", "two")
PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())


def _rel_err(a, b):
    scale = np.max(np.abs(b), axis=0, keepdims=True)
    return np.max(np.abs(a - b) / scale)


@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_generalized_force_matches_lagrange(lagrange, par, case):
    robot = pf.Manipulator.paper_case(case, par)
    p, pd, pdd = random_states(250, seed=10, robot=robot)
    Q = robot.generalized_forces(p, pd, pdd)
    Q_lag = lagrange(robot.actuators).Q(par, p, pd, pdd)
    assert _rel_err(Q, Q_lag) < 1e-9
    # per sample as well, relative to that sample's magnitude
    assert np.all(np.abs(Q - Q_lag) <= 1e-9 * (np.abs(Q_lag).max(axis=1, keepdims=True)))


@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_mass_bias_gravity_match_lagrange(lagrange, par, case):
    robot = pf.Manipulator.paper_case(case, par)
    ref = lagrange(robot.actuators)
    p, pd, pdd = random_states(220, seed=11, robot=robot)
    zero = np.zeros_like(p)
    M_lag = ref.M(par, p)
    M = robot.mass_matrix(p)
    assert np.max(np.abs(M - M_lag)) < 1e-9 * np.max(np.abs(M_lag))
    # gravity: Lagrange Q at rest; bias: Lagrange Q with pddot = 0 minus gravity
    G_lag = ref.Q(par, p, zero, zero)
    np.testing.assert_allclose(
        robot.gravity_forces(p), G_lag, rtol=0, atol=1e-9 * np.abs(G_lag).max()
    )
    C_lag = ref.Q(par, p, pd, zero) - G_lag
    np.testing.assert_allclose(
        robot.bias_forces(p, pd), C_lag, rtol=0, atol=1e-9 * np.abs(C_lag).max()
    )


@PARAMS
def test_the_reference_tells_the_machines_and_the_sides_apart(lagrange, par):
    """The Lagrange check can fail: the struts present and the side of each column change Q
    far beyond its tolerance (a model that kept an absent strut, or swapped the columns, fails)."""
    robot = pf.Manipulator.paper_case("one", par)
    p, pd, pdd = random_states(50, seed=15, robot=robot)
    Q = robot.generalized_forces(p, pd, pdd)
    for other in (("q1", "q2", "l1", "l2", "l3"), ("q1", "q2", "l2")):
        assert _rel_err(Q, lagrange(other).Q(par, p, pd, pdd)) > 1e-3
    mirrored = lagrange(robot.actuators).Q(
        par, p * [-1, 1, -1], pd * [-1, 1, -1], pdd * [-1, 1, -1]
    ) * [-1, 1, -1]
    if par is SETS["asymmetric"]:
        assert _rel_err(Q, mirrored) > 1e-3


@PARAMS
def test_Q_is_M_pddot_plus_C_plus_G(par):
    """Consistency of four kernels with each other (not an independent truth: that is above)."""
    robot = pf.Manipulator.paper_case("two", par)
    p, pd, pdd = random_states(200, seed=12, robot=robot)
    Q = robot.generalized_forces(p, pd, pdd)
    rebuilt = (
        np.einsum("nij,nj->ni", robot.mass_matrix(p), pdd)
        + robot.bias_forces(p, pd)
        + robot.gravity_forces(p)
    )
    np.testing.assert_allclose(Q, rebuilt, rtol=0, atol=1e-10 * np.abs(Q).max())


@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_gravity_is_gradient_of_potential(par, case):
    """At rest Q = dV/dp, V computed from body positions (tests/reference/bodies.py) by
    differences."""
    robot = pf.Manipulator.paper_case(case, par)
    p, _, _ = random_states(200, seed=13, robot=robot)
    names = present_bodies(robot.actuators)

    def V(pp):
        frames = body_frames(par, pp)
        return sum(frames[n][3] * par.g * frames[n][1] for n in names)

    h = 1e-4  # 4th-order differences: truncation ~ h^4, rounding ~ eps V / h
    grad = np.column_stack(
        [
            (8 * (V(p + h * e) - V(p - h * e)) - V(p + 2 * h * e) + V(p - 2 * h * e)) / (12 * h)
            for e in np.eye(3)
        ]
    )
    zero = np.zeros_like(p)
    np.testing.assert_allclose(
        robot.generalized_forces(p, zero, zero), grad, rtol=0, atol=1e-9 * np.abs(grad).max()
    )


@PARAMS
def test_mass_matrix_symmetric_positive_definite(par):
    robot = pf.Manipulator.paper_case("two", par)
    p, _, _ = random_states(300, seed=14, robot=robot)
    M = robot.mass_matrix(p)
    np.testing.assert_allclose(M, np.swapaxes(M, 1, 2), rtol=0, atol=1e-11 * np.abs(M).max())
    assert np.all(np.linalg.eigvalsh(M) > 0)


@PARAMS
def test_the_reference_lagrange_equations_are_the_librarys(par):
    """The reference forms Lagrange's equations by differentiating T and V itself; the library's
    LagrangesMethod gives the same Q (the base group: platform, sliders and links)."""
    from derive.reference import lagrange as lg
    from derive.reference.placement import Compiled

    p, pd, pdd = random_states(100, seed=16, robot=pf.Manipulator.paper_case("none", par))
    mine = Compiled(list(lg.group_model("base")[0]))(par, p, pd, pdd)
    library = Compiled(list(lg.lagranges_method("base")))(par, p, pd, pdd)
    assert _rel_err(mine, library) < 1e-12
