"""integrate(): the round trip along the paper's path, energy conservation from body positions,
the batched RK4 against the adaptive solver, stops at the workspace's edges, bad input.

Independent truths: the planned path itself (the round trip), the kinetic and potential energy
of the bodies computed from their positions alone (tests/reference/bodies.py), the slider
positions of the
body model at a stop, the fourth order of RK4 against a tight adaptive solution.
"""

import numpy as np
import pytest
from reference.bodies import body_frames, state_energy
from reference.parameter_sets import SETS

import pkmflex as pf

pytest.importorskip("scipy")
CASES = ("none", "one", "two")


@pytest.fixture(scope="module")
def path():
    return pf.paper_trajectory(n=1001)


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_round_trip_along_the_paper_path(path, case, set_name):
    """Inverse dynamics of the path, then integrate with tau(t) from traj.at(t)."""
    robot = pf.Manipulator.paper_case(case, SETS[set_name])

    def tau(t, p, pdot):
        return robot.actuator_forces(*path.at(t))

    res = pf.integrate(robot, path.t, path.p[0], path.pdot[0], tau)
    assert res.completed and res.reason is None and res.message == "completed"
    assert len(res) == len(path)
    err = np.abs(res.p - path.p)
    assert err[-1, :2].max() < 1e-6 and err[-1, 2] < 1e-6  # at the end (m, rad)
    assert err[:, :2].max() < 1e-6 and err[:, 2].max() < 1e-6  # and all along
    assert np.abs(res.pdot - path.pdot).max() < 1e-5
    # the result's forces are those applied, and its accelerations those they produce
    np.testing.assert_allclose(
        res.tau, robot.actuator_forces(path.p, path.pdot, path.pddot), rtol=0, atol=1e-6
    )
    assert np.abs(res.pddot - path.pddot).max() < 1e-4


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_energy_is_conserved_without_forces(case, set_name):
    """tau = 0, no external force, 1 s of motion: the energy from body positions stays put."""
    par = SETS[set_name]
    robot = pf.Manipulator.paper_case(case, par)
    t = np.linspace(0.0, 1.0, 201)
    res = pf.integrate(robot, t, [-0.2, 0.5, 0.1], [0.3, 0.2, -0.5], np.zeros(5))
    assert res.completed
    E, T = state_energy(par, robot.actuators, res.p, res.pdot)
    assert T.max() > 1e4  # the machine really falls and swings
    assert np.abs(E - E[0]).max() < 1e-9 * T.max()  # relative to the kinetic energy gained


@pytest.mark.parametrize("set_name", SETS)
def test_batched_rk4_against_the_adaptive_solver(set_name):
    robot = pf.Manipulator.paper_case("two", SETS[set_name])
    p0, v0, _ = pf.random_states(
        6, seed=81, robot=robot, x=(-0.3, 0.3), y=(0.3, 0.7), alpha=(-0.3, 0.3), pdot_scale=0.3
    )
    t = np.linspace(0.0, 0.3, 31)
    tau = robot.actuator_forces(p0, np.zeros_like(p0), np.zeros_like(p0)).mean(axis=0)
    batch = pf.integrate(robot, t, p0, v0, tau, method="RK4", substeps=20)
    assert batch.p.shape == (6, 31, 3) and batch.completed.all()
    assert batch.pddot is None and batch.tau is None
    for j in range(6):
        one = pf.integrate(robot, t, p0[j], v0[j], tau)
        assert one.completed
        np.testing.assert_allclose(batch.p[j], one.p, rtol=0, atol=1e-9)
        np.testing.assert_allclose(batch.pdot[j], one.pdot, rtol=0, atol=1e-8)
    # the adaptive solver over the same batch gives the same as one by one
    again = pf.integrate(robot, t, p0, v0, tau)
    np.testing.assert_allclose(again.p, batch.p, rtol=0, atol=1e-9)


def test_rk4_converges_at_fourth_order():
    robot = pf.Manipulator.paper_case("one")
    t = np.linspace(0.0, 0.5, 11)
    ref = pf.integrate(
        robot, t, [0.0, 0.5, 0.0], [0.5, 0.0, 0.3], np.zeros(5), rtol=1e-13, atol=1e-14
    )
    errors = [
        np.abs(
            pf.integrate(
                robot, t, [0.0, 0.5, 0.0], [0.5, 0.0, 0.3], np.zeros(5), method="RK4", substeps=k
            ).p
            - ref.p
        ).max()
        for k in (1, 2)
    ]
    assert errors[1] > 1e-10  # well above the reference's error
    assert 12.0 < errors[0] / errors[1] < 20.0  # 2^4 = 16


