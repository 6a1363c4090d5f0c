"""Memory of dropped results, kept to hold the next result of the same size.

A batch of 1e6 samples returns 40 to 144 MB of float64 arrays. Memory fresh from the operating
system costs a page fault and its zeroing on the first write: 0.3 to 2.2 ns per 8 bytes on the
bench machine (``benchmarks/RESULTS.md``, "first touch"), which for ``deformation`` (120 bytes
per sample) is 5 to 33 ns per sample, against 15-25 ns for the kernel that fills it. A loop
that calls the API once per design and keeps only a summary would pay it on every call. The
pool keeps the memory of the results the caller has dropped, up to :func:`limit` bytes, and
gives it to the next result of the same size; a call that finds none allocates, as NumPy would.

Safety: a pooled array is made from a :class:`_Block`, which NumPy keeps (directly or through
the array it was viewed from) as the base of the array and of every view, reshape, memoryview
or ``np.frombuffer`` of it. The memory goes back to the pool only when the block is collected,
that is, when nothing can read or write it any more.

``set_limit(0)`` turns the pool off and frees what it holds; :func:`disabled` does so for a
``with`` block, :func:`release` frees it and keeps the limit; :func:`pkmflex.engine.memory.require`
frees it before it refuses a run. The pool is per process (a Dask worker has its own).
"""

from __future__ import annotations

import contextlib
import os
import threading

import numpy as np

from ..model.errors import shown

#: Bytes the pool may hold by default: a deformation result of 4e6 samples, or the results of
#: every API call at N = 1e6 side by side.
DEFAULT_LIMIT = 512 * 2**20

#: Arrays smaller than this are not pooled: NumPy takes them from the heap, whose pages are
#: already mapped, and a pooled array's bookkeeping (about 5 us) would cost more than it saves.
MIN_BYTES = 2**20

_lock = threading.RLock()
_free: list[np.ndarray] = []  # oldest first; float64, 1-D, owning their memory
_state = {"limit": DEFAULT_LIMIT, "held": 0, "hits": 0, "misses": 0}


def _after_fork_in_child():
    """A forked child starts with a new lock (the parent's may have been held by another
    thread at the fork) and an empty pool (its copy of the parent's free memory is dropped)."""
    global _lock
    _lock = threading.RLock()
    _free.clear()
    _state.update(held=0, hits=0, misses=0)


os.register_at_fork(after_in_child=_after_fork_in_child)


class _Block:
    """An ``(n, ...)`` float64 view of pooled memory ``mem``; gives ``mem`` back when collected."""

    __slots__ = ("_mem", "__array_interface__")

    def __init__(self, mem: np.ndarray, shape: tuple[int, ...]):
        self._mem = mem
        self.__array_interface__ = {
            "data": (mem.ctypes.data, False),
            "shape": shape,
            "typestr": "<f8",
            "version": 3,
        }

    def __del__(self):
        try:
            _give_back(self._mem)
        except Exception:  # noqa: S110  (interpreter shutdown: the module may be gone)
            pass


def empty(shape: tuple[int, ...]) -> np.ndarray:
    """A writable, C-contiguous float64 array of ``shape``, its contents undefined.

    The memory of a dropped result of the same number of bytes when the pool has one (the most
    recently dropped), else new memory (``np.empty``). Arrays of fewer than :data:`MIN_BYTES`
    bytes are plain ``np.empty`` ones.
    """
    shape = tuple(int(s) for s in shape)
    count = int(np.prod(shape, dtype=np.int64))
    if 8 * count < MIN_BYTES or _state["limit"] == 0:
        return np.empty(shape)
    mem = None
    with _lock:
        for i in range(len(_free) - 1, -1, -1):
            if _free[i].size == count:
                mem = _free.pop(i)
                _state["held"] -= mem.nbytes
                _state["hits"] += 1
                break
        else:
            _state["misses"] += 1
    if mem is None:
        mem = np.empty(count)
    return np.asarray(_Block(mem, shape))


def _give_back(mem: np.ndarray) -> None:
    with _lock:
        if mem.nbytes > _state["limit"]:
            return
        _free.append(mem)
        _state["held"] += mem.nbytes
        _evict_to(_state["limit"])


def _evict_to(nbytes: int) -> int:
    """Free the oldest memory until the pool holds at most ``nbytes``; returns the bytes freed.
    The caller holds the lock."""
    freed = 0
    while _state["held"] > nbytes:
        mem = _free.pop(0)
        _state["held"] -= mem.nbytes
        freed += mem.nbytes
    return freed


def limit() -> int:
    """Bytes the pool may hold (0: off)."""
    return _state["limit"]


def set_limit(nbytes: int) -> int:
    """Let the pool hold at most ``nbytes`` of dropped results' memory; returns the old limit.

    The oldest memory beyond the new limit is freed at once; 0 turns the pool off and frees
    all of it.

    Raises
    ------
    TypeError
        If ``nbytes`` is not an integer (a float with an integral value, as ``512e6``, is taken).
    ValueError
        If ``nbytes`` is negative.
    """
    if isinstance(nbytes, bool) or not isinstance(nbytes, (int, np.integer, float)):
        raise TypeError(f"the result pool's limit must be a number of bytes, got {shown(nbytes)}")
    if isinstance(nbytes, float) and not nbytes.is_integer():
        raise TypeError(
            f"the result pool's limit must be a whole number of bytes, got {shown(nbytes)}"
        )
    if nbytes < 0:
        raise ValueError(f"the result pool's limit must be >= 0 bytes, got {shown(nbytes)}")
    with _lock:
        old = _state["limit"]
        _state["limit"] = int(nbytes)
        _evict_to(_state["limit"])
    return old


def release() -> int:
    """Free the memory the pool holds (the limit stays); returns the bytes freed."""
    with _lock:
        return _evict_to(0)


def stats() -> dict[str, int]:
    """``{"limit", "held", "blocks", "hits", "misses"}``: the limit and the bytes and blocks held
    now (bytes), and how many pooled requests found memory and how many allocated."""
    with _lock:
        return {**_state, "blocks": len(_free)}


@contextlib.contextmanager
def disabled():
    """Within the ``with`` block, every result is new memory; the pool's memory is freed."""
    old = set_limit(0)
    try:
        yield
    finally:
        set_limit(old)
