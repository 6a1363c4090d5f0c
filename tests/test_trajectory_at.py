"""Trajectory.at(t): the jerk-limited profile itself at any time, against ruckig's own
evaluation (Trajectory.at_time of a separately planned profile) and by differences."""

import math

import numpy as np
import pytest

import pkmflex as pf

ruckig = pytest.importorskip("ruckig")


def ruckig_states(length, v_max, a_max, j_max, times):
    """(s, sdot, sddot) at ``times`` from a profile planned here with ruckig."""
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [length], [0.0], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [v_max], [a_max], [j_max]
    traj = ruckig.Trajectory(1)
    ruckig.Ruckig(1).calculate(inp, traj)
    out = np.array([[v[0] for v in traj.at_time(float(t))] for t in times])
    return out[:, 0], out[:, 1], out[:, 2], traj.duration


@pytest.mark.parametrize(
    "limits",
    [
        dict(v_max=1.2, a_max=10.0, j_max=100.0),
        dict(v_max=0.5, a_max=2.0, j_max=30.0),
        dict(v_max=3.0, a_max=1.0, j_max=400.0),
    ],
)
def test_at_matches_ruckig_at_random_times(limits):
    start, end = np.array([-0.2, 0.3, 0.1]), np.array([0.1, 0.7, -0.2])
    tr = pf.line_trajectory(start, end, n=11, **limits)
    L = math.hypot(0.3, 0.4)
    times = np.random.default_rng(80).uniform(0.0, tr.duration, 500)
    s, sd, sdd, duration = ruckig_states(
        L, limits["v_max"], limits["a_max"], limits["j_max"], times
    )
    assert tr.duration == pytest.approx(duration, rel=1e-15)
    p, pdot, pddot = tr.at(times)
    u = (end - start) / L
    np.testing.assert_allclose(p, start + s[:, None] * u, rtol=0, atol=1e-15)
    np.testing.assert_allclose(pdot, sd[:, None] * u, rtol=0, atol=1e-14)
    np.testing.assert_allclose(pddot, sdd[:, None] * u, rtol=0, atol=1e-12)


def test_at_the_sample_times_gives_the_samples():
    tr = pf.paper_trajectory(n=1001)
    p, pdot, pddot = tr.at(tr.t)
    np.testing.assert_allclose(p, tr.p, rtol=0, atol=1e-15)
    np.testing.assert_allclose(pdot, tr.pdot, rtol=0, atol=1e-14)
    np.testing.assert_allclose(pddot, tr.pddot, rtol=0, atol=1e-12)


def test_rates_are_the_derivatives_between_samples():
    """Central differences of at() at times between the samples (not an interpolation)."""
    tr = pf.paper_trajectory(n=5)  # five samples only
    t = np.linspace(0.01, tr.duration - 0.01, 400)
    h = 1e-6
    p_plus, v_plus, _ = tr.at(t + h)
    p_minus, v_minus, _ = tr.at(t - h)
    _, v, a = tr.at(t)
    np.testing.assert_allclose((p_plus - p_minus) / (2 * h), v, rtol=0, atol=1e-8)
    np.testing.assert_allclose((v_plus - v_minus) / (2 * h), a, rtol=0, atol=1e-6)
    # jerk-limited: |d pddot / dt| <= j_max along the path direction
    jerk = np.linalg.norm(((tr.at(t + h)[2] - tr.at(t - h)[2]) / (2 * h))[:, :2], axis=1)
    assert jerk.max() <= tr.j_max * (1 + 1e-6)


def test_rest_outside_the_motion_and_shapes():
    tr = pf.paper_trajectory(n=11)
    p, v, a = tr.at(-1.0)
    assert p.shape == v.shape == a.shape == (3,)
    np.testing.assert_array_equal(p, tr.start)
    np.testing.assert_array_equal(v, 0.0)
    np.testing.assert_array_equal(a, 0.0)
    p, v, a = tr.at([tr.duration, 5.0])
    assert p.shape == (2, 3)
    np.testing.assert_array_equal(p, [tr.end, tr.end])
    np.testing.assert_array_equal(v, 0.0)
    assert tr.at(np.zeros((4, 2)))[0].shape == (4, 2, 3)


def test_bad_times_and_sample_only_trajectories():
    tr = pf.paper_trajectory(n=11)
    with pytest.raises(ValueError, match="finite"):
        tr.at([0.1, np.nan])
    with pytest.raises(ValueError, match="time"):
        tr.at("soon")
    samples = pf.Trajectory(
        t=tr.t,
        p=tr.p,
        pdot=tr.pdot,
        pddot=tr.pddot,
        s=tr.s,
        sdot=tr.sdot,
        sddot=tr.sddot,
        sdddot=tr.sdddot,
        start=tr.start,
        end=tr.end,
        v_max=tr.v_max,
        a_max=tr.a_max,
        j_max=tr.j_max,
    )
    with pytest.raises(ValueError, match="samples only"):
        samples.at(0.1)
