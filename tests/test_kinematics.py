"""Inverse kinematics and Jacobian against the geometry and against finite differences, on
Table 1 and on the asymmetric parameter set."""

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import random_states


@pytest.fixture(scope="module", params=list(SETS), ids=list(SETS))
def params(request):
    return SETS[request.param]


@pytest.fixture(scope="module")
def robot(params):
    return pf.Manipulator.paper_case("two", params)


def test_inverse_kinematics_closes_every_loop(robot, params):
    p, _, _ = random_states(300, seed=1, robot=robot)
    ik = robot.inverse_kinematics(p)
    x, y, a = p.T
    B = np.column_stack([x - params.l0 * np.sin(a), y + params.l0 * np.cos(a)])
    c = np.array([-params.d / 2, params.d / 2])
    for i, L in enumerate((params.L1, params.L2)):
        D = np.column_stack([np.full_like(x, c[i]), ik.q[:, i]])
        # |D_i - A| = L_i, and D_i - A = L_i (-sin beta, cos beta) with D_i above A
        np.testing.assert_allclose(np.hypot(D[:, 0] - x, D[:, 1] - y), L, rtol=1e-13)
        np.testing.assert_allclose(D[:, 0] - x, -L * np.sin(ik.beta[:, i]), atol=1e-13)
        assert np.all(D[:, 1] > y)
    tops = [
        np.column_stack([np.full_like(x, c[0]), ik.q[:, 0] + params.h]),
        np.column_stack([np.full_like(x, c[1]), ik.q[:, 1] + params.h]),
        np.column_stack([np.zeros_like(x), np.full_like(x, params.H)]),
    ]
    for i, E in enumerate(tops):
        l, phi = ik.q[:, 2 + i], ik.phi[:, i]
        s = np.column_stack([-np.sin(phi), np.cos(phi)])
        np.testing.assert_allclose(E - B, l[:, None] * s, atol=1e-13)


def test_jacobian_matches_central_differences(robot):
    p, _, _ = random_states(250, seed=2, robot=robot)
    J = robot.jacobian(p)
    h = 1e-6
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        fd = (robot.inverse_kinematics(p + e).q - robot.inverse_kinematics(p - e).q) / (2 * h)
        np.testing.assert_allclose(J[:, :, k], fd, rtol=0, atol=2e-8)


def test_jacobian_maps_rates(robot):
    """qdot = J pdot along a path, against differences of q(t)."""
    t = np.linspace(0.0, 1.0, 101)

    def p_of(t):
        return np.column_stack([0.3 * np.sin(2 * t), 0.5 + 0.1 * np.cos(3 * t), 0.2 * np.sin(t)])

    pd = np.column_stack([0.6 * np.cos(2 * t), -0.3 * np.sin(3 * t), 0.2 * np.cos(t)])
    h = 1e-5
    qd_fd = (robot.inverse_kinematics(p_of(t + h)).q - robot.inverse_kinematics(p_of(t - h)).q) / (
        2 * h
    )
    qd = np.einsum("nij,nj->ni", robot.jacobian(p_of(t)), pd)
    np.testing.assert_allclose(qd, qd_fd, atol=1e-8)
