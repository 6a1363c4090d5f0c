"""Properties over the whole reachable workspace, with hypothesis.

Poses are drawn from the reachable workspace of the paper's machine (both links reach, struts of
non-zero length, sliders on their columns, the active Jacobian well conditioned); rates and
accelerations at random. The profile is set in conftest.py: "ci" (derandomized, the default) or
"long" (HYPOTHESIS_PROFILE=long).
"""
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

import pkmflex as pf

CASES = ("none", "one", "two")
ROBOTS = {c: pf.Manipulator.paper_case(c) for c in CASES}
PAR = pf.Parameters.paper()
# reachable: |x -+ d/2| < L_i gives |x| < L - d/2 = 0.565 m; keep 0.015 m off the boundary,
# where 1/cos(beta_i) makes finite differences meaningless
X_MAX = min(PAR.L1, PAR.L2) - PAR.d / 2 - 0.015


def _real(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


poses = st.tuples(_real(-X_MAX, X_MAX), _real(-0.5, 1.6), _real(-1.0, 1.0)).map(np.array)
rates = st.tuples(_real(-2.0, 2.0), _real(-2.0, 2.0), _real(-3.0, 3.0)).map(np.array)
accels = st.tuples(_real(-20.0, 20.0), _real(-20.0, 20.0), _real(-30.0, 30.0)).map(np.array)
wrenches = st.tuples(_real(-5e3, 5e3), _real(-5e3, 5e3), _real(-1e3, 1e3)).map(np.array)
cases = st.sampled_from(CASES)


@pytest.fixture(autouse=True, scope="module")
def one_thread():
    """Single samples: the kernels' thread pool only adds start-up latency."""
    import numba
    n = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(n)


def usable(robot, p, cond_max=1e4):
    """Assume a pose valid for ``robot`` with a well conditioned active Jacobian."""
    rep = robot.check_poses(p, check_columns=True)
    assume(bool(rep))
    Ja = robot.jacobian(p)[robot.active > 0]
    assume(np.linalg.cond(Ja) < cond_max)


def mirror(v):
    """Mirror about X = 0: (x, y, alpha) -> (-x, y, -alpha); also rates and wrenches."""
    return v * np.array([-1.0, 1.0, -1.0])


@given(p=poses)
def test_jacobian_matches_central_differences_of_the_inverse_kinematics(p):
    robot = ROBOTS["two"]
    usable(robot, p)
    h = 1e-6
    fd = np.column_stack([(robot.inverse_kinematics(p + h * e).q
                           - robot.inverse_kinematics(p - h * e).q) / (2 * h) for e in np.eye(3)])
    J = robot.jacobian(p)
    # truncation O(h^2 q''') plus rounding O(eps |q| / h)
    np.testing.assert_allclose(J, fd, rtol=0, atol=2e-7 * max(1.0, np.abs(J).max()))


@given(case=cases, p=poses, pd=rates, pdd=accels)
def test_generalized_force_matches_the_lagrange_derivation(lagrange, case, p, pd, pdd):
    fQ, fM, _, _ = lagrange
    robot = ROBOTS[case]
    usable(robot, p)
    Q = robot.generalized_forces(p, pd, pdd)
    Q_lag = np.array(fQ(*p, *pd, *pdd, *robot.theta), dtype=float)
    np.testing.assert_allclose(Q, Q_lag, rtol=0, atol=1e-10 * np.abs(Q_lag).max())
    M_lag = np.array(fM(*p, *pd, *pdd, *robot.theta), dtype=float).reshape(3, 3)
    M = robot.mass_matrix(p)
    np.testing.assert_allclose(M, M_lag, rtol=0, atol=1e-10 * np.abs(M_lag).max())


@given(case=cases, p=poses)
def test_mass_matrix_is_symmetric_positive_definite(case, p):
    robot = ROBOTS[case]
    usable(robot, p)
    M = robot.mass_matrix(p)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    w = np.linalg.eigvalsh(M)
    # the platform alone (150 kg, 10.12 kg m^2 about A) already bounds M from below
    assert w.min() > 0.0, w


@given(case=cases, p=poses, pd=rates, pdd=accels, f=wrenches,
       size=_real(1e-2, 1e3), turn=_real(-np.pi, np.pi))
def test_minimum_norm_distribution_is_optimal(case, p, pd, pdd, f, size, turn):
    robot = ROBOTS[case]
    usable(robot, p)
    act = robot.active > 0
    tau = robot.actuator_forces(p, pd, pdd, f_ext=f)
    Q = robot.generalized_forces(p, pd, pdd)
    Ja = robot.jacobian(p)[act]
    scale = np.abs(Q - f).max() + 1.0
    np.testing.assert_allclose(Ja.T @ tau[act], Q - f, rtol=0, atol=1e-9 * scale)
    assert np.all(tau[~act] == 0.0)
    k = int(act.sum())
    if k == 3:                                  # non-redundant: the solution is unique
        np.testing.assert_allclose(tau[act], np.linalg.solve(Ja.T, Q - f), rtol=0,
                                   atol=1e-9 * np.abs(tau).max())
        return
    null = np.linalg.svd(Ja.T)[2][3:]           # orthonormal basis of null(J_a^T), (k - 3, k)
    n = size * np.array([np.cos(turn), np.sin(turn)])[: k - 3] @ null
    other = tau[act] + n
    np.testing.assert_allclose(Ja.T @ other, Q - f, rtol=0, atol=1e-9 * (scale + np.abs(n).max()))
    assert np.linalg.norm(other) > np.linalg.norm(tau[act])
    # the minimum-norm solution has no component in the null space
    assert np.abs(null @ tau[act]).max() <= 1e-9 * np.abs(tau).max()


@pytest.mark.parametrize("case", ("one", "two"))
@given(p=poses, pd=rates, pdd=accels, f=wrenches)
def test_mirror_symmetry(case, p, pd, pdd, f):
    """The paper's parameters are symmetric about X = 0: mirrored states give mirrored forces."""
    robot = ROBOTS[case]
    usable(robot, p)
    usable(robot, mirror(p))
    Q = robot.generalized_forces(p, pd, pdd)
    Qm = robot.generalized_forces(mirror(p), mirror(pd), mirror(pdd))
    np.testing.assert_allclose(Qm, mirror(Q), rtol=0, atol=1e-9 * np.abs(Q).max())
    swap = [1, 0, 3, 2, 4]                      # sliders 1 <-> 2, struts 1 <-> 2, strut 3 kept
    tau = robot.actuator_forces(p, pd, pdd, f_ext=f)
    taum = robot.actuator_forces(mirror(p), mirror(pd), mirror(pdd), f_ext=mirror(f))
    np.testing.assert_allclose(taum, tau[swap], rtol=0, atol=1e-9 * np.abs(tau).max())
    d = robot.deformation(p, pd, pdd, f_ext=f)
    dm = robot.deformation(mirror(p), mirror(pd), mirror(pdd), f_ext=mirror(f))
    np.testing.assert_allclose(dm.d_alpha, -d.d_alpha, rtol=0, atol=1e-9 * abs(d.d_alpha) + 1e-20)
    np.testing.assert_allclose(dm.u, d.u[[1, 0, 2]], rtol=0, atol=1e-9 * np.abs(d.u).max())


@given(case=cases, p=poses)
def test_force_at_rest_is_the_gradient_of_the_potential_energy(lagrange, case, p):
    _, _, _, fV = lagrange
    robot = ROBOTS[case]
    usable(robot, p)
    zero = np.zeros(3)
    h = 1e-5

    def V(pp):
        return float(fV(*pp, *zero, *zero, *robot.theta))

    grad = np.array([(V(p + h * e) - V(p - h * e)) / (2 * h) for e in np.eye(3)])
    Q = robot.generalized_forces(p, zero, zero)
    np.testing.assert_allclose(Q, grad, rtol=0, atol=1e-6 * np.abs(grad).max())
    np.testing.assert_allclose(robot.gravity_forces(p), Q, rtol=0, atol=1e-12 * np.abs(Q).max())


@given(case=cases, p=poses, pd=rates, pdd=accels, f1=wrenches, f2=wrenches, a=_real(-2.0, 3.0))
def test_deformation_is_affine_in_the_external_wrench(case, p, pd, pdd, f1, f2, a):
    robot = ROBOTS[case]
    usable(robot, p)
    d1 = robot.deformation(p, pd, pdd, f_ext=f1)
    d2 = robot.deformation(p, pd, pdd, f_ext=f2)
    da = robot.deformation(p, pd, pdd, f_ext=a * f1 + (1 - a) * f2)
    for name in ("d_alpha", "u", "u_joint", "tau"):
        v1, v2, va = (np.asarray(getattr(d, name)) for d in (d1, d2, da))
        scale = max(np.abs(v1).max(), np.abs(v2).max(), np.abs(va).max())
        np.testing.assert_allclose(va, a * v1 + (1 - a) * v2, rtol=0, atol=1e-9 * scale + 1e-300,
                                   err_msg=name)
    # the joint deformation depends on accelerations and gravity only, not on f_ext
    np.testing.assert_array_equal(d1.u_joint, d2.u_joint)
