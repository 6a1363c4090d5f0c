"""The public API: shapes, the paper's cases, parameter validation, errors."""
import subprocess
import sys

import numpy as np
import pytest

import pkmflex as pf
from bodies import body_frames
from pkmflex import random_states


def test_import_does_not_pull_in_sympy():
    code = ("import sys, pkmflex as pf; r = pf.Manipulator.paper_case('two');"
            "r.actuator_forces([0, 0.4, 0], [0, 0, 0], [0, 0, 0]);"
            "r.deformation([0, 0.4, 0], [0, 0, 0], [0, 0, 0]);"
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_shapes_single_and_batch():
    robot = pf.Manipulator.paper_case("one")
    p, pd, pdd = random_states(7, seed=30)
    assert robot.jacobian(p).shape == (7, 5, 3)
    assert robot.jacobian(p[0]).shape == (5, 3)
    ik = robot.inverse_kinematics(p)
    assert ik.q.shape == (7, 5) and ik.beta.shape == (7, 2) and ik.phi.shape == (7, 3)
    assert robot.generalized_forces(p, pd, pdd).shape == (7, 3)
    assert robot.generalized_forces(p[0], pd[0], pdd[0]).shape == (3,)
    assert robot.mass_matrix(p).shape == (7, 3, 3)
    assert robot.bias_forces(p, pd).shape == (7, 3)
    assert robot.gravity_forces(p[0]).shape == (3,)
    assert robot.actuator_forces(p, pd, pdd).shape == (7, 5)
    assert robot.actuator_forces(p[0], pd[0], pdd[0], f_ext=[1.0, 0, 0]).shape == (5,)
    d = robot.deformation(p, pd, pdd)
    assert d.d_alpha.shape == (7,) and d.u.shape == (7, 3) and d.u_joint.shape == (7, 3)
    # a single sample equals the same sample in a batch
    np.testing.assert_array_equal(robot.actuator_forces(p[3], pd[3], pdd[3]),
                                  robot.actuator_forces(p, pd, pdd)[3])


def test_paper_cases():
    assert pf.Manipulator.paper_case("none").actuators == ("q1", "q2", "l2")
    assert pf.Manipulator.paper_case("one").actuators == ("q1", "q2", "l1", "l2")
    assert pf.Manipulator.paper_case("two").actuators == ("q1", "q2", "l1", "l2", "l3")
    with pytest.raises(ValueError, match="unknown case"):
        pf.Manipulator.paper_case("three")
    with pytest.raises(ValueError, match="unknown actuator"):
        pf.Manipulator(pf.Parameters.paper(), actuators=("q1", "q2", "l4"))


def test_absent_strut_removes_exactly_its_two_parts(params):
    """Case "two" minus case "one" is strut 3 alone: its weight in G and its kinetic energy in
    M, both from the independent body model (tests/bodies.py)."""
    p, pd, _ = random_states(30, seed=31)
    one, two = pf.Manipulator.paper_case("one"), pf.Manipulator.paper_case("two")
    parts = ("upper3", "lower3")

    def V3(pp):
        frames = body_frames(params, pp)
        return sum(frames[n][3] * params.g * frames[n][1] for n in parts)

    h = 1e-6
    grad = np.column_stack([(V3(p + h * e) - V3(p - h * e)) / (2 * h) for e in np.eye(3)])
    np.testing.assert_allclose(two.gravity_forces(p) - one.gravity_forces(p), grad, atol=1e-5)

    # kinetic energy of strut 3 at velocity pd: body velocities by differences along p + t pd
    frames = body_frames(params, p)
    ahead, behind = body_frames(params, p + h * pd), body_frames(params, p - h * pd)
    T3 = 0.0
    for n in parts:
        _, _, _, m, Ic = frames[n]
        vx, vy, om = ((ahead[n][k] - behind[n][k]) / (2 * h) for k in range(3))
        T3 = T3 + 0.5 * m * (vx ** 2 + vy ** 2) + 0.5 * Ic * om ** 2
    dM = two.mass_matrix(p) - one.mass_matrix(p)
    np.testing.assert_allclose(0.5 * np.einsum("ni,nij,nj->n", pd, dM, pd), T3,
                               rtol=1e-6, atol=1e-8)


def test_parameters_validation_names_the_field():
    par = pf.Parameters.paper()
    assert par.replace(mN=200.0).mN == 200.0
    assert par.mN == 150.0                      # frozen: the original is unchanged
    for field, value in [("mN", -1.0), ("L1", 0.0), ("I21", float("nan")), ("k", float("inf"))]:
        with pytest.raises(ValueError, match=field):
            par.replace(**{field: value})
    with pytest.raises(TypeError, match="unknown"):
        par.replace(mass=1.0)
    with pytest.raises(dataclass_error()):
        par.mN = 3.0


def dataclass_error():
    import dataclasses
    return dataclasses.FrozenInstanceError


def test_unreachable_pose_names_the_sample():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(10, seed=32)
    p[6, 0] = 2.0                               # |x - c_1| > L_1
    with pytest.raises(ValueError, match=r"sample 6.*unreachable"):
        robot.actuator_forces(p, pd, pdd)
    with pytest.raises(ValueError, match="sample 6"):
        robot.jacobian(p)


def test_non_finite_and_wrong_shape():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(5, seed=33)
    pd[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"pdot is not finite at sample 3"):
        robot.generalized_forces(p, pd, pdd)
    with pytest.raises(ValueError, match=r"shape"):
        robot.jacobian(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"samples"):
        robot.generalized_forces(p, pd[:3], pdd)


def test_singular_active_jacobian_is_refused():
    """For the non-redundant machine, J_a is singular when strut 2 is parallel to the platform."""
    robot = pf.Manipulator.paper_case("none")
    x, y = 0.1, 0.4

    def f(a):   # sin(phi_2 - alpha): J[l2, alpha] = -l0 sin(phi_2 - alpha)
        return np.sin(robot.inverse_kinematics([x, y, a]).phi[1] - a)

    lo, hi = -1.2, 0.0
    assert f(lo) * f(hi) < 0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    p = np.array([[0.0, 0.4, 0.0], [x, y, 0.5 * (lo + hi)]])
    with pytest.raises(ValueError, match=r"sample 1.*singular"):
        robot.actuator_forces(p, np.zeros((2, 3)), np.zeros((2, 3)))
    # the redundant machine is not singular there
    pf.Manipulator.paper_case("two").actuator_forces(p, np.zeros((2, 3)), np.zeros((2, 3)))


def test_manipulator_state_is_read_only():
    """The kernels' parameter vector is built once: the inputs it comes from cannot change."""
    robot = pf.Manipulator.paper_case("one")
    for name, value in (("params", pf.Parameters.paper().replace(mN=1.0)), ("actuators", ("q1",)),
                        ("cond_max", 10.0)):
        with pytest.raises(AttributeError):
            setattr(robot, name, value)
    robot.active[0] = 0.0                       # a copy: the machine keeps its actuators
    assert robot.active[0] == 1.0
