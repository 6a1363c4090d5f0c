"""The jerk-limited straight-line trajectory: limits, rest-to-rest, path, alpha linear in s."""

import math

import numpy as np
import pytest
import ruckig  # noqa: F401  (test extra: a missing ruckig fails the run, it never skips)

import pkmflex as pf

LIMITS = dict(v_max=1.2, a_max=10.0, j_max=100.0)


@pytest.fixture(scope="module")
def paper():
    return pf.paper_trajectory(n=20001)


def test_paper_ends_at_rest_at_the_paper_poses(paper):
    assert paper.p[0] == pytest.approx([-0.4, 0.4, -math.pi / 10], abs=1e-15)
    assert paper.p[-1] == pytest.approx([0.4, 0.4, math.pi / 10], abs=1e-15)
    for a in (paper.pdot, paper.pddot):
        assert np.abs(a[[0, -1]]).max() < 1e-12
    assert paper.t[0] == 0.0 and np.allclose(np.diff(paper.t), paper.t[-1] / (len(paper) - 1))


def test_limits_hold_on_the_sampled_profile(paper):
    speed = np.hypot(paper.pdot[:, 0], paper.pdot[:, 1])
    accel = np.hypot(paper.pddot[:, 0], paper.pddot[:, 1])
    assert speed.max() <= 1.2 * (1 + 1e-9)
    assert accel.max() <= 10.0 * (1 + 1e-9)
    # the limits are reached (time-optimal profile on a path this long)
    assert speed.max() == pytest.approx(1.2, rel=1e-6)
    assert accel.max() == pytest.approx(10.0, rel=1e-3)
    # jerk from a finite difference of the sampled acceleration (piecewise linear in t)
    jerk = np.diff(paper.sddot) / np.diff(paper.t)
    assert np.abs(jerk).max() <= 100.0 * (1 + 1e-6)


def test_derivatives_are_consistent_by_finite_differences(paper):
    t, dt = paper.t, paper.t[1] - paper.t[0]
    # central differences of s and sdot against the reported sdot and sddot
    v_fd = (paper.s[2:] - paper.s[:-2]) / (2 * dt)
    a_fd = (paper.sdot[2:] - paper.sdot[:-2]) / (2 * dt)
    assert np.abs(v_fd - paper.sdot[1:-1]).max() < 100.0 * dt**2
    assert np.abs(a_fd - paper.sddot[1:-1]).max() < 100.0 * dt
    j_fd = (paper.sddot[2:] - paper.sddot[:-2]) / (2 * dt)
    smooth = np.abs(paper.sdddot[2:] - paper.sdddot[:-2]) == 0  # away from jerk switches
    assert np.abs(j_fd - paper.sdddot[1:-1])[smooth].max() < 1e-6
    # pose rates are the path derivatives times the fixed direction
    for k in range(3):
        p_fd = (paper.p[2:, k] - paper.p[:-2, k]) / (2 * dt)
        assert np.abs(p_fd - paper.pdot[1:-1, k]).max() < 1e-6
    assert t[-1] == pytest.approx(paper.duration)


def test_straight_line_and_alpha_linear_in_path_length(paper):
    x, y, alpha = paper.p.T
    assert np.abs(y - 0.4).max() < 1e-15
    s = np.hypot(x + 0.4, y - 0.4)  # path length of A from the start
    assert s == pytest.approx(paper.s, abs=1e-12)
    assert alpha == pytest.approx(-math.pi / 10 + s / 0.8 * (math.pi / 5), abs=1e-12)
    assert np.all(np.diff(paper.s) >= -1e-15)  # rest to rest, never backwards


