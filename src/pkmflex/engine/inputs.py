"""Input conversion shared by every entry point: arrays of real numbers as float64 batches."""

from __future__ import annotations

import numbers

import numpy as np

from ..model.errors import InvalidSampleError, shown

ON_INVALID = ("raise", "mask")


def on_invalid_mode(on_invalid) -> bool:
    """True for mask mode; refuse anything but ``"raise"`` and ``"mask"``."""
    if not (isinstance(on_invalid, str) and on_invalid in ON_INVALID):
        raise ValueError(f"on_invalid must be one of {ON_INVALID}, got {shown(on_invalid)}")
    return on_invalid == "mask"


def real_array(name, value):
    """``value`` as an array of real numbers (int or float dtype); refuse anything else."""
    if value is None:
        raise TypeError(f"{name} is required")
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be an array of real numbers, got {type(value).__name__}")
    try:
        a = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{name} cannot be read as an array: {exc}") from None
    kind = a.dtype.kind
    if kind in "iuf":
        return a
    if kind == "O":
        # object arrays are converted only if every element is a real number
        if not all(
            isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_)) for v in a.flat
        ):
            raise ValueError(
                f"{name} must hold real numbers, got an object array with non-numeric elements"
            )
        return a.astype(np.float64)
    raise ValueError(f"{name} must hold real numbers, got dtype {a.dtype}")


def as_batch(name: str, value, width: int = 3, finite: bool = True):
    """``(array (width, N) float64 C-contiguous, single)`` from ``(width,)`` or ``(N, width)``.

    ``finite=True`` raises :class:`InvalidSampleError` at the first sample holding NaN or inf;
    ``finite=False`` leaves them to the caller.
    """
    a = real_array(name, value)
    if a.ndim == 1 and a.shape[0] == width:
        single = True
        a = a[None, :]
    elif a.ndim == 2 and a.shape[1] == width:
        single = False
    else:
        raise ValueError(f"{name} must have shape ({width},) or (N, {width}), got {a.shape}")
    with np.errstate(over="ignore"):  # e.g. float128 beyond the float64 range -> inf
        a = np.ascontiguousarray(a.T, dtype=np.float64)
    if finite:
        bad = ~np.isfinite(a).all(axis=0)
        if bad.any():
            i = int(np.argmax(bad))
            raise InvalidSampleError(
                f"{name} is not finite at sample {i}: {a[:, i].tolist()}",
                index=i,
                reason="non-finite input",
            )
    return a, single


def match_batch(name: str, a: np.ndarray, n: int) -> np.ndarray:
    """Broadcast a (k, 1) batch to (k, n); refuse any other mismatch."""
    if a.shape[1] == n:
        return a
    if a.shape[1] == 1:
        return np.ascontiguousarray(np.broadcast_to(a, (a.shape[0], n)))
    raise ValueError(f"{name} has {a.shape[1]} samples, p has {n}")
