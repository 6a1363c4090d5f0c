"""Forward dynamics: inverse then forward returns pddot; any tau against an independent solve.

Independent routes: the inverse dynamics (``actuator_forces``, the minimum-norm distribution) and
the Lagrange derivation (derive/reference/lagrange.py) solved with ``numpy.linalg.solve``, with
the actuators' generalized force ``J^T tau`` from joint coordinates written out here and
differentiated by complex steps; both share no code with the forward-dynamics kernel's solve.
"""

import warnings

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf

CASES = ("none", "one", "two")


def _robot(case, params):
    return pf.Manipulator.paper_case(case, params)


def _per_sample_rel(a, ref):
    return np.max(np.abs(a - ref), axis=1) / np.max(np.abs(ref), axis=1)


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_inverse_then_forward_returns_pddot(case, set_name):
    robot = _robot(case, SETS[set_name])
    p, pd, pdd = pf.random_states(1000, seed=70, robot=robot)
    f = np.random.default_rng(71).normal(0.0, 800.0, p.shape)
    tau = robot.actuator_forces(p, pd, pdd, f)
    back = robot.forward_dynamics(p, pd, tau, f)
    assert back.shape == (1000, 3)
    assert _per_sample_rel(back, pdd).max() < 1e-10


def _null_space(J_active):
    """Orthonormal basis (k, k - 3) of the null space of J_a^T, by SVD."""
    u, s, vt = np.linalg.svd(J_active.T)
    return vt[3:].T


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", ("one", "two"))
def test_internal_forces_do_not_act(case, set_name):
    """tau_a + N lambda (N spanning the null space of J_a^T) gives the same pddot."""
    robot = _robot(case, SETS[set_name])
    p, pd, pdd = pf.random_states(300, seed=72, robot=robot)
    tau = robot.actuator_forces(p, pd, pdd)
    J = robot.jacobian(p)
    act = robot.active > 0
    rng = np.random.default_rng(73)
    shifted = tau.copy()
    for n in range(len(p)):
        N = _null_space(J[n][act])
        shifted[n, act] += N @ rng.normal(0.0, 5000.0, N.shape[1])
    assert np.abs(shifted - tau).max() > 1000.0  # really different forces
    back = robot.forward_dynamics(p, pd, shifted)
    assert _per_sample_rel(back, pdd).max() < 1e-10


def joint_coordinates(par, p):
    """(N, 5) q = (q1, q2, l1, l2, l3) from MODEL.md's geometry, written out here (complex
    arguments allowed)."""
    x, y, a = p.T
    bx, by = x - par.l0 * np.sin(a), y + par.l0 * np.cos(a)
    q1 = y + np.sqrt(par.L1**2 - (x + par.d / 2) ** 2)
    q2 = y + np.sqrt(par.L2**2 - (x - par.d / 2) ** 2)
    l1 = np.sqrt((-par.d / 2 - bx) ** 2 + (q1 + par.h - by) ** 2)
    l2 = np.sqrt((par.d / 2 - bx) ** 2 + (q2 + par.h - by) ** 2)
    l3 = np.sqrt(bx**2 + (par.H - by) ** 2)
    return np.column_stack([q1, q2, l1, l2, l3])


def jacobian_cs(par, p, h=1e-30):
    """dq/dp (N, 5, 3) by complex-step differentiation of :func:`joint_coordinates` (exact to
    round-off: no difference is taken)."""
    cols = [joint_coordinates(par, p + 1j * h * e).imag / h for e in np.eye(3)]
    return np.stack(cols, axis=2)


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_any_forces_against_lagrange(lagrange, case, set_name):
    """pddot = M^-1 (J^T tau + Q_ext - Q(p, pdot, 0)) with Lagrange's M and Q, numpy's solve."""
    par = SETS[set_name]
    robot = _robot(case, par)
    ref_model = lagrange(robot.actuators)
    p, pd, _ = pf.random_states(300, seed=74, robot=robot)
    rng = np.random.default_rng(75)
    tau = rng.normal(0.0, 3000.0, (len(p), 5)) * robot.active
    f = rng.normal(0.0, 800.0, p.shape)
    zero = np.zeros_like(p)
    M = ref_model.M(par, p)
    h = ref_model.Q(par, p, pd, zero)
    rhs = np.einsum("nji,nj->ni", jacobian_cs(par, p), tau) + f - h
    ref = np.linalg.solve(M, rhs[..., None])[..., 0]
    got = robot.forward_dynamics(p, pd, tau, f)
    assert _per_sample_rel(got, ref).max() < 1e-10