@pytest.mark.parametrize("method", ("DOP853", "RK4"))
def test_a_slider_leaving_its_column_stops_the_integration(method):
    par = SETS["table1"]
    robot = pf.Manipulator(par, actuators=("q1", "q2", "l2"), check_columns=True)
    t = np.linspace(0.0, 1.0, 101)
    res = pf.integrate(robot, t, [-0.2, 0.5, 0.1], [0.0, 0.0, 0.0], np.zeros(5), method=method)
    assert not res.completed and res.reason == "slider off column"
    assert "slider off column" in res.message and "q2" in res.message
    assert len(res) < len(t) and res.t[-1] <= res.t_stop < res.t[-1] + 0.01 + 1e-12
    # every sample returned is inside the column; the stop is at its lower end
    frames = body_frames(par, res.p)
    assert (frames["slider1"][1] >= 0).all() and (frames["slider2"][1] >= 0).all()
    q2_stop = body_frames(par, res.p_stop[None])["slider2"][1][0]
    tol = 1e-12 if method == "DOP853" else 0.05  # RK4: the last valid step
    assert -1e-12 <= q2_stop <= tol


@pytest.mark.parametrize("method, speed", [("DOP853", 2.0), ("DOP853", 5.0), ("RK4", 5.0)])
def test_running_into_the_reach_of_a_link_stops_the_integration(method, speed):
    """Link 1 reaches full extension. (At 2 m/s the motion only touches the edge and turns
    back; a fixed step of 10 ms steps over that touch, which only an adaptive method finds.)"""
    robot = pf.Manipulator.paper_case("two")
    t = np.linspace(0.0, 1.0, 101)
    res = pf.integrate(robot, t, [0.3, 0.5, 0.0], [speed, 0.0, 0.0], np.zeros(5), method=method)
    assert not res.completed
    assert res.reason in ("singular mass matrix", "unreachable")
    assert 0.05 < res.t_stop < 0.25
    x_edge = robot.params.L1 - robot.params.d / 2
    assert (res.p[:, 0] < x_edge).all() and x_edge - res.p_stop[0] < 1e-2
    if method == "DOP853":  # the event: condF(M) reaches cond_max at the edge
        assert res.reason == "singular mass matrix" and "full extension" in res.message
        assert x_edge - res.p_stop[0] < 1e-6


