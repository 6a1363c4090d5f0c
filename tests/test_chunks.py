"""Batches larger than a chunk give the same results, indices and reports as one pass."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import batches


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
    robot.generalized_forces(p, pd, pdd, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(64, 200), (128, 200), (192, 200), (200, 200)]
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
