"""Compiled copies between the user's layout and the kernels' layout, with the finiteness checks
folded in.

Users pass samples as rows, ``(N, 3)``; the kernels read and write structure of arrays,
``(3, n)`` in and ``(k, n)`` out, which is what lets LLVM vectorize their loops across samples
(reading the rows directly inside a kernel keeps it scalar: about 5x slower). These loops copy
one chunk each way and mark non-finite samples on the way, so no separate pass over the data is
needed. Self-contained (no project imports) so that Numba's cache stays valid.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, error_model="numpy")
def gather(a, lo, out, code, flag):
    """Rows ``lo : lo + m`` of ``a`` (N, 3) into ``out`` (3, m); ``a`` with one row is repeated.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``.
    """
    m = out.shape[1]
    single = a.shape[0] == 1
    for j in range(m):
        r = 0 if single else lo + j
        x0 = float(a[r, 0])
        x1 = float(a[r, 1])
        x2 = float(a[r, 2])
        out[0, j] = x0
        out[1, j] = x1
        out[2, j] = x2
        if code[j] == 0 and not (math.isfinite(x0) and math.isfinite(x1) and math.isfinite(x2)):
            code[j] = flag


@njit(cache=True, error_model="numpy")
def scatter(buf, out, lo, code, flag):
    """``buf`` (k, m) into rows ``lo : lo + m`` of ``out`` (N, k), -0.0 written as 0.0.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``.
    """
    k, m = buf.shape
    for j in range(m):
        finite = True
        for r in range(k):
            v = buf[r, j]
            out[lo + j, r] = v + 0.0
            finite = finite and math.isfinite(v)
        if code[j] == 0 and not finite:
            code[j] = flag


@njit(cache=True, error_model="numpy")
def mark_nonfinite(buf, code, flag):
    """``code[j] = flag`` where column j of ``buf`` (k, m) is not finite and ``code[j]`` is 0."""
    k, m = buf.shape
    for j in range(m):
        if code[j] == 0:
            for r in range(k):
                if not math.isfinite(buf[r, j]):
                    code[j] = flag
                    break
