"""What the machine's cores give to arithmetic alone, on one thread and on two.

The two-thread speed-up of a kernel is bounded by memory (:mod:`benchmarks.bandwidth`) and by
how much of a second core the machine really lends: on a virtual machine whose cores share
their physical cores with other guests, two threads may get less than twice one. The variant
here has no memory traffic at all: each of :data:`LANES` lanes sweeps its own
:data:`WIDTH`-double row (8 KiB, in the L1 cache) :data:`SWEEPS` times with a vectorizable
multiply-add, split over the threads by ``prange``. Its speed-up, timed in the same rounds as
the kernels, tells how much of the second core the machine lent during the run; its rounds see
other moments than the kernel's, so it is a guide, not a bound.
"""

from __future__ import annotations

import numpy as np

from .harness import Case

#: Case key.
ARITHMETIC = "arithmetic_only"
LANES, WIDTH, SWEEPS = 64, 1024, 2000


def _sweep_kernel():
    import numba

    @numba.njit(parallel=True, fastmath=True, cache=False)
    def sweep(rows, sweeps):
        for lane in numba.prange(rows.shape[0]):
            row = rows[lane]
            for _ in range(sweeps):
                for j in range(row.size):
                    row[j] = row[j] * 0.9999999 + 1e-7
        return rows

    return sweep


def cases(threads):
    """The arithmetic-only variant on each thread count; its 'sample' is one multiply-add."""
    sweep = _sweep_kernel()
    rows = np.ones((LANES, WIDTH))
    n = LANES * WIDTH * SWEEPS

    def run():
        sweep(rows, SWEEPS)

    return [
        Case(ARITHMETIC, "arithmetic only (L1-resident multiply-adds)", t, n, run) for t in threads
    ]
