"""Batches larger than a chunk give the same results, indices and reports as one pass."""
import numpy as np
import pytest

import pkmflex as pf
import pkmflex.manipulator as manipulator
from conftest import random_states


@pytest.fixture
def small_chunks(monkeypatch):
    monkeypatch.setattr(manipulator, "CHUNK", 64)


def test_chunked_equals_one_pass(small_chunks):
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(1000, seed=50)
    f = np.array([100.0, -50.0, 3.0])
    np.testing.assert_array_equal(robot.actuator_forces(p, pd, pdd, f_ext=f),
                                  robot._actuator_forces(p, pd, pdd, f_ext=f))
    np.testing.assert_array_equal(robot.jacobian(p), robot._jacobian(p))
    d, d1 = robot.deformation(p, pd, pdd), robot._deformation(p, pd, pdd)
    np.testing.assert_array_equal(d.d_alpha, d1.d_alpha)
    np.testing.assert_array_equal(d.u_joint, d1.u_joint)
    np.testing.assert_array_equal(robot.inverse_kinematics(p).phi, robot._inverse_kinematics(p).phi)
    # a single pdot for the whole batch
    np.testing.assert_array_equal(robot.bias_forces(p, pd[0]), robot._bias_forces(p, pd[0]))


def test_chunked_error_names_the_index_in_the_whole_batch(small_chunks):
    robot = pf.Manipulator.paper_case("one")
    p, pd, pdd = random_states(1000, seed=51)
    p[[700, 900], 0] = 2.5
    with pytest.raises(ValueError, match=r"sample 700 \(") as err:
        robot.actuator_forces(p, pd, pdd)
    assert err.value.index == 700
    masked = robot.generalized_forces(p, pd, pdd, on_invalid="mask")
    assert masked.counts == {"unreachable": 2}
    assert np.flatnonzero(~masked.valid).tolist() == [700, 900]
    assert "sample 700" in masked.report.first
    assert np.isnan(masked.value[[700, 900]]).all() and np.isfinite(np.delete(masked.value, [700, 900], 0)).all()


def test_chunked_mismatch_names_the_whole_batch(small_chunks):
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(1000, seed=52)
    with pytest.raises(ValueError, match="pddot has 999 samples, p has 1000"):
        robot.generalized_forces(p, pd, pdd[:999])
