"""The per-sample pose checks of :mod:`pkmflex.validation` in one compiled pass over a chunk.

:func:`pose_codes` gives each sample of a chunk the reason code of the first pose check it
fails, in the order of :mod:`pkmflex.validation` (``alpha out of range``, ``unreachable``, a
non-finite strut length, ``zero strut length``, ``slider off column``, ``strut out of
telescopic range``), exactly as the NumPy checks it replaced did (they are its reference in
``tests/pose_reference.py``), and counts the samples whose estimated condition number calls for
the exact check of ``singular``. One pass over the chunk's columns instead of a dozen NumPy
temporaries: 1.2 against 3.5 ns per sample for these checks and the singularity count
(measured at N = 1e6, one thread).

Self-contained (no project imports) so that Numba's cache stays valid; the reason codes are
those of :data:`pkmflex.validation.REASONS` (tested).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from numba import njit

ALPHA_RANGE, UNREACHABLE, ZERO_STRUT, OFF_COLUMN, BAD_RESULT, TELESCOPIC = 2, 3, 4, 5, 7, 8


def limits(params, alpha_max, strut_min, columns, struts):
    """:func:`_limits`, remembered per setting (``struts``: None or a (3,) bool array)."""
    key = None if struts is None else tuple(bool(s) for s in struts)
    return _limits(params, alpha_max, strut_min, bool(columns), key)


@functools.lru_cache(maxsize=64)
def _limits(params, alpha_max, strut_min, columns, struts):
    """The (12,) float vector of :func:`pose_codes`: the reach interval of x, ``alpha_max``,
    ``strut_min``, ``H - h``, 1.0 with the column check (0.0 without), the telescopic ranges of
    struts 1-3 (lower, upper; ``[-inf, inf]`` for a strut not checked, which every length that
    passes the finiteness check before it meets)."""
    v = np.empty(12)
    v[0], v[1] = params.d / 2 - params.L2, -params.d / 2 + params.L1
    v[2], v[3] = alpha_max, strut_min
    v[4] = params.H - params.h
    v[5] = 1.0 if columns else 0.0
    for i in range(3):
        a, b = getattr(params, f"l{i + 1}1"), getattr(params, f"l{i + 1}2")
        on = struts is not None and struts[i]
        v[6 + i] = max(a, b) if on else -np.inf
        v[9 + i] = a + b if on else np.inf
    v.flags.writeable = False  # shared by every call with the same setting
    return v


@njit(cache=True, error_model="numpy")
def pose_codes(P, q, cos_beta, lim, cond, cond_max, code):
    """Reason codes of the pose checks, in place; return the number of samples still valid whose
    ``sqrt(cond)`` exceeds ``cond_max`` (or is NaN): the candidates of ``singular``.

    Parameters
    ----------
    P : (3, m) poses; q : (5, m) joint coordinates q1, q2, l1, l2, l3 (m); cos_beta : (2, m)
    lim : (12,) from :func:`limits`
    cond : (m,) condF(J_a^T J_a), or (0,) for no singularity count
    cond_max : float
    code : (m,) int8, 0 where no earlier check failed; written
    """
    m = P.shape[1]
    x_lo, x_hi, alpha_max, strut_min, top = lim[0], lim[1], lim[2], lim[3], lim[4]
    unchecked = lim[5] == 0.0
    t1, t2, t3, u1, u2, u3 = lim[6], lim[7], lim[8], lim[9], lim[10], lim[11]
    for j in range(m):
        x = P[0, j]
        a = P[2, j]
        q1, q2, l1, l2, l3 = q[0, j], q[1, j], q[2, j], q[3, j], q[4, j]
        reach = (x > x_lo) & (x < x_hi) & (cos_beta[0, j] > 0.0) & (cos_beta[1, j] > 0.0)
        finite = (l1 < np.inf) & (l2 < np.inf) & (l3 < np.inf)
        length = (l1 > strut_min) & (l2 > strut_min) & (l3 > strut_min)
        column = unchecked | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
        tele = (l1 >= t1) & (l1 <= u1) & (l2 >= t2) & (l2 <= u2) & (l3 >= t3) & (l3 <= u3)
        c = code[j]
        # the order of pkmflex.validation: the first failing check gives the reason
        r = TELESCOPIC if not tele else 0
        r = OFF_COLUMN if not column else r
        r = ZERO_STRUT if not length else r
        r = BAD_RESULT if not finite else r
        r = UNREACHABLE if not reach else r
        r = ALPHA_RANGE if not (abs(a) <= alpha_max) else r
        code[j] = c if c != 0 else r
    suspects = 0
    if cond.shape[0] == m:
        for j in range(m):
            suspects += (code[j] == 0) & (not (math.sqrt(cond[j]) <= cond_max))
    return suspects
