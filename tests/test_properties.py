"""Properties over drawn machines and states, with hypothesis.

Every test draws a parameter set (:func:`strategies.parameter_sets`: every field independent,
inertias above the parallel-axis bound, g, E0, SA and k varied), a machine and a seed; the state
comes from :func:`pkmflex.random_states` for that machine (reachable, struts of non-zero length,
not singular), and the tests also assume a well conditioned active Jacobian. The profile is set
in conftest.py: "ci" (derandomized, the default) or "long" (HYPOTHESIS_PROFILE=long).
"""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from reference.strategies import actuator_sets, parameter_sets, seeds, states, usable

import pkmflex as pf

# drawn parameter sets draw consistency warnings, which are not under test here
pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")


def _real(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


wrenches = st.tuples(_real(-5e3, 5e3), _real(-5e3, 5e3), _real(-1e3, 1e3)).map(np.array)


@pytest.fixture(autouse=True, scope="module")
def one_thread():
    """Single samples: the kernels' thread pool only adds start-up latency."""
    import numba

    n = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(n)


def machine(par, actuators, seed):
    """(robot, p, pd, pdd): one valid, well conditioned state of the drawn machine."""
    robot = pf.Manipulator(par, actuators=actuators)
    p, pd, pdd = (a[0] for a in states(robot, seed))
    assume(usable(robot, p))
    return robot, p, pd, pdd


def mirror(v):
    """Mirror about X = 0: (x, y, alpha) -> (-x, y, -alpha); also rates and wrenches."""
    return v * np.array([-1.0, 1.0, -1.0])


@given(par=parameter_sets(), seed=seeds)
def test_jacobian_matches_central_differences_of_the_inverse_kinematics(par, seed):
    robot, p, _, _ = machine(par, pf.PAPER_CASES["two"], seed)
    h = 1e-6
    fd = np.column_stack(
        [
            (robot.inverse_kinematics(p + h * e).q - robot.inverse_kinematics(p - h * e).q)
            / (2 * h)
            for e in np.eye(3)
        ]
    )
    J = robot.jacobian(p)
    # truncation O(h^2 q''') plus rounding O(eps |q| / h)
    np.testing.assert_allclose(J, fd, rtol=0, atol=2e-7 * max(1.0, np.abs(J).max()))


@given(par=parameter_sets(), acts=actuator_sets, seed=seeds)
def test_generalized_force_matches_the_lagrange_derivation(lagrange, par, acts, seed):
    robot, p, pd, pdd = machine(par, acts, seed)
    ref = lagrange(acts)
    Q = robot.generalized_forces(p, pd, pdd)
    Q_lag = ref.Q(par, p, pd, pdd)
    np.testing.assert_allclose(Q, Q_lag, rtol=0, atol=1e-10 * np.abs(Q_lag).max())
    M_lag = ref.M(par, p)
    np.testing.assert_allclose(
        robot.mass_matrix(p), M_lag, rtol=0, atol=1e-10 * np.abs(M_lag).max()
    )


@given(par=parameter_sets(), acts=actuator_sets, seed=seeds)
def test_mass_matrix_is_symmetric_positive_definite(par, acts, seed):
    robot, p, _, _ = machine(par, acts, seed)
    M = robot.mass_matrix(p)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    assert np.linalg.eigvalsh(M).min() > 0.0


@given(
    par=parameter_sets(),
    acts=actuator_sets,
    seed=seeds,
    f=wrenches,
    size=_real(1e-2, 1e3),
    turn=_real(-np.pi, np.pi),
)
def test_minimum_norm_distribution_is_optimal(par, acts, seed, f, size, turn):
    robot, p, pd, pdd = machine(par, acts, seed)
    act = robot.active > 0
    tau = robot.actuator_forces(p, pd, pdd, f_ext=f)
    Q = robot.generalized_forces(p, pd, pdd)
    Ja = robot.jacobian(p)[act]
    scale = np.abs(Q - f).max() + 1.0
    np.testing.assert_allclose(Ja.T @ tau[act], Q - f, rtol=0, atol=1e-9 * scale)
    assert np.all(tau[~act] == 0.0)
    k = int(act.sum())
    if k == 3:  # non-redundant: the solution is unique
        np.testing.assert_allclose(
            tau[act], np.linalg.solve(Ja.T, Q - f), rtol=0, atol=1e-9 * np.abs(tau).max()
        )
        return
    null = np.linalg.svd(Ja.T)[2][3:]  # orthonormal basis of null(J_a^T), (k - 3, k)
    n = size * np.array([np.cos(turn), np.sin(turn)])[: k - 3] @ null
    other = tau[act] + n
    np.testing.assert_allclose(Ja.T @ other, Q - f, rtol=0, atol=1e-9 * (scale + np.abs(n).max()))
    assert np.linalg.norm(other) > np.linalg.norm(tau[act])
    # the minimum-norm solution has no component in the null space
    assert np.abs(null @ tau[act]).max() <= 1e-9 * np.abs(tau).max()


@pytest.mark.parametrize("case", ("one", "two"))
@given(par=parameter_sets(symmetric=True), seed=seeds, f=wrenches)
def test_mirror_symmetry(case, par, seed, f):
    """A machine symmetric about X = 0 gives mirrored forces for mirrored states."""
    robot, p, pd, pdd = machine(par, pf.PAPER_CASES[case], seed)
    assume(bool(robot.check_poses(mirror(p))) and usable(robot, mirror(p)))
    Q = robot.generalized_forces(p, pd, pdd)
    Qm = robot.generalized_forces(mirror(p), mirror(pd), mirror(pdd))
    np.testing.assert_allclose(Qm, mirror(Q), rtol=0, atol=1e-9 * np.abs(Q).max())
    swap = [1, 0, 3, 2, 4]  # sliders 1 <-> 2, struts 1 <-> 2, strut 3 kept
    tau = robot.actuator_forces(p, pd, pdd, f_ext=f)
    taum = robot.actuator_forces(mirror(p), mirror(pd), mirror(pdd), f_ext=mirror(f))
    np.testing.assert_allclose(taum, tau[swap], rtol=0, atol=1e-9 * np.abs(tau).max())
    d = robot.deformation(p, pd, pdd, f_ext=f)
    dm = robot.deformation(mirror(p), mirror(pd), mirror(pdd), f_ext=mirror(f))
    np.testing.assert_allclose(dm.d_alpha, -d.d_alpha, rtol=0, atol=1e-9 * abs(d.d_alpha) + 1e-20)
    np.testing.assert_allclose(dm.u, d.u[[1, 0, 2]], rtol=0, atol=1e-9 * np.abs(d.u).max())


@given(par=parameter_sets(), acts=actuator_sets, seed=seeds)
def test_force_at_rest_is_the_gradient_of_the_potential_energy(lagrange, par, acts, seed):
    robot, p, _, _ = machine(par, acts, seed)
    V = lagrange(acts).V
    h = 1e-4  # 4th-order differences
    grad = np.array(
        [
            (
                8 * (V(par, p + h * e) - V(par, p - h * e))
                - V(par, p + 2 * h * e)
                + V(par, p - 2 * h * e)
            )
            / (12 * h)
            for e in np.eye(3)
        ]
    )
    zero = np.zeros(3)
    Q = robot.generalized_forces(p, zero, zero)
    np.testing.assert_allclose(Q, grad, rtol=0, atol=1e-9 * np.abs(grad).max())
    np.testing.assert_allclose(robot.gravity_forces(p), Q, rtol=0, atol=1e-12 * np.abs(Q).max())


@given(
    par=parameter_sets(),
    acts=actuator_sets,
    seed=seeds,
    f1=wrenches,
    f2=wrenches,
    a=_real(-2.0, 3.0),
)
def test_deformation_is_affine_in_the_external_wrench(par, acts, seed, f1, f2, a):
    robot, p, pd, pdd = machine(par, acts, seed)
    d1 = robot.deformation(p, pd, pdd, f_ext=f1)
    d2 = robot.deformation(p, pd, pdd, f_ext=f2)
    da = robot.deformation(p, pd, pdd, f_ext=a * f1 + (1 - a) * f2)
    for name in ("d_alpha", "u", "u_joint", "tau"):
        v1, v2, va = (np.asarray(getattr(d, name)) for d in (d1, d2, da))
        scale = max(np.abs(v1).max(), np.abs(v2).max(), np.abs(va).max())
        np.testing.assert_allclose(
            va, a * v1 + (1 - a) * v2, rtol=0, atol=1e-9 * scale + 1e-300, err_msg=name
        )
    # the joint deformation depends on accelerations and gravity only, not on f_ext
    np.testing.assert_array_equal(d1.u_joint, d2.u_joint)
