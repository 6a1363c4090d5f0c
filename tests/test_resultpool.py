"""The result pool: a dropped result's memory holds the next result of its size, never a live
one's."""

import threading
import tracemalloc

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.engine import resultpool

ROBOT = pf.Manipulator.paper_case("two")
FIELDS = ("d_alpha", "u", "u_joint", "U", "tau")
N = 12_000  # (N, 3) float64 = 288 kB ... (N, 9) = 864 kB: pooled once MIN_BYTES is lowered


@pytest.fixture(autouse=True)
def pool(monkeypatch):
    """A fresh pool for each test, pooling arrays of every size, with a limit of 64 MB."""
    resultpool.set_limit(0)
    monkeypatch.setattr(resultpool, "MIN_BYTES", 1)
    monkeypatch.setitem(resultpool._state, "hits", 0)
    monkeypatch.setitem(resultpool._state, "misses", 0)
    old = resultpool.set_limit(64 * 2**20)
    yield
    resultpool.set_limit(old)


def _states(n=N, seed=5):
    p, pd, pdd = pf.random_states(n, seed=seed)
    return p, pd, pdd, np.random.default_rng(seed).uniform(-500.0, 500.0, (n, 3))


def _reference(*args, **kw):
    with resultpool.disabled():
        return ROBOT.deformation(*args, **kw)


def _addresses(result):
    return {getattr(result, k).ctypes.data for k in FIELDS}


def _poison(result):
    """Stale values in every entry, as a kernel that skipped one would leave them."""
    for k in FIELDS:
        a = getattr(result, k)
        a.fill(7.0)
        a.flat[::3] = np.nan


def test_a_dropped_result_holds_the_next_one_and_is_overwritten_everywhere():
    a, b = _states(seed=5), _states(seed=6)
    want = _reference(*b)
    first = ROBOT.deformation(*a)
    used = _addresses(first)
    _poison(first)
    del first
    assert resultpool.stats()["blocks"] == len(FIELDS)
    got = ROBOT.deformation(*b)
    assert _addresses(got) == used  # every array in memory of the dropped result
    assert resultpool.stats()["hits"] == len(FIELDS)
    for k in FIELDS:
        np.testing.assert_array_equal(getattr(got, k), getattr(want, k))


def test_masked_samples_are_nan_in_reused_memory():
    p, pd, pdd, f = _states()
    p[[3, 7000], 0] = 2.5  # unreachable
    first = ROBOT.actuator_forces(*_states(seed=9))
    first.fill(7.0)
    del first
    got = ROBOT.actuator_forces(p, pd, pdd, f, on_invalid="mask")
    assert resultpool.stats()["hits"] == 1
    assert np.flatnonzero(np.isnan(got.value).any(axis=1)).tolist() == [3, 7000]
    with resultpool.disabled():
        np.testing.assert_array_equal(
            got.value, ROBOT.actuator_forces(p, pd, pdd, f, on_invalid="mask").value
        )


def test_memory_seen_through_a_view_is_not_reused():
    first = ROBOT.deformation(*_states(seed=5))
    kept_u = first.u[10:20, ::2]  # a view of one array
    kept_mv = memoryview(first.tau)  # a buffer export of another
    values_u, values_tau = kept_u.copy(), np.array(kept_mv)
    del first
    assert resultpool.stats()["blocks"] == len(FIELDS) - 2
    b = _states(seed=6)
    got = ROBOT.deformation(*b)
    for k in FIELDS:
        assert not np.may_share_memory(getattr(got, k), kept_u)
        assert not np.may_share_memory(getattr(got, k), np.asarray(kept_mv))
    np.testing.assert_array_equal(kept_u, values_u)
    np.testing.assert_array_equal(np.asarray(kept_mv), values_tau)
    np.testing.assert_array_equal(got.u, _reference(*b).u)
    del kept_u, kept_mv
    assert resultpool.stats()["blocks"] == 2  # given back once the last view is gone


def test_a_result_kept_alive_keeps_its_memory():
    a, b = _states(seed=5), _states(seed=6)
    first = ROBOT.deformation(*a)
    copy = {k: getattr(first, k).copy() for k in FIELDS}
    second = ROBOT.deformation(*b)
    assert not _addresses(first) & _addresses(second)
    for k in FIELDS:
        np.testing.assert_array_equal(getattr(first, k), copy[k])


def test_the_limit_bounds_what_is_held_and_drops_the_oldest_first():
    resultpool.set_limit(2 * 8000)
    a, b, c = (resultpool.empty((1000,)) for _ in range(3))
    c_mem = c.ctypes.data
    b[:] = 2.0
    b_mem = b.ctypes.data
    del a, b, c  # given back in this order: a is the oldest
    assert resultpool.stats()["held"] == 16000
    assert [m.ctypes.data for m in resultpool._free] == [b_mem, c_mem]
    again = resultpool.empty((1000,))
    assert again.ctypes.data == c_mem  # the most recently dropped first
    other = resultpool.empty((2, 500))
    assert other.ctypes.data == b_mem  # the size counts, not the shape
    assert other.shape == (2, 500) and other.flags.c_contiguous and other.flags.writeable
    assert resultpool.empty((10, 10)).ctypes.data not in (b_mem, c_mem)
    del again, other
    big = resultpool.empty((2001,))  # beyond the limit on its own: freed, not held
    del big
    assert [m.size for m in resultpool._free] == [1000, 1000]
    assert resultpool.stats()["held"] == 16000


