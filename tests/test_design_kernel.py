"""The design_chain kernel: against the unoptimized derivation, and its payload slopes against
the change of the full chain's forces and deformation under a horizontal force at A."""

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex.engine import kernels

sp = pytest.importorskip("sympy")
from derive import model  # noqa: E402
from derive.model.symbols import ACCEL, ACTIVE, PARAMETERS, POSE, RATE, WRENCH  # noqa: E402

N = 200


def _outputs(robot, p, pd, pdd, f):
    n = p.shape[0]
    bufs = [np.empty((k, n)) for k in (5, 2, 5, 5, 1, 1, 1)]
    args = [np.ascontiguousarray(a.T) for a in (p, pd, pdd, f)]
    kernels.design_chain(*args, robot.theta, robot.active, *bufs)
    return bufs


@pytest.mark.parametrize("case", tuple(pf.PAPER_CASES))
@pytest.mark.parametrize("name", list(SETS))
def test_design_chain_equals_unoptimized_derivation(name, case):
    robot = pf.Manipulator.paper_case(case, SETS[name])
    p, pd, pdd = pf.random_states(N, seed=60, robot=robot)
    f = np.random.default_rng(61).normal(0, 1000, (N, 3))
    c = model.build_design()
    outs = (
        [c.pos.q[1], c.pos.q[2], c.pos.l[1], c.pos.l[2], c.pos.l[3], c.pos.cb[1], c.pos.cb[2]]
        + list(c.tau)
        + list(c.tau_fx)
        + [c.deform["d_alpha"], c.d_alpha_fx, c.cond]
    )
    vals = {}
    for syms, arr in ((POSE, p), (RATE, pd), (ACCEL, pdd), (WRENCH, f)):
        vals.update(zip(syms, arr.T))
    vals.update(zip(ACTIVE, robot.active))
    vals.update(zip(PARAMETERS, robot.theta))
    ref = np.array([np.broadcast_to(r, (N,)) for r in c.prog.evaluate(outs, vals)])
    got = np.vstack(_outputs(robot, p, pd, pdd, f))
    scale = np.abs(ref).max(axis=1, keepdims=True) + 1e-300
    # a force at A does not reach the one strut of the non-redundant machine (MODEL.md): its
    # slopes are zero up to round-off there, so slopes are compared on physical scales, 1 N/N
    # and d_alpha's size per 10 kN
    scale[12:17] = np.maximum(scale[12:17], 1.0)
    scale[18] = max(scale[18, 0], np.abs(ref[17]).max() / 1e4)
    err = np.abs(got - ref) / scale
    assert err.max() < 1e-12, (err.max(axis=1), scale.ravel())


@pytest.mark.parametrize("case", tuple(pf.PAPER_CASES))
@pytest.mark.parametrize("name", list(SETS))
def test_payload_slopes_are_the_change_under_a_force_at_A(name, case):
    """tau and d_alpha are affine in Fx: a finite difference of the full chain is the slope."""
    robot = pf.Manipulator.paper_case(case, SETS[name])
    p, pd, pdd = pf.random_states(N, seed=62, robot=robot)
    f = np.random.default_rng(63).normal(0, 1000, (N, 3))
    q, cb, tau, tau_fx, da, da_fx, cond = _outputs(robot, p, pd, pdd, f)
    step = 2500.0
    d0 = robot.deformation(p, pd, pdd, f)
    d1 = robot.deformation(p, pd, pdd, f + [step, 0.0, 0.0])
    np.testing.assert_allclose(tau.T, d0.tau, rtol=1e-13, atol=1e-9)
    fd_tau = (d1.tau - d0.tau) / step
    fd_da = (d1.d_alpha - d0.d_alpha) / step
    assert np.abs(tau_fx.T - fd_tau).max() <= 1e-10 * np.abs(fd_tau).max()
    if case == "none":  # zero up to round-off, see above
        assert np.abs(da_fx).max() <= 1e-15 * np.abs(da).max()
        assert np.abs(fd_da).max() <= 1e-15 * np.abs(da).max()
    else:
        assert np.abs(da_fx[0] - fd_da).max() <= 1e-8 * np.abs(fd_da).max()
    ik = robot.inverse_kinematics(p)
    np.testing.assert_allclose(q.T, ik.q, rtol=1e-15)
    np.testing.assert_allclose(cb.T, np.cos(ik.beta), rtol=1e-14)
    active = robot.active > 0
    assert (tau_fx[~active] == 0).all()
