"""The public API: shapes, the paper's cases, parameter validation, errors."""

import subprocess
import sys

import numpy as np
import pytest
from reference.bodies import body_frames
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import random_states

PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())


def test_import_does_not_pull_in_sympy():
    code = (
        "import sys, pkmflex as pf; r = pf.Manipulator.paper_case('two');"
        "r.actuator_forces([0, 0.4, 0], [0, 0, 0], [0, 0, 0]);"
        "r.deformation([0, 0.4, 0], [0, 0, 0], [0, 0, 0]);"
        "print('sympy' in sys.modules)"
    )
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
    np.testing.assert_array_equal(
        robot.actuator_forces(p[3], pd[3], pdd[3]), robot.actuator_forces(p, pd, pdd)[3]
    )


def test_paper_cases():
    assert pf.Manipulator.paper_case("none").actuators == ("q1", "q2", "l2")
    assert pf.Manipulator.paper_case("one").actuators == ("q1", "q2", "l1", "l2")
    assert pf.Manipulator.paper_case("two").actuators == ("q1", "q2", "l1", "l2", "l3")
    with pytest.raises(ValueError, match="unknown case"):
        pf.Manipulator.paper_case("three")
    with pytest.raises(ValueError, match="unknown actuator"):
        pf.Manipulator(pf.Parameters.paper(), actuators=("q1", "q2", "l4"))


def _diff(f, p, v, h):
    """Derivative of f along v at p by 4th-order central differences."""
    return (8 * (f(p + h * v) - f(p - h * v)) - f(p + 2 * h * v) + f(p - 2 * h * v)) / (12 * h)


@PARAMS
@pytest.mark.parametrize("strut, less", [(3, "one"), (1, ("q1", "q2", "l2", "l3"))])
def test_absent_strut_removes_exactly_its_two_parts(par, strut, less):
    """A machine with strut i minus the same machine without it is strut i alone: its weight in
    G and its kinetic energy in M, both from the independent body model
    (tests/reference/bodies.py)."""
    more = pf.Manipulator.paper_case("two", par)
    less = (
        pf.Manipulator.paper_case(less, par)
        if isinstance(less, str)
        else pf.Manipulator(par, actuators=less)
    )
    p, pd, _ = random_states(30, seed=31, robot=more)
    parts = (f"upper{strut}", f"lower{strut}")

    def V(pp):
        frames = body_frames(par, pp)
        return sum(frames[n][3] * par.g * frames[n][1] for n in parts)

    h = 1e-4
    grad = np.column_stack([_diff(V, p, e, h) for e in np.eye(3)])
    np.testing.assert_allclose(
        more.gravity_forces(p) - less.gravity_forces(p),
        grad,
        rtol=1e-9,
        atol=1e-9 * np.abs(grad).max(),
    )

    # kinetic energy of the strut at velocity pd: body velocities by differences along p + t pd
    frames = body_frames(par, p)
    T = 0.0
    for n in parts:
        _, _, _, m, Ic = frames[n]
        vx, vy, om = (_diff(lambda pp: body_frames(par, pp)[n][k], p, pd, h) for k in range(3))
        T = T + 0.5 * m * (vx**2 + vy**2) + 0.5 * Ic * om**2
    dM = more.mass_matrix(p) - less.mass_matrix(p)
    np.testing.assert_allclose(0.5 * np.einsum("ni,nij,nj->n", pd, dM, pd), T, rtol=1e-9)


def test_parameters_validation_names_the_field():
    par = pf.Parameters.paper()
    assert par.replace(mN=200.0).mN == 200.0
    assert par.mN == 150.0  # frozen: the original is unchanged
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


@PARAMS
def test_unreachable_pose_names_the_sample(par):
    robot = pf.Manipulator.paper_case("two", par)
    p, pd, pdd = random_states(10, seed=32, robot=robot)
    p[6, 0] = 2.0  # |x - c_1| > L_1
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


@PARAMS
def test_singular_active_jacobian_is_refused(par):
    """For the non-redundant machine, J_a is singular when strut 2 is parallel to the platform."""
    robot = pf.Manipulator.paper_case("none", par)
    x, y = 0.1, 0.4

    def f(a):  # sin(phi_2 - alpha): J[l2, alpha] = -l0 sin(phi_2 - alpha)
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
    pf.Manipulator.paper_case("two", par).actuator_forces(p, np.zeros((2, 3)), np.zeros((2, 3)))


def test_manipulator_state_is_read_only():
    """The kernels' parameter vector is built once: the inputs it comes from cannot change."""
    robot = pf.Manipulator.paper_case("one")
    for name, value in (
        ("params", pf.Parameters.paper().replace(mN=1.0)),
        ("actuators", ("q1",)),
        ("cond_max", 10.0),
    ):
        with pytest.raises(AttributeError):
            setattr(robot, name, value)
    robot.active[0] = 0.0  # a copy: the machine keeps its actuators
    assert robot.active[0] == 1.0


def test_a_results_repr_is_one_short_line_of_shapes_and_ranges():
    """Truth: NumPy's own min and max of the arrays, and the length of the repr of the arrays
    it replaces."""
    robot = pf.Manipulator.paper_case("two")
    res = pf.simulate(robot, pf.paper_trajectory(20001))
    text = repr(res)
    assert "\n" not in text and len(text) < 700, text
    assert text.startswith("SimulationResult(t=<(20001,) in [0, ")
    lo, hi = res.tau.min(), res.tau.max()
    assert f"tau=<(20001, 5) in [{lo:.4g}, {hi:.4g}]>" in text
    assert str(res) == text
    bad = pf.model.results.Deformation(
        np.array([1.0, np.nan]), np.zeros((2, 3)), np.zeros((2, 3)), np.ones((2, 3)), np.zeros(5)
    )
    assert "d_alpha=<(2,) in [1, 1], 1 not finite>" in repr(bad)


def test_error_messages_show_numbers_not_numpy_reprs():
    """Truth: the numbers typed; NumPy's own repr (``np.float64(2.5)``) is what must not show."""
    from pkmflex.model.errors import shown

    assert shown(np.float64(2.5)) == "2.5" and shown(np.int64(3)) == "3"
    assert shown(np.arange(3.0)) == "[0.0, 1.0, 2.0]" and shown("min-norm") == "'min-norm'"
    assert shown(np.zeros((4, 5))) == "an array of shape (4, 5)"
    with pytest.raises(ValueError, match=r"got 2\.5$"):
        pf.random_states(np.float64(2.5))
    with pytest.raises(ValueError, match=r"got 'X'$"):
        pf.simulate(pf.Manipulator.paper_case("two"), pf.paper_trajectory(11), at="X")
