"""The kernels' compilation: which are in Numba's on-disk cache, and compiling them ahead.

Numba compiles a kernel on its first call (a few seconds each on a 2-core machine) and keeps
the machine code in its cache (``__pycache__`` next to the kernels, or ``NUMBA_CACHE_DIR``);
later processes load it in milliseconds. :func:`warm_up` compiles kernels ahead, several at a
time in worker processes (one per core), which is what ``pkmflex warm-up`` runs and what the
command line does, with a message, when a run finds the kernels it needs missing from the
cache.
"""

from __future__ import annotations

import inspect
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

from . import kernels
from .quantities import QUANTITIES


def _cost(name):
    """Length of a kernel's source: a proxy of its compilation time."""
    return len(inspect.getsource(getattr(kernels, name).py_func))


#: Every kernel of :mod:`pkmflex.kernels`, the most expensive to compile first (so that
#: parallel workers finish together).
KERNELS = tuple(sorted(kernels.__all__, key=_cost, reverse=True))

#: What the command line's simulations call: the deformation's kernel (from the table of
#: quantities), the inverse kinematics of the pose checks and, for poses close to a
#: singularity, the Jacobian.
SIMULATION = (QUANTITIES["deformation"].kernel, "inverse_kinematics", "jacobian")


def _signature(kernel):
    """Numba signature of a kernel: 1-D C arrays for ``theta`` and ``w``, 2-D C arrays for the
    batches (every argument is float64 and writable, as :mod:`pkmflex.batches` passes them)."""
    from numba import types

    names = inspect.signature(kernel.py_func).parameters
    vec, batch = types.float64[::1], types.float64[:, ::1]
    return tuple(vec if n in ("theta", "w") else batch for n in names)


def is_cached(name: str) -> bool:
    """True if kernel ``name`` is compiled in this process or has an entry in Numba's cache."""
    k = getattr(kernels, name)
    if k.overloads:
        return True
    try:
        return os.path.exists(k._cache._cache_file._index_path)
    except AttributeError:  # another Numba: cannot tell, assume it is there
        return True


def missing(names=KERNELS) -> list[str]:
    """The kernels of ``names`` that a call would have to compile."""
    return [n for n in names if not is_cached(n)]


def compile_kernel(name: str) -> str:
    """Compile kernel ``name`` for the signature the runtime calls it with (into the cache)."""
    k = getattr(kernels, name)
    k.compile(_signature(k))
    return name


def warm_up(names=KERNELS, processes: int | None = None, log=None) -> list[str]:
    """Compile the kernels ``names`` into Numba's cache, ``processes`` at a time.

    Parameters
    ----------
    names : sequence of str
        Kernels of :mod:`pkmflex.kernels` (default: every one, :data:`KERNELS`).
    processes : int, optional
        Worker processes (default: one per core, at most one per kernel); 1 compiles in this
        process.
    log : callable(str), optional
        Called with a line per kernel compiled.

    Returns
    -------
    list of str
        The kernels compiled.
    """
    names = list(names)
    unknown = [n for n in names if n not in KERNELS]
    if unknown:
        raise ValueError(f"unknown kernel(s): {', '.join(unknown)}")
    workers = processes or min(len(names), os.cpu_count() or 1)
    done = []
    if workers <= 1 or len(names) <= 1:
        for n in names:
            done.append(compile_kernel(n))
            if log:
                log(f"compiled {n}")
        return done
    # spawned workers import pkmflex afresh and write to the same cache the caller reads
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        for n in pool.map(compile_kernel, names):
            done.append(n)
            if log:
                log(f"compiled {n}")
    return done


def ensure(names=SIMULATION, stream=sys.stderr) -> list[str]:
    """Compile the kernels of ``names`` missing from the cache, in parallel, after one line
    on ``stream`` saying so; return those compiled (none when all are cached)."""
    todo = missing(names)
    if todo:
        print(
            f"pkmflex: note: compiling {len(todo)} kernel(s) for this machine, once "
            "(Numba caches them for later runs; `pkmflex warm-up` compiles all ahead)",
            file=stream,
            flush=True,
        )
        warm_up(todo)
    return todo
