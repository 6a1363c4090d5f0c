"""Compiled copies between the user's layout and the kernels' layout, with the finiteness checks.

Users pass samples as rows, ``(N, 3)``. The public API's kernels (the ``_checked`` twins) read
and write those rows in place through :func:`records` views; the other kernels read and write
structure of arrays, ``(3, n)`` in and ``(k, n)`` out, and these loops copy one chunk each way,
into and out of buffers that stay in the cache, and check that the values are finite.
Why records: a record's size is a compile-time constant, so LLVM vectorizes the interleaved
loads and stores of a row kernel with shuffles (it is then as fast as the column kernel or
faster: fewer memory streams); the same rows indexed as 2-D arrays (their stride known only at
run time) keep the loop scalar, about 5x slower. Self-contained (no project imports) so that
Numba's cache stays valid.
"""

from __future__ import annotations

import numba
import numpy as np
from numba import njit

#: The record type of a row of k float64 (fields f0, f1, ...), by k, made on first use (any k).
_RECORDS: dict = {}

#: The widths :func:`scatter` has unrolled copies for, by far the most frequent widths of the
#: kernels' outputs on this machine: one value, the pose or wrench (and the struts), the joints.
#: Any other width takes its general loop, 3-5x slower; ``tests/test_layout.py`` checks that
#: these cover the machine description's widths (a machine with other widths adds its copies).
UNROLLED_WIDTHS = (1, 3, 5)


def records(a):
    """The rows of ``a`` (m, k), C-contiguous float64, as an (m,) array of records of k float64
    (fields ``f0``, ``f1``, ...), a view; for k = 1 the (m,) array of its values.

    With Numba's JIT disabled (``NUMBA_DISABLE_JIT=1``, the kernels run as plain Python) the
    view is a ``np.recarray``, whose records take the fields as attributes as compiled code does.
    """
    k = a.shape[1]
    if k == 1:
        return a.reshape(-1)
    record = _RECORDS.get(k)
    if record is None:
        record = _RECORDS.setdefault(k, np.dtype(",".join(["f8"] * k)))
    view = a.view(record)[:, 0]
    return view.view(np.recarray) if numba.config.DISABLE_JIT else view


# x - x is 0.0 for a finite x and NaN for NaN or +-inf. Each copy is a plain loop (which LLVM
# vectorizes or at least pipelines), then one vectorized OR-reduction over the chunk's columns
# tells whether every value is finite; only a chunk that holds a non-finite value is walked
# again to mark its samples. A per-sample code update inside the copy costs as much as the copy.


@njit(cache=True, error_model="numpy")
def _all_finite(buf):
    """True if every value of ``buf`` (k, m) is finite."""
    k, m = buf.shape
    bad = 0
    for r in range(k):
        for j in range(m):
            v = buf[r, j]
            bad |= (v - v) != 0.0
    return bad == 0


@njit(cache=True, error_model="numpy")
def _mark(buf, code, flag):
    """``code[j] = flag`` where column j of ``buf`` (k, m) is not finite and ``code[j]`` is 0."""
    k, m = buf.shape
    for j in range(m):
        s = 0.0
        for r in range(k):
            v = buf[r, j]
            s += v - v
        code[j] = flag if (s != 0.0 and code[j] == 0) else code[j]


def gather(a, lo, out, code, flag):
    """Rows ``lo : lo + m`` of ``a`` (N, k) into ``out`` (k, m); ``a`` with one row is repeated.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``. The copy is
    NumPy's (its transposing copy is 1.3x faster than a compiled loop here, measured).
    """
    m = out.shape[1]
    np.copyto(out, (a[:1] if a.shape[0] == 1 else a[lo : lo + m]).T)
    if not _all_finite(out):
        _mark(out, code, flag)


@njit(cache=True, error_model="numpy")
def scatter(buf, out, lo, code, flag):
    """``buf`` (k, m) into rows ``lo : lo + m`` of ``out`` (N, k), -0.0 written as 0.0.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``.
    """
    k, m = buf.shape
    # the widths of UNROLLED_WIDTHS unrolled: a loop over a run-time width is 3-5x slower
    if k == 1:
        for j in range(m):
            out[lo + j, 0] = buf[0, j] + 0.0
    elif k == 3:
        for j in range(m):
            out[lo + j, 0] = buf[0, j] + 0.0
            out[lo + j, 1] = buf[1, j] + 0.0
            out[lo + j, 2] = buf[2, j] + 0.0
    elif k == 5:
        for j in range(m):
            out[lo + j, 0] = buf[0, j] + 0.0
            out[lo + j, 1] = buf[1, j] + 0.0
            out[lo + j, 2] = buf[2, j] + 0.0
            out[lo + j, 3] = buf[3, j] + 0.0
            out[lo + j, 4] = buf[4, j] + 0.0
    else:
        for j in range(m):
            for r in range(k):
                out[lo + j, r] = buf[r, j] + 0.0
    if not _all_finite(buf):
        _mark(buf, code, flag)


@njit(cache=True, error_model="numpy")
def mark_nonfinite(buf, code, flag):
    """``code[j] = flag`` where column j of ``buf`` (k, m) is not finite and ``code[j]`` is 0."""
    if not _all_finite(buf):
        _mark(buf, code, flag)


@njit(cache=True, error_model="numpy")
def mark_rows_first_invalid(arrays, code, flag):
    """Mark, then find: ``code[j] = flag`` where row j of any of ``arrays`` (a tuple of (m, k)
    C-contiguous arrays) is not finite and ``code[j]`` is 0; return the index of the first
    sample with a code, or -1. One call per chunk for what would be a pass per array and a
    ``code.any()``: one vectorized reduction per array, the rows walked only where it finds a
    non-finite value."""
    for a in arrays:
        # the rows as one long row, and as the columns of their transpose
        if not _all_finite(a.reshape(1, -1)):
            _mark(a.T, code, flag)
    for j in range(code.shape[0]):
        if code[j] != 0:
            return j
    return -1
