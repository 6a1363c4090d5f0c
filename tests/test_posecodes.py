"""The compiled pose-check pass against the NumPy checks it replaces, sample by sample.

``pkmflex.posecodes.pose_codes`` must give every sample the reason code that the NumPy checks of
``pose_reference`` (``reach_codes`` followed by ``joint_codes``) give it, for every
combination of the column and telescopic checks, on poses chosen to fail each check (and
several at once, where the order decides), with NaN and inf among the values; and it must count
as singular candidates exactly the valid samples that ``validation.singular_codes`` examines.
"""

import numpy as np
import pose_reference as ref
import pytest

import pkmflex as pf
from pkmflex import kernels, posecodes, validation


def test_the_codes_are_those_of_validation():
    names = {
        "ALPHA_RANGE": validation.ALPHA_RANGE,
        "UNREACHABLE": validation.UNREACHABLE,
        "ZERO_STRUT": validation.ZERO_STRUT,
        "OFF_COLUMN": validation.OFF_COLUMN,
        "BAD_RESULT": validation.BAD_RESULT,
        "TELESCOPIC": validation.TELESCOPIC,
    }
    assert {k: getattr(posecodes, k) for k in names} == names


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
    start[3::29] = validation.NONFINITE  # a reason given earlier stays
    mask = None if struts is None else np.array(struts)
    want = start.copy()
    with np.errstate(invalid="ignore"):
        ref.reach_codes(params, P, want)
        ref.joint_codes(params, q, want, columns, cos_beta, mask)
    lim = posecodes.limits(params, validation.ALPHA_MAX, validation.STRUT_MIN, columns, mask)
    got = start.copy()
    cond = np.random.default_rng(1).uniform(0.0, 2e16, n)
    cond[19::31] = np.nan
    suspects = posecodes.pose_codes(P, q, cos_beta, lim, cond, 1e8, got)
    np.testing.assert_array_equal(got, want)
    counts = np.bincount(want, minlength=len(validation.REASONS))
    expected = [validation.VALID, validation.NONFINITE, validation.ALPHA_RANGE]
    expected += [validation.UNREACHABLE, validation.ZERO_STRUT, validation.BAD_RESULT]
    expected += [validation.OFF_COLUMN] if columns else []
    assert all(counts[c] > 0 for c in expected), counts
    if struts is not None and case == "two":
        assert counts[validation.TELESCOPIC] > 0
    with np.errstate(invalid="ignore"):
        examined = ~(np.sqrt(cond) <= 1e8) & (want == validation.VALID)
    assert suspects == int(examined.sum()) > 0
    assert posecodes.pose_codes(P, q, cos_beta, lim, np.empty(0), 1e8, start.copy()) == 0