def _singular_set(lagrange, case, pose):
    """Table 1 with a heavy platform and IN chosen so that Lagrange's M is singular at pose."""
    par = SETS["table1"].replace(mN=1000.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", pf.PkmflexWarning)
        ref_model = lagrange(_robot(case, par).actuators)
    M = np.asarray(ref_model.M(par, pose), dtype=float).reshape(3, 3)
    # det M is affine in IN (which enters M[2, 2] only): the root is IN - det M / det M[:2, :2]
    IN = par.IN - np.linalg.det(M) / np.linalg.det(M[:2, :2])
    assert IN > 0.0
    par = par.replace(IN=IN)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", pf.PkmflexWarning)  # IN below mN (l0/2)^2
        robot = _robot(case, par)
    M = np.asarray(ref_model.M(par, pose), dtype=float).reshape(3, 3)
    assert np.linalg.cond(M) > 1e12
    return robot


@pytest.mark.parametrize("case", CASES)
def test_singular_mass_matrix_is_its_own_reason(lagrange, case):
    pose = np.array([0.05, 0.45, 0.1])
    robot = _singular_set(lagrange, case, pose)
    tau = np.zeros(5)
    with pytest.raises(pf.InvalidSampleError, match="singular mass matrix") as info:
        robot.forward_dynamics(pose, [0.1, 0.0, 0.0], tau)
    assert info.value.index == 0 and info.value.reason.startswith("singular mass matrix")
    p = np.array([[0.0, 0.5, 0.0], pose, [-0.1, 0.4, 0.3]])
    with pytest.raises(pf.InvalidSampleError, match="at sample 1"):
        robot.forward_dynamics(p, np.zeros(3), tau)
    r = robot.forward_dynamics(p, np.zeros(3), tau, on_invalid="mask")
    assert r.valid.tolist() == [True, False, True]
    assert r.counts == {"singular mass matrix": 1}
    assert pf.REASONS[r.report.code[1]] == "singular mass matrix"
    assert np.isnan(r.value[1]).all() and np.isfinite(r.value[[0, 2]]).all()
    # the codes that existed before keep their numbers; the new ones follow them
    assert pf.REASONS[10] == "singular mass matrix" and pf.REASONS[6] == "singular"


def test_shapes_single_and_batch():
    robot = pf.Manipulator.paper_case("one")
    p, pd, pdd = pf.random_states(5, seed=76, robot=robot)
    tau = robot.actuator_forces(p, pd, pdd)
    one = robot.forward_dynamics(p[2], pd[2], tau[2])
    assert one.shape == (3,)
    np.testing.assert_array_equal(one, robot.forward_dynamics(p, pd, tau)[2])
    # one tau for every pose, broadcast
    many = robot.forward_dynamics(p, pd, tau[2])
    np.testing.assert_array_equal(many[2], one)
    assert robot.forward_dynamics(np.empty((0, 3)), np.empty((0, 3)), tau[:0]).shape == (0, 3)


@pytest.mark.parametrize(
    "tau, match",
    [
        (np.zeros(4), r"tau must have shape \(5,\) or \(N, 5\), got \(4,\)"),
        (np.zeros((2, 3)), r"tau must have shape \(5,\) or \(N, 5\)"),
        (np.zeros((3, 5)), "tau has 3 samples, p has 2"),
        ("1,2,3,4,5", "tau must be an array of real numbers"),
    ],
)
def test_bad_tau_is_refused(tau, match):
    robot = pf.Manipulator.paper_case("two")
    p, pd, _ = pf.random_states(2, seed=77, robot=robot)
    with pytest.raises((ValueError, TypeError), match=match):
        robot.forward_dynamics(p, pd, tau)


def test_non_finite_tau_names_the_sample():
    robot = pf.Manipulator.paper_case("two")
    p, pd, _ = pf.random_states(4, seed=78, robot=robot)
    tau = np.full((4, 5), 100.0)
    tau[2, 3] = np.inf
    with pytest.raises(pf.InvalidSampleError, match="tau is not finite at sample 2"):
        robot.forward_dynamics(p, pd, tau)
    r = robot.forward_dynamics(p, pd, tau, on_invalid="mask")
    assert r.valid.tolist() == [True, True, False, True]
    assert r.counts == {"non-finite input": 1}


def test_force_on_an_inactive_actuator_is_refused():
    robot = pf.Manipulator.paper_case("one")  # l3 inactive
    p, pd, _ = pf.random_states(3, seed=79, robot=robot)
    tau = np.zeros((3, 5))
    tau[1, 4] = 250.0
    with pytest.raises(ValueError, match="250 N to the inactive actuator l3 at sample 1"):
        robot.forward_dynamics(p, pd, tau)
    tau[1, 4] = 0.0
    assert np.isfinite(robot.forward_dynamics(p, pd, tau)).all()
