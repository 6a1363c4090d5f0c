"""Input checks shared by every entry point: shapes, finiteness, reachability, singularity.

Inputs are converted to float64 structure-of-arrays batches ``(3, N)``; a problem raises
:class:`InvalidSampleError` (a ``ValueError``) that names the argument, the index of the first
bad sample, its value and the reason.
"""
from __future__ import annotations

import numpy as np

#: Default threshold on cond(J_a) above which a pose counts as singular.
COND_MAX = 1.0e8


class InvalidSampleError(ValueError):
    """A sample of a batch is invalid; ``index`` and ``reason`` say which and why."""

    def __init__(self, message, index=None, reason=None):
        super().__init__(message)
        self.index = index
        self.reason = reason


def as_batch(name: str, value, width: int = 3):
    """Return (array (width, N) float64 C-contiguous, single) from ``(width,)`` or ``(N, width)``."""
    if value is None:
        raise TypeError(f"{name} is required")
    try:
        a = np.asarray(value)
    except Exception as exc:                     # ragged lists and the like
        raise ValueError(f"{name} cannot be read as an array: {exc}") from None
    if a.dtype == object or a.dtype.kind not in "biuf":
        try:
            a = a.astype(np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must hold real numbers, got dtype {a.dtype}") from None
    if a.ndim == 1 and a.shape[0] == width:
        single = True
        a = a[None, :]
    elif a.ndim == 2 and a.shape[1] == width:
        single = False
    else:
        raise ValueError(f"{name} must have shape ({width},) or (N, {width}), got {a.shape}")
    a = np.ascontiguousarray(a.T, dtype=np.float64)
    bad = ~np.isfinite(a).all(axis=0)
    if bad.any():
        i = int(np.argmax(bad))
        raise InvalidSampleError(f"{name} is not finite at sample {i}: {a[:, i].tolist()}",
                                 index=i, reason="non-finite input")
    return a, single


def match_batch(name: str, a: np.ndarray, n: int) -> np.ndarray:
    """Broadcast a (k, 1) batch to (k, n); refuse any other mismatch."""
    if a.shape[1] == n:
        return a
    if a.shape[1] == 1:
        return np.ascontiguousarray(np.broadcast_to(a, (a.shape[0], n)))
    raise ValueError(f"{name} has {a.shape[1]} samples, p has {n}")


def _pose_text(P, i):
    x, y, a = P[:, i]
    return f"p = ({x:.6g}, {y:.6g}, {a:.6g})"


def pose_problems(params, P: np.ndarray, q: np.ndarray | None = None):
    """Per-sample reasons a pose is not valid (None where valid), before any kernel runs.

    ``q`` (5, N): joint coordinates from the inverse kinematics, for the strut-length check.
    """
    reasons = np.full(P.shape[1], None, dtype=object)
    x = P[0]
    for i, (c, L) in enumerate(((-params.d / 2, params.L1), (params.d / 2, params.L2)), start=1):
        off = np.abs(x - c)
        bad = (off >= L) & np.equal(reasons, None)
        for j in np.flatnonzero(bad)[:1]:
            reasons[j] = f"unreachable: |x - c{i}| = {off[j]:.6g} m >= L{i} = {L:.6g} m"
        reasons[bad & np.equal(reasons, None)] = f"unreachable by link {i}"
    if q is not None:
        for i in range(3):
            bad = ~(q[2 + i] > 1e-12) & np.equal(reasons, None)
            reasons[bad] = f"strut l{i + 1} has zero length"
    return reasons


def raise_first(name, P, reasons):
    """Raise for the first sample with a reason, if any."""
    bad = np.flatnonzero(~np.equal(reasons, None))
    if bad.size:
        i = int(bad[0])
        raise InvalidSampleError(f"invalid pose at sample {i} ({_pose_text(P, i)}): {reasons[i]}",
                                 index=i, reason=reasons[i])


def check_finite_output(what, P, *arrays):
    """Raise if a kernel produced a non-finite value (a pose the checks above did not catch)."""
    bad = np.zeros(P.shape[1], dtype=bool)
    for a in arrays:
        bad |= ~np.isfinite(a).all(axis=0)
    if bad.any():
        i = int(np.argmax(bad))
        raise InvalidSampleError(f"{what} is not finite at sample {i} ({_pose_text(P, i)}): "
                                 "degenerate pose", index=i, reason="non-finite result")
