"""The virtual-work kernels against the independent Lagrange derivation (derive/reference/lagrange.py)."""
import numpy as np
import pytest

import pkmflex as pf
from bodies import body_frames, present_bodies
from pkmflex import random_states

CASES = ("none", "one", "two")


def _lagrange_Q(fQ, robot, p, pd, pdd):
    return np.array(fQ(*p.T, *pd.T, *pdd.T, *robot.theta)).T


def _rel_err(a, b):
    scale = np.max(np.abs(b), axis=0, keepdims=True)
    return np.max(np.abs(a - b) / scale)


@pytest.mark.parametrize("case", CASES)
def test_generalized_force_matches_lagrange(lagrange, case):
    fQ, fM, _, _ = lagrange
    robot = pf.Manipulator.paper_case(case)
    p, pd, pdd = random_states(250, seed=10)
    Q = robot.generalized_forces(p, pd, pdd)
    Q_lag = _lagrange_Q(fQ, robot, p, pd, pdd)
    assert _rel_err(Q, Q_lag) < 1e-9
    # per sample as well, relative to that sample's magnitude
    assert np.all(np.abs(Q - Q_lag) <= 1e-9 * (np.abs(Q_lag).max(axis=1, keepdims=True)))


@pytest.mark.parametrize("case", CASES)
def test_mass_bias_gravity_match_lagrange(lagrange, case):
    fQ, fM, _, _ = lagrange
    robot = pf.Manipulator.paper_case(case)
    p, pd, pdd = random_states(220, seed=11)
    zero = np.zeros_like(p)
    th = robot.theta
    M_lag = np.array(fM(*p.T, *zero.T, *zero.T, *th)).T.reshape(-1, 3, 3)
    M = robot.mass_matrix(p)
    assert np.max(np.abs(M - M_lag)) < 1e-9 * np.max(np.abs(M_lag))
    # gravity: Lagrange Q at rest; bias: Lagrange Q with pddot = 0 minus gravity
    G_lag = _lagrange_Q(fQ, robot, p, zero, zero)
    np.testing.assert_allclose(robot.gravity_forces(p), G_lag, rtol=0, atol=1e-9 * np.abs(G_lag).max())
    C_lag = _lagrange_Q(fQ, robot, p, pd, zero) - G_lag
    np.testing.assert_allclose(robot.bias_forces(p, pd), C_lag, rtol=0, atol=1e-9 * np.abs(C_lag).max())


def test_Q_is_M_pddot_plus_C_plus_G():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(200, seed=12)
    Q = robot.generalized_forces(p, pd, pdd)
    rebuilt = (np.einsum("nij,nj->ni", robot.mass_matrix(p), pdd) + robot.bias_forces(p, pd)
               + robot.gravity_forces(p))
    np.testing.assert_allclose(Q, rebuilt, rtol=0, atol=1e-10 * np.abs(Q).max())


@pytest.mark.parametrize("case", CASES)
def test_gravity_is_gradient_of_potential(params, case):
    """At rest Q = dV/dp, V computed from body positions (tests/bodies.py) by differences."""
    robot = pf.Manipulator.paper_case(case)
    p, _, _ = random_states(200, seed=13)
    names = present_bodies(robot.actuators)

    def V(pp):
        frames = body_frames(params, pp)
        return sum(frames[n][3] * params.g * frames[n][1] for n in names)

    h = 1e-5
    grad = np.column_stack([(V(p + h * e) - V(p - h * e)) / (2 * h) for e in np.eye(3)])
    zero = np.zeros_like(p)
    np.testing.assert_allclose(robot.generalized_forces(p, zero, zero), grad, rtol=0, atol=1e-5)


def test_mass_matrix_symmetric_positive_definite():
    robot = pf.Manipulator.paper_case("two")
    p, _, _ = random_states(300, seed=14)
    M = robot.mass_matrix(p)
    np.testing.assert_allclose(M, np.swapaxes(M, 1, 2), rtol=0, atol=1e-11 * np.abs(M).max())
    assert np.all(np.linalg.eigvalsh(M) > 0)
