"""The pose checks of the family's machines, copied into ``generated/family/struts<n>/chain.py``.

The same checks, in the same order, as the paper's (:file:`pose_checks.py`), for any number of
struts: ``q`` holds the sliders and then every strut, and the struts' telescopic ranges sit in
``lim`` strut by strut, the lower bounds from ``S.l1_lo`` on and the upper ones ``n`` slots
later (``derive.codegen.description.pose_limit_docs``). The family's kernels run on columns, so
this is the column pass only. Each ``S.<name>`` below the marker is written as its slot (those
of the first seven slots, which every machine shares), and the reason codes are checked against
:data:`derive.codegen.description.REASON_CODES` when the text is copied.
"""

from types import SimpleNamespace

import numpy as np
from numba import njit

from ...description import POSE_LIMITS

#: The slot of each limit in ``lim`` (``S.x_min`` is 0); not copied.
S = SimpleNamespace(**{name: slot for slot, name in enumerate(POSE_LIMITS)})

# -- copied into generated/family/ from here --------------------------------------------------
#: Reason codes (those of ``pkmflex.engine.poses.REASONS``).
_NONFINITE, _ALPHA_RANGE, _UNREACHABLE, _ZERO_STRUT, _OFF_COLUMN, _BAD_RESULT, _TELESCOPIC = (
    1, 2, 3, 4, 5, 7, 8,
)  # fmt: skip


@njit(cache=True, error_model="numpy")
def pose_codes(P, q, cos_beta, lim, code):
    """Reason codes of the pose checks over a chunk of columns, in place.

    Parameters
    ----------
    P : (3, m) poses; q : (2 + n, m) joint coordinates q1, q2, l1, ..., ln (m);
    cos_beta : (2, m)
    lim : float64, the limits of ``machine.POSE_LIMITS`` (n struts)
    code : (m,) int8, 0 where no earlier check failed; written
    """
    n = q.shape[0] - 2
    top = lim[S.column_top]
    for j in range(P.shape[1]):
        x, alpha, q1, q2 = P[0, j], P[2, j], q[0, j], q[1, j]
        reach = (x > lim[S.x_min]) & (x < lim[S.x_max]) & (cos_beta[0, j] > 0.0)
        reach &= cos_beta[1, j] > 0.0
        finite, length, tele = True, True, True
        for k in range(n):
            length_k = q[2 + k, j]
            finite &= length_k < np.inf
            length &= length_k > lim[S.strut_min]
            tele &= (length_k >= lim[S.l1_lo + k]) & (length_k <= lim[S.l1_lo + n + k])
        column = (lim[S.columns] == 0.0) | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
        # the first failing check gives the reason
        r = _TELESCOPIC if not tele else 0
        r = _OFF_COLUMN if not column else r
        r = _ZERO_STRUT if not length else r
        r = _BAD_RESULT if not finite else r
        r = _UNREACHABLE if not reach else r
        r = _ALPHA_RANGE if not (abs(alpha) <= lim[S.alpha_max]) else r
        code[j] = code[j] if code[j] != 0 else r
