"""The elastic response along a motion (MODEL.md, "Vibration") against routes that share
nothing with its integrator: the closed-form response of one mode to a ramp load, SciPy's
adaptive integrator with damping, the exact energy balance of the undamped step, the stiffness
model's quasi-static deflection, and a slow motion."""

import math

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.stiffness.equilibrium import present
from pkmflex.vibration import modes, response

P0 = np.array([0.05, 0.5, 0.12])


def at_rest(n, duration):
    """A trajectory that stays at the pose P0: the load alone moves the platform."""
    t = np.linspace(0.0, duration, n)
    zero = np.zeros((n, 3))
    return pf.Trajectory.from_arrays(t, np.tile(P0, (n, 1)), zero, zero)


def ramp(t, start, rise, size):
    """A moment about A rising linearly from 0 to ``size`` over ``rise`` seconds."""
    return size * np.clip((t - start) / rise, 0.0, 1.0)


def test_one_mode_under_a_ramp_is_the_closed_form():
    """x = F/k (t'/tr - sin(w t')/(w tr)) while it rises, then F/k (1 - (sin(w t') -
    sin(w (t' - tr)))/(w tr)); the paper's rigid drives and links leave the one turn about A."""
    robot = pf.Manipulator.paper_case("two")
    mode = robot.natural_frequencies(P0)
    w = 2 * math.pi * mode.hz[0]
    n, duration = 40001, 0.2
    traj = at_rest(n, duration)
    Mz = ramp(traj.t, 0.02, 0.01, 500.0)
    res = pf.elastic_response(robot, traj, f_ext=np.column_stack([0 * Mz, 0 * Mz, Mz]), damping=0.0)
    static = res.dp_quasi_static[:, 2]
    k_over = (static[-1] - static[0]) / 500.0  # rad per N m: 1 / k_alpha
    tp = traj.t - 0.02
    tr = 0.01
    rising = k_over * 500.0 * (tp / tr - np.sin(w * tp) / (w * tr))
    after = k_over * 500.0 * (1 - (np.sin(w * tp) - np.sin(w * (tp - tr))) / (w * tr))
    want = static[0] + np.where(tp < 0, 0.0, np.where(tp < tr, rising, after))
    np.testing.assert_allclose(res.dp[:, 2], want, atol=2e-4 * np.abs(want - static[0]).max())
    assert np.all(res.dp[:, :2] == 0.0)
    # the dynamic amplification of a ramp of 0.67 periods: 1 + |sin(w tr / 2)| / (w tr / 2)
    peak = np.abs(res.dp[:, 2] - static[0]).max() / (k_over * 500.0)
    assert peak == pytest.approx(1 + abs(math.sin(w * tr / 2)) / (w * tr / 2), rel=1e-4)


def test_damped_modes_are_scipys_integration_of_each_mode():
    """Elastic drives and links (five modes): each modal coordinate q_j = Phi_j^T M z obeys
    q'' + 2 zeta w q' + w^2 q = Phi_j^T g at a fixed pose; SciPy's RK45 integrates it."""
    from scipy.integrate import solve_ivp

    par = pf.stiffness.realistic_parameters(pf.Parameters.paper())
    robot = pf.Manipulator.paper_case("two", params=par)
    m = robot.natural_frequencies(P0)
    n, duration, zeta = 20001, 0.05, 0.05
    traj = at_rest(n, duration)
    Fx = ramp(traj.t, 0.005, 0.002, 3000.0)
    f = np.column_stack([Fx, 0 * Fx, 0 * Fx])
    res = pf.elastic_response(robot, traj, f_ext=f, damping=zeta)
    Q = robot.generalized_forces(P0, np.zeros(3), np.zeros(3))
    z = np.column_stack([res.dp, res.slider_deviation])
    for j, hz in enumerate(m.hz):
        w = 2 * math.pi * hz
        phi = m.modes[:, j]  # rows dx, dy, d_alpha, s1, s2: every slider is elastic here
        load = lambda t, phi=phi: phi[:3] @ (np.array([ramp(t, 0.005, 0.002, 3000.0), 0, 0]) - Q)
        q0 = load(0.0) / w**2

        def rhs(t, y, w=w, load=load):
            return [y[1], load(t) - 2 * zeta * w * y[1] - w**2 * y[0]]

        sol = solve_ivp(
            rhs, (0, duration), [q0, 0.0], t_eval=traj.t, rtol=1e-10, atol=1e-14, max_step=1e-5
        )
        # the modal coordinate of the response: z = sum_j phi_j q_j, phi mass-normalized
        Mz = _elastic_mass(robot)
        q = z @ (Mz @ phi)
        scale = np.abs(sol.y[0]).max()
        np.testing.assert_allclose(q, sol.y[0], atol=2e-4 * scale)


