"""The per-sample pose checks, copied into the modules of ``generated/`` whose kernels the public
API runs.

Each sample gets the reason code of the first pose check it fails, in the order of
``pkmflex.validation`` (``alpha out of range``, ``unreachable``, a non-finite strut length,
``zero strut length``, ``slider off column``, ``strut out of telescopic range``), after a
non-finite input. The row kernels (``layout="rows"``) call :func:`_pose_reason` on the values
they hold in registers and write the code as they go, so no pass over the chunk is needed for
the checks; :func:`pose_codes` is the same check as a pass over ``(k, m)`` columns, for the
other kernels. The row kernels also flag, with :func:`_result_reason`, every sample the pose
checks pass but whose outputs the runtime must look at (not finite, or a condition estimate
above the limit, or with :func:`_validity_reason` a deformation beyond the small-deformation
limits of ``pkmflex.validity``), so that a chunk whose codes are all 0 needs no pass after the
kernel either, and a batch with none no small-deformation check
(a count in the kernel, a reduction, makes LLVM interleave the vectorized loop four times
over: 4x the code, and slower). The limits come from ``pkmflex.posecodes.limits``; the codes
are those of ``pkmflex.validation.REASONS`` (tested). The NumPy checks these replaced are their
reference in ``tests/pose_reference.py``.

This file is a template, not a module of the runtime: ``derive/codegen/emit.py`` copies the
text below the first marker line verbatim into every emitted module with row kernels (each
kernel must have its helper in its own file: Numba's cache, keyed by file, sees only changes to
that file), and the column pass after the second marker into ``generated/chain.py`` only, from
where the runtime takes it.

The slots of ``lim`` are named here as in :data:`derive.codegen.description.POSE_LIMITS`, the
order ``generated/machine.py`` gives the runtime: the emitter writes each ``S.<name>`` below the
marker as its slot number and ``N_LIM`` as their count (``helpers.pose_check_text``), so the
checks and the description cannot disagree. The reason codes are checked against
:data:`derive.codegen.description.REASON_CODES` when the text is copied.
"""

import math
from types import SimpleNamespace

import numpy as np
from numba import njit

from ...description import POSE_LIMITS

#: The slot of each limit in ``lim`` (``S.x_min`` is 0), and their count; not copied.
S = SimpleNamespace(**{name: slot for slot, name in enumerate(POSE_LIMITS)})
N_LIM = len(POSE_LIMITS)

# -- copied into generated/ from here ---------------------------------------------------------
#: Reason codes (those of ``pkmflex.validation``).
_NONFINITE, _ALPHA_RANGE, _UNREACHABLE, _ZERO_STRUT, _OFF_COLUMN, _BAD_RESULT, _TELESCOPIC = (
    1, 2, 3, 4, 5, 7, 8,
)  # fmt: skip
#: Not a reason: a sample whose outputs the runtime confirms (``pkmflex.batches``); it becomes
#: 0 or a reason there and is never reported.
_TO_CONFIRM = -1


@njit(inline="always", error_model="numpy")
def _pose_reason(x, alpha, q1, q2, l1, l2, l3, cb1, cb2, nonfinite, lim):
    """The reason code of the first pose check a sample fails, 0 for none.

    ``nonfinite``: 0.0 where every input of the sample is finite; ``lim`` (N_LIM,): the reach
    interval of x, ``alpha_max``, ``strut_min``, ``H - h``, 1.0 with the column check (0.0
    without), the telescopic ranges of struts 1-3 (lower, upper); then ``cond_max`` (for
    :func:`_result_reason`), ``D_ALPHA_MAX``, the reciprocals of the struts' scales and
    ``STRAIN_MAX`` (for :func:`_validity_reason`).
    """
    reach = (x > lim[S.x_min]) & (x < lim[S.x_max]) & (cb1 > 0.0) & (cb2 > 0.0)
    finite = (l1 < np.inf) & (l2 < np.inf) & (l3 < np.inf)
    length = (l1 > lim[S.strut_min]) & (l2 > lim[S.strut_min]) & (l3 > lim[S.strut_min])
    top = lim[S.column_top]
    column = (lim[S.columns] == 0.0) | ((q1 >= 0.0) & (q1 <= top) & (q2 >= 0.0) & (q2 <= top))
    tele = (
        (l1 >= lim[S.l1_lo]) & (l1 <= lim[S.l1_hi]) & (l2 >= lim[S.l2_lo]) & (l2 <= lim[S.l2_hi])
        & (l3 >= lim[S.l3_lo]) & (l3 <= lim[S.l3_hi])
    )  # fmt: skip
    # the first failing check gives the reason
    r = _TELESCOPIC if not tele else 0
    r = _OFF_COLUMN if not column else r
    r = _ZERO_STRUT if not length else r
    r = _BAD_RESULT if not finite else r
    r = _UNREACHABLE if not reach else r
    r = _ALPHA_RANGE if not (abs(alpha) <= lim[S.alpha_max]) else r
    return _NONFINITE if nonfinite != 0.0 else r


@njit(inline="always", error_model="numpy")
def _result_reason(r, result, cond, lim):
    """``r``, or ``_TO_CONFIRM`` where ``r`` is 0 but an output is not finite (``result``, a sum
    of ``v - v`` over the outputs, not 0.0) or ``sqrt(cond)`` is not at most ``lim[S.cond_max]``
    (NaN included): the samples ``pkmflex.posecodes.singular_candidates`` and the outputs'
    finiteness check would single out."""
    confirm = (result != 0.0) | (not (math.sqrt(cond) <= lim[S.cond_max]))
    return _TO_CONFIRM if (r == 0) & confirm else r


@njit(inline="always", error_model="numpy")
def _validity_reason(r, d_alpha, u1, u2, u3, uj1, uj2, uj3, lim):
    """``r``, or ``_TO_CONFIRM`` where ``r`` is 0 but the sample leaves the small-deformation
    model's validity: ``|d_alpha| > lim[S.d_alpha_max]`` or the largest strain bound
    ``(|u_i| + |u_i^J|) * lim[S.l1_inv_scale + i]`` above ``lim[S.strain_max]``, the operations of
    ``pkmflex.validity`` (NaN counts as inside there and here)."""
    e = max(
        (abs(u1) + abs(uj1)) * lim[S.l1_inv_scale],
        max((abs(u2) + abs(uj2)) * lim[S.l2_inv_scale], (abs(u3) + abs(uj3)) * lim[S.l3_inv_scale]),
    )
    outside = (abs(d_alpha) > lim[S.d_alpha_max]) | (e > lim[S.strain_max])
    return _TO_CONFIRM if (r == 0) & outside else r


# -- the column pass, copied into generated/chain.py only, from here ---------------------------
@njit(cache=True, error_model="numpy")
def pose_codes(P, q, cos_beta, lim, code):
    """Reason codes of the pose checks over a chunk of columns, in place.

    Parameters
    ----------
    P : (3, m) poses; q : (5, m) joint coordinates q1, q2, l1, l2, l3 (m); cos_beta : (2, m)
    lim : (N_LIM,) float64, as for :func:`_pose_reason`
    code : (m,) int8, 0 where no earlier check failed; written
    """
    for j in range(P.shape[1]):
        r = _pose_reason(
            P[0, j], P[2, j], q[0, j], q[1, j], q[2, j], q[3, j], q[4, j],
            cos_beta[0, j], cos_beta[1, j], 0.0, lim,
        )  # fmt: skip
        code[j] = code[j] if code[j] != 0 else r
