"""The compiled pose checks against the NumPy checks they replace, sample by sample.

The checks are emitted with the kernels (``derive/codegen/pose_checks.py``): the column pass
``pkmflex.engine.poses.pose_codes`` and the reason code the public API's row kernels (the
``_checked`` twins) write as they go. Both must give every sample the reason code that the
NumPy checks of ``pose_reference`` (``reach_codes`` followed by ``joint_codes``, after the
finiteness of the inputs) give it, for every combination of the column and telescopic checks, on
poses chosen to fail each check (and several at once, where the order decides), with NaN and inf
among the values; and ``singular_candidates`` must count exactly the valid samples that
``poses.singular_codes`` examines.
"""

import numpy as np
import pytest
from pkmflex.generated import chain, dynamics
from reference import pose_reference as ref

import pkmflex as pf
from pkmflex.engine import kernels, layout, poses, validity


@pytest.mark.parametrize("module", [chain, dynamics])
def test_the_codes_are_those_of_validation(module):
    names = {
        "NONFINITE": poses.NONFINITE,
        "ALPHA_RANGE": poses.ALPHA_RANGE,
        "UNREACHABLE": poses.UNREACHABLE,
        "ZERO_STRUT": poses.ZERO_STRUT,
        "OFF_COLUMN": poses.OFF_COLUMN,
        "BAD_RESULT": poses.BAD_RESULT,
        "TELESCOPIC": poses.TELESCOPIC,
    }
    assert {k: getattr(module, "_" + k) for k in names} == names


def _poses(params, n, seed):
    """Poses over and beyond the reach, some at the reach limits, on a strut's base, with
    |alpha| beyond ALPHA_MAX, huge coordinates and non-finite values."""
    rng = np.random.default_rng(seed)
    lo, hi = params.d / 2 - params.L2, -params.d / 2 + params.L1
    x = rng.uniform(lo - 0.2, hi + 0.2, n)
    x[::17] = lo
    x[1::17] = hi
    y = rng.uniform(-0.5, 2.0 * params.H, n)
    a = rng.uniform(-1.5, 1.5, n)
    a[::23] = 2e6
    P = np.stack([x, y, a])
    P[:, 5::41] = 1e200
    P[1, 7::53] = np.nan
    P[0, 9::59] = np.inf
    return np.ascontiguousarray(P)


@pytest.mark.parametrize("columns", [False, True])
@pytest.mark.parametrize("struts", [None, (True, True, False), (True, True, True)])
@pytest.mark.parametrize("case", ["none", "two"])
def test_pose_codes_equal_the_numpy_checks(columns, struts, case):
    robot = pf.Manipulator.paper_case(case)
    params = robot.params
    n = 4000
    P = _poses(params, n, seed=7)
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    with np.errstate(all="ignore"):
        kernels.inverse_kinematics(P, robot._theta, q, bsc, psc)
    # strut lengths at zero and q on the column limits, where the comparisons decide
    q[2, 11::61] = 0.0
    q[0, 13::67] = params.H - params.h
    q[1, 15::71] = 0.0
    q[3, 17::73] = np.nan
    cos_beta = np.ascontiguousarray(bsc[1::2])
    start = np.zeros(n, dtype=np.int8)
    start[3::29] = poses.NONFINITE  # a reason given earlier stays
    mask = None if struts is None else np.array(struts)
    want = start.copy()
    with np.errstate(invalid="ignore"):
        ref.reach_codes(params, P, want)
        ref.joint_codes(params, q, want, columns, cos_beta, mask)
    lim = poses.limits(params, poses.ALPHA_MAX, poses.STRUT_MIN, columns, mask)
    got = start.copy()
    cond = np.random.default_rng(1).uniform(0.0, 2e16, n)
    cond[19::31] = np.nan
    poses.pose_codes(P, q, cos_beta, lim, got)
    suspects = poses.singular_candidates(cond, 1e8, got)
    np.testing.assert_array_equal(got, want)
    counts = np.bincount(want, minlength=len(poses.REASONS))
    expected = [poses.VALID, poses.NONFINITE, poses.ALPHA_RANGE]
    expected += [poses.UNREACHABLE, poses.ZERO_STRUT, poses.BAD_RESULT]
    expected += [poses.OFF_COLUMN] if columns else []
    assert all(counts[c] > 0 for c in expected), counts
    if struts is not None and case == "two":
        assert counts[poses.TELESCOPIC] > 0
    with np.errstate(invalid="ignore"):
        examined = ~(np.sqrt(cond) <= 1e8) & (want == poses.VALID)
    assert suspects == int(examined.sum()) > 0


