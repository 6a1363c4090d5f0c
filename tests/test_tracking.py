"""track(): computed-torque tracking under force limits, and time_scale_limit().

Independent truths: with the plant equal to the model and no saturation, the tracking error
obeys e'' + kd e' + kp e = 0 exactly, whose closed-form solution the error must follow; the
largest time-scale factor against the inverse dynamics along a trajectory planned anew by
ruckig with the scaled limits.
"""

import math

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex.motion import tracking

pytest.importorskip("scipy")
CASES = ("none", "one", "two")


@pytest.fixture(scope="module")
def path():
    return pf.paper_trajectory(n=301)


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_error_follows_the_closed_form_without_saturation(path, case, set_name):
    robot = pf.Manipulator.paper_case(case, SETS[set_name])
    w = 20.0  # kp = w^2, kd = 2 w: critically damped
    e0 = np.array([2e-3, -1.5e-3, 3e-3])  # m, m, rad
    p0, v0, _ = path.at(0.0)
    res = pf.track(robot, path, kp=w * w, kd=2 * w, p0=p0 + e0, pdot0=v0)
    assert res.integration.completed and res.saturation_onset is None
    closed = e0 * ((1.0 + w * res.t) * np.exp(-w * res.t))[:, None]
    np.testing.assert_allclose(res.p - res.p_ref, closed, rtol=0, atol=1e-8)
    assert res.max_error_position == pytest.approx(math.hypot(*e0[:2]), rel=1e-9)


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_time_scale_limit_is_exact(path, case, set_name):
    robot = pf.Manipulator.paper_case(case, SETS[set_name])
    s, binding, t_b = pf.time_scale_limit(robot, path, tau_max=1e4)
    assert 0.5 < s < 3.0 and binding in robot.actuators and 0.0 <= t_b <= path.duration
    j = ("q1", "q2", "l1", "l2", "l3").index(binding)
    for factor, inside in ((1.0 - 1e-7, True), (1.0 + 1e-7, False)):
        fast = tracking.scaled(path, s * factor)  # planned anew by ruckig
        assert fast.duration == pytest.approx(path.duration / (s * factor), rel=1e-12)
        tau = robot.actuator_forces(fast.p, fast.pdot, fast.pddot)
        assert (np.abs(tau).max() <= 1e4) == inside
        k = int(np.argmax(np.abs(tau[:, j])))
        assert abs(abs(tau[k, j]) - 1e4) < 1e-2
        assert fast.t[k] * s * factor == pytest.approx(t_b, abs=1e-9)


@pytest.mark.parametrize("set_name", SETS)
def test_a_faster_path_saturates_and_the_error_grows(path, set_name):
    robot = pf.Manipulator.paper_case("two", SETS[set_name])
    s, _, _ = pf.time_scale_limit(robot, path)
    slow = pf.track(robot, tracking.scaled(path, 0.95 * s), kp=400.0, kd=40.0)
    fast = pf.track(robot, tracking.scaled(path, 1.2 * s), kp=400.0, kd=40.0)
    assert slow.saturation_onset is None and slow.max_error_position < 1e-8
    assert fast.integration.completed and fast.saturation_onset is not None
    assert fast.max_error_position > 1e-4
    # the applied forces are the commands clipped to the limits, inactive ones zero
    np.testing.assert_array_equal(fast.tau, np.clip(fast.tau_cmd, -1e4, 1e4))
    assert np.abs(fast.tau).max() == pytest.approx(1e4)
    np.testing.assert_array_equal(fast.saturated, np.abs(fast.tau_cmd) > 1e4)
    # before the first saturation the tracking is exact
    before = fast.t < fast.saturation_onset
    assert before.any() and fast.error_position[before].max() < 1e-8
    intervals = fast.saturation_intervals()
    assert intervals and intervals[0][0] == fast.saturation_onset
    assert set(fast.saturated_time()) == {a for *_, acts in intervals for a in acts}
    assert "saturation from t =" in fast.summary()


def test_a_callable_distribution_is_used():
    robot = pf.Manipulator.paper_case("one")
    path = pf.paper_trajectory(n=51)
    calls = []

    def distribution(p, pdot, pddot, f_ext):
        calls.append(1)
        return robot.actuator_forces(p, pdot, pddot, f_ext)

    a = pf.track(robot, path, 100.0, 20.0, distribution=distribution)
    b = pf.track(robot, path, 100.0, 20.0)
    assert calls and np.abs(a.p - b.p).max() == 0.0


def test_a_known_external_force_is_compensated():
    robot = pf.Manipulator.paper_case("two")
    path = pf.paper_trajectory(n=51)
    res = pf.track(robot, path, 100.0, 20.0, f_ext=[1500.0, 0.0, 0.0])
    assert res.max_error_position < 1e-8
    free = robot.actuator_forces(path.p, path.pdot, path.pddot, [1500.0, 0.0, 0.0])
    np.testing.assert_allclose(res.tau, free, rtol=0, atol=1e-4)


@pytest.mark.parametrize(
    "kw, error, match",
    [
        (dict(kp=-1.0), ValueError, "kp must be finite and >= 0"),
        (dict(kd=[1.0, 2.0]), ValueError, "kd must be a number or 3 numbers"),
        (dict(distribution="min-max"), ValueError, "unknown distribution 'min-max'"),
        (dict(distribution=3), TypeError, "distribution must be a name or a callable"),
        (dict(tau_max=-5.0), ValueError, "tau_max must be positive"),
        (dict(f_ext=[1.0, 2.0]), ValueError, "f_ext must be a finite wrench"),
    ],
)
def test_bad_arguments(kw, error, match):
    robot = pf.Manipulator.paper_case("one")
    path = pf.paper_trajectory(n=11)
    args = dict(kp=100.0, kd=20.0)
    args.update(kw)
    with pytest.raises(error, match=match):
        pf.track(robot, path, args.pop("kp"), args.pop("kd"), **args)
    with pytest.raises(TypeError, match="traj must be a Trajectory"):
        pf.track(robot, path.p, 1.0, 1.0)


def test_tracking_figure_writes_its_data(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from pkmflex.io import tables

    robot = pf.Manipulator.paper_case("one")
    path = pf.paper_trajectory(n=101)
    s, _, _ = pf.time_scale_limit(robot, path)
    res = pf.track(robot, tracking.scaled(path, 1.3 * s), kp=400.0, kd=40.0)
    pf.plots.tracking_figure(tmp_path / "trk.png", res)
    assert (tmp_path / "trk.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    data = tables.read_csv(tmp_path / "trk.csv")
    np.testing.assert_array_equal(data["t [s]"], res.t)
    np.testing.assert_array_equal(data["error_A [m]"], res.error_position)
    for j, joint in enumerate(("q1", "q2", "l1", "l2")):
        np.testing.assert_array_equal(data[f"tau_{joint} [N]"], res.tau[:, j])
        np.testing.assert_array_equal(data[f"saturated_{joint}"], res.saturated[:, j])
    assert "tau_l3 [N]" not in data  # inactive in case one
    assert data["saturated_q2"].any()