def test_batch_stops_each_trajectory_on_its_own():
    robot = pf.Manipulator.paper_case("two")
    t = np.linspace(0.0, 0.5, 51)
    p0 = np.array([[0.3, 0.5, 0.0]] * 3)
    v0 = np.array([[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [-0.2, 0.0, 0.0]])
    res = pf.integrate(robot, t, p0, v0, np.zeros(5), method="RK4")
    assert res.completed.tolist() == [True, False, True]
    assert res.reason[1] in ("unreachable", "singular mass matrix") and res.reason[0] is None
    k = int(np.isfinite(res.p[1, :, 0]).sum())
    assert 0 < k < 51 and np.isnan(res.p[1, k:]).all() and np.isfinite(res.p[[0, 2]]).all()
    assert res.message.startswith("trajectory 1 stopped at t =")


def test_sampled_forces_are_linear_between_samples():
    robot = pf.Manipulator.paper_case("one")
    t = np.linspace(0.0, 0.4, 41)
    tau0 = robot.actuator_forces([0.0, 0.5, 0.0], [0.0] * 3, [0.0] * 3)
    ramp = tau0 * (1.0 + 0.5 * t[:, None])
    a = pf.integrate(robot, t, [0.0, 0.5, 0.0], [0.1, 0.0, 0.0], ramp)
    b = pf.integrate(
        robot, t, [0.0, 0.5, 0.0], [0.1, 0.0, 0.0], lambda tt, p, pdot: tau0 * (1.0 + 0.5 * tt)
    )
    np.testing.assert_allclose(a.p, b.p, rtol=0, atol=1e-10)
    np.testing.assert_allclose(a.tau, ramp, rtol=0, atol=0)
    const = pf.integrate(robot, t, [0.0, 0.5, 0.0], [0.1, 0.0, 0.0], np.tile(tau0, (41, 1)))
    same = pf.integrate(robot, t, [0.0, 0.5, 0.0], [0.1, 0.0, 0.0], tau0)
    np.testing.assert_allclose(const.p, same.p, rtol=0, atol=1e-10)


def test_an_external_force_is_the_same_as_its_actuator_equivalent():
    """f_ext at A acts as Q_ext: a force Fx at A equals the actuator forces with J^T tau = Fx."""
    robot = pf.Manipulator.paper_case("two")
    t = np.linspace(0.0, 0.3, 31)
    p0 = [0.0, 0.5, 0.0]
    F = np.array([1500.0, -300.0, 40.0])
    a = pf.integrate(robot, t, p0, np.zeros(3), np.zeros(5), f_ext=F)
    b = pf.integrate(
        robot,
        t,
        p0,
        np.zeros(3),
        lambda tt, p, pdot: (
            robot.actuator_forces(p, np.zeros(3), np.zeros(3), -F)
            - robot.actuator_forces(p, np.zeros(3), np.zeros(3))
        ),
    )
    np.testing.assert_allclose(a.p, b.p, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.f_ext, np.tile(F, (31, 1)))


# -- bad input -----------------------------------------------------------------------------------
ROBOT = pf.Manipulator.paper_case("one")
T = np.linspace(0.0, 0.1, 11)
P0, V0 = [0.0, 0.5, 0.0], [0.0, 0.0, 0.0]


@pytest.mark.parametrize(
    "kw, error, match",
    [
        (dict(tau=np.zeros(4)), ValueError, r"tau must have shape \(5,\) or \(11, 5\)"),
        (dict(tau=np.zeros((10, 5))), ValueError, r"got \(10, 5\)"),
        (dict(tau=np.zeros((2, 11, 5))), ValueError, "tau must have shape"),
        (
            dict(tau=np.where(np.arange(55).reshape(11, 5) == 17, np.nan, 0.0)),
            ValueError,
            "tau is not finite at sample 3",
        ),
        (dict(tau=[0, 0, 0, 0, 7.0]), ValueError, "7 N to the inactive actuator l3 at sample 0"),
        (dict(tau="zero"), TypeError, "tau must be an array of real numbers"),
        (dict(f_ext=np.zeros(2)), ValueError, r"f_ext must have shape \(3,\) or \(11, 3\)"),
        (dict(t=[0.0, 0.1, 0.1, 0.2]), ValueError, r"strictly increasing: t\[2\] = 0.1 s"),
        (dict(t=[0.0, 0.2, 0.1]), ValueError, "strictly increasing"),
        (dict(t=[0.0, np.nan]), ValueError, "t is not finite at sample 1"),
        (dict(t=[0.0]), ValueError, "at least 2 times"),
        (dict(method="Euler"), ValueError, "unknown method 'Euler'"),
        (dict(rtol=0.0), ValueError, "rtol must be a positive"),
        (dict(substeps=0, method="RK4"), ValueError, "substeps must be an integer >= 1"),
        (dict(p0=[2.0, 0.5, 0.0]), pf.InvalidSampleError, "unreachable"),
        (dict(p0=[0.0, np.inf, 0.0]), pf.InvalidSampleError, "p0 is not finite at sample 0"),
        (dict(pdot0=[[0.0] * 3] * 2), ValueError, "pdot0 has 2 states, p0 has 1"),
    ],
)
def test_bad_input_is_refused_by_name(kw, error, match):
    args = dict(t=T, p0=P0, pdot0=V0, tau=np.zeros(5))
    args.update(kw)
    tau = args.pop("tau")
    with pytest.raises(error, match=match):
        pf.integrate(ROBOT, args.pop("t"), args.pop("p0"), args.pop("pdot0"), tau, **args)


@pytest.mark.parametrize(
    "fn, match",
    [
        (
            lambda t, p, pdot: np.zeros(3),
            r"tau\(t, p, pdot\) returned shape \(3,\) at t = 0 s; "
            r"expected \(5,\)",
        ),
        (
            lambda t, p, pdot: np.full(5, np.nan) if t > 0.05 else np.zeros(5),
            r"tau\(t, p, pdot\) returned a non-finite value at t = 0.0",
        ),
        (lambda t, p, pdot: "x", r"tau\(t, p, pdot\) returned str, not an array of numbers"),
        (lambda t, p, pdot: np.array([0, 0, 0, 0, 1.0]), "inactive actuator l3 at t = 0 s"),
    ],
)
def test_a_force_callable_that_misbehaves_is_named(fn, match):
    with pytest.raises(ValueError, match=match):
        pf.integrate(ROBOT, T, P0, V0, fn)


def test_a_callable_for_a_batch_gets_the_batch():
    seen = []

    def tau(t, p, pdot):
        seen.append(p.shape)
        return np.zeros((p.shape[0], 5))

    pf.integrate(ROBOT, T, np.array([P0, P0]), np.array([V0, V0]), tau, method="RK4")
    assert set(seen) == {(2, 3)}
    with pytest.raises(
        ValueError,
        match=r"returned shape \(3, 5\) .* expected \(5,\) or "
        r"\(2, 5\)$",
    ):
        pf.integrate(
            ROBOT,
            T,
            np.array([P0, P0]),
            np.array([V0, V0]),
            lambda t, p, pdot: np.zeros((3, 5)),
            method="RK4",
        )


def test_a_batch_callable_may_answer_for_every_trajectory():
    """Rows for all M trajectories: those of the ones still running are used."""
    robot = pf.Manipulator.paper_case("two")
    t = np.linspace(0.0, 0.3, 31)
    p0 = np.array([[0.3, 0.5, 0.0]] * 3)
    v0 = np.array([[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [-0.2, 0.0, 0.0]])
    hold = robot.actuator_forces(p0, np.zeros_like(p0), np.zeros_like(p0))
    hold[2] *= 1.01
    seen = []

    def tau(tt, p, pdot):
        seen.append(len(p))
        return hold

    res = pf.integrate(robot, t, p0, v0, tau, method="RK4")
    assert res.completed.tolist() == [True, False, True] and min(seen) == 2
    alone = pf.integrate(robot, t, p0[2], v0[2], hold[2], method="RK4")
    np.testing.assert_array_equal(res.p[2], alone.p)