def test_a_request_takes_only_memory_of_its_own_size():
    big = resultpool.empty((1000,))
    big_mem = big.ctypes.data
    del big
    small = resultpool.empty((500,))  # would fit in the dropped 8 kB, but would waste half
    assert small.ctypes.data != big_mem
    assert [m.size for m in resultpool._free] == [1000]
    assert resultpool.stats()["hits"] == 0 and resultpool.stats()["misses"] == 2


def test_a_lower_limit_frees_at_once_and_zero_turns_the_pool_off():
    ROBOT.deformation(*_states())  # dropped at once: its five arrays go to the pool
    s = resultpool.stats()
    assert s["blocks"] == len(FIELDS) and s["held"] == N * 15 * 8
    assert resultpool.set_limit(N * 6 * 8) == 64 * 2**20
    s = resultpool.stats()
    assert 0 < s["held"] <= N * 6 * 8 and s["blocks"] < len(FIELDS)
    assert s["held"] == sum(m.nbytes for m in resultpool._free)
    resultpool.set_limit(0)
    assert resultpool.stats()["held"] == 0 and resultpool.stats()["blocks"] == 0
    ROBOT.deformation(*_states())
    assert resultpool.stats()["blocks"] == 0  # off: nothing kept


def test_disabled_frees_the_pool_and_restores_the_limit():
    ROBOT.deformation(*_states())
    assert resultpool.stats()["blocks"] > 0
    with resultpool.disabled():
        assert resultpool.limit() == 0 and resultpool.stats()["held"] == 0
        ROBOT.deformation(*_states())
        assert resultpool.stats()["blocks"] == 0
    assert resultpool.limit() == 64 * 2**20


def test_the_second_call_allocates_only_its_chunk_buffers():
    args = _states(200_000)
    ROBOT.actuator_forces(*args)  # compiled, and its result (8 MB) dropped into the pool
    tracemalloc.start()
    try:
        ROBOT.actuator_forces(*args)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 0.25 * 200_000 * 5 * 8  # a new result would be 8 MB


def test_results_made_and_dropped_in_threads_are_each_right():
    inputs = [_states(3000, seed=s) for s in range(4)]
    want = [_reference(*x) for x in inputs]
    errors = []

    def work(i):
        try:
            for _ in range(25):
                got = ROBOT.deformation(*inputs[i])
                for k in FIELDS:
                    np.testing.assert_array_equal(getattr(got, k), getattr(want[i], k))
        except AssertionError as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert resultpool.stats()["hits"] > 50  # the memory went round


@pytest.mark.parametrize(
    "value, error, match",
    [
        (-1, ValueError, ">= 0 bytes, got -1"),
        ("1GB", TypeError, "number of bytes, got '1GB'"),
        (1.5, TypeError, "whole number of bytes, got 1.5"),
        (True, TypeError, "number of bytes, got True"),
    ],
)
def test_a_bad_limit_is_refused_by_name(value, error, match):
    with pytest.raises(error, match=match):
        resultpool.set_limit(value)
    assert resultpool.limit() == 64 * 2**20


def test_a_float_limit_with_an_integral_value_is_taken():
    assert resultpool.set_limit(512e6) == 64 * 2**20
    assert resultpool.limit() == 512_000_000


def test_release_frees_what_is_held_and_keeps_the_limit():
    ROBOT.deformation(*_states())
    assert resultpool.release() == N * 15 * 8
    assert resultpool.stats()["held"] == 0 and resultpool.stats()["blocks"] == 0
    assert resultpool.limit() == 64 * 2**20
    assert resultpool.release() == 0


def test_a_run_refused_for_memory_first_frees_the_pool(monkeypatch):
    from pkmflex.engine import memory

    ROBOT.deformation(*_states())  # dropped: the pool holds its memory
    held = resultpool.stats()["held"]
    assert held == N * 15 * 8

    def available():  # the machine's memory, with the pool's counted as used
        return 10**6 + (held if resultpool.stats()["held"] == 0 else 0)

    monkeypatch.setattr(memory, "available_bytes", available)
    fits_once_freed = int(memory.USABLE_FRACTION * (10**6 + held))
    assert memory.require(1, fits_once_freed, "a run") == fits_once_freed
    assert resultpool.stats()["held"] == 0
    with pytest.raises(pf.MemoryBudgetError, match="a run of 1 samples would need"):
        memory.require(1, fits_once_freed + 1, "a run")


def _arrays(result):
    """Every float64 array of a result: an array, a Masked value, a dataclass or a tuple."""
    if isinstance(result, np.ndarray):
        return [result] if result.dtype == np.float64 else []
    if isinstance(result, pf.Masked):
        return _arrays(result.value)
    if isinstance(result, tuple):
        return [a for x in result for a in _arrays(x)]
    if hasattr(result, "__dataclass_fields__"):
        return [a for k in result.__dataclass_fields__ for a in _arrays(getattr(result, k))]
    return []