def _elastic_mass(robot):
    ks, theta = modes.family_arguments(robot)
    (M,) = ks.empty_outputs("elastic_mass", 1)
    ks.elastic_mass(P0[:, None].copy(), theta, M)
    return M[:, 0].reshape(5, 5)


def test_the_undamped_response_balances_its_energy_exactly():
    """Average acceleration with constant coefficients: the kinetic plus strain energy changes by
    the work of the load, sum (z_n+1 - z_n) . (g_n + g_n+1) / 2, to round-off."""
    par = pf.stiffness.realistic_parameters(pf.Parameters.paper())
    robot = pf.Manipulator.paper_case("two", params=par)
    n = 3001
    t = np.linspace(0.0, 0.03, n)
    ks, theta = modes.family_arguments(robot)
    Pc = np.ascontiguousarray(np.tile(P0[:, None], (1, n)))
    rows, comp = ks.empty_outputs("stiffness_elements", n)
    ks.stiffness_elements(Pc, theta, rows, comp)
    (M,) = ks.empty_outputs("elastic_mass", n)
    ks.elastic_mass(Pc, theta, M)
    g = np.vstack([2000 * np.sin(300 * t) ** 2, -500 * np.cos(170 * t), 80 * np.sin(900 * t)])
    keep, rigid = present(robot._active), modes.rigid_elements(robot)
    z, zd, _, _, flag = response.respond(rows, comp, keep, rigid, M, g, t, 0.0)
    assert (flag == response.OK).all()
    Mz = M[:, 0].reshape(5, 5)
    H = sum(
        np.outer(rows[5 * e : 5 * e + 5, 0], rows[5 * e : 5 * e + 5, 0]) / comp[e, 0]
        for e in range(keep.size)
        if keep[e] and not rigid[e]
    )
    energy = 0.5 * np.einsum("ni,ij,nj->n", zd, Mz, zd) + 0.5 * np.einsum("ni,ij,nj->n", z, H, z)
    G = np.vstack([g, np.zeros((2, n))]).T
    work = np.concatenate(
        [[0.0], np.cumsum(0.5 * np.einsum("ni,ni->n", np.diff(z, axis=0), G[1:] + G[:-1]))]
    )
    np.testing.assert_allclose(energy - energy[0], work, atol=1e-9 * np.abs(work).max())
    assert np.abs(work).max() > 10 * energy[0]  # the load did work


def test_the_quasi_static_deflection_is_the_stiffness_models_and_a_slow_motion_follows_it():
    """The gap between the dynamic and the quasi-static deflection shrinks as the S-curve
    gets gentler (its acceleration and jerk limits, at 0.2 m/s), toward 0."""
    par = pf.stiffness.realistic_parameters(pf.Parameters.paper())
    robot = pf.Manipulator.paper_case("two", params=par)
    gaps = []
    for a_max, j_max in ((10.0, 100.0), (1.0, 10.0), (0.5, 1.0)):
        probe = pf.line_trajectory(pf.STUDY.start, pf.STUDY.end, 0.2, a_max, j_max, n=11)
        n = pf.motion.elastic_response.samples_needed(robot, probe.t[-1])
        motion = pf.line_trajectory(pf.STUDY.start, pf.STUDY.end, 0.2, a_max, j_max, n=n)
        res = pf.elastic_response(robot, motion)
        d = robot.deflection(motion.p, motion.pdot, motion.pddot)
        np.testing.assert_allclose(res.dp_quasi_static, d.dp, rtol=1e-9, atol=1e-15)
        scale = np.abs(d.dp).max(axis=0)
        gaps.append(np.abs(res.dp - res.dp_quasi_static).max(axis=0) / scale)
    gaps = np.array(gaps)
    assert (np.diff(gaps, axis=0) < 0).all(), gaps
    assert (gaps[-1] < 6e-3).all() and (gaps[0] > 4 * gaps[-1]).all(), gaps
    np.testing.assert_allclose(res.amplification, 1.0, atol=2e-3)


def test_bad_settings_are_refused_by_name():
    robot = pf.Manipulator.paper_case("two")
    with pytest.raises(ValueError, match=r"damping must be a ratio in \[0, 1\), got 1"):
        pf.elastic_response(robot, at_rest(100, 1.0), damping=1.0)
    with pytest.raises(ValueError, match=r"damping must be a ratio in \[0, 1\), got -0.1"):
        pf.elastic_response(robot, at_rest(100, 1.0), damping=-0.1)
    with pytest.raises(
        ValueError, match=r"too coarse .* 75.\d+ Hz .* at most 0.66\d+ ms .* about 134\d samples"
    ):
        pf.elastic_response(robot, pf.paper_trajectory(n=101))
    with pytest.raises(pf.InvalidSampleError, match="sample 0 .*unreachable"):
        far = pf.Trajectory.from_arrays(
            [0.0, 1.0], [[5.0, 0.5, 0.0]] * 2, np.zeros((2, 3)), np.zeros((2, 3))
        )
        pf.elastic_response(robot, far)