def test_oblique_line_short_path_and_limits():
    start, end = (-0.2, 0.3, 0.1), (0.1, 0.7, -0.2)
    tr = pf.line_trajectory(start, end, v_max=0.5, a_max=2.0, j_max=30.0, n=4001)
    L = math.hypot(0.3, 0.4)
    assert tr.length == pytest.approx(L)
    assert tr.s[-1] == pytest.approx(L, abs=1e-14)
    direction = (np.array(end) - np.array(start)) / L
    assert tr.p == pytest.approx(np.array(start) + tr.s[:, None] * direction, abs=1e-14)
    speed = np.hypot(tr.pdot[:, 0], tr.pdot[:, 1])
    assert speed.max() <= 0.5 * (1 + 1e-9)
    assert np.abs(tr.sddot).max() <= 2.0 * (1 + 1e-9)
    assert np.abs(np.diff(tr.sddot) / np.diff(tr.t)).max() <= 30.0 * (1 + 1e-6)


def test_time_optimal_duration_of_a_full_seven_segment_profile():
    # all limits reached: T = L/v + v/a + a/j (textbook seven-segment formula)
    tr = pf.line_trajectory((-0.4, 0.4, 0.0), (0.4, 0.4, 0.0), n=3, **LIMITS)
    assert tr.duration == pytest.approx(0.8 / 1.2 + 1.2 / 10.0 + 10.0 / 100.0, rel=1e-9)


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(v_max=0.0), "v_max"),
        (dict(a_max=-1.0), "a_max"),
        (dict(j_max=math.inf), "j_max"),
        (dict(v_max=math.nan), "v_max"),
        (dict(n=1), "n must be at least 2"),
        (dict(n=10.5), "integer"),
    ],
)
def test_bad_arguments(kw, match):
    with pytest.raises(ValueError, match=match):
        pf.line_trajectory((-0.4, 0.4, 0.0), (0.4, 0.4, 0.0), **kw)


def test_bad_endpoints():
    with pytest.raises(ValueError, match="same pose"):
        pf.line_trajectory((0.1, 0.4, 0.3), (0.1, 0.4, 0.3))
    with pytest.raises(ValueError, match="shape"):
        pf.line_trajectory((0.1, 0.4), (0.2, 0.4, 0.0))
    with pytest.raises(ValueError, match="finite"):
        pf.line_trajectory((0.1, np.nan, 0.0), (0.2, 0.4, 0.0))


def test_the_compiled_sampler_is_each_segments_profile_on_its_line():
    """Truth: each segment's Profile (NumPy's closed form) placed on its line by hand, at times
    inside, on the boundaries and outside the motion."""
    motion = pf.Trajectory.from_waypoints(
        [[-0.4, 0.4, 0.0], [0.2, 0.6, 0.3], [0.2, 0.6, -0.2], [0.4, 0.4, 0.0]], n=101
    ).profile
    starts = np.concatenate([[0.0], np.cumsum([pr.duration for pr in motion.profiles])])
    t = np.concatenate([np.linspace(-0.5, starts[-1] + 0.5, 3001), starts])
    got = motion.sample(t)
    travelled = 0.0
    for k, pr in enumerate(motion.profiles):
        last = k == len(motion.profiles) - 1
        on = (t >= starts[k]) & ((t < starts[k + 1]) | last) if k else (t < starts[1])
        sig, sd, sdd, sddd = pr(t[on] - starts[k])
        d = motion.directions[k]
        want = motion.waypoints[k] + sig[:, None] * d
        at_end = t[on] >= starts[k + 1]
        want[at_end] = motion.waypoints[k + 1]
        np.testing.assert_array_equal(got["p"][on], want)
        np.testing.assert_array_equal(got["pdot"][on], sd[:, None] * d)
        np.testing.assert_array_equal(got["pddot"][on], sdd[:, None] * d)
        if motion.moves_A[k]:
            np.testing.assert_array_equal(got["s"][on], travelled + sig)
            np.testing.assert_array_equal(got["sdddot"][on], sddd)
            travelled += pr.length
        else:
            assert (got["s"][on] == travelled).all() and (got["sdot"][on] == 0).all()
    assert not motion.moves_A[1]  # the turn in place is covered
