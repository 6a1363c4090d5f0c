"""The pose checks as NumPy array operations: the reference of ``pkmflex.posecodes``.

These are the checks the runtime ran before they became one compiled pass, kept here, written
independently of that pass (whole-array comparisons, one check at a time), as what the pass is
tested against. Each gives ``reason`` to the samples that fail it and have no reason yet, in the
order of :mod:`pkmflex.validation`.
"""

import numpy as np

from pkmflex.engine import poses


def _set(code, bad, reason):
    code[bad & (code == poses.VALID)] = reason


def _set_rows(code, ok, reason):
    """As :func:`_set` for a ``(k, N)`` array ``ok`` of per-row passes."""
    _set(code, ~ok.all(axis=0), reason)


def reach_codes(params, P, code):
    """``|alpha| > ALPHA_MAX``, then a link that cannot reach, ``|x - c_i| >= L_i``."""
    _set(code, ~(np.abs(P[2]) <= poses.ALPHA_MAX), poses.ALPHA_RANGE)
    x = P[0]
    # |x - c_i| < L_i for both links: x in (c2 - L2, c1 + L1), and NaN fails
    lo, hi = params.d / 2 - params.L2, -params.d / 2 + params.L1
    _set(code, ~((x > lo) & (x < hi)), poses.UNREACHABLE)
    return code


def joint_codes(params, q, code, columns, cos_beta, struts=None):
    """A link whose cos(beta_i) rounded to 0, a non-finite or zero strut length, with
    ``columns`` a slider off its column, with ``struts`` ((3,) bool) an active strut outside
    its telescopic range; ``q`` (5, N) = (q1, q2, l1, l2, l3)."""
    _set_rows(code, cos_beta > 0.0, poses.UNREACHABLE)
    lengths = q[2:5]
    _set_rows(code, lengths < np.inf, poses.BAD_RESULT)
    _set_rows(code, lengths > poses.STRUT_MIN, poses.ZERO_STRUT)
    if columns:
        top = params.H - params.h
        _set_rows(code, (q[0:2] >= 0.0) & (q[0:2] <= top), poses.OFF_COLUMN)
    if struts is not None and np.any(struts):
        lo, hi = poses.telescopic_range(params)
        rows = np.flatnonzero(struts)
        lengths = q[2 + rows]
        _set_rows(code, (lengths >= lo[rows, None]) & (lengths <= hi[rows, None]), poses.TELESCOPIC)
    return code
