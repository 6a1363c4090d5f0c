"""Batches larger than a chunk give the same results, indices and reports as one pass."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.engine import batches


@pytest.fixture
def small_chunks(monkeypatch):
    monkeypatch.setattr(batches, "CHUNK", 64)


def test_chunked_equals_one_pass(monkeypatch):
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = pf.random_states(1000, seed=50)
    fe = np.array([100.0, -50.0, 3.0])
    calls = {
        "tau": lambda: robot.actuator_forces(p, pd, pdd, f_ext=fe),
        "J": lambda: robot.jacobian(p),
        "d": lambda: robot.deformation(p, pd, pdd),
        "phi": lambda: robot.inverse_kinematics(p).phi,
        "C": lambda: robot.bias_forces(p, pd[0]),  # one pdot for the whole batch
        "M": lambda: robot.mass_matrix(p),
    }
    whole = {k: call() for k, call in calls.items()}
    monkeypatch.setattr(batches, "CHUNK", 64)
    for k, call in calls.items():
        part = call()
        if k == "d":
            for name in ("d_alpha", "u", "u_joint", "U", "tau"):
                np.testing.assert_array_equal(getattr(part, name), getattr(whole[k], name))
        else:
            np.testing.assert_array_equal(part, whole[k])


def test_progress_counts_the_chunks(small_chunks):
    robot = pf.Manipulator.paper_case("one")
    p, pd, pdd = pf.random_states(200, seed=53)
    calls = []
    robot.jacobian(p, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(64, 200), (128, 200), (192, 200), (200, 200)]
    calls.clear()  # the row kernels' chunks are ROW_CHUNK_FACTOR = 4 times larger
    p, pd, pdd = pf.random_states(600, seed=53)
    robot.generalized_forces(p, pd, pdd, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(256, 600), (512, 600), (600, 600)]
    with pytest.raises(TypeError, match="progress must be"):
        robot.jacobian(p, progress="yes")


def test_chunked_error_names_the_index_in_the_whole_batch(small_chunks):
    robot = pf.Manipulator.paper_case("one")
    p, pd, pdd = pf.random_states(1000, seed=51)
    p[[700, 900], 0] = 2.5
    with pytest.raises(ValueError, match=r"sample 700 \(") as err:
        robot.actuator_forces(p, pd, pdd)
    assert err.value.index == 700
    masked = robot.generalized_forces(p, pd, pdd, on_invalid="mask")
    assert masked.counts == {"unreachable": 2}
    assert np.flatnonzero(~masked.valid).tolist() == [700, 900]
    assert "sample 700" in masked.report.first
    assert np.isnan(masked.value[[700, 900]]).all()
    assert np.isfinite(np.delete(masked.value, [700, 900], 0)).all()
    pd[650, 1] = np.nan
    with pytest.raises(ValueError, match=r"pdot is not finite at sample 650: ") as err:
        robot.bias_forces(p, pd)
    assert err.value.index == 650


def test_chunked_mismatch_names_the_whole_batch(small_chunks):
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = pf.random_states(1000, seed=52)
    with pytest.raises(ValueError, match="pddot has 999 samples, p has 1000"):
        robot.generalized_forces(p, pd, pdd[:999])


@pytest.mark.parametrize("chunk", [64, batches.CHUNK])
def test_row_kernels_take_inputs_in_any_layout(monkeypatch, chunk):
    """The API's row kernels read the users' arrays in place: read-only, Fortran-ordered,
    strided, float32 and single-sample (repeated) inputs give the column kernels' values on
    the same float64 samples, bit for bit, over whole and partial chunks."""
    from pkmflex.engine import kernels

    monkeypatch.setattr(batches, "CHUNK", chunk)
    robot = pf.Manipulator.paper_case("two")
    n = 1001
    p, pd, pdd = pf.random_states(2 * n, seed=54)
    p, pd = p[::2], pd[::2]  # strided views
    pdd = np.asfortranarray(pdd[:n])
    pdd.flags.writeable = False
    f32 = np.random.default_rng(55).normal(0, 100, (n, 3)).astype(np.float32)
    single = np.array([10.0, -20.0, 3.0])
    cols = [np.ascontiguousarray(np.asarray(a, dtype=np.float64).T) for a in (p, pd, pdd)]
    for f, fc in ((f32, f32.astype(np.float64).T), (single, np.repeat(single[:, None], n, 1))):
        fc = np.ascontiguousarray(fc)
        tau, d_alpha, cond = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
        kernels.full_chain(*cols, fc, robot.theta, robot.active, tau, d_alpha, cond)
        got = robot.actuator_forces(p, pd, pdd, f)
        np.testing.assert_array_equal(got, tau.T)
        assert got.flags.c_contiguous and got.flags.writeable and got.base is None
        out = [np.empty((k, n)) for k in (5, 3, 3, 3, 1, 1)]
        kernels.deformation_chain(*cols, fc, robot.theta, robot.active, *out)
        d = robot.deformation(p, pd, pdd, f)
        for name, want in zip(("tau", "u", "u_joint", "U"), out):
            np.testing.assert_array_equal(getattr(d, name), want.T)
        np.testing.assert_array_equal(d.d_alpha, out[4][0])
    Q = np.empty((3, n))
    kernels.generalized_forces(*cols, robot.theta, Q)
    np.testing.assert_array_equal(robot.generalized_forces(p, pd, pdd), Q.T)
    assert not pdd.flags.writeable  # the input is not touched


@pytest.mark.parametrize("method", ["actuator_forces", "deformation", "generalized_forces"])
def test_a_non_finite_result_and_a_singular_pose_are_found_in_any_chunk(
    small_chunks, monkeypatch, method
):
    """The row kernels flag the samples to confirm; the chunk loop confirms them: rates so
    large that the outputs overflow give "non-finite result" at that sample's index, a pose
    past cond_max "singular" (also in the chunks with nothing else to confirm: chunks of 64),
    and every other sample equals the same call on it alone."""
    monkeypatch.setattr(batches, "ROW_CHUNK_FACTOR", 1)
    robot = pf.Manipulator.paper_case("two", cond_max=9.0)
    p, pd, pdd = pf.random_states(400, seed=54, robot=pf.Manipulator.paper_case("two"))
    cond = np.array([np.linalg.cond(robot.jacobian(x)[robot.active > 0]) for x in p])
    far = np.flatnonzero(cond > 9.0)
    assert 50 < far.size < 350
    singular = far if method != "generalized_forces" else far[:0]  # Q inverts no J_a
    near = np.setdiff1d(np.arange(400), far)
    overflow = near[[near.size // 3, -1]]  # a sample singular would be reported as singular
    pd[overflow] = 1e160
    call = getattr(robot, method)
    bad = np.union1d(singular, overflow)
    with pytest.raises(pf.InvalidSampleError, match=f"sample {bad[0]} ") as err:
        call(p, pd, pdd)
    assert err.value.index == bad[0]
    masked = call(p, pd, pdd, on_invalid="mask")
    assert np.flatnonzero(~masked.valid).tolist() == bad.tolist()
    want = {"non-finite result": 2} | ({"singular": far.size} if singular.size else {})
    assert masked.counts == want
    ok = np.setdiff1d(np.arange(400), bad)
    alone = getattr(pf.Manipulator.paper_case("two"), method)(p[ok], pd[ok], pdd[ok])
    value = masked.value
    if method == "deformation":
        value, alone = value.tau, alone.tau
    np.testing.assert_array_equal(value[ok], alone)
    assert np.isnan(value[bad]).all()


def test_the_one_sample_outside_the_small_deformation_model_is_found_in_any_chunk(small_chunks):
    """The deformation twin flags the samples past the small-deformation limits, and the
    check runs only for a batch with a flag: one sample 5 % past |d_alpha|'s limit among 1000
    (16 chunks) is named by its index, 5 % below none is."""
    import warnings

    from pkmflex.engine import validity
    from pkmflex.model import errors

    base = pf.Parameters.paper().replace(k=1e30)  # rigid joints: d_alpha ~ 1/E0
    robot = pf.Manipulator(base, actuators=("q1", "q2", "l2"))
    p, pd, pdd = pf.random_states(1000, seed=55, robot=robot)
    d_alpha = np.abs(robot.deformation(p, pd, pdd).d_alpha)
    worst = int(np.argmax(d_alpha))
    for factor in (1.05, 0.95):
        E0 = base.E0 * d_alpha[worst] / (factor * validity.D_ALPHA_MAX)
        weak = pf.Manipulator(base.replace(E0=E0), actuators=("q1", "q2", "l2"))
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            weak.deformation(p, pd, pdd)
        got = [str(w.message) for w in record if issubclass(w.category, errors.ValidityWarning)]
        if factor > 1:
            assert len(got) == 1 and f"at sample {worst} exceeds" in got[0], got
            assert "at 1 sample(s)" in got[0]
        else:
            assert got == []


def test_read_only_inputs_are_read_in_place_where_their_memory_is_writable():
    """The row kernels are compiled for writable arrays: a read-only view of writable memory
    (a Trajectory's samples) is read in place, read-only memory is copied, and both give the
    values of the writable array."""
    base = np.arange(30.0).reshape(10, 3)
    view = base[2:8]
    view.flags.writeable = False
    got = batches._writable_rows(view)
    assert got.flags.writeable and np.shares_memory(got, base) and np.array_equal(got, view)
    frozen = np.arange(30.0).reshape(10, 3).copy()  # owns its memory
    frozen.flags.writeable = False
    got = batches._writable_rows(frozen[1:4])
    assert got.flags.writeable and not np.shares_memory(got, frozen)
    assert np.array_equal(got, frozen[1:4])
    robot = pf.Manipulator.paper_case("two")
    traj = pf.paper_trajectory(n=301)
    assert not traj.p.flags.writeable
    want = robot.actuator_forces(traj.p.copy(), traj.pdot.copy(), traj.pddot.copy())
    np.testing.assert_array_equal(robot.actuator_forces(traj.p, traj.pdot, traj.pddot), want)