def _reference(params, inputs, q, cos_beta, columns, mask):
    """The codes of the NumPy checks: a non-finite input (``np.isfinite`` on ``inputs``, each
    (3, n)), then the pose checks."""
    want = np.zeros(q.shape[1], dtype=np.int8)
    want[~np.isfinite(np.vstack(inputs)).all(axis=0)] = poses.NONFINITE
    with np.errstate(invalid="ignore"):
        ref.reach_codes(params, inputs[0], want)
        ref.joint_codes(params, q, want, columns, cos_beta, mask)
    return want


@pytest.mark.parametrize("columns", [False, True])
@pytest.mark.parametrize("struts", [None, (True, True, True)])
@pytest.mark.parametrize("case", ["none", "two"])
def test_the_row_kernels_write_the_codes_of_the_numpy_checks(columns, struts, case):
    """The code each ``_checked`` row kernel writes against the NumPy checks on the inverse
    kinematics kernel's q and cos(beta) (a separate kernel, its CSE different: the poses on the
    reach limits, where cos(beta) is 0 up to rounding, are left out)."""
    robot = pf.Manipulator.paper_case(case)
    params = robot.params
    P = _poses(params, 4000, seed=8)
    keep = np.ones(P.shape[1], bool)
    keep[::17] = keep[1::17] = False
    P = np.ascontiguousarray(P[:, keep])
    n = P.shape[1]
    rng = np.random.default_rng(9)
    pd, pdd, f = rng.normal(0, 1, (3, n)), rng.normal(0, 8, (3, n)), rng.normal(0, 500, (3, n))
    pd[2, 21::79] = np.nan
    pdd[0, 25::83] = -np.inf
    f[1, 27::89] = np.inf
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    with np.errstate(all="ignore"):
        kernels.inverse_kinematics(P, robot._theta, q, bsc, psc)
    cos_beta = np.ascontiguousarray(bsc[1::2])
    mask = None if struts is None else np.array(struts)
    lim = poses.limits(params, poses.ALPHA_MAX, poses.STRUT_MIN, columns, mask)
    R = layout.records
    for kernel, widths, inputs, extra in (
        (kernels.full_chain_checked, (5, 1, 1), (P, pd, pdd, f), [robot.active]),
        (kernels.deformation_chain_checked, (5, 3, 3, 3, 1, 1), (P, pd, pdd, f), [robot.active]),
        (kernels.generalized_forces_checked, (3,), (P, pd, pdd), []),
    ):
        want = _reference(params, inputs, q, cos_beta, columns, mask)
        counts = np.bincount(want, minlength=len(poses.REASONS))
        assert counts[poses.NONFINITE] > 0 and counts[poses.UNREACHABLE] > 0, counts
        assert counts[poses.VALID] > 0, counts
        got = np.full(n, -1, dtype=np.int8)
        rows = [np.ascontiguousarray(a.T) for a in inputs]
        outs = [np.empty((n, k)) for k in widths]
        with np.errstate(all="ignore"):
            kernel(*map(R, rows), robot.theta, *extra, lim, *map(R, outs), got)
            # a valid sample is flagged where an output is not finite, and for the deformation
            # twin also outside the small-deformation model (the next tests)
            flag = ~np.all([np.isfinite(o).all(axis=1) for o in outs], axis=0)
            if kernel is kernels.deformation_chain_checked:
                flag |= validity.outside(params, outs[4][:, 0], outs[1], outs[2])
        want = np.where((want == poses.VALID) & flag, poses.TO_CONFIRM, want)
        np.testing.assert_array_equal(got, want, err_msg=kernel.__name__)


