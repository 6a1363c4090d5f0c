"""The memory a run needs, estimated before it starts, against what the machine has free.

A batch of ``N`` samples held in memory costs a fixed number of bytes per sample (every array
of the result is float64 per sample); :func:`require` refuses a run whose estimate exceeds the
memory available (``MemAvailable`` of ``/proc/meminfo``, else the physical memory) with a
:class:`MemoryBudgetError` that says how to split or stream the run, instead of letting the
machine swap or the kernel kill the process.
"""

from __future__ import annotations

import os

from ..model.errors import MemoryBudgetError
from ..model.machine import N_JOINTS, N_STRUTS
from . import resultpool

#: Fraction of the available memory a single run may plan to use; the rest is headroom for
#: the interpreter, temporaries and the rest of the machine.
USABLE_FRACTION = 0.8

#: Bytes per sample of an in-memory :class:`~pkmflex.Trajectory`: t (1), p, pdot, pddot (9)
#: and the path-length profile s, sdot, sddot, sdddot (4), float64.
TRAJECTORY_BYTES = 14 * 8
#: Bytes per sample of :func:`~pkmflex.simulate`: the wrench (3), tau (n_joints), d_alpha (1),
#: u, u_joint, U (3 n_struts), float64; the result shares the trajectory's t, p, pdot and pddot.
SIMULATION_BYTES = (3 + N_JOINTS + 1 + 3 * N_STRUTS) * 8
#: Bytes per sample of :meth:`~pkmflex.SimulationResult.max_payload`: the loaded deformation
#: (tau, u, u_joint, U, d_alpha as above), offsets, slopes and loads of the limits (d_alpha and
#: one per joint: 3 (1 + n_joints)), the unit wrench (3), float64, and the result (float64
#: load, index and a short label).
PAYLOAD_BYTES = (N_JOINTS + 3 * N_STRUTS + 1 + 3 * (1 + N_JOINTS) + 3) * 8 + 8 + 8 + 28

#: Bytes per pose of :func:`~pkmflex.workspace_map` with its default fields: the poses and
#: their grid (6), two passes of the design kernel (2 x 18), the payload's offsets and slopes
#: (12), the map's fields (16 float64, two labels of 28 bytes), float64; an estimate from above.
WORKSPACE_BYTES = (6 + 2 * 18 + 12 + 16) * 8 + 2 * 28
#: Bytes per state of :func:`~pkmflex.random_states`: p, pdot, pddot and the kept draws
#: before they are joined (12 float64).
STATE_BYTES = 12 * 8

#: How to run what does not fit (the end of every refusal).
ADVICE = (
    "split it into pieces (Motion.piece / Trajectory.piece and pkmflex.output.stream_simulation"
    " write each piece as it is computed), or let `pkmflex simulate --out FILE` stream it"
)


def available_bytes() -> int:
    """Memory available to a new allocation (bytes): ``MemAvailable`` on Linux, else the
    physical memory, else a very large number (no estimate possible)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 1 << 62


def human(nbytes: float) -> str:
    """``nbytes`` as text in decimal units (``"22.4 GB"``)."""
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if abs(nbytes) >= size:
            return f"{nbytes / size:.1f} {unit}"
    return f"{int(nbytes)} B"


def require(n_samples: int, bytes_per_sample: int, what: str, advice: str = ADVICE) -> int:
    """Refuse ``what`` over ``n_samples`` if its estimate exceeds the usable memory.

    Parameters
    ----------
    n_samples : int
        Samples the run holds in memory at once.
    bytes_per_sample : int
        Its cost per sample (bytes), e.g. :data:`SIMULATION_BYTES`.
    what : str
        The run's name in the message.
    advice : str
        How to run it instead (the end of the message; default :data:`ADVICE`).

    Returns
    -------
    int
        The estimate (bytes).

    Raises
    ------
    MemoryBudgetError
        If the estimate exceeds :data:`USABLE_FRACTION` of :func:`available_bytes`, after
        the result pool has freed the memory it held (:func:`pkmflex.engine.resultpool.release`).
    """
    need = int(n_samples) * int(bytes_per_sample)
    free = available_bytes()
    if need > USABLE_FRACTION * free and resultpool.release():
        free = available_bytes()  # the memory of dropped results, freed, counts as available
    if need > USABLE_FRACTION * free:
        raise MemoryBudgetError(
            f"{what} of {n_samples:.4g} samples would need about {human(need)} of memory, "
            f"more than the {human(USABLE_FRACTION * free)} this machine can spare "
            f"({human(free)} available); {advice}"
        )
    return need
