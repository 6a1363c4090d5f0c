"""Along a smooth trajectory, actuator power equals d(kinetic + potential energy)/dt.

The energy is computed from body positions (tests/reference/bodies.py), not from the kernels,
on Table 1
and on the asymmetric parameter set.
"""

import numpy as np
import pytest
from reference.bodies import energy
from reference.parameter_sets import SETS

import pkmflex as pf


def p_of_t(t):
    return np.column_stack(
        [0.35 * np.sin(1.3 * t + 0.2), 0.5 + 0.15 * np.sin(2.1 * t), 0.4 * np.sin(0.9 * t + 1.0)]
    )


def pd_of_t(t):
    return np.column_stack(
        [
            0.35 * 1.3 * np.cos(1.3 * t + 0.2),
            0.15 * 2.1 * np.cos(2.1 * t),
            0.4 * 0.9 * np.cos(0.9 * t + 1.0),
        ]
    )


def pdd_of_t(t):
    return np.column_stack(
        [
            -0.35 * 1.3**2 * np.sin(1.3 * t + 0.2),
            -0.15 * 2.1**2 * np.sin(2.1 * t),
            -0.4 * 0.9**2 * np.sin(0.9 * t + 1.0),
        ]
    )


@pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())
@pytest.mark.parametrize("case", ("none", "one", "two"))
def test_actuator_power_equals_energy_rate(par, case):
    robot = pf.Manipulator.paper_case(case, par)
    t = np.linspace(0.0, 4.0, 201)
    p, pd, pdd = p_of_t(t), pd_of_t(t), pdd_of_t(t)
    tau = robot.actuator_forces(p, pd, pdd)
    qd = np.einsum("nij,nj->ni", robot.jacobian(p), pd)
    power = np.sum(tau * qd, axis=1)
    h = 1e-3
    w = np.array([1, -8, 8, -1]) / 12.0
    dE = (
        sum(
            wk * energy(par, robot.actuators, p_of_t, t + k * h) for wk, k in zip(w, (-2, -1, 1, 2))
        )
        / h
    )
    scale = np.abs(power).max()
    assert scale > 100.0  # the path really moves the machine
    np.testing.assert_allclose(power, dE, rtol=0, atol=1e-7 * scale)


@pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())
def test_inactive_actuators_do_no_work(par):
    robot = pf.Manipulator.paper_case("one", par)
    t = np.linspace(0.0, 2.0, 51)
    tau = robot.actuator_forces(p_of_t(t), pd_of_t(t), pdd_of_t(t))
    assert np.all(tau[:, 4] == 0.0)
