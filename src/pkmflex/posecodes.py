"""The limits of the per-sample pose checks, and the count of the samples to check for singularity.

The checks themselves are emitted with the kernels (``derive/codegen/pose_checks.py``): the
public API's row kernels write each sample's reason code as they go, and
:func:`pose_codes` is the same check as a pass over a chunk of columns, for the other kernels.
Both give each sample the reason code of the first pose check it fails, in the order of
:mod:`pkmflex.validation`, exactly as the NumPy checks they replaced did (they are their
reference in ``tests/pose_reference.py``). :func:`singular_candidates` counts the samples whose
estimated condition number calls for the exact check of ``singular``. The row kernels flag
those samples themselves, and every sample with a non-finite output, with :data:`TO_CONFIRM`,
which the runtime resets before it runs that check and the outputs' (no reason has this code).

Its compiled functions are self-contained (no project imports but the emitted checks) so that
Numba's cache stays valid; :func:`limits` (plain Python) reads :mod:`pkmflex.validity`'s limits.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from numba import njit

from .generated.chain import _TO_CONFIRM as TO_CONFIRM
from .generated.chain import pose_codes

__all__ = ["TO_CONFIRM", "limits", "pose_codes", "singular_candidates"]


def limits(params, alpha_max, strut_min, columns, struts, cond_max=math.inf):
    """:func:`_limits`, remembered per setting (``struts``: None or a (3,) bool array)."""
    key = None if struts is None else tuple(bool(s) for s in struts)
    return _limits(params, alpha_max, strut_min, bool(columns), key, float(cond_max))


@functools.lru_cache(maxsize=64)
def _limits(params, alpha_max, strut_min, columns, struts, cond_max):
    """The (18,) float vector of the pose checks (``lim``): the reach interval of x, ``alpha_max``,
    ``strut_min``, ``H - h``, 1.0 with the column check (0.0 without), the telescopic ranges of
    struts 1-3 (lower, upper; ``[-inf, inf]`` for a strut not checked, which every length that
    passes the finiteness check before it meets); the ``cond_max`` above which a row kernel
    flags a sample's condition estimate for the exact check (inf: no singularity check); and the
    small-deformation limits of :mod:`pkmflex.validity`, ``D_ALPHA_MAX``, the reciprocals of the
    struts' scales and ``STRAIN_MAX``, beyond which the deformation kernel flags a sample."""
    from . import validity  # the limits the deformation twin flags against

    v = np.empty(18)
    v[0], v[1] = params.d / 2 - params.L2, -params.d / 2 + params.L1
    v[2], v[3] = alpha_max, strut_min
    v[4] = params.H - params.h
    v[5] = 1.0 if columns else 0.0
    for i in range(3):
        a, b = getattr(params, f"l{i + 1}1"), getattr(params, f"l{i + 1}2")
        on = struts is not None and struts[i]
        v[6 + i] = max(a, b) if on else -np.inf
        v[9 + i] = a + b if on else np.inf
    v[12] = cond_max
    v[13] = validity.D_ALPHA_MAX
    v[14:17] = validity.inverse_strut_scale(params)
    v[17] = validity.STRAIN_MAX
    v.flags.writeable = False  # shared by every call with the same setting
    return v


@njit(cache=True, error_model="numpy")
def singular_candidates(cond, cond_max, code):
    """The samples still valid (``code`` 0) whose ``sqrt(cond)`` exceeds ``cond_max`` or is NaN.

    Parameters
    ----------
    cond : (m,) condF(J_a^T J_a), which bounds cond2(J_a)^2 from above
    cond_max : float
    code : (m,) int8 reason codes
    """
    suspects = 0
    for j in range(code.shape[0]):
        suspects += (code[j] == 0) & (not (math.sqrt(cond[j]) <= cond_max))
    return suspects
