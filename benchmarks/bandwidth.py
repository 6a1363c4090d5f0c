"""The machine's memory bandwidth and first-touch cost, and the bytes each chain moves.

The timed variants are :class:`benchmarks.harness.Case` objects timed with the rest of the
suite (same process, rounds interleaved), so the memory-bound time per sample they give is
comparable with the kernels' measured ns/sample:

- a STREAM-like copy ``a[:] = b`` (NumPy, one thread) and a Numba ``prange`` copy (1 and 2
  threads) on two arrays far beyond the caches; the bandwidth counts read + write bytes, the
  STREAM convention (2 x 8 bytes per element for copy; the write-allocate read of the
  destination is not counted);
- the first touch: writing every element of a freshly allocated ``np.empty`` array (the
  page faults and the kernel zeroing the pages) against writing into a reused one.

:func:`traffic` counts, from a kernel's NumPy-style docstring, the bytes one sample reads and
writes (every ``(k, N) float64`` parameter, and the row kernels' ``(N,) records of k float64``,
``(N,) float64`` and ``(N,) int8``, written when its description says so).
"""

from __future__ import annotations

import re

import numpy as np

from .harness import Case

#: Elements (float64) of each copy array: 320 MB, ten times the 32 MiB L3.
COPY_N = 40_000_000

#: Case keys.
COPY_NUMPY, COPY, TOUCH_FRESH, TOUCH_REUSED = "copy_numpy", "copy", "touch_fresh", "touch_reused"
#: Bytes per element counted by each key (STREAM convention: read + write).
BYTES_PER_ELEMENT = {COPY_NUMPY: 16, COPY: 16, TOUCH_FRESH: 8, TOUCH_REUSED: 8}
PAGE = 4096

_PARAM = re.compile(r"^\s*(\w+)\s*:\s*\((\d+),\s*N\)\s*float64\s*,?\s*(.*)$")
#: The row kernels' batches: ``(N,) records of k float64``, ``(N,) float64``, ``(N,) int8``.
_ROW_PARAM = re.compile(
    r"^\s*(\w+)\s*:\s*\(N,\)\s*(?:records of (\d+) )?(float64|int8)\s*,?\s*(.*)$"
)


def traffic(doc: str):
    """(bytes read, bytes written) per sample by a kernel documented as in ``generated/``.

    Every parameter ``name : (k, N) float64, ...`` moves ``8 k`` bytes per sample; it is an
    output if its description starts with ``written``, an input otherwise. Per-call vectors
    (``(38,)``, ``(5,)``) are not per sample and are not counted.
    """
    read = written = 0
    for line in doc.splitlines():
        m = _PARAM.match(line)
        if m:
            nbytes, what = 8 * int(m.group(2)), m.group(3)
        else:
            m = _ROW_PARAM.match(line)
            if not m:
                continue
            nbytes = (8 if m.group(3) == "float64" else 1) * int(m.group(2) or 1)
            what = m.group(4)
        if what.startswith("written"):
            written += nbytes
        else:
            read += nbytes
    return read, written


def huge_pages() -> str:
    """The transparent-huge-page settings (``enabled``, ``defrag``), as the kernel marks them."""
    from pathlib import Path

    out = []
    for name in ("enabled", "defrag"):
        try:
            text = Path(f"/sys/kernel/mm/transparent_hugepage/{name}").read_text()
            m = re.search(r"\[(\w[\w+]*)\]", text)
            out.append(f"{name} {m.group(1) if m else text.strip()}")
        except OSError:
            out.append(f"{name} unknown")
    return ", ".join(out)


def gb_per_s(ns_per_element: float, bytes_per_element: int) -> float:
    """Bandwidth (GB/s, 1e9 bytes) of ``bytes_per_element`` moved in ``ns_per_element``."""
    return bytes_per_element / ns_per_element


def memory_bound_ns(bytes_per_sample: float, gbs: float) -> float:
    """Least time per sample (ns) to move ``bytes_per_sample`` at ``gbs`` GB/s."""
    return bytes_per_sample / gbs


def api_traffic(kernel_read: int, kernel_written: int, kept_written: int):
    """(read, written) bytes per sample of an API call through the chunk loop
    (``pkmflex.batches``) with a row kernel, its chunk buffers in cache and in memory.

    The row kernel reads the user's rows in place and writes the kept outputs straight into
    the result. In cache, only those move: the rows read once, the kept outputs written once.
    If the chunk's data leave the cache, the kernel's other outputs (the chunk buffers and the
    codes) are written too, and the scan of the codes for a flag (1 byte per sample) reads the
    codes back; nothing else is read back where no sample is flagged.
    """
    in_cache = (kernel_read, kept_written)
    in_memory = (kernel_read + 1, kernel_written)
    return in_cache, in_memory


def write_allocate_factor(read: int, written: int, copy_bytes: int = 16) -> float:
    """How the measured / memory-bound ratio changes if every written byte is also read
    (write-allocate), for the chain and for the copy alike: the chain's bytes grow by
    ``(read + 2 written) / (read + written)``, the copy's by 24 / 16."""
    return ((read + 2 * written) / (read + written)) / ((copy_bytes + copy_bytes / 2) / copy_bytes)


def _copy_kernel():
    import numba

    @numba.njit(parallel=True, cache=False)
    def copy(dst, src):
        for i in numba.prange(src.size):
            dst[i] = src[i]

    @numba.njit(parallel=True, cache=False)
    def fill(dst, value):
        for i in numba.prange(dst.size):
            dst[i] = value

    return copy, fill


def cases(threads, n=COPY_N):
    """The copy and first-touch variants on two ``n``-element arrays (2 x 8 n bytes)."""
    copy, fill = _copy_kernel()
    a = np.empty(n)
    b = np.full(n, 1.0)
    a[:] = b

    def np_copy():
        a[:] = b

    def nb_copy():
        copy(a, b)

    def fresh():
        fill(np.empty(n), 2.0)

    def reused():
        fill(a, 2.0)

    out = [Case(COPY_NUMPY, "copy `a[:] = b` (NumPy)", 1, n, np_copy)]
    for t in threads:
        out += [
            Case(COPY, "copy (Numba `prange`)", t, n, nb_copy),
            Case(TOUCH_FRESH, "write into a fresh `np.empty` array", t, n, fresh),
            Case(TOUCH_REUSED, "write into a reused array", t, n, reused),
        ]
    return out