def _poison_all(result):
    for a in _arrays(result):
        if a.flags.writeable:
            a.fill(7.0)
            a.flat[::3] = np.nan


CALLS = {
    "inverse_kinematics": lambda r, p, pd, pdd, f, m: r.inverse_kinematics(p, m),
    "jacobian": lambda r, p, pd, pdd, f, m: r.jacobian(p, m),
    "generalized_forces": lambda r, p, pd, pdd, f, m: r.generalized_forces(p, pd, pdd, m),
    "mass_matrix": lambda r, p, pd, pdd, f, m: r.mass_matrix(p, m),
    "bias_forces": lambda r, p, pd, pdd, f, m: r.bias_forces(p, pd, m),
    "gravity_forces": lambda r, p, pd, pdd, f, m: r.gravity_forces(p, m),
    "deformation": lambda r, p, pd, pdd, f, m: r.deformation(p, pd, pdd, f, m),
    "compliance": lambda r, p, pd, pdd, f, m: r.compliance(p, m),
    "principal_stiffness": lambda r, p, pd, pdd, f, m: r.principal_stiffness(p, None, m),
    "deflection": lambda r, p, pd, pdd, f, m: r.deflection(p, pd, pdd, f, m),
    "stiffness_forces": lambda r, p, pd, pdd, f, m: r.stiffness_forces(p, pd, pdd, f, m),
    "weighted_deformation": lambda r, p, pd, pdd, f, m: r.weighted_deformation(p, pd, pdd, f, m),
    "force_family": lambda r, p, pd, pdd, f, m: r.force_family(p, pd, pdd, f, m),
    "forward_dynamics": lambda r, p, pd, pdd, f, m: r.forward_dynamics(
        p, pd, np.nan_to_num(r.actuator_forces(p, pd, pdd, f, "mask").value), f, m
    ),
}
CALLS.update(
    {
        f"actuator_forces:{d}": (
            lambda r, p, pd, pdd, f, m, d=d: r.actuator_forces(
                p, pd, pdd, f, m, distribution=d, **({} if d == "stiffness" else {"tau_max": 1e6})
            )
        )
        for d in ("min-norm", "weighted", "min-deformation", "min-max-force", "stiffness")
    }
)


@pytest.mark.parametrize("on_invalid", ["raise", "mask"])
@pytest.mark.parametrize("case", ["one", "two"])
@pytest.mark.parametrize("name", sorted(CALLS))
def test_every_result_in_reused_memory_equals_one_in_new_memory(name, case, on_invalid):
    """Stale values left in the memory of a dropped result never show through: every entry of
    every array, NaN at masked samples and zeros at inactive actuators included, is written."""
    robot = pf.Manipulator.paper_case(case)
    call = CALLS[name]
    first, second = _states(400, seed=11), _states(400, seed=12)
    if on_invalid == "mask":
        second[0][[4, 300], 0] = 2.5  # unreachable
    with resultpool.disabled():
        want = _arrays(call(robot, *second, on_invalid))
    dropped = call(robot, *first, "raise")
    _poison_all(dropped)
    hits = resultpool.stats()["hits"]
    del dropped
    got = _arrays(call(robot, *second, on_invalid))
    assert resultpool.stats()["hits"] > hits  # the new result is in reused memory
    assert len(got) == len(want) > 0
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)


def test_a_simulation_in_reused_memory_equals_one_in_new_memory():
    robot, traj = ROBOT, pf.paper_trajectory(n=2001)
    with resultpool.disabled():
        want = _arrays(pf.simulate(robot, traj, f_ext=[150.0, -80.0, 5.0]))
    dropped = pf.simulate(robot, traj)
    _poison_all(dropped)
    hits = resultpool.stats()["hits"]
    del dropped
    got = _arrays(pf.simulate(robot, traj, f_ext=[150.0, -80.0, 5.0]))
    assert resultpool.stats()["hits"] >= hits + len(FIELDS)
    assert len(got) == len(want) >= len(FIELDS)
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)


def _child_call(queue):
    s0 = resultpool.stats()
    a = resultpool.empty((1000,))  # no kernel: Numba's OpenMP pool does not survive a fork
    a[:] = 1.0
    del a
    queue.put((s0, resultpool.stats()))


def test_a_forked_child_starts_with_an_empty_pool_and_a_free_lock():
    import multiprocessing

    ROBOT.deformation(*_states())  # the parent holds memory
    assert resultpool.stats()["blocks"] == len(FIELDS)
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    with resultpool._lock:  # held by this thread at the fork: the child must not wait for it
        child = ctx.Process(target=_child_call, args=(queue,))
        child.start()
    before, after = queue.get(timeout=20)
    child.join(timeout=60)
    assert child.exitcode == 0
    assert before["held"] == before["blocks"] == before["hits"] == 0
    assert after["blocks"] == 1 and after["misses"] == 1  # its own array, in its own pool
    assert resultpool.stats()["blocks"] == len(FIELDS)  # the parent's is untouched
