"""Compiled copies between the user's layout and the kernels' layout, with the finiteness checks
folded in.

Users pass samples as rows, ``(N, 3)``; the kernels read and write structure of arrays,
``(3, n)`` in and ``(k, n)`` out, which is what lets LLVM vectorize their loops across samples
(reading the rows directly inside a kernel keeps it scalar: about 5x slower). These loops copy
one chunk each way and mark non-finite samples on the way, so no separate pass over the data is
needed. Self-contained (no project imports) so that Numba's cache stays valid.
"""

from __future__ import annotations

from numba import njit

# x - x is 0.0 for a finite x and NaN for NaN or +-inf: summed over a sample's values it tells
# whether all are finite without a branch per value, which keeps these loops vectorizable.


@njit(cache=True, error_model="numpy")
def gather(a, lo, out, code, flag):
    """Rows ``lo : lo + m`` of ``a`` (N, k) into ``out`` (k, m); ``a`` with one row is repeated.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``.
    """
    if a.shape[1] != 3:
        _gather_any(a, lo, out, code, flag)
        return
    m = out.shape[1]
    if a.shape[0] == 1:
        x0, x1, x2 = a[0, 0], a[0, 1], a[0, 2]
        bad = (x0 - x0) + (x1 - x1) + (x2 - x2) != 0.0
        for j in range(m):
            out[0, j] = x0
            out[1, j] = x1
            out[2, j] = x2
            code[j] = flag if (bad and code[j] == 0) else code[j]
        return
    for j in range(m):
        x0 = a[lo + j, 0]
        x1 = a[lo + j, 1]
        x2 = a[lo + j, 2]
        out[0, j] = x0
        out[1, j] = x1
        out[2, j] = x2
        bad = (x0 - x0) + (x1 - x1) + (x2 - x2) != 0.0
        code[j] = flag if (bad and code[j] == 0) else code[j]


@njit(cache=True, error_model="numpy")
def _gather_any(a, lo, out, code, flag):
    """:func:`gather` for any width k (the actuator forces, k = 5)."""
    k, m = out.shape
    single = a.shape[0] == 1
    for j in range(m):
        r = 0 if single else lo + j
        s = 0.0
        for c in range(k):
            v = a[r, c]
            out[c, j] = v
            s += v - v
        code[j] = flag if (s != 0.0 and code[j] == 0) else code[j]


@njit(cache=True, error_model="numpy")
def scatter(buf, out, lo, code, flag):
    """``buf`` (k, m) into rows ``lo : lo + m`` of ``out`` (N, k), -0.0 written as 0.0.

    Where a value is not finite and ``code`` is still 0, ``code`` gets ``flag``.
    """
    k, m = buf.shape
    for j in range(m):
        s = 0.0
        for r in range(k):
            v = buf[r, j]
            out[lo + j, r] = v + 0.0
            s += v - v
        code[j] = flag if (s != 0.0 and code[j] == 0) else code[j]


@njit(cache=True, error_model="numpy")
def mark_nonfinite(buf, code, flag):
    """``code[j] = flag`` where column j of ``buf`` (k, m) is not finite and ``code[j]`` is 0."""
    k, m = buf.shape
    for j in range(m):
        s = 0.0
        for r in range(k):
            v = buf[r, j]
            s += v - v
        code[j] = flag if (s != 0.0 and code[j] == 0) else code[j]
