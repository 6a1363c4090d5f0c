"""Minimum-norm force distribution: equilibrium, optimality, inactive actuators, payload."""

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import random_states

PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())


@pytest.mark.parametrize(
    "acts",
    [
        ("q1", "q2", "l2"),
        ("q1", "q2", "l1", "l2"),
        ("q1", "q2", "l1", "l2", "l3"),
        ("q1", "l1", "l2", "l3"),
        ("q2", "l1", "l3"),
    ],
)
@PARAMS
def test_minimum_norm_solution(par, acts):
    robot = pf.Manipulator(par, actuators=acts)
    p, pd, pdd = random_states(200, seed=20, robot=robot)
    f_ext = np.random.default_rng(21).normal(0, 500, (200, 3))
    tau = robot.actuator_forces(p, pd, pdd, f_ext=f_ext)
    Q = robot.generalized_forces(p, pd, pdd)
    J = robot.jacobian(p)
    act = robot.active > 0
    Ja = J[:, act, :]
    # equilibrium: J_a^T tau_a = Q - Q_ext
    lhs = np.einsum("nji,nj->ni", Ja, tau[:, act])
    np.testing.assert_allclose(lhs, Q - f_ext, rtol=0, atol=1e-9 * np.abs(Q - f_ext).max())
    # optimality: numpy's pseudo-inverse gives the least-norm solution
    ref = np.einsum("nij,nj->ni", np.linalg.pinv(np.swapaxes(Ja, 1, 2)), Q - f_ext)
    np.testing.assert_allclose(tau[:, act], ref, rtol=0, atol=1e-8 * np.abs(ref).max())
    assert np.all(tau[:, ~act] == 0.0)


@PARAMS
def test_any_other_solution_is_larger(par):
    robot = pf.Manipulator.paper_case("two", par)
    p, pd, pdd = random_states(50, seed=22, robot=robot)
    tau = robot.actuator_forces(p, pd, pdd)
    J = robot.jacobian(p)
    rng = np.random.default_rng(23)
    for n in range(50):
        null = np.linalg.svd(J[n].T)[2][3:]  # basis of null(J^T), 2 x 5
        other = tau[n] + rng.normal(0, 100, 2) @ null
        np.testing.assert_allclose(J[n].T @ other, J[n].T @ tau[n], atol=1e-7)
        assert np.linalg.norm(other) > np.linalg.norm(tau[n])


@PARAMS
def test_external_force_enters_affinely(par):
    robot = pf.Manipulator.paper_case("two", par)
    p, pd, pdd = random_states(100, seed=24, robot=robot)
    t0 = robot.actuator_forces(p, pd, pdd)
    f = np.array([2000.0, -300.0, 50.0])
    t1 = robot.actuator_forces(p, pd, pdd, f_ext=f)
    t2 = robot.actuator_forces(p, pd, pdd, f_ext=2 * f)
    np.testing.assert_allclose(t2 - t1, t1 - t0, rtol=0, atol=1e-9 * np.abs(t2).max())
    # a static external force at rest is balanced by the actuators: J_a^T dtau = -f
    zero = np.zeros_like(p)
    dtau = robot.actuator_forces(p, zero, zero, f_ext=f) - robot.actuator_forces(p, zero, zero)
    np.testing.assert_allclose(
        np.einsum("nji,nj->ni", robot.jacobian(p), dtau), np.broadcast_to(-f, (100, 3)), atol=1e-8
    )
