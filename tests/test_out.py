"""``out=``: the API writes into the caller's arrays exactly what it would return anew."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.engine import batches

ROBOT = pf.Manipulator.paper_case("two")
DEFORMATION_FIELDS = ("d_alpha", "u", "u_joint", "U", "tau")


def _states(n=300, seed=71):
    p, pd, pdd = pf.random_states(n, seed=seed)
    f = np.random.default_rng(seed).uniform(-500.0, 500.0, (n, 3))
    return p, pd, pdd, f


def _stale(shape):
    """An array of stale values: every entry must be overwritten."""
    a = np.full(shape, 7.0)
    a.flat[::3] = np.nan
    return a


@pytest.mark.parametrize("chunk", [64, batches.CHUNK])
@pytest.mark.parametrize(
    "distribution", ["min-norm", "weighted", "min-deformation", "min-max-force", "stiffness"]
)
def test_actuator_forces_into_out_equal_a_new_result(monkeypatch, chunk, distribution):
    monkeypatch.setattr(batches, "CHUNK", chunk)
    p, pd, pdd, f = _states()
    kw = dict(f_ext=f, distribution=distribution)
    if distribution != "stiffness":
        kw["tau_max"] = 1e6  # every sample feasible
    new = ROBOT.actuator_forces(p, pd, pdd, **kw)
    out = _stale(new.shape)
    got = ROBOT.actuator_forces(p, pd, pdd, out=out, **kw)
    assert got is out
    np.testing.assert_array_equal(out, new)
    assert np.abs(out).max() > 1.0  # real forces, not a constant


@pytest.mark.parametrize("chunk", [64, batches.CHUNK])
def test_generalized_forces_and_deformation_into_out(monkeypatch, chunk):
    monkeypatch.setattr(batches, "CHUNK", chunk)
    p, pd, pdd, f = _states()
    q = _stale((len(p), 3))
    assert ROBOT.generalized_forces(p, pd, pdd, out=q) is q
    np.testing.assert_array_equal(q, ROBOT.generalized_forces(p, pd, pdd))
    new = ROBOT.deformation(p, pd, pdd, f_ext=f)
    earlier = ROBOT.deformation(p[::-1].copy(), pd, pdd)  # another batch of the same size
    stale = {k: getattr(earlier, k).copy() for k in DEFORMATION_FIELDS}
    got = ROBOT.deformation(p, pd, pdd, f_ext=f, out=earlier)
    for k in DEFORMATION_FIELDS:
        assert getattr(got, k) is getattr(earlier, k)
        np.testing.assert_array_equal(getattr(got, k), getattr(new, k))
        assert not np.array_equal(getattr(got, k), stale[k])


def test_a_single_sample_into_out():
    p, pd, pdd, f = _states(1)
    out = _stale(5)
    assert ROBOT.actuator_forces(p[0], pd[0], pdd[0], f[0], out=out) is out
    np.testing.assert_array_equal(out, ROBOT.actuator_forces(p, pd, pdd, f)[0])
    with pytest.raises(ValueError, match=r"shape \(5,\), got float64 \(1, 5\)"):
        ROBOT.actuator_forces(p[0], pd[0], pdd[0], out=np.empty((1, 5)))


def test_masked_into_out_has_nan_at_the_bad_samples_only(monkeypatch):
    monkeypatch.setattr(batches, "CHUNK", 64)
    p, pd, pdd, f = _states()
    p[[5, 170], 0] = 2.5  # unreachable
    new = ROBOT.actuator_forces(p, pd, pdd, f, on_invalid="mask")
    out = _stale((len(p), 5))
    got = ROBOT.actuator_forces(p, pd, pdd, f, on_invalid="mask", out=out)
    assert got.value is out
    assert got.counts == {"unreachable": 2} == new.counts
    np.testing.assert_array_equal(out, new.value)  # NaN at 5 and 170, equal_nan by default
    assert np.flatnonzero(np.isnan(out).any(axis=1)).tolist() == [5, 170]


def test_on_an_error_out_is_written_only_before_the_bad_chunk(monkeypatch):
    monkeypatch.setattr(batches, "CHUNK", 64)
    monkeypatch.setattr(batches, "ROW_CHUNK_FACTOR", 1)
    p, pd, pdd, f = _states()
    p[200, 0] = 2.5
    out = np.full((len(p), 5), 7.0)
    with pytest.raises(pf.InvalidSampleError, match="sample 200"):
        ROBOT.actuator_forces(p, pd, pdd, f, out=out)
    good = ROBOT.actuator_forces(p[:192], pd[:192], pdd[:192], f[:192])
    np.testing.assert_array_equal(out[:192], good)  # the chunks before the bad one
    assert (out[256:] == 7.0).all()  # the chunks after it are not touched


@pytest.mark.parametrize(
    "out, error, message",
    [
        (np.empty((300, 5), np.float32), ValueError, r"float64 array of shape \(300, 5\)"),
        (np.empty((299, 5)), ValueError, r"got float64 \(299, 5\)"),
        (np.empty((300, 3)), ValueError, r"shape \(300, 5\), got float64 \(300, 3\)"),
        (np.empty((5, 300)).T, ValueError, "C-contiguous and writable"),
        ([[0.0] * 5] * 300, TypeError, "out must be a numpy array, got list"),
    ],
)
def test_a_wrong_out_is_refused_by_name_before_any_work(out, error, message):
    p, pd, pdd, f = _states()
    before = np.array(out, copy=True)
    with pytest.raises(error, match=message):
        ROBOT.actuator_forces(p, pd, pdd, f, out=out)
    np.testing.assert_array_equal(np.asarray(out), before)


def test_a_read_only_or_overlapping_out_is_refused():
    p, pd, pdd, f = _states()
    ro = np.empty((len(p), 5))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out must be C-contiguous and writable"):
        ROBOT.actuator_forces(p, pd, pdd, f, out=ro)
    rows = np.ascontiguousarray(p)
    with pytest.raises(ValueError, match="out overlaps an input or another output"):
        ROBOT.generalized_forces(rows, pd, pdd, out=rows)
    d = ROBOT.deformation(p, pd, pdd)
    shared = pf.model.results.Deformation(d.d_alpha, d.u, d.u, d.U, d.tau)  # u and u_joint alike
    with pytest.raises(ValueError, match="out.u_joint overlaps an input or another output"):
        ROBOT.deformation(p, pd, pdd, out=shared)


def test_deformation_needs_a_result_as_out():
    p, pd, pdd, f = _states()
    with pytest.raises(TypeError, match="deformation result of the same size .* got an array"):
        ROBOT.deformation(p, pd, pdd, out=np.empty((len(p), 5)))
    with pytest.raises(TypeError, match="dict has no tau, u, u_joint, U, d_alpha"):
        ROBOT.deformation(p, pd, pdd, out={"tau": np.empty((len(p), 5))})


def test_out_allocates_no_result_memory():
    """What ``out=`` is for: the call allocates only its chunk buffers, not the result
    (NumPy's allocations, traced by tracemalloc)."""
    import tracemalloc

    p, pd, pdd, f = _states(200_000, seed=72)
    tau = np.empty((len(p), 5))
    d = ROBOT.deformation(p, pd, pdd, f)
    ROBOT.actuator_forces(p, pd, pdd, f, out=tau)  # compiled before tracing

    def peak(call):
        tracemalloc.start()
        try:
            call()
            return tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()

    result = tau.nbytes  # 8 MB
    assert peak(lambda: ROBOT.actuator_forces(p, pd, pdd, f)) >= result
    assert peak(lambda: ROBOT.actuator_forces(p, pd, pdd, f, out=tau)) < 0.2 * result
    fields = sum(getattr(d, k).nbytes for k in DEFORMATION_FIELDS)  # 24 MB
    assert peak(lambda: ROBOT.deformation(p, pd, pdd, f, out=d)) < 0.1 * fields
