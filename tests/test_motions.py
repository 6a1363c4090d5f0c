"""Any motion: given samples (differentiated where needed), CSV files, waypoints, rotations.

Truths: closed-form derivatives of analytic motions, ruckig's own evaluation of its profile,
the textbook duration of a seven-phase profile, and the limits the profile must respect.
"""

import math
import warnings

import numpy as np
import pytest
from reference import parameter_sets

import pkmflex as pf
from pkmflex.engine import memory
from pkmflex.model import errors
from pkmflex.motion import profile, trajectory
from pkmflex.motion.trajectory import Trajectory

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")


# -- from_arrays --------------------------------------------------------------------------------
def test_rates_of_a_quadratic_motion_are_exact_on_any_spacing():
    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate([[0.0, 1.0], rng.random(60)]))  # non-uniform
    c0, c1, c2 = np.array([0.1, 0.4, -0.2]), np.array([0.3, -0.2, 0.5]), np.array([-0.4, 0.1, 0.8])
    p = c0 + c1 * t[:, None] + c2 * t[:, None] ** 2
    tr = Trajectory.from_arrays(t, p)
    np.testing.assert_allclose(tr.pdot, c1 + 2 * c2 * t[:, None], rtol=0, atol=1e-12)
    np.testing.assert_allclose(tr.pddot, np.broadcast_to(2 * c2, p.shape), rtol=0, atol=1e-9)
    assert tr.rates == trajectory.DIFFERENTIATION and tr.s is None and tr.phases == ()


def test_rates_of_a_smooth_motion_converge_at_second_order():
    errors = []
    for n in (201, 401, 801):
        t = np.linspace(0.0, 1.0, n)
        w = 2 * math.pi
        p = np.column_stack([0.1 * np.sin(w * t), 0.4 + 0.05 * np.cos(w * t), 0.2 * t**3])
        exact_v = np.column_stack([0.1 * w * np.cos(w * t), -0.05 * w * np.sin(w * t), 0.6 * t**2])
        exact_a = np.column_stack(
            [-0.1 * w * w * np.sin(w * t), -0.05 * w * w * np.cos(w * t), 1.2 * t]
        )
        tr = Trajectory.from_arrays(t, p)
        err_a = np.abs(tr.pddot - exact_a)
        errors.append((np.abs(tr.pdot - exact_v).max(), err_a[2:-2].max(), err_a.max()))
    for (v0, a0, e0), (v1, a1, e1) in zip(errors, errors[1:]):
        # halving dt quarters the error of the rates and of the accelerations inside; the
        # accelerations of the two end samples (a one-sided difference differentiated
        # again) are of first order
        assert 3.5 < v0 / v1 < 4.5 and 3.5 < a0 / a1 < 4.5
        assert 1.7 < e0 / e1 < 2.3


def test_given_rates_are_kept_and_a_simulation_runs_on_them():
    planned = pf.paper_trajectory(n=301)
    given = Trajectory.from_arrays(planned.t, planned.p, planned.pdot, planned.pddot)
    assert given.rates == "given"
    robot = pf.Manipulator.paper_case("one")
    a, b = pf.simulate(robot, planned), pf.simulate(robot, given)
    np.testing.assert_array_equal(a.d_alpha, b.d_alpha)
    # differentiated instead of given: the same forces to the differentiation's accuracy
    derived = pf.simulate(robot, Trajectory.from_arrays(planned.t, planned.p))
    assert np.abs(derived.tau - a.tau).max() < 0.05 * np.abs(a.tau).max()


@pytest.mark.parametrize(
    "kw, match",
    [
        (
            dict(t=[0.0, 1.0, 1.0], p=np.zeros((3, 3))),
            r"t must be strictly increasing: t\[2\] = 1.0 s <= t\[1\]",
        ),
        (dict(t=[0.0, np.nan, 2.0], p=np.zeros((3, 3))), "t is not finite at sample 1"),
        (dict(t=[0.0, 1.0, 2.0], p=np.zeros((3, 2))), r"p must have shape \(3, 3\)"),
        (
            dict(t=[0.0, 1.0, 2.0], p=[[0, 0, 0], [0, 0, np.inf], [0, 0, 0]]),
            "p is not finite at sample 1",
        ),
        (dict(t=[0.0, 1.0], p=np.zeros((2, 3))), "at least 3 samples"),
        (dict(t=[0.0, 1.0, 2.0], p=np.zeros((3, 3)), pdot=np.zeros((2, 3))), "pdot must have"),
        (dict(t=[[0.0, 1.0]], p=np.zeros((2, 3))), r"t must have shape \(N,\)"),
    ],
)
def test_bad_samples_are_named(kw, match):
    with pytest.raises(ValueError, match=match):
        Trajectory.from_arrays(**kw)