@pytest.mark.parametrize("case", ["two", "one"])
def test_the_row_kernels_flag_the_samples_whose_outputs_the_runtime_confirms(case):
    """On poses every check passes, a row kernel writes ``TO_CONFIRM`` exactly where an output
    is not finite (rates so large that the velocity products overflow) or sqrt(cond) exceeds
    lim's cond_max (set to the median here, so half the samples), and keeps a non-finite
    input's code."""
    robot = pf.Manipulator.paper_case(case)
    n = 3000
    p, pd, pdd = pf.random_states(n, seed=12, robot=robot)
    pd[5::97] = 1e160  # finite, but its square is not
    pdd[7::101, 1] = np.nan
    f = np.random.default_rng(13).normal(0, 500, (n, 3))
    R = layout.records
    for kernel, widths, inputs, extra, has_cond in (
        (kernels.full_chain_checked, (5, 1, 1), (p, pd, pdd, f), [robot.active], True),
        (
            kernels.deformation_chain_checked,
            (5, 3, 3, 3, 1, 1),
            (p, pd, pdd, f),
            [robot.active],
            True,
        ),
        (kernels.generalized_forces_checked, (3,), (p, pd, pdd), [], False),
    ):
        outs = [np.empty((n, k)) for k in widths]
        code = np.zeros(n, np.int8)
        lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None)
        with np.errstate(all="ignore"):
            kernel(*map(R, inputs), robot.theta, *extra, lim, *map(R, outs), code)
        cond = outs[-1][:, 0] if has_cond else np.zeros(n)
        cond_max = float(np.median(np.sqrt(cond))) if has_cond else 1e8
        lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None, cond_max)
        with np.errstate(all="ignore"):
            kernel(*map(R, inputs), robot.theta, *extra, lim, *map(R, outs), code)
            finite = np.all([np.isfinite(o).all(axis=1) for o in outs], axis=0)
            far = np.sqrt(cond) <= cond_max
        want = np.where(finite & far, poses.VALID, poses.TO_CONFIRM).astype(np.int8)
        want[7::101] = poses.NONFINITE
        assert (~finite).sum() >= n // 97 and (want == poses.TO_CONFIRM).sum() > (
            n // 3 if has_cond else n // 100
        )
        np.testing.assert_array_equal(code, want, err_msg=kernel.__name__)


def test_the_deformation_twin_flags_the_samples_outside_the_small_deformation_model():
    """With the small-deformation limits of lim set to the medians of |d_alpha| and of the
    strain bound (``pkmflex.engine.validity.strain``, NumPy), the deformation twin flags exactly the
    samples beyond either (``validity``'s test), and none with the real limits."""
    robot = pf.Manipulator.paper_case("two")
    n = 2000
    p, pd, pdd = pf.random_states(n, seed=14, robot=robot)
    f = np.random.default_rng(15).normal(0, 2000, (n, 3))
    R = layout.records
    outs = [np.empty((n, k)) for k in (5, 3, 3, 3, 1, 1)]
    code = np.zeros(n, np.int8)
    lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None)
    args = (*map(R, (p, pd, pdd, f)), robot.theta, robot.active)
    kernels.deformation_chain_checked(*args, lim, *map(R, outs), code)
    tau, u, uj, _, d_alpha, _ = outs
    assert not validity.outside(robot.params, d_alpha[:, 0], u, uj).any()
    assert (code == 0).all()
    e = validity.strain(robot.params, u, uj)
    low = lim.copy()
    low[13], low[17] = np.median(np.abs(d_alpha)), np.median(e)
    kernels.deformation_chain_checked(*args, low, *map(R, outs), code)
    outside = (np.abs(d_alpha[:, 0]) > low[13]) | (e > low[17])
    assert 0.5 * n < outside.sum() < 0.9 * n
    np.testing.assert_array_equal(code, np.where(outside, poses.TO_CONFIRM, 0))