# -- from_csv -----------------------------------------------------------------------------------
def test_a_simulation_csv_reads_back_as_its_trajectory(tmp_path):
    robot = pf.Manipulator.paper_case("two")
    res = pf.simulate(robot, pf.paper_trajectory(n=151))
    res.to_csv(tmp_path / "run.csv")
    back = Trajectory.from_csv(tmp_path / "run.csv")
    assert back.rates == "given"
    for k in ("t", "p", "pdot", "pddot"):
        np.testing.assert_array_equal(getattr(back, k), getattr(res, k))


def test_a_plain_csv_of_poses_gets_its_rates_by_differentiation(tmp_path):
    t = np.linspace(0.0, 2.0, 81)
    p = np.column_stack([0.2 * t - 0.2, 0.4 + 0.0 * t, 0.1 * t**2])
    path = tmp_path / "poses.csv"
    np.savetxt(path, np.column_stack([t, p]), delimiter=",", header="t,x,y,alpha", comments="")
    tr = Trajectory.from_csv(path)
    np.testing.assert_allclose(tr.pdot[:, 2], 0.2 * t, atol=1e-12)
    np.testing.assert_allclose(tr.pdot[:, 0], 0.2, atol=1e-12)


@pytest.mark.parametrize(
    "text, match",
    [
        ("t,x,y\n0,0,0.4\n", "column.*alpha.*missing"),
        ("t [s],x [mm],y [m],alpha [rad]\n0,0,0.4,0\n", r"is in mm, expected m"),
        ("t,x,y,alpha,x\n0,0,0.4,0,1\n", "appears twice"),
        ("t,x,y,alpha,xdot\n0,0,0.4,0,1\n1,0,0.4,0,1\n2,0,0.4,0,1\n", "ydot, alphadot missing"),
        ("t,x,y,alpha\n0,0,0.4,0\n1,zero,0.4,0\n", "line 3, column 'x': 'zero' is not a number"),
        ("t,x,y,alpha\n0,0,0.4,0\n0.1,0.01\n", "line 3: 2 field.s., but the header has 4"),
        ("t,x,y,alpha\n", "a header row but no samples"),
        ("t;x;y;alpha\n0;0;0.4;0\n", "seems separated by ';'"),
        ("", "empty file"),
        ("t,x,y,alpha\n0,0,0.4,0\n0,0.1,0.4,0\n1,0.2,0.4,0\n", "strictly increasing"),
    ],
)
def test_bad_csv_files_are_named(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the error alone, no warning beside it
        with pytest.raises(ValueError, match=match) as exc:
            Trajectory.from_csv(path)
    assert "bad.csv" in str(exc.value) and "np." not in str(exc.value)


# -- the S-profile and waypoints ----------------------------------------------------------------
def test_the_closed_form_profile_is_ruckigs_own_evaluation():
    ruckig = pytest.importorskip("ruckig")
    prof = profile.plan_profile(0.8, 1.2, 10.0, 100.0)
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.target_position = [0.0], [0.8]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [1.2], [10.0], [100.0]
    ref = ruckig.Trajectory(1)
    ruckig.Ruckig(1).calculate(inp, ref)
    t = np.linspace(0.0, ref.duration, 4001)[:-1]
    s, sd, sdd, _ = prof(t)
    want = np.array([ref.at_time(float(x)) for x in t])[:, :, 0]
    assert np.abs(s - want[:, 0]).max() <= 1e-15
    assert np.abs(sd - want[:, 1]).max() <= 1e-14
    assert np.abs(sdd - want[:, 2]).max() <= 1e-13


def _duration(L, v, a, j):
    """Rest-to-rest time-optimal duration when every limit is reached (seven phases)."""
    return L / v + v / a + a / j


def test_waypoints_are_passed_at_rest_within_the_limits():
    w = [(-0.3, 0.4, 0.0), (0.1, 0.5, 0.2), (0.1, 0.5, -0.3), (0.3, 0.35, 0.0)]
    lim = dict(v_max=0.8, a_max=6.0, j_max=80.0)
    motion = trajectory.waypoint_motion(w, **lim)
    tr = motion.trajectory(6001)
    arrivals = motion.arrivals
    # each segment is its own rest-to-rest profile: durations add up
    seg = [trajectory.line_motion(w[k], w[k + 1], **lim).duration for k in range(3)]
    np.testing.assert_allclose(np.diff(arrivals), seg, rtol=1e-14)
    f = motion.sample(arrivals)
    np.testing.assert_array_equal(f["p"], np.array(w, dtype=float))
    assert np.abs(f["pdot"]).max() < 1e-12 and np.abs(f["pddot"]).max() < 1e-9
    speed = np.hypot(tr.pdot[:, 0], tr.pdot[:, 1])
    assert speed.max() <= 0.8 * (1 + 1e-12)
    assert np.hypot(tr.pddot[:, 0], tr.pddot[:, 1]).max() <= 6.0 * (1 + 1e-12)
    jerk = np.diff(tr.pddot, axis=0) / np.diff(tr.t)[:, None]
    assert np.hypot(jerk[:, 0], jerk[:, 1]).max() <= 80.0 * (1 + 1e-6)
    # the second segment turns the platform only: A stands still, alpha within its limits
    on = (tr.t > arrivals[1]) & (tr.t < arrivals[2])
    assert np.abs(tr.pdot[on, :2]).max() == 0.0
    assert np.abs(tr.pdot[on, 2]).max() <= profile.W_MAX * (1 + 1e-12)
    assert len([ph for ph in tr.phases if ph[2].startswith("segment 2")]) >= 3
    assert tr.s[-1] == pytest.approx(math.hypot(0.4, 0.1) + math.hypot(0.2, 0.15), abs=1e-14)
    via = Trajectory.from_waypoints(w, n=6001, **lim)
    np.testing.assert_array_equal(via.p, tr.p)


def test_a_rotation_only_move_is_a_valid_motion():
    tr = pf.line_trajectory(
        (0.05, 0.45, -0.4), (0.05, 0.45, 0.4), n=4001, w_max=1.5, dw_max=8.0, ddw_max=60.0
    )
    assert tr.duration == pytest.approx(_duration(0.8, 1.5, 8.0, 60.0), rel=1e-12)
    assert np.all(tr.p[:, :2] == [0.05, 0.45]) and np.all(tr.pdot[:, :2] == 0.0)
    assert tr.p[-1, 2] == 0.4 and tr.length == 0.0
    assert np.abs(tr.pdot[:, 2]).max() == pytest.approx(1.5, rel=1e-12)
    res = pf.simulate(pf.Manipulator.paper_case("one"), tr)
    assert np.isfinite(res.d_alpha).all() and np.abs(res.d_alpha).max() > 0.0


def test_angular_limits_slow_a_move_of_A_that_turns_fast():
    free = pf.line_trajectory((-0.1, 0.4, -0.5), (0.1, 0.4, 0.5), n=2001)
    assert np.abs(free.pdot[:, 2]).max() > 1.0  # A's limits alone
    slow = pf.line_trajectory(
        (-0.1, 0.4, -0.5), (0.1, 0.4, 0.5), n=2001, w_max=1.0, dw_max=10.0, ddw_max=100.0
    )
    assert np.abs(slow.pdot[:, 2]).max() <= 1.0 * (1 + 1e-12)
    # kappa = 5 rad/m: the profile of s runs under v = 0.2, a = 2, j = 20
    assert slow.duration == pytest.approx(_duration(0.2, 0.2, 2.0, 20.0), rel=1e-12)


def test_pieces_of_a_motion_are_the_whole_sampled_at_once():
    motion = trajectory.line_motion(pf.paper.PAPER_START, pf.paper.PAPER_END)
    whole = motion.trajectory(1001)
    parts = [motion.piece(1001, lo, min(1001, lo + 97)) for lo in range(0, 1001, 97)]
    for key in ("t", "p", "pdot", "pddot", "s", "sdot", "sddot", "sdddot"):
        np.testing.assert_array_equal(
            np.concatenate([getattr(p, key) for p in parts]), getattr(whole, key)
        )
    np.testing.assert_array_equal(whole.t, np.linspace(0.0, motion.duration, 1001))


def test_equal_waypoints_and_bad_limits_are_refused():
    with pytest.raises(ValueError, match="waypoints 1 and 2 are the same pose"):
        trajectory.waypoint_motion([(0, 0.4, 0), (0.1, 0.4, 0), (0.1, 0.4, 0)])
    with pytest.raises(ValueError, match="w_max"):
        pf.line_trajectory((0, 0.4, 0), (0, 0.4, 0.1), w_max=-1.0)
    with pytest.raises(ValueError, match="waypoint 1 is not finite"):
        trajectory.waypoint_motion([(0, 0.4, 0), (np.nan, 0.4, 0)])


# -- memory -------------------------------------------------------------------------------------
def test_a_run_that_does_not_fit_is_refused_before_anything_is_allocated(monkeypatch):
    with pytest.raises(errors.MemoryBudgetError, match=r"1e\+12 samples.*TB.*split it"):
        pf.paper_trajectory(n=10**12)
    tr = pf.paper_trajectory(n=10**4)
    robot = pf.Manipulator.paper_case("one")
    res = pf.simulate(robot, tr)
    monkeypatch.setattr(memory, "available_bytes", lambda: 10**6)  # 1 MB free
    with pytest.raises(errors.MemoryBudgetError, match=r"simulate of 1e\+04 samples.*1.4 MB"):
        pf.simulate(robot, tr)
    with pytest.raises(errors.MemoryBudgetError, match="maximum payload"):
        res.max_payload()
    assert isinstance(errors.MemoryBudgetError("x"), MemoryError)


def test_random_states_and_a_workspace_map_too_large_are_refused_with_their_estimate(
    monkeypatch,
):
    """Truth: the estimates by hand (12 float64 a state; a map's per-pose budget times its
    poses), against a machine with 1 GB free, of which 80 % may be planned."""
    monkeypatch.setattr(memory, "available_bytes", lambda: 10**9)
    n = 3 * 10**9
    with pytest.raises(errors.MemoryBudgetError) as exc:
        pf.random_states(n)
    assert str(exc.value).startswith(
        f"random_states of 3e+09 samples would need about {memory.human(n * 96)} of memory, "
        "more than the 800.0 MB this machine can spare (1.0 GB available)"
    )
    robot = pf.Manipulator.paper_case("two")
    x, y = np.linspace(-0.4, 0.4, 20000), np.linspace(0.3, 1.0, 20000)
    with pytest.raises(errors.MemoryBudgetError, match=r"workspace map \(20000 x 20000 poses\)"):
        pf.workspace_map(robot, x, y)
    small = pf.workspace_map(robot, x[::1000], y[::1000])  # 20 x 20 fits
    assert small.valid.shape == (20, 20)


# -- g = 0 ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", parameter_sets.SETS)
def test_a_machine_in_the_horizontal_plane(name, lagrange):
    """g = 0 is a valid parameter: no gravity forces, and Q equals the Lagrange reference."""
    par = parameter_sets.SETS[name].replace(g=0.0)
    robot = pf.Manipulator(par, actuators=("q1", "q2", "l1", "l2", "l3"))
    p, pd, pdd = pf.random_states(40, seed=11, robot=robot)
    assert np.all(robot.gravity_forces(p) == 0.0)
    Q = robot.generalized_forces(p, pd, pdd)
    ref = lagrange(robot.actuators).Q(par, p, pd, pdd)
    assert np.all(np.abs(Q - ref) <= 1e-9 * np.abs(ref).max(axis=1, keepdims=True))
    with pytest.raises(ValueError, match=r"g = -9.8 m/s\^2 must be >= 0"):
        par.replace(g=-9.8)
